/* rtf_sched.h - the scheduler-plugin ops table.
 *
 * In the spirit of the kernel's struct sched_class: one table per policy, one file
 * per policy (schedulers/rm.c, edf.c, ...), one line in schedulers/registry.c. The
 * runtime, the simulator and `rtframe check` call through the table and never
 * branch on a policy's name.
 *
 * Who calls what, on which thread:
 *   configure   main thread, once, with the ":ARG" of "NAME:ARG" (optional: NULL
 *               means the policy takes no argument, and one given is refused)
 *   assign      main thread, after loading, before anything runs: fills every
 *               task's struct rtf_assign (policy, priority, cpu, budgets, rank)
 *   admit(_ctx) main thread, after assign, before any task thread starts: whole-set
 *               checks against the kernel, e.g. SCHED_DEADLINE bandwidth (optional)
 *   apply       the task's own thread, after creation and before its first
 *               release ("create, then raise"); NULL marks a simulation-only policy
 *   check       `rtframe check`: schedulability tests into a report (optional)
 *   sim_key     simulator, per decision: the job with the smallest key runs
 *               (fixed priority: rank; EDF: absolute deadline) (optional: without
 *               it the policy cannot be simulated)
 *   on_release, on_complete  simulator notifications (optional)
 *
 * Tables grow append-only: each field after `version` says "since version N", and
 * RTF_SCHED_HAS(ops, f, N) reads it only when the table's version is at least N, so
 * a table built against an older header is never read past its end. Everything
 * calls ops through the rtf_sched_*() wrappers, which return RTF_E_NOTSUP for a
 * missing op (or do the documented default).
 */
#ifndef RTF_SCHED_H
#define RTF_SCHED_H

#include <stddef.h>
#include <stdint.h>

#include "rtf_error.h"
#include "rtf_taskset.h"

#define RTF_SCHED_VERSION 5u

/* flags */
#define RTF_SCHED_FIXED_PRIORITY (1u << 0) /* rank is a static priority order (RTA applies) */
#define RTF_SCHED_DYNAMIC_EDF    (1u << 1) /* earliest deadline first (QPA applies) */
#define RTF_SCHED_NEEDS_WCET     (1u << 2) /* every task must give wcet (rtf_sched_assign
					    * refuses the set before the assign op) */
#define RTF_SCHED_KEY_DYNAMIC    (1u << 3) /* sim_key changes while a job waits (LLF) */
#define RTF_SCHED_BEST_EFFORT    (1u << 4) /* SCHED_OTHER-class: not a real-time policy */
#define RTF_SCHED_CPU_DOMAINS    (1u << 5) /* a real run needs each CPU of the set as its
					    * own SCHED_DEADLINE root domain: the runtime
					    * makes one exclusive cpuset per CPU before the
					    * task threads start, moves each thread into the
					    * cpuset of its as.cpu before apply, and removes
					    * them at the end (framework/runtime/cpuset.c) */
/* Flags since version 3: read through RTF_SCHED_FLAG(ops, f, 3u), so a bit an older
 * table happened to set means nothing. */
#define RTF_SCHED_ZERO_LAXITY    (1u << 6) /* simulator: a waiting job whose laxity
					    * d - now - remaining reaches zero goes ahead of
					    * every job that has not and keeps its CPU
					    * (EDZL, Lee 1994) */
#define RTF_SCHED_SIM_PFAIR      (1u << 7) /* simulator: quantum by quantum as a Pfair
					    * schedule with PD2's priorities (Anderson &
					    * Srinivasan), schedulers/sim/sim_pfair.c;
					    * sim_key is not called */
/* Flags since version 4: read through RTF_SCHED_FLAG(ops, f, 4u). Together they say
 * whether a task's `priority:` has an effect (rtf_sched_priority_unused): a table of
 * version 4 or later without RTF_SCHED_TAKES_PRIORITY ignores it, and commands warn
 * when a set gives one; an older table says nothing, and nobody warns. */
#define RTF_SCHED_TAKES_PRIORITY (1u << 8) /* assign reads each task's `priority:`
					    * (fifo: its SCHED_FIFO priority; nice: its
					    * nice value) */
#define RTF_SCHED_ARG_REPLACES_PRIORITY (1u << 9) /* with a ":ARG" (nice:19) the
					    * argument replaces every task's
					    * `priority:` */
/* Flags since version 5: read through RTF_SCHED_FLAG(ops, f, 5u). */
#define RTF_SCHED_KEY_PER_TASK   (1u << 10) /* simulator: sim_key depends on the job's
					    * task only (not on the job, its times or
					    * now), so it is called once per task and
					    * not at every release (a static priority
					    * rank, rtf_sim_key_rank) */
#define RTF_SCHED_SIM_SHIFT_INVARIANT (1u << 11) /* simulator: releasing every job
					    * the same time later delays the whole schedule
					    * by that time (sim_key orders jobs by a static
					    * rank, an absolute deadline or a laxity, never
					    * by the clock itself), so a periodic set's
					    * schedule repeats after a hyperperiod that ends
					    * with every CPU idle (sim.c copies it) */

/* SCHED_FIFO band used when --prio-range is not given: leaves 1..9 below for
 * helpers and 90..99 above for the system's own threads (e.g. watchdogs). */
#define RTF_PRIO_MIN_DEFAULT 10
#define RTF_PRIO_MAX_DEFAULT 89

/* Command-line settings a plugin may use. */
struct rtf_sched_ctx {
	int prio_min, prio_max; /* --prio-range band for SCHED_FIFO policies (0..0: the
				 * default band RTF_PRIO_MIN_DEFAULT..RTF_PRIO_MAX_DEFAULT) */
	const char *arg;        /* "19" for "nice:19"; NULL when none */
	const char *partition;  /* "first-fit" / "best-fit" / "worst-fit" / NULL (set or CLI) */
	bool best_effort;       /* --best-effort: apply SCHED_OTHER whatever was assigned */
	/* The set being run, for apply (an unpinned task's thread is confined to the
	 * set's cpus) and for messages (edf's bandwidth). NULL: apply leaves the
	 * thread's affinity as it was created. Added after version 1's first cut;
	 * zero-initialised ctx structs keep working. */
	const struct rtf_taskset *set;
	/* Line of a key path ("tasks.NAME.wcet", "partition") in the set's file, 0 when
	 * unknown, for diagnostics; NULL when the set has no file (generated sets,
	 * unit tests). Filled by the caller that loaded the set. */
	int (*line_of)(const struct rtf_taskset *set, const char *key_path);
};

struct rtf_check_report; /* schedulers/rtf_analysis.h */

/* A job as the simulator sees it. */
struct rtf_sim_job {
	const struct rtf_task *task;
	unsigned task_index;
	int64_t k;              /* job index */
	int64_t release_ns;     /* l */
	int64_t deadline_ns;    /* d, absolute */
	int64_t exec_ns;        /* execution time drawn for this job */
	int64_t remaining_ns;   /* execution left */
	int cpu;                /* CPU it runs or last ran on; -1 never ran */
};

struct rtf_sched_ops {
	uint32_t version; /* RTF_SCHED_VERSION */
	const char *name;    /* since version 1 */
	const char *summary; /* since version 1: one line for --help */
	unsigned flags;      /* since version 1 */

	/* since version 1; NULL: the policy takes no ":ARG" */
	int (*configure)(const char *arg, struct rtf_diag *diag);
	/* since version 1; required */
	int (*assign)(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		      struct rtf_diag *diag);
	/* since version 1; a table that has admit_ctx leaves it NULL */
	int (*admit)(const struct rtf_taskset *set, struct rtf_diag *diag);
	/* since version 1 */
	int (*apply)(const struct rtf_task *task, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *diag);
	/* since version 1 */
	int (*check)(const struct rtf_taskset *set, struct rtf_check_report *rep);

	/* since version 1 */
	int64_t (*sim_key)(const struct rtf_sim_job *job, int64_t now_ns);
	/* since version 1 */
	void (*on_release)(struct rtf_sim_job *job, int64_t now_ns);
	/* since version 1 */
	void (*on_complete)(struct rtf_sim_job *job, int64_t now_ns);

	/* since version 2: why the policy needs wcet, for the RTF_SCHED_NEEDS_WCET
	 * message ("missing: NAME needs every task's wcet (WHY)"); NULL: no reason */
	const char *wcet_reason;
	/* since version 2: admit with the run's context (ctx->line_of names lines);
	 * called instead of admit when present */
	int (*admit_ctx)(const struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
			 struct rtf_diag *diag);
};

/* True when ops has the field `f`, which exists since version `since` (tables of an
 * older version are shorter and are not read past their end). */
#define RTF_SCHED_HAS(ops, f, since) ((ops)->version >= (since) && (ops)->f != NULL)

/* True when flag bit f, which exists since version `since`, is set in ops->flags. */
#define RTF_SCHED_FLAG(ops, f, since) ((ops)->version >= (since) && ((ops)->flags & (f)) != 0)

/* The configure op (NULL: a ":ARG" is refused with "policy NAME takes no argument"). */
int rtf_sched_configure(const struct rtf_sched_ops *o, const char *arg, struct rtf_diag *d);

/* The assign op, after the core's own checks (RTF_SCHED_NEEDS_WCET: every task has
 * wcet > 0, else a message naming tasks.NAME.wcet). RTF_E_NOTSUP without assign. */
int rtf_sched_assign(const struct rtf_sched_ops *o, struct rtf_taskset *set,
		     const struct rtf_sched_ctx *ctx, struct rtf_diag *d);

static inline int rtf_sched_admit(const struct rtf_sched_ops *o, const struct rtf_taskset *set,
				  const struct rtf_sched_ctx *ctx, struct rtf_diag *d)
{
	if (RTF_SCHED_HAS(o, admit_ctx, 2u))
		return o->admit_ctx(set, ctx, d);
	return RTF_SCHED_HAS(o, admit, 1u) ? o->admit(set, d) : 0; /* nothing to admit */
}

static inline int rtf_sched_apply(const struct rtf_sched_ops *o, const struct rtf_task *t,
				  const struct rtf_sched_ctx *ctx, struct rtf_diag *d)
{
	return RTF_SCHED_HAS(o, apply, 1u) ? o->apply(t, ctx, d) : RTF_E_NOTSUP;
}

static inline int rtf_sched_check(const struct rtf_sched_ops *o, const struct rtf_taskset *set,
				  struct rtf_check_report *rep)
{
	return RTF_SCHED_HAS(o, check, 1u) ? o->check(set, rep) : RTF_E_NOTSUP;
}

/* sim_key; callers check RTF_SCHED_HAS(o, sim_key, 1u) first (INT64_MAX without it). */
static inline int64_t rtf_sched_sim_key(const struct rtf_sched_ops *o,
					const struct rtf_sim_job *job, int64_t now_ns)
{
	return RTF_SCHED_HAS(o, sim_key, 1u) ? o->sim_key(job, now_ns) : INT64_MAX;
}

static inline void rtf_sched_on_release(const struct rtf_sched_ops *o, struct rtf_sim_job *job,
					int64_t now_ns)
{
	if (RTF_SCHED_HAS(o, on_release, 1u))
		o->on_release(job, now_ns);
}

static inline void rtf_sched_on_complete(const struct rtf_sched_ops *o, struct rtf_sim_job *job,
					 int64_t now_ns)
{
	if (RTF_SCHED_HAS(o, on_complete, 1u))
		o->on_complete(job, now_ns);
}

/* Why the tasks' `priority:` values have no effect under ops configured with arg
 * (the ":ARG" of the scheduler spec, NULL when none), for the warning of check, run
 * and compare: a reason in buf ("rm does not read `priority:` (rate monotonic: ...)",
 * "nice:19 gives every task its argument instead") and buf returned; NULL when the
 * policy takes them, or when its table is older than version 4 (unknown). */
const char *rtf_sched_priority_unused(const struct rtf_sched_ops *ops, const char *arg,
				      char *buf, size_t len);

/* Called by rtf_sched_prepare after the policy is resolved and before it is
 * configured: a caller's own refusal (e.g. "simulation-only"), 0 to go on. */
typedef int (*rtf_sched_vet_fn)(const struct rtf_sched_ops *ops, void *arg,
				struct rtf_diag *diag);

/* Resolve set->scheduler, vet it (vet may be NULL), configure it with its ":ARG",
 * build *ctx from base (NULL: all defaults) with arg, set, the set's partition when
 * base has none and the default band when base's is 0..0, and assign the set.
 * *ops is set as soon as the policy is resolved. 0, or <0 with diag filled. */
int rtf_sched_prepare(struct rtf_taskset *set, const struct rtf_sched_ctx *base,
		      rtf_sched_vet_fn vet, void *vet_arg, const struct rtf_sched_ops **ops,
		      struct rtf_sched_ctx *ctx, struct rtf_diag *diag);

/* Registry: built-ins first, then plugins. "NAME:ARG" is looked up by NAME. */
const struct rtf_sched_ops *rtf_sched_find(const char *spec);
const struct rtf_sched_ops *rtf_sched_at(unsigned i);
int rtf_sched_register(const struct rtf_sched_ops *ops);

/* Split "nice:19" into the ops for "nice" and the argument "19" (NULL if none).
 * Returns NULL and fills diag for an unknown name. */
const struct rtf_sched_ops *rtf_sched_resolve(const char *spec, const char **arg,
					      struct rtf_diag *diag);

#endif
