/* fifo.c - explicit SCHED_FIFO priorities, as written in each task's `priority:`.
 *
 * Every task must give `priority` in 1..99 (the kernel's SCHED_FIFO range; higher
 * runs first). Explicit priorities are the user's choice, so the --prio-range band
 * of rm/dm does not restrict them. as.rank is the dense rank of the priority (0 =
 * the highest priority in the set; equal priorities share a rank, and the kernel
 * runs equals first come, first served). Placement as for rm: pins, partition,
 * or unpinned over the set's cpus.
 */
#include <errno.h>
#include <sched.h>

#include "rtf_fixed_prio.h"

static int fifo_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		       struct rtf_diag *d)
{
	rtf_assign_clear(set);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		struct rtf_task *t = &set->tasks[i];
		if (!t->has_priority)
			return rtf_sched_task_diag(d, -EINVAL, ctx, set, t, "priority",
						   "missing: the fifo policy needs an explicit "
						   "SCHED_FIFO priority 1..99 for every task");
		if (t->priority < 1 || t->priority > 99)
			return rtf_sched_task_diag(d, -ERANGE, ctx, set, t, "priority",
						   "%d is outside SCHED_FIFO's range 1..99",
						   t->priority);
		t->as.policy = SCHED_FIFO;
		t->as.priority = t->priority;
	}
	rtf_prio_rank_explicit(set);
	return rtf_cpu_place(set, ctx, "fifo", d);
}

static int fifo_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *d)
{
	return rtf_assign_apply(t, ctx, 0, d);
}

const struct rtf_sched_ops rtf_sched_fifo = {
	.version = RTF_SCHED_VERSION,
	.name = "fifo",
	.summary = "SCHED_FIFO with each task's explicit `priority:` (1..99)",
	.flags = RTF_SCHED_FIXED_PRIORITY | RTF_SCHED_TAKES_PRIORITY | RTF_SCHED_KEY_PER_TASK |
		 RTF_SCHED_SIM_SHIFT_INVARIANT,
	.assign = fifo_assign,
	.apply = fifo_apply,
	.sim_key = rtf_sim_key_rank,
};
