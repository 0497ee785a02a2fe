/* rtf_simrun.h - one simulation written as a run directory (framework/simrun.c).
 *
 * What `rtframe simulate` and `rtframe compare --simulate` share: resolve,
 * configure and assign the set's scheduler; run the discrete-event simulator
 * (schedulers/rtf_sim.h) with its records kept; and write the run directory a real
 * run writes - config.yaml (the resolved set), instances.csv (ordered by task as
 * declared, then job), summary.json (mode "simulate", real_time false, per task
 * "preemptions" and "migrations", top-level "simulation": etm, seed, events,
 * preemptions, migrations, wall_s) - through rtf_rundir.h (each file complete or
 * absent). With no_records, no record is kept and no instances.csv written: the
 * summary has the per-task counts, its distributions are null. Private to the
 * command line.
 */
#ifndef RTF_SIMRUN_H
#define RTF_SIMRUN_H

#include <stdint.h>

#include "rtf_error.h"
#include "rtf_record.h"
#include "rtf_rundir.h"
#include "rtf_sched.h"
#include "rtf_sim.h"
#include "rtf_summary.h"
#include "rtf_taskset.h"

struct rtf_simrun {
	struct rtf_recset rs;          /* every completed job, in instances.csv order;
	                                * compact (rs.jrec and rs.jtask, rs.rec unused) when
	                                * the set has no chains, the event engine ran it and
	                                * every value fit a compact record */
	struct rtf_sim_result res;     /* totals; res.task per task, valid until free */
	double wall_s;                 /* wall-clock seconds the simulation took */
	bool no_records;               /* set before exec: keep no records (summary only,
	                                * no instances.csv; simulate --no-records) */
	bool config_written;           /* config.yaml is in the run directory already
	                                * (rtf_simrun_write_config): write skips it */
	struct rtf_summary_meta meta;  /* for rtf_summary_print / rtf_summary_write_json */
	/* private */
	struct rtf_sim *sim;
	unsigned n;
	uint64_t *skipped, *dropped, *jobs, *late;
	char **extra;
	char top[512];
	struct rtf_sim_crit crit;      /* critical sections (sets with resources) */
};

/* Resolve set->scheduler ("NAME[:ARG]"), configure it and assign the set with the
 * SCHED_FIFO band prio_lo..prio_hi and the set's partition. 0 and *ops, or <0 with
 * diag (unknown scheduler, a bad argument, a set the plugin refuses). */
int rtf_simrun_assign(struct rtf_taskset *set, int prio_lo, int prio_hi,
		      const struct rtf_sched_ops **ops, struct rtf_diag *diag);

void rtf_simrun_init(struct rtf_simrun *sr);
/* Simulate the assigned set under ops with so (so->duration_ns 0: the set's) and
 * fill sr (records sorted, meta ready with mode "simulate"). 0; <0 with diag for
 * bad input (no sim_key, a missing wcet, ...); -ENOMEM (diag untouched). */
int rtf_simrun_exec(struct rtf_simrun *sr, const struct rtf_taskset *set,
		    const struct rtf_sched_ops *ops, const struct rtf_sim_opts *so,
		    struct rtf_diag *diag);
/* config.yaml, instances.csv, (with resources) critical.csv, summary.json into the
 * open run directory rd. 0, or
 * <0 with diag when a file could not be written (a failure, exit 1). */
int rtf_simrun_write(const struct rtf_simrun *sr, struct rtf_rundir *rd,
		     const struct rtf_taskset *set, struct rtf_diag *diag);
/* config.yaml alone, as rtf_simrun_write writes it first (only reads set, so it may
 * run while the set is simulated); then set config_written. 0 or <0 with diag. */
int rtf_simrun_write_config(struct rtf_rundir *rd, const struct rtf_taskset *set,
			    struct rtf_diag *diag);
void rtf_simrun_fini(struct rtf_simrun *sr);

#endif
