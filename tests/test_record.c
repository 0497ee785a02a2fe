/* test_record.c - instance records (tcc/rtf_record.h): the strict CSV reader and
 * writer, per-task statistics, loading run directories.
 *
 * Every way a CSV can be wrong has a case that checks the code, the file and line
 * in the message, and that a failed read leaves the caller's set untouched.
 */
#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rtf_json.h"
#include "rtf_record.h"
#include "rtf_test.h"

static const char *write_tmp(const char *name, const char *text)
{
	static char path[1024];
	snprintf(path, sizeof(path), "%s/%s", rtf_test_tmpdir(), name);
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f);
	fputs(text, f);
	RTF_EQ_INT(fclose(f), 0);
	return path;
}

#define HDR RTF_CSV_HEADER "\n"

/* read text as a CSV; expect failure with "NAME:LINE: what" */
static void expect_bad(const char *text, int line, const char *what)
{
	const char *p = write_tmp("bad.csv", text);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_recset_read_csv(p, &rs, &d);
	RTF_EQ_INT(rc, RTF_E_CSV);
	char want[1200];
	if (line > 0)
		snprintf(want, sizeof(want), "%s:%d: %s", p, line, what);
	else
		snprintf(want, sizeof(want), "%s: %s", p, what);
	RTF_HAS_STR(d.msg, want);
	RTF_EQ_INT(rs.n, 0);
	RTF_EQ_INT(rs.n_tasks, 0);
}

RTF_TEST(reads_a_valid_file)
{
	const char *p = write_tmp("ok.csv", HDR "a,0,0,10,20,9,100,0\r\n"
						"b,0,5,6,7,1,50,1\n"
						"a,1,100,101,150,40,200,-1\n");
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(p, &rs, &d), 0);
	RTF_EQ_STR(d.msg, "");
	RTF_EQ_INT(rs.n, 3);
	RTF_EQ_INT(rs.n_tasks, 2);
	RTF_EQ_STR(rs.tasks[rs.rec[2].task], "a");
	RTF_EQ_INT(rs.rec[2].job, 1);
	RTF_EQ_INT(rs.rec[2].arrival_ns, 100);
	RTF_EQ_INT(rs.rec[2].start_ns, 101);
	RTF_EQ_INT(rs.rec[2].end_ns, 150);
	RTF_EQ_INT(rs.rec[2].exec_ns, 40);
	RTF_EQ_INT(rs.rec[2].deadline_ns, 200);
	RTF_EQ_INT(rs.rec[2].cpu, -1);
	rtf_recset_free(&rs);
}

RTF_TEST(write_then_read_round_trips)
{
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	int a = rtf_recset_task(&rs, "plant"), b = rtf_recset_task(&rs, "load");
	RTF_EQ_INT(rtf_recset_task(&rs, "plant"), a);
	for (int k = 0; k < 100; k++) {
		struct rtf_record r = { .task = (uint32_t)(k % 2 ? b : a), .job = k / 2,
					.arrival_ns = INT64_C(25000000) * k, .cpu = k % 3 };
		r.start_ns = r.arrival_ns + 1000 + k;
		r.end_ns = r.start_ns + 5000000000LL;
		r.exec_ns = 4999999999LL - k;
		r.deadline_ns = r.arrival_ns + 25000000;
		RTF_EQ_INT(rtf_recset_add(&rs, &r), 0);
	}
	char path[1024];
	snprintf(path, sizeof(path), "%s/rt.csv", rtf_test_tmpdir());
	FILE *f = fopen(path, "w");
	RTF_EQ_INT(rtf_recset_write_csv(&rs, f), 0);
	fclose(f);
	struct rtf_recset back;
	rtf_recset_init(&back);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(path, &back, &d), 0);
	RTF_EQ_INT(back.n, rs.n);
	for (size_t i = 0; i < rs.n; i++) {
		RTF_EQ_STR(back.tasks[back.rec[i].task], rs.tasks[rs.rec[i].task]);
		RTF_EQ_INT(back.rec[i].job, rs.rec[i].job);
		RTF_EQ_INT(back.rec[i].start_ns, rs.rec[i].start_ns);
		RTF_EQ_INT(back.rec[i].end_ns, rs.rec[i].end_ns);
		RTF_EQ_INT(back.rec[i].exec_ns, rs.rec[i].exec_ns);
		RTF_EQ_INT(back.rec[i].deadline_ns, rs.rec[i].deadline_ns);
		RTF_EQ_INT(back.rec[i].cpu, rs.rec[i].cpu);
	}
	rtf_recset_free(&rs);
	rtf_recset_free(&back);
}

RTF_TEST(every_bad_csv_class)
{
	expect_bad("", 0, "empty file");
	expect_bad(HDR, 1, "no records after the header");
	expect_bad("task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns\n", 1, "wrong header");
	expect_bad("a,0,0,10,20,9,100,0\n", 1, "wrong header");
	expect_bad(HDR "a,0,0,10,20,9x,100,0\n", 2, "field 'exec_ns': '9x' is not an integer");
	expect_bad(HDR "a,0,0,10,20,,100,0\n", 2, "field 'exec_ns': '' is not an integer");
	expect_bad(HDR "a,0,0,10,20,+9,100,0\n", 2, "field 'exec_ns': '+9' is not an integer");
	expect_bad(HDR "a,0,0,1.5,20,9,100,0\n", 2, "field 'start_ns': '1.5' is not an integer");
	expect_bad(HDR "a,0,0,10,99999999999999999999,9,100,0\n", 2,
		   "field 'end_ns': '99999999999999999999' is not an integer (out of range)");
	expect_bad(HDR "a,0,0,10,20,9,100\n", 2, "expected 8 fields, found 7");
	expect_bad(HDR "a,0,0,10,20,9,100,0,7\n", 2, "expected 8 fields, found more than 8");
	expect_bad(HDR ",0,0,10,20,9,100,0\n", 2, "empty field 'task'");
	expect_bad(HDR "a,0,0,10,20,9,100,0\n\na,1,100,110,120,9,200,0\n", 3, "empty line");
	expect_bad(HDR "a,-1,0,10,20,9,100,0\n", 2, "inconsistent record: job < 0");
	expect_bad(HDR "a,0,10,5,20,9,100,0\n", 2, "inconsistent record: start_ns < arrival_ns");
	expect_bad(HDR "a,0,0,10,5,9,100,0\n", 2, "inconsistent record: end_ns < start_ns");
	expect_bad(HDR "a,0,0,10,20,-9,100,0\n", 2, "inconsistent record: exec_ns < 0");
	expect_bad(HDR "a,0,50,60,70,9,40,0\n", 2, "inconsistent record: deadline_ns < arrival_ns");
	expect_bad(HDR "a,0,0,10,20,9,100,-2\n", 2, "field 'cpu': -2 out of range");
	expect_bad(HDR "a,0,0,10,20,9,100,0\na,0,100,110,120,9,200,0\n", 3,
		   "field 'job': task 'a' job 0 out of order (after job 0)");
	expect_bad(HDR "a,3,0,10,20,9,100,0\nb,0,0,1,2,1,9,0\na,2,100,110,120,9,200,0\n", 4,
		   "field 'job': task 'a' job 2 out of order (after job 3)");
}

/* origin_ns (runs of a set with chains): per chain, joined by ';', -1 for none; it
 * round-trips through write and read, and a malformed one is a line naming it */
#define HDR_O "task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns,cpu,origin_ns\n"
RTF_TEST(origin_column_round_trips_and_bad_ones_fail)
{
	const char *ok = write_tmp("o.csv", HDR_O "a,0,0,10,20,9,100,0,-1;-1\n"
				    "b,0,0,30,40,9,100,0,10;-1\n");
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(ok, &rs, &d), 0);
	RTF_EQ_INT(rs.n_origin, 2);
	RTF_EQ_INT(rs.rec[1].origin_ns[0], 10);
	RTF_EQ_INT(rs.rec[1].origin_ns[1], -1);
	RTF_EQ_INT(rs.rec[1].origin_ns[2], -1);
	char path[1024];
	snprintf(path, sizeof(path), "%s/o-back.csv", rtf_test_tmpdir());
	FILE *f = fopen(path, "w");
	RTF_EQ_INT(rtf_recset_write_csv(&rs, f), 0);
	fclose(f);
	rtf_recset_free(&rs);
	f = fopen(path, "r");
	char buf[512];
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	fclose(f);
	buf[n] = '\0';
	RTF_EQ_STR(buf, HDR_O "a,0,0,10,20,9,100,0,-1;-1\nb,0,0,30,40,9,100,0,10;-1\n");
	const char *why = "field 'origin_ns'";
	expect_bad(HDR_O "a,0,0,10,20,9,100,0,\n", 2, why);
	expect_bad(HDR_O "a,0,0,10,20,9,100,0,1;\n", 2, why);
	expect_bad(HDR_O "a,0,0,10,20,9,100,0,1;;2\n", 2, why);
	expect_bad(HDR_O "a,0,0,10,20,9,100,0,-2\n", 2, why);
	expect_bad(HDR_O "a,0,0,10,20,9,100,0,1;2;3;4;5\n", 2, why);
	expect_bad(HDR_O "a,0,0,10,20,9,100,0,1;2\na,1,100,110,120,9,200,0,3\n", 3, why);
}

RTF_TEST(a_failed_read_leaves_the_set_untouched)
{
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	const char *ok = write_tmp("ok2.csv", HDR "a,0,0,10,20,9,100,0\n");
	RTF_EQ_INT(rtf_recset_read_csv(ok, &rs, &d), 0);
	const char *bad = write_tmp("bad2.csv", HDR "b,0,0,10,20,9,100,0\nb,x,0,0,0,0,0,0\n");
	RTF_EQ_INT(rtf_recset_read_csv(bad, &rs, &d), RTF_E_CSV);
	RTF_EQ_INT(rs.n, 1);
	RTF_EQ_STR(rs.tasks[0], "a");
	rtf_recset_free(&rs);
}

RTF_TEST(missing_file_and_directory_inputs)
{
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	char p[1024];
	snprintf(p, sizeof(p), "%s/nope.csv", rtf_test_tmpdir());
	RTF_EQ_INT(rtf_recset_load(p, &rs, &d), -ENOENT);
	RTF_HAS_STR(d.msg, "nope.csv: no such file or directory");
	/* a run directory: its instances.csv */
	snprintf(p, sizeof(p), "%s/rundir", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(p, 0755), 0);
	char csv[1100];
	snprintf(csv, sizeof(csv), "%s/instances.csv", p);
	FILE *f = fopen(csv, "w");
	fputs(HDR "a,0,0,10,20,9,100,0\na,1,100,110,120,9,200,0\n", f);
	fclose(f);
	d.msg[0] = '\0';
	RTF_EQ_INT(rtf_recset_load(p, &rs, &d), 0);
	RTF_EQ_INT(rs.n, 2);
	rtf_recset_free(&rs);
	/* a directory with neither: an error naming it (trace reader or not) */
	snprintf(p, sizeof(p), "%s/emptydir", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(p, 0755), 0);
	d.msg[0] = '\0';
	RTF_CMP_INT(rtf_recset_load(p, &rs, &d), <, 0);
	RTF_HAS_STR(d.msg, "emptydir");
	RTF_EQ_INT(rs.n, 0);
}

RTF_TEST(nearest_rank_percentiles)
{
	int64_t v[100];
	for (int i = 0; i < 100; i++)
		v[i] = 100 - i; /* unsorted on purpose */
	struct rtf_dist d = rtf_dist_of(v, 100);
	RTF_EQ_INT(d.min, 1);
	RTF_EQ_INT(d.p50, 50);
	RTF_EQ_INT(d.p90, 90);
	RTF_EQ_INT(d.p99, 99);
	RTF_EQ_INT(d.max, 100);
	RTF_NEAR(d.mean, 50.5, 1e-12);
	int64_t one = 7;
	d = rtf_dist_of(&one, 1);
	RTF_EQ_INT(d.p50, 7);
	RTF_EQ_INT(d.p99, 7);
	int64_t three[3] = { 30, 10, 20 };
	d = rtf_dist_of(three, 3);
	RTF_EQ_INT(d.p50, 20); /* ceil(1.5) = rank 2 */
	RTF_EQ_INT(d.p90, 30);
	d = rtf_dist_of(NULL, 0);
	RTF_EQ_INT(d.max, 0);
}

RTF_TEST(task_stats)
{
	const char *p = write_tmp("st.csv", HDR "a,0,0,2,12,10,100,0\n"
						"b,0,0,0,1,1,5,0\n"
						"a,1,100,110,230,30,200,0\n"   /* misses: 230 > 200 */
						"a,2,200,201,221,20,300,0\n");
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(p, &rs, &d), 0);
	struct rtf_task_stats st;
	RTF_EQ_INT(rtf_task_stats(&rs, 0, &st), 0);
	RTF_EQ_STR(st.task, "a");
	RTF_EQ_INT(st.jobs, 3);
	RTF_EQ_INT(st.misses, 1);
	RTF_EQ_INT(st.rel_deadline_ns, 100);
	RTF_EQ_INT(st.exec.min, 10);
	RTF_EQ_INT(st.exec.max, 30);
	RTF_NEAR(st.exec.mean, 20, 1e-12);
	RTF_EQ_INT(st.response.max, 130);  /* 230 - 100 */
	RTF_EQ_INT(st.latency.max, 10);    /* 110 - 100 */
	RTF_EQ_INT(st.latency.min, 1);
	RTF_ASSERT(!st.hrts);
	RTF_ASSERT(st.srts);               /* mean 20 < 100 */
	RTF_EQ_INT(rtf_task_stats(&rs, 5, &st), -ENOENT);
	rtf_recset_free(&rs);
}

static uint64_t lcg(uint64_t *x)
{
	*x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
	return *x >> 33;
}

static void same_dist(const struct rtf_dist *x, const struct rtf_dist *y)
{
	RTF_EQ_INT(x->min, y->min);
	RTF_EQ_INT(x->p50, y->p50);
	RTF_EQ_INT(x->p90, y->p90);
	RTF_EQ_INT(x->p99, y->p99);
	RTF_EQ_INT(x->max, y->max);
	RTF_NEAR(x->mean, y->mean, 0);
}

static int cmp_i64_test(const void *a, const void *b)
{
	int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
	return (x > y) - (x < y);
}

/* rtf__sort_i64 gives qsort's order on arrays large enough for its radix sort:
 * full-range values (negative ones and both extremes), a small range, values sharing
 * their low bits, already sorted, descending and constant input. */
RTF_TEST(sort_i64_equals_qsort)
{
	const size_t n = 20000;
	int64_t *v = malloc(n * sizeof(*v)), *w = malloc(n * sizeof(*w));
	RTF_ASSERT(v && w);
	uint64_t x = 777;
	for (int kind = 0; kind < 6; kind++) {
		for (size_t i = 0; i < n; i++) {
			uint64_t r = lcg(&x) << 32;
			r ^= lcg(&x);
			switch (kind) {
			case 0: v[i] = (int64_t)r; break;
			case 1: v[i] = 5000000 + (int64_t)(r % 3000); break;
			case 2: v[i] = (int64_t)(r % 1000) * 4096 - 7; break;
			case 3: v[i] = (int64_t)i * 3; break;
			case 4: v[i] = -(int64_t)i; break;
			default: v[i] = 42; break;
			}
		}
		if (kind == 0) {
			v[1] = INT64_MIN;
			v[2] = INT64_MAX;
		}
		memcpy(w, v, n * sizeof(*v));
		qsort(w, n, sizeof(*w), cmp_i64_test);
		rtf__sort_i64(v, n);
		for (size_t i = 0; i < n; i++)
			if (v[i] != w[i]) {
				RTF_EQ_INT(v[i], w[i]);
				break;
			}
	}
	free(v);
	free(w);
}

/* rtf_recset_stats_all equals rtf_task_stats task by task, with the records
 * interleaved (gathered for all tasks at once) and grouped by task (one task at a
 * time), for small tasks and ones large enough for the radix sort; compact records
 * (rs->jrec) give the same statistics and the same instances.csv bytes. */
RTF_TEST(stats_all_matches_task_stats_in_both_orders)
{
	static const unsigned jobs[] = { 3, 9000, 0, 5000 };
	const unsigned nt = 4;
	for (int grouped = 0; grouped < 2; grouped++) {
		struct rtf_recset rs;
		rtf_recset_init(&rs);
		RTF_EQ_INT(rtf_recset_task(&rs, "a"), 0);
		RTF_EQ_INT(rtf_recset_task(&rs, "b"), 1);
		RTF_EQ_INT(rtf_recset_task(&rs, "none"), 2);
		RTF_EQ_INT(rtf_recset_task(&rs, "c"), 3);
		uint64_t x = 12345;
		unsigned k[4] = { 0 };
		for (unsigned left = 3 + 9000 + 5000; left > 0; left--) {
			unsigned t;
			if (grouped) /* a, then b, then c */
				t = k[0] < jobs[0] ? 0 : k[1] < jobs[1] ? 1 : 3;
			else
				do
					t = (unsigned)(lcg(&x) % nt);
				while (k[t] >= jobs[t]);
			int64_t l = (int64_t)k[t] * 1000, c = (int64_t)(lcg(&x) % 700);
			int64_t st0 = l + (int64_t)(lcg(&x) % 300);
			struct rtf_record r = { .task = t, .job = k[t], .arrival_ns = l,
						.start_ns = st0, .end_ns = st0 + c, .exec_ns = c,
						.deadline_ns = l + 900, .cpu = 0 };
			RTF_EQ_INT(rtf_recset_add(&rs, &r), 0);
			k[t]++;
		}
		struct rtf_task_stats all[4], one;
		int has[4];
		RTF_EQ_INT(rtf_recset_stats_all(&rs, all, has), 0);
		for (unsigned t = 0; t < nt; t++) {
			RTF_EQ_INT(has[t], jobs[t] > 0);
			if (!jobs[t]) {
				RTF_EQ_INT(rtf_task_stats(&rs, t, &one), -ENOENT);
				continue;
			}
			RTF_EQ_INT(rtf_task_stats(&rs, t, &one), 0);
			RTF_EQ_STR(all[t].task, one.task);
			RTF_EQ_INT(all[t].jobs, jobs[t]);
			RTF_EQ_INT(all[t].misses, one.misses);
			if (jobs[t] > 100) /* some end after l + 900 */
				RTF_CMP_INT(one.misses, >, 0);
			RTF_EQ_INT(all[t].rel_deadline_ns, one.rel_deadline_ns);
			same_dist(&all[t].exec, &one.exec);
			same_dist(&all[t].response, &one.response);
			same_dist(&all[t].latency, &one.latency);
			RTF_EQ_INT(all[t].hrts, one.hrts);
			RTF_EQ_INT(all[t].srts, one.srts);
		}
		/* the same records compact (rs->jrec, as the simulator keeps them): the
		 * same statistics and the same CSV bytes */
		struct rtf_recset cs;
		rtf_recset_init(&cs);
		for (unsigned t = 0; t < nt; t++)
			RTF_EQ_INT(rtf_recset_task(&cs, rs.tasks[t]), (int)t);
		cs.jrec = malloc(rs.n * sizeof(*cs.jrec));
		cs.jtask = malloc(nt * sizeof(*cs.jtask));
		RTF_ASSERT(cs.jrec && cs.jtask);
		for (unsigned t = 0; t < nt; t++) /* the records' l = k 1000, d = l + 900 */
			cs.jtask[t] = (struct rtf_jobrec_task){ .off_ns = 0, .period_ns = 1000,
								.rel_deadline_ns = 900 };
		for (size_t i = 0; i < rs.n; i++) {
			const struct rtf_record *r = &rs.rec[i];
			if (i % 7 == 0)
				rs.rec[i].cpu = (int32_t)(i % 3) - 1;
			RTF_ASSERT(rtf_jobrec_pack(&cs.jrec[i], r->task, r->cpu, r->job, r->arrival_ns,
						   r->start_ns, r->end_ns, r->exec_ns));
		}
		cs.n = rs.n;
		struct rtf_task_stats call[4];
		int chas[4];
		RTF_EQ_INT(rtf_recset_stats_all(&cs, call, chas), 0);
		for (unsigned t = 0; t < nt; t++) {
			RTF_EQ_INT(chas[t], has[t]);
			if (!has[t])
				continue;
			RTF_EQ_STR(call[t].task, all[t].task);
			RTF_EQ_INT(call[t].jobs, all[t].jobs);
			RTF_EQ_INT(call[t].misses, all[t].misses);
			RTF_EQ_INT(call[t].rel_deadline_ns, all[t].rel_deadline_ns);
			same_dist(&call[t].exec, &all[t].exec);
			same_dist(&call[t].response, &all[t].response);
			same_dist(&call[t].latency, &all[t].latency);
		}
		char *full = NULL, *compact = NULL;
		size_t nfull = 0, ncompact = 0;
		FILE *f = open_memstream(&full, &nfull), *g = open_memstream(&compact, &ncompact);
		RTF_ASSERT(f && g);
		RTF_EQ_INT(rtf_recset_write_csv(&rs, f), 0);
		RTF_EQ_INT(rtf_recset_write_csv(&cs, g), 0);
		fclose(f);
		fclose(g);
		RTF_EQ_INT(ncompact, nfull);
		RTF_ASSERT(nfull > 0 && memcmp(full, compact, nfull) == 0);
		free(full);
		free(compact);
		rtf_recset_free(&cs);
		rtf_recset_free(&rs);
	}
}

/* A large set to a regular file is written in two parts at once (record_csv.c): the
 * same bytes as one pass to a memory stream, after what the stream already held and
 * with its position at the end (so the next write follows), from full and compact
 * records, with values of every width (0, negative, around powers of ten, 19
 * digits); a file open for appending is written in one pass, the same bytes. */
RTF_TEST(large_csv_in_two_parts_same_bytes)
{
	const size_t n = (1u << 18) + 4099; /* above the two-part threshold */
	struct rtf_recset rs, cs;
	rtf_recset_init(&rs);
	rtf_recset_init(&cs);
	RTF_EQ_INT(rtf_recset_task(&rs, "first"), 0);
	RTF_EQ_INT(rtf_recset_task(&rs, "b"), 1);
	RTF_EQ_INT(rtf_recset_task(&cs, "first"), 0);
	RTF_EQ_INT(rtf_recset_task(&cs, "b"), 1);
	RTF_EQ_INT(rtf_recset_reserve(&rs, n), 0);
	cs.jrec = malloc(n * sizeof(*cs.jrec));
	cs.jtask = malloc(2 * sizeof(*cs.jtask));
	RTF_ASSERT(cs.jrec && cs.jtask);
	static const int64_t T[2] = { 999, 1000003 }, off[2] = { 0, 7 };
	for (unsigned t = 0; t < 2; t++)
		cs.jtask[t] = (struct rtf_jobrec_task){ .off_ns = off[t], .period_ns = T[t],
							.rel_deadline_ns = T[t] - 1 };
	uint64_t x = 99;
	for (size_t i = 0; i < n; i++) {
		unsigned t = i < n / 3 ? 0 : 1; /* the cut falls inside task b */
		int64_t k = (int64_t)(t ? i - n / 3 : i), l = off[t] + k * T[t];
		static const int64_t mag[] = { 1, 9, 10, 99, 100, 9999, 10000, 99999999,
					       100000000, 999999999 };
		int64_t lat = mag[lcg(&x) % 10] - 1, run = mag[lcg(&x) % 10];
		int64_t c = (i % 11 == 0) ? 0 : run;
		int32_t cpu = (int32_t)(lcg(&x) % 4) - 1;
		rs.rec[rs.n++] = (struct rtf_record){ .task = t, .cpu = cpu, .job = k,
						      .arrival_ns = l, .start_ns = l + lat,
						      .end_ns = l + lat + run, .exec_ns = c,
						      .deadline_ns = l + T[t] - 1 };
		RTF_ASSERT(rtf_jobrec_pack(&cs.jrec[i], t, cpu, k, l, l + lat, l + lat + run, c));
	}
	cs.n = n;
	/* and one record of 19-digit times: full records only */
	rs.rec[n - 1].end_ns = rs.rec[n - 1].deadline_ns = INT64_MAX / 2;
	char *one = NULL;
	size_t n_one = 0;
	FILE *m = open_memstream(&one, &n_one);
	RTF_ASSERT(m);
	RTF_EQ_INT(rtf_recset_write_csv(&rs, m), 0);
	fclose(m);
	for (int variant = 0; variant < 3; variant++) {
		const struct rtf_recset *w = variant == 1 ? &cs : &rs;
		char path[1024];
		snprintf(path, sizeof(path), "%s/two-parts-%d.csv", rtf_test_tmpdir(), variant);
		unlink(path);
		FILE *f = fopen(path, variant == 2 ? "a" : "w");
		RTF_ASSERT(f);
		fputs("before\n", f); /* still in the stream's buffer */
		RTF_EQ_INT(rtf_recset_write_csv(w, f), 0);
		fputs("after\n", f);
		RTF_EQ_INT(fclose(f), 0);
		size_t got_n = 0;
		char *got = rtf_test_slurp(path, &got_n);
		RTF_ASSERT(got);
		/* compact records cannot hold the 19-digit line: compare up to it */
		const char *last = one + n_one - 1;
		while (last > one && last[-1] != '\n')
			last--;
		size_t body = variant == 1 ? (size_t)(last - one) : n_one;
		RTF_CMP_INT(got_n, >, 7 + body);
		RTF_EQ_INT(memcmp(got, "before\n", 7), 0);
		RTF_EQ_INT(memcmp(got + 7, one, body), 0);
		if (variant != 1) {
			RTF_EQ_INT(got_n, 7 + n_one + 6);
			RTF_EQ_STR(got + 7 + n_one, "after\n");
		}
		free(got);
	}
	free(one);
	rtf_recset_free(&rs);
	rtf_recset_free(&cs);
}

RTF_TEST(sort_by_task_then_job)
{
	const char *p = write_tmp("so.csv", HDR "z,5,50,50,51,1,59,0\n"
						"a,1,10,10,11,1,19,0\n"
						"z,6,60,60,61,1,69,0\n"
						"a,2,20,20,21,1,29,0\n");
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(p, &rs, &d), 0);
	rtf_recset_sort(&rs);
	const char *want_t[] = { "a", "a", "z", "z" };
	int64_t want_j[] = { 1, 2, 5, 6 };
	for (int i = 0; i < 4; i++) {
		RTF_EQ_STR(rs.tasks[rs.rec[i].task], want_t[i]);
		RTF_EQ_INT(rs.rec[i].job, want_j[i]);
	}
	rtf_recset_free(&rs);
}

RTF_TEST(json_strings_are_escaped)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	rtf_json_str(m, "a\"b\\c\nd\x01");
	fclose(m);
	RTF_EQ_STR(buf, "\"a\\\"b\\\\c\\u000ad\\u0001\"");
	free(buf);
}

RTF_TEST(a_device_is_not_called_missing)
{
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_CMP_INT(rtf_recset_load("/dev/null", &rs, &d), <, 0);
	RTF_HAS_STR(d.msg, "/dev/null: not a regular file or a directory");
}

/* The hand-made CSV writer gives the bytes of the printf one, record for record,
 * at every integer width and sign, across many buffer flushes. */
RTF_TEST(csv_writer_equals_printf_formatting)
{
	static const int64_t edge[] = { 0, 1, -1, 9, 10, 99, 100, 101, 999, 1000, -10, -99,
					-100, 1234567890123LL, INT64_MAX, INT64_MIN, INT64_MIN + 1,
					INT32_MAX, INT32_MIN, 4999999999LL, 9999, 10000, 10001,
					99999999, 100000000, 100000001, -100000000,
					9999999999999999LL, 10000000000000000LL,
					10000000000000001LL, 123456789012345678LL,
					-999999999999999999LL, 1000000000000000000LL };
	const size_t ne = sizeof(edge) / sizeof(edge[0]);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	RTF_EQ_INT(rtf_recset_task(&rs, "a"), 0);
	RTF_EQ_INT(rtf_recset_task(&rs, "a-much-longer-task-name_0123456789"), 1);
	for (size_t k = 0; k < 60000; k++) { /* ~4 MiB: several buffers */
		struct rtf_record r = { .task = (uint32_t)(k % 2), .job = edge[k % ne],
					.arrival_ns = edge[(k / 2) % ne], .start_ns = edge[(k / 3) % ne],
					.end_ns = edge[(k / 5) % ne], .exec_ns = edge[(k / 7) % ne],
					.deadline_ns = edge[(k / 11) % ne],
					.cpu = (int32_t)(k % 5 == 0 ? -1 : k % 5 == 1 ? INT32_MAX
							: k % 5 == 2 ? INT32_MIN : (int64_t)k) };
		RTF_EQ_INT(rtf_recset_add(&rs, &r), 0);
	}
	char *fast = NULL, *slow = NULL;
	size_t nf = 0, ns = 0;
	FILE *f = open_memstream(&fast, &nf), *g = open_memstream(&slow, &ns);
	RTF_ASSERT(f && g);
	RTF_EQ_INT(rtf_recset_write_csv(&rs, f), 0);
	rtf_record_csv_header(g);
	for (size_t i = 0; i < rs.n; i++)
		rtf_record_csv_write(g, rs.tasks[rs.rec[i].task], &rs.rec[i]);
	fclose(f);
	fclose(g);
	RTF_EQ_INT(nf, ns);
	for (size_t i = 0; i < ns; i++)
		if (fast[i] != slow[i]) {
			size_t b = i > 40 ? i - 40 : 0;
			rtf_test_fail(__FILE__, __LINE__, "byte %zu differs: '%.80s' vs '%.80s'", i,
				      fast + b, slow + b);
		}
	free(fast);
	free(slow);
	rtf_recset_free(&rs);
}

/* rtf_recset_sort gives (task name, job) order both when each task's jobs come in
 * order (its counting-sort path) and when they do not (its qsort path). */
RTF_TEST(sort_orders_by_task_name_then_job_either_way)
{
	for (int shuffled = 0; shuffled < 2; shuffled++) {
		struct rtf_recset rs;
		rtf_recset_init(&rs);
		RTF_EQ_INT(rtf_recset_task(&rs, "plant"), 0);
		RTF_EQ_INT(rtf_recset_task(&rs, "ctrl"), 1);
		RTF_EQ_INT(rtf_recset_task(&rs, "log"), 2);
		for (int k = 0; k < 300; k++) {
			int job = shuffled ? (k * 7) % 100 : k / 3;
			struct rtf_record r = { .task = (uint32_t)(k % 3), .job = job,
						.arrival_ns = k };
			RTF_EQ_INT(rtf_recset_add(&rs, &r), 0);
		}
		rtf_recset_sort(&rs);
		RTF_EQ_INT(rs.n, 300);
		for (size_t i = 1; i < rs.n; i++) {
			int c = strcmp(rs.tasks[rs.rec[i - 1].task], rs.tasks[rs.rec[i].task]);
			RTF_ASSERT(c < 0 || (c == 0 && rs.rec[i - 1].job < rs.rec[i].job));
		}
		RTF_EQ_STR(rs.tasks[rs.rec[0].task], "ctrl");
		RTF_EQ_STR(rs.tasks[rs.rec[299].task], "plant");
		rtf_recset_free(&rs);
	}
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
