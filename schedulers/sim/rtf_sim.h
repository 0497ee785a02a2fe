/* rtf_sim.h - the discrete-event simulator of assigned task sets.
 *
 * A preemptive, event-driven (no time quantum) simulation of a periodic task set on
 * its CPUs, driven by the set's scheduler plugin through its simulator hooks
 * (rtf_sched.h): at each decision the ready job with the smallest (sim_key, then
 * release time - or deadline for dynamic keys -, then task index) runs.
 *
 * Placement follows the plugin's assignment: a task with as.cpu = c runs only on c
 * (partitioned); a task with as.cpu = -1 may run on any CPU of set->cpus (global);
 * both may be mixed. With one CPU everything is uniprocessor. At every event the
 * engine repeats until stable: each CPU takes the best job pinned to it if that is
 * better than what it runs; the best waiting global job takes an idle CPU (its last
 * one when idle, to avoid migrations) or displaces the worst running job it beats.
 * Equal keys never preempt.
 *
 * Jobs follow the runtime's semantics (framework/runtime/run_thread.c; one thread per task):
 * job k arrives at offset + k T and only arrivals before the duration belong to the
 * run; a task's jobs run in order (a late job delays the next). When a job ends,
 * the next pending one is dropped instead of started if, with on_overrun: skip, its
 * whole period has elapsed (l + T <= now), or if releases have ended and its
 * deadline has passed (l + D <= now) - counted as skipped (and the latter as
 * dropped); others run, however late. So an overloaded simulation, like a run, ends
 * within about a period of its duration.
 *
 * Dynamic keys (RTF_SCHED_KEY_DYNAMIC, e.g. llf's laxity d - now - remaining): keys
 * are re-evaluated at every event, and the engine adds an event where a waiting
 * job's key reaches a running job's, assuming the key of a waiting job falls by 1 per
 * ns and a running job's stays constant (true of laxity). Such a crossing preempts
 * only in favour of the earlier deadline (the rule of modified LLF, Oh & Yang 1998),
 * which removes LLF's thrashing between jobs of equal laxity.
 *
 * Zero laxity (RTF_SCHED_ZERO_LAXITY, edzl): keys stay static, but a waiting job whose
 * laxity d - now - remaining reaches zero (the engine adds that instant as an event) is
 * promoted above every unpromoted job until it completes; it then takes an idle CPU
 * or displaces the running job with the largest key. Promoted jobs never displace
 * each other; a CPU that frees up goes to the earliest deadline among them. A running job's laxity does not change, so only waiting jobs get promoted.
 *
 * Repetition: under a scheduler whose schedule only shifts when every release does
 * (RTF_SCHED_SIM_SHIFT_INVARIANT), with execution times that do not vary
 * (--etm wcet), no scheduler hooks, no stop option and no horizon, and every offset
 * smaller than its period, the state at a multiple B of the hyperperiod H (the least
 * common multiple of the periods) at which every CPU is idle and no job is pending
 * is the state at 0 shifted by B: the schedule of [0, B) repeats on [B, 2B), ...
 * (Leung & Merrill 1980). The engine then copies [0, B)'s records and counts, shifted,
 * for every whole B before the duration, and simulates only what is left (the end of
 * the run, where releases stop). The records and counts are those of simulating
 * every instant (tests compare both); opts.no_repeat simulates every instant.
 *
 * Pfair (RTF_SCHED_SIM_PFAIR, pd2) is simulated quantum by quantum instead, by
 * sim_pfair.c (see there). Neither rule exists in the body simulator (sim_locks.c),
 * so a set that needs it (rtf_sim_needs_phases) is refused under such a policy.
 *
 * Guarantees: deterministic - the same set, options and seed give the same result
 * on any machine and thread count (execution times come from a per-task
 * splitmix64 stream seeded by (seed, task name)); no allocation per event or job
 * (memory is sized when a run starts; room for the records of every release is
 * reserved up front, except with a stop condition, where it starts small and
 * doubles when full); an engine
 * (struct rtf_sim) is used by one thread at a time, and any number of engines may
 * run in parallel.
 */
#ifndef RTF_SIM_H
#define RTF_SIM_H

#include <stdbool.h>
#include <stdint.h>

#include "rtf_error.h"
#include "rtf_record.h"
#include "rtf_sched.h"
#include "rtf_taskset.h"

/* Execution-time models. */
enum rtf_etm_kind {
	RTF_ETM_WCET = 0,       /* every job takes its task's wcet (default) */
	RTF_ETM_UNIFORM = 1,    /* uniform integer ns in [bcet, wcet], seeded */
	RTF_ETM_TRACE = 2,      /* resampled (uniformly, with replacement) from the
	                         * measured exec_ns of the same task in a real run */
};

/* Parse "wcet", "uniform" or "trace:RUN" (*trace_path points into spec). */
int rtf_etm_parse(const char *spec, enum rtf_etm_kind *kind, const char **trace_path,
		  struct rtf_diag *diag);
const char *rtf_etm_name(enum rtf_etm_kind kind);

/* Critical sections of a simulation (the rows of critical.csv): grown as needed;
 * the caller frees rec. Times in ns since t = 0; release_ns -1: still held. */
struct rtf_sim_crit_rec {
	uint32_t task, res;
	int64_t job, request_ns, acquire_ns, release_ns;
};
struct rtf_sim_crit {
	struct rtf_sim_crit_rec *rec;
	size_t n, cap;
};

struct rtf_sim_opts {
	int64_t duration_ns;    /* releases with arrival < duration; 0: the set's duration */
	int64_t horizon_ns;     /* > 0: stop at this time even with work left */
	uint64_t seed;
	enum rtf_etm_kind etm;
	const struct rtf_recset *trace; /* RTF_ETM_TRACE: records matched by task name */
	bool stop_at_first_miss; /* stop when a job misses (ends after, or is still
	                          * running at, its deadline) */
	bool stop_at_idle;      /* stop the first time all CPUs are idle with nothing
	                         * pending after work began (synchronous busy period) */
	struct rtf_sim_crit *crit; /* NULL, or receives the critical sections (a set with
	                            * bodies, simulated by sim_locks.c) */
	bool records_by_task;   /* records in set order of tasks, then job (the order of a
	                         * run's instances.csv) instead of completion order; the
	                         * same records. Honoured by the event engine when no stop_at
	                         * option is set; check the order before relying on it */
	bool compact;           /* with records_by_task honoured: the records go to
	                         * rs->jrec (struct rtf_jobrec, 20 bytes, with rs->jtask)
	                         * instead of rs->rec (104); the same values. Should a
	                         * value not fit one (a response of 2^32 ns or more,
	                         * say), all go to rs->rec. Else ignored (rs->jrec stays
	                         * NULL) */
	bool no_repeat;         /* simulate every instant, even where the schedule is
	                         * known to repeat (see "Repetition" above) */
};

struct rtf_sim_task_stats {
	uint64_t jobs;          /* completed */
	uint64_t misses;        /* completed late, or unfinished past the deadline at a stop */
	uint64_t skipped;       /* releases that never ran (on_overrun: skip, or dropped) */
	uint64_t dropped;       /* of those, dropped after the end (deadline passed) */
	uint64_t preemptions;   /* a running job taken off its CPU before completion */
	uint64_t migrations;    /* a job resumed on another CPU than it last ran on */
	int64_t max_response_ns; /* worst f - l of completed jobs; -1 when none */
};

struct rtf_sim_result {
	uint64_t jobs, misses, skipped, dropped, preemptions, migrations;
	uint64_t events;        /* event instants processed */
	int64_t end_ns;         /* simulated time when it ended */
	bool truncated;         /* the horizon stopped it with work left */
	bool stopped_at_miss;
	bool records_by_task;   /* the records are in records_by_task order, with record
	                         * task i the set's task i (the option was honoured) */
	int64_t first_miss_ns;  /* deadline of the first miss, -1 when none */
	int64_t repeat_ns;      /* the schedule of [0, repeat_ns) was copied repeat_copies
	                         * times instead of simulated (0, 0: not) */
	uint64_t repeat_copies;
	unsigned n_tasks;
	const struct rtf_sim_task_stats *task; /* per task of the set; owned by the engine,
	                                        * valid until its next run or destroy */
};

struct rtf_sim;

/* A reusable engine; NULL when out of memory. */
struct rtf_sim *rtf_sim_create(void);
void rtf_sim_destroy(struct rtf_sim *sim);

/* Simulate an assigned set under ops (ops->sim_key is required). rs (NULL: count
 * only) must be freshly initialised; it receives the set's task names in set order
 * and one record per completed job in completion order (see records_by_task), with
 * times in ns since
 * t = 0 and cpu = the CPU id the job ended on. Returns 0, or <0 with diag for bad
 * input (no sim_key, missing wcet/bcet, a task absent from the trace, ...). */
int rtf_sim_exec(struct rtf_sim *sim, const struct rtf_taskset *set,
		 const struct rtf_sched_ops *ops, const struct rtf_sim_opts *opts,
		 struct rtf_recset *rs, struct rtf_sim_result *res, struct rtf_diag *diag);

/* Whether set needs the body simulator (sim_locks.c): a body with more than compute
 * and step phases, or a sporadic task. rtf_sim_exec then runs it there (one CPU or
 * partitioned CPUs, static keys, --etm wcet; see sim_locks.c for the protocols: none,
 * PIP, ICPP, SRP under edf, and the rule for resources shared across CPUs). */
bool rtf_sim_needs_phases(const struct rtf_taskset *set);
int rtf__sim_phased_exec(const struct rtf_taskset *set, const struct rtf_sched_ops *ops,
			 const struct rtf_sim_opts *o, int64_t dur, struct rtf_sim_task_stats *st,
			 struct rtf_recset *rs, struct rtf_sim_result *res, struct rtf_diag *diag);

/* The Pfair engine (sim_pfair.c) for a policy flagged RTF_SCHED_SIM_PFAIR: quanta of
 * the gcd of the wcets, periods and offsets, PD2 priorities, implicit deadlines,
 * --etm wcet or uniform. rtf_sim_exec runs it for such a policy. */
int rtf__sim_pfair_exec(const struct rtf_taskset *set, const struct rtf_sim_opts *o,
			int64_t dur, struct rtf_sim_task_stats *st, struct rtf_recset *rs,
			struct rtf_sim_result *res, struct rtf_diag *diag);
/* Subtask i (1-based) of a task of weight e/p quanta: window [*r, *d) in quanta since
 * its offset, b-bit *b and PD2 group deadline *gd (0 for a light task, INT64_MAX for
 * weight 1); b and gd may be NULL. */
void rtf__pfair_window(int64_t e, int64_t p, int64_t i, int64_t *r, int64_t *d, int *b,
		       int64_t *gd);

/* The splitmix64 generator the simulator and taskgen use (Steele et al. 2014). */
static inline uint64_t rtf_splitmix64(uint64_t *state)
{
	uint64_t z = (*state += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

/* Uniform double in [0, 1) with 53 random bits. */
static inline double rtf_rand_unit(uint64_t *state)
{
	return (double)(rtf_splitmix64(state) >> 11) * 0x1.0p-53;
}

#endif
