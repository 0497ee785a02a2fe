/* chains.c - data age and reaction time of cause-effect chains from instance records
 * (definitions and file format in rtf_chains.h).
 *
 * Guarantees: the result depends only on the (task, job, start_ns, end_ns, and the
 * last task's origin_ns) of the records, not on their order in the set, so a run
 * directory and the export of its trace give identical chains.csv files. A chain
 * whose records carry origin stamps (its index below rs->n_origin) follows them: the
 * first-task job of an instance is the one that started at the stamp its last job
 * took (framework/runtime/origin.c); other chains, simulations and inputs without
 * stamps follow the rule. Per link, "the latest sample written before
 * t" is the job with the largest f <= t (ties: the higher job number), found by
 * binary search over the predecessor's jobs sorted by f.
 */
#include "rtf_chains.h"

#include <errno.h>
#include <inttypes.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

struct ch_job {
	int64_t job, start, end;
	int64_t origin;         /* the origin stamp consumed in the chain, -1 none */
};

struct ch_task {
	struct ch_job *by_end;  /* sorted by (end, job) */
	struct ch_job *by_job;  /* sorted by job */
	size_t n;
};

static int cmp_end(const void *a, const void *b)
{
	const struct ch_job *x = a, *y = b;
	if (x->end != y->end)
		return x->end < y->end ? -1 : 1;
	return (x->job > y->job) - (x->job < y->job);
}

static int cmp_job(const void *a, const void *b)
{
	const struct ch_job *x = a, *y = b;
	return (x->job > y->job) - (x->job < y->job);
}

static int task_load(const struct rtf_recset *rs, const char *name, int origin_col,
		     struct ch_task *t)
{
	memset(t, 0, sizeof(*t));
	int ti = -1;
	for (unsigned i = 0; i < rs->n_tasks; i++)
		if (!strcmp(rs->tasks[i], name))
			ti = (int)i;
	if (ti < 0)
		return 0;
	size_t n = 0;
	for (size_t i = 0; i < rs->n; i++)
		n += rs->rec[i].task == (uint32_t)ti;
	if (!n)
		return 0;
	t->by_end = malloc(n * sizeof(*t->by_end));
	t->by_job = malloc(n * sizeof(*t->by_job));
	if (!t->by_end || !t->by_job) {
		free(t->by_end);
		free(t->by_job);
		t->by_end = t->by_job = NULL;
		return -ENOMEM;
	}
	for (size_t i = 0, k = 0; i < rs->n; i++) {
		const struct rtf_record *r = &rs->rec[i];
		if (r->task == (uint32_t)ti)
			t->by_end[k++] = (struct ch_job){ r->job, r->start_ns, r->end_ns,
							  origin_col >= 0 ? r->origin_ns[origin_col]
									  : -1 };
	}
	t->n = n;
	memcpy(t->by_job, t->by_end, n * sizeof(*t->by_job));
	qsort(t->by_end, n, sizeof(*t->by_end), cmp_end);
	qsort(t->by_job, n, sizeof(*t->by_job), cmp_job);
	return 0;
}

/* The binary search the three look-ups below share: the first index of a[0..n),
 * sorted by key, whose key is > v (past: true) or >= v (past: false); n when none. */
enum ch_key { KEY_START, KEY_END, KEY_JOB };
static size_t first_from(const struct ch_job *a, size_t n, enum ch_key key, int64_t v, bool past)
{
	size_t lo = 0, hi = n;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		int64_t k = key == KEY_START ? a[mid].start : key == KEY_END ? a[mid].end : a[mid].job;
		if (k < v || (past && k == v))
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo;
}

/* The job with the latest end <= at, or NULL. */
static const struct ch_job *latest_before(const struct ch_task *t, int64_t at)
{
	size_t i = first_from(t->by_end, t->n, KEY_END, at, true);
	return i ? &t->by_end[i - 1] : NULL;
}

/* The job of t that started at s, or NULL (a task's starts increase with its job
 * numbers: its jobs run one after the other on its thread, so by_job is sorted by
 * start, too). */
static const struct ch_job *started_at(const struct ch_task *t, int64_t s)
{
	size_t i = first_from(t->by_job, t->n, KEY_START, s, false);
	return i < t->n && t->by_job[i].start == s ? &t->by_job[i] : NULL;
}

/* The job that ran just before job number `job` of t, or NULL. */
static const struct ch_job *pred_of(const struct ch_task *t, int64_t job)
{
	size_t i = first_from(t->by_job, t->n, KEY_JOB, job, false);
	return i ? &t->by_job[i - 1] : NULL;
}

int rtf_chain_compute_ex(const struct rtf_recset *rs, const char *const *tasks,
			 unsigned n_tasks, int origin_col, struct rtf_chain_inst **out, size_t *n)
{
	if (origin_col >= (int)rs->n_origin || origin_col >= RTF_RECORD_ORIGINS)
		origin_col = -1;
	*out = NULL;
	*n = 0;
	if (n_tasks < 2)
		return 0;
	struct ch_task *t = calloc(n_tasks, sizeof(*t));
	if (!t)
		return -ENOMEM;
	int rc = 0;
	for (unsigned i = 0; i < n_tasks && rc == 0; i++)
		rc = task_load(rs, tasks[i], i == n_tasks - 1 ? origin_col : -1, &t[i]);
	const struct ch_task *last = &t[n_tasks - 1];
	struct rtf_chain_inst *inst = NULL;
	if (rc == 0 && last->n && !(inst = calloc(last->n, sizeof(*inst))))
		rc = -ENOMEM;
	size_t k = 0;
	int64_t prev_first = INT64_MIN;
	for (size_t j = 0; rc == 0 && j < last->n; j++) {
		const struct ch_job *J = &last->by_job[j], *cur = J;
		if (origin_col >= 0) /* measured: the first-task job that started at the stamp */
			cur = J->origin >= 0 ? started_at(&t[0], J->origin) : NULL;
		else
			for (unsigned i = n_tasks - 1; cur && i-- > 0;)
				cur = latest_before(&t[i], cur->start);
		if (!cur)
			continue; /* some link had no sample yet */
		struct rtf_chain_inst *x = &inst[k++];
		x->first_job = cur->job;
		x->last_job = J->job;
		x->start_ns = cur->start;
		x->end_ns = J->end;
		x->age_ns = J->end - cur->start;
		x->reaction_ns = -1;
		if (cur->job != prev_first) { /* J is the first to use cur (or later) */
			const struct ch_job *p = pred_of(&t[0], cur->job);
			if (p)
				x->reaction_ns = J->end - p->start;
		}
		prev_first = cur->job;
	}
	for (unsigned i = 0; i < n_tasks; i++) {
		free(t[i].by_end);
		free(t[i].by_job);
	}
	free(t);
	if (rc < 0) {
		free(inst);
		return rc;
	}
	*out = inst;
	*n = k;
	return 0;
}

int rtf_chain_compute(const struct rtf_recset *rs, const char *const *tasks,
		      unsigned n_tasks, struct rtf_chain_inst **out, size_t *n)
{
	return rtf_chain_compute_ex(rs, tasks, n_tasks, -1, out, n);
}

void rtf_chains_free(struct rtf_chain_result *r, unsigned n)
{
	for (unsigned i = 0; r && i < n; i++)
		free(r[i].inst);
	free(r);
}

int rtf_chains_compute(const struct rtf_taskset *set, const struct rtf_recset *rs,
		       struct rtf_chain_result **out)
{
	*out = NULL;
	if (!set->n_chains)
		return 0;
	struct rtf_chain_result *res = calloc(set->n_chains, sizeof(*res));
	if (!res)
		return -ENOMEM;
	for (unsigned c = 0; c < set->n_chains; c++) {
		const struct rtf_chain *ch = &set->chains[c];
		struct rtf_chain_result *r = &res[c];
		const char *names[ch->n_tasks];
		for (unsigned i = 0; i < ch->n_tasks; i++)
			names[i] = set->tasks[ch->tasks[i]].name;
		r->name = ch->name;
		r->first_task = names[0];
		r->last_task = names[ch->n_tasks - 1];
		r->deadline_ns = ch->deadline_ns;
		int rc = rtf_chain_compute_ex(rs, names, ch->n_tasks, (int)c, &r->inst, &r->n);
		int64_t *v = rc == 0 && r->n ? malloc(r->n * sizeof(*v)) : NULL;
		if (rc < 0 || (r->n && !v)) {
			free(v);
			rtf_chains_free(res, set->n_chains);
			return -ENOMEM;
		}
		for (size_t i = 0; i < r->n; i++) {
			v[i] = r->inst[i].age_ns;
			r->misses += r->deadline_ns && r->inst[i].age_ns > r->deadline_ns;
		}
		r->age = rtf_dist_of(v, r->n);
		size_t m = 0;
		for (size_t i = 0; i < r->n; i++)
			if (r->inst[i].reaction_ns >= 0)
				v[m++] = r->inst[i].reaction_ns;
		r->n_reaction = m;
		r->reaction = rtf_dist_of(v, m);
		free(v);
	}
	*out = res;
	return 0;
}

int rtf_chains_write_csv(const struct rtf_chain_result *r, unsigned n, FILE *out)
{
	fputs(RTF_CHAINS_CSV_HEADER "\n", out);
	for (unsigned c = 0; c < n; c++)
		for (size_t i = 0; i < r[c].n; i++) {
			const struct rtf_chain_inst *x = &r[c].inst[i];
			fprintf(out, "%s,%zu,%s,%" PRId64 ",%s,%" PRId64 ",%" PRId64 ",%" PRId64
				",%" PRId64 ",", r[c].name, i, r[c].first_task, x->first_job,
				r[c].last_task, x->last_job, x->start_ns, x->end_ns, x->age_ns);
			if (x->reaction_ns >= 0)
				fprintf(out, "%" PRId64, x->reaction_ns);
			fputc('\n', out);
		}
	if (fflush(out) != 0 || ferror(out))
		return -(errno ? errno : EIO);
	return 0;
}
