/* pedf.c - partitioned EDF: every task on one CPU, EDF on each CPU.
 *
 * Placement: `cpu:` pins, then `partition: first-fit | best-fit | worst-fit` (by
 * decreasing utilization, default first-fit) for the others, each CPU's
 * utilization kept <= 1 (rtf_cpu_place); a task that fits nowhere is refused
 * naming it and the loads. check: the placement is printed per CPU and each CPU
 * gets EDF's exact uniprocessor tests (edf-utilization, qpa); the simulator runs
 * EDF on each CPU (sim_key: the absolute deadline), no job migrates.
 *
 * Real runs: every task is a SCHED_DEADLINE reservation (runtime = wcet, deadline
 * = D, period = T, as edf), and SCHED_DEADLINE accepts a thread confined to one CPU
 * only when that CPU is a root domain of its own (see edf.c). pedf therefore sets
 * RTF_SCHED_CPU_DOMAINS: the runtime makes one exclusive cpuset per CPU of the set
 * and moves each task's thread into the cpuset of its CPU before apply
 * (framework/runtime/cpuset.c); apply then only raises the thread, whose mask the
 * cpuset already narrowed. Admission (admit, before anything is created): the
 * kernel's per-task limits (as edf), then on each CPU the sum of runtime/period of
 * the tasks placed there against sched_rt_runtime_us/sched_rt_period_us, minus the
 * fair server's share on Linux >= 6.12; a refusal names the CPU, its tasks' sum and
 * the limit. A set that fits partitioned but not on one CPU is therefore admitted.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "rtf_analysis.h"
#include "rtf_fixed_prio.h"
#include "rtf_sched_os.h"

static int pedf_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		       struct rtf_diag *d)
{
	rtf_assign_clear(set);
	struct rtf_sched_ctx c = ctx ? *ctx : (struct rtf_sched_ctx){ 0 };
	if (!c.partition && !set->partition)
		c.partition = "first-fit";
	for (unsigned i = 0; i < set->n_tasks; i++) {
		struct rtf_task *t = &set->tasks[i];
		t->as.rank = -1;
		t->as.policy = SCHED_DEADLINE;
		t->as.dl_runtime_ns = t->wcet_ns;
		t->as.dl_deadline_ns = t->deadline_ns > 0 ? t->deadline_ns : t->period_ns;
		t->as.dl_period_ns = t->period_ns;
	}
	if (set->n_cpus == 0)
		return rtf_sched_set_diag(d, -EINVAL, ctx, set, "cpus",
					  "pedf partitions the set over its cpus; give cpus:");
	return rtf_cpu_place(set, &c, "pedf", d);
}

static int pedf_admit(const struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *d)
{
	int rc = rtf_edf_task_limits(set, ctx, d);
	if (rc < 0)
		return rc;
	struct rtf_dl_bandwidth bw;
	rtf_edf_bandwidth(set, &bw);
	if (bw.unlimited)
		return 0;
	double limit = bw.per_cpu - bw.reserved_per_cpu;
	for (unsigned c = 0; c < set->n_cpus; c++) {
		double u = 0;
		unsigned n = 0;
		for (unsigned i = 0; i < set->n_tasks; i++) {
			const struct rtf_task *t = &set->tasks[i];
			if (t->as.cpu != set->cpus[c] || t->as.dl_period_ns <= 0)
				continue;
			u += (double)t->as.dl_runtime_ns / (double)t->as.dl_period_ns;
			n++;
		}
		if (u > limit + 1e-9)
			return rtf_diag_set(
				d, RTF_E_UNSCHED, set->path,
				rtf_sched_set_line(ctx, set, "scheduler"),
				"scheduler pedf: the %u task(s) placed on CPU %d ask for "
				"SCHED_DEADLINE bandwidth %.3f (sum of wcet/period), the kernel "
				"admits %.3f on one CPU (sched_rt_runtime_us/sched_rt_period_us = "
				"%ld/%ld%s); lower wcets, lengthen periods, or place tasks with "
				"another partition:",
				n, set->cpus[c], u, limit, bw.rt_runtime_us, bw.rt_period_us,
				bw.reserved_per_cpu > 0 ? ", minus 0.050 held by the fair server"
							: "");
	}
	return 0;
}

static int pedf_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *d)
{
	/* the runtime moved this thread into its CPU's cpuset (RTF_SCHED_CPU_DOMAINS),
	 * so its mask is that CPU and that CPU is its root domain */
	return rtf_assign_apply(t, ctx, SCHED_FLAG_RESET_ON_FORK, d);
}

static int64_t pedf_sim_key(const struct rtf_sim_job *job, int64_t now_ns)
{
	(void)now_ns;
	return job->deadline_ns;
}

const struct rtf_sched_ops rtf_sched_pedf = {
	.version = RTF_SCHED_VERSION,
	.name = "pedf",
	.summary = "partitioned EDF: first-fit/best-fit/worst-fit placement, SCHED_DEADLINE "
		   "in one exclusive cpuset per CPU",
	.flags = RTF_SCHED_DYNAMIC_EDF | RTF_SCHED_NEEDS_WCET | RTF_SCHED_CPU_DOMAINS |
		 RTF_SCHED_SIM_SHIFT_INVARIANT,
	.wcet_reason = "tasks are placed by utilization",
	.assign = pedf_assign,
	.admit_ctx = pedf_admit,
	.apply = pedf_apply,
	.sim_key = pedf_sim_key,
};
