/* rtf_summary.h - summary.json and the console summary of a run or a simulation.
 *
 * Both `rtframe run` and `rtframe simulate` describe their result the same way, so
 * every analysis reads either. Per task: jobs, misses, skipped, exec / response /
 * release-latency distributions, HRTS (Definition 1) and SRTS (Definition 2).
 */
#ifndef RTF_SUMMARY_H
#define RTF_SUMMARY_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "rtf_record.h"
#include "rtf_taskset.h"

#define RTF_SUMMARY_FILE_VERSION 1

struct rtf_summary_meta {
	const char *mode;           /* "run" or "simulate" */
	const char *scheduler;      /* as given, e.g. "nice:19" */
	int64_t duration_ns;        /* requested */
	int64_t elapsed_ns;         /* actual */
	bool interrupted;           /* stopped by SIGINT/SIGTERM */
	bool real_time;             /* false under --best-effort or for simulations */
	bool traced;
	bool trace_complete;
	uint64_t trace_discarded;
	const char *warning;        /* one line or NULL (e.g. lost trace events) */
	const uint64_t *skipped;    /* per task (n_tasks entries) or NULL */
	const char *extra_json;     /* extra top-level members, each starting ',', or NULL */
	const char *const *task_extra_json; /* per task extra members (',' first) or NULL */
};

/* summary.json: {"file_version":1, "mode", "name", "scheduler", "status":
 * "complete"|"interrupted", "real_time", "overloaded", "duration_ns", "elapsed_ns",
 * "jobs", "misses", "trace": {...}, "tasks": [{"task", "kind", "period_ns",
 * "deadline_ns", "wcet_ns", "jobs", "misses", "skipped", "exec": {min,p50,p90,p99,max,
 * mean}, "response": {...}, "latency": {...}, "hrts", "srts", ...extra}]}.
 * The records must be in the set's task order (rs->tasks[i] == set->tasks[i].name). */
int rtf_summary_write_json(FILE *out, const struct rtf_summary_meta *meta,
			   const struct rtf_taskset *set, const struct rtf_recset *rs);
/* The console table (one line per task) and the HRTS/SRTS verdicts. */
void rtf_summary_print(FILE *out, const struct rtf_summary_meta *meta,
		       const struct rtf_taskset *set, const struct rtf_recset *rs);

#endif
