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
#include "rtf_rundir.h"
#include "rtf_task.h"
#include "rtf_taskset.h"

struct rtf_sched_ops;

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
	/* added by the runtime (older callers leave them zero): */
	bool failed;                /* status "failed" (watchdog, a job's error, a write error) */
	const char *error;          /* one line saying why, or NULL */
	const uint64_t *dropped;    /* per task: releases still pending at the run's end whose
	                             * deadline had passed (counted in skipped too), or NULL */
	/* per task, for a result without records (simulate --no-records), or NULL: jobs
	 * that ran and of them the late ones; distributions and srts are then null */
	const uint64_t *jobs_counted, *late_counted;
	const bool *runaway;        /* per task: its last job never ended (the watchdog
	                             * abandoned it): one more job, and a miss; or NULL */
	bool unschedulable;         /* the schedulability analysis of the assigned set
	                             * says "no" (rtf_analysis_run) */
	const char *recovered;      /* rebuilt by rtframe recover from what a killed run
	                             * left: status "killed", "recovered": true and this
	                             * as "recovered_reason"; NULL for a run's own summary */
};

/* summary.json: {"file_version":1, "mode", "name", "scheduler", "status":
 * "complete"|"interrupted"|"failed"|"killed", "error" (failed only), "recovered" and
 * "recovered_reason" (killed only: rtframe recover rebuilt it), "real_time", "overloaded",
 * "utilization", "utilization_measured", "n_cpus", "duration_ns", "elapsed_ns", "jobs", "misses", "skipped",
 * "warning", "trace": {"traced", "complete", "discarded"}, "tasks": [{"task", "kind",
 * "period_ns", "deadline_ns", "wcet_ns", "offset_ns", "cpu", "utilization",
 * "utilization_measured", "jobs",
 * "misses", "late", "skipped", "dropped_at_end", "exec": {min,p50,p90,p99,max,mean},
 * "response": {...}, "latency": {...}, "hrts", "srts", ...extra}]}.
 *   jobs     = jobs that ran (the rows of instances.csv)
 *   late     = jobs that ran and ended after their deadline (end_ns > deadline_ns)
 *   skipped  = releases that never ran (each a miss; see rtframe run --help)
 *   misses   = late + skipped
 *   hrts     = Definition 1: misses == 0 (null when the task had no release)
 *   srts     = Definition 2: mean exec < relative deadline (null without jobs)
 *   utilization = wcet/period (the measured one for a task without wcet);
 *   utilization_measured = mean exec / period
 *   jobs     = jobs that ran, a runaway job (one that never ended) included
 *   overloaded = the declared or the measured total utilization exceeds the number of
 *              CPUs the set uses, or one task's exceeds 1 (it runs on one CPU at a
 *              time), or the schedulability analysis says unschedulable;
 *              misses alone do not make a set overloaded
 * Distributions are null for a task without jobs.
 * The records must be in the set's task order (rs->tasks[i] == set->tasks[i].name). */
int rtf_summary_write_json(FILE *out, const struct rtf_summary_meta *meta,
			   const struct rtf_taskset *set, const struct rtf_recset *rs);
/* True when the schedulability analysis of the assigned set under ops (as
 * `rtframe check` makes it) concludes "no"; false for "yes", "unknown" or when it
 * cannot be made (out of memory). For rtf_summary_meta.unschedulable. */
bool rtf_summary_unschedulable(const struct rtf_taskset *assigned,
			       const struct rtf_sched_ops *ops);
/* The console table (one line per task) and the HRTS/SRTS verdicts. */
void rtf_summary_print(FILE *out, const struct rtf_summary_meta *meta,
		       const struct rtf_taskset *set, const struct rtf_recset *rs);

/* One distribution as summary.json writes it: `,"KEY":{"min","p50","p90","p99","max"
 * (ns, integers),"mean"}`, or `,"KEY":null` when has is false (no samples). */
void rtf_summary_dist_json(FILE *out, const char *key, const struct rtf_dist *d, bool has);
/* The console's "p50/p99/max" of a distribution (human durations), "-" when has is
 * false. */
void rtf_summary_dist_triple(char *buf, size_t len, const struct rtf_dist *d, bool has);

/* Cause-effect chains (summary_chains.c, tcc/rtf_chains.h); each does nothing for a
 * set without chains. summary.json "chains": {NAME: {"tasks", "deadline_ns" (null
 * when none), "instances", "reactions", "misses" (instances whose data age exceeds
 * the deadline; null without one), "age": {min,p50,p90,p99,max,mean} | null,
 * "reaction": {...} | null}} (rtf_summary_write_json calls it), the console lines
 * (rtf_summary_print calls it), and chains.csv in the run directory. */
int rtf_summary_chains_json(FILE *out, const struct rtf_taskset *set,
			    const struct rtf_recset *rs);
void rtf_summary_chains_print(FILE *out, const struct rtf_taskset *set,
			      const struct rtf_recset *rs);
int rtf_chains_write_rundir(struct rtf_rundir *rd, const struct rtf_taskset *set,
			    const struct rtf_recset *rs, struct rtf_diag *diag);

/* Closed-loop control quality (summary_control.c; the measures: struct
 * rtf_control_report in rtf_task.h), one report per task that measured one, names[i]
 * its task. summary.json "control": {TASK: {"steps", "duration_s", "band_m",
 * "iae": {"position", "yaw"}, "ise": {...}, "max": {...}, "final": {...},
 * "max_altitude",
 * "settling_max_s" (the worst settling time; null when a change never settled),
 * "changes": [{"at_s", "cause": "start"|"setpoint"|"disturbance"|
 * "setpoint+disturbance", "samples", "max_position", "settling_s" | null}]}};
 * nothing for n = 0. The console: one line per task. */
void rtf_summary_control_json(FILE *out, const char *const *names,
			      const struct rtf_control_report *r, unsigned n);
void rtf_summary_control_print(FILE *out, const char *const *names,
			       const struct rtf_control_report *r, unsigned n);
/* The largest settling time over the changes that had samples; -1 when one of them
 * never settled. */
int64_t rtf_control_worst_settling(const struct rtf_control_report *r);
#endif
