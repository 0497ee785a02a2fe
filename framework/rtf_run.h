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
#include <stdint.h>

#include "rtf_error.h"
#include "rtf_sched.h"
#include "rtf_taskset.h"

struct rtf_run_opts {
	const char *out_dir;    /* NULL: runs/<name>-<UTC time> */
	bool force;             /* replace an existing out_dir */
	bool best_effort;       /* run under SCHED_OTHER, results flagged not real-time */
	bool no_trace;          /* --no-trace */
	bool trace_external;    /* --trace-external: a user's own lttng session traces */
	bool progress;          /* progress line on stderr (when it is a terminal) */
	bool quiet;             /* no console summary */
	int64_t duration_ns;    /* 0: the set's duration */
	uint64_t seed;          /* seeds the kinds' random choices */
	struct rtf_sched_ctx sched;
};

struct rtf_run_result {
	char out_dir[PATH_MAX];
	bool interrupted;       /* SIGINT/SIGTERM stopped it early */
	bool real_time;         /* false under --best-effort */
	uint64_t jobs, misses, skipped;
	uint64_t trace_discarded; /* events LTTng reported lost */
	int failed;             /* a task's job returned an error, or a thread failed */
};

/* Returns 0 when the run completed (misses are results, not failures), <0 with diag
 * when it could not start or failed. The set must not have been assigned yet. */
int rtf_run_execute(struct rtf_taskset *set, const struct rtf_run_opts *opts,
		    struct rtf_run_result *res, struct rtf_diag *diag);

#endif
