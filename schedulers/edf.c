/* edf.c - earliest deadline first on SCHED_DEADLINE (global EDF + CBS).
 *
 * Assignment: every task becomes a SCHED_DEADLINE reservation with
 *     runtime = wcet, deadline = the relative deadline D, period = T,
 * so the kernel runs the job with the earliest absolute deadline and its constant
 * bandwidth server throttles a job that runs past its wcet until the next
 * replenishment: an overrunning task cannot take bandwidth from the others, its
 * lateness shows up as its own misses. wcet is required (RTF_SCHED_NEEDS_WCET);
 * a task without one is refused naming tasks.NAME.wcet. as.rank = -1 (dynamic
 * priorities); the simulator orders jobs by absolute deadline (sim_key).
 *
 * Admission (admit, main thread, before any task thread starts): the kernel admits
 * a new reservation only while the sum of runtime/period over its root domain stays
 * within (sched_rt_runtime_us / sched_rt_period_us) x the root domain's CPUs, minus
 * what is already reserved (since Linux 6.12 the fair-class deadline server holds
 * 50 ms every 1 s, 0.05, on each CPU). admit computes the bandwidth the set asks
 * for and the bandwidth available and refuses the set, with both numbers, before
 * anything runs; it also checks each task against the kernel's per-task limits
 * (runtime >= 1024 ns, period within /proc/sys/kernel/sched_deadline_period_
 * {min,max}_us). Reservations of other processes are not visible from user space,
 * so apply (rtf_assign_apply) still turns an EBUSY from sched_setattr into a message
 * with the same numbers, and the runtime catches it before the first release.
 *
 * Affinity rules of SCHED_DEADLINE, and what edf does about them:
 *   - the kernel refuses sched_setattr(SCHED_DEADLINE) with EPERM unless the
 *     thread's CPU mask contains its whole root domain (normally every online CPU;
 *     a cpuset partition with cpuset.cpus.partition=root makes its own root
 *     domain), and refuses sched_setaffinity on a deadline thread with EBUSY when
 *     the new mask does not span it. A deadline task therefore cannot be pinned to
 *     one CPU unless that CPU is an exclusive cpuset partition of its own;
 *   - so edf runs global EDF over the root domain: apply never narrows a deadline
 *     thread's mask. `cpu:` pins and `partition:` are recorded by assign (so
 *     `rtframe check` and the simulator can study partitioned EDF), but admit
 *     refuses them for a real run with a message saying why; a `cpus:` list that
 *     is not every CPU rtframe may use is refused the same way;
 *   - admission is per root domain: asked = sum over the set, available =
 *     per-CPU share x the CPUs rtframe may use.
 * Threads: a SCHED_DEADLINE thread may not create threads (clone fails with
 * EAGAIN). Task kinds that need helper threads (the load kind's OpenMP team) make
 * them in thread_init, which the runtime calls before apply; those helpers stay
 * SCHED_OTHER (they have no reservation of their own: only the task's thread is
 * covered by the admitted bandwidth). apply also sets SCHED_FLAG_RESET_ON_FORK, so
 * a thread created later anyway (a lazily growing OpenMP pool) is born SCHED_OTHER
 * instead of failing, and a fork from a task never inherits a reservation.
 */
#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>

#include "rtf_fixed_prio.h"
#include "rtf_sched_os.h"

#define DL_MIN_RUNTIME_NS 1024 /* 1 << DL_SCALE in kernel/sched/deadline.c */

static int edf_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *d)
{
	rtf_assign_clear(set);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		struct rtf_task *t = &set->tasks[i];
		t->as.policy = SCHED_DEADLINE;
		t->as.rank = -1;
		t->as.dl_runtime_ns = t->wcet_ns;
		t->as.dl_deadline_ns = t->deadline_ns > 0 ? t->deadline_ns : t->period_ns;
		t->as.dl_period_ns = t->period_ns;
	}
	return rtf_cpu_place(set, ctx, "edf", d);
}

static long read_long(const char *path, long fallback)
{
	FILE *f = fopen(path, "re");
	if (!f)
		return fallback;
	long v;
	int n = fscanf(f, "%ld", &v);
	fclose(f);
	return n == 1 ? v : fallback;
}

/* CPUs the calling thread may run on: the root domain seen from here. */
static unsigned allowed_cpus(cpu_set_t *m)
{
	CPU_ZERO(m);
	if (sched_getaffinity(0, sizeof(*m), m) != 0)
		return 0;
	return (unsigned)CPU_COUNT(m);
}

/* Per-CPU bandwidth the fair-class deadline server reserves (Linux >= 6.12). */
static double fair_server_share(void)
{
	struct utsname u;
	int maj = 0, min = 0;
	if (uname(&u) != 0 || sscanf(u.release, "%d.%d", &maj, &min) != 2)
		return 0.0;
	return (maj > 6 || (maj == 6 && min >= 12)) ? 0.05 : 0.0;
}

int rtf_edf_bandwidth(const struct rtf_taskset *set, struct rtf_dl_bandwidth *bw)
{
	memset(bw, 0, sizeof(*bw));
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (t->as.dl_period_ns > 0)
			bw->asked += (double)t->as.dl_runtime_ns / (double)t->as.dl_period_ns;
	}
	cpu_set_t m;
	bw->cpus = allowed_cpus(&m);
	bw->rt_runtime_us = read_long("/proc/sys/kernel/sched_rt_runtime_us", 950000);
	bw->rt_period_us = read_long("/proc/sys/kernel/sched_rt_period_us", 1000000);
	if (bw->rt_runtime_us < 0 || bw->rt_period_us <= 0) {
		bw->unlimited = true; /* -1: no admission control */
		return 0;
	}
	bw->per_cpu = (double)bw->rt_runtime_us / (double)bw->rt_period_us;
	bw->reserved_per_cpu = fair_server_share();
	double share = bw->per_cpu - bw->reserved_per_cpu;
	bw->available = (share > 0 ? share : 0) * bw->cpus;
	return 0;
}

void rtf_edf_bandwidth_text(const struct rtf_dl_bandwidth *bw, char *buf, size_t len)
{
	if (bw->unlimited) {
		snprintf(buf, len, "asks for bandwidth %.3f; admission control is off "
				   "(sched_rt_runtime_us = -1)",
			 bw->asked);
		return;
	}
	snprintf(buf, len,
		 "asks for SCHED_DEADLINE bandwidth %.3f (sum of wcet/period), the kernel "
		 "admits about %.3f on %u CPUs (%.3f per CPU from sched_rt_runtime_us/"
		 "sched_rt_period_us = %ld/%ld%s)",
		 bw->asked, bw->available, bw->cpus, bw->per_cpu, bw->rt_runtime_us,
		 bw->rt_period_us,
		 bw->reserved_per_cpu > 0 ? ", minus 0.050 per CPU held by the fair server"
					  : "");
}

int rtf_edf_task_limits(const struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
			struct rtf_diag *d)
{
	long pmin_us = read_long("/proc/sys/kernel/sched_deadline_period_min_us", 100);
	long pmax_us = read_long("/proc/sys/kernel/sched_deadline_period_max_us", 4194304);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (t->as.dl_runtime_ns < DL_MIN_RUNTIME_NS)
			return rtf_sched_task_diag(d, -ERANGE, ctx, set, t, "wcet",
						   "%lldns is below SCHED_DEADLINE's minimum "
						   "runtime of 1024ns",
						   (long long)t->as.dl_runtime_ns);
		if (t->as.dl_period_ns < (int64_t)pmin_us * 1000 ||
		    t->as.dl_period_ns > (int64_t)pmax_us * 1000)
			return rtf_sched_task_diag(
				d, -ERANGE, ctx, set, t, "period",
				"%lldns is outside the kernel's SCHED_DEADLINE period range "
				"%ldus..%ldus (/proc/sys/kernel/sched_deadline_period_{min,max}_us)",
				(long long)t->as.dl_period_ns, pmin_us, pmax_us);
	}
	return 0;
}

static int edf_admit(const struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *d)
{
	cpu_set_t m;
	unsigned n_allowed = allowed_cpus(&m);
	if (set->cpus_given) {
		bool same = set->n_cpus == n_allowed;
		for (unsigned c = 0; same && c < set->n_cpus; c++)
			same = set->cpus[c] >= 0 && set->cpus[c] < CPU_SETSIZE &&
			       CPU_ISSET(set->cpus[c], &m);
		if (!same)
			return rtf_sched_set_diag(
				d, -EINVAL, ctx, set, "cpus",
				"edf runs global EDF over the whole root domain (%u CPUs here): "
				"the kernel requires a SCHED_DEADLINE thread's affinity to span "
				"it, so the set's cpus must be all of them; remove `cpus:` or "
				"use rm/dm/fifo",
				n_allowed);
	}
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (t->as.cpu >= 0) {
			if (t->cpu >= 0)
				return rtf_sched_task_diag(
					d, -EINVAL, ctx, set, t, "cpu",
					"edf cannot pin a SCHED_DEADLINE task to CPU %d: the "
					"kernel requires a deadline thread's affinity to span its "
					"whole root domain; remove `cpu:` (edf is global EDF) or "
					"use rm/dm/fifo for pinned tasks",
					t->cpu);
			return rtf_sched_set_diag(
				d, -EINVAL, ctx, set, "partition",
				"edf cannot partition SCHED_DEADLINE tasks onto CPUs (the kernel "
				"requires a deadline thread's affinity to span its whole root "
				"domain); remove `partition:` (edf is global EDF) or use "
				"rm/dm/fifo");
		}
	}
	int rc = rtf_edf_task_limits(set, ctx, d);
	if (rc < 0)
		return rc;
	struct rtf_dl_bandwidth bw;
	rtf_edf_bandwidth(set, &bw);
	if (!bw.unlimited && bw.asked > bw.available + 1e-9) {
		char txt[512];
		rtf_edf_bandwidth_text(&bw, txt, sizeof(txt));
		return rtf_diag_set(d, RTF_E_UNSCHED, set->path, rtf_sched_set_line(ctx, set, "scheduler"),
				    "scheduler edf: the task set %s; lower wcets, lengthen "
				    "periods, or raise /proc/sys/kernel/sched_rt_runtime_us",
				    txt);
	}
	return 0;
}

static int edf_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *d)
{
	/* an EBUSY is worded by rtf_assign_apply, with the set's bandwidth */
	return rtf_assign_apply(t, ctx, SCHED_FLAG_RESET_ON_FORK, d);
}

static int64_t edf_sim_key(const struct rtf_sim_job *job, int64_t now_ns)
{
	return job->deadline_ns;
}

const struct rtf_sched_ops rtf_sched_edf = {
	.version = RTF_SCHED_VERSION,
	.name = "edf",
	.summary = "earliest deadline first: SCHED_DEADLINE runtime=wcet, deadline, period",
	.flags = RTF_SCHED_DYNAMIC_EDF | RTF_SCHED_NEEDS_WCET | RTF_SCHED_SIM_SHIFT_INVARIANT,
	.wcet_reason = "the SCHED_DEADLINE runtime",
	.assign = edf_assign,
	.admit_ctx = edf_admit,
	.apply = edf_apply,
	.sim_key = edf_sim_key,
};
