/* record.c - instance records: storage, CSV reading/writing, per-task statistics.
 *
 * The CSV reader is strict: a file either yields a complete, ordered record set or
 * an error naming the file and line; it never returns partial data as success. */
#include "rtf_record.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rtf_build.h"
#include "rtf_core.h"
#if RTF_HAVE_BABELTRACE2
#include "rtf_trace_read.h"
#endif

void rtf_recset_init(struct rtf_recset *rs)
{
	memset(rs, 0, sizeof(*rs));
}

void rtf_recset_free(struct rtf_recset *rs)
{
	for (unsigned i = 0; i < rs->n_tasks; i++)
		free(rs->tasks[i]);
	free(rs->tasks);
	free(rs->rec);
	free(rs->jrec);
	free(rs->jtask);
	rtf_recset_init(rs);
}

int rtf_recset_task(struct rtf_recset *rs, const char *name)
{
	for (unsigned i = 0; i < rs->n_tasks; i++)
		if (strcmp(rs->tasks[i], name) == 0)
			return (int)i;
	char **t = realloc(rs->tasks, (rs->n_tasks + 1) * sizeof(*t));
	if (!t)
		return -ENOMEM;
	rs->tasks = t;
	if (!(t[rs->n_tasks] = strdup(name)))
		return -ENOMEM;
	return (int)rs->n_tasks++;
}

int rtf_recset_reserve(struct rtf_recset *rs, size_t n)
{
	if (rs->n + n <= rs->cap)
		return 0;
	size_t cap = rs->cap ? rs->cap : 1024;
	while (cap < rs->n + n)
		cap *= 2;
	struct rtf_record *r = realloc(rs->rec, cap * sizeof(*r));
	if (!r)
		return -ENOMEM;
	rtf__advise_huge(r + rs->n, (cap - rs->n) * sizeof(*r)); /* the part not yet written */
	rs->rec = r;
	rs->cap = cap;
	return 0;
}

int rtf_recset_add(struct rtf_recset *rs, const struct rtf_record *r)
{
	int rc = rtf_recset_reserve(rs, 1);
	if (rc < 0)
		return rc;
	rs->rec[rs->n++] = *r;
	return 0;
}

static const struct rtf_recset *sort_rs;

static int cmp_rec(const void *a, const void *b)
{
	const struct rtf_record *x = a, *y = b;
	int c = strcmp(sort_rs->tasks[x->task], sort_rs->tasks[y->task]);
	if (c)
		return c;
	return (x->job > y->job) - (x->job < y->job);
}

int rtf__recset_sort_fast(struct rtf_recset *rs); /* record_sort.c */

void rtf_recset_sort(struct rtf_recset *rs)
{
	if (rtf__recset_sort_fast(rs) == 0)
		return;
	/* (task, job) is unique in valid input, so qsort's instability does not show */
	sort_rs = rs;
	qsort(rs->rec, rs->n, sizeof(*rs->rec), cmp_rec);
	sort_rs = NULL;
}

void rtf_record_csv_header(FILE *out)
{
	fputs(RTF_CSV_HEADER "\n", out);
}

void rtf_record_csv_write(FILE *out, const char *task, const struct rtf_record *r)
{
	fprintf(out, "%s,%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64
		     ",%d\n",
		task, r->job, r->arrival_ns, r->start_ns, r->end_ns, r->exec_ns, r->deadline_ns,
		(int)r->cpu);
}

/* rtf_recset_write_csv(): record_csv.c (formatted by hand, one write per buffer) */

/* Strict decimal int64: optional '-', digits only, no overflow. */
static int parse_i64(const char *s, int64_t *v)
{
	if (!*s)
		return -EINVAL;
	const char *p = s;
	if (*p == '-')
		p++;
	if (!*p)
		return -EINVAL;
	for (const char *q = p; *q; q++)
		if (*q < '0' || *q > '9')
			return -EINVAL;
	errno = 0;
	long long x = strtoll(s, NULL, 10);
	if (errno == ERANGE)
		return -ERANGE;
	*v = x;
	return 0;
}

const char *rtf_record_check(const struct rtf_record *r, const struct rtf_record *prev)
{
	/* Times are ns since the run's t0, so never negative; that also keeps every
	 * difference (response, latency) inside int64. */
	if (r->job < 0)
		return "job < 0";
	if (r->arrival_ns < 0)
		return "arrival_ns < 0 (times are ns since the run's start)";
	if (r->start_ns < r->arrival_ns)
		return "start_ns < arrival_ns";
	if (r->end_ns < r->start_ns)
		return "end_ns < start_ns";
	if (r->exec_ns < 0)
		return "exec_ns < 0";
	if (r->exec_ns > r->end_ns - r->start_ns &&
	    r->exec_ns - (r->end_ns - r->start_ns) > RTF_RECORD_EXEC_SLACK_NS)
		return "exec_ns > end_ns - start_ns (a job cannot run longer than it took)";
	if (r->deadline_ns < r->arrival_ns)
		return "deadline_ns < arrival_ns";
	if (r->cpu < -1 || r->cpu > RTF_RECORD_MAX_CPU)
		return "cpu out of range (-1 or 0..8191)";
	if (prev && r->job <= prev->job)
		return "job not after the task's previous job";
	if (prev && r->arrival_ns <= prev->arrival_ns)
		return "arrival_ns not after the task's previous job's";
	return NULL;
}

static const char *const field_names[] = { "task", "job", "arrival_ns", "start_ns",
					    "end_ns", "exec_ns", "deadline_ns", "cpu" };

int rtf_recset_read_csv(const char *path, struct rtf_recset *rs, struct rtf_diag *diag)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return rtf_diag_set(diag, -errno, path, 0, "cannot open: %s", strerror(errno));
	struct rtf_recset tmp;
	rtf_recset_init(&tmp);
	int64_t *last_job = NULL; /* per task */
	size_t *last_rec = NULL;  /* per task: index of its previous record in tmp */
	char *line = NULL;
	size_t cap = 0;
	ssize_t len;
	int lineno = 0, rc = 0;
	int ncols = 8, col_wait = -1, col_pre = -1, col_origin = -1; /* from the header */
	bool origin_known = false; /* tmp.n_origin set by the first row */
	char **fld = NULL;
	while ((len = getline(&line, &cap, f)) >= 0) {
		lineno++;
		while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
			line[--len] = '\0';
		if (lineno == 1) {
			size_t hl = strlen(RTF_CSV_HEADER);
			if (strncmp(line, RTF_CSV_HEADER, hl) != 0 ||
			    (line[hl] != '\0' && line[hl] != ',')) {
				rc = rtf_diag_set(diag, RTF_E_CSV, path, 1,
						  "wrong header '%.200s' (expected '%s')", line,
						  RTF_CSV_HEADER);
				goto out;
			}
			/* appended columns: known ones by name, others ignored */
			for (char *p = line[hl] ? line + hl + 1 : NULL; p; ncols++) {
				char *c = strchr(p, ',');
				size_t n = c ? (size_t)(c - p) : strlen(p);
				if (n == 7 && strncmp(p, "wait_ns", 7) == 0)
					col_wait = ncols;
				else if (n == 11 && strncmp(p, "preemptions", 11) == 0)
					col_pre = ncols;
				else if (n == strlen(RTF_CSV_ORIGIN_COL) &&
					 strncmp(p, RTF_CSV_ORIGIN_COL, n) == 0)
					col_origin = ncols;
				p = c ? c + 1 : NULL;
			}
			tmp.sched_cols = col_wait >= 0 && col_pre >= 0;
			if (!(fld = calloc((size_t)ncols, sizeof(*fld)))) {
				rc = -ENOMEM;
				goto out;
			}
			continue;
		}
		if (len == 0) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno, "empty line");
			goto out;
		}
		int nf = 0;
		for (char *p = line, *tok; nf < ncols + 1; nf++) {
			tok = p;
			char *c = strchr(p, ',');
			if (nf < ncols)
				fld[nf] = tok;
			if (!c) {
				nf++;
				break;
			}
			*c = '\0';
			p = c + 1;
		}
		if (nf != ncols) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno,
					  "expected %d fields, found %s%d", ncols,
					  nf > ncols ? "more than " : "", nf > ncols ? ncols : nf);
			goto out;
		}
		if (!fld[0][0]) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno, "empty field 'task'");
			goto out;
		}
		int64_t v[7];
		for (int i = 0; i < 7; i++) {
			int e = parse_i64(fld[i + 1], &v[i]);
			if (e < 0) {
				rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno,
						  "field '%s': '%.40s' is not an integer%s",
						  field_names[i + 1], fld[i + 1],
						  e == -ERANGE ? " (out of range)" : "");
				goto out;
			}
		}
		struct rtf_record r = { .job = v[0], .arrival_ns = v[1], .start_ns = v[2],
					.end_ns = v[3], .exec_ns = v[4], .deadline_ns = v[5],
					.wait_ns = -1, .preemptions = -1 };
		if (tmp.sched_cols) {
			const int col[2] = { col_wait, col_pre };
			const char *nm[2] = { "wait_ns", "preemptions" };
			int64_t *dst[2] = { &r.wait_ns, &r.preemptions };
			for (int i = 0; i < 2; i++) {
				int e = parse_i64(fld[col[i]], dst[i]);
				if (e < 0 || *dst[i] < -1) {
					rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno,
							  "field '%s': '%.40s' is not an integer >= -1",
							  nm[i], fld[col[i]]);
					goto out;
				}
			}
		}
		for (unsigned c = 0; c < RTF_RECORD_ORIGINS; c++)
			r.origin_ns[c] = -1;
		if (col_origin >= 0) {
			/* origin_ns: one integer >= -1 per chain, joined by ';' (rtf_record.h) */
			unsigned no = 0;
			const char *p = fld[col_origin];
			bool ok = *p != '\0';
			while (ok && *p) {
				char one[32];
				size_t n = strcspn(p, ";");
				ok = n > 0 && n < sizeof(one) && no < RTF_RECORD_ORIGINS;
				if (ok) {
					memcpy(one, p, n);
					one[n] = '\0';
					ok = parse_i64(one, &r.origin_ns[no]) == 0 &&
					     r.origin_ns[no] >= -1;
					no++;
				}
				p += n;
				if (*p == ';')
					ok = ok && *++p != '\0';
			}
			if (ok && origin_known && no != tmp.n_origin)
				ok = false;
			if (!ok) {
				rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno,
						  "field '" RTF_CSV_ORIGIN_COL "': '%.40s' is not 1 to "
						  "%d integers >= -1 joined by ';', as many on every row",
						  fld[col_origin], RTF_RECORD_ORIGINS);
				goto out;
			}
			tmp.n_origin = no;
			origin_known = true;
		}
		if (v[6] < -1 || v[6] > INT32_MAX) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno, "field 'cpu': %" PRId64
					  " out of range", v[6]);
			goto out;
		}
		r.cpu = (int32_t)v[6];
		const char *bad = rtf_record_check(&r, NULL);
		if (bad) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno, "inconsistent record: %s",
					  bad);
			goto out;
		}
		unsigned before = tmp.n_tasks;
		int ti = rtf_recset_task(&tmp, fld[0]);
		if (ti < 0) {
			rc = ti;
			goto out;
		}
		if (tmp.n_tasks != before) {
			int64_t *lj = realloc(last_job, tmp.n_tasks * sizeof(*lj));
			if (lj)
				last_job = lj;
			size_t *lr = lj ? realloc(last_rec, tmp.n_tasks * sizeof(*lr)) : NULL;
			if (!lr) {
				rc = -ENOMEM;
				goto out;
			}
			last_rec = lr;
			last_job[ti] = -1;
			last_rec[ti] = SIZE_MAX;
		}
		if (r.job <= last_job[ti]) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno,
					  "field 'job': task '%s' job %" PRId64
					  " out of order (after job %" PRId64 ")",
					  fld[0], r.job, last_job[ti]);
			goto out;
		}
		if (last_rec[ti] != SIZE_MAX && (bad = rtf_record_check(&r, &tmp.rec[last_rec[ti]]))) {
			rc = rtf_diag_set(diag, RTF_E_CSV, path, lineno, "inconsistent record: %s "
					  "(task '%s' job %" PRId64 ")", bad, fld[0], r.job);
			goto out;
		}
		last_job[ti] = r.job;
		last_rec[ti] = tmp.n;
		r.task = (uint32_t)ti;
		if ((rc = rtf_recset_add(&tmp, &r)) < 0)
			goto out;
	}
	if (ferror(f)) {
		rc = rtf_diag_set(diag, -EIO, path, lineno, "read error");
		goto out;
	}
	if (lineno == 0) {
		rc = rtf_diag_set(diag, RTF_E_CSV, path, 0, "empty file (expected header '%s')",
				  RTF_CSV_HEADER);
		goto out;
	}
	if (tmp.n == 0) {
		rc = rtf_diag_set(diag, RTF_E_CSV, path, 1, "no records after the header");
		goto out;
	}
out:
	free(line);
	free(fld);
	free(last_job);
	free(last_rec);
	fclose(f);
	if (rc < 0) {
		rtf_recset_free(&tmp);
		return rc;
	}
	rtf_recset_free(rs);
	*rs = tmp;
	return 0;
}

int rtf_recset_load(const char *path, struct rtf_recset *rs, struct rtf_diag *diag)
{
	return rtf_recset_load_ex(path, 0, rs, diag);
}

int rtf_recset_load_ex(const char *path, unsigned flags, struct rtf_recset *rs,
		       struct rtf_diag *diag)
{
	if (!rtf__is_dir(path)) {
		if (!rtf__is_file(path))
			return access(path, F_OK) == 0
				       ? rtf_diag_set(diag, -EINVAL, path, 0, "not a regular file "
						      "or a directory (an instance CSV, a run or "
						      "a trace directory)")
				       : rtf_diag_set(diag, -ENOENT, path, 0,
						      "no such file or directory");
		return rtf_recset_read_csv(path, rs, diag);
	}
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/instances.csv", path);
	if (rtf__is_file(p))
		return rtf_recset_read_csv(p, rs, diag);
#if RTF_HAVE_BABELTRACE2
	/* a trace directory (or a run directory holding only trace/): trace_reader.c */
	return rtf_trace_read_opt(path, rs, NULL, (flags & RTF_LOAD_INCOMPLETE) != 0, diag);
#else
	(void)flags;
	return rtf_diag_set(diag, RTF_E_TRACE, path, 0,
			    "directory has no instances.csv, and this rtframe was built without "
			    "the babeltrace2 trace reader");
#endif
}

/* Nearest rank: the smallest sample with at least p% of the samples at or below it. */
static int64_t nearest_rank(const int64_t *sorted, size_t n, unsigned p)
{
	size_t rank = ((size_t)p * n + 99) / 100; /* ceil(p n / 100), 1-based */
	return sorted[rank > 0 ? rank - 1 : 0];
}

struct rtf_dist rtf_dist_of(int64_t *v, size_t n)
{
	struct rtf_dist d = { 0 };
	if (n == 0)
		return d;
	rtf__sort_i64(v, n);
	double sum = 0;
	for (size_t i = 0; i < n; i++)
		sum += (double)v[i];
	d.min = v[0];
	d.p50 = nearest_rank(v, n, 50);
	d.p90 = nearest_rank(v, n, 90);
	d.p99 = nearest_rank(v, n, 99);
	d.max = v[n - 1];
	d.mean = sum / (double)n;
	return d;
}

int rtf_task_stats(const struct rtf_recset *rs, unsigned ti, struct rtf_task_stats *st)
{
	memset(st, 0, sizeof(*st));
	st->task = ti < rs->n_tasks ? rs->tasks[ti] : NULL;
	size_t n = 0;
	for (size_t i = 0; i < rs->n; i++)
		n += rs->rec[i].task == ti;
	if (n == 0)
		return -ENOENT;
	int64_t *buf = malloc(3 * n * sizeof(*buf));
	if (!buf)
		return -ENOMEM;
	int64_t *ex = buf, *resp = buf + n, *lat = buf + 2 * n;
	size_t j = 0;
	for (size_t i = 0; i < rs->n; i++) {
		const struct rtf_record *r = &rs->rec[i];
		if (r->task != ti)
			continue;
		if (j == 0)
			st->rel_deadline_ns = r->deadline_ns - r->arrival_ns;
		ex[j] = r->exec_ns;
		resp[j] = r->end_ns - r->arrival_ns;
		lat[j] = r->start_ns - r->arrival_ns;
		st->misses += (size_t)rtf_record_missed(r);
		j++;
	}
	st->jobs = n;
	st->exec = rtf_dist_of(ex, n);
	st->response = rtf_dist_of(resp, n);
	st->latency = rtf_dist_of(lat, n);
	st->hrts = st->misses == 0;
	st->srts = st->exec.mean < (double)st->rel_deadline_ns;
	free(buf);
	return 0;
}
