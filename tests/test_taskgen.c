/* test_taskgen.c - random task sets: sums, ranges, rounding tolerance, determinism,
 * distributions (with fixed seeds, so the statistical checks are deterministic), and
 * `rtframe taskgen` writing files that `rtframe check` loads. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <string.h>

#include "json_mini.h"
#include "rtf_experiment.h"
#include "rtf_sim.h"
#include "rtf_taskgen.h"
#include "rtf_test.h"
#include "rtf_time.h"

static double sum(const double *u, unsigned n)
{
	double s = 0;
	for (unsigned i = 0; i < n; i++)
		s += u[i];
	return s;
}

RTF_TEST(uunifast_sums_to_u)
{
	double u[16];
	for (uint64_t s = 0; s < 500; s++) {
		uint64_t rng = s;
		double U = 0.1 + 0.9 * (double)(s % 10) / 9.0;
		RTF_EQ_INT(rtf_uunifast(&rng, 16, U, u), 0);
		RTF_NEAR(sum(u, 16), U, 1e-12);
		for (int i = 0; i < 16; i++) {
			RTF_CMP_INT(u[i] >= 0, ==, 1);
			RTF_CMP_INT(u[i] <= U + 1e-15, ==, 1);
		}
	}
	uint64_t rng = 1;
	RTF_EQ_INT(rtf_uunifast(&rng, 1, 0.7, u), 0);
	RTF_NEAR(u[0], 0.7, 0);
}

/* UUniFast is uniform on the simplex: for n = 3, U = 1 the marginal of u_1 is
 * Beta(1, 2), mean 1/3, and P(u_1 > 1/2) = (1/2)^2 = 1/4. */
RTF_TEST(uunifast_distribution)
{
	double u[3], mean = 0;
	unsigned above = 0, N = 20000;
	uint64_t rng = 42;
	for (unsigned k = 0; k < N; k++) {
		rtf_uunifast(&rng, 3, 1.0, u);
		mean += u[0];
		above += u[0] > 0.5;
	}
	RTF_NEAR(mean / N, 1.0 / 3, 0.01);
	RTF_NEAR((double)above / N, 0.25, 0.015);
}

RTF_TEST(uunifast_discard_caps_each)
{
	double u[4];
	uint64_t rng = 9;
	for (int k = 0; k < 200; k++) {
		RTF_EQ_INT(rtf_uunifast_discard(&rng, 4, 2.5, 1.0, 0, u), 0);
		RTF_NEAR(sum(u, 4), 2.5, 1e-12);
		for (int i = 0; i < 4; i++)
			RTF_ASSERT(u[i] <= 1.0);
	}
	RTF_EQ_INT(rtf_uunifast_discard(&rng, 4, 4.5, 1.0, 0, u), -EINVAL);
	/* 3.99 of 4 is reachable but practically never drawn: gives up */
	RTF_EQ_INT(rtf_uunifast_discard(&rng, 4, 3.99, 1.0, 50, u), -EAGAIN);
}

RTF_TEST(randfixedsum_sums_and_ranges)
{
	double u[64];
	uint64_t rng = 5;
	const double Us[] = { 0.0, 0.3, 1.0, 3.5, 7.25, 9.9, 10.0 };
	for (unsigned k = 0; k < sizeof(Us) / sizeof(Us[0]); k++)
		for (int r = 0; r < 100; r++) {
			RTF_EQ_INT(rtf_randfixedsum(&rng, 10, Us[k], u), 0);
			RTF_NEAR(sum(u, 10), Us[k], 1e-12);
			for (int i = 0; i < 10; i++) {
				RTF_ASSERT(u[i] >= 0);
				RTF_ASSERT(u[i] <= 1);
			}
		}
	RTF_EQ_INT(rtf_randfixedsum(&rng, 64, 40.0, u), 0);
	RTF_NEAR(sum(u, 64), 40.0, 1e-10);
	RTF_EQ_INT(rtf_randfixedsum(&rng, 3, 3.5, u), -EINVAL);
}

/* Uniform on {0 <= u_i <= 1, sum = U}: by symmetry every mean is U/n; for n = 2,
 * U = 1.5 the first coordinate is uniform on [0.5, 1]: P(u_1 < 0.75) = 1/2. */
RTF_TEST(randfixedsum_distribution)
{
	double u[8], m[8] = { 0 };
	uint64_t rng = 77;
	unsigned N = 20000;
	for (unsigned k = 0; k < N; k++) {
		rtf_randfixedsum(&rng, 8, 3.0, u);
		for (int i = 0; i < 8; i++)
			m[i] += u[i];
	}
	for (int i = 0; i < 8; i++)
		RTF_NEAR(m[i] / N, 3.0 / 8, 0.01);
	unsigned below = 0;
	for (unsigned k = 0; k < N; k++) {
		rtf_randfixedsum(&rng, 2, 1.5, u);
		RTF_ASSERT(u[0] >= 0.5 - 1e-12 && u[0] <= 1.0);
		below += u[0] < 0.75;
	}
	RTF_NEAR((double)below / N, 0.5, 0.015);
}

static const struct rtf_taskgen_opts base = {
	.n = 10, .util = 0.75, .method = RTF_UTIL_UUNIFAST_DISCARD, .dist = RTF_PERIOD_LOGUNIFORM,
	.period_min_ns = 10 * RTF_NS_PER_MS, .period_max_ns = RTF_NS_PER_S,
	.granularity_ns = RTF_NS_PER_US,
};

RTF_TEST(taskgen_rounding_tolerance)
{
	struct rtf_gen_task g[10];
	for (uint64_t s = 0; s < 300; s++) {
		struct rtf_taskgen_opts o = base;
		o.util = 0.2 + 0.8 * (double)(s % 9) / 8;
		o.constrained = s % 2;
		uint64_t rng = rtf_seed_mix(1, 0, s);
		RTF_EQ_INT(rtf_taskgen(&o, &rng, g), 0);
		double drawn = 0, tmin = 1e30;
		for (int i = 0; i < 10; i++) {
			drawn += g[i].u;
			RTF_CMP_INT(g[i].T, >=, o.period_min_ns);
			RTF_CMP_INT(g[i].T, <=, o.period_max_ns);
			RTF_EQ_INT(g[i].T % RTF_NS_PER_US, 0);
			RTF_EQ_INT(g[i].C, llround(g[i].u * (double)g[i].T) < 1
						   ? 1
						   : llround(g[i].u * (double)g[i].T));
			RTF_CMP_INT(g[i].D, >=, g[i].C);
			RTF_CMP_INT(g[i].D, <=, g[i].T);
			if (!o.constrained)
				RTF_EQ_INT(g[i].D, g[i].T);
			else
				RTF_ASSERT(g[i].D % RTF_NS_PER_US == 0 || g[i].D == g[i].C);
			tmin = fmin(tmin, (double)g[i].T);
		}
		RTF_NEAR(drawn, o.util, 1e-12);               /* before rounding: U */
		RTF_NEAR(rtf_gen_util(g, 10), o.util, 10.0 / tmin); /* stated tolerance */
	}
}

RTF_TEST(taskgen_deterministic_and_streams)
{
	struct rtf_gen_task a[10], b[10], c[10];
	struct rtf_taskgen_opts o = base;
	uint64_t r1 = rtf_seed_mix(3, 2, 5), r2 = rtf_seed_mix(3, 2, 5), r3 = rtf_seed_mix(3, 2, 6);
	RTF_EQ_INT(rtf_taskgen(&o, &r1, a), 0);
	RTF_EQ_INT(rtf_taskgen(&o, &r2, b), 0);
	RTF_EQ_INT(rtf_taskgen(&o, &r3, c), 0);
	RTF_ASSERT(memcmp(a, b, sizeof(a)) == 0);
	RTF_ASSERT(memcmp(a, c, sizeof(a)) != 0);
	RTF_ASSERT(rtf_seed_mix(3, 2, 5) != rtf_seed_mix(3, 5, 2));
	RTF_ASSERT(rtf_seed_mix(3, 0, 0) != rtf_seed_mix(4, 0, 0));
}

/* Log-uniform periods in [10 ms, 1 s]: the median is the geometric mean, 100 ms. */
RTF_TEST(taskgen_loguniform_periods)
{
	struct rtf_gen_task g[10];
	unsigned below = 0, N = 0;
	for (uint64_t s = 0; s < 2000; s++) {
		uint64_t rng = rtf_seed_mix(8, 0, s);
		struct rtf_taskgen_opts o = base;
		RTF_EQ_INT(rtf_taskgen(&o, &rng, g), 0);
		for (int i = 0; i < 10; i++, N++)
			below += g[i].T < 100 * RTF_NS_PER_MS;
	}
	RTF_NEAR((double)below / N, 0.5, 0.02);
}

RTF_TEST(periods_and_method_parse)
{
	struct rtf_taskgen_opts o = { 0 };
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_periods_parse("loguniform:10ms-1s", &o, &d), 0);
	RTF_EQ_INT(o.period_min_ns, 10 * RTF_NS_PER_MS);
	RTF_EQ_INT(o.period_max_ns, RTF_NS_PER_S);
	RTF_EQ_INT(o.dist, RTF_PERIOD_LOGUNIFORM);
	RTF_EQ_INT(rtf_periods_parse("uniform:1ms-2ms", &o, &d), 0);
	RTF_EQ_INT(o.dist, RTF_PERIOD_UNIFORM);
	RTF_CMP_INT(rtf_periods_parse("loguniform:10-1s", &o, &d), <, 0);
	RTF_HAS_STR(d.msg, "unit");
	RTF_CMP_INT(rtf_periods_parse("gauss:1ms-2ms", &o, &d), <, 0);
	RTF_CMP_INT(rtf_periods_parse("uniform:2ms-1ms", &o, &d), <, 0);
	enum rtf_util_method m;
	RTF_EQ_INT(rtf_util_method_parse("randfixedsum", &m, &d), 0);
	RTF_EQ_INT(m, RTF_UTIL_RANDFIXEDSUM);
	RTF_CMP_INT(rtf_util_method_parse("uunifast", &m, &d), <, 0);
}

/* ---- the command line ------------------------------------------------------- */

static char out[1 << 16];

/* a command line, its output into out */
#define sh(...) rtf_test_runf(out, sizeof(out), __VA_ARGS__)

RTF_TEST(cli_taskgen_file_loads)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	RTF_EQ_INT(sh("%s taskgen --tasks 8 --util 0.85 --seed 11 --output %s/a.yaml", rf, tmp), 0);
	RTF_HAS_STR(out, "realized");
	double realized = 0;
	const char *p = strstr(out, "realized ");
	RTF_ASSERT(p && sscanf(p, "realized %lf", &realized) == 1);
	RTF_NEAR(realized, 0.85, 8.0 / 10e6); /* 8 tasks x 1 ns / 10 ms */
	RTF_EQ_INT(sh("%s check %s/a.yaml --json", rf, tmp), 0);
	char *brace = strchr(out, '{');
	RTF_ASSERT(brace);
	struct jm doc;
	RTF_ASSERT(jm_parse(brace, &doc));
	RTF_NEAR(jm_get(&doc, "utilization")->num, realized, 1e-8);
	RTF_EQ_STR(jm_get(&doc, "scheduler")->str, "rm");
	struct jm *tasks = jm_get(&doc, "tasks");
	RTF_EQ_INT(tasks->n, 8);
	RTF_EQ_STR(jm_get(&tasks->items[0], "kind")->str, "load");
	struct jm *cpus = jm_get(&doc, "cpus");
	RTF_EQ_INT(cpus->n, 1);
	jm_free(&doc);
	/* the same options give the same file (but for the command line in its first
	 * line); another index gives another set */
	RTF_EQ_INT(sh("%s taskgen --tasks 8 --util 0.85 --seed 11 --output %s/b.yaml 2>&1 && "
		      "cd %s && tail -n +2 a.yaml > a2 && tail -n +2 b.yaml > b2 && cmp a2 b2",
		      rf, tmp, tmp),
		   0);
	RTF_EQ_INT(sh("%s taskgen --tasks 8 --util 0.85 --seed 11 --index 0,1 --output %s/c.yaml 2>&1"
		      " && cd %s && tail -n +2 c.yaml > c2 && ! cmp -s a2 c2",
		      rf, tmp, tmp),
		   0);
	/* an existing file is kept */
	RTF_EQ_INT(sh("%s taskgen --tasks 8 --util 0.85 --output %s/a.yaml", rf, tmp), 2);
	RTF_HAS_STR(out, "--force");
}

RTF_TEST(cli_taskgen_multiprocessor_and_options)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	RTF_EQ_INT(sh("%s taskgen --tasks 12 --util 3.1 --cpus 4 --method randfixedsum "
		      "--scheduler edf --deadlines constrained --bcet-ratio 0.5 "
		      "--periods uniform:5ms-50ms --granularity 1ms --duration 3s --name mp "
		      "--output %s/mp.yaml",
		      rf, tmp),
		   0);
	RTF_EQ_INT(sh("%s check %s/mp.yaml --json", rf, tmp), 0);
	char *brace = strchr(out, '{');
	struct jm doc;
	RTF_ASSERT(brace && jm_parse(brace, &doc));
	RTF_EQ_STR(jm_get(&doc, "name")->str, "mp");
	RTF_EQ_INT(jm_get(&doc, "duration_ns")->num, 3 * RTF_NS_PER_S);
	RTF_EQ_INT(jm_get(&doc, "cpus")->n, 4);
	RTF_NEAR(jm_get(&doc, "utilization")->num, 3.1, 12.0 / 5e6);
	struct jm *tasks = jm_get(&doc, "tasks");
	for (size_t i = 0; i < tasks->n; i++) {
		double T = jm_get(&tasks->items[i], "period_ns")->num;
		double D = jm_get(&tasks->items[i], "deadline_ns")->num;
		RTF_EQ_INT(fmod(T, 1e6), 0);
		RTF_ASSERT(D <= T);
	}
	jm_free(&doc);
	/* bad input: exit 2 with a message naming the option */
	RTF_EQ_INT(sh("%s taskgen --tasks 4 --util 5", rf), 2);
	RTF_HAS_STR(out, "--util");
	RTF_EQ_INT(sh("%s taskgen --tasks 4 --util 0.5 --method magic", rf), 2);
	RTF_HAS_STR(out, "magic");
	RTF_EQ_INT(sh("%s taskgen --tasks 4 --util 0.5 --periods loguniform:1s-1ms", rf), 2);
	RTF_EQ_INT(sh("%s taskgen --tasks 4 --util 2 --cpus 1", rf), 2);
	RTF_EQ_INT(sh("%s taskgen --tasks 4 --util 0.5 --scheduler nosuch", rf), 2);
	RTF_HAS_STR(out, "nosuch");
	RTF_EQ_INT(sh("%s taskgen --util 0.5", rf), 2);
	RTF_HAS_STR(out, "--tasks");
	RTF_EQ_INT(sh("%s taskgen --help", rf), 0);
	RTF_HAS_STR(out, "EXIT STATUS");
}

/* The experiment library in-process: the counts do not depend on the number of
 * threads, and the two shards of an experiment merge into the unsharded counts. */
static void exp_setup(struct rtf_experiment *e, struct rtf_diag *d)
{
	rtf_experiment_init(e);
	e->sets = 40;
	e->n = 5;
	e->seed = 9;
	RTF_EQ_INT(rtf_experiment_parse_util(e, "0.7:1.0:0.1"), 0);
	RTF_EQ_INT(e->steps, 4);
	RTF_EQ_INT(rtf_periods_parse(e->periods, &e->go, d), 0);
	RTF_EQ_INT(rtf_experiment_parse_tests(e, "rm-ll,rm-rta,edf,sim-rm", d), 0);
	e->go.n = e->n;
}

RTF_TEST(experiment_threads_and_shards)
{
	struct rtf_diag d = { .msg = "" };
	static struct rtf_experiment one, two, sh[2];
	exp_setup(&one, &d);
	exp_setup(&two, &d);
	RTF_EQ_INT(rtf_experiment_run(&one, 1, NULL, NULL, &d), 0);
	RTF_EQ_INT(rtf_experiment_run(&two, 2, NULL, NULL, &d), 0);
	const size_t cells = (size_t)one.steps * one.n_tests;
	long total = 0;
	for (size_t c = 0; c < cells; c++) {
		RTF_EQ_INT(one.acc[c], two.acc[c]);
		RTF_EQ_INT(one.und[c], two.und[c]);
		total += one.acc[c];
	}
	RTF_ASSERT(total > 0); /* U = 0.7 is accepted by the exact tests */
	long ll_last = one.acc[(one.steps - 1) * one.n_tests + 0];
	RTF_ASSERT(ll_last < (long)one.sets); /* the LL bound refuses some sets at U = 1 */
	for (unsigned k = 0; k < 2; k++) {
		exp_setup(&sh[k], &d);
		sh[k].sharded = true;
		sh[k].shard_i = k;
		sh[k].shard_n = 2;
		RTF_EQ_INT(rtf_experiment_run(&sh[k], 0, NULL, NULL, &d), 0);
	}
	for (unsigned r = 0; r < one.steps; r++)
		RTF_EQ_INT(sh[0].row_sets[r] + sh[1].row_sets[r], one.sets);
	for (size_t c = 0; c < cells; c++)
		RTF_EQ_INT(sh[0].acc[c] + sh[1].acc[c], one.acc[c]);
	rtf_experiment_fini(&one);
	rtf_experiment_fini(&two);
	rtf_experiment_fini(&sh[0]);
	rtf_experiment_fini(&sh[1]);
}

/* --cpus 2: the global tests and partitioned policies as columns. Structural
 * checks that hold for any draw: the same counts for 1 and 2 threads and for two
 * shards; fp-rta-guan accepts at least what fp-rta-bc does (Guan et al. dominate
 * BC); nothing is accepted above U = m; at U = 0.5 see below. */
static void exp_mp_setup(struct rtf_experiment *e, struct rtf_diag *d)
{
	rtf_experiment_init(e);
	e->sets = 30;
	e->n = 6;
	e->seed = 4;
	e->m = 2;
	e->horizon_k = 5;
	e->go.method = RTF_UTIL_RANDFIXEDSUM;
	RTF_EQ_INT(rtf_experiment_parse_util(e, "0.5:2.5:0.5"), 0);
	RTF_EQ_INT(rtf_periods_parse(e->periods, &e->go, d), 0);
	RTF_EQ_INT(rtf_experiment_parse_tests(e, "gfb,bak,bcl,edf-rta-bc,fp-rta-bc,fp-rta-guan,"
					      "pedf,pedf@worst-fit,rm-rta@best-fit,sim-edf,"
					      "sim-gfp,sim-pedf", d), 0);
	e->go.n = e->n;
}

RTF_TEST(experiment_multiprocessor_columns)
{
	struct rtf_diag d = { .msg = "" };
	static struct rtf_experiment one, two, sh[2];
	exp_mp_setup(&one, &d);
	exp_mp_setup(&two, &d);
	RTF_EQ_INT(rtf_experiment_run(&one, 1, NULL, NULL, &d), 0);
	RTF_EQ_INT(rtf_experiment_run(&two, 2, NULL, NULL, &d), 0);
	const unsigned nt = one.n_tests;
	RTF_EQ_INT(nt, 12);
	for (size_t c = 0; c < (size_t)one.steps * nt; c++)
		RTF_EQ_INT(one.acc[c], two.acc[c]);
	for (unsigned k = 0; k < 2; k++) {
		exp_mp_setup(&sh[k], &d);
		sh[k].sharded = true;
		sh[k].shard_i = k;
		sh[k].shard_n = 2;
		RTF_EQ_INT(rtf_experiment_run(&sh[k], 0, NULL, NULL, &d), 0);
	}
	for (size_t c = 0; c < (size_t)one.steps * nt; c++)
		RTF_EQ_INT(sh[0].acc[c] + sh[1].acc[c], one.acc[c]);
	/* steps: 0.5 1.0 1.5 2.0 2.5; columns in --tests order */
	for (unsigned r = 0; r < one.steps; r++) {
		const long *a = &one.acc[r * nt];
		RTF_CMP_INT(a[5], >=, a[4]); /* guan >= bc */
		if (r == 0) {
			/* U = 0.5 <= 2 - u_max: GFB passes every set, so the global EDF
			 * simulation meets every deadline; first-fit pedf puts it all on
			 * one CPU with U = 0.5 */
			RTF_EQ_INT(a[0], (long)one.sets);
			RTF_EQ_INT(a[9], (long)one.sets);
			RTF_EQ_INT(a[6], (long)one.sets);
		}
		if (r == 4) /* U = 2.5 > m */
			for (unsigned t = 0; t < nt; t++)
				RTF_EQ_INT(a[t], 0);
	}
	char line[1024];
	rtf_experiment_params_line(&one, line, sizeof(line));
	RTF_HAS_STR(line, " cpus=2");
	rtf_experiment_fini(&one);
	rtf_experiment_fini(&two);
	rtf_experiment_fini(&sh[0]);
	rtf_experiment_fini(&sh[1]);
}

/* --umax caps every task: randfixedsum and uunifast-discard both stay below it */
RTF_TEST(taskgen_umax_cap)
{
	struct rtf_taskgen_opts o = { .n = 8, .util = 2.0, .umax = 0.3,
				      .period_min_ns = 10 * RTF_NS_PER_MS,
				      .period_max_ns = 100 * RTF_NS_PER_MS,
				      .granularity_ns = RTF_NS_PER_US };
	struct rtf_gen_task t[8];
	for (int meth = 0; meth < 2; meth++) {
		o.method = meth ? RTF_UTIL_RANDFIXEDSUM : RTF_UTIL_UUNIFAST_DISCARD;
		o.util = meth ? 2.0 : 1.2; /* uunifast-discard rejects too often near 8 x 0.3 */
		for (uint64_t s = 1; s < 50; s++) {
			uint64_t rng = s;
			RTF_EQ_INT(rtf_taskgen(&o, &rng, t), 0);
			double sum = 0;
			for (unsigned i = 0; i < 8; i++) {
				RTF_ASSERT(t[i].u <= 0.3 + 1e-12);
				sum += t[i].u;
			}
			RTF_ASSERT(fabs(sum - o.util) < 1e-9);
		}
	}
	o.util = 2.5; /* 8 x 0.3 = 2.4 < 2.5: impossible (randfixedsum refuses U/umax > n) */
	uint64_t rng = 1;
	RTF_CMP_INT(rtf_taskgen(&o, &rng, t), <, 0);
}

RTF_TEST(experiment_bad_tests)
{
	struct rtf_diag d = { .msg = "" };
	static struct rtf_experiment e;
	rtf_experiment_init(&e);
	RTF_ASSERT(rtf_experiment_parse_tests(&e, "rm-ll,nosuch-rta", &d) < 0);
	RTF_HAS_STR(d.msg, "no scheduler 'nosuch'");
	struct rtf_diag d2 = { .msg = "" }, d3 = { .msg = "" };
	RTF_ASSERT(rtf_experiment_parse_tests(&e, "pedf@next-fit", &d2) < 0);
	RTF_HAS_STR(d2.msg, "unknown partitioning 'next-fit'");
	RTF_ASSERT(rtf_experiment_parse_tests(&e, "bcl@first-fit", &d3) < 0);
	RTF_HAS_STR(d3.msg, "a global test places no task");
	RTF_EQ_INT(rtf_experiment_parse_util(&e, "0:1:0.1"), -EINVAL);
	RTF_EQ_INT(rtf_experiment_parse_util(&e, "0.1:1:0.00001"), -ERANGE);
}

RTF_TEST(cli_output_is_0644_whatever_the_umask)
{
	char p[1024];
	snprintf(p, sizeof(p), "%s/gen-umask.yaml", rtf_test_tmpdir());
	RTF_EQ_INT(sh("umask 000 && '%s' taskgen --tasks 3 --util 0.5 --seed 1 --output '%s'",
		      rtf_test_rtframe(), p), 0);
	struct stat st;
	RTF_EQ_INT(stat(p, &st), 0);
	RTF_EQ_INT((int)(st.st_mode & 07777), 0644);
	RTF_EQ_INT(sh("umask 077 && '%s' taskgen --tasks 3 --util 0.5 --seed 1 --output '%s' --force",
		      rtf_test_rtframe(), p), 0);
	RTF_EQ_INT(stat(p, &st), 0);
	RTF_EQ_INT((int)(st.st_mode & 07777), 0644);
}

/* Seeds are 64 bits on every target, also where unsigned long has 32 (armhf). */
RTF_TEST(cli_seeds_above_32_bits)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	RTF_EQ_INT(sh("%s taskgen --tasks 3 --util 0.5 --seed 18446744073709551615 "
		      "--output %s/s.yaml && head -8 %s/s.yaml", rf, tmp, tmp), 0);
	RTF_HAS_STR(out, "(seed 18446744073709551615, index 0,0)");
	RTF_HAS_STR(out, "name: taskgen-n3-u0.5-s18446744073709551615");
	RTF_EQ_INT(sh("%s taskgen --tasks 3 --util 0.5 --seed 18446744073709551616", rf), 2);
	RTF_HAS_STR(out, "--seed");
	RTF_EQ_INT(sh("%s experiment --util 0.5:0.5:0.1 --sets 2 --tasks 3 --tests rm-ll "
		      "--seed 5000000000 --out %s/e.csv && grep -c seed=5000000000 %s/e.csv",
		      rf, tmp, tmp), 0);
	RTF_EQ_INT(sh("%s experiment --util 0.5:0.5:0.1 --sets 2 --tasks 3 --tests rm-ll "
		      "--seed -1", rf), 2);
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
