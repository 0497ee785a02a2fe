/* cmd_simulate.c - `rtframe simulate CONFIG`: discrete-event simulation into a run
 * directory.
 *
 * Loads the task set like `run` does (plugins, --set, --scheduler, --duration), lets
 * the scheduler plugin assign it, simulates it (schedulers/sim.c) and writes the
 * same run directory as a real run - config.yaml, instances.csv (ordered by task as
 * declared, then job), summary.json (mode "simulate", with per-task preemptions and
 * migrations) - through rtf_rundir.h (framework/simrun.c, shared with
 * `rtframe compare --simulate`), so `rtframe tcc`, `compare` and every other
 * analysis read a simulation exactly like a measurement. Nothing real-time happens:
 * simulate needs no privilege and runs as fast as the machine allows.
 */
#include <errno.h>
#include <inttypes.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "rtf_cmd.h"
#include "rtf_config.h"
#include "rtf_record.h"
#include "rtf_rundir.h"
#include "rtf_sched.h"
#include "rtf_sim.h"
#include "rtf_simrun.h"
#include "rtf_summary.h"
#include "rtf_time.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverlength-strings"
static const char help[] =
	"NAME\n"
	"    rtframe simulate - simulate a task set under a scheduler, job by job\n"
	"\n"
	"SYNOPSIS\n"
	"    rtframe simulate CONFIG [--scheduler NAME[:ARG]] [--duration D]\n"
	"                     [--etm wcet|uniform|trace:RUN] [--seed N] [--out DIR]\n"
	"                     [--force] [--set KEY=VALUE]... [--plugin FILE.so]...\n"
	"                     [--prio-range LO-HI] [--no-records] [--no-repeat] [--quiet]\n"
	"\n"
	"DESCRIPTION\n"
	"    A preemptive discrete-event simulation of the YAML task set CONFIG on its\n"
	"    CPUs, driven by the same scheduler plugin as `rtframe run` (its assign op\n"
	"    and its simulator hooks): rm, dm, fifo, gfp (fixed priorities), edf, pedf\n"
	"    (absolute deadlines), and three policies Linux has no scheduler for, so\n"
	"    they are simulation-only (`rtframe run` refuses them): llf (least laxity\n"
	"    first), edzl (global EDF until zero laxity: a waiting job whose laxity\n"
	"    reaches zero goes ahead of all others and keeps its CPU) and pd2 (PD2\n"
	"    Pfair, optimal for implicit deadlines: meets every deadline when U <= m).\n"
	"    Tasks pinned by `cpu:` or `partition:` run on their CPU only\n"
	"    (partitioned); the others may run on any CPU of the set's `cpus` (global),\n"
	"    migrating when a CPU frees up. There is no time quantum: the simulation\n"
	"    jumps from event to event (releases, completions, for llf the instants\n"
	"    laxities cross, for edzl those a laxity reaches zero), except for pd2,\n"
	"    which runs quantum by quantum; its quantum is the greatest common divisor\n"
	"    of the wcets, periods and offsets, it needs deadline = period, and it\n"
	"    takes --etm wcet or uniform (a job ending early leaves the rest of its\n"
	"    quantum idle). Pfair moves jobs at quantum boundaries, so its preemption\n"
	"    counts are high by nature.\n"
	"\n"
	"    Jobs follow the runtime's rules: job k arrives at offset + k * period, a\n"
	"    task's jobs run in order, on_overrun: skip drops a job whose period has\n"
	"    elapsed, and after the duration a pending job whose deadline has passed is\n"
	"    dropped. The result is written like a real run, so `rtframe tcc DIR` and\n"
	"    `rtframe compare` work on it:\n"
	"      config.yaml    the resolved task set (with --duration applied)\n"
	"      instances.csv  task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns,cpu\n"
	"                     start = first dispatch, exec = the job's execution time\n"
	"      summary.json   mode \"simulate\", real_time false, per task the usual\n"
	"                     counts and distributions plus \"preemptions\" and\n"
	"                     \"migrations\"; top level \"simulation\": etm, seed, events,\n"
	"                     repeated ({\"period_ns\": B, \"copies\": N} or null)\n"
	"\n"
	"    Execution-time models (--etm):\n"
	"      wcet           every job runs its task's wcet (default)\n"
	"      uniform        uniform in [bcet, wcet] (both required), seeded\n"
	"      trace:RUN      each job's time drawn (uniformly, with replacement) from\n"
	"                     the exec_ns measured for the same task name in RUN (a run\n"
	"                     directory, trace directory or instance CSV): measured\n"
	"                     behaviour replayed under another policy or load\n"
	"    Random draws come from one splitmix64 stream per task, seeded by --seed and\n"
	"    the task's name: the same seed gives the same simulation, on any machine.\n"
	"\n"	"    A periodic schedule repeats: with --etm wcet, every offset below its\n"
	"    period and a policy whose schedule only shifts when all releases do (all\n"
	"    but pd2 and plugins that do not say so), the state at a multiple B of the\n"
	"    hyperperiod (the least common multiple of the periods) at which every CPU\n"
	"    is idle with nothing pending is the state at 0, so the schedule of [0, B)\n"
	"    repeats until releases stop (Leung & Merrill 1980). The simulator then\n"
	"    copies [0, B)'s jobs and counts, shifted, for every whole B before the\n"
	"    duration and simulates only the rest; the files are byte for byte those\n"
	"    of simulating every instant (--no-repeat), and summary.json's\n"
	"    simulation.repeated says what was copied.\n"
	"\n"

	"OPTIONS\n"
	"    --scheduler NAME[:ARG]  use this scheduler instead of the file's\n"
	"    --duration D            releases during D (e.g. 10s) instead of the file's\n"
	"    --etm MODEL             wcet (default), uniform, trace:RUN\n"
	"    --seed N                seed of the execution-time draws (default 1)\n"
	"    --out DIR               the run directory (default runs/<name>-<UTC time>)\n"
	"    --force                 reuse an existing DIR (rtframe's own files only)\n"
	"    --set KEY=VALUE         override a value of the set (see rtframe check)\n"
	"    --plugin FILE.so        load a scheduler or task kind first; repeatable\n"
	"    --prio-range LO-HI      SCHED_FIFO band the fixed-priority plugins assign\n"
	"                            from (default 10-89); decides ties between levels\n"
	"    --no-records            keep no per-job records: config.yaml and\n"
	"                            summary.json only, no instances.csv (long or fast\n"
	"                            simulations); the summary has every count, its\n"
	"                            exec/response/latency and srts are null and its\n"
	"                            utilization_measured 0\n"
	"    --no-repeat             simulate every instant, also where the schedule\n"
	"                            is known to repeat (see DESCRIPTION)\n"
	"    --quiet                 no console summary\n"
	"    -h, --help              show this text\n"
	"\n"
	"EXIT STATUS\n"
	"    0  simulated and written (deadline misses are results)\n"
	"    1  the output could not be written\n"
	"    2  bad input or usage: the file, an override, a scheduler that cannot be\n"
	"       simulated, a task without wcet (or bcet for uniform), a trace without\n"
	"       the task, pd2 with deadline != period or --etm trace, an existing\n"
	"       --out without --force\n"
	"\n"
	"EXAMPLES\n"
	"    rtframe simulate configs/mixed-rm.yaml --out runs/sim-rm\n"
	"    rtframe tcc runs/sim-rm\n"
	"    rtframe simulate configs/mixed-rm.yaml --scheduler llf --duration 60s\n"
	"    rtframe simulate configs/dhall.yaml --scheduler edzl\n"
	"    rtframe simulate configs/dhall.yaml --scheduler pd2\n"
	"    rtframe run configs/mixed-rm.yaml --out runs/real\n"
	"    rtframe simulate configs/mixed-rm.yaml --scheduler edf --etm trace:runs/real\n";
#pragma GCC diagnostic pop

static int open_rundir(struct rtf_rundir *rd, const char *out, bool force,
		       const struct rtf_taskset *set, struct rtf_diag *diag)
{
	if (out)
		return rtf_rundir_create(rd, out, force, diag);
	char base[PATH_MAX - 16], p[PATH_MAX];
	int rc = rtf_rundir_default_path(base, sizeof(base), set->name);
	if (rc < 0)
		return rtf_diag_set(diag, rc, NULL, 0, "cannot make a default output path");
	for (int k = 1; k < 100; k++) {
		snprintf(p, sizeof(p), k == 1 ? "%s-sim" : "%s-sim-%d", base, k);
		struct rtf_diag d2 = { .msg = "" };
		rc = rtf_rundir_create(rd, p, false, &d2);
		if (rc != RTF_E_EXISTS) {
			if (rc < 0)
				rtf_diag_set(diag, rc, NULL, 0, "%s", d2.msg);
			return rc;
		}
	}
	return rtf_diag_set(diag, RTF_E_EXISTS, NULL, 0, "%s-sim and 98 variants exist; use --out",
			    base);
}

/* The run directory and its config.yaml made on a helper thread while the set is
 * simulated (both only read the set; config.yaml is the resolved set, known before
 * the simulation). The outcome is that of doing it afterwards: a simulation that
 * fails discards the directory again (rtf_rundir_discard: what it created is
 * removed, a --force'd old run put back) and its error is the one reported, and the
 * directory's own error comes only after a simulation that succeeded. Only when the
 * directory's parent exists already, so a failure never leaves a parent behind. */
struct early_dir {
	struct rtf_rundir *rd;
	const char *out;
	bool force;
	const struct rtf_taskset *set;
	pthread_t th;
	int open_rc, config_rc; /* open_rundir's, then rtf_simrun_write_config's */
	struct rtf_diag diag;
};

static void *early_main(void *arg)
{
	struct early_dir *e = arg;
	e->diag = (struct rtf_diag){ .msg = "" };
	e->config_rc = 0;
	e->open_rc = open_rundir(e->rd, e->out, e->force, e->set, &e->diag);
	if (e->open_rc == 0)
		e->config_rc = rtf_simrun_write_config(e->rd, e->set, &e->diag);
	return NULL;
}

/* Does the directory the run directory goes into exist? */
static bool parent_exists(const char *out)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s", out ? out : "runs/x");
	for (size_t n = strlen(p); n > 1 && p[n - 1] == '/'; n--)
		p[n - 1] = '\0';
	char *slash = strrchr(p, '/');
	if (!slash)
		return true; /* the working directory */
	if (slash == p)
		slash[1] = '\0';
	else
		*slash = '\0';
	struct stat st;
	return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* The options of simulate_main, each checked as it is parsed. */
struct sim_cli {
	const char *out, *etm_spec;
	int64_t duration;
	uint64_t seed;
	int prio_lo, prio_hi;
};

static int opt_duration(void *ctx, const char *v)
{
	struct sim_cli *o = ctx;
	if (rtf_duration_parse(v, &o->duration) < 0 || o->duration <= 0)
		return rtf_cli_usage("simulate",
				     "--duration '%s': expected a duration > 0 with a unit (10s, 500ms)",
				     v);
	return RTF_EXIT_OK;
}

static int opt_seed(void *ctx, const char *v)
{
	if (rtf_cli_parse_seed(v, &((struct sim_cli *)ctx)->seed) < 0)
		return rtf_cli_usage("simulate", "--seed '%s': expected a non-negative integer", v);
	return RTF_EXIT_OK;
}

static int opt_out(void *ctx, const char *v)
{
	if (!*v)
		return rtf_cli_usage("simulate", "--out needs a directory name");
	((struct sim_cli *)ctx)->out = v;
	return RTF_EXIT_OK;
}

static int opt_prio_range(void *ctx, const char *v)
{
	struct sim_cli *o = ctx;
	if (rtf_cli_parse_prio_range(v, &o->prio_lo, &o->prio_hi) < 0)
		return rtf_cli_usage("simulate",
				     "--prio-range '%s': expected LO-HI with 1 <= LO <= HI <= 99", v);
	return RTF_EXIT_OK;
}

static int simulate_main(int argc, char **argv, struct rtf_cli_taskset *ts)
{
	struct sim_cli o = { .etm_spec = "wcet", .seed = 1, .prio_lo = RTF_PRIO_MIN_DEFAULT,
			     .prio_hi = RTF_PRIO_MAX_DEFAULT };
	bool force = false, quiet = false, no_records = false, no_repeat = false;
	int rc = RTF_EXIT_USAGE;
	struct rtf_diag diag = { .msg = "" };
	struct rtf_taskset *set = NULL;
	struct rtf_recset trace;
	struct rtf_simrun sr;
	struct rtf_rundir rd = { .fd = -1 };
	rtf_simrun_init(&sr);
	rtf_recset_init(&trace);
	const struct rtf_cli_opt table[] = {
		{ "--force", false, .flag = &force },
		{ "--quiet", false, .flag = &quiet },
		{ "--no-records", false, .flag = &no_records },
		{ "--no-repeat", false, .flag = &no_repeat },
		{ "--duration", true, .fn = opt_duration },
		{ "--etm", true, .str = &o.etm_spec },
		{ "--seed", true, .fn = opt_seed },
		{ "--out", true, .fn = opt_out },
		{ "--prio-range", true, .fn = opt_prio_range },
		{ NULL },
	};
	const struct rtf_cli_parser p = { .cmd = "simulate", .opts = table, .ctx = &o, .ts = ts };
	if ((rc = rtf_cli_parse(&p, argc, argv)) != RTF_EXIT_OK)
		goto out;
	const char *out = o.out, *etm_spec = o.etm_spec;
	int64_t duration = o.duration;
	uint64_t seed = o.seed;
	int prio_lo = o.prio_lo, prio_hi = o.prio_hi;
	if (!ts->config) {
		rc = rtf_cli_usage("simulate", "missing CONFIG (a YAML task-set file)");
		goto out;
	}
	enum rtf_etm_kind etm;
	const char *trace_path = NULL;
	if (rtf_etm_parse(etm_spec, &etm, &trace_path, &diag) < 0) {
		rc = rtf_cli_usage("simulate", "%s", diag.msg);
		goto out;
	}
	if ((rc = rtf_cli_taskset_load(ts, &set, &diag)) != RTF_EXIT_OK)
		goto out;
	int krc = rtf_cli_check_kinds(set, &diag); /* as check and run refuse them */
	if (krc < 0) {
		rc = rtf_cli_bad_input(&diag, krc);
		goto out;
	}
	if (duration) {
		if (rtf_config_check_time(set, duration, &diag) < 0) {
			rc = rtf_cli_bad_input(&diag, RTF_E_CONFIG);
			goto out;
		}
		set->duration_ns = duration; /* config.yaml records what was simulated */
	}

	const struct rtf_sched_ops *ops = NULL;
	int lrc;
	if ((lrc = rtf_simrun_assign(set, prio_lo, prio_hi, &ops, &diag)) < 0) {
		rc = rtf_cli_bad_input(&diag, lrc);
		goto out;
	}
	if (trace_path && (lrc = rtf_recset_load(trace_path, &trace, &diag)) < 0) {
		rc = rtf_cli_bad_input(&diag, lrc);
		goto out;
	}
	struct rtf_sim_opts so = { .duration_ns = set->duration_ns, .seed = seed, .etm = etm,
				   .trace = trace_path ? &trace : NULL, .no_repeat = no_repeat };
	sr.no_records = no_records;
	struct early_dir early = { .rd = &rd, .out = out, .force = force, .set = set };
	bool early_on = parent_exists(out) &&
			pthread_create(&early.th, NULL, early_main, &early) == 0;
	lrc = rtf_simrun_exec(&sr, set, ops, &so, &diag);
	if (early_on)
		pthread_join(early.th, NULL);
	if (lrc < 0) {
		if (early_on && early.open_rc == 0)
			rtf_rundir_discard(&rd);
		rc = rtf_cli_bad_input(&diag, lrc);
		goto out;
	}

	/* the run directory */
	if (early_on && early.open_rc < 0) {
		diag = early.diag;
		rc = rtf_cli_bad_input(&diag, early.open_rc);
		goto out;
	}
	if (!early_on && (lrc = open_rundir(&rd, out, force, set, &diag)) < 0) {
		rc = rtf_cli_bad_input(&diag, lrc);
		goto out;
	}
	int wrc = 0;
	if (early_on && early.config_rc < 0) {
		diag = early.diag;
		wrc = early.config_rc;
	} else {
		sr.config_written = early_on;
		wrc = rtf_simrun_write(&sr, &rd, set, &diag);
	}
	if (wrc < 0) {
		fprintf(stderr, "rtframe: %s\n", diag.msg[0] ? diag.msg : rtf_strerror(wrc));
		rc = RTF_EXIT_FAIL;
		goto out;
	}
	if (!quiet) {
		const struct rtf_sim_result *res = &sr.res;
		rtf_summary_print(stdout, &sr.meta, set, &sr.rs);
		char d[32];
		rtf_duration_human(res->end_ns, d, sizeof(d));
		/* jobs and misses once, in the summary above (skipped releases counted as
		 * misses there, as tcc counts them): one answer per run */
		printf("simulated %s: %" PRIu64 " preemptions, %" PRIu64 " migrations (%s, %.3f s)\n",
		       d, res->preemptions, res->migrations, ops->name, sr.wall_s);
		if (res->repeat_copies) {
			char b[32];
			rtf_duration_human(res->repeat_ns, b, sizeof(b));
			printf("the schedule of the first %s repeats: copied %" PRIu64 " times, "
			       "not simulated again (--no-repeat simulates every instant)\n",
			       b, res->repeat_copies);
		}
	}
	printf("simulation written to %s\n", rd.path);
	rc = fflush(stdout) == 0 ? RTF_EXIT_OK : RTF_EXIT_FAIL;
out:
	if (rd.fd >= 0)
		rtf_rundir_close(&rd);
	rtf_simrun_fini(&sr);
	rtf_recset_free(&trace);
	rtf_taskset_free(set);
	return rc;
}

const struct rtf_cmd rtf_cmd_simulate = {
	.name = "simulate",
	.summary = "simulate a task set (discrete events) into a run directory",
	.help = help,
	.taskset = true,
	.main = simulate_main,
};
