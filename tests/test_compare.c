/* test_compare.c - `rtframe compare` and `rtframe sweep` on short real runs (0.5 s),
 * and `rtframe compare --simulate`.
 *
 * Structural checks only: the table and files hold one row per scheduler/variant
 * and task, the JSON parses with the documented keys, runs land in their own
 * directories, bad input is refused before anything runs (exit 2, no output
 * directory), and a fleet of N quadrotors per job comes out linear in N. The
 * predictions (RTA bound, wcet-model simulation) stand next to the measured worst
 * response, with null and a note where a policy has no analysis or no simulator
 * model; for rm on one CPU the RTA bound is at least the simulated worst.
 * Needs root for SCHED_FIFO / SCHED_DEADLINE; otherwise runs with --best-effort.
 */
#include <sys/stat.h>
#include <unistd.h>

#include "json_mini.h"
#include "rtf_test.h"
#include "rtf_why.h"

static char out[1 << 17];

static const char *be(void)
{
	return geteuid() == 0 ? "" : " --best-effort";
}

static int rtframe(const char *args)
{
	return rtf_test_cli(out, sizeof(out), "%s%s", args, be());
}

/* rtframe(args), which must exit 0 */
static void rtframe_ok(const char *args)
{
	int rc = rtframe(args);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "exit %d: %s", rc, out);
}

static bool exists(const char *path)
{
	struct stat st;
	return lstat(path, &st) == 0;
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		rtf_test_fail(__FILE__, __LINE__, "cannot open %s", path);
	static char buf[1 << 18];
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

/* The JSON file at path into o, or fail naming it. */
static void json_file(const char *path, struct jm *o)
{
	if (!jm_parse(slurp(path), o))
		rtf_test_fail(__FILE__, __LINE__, "%s is not JSON", path);
}

static int count_lines(const char *text)
{
	int n = 0;
	for (const char *p = text; *p; p++)
		n += *p == '\n';
	return n;
}

/* The columns compare.csv and sweep.csv append after metric: the variant's
 * interference from outside the set, a plant's control quality, and the task's
 * miss causes (the last one). */
static const char *const new_cols[] = {
	"foreign_ns", "foreign_jobs", "kernel_ns", "kernel_jobs", "control_iae_position",
	"control_ise_position", "control_iae_yaw", "control_ise_yaw", "control_max_position",
	"control_max_altitude", "control_max_yaw", "control_settling_max_s", "miss_causes",
};
#define N_NEW_COLS ((int)(sizeof(new_cols) / sizeof(new_cols[0])))

/* In the CSV line [p, e), where its last n fields begin: at the comma before them, or
 * at p when the line has no more than n. */
static const char *fields_back(const char *p, const char *e, int n)
{
	const char *q = e;
	for (int k = 0; k < n && q > p; k++)
		do
			q--;
		while (q > p && *q != ',');
	return q;
}

/* csv with the last N_NEW_COLS fields of every line cut off (what older readers
 * see), so the checks of the older columns hold as they were written. */
static const char *csv_older(const char *csv)
{
	static char buf[1 << 18];
	size_t n = 0;
	for (const char *p = csv; *p;) {
		const char *e = strchr(p, '\n');
		if (!e)
			e = p + strlen(p);
		const char *cut = fields_back(p, e, N_NEW_COLS);
		if (n + (size_t)(cut - p) + 2 >= sizeof(buf))
			rtf_test_fail(__FILE__, __LINE__, "CSV too long");
		memcpy(buf + n, p, (size_t)(cut - p));
		n += (size_t)(cut - p);
		buf[n++] = '\n';
		p = *e ? e + 1 : e;
	}
	buf[n] = '\0';
	return buf;
}

/* Field col (by the header's names) of the CSV line that starts with prefix. */
static void csv_field(const char *csv, const char *prefix, const char *col, char *buf,
		      size_t len)
{
	int idx = -1, i = 0;
	const char *hend = strchr(csv, '\n');
	for (const char *p = csv; p && p < hend; i++) {
		const char *c = memchr(p, ',', (size_t)(hend - p));
		const char *e = c ? c : hend;
		if ((size_t)(e - p) == strlen(col) && strncmp(p, col, strlen(col)) == 0)
			idx = i;
		p = c ? c + 1 : NULL;
	}
	if (idx < 0)
		rtf_test_fail(__FILE__, __LINE__, "no CSV column %s", col);
	char want[256];
	snprintf(want, sizeof(want), "\n%s", prefix);
	const char *p = strstr(csv, want);
	if (!p)
		rtf_test_fail(__FILE__, __LINE__, "no CSV row starting %s", prefix);
	p++;
	for (i = 0; i < idx && p; i++) {
		p = strpbrk(p, ",\n");
		p = p && *p == ',' ? p + 1 : NULL;
	}
	if (!p)
		rtf_test_fail(__FILE__, __LINE__, "row %s has no field %s", prefix, col);
	size_t l = strcspn(p, ",\n");
	snprintf(buf, len, "%.*s", (int)l, p);
}

/* compare.csv's or sweep.csv's header ends with the new columns, in order. */
static void has_new_cols(const char *csv)
{
	char want[1024] = "";
	for (int k = 0; k < N_NEW_COLS; k++)
		snprintf(want + strlen(want), sizeof(want) - strlen(want), ",%s", new_cols[k]);
	strcat(want, "\n");
	const char *e = strchr(csv, '\n');
	RTF_ASSERT(e && (size_t)(e + 1 - csv) >= strlen(want));
	RTF_ASSERT(strncmp(e + 1 - strlen(want), want, strlen(want)) == 0);
}

RTF_TEST(compare_rm_edf_table_csv_json)
{
	char dir[1024], args[4096], p[1200];
	snprintf(dir, sizeof(dir), "%s/cmp", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers rm,edf --duration 500ms "
		 "--no-trace --out '%s'", dir);
	rtframe_ok(args);
	/* the table: a header and a row per scheduler and task */
	RTF_HAS_STR(out, "scheduler");
	RTF_HAS_STR(out, "e_GCS,G");
	RTF_HAS_STR(out, "\nrm ");
	RTF_HAS_STR(out, "\nedf ");
	RTF_HAS_STR(out, " plant ");
	RTF_HAS_STR(out, " load ");
	/* measured max, pWCET and declared wcet side by side (real runs only) */
	RTF_HAS_STR(out, "execution budgets (exec): measured max, pWCET at p = 1e-09 per job");
	RTF_HAS_STR(out, "pWCET GEV   pWCET GPD       wcet");
	/* each variant's progress: stderr is no terminal here, so its final line only,
	 * then the per-task response min/avg/max */
	const char *pl = strstr(out, "rtframe compare: [1/2] rm  ");
	RTF_ASSERT(pl != NULL);
	RTF_ASSERT(strstr(out, "rtframe compare: [2/2] edf  ") != NULL);
	RTF_ASSERT(strchr(pl, '\r') == NULL || strchr(pl, '\r') > strchr(pl, '\n'));
	long progress_jobs = -1;
	const char *pj = strstr(pl, "  jobs ");
	RTF_ASSERT(pj != NULL && pj < strchr(pl, '\n'));
	progress_jobs = strtol(pj + 7, NULL, 10);
	RTF_HAS_STR(out, "rtframe compare:   plant response min ");
	RTF_HAS_STR(out, "rtframe compare:   load  response min ");
	/* one run directory each */
	snprintf(p, sizeof(p), "%s/rm/instances.csv", dir);
	RTF_ASSERT(exists(p));
	snprintf(p, sizeof(p), "%s/edf/instances.csv", dir);
	RTF_ASSERT(exists(p));
	/* compare.csv: header + 2 schedulers x 2 tasks */
	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	const char *csv = slurp(p);
	RTF_EQ_INT(count_lines(csv), 5);
	RTF_HAS_STR(csv, "scheduler,task,jobs,misses,exec_p50_ns,exec_p99_ns,exec_max_ns,"
			 "response_p50_ns,response_p99_ns,response_max_ns,latency_p99_ns,rt_class,"
			 "c_min,e_gcs_g_ns");
	RTF_HAS_STR(csv, "\nrm,plant,");
	RTF_HAS_STR(csv, "\nedf,load,");
	/* compare.json */
	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm o;
	json_file(p, &o);
	RTF_EQ_INT(jm_get(&o, "file_version")->num, 1);
	struct jm *s = jm_get(&o, "schedulers");
	RTF_ASSERT(s && s->t == JM_ARR);
	RTF_EQ_INT(s->n, 2);
	const char *names[] = { "rm", "edf" };
	for (size_t i = 0; i < 2; i++) {
		struct jm *e = &s->items[i];
		RTF_EQ_STR(jm_get(e, "scheduler")->str, names[i]);
		RTF_EQ_STR(jm_get(e, "status")->str, "complete");
		struct jm *tasks = jm_get(e, "tasks");
		RTF_ASSERT(tasks && tasks->t == JM_ARR);
		RTF_EQ_INT(tasks->n, 2);
		for (size_t k = 0; k < tasks->n; k++) {
			struct jm *t = &tasks->items[k];
			static const char *const num[] = { "jobs", "misses", "latency_p99_ns", "c_min" };
			for (int q = 0; q < 4; q++)
				if (!jm_get(t, num[q]) || jm_get(t, num[q])->t != JM_NUM)
					rtf_test_fail(__FILE__, __LINE__, "%s: %s missing", names[i],
						      num[q]);
			/* e_GCS,G (Eq. 72) exists only with an upper bound: null without one */
			bool bounded = strcmp(jm_get(t, "bound")->str, "none") != 0;
			RTF_ASSERT(jm_get(t, "e_gcs_g_ns") != NULL);
			RTF_EQ_INT(jm_get(t, "e_gcs_g_ns")->t == JM_NUM, bounded);
			RTF_ASSERT(jm_get(jm_get(t, "exec"), "p99"));
			RTF_ASSERT(jm_get(jm_get(t, "response"), "max"));
			RTF_EQ_INT(jm_get(t, "rt_class")->t, JM_STR);
			/* 500 ms: plant 10 ms -> 50 jobs, load 20 ms -> 25 jobs (+-1) */
			double jobs = jm_get(t, "jobs")->num;
			bool plant = strcmp(jm_get(t, "task")->str, "plant") == 0;
			RTF_NEAR(jobs, plant ? 50 : 25, 1);
			if (i == 0)
				progress_jobs -= (long)jobs;
		}
	}
	RTF_EQ_INT(progress_jobs, 0); /* rm's progress line counted every job of its run */
	jm_free(&o);
}

/* A number member, or fail naming it. */
static double num_of(struct jm *obj, const char *key, const char *what)
{
	struct jm *m = jm_get(obj, key);
	if (!m || m->t != JM_NUM)
		rtf_test_fail(__FILE__, __LINE__, "%s: %s is not a number", what, key);
	return m->num;
}

static bool is_null(struct jm *obj, const char *key)
{
	struct jm *m = jm_get(obj, key);
	return m && m->t == JM_NULL;
}

/* The last n comma-separated fields of the CSV line that starts with prefix, before
 * its field metric (the last of the older columns). */
static void csv_tail(const char *csv, const char *prefix, int n, char *buf, size_t len)
{
	char want[256];
	snprintf(want, sizeof(want), "\n%s", prefix);
	const char *p = strstr(csv_older(csv), want);
	if (!p)
		rtf_test_fail(__FILE__, __LINE__, "no CSV row starting %s", prefix);
	p++;
	const char *e = fields_back(p, strchr(p, '\n'), 1); /* drop the metric column */
	const char *q = fields_back(p, e, n);
	snprintf(buf, len, "%.*s", (int)(e - q - 1), q + 1);
}

RTF_TEST(compare_predictions_next_to_measurements)
{
	char dir[1024], args[4096], p[1200], tail[256];
	snprintf(dir, sizeof(dir), "%s/cmp-pred", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers rm,nice:0 --duration 300ms "
		 "--no-trace --out '%s'", dir);
	rtframe_ok(args);
	RTF_HAS_STR(out, "worst-case response time: RTA bound, simulated");
	RTF_HAS_STR(out, "RTA bound");
	RTF_HAS_STR(out, "measured <= RTA");
	/* nice has neither analysis nor simulator model: "-" and notes, not an error */
	RTF_HAS_STR(out, "nice:0: not simulated: scheduler 'nice' has no simulator model");
	RTF_HAS_STR(out, "nice:0: RTA: ");

	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	const char *csv = slurp(p);
	RTF_EQ_INT(count_lines(csv), 5);
	RTF_HAS_STR(csv_older(csv), ",complexity,rta_ns,sim_max_response_ns,max_response_ns,metric\n");
	csv_tail(csv, "nice:0,plant,", 3, tail, sizeof(tail));
	RTF_ASSERT(strncmp(tail, ",,", 2) == 0 && tail[2] >= '1' && tail[2] <= '9');
	csv_tail(csv, "rm,load,", 3, tail, sizeof(tail));
	long long a, b, c;
	RTF_EQ_INT(sscanf(tail, "%lld,%lld,%lld", &a, &b, &c), 3);

	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm o;
	json_file(p, &o);
	RTF_EQ_STR(jm_get(&o, "mode")->str, "run");
	struct jm *s = jm_get(&o, "schedulers");
	RTF_EQ_INT(s->n, 2);
	/* rm: bound, simulated and measured worst side by side */
	struct jm *rm = &s->items[0];
	RTF_EQ_STR(jm_get(rm, "scheduler")->str, "rm");
	RTF_ASSERT(jm_get(rm, "schedulable")->t == JM_STR);
	RTF_ASSERT(is_null(rm, "sim_note"));
	struct jm *tasks = jm_get(rm, "tasks");
	RTF_EQ_INT(tasks->n, 2);
	for (size_t k = 0; k < tasks->n; k++) {
		struct jm *t = &tasks->items[k];
		const char *name = jm_get(t, "task")->str;
		double rta = num_of(t, "rta_ns", name), sim = num_of(t, "sim_max_response_ns", name);
		double meas = num_of(t, "max_response_ns", name);
		RTF_EQ_STR(jm_get(t, "rta_status")->str, "bound");
		RTF_CMP_INT(rta, >=, sim);
		RTF_CMP_INT(sim, >, 0);
		/* the measured worst is the run's own response maximum */
		RTF_EQ_INT(meas, num_of(jm_get(t, "response"), "max", name));
		RTF_ASSERT(jm_get(t, "within_rta_bound")->t == JM_BOOL);
		RTF_EQ_INT(jm_get(t, "within_rta_bound")->b, meas <= rta);
	}
	/* nice:0: null predictions with notes, the measurement still there */
	struct jm *nice = &s->items[1];
	RTF_EQ_STR(jm_get(nice, "status")->str, "complete");
	RTF_HAS_STR(jm_get(nice, "sim_note")->str, "'nice'");
	RTF_ASSERT(jm_get(nice, "rta_note")->t == JM_STR);
	tasks = jm_get(nice, "tasks");
	RTF_EQ_INT(tasks->n, 2);
	for (size_t k = 0; k < tasks->n; k++) {
		struct jm *t = &tasks->items[k];
		RTF_ASSERT(is_null(t, "rta_ns"));
		RTF_ASSERT(is_null(t, "sim_max_response_ns"));
		RTF_ASSERT(is_null(t, "within_rta_bound"));
		RTF_EQ_STR(jm_get(t, "rta_status")->str, "not_analysed");
		RTF_CMP_INT(num_of(t, "max_response_ns", "nice"), >, 0);
	}
	jm_free(&o);
}

RTF_TEST(compare_simulate_rm_bound_holds)
{
	char dir[1024], args[4096], p[1200], tail[256];
	snprintf(dir, sizeof(dir), "%s/cmp-sim", rtf_test_tmpdir());
	/* one CPU, so RTA is the exact uniprocessor analysis and tasks interfere */
	snprintf(args, sizeof(args),
		 "compare configs/mixed-rm.yaml --schedulers rm,edf --simulate --set cpus=0 "
		 "--duration 2s --out '%s'", dir);
	rtframe_ok(args);
	RTF_HAS_STR(out, "simulated (every job at its wcet), not measured");
	RTF_HAS_STR(out, "sim <= RTA");
	/* the layout of a real comparison, with simulation run directories */
	static const char *const files[] = { "config.yaml", "instances.csv", "summary.json" };
	for (int i = 0; i < 3; i++) {
		snprintf(p, sizeof(p), "%s/rm/%s", dir, files[i]);
		if (!exists(p))
			rtf_test_fail(__FILE__, __LINE__, "%s missing", p);
	}
	snprintf(p, sizeof(p), "%s/edf/summary.json", dir);
	struct jm sum;
	json_file(p, &sum);
	RTF_EQ_STR(jm_get(&sum, "mode")->str, "simulate");
	RTF_ASSERT(jm_get(&sum, "simulation") != NULL);
	jm_free(&sum);

	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	const char *csv = slurp(p);
	RTF_EQ_INT(count_lines(csv), 9); /* header + 2 schedulers x 4 tasks */
	csv_tail(csv, "rm,logger,", 3, tail, sizeof(tail));
	long long a, b;
	char rest[8] = "";
	RTF_EQ_INT(sscanf(tail, "%lld,%lld,%7s", &a, &b, rest), 2); /* nothing measured */
	RTF_CMP_INT(a, >=, b);
	/* the interference and control columns are there, empty: nothing ran */
	has_new_cols(csv);
	static const char *const rows[] = { "rm,plant,", "rm,logger,", "edf,controller," };
	for (int r = 0; r < 3; r++)
		for (int k = 0; k < N_NEW_COLS; k++) {
			char f[64];
			csv_field(csv, rows[r], new_cols[k], f, sizeof(f));
			RTF_EQ_STR(f, "");
		}

	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm o;
	json_file(p, &o);
	RTF_EQ_STR(jm_get(&o, "mode")->str, "simulate");
	struct jm *s = jm_get(&o, "schedulers");
	RTF_EQ_INT(s->n, 2);
	struct jm *rm = &s->items[0], *edf = &s->items[1];
	RTF_EQ_STR(jm_get(rm, "status")->str, "complete");
	RTF_ASSERT(is_null(rm, "interference") && is_null(edf, "interference"));
	RTF_ASSERT(is_null(rm, "control") && is_null(edf, "control"));
	RTF_ASSERT(jm_get(rm, "real_time")->t == JM_BOOL && !jm_get(rm, "real_time")->b);
	struct jm *tasks = jm_get(rm, "tasks");
	RTF_EQ_INT(tasks->n, 4);
	int interfered = 0;
	for (size_t k = 0; k < tasks->n; k++) {
		struct jm *t = &tasks->items[k];
		const char *name = jm_get(t, "task")->str;
		double rta = num_of(t, "rta_ns", name), sim = num_of(t, "sim_max_response_ns", name);
		/* RTA is an upper bound of every response under the wcet model from a
		 * synchronous release */
		if (!(rta >= sim))
			rtf_test_fail(__FILE__, __LINE__, "%s: RTA %.0f < simulated %.0f", name, rta,
				      sim);
		/* the simulated worst is the simulation's own response maximum */
		RTF_EQ_INT(sim, num_of(jm_get(t, "response"), "max", name));
		RTF_ASSERT(is_null(t, "max_response_ns"));
		RTF_ASSERT(jm_get(t, "within_rta_bound")->b);
		/* each job runs its wcet at least; some task is preempted on one CPU */
		double wcet = num_of(jm_get(t, "exec"), "max", name);
		RTF_CMP_INT(sim, >=, wcet);
		interfered += sim > wcet;
	}
	RTF_CMP_INT(interfered, >=, 1);
	/* edf: no RTA bound (its exact test is QPA), the simulation still there */
	RTF_ASSERT(jm_get(edf, "rta_note")->t == JM_STR);
	tasks = jm_get(edf, "tasks");
	for (size_t k = 0; k < tasks->n; k++) {
		RTF_ASSERT(is_null(&tasks->items[k], "rta_ns"));
		RTF_CMP_INT(num_of(&tasks->items[k], "sim_max_response_ns", "edf"), >, 0);
	}
	jm_free(&o);
}

/* A real comparison of the closed loop: compare.csv and compare.json carry each
 * variant's interference from outside the set (the attribution `rtframe why` makes
 * of its run's kernel trace) and its plant's control quality, equal to the values
 * in the variant's own summary.json; a task that is no plant has empty control
 * fields. Without a kernel trace (no tracefs) the interference is empty/null. */
RTF_TEST(compare_files_carry_interference_and_control)
{
	char dir[1024], args[4096], p[1200], f[128];
	snprintf(dir, sizeof(dir), "%s/cmp-cl", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare configs/closed-loop.yaml --schedulers rm,nice:0 --duration 1200ms "
		 "--no-trace --out '%s'", dir);
	rtframe_ok(args);
	RTF_HAS_STR(out, "foreign   jobs     kernel   jobs  misses\n");
	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	static char csv[1 << 17];
	snprintf(csv, sizeof(csv), "%s", slurp(p));
	has_new_cols(csv);
	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm o;
	json_file(p, &o);
	struct jm *s = jm_get(&o, "schedulers");
	RTF_EQ_INT(s->n, 2);
	static const char *const lab[] = { "rm", "nice:0" }, *const dirs[] = { "rm", "nice_0" };
	int traced = 0;
	for (int k = 0; k < 2; k++) {
		struct jm *v = &s->items[k];
		RTF_EQ_STR(jm_get(v, "scheduler")->str, lab[k]);
		RTF_EQ_STR(jm_get(v, "status")->str, "complete");
		snprintf(p, sizeof(p), "%s/%s/summary.json", dir, dirs[k]);
		struct jm sum;
		json_file(p, &sum);
		char row[64];
		/* control: the plant's numbers are the run's own */
		struct jm *c = jm_get(jm_get(v, "control"), "plant");
		struct jm *sc = jm_get(jm_get(&sum, "control"), "plant");
		if (!c || !sc)
			rtf_test_fail(__FILE__, __LINE__, "%s: no control.plant", lab[k]);
		static const char *const grp[] = { "iae", "ise", "max" };
		static const char *const comp[] = { "position", "yaw" };
		snprintf(row, sizeof(row), "%s,plant,", lab[k]);
		for (int g = 0; g < 3; g++)
			for (int q = 0; q < 2; q++) {
				double want = num_of(jm_get(sc, grp[g]), comp[q], "summary.json");
				RTF_EQ_INT(num_of(jm_get(c, grp[g]), comp[q], "compare.json") == want, 1);
				char col[64];
				snprintf(col, sizeof(col), "control_%s_%s", grp[g], comp[q]);
				if (g == 2 && q == 0)
					snprintf(col, sizeof(col), "control_max_position");
				if (g == 2 && q == 1)
					snprintf(col, sizeof(col), "control_max_yaw");
				csv_field(csv, row, col, f, sizeof(f));
				RTF_EQ_INT(strtod(f, NULL) == want && f[0], 1);
			}
		double alt = num_of(sc, "max_altitude", "summary.json");
		RTF_EQ_INT(num_of(c, "max_altitude", "compare.json") == alt, 1);
		RTF_ASSERT(alt > 0); /* the gust from 1 s on lifts it */
		csv_field(csv, row, "control_max_altitude", f, sizeof(f));
		RTF_EQ_INT(strtod(f, NULL) == alt, 1);
		RTF_EQ_INT(num_of(c, "steps", "compare.json"), num_of(sc, "steps", "summary.json"));
		struct jm *st = jm_get(c, "settling_max_s"), *sst = jm_get(sc, "settling_max_s");
		RTF_ASSERT(st && sst && st->t == sst->t);
		csv_field(csv, row, "control_settling_max_s", f, sizeof(f));
		if (sst->t == JM_NUM) {
			RTF_EQ_INT(st->num == sst->num, 1);
			RTF_EQ_INT(strtod(f, NULL) == sst->num && f[0], 1);
		} else {
			RTF_EQ_STR(f, ""); /* never settled */
		}
		/* the other tasks have no control quality (miss_causes, the last, they have) */
		snprintf(row, sizeof(row), "%s,hog,", lab[k]);
		for (int q = 4; q < N_NEW_COLS - 1; q++) {
			csv_field(csv, row, new_cols[q], f, sizeof(f));
			RTF_EQ_STR(f, "");
		}
		/* interference: known exactly when the run recorded a kernel trace */
		struct jm *kt = jm_get(&sum, "kernel_trace");
		bool rec = kt && jm_get(kt, "recorded") && jm_get(kt, "recorded")->b;
		struct jm *in = jm_get(v, "interference");
		RTF_ASSERT(in != NULL);
		snprintf(row, sizeof(row), "%s,imu,", lab[k]);
		if (!rec) {
			RTF_EQ_INT(in->t, JM_NULL);
			for (int q = 0; q < 4; q++) {
				csv_field(csv, row, new_cols[q], f, sizeof(f));
				RTF_EQ_STR(f, "");
			}
			jm_free(&sum);
			continue;
		}
		traced++;
		double jobs = 0;
		struct jm *tasks = jm_get(v, "tasks");
		for (size_t t = 0; t < tasks->n; t++)
			jobs += num_of(&tasks->items[t], "jobs", lab[k]);
		static const char *const who[] = { "foreign", "kernel" };
		for (int w = 0; w < 2; w++) {
			struct jm *x = jm_get(in, who[w]);
			double ns = num_of(x, "ns", who[w]), hit = num_of(x, "jobs", who[w]);
			RTF_CMP_INT(ns, >=, 0);
			RTF_CMP_INT(hit, <=, jobs);
			RTF_EQ_INT(ns > 0, hit > 0); /* a job is hit when it lost time */
			/* one form only: the structure, no flat keys beside it */
			char key[64];
			snprintf(key, sizeof(key), "%s_interference_ns", who[w]);
			RTF_ASSERT(jm_get(v, key) == NULL);
			for (int t = 0; t < 2; t++) { /* the same on every row of the variant */
				snprintf(row, sizeof(row), "%s,%s,", lab[k], t ? "controller" : "imu");
				snprintf(key, sizeof(key), "%s_ns", who[w]);
				csv_field(csv, row, key, f, sizeof(f));
				RTF_EQ_INT(strtoll(f, NULL, 10), (long long)ns);
				snprintf(key, sizeof(key), "%s_jobs", who[w]);
				csv_field(csv, row, key, f, sizeof(f));
				RTF_EQ_INT(strtoll(f, NULL, 10), (long long)hit);
			}
		}
		/* what `rtframe why` attributes in the variant's run */
		snprintf(p, sizeof(p), "%s/%s", dir, dirs[k]);
		struct rtf_why wy;
		struct rtf_why_opts wo = { .job = -1 };
		struct rtf_diag d = { .msg = "" };
		if (rtf_why_load(p, &wo, &wy, &d) != 0)
			rtf_test_fail(__FILE__, __LINE__, "why %s: %s", p, d.msg);
		struct rtf_why_outside ws;
		rtf_why_outside(&wy, &ws);
		rtf_why_free(&wy);
		RTF_EQ_INT(num_of(jm_get(in, "foreign"), "ns", "foreign"), ws.foreign_ns);
		RTF_EQ_INT(num_of(jm_get(in, "foreign"), "jobs", "foreign"), ws.foreign_jobs);
		RTF_EQ_INT(num_of(jm_get(in, "kernel"), "ns", "kernel"), ws.kernel_ns);
		RTF_EQ_INT(num_of(jm_get(in, "kernel"), "jobs", "kernel"), ws.kernel_jobs);
		jm_free(&sum);
	}
	if (!traced)
		printf("compare_files_carry_interference_and_control: no kernel trace here, "
		       "interference checked as null only\n");
	jm_free(&o);
}

/* A job that runs longer than its declared wcet and misses is an overrun in compare,
 * as in `rtframe why` on the variant's run directory: compare attributes each run
 * with the wcets of the set it ran (its config.yaml). Every job of `long` spins 3 ms
 * of CPU time against a wcet of 1 ms and a deadline of 2 ms, so every job misses
 * and overruns by at least 2 ms. compare.json's and compare.csv's miss_causes must
 * equal why --json's, cause for cause, and name overrun. */
RTF_TEST(compare_names_an_overrun_as_why_does)
{
	char cfg[1024], dir[1024], args[4096], p[1200], f[256];
	snprintf(cfg, sizeof(cfg), "%s/overrun.yaml", rtf_test_tmpdir());
	FILE *y = fopen(cfg, "w");
	if (!y || fputs("name: overrun\nduration: 200ms\nscheduler: rm\ncpus: [0]\ntasks:\n"
			"  - name: long\n    kind: load\n    period: 10ms\n    deadline: 2ms\n"
			"    wcet: 1ms\n    load: {exec: 3ms}\n"
			"  - name: short\n    kind: load\n    period: 20ms\n    wcet: 1ms\n"
			"    load: {exec: 100us}\n", y) < 0 || fclose(y) != 0)
		rtf_test_fail(__FILE__, __LINE__, "cannot write %s", cfg);
	snprintf(dir, sizeof(dir), "%s/cmp-overrun", rtf_test_tmpdir());
	snprintf(args, sizeof(args), "compare '%s' --schedulers rm --no-trace --out '%s'", cfg,
		 dir);
	rtframe_ok(args);
	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm cj;
	json_file(p, &cj);
	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	static char csv[1 << 17];
	snprintf(csv, sizeof(csv), "%s", slurp(p));
	snprintf(args, sizeof(args), "why '%s/rm' --json", dir);
	rtframe_ok(args);
	struct jm wj;
	if (!jm_parse(out, &wj))
		rtf_test_fail(__FILE__, __LINE__, "why --json is not JSON: %s", out);
	struct jm *v = &jm_get(&cj, "schedulers")->items[0];
	struct jm *ct = jm_get(v, "tasks"), *wt = jm_get(&wj, "tasks");
	RTF_EQ_INT(ct->n, 2);
	RTF_EQ_INT(wt->n, ct->n);
	double overruns = 0;
	for (size_t i = 0; i < ct->n; i++) {
		const char *name = jm_get(&ct->items[i], "task")->str;
		struct jm *w = NULL;
		for (size_t j = 0; j < wt->n; j++)
			if (strcmp(jm_get(&wt->items[j], "task")->str, name) == 0)
				w = &wt->items[j];
		if (!w)
			rtf_test_fail(__FILE__, __LINE__, "why has no task %s", name);
		struct jm *a = jm_get(&ct->items[i], "miss_causes"), *b = jm_get(w, "miss_causes");
		RTF_ASSERT(a && a->t == JM_OBJ && b && b->t == JM_OBJ);
		RTF_EQ_INT(a->n, b->n);
		char want[256] = "";
		for (size_t c = 0; c < b->n; c++) {
			RTF_EQ_INT(num_of(a, b->keys[c], name), b->items[c].num);
			snprintf(want + strlen(want), sizeof(want) - strlen(want), "%s%s:%.0f",
				 c ? " " : "", b->keys[c], b->items[c].num);
		}
		/* the CSV says the same, in the same order (rtf_why.h's list of causes) */
		char row[64];
		snprintf(row, sizeof(row), "rm,%s,", name);
		csv_field(csv, row, "miss_causes", f, sizeof(f));
		RTF_EQ_STR(f, b->n ? want : "none");
		if (strcmp(name, "long") == 0) {
			double misses = num_of(&ct->items[i], "misses", name);
			RTF_CMP_INT(misses, >, 0);
			struct jm *o = jm_get(a, "overrun");
			if (!o)
				rtf_test_fail(__FILE__, __LINE__, "long: no overrun in %s", want);
			overruns = o->num;
		}
	}
	/* with or without a kernel trace (--no-trace stops LTTng only; the overrun
	 * needs the records and the wcets alone) long's misses exceeded its wcet */
	RTF_CMP_INT(overruns, >, 0);
	RTF_HAS_STR(jm_get(v, "misses_why")->str, "overrun");
	jm_free(&wj);
	jm_free(&cj);
}

/* --metric response: the TCC columns are on f - l. Simulated on 2 CPUs, logger's jobs
 * all take 12 ms and respond in 18 ms, so e_GCS,G = (c - 1) g(N) = 9 ms (6 ms on exec) */
RTF_TEST(compare_metric_chooses_t_of_n)
{
	static const char *const m[] = { "exec", "response" };
	static const double egg[] = { 6e6, 9e6 };
	for (int k = 0; k < 2; k++) {
		char dir[1024], args[4096], p[1200];
		snprintf(dir, sizeof(dir), "%s/cmp-metric-%s", rtf_test_tmpdir(), m[k]);
		snprintf(args, sizeof(args),
			 "compare configs/overload.yaml --schedulers rm --simulate --duration 1s "
			 "--metric %s --out '%s'", m[k], dir);
		rtframe_ok(args);
		char want[64];
		snprintf(want, sizeof(want), "T(n) = %s)", m[k]);
		RTF_HAS_STR(out, want);
		/* after the variant, each task's min/avg/max of the chosen metric */
		snprintf(want, sizeof(want), "rtframe compare:   control %s min ", m[k]);
		RTF_HAS_STR(out, want);
		snprintf(p, sizeof(p), "%s/compare.json", dir);
		struct jm o;
		json_file(p, &o);
		RTF_EQ_STR(jm_get(&o, "metric")->str, m[k]);
		struct jm *tasks = jm_get(&jm_get(&o, "schedulers")->items[0], "tasks");
		struct jm *logger = &tasks->items[2];
		RTF_EQ_STR(jm_get(logger, "task")->str, "logger");
		RTF_NEAR(jm_get(logger, "e_gcs_g_ns")->num, egg[k], 1);
		jm_free(&o);
		snprintf(p, sizeof(p), "%s/compare.csv", dir);
		snprintf(want, sizeof(want), ",%s\n", m[k]);
		RTF_HAS_STR(csv_older(slurp(p)), want);
	}
	RTF_EQ_INT(rtframe("compare configs/overload.yaml --schedulers rm --simulate --metric cpu"), 2);
	RTF_HAS_STR(out, "--metric: 'cpu' is not exec, wall or response");
}

RTF_TEST(compare_simulate_refuses_policies_without_a_model)
{
	char dir[1024], args[4096];
	snprintf(dir, sizeof(dir), "%s/cmp-sim-bad", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers rm,nice:0 --simulate --out '%s'",
		 dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "scheduler 'nice' has no simulator model");
	RTF_HAS_STR(out, "(in compare variant nice:0)");
	RTF_ASSERT(!exists(dir));
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers other --simulate --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "scheduler 'other' has no simulator model");
	RTF_ASSERT(!exists(dir));
	/* the simulator's own bad input (a task without wcet) also leaves nothing */
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/fleet.yaml --schedulers rm --simulate --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "wcet");
	RTF_HAS_STR(out, "(in compare variant rm)");
	RTF_ASSERT(!exists(dir));
}

RTF_TEST(compare_bad_input_runs_nothing)
{
	char dir[1024], args[4096];
	snprintf(dir, sizeof(dir), "%s/cmp-bad", rtf_test_tmpdir());
	/* unknown scheduler, last in the list */
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers rm,nosuch --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "nosuch");
	RTF_ASSERT(!exists(dir));
	/* edf needs wcet: refused at validation, before rm runs */
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/fleet.yaml --schedulers rm,edf --duration 500ms --out '%s'",
		 dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "wcet");
	RTF_HAS_STR(out, "(in compare variant edf)");
	RTF_ASSERT(!exists(dir));
	/* a bad --set path */
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers rm --set tasks.nosuch.period=5ms "
		 "--out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "nosuch");
	RTF_ASSERT(!exists(dir));
	/* usage */
	RTF_EQ_INT(rtframe("compare tests/data/tcc/compare.yaml"), 2);
	RTF_HAS_STR(out, "missing --schedulers");
	RTF_EQ_INT(rtframe("compare tests/data/tcc/compare.yaml --schedulers rm,rm"), 2);
	RTF_HAS_STR(out, "'rm' given twice");
	RTF_EQ_INT(rtframe("compare --schedulers rm"), 2);
	RTF_HAS_STR(out, "missing CONFIG");
	RTF_EQ_INT(rtframe("compare tests/data/tcc/compare.yaml --schedulers rm --duration 5"), 2);
	RTF_HAS_STR(out, "--duration '5'");
}

RTF_TEST(compare_plot_overlays)
{
	if (rtf_test_run("command -v gnuplot >/dev/null", NULL, 0) != 0) {
		printf("gnuplot not installed: skipped\n");
		return;
	}
	char dir[1024], args[4096], p[1200];
	snprintf(dir, sizeof(dir), "%s/cmp-plot", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare tests/data/tcc/compare.yaml --schedulers rm,nice:0 --duration 500ms "
		 "--no-trace --plot --out '%s'", dir);
	rtframe_ok(args);
	snprintf(p, sizeof(p), "%s/nice_0/instances.csv", dir);
	RTF_ASSERT(exists(p));
	const char *files[] = { "plant-overlay.svg", "load-overlay.svg", "plant.rm.dat",
				"plant.nice_0.dat", "plant-overlay.gp" };
	for (int i = 0; i < 5; i++) {
		snprintf(p, sizeof(p), "%s/plots/%s", dir, files[i]);
		if (!exists(p))
			rtf_test_fail(__FILE__, __LINE__, "%s missing", p);
	}
}

RTF_TEST(sweep_fleet_is_linear)
{
	char dir[1024], args[4096], p[1200];
	snprintf(dir, sizeof(dir), "%s/sweep", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "sweep tests/data/tcc/fleet.yaml --set tasks.plant.quadrotor.fleet=1,50,100,200 "
		 "--duration 500ms --no-trace --out '%s'", dir);
	rtframe_ok(args);
	RTF_HAS_STR(out, "task plant vs tasks.plant.quadrotor.fleet: linear");
	snprintf(p, sizeof(p), "%s/v003-fleet_200/instances.csv", dir);
	RTF_ASSERT(exists(p));
	snprintf(p, sizeof(p), "%s/sweep.csv", dir);
	const char *csv = slurp(p);
	RTF_EQ_INT(count_lines(csv), 5);
	RTF_HAS_STR(csv, "variant,tasks.plant.quadrotor.fleet,task,jobs,misses,mean_exec_ns");
	RTF_HAS_STR(csv, "\nv002,100,plant,");
	has_new_cols(csv); /* interference and control, as compare.csv has them */
	char fld[64];
	csv_field(csv, "v002,100,plant,", "control_iae_position", fld, sizeof(fld));
	RTF_EQ_STR(fld, ""); /* an open loop: no control quality */
	csv_field(csv, "v002,100,plant,", "miss_causes", fld, sizeof(fld));
	RTF_ASSERT(fld[0] != '\0'); /* a real run's misses are attributed */
	snprintf(p, sizeof(p), "%s/sweep.json", dir);
	struct jm o;
	json_file(p, &o);
	RTF_EQ_INT(jm_get(&o, "file_version")->num, 1);
	RTF_EQ_INT(jm_get(&o, "variants")->n, 4);
	for (size_t k = 0; k < 4; k++) {
		struct jm *vk = &jm_get(&o, "variants")->items[k];
		RTF_ASSERT(is_null(vk, "control"));
		struct jm *in = jm_get(vk, "interference");
		RTF_ASSERT(in && (in->t == JM_NULL || jm_get(jm_get(in, "kernel"), "jobs")));
		/* a real run's misses are attributed, per task, as compare does */
		struct jm *mc = jm_get(&jm_get(vk, "tasks")->items[0], "miss_causes");
		RTF_ASSERT(mc && mc->t == JM_OBJ);
	}
	struct jm *fits = jm_get(&o, "fits");
	RTF_ASSERT(fits && fits->n == 1);
	RTF_EQ_STR(jm_get(&fits->items[0], "task")->str, "plant");
	RTF_EQ_STR(jm_get(&fits->items[0], "key")->str, "tasks.plant.quadrotor.fleet");
	RTF_EQ_STR(jm_get(&fits->items[0], "complexity")->str, "linear");
	struct jm *pts = jm_get(&fits->items[0], "points");
	RTF_EQ_INT(pts->n, 4);
	RTF_NEAR(pts->items[3].items[0].num, 200, 0);
	/* the slope is positive: more drones, more time per job */
	RTF_CMP_INT(jm_get(&fits->items[0], "b")->num, >, 0);
	jm_free(&o);
}

RTF_TEST(sweep_bad_input_names_the_path)
{
	char dir[1024], args[4096];
	snprintf(dir, sizeof(dir), "%s/sweep-bad", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "sweep tests/data/tcc/fleet.yaml --set tasks.nosuch.period=1ms,2ms --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "tasks.nosuch");
	RTF_ASSERT(!exists(dir));
	snprintf(args, sizeof(args),
		 "sweep tests/data/tcc/fleet.yaml --set tasks.plant.quadrotor.fleet=1,abc,2 "
		 "--duration 100ms --no-trace --out '%s'", dir);
	/* the kind validates its block when the variant starts: exit 2, named, and the
	 * variants after it do not run */
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "tasks.plant.quadrotor.fleet: 'abc'");
	RTF_HAS_STR(out, "bad input in variant fleet=abc; the remaining variants were not run");
	char p[1200];
	snprintf(p, sizeof(p), "%s/v002-fleet_2", dir);
	RTF_ASSERT(!exists(p));
	snprintf(dir, sizeof(dir), "%s/sweep-bad2", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "sweep tests/data/tcc/fleet.yaml --set tasks.plant.quadrotor.fleet=abc,1,2 "
		 "--duration 100ms --no-trace --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	snprintf(p, sizeof(p), "%s/v001-fleet_1", dir);
	RTF_ASSERT(!exists(p));
	RTF_EQ_INT(rtframe("sweep tests/data/tcc/fleet.yaml --set duration=1s"), 2);
	RTF_HAS_STR(out, "nothing to sweep");
	RTF_EQ_INT(rtframe("sweep tests/data/tcc/fleet.yaml --set tasks.plant.period=1ms,1ms"), 2);
	RTF_HAS_STR(out, "given twice");
	RTF_EQ_INT(rtframe("sweep tests/data/tcc/fleet.yaml --set duration=1s,2s "
			   "--set duration=3s,4s"), 2);
	RTF_HAS_STR(out, "swept twice");
}

/* compare varying a resource's protocol (issue 13): one variant per protocol,
 * labelled and named by it, every variant validated before the first one; the
 * simulated and analysed responses of the inversion set's high task are the model's
 * exact numbers (low's 8ms section: 29ms under none, 9ms and a 10ms bound under
 * inherit and ceiling). */
RTF_TEST(compare_varies_the_protocol)
{
	char dir[1024], args[4096], p[1200];
	snprintf(dir, sizeof(dir), "%s/cmp-proto", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare configs/priority-inversion.yaml --simulate "
		 "--set resources.bus.protocol=none,inherit,ceiling --out '%s'", dir);
	rtframe_ok(args);
	RTF_HAS_STR(out, "under 3 protocols of resources.bus.protocol, scheduler rm");
	RTF_HAS_STR(out, "\nprotocol   task ");
	RTF_HAS_STR(out, "one simulation directory per protocol");
	static const char *const proto[] = { "none", "inherit", "ceiling" };
	for (int i = 0; i < 3; i++) {
		snprintf(p, sizeof(p), "%s/%s/summary.json", dir, proto[i]);
		if (!exists(p))
			rtf_test_fail(__FILE__, __LINE__, "%s missing", p);
		snprintf(p, sizeof(p), "%s/%s/config.yaml", dir, proto[i]);
		char want[64];
		snprintf(want, sizeof(want), "\n  protocol: %s\n", proto[i]);
		RTF_HAS_STR(slurp(p), want); /* the variant ran under its own protocol */
	}
	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	const char *csv = csv_older(slurp(p));
	RTF_ASSERT(strncmp(csv, "protocol,task,jobs,", 19) == 0);
	/* ...,rta_ns,sim_max_response_ns,max_response_ns,metric */
	RTF_HAS_STR(csv, "\nnone,high,40,");
	RTF_HAS_STR(csv, ",,29000000,,exec\n");
	RTF_HAS_STR(csv, "\ninherit,high,40,");
	RTF_HAS_STR(csv, "\nceiling,high,40,");
	const char *inh = strstr(csv, "\ninherit,high,");
	const char *cei = strstr(csv, "\nceiling,high,");
	RTF_ASSERT(inh && cei && strstr(inh, ",10000000,9000000,,exec\n") ==
					 strchr(inh + 1, '\n') - strlen(",10000000,9000000,,exec"));
	RTF_ASSERT(strstr(cei, ",10000000,9000000,,exec\n") ==
		   strchr(cei + 1, '\n') - strlen(",10000000,9000000,,exec"));
	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm j;
	json_file(p, &j);
	RTF_EQ_STR(jm_get(&j, "varied")->str, "resources.bus.protocol");
	jm_free(&j);
	RTF_HAS_STR(slurp(p), "{\"protocol\": \"ceiling\", \"scheduler\": \"rm\",");

	/* validated before the first variant: a misspelt last protocol runs nothing */
	snprintf(dir, sizeof(dir), "%s/cmp-proto-bad", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare configs/priority-inversion.yaml --simulate "
		 "--set resources.bus.protocol=none,inherrit --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "'inherrit' is not one of");
	RTF_HAS_STR(out, "(in compare variant inherrit)");
	RTF_ASSERT(!exists(dir));
	/* one axis at a time; the one scheduler given is used */
	snprintf(args, sizeof(args),
		 "compare configs/priority-inversion.yaml --simulate --schedulers rm,dm "
		 "--set resources.bus.protocol=none,inherit --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "vary either the schedulers or resources.bus.protocol, not both");
	RTF_ASSERT(!exists(dir));
	snprintf(args, sizeof(args),
		 "compare configs/priority-inversion.yaml --simulate --schedulers dm "
		 "--set resources.bus.protocol=none,inherit --out '%s'", dir);
	rtframe_ok(args);
	RTF_HAS_STR(out, "under 2 protocols of resources.bus.protocol, scheduler dm");
}

/* real runs: ceiling under --best-effort is refused before the first variant runs
 * (every thread would be SCHED_OTHER, with no priority for a ceiling to raise) */
RTF_TEST(compare_refuses_ceiling_with_best_effort_before_running)
{
	char dir[1024], args[4096];
	snprintf(dir, sizeof(dir), "%s/cmp-proto-be", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare configs/priority-inversion.yaml --best-effort --duration 200ms "
		 "--set resources.bus.protocol=none,ceiling --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "configs/priority-inversion.yaml:16: resources.bus: protocol ceiling "
			 "cannot run with --best-effort");
	RTF_HAS_STR(out, "(in compare variant ceiling)");
	RTF_ASSERT(!exists(dir));
}

/* Is the file at path well-formed XML with an <svg> root? (python3's parser; skipped,
 * returning true, without python3.) */
static bool svg_well_formed(const char *path)
{
	if (rtf_test_run("command -v python3 >/dev/null", NULL, 0) != 0)
		return true;
	char cmd[2048];
	snprintf(cmd, sizeof(cmd),
		 "python3 -c 'import sys, xml.etree.ElementTree as E; "
		 "r = E.parse(sys.argv[1]).getroot(); sys.exit(r.tag != \"{http://www.w3.org/2000/svg}svg\")' '%s'",
		 path);
	return rtf_test_run(cmd, NULL, 0) == 0;
}

static int count_str(const char *text, const char *s)
{
	int n = 0;
	for (const char *p = text; (p = strstr(p, s)); p += strlen(s))
		n++;
	return n;
}

/* The priority experiment (issue 15): configs/priorities.yaml as shipped, its plant's
 * priority varied (the load keeps nice 0), T(n) = wall. Each level runs in its own
 * directory at its own nice value; --plot writes the Figure 11 overlay with one
 * T(n) series per level and one Figures 15-19 plot per level, each well-formed SVG
 * naming the metric. (Negative nice values need root: without it, three levels.) */
RTF_TEST(compare_priority_levels_and_their_plots)
{
	bool root = geteuid() == 0;
	static const char *const lv[] = { "19", "9", "0", "-9", "-19" };
	int nl = root ? 5 : 3;
	char dir[1024], args[4096], p[1400], list[64] = "";
	for (int i = 0; i < nl; i++)
		snprintf(list + strlen(list), sizeof(list) - strlen(list), "%s%s", i ? "," : "", lv[i]);
	snprintf(dir, sizeof(dir), "%s/cmp-prio", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare configs/priorities.yaml --set tasks.plant.priority=%s --metric wall "
		 "--duration 300ms --no-trace --plot --out '%s'", list, dir);
	rtframe_ok(args);
	char want[256];
	snprintf(want, sizeof(want), "under %d priorities of tasks.plant.priority, scheduler nice "
				     "(c = 1.5, T(n) = wall)", nl);
	RTF_HAS_STR(out, want);
	RTF_HAS_STR(out, "\npriority   task ");
	RTF_HAS_STR(out, "e_GCS,G      wall g(N)     wall max\n"); /* T(n) is in the table */
	snprintf(p, sizeof(p), "%s/compare.csv", dir);
	RTF_ASSERT(strncmp(slurp(p), "priority,task,jobs,", 19) == 0);
	snprintf(p, sizeof(p), "%s/compare.json", dir);
	struct jm j;
	json_file(p, &j);
	RTF_EQ_STR(jm_get(&j, "varied")->str, "tasks.plant.priority");
	struct jm *first = &jm_get(&j, "schedulers")->items[0];
	RTF_EQ_STR(jm_get(first, "priority")->str, "19");
	RTF_EQ_STR(jm_get(first, "scheduler")->str, "nice");
	jm_free(&j);
	bool gnuplot = rtf_test_run("command -v gnuplot >/dev/null", NULL, 0) == 0;
	for (int i = 0; i < nl; i++) {
		/* the level's run: the plant at that nice value, the load at 0 */
		snprintf(p, sizeof(p), "%s/priority_%s/config.yaml", dir, lv[i]);
		const char *cfg = slurp(p);
		const char *plant = strstr(cfg, "name: plant"), *load = strstr(cfg, "name: load");
		RTF_ASSERT(plant && load);
		snprintf(want, sizeof(want), "priority: %s\n", lv[i]);
		const char *pp = strstr(plant, "priority: ");
		RTF_ASSERT(pp && strncmp(pp, want, strlen(want)) == 0);
		pp = strstr(load, "priority: ");
		RTF_ASSERT(pp && strncmp(pp, "priority: 0\n", 12) == 0);
		snprintf(p, sizeof(p), "%s/plots/plant.priority_%s.tcc.dat", dir, lv[i]);
		RTF_ASSERT(exists(p));
		if (!gnuplot)
			continue;
		snprintf(p, sizeof(p), "%s/plots/plant.priority_%s-tcc.svg", dir, lv[i]);
		if (!exists(p))
			rtf_test_fail(__FILE__, __LINE__, "%s missing", p);
		if (!svg_well_formed(p))
			rtf_test_fail(__FILE__, __LINE__, "%s is not well-formed SVG", p);
		const char *svg = slurp(p);
		RTF_HAS_STR(svg, "T(n) = wall time f - s against g_D(n)");
		snprintf(want, sizeof(want), "priorities under nice, priority %s", lv[i]);
		RTF_HAS_STR(svg, want);
		RTF_HAS_STR(svg, "<title>deadline D</title>");
	}
	if (!gnuplot) {
		printf("gnuplot not installed: SVGs not checked\n");
		return;
	}
	snprintf(p, sizeof(p), "%s/plots/plant-overlay.svg", dir);
	if (!svg_well_formed(p))
		rtf_test_fail(__FILE__, __LINE__, "%s is not well-formed SVG", p);
	const char *svg = slurp(p);
	RTF_HAS_STR(svg, "T(n) = wall time f - s (thin) and g(n) (thick) per run");
	/* gnuplot may name a series more than once (its key entry and its group): each
	 * level's T(n) is named, and no other T(n) series is */
	int named = 0;
	for (int i = 0; i < nl; i++) {
		snprintf(want, sizeof(want), "<title>priority %s T(n)</title>", lv[i]);
		int c = count_str(svg, want);
		if (c < 1)
			rtf_test_fail(__FILE__, __LINE__, "no series %s in %s", want, p);
		named += c;
	}
	RTF_EQ_INT(count_str(svg, " T(n)</title>"), named);
	/* a bad level is refused before anything runs, naming the key and the variant */
	snprintf(dir, sizeof(dir), "%s/cmp-prio-bad", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "compare configs/priorities.yaml --set tasks.plant.priority=19,40 --out '%s'", dir);
	RTF_EQ_INT(rtframe(args), 2);
	RTF_HAS_STR(out, "(in compare variant 40)");
	RTF_HAS_STR(out, "priority");
	RTF_ASSERT(!exists(dir));
}

/* The second example of `rtframe sweep --help`, shortened to 100 ms a variant: it
 * runs (it once named a task the set does not have), and the folders are named as
 * the help says (vNNN-KEY_VALUE...). */
RTF_TEST(sweep_help_example_runs)
{
	char dir[1024], args[4096], p[1200];
	RTF_EQ_INT(rtframe("sweep --help"), 0);
	RTF_HAS_STR(out, "rtframe sweep configs/mixed-rm.yaml --set scheduler=rm,edf \\\n"
			 "        --set tasks.filter.period=25ms,50ms,100ms --duration 2s --plot");
	RTF_HAS_STR(out, "v000-fleet_1 and v001-fleet_50");
	snprintf(dir, sizeof(dir), "%s/sweep-example", rtf_test_tmpdir());
	snprintf(args, sizeof(args),
		 "sweep configs/mixed-rm.yaml --set scheduler=rm,edf "
		 "--set tasks.filter.period=25ms,50ms,100ms --duration 100ms --no-trace --out '%s'",
		 dir);
	rtframe_ok(args);
	snprintf(p, sizeof(p), "%s/v005-scheduler_edf_period_100ms/instances.csv", dir);
	RTF_ASSERT(exists(p));
}

RTF_TEST(help_pages)
{
	const char *cmds[] = { "compare", "sweep" };
	for (int i = 0; i < 2; i++) {
		char args[64];
		snprintf(args, sizeof(args), "%s --help", cmds[i]);
		RTF_EQ_INT(rtframe(args), 0);
		static const char *const sec[] = { "NAME", "SYNOPSIS", "DESCRIPTION", "OPTIONS",
						   "EXIT STATUS", "EXAMPLES" };
		for (int k = 0; k < 6; k++)
			RTF_HAS_STR(out, sec[k]);
	}
	RTF_EQ_INT(rtframe("compare --help"), 0);
	RTF_HAS_STR(out, "--set tasks.plant.priority=19,9,0,-9,-19 --metric wall --plot");
	RTF_HAS_STR(out, "--set resources.R.protocol=P1,P2,...");
	/* check documents the keys of bodies, resources and arrivals */
	RTF_EQ_INT(rtframe("check --help"), 0);
	static const char *const keys[] = { "resources: a list of {name, protocol}",
					    "body: the job's phases", "suspend: DUR",
					    "critical:", "arrival: periodic", "sporadic: {max: DUR",
					    "\"blocking_ns\"" };
	for (int k = 0; k < 7; k++)
		RTF_HAS_STR(out, keys[k]);
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
