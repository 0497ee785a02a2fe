/* rtf_taskset.h - the task set model: what a YAML file describes, once resolved.
 *
 * The loader (config.c) turns a YAML file into a struct rtf_taskset whose times are
 * int64 ns and whose references (kind, scheduler) are resolved to ops tables. After
 * loading, a scheduler plugin's assign op fills each task's struct rtf_assign; from
 * then on the set is read-only for everybody (runtime, simulator, analysis).
 *
 * Scheduler plugins and task kinds see the set only through this header.
 */
#ifndef RTF_TASKSET_H
#define RTF_TASKSET_H

#include <stdbool.h>
#include <stdint.h>

struct rtf_task_kind;

/* Locking protocol of a shared resource (`resources: - {name, protocol}`). */
enum rtf_lock_protocol {
	RTF_LOCK_INHERIT = 0, /* priority inheritance (PTHREAD_PRIO_INHERIT; PIP) */
	RTF_LOCK_NONE = 1,    /* plain mutex (PTHREAD_PRIO_NONE): unbounded inversion */
	RTF_LOCK_CEILING = 2, /* immediate priority ceiling (PTHREAD_PRIO_PROTECT; ICPP),
	                       * SRP under EDF in the simulator and the analysis */
};

struct rtf_resource {
	char *name;
	enum rtf_lock_protocol protocol;
	int line;             /* line of its entry in the YAML file */
};

/* One step of a task body, flattened: a `critical` phase becomes LOCK, its body (or
 * its compute), UNLOCK, so nesting is the order of LOCK/UNLOCK pairs, properly
 * nested (the loader guarantees every LOCK has its UNLOCK later in the same list). */
enum rtf_op_type {
	RTF_OP_COMPUTE = 0,   /* ns of CPU time (thread CPU clock) */
	RTF_OP_SUSPEND = 1,   /* ns of self-suspension (sleep), not CPU time */
	RTF_OP_LOCK = 2,      /* acquire resources[res] */
	RTF_OP_UNLOCK = 3,    /* release resources[res] */
	RTF_OP_STEP = 4,      /* the kind's own job (`step:` of a quadrotor or controller
	                       * body, at most one per body); ns is its share of the
	                       * budget, wcet minus the body's compute phases, which the
	                       * simulator and the analysis count as CPU time */
};

struct rtf_op {
	enum rtf_op_type type;
	unsigned res;         /* LOCK/UNLOCK: index in set->resources */
	int64_t ns;           /* COMPUTE/SUSPEND/STEP */
	int line;             /* line of the phase in the YAML file */
};

enum rtf_arrival {
	RTF_ARRIVAL_PERIODIC = 0, /* l_k = offset + k T */
	RTF_ARRIVAL_SPORADIC = 1, /* l_{k+1} = l_k + gap, gap drawn in [T, sporadic_max] */
};

enum rtf_overrun {
	RTF_OVERRUN_CONTINUE = 0, /* late job runs; next release follows at once if due */
	RTF_OVERRUN_SKIP = 1,     /* releases that passed are dropped, each counted a miss */
};

/* OS scheduling attributes chosen for one task by the scheduler plugin's assign op. */
struct rtf_assign {
	int policy;             /* Linux policy: SCHED_OTHER, SCHED_FIFO, SCHED_DEADLINE, ... */
	int priority;           /* sched_priority (SCHED_FIFO/RR), else 0 */
	int nice;               /* nice value (SCHED_OTHER/BATCH/IDLE) */
	int cpu;                /* CPU the thread is pinned to; -1: the set's cpus, unpinned */
	int64_t dl_runtime_ns;  /* SCHED_DEADLINE parameters; 0 otherwise */
	int64_t dl_deadline_ns;
	int64_t dl_period_ns;
	int rank;               /* fixed-priority order used by analysis and simulator:
	                         * 0 = most urgent; -1 for dynamic-priority policies */
};

/* release_lead: auto (the largest of the last RTF_LEAD_WINDOW wake-up delays of the
 * task's thread, at most T / RTF_LEAD_AUTO_CAP_DIV) */
#define RTF_LEAD_AUTO (-1)
#define RTF_LEAD_WINDOW 64
#define RTF_LEAD_AUTO_CAP_DIV 4

struct rtf_task {
	char *name;
	const struct rtf_task_kind *kind;
	int64_t period_ns;      /* T */
	int64_t deadline_ns;    /* D, relative; = period when not given */
	int64_t wcet_ns;        /* C, budget; 0 when not given */
	int64_t bcet_ns;        /* best case (simulator's uniform model); 0 when not given */
	int64_t offset_ns;      /* first arrival relative to the run's t0 */
	int64_t jitter_ns;      /* release jitter J (analysis only) */
	int64_t blocking_ns;    /* blocking term B (analysis only) */
	int64_t release_lead_ns; /* run only, 0 off: the thread wakes this long before l
	                          * and spins to l (run_thread.c); < T, fixed priority;
	                          * RTF_LEAD_AUTO: adapted to the measured wake-ups */
	int priority;           /* `priority:` as written (fifo: sched_priority, nice: nice) */
	bool has_priority;
	int cpu;                /* `cpu:` pin, -1 when not given */
	enum rtf_overrun on_overrun;
	const void *block;      /* the kind's parsed YAML block (kind->block_schema), or NULL */
	int line;               /* line of this task's entry in the YAML file */
	struct rtf_assign as;   /* filled by the scheduler plugin's assign op */
	/* `body:` phases, flattened (NULL, 0: one compute phase of the kind's own work) */
	struct rtf_op *body;
	unsigned n_body;
	bool wcet_from_body;    /* wcet was not given: it is the sum of the compute phases */
	                        /* (a body with a step needs wcet: see RTF_OP_STEP) */
	enum rtf_arrival arrival;
	int64_t sporadic_max_ns; /* sporadic: the longest inter-arrival time (>= period) */
};

/* A cause-effect chain (`chains:`): tasks[0] -> tasks[1] -> ... by implicit
 * communication (a job reads the latest sample of its predecessor at its start and
 * writes its own at its end). Task indices into rtf_taskset.tasks; no task follows
 * itself, at least two tasks. */
struct rtf_chain {
	char *name;
	unsigned *tasks;
	unsigned n_tasks;
	int64_t deadline_ns;    /* end-to-end deadline on the data age; 0 when not given */
	int line;               /* line of the chain's entry in the YAML file */
};

struct rtf_taskset {
	char *name;
	char *path;             /* the file it came from (for diagnostics) */
	int64_t duration_ns;
	char *scheduler;        /* as written, possibly with an argument: "rm", "nice:19" */
	int *cpus;              /* `cpus:`; when not given, the loader fills CPU 0..n-1 online */
	unsigned n_cpus;
	bool cpus_given;
	char *partition;        /* "first-fit", "best-fit", "worst-fit" or NULL */
	struct rtf_task *tasks;
	unsigned n_tasks;
	void *priv;             /* loader-private (the YAML document, key lines) */
	struct rtf_resource *resources; /* `resources:`, referenced by index from bodies */
	unsigned n_resources;
	struct rtf_chain *chains; /* `chains:`, in file order; NULL when none */
	unsigned n_chains;
};

/* Utilization C/T of a task (0 when no wcet), and of the whole set. */
static inline double rtf_task_util(const struct rtf_task *t)
{
	return t->period_ns > 0 ? (double)t->wcet_ns / (double)t->period_ns : 0.0;
}

static inline double rtf_taskset_util(const struct rtf_taskset *s)
{
	double u = 0;
	for (unsigned i = 0; i < s->n_tasks; i++)
		u += rtf_task_util(&s->tasks[i]);
	return u;
}

#endif
