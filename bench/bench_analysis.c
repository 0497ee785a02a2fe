/* bench_analysis.c - analysed task sets per second through RTA + QPA.
 *
 * Workload (issue: >= 100 thousand task sets/s through RTA + QPA on two cores): a
 * pool of random 10-task sets (UUniFast-discard, periods log-uniform 10 ms - 1 s
 * rounded to 1 us, constrained deadlines D uniform in [C, T], total utilization
 * spread over 0.5 - 1.0 as in an acceptance-ratio experiment), generated first and
 * not timed. Timed: for every set, the rate-monotonic priority order, exact RTA and
 * QPA - the array core of rtf_analysis.h, no allocation - in an OpenMP loop with 1
 * thread and with all threads (OMP_NUM_THREADS or the cores). Also timed separately:
 * generating the sets (taskgen). Prints JSON lines with medians over --reps:
 *   {"bench": "analysis", "work": "rta+qpa", "threads": 2, "sets": N, "reps": 5,
 *    "median_s": s, "sets_per_s": x, "rta_schedulable": a, "qpa_schedulable": b}
 * Usage: bench_analysis [--reps N] [--sets N] [--tasks N]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "rtf_analysis.h"
#include "rtf_taskgen.h"
#include "rtf_time.h"

#define MAX_T 64

static double wall(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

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

/* RM order, RTA, QPA of one set; bit 0: RTA schedulable, bit 1: QPA schedulable. */
static int analyse(const struct rtf_gen_task *g, unsigned n)
{
	int64_t C[MAX_T], T[MAX_T], D[MAX_T];
	unsigned ord[MAX_T];
	for (unsigned i = 0; i < n; i++) { /* insertion sort by period: n is small */
		unsigned j = i;
		while (j > 0 && g[ord[j - 1]].T > g[i].T) {
			ord[j] = ord[j - 1];
			j--;
		}
		ord[j] = i;
	}
	for (unsigned i = 0; i < n; i++) {
		C[i] = g[ord[i]].C;
		T[i] = g[ord[i]].T;
		D[i] = g[ord[i]].D;
	}
	int r = rtf_rta(n, C, T, D, NULL, NULL, NULL, NULL);
	int q = rtf_qpa(n, C, T, D, 0, NULL, NULL);
	return (r == 1) | ((q == 1) << 1);
}

static double run(const struct rtf_gen_task *pool, unsigned sets, unsigned n, int threads,
		  long *rta_ok, long *qpa_ok)
{
	long a = 0, b = 0;
	double t0 = wall();
#pragma omp parallel for schedule(static) reduction(+ : a, b) num_threads(threads)
	for (unsigned s = 0; s < sets; s++) {
		int v = analyse(&pool[(size_t)s * n], n);
		a += v & 1;
		b += (v >> 1) & 1;
	}
	double dt = wall() - t0;
	*rta_ok = a;
	*qpa_ok = b;
	return dt;
}

int main(int argc, char **argv)
{
	unsigned reps = 5, sets = 200000, n = 10;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--reps") && i + 1 < argc)
			reps = (unsigned)atoi(argv[++i]);
		else if (!strcmp(argv[i], "--sets") && i + 1 < argc)
			sets = (unsigned)atoi(argv[++i]);
		else if (!strcmp(argv[i], "--tasks") && i + 1 < argc)
			n = (unsigned)atoi(argv[++i]);
		else {
			fprintf(stderr, "usage: bench_analysis [--reps N] [--sets N] [--tasks N]\n");
			return 2;
		}
	}
	if (reps < 1 || reps > 100 || n < 1 || n > MAX_T || sets < 1) {
		fprintf(stderr, "bench_analysis: bad arguments\n");
		return 2;
	}
	struct rtf_gen_task *pool = malloc((size_t)sets * n * sizeof(*pool));
	if (!pool)
		return 1;
	struct rtf_taskgen_opts go = { .n = n, .method = RTF_UTIL_UUNIFAST_DISCARD,
				       .dist = RTF_PERIOD_LOGUNIFORM,
				       .period_min_ns = 10 * RTF_NS_PER_MS,
				       .period_max_ns = RTF_NS_PER_S,
				       .granularity_ns = RTF_NS_PER_US, .constrained = true };
	int max_threads = 1;
#ifdef _OPENMP
	max_threads = omp_get_max_threads();
#endif
	double tg[100];
	for (unsigned r = 0; r < reps; r++) {
		double t0 = wall();
		int bad = 0;
#pragma omp parallel for schedule(static) firstprivate(go) reduction(| : bad)
		for (unsigned s = 0; s < sets; s++) {
			go.util = 0.5 + 0.5 * (double)(s % 11) / 10.0;
			uint64_t rng = rtf_seed_mix(7, s % 11, s);
			bad |= rtf_taskgen(&go, &rng, &pool[(size_t)s * n]) < 0;
		}
		tg[r] = wall() - t0;
		if (bad) {
			fprintf(stderr, "bench_analysis: taskgen failed\n");
			return 1;
		}
	}
	double mg = median(tg, reps);
	printf("{\"bench\": \"analysis\", \"work\": \"taskgen\", \"threads\": %d, \"tasks\": %u, "
	       "\"sets\": %u, \"reps\": %u, \"median_s\": %.6f, \"sets_per_s\": %.0f}\n",
	       max_threads, n, sets, reps, mg, (double)sets / mg);
	int tcounts[2] = { 1, max_threads };
	for (int k = 0; k < (max_threads > 1 ? 2 : 1); k++) {
		double t[100];
		long a = 0, b = 0;
		for (unsigned r = 0; r < reps; r++)
			t[r] = run(pool, sets, n, tcounts[k], &a, &b);
		double m = median(t, reps);
		printf("{\"bench\": \"analysis\", \"work\": \"rta+qpa\", \"threads\": %d, "
		       "\"tasks\": %u, \"sets\": %u, \"reps\": %u, \"median_s\": %.6f, "
		       "\"sets_per_s\": %.0f, \"rta_schedulable\": %ld, \"qpa_schedulable\": %ld}\n",
		       tcounts[k], n, sets, reps, m, (double)sets / m, a, b);
		fflush(stdout);
	}
	free(pool);
	return 0;
}
