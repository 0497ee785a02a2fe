/* bench_plant.c - cost of the quadrotor plant: ns per model step, and a fleet job.
 *
 * Two measurements (issue: benchmarks, item 4), each printed as one JSON line per
 * case with the median over --reps repetitions (bench/run.sh collects them):
 *
 *   step   ns per rtf_quad_step() for dynamics reduced (Eq. 50) / full (Eq. 43) x
 *          integrator euler (Eqs. 55-56) / rk4, Table 1 parameters, a hover input
 *          with small differential torques (Eq. 52), dt = 1 ms, from a state with
 *          small non-zero angles and rates so the full model's J(eta) and Coriolis
 *          terms do real work. The state is reset every 1000 steps (1 s simulated)
 *          so it stays far from the gimbal lock of Eq. (26); every step's return
 *          value is checked, and a failed or non-finite step aborts the bench.
 *          With --fifo P the loop runs at SCHED_FIFO P (as a job under `rtframe
 *          run`), so other processes do not preempt it, sleeping between
 *          repetitions as long as each took.
 *     {"bench": "plant", "work": "step", "dynamics": "reduced", "integrator": "euler",
 *      "steps": N, "reps": R, "policy": "SCHED_FIFO", "ns_per_step": x,
 *      "ns_per_step_cpu": y}
 *
 *   fleet  one job of the `quadrotor` task kind with `fleet: N` drones and
 *          `threads: K` OpenMP threads, through the kind's own init / thread_init /
 *          job ops on the task set --config (default bench/configs/fleet.yaml, the
 *          paper's model: reduced, euler) - the code path `rtframe run` executes,
 *          minus the release timing. Jobs run back to back on a SCHED_OTHER thread;
 *          the median job time over --jobs jobs per repetition, then the median of
 *          the repetitions. speedup = median(threads 1) / median(threads K). The
 *          thread counts alternate within each repetition (1 K 1 K ...), and
 *          speedup_pairs gives each repetition's own ratio (1 over K, measured
 *          back to back) for an interval on the speedup.
 *          With --fifo P the task thread runs at SCHED_FIFO P from the first job on,
 *          as `rtframe run` raises it after thread_init, so the kind's OpenMP helpers
 *          adopt that priority on the first job exactly as in a real run (and are
 *          not starved by other processes on a shared machine). Between jobs the
 *          thread sleeps as long as the job took (a 50 % duty cycle, like a periodic
 *          task, and no CPU monopolised by back-to-back real-time work).
 *     {"bench": "plant", "work": "fleet", "fleet": N, "threads": K, "jobs": J,
 *      "reps": R, "policy": "SCHED_FIFO 50", "us_per_job": x,
 *      "ns_per_drone_step": y, "speedup": s, "speedup_pairs": [s1, s2, ...]}
 *     (speedup_pairs is empty on the 1-thread line)
 *
 * Only wall-clock medians are reported for the fleet (CPU time would hide a lost
 * core); ns_per_step_cpu is the thread's CPU time, for comparison on a loaded
 * machine. No thresholds are checked here: this is a benchmark, not a test.
 *
 * Usage: bench_plant [--reps R] [--steps N] [--jobs J] [--fleets N1,N2,...]
 *                    [--threads K] [--config FILE] [--only step|fleet] [--fifo P]
 * Exit status: 0 done, 1 a step or job failed (or --fifo was refused), 2 bad usage
 * or config.
 */
#include <errno.h>
#include <math.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rtf_build.h"
#include "rtf_config.h"
#include "rtf_quadrotor.h"
#include "rtf_quadrotor_task.h"
#include "rtf_task.h"
#include "rtf_time.h"

#define MAX_REPS 101
#define MAX_FLEETS 8
#define RESET_EVERY 1000

static int cmp_d(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double median(double *v, unsigned n)
{
	qsort(v, n, sizeof(*v), cmp_d);
	return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/* ---- step: the model alone ----------------------------------------------------- */

static const struct rtf_quad_state step_initial = {
	.q = { 0, 0, 1, 0.02, -0.01, 0.015 },
	.dq = { 0.1, -0.05, 0, 0.01, 0.02, -0.015 },
};

/* n steps from step_initial (reset every RESET_EVERY steps); 0 or the step's error. */
static int step_run(const struct rtf_quad_params *p, enum rtf_quad_integrator integ,
		    const struct rtf_quad_input *in, long n, double *sink)
{
	struct rtf_quad_state s = step_initial;
	double acc = 0;
	for (long i = 0; i < n; i++) {
		if (i % RESET_EVERY == 0) {
			acc += s.q[RTF_QZ];
			s = step_initial;
		}
		int rc = rtf_quad_step(p, integ, 1e-3, in, &s);
		if (rc < 0)
			return rc;
	}
	if (!rtf_quad_state_finite(&s))
		return -ERANGE;
	*sink += acc + s.q[RTF_QZ]; /* keeps the loop's result observable */
	return 0;
}

/* SCHED_FIFO prio for the calling thread (prio 0: back to SCHED_OTHER). 0 or -errno. */
static int set_fifo(int prio)
{
	const struct sched_param sp = { .sched_priority = prio };
	if (sched_setscheduler(0, prio > 0 ? SCHED_FIFO : SCHED_OTHER, &sp) != 0)
		return -errno;
	return 0;
}

static int bench_steps(unsigned reps, long steps, int fifo)
{
	if (fifo > 0 && set_fifo(fifo) < 0) {
		fprintf(stderr, "bench_plant: SCHED_FIFO %d refused: %s (root needed; run "
				"without --fifo)\n", fifo, strerror(errno));
		return 1;
	}
	static const enum rtf_quad_dynamics dyns[] = { RTF_QUAD_REDUCED, RTF_QUAD_FULL };
	static const enum rtf_quad_integrator integs[] = { RTF_QUAD_EULER, RTF_QUAD_RK4 };
	double sink = 0;
	for (unsigned d = 0; d < 2; d++) {
		for (unsigned g = 0; g < 2; g++) {
			struct rtf_quad_params p;
			rtf_quad_params_default(&p);
			p.dynamics = dyns[d];
			/* Eq. (52): hover thrust m g plus small yaw/pitch/roll torques */
			const double h = p.mass * p.gravity / 4.0;
			const double f[4] = { h + 0.001, h - 0.0005, h - 0.0008, h + 0.0004 };
			struct rtf_quad_input in;
			rtf_quad_input_from_forces(&p, f, &in);
			int rc = step_run(&p, integs[g], &in, steps / 10 + 1, &sink); /* warm up */
			double wall[MAX_REPS], cpu[MAX_REPS];
			for (unsigned r = 0; r < reps && rc == 0; r++) {
				int64_t c0 = rtf_thread_cpu_ns(), t0 = rtf_now_ns();
				rc = step_run(&p, integs[g], &in, steps, &sink);
				int64_t t1 = rtf_now_ns(), c1 = rtf_thread_cpu_ns();
				wall[r] = (double)(t1 - t0) / (double)steps;
				cpu[r] = (double)(c1 - c0) / (double)steps;
				if (fifo > 0) /* 50 % duty cycle: never monopolise a CPU */
					(void)rtf_sleep_until(t1 + (t1 - t0), NULL);
			}
			if (rc < 0) {
				if (fifo > 0)
					(void)set_fifo(0);
				fprintf(stderr, "bench_plant: step %s/%s failed: %s\n",
					rtf_quad_dynamics_name(dyns[d]),
					rtf_quad_integrator_name(integs[g]), rtf_strerror(rc));
				return 1;
			}
			printf("{\"bench\": \"plant\", \"work\": \"step\", \"dynamics\": \"%s\", "
			       "\"integrator\": \"%s\", \"steps\": %ld, \"reps\": %u, "
			       "\"policy\": \"%s\", \"ns_per_step\": %.2f, \"ns_per_step_cpu\": %.2f}\n",
			       rtf_quad_dynamics_name(dyns[d]), rtf_quad_integrator_name(integs[g]),
			       steps, reps, fifo > 0 ? "SCHED_FIFO" : "SCHED_OTHER", median(wall, reps),
			       median(cpu, reps));
			fflush(stdout);
		}
	}
	if (fifo > 0)
		(void)set_fifo(0);
	return isfinite(sink) ? 0 : 1;
}

/* ---- fleet: the quadrotor task kind's job ---------------------------------------- */

static int fleet_line_of(const struct rtf_task_env *env, const char *key)
{
	char path[512];
	snprintf(path, sizeof(path), "tasks.%s.%s", env->set->tasks[env->task_index].name, key);
	return rtf_config_line(env->set, path);
}

/* Median job time (us) of one repetition: J jobs of a fresh kind instance. */
static int fleet_once(const char *config, unsigned fleet, unsigned threads, unsigned jobs,
		      int fifo, double *us)
{
	char fl[32], th[32];
	snprintf(fl, sizeof(fl), "%u", fleet);
	snprintf(th, sizeof(th), "%u", threads);
	struct rtf_override ov[2] = {
		{ .key = "tasks.fleet.quadrotor.fleet", .value = fl },
		{ .key = "tasks.fleet.quadrotor.threads", .value = th },
	};
	struct rtf_taskset *set = NULL;
	struct rtf_diag diag = { .msg = "" };
	int rc = rtf_config_load(config, ov, 2, &set, &diag);
	if (rc < 0) {
		fprintf(stderr, "bench_plant: %s\n", diag.msg);
		return 2;
	}
	if (set->n_tasks != 1 || set->tasks[0].kind != &rtf_kind_quadrotor) {
		fprintf(stderr, "bench_plant: %s: expected one quadrotor task named 'fleet'\n",
			config);
		rtf_taskset_free(set);
		return 2;
	}
	const struct rtf_task *task = &set->tasks[0];
	const struct rtf_task_kind *kind = task->kind;
	const struct rtf_task_env env = {
		.set = set, .task_index = 0, .seed = 1, .line_of = fleet_line_of,
	};
	void *state = NULL;
	rc = rtf_kind_init(kind, task, &env, &state, &diag);
	if (rc < 0) {
		fprintf(stderr, "bench_plant: %s\n", diag.msg);
		rtf_taskset_free(set);
		return 2;
	}
	rc = rtf_kind_thread_init(kind, state);
	double *t = malloc(sizeof(*t) * jobs);
	if (!t)
		rc = -ENOMEM;
	if (rc == 0 && fifo > 0) { /* raised after thread_init, as the runtime does */
		rc = set_fifo(fifo);
		if (rc < 0)
			fprintf(stderr, "bench_plant: SCHED_FIFO %d refused: %s (root needed; "
					"run without --fifo)\n", fifo, rtf_strerror(rc));
	}
	int64_t period = task->period_ns;
	for (unsigned k = 0; k < jobs + 2 && rc == 0; k++) {
		const struct rtf_job_info info = {
			.k = k, .arrival_ns = (int64_t)k * period,
			.deadline_ns = (int64_t)(k + 1) * period,
			.release_rel_ns = (int64_t)k * period,
		};
		int64_t t0 = rtf_now_ns();
		rc = rtf_kind_job(kind, state, &info);
		int64_t t1 = rtf_now_ns();
		if (k >= 2) /* the first two jobs warm caches and the OpenMP team */
			t[k - 2] = (double)(t1 - t0) / 1e3;
		(void)rtf_sleep_until(t1 + (t1 - t0), NULL); /* 50 % duty cycle */
	}
	if (fifo > 0)
		(void)set_fifo(0);
	if (rc == 0)
		*us = median(t, jobs);
	else
		fprintf(stderr, "bench_plant: fleet %u threads %u: job failed: %s\n", fleet, threads,
			rtf_strerror(rc));
	free(t);
	rtf_kind_fini(kind, state);
	rtf_taskset_free(set);
	return rc == 0 ? 0 : 1;
}

static int bench_fleet(const char *config, unsigned reps, unsigned jobs, const unsigned *fleets,
		       unsigned n_fleets, unsigned max_threads, int fifo)
{
	char policy[32] = "SCHED_OTHER";
	if (fifo > 0)
		snprintf(policy, sizeof(policy), "SCHED_FIFO %d", fifo);
	unsigned tcount[2] = { 1, max_threads }, nt = max_threads > 1 ? 2u : 1u;
	for (unsigned f = 0; f < n_fleets; f++) {
		double v[2][MAX_REPS];
		/* fewer jobs for big fleets: about the same time per repetition */
		unsigned j = fleets[f] >= 100000 ? (jobs + 3) / 4 : jobs;
		if (j < 10)
			j = 10;
		/* the thread counts alternate within each repetition (1 K 1 K ...), so a
		 * change of the machine's speed between minutes falls on both alike and
		 * repetition r of the two is a pair measured back to back */
		for (unsigned r = 0; r < reps; r++)
			for (unsigned i = 0; i < nt; i++) {
				int rc = fleet_once(config, fleets[f], tcount[i], j, fifo, &v[i][r]);
				if (rc)
					return rc;
			}
		double base = 0;
		for (unsigned i = 0; i < nt; i++) {
			char pairs[MAX_REPS * 12 + 4] = "";
			size_t o = 0;
			for (unsigned r = 0; i > 0 && r < reps; r++)
				o += (size_t)snprintf(pairs + o, sizeof(pairs) - o, "%s%.3f",
						      r ? ", " : "", v[0][r] / v[i][r]);
			double sorted[MAX_REPS];
			memcpy(sorted, v[i], sizeof(double) * reps);
			double m = median(sorted, reps);
			if (i == 0)
				base = m;
			printf("{\"bench\": \"plant\", \"work\": \"fleet\", \"fleet\": %u, "
			       "\"threads\": %u, \"jobs\": %u, \"reps\": %u, \"policy\": \"%s\", "
			       "\"us_per_job\": %.3f, \"ns_per_drone_step\": %.3f, \"speedup\": %.3f, "
			       "\"speedup_pairs\": [%s]}\n",
			       fleets[f], tcount[i], j, reps, policy, m, m * 1e3 / fleets[f], base / m,
			       pairs);
			fflush(stdout);
		}
	}
	return 0;
}

static int usage(void)
{
	fprintf(stderr, "usage: bench_plant [--reps R] [--steps N] [--jobs J] "
			"[--fleets N1,N2,...] [--threads K] [--config FILE] [--only step|fleet] "
			"[--fifo P]\n");
	return 2;
}

int main(int argc, char **argv)
{
	unsigned reps = 5, jobs = 100, threads = 2, fleets[MAX_FLEETS] = { 10000, 100000 };
	unsigned n_fleets = 2;
	long steps = 1000000;
	int fifo = 0;
	const char *config = "bench/configs/fleet.yaml", *only = NULL;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (!v)
			return usage();
		i++;
		char *end;
		if (!strcmp(a, "--reps")) {
			reps = (unsigned)strtoul(v, &end, 10);
		} else if (!strcmp(a, "--steps")) {
			steps = strtol(v, &end, 10);
		} else if (!strcmp(a, "--jobs")) {
			jobs = (unsigned)strtoul(v, &end, 10);
		} else if (!strcmp(a, "--fifo")) {
			fifo = (int)strtol(v, &end, 10);
			if (fifo < 1 || fifo > 99)
				return usage();
		} else if (!strcmp(a, "--threads")) {
			threads = (unsigned)strtoul(v, &end, 10);
		} else if (!strcmp(a, "--config")) {
			config = v;
			continue;
		} else if (!strcmp(a, "--only")) {
			only = v;
			if (strcmp(v, "step") && strcmp(v, "fleet"))
				return usage();
			continue;
		} else if (!strcmp(a, "--fleets")) {
			n_fleets = 0;
			const char *p = v;
			for (;;) {
				if (n_fleets == MAX_FLEETS)
					return usage();
				unsigned long n = strtoul(p, &end, 10);
				if (end == p || n < 1 || n > RTF_QUADROTOR_FLEET_MAX)
					return usage();
				fleets[n_fleets++] = (unsigned)n;
				if (*end != ',')
					break;
				p = end + 1;
			}
		} else {
			return usage();
		}
		if (*end != '\0')
			return usage();
	}
	if (reps < 1 || reps > MAX_REPS || steps < RESET_EVERY || jobs < 1 || threads < 1 ||
	    threads > RTF_QUADROTOR_THREADS_MAX)
		return usage();
#if !RTF_HAVE_OPENMP
	if (threads > 1) {
		fprintf(stderr, "bench_plant: built without OpenMP: fleet runs with 1 thread only\n");
		threads = 1;
	}
#endif
	int rc = 0;
	if (!only || !strcmp(only, "step"))
		rc = bench_steps(reps, steps, fifo);
	if (rc == 0 && (!only || !strcmp(only, "fleet")))
		rc = bench_fleet(config, reps, jobs, fleets, n_fleets, threads, fifo);
	return rc;
}
