/* test_polish.c - small cross-cutting behaviours of the command line's outputs.
 *
 * The console summary (framework/runtime/summary.c, rtf_summary_print) says what kind of
 * result it prints: a simulation is "simulated, not measured", a --best-effort run
 * is "NOT real-time (SCHED_OTHER)", a real-time run neither. Checked in-process on
 * a loaded task set with no records (every task still gets its row), and through
 * `rtframe simulate`.
 * OVERLOADED is said only for more utilization than CPUs or an analysis that says
 * unschedulable, never for a miss alone; a runaway job is one job and one miss.
 * Output files (rtf__outfile, framework/core/outfile.c) replace a regular file whole
 * or not at all and write a FIFO in place, for the helper and for every command
 * output built on it.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <sched.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rtf_config.h"
#include "rtf_core.h"
#include "rtf_record.h"
#include "rtf_summary.h"
#include "rtf_test.h"

static char out[1 << 16];

/* The first line rtf_summary_print writes for meta, on tests/data/tcc/compare.yaml. */
static void first_line(const struct rtf_summary_meta *meta, char *buf, size_t len)
{
	char path[4096];
	snprintf(path, sizeof(path), "%s/tests/data/tcc/compare.yaml", rtf_test_srcdir());
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	if (rtf_config_load(path, NULL, 0, &set, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "load: %s", d.msg);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	char *text = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&text, &n);
	RTF_ASSERT(f != NULL);
	rtf_summary_print(f, meta, set, &rs);
	RTF_EQ_INT(fclose(f), 0);
	RTF_HAS_STR(text, "\nplant "); /* every task has its row, records or not */
	char *nl = strchr(text, '\n');
	RTF_ASSERT(nl != NULL);
	*nl = '\0';
	snprintf(buf, len, "%s", text);
	free(text);
	rtf_recset_free(&rs);
	rtf_taskset_free(set);
}

RTF_TEST(summary_print_says_simulated_not_measured)
{
	char line[1024];
	struct rtf_summary_meta m = { .mode = "simulate", .real_time = false,
				      .duration_ns = 500000000, .elapsed_ns = 500000000 };
	first_line(&m, line, sizeof(line));
	RTF_HAS_STR(line, "simulate cmp under rm");
	RTF_HAS_STR(line, "simulated, not measured");
	if (strstr(line, "SCHED_OTHER"))
		rtf_test_fail(__FILE__, __LINE__, "a simulation called SCHED_OTHER: %s", line);

	m = (struct rtf_summary_meta){ .mode = "run", .real_time = false };
	first_line(&m, line, sizeof(line));
	RTF_HAS_STR(line, "NOT real-time (SCHED_OTHER)");
	if (strstr(line, "simulated"))
		rtf_test_fail(__FILE__, __LINE__, "a run called simulated: %s", line);

	m = (struct rtf_summary_meta){ .mode = "run", .real_time = true };
	first_line(&m, line, sizeof(line));
	if (strstr(line, "SCHED_OTHER") || strstr(line, "simulated"))
		rtf_test_fail(__FILE__, __LINE__, "a real-time run flagged: %s", line);
}

RTF_TEST(cli_simulate_summary_line)
{
	char cmd[8192];
	snprintf(cmd, sizeof(cmd),
		 "cd '%s' && '%s' simulate tests/data/tcc/compare.yaml --duration 100ms --out '%s/sim'",
		 rtf_test_srcdir(), rtf_test_rtframe(), rtf_test_tmpdir());
	int rc = rtf_test_run(cmd, out, sizeof(out));
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "exit %d: %s", rc, out);
	RTF_HAS_STR(out, "simulate cmp under rm: ");
	RTF_HAS_STR(out, ", simulated, not measured\n");
	if (strstr(out, "SCHED_OTHER"))
		rtf_test_fail(__FILE__, __LINE__, "simulate output names SCHED_OTHER: %s", out);
}

/* The whole console summary of compare.yaml (wcet 2ms/10ms + 3ms/20ms on one CPU,
 * utilization 0.35) with one late plant job (exec 1 ms, ended after its deadline)
 * and no record of load. */
static void summary_text(const struct rtf_summary_meta *meta, char *buf, size_t len)
{
	char path[4096];
	snprintf(path, sizeof(path), "%s/tests/data/tcc/compare.yaml", rtf_test_srcdir());
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	if (rtf_config_load(path, NULL, 0, &set, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "load: %s", d.msg);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	RTF_EQ_INT(rtf_recset_task(&rs, "plant"), 0);
	RTF_EQ_INT(rtf_recset_task(&rs, "load"), 1);
	RTF_EQ_INT(rtf_recset_reserve(&rs, 1), 0);
	rs.rec[rs.n++] = (struct rtf_record){ .task = 0, .job = 0, .arrival_ns = 0,
					      .start_ns = 10000000, .end_ns = 11000000,
					      .exec_ns = 1000000, .deadline_ns = 10000000 };
	char *text = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&text, &n);
	RTF_ASSERT(f != NULL);
	rtf_summary_print(f, meta, set, &rs);
	RTF_EQ_INT(fclose(f), 0);
	snprintf(buf, len, "%s", text);
	free(text);
	rtf_recset_free(&rs);
	rtf_taskset_free(set);
}

RTF_TEST(a_miss_alone_is_not_overloaded)
{
	static char text[8192];
	struct rtf_summary_meta m = { .mode = "run", .real_time = true };
	summary_text(&m, text, sizeof(text));
	RTF_HAS_STR(text, "1 job, 1 miss, 0 skipped; utilization 0.35");
	if (strstr(text, "OVERLOADED"))
		rtf_test_fail(__FILE__, __LINE__, "a miss at utilization 0.35 called OVERLOADED: %s",
			      text);
	m.unschedulable = true; /* what the analysis said */
	summary_text(&m, text, sizeof(text));
	RTF_HAS_STR(text, "utilization 0.35 (measured 0.1) on 1 CPU, OVERLOADED\n");
}

RTF_TEST(a_runaway_job_is_a_job_that_missed)
{
	static char text[8192];
	static const bool runaway[2] = { false, true };
	struct rtf_summary_meta m = { .mode = "run", .real_time = true, .runaway = runaway };
	summary_text(&m, text, sizeof(text));
	RTF_HAS_STR(text, "2 jobs, 2 misses, 0 skipped");
	/* load: no record, one runaway job: 1 job, 1 miss, not HRTS */
	const char *row = strstr(text, "\nload ");
	RTF_ASSERT(row != NULL);
	unsigned long jobs = 0, miss = 9;
	RTF_EQ_INT(sscanf(row, "\nload %lu %lu", &jobs, &miss), 2);
	RTF_EQ_INT(jobs, 1);
	RTF_EQ_INT(miss, 1);
	RTF_HAS_STR(row, " no   -");
}

/* ---- issue 19, items 11 and 12: check refuses what run refuses; messages name
 * the file, the line and the option that gave the value ---- */

static void put_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (!f || fputs(text, f) < 0 || fclose(f) != 0)
		rtf_test_fail(__FILE__, __LINE__, "cannot write %s", path);
}

static int allowed_cpus(void)
{
	cpu_set_t m;
	CPU_ZERO(&m);
	return sched_getaffinity(0, sizeof(m), &m) == 0 ? CPU_COUNT(&m) : 0;
}

RTF_TEST(check_edf_partial_cpus_is_not_called_runnable)
{
	if (allowed_cpus() < 2)
		return; /* cpus=0 is every CPU here: nothing run would refuse */
	int rc = rtf_test_cli(out, sizeof(out), "check configs/paper.yaml --scheduler edf --set cpus=0");
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "run on this machine: refused: ");
	RTF_HAS_STR(out, "edf runs global EDF over the whole root domain");
	RTF_HAS_STR(out, "rtframe check: warning: run would refuse this set");
	rc = rtf_test_cli(out, sizeof(out), "check configs/paper.yaml --scheduler edf --set cpus=0 --json");
	RTF_HAS_STR(out, "\"run_refused\":");
	/* the whole machine: no refusal line */
	rc = rtf_test_cli(out, sizeof(out), "check configs/paper.yaml --scheduler edf");
	RTF_EQ_INT(rc, 0);
	if (strstr(out, "run on this machine"))
		rtf_test_fail(__FILE__, __LINE__, "refusal without cause: %s", out);
}

RTF_TEST(check_edf_bandwidth_applies_kernel_admission)
{
	FILE *f = fopen("/proc/sys/kernel/sched_rt_runtime_us", "r");
	long rt = 950000;
	if (f) {
		if (fscanf(f, "%ld", &rt) != 1)
			rt = 950000;
		fclose(f);
	}
	if (rt < 0)
		return; /* admission control off: the kernel admits anything */
	int n = allowed_cpus() + 1;
	char yaml[8192], path[4096];
	size_t len = (size_t)snprintf(yaml, sizeof(yaml), "name: fat\nduration: 1s\nscheduler: edf\ntasks:\n");
	for (int i = 0; i < n && len < sizeof(yaml) - 200; i++)
		len += (size_t)snprintf(yaml + len, sizeof(yaml) - len,
					"  - name: t%d\n    kind: load\n    period: 10ms\n"
					"    wcet: 9900us\n    load:\n      exec: 1ms\n",
					i);
	snprintf(path, sizeof(path), "%s/fat.yaml", rtf_test_tmpdir());
	put_file(path, yaml);
	int rc = rtf_test_cli(out, sizeof(out), "check '%s'", path);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "run on this machine: refused: ");
	RTF_HAS_STR(out, "asks for SCHED_DEADLINE bandwidth");
	RTF_HAS_STR(out, "schedulable: no");
}

RTF_TEST(check_and_run_refuse_a_cpu_this_machine_lacks)
{
	int rc = rtf_test_cli(out, sizeof(out), "check configs/paper.yaml --set cpus=1023");
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "run on this machine: refused: configs/paper.yaml: cpus: CPU 1023 is "
			 "not available on this machine");
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/cpu1023", rtf_test_tmpdir());
	rc = rtf_test_cli(out, sizeof(out),
			  "run configs/paper.yaml --set cpus=1023 --best-effort --duration 100ms --out '%s'",
			  dir);
	RTF_EQ_INT(rc, 2);
	RTF_HAS_STR(out, "cpus: CPU 1023 is not available on this machine");
	if (access(dir, F_OK) == 0)
		rtf_test_fail(__FILE__, __LINE__, "a refused run created %s", dir);
}

RTF_TEST(compare_admits_every_variant_before_the_first_runs)
{
	if (allowed_cpus() < 2)
		return;
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/cmp-admit", rtf_test_tmpdir());
	int rc = rtf_test_cli(out, sizeof(out),
			      "compare configs/paper.yaml --schedulers rm,edf --set cpus=0 --duration 2s "
			      "--out '%s'",
			      dir);
	RTF_EQ_INT(rc, 2);
	RTF_HAS_STR(out, "edf runs global EDF over the whole root domain");
	RTF_HAS_STR(out, "(in compare variant edf)");
	if (access(dir, F_OK) == 0)
		rtf_test_fail(__FILE__, __LINE__, "rm ran before edf was refused: %s exists", dir);
}

RTF_TEST(load_exec_above_or_without_wcet_is_warned)
{
	char path[4096];
	snprintf(path, sizeof(path), "%s/exec.yaml", rtf_test_tmpdir());
	put_file(path, "name: x\nduration: 1s\nscheduler: rm\ntasks:\n"
		       "  - name: a\n    kind: load\n    period: 10ms\n    wcet: 1ms\n"
		       "    load:\n      exec: 2ms\n"
		       "  - name: b\n    kind: load\n    period: 10ms\n"
		       "    load:\n      exec: 3ms\n"
		       "  - name: c\n    kind: load\n    period: 10ms\n    wcet: 2ms\n"
		       "    load:\n      exec: 1ms\n");
	int rc = rtf_test_cli(out, sizeof(out), "check '%s'", path);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "exec.yaml:10: warning: tasks.a.load.exec: 2ms exceeds the task's wcet "
			 "of 1.00ms");
	RTF_HAS_STR(out, "exec.yaml:15: warning: tasks.b.load.exec: 3ms but the task has no wcet");
	if (strstr(out, "tasks.c.load.exec"))
		rtf_test_fail(__FILE__, __LINE__, "exec <= wcet warned: %s", out);
}

/* A `priority:` the set's policy ignores is one warning line in check and run, and
 * in compare one per variant, naming the variant, the tasks and why; none where the
 * policy takes it (fifo, nice without :N). */
RTF_TEST(a_priority_the_policy_ignores_is_warned)
{
	char path[4096];
	snprintf(path, sizeof(path), "%s/prio.yaml", rtf_test_tmpdir());
	put_file(path, "name: p\nduration: 100ms\nscheduler: rm\ncpus: [0]\ntasks:\n"
		       "  - name: a\n    kind: load\n    period: 10ms\n    wcet: 1ms\n"
		       "    priority: 5\n    load: {exec: 100us}\n"
		       "  - name: b\n    kind: load\n    period: 20ms\n    wcet: 1ms\n"
		       "    load: {exec: 100us}\n"
		       "  - name: c\n    kind: load\n    period: 20ms\n    wcet: 1ms\n"
		       "    priority: 7\n    load: {exec: 100us}\n");
	static const char *const rm_why =
		"no effect: rm does not read `priority:` (rate monotonic: SCHED_FIFO "
		"priorities by period (shorter = higher))";
	int rc = rtf_test_cli(out, sizeof(out), "check '%s'", path);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "rtframe: warning: ");
	RTF_HAS_STR(out, "prio.yaml:10: tasks.a.priority (5) and tasks.c.priority (7) have no "
			 "effect: rm does not read `priority:`");
	RTF_ASSERT(strstr(out, "tasks.b.priority") == NULL);
	rc = rtf_test_cli(out, sizeof(out), "check '%s' --scheduler edf", path);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "have no effect: edf does not read `priority:`");
	rc = rtf_test_cli(out, sizeof(out), "check '%s' --scheduler nice:3", path);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "have no effect: nice:3 gives every task its argument instead");
	/* the policies that read it: no warning (b gets one so that fifo and nice load) */
	static const char *const takes[] = { "fifo", "nice" };
	for (int i = 0; i < 2; i++) {
		rc = rtf_test_cli(out, sizeof(out), "check '%s' --scheduler %s --set tasks.b.priority=9",
				  path, takes[i]);
		RTF_EQ_INT(rc, 0);
		if (strstr(out, "no effect"))
			rtf_test_fail(__FILE__, __LINE__, "%s warned: %s", takes[i], out);
	}
	/* --set gives a priority the file has not: the task's line */
	rc = rtf_test_cli(out, sizeof(out), "check '%s' --set tasks.b.priority=2 --set tasks.a.priority=1 "
			  "--set tasks.c.priority=1 --scheduler dm", path);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "tasks.a.priority (1), tasks.b.priority (2) and tasks.c.priority (1) "
			 "have no effect: dm does not read");
	/* compare: one line per variant that ignores it, before anything runs */
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/cmp-prio", rtf_test_tmpdir());
	rc = rtf_test_cli(out, sizeof(out), "compare '%s' --simulate --schedulers rm,edf,fifo "
			  "--set tasks.b.priority=3 --out '%s'", path, dir);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "rtframe compare: warning: variant rm: ");
	RTF_HAS_STR(out, rm_why);
	RTF_HAS_STR(out, "rtframe compare: warning: variant edf: ");
	RTF_ASSERT(strstr(out, "variant fifo:") == NULL);
	int lines = 0;
	for (const char *p = out; (p = strstr(p, " have no effect: ")); p++)
		lines++;
	RTF_EQ_INT(lines, 2);
	RTF_ASSERT(strstr(out, "warning: variant rm") < strstr(out, "[1/3] rm"));
	/* the varied priority itself, under a policy that ignores it */
	snprintf(dir, sizeof(dir), "%s/cmp-prio-var", rtf_test_tmpdir());
	rc = rtf_test_cli(out, sizeof(out), "compare '%s' --simulate --set tasks.b.priority=4,6 --out '%s'",
			  path, dir);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "rtframe compare: warning: variant 4: ");
	RTF_HAS_STR(out, "tasks.b.priority (4)");
	RTF_HAS_STR(out, "rtframe compare: warning: variant 6: ");
	RTF_HAS_STR(out, "tasks.b.priority (6)");
	/* run: the same line as check */
	snprintf(dir, sizeof(dir), "%s/run-prio", rtf_test_tmpdir());
	rc = rtf_test_cli(out, sizeof(out), "run '%s' --best-effort --no-trace --kernel-trace off "
			  "--quiet --out '%s'", path, dir);
	RTF_EQ_INT(rc, 0);
	RTF_HAS_STR(out, "rtframe: warning: ");
	RTF_HAS_STR(out, "tasks.a.priority (5) and tasks.c.priority (7) ");
	RTF_HAS_STR(out, rm_why);
}

RTF_TEST(scheduler_messages_name_file_line_or_option)
{
	char path[4096];
	snprintf(path, sizeof(path), "%s/nice99.yaml", rtf_test_tmpdir());
	put_file(path, "name: x\nduration: 1s\nscheduler: \"nice:99\"\ntasks:\n"
		       "  - name: a\n    kind: load\n    period: 10ms\n    wcet: 1ms\n"
		       "    load:\n      exec: 1ms\n");
	int rc = rtf_test_cli(out, sizeof(out), "check '%s'", path);
	RTF_EQ_INT(rc, 2);
	RTF_HAS_STR(out, "nice99.yaml:3: scheduler: 'nice:99': ");
	rc = rtf_test_cli(out, sizeof(out), "check configs/paper.yaml --scheduler ''");
	RTF_EQ_INT(rc, 2);
	RTF_HAS_STR(out, "rtframe: --scheduler: unknown scheduler ''");
	if (strstr(out, "--set scheduler"))
		rtf_test_fail(__FILE__, __LINE__, "--scheduler blamed on --set: %s", out);
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}

/* The summary's second line for a set written to a temporary file, with one job of
 * exec 1 ms for each task (period 10 ms: measured share 0.1 each). */
static void util_line(const char *yaml, char *buf, size_t len)
{
	char path[4200];
	snprintf(path, sizeof(path), "%s/util.yaml", rtf_test_tmpdir());
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f != NULL);
	fputs(yaml, f);
	RTF_EQ_INT(fclose(f), 0);
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	if (rtf_config_load(path, NULL, 0, &set, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "load: %s", d.msg);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	RTF_EQ_INT(rtf_recset_reserve(&rs, set->n_tasks), 0);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		RTF_EQ_INT(rtf_recset_task(&rs, set->tasks[i].name), (int)i);
		rs.rec[rs.n++] = (struct rtf_record){ .task = i, .arrival_ns = 0, .start_ns = 0,
						      .end_ns = 1000000, .exec_ns = 1000000,
						      .deadline_ns = 10000000, .wait_ns = -1,
						      .preemptions = -1 };
	}
	char *text = NULL;
	size_t n = 0;
	const struct rtf_summary_meta m = { .mode = "run", .real_time = true };
	FILE *mf = open_memstream(&text, &n);
	RTF_ASSERT(mf != NULL);
	rtf_summary_print(mf, &m, set, &rs);
	RTF_EQ_INT(fclose(mf), 0);
	char *l2 = strchr(text, '\n');
	RTF_ASSERT(l2 != NULL);
	char *end = strchr(l2 + 1, '\n');
	RTF_ASSERT(end != NULL);
	*end = '\0';
	snprintf(buf, len, "%s", l2 + 1);
	free(text);
	rtf_recset_free(&rs);
	rtf_taskset_free(set);
}

/* Without wcet a task declares no utilization: the line says so, instead of
 * printing its measured share twice as if it were declared. */
RTF_TEST(declared_utilization_without_wcet_is_named)
{
	static const char head[] = "name: u\nduration: 1s\nscheduler: fifo\ncpus: [0]\ntasks:\n";
	char yaml[1024], line[512];
	snprintf(yaml, sizeof(yaml), "%s"
		 "  - {name: a, kind: load, period: 10ms, wcet: 2ms, load: {exec: 1ms}}\n"
		 "  - {name: b, kind: load, period: 10ms, wcet: 3ms, load: {exec: 1ms}}\n", head);
	util_line(yaml, line, sizeof(line));
	RTF_HAS_STR(line, "2 jobs, 0 misses, 0 skipped; utilization 0.5 (measured 0.2) on 1 CPU");
	snprintf(yaml, sizeof(yaml), "%s"
		 "  - {name: a, kind: load, period: 10ms, wcet: 2ms, load: {exec: 1ms}}\n"
		 "  - {name: b, kind: load, period: 10ms, load: {exec: 1ms}}\n", head);
	util_line(yaml, line, sizeof(line));
	RTF_HAS_STR(line, "utilization 0.3 (measured 0.2; 1 task without wcet counted as measured)");
	snprintf(yaml, sizeof(yaml), "%s"
		 "  - {name: a, kind: load, period: 10ms, load: {exec: 1ms}}\n", head);
	util_line(yaml, line, sizeof(line));
	RTF_HAS_STR(line, "1 job, 0 misses, 0 skipped; utilization measured 0.1 (no task declares "
			  "a wcet) on 1 CPU");
}

/* ---- output files: whole or not at all, devices and FIFOs written in place ----- */

static char *slurp_file(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	static char buf[1 << 16];
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

/* entries of dir other than . and .. */
static int entries(const char *dir)
{
	DIR *d = opendir(dir);
	RTF_ASSERT(d != NULL);
	int n = 0;
	for (struct dirent *e; (e = readdir(d));)
		n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
	closedir(d);
	return n;
}

static const char *fresh_dir(const char *name)
{
	static char dir[4200];
	snprintf(dir, sizeof(dir), "%s/%s", rtf_test_tmpdir(), name);
	char cmd[8600];
	snprintf(cmd, sizeof(cmd), "rm -rf '%s' && mkdir -p '%s'", dir, dir);
	RTF_EQ_INT(rtf_test_run(cmd, NULL, 0), 0);
	return dir;
}

RTF_TEST(outfile_replaces_a_regular_file_whole_or_not_at_all)
{
	const char *dir = fresh_dir("outfile-reg");
	char path[4300];
	snprintf(path, sizeof(path), "%s/out.txt", dir);
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f != NULL);
	fputs("old\n", f);
	RTF_EQ_INT(fclose(f), 0);
	RTF_EQ_INT(chmod(path, 0600), 0);
	/* the writer fails: the old file stays, no temporary file is left */
	struct rtf__outfile of;
	RTF_EQ_INT(rtf__outfile_open(&of, path), 0);
	RTF_ASSERT(of.tmp[0] != '\0' && !of.std);
	fputs("half", of.f);
	RTF_EQ_INT(rtf__outfile_close(&of, -EIO), -EIO);
	RTF_EQ_STR(slurp_file(path), "old\n");
	RTF_EQ_INT(entries(dir), 1);
	/* it succeeds: the new content, mode 0644, still one entry */
	RTF_EQ_INT(rtf__outfile_open(&of, path), 0);
	fputs("new\n", of.f);
	RTF_EQ_STR(slurp_file(path), "old\n"); /* not yet */
	RTF_EQ_INT(rtf__outfile_close(&of, 0), 0);
	RTF_EQ_STR(slurp_file(path), "new\n");
	struct stat st;
	RTF_EQ_INT(stat(path, &st), 0);
	RTF_ASSERT(S_ISREG(st.st_mode));
	RTF_EQ_INT(st.st_mode & 0777, 0644);
	RTF_EQ_INT(entries(dir), 1);
	/* a new path likewise; a directory is refused */
	snprintf(path, sizeof(path), "%s/new.txt", dir);
	RTF_EQ_INT(rtf__outfile_open(&of, path), 0);
	fputs("x", of.f);
	RTF_EQ_INT(rtf__outfile_close(&of, 0), 0);
	RTF_EQ_STR(slurp_file(path), "x");
	RTF_EQ_INT(entries(dir), 2);
	RTF_EQ_INT(rtf__outfile_open(&of, dir), -EISDIR);
	/* a directory that does not exist: the error, nothing created */
	snprintf(path, sizeof(path), "%s/no/such/file", dir);
	RTF_EQ_INT(rtf__outfile_open(&of, path), -ENOENT);
	RTF_EQ_INT(entries(dir), 2);
}

/* A FIFO in a temporary directory held open for reading and writing by the test
 * (so a command's open for writing does not wait), with room for what it writes. */
struct fifo {
	char path[4300];
	int fd;
};

static void fifo_open(struct fifo *p, const char *dir)
{
	snprintf(p->path, sizeof(p->path), "%s/fifo", dir);
	unlink(p->path);
	RTF_EQ_INT(mkfifo(p->path, 0644), 0);
	p->fd = open(p->path, O_RDWR | O_NONBLOCK);
	RTF_ASSERT(p->fd >= 0);
	RTF_CMP_INT(fcntl(p->fd, F_SETPIPE_SZ, 1 << 20), >=, 1 << 16);
}

/* What was written into the FIFO; checks that it is still a FIFO. */
static const char *fifo_drain(struct fifo *p)
{
	static char buf[1 << 20];
	size_t n = 0;
	ssize_t k;
	while (n < sizeof(buf) - 1 && (k = read(p->fd, buf + n, sizeof(buf) - 1 - n)) > 0)
		n += (size_t)k;
	buf[n] = '\0';
	struct stat st;
	RTF_EQ_INT(lstat(p->path, &st), 0);
	if (!S_ISFIFO(st.st_mode))
		rtf_test_fail(__FILE__, __LINE__, "%s is no longer a FIFO (mode %o)", p->path,
			      (unsigned)st.st_mode);
	return buf;
}

RTF_TEST(outfile_writes_a_fifo_in_place)
{
	struct fifo p;
	fifo_open(&p, fresh_dir("outfile-fifo"));
	struct rtf__outfile of;
	RTF_EQ_INT(rtf__outfile_open(&of, p.path), 0);
	RTF_EQ_STR(of.tmp, ""); /* no temporary file: written in place */
	fputs("through the fifo\n", of.f);
	RTF_EQ_INT(rtf__outfile_close(&of, 0), 0);
	RTF_EQ_STR(fifo_drain(&p), "through the fifo\n");
	close(p.fd);
}

/* Every command output that writes a file whole goes through rtf__outfile: onto a
 * FIFO each writes its content in place, and the FIFO stays a FIFO. */
RTF_TEST(command_outputs_onto_a_fifo_stay_a_fifo)
{
	const char *dir = fresh_dir("cli-fifo");
	struct fifo p;
	fifo_open(&p, dir);
	const char *src = rtf_test_srcdir(), *rtf = rtf_test_rtframe();
	struct {
		const char *fmt; /* %1$s rtframe, %2$s source root, %3$s the FIFO */
		const char *want;
	} cmds[] = {
		{ "'%1$s' export '%2$s/tests/data/tcc/good.csv' --csv '%3$s'",
		  "task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns,cpu\n" },
		{ "'%1$s' taskgen --tasks 3 --util 0.5 --seed 1 --output '%3$s'", "tasks:\n" },
		{ "'%1$s' plant '%2$s/tests/data/plant/hover.yaml' --output '%3$s'",
		  "t,x,y,z,psi,theta,phi,dx,dy,dz,dpsi,dtheta,dphi\n" },
		{ "'%1$s' report '%2$s/tests/data/tcc/good.csv' --out '%3$s'", "<html" },
	};
	for (size_t i = 0; i < sizeof(cmds) / sizeof(cmds[0]); i++) {
		char cmd[16384];
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
		snprintf(cmd, sizeof(cmd), cmds[i].fmt, rtf, src, p.path);
#pragma GCC diagnostic pop
		int rc = rtf_test_run(cmd, out, sizeof(out));
		if (rc != 0)
			rtf_test_fail(__FILE__, __LINE__, "%s: exit %d: %s", cmd, rc, out);
		const char *got = fifo_drain(&p);
		if (!strstr(got, cmds[i].want))
			rtf_test_fail(__FILE__, __LINE__, "%s: the FIFO got no '%s' (%zu bytes)", cmd,
				      cmds[i].want, strlen(got));
	}
	RTF_EQ_INT(entries(dir), 1); /* the FIFO, and no temporary file */
	close(p.fd);
}
