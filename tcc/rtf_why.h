/* rtf_why.h - why did a job take long: per-job attribution of every nanosecond of its
 * response time f - l, from a run's instance records and its kernel trace
 * (RUN/kernel/trace.dat, written by the runtime's kernel-trace recorder).
 *
 * Each job's [l, f] is cut into intervals, each with a part and, where something else
 * held the job's CPU, who held it:
 *   release-wakeup  l to the thread's sched_waking (the wake-up itself was late)
 *   release-wait    waking to switched in: runnable, another holder on its CPU
 *   release-run     the thread's own code between being switched in and s
 *   exec            in [s, f], the thread running (no IRQ or softirq on top of it)
 *   preempted       in [s, f], runnable but another thread, an IRQ or softirq ran
 *   blocked         in [s, f], not runnable (sleeping, page faults, locks)
 *   untraced        in [s, f], no kernel events cover it (before the trace, losses)
 * release = the release-* intervals = s - l. release + exec + preempted + blocked +
 * untraced = f - l exactly, in integer nanoseconds: the intervals tile [l, f].
 *
 * Miss causes (the largest contribution to a missed job's response wins):
 *   interference-own      higher-priority tasks of the set (as the analysis expects)
 *   interference-foreign  another process's threads
 *   interference-runtime  rtframe's own threads that run no task (the main thread,
 *                         the watchdog, the record stream, the tracer's threads)
 *   kernel                kernel threads, IRQs, softirqs
 *   rt-throttling         the kernel's sched_rt_runtime_us limit: a real-time task
 *                         runnable while a non-real-time thread or the idle task ran
 *   budget                SCHED_DEADLINE: runnable, its budget exhausted (throttled)
 *   overrun               its own execution exceeded its wcet
 *   release-late          the wake-up itself was late
 *   unknown               nothing above explains it (or no kernel trace)
 *
 * Without kernel/trace.dat the records' wait_ns/preemptions columns (schedstat) give
 * the run-queue wait and the number of involuntary switches; who held the CPU, and
 * the split of f - s into preempted and blocked, are then not attributable, and the
 * outputs say so. tcc never links the runtime: this reads files only.
 */
#ifndef RTF_WHY_H
#define RTF_WHY_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "rtf_error.h"
#include "rtf_record.h"
#include "rtf_taskset.h"

enum rtf_why_part {
	RTF_WHY_REL_WAKEUP = 0,
	RTF_WHY_REL_WAIT,
	RTF_WHY_REL_RUN,
	RTF_WHY_EXEC,
	RTF_WHY_PREEMPTED,
	RTF_WHY_BLOCKED,
	RTF_WHY_UNTRACED,
	RTF_WHY_NPARTS
};

enum rtf_why_kind { RTF_WHO_TASK = 0, RTF_WHO_PROCESS, RTF_WHO_KTHREAD, RTF_WHO_IRQ,
		    RTF_WHO_SOFTIRQ, RTF_WHO_RUNTIME /* rtframe's own, running no task */ };

enum rtf_why_cause {
	RTF_CAUSE_OWN = 0, RTF_CAUSE_FOREIGN, RTF_CAUSE_RUNTIME, RTF_CAUSE_KERNEL, RTF_CAUSE_THROTTLING,
	RTF_CAUSE_BUDGET, RTF_CAUSE_OVERRUN, RTF_CAUSE_RELEASE_LATE, RTF_CAUSE_UNKNOWN,
	RTF_CAUSE_N
};

const char *rtf_why_part_name(enum rtf_why_part p);
const char *rtf_why_kind_name(enum rtf_why_kind k);
const char *rtf_why_cause_name(enum rtf_why_cause c);

/* Who held a CPU. policy "" when it has none (IRQs, softirqs, the idle task, the
 * unknown holder of a CPU before its first switch in the trace). */
struct rtf_why_who {
	enum rtf_why_kind kind;
	int pid;                /* -1 for IRQs and softirqs */
	int priority;           /* rt priority (FIFO/RR), nice (OTHER), 0 else */
	char policy[16];
	char name[48];          /* task name (kind task: the task's thread, and its OpenMP
	                         * team, whose comm is the task's), comm, "irq:NAME",
	                         * "softirq:NAME", "idle
	                         * (swapper/N)" (kthread, pid 0: the CPU idled), "unknown" */
};

struct rtf_why_interval {
	uint32_t job;           /* index into rtf_why.jobs */
	uint8_t part;           /* enum rtf_why_part */
	bool throttled;         /* preempted/release-wait by a lower class (rt-throttling) */
	bool budget;            /* the same for a SCHED_DEADLINE thread (budget) */
	int16_t cpu;
	int32_t who;            /* index into rtf_why.who, -1: the job's own thread/none */
	int64_t start_ns, end_ns; /* since t0 */
};

struct rtf_why_job {
	uint32_t rec;           /* index into rs.rec */
	bool missed;
	int64_t part_ns[RTF_WHY_NPARTS];
	int64_t cause_ns[RTF_CAUSE_N]; /* contribution per cause (unknown unused) */
	unsigned migrations;
	enum rtf_why_cause cause; /* misses only; RTF_CAUSE_UNKNOWN otherwise */
	int32_t cause_who;      /* the largest holder of that cause, -1 none */
};

struct rtf_why_opts {
	const char *task;       /* NULL: every task */
	int64_t job;            /* -1: every job */
	bool misses_only;
	const int64_t *wcet_ns; /* per task of the records (by name order of rs.tasks), 0
	                         * unknown; NULL: no overrun cause */
};

struct rtf_why {
	struct rtf_recset rs;
	bool have_trace;        /* kernel/trace.dat was read */
	char no_trace[256];     /* why not, when !have_trace */
	bool complete;          /* no lost events, every selected job found in the trace */
	uint64_t lost;          /* events lost (missed-events counts of the trace) */
	int64_t t0_mono_ns;
	struct rtf_why_job *jobs;
	size_t n_jobs;
	struct rtf_why_who *who;
	size_t n_who;
	struct rtf_why_interval *iv;
	size_t n_iv;
	size_t n_job_marks;     /* jobs the trace marks as run: "job" markers, or "start"
	                         * markers in a trace of the three-marker form */
	size_t n_skip_marks;    /* "skip" markers (dropped jobs; none in the older form) */
};

/* One marker line of the kernel trace (the text of an ftrace print event), as the
 * runtime writes it (framework/runtime/rtf_ktrace.h). Every form of a job's markers is
 * read: the current one ("job IDX K L S F" after f, one per job, "skip IDX K L" for a
 * dropped job), the two-marker form ("job IDX K L" before s, "end IDX K" after f) and
 * the three-marker form ("release IDX K L" on waking, "start IDX K" before s, "end IDX
 * K"), of runs recorded before. */
enum rtf_why_mark {
	RTF_MARK_NONE = 0,      /* not an rtframe marker, or malformed */
	RTF_MARK_T0,            /* t0: the run's origin, CLOCK_MONOTONIC ns */
	RTF_MARK_TASK,          /* idx, name: the writing thread runs task idx */
	RTF_MARK_RT,            /* tid, policy, prio, name: a real-time thread */
	RTF_MARK_OWN,           /* tid, name: a thread of the run's own process */
	RTF_MARK_JOB,           /* idx, k, l, s, f: job k ran (l, s, f since t0; s and f
	                         * are -1 in the two-marker form, whose marker is at s) */
	RTF_MARK_RELEASE,       /* idx, k, l: job k released (three-marker form) */
	RTF_MARK_START,         /* idx, k: job k starts (three-marker form) */
	RTF_MARK_END,           /* idx, k: job k ends (two- and three-marker forms) */
	RTF_MARK_SKIP,          /* idx, k, l: job k was dropped */
};
struct rtf_why_marker {
	enum rtf_why_mark kind;
	unsigned idx;
	int64_t k, l, s, f, t0; /* -1 where the line has none */
	int tid, prio;
	char policy[16];
	char name[64];
};
/* Parse LINE; returns m->kind (RTF_MARK_NONE when it is none of the above). */
enum rtf_why_mark rtf_why_marker_parse(const char *line, struct rtf_why_marker *m);

/* Read RUN (a run directory) or RUN/instances.csv with RUN/kernel/trace.dat; attribute
 * the selected jobs. Bad input: diag naming the file, RTF_E_CSV/-ENOENT/RTF_E_TRACE. */
int rtf_why_load(const char *run, const struct rtf_why_opts *o, struct rtf_why *w,
		 struct rtf_diag *diag);
/* Same, from records already read and a trace file (NULL: none). Takes rs over. */
int rtf_why_analyse(struct rtf_recset *rs, const char *trace_dat, const struct rtf_why_opts *o,
		    struct rtf_why *w, struct rtf_diag *diag);
void rtf_why_free(struct rtf_why *w);

/* Outputs (see `rtframe why --help`). Return 0 or -errno on a write error. */
int rtf_why_print_table(const struct rtf_why *w, FILE *out);
int rtf_why_print_json(const struct rtf_why *w, const char *run, FILE *out);
int rtf_why_write_csv(const struct rtf_why *w, FILE *out);
/* "misses: 12 rt-throttling, 3 interference-foreign (stress-ng 4211 SCHED_FIFO 90)",
 * "misses: none", or "misses: 4 unknown (no kernel trace: ...)". */
void rtf_why_verdict(const struct rtf_why *w, char *buf, size_t len);
/* Interference over every selected job: by other processes, by the kernel. */
void rtf_why_interference(const struct rtf_why *w, int64_t *foreign_ns, int64_t *kernel_ns);
/* The same, with the number of selected jobs each hit (a job is hit when its
 * cause_ns of that cause is above 0). */
struct rtf_why_outside {
	int64_t foreign_ns, kernel_ns;
	size_t foreign_jobs, kernel_jobs;
};
void rtf_why_outside(const struct rtf_why *w, struct rtf_why_outside *out);
/* The missed jobs of task ti (an index of w->rs.tasks) by cause: cnt[c] is how many
 * selected jobs of it missed with cause c (what --json gives as its miss_causes). */
void rtf_why_task_causes(const struct rtf_why *w, unsigned ti, size_t cnt[RTF_CAUSE_N]);
/* rtf_why_opts.wcet_ns for the records rs from the task set that ran them (its
 * config.yaml): the declared wcet per task of rs, in rs's task order, 0 for a task
 * the set does not name or that gives none. malloc'd; NULL when out of memory. */
int64_t *rtf_why_wcets(const struct rtf_taskset *set, const struct rtf_recset *rs);

#endif
