/* gfp.c - global fixed priorities on SCHED_FIFO: rate- or deadline-monotonic
 * priorities (`gfp` = `gfp:rm`, `gfp:dm`), every task free to run on any CPU of
 * the set's cpus.
 *
 * The priorities are those of rm.c / dm.c (same band rules, same ranks); what gfp
 * adds is the name for the global variant and the refusal of anything that would
 * make it partitioned: a `cpu:` pin or `partition:` is an error naming the key (use
 * rm/dm with `partition:` for partitioned fixed priorities). apply pins each thread
 * to the set's cpus (not to one CPU), so the kernel migrates jobs between them as
 * global fixed-priority scheduling does. check: on one CPU the uniprocessor tests;
 * on several, the global tests of rtf_global.h (fp-rta-bc, fp-rta-guan, and the
 * DM density bound as gfb when the order is deadline-monotonic).
 */
#include <errno.h>
#include <stdbool.h>
#include <string.h>

#include "rtf_fixed_prio.h"

static bool gfp_by_deadline;

static int gfp_configure(const char *arg, struct rtf_diag *d)
{
	if (!arg || !strcmp(arg, "rm")) {
		gfp_by_deadline = false;
		return 0;
	}
	if (!strcmp(arg, "dm")) {
		gfp_by_deadline = true;
		return 0;
	}
	return rtf_diag_set(d, -EINVAL, NULL, 0,
			    "scheduler: 'gfp:%s': unknown priority order (known: rm, dm)", arg);
}

static int gfp_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *d)
{
	rtf_assign_clear(set);
	const char *mode = ctx && ctx->partition ? ctx->partition : set->partition;
	if (mode)
		return rtf_sched_set_diag(d, -EINVAL, ctx, set, "partition",
					  "gfp is global fixed priorities and places no task; "
					  "use rm or dm with partition: %s",
					  mode);
	for (unsigned i = 0; i < set->n_tasks; i++)
		if (set->tasks[i].cpu >= 0)
			return rtf_sched_task_diag(d, -EINVAL, ctx, set, &set->tasks[i], "cpu",
						   "gfp is global fixed priorities: no task is "
						   "pinned (use rm or dm for pinned tasks)");
	int rc = rtf_prio_assign_monotonic(set, ctx,
					   gfp_by_deadline ? RTF_ORDER_DEADLINE : RTF_ORDER_PERIOD,
					   "gfp", d);
	return rc < 0 ? rc : rtf_cpu_place(set, ctx, "gfp", d);
}

static int gfp_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *d)
{
	return rtf_assign_apply(t, ctx, 0, d);
}

const struct rtf_sched_ops rtf_sched_gfp = {
	.version = RTF_SCHED_VERSION,
	.name = "gfp",
	.summary = "global fixed priorities (gfp = gfp:rm, gfp:dm): SCHED_FIFO, no pinning",
	.flags = RTF_SCHED_FIXED_PRIORITY | RTF_SCHED_KEY_PER_TASK |
		 RTF_SCHED_SIM_SHIFT_INVARIANT,
	.configure = gfp_configure,
	.assign = gfp_assign,
	.apply = gfp_apply,
	.sim_key = rtf_sim_key_rank,
};
