/* edzl.c - earliest deadline until zero laxity, a simulation-only policy (`rtframe
 * simulate`, `check`, `experiment`).
 *
 * Global EDF, except that a job whose laxity d - now - remaining reaches zero while
 * it waits goes ahead of every job that has not (Lee 1994; Cho, Ravindran & Jensen
 * 2002): it takes an idle CPU or displaces the running job with the latest
 * deadline, and keeps its CPU until it completes. The simulator does the promotion
 * (RTF_SCHED_ZERO_LAXITY, rtf_sim.h); sim_key is the absolute deadline. Linux has no
 * such policy, so apply is NULL: `rtframe run` refuses edzl naming it, exit 2.
 *
 * Placement: `cpu:` pins, then `partition:`, else global over the set's cpus (the
 * shared helper rtf_cpu_place, as llf).
 *
 * check: EDZL schedules every set global EDF schedules (Lee 1994; Park et al. 2005,
 * "EDZL dominates EDF"), so the global EDF tests (gfb, bak, bcl, edf-rta-bc) are
 * sufficient for edzl too; their response-time bounds are global EDF's and are not
 * reported for edzl (promotions reorder jobs), only the verdicts. On one CPU a
 * waiting job reaches zero laxity behind an earlier deadline only when the set is
 * not EDF-schedulable, so a set EDF's exact tests (edf-utilization, qpa) accept runs
 * exactly as under EDF. No test here uses EDZL's own analysis (e.g. Baker, Cirinei &
 * Bertogna 2008), so a set between the EDF tests and EDZL's real limit is
 * "inconclusive": simulate it.
 */
#include <stdio.h>
#include <string.h>

#include "rtf_analysis.h"
#include "rtf_fixed_prio.h"

static int edzl_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		       struct rtf_diag *d)
{
	rtf_assign_clear(set);
	for (unsigned i = 0; i < set->n_tasks; i++)
		set->tasks[i].as.rank = -1;
	return rtf_cpu_place(set, ctx, "edzl", d);
}

static int64_t edzl_sim_key(const struct rtf_sim_job *job, int64_t now_ns)
{
	(void)now_ns;
	return job->deadline_ns;
}

/* The EDF tests ran (RTF_SCHED_DYNAMIC_EDF); say why they hold for edzl and drop
 * global EDF's response-time bounds. */
static int edzl_check(const struct rtf_taskset *set, struct rtf_check_report *rep)
{
	int global_rta = 0;
	for (unsigned i = 0; i < rep->n_tests; i++) {
		struct rtf_check_test *t = &rep->tests[i];
		size_t len = strlen(t->detail);
		if (t->cpu < 0 && !strcmp(t->name, "edf-rta-bc"))
			global_rta = 1;
		if (t->cpu < 0 && strcmp(t->name, "rta"))
			snprintf(t->detail + len, sizeof(t->detail) - len,
				 "; edzl dominates global EDF (Lee 1994)");
		else if (t->cpu >= 0)
			snprintf(t->detail + len, sizeof(t->detail) - len,
				 "; edzl is EDF on one CPU");
	}
	if (global_rta) {
		for (unsigned i = 0; i < set->n_tasks; i++)
			if (set->tasks[i].as.cpu < 0)
				rep->response_ns[i] = RTF_RESPONSE_NA;
		snprintf(rep->note, sizeof(rep->note),
			 "edzl is checked with global EDF's tests, which EDZL passes whenever "
			 "global EDF does; no EDZL-specific test is implemented, so "
			 "'inconclusive' here means: simulate it (rtframe simulate)");
	}
	return 0;
}

const struct rtf_sched_ops rtf_sched_edzl = {
	.version = RTF_SCHED_VERSION,
	.name = "edzl",
	.summary = "EDF until zero laxity (simulation only: simulate, check, experiment)",
	.flags = RTF_SCHED_DYNAMIC_EDF | RTF_SCHED_NEEDS_WCET | RTF_SCHED_ZERO_LAXITY |
		 RTF_SCHED_SIM_SHIFT_INVARIANT,
	.wcet_reason = "laxity is computed from it",
	.assign = edzl_assign,
	.apply = NULL,
	.check = edzl_check,
	.sim_key = edzl_sim_key,
};
