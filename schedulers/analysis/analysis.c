/* analysis.c - schedulability analysis: the array core and the task-set driver.
 *
 * See rtf_analysis.h for the tests, their kinds and the verdict rules. The core
 * functions (top half) are pure and allocation-free; they are what experiments and
 * bench/bench_analysis.c call millions of times. The driver (bottom half) groups an
 * assigned set by CPU, picks the tests from the scheduler plugin's flags, and writes
 * the text and JSON reports of `rtframe check`.
 *
 * Integer arithmetic throughout (ns); every product or sum that could overflow
 * int64 is checked (__builtin_*_overflow) and treated as "too large" — a response
 * that exceeds its deadline, or an inconclusive QPA — never as a wrapped value.
 */
#include "rtf_fixed_prio.h"
#include "rtf_analysis.h"

#include <limits.h>

#include "rtf_core.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_global.h"
#include "rtf_json.h"
#include "rtf_time.h"
#include "rtf_wide.h" /* exact 64x64 products */

/* ---- fast core -------------------------------------------------------------- */

static inline int64_t ceil_div(int64_t a, int64_t b) /* a >= 0, b > 0 */
{
	return a / b + (a % b != 0);
}

/* Unbounded unsigned integers as little-endian 32-bit limbs, just enough for the exact
 * fallback of rtf_util_cmp1: multiply by a 64-bit value, add, compare. */
struct big {
	uint32_t *d;
	size_t n, cap;
};

static int big_reserve(struct big *b, size_t n)
{
	if (n <= b->cap)
		return 0;
	size_t cap = b->cap ? b->cap : 8;
	while (cap < n)
		cap *= 2;
	uint32_t *d = realloc(b->d, cap * sizeof(*d));
	if (!d)
		return -ENOMEM;
	memset(d + b->cap, 0, (cap - b->cap) * sizeof(*d));
	b->d = d;
	b->cap = cap;
	return 0;
}

/* r = a * m (r may be a: each limb is read before it is written) */
static int big_mul(struct big *r, const struct big *a, uint64_t m)
{
	size_t n = a->n;
	if (big_reserve(r, n + 3) < 0)
		return -ENOMEM;
	uint64_t carry = 0; /* t >> 32 <= ((2^32 - 1)(2^64 - 1) + 2^64 - 1) >> 32 < 2^64 */
	for (size_t i = 0; i < n; i++) {
		struct rtf__u128 t = rtf__mul64(a->d[i], m); /* t += carry */
		t.lo += carry;
		t.hi += t.lo < carry;
		r->d[i] = (uint32_t)t.lo;
		carry = (t.hi << 32) | (t.lo >> 32);
	}
	size_t k = n;
	for (; carry; carry >>= 32)
		r->d[k++] = (uint32_t)carry;
	for (size_t i = k; i < r->n; i++)
		r->d[i] = 0;
	r->n = k;
	while (r->n && !r->d[r->n - 1])
		r->n--;
	return 0;
}

/* r += a */
static int big_add(struct big *r, const struct big *a)
{
	size_t n = (r->n > a->n ? r->n : a->n) + 1;
	if (big_reserve(r, n) < 0)
		return -ENOMEM;
	uint64_t c = 0;
	for (size_t i = 0; i < n; i++) {
		c += (uint64_t)r->d[i] + (i < a->n ? a->d[i] : 0);
		r->d[i] = (uint32_t)c;
		c >>= 32;
	}
	r->n = n;
	while (r->n && !r->d[r->n - 1])
		r->n--;
	return 0;
}

static int big_cmp(const struct big *a, const struct big *b)
{
	if (a->n != b->n)
		return a->n < b->n ? -1 : 1;
	for (size_t i = a->n; i-- > 0;)
		if (a->d[i] != b->d[i])
			return a->d[i] < b->d[i] ? -1 : 1;
	return 0;
}

/* sum C_i/T_i against 1 as fractions num/den with unbounded integers:
 * num/den + C/T = (num T + C den) / (den T). -2 when out of memory. */
static int util_cmp1_big(unsigned n, const int64_t *C, const int64_t *T)
{
	struct big num = { 0 }, den = { 0 }, t = { 0 };
	int r = -2;
	if (big_reserve(&den, 2) < 0)
		goto out;
	den.d[0] = 1;
	den.n = 1;
	for (unsigned i = 0; i < n; i++) {
		if (big_mul(&num, &num, (uint64_t)T[i]) < 0 ||
		    big_mul(&t, &den, (uint64_t)C[i]) < 0 || big_add(&num, &t) < 0 ||
		    big_mul(&den, &den, (uint64_t)T[i]) < 0)
			goto out;
	}
	r = big_cmp(&num, &den);
out:
	free(num.d);
	free(den.d);
	free(t.d);
	return r;
}

int rtf_util_cmp1(unsigned n, const int64_t *C, const int64_t *T)
{
	/* Exact when lcm(T) <= 2^62: U <= 1 <=> sum C_i (L / T_i) <= L. */
	const int64_t lim = INT64_C(1) << 62;
	int64_t L = 1;
	int exact = 1;
	for (unsigned i = 0; i < n; i++) {
		if (T[i] <= 0)
			return 1;
		if (C[i] > T[i])
			return 1; /* one task alone exceeds the processor */
		if (!exact)
			continue;
		int64_t g = rtf__gcd64(L, T[i]), m;
		if (__builtin_mul_overflow(L / g, T[i], &m) || m > lim)
			exact = 0;
		else
			L = m;
	}
	if (exact) {
		struct rtf__u128 s = { 0, 0 };
		for (unsigned i = 0; i < n; i++)
			rtf__u128_addmul(&s, (uint64_t)C[i], (uint64_t)(L / T[i]));
		return rtf__u128_cmp64(s, (uint64_t)L);
	}
	/* lcm(T) > 2^62. Far from 1 the long double sum decides (its error is below
	 * n 2^-63, far under the margin for any n this code sees); near 1 only exact
	 * fractions do: U = 1 + 1/L is not 1. */
	long double u = 0;
	for (unsigned i = 0; i < n; i++)
		u += (long double)C[i] / (long double)T[i];
	if (fabsl(u - 1.0L) > 1e-9L)
		return u < 1.0L ? -1 : 1;
	int r = util_cmp1_big(n, C, T);
	if (r == -2) /* out of memory: the conservative answer (not schedulable) */
		return 1;
	return r;
}

double rtf_ll_bound(unsigned n)
{
	if (n <= 1)
		return 1.0;
	return (double)n * (pow(2.0, 1.0 / (double)n) - 1.0);
}

bool rtf_hyperbolic_test(unsigned n, const int64_t *C, const int64_t *T)
{
	double p = 1.0;
	for (unsigned i = 0; i < n; i++)
		p *= (double)C[i] / (double)T[i] + 1.0;
	return p <= 2.0;
}

int rtf_rta(unsigned n, const int64_t *C, const int64_t *T, const int64_t *D,
	    const int64_t *J, const int64_t *B, const int *rank, int64_t *R)
{
	int ok = 1;
	for (unsigned i = 0; i < n; i++) {
		const int64_t Bi = B ? B[i] : 0, Ji = J ? J[i] : 0;
		int64_t base = C[i] + Bi, w = base, Ri = RTF_RESPONSE_NONE;
		int overflow = 0;
		for (unsigned j = 0; j < n; j++) {
			if (j == i || (rank ? rank[j] > rank[i] : j > i))
				continue;
			overflow |= __builtin_add_overflow(w, C[j], &w);
		}
		while (!overflow && w <= D[i] - Ji) {
			int64_t nw = base;
			for (unsigned j = 0; j < n && !overflow; j++) {
				if (j == i || (rank ? rank[j] > rank[i] : j > i))
					continue;
				int64_t a = w + (J ? J[j] : 0), term;
				overflow |= __builtin_mul_overflow(ceil_div(a, T[j]), C[j], &term);
				overflow |= __builtin_add_overflow(nw, term, &nw);
			}
			if (overflow)
				break;
			if (nw == w) {
				Ri = w + Ji; /* response includes the task's own jitter */
				break;
			}
			w = nw;
		}
		if (Ri == RTF_RESPONSE_NONE) {
			ok = 0;
			if (!R)
				return 0;
		}
		if (R)
			R[i] = Ri;
	}
	return ok;
}

int64_t rtf_edf_demand(unsigned n, const int64_t *C, const int64_t *T, const int64_t *D,
		       int64_t t)
{
	int64_t h = 0;
	for (unsigned i = 0; i < n; i++) {
		if (D[i] > t)
			continue;
		int64_t jobs = (t - D[i]) / T[i] + 1, term;
		if (__builtin_mul_overflow(jobs, C[i], &term) || __builtin_add_overflow(h, term, &h))
			return INT64_MAX;
	}
	return h;
}

int64_t rtf_busy_period(unsigned n, const int64_t *C, const int64_t *T, unsigned max_iter)
{
	int64_t w = 0;
	for (unsigned i = 0; i < n; i++)
		if (__builtin_add_overflow(w, C[i], &w))
			return -1;
	if (w == 0)
		return 0;
	for (unsigned it = 0; it < max_iter; it++) {
		int64_t nw = 0;
		for (unsigned i = 0; i < n; i++) {
			int64_t term;
			if (__builtin_mul_overflow(ceil_div(w, T[i]), C[i], &term) ||
			    __builtin_add_overflow(nw, term, &nw))
				return -1;
		}
		if (nw == w)
			return w;
		w = nw;
	}
	return -1;
}

/* Largest absolute deadline D_i + k T_i (k >= 0) that is <= x; -1 when none. */
static int64_t deadline_at_or_before(unsigned n, const int64_t *T, const int64_t *D, int64_t x)
{
	int64_t best = -1;
	for (unsigned i = 0; i < n; i++) {
		if (D[i] > x)
			continue;
		int64_t d = D[i] + (x - D[i]) / T[i] * T[i];
		if (d > best)
			best = d;
	}
	return best;
}

#define RTF_QPA_BUSY_ITER 1000000u

int rtf_qpa(unsigned n, const int64_t *C, const int64_t *T, const int64_t *D, int64_t B,
	    int64_t *L_ns, int64_t *witness_ns)
{
	int64_t dummy;
	if (!witness_ns)
		witness_ns = &dummy;
	if (!L_ns)
		L_ns = &dummy;
	*L_ns = 0;
	*witness_ns = 0;
	if (n == 0)
		return 1;
	int64_t dmin = INT64_MAX, dmax = 0;
	for (unsigned i = 0; i < n; i++) {
		if (C[i] + B > D[i]) { /* one job alone does not fit its deadline */
			*witness_ns = D[i];
			return 0;
		}
		if (D[i] < dmin)
			dmin = D[i];
		if (D[i] > dmax)
			dmax = D[i];
	}
	int cmp = rtf_util_cmp1(n, C, T);
	if (cmp > 0)
		return 0;
	/* L_a (George, Rivierre & Spuri 1996); only for U < 1. */
	long double la = -1;
	if (cmp < 0) {
		long double u = 0, s = 0;
		for (unsigned i = 0; i < n; i++) {
			long double ui = (long double)C[i] / (long double)T[i];
			u += ui;
			s += (long double)(T[i] - D[i]) * ui;
		}
		la = u < 1.0L ? s / (1.0L - u) : -1;
		if (la >= 0 && la < (long double)dmax)
			la = (long double)dmax;
		if (la > (long double)(INT64_C(1) << 62))
			la = -1;
	}
	/* Near U = 1 the interval is long, finding L_b slow and QPA's steps short
	 * (h(t) ~ U t). A violation, if any, is then usually near the start: scan the
	 * first deadlines in increasing order before that. A violation anywhere proves
	 * the set unschedulable, so the answer is the same; only a set that fails is
	 * found faster. */
	if (la < 0 || la / 64 > (long double)dmax) {
		int64_t t = 0;
		for (unsigned step = 0; step < 4096; step++) {
			int64_t next = INT64_MAX; /* the smallest deadline > t */
			for (unsigned i = 0; i < n; i++) {
				int64_t d = D[i] > t ? D[i] : D[i] + ((t - D[i]) / T[i] + 1) * T[i];
				if (d < next)
					next = d;
			}
			if (la >= 0 && (long double)next > la)
				break;
			t = next;
			int64_t h = rtf_edf_demand(n, C, T, D, t);
			if (h != INT64_MAX && __builtin_add_overflow(h, B, &h))
				h = INT64_MAX;
			if (h > t) {
				*L_ns = la >= 0 ? (int64_t)ceill(la) : 0;
				*witness_ns = t;
				return 0;
			}
		}
	}
	/* L_b, the synchronous busy period; stop early once it passes L_a. */
	int64_t L = la >= 0 ? (int64_t)ceill(la) : -1;
	{
		int64_t w = 0;
		int ok = 1;
		for (unsigned i = 0; i < n; i++)
			ok &= !__builtin_add_overflow(w, C[i], &w);
		unsigned it = 0;
		while (ok && (L < 0 || w < L) && it++ < RTF_QPA_BUSY_ITER) {
			int64_t nw = 0;
			for (unsigned i = 0; i < n && ok; i++) {
				int64_t term;
				ok &= !__builtin_mul_overflow(ceil_div(w, T[i]), C[i], &term);
				ok &= !__builtin_add_overflow(nw, term, &nw);
			}
			if (!ok)
				break;
			if (nw == w) {
				if (L < 0 || w < L)
					L = w;
				break;
			}
			w = nw;
		}
	}
	if (L < 0)
		return -1;
	/* Deadlines after the synchronous busy period need no check (Spuri 1996), so L
	 * may be below D_max; a single job's C + B <= D was checked above. */
	*L_ns = L;
	/* QPA loop (Zhang & Burns 2009, Theorem 5) on h'(t) = h(t) + B. */
	int64_t t = deadline_at_or_before(n, T, D, L);
	while (t >= dmin) {
		int64_t h = rtf_edf_demand(n, C, T, D, t);
		if (h != INT64_MAX && __builtin_add_overflow(h, B, &h))
			h = INT64_MAX;
		if (h > t) {
			*witness_ns = deadline_at_or_before(n, T, D, t);
			return 0;
		}
		if (h <= dmin)
			return 1;
		if (h < t)
			t = h;
		else
			t = deadline_at_or_before(n, T, D, t - 1);
	}
	return 1;
}

static void densities(unsigned n, const int64_t *C, const int64_t *T, const int64_t *D,
		      long double *sum, long double *max)
{
	*sum = 0;
	*max = 0;
	for (unsigned i = 0; i < n; i++) {
		int64_t w = D[i] < T[i] ? D[i] : T[i];
		long double l = w > 0 ? (long double)C[i] / (long double)w : INFINITY;
		*sum += l;
		if (l > *max)
			*max = l;
	}
}

int rtf_gfb_edf(unsigned n, const int64_t *C, const int64_t *T, const int64_t *D, unsigned m,
		double *lhs, double *rhs)
{
	long double s, mx;
	densities(n, C, T, D, &s, &mx);
	long double r = (long double)m - (long double)(m ? m - 1 : 0) * mx;
	if (lhs)
		*lhs = (double)s;
	if (rhs)
		*rhs = (double)r;
	return mx <= 1.0L && s <= r;
}

int rtf_bcl_dm(unsigned n, const int64_t *C, const int64_t *T, const int64_t *D, unsigned m,
	       double *lhs, double *rhs)
{
	long double s, mx;
	densities(n, C, T, D, &s, &mx);
	long double r = (long double)m / 2.0L * (1.0L - mx) + mx;
	if (lhs)
		*lhs = (double)s;
	if (rhs)
		*rhs = (double)r;
	return mx <= 1.0L && s <= r;
}

/* ---- reports ---------------------------------------------------------------- */

const char *rtf_verdict_name(enum rtf_verdict v)
{
	switch (v) {
	case RTF_VERDICT_PASS: return "pass";
	case RTF_VERDICT_FAIL: return "fail";
	default: return "inconclusive";
	}
}

const char *rtf_test_kind_name(enum rtf_test_kind k)
{
	switch (k) {
	case RTF_TEST_EXACT: return "exact";
	case RTF_TEST_NECESSARY: return "necessary";
	default: return "sufficient";
	}
}

const char *rtf_schedulable_name(enum rtf_schedulable s)
{
	switch (s) {
	case RTF_SCHEDULABLE_YES: return "yes";
	case RTF_SCHEDULABLE_NO: return "no";
	default: return "unknown";
	}
}

int rtf_check_report_init(struct rtf_check_report *rep, unsigned n_tasks)
{
	memset(rep, 0, sizeof(*rep));
	rep->n_tasks = n_tasks;
	rep->response_ns = malloc((n_tasks ? n_tasks : 1) * sizeof(*rep->response_ns));
	if (!rep->response_ns)
		return -ENOMEM;
	rep->blocking_ns = malloc((n_tasks ? n_tasks : 1) * sizeof(*rep->blocking_ns));
	if (!rep->blocking_ns) {
		free(rep->response_ns);
		rep->response_ns = NULL;
		return -ENOMEM;
	}
	for (unsigned i = 0; i < n_tasks; i++) {
		rep->response_ns[i] = RTF_RESPONSE_NA;
		rep->blocking_ns[i] = RTF_RESPONSE_NA;
	}
	return 0;
}

void rtf_check_report_free(struct rtf_check_report *rep)
{
	free(rep->response_ns);
	free(rep->blocking_ns);
	free(rep->tests);
	memset(rep, 0, sizeof(*rep));
}

struct rtf_check_test *rtf_check_report_add(struct rtf_check_report *rep, const char *name,
					    enum rtf_test_kind kind, enum rtf_verdict verdict,
					    int cpu, const char *fmt, ...)
{
	if (rep->n_tests == rep->cap_tests) {
		unsigned cap = rep->cap_tests ? 2 * rep->cap_tests : 8;
		struct rtf_check_test *t = realloc(rep->tests, cap * sizeof(*t));
		if (!t)
			return NULL;
		rep->tests = t;
		rep->cap_tests = cap;
	}
	struct rtf_check_test *t = &rep->tests[rep->n_tests++];
	memset(t, 0, sizeof(*t));
	snprintf(t->name, sizeof(t->name), "%s", name);
	t->kind = kind;
	t->verdict = verdict;
	t->cpu = cpu;
	t->value = NAN;
	t->bound = NAN;
	t->utilization = NAN;
	if (fmt) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(t->detail, sizeof(t->detail), fmt, ap);
		va_end(ap);
	}
	return t;
}

void rtf_check_report_conclude(struct rtf_check_report *rep)
{
	/* Per group (cpu id; all global tests form one group): yes if some sufficient or
	 * exact test passes, no if some exact or necessary test fails. */
	int any_no = 0, all_yes = rep->n_tests > 0;
	for (unsigned i = 0; i < rep->n_tests; i++) {
		const struct rtf_check_test *t = &rep->tests[i];
		if (t->verdict == RTF_VERDICT_FAIL && t->kind != RTF_TEST_SUFFICIENT)
			any_no = 1;
	}
	for (unsigned i = 0; i < rep->n_tests && all_yes; i++) {
		int cpu = rep->tests[i].cpu, yes = 0;
		for (unsigned j = 0; j < rep->n_tests; j++)
			if (rep->tests[j].cpu == cpu && rep->tests[j].verdict == RTF_VERDICT_PASS)
				yes = 1;
		all_yes &= yes;
	}
	rep->schedulable = any_no    ? RTF_SCHEDULABLE_NO
			   : all_yes ? RTF_SCHEDULABLE_YES
				     : RTF_SCHEDULABLE_UNKNOWN;
}

/* ---- the driver ------------------------------------------------------------- */

struct group {
	int cpu;                /* -1: global */
	unsigned n;
	unsigned *idx;          /* task indices */
};

struct arrays {
	int64_t *C, *T, *D, *J, *B, *R;
	int *rank;
};

static int in_cpus(const struct rtf_taskset *set, int cpu)
{
	for (unsigned i = 0; i < set->n_cpus; i++)
		if (set->cpus[i] == cpu)
			return 1;
	return 0;
}

static int group_cpu_of(const struct rtf_taskset *set, const struct rtf_task *t)
{
	if (t->as.cpu >= 0)
		return t->as.cpu;
	if (set->n_cpus <= 1)
		return set->n_cpus ? set->cpus[0] : 0;
	return -1;
}

/* C is suspension-oblivious: a body's self-suspension counts as execution (in the
 * task's own demand and in its interference on others). B comes from the bodies
 * (blocking.c) plus the `blocking:` key; an unbounded one is returned in *unb. */
static void fill_arrays(const struct rtf_taskset *set, const struct group *g, struct arrays *a,
			bool edf, struct rtf_check_report *rep, unsigned *unb, unsigned *unb_res)
{
	*unb = UINT_MAX;
	for (unsigned k = 0; k < g->n; k++) {
		const struct rtf_task *t = &set->tasks[g->idx[k]];
		a->C[k] = t->wcet_ns + rtf__body_suspend_ns(t);
		a->T[k] = t->period_ns;
		a->D[k] = t->deadline_ns;
		a->J[k] = t->jitter_ns;
		a->B[k] = t->blocking_ns;
		a->rank[k] = t->as.rank;
		if (!set->n_resources)
			continue;
		unsigned why = 0;
		int64_t b = rtf_blocking_total(set, g->idx[k], edf, &why);
		rep->blocking_ns[g->idx[k]] = b;
		if (b == RTF_BLOCKING_UNBOUNDED) {
			b = t->deadline_ns; /* R = C + B > D: no response within the deadline */
			if (*unb == UINT_MAX) {
				*unb = g->idx[k];
				*unb_res = why;
			}
		}
		a->B[k] = b;
	}
}

static void fmt_ns(int64_t ns, char *buf, size_t len)
{
	rtf_duration_human(ns, buf, len);
}

/* Reasons a group's tests cannot run at all; "" when they can. */
static void group_blocker(const struct rtf_taskset *set, const struct group *g, int shared,
			  char *why, size_t len)
{
	why[0] = 0;
	if (shared) {
		snprintf(why, len,
			 "pinned and unpinned tasks share the set's CPUs; no test models mixed "
			 "placement");
		return;
	}
	for (unsigned k = 0; k < g->n; k++) {
		const struct rtf_task *t = &set->tasks[g->idx[k]];
		if (t->wcet_ns <= 0) {
			snprintf(why, len, "task '%s' gives no wcet", t->name);
			return;
		}
		if (t->period_ns <= 0 || t->deadline_ns <= 0) {
			snprintf(why, len, "task '%s' has no period or deadline", t->name);
			return;
		}
		if (t->deadline_ns > t->period_ns) {
			snprintf(why, len, "task '%s' has deadline > period; the tests assume D <= T",
				 t->name);
			return;
		}
	}
}

static struct rtf_check_test *add_group_test(struct rtf_check_report *rep, const char *name,
					     enum rtf_test_kind kind, enum rtf_verdict v,
					     const struct group *g, double u, double value,
					     double bound, const char *fmt, ...)
	__attribute__((format(printf, 9, 10)));

static struct rtf_check_test *add_group_test(struct rtf_check_report *rep, const char *name,
					     enum rtf_test_kind kind, enum rtf_verdict v,
					     const struct group *g, double u, double value,
					     double bound, const char *fmt, ...)
{
	struct rtf_check_test *t = rtf_check_report_add(rep, name, kind, v, g->cpu, NULL);
	if (!t)
		return NULL;
	t->n_tasks = g->n;
	t->utilization = u;
	t->value = value;
	t->bound = bound;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(t->detail, sizeof(t->detail), fmt, ap);
	va_end(ap);
	return t;
}

/* First pair (i before j in priority) that breaks "shorter key, higher priority":
 * returns 1 and the pair when key_i < key_j but rank_i >= rank_j (or equal keys
 * are fine; equal ranks need equal keys). */
static int order_broken(unsigned n, const int64_t *key, const int *rank, unsigned *bi,
			unsigned *bj)
{
	for (unsigned i = 0; i < n; i++)
		for (unsigned j = 0; j < n; j++)
			if (key[i] < key[j] && rank[i] >= rank[j]) {
				*bi = i;
				*bj = j;
				return 1;
			}
	return 0;
}

static void fp_partition(const struct rtf_taskset *set, const struct group *g,
			 struct arrays *a, struct rtf_check_report *rep)
{
	const unsigned n = g->n;
	double u = 0;
	for (unsigned k = 0; k < n; k++)
		u += (double)a->C[k] / (double)a->T[k];
	int implicit = 1, jb = 0, ranked = 1;
	unsigned dk = 0, jk = 0, rk = 0;
	for (unsigned k = 0; k < n; k++) {
		if (a->D[k] != a->T[k] && implicit) {
			implicit = 0;
			dk = k;
		}
		if ((a->J[k] || a->B[k]) && !jb) {
			jb = 1;
			jk = k;
		}
		if (a->rank[k] < 0 && ranked) {
			ranked = 0;
			rk = k;
		}
	}
	char why[224] = "";
	unsigned bi = 0, bj = 0;
	if (!ranked)
		snprintf(why, sizeof(why), "the plugin gave task '%s' no priority rank",
			 set->tasks[g->idx[rk]].name);
	else if (!implicit)
		snprintf(why, sizeof(why), "task '%s' has deadline < period; the bound assumes D = T",
			 set->tasks[g->idx[dk]].name);
	else if (jb)
		snprintf(why, sizeof(why),
			 "task '%s' has release jitter or blocking, which the bound ignores",
			 set->tasks[g->idx[jk]].name);
	else if (order_broken(n, a->T, a->rank, &bi, &bj))
		snprintf(why, sizeof(why),
			 "priorities are not rate-monotonic ('%s' has the shorter period but not "
			 "the higher priority than '%s')",
			 set->tasks[g->idx[bi]].name, set->tasks[g->idx[bj]].name);
	if (why[0]) {
		add_group_test(rep, "liu-layland", RTF_TEST_SUFFICIENT, RTF_VERDICT_INCONCLUSIVE, g,
			       u, NAN, NAN, "%s", why);
		add_group_test(rep, "hyperbolic", RTF_TEST_SUFFICIENT, RTF_VERDICT_INCONCLUSIVE, g,
			       u, NAN, NAN, "%s", why);
	} else {
		double b = rtf_ll_bound(n);
		int ok = u <= b;
		add_group_test(rep, "liu-layland", RTF_TEST_SUFFICIENT,
			       ok ? RTF_VERDICT_PASS : RTF_VERDICT_FAIL, g, u, u, b,
			       "U = %.4f %s %.4f = n(2^(1/n) - 1), n = %u", u, ok ? "<=" : ">", b, n);
		double p = 1;
		for (unsigned k = 0; k < n; k++)
			p *= (double)a->C[k] / (double)a->T[k] + 1.0;
		ok = rtf_hyperbolic_test(n, a->C, a->T);
		add_group_test(rep, "hyperbolic", RTF_TEST_SUFFICIENT,
			       ok ? RTF_VERDICT_PASS : RTF_VERDICT_FAIL, g, u, p, 2.0,
			       "prod(u_i + 1) = %.4f %s 2", p, ok ? "<=" : ">");
	}
	if (!ranked) {
		add_group_test(rep, "rta", RTF_TEST_EXACT, RTF_VERDICT_INCONCLUSIVE, g, u, NAN, NAN,
			       "%s", why);
		return;
	}
	int ok = rtf_rta(n, a->C, a->T, a->D, a->J, a->B, a->rank, a->R);
	char detail[224] = "every response time is within its deadline";
	double worst = 0;
	for (unsigned k = 0; k < n; k++) {
		rep->response_ns[g->idx[k]] = a->R[k];
		if (a->R[k] >= 0 && (double)a->R[k] / (double)a->D[k] > worst)
			worst = (double)a->R[k] / (double)a->D[k];
	}
	if (!ok) {
		for (unsigned k = 0; k < n; k++)
			if (a->R[k] == RTF_RESPONSE_NONE) {
				char d[32];
				fmt_ns(a->D[k], d, sizeof(d));
				snprintf(detail, sizeof(detail),
					 "task '%s' has no response time within its deadline %s",
					 set->tasks[g->idx[k]].name, d);
				break;
			}
	}
	add_group_test(rep, "rta", RTF_TEST_EXACT, ok ? RTF_VERDICT_PASS : RTF_VERDICT_FAIL, g, u,
		       ok ? worst : NAN, ok ? 1.0 : NAN, "%s", detail);
}

static void edf_partition(const struct rtf_taskset *set, const struct group *g,
			  struct arrays *a, struct rtf_check_report *rep)
{
	const unsigned n = g->n;
	double u = 0;
	int implicit = 1;
	int64_t bmax = 0;
	for (unsigned k = 0; k < n; k++) {
		u += (double)a->C[k] / (double)a->T[k];
		if (a->D[k] != a->T[k] || a->J[k])
			implicit = 0;
		if (a->B[k] > bmax)
			bmax = a->B[k];
		/* Release jitter J: the demand of a job released up to J late, by its
		 * deadline, is that of a deadline D - J (Spuri 1996). */
		a->D[k] -= a->J[k];
	}
	int cmp = rtf_util_cmp1(n, a->C, a->T);
	if (implicit && !bmax)
		add_group_test(rep, "edf-utilization", RTF_TEST_EXACT,
			       cmp <= 0 ? RTF_VERDICT_PASS : RTF_VERDICT_FAIL, g, u, u, 1.0,
			       "U = %.4f %s 1 (implicit deadlines: exact, Liu & Layland 1973)", u,
			       cmp <= 0 ? "<=" : ">");
	else if (cmp > 0)
		add_group_test(rep, "edf-utilization", RTF_TEST_NECESSARY, RTF_VERDICT_FAIL, g, u, u,
			       1.0, "U = %.4f > 1", u);
	else
		add_group_test(rep, "edf-utilization", RTF_TEST_NECESSARY, RTF_VERDICT_INCONCLUSIVE,
			       g, u, u, 1.0,
			       "U = %.4f <= 1 is only necessary with %s; see qpa", u,
			       bmax ? "blocking" : "deadlines shorter than periods or jitter");
	int64_t L = 0, wit = 0;
	for (unsigned k = 0; k < n; k++)
		if (a->D[k] <= 0) {
			add_group_test(rep, "qpa", RTF_TEST_EXACT, RTF_VERDICT_FAIL, g, u, NAN, NAN,
				       "task '%s' has release jitter >= its deadline",
				       set->tasks[g->idx[k]].name);
			return;
		}
	int r = rtf_qpa(n, a->C, a->T, a->D, bmax, &L, &wit);
	char l[32], w[32];
	fmt_ns(L, l, sizeof(l));
	fmt_ns(wit, w, sizeof(w));
	enum rtf_test_kind kind = bmax ? RTF_TEST_SUFFICIENT : RTF_TEST_EXACT;
	if (r > 0)
		add_group_test(rep, "qpa", kind, RTF_VERDICT_PASS, g, u, (double)L, NAN,
			       "processor demand h(t)%s <= t at every deadline t <= L = %s",
			       bmax ? " + B" : "", l);
	else if (r == 0 && bmax)
		add_group_test(rep, "qpa", kind, RTF_VERDICT_INCONCLUSIVE, g, u, (double)wit, NAN,
			       "h(t) + B > t at t = %s; with blocking the test is only sufficient",
			       w);
	else if (r == 0 && cmp > 0)
		add_group_test(rep, "qpa", kind, RTF_VERDICT_FAIL, g, u, NAN, NAN,
			       "U > 1: the demand grows faster than time");
	else if (r == 0)
		add_group_test(rep, "qpa", kind, RTF_VERDICT_FAIL, g, u, (double)wit, NAN,
			       "processor demand h(t) > t at the deadline t = %s", w);
	else
		add_group_test(rep, "qpa", kind, RTF_VERDICT_INCONCLUSIVE, g, u, NAN, NAN,
			       "U = 1 and the synchronous busy period is too long to check");
}

/* The tests a global group gets (rtf_global.h), in report order. */
static unsigned global_test_names(unsigned flags, const char **names)
{
	unsigned nn = 0;
	names[nn++] = "gfb";
	if (flags & RTF_SCHED_DYNAMIC_EDF) {
		names[nn++] = "bak";
		names[nn++] = "bcl";
		names[nn++] = "edf-rta-bc";
	} else {
		names[nn++] = "fp-rta-bc";
		names[nn++] = "fp-rta-guan";
	}
	return nn;
}

/* Worst R/D of a passing response-time test, or the first task without a bound. */
static void rta_detail(const struct rtf_taskset *set, const struct group *g, unsigned n,
		       const int64_t *R, const int64_t *D, const unsigned *order, int ok,
		       double *worst, char *buf, size_t len)
{
	*worst = 0;
	for (unsigned k = 0; k < n; k++)
		if (R[k] >= 0 && (double)R[k] / (double)D[k] > *worst)
			*worst = (double)R[k] / (double)D[k];
	if (ok) {
		snprintf(buf, len, "every response-time bound is within its deadline "
				   "(worst R/D = %.4f)", *worst);
		return;
	}
	for (unsigned k = 0; k < n; k++)
		if (R[k] == RTF_RESPONSE_NONE) {
			char d[32];
			fmt_ns(D[k], d, sizeof(d));
			snprintf(buf, len, "task '%s' has no response-time bound within its "
					   "deadline %s", set->tasks[g->idx[order ? order[k] : k]].name, d);
			return;
		}
	snprintf(buf, len, "no bound within the deadlines");
}

static void global_edf_tests(const struct rtf_taskset *set, const struct group *g,
			     struct arrays *a, unsigned m, double u, struct rtf_check_report *rep)
{
	const unsigned n = g->n;
	int ok = rtf_bak_edf(n, a->C, a->T, a->D, m);
	add_group_test(rep, "bak", RTF_TEST_SUFFICIENT, ok ? RTF_VERDICT_PASS
							    : RTF_VERDICT_INCONCLUSIVE, g, u, NAN, NAN,
		       "global EDF (Baker 2003): sum min(1, beta_i^k) %s m - (m - 1) lambda_k "
		       "for every k", ok ? "<=" : "> for some k:");
	ok = rtf_bcl_edf(n, a->C, a->T, a->D, m);
	add_group_test(rep, "bcl", RTF_TEST_SUFFICIENT, ok ? RTF_VERDICT_PASS
							    : RTF_VERDICT_INCONCLUSIVE, g, u, NAN, NAN,
		       "global EDF (Bertogna, Cirinei & Lipari 2005): the interference bound "
		       "%s", ok ? "holds for every task" : "fails for some task");
	ok = rtf_edf_rta_bc(n, a->C, a->T, a->D, m, a->R);
	double worst;
	char detail[224];
	rta_detail(set, g, n, a->R, a->D, NULL, ok, &worst, detail, sizeof(detail));
	add_group_test(rep, "edf-rta-bc", RTF_TEST_SUFFICIENT,
		       ok ? RTF_VERDICT_PASS : RTF_VERDICT_INCONCLUSIVE, g, u, ok ? worst : NAN,
		       ok ? 1.0 : NAN, "global EDF response times (Bertogna & Cirinei 2007): %s",
		       detail);
	for (unsigned k = 0; k < n; k++)
		rep->response_ns[g->idx[k]] = a->R[k];
}

static void global_fp_tests(const struct rtf_taskset *set, const struct group *g,
			    struct arrays *a, unsigned m, double u, int ranked,
			    struct rtf_check_report *rep)
{
	const unsigned n = g->n;
	int distinct = ranked;
	for (unsigned i = 0; i < n && distinct; i++)
		for (unsigned j = i + 1; j < n; j++)
			if (a->rank[i] == a->rank[j]) {
				distinct = 0;
				break;
			}
	if (!distinct) {
		const char *why = ranked ? "two tasks share a priority; the global response-time "
					   "tests need a strict order"
					 : "the plugin gave a task no priority rank";
		add_group_test(rep, "fp-rta-bc", RTF_TEST_SUFFICIENT, RTF_VERDICT_INCONCLUSIVE, g,
			       u, NAN, NAN, "%s", why);
		add_group_test(rep, "fp-rta-guan", RTF_TEST_SUFFICIENT, RTF_VERDICT_INCONCLUSIVE,
			       g, u, NAN, NAN, "%s", why);
		return;
	}
	unsigned *order = malloc(n * sizeof(*order));
	int64_t *buf = malloc(4 * n * sizeof(*buf));
	if (!order || !buf) {
		free(order);
		free(buf);
		return;
	}
	for (unsigned k = 0; k < n; k++) { /* priority order: rank, insertion sort */
		unsigned j = k;
		while (j > 0 && a->rank[order[j - 1]] > a->rank[k]) {
			order[j] = order[j - 1];
			j--;
		}
		order[j] = k;
	}
	int64_t *C = buf, *T = buf + n, *D = buf + 2 * n, *R = buf + 3 * n;
	for (unsigned k = 0; k < n; k++) {
		C[k] = a->C[order[k]];
		T[k] = a->T[order[k]];
		D[k] = a->D[order[k]];
	}
	double worst;
	char detail[224];
	int ok = rtf_fp_rta_bc(n, C, T, D, m, R);
	rta_detail(set, g, n, R, D, order, ok, &worst, detail, sizeof(detail));
	add_group_test(rep, "fp-rta-bc", RTF_TEST_SUFFICIENT,
		       ok ? RTF_VERDICT_PASS : RTF_VERDICT_INCONCLUSIVE, g, u, ok ? worst : NAN,
		       ok ? 1.0 : NAN,
		       "global fixed priorities (Bertogna & Cirinei 2007): %s", detail);
	ok = rtf_fp_rta_guan(n, C, T, D, m, R);
	rta_detail(set, g, n, R, D, order, ok, &worst, detail, sizeof(detail));
	add_group_test(rep, "fp-rta-guan", RTF_TEST_SUFFICIENT,
		       ok ? RTF_VERDICT_PASS : RTF_VERDICT_INCONCLUSIVE, g, u, ok ? worst : NAN,
		       ok ? 1.0 : NAN,
		       "global fixed priorities (Guan, Stigge, Yi & Yu 2009): %s", detail);
	for (unsigned k = 0; k < n; k++) /* Guan et al.'s bounds are never above BC's */
		rep->response_ns[g->idx[order[k]]] = R[k];
	free(order);
	free(buf);
}

static void global_group(const struct rtf_taskset *set, const struct group *g,
			 struct arrays *a, unsigned flags, struct rtf_check_report *rep)
{
	const unsigned n = g->n, m = set->n_cpus;
	double u = 0;
	int jb = 0, too_big = 0;
	unsigned bk = 0;
	for (unsigned k = 0; k < n; k++) {
		u += (double)a->C[k] / (double)a->T[k];
		jb |= a->J[k] || a->B[k];
		if (a->C[k] > a->D[k] && !too_big) {
			too_big = 1;
			bk = k;
		}
	}
	int over = rtf_util_cmp1(n, a->C, a->T) > 0 && u > (double)m;
	if (too_big) {
		add_group_test(rep, "gfb", RTF_TEST_NECESSARY, RTF_VERDICT_FAIL, g, u, NAN, NAN,
			       "task '%s' has wcet > deadline", set->tasks[g->idx[bk]].name);
		return;
	}
	if (over) {
		add_group_test(rep, "gfb", RTF_TEST_NECESSARY, RTF_VERDICT_FAIL, g, u, u, (double)m,
			       "U = %.4f > m = %u processors", u, m);
		return;
	}
	if (n <= m) {
		/* At most one active job per task and no more tasks than CPUs: a work-
		 * conserving global scheduler gives every job a CPU at its release, so
		 * R_i = C_i + J_i (+ B_i, which makes it an upper bound). */
		int ok = 1, blk = 0;
		unsigned bad_k = 0;
		for (unsigned k = 0; k < n; k++) {
			int64_t R = a->C[k] + a->J[k] + a->B[k];
			blk |= a->B[k] != 0;
			rep->response_ns[g->idx[k]] = R <= a->D[k] ? R : RTF_RESPONSE_NONE;
			if (R > a->D[k] && ok) {
				ok = 0;
				bad_k = k;
			}
		}
		if (ok)
			add_group_test(rep, "rta", blk ? RTF_TEST_SUFFICIENT : RTF_TEST_EXACT,
				       RTF_VERDICT_PASS, g, u, NAN, NAN,
				       "%u task%s on %u CPUs: every job gets a CPU at its release, "
				       "R = C + J%s <= D",
				       n, n == 1 ? "" : "s", m, blk ? " + B" : "");
		else
			add_group_test(rep, "rta", blk ? RTF_TEST_SUFFICIENT : RTF_TEST_EXACT,
				       blk ? RTF_VERDICT_INCONCLUSIVE : RTF_VERDICT_FAIL, g, u, NAN,
				       NAN, "task '%s': C + J%s > D even with a CPU of its own",
				       set->tasks[g->idx[bad_k]].name, blk ? " + B" : "");
		return;
	}
	if (jb) {
		const char *names[4];
		unsigned nn = global_test_names(flags, names);
		for (unsigned k = 0; k < nn; k++)
			add_group_test(rep, names[k], RTF_TEST_SUFFICIENT, RTF_VERDICT_INCONCLUSIVE, g,
				       u, NAN, NAN,
				       "release jitter or blocking is not modelled by the global "
				       "tests");
		return;
	}
	double lhs, rhs;
	if (flags & RTF_SCHED_DYNAMIC_EDF) {
		int ok = rtf_gfb_edf(n, a->C, a->T, a->D, m, &lhs, &rhs);
		add_group_test(rep, "gfb", RTF_TEST_SUFFICIENT,
			       ok ? RTF_VERDICT_PASS : RTF_VERDICT_INCONCLUSIVE, g, u, lhs, rhs,
			       "global EDF (Goossens, Funk & Baruah 2003): sum density %.4f %s "
			       "m - (m - 1) max density = %.4f, m = %u",
			       lhs, ok ? "<=" : ">", rhs, m);
		global_edf_tests(set, g, a, m, u, rep);
		return;
	}
	unsigned bi = 0, bj = 0;
	int ranked = 1;
	for (unsigned k = 0; k < n; k++)
		ranked &= a->rank[k] >= 0;
	if (!ranked || order_broken(n, a->D, a->rank, &bi, &bj)) {
		add_group_test(rep, "gfb", RTF_TEST_SUFFICIENT, RTF_VERDICT_INCONCLUSIVE, g, u, NAN,
			       NAN,
			       "global fixed priorities that are not deadline-monotonic: no "
			       "density bound here (see the response-time tests)");
	} else {
		int ok = rtf_bcl_dm(n, a->C, a->T, a->D, m, &lhs, &rhs);
		add_group_test(rep, "gfb", RTF_TEST_SUFFICIENT,
			       ok ? RTF_VERDICT_PASS : RTF_VERDICT_INCONCLUSIVE, g, u, lhs, rhs,
			       "global DM (Bertogna, Cirinei & Lipari 2005): sum density %.4f %s "
			       "m/2 (1 - max density) + max density = %.4f, m = %u",
			       lhs, ok ? "<=" : ">", rhs, m);
	}
	global_fp_tests(set, g, a, m, u, ranked, rep);
}

static int cmp_int(const void *a, const void *b)
{
	int x = *(const int *)a, y = *(const int *)b;
	return (x > y) - (x < y);
}

int rtf_analysis_tests(const struct rtf_taskset *set, unsigned flags, unsigned opts,
		       struct rtf_check_report *rep)
{
	const unsigned n = set->n_tasks;
	if (!(flags & (RTF_SCHED_FIXED_PRIORITY | RTF_SCHED_DYNAMIC_EDF)) || n == 0)
		return 0;
	rep->global_cpus = set->cpus;
	rep->n_global_cpus = set->n_cpus;
	int rc = -ENOMEM;
	int *cpu_of = malloc(n * sizeof(*cpu_of)), *ids = malloc(n * sizeof(*ids));
	unsigned *idx = malloc(n * sizeof(*idx));
	struct arrays a = { 0 };
	a.C = malloc(n * sizeof(int64_t));
	a.T = malloc(n * sizeof(int64_t));
	a.D = malloc(n * sizeof(int64_t));
	a.J = malloc(n * sizeof(int64_t));
	a.B = malloc(n * sizeof(int64_t));
	a.R = malloc(n * sizeof(int64_t));
	a.rank = malloc(n * sizeof(int));
	if (!cpu_of || !ids || !idx || !a.C || !a.T || !a.D || !a.J || !a.B || !a.R || !a.rank)
		goto out;
	unsigned n_ids = 0, n_global = 0;
	for (unsigned i = 0; i < n; i++) {
		cpu_of[i] = group_cpu_of(set, &set->tasks[i]);
		if (cpu_of[i] < 0) {
			n_global++;
			continue;
		}
		unsigned k = 0;
		while (k < n_ids && ids[k] != cpu_of[i])
			k++;
		if (k == n_ids)
			ids[n_ids++] = cpu_of[i];
	}
	qsort(ids, n_ids, sizeof(*ids), cmp_int);
	int mixed = 0;
	for (unsigned k = 0; k < n_ids && n_global; k++)
		mixed |= in_cpus(set, ids[k]);
	for (unsigned gi = 0; gi <= n_ids; gi++) {
		struct group g = { .cpu = gi < n_ids ? ids[gi] : -1, .n = 0, .idx = idx };
		for (unsigned i = 0; i < n; i++)
			if (cpu_of[i] == g.cpu)
				idx[g.n++] = i;
		if (!g.n)
			continue;
		int shared = mixed && (g.cpu < 0 || in_cpus(set, g.cpu));
		char why[224];
		group_blocker(set, &g, shared, why, sizeof(why));
		unsigned unb, unb_res = 0;
		fill_arrays(set, &g, &a, !(flags & RTF_SCHED_FIXED_PRIORITY), rep, &unb, &unb_res);
		double u = 0;
		for (unsigned k = 0; k < g.n; k++)
			u += a.T[k] > 0 ? (double)a.C[k] / (double)a.T[k] : 0;
		if (unb != UINT_MAX && !why[0])
			add_group_test(rep, "blocking", RTF_TEST_EXACT, RTF_VERDICT_FAIL, &g, u, NAN,
				       NAN,
				       "task '%s' can suffer unbounded priority inversion on '%s' "
				       "(protocol none: a middle task may preempt the holder)",
				       set->tasks[unb].name, set->resources[unb_res].name);
		if (g.cpu < 0 && (opts & RTF_ANALYSIS_PARTITIONS_ONLY) && !why[0])
			snprintf(why, sizeof(why), "no test for this policy on a global group");
		if (why[0]) {
			const char *names[4];
			unsigned nn = 0;
			if (g.cpu < 0)
				nn = global_test_names(flags, names);
			else if (flags & RTF_SCHED_FIXED_PRIORITY) {
				names[nn++] = "liu-layland";
				names[nn++] = "hyperbolic";
				names[nn++] = "rta";
			} else {
				names[nn++] = "edf-utilization";
				names[nn++] = "qpa";
			}
			for (unsigned k = 0; k < nn; k++)
				add_group_test(rep, names[k],
					       strcmp(names[k], "rta") && strcmp(names[k], "qpa")
						       ? RTF_TEST_SUFFICIENT
						       : RTF_TEST_EXACT,
					       RTF_VERDICT_INCONCLUSIVE, &g, u, NAN, NAN, "%s", why);
			continue;
		}
		if (g.cpu < 0)
			global_group(set, &g, &a, flags, rep);
		else if (flags & RTF_SCHED_FIXED_PRIORITY)
			fp_partition(set, &g, &a, rep);
		else
			edf_partition(set, &g, &a, rep);
	}
	rc = 0;
out:
	free(cpu_of);
	free(ids);
	free(idx);
	free(a.C);
	free(a.T);
	free(a.D);
	free(a.J);
	free(a.B);
	free(a.R);
	free(a.rank);
	return rc;
}

int rtf_analysis_run(const struct rtf_taskset *assigned, const struct rtf_sched_ops *ops,
		     struct rtf_check_report *rep)
{
	int rc = rtf_check_report_init(rep, assigned->n_tasks);
	if (rc < 0)
		return rc;
	rep->scheduler = assigned->scheduler ? assigned->scheduler : ops->name;
	rep->utilization = rtf_taskset_util(assigned);
	rep->global_cpus = assigned->cpus;
	rep->n_global_cpus = assigned->n_cpus;
	rc = rtf_analysis_tests(assigned, ops->flags, 0, rep);
	if (rc < 0)
		return rc;
	rc = rtf_sched_check(ops, assigned, rep);
	if (rc < 0 && rc != RTF_E_NOTSUP)
		return rc;
	if (rep->n_tests == 0)
		snprintf(rep->note, sizeof(rep->note),
			 "no schedulability test applies to scheduler '%s' (neither fixed-priority "
			 "nor EDF)",
			 ops->name);
	rtf_check_report_conclude(rep);
	return 0;
}

/* ---- output ----------------------------------------------------------------- */

static void print_scope(FILE *out, const struct rtf_check_report *rep, int cpu)
{
	if (cpu >= 0) {
		fprintf(out, "cpu %d", cpu);
		return;
	}
	fputs("global on cpus ", out);
	for (unsigned i = 0; i < rep->n_global_cpus; i++)
		fprintf(out, "%s%d", i ? "," : "", rep->global_cpus[i]);
}

void rtf_check_report_print(FILE *out, const struct rtf_check_report *rep,
			    const struct rtf_taskset *set)
{
	fprintf(out, "schedulability analysis (scheduler %s, total utilization %.4f)\n",
		rep->scheduler ? rep->scheduler : "?", rep->utilization);
	int last_cpu = -2;
	for (unsigned i = 0; i < rep->n_tests; i++) {
		const struct rtf_check_test *t = &rep->tests[i];
		if (t->cpu != last_cpu) {
			fputs("  ", out);
			print_scope(out, rep, t->cpu);
			fprintf(out, ": %u task%s, U = %.4f\n", t->n_tasks, t->n_tasks == 1 ? "" : "s",
				t->utilization);
			last_cpu = t->cpu;
		}
		fprintf(out, "    %-16s %-12s (%s) %s\n", t->name, rtf_verdict_name(t->verdict),
			rtf_test_kind_name(t->kind), t->detail);
	}
	int any = 0;
	for (unsigned i = 0; i < rep->n_tasks; i++)
		any |= rep->response_ns[i] != RTF_RESPONSE_NA;
	if (any && set) {
		fprintf(out, "  response times (rta):\n");
		for (unsigned i = 0; i < rep->n_tasks && i < set->n_tasks; i++) {
			int64_t r = rep->response_ns[i];
			if (r == RTF_RESPONSE_NA)
				continue;
			char rb[32], db[32], bb[48] = "";
			fmt_ns(set->tasks[i].deadline_ns, db, sizeof(db));
			if (set->n_resources && rep->blocking_ns) {
				int64_t b = rep->blocking_ns[i];
				char v[32] = "unbounded";
				if (b >= 0)
					fmt_ns(b, v, sizeof(v));
				if (b != RTF_RESPONSE_NA)
					snprintf(bb, sizeof(bb), "B = %-10s ", v);
			}
			if (r >= 0) {
				fmt_ns(r, rb, sizeof(rb));
				fprintf(out, "    %-16s %sR = %-10s D = %s\n", set->tasks[i].name, bb, rb,
					db);
			} else {
				fprintf(out, "    %-16s %sR > D = %s (none within the deadline)\n",
					set->tasks[i].name, bb, db);
			}
		}
	}
	if (rep->note[0])
		fprintf(out, "  note: %s\n", rep->note);
	if (rep->run_refused[0])
		fprintf(out, "  run on this machine: refused: %s\n", rep->run_refused);
	fprintf(out, "  schedulable: %s\n", rtf_schedulable_name(rep->schedulable));
}

void rtf_check_report_write_members(FILE *out, const struct rtf_check_report *rep,
				    const struct rtf_taskset *set)
{
	fputs(", \"tests\": [", out);
	for (unsigned i = 0; i < rep->n_tests; i++) {
		const struct rtf_check_test *t = &rep->tests[i];
		fputs(i ? ", {\"name\": " : "{\"name\": ", out);
		rtf_json_str(out, t->name);
		fprintf(out, ", \"verdict\": \"%s\", \"kind\": \"%s\", \"global\": %s, \"cpus\": [",
			rtf_verdict_name(t->verdict), rtf_test_kind_name(t->kind),
			t->cpu < 0 ? "true" : "false");
		if (t->cpu >= 0)
			fprintf(out, "%d", t->cpu);
		else
			for (unsigned k = 0; k < rep->n_global_cpus; k++)
				fprintf(out, "%s%d", k ? ", " : "", rep->global_cpus[k]);
		fprintf(out, "], \"tasks\": %u, \"utilization\": ", t->n_tasks);
		rtf_json_num(out, t->utilization);
		fputs(", \"value\": ", out);
		rtf_json_num(out, t->value);
		fputs(", \"bound\": ", out);
		rtf_json_num(out, t->bound);
		fputs(", \"detail\": ", out);
		rtf_json_str(out, t->detail);
		fputc('}', out);
	}
	fputs("], \"response_time_ns\": {", out);
	int first = 1;
	for (unsigned i = 0; set && i < rep->n_tasks && i < set->n_tasks; i++) {
		if (rep->response_ns[i] == RTF_RESPONSE_NA)
			continue;
		if (!first)
			fputs(", ", out);
		first = 0;
		rtf_json_str(out, set->tasks[i].name);
		if (rep->response_ns[i] >= 0)
			fprintf(out, ": %" PRId64, rep->response_ns[i]);
		else
			fputs(": null", out);
	}
	if (set && set->n_resources && rep->blocking_ns) {
		fputs("}, \"blocking_ns\": {", out);
		first = 1;
		for (unsigned i = 0; i < rep->n_tasks && i < set->n_tasks; i++) {
			if (rep->blocking_ns[i] == RTF_RESPONSE_NA)
				continue;
			fputs(first ? "" : ", ", out);
			first = 0;
			rtf_json_str(out, set->tasks[i].name);
			if (rep->blocking_ns[i] >= 0)
				fprintf(out, ": %" PRId64, rep->blocking_ns[i]);
			else
				fputs(": null", out);
		}
	}
	fprintf(out, "}, \"schedulable\": \"%s\"", rtf_schedulable_name(rep->schedulable));
	if (rep->run_refused[0]) {
		fputs(", \"run_refused\": ", out);
		rtf_json_str(out, rep->run_refused);
	}
	if (rep->note[0]) {
		fputs(", \"note\": ", out);
		rtf_json_str(out, rep->note);
	}
}

void rtf_check_report_write_json(FILE *out, const struct rtf_check_report *rep,
				 const struct rtf_taskset *set, const char *extra_members)
{
	fputs("{\"file_version\": 1, \"scheduler\": ", out);
	rtf_json_str(out, rep->scheduler ? rep->scheduler : "");
	fputs(", \"utilization\": ", out);
	rtf_json_num(out, rep->utilization);
	rtf_check_report_write_members(out, rep, set);
	if (extra_members)
		fputs(extra_members, out);
	fputs("}\n", out);
}

void rtf_analysis_check_machine(struct rtf_taskset *set,
				int (*line_of)(const struct rtf_taskset *set, const char *key_path),
				struct rtf_check_report *rep)
{
	const struct rtf_sched_ops *ops = NULL;
	const struct rtf_sched_ctx base = { .line_of = line_of };
	struct rtf_sched_ctx ctx;
	struct rtf_diag ad = { .msg = "" };
	int rc = rtf_sched_prepare(set, &base, NULL, NULL, &ops, &ctx, &ad);
	if (rc == 0)
		rc = rtf_sched_cpus_present(set, &ctx, &ad);
	if (rc == 0)
		rc = rtf_sched_admit(ops, set, &ctx, &ad);
	if (rc >= 0)
		return;
	snprintf(rep->run_refused, sizeof(rep->run_refused), "%s",
		 ad.msg[0] ? ad.msg : rtf_strerror(rc));
	if (rc == RTF_E_UNSCHED) /* the kernel would not admit the bandwidth */
		rep->schedulable = RTF_SCHEDULABLE_NO;
}

int rtf_analysis_check_set(struct rtf_taskset *set,
			   int (*line_of)(const struct rtf_taskset *set, const char *key_path),
			   struct rtf_check_report *rep, struct rtf_diag *diag)
{
	memset(rep, 0, sizeof(*rep));
	const struct rtf_sched_ops *ops = NULL;
	const struct rtf_sched_ctx base = { .line_of = line_of };
	struct rtf_sched_ctx ctx;
	int rc = rtf_sched_prepare(set, &base, NULL, NULL, &ops, &ctx, diag);
	if (rc == 0)
		return rtf_analysis_run(set, ops, rep);
	/* a report that says why nothing was analysed */
	if (rtf_check_report_init(rep, set->n_tasks) < 0)
		return -ENOMEM;
	rep->scheduler = set->scheduler;
	rep->utilization = rtf_taskset_util(set);
	snprintf(rep->note, sizeof(rep->note), "the scheduler could not assign the set: %s",
		 diag->msg[0] ? diag->msg : rtf_strerror(rc));
	rep->schedulable = RTF_SCHEDULABLE_UNKNOWN;
	return rc;
}
