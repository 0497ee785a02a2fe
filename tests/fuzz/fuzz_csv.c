/* fuzz_csv.c - libFuzzer harness for the instance-CSV reader (tcc/record.c).
 *
 * Input: the bytes of a file, written to the harness's tmpfs directory and read
 * with rtf_recset_read_csv. Invariants:
 *   failure: the code is negative, diag is one non-empty line "PATH:[LINE:] ..."
 *            with LINE inside the file, and the caller's set is left untouched;
 *   success: at least one record; every record has a valid task index, job >= 0,
 *            start >= arrival, end >= start, exec >= 0, cpu >= -1, and jobs strictly
 *            increase per task; task names are non-empty, unique, and free of ','
 *            and '\n' (so the CSV can be written back; a '\r' inside a name is
 *            data, only a line's trailing ones are line ending);
 *   round trip: rtf_recset_write_csv of the set, read again, gives the same
 *            records in the same order;
 *   consumers: what `rtframe tcc FILE --json` runs on a CSV it accepted
 *            (rtf_recset_sort, rtf_task_stats, rtf_tcc_task_analyze and the text
 *            and JSON reports) runs without undefined behaviour; each task's stats
 *            count its jobs, order min <= p50 <= p99 <= max, and give no negative
 *            execution, response or release latency; the analysis accepts the set
 *            and its JSON report is valid JSON (no nan/inf).
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_records.h"
#include "fuzz_util.h"
#include "rtf_record.h"
#include "rtf_tcc.h"

static void check_set(const struct rtf_recset *rs)
{
	RTF_FUZZ_ASSERT(rs->n > 0, "accepted a CSV with no records");
	RTF_FUZZ_ASSERT(rs->n_tasks > 0, "records but no task names");
	for (unsigned i = 0; i < rs->n_tasks; i++) {
		const char *t = rs->tasks[i];
		RTF_FUZZ_ASSERT(t && t[0], "task %u has an empty name", i);
		RTF_FUZZ_ASSERT(!strpbrk(t, ",\n"), "task name \"%s\" has ',' or a newline", t);
		for (unsigned j = 0; j < i; j++)
			RTF_FUZZ_ASSERT(strcmp(rs->tasks[j], t) != 0, "task \"%s\" listed twice", t);
	}
	int64_t *last = malloc(rs->n_tasks * sizeof(*last));
	if (!last)
		abort();
	for (unsigned i = 0; i < rs->n_tasks; i++)
		last[i] = INT64_MIN;
	for (size_t i = 0; i < rs->n; i++) {
		const struct rtf_record *r = &rs->rec[i];
		rtf_fuzz_check_record(rs, i);
		RTF_FUZZ_ASSERT(r->job > last[r->task],
				"record %zu: task %s job %lld not after job %lld", i,
				rs->tasks[r->task], (long long)r->job, (long long)last[r->task]);
		last[r->task] = r->job;
	}
	free(last);
}

static void check_same(const struct rtf_recset *a, const struct rtf_recset *b)
{
	RTF_FUZZ_ASSERT(a->n == b->n, "round trip: %zu records, then %zu", a->n, b->n);
	for (size_t i = 0; i < a->n; i++) {
		const struct rtf_record *x = &a->rec[i], *y = &b->rec[i];
		RTF_FUZZ_ASSERT(strcmp(a->tasks[x->task], b->tasks[y->task]) == 0 &&
					x->job == y->job && x->arrival_ns == y->arrival_ns &&
					x->start_ns == y->start_ns && x->end_ns == y->end_ns &&
					x->exec_ns == y->exec_ns &&
					x->deadline_ns == y->deadline_ns && x->cpu == y->cpu,
				"round trip: record %zu differs", i);
	}
}

static void check_stats(const struct rtf_recset *rs)
{
	for (unsigned ti = 0; ti < rs->n_tasks; ti++) {
		struct rtf_task_stats st;
		int rc = rtf_task_stats(rs, ti, &st);
		RTF_FUZZ_ASSERT(rc == 0, "rtf_task_stats(%u) = %d on an accepted set", ti, rc);
		size_t n = 0;
		for (size_t i = 0; i < rs->n; i++)
			n += rs->rec[i].task == ti;
		RTF_FUZZ_ASSERT(st.jobs == n, "stats: %zu jobs, counted %zu", st.jobs, n);
		RTF_FUZZ_ASSERT(st.misses <= st.jobs, "stats: more misses than jobs");
		const struct rtf_dist *d[] = { &st.exec, &st.response, &st.latency };
		for (int k = 0; k < 3; k++) {
			RTF_FUZZ_ASSERT(d[k]->min <= d[k]->p50 && d[k]->p50 <= d[k]->p90 &&
						d[k]->p90 <= d[k]->p99 && d[k]->p99 <= d[k]->max,
					"stats: percentiles out of order");
			/* c >= 0, f - l >= 0 and s - l >= 0 hold for every accepted record */
			RTF_FUZZ_ASSERT(d[k]->min >= 0, "stats: %s min %lld < 0 (overflow?)",
					k == 0 ? "exec" : k == 1 ? "response" : "latency",
					(long long)d[k]->min);
		}
	}
}

/* A strict JSON (RFC 8259) recogniser: returns the end of the value at p, or NULL. */
static const char *json_ws(const char *p)
{
	while (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')
		p++;
	return p;
}

static const char *json_value(const char *p, int depth);

static const char *json_string(const char *p)
{
	if (*p++ != '"')
		return NULL;
	for (; *p != '"'; p++) {
		if ((unsigned char)*p < 0x20)
			return NULL; /* includes the terminating NUL */
		if (*p != '\\')
			continue;
		p++;
		if (*p == 'u') {
			for (int i = 1; i <= 4; i++)
				if (!strchr("0123456789abcdefABCDEF", p[i]) || !p[i])
					return NULL;
			p += 4;
		} else if (!*p || !strchr("\"\\/bfnrt", *p)) {
			return NULL;
		}
	}
	return p + 1;
}

static const char *json_digits(const char *p)
{
	if (*p < '0' || *p > '9')
		return NULL;
	while (*p >= '0' && *p <= '9')
		p++;
	return p;
}

static const char *json_number(const char *p)
{
	if (*p == '-')
		p++;
	if (*p == '0')
		p++;
	else if (!(p = json_digits(p)))
		return NULL;
	if (*p == '.' && !(p = json_digits(p + 1)))
		return NULL;
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '+' || *p == '-')
			p++;
		if (!(p = json_digits(p)))
			return NULL;
	}
	return p;
}

static const char *json_members(const char *p, char close, int depth)
{
	p = json_ws(p + 1);
	if (*p == close)
		return p + 1;
	for (;;) {
		if (close == '}') {
			if (!(p = json_string(p)))
				return NULL;
			p = json_ws(p);
			if (*p++ != ':')
				return NULL;
		}
		if (!(p = json_value(p, depth + 1)))
			return NULL;
		p = json_ws(p);
		if (*p == close)
			return p + 1;
		if (*p++ != ',')
			return NULL;
		p = json_ws(p);
	}
}

static const char *json_value(const char *p, int depth)
{
	p = json_ws(p);
	if (depth > 64)
		return NULL;
	switch (*p) {
	case '{':
		return json_members(p, '}', depth);
	case '[':
		return json_members(p, ']', depth);
	case '"':
		return json_string(p);
	case 't':
		return strncmp(p, "true", 4) == 0 ? p + 4 : NULL;
	case 'f':
		return strncmp(p, "false", 5) == 0 ? p + 5 : NULL;
	case 'n':
		return strncmp(p, "null", 4) == 0 ? p + 4 : NULL;
	default:
		return json_number(p);
	}
}

static void check_tcc(const struct rtf_recset *rs, const char *path)
{
	FILE *null = fopen("/dev/null", "w");
	if (!null)
		abort();
	for (unsigned ti = 0; ti < rs->n_tasks; ti++) {
		struct rtf_tcc_params par = RTF_TCC_PARAMS_DEFAULT;
		struct rtf_tcc_task t;
		struct rtf_diag diag = { .msg = "" };
		int rc = rtf_tcc_task_analyze(rs, ti, &par, path, &t, &diag);
		RTF_FUZZ_ASSERT(rc == 0, "rtf_tcc_task_analyze(%u) = %d on an accepted CSV: %s", ti,
				rc, diag.msg);
		char *json = NULL;
		size_t len = 0;
		FILE *m = open_memstream(&json, &len);
		if (!m)
			abort();
		rtf_tcc_report_json(m, &t);
		fclose(m);
		const char *end = json_value(json, 0);
		RTF_FUZZ_ASSERT(end && *json_ws(end) == '\0',
				"task %s: JSON report is not valid JSON near offset %td: %.300s",
				t.name, end ? end - json : (ptrdiff_t)-1, json);
		free(json);
		rtf_tcc_report_text(null, &t);
		char line[512];
		rtf_tcc_conclusion(&t, line, sizeof(line));
		RTF_FUZZ_ASSERT(line[0] && !strchr(line, '\n'), "task %s: conclusion \"%s\"",
				t.name, line);
		rtf_tcc_task_free(&t);
	}
	fclose(null);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char path[4096];
	rtf_fuzz_write_file("in.csv", data, size, path, sizeof(path));

	struct rtf_recset rs;
	struct rtf_diag diag = { .msg = "" };
	rtf_recset_init(&rs);
	int rc = rtf_recset_read_csv(path, &rs, &diag);
	if (rc < 0) {
		rtf_fuzz_check_diag(&diag, path, rtf_fuzz_lines(data, size),
				    "rtf_recset_read_csv");
		RTF_FUZZ_ASSERT(rs.n == 0 && rs.rec == NULL && rs.tasks == NULL,
				"failed read modified the caller's set");
		return 0;
	}
	RTF_FUZZ_ASSERT(rc == 0, "rtf_recset_read_csv returned %d", rc);
	check_set(&rs);

	/* write back and read again */
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	if (!m)
		abort();
	rc = rtf_recset_write_csv(&rs, m);
	fclose(m);
	RTF_FUZZ_ASSERT(rc == 0, "rtf_recset_write_csv = %d", rc);
	char path2[4096];
	rtf_fuzz_write_file("out.csv", buf, len, path2, sizeof(path2));
	free(buf);
	struct rtf_recset rs2;
	struct rtf_diag diag2 = { .msg = "" };
	rtf_recset_init(&rs2);
	rc = rtf_recset_read_csv(path2, &rs2, &diag2);
	RTF_FUZZ_ASSERT(rc == 0, "written CSV does not read back: %s", diag2.msg);
	check_same(&rs, &rs2);
	rtf_recset_free(&rs2);

	check_stats(&rs);
	check_tcc(&rs, path);
	rtf_recset_sort(&rs);
	check_stats(&rs);
	rtf_recset_free(&rs);
	return 0;
}
