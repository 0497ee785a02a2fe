/* stats_all.c - per-task statistics of every task of a record set at once, and the
 * integer sort behind the percentiles.
 *
 * rtf_recset_stats_all() gives for every task exactly what rtf_task_stats() gives
 * for one (same nearest-rank percentiles, same mean, same misses), in one counting
 * pass and one gathering pass over the records instead of one pass per task. When
 * each task's records are contiguous (instances.csv order: a run's, a simulation's)
 * it gathers one task at a time into buffers the size of the largest task; else all
 * tasks at once into buffers the size of the set. The values and their order per
 * task are the same either way, and the same from compact records (rs->jrec) as
 * from full ones. rtf__sort_i64() sorts int64 values
 * ascending: for large arrays one pass finds them already sorted or gives their
 * range, then an LSD radix sort of value - min (11-bit digits, only as many as the
 * range needs; a digit all values share is skipped); qsort for small arrays; the
 * result is the same order.
 */
#include "rtf_record.h"

#include <errno.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_core.h"

static int cmp_i64(const void *a, const void *b)
{
	int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
	return (x > y) - (x < y);
}

#define RADIX_MIN 4096
#define DIGIT_BITS 11 /* 2048 counters per digit: they stay in the L1 cache */
#define DIGIT_N (1u << DIGIT_BITS)

void rtf__sort_i64(int64_t *v, size_t n)
{
	if (n < RADIX_MIN) {
		qsort(v, n, sizeof(*v), cmp_i64);
		return;
	}
	/* already ascending (a constant execution time, say): nothing to do */
	int64_t lo = v[0], hi = v[0];
	bool sorted = true;
	for (size_t i = 1; i < n; i++) {
		sorted &= v[i - 1] <= v[i];
		if (v[i] < lo)
			lo = v[i];
		if (v[i] > hi)
			hi = v[i];
	}
	if (sorted)
		return;
	/* LSD radix sort of v - lo (unsigned, same order as v) over the digits that the
	 * range hi - lo needs */
	const uint64_t range = (uint64_t)hi - (uint64_t)lo;
	unsigned bits = 64 - (unsigned)__builtin_clzll(range); /* range > 0: not sorted */
	unsigned nd = (bits + DIGIT_BITS - 1) / DIGIT_BITS;
	uint64_t *a = (uint64_t *)v, *tmp = malloc(n * sizeof(*tmp));
	size_t(*cnt)[DIGIT_N] = calloc(nd, sizeof(*cnt));
	if (!tmp || !cnt) {
		free(tmp);
		free(cnt);
		qsort(v, n, sizeof(*v), cmp_i64);
		return;
	}
	const uint64_t base = (uint64_t)lo;
	for (size_t i = 0; i < n; i++) {
		uint64_t k = a[i] - base;
		for (unsigned d = 0; d < nd; d++)
			cnt[d][(k >> (DIGIT_BITS * d)) & (DIGIT_N - 1)]++;
	}
	uint64_t *src = a, *dst = tmp;
	for (unsigned d = 0; d < nd; d++) {
		unsigned shift = DIGIT_BITS * d;
		if (cnt[d][((src[0] - base) >> shift) & (DIGIT_N - 1)] == n)
			continue; /* every value has this digit */
		size_t sum = 0;
		for (unsigned b = 0; b < DIGIT_N; b++) {
			size_t c = cnt[d][b];
			cnt[d][b] = sum;
			sum += c;
		}
		for (size_t i = 0; i < n; i++)
			dst[cnt[d][((src[i] - base) >> shift) & (DIGIT_N - 1)]++] = src[i];
		uint64_t *t = src;
		src = dst;
		dst = t;
	}
	if (src != a)
		memcpy(a, src, n * sizeof(*a));
	free(tmp);
	free(cnt);
}

/* Record i's task, whether rs holds full records or compact ones (rs->jrec). */
static inline uint32_t task_at(const struct rtf_recset *rs, size_t i)
{
	return rs->jrec ? rs->jrec[i].task : rs->rec[i].task;
}

/* One record of task s: its exec, response and latency at *ex, *resp, *lat. */
static inline void take(struct rtf_task_stats *s, int *has, const struct rtf_jobhead *x,
			int64_t *ex, int64_t *resp, int64_t *lat)
{
	if (!*has) {
		*has = 1;
		s->rel_deadline_ns = x->deadline_ns - x->arrival_ns;
	}
	*ex = x->exec_ns;
	*resp = x->end_ns - x->arrival_ns;
	*lat = x->start_ns - x->arrival_ns;
	s->misses += (size_t)(x->end_ns > x->deadline_ns); /* rtf_record_missed */
}

static void task_dists(struct rtf_task_stats *s, size_t n, int64_t *ex, int64_t *resp,
		       int64_t *lat)
{
	s->jobs = n;
	s->exec = rtf_dist_of(ex, n);
	s->response = rtf_dist_of(resp, n);
	s->latency = rtf_dist_of(lat, n);
	s->hrts = s->misses == 0;
	s->srts = s->exec.mean < (double)s->rel_deadline_ns;
}

int rtf_recset_stats_all(const struct rtf_recset *rs, struct rtf_task_stats *st, int *has)
{
	unsigned nt = rs->n_tasks;
	size_t *count = calloc(nt ? nt : 1, sizeof(*count)), *at = calloc(nt ? nt : 1, sizeof(*at));
	if (!count || !at) {
		free(count);
		free(at);
		return -ENOMEM;
	}
	for (unsigned t = 0; t < nt; t++) {
		memset(&st[t], 0, sizeof(st[t]));
		st[t].task = rs->tasks[t];
		has[t] = 0;
	}
	/* grouped: every task's records are contiguous (instances.csv order); then one
	 * task at a time needs buffers for the largest task only */
	size_t runs = 0, present = 0, most = 0;
	for (size_t i = 0; i < rs->n; i++) {
		uint32_t t = task_at(rs, i);
		if (t >= nt)
			continue;
		present += count[t]++ == 0;
		if (count[t] > most)
			most = count[t];
		runs += i == 0 || task_at(rs, i - 1) != t;
	}
	const bool grouped = runs == present;
	const size_t room = grouped ? most : rs->n;
	int64_t *buf = room ? malloc(3 * room * sizeof(*buf)) : NULL;
	if (room && !buf) {
		free(count);
		free(at);
		return -ENOMEM;
	}
	rtf__advise_huge(buf, 3 * room * sizeof(*buf));
	int64_t *ex = buf, *resp = buf ? buf + room : NULL, *lat = buf ? buf + 2 * room : NULL;
	if (grouped) {
		for (size_t i = 0; i < rs->n;) {
			uint32_t t = task_at(rs, i);
			if (t >= nt) {
				i++;
				continue;
			}
			size_t n = count[t]; /* the whole run of task t */
			for (size_t j = 0; j < n; j++) {
				struct rtf_jobhead h;
				rtf_recset_head(rs, i + j, &h);
				take(&st[t], &has[t], &h, ex + j, resp + j, lat + j);
			}
			task_dists(&st[t], n, ex, resp, lat);
			i += n;
		}
	} else {
		/* per task: exec at [at, at+count), response and latency in the next thirds */
		size_t off = 0;
		for (unsigned t = 0; t < nt; t++) {
			at[t] = off;
			off += count[t];
		}
		for (size_t i = 0; i < rs->n; i++) {
			struct rtf_jobhead r;
			rtf_recset_head(rs, i, &r);
			if (r.task >= nt)
				continue;
			size_t j = at[r.task]++;
			take(&st[r.task], &has[r.task], &r, ex + j, resp + j, lat + j);
		}
		for (unsigned t = 0; t < nt; t++) {
			size_t n = count[t], b = at[t] - n;
			if (n)
				task_dists(&st[t], n, ex + b, resp + b, lat + b);
		}
	}
	free(count);
	free(at);
	free(buf);
	return 0;
}
