/* dm.c - deadline-monotonic scheduling (Leung & Whitehead 1982) on SCHED_FIFO.
 *
 * As rm.c, ordered by relative deadline instead of period: the shorter the
 * deadline, the higher the priority; equal deadlines are ordered by period, then by
 * declaration order. Same band rules (ctx->prio_min..prio_max, default 10..89;
 * distinct priorities when the band has a level per task, shared levels for equal
 * (deadline, period) pairs otherwise, refused when even that does not fit), same
 * rank (0 = most urgent) and the same CPU placement. For implicit deadlines
 * (D = T) dm and rm give the same order.
 */
#include <sched.h>

#include "rtf_fixed_prio.h"

static int dm_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *d)
{
	rtf_assign_clear(set);
	int rc = rtf_prio_assign_monotonic(set, ctx, RTF_ORDER_DEADLINE, "dm", d);
	return rc < 0 ? rc : rtf_cpu_place(set, ctx, "dm", d);
}

static int dm_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		    struct rtf_diag *d)
{
	return rtf_assign_apply(t, ctx, 0, d);
}

const struct rtf_sched_ops rtf_sched_dm = {
	.version = RTF_SCHED_VERSION,
	.name = "dm",
	.summary = "deadline monotonic: SCHED_FIFO priorities by relative deadline",
	.flags = RTF_SCHED_FIXED_PRIORITY | RTF_SCHED_KEY_PER_TASK |
		 RTF_SCHED_SIM_SHIFT_INVARIANT,
	.assign = dm_assign,
	.apply = dm_apply,
	.sim_key = rtf_sim_key_rank,
};
