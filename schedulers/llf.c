/* llf.c - least laxity first, a simulation-only policy (`rtframe simulate`, `check`).
 *
 * The job with the smallest laxity d - now - remaining runs (Mok 1983). Linux has no
 * laxity-driven policy, so apply is NULL: `rtframe run` refuses llf, while
 * `simulate`, `check` and `experiment` accept it.
 *
 * Laxity changes while a job waits (RTF_SCHED_KEY_DYNAMIC), so the simulator
 * re-evaluates the keys at every event and adds events where laxities cross; ties and
 * crossings go to the earlier deadline, the modified-LLF rule of Oh & Yang (1998)
 * that keeps LLF's optimality on one processor without its thrashing (rtf_sim.h).
 *
 * Placement: `cpu:` pins, then `partition:` first-fit / worst-fit by utilization,
 * else global over the set's cpus (the shared helper of the built-in policies).
 * check: LLF is optimal on one processor, like EDF (Dertouzos 1974, Mok 1983), so
 * each partition gets EDF's exact tests (edf-utilization, qpa); no global test.
 */
#include <errno.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>

#include "rtf_analysis.h"
#include "rtf_fixed_prio.h"

static int llf_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *d)
{
	rtf_assign_clear(set);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		struct rtf_task *t = &set->tasks[i];
		t->as.rank = -1;
	}
	return rtf_cpu_place(set, ctx, "llf", d);
}

/* Laxity: how long the job may still wait and meet its deadline. */
static int64_t llf_sim_key(const struct rtf_sim_job *job, int64_t now_ns)
{
	return job->deadline_ns - now_ns - job->remaining_ns;
}

static int llf_check(const struct rtf_taskset *set, struct rtf_check_report *rep)
{
	unsigned first = rep->n_tests;
	int rc = rtf_analysis_tests(set, RTF_SCHED_DYNAMIC_EDF, RTF_ANALYSIS_PARTITIONS_ONLY, rep);
	for (unsigned i = first; i < rep->n_tests; i++) {
		struct rtf_check_test *t = &rep->tests[i];
		size_t len = strlen(t->detail);
		if (t->cpu >= 0)
			snprintf(t->detail + len, sizeof(t->detail) - len,
				 "; LLF is optimal on one CPU, as EDF is");
	}
	return rc;
}

const struct rtf_sched_ops rtf_sched_llf = {
	.version = RTF_SCHED_VERSION,
	.name = "llf",
	.summary = "least laxity first (simulation only: simulate, check, experiment)",
	.flags = RTF_SCHED_KEY_DYNAMIC | RTF_SCHED_NEEDS_WCET | RTF_SCHED_SIM_SHIFT_INVARIANT,
	.wcet_reason = "laxity is computed from it",
	.assign = llf_assign,
	.apply = NULL,
	.check = llf_check,
	.sim_key = llf_sim_key,
};
