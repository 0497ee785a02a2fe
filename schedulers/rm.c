/* rm.c - rate-monotonic scheduling (Liu & Layland 1973) on SCHED_FIFO.
 *
 * Priorities are ordered by period: the shorter the period, the higher the
 * priority; equal periods are ordered by relative deadline, then by the order the
 * tasks are declared in. The priorities are taken from the SCHED_FIFO band
 * ctx->prio_min..prio_max (default 10..89, `--prio-range`), from the top down:
 *   - when the band has at least as many levels as tasks, every task gets its own
 *     priority (rank r -> priority prio_max - r), so the kernel's order is the
 *     total order above and SCHED_FIFO never round-robins equals;
 *   - otherwise tasks with equal (period, deadline) share a level (the kernel then
 *     runs them first come, first served), and a set with more distinct pairs than
 *     levels is refused with a message naming the band: a rate-monotonic order
 *     cannot be squeezed into fewer levels without changing what is analysed.
 * as.rank = prio_max - priority (0 = most urgent) is what `rtframe check` (RTA)
 * and the simulator use. Placement: `cpu:` pins, else `partition:` (first-fit /
 * worst-fit by utilization) over the set's cpus, else unpinned over the set's cpus.
 */
#include <sched.h>

#include "rtf_fixed_prio.h"

static int rm_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *d)
{
	rtf_assign_clear(set);
	int rc = rtf_prio_assign_monotonic(set, ctx, RTF_ORDER_PERIOD, "rm", d);
	return rc < 0 ? rc : rtf_cpu_place(set, ctx, "rm", d);
}

static int rm_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		    struct rtf_diag *d)
{
	return rtf_assign_apply(t, ctx, 0, d);
}

const struct rtf_sched_ops rtf_sched_rm = {
	.version = RTF_SCHED_VERSION,
	.name = "rm",
	.summary = "rate monotonic: SCHED_FIFO priorities by period (shorter = higher)",
	.flags = RTF_SCHED_FIXED_PRIORITY | RTF_SCHED_KEY_PER_TASK |
		 RTF_SCHED_SIM_SHIFT_INVARIANT,
	.assign = rm_assign,
	.apply = rm_apply,
	.sim_key = rtf_sim_key_rank,
};
