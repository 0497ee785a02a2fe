/* rtf_run.h - running a task set for real (the runtime's entry point).
 *
 * rtf_run_execute() runs every task of an assigned set as a periodic thread under
 * the set's scheduler plugin, writes the run directory (config.yaml, instances.csv,
 * summary.json, trace/) and returns what happened. `rtframe run`, `compare`,
 * `sweep` and the benchmarks all go through it.
 */
#ifndef RTF_RUN_H
#define RTF_RUN_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "rtf_error.h"
#include "rtf_sched.h"
#include "rtf_task.h"
#include "rtf_taskset.h"

#define RTF_RUN_CONTROL_MAX 8   /* closed loops whose control quality a result keeps */

/* The control quality one task measured (the kind's `control` op, rtf_task.h). */
struct rtf_run_control {
	char task[64];
	struct rtf_control_report r; /* r.changes is NULL: the per-change rows are in
	                              * summary.json only */
	int64_t settling_worst_ns;   /* rtf_control_worst_settling: -1 never settled */
};

struct rtf_run_opts {
	const char *out_dir;    /* NULL: runs/<name>-<UTC time> */
	bool force;             /* replace an existing out_dir */
	bool best_effort;       /* run under SCHED_OTHER, results flagged not real-time */
	bool no_trace;          /* --no-trace */
	bool trace_external;    /* --trace-external: a user's own lttng session traces */
	int kernel_trace;       /* --kernel-trace: enum rtf_ktrace_mode (0 auto) */
	bool progress;          /* progress on stderr: a live line when it is a terminal,
	                         * else one final line (rtframe run asks only on a
	                         * terminal; compare and sweep always, per variant) */
	const char *progress_label; /* the line's first word; NULL: the set's name */
	bool quiet;             /* no console summary */
	int64_t duration_ns;    /* 0: the set's duration */
	uint64_t seed;          /* seeds the kinds' random choices */
	struct rtf_sched_ctx sched;
	unsigned max_tasks;     /* --max-tasks: the task limit; 0 = RTF_RUN_MAX_TASKS */
};

struct rtf_run_result {
	char out_dir[PATH_MAX];
	bool interrupted;       /* SIGINT/SIGTERM stopped it early */
	bool real_time;         /* false under --best-effort */
	uint64_t jobs, misses, skipped;
	uint64_t trace_discarded; /* events LTTng reported lost */
	bool kernel_traced;     /* kernel/trace.dat was written */
	uint64_t kernel_lost;   /* kernel events lost */
	struct rtf_run_control control[RTF_RUN_CONTROL_MAX]; /* summary.json "control" */
	unsigned n_control;
	int failed;             /* the run failed (exit 1): could not start (no privilege,
	                         * SCHED_DEADLINE admission, tracing), a job returned an
	                         * error, the watchdog caught a runaway job, or the output
	                         * could not be written. 0 with an error return: bad input
	                         * or usage (exit 2). */
};

/* Returns 0 when the run completed (misses are results, not failures) or was
 * interrupted (res->interrupted; the run directory is valid and marked so), <0 with
 * diag when it could not start or failed (res->failed says which kind, see above).
 * The set must not have been assigned yet; opts->duration_ns > 0 replaces its
 * duration (and config.yaml records it). */
int rtf_run_execute(struct rtf_taskset *set, const struct rtf_run_opts *opts,
		    struct rtf_run_result *res, struct rtf_diag *diag);

/* ---- limits (limits.c) ----
 * A run takes at most RTF_RUN_MAX_TASKS tasks unless opts->max_tasks raises it: each
 * task is a thread with a locked stack and a record buffer, and start-up work grows
 * with their number. More is bad input ("FILE:LINE: tasks: N tasks, more than ...").
 * Before anything starts, the memory the run will lock is estimated and compared
 * with what this process may lock: with CAP_IPC_LOCK (root) or an unlimited
 * RLIMIT_MEMLOCK, the memory available (MemAvailable of /proc/meminfo); else, unless
 * --best-effort (which runs without the lock when it fails), RLIMIT_MEMLOCK, against
 * which mlockall also counts the program's own mappings (VmSize; when those alone
 * exceed it, mlockall's own refusal follows instead). Above it the run is refused
 * (exit 1) with both numbers; `rtframe check` prints the
 * estimate and the same refusal as a warning. */
#define RTF_RUN_MAX_TASKS 1024u

struct rtf_run_memory {
	uint64_t records;       /* record buffers (duration / period + 2 per task) and the
	                         * copy the results are collected into */
	uint64_t stacks;        /* the touched (so locked) part of every task thread's stack */
	uint64_t trace_per_cpu; /* LTTng ring buffers per CPU (0 untraced or without LTTng) */
	unsigned trace_cpus;    /* CPUs LTTng makes buffers for (the possible CPUs) */
	uint64_t total;         /* records + stacks + trace_per_cpu * trace_cpus */
};
/* The estimate for set as given (its duration: duration_ns > 0 replaces it). The
 * kinds' own buffers (a load's memory:) come on top; the kinds bound them. */
void rtf_run_memory_estimate(const struct rtf_taskset *set, int64_t duration_ns, bool traced,
			     struct rtf_run_memory *m);
/* "records 13 KiB, task stacks 68 KiB, LTTng buffers 1024 KiB per CPU" (the last
 * part only when traced), for check's output. */
void rtf_run_memory_describe(const struct rtf_run_memory *m, char *buf, size_t len);
/* What the run may lock here (see above), and its name ("MemAvailable" or
 * "RLIMIT_MEMLOCK (ulimit -l)"); UINT64_MAX when there is no limit to apply. */
uint64_t rtf_run_memory_limit(bool best_effort, const char **what);
/* After the scheduler's assign: what the run refuses in the assigned set, with diag
 * FILE:LINE (RTF_E_CONFIG): a ceiling protocol without SCHED_FIFO/RR threads
 * (rtf_locks_vet), a release_lead under SCHED_DEADLINE. 0 when it runs. */
int rtf_run_vet(const struct rtf_taskset *set, bool best_effort, struct rtf_diag *diag);
/* The task limit (max_tasks 0: the default): 0, or -E2BIG with diag FILE:LINE. */
int rtf_run_check_tasks(const struct rtf_taskset *set, unsigned max_tasks, struct rtf_diag *diag);
/* The memory check: 0, or -ENOMEM with diag naming the estimate and the limit. */
int rtf_run_check_memory(const struct rtf_taskset *set, int64_t duration_ns, bool traced,
			 bool best_effort, struct rtf_diag *diag);

/* "SCHED_FIFO", "SCHED_DEADLINE", ... for a Linux policy number ("unknown" else). */
const char *rtf_sched_policy_name(int policy);

#endif
