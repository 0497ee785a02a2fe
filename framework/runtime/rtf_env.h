/* rtf_env.h - the machine a run ran on, checked and kept (summary.json "environment").
 *
 * rtf_env_capture() (before the run) reads the kernel release and preemption model
 * (the build's, and the mode a PREEMPT_DYNAMIC kernel runs with),
 * sched_rt_runtime_us/period_us, each run CPU's frequency governor, SMT, isolcpus and
 * nohz_full, and the virtualization; rtf_env_sample_rt() (before, during and after the
 * run, never on a task's thread) adds every other process's real-time threads that may
 * run on the run's CPUs; rtf_env_end() the hypervisor's steal time on the run's CPUs
 * during the run (time a virtual CPU did not run although the guest thought it did:
 * inside the kernel trace's running intervals, outside a thread's CPU clock). Nothing
 * here changes the machine. Missing files give
 * "unknown", never an error.
 */
#ifndef RTF_ENV_H
#define RTF_ENV_H

#include <sched.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/types.h>

#define RTF_ENV_MAX_RT 32

struct rtf_env_rt {
	pid_t pid, tid;
	int policy, priority;
	char comm[20];
};

struct rtf_env {
	char kernel[96];
	char preempt[32];       /* "PREEMPT_RT", "PREEMPT", "PREEMPT_DYNAMIC", "none", "unknown" */
	/* the model it runs with: "none" (kernel code runs on to its next preemption
	 * point, however long, before a woken real-time thread gets the CPU),
	 * "voluntary" (and at might_sleep points), "full" (anywhere outside locks and
	 * disabled interrupts), "lazy" (full for real-time threads), "rt" (PREEMPT_RT),
	 * "unknown"; and where it was read: "debugfs sched/preempt", "kernel command
	 * line", "kernel config" (/boot/config-RELEASE, /proc/config.gz), "kernel
	 * version", "unknown" */
	char preempt_mode[16], preempt_from[32];
	int64_t rt_runtime_us, rt_period_us; /* -1 unknown; runtime -1 also means unlimited */
	char governor[64];      /* of the run's CPUs: one name, "mixed: a,b", "none" */
	int smt;                /* 1 active, 0 not, -1 unknown */
	char isolcpus[64], nohz_full[64];
	char virt[32];          /* "none", "kvm", "vmware", ..., "hypervisor", "unknown" */
	struct rtf_env_rt rt[RTF_ENV_MAX_RT];
	unsigned n_rt;
	bool rt_more;           /* more than RTF_ENV_MAX_RT seen */
	cpu_set_t cpus;
	/* the hypervisor's steal time on the run's CPUs (/proc/stat), -1 unknown: the
	 * counter at capture, and its increase until rtf_env_end() */
	int64_t steal0_ticks, steal_ns;
};

void rtf_env_capture(struct rtf_env *e, const cpu_set_t *run_cpus);
/* The preemption model's parsers, each true with mode set when line names one:
 * debugfs's sched/preempt ("none voluntary (full) lazy"), the kernel command line
 * (its last preempt=MODE before "--"), a kernel config line (CONFIG_PREEMPT_NONE=y
 * and the like; "rt" for CONFIG_PREEMPT_RT=y). */
bool rtf_env_preempt_from_debugfs(const char *line, char *mode, size_t len);
bool rtf_env_preempt_from_cmdline(const char *cmdline, char *mode, size_t len);
bool rtf_env_preempt_from_config(const char *line, char *mode, size_t len);
/* Add real-time threads of other processes (not this one) allowed on the run's CPUs. */
void rtf_env_sample_rt(struct rtf_env *e);
/* At the end of the run: the steal time since rtf_env_capture(). */
void rtf_env_end(struct rtf_env *e);
/* The "environment" object (no trailing newline). */
void rtf_env_write_json(const struct rtf_env *e, FILE *out);
/* Its members only ("kernel_release":..., ...), for an object that has others. */
void rtf_env_write_members(const struct rtf_env *e, FILE *out);
/* One warning line per disturbance, "; "-separated into buf ("" when none): foreign
 * real-time threads, throttling a set of real-time utilization util per CPU can hit,
 * a governor other than performance. */
void rtf_env_warnings(const struct rtf_env *e, double rt_util_per_cpu, char *buf, size_t len);

#endif
