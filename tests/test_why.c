/* test_why.c - the kernel's view of a run and `rtframe why` (suite 'why').
 *
 * Offline: a recorded run (tests/data/why/: instances.csv, summary.json,
 * kernel/trace.dat) is attributed, every job's parts add up to f - l, and the
 * outputs are well formed. Live (root, tracefs): real runs of `rtframe run` with
 * their kernel trace: parts add up, trace-cmd report lists the run's sched_switch
 * events and rtframe's markers, a foreign SCHED_FIFO interferer started here is
 * named and its spin time attributed, rm preemption matches the schedule,
 * rt-throttling from the set's own utilization is named, concurrent runs keep
 * separate instances, no instance is left after SIGINT or a failed run, and
 * --kernel-trace off fills wait_ns/preemptions.
 * Real-time behaviour is asserted structurally, with the tolerances issue 12 states.
 */
#include <errno.h>
#include <fcntl.h>
#include <sched.h>
#include <dirent.h>
#include <signal.h>
#include <stdatomic.h>
#include <sys/mman.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "rtf_build.h"
#include "rtf_record.h"
#include "rtf_test.h"
#include "rtf_why.h"

static char out[1 << 18];

static int64_t mono_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

/* Write YAML into the temp dir and `rtframe run` it into DIR; returns the status. */
static int run_set(const char *name, const char *yaml, const char *extra, char *dir, size_t len)
{
	char cfg[512];
	snprintf(cfg, sizeof(cfg), "%s.yaml", name);
	snprintf(dir, len, "%s/%s", rtf_test_tmpdir(), name);
	return rtf_test_runf(out, sizeof(out), "%s run %s --out %s --no-trace %s", rtf_test_rtframe(),
			     rtf_test_write_tmp(cfg, yaml), dir, extra ? extra : "");
}

/* The summary.json of run directory dir (malloc'd); the case fails without one. */
static char *summary_of(const char *dir)
{
	char p[800];
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	char *s = rtf_test_slurp(p, NULL);
	if (!s)
		rtf_test_fail(__FILE__, __LINE__, "no %s", p);
	return s;
}

static int64_t summary_i64(const char *dir, const char *key)
{
	char *s = summary_of(dir);
	char k[128];
	snprintf(k, sizeof(k), "\"%s\":", key);
	const char *q = strstr(s, k);
	RTF_ASSERT(q);
	int64_t v = strtoll(q + strlen(k), NULL, 10);
	free(s);
	return v;
}

static void check_parts_add_up(const struct rtf_why *w)
{
	for (size_t i = 0; i < w->n_jobs; i++) {
		const struct rtf_why_job *j = &w->jobs[i];
		const struct rtf_record *r = &w->rs.rec[j->rec];
		int64_t sum = 0;
		for (int p = 0; p < RTF_WHY_NPARTS; p++) {
			RTF_CMP_INT(j->part_ns[p], >=, 0);
			sum += j->part_ns[p];
		}
		RTF_EQ_INT(sum, r->end_ns - r->arrival_ns);
		RTF_EQ_INT(j->part_ns[RTF_WHY_REL_WAKEUP] + j->part_ns[RTF_WHY_REL_WAIT] +
				   j->part_ns[RTF_WHY_REL_RUN],
			   r->start_ns - r->arrival_ns);
	}
	/* the intervals tile each job: contiguous, from l to f */
	for (size_t i = 0; i < w->n_iv; i++) {
		const struct rtf_why_interval *iv = &w->iv[i];
		RTF_CMP_INT(iv->end_ns, >, iv->start_ns);
		if (i + 1 < w->n_iv && w->iv[i + 1].job == iv->job)
			RTF_EQ_INT(w->iv[i + 1].start_ns, iv->end_ns);
	}
}

/* Every job of run directory dir, attributed from its kernel trace (which it must
 * have). */
static void load_traced(const char *dir, struct rtf_why *w)
{
	struct rtf_diag d = { .msg = "" };
	struct rtf_why_opts o = { .job = -1 };
	RTF_EQ_INT(rtf_why_load(dir, &o, w, &d), 0);
	RTF_ASSERT(w->have_trace);
}

/* A task's thread is always a task holder (kind task), never a process or kernel
 * thread under its comm (the task threads are named after their tasks); the idle
 * task is "idle (swapper/N)", a kthread without a policy. */
static void check_holders_named(const struct rtf_why *w)
{
	for (size_t i = 0; i < w->n_who; i++) {
		const struct rtf_why_who *h = &w->who[i];
		if (h->kind == RTF_WHO_TASK) {
			bool known = false;
			for (unsigned t = 0; t < w->rs.n_tasks; t++)
				known |= !strcmp(h->name, w->rs.tasks[t]);
			RTF_ASSERT(known);
			continue;
		}
		for (unsigned t = 0; t < w->rs.n_tasks; t++)
			if (!strcmp(h->name, w->rs.tasks[t]))
				rtf_test_fail(__FILE__, __LINE__, "task %s named as a %s (pid %d %s)",
					      h->name, rtf_why_kind_name(h->kind), h->pid, h->policy);
		if (h->pid == 0) {
			RTF_EQ_INT(h->kind, RTF_WHO_KTHREAD);
			RTF_EQ_INT(strncmp(h->name, "idle (swapper", 13), 0);
			RTF_EQ_STR(h->policy, "");
		}
	}
}

/* --- offline: the recorded run --------------------------------------------------- */

RTF_TEST(recorded_trace_parts_add_up)
{
	char dir[600];
	snprintf(dir, sizeof(dir), "%s/tests/data/why", rtf_test_srcdir());
	struct rtf_why w;
	struct rtf_diag d = { .msg = "" };
	struct rtf_why_opts o = { .job = -1 };
	int rc = rtf_why_load(dir, &o, &w, &d);
	if (rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "rtf_why_load: %d %s", rc, d.msg);
	RTF_ASSERT(w.have_trace);
	RTF_CMP_INT(w.n_jobs, >, 10);
	check_parts_add_up(&w);
	/* every job of every task was found in the trace (nothing untraced) */
	for (size_t i = 0; i < w.n_jobs; i++)
		RTF_EQ_INT(w.jobs[i].part_ns[RTF_WHY_UNTRACED], 0);
	RTF_ASSERT(w.complete);
	/* the lower-priority task of the recorded rm set is preempted by the higher one */
	bool hit = false;
	for (size_t i = 0; i < w.n_iv; i++)
		if (w.iv[i].who >= 0 && w.who[w.iv[i].who].kind == RTF_WHO_TASK)
			hit = true;
	RTF_ASSERT(hit);
	/* the recorded run has the three-marker form (release, start, end): its start
	 * markers are read as the jobs' marks, one per job of instances.csv */
	RTF_EQ_INT(w.n_job_marks, w.rs.n);
	RTF_EQ_INT(w.n_skip_marks, 0);
	check_holders_named(&w);
	rtf_why_free(&w);
}

/* Every form of the job markers, and lines that are not rtframe's */
RTF_TEST(marker_lines_of_every_form_parse)
{
	struct rtf_why_marker m;
	/* the current form: job (after f, with l, s, f), skip */
	RTF_EQ_INT(rtf_why_marker_parse("rtframe job 1 42 420000000 420000035 420000090", &m),
		   RTF_MARK_JOB);
	RTF_EQ_INT(m.idx, 1);
	RTF_EQ_INT(m.k, 42);
	RTF_EQ_INT(m.l, 420000000);
	RTF_EQ_INT(m.s, 420000035);
	RTF_EQ_INT(m.f, 420000090);
	/* the two-marker form of runs recorded before: job (at s, with l), end */
	RTF_EQ_INT(rtf_why_marker_parse("rtframe job 1 42 420000000", &m), RTF_MARK_JOB);
	RTF_EQ_INT(m.idx, 1);
	RTF_EQ_INT(m.k, 42);
	RTF_EQ_INT(m.l, 420000000);
	RTF_EQ_INT(m.s, -1);
	RTF_EQ_INT(m.f, -1);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe end 1 42", &m), RTF_MARK_END);
	RTF_EQ_INT(m.idx, 1);
	RTF_EQ_INT(m.k, 42);
	RTF_EQ_INT(m.l, -1);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe skip 0 7 70000000", &m), RTF_MARK_SKIP);
	RTF_EQ_INT(m.k, 7);
	RTF_EQ_INT(m.l, 70000000);
	/* the three-marker form of runs recorded before */
	RTF_EQ_INT(rtf_why_marker_parse("rtframe release 0 3 30000000", &m), RTF_MARK_RELEASE);
	RTF_EQ_INT(m.idx, 0);
	RTF_EQ_INT(m.k, 3);
	RTF_EQ_INT(m.l, 30000000);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe start 0 3", &m), RTF_MARK_START);
	RTF_EQ_INT(m.k, 3);
	RTF_EQ_INT(m.l, -1);
	/* once per thread or run */
	RTF_EQ_INT(rtf_why_marker_parse("rtframe t0 1462126203864", &m), RTF_MARK_T0);
	RTF_EQ_INT(m.t0, 1462126203864LL);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe task 2 logger", &m), RTF_MARK_TASK);
	RTF_EQ_INT(m.idx, 2);
	RTF_EQ_STR(m.name, "logger");
	RTF_EQ_INT(rtf_why_marker_parse("rtframe rt 18 SCHED_FIFO 99 migration/0", &m),
		   RTF_MARK_RT);
	RTF_EQ_INT(m.tid, 18);
	RTF_EQ_STR(m.policy, "SCHED_FIFO");
	RTF_EQ_INT(m.prio, 99);
	RTF_EQ_STR(m.name, "migration/0");
	RTF_EQ_INT(rtf_why_marker_parse("rtframe own 4242 rtf-watchdog", &m), RTF_MARK_OWN);
	RTF_EQ_INT(m.tid, 4242);
	RTF_EQ_STR(m.name, "rtf-watchdog");
	/* not ours, cut short, or with trailing text */
	RTF_EQ_INT(rtf_why_marker_parse("hello world", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe job 1 42", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe job 1 42 1 2", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe job 1 42 1 2 3 4", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe end 1", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe start 0 3 extra", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe jobs 1 2 3", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("rtframe t0 x", &m), RTF_MARK_NONE);
	RTF_EQ_INT(rtf_why_marker_parse("", &m), RTF_MARK_NONE);
}

RTF_TEST(why_outputs_json_csv_and_bad_input)
{
	char cmd[1024];
	snprintf(cmd, sizeof(cmd), "%s why %s/tests/data/why --json", rtf_test_rtframe(),
		 rtf_test_srcdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "{\"file_version\":1,\"run\":");
	RTF_HAS_STR(out, "\"kernel_trace\":{\"complete\":true,\"lost\":0}");
	RTF_HAS_STR(out, "\"parts_ns\":{\"release\":{\"p50\":");
	RTF_HAS_STR(out, "\"interferers\":[{\"who\":");
	/* the recorded run's CPU idled while hi was runnable: named as the idle task */
	RTF_HAS_STR(out, "{\"who\":\"idle (swapper/0)\",\"kind\":\"kthread\",\"pid\":0,"
			 "\"policy\":null,\"priority\":null,");
	RTF_ASSERT(!strstr(out, "\"who\":\"swapper"));
	snprintf(cmd, sizeof(cmd), "%s why %s/tests/data/why", rtf_test_rtframe(), rtf_test_srcdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_ASSERT(!strstr(out, "swapper/0 0 SCHED_OTHER"));
	snprintf(cmd, sizeof(cmd), "%s why %s/tests/data/why --csv - --task lo --job 1",
		 rtf_test_rtframe(), rtf_test_srcdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "task,job,part,who,kind,pid,policy,priority,cpu,start_ns,end_ns\n");
	RTF_HAS_STR(out, "lo,1,exec,");
	RTF_ASSERT(!strstr(out, "\nhi,")); /* hi only as a holder of lo's CPU */
	/* bad input: exit 2, one line naming the file */
	snprintf(cmd, sizeof(cmd), "%s why %s/nonexistent", rtf_test_rtframe(), rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "nonexistent");
	snprintf(cmd, sizeof(cmd), "%s why %s/tests/data/why --task nosuch", rtf_test_rtframe(),
		 rtf_test_srcdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "nosuch");
	char bad[600], cp[3000];
	snprintf(bad, sizeof(bad), "%s/badtrace", rtf_test_tmpdir());
	snprintf(cp, sizeof(cp), "mkdir -p %s/kernel && cp %s/tests/data/why/instances.csv %s/ && "
		 "echo garbage > %s/kernel/trace.dat", bad, rtf_test_srcdir(), bad, bad);
	RTF_EQ_INT(rtf_test_run(cp, out, sizeof(out)), 0);
	snprintf(cmd, sizeof(cmd), "%s why %s", rtf_test_rtframe(), bad);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "kernel/trace.dat");
}

/* --- live runs ------------------------------------------------------------------ */

static const char two_rm[] =
	"name: why-rm\n"
	"duration: 600ms\n"
	"scheduler: rm\n"
	"cpus: [0]\n"
	"tasks:\n"
	"  - name: hi\n"
	"    kind: load\n"
	"    period: 10ms\n"
	"    wcet: 4ms\n"
	"    load: {exec: 3ms}\n"
	"  - name: lo\n"
	"    kind: load\n"
	"    period: 30ms\n"
	"    wcet: 10ms\n"
	"    load: {exec: 8ms}\n";

/* tracefs mounted privately at a directory of the test's (instances outlive a tracefs
 * mount, so the tests look through their own); tracefs_unmount() after use. */
static const char *tracefs_mount(void)
{
	static char mnt[600];
	snprintf(mnt, sizeof(mnt), "%s/tfs", rtf_test_tmpdir());
	mkdir(mnt, 0755);
	RTF_EQ_INT(mount("nodev", mnt, "tracefs", 0, NULL), 0);
	return mnt;
}

static void tracefs_unmount(const char *mnt)
{
	umount2(mnt, MNT_DETACH);
}

static bool instance_exists(const char *name)
{
	char p[800];
	const char *mnt = tracefs_mount();
	snprintf(p, sizeof(p), "%s/instances/%s", mnt, name);
	struct stat st;
	bool e = stat(p, &st) == 0;
	tracefs_unmount(mnt);
	return e;
}

static void instance_of(const char *dir, char *name, size_t len)
{
	char *s = summary_of(dir);
	const char *q = strstr(s, "\"instance\":\"");
	RTF_ASSERT(q);
	q += strlen("\"instance\":\"");
	size_t n = strcspn(q, "\"");
	RTF_ASSERT(n > 0 && n < len);
	memcpy(name, q, n);
	name[n] = '\0';
	free(s);
}

RTF_TEST(run_records_kernel_trace_parts_add_up_report_lists_markers)
{
	char dir[600];
	RTF_EQ_INT(run_set("why-rm", two_rm, NULL, dir, sizeof(dir)), 0);
	RTF_HAS_STR(out, "why: misses: "); /* the verdict under the summary */
	char *s = summary_of(dir);
	RTF_HAS_STR(s, "\"kernel_trace\":{\"mode\":\"auto\",\"recorded\":true");
	RTF_HAS_STR(s, "\"environment\":{\"kernel\":");
	RTF_HAS_STR(s, "\"sched_rt_runtime_us\":");
	free(s);
	struct rtf_why w;
	load_traced(dir, &w);
	RTF_CMP_INT(w.n_jobs, >=, 60 + 20 - 2);
	check_parts_add_up(&w);
	/* the current form: one "job" marker per job that ran (with instances.csv's row) */
	RTF_EQ_INT(w.n_job_marks, w.rs.n);
	check_holders_named(&w);
	char cmd[1024];
	/* every job of hi released after its previous job's end found the thread asleep,
	 * so trace-cmd lists at least one switch to it per such job (hi is task 0) */
	size_t woke = 0;
	int64_t prev_f = -1;
	for (size_t i = 0; i < w.rs.n; i++) {
		const struct rtf_record *rc = &w.rs.rec[i];
		if (rc->task != 0)
			continue;
		if (rc->arrival_ns > prev_f)
			woke++;
		prev_f = rc->end_ns;
	}
	RTF_CMP_INT(woke, >=, 30);
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | "
		 "grep -c -e 'sched_switch:.*==> hi:'", dir);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_CMP_INT(atoi(out), >=, woke);
	/* each job's marker carries its l, s and f: the same as its instances.csv row */
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | "
		 "grep -o 'rtframe job .*'", dir);
	FILE *pp = popen(cmd, "r");
	RTF_ASSERT(pp);
	char line[256];
	size_t marks = 0, same = 0;
	while (fgets(line, sizeof(line), pp)) {
		line[strcspn(line, "\n")] = '\0';
		struct rtf_why_marker m;
		RTF_EQ_INT(rtf_why_marker_parse(line, &m), RTF_MARK_JOB);
		marks++;
		for (size_t i = 0; i < w.rs.n; i++) {
			const struct rtf_record *rc = &w.rs.rec[i];
			if (rc->task == m.idx && rc->job == m.k && rc->arrival_ns == m.l &&
			    rc->start_ns == m.s && rc->end_ns == m.f)
				same++;
		}
	}
	pclose(pp);
	RTF_EQ_INT(marks, w.rs.n);
	RTF_EQ_INT(same, w.rs.n);
	rtf_why_free(&w);
	/* and no marker of the two- or three-marker forms */
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | "
		 "grep -c -e 'rtframe end ' -e 'rtframe job [0-9]* [0-9]* [0-9]*$'", dir);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_EQ_INT(atoi(out), 0);
	/* nor of the three-marker form */
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | "
		 "grep -c -e 'rtframe release ' -e 'rtframe start '", dir);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_EQ_INT(atoi(out), 0);
	char inst[64];
	instance_of(dir, inst, sizeof(inst));
	RTF_ASSERT(!instance_exists(inst));
}

/* Does an ftrace instance of another rtframe process exist? */
static bool other_rtframe_instance(void)
{
	char p[800];
	const char *mnt = tracefs_mount();
	snprintf(p, sizeof(p), "%s/instances", mnt);
	DIR *d = opendir(p);
	bool other = false;
	struct dirent *e;
	while (d && (e = readdir(d)))
		other |= strncmp(e->d_name, "rtframe-", 8) == 0;
	if (d)
		closedir(d);
	tracefs_unmount(mnt);
	return other;
}

/* tracefs file rel (through a private mount), its first len - 1 bytes into buf */
static void tracefs_read(const char *rel, char *buf, size_t len)
{
	char p[800];
	const char *mnt = tracefs_mount();
	snprintf(p, sizeof(p), "%s/%s", mnt, rel);
	char *s = rtf_test_slurp(p, NULL);
	tracefs_unmount(mnt);
	RTF_ASSERT(s);
	snprintf(buf, len, "%s", s);
	free(s);
}

/* The instance is made without the global option record-cmd (ktrace.c,
 * create_instance), so the kernel does not copy the name of every task it records
 * into its saved_cmdlines on the release path; the option is as it was after the run,
 * and every job's marker is recorded all the same. */
RTF_TEST(kernel_trace_leaves_record_cmd_and_saved_cmdlines_alone)
{
	char before[8], after[8], dir[600], cmd[1024], task[16], yaml[512];
	tracefs_read("options/record-cmd", before, sizeof(before));
	/* a name no earlier run can have left in saved_cmdlines */
	snprintf(task, sizeof(task), "rtfc%d", (int)getpid());
	snprintf(yaml, sizeof(yaml),
		 "name: why-cmd\nduration: 300ms\nscheduler: rm\ncpus: [0]\ntasks:\n"
		 "  - {name: %s, kind: load, period: 10ms, wcet: 2ms, load: {exec: 1ms}}\n",
		 task);
	/* another run recording at the same time (a parallel test) keeps the option as
	 * it is (ktrace.c), and this run's instance then records names */
	bool alone = !other_rtframe_instance();
	RTF_EQ_INT(run_set("why-cmd", yaml, NULL, dir, sizeof(dir)), 0);
	alone = alone && !other_rtframe_instance();
	char *s = summary_of(dir);
	RTF_HAS_STR(s, "\"kernel_trace\":{\"mode\":\"auto\",\"recorded\":true");
	free(s);
	tracefs_read("options/record-cmd", after, sizeof(after));
	RTF_EQ_STR(after, before);
	static char cmdlines[1 << 20];
	tracefs_read("saved_cmdlines", cmdlines, sizeof(cmdlines));
	if (alone && strcmp(before, "1\n") == 0)
		RTF_ASSERT(!strstr(cmdlines, task));
	/* the recording is whole all the same: a marker for every job of the task */
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | "
		 "grep -c 'rtframe job 0 '", dir);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_CMP_INT(atoi(out), >=, 25);
}

/* A dropped job (on_overrun: skip) never runs: it has a "skip" marker instead of a
 * "job" marker, one per job summary.json counts as skipped. */
RTF_TEST(skipped_jobs_get_a_skip_marker)
{
	static const char y[] = "name: why-skip\n"
				"duration: 300ms\n"
				"scheduler: rm\n"
				"cpus: [0]\n"
				"tasks:\n"
				"  - name: hog\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    on_overrun: skip\n"
				"    load: {exec: 25ms}\n";
	char dir[600];
	RTF_EQ_INT(run_set("why-skip", y, NULL, dir, sizeof(dir)), 0);
	int64_t skipped = summary_i64(dir, "skipped");
	RTF_CMP_INT(skipped, >, 0);
	struct rtf_why w;
	load_traced(dir, &w);
	RTF_EQ_INT(w.n_skip_marks, skipped);
	RTF_EQ_INT(w.n_job_marks, w.rs.n);
	rtf_why_free(&w);
}

/* A task with an OpenMP team (load's threads: 2) above lo on CPU 0: the team's
 * helper threads carry the task's name (their comm is inherited from its thread) and
 * are named as the task, never as a process, wherever they hold lo's CPU. */
RTF_TEST(team_threads_are_named_as_their_task)
{
#if !RTF_HAVE_OPENMP
	printf("SKIP: built without OpenMP (no threads:)\n");
	return;
#endif
	static const char y[] = "name: why-team\n"
				"duration: 600ms\n"
				"scheduler: rm\n"
				"cpus: [0]\n"
				"tasks:\n"
				"  - name: par\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    wcet: 6ms\n"
				"    load: {exec: 2ms, threads: 2}\n"
				"  - name: lo\n"
				"    kind: load\n"
				"    period: 30ms\n"
				"    wcet: 10ms\n"
				"    load: {exec: 8ms}\n";
	char dir[600];
	RTF_EQ_INT(run_set("why-team", y, NULL, dir, sizeof(dir)), 0);
	struct rtf_why w;
	load_traced(dir, &w);
	check_parts_add_up(&w);
	check_holders_named(&w);
	/* par's team held lo's CPU: as the task par */
	int64_t by_par = 0;
	for (size_t i = 0; i < w.n_iv; i++)
		if (w.iv[i].who >= 0 && w.who[w.iv[i].who].kind == RTF_WHO_TASK &&
		    !strcmp(w.who[w.iv[i].who].name, "par"))
			by_par += w.iv[i].end_ns - w.iv[i].start_ns;
	RTF_CMP_INT(by_par, >, 0);
	rtf_why_free(&w);
}

/* hi (T 10ms, 3ms) and lo (T 30ms, 8ms) on CPU 0 under rm. Whatever the machine
 * does to the timing (which hi jobs fall into lo's [s, f] depends on it), lo's job is
 * preempted by hi as long as hi's jobs ran (their release-run and exec parts, as the
 * trace recorded them) inside lo's [s, f], plus hi's short runs between its jobs:
 * the schedule implies it. */
RTF_TEST(rm_preemption_matches_the_schedule)
{
	char dir[600];
	RTF_EQ_INT(run_set("why-rm2", two_rm, NULL, dir, sizeof(dir)), 0);
	struct rtf_why w;
	struct rtf_diag d = { .msg = "" };
	struct rtf_why_opts o = { .job = -1 };
	RTF_EQ_INT(rtf_why_load(dir, &o, &w, &d), 0);
	int hi = -1, lo = -1;
	for (unsigned i = 0; i < w.rs.n_tasks; i++) {
		if (!strcmp(w.rs.tasks[i], "hi"))
			hi = (int)i;
		if (!strcmp(w.rs.tasks[i], "lo"))
			lo = (int)i;
	}
	RTF_ASSERT(hi >= 0 && lo >= 0);
	int checked = 0;
	for (size_t ji = 0; ji < w.n_jobs; ji++) {
		const struct rtf_record *r = &w.rs.rec[w.jobs[ji].rec];
		if ((int)r->task != lo || rtf_record_missed(r))
			continue;
		int64_t by_hi = 0;
		for (size_t i = 0; i < w.n_iv; i++)
			if (w.iv[i].job == ji && w.iv[i].part == RTF_WHY_PREEMPTED &&
			    w.iv[i].who >= 0 && w.who[w.iv[i].who].kind == RTF_WHO_TASK &&
			    !strcmp(w.who[w.iv[i].who].name, "hi"))
				by_hi += w.iv[i].end_ns - w.iv[i].start_ns;
		/* hi's time on the CPU inside lo's [s, f] */
		int64_t want = 0;
		for (size_t i = 0; i < w.n_iv; i++) {
			const struct rtf_why_interval *iv = &w.iv[i];
			if ((int)w.rs.rec[w.jobs[iv->job].rec].task != hi ||
			    (iv->part != RTF_WHY_EXEC && iv->part != RTF_WHY_REL_RUN))
				continue;
			int64_t s0 = iv->start_ns > r->start_ns ? iv->start_ns : r->start_ns;
			int64_t e0 = iv->end_ns < r->end_ns ? iv->end_ns : r->end_ns;
			if (e0 > s0)
				want += e0 - s0;
		}
		if (want == 0 && by_hi == 0)
			continue; /* lo ran alone: nothing to compare */
		/* hi's thread also holds the CPU between its jobs (after f: the end marker,
		 * the record, the call to sleep; a few microseconds on a quiet machine, more
		 * when another process contends for tracefs's locks): that is preemption of
		 * lo by hi as well, in no hi job. Allowed: 250 us per hi job ending in lo's
		 * [s, f], on top of the tolerance; a misattribution is milliseconds. */
		int64_t hi_ends = 0;
		for (size_t jj = 0; jj < w.n_jobs; jj++) {
			const struct rtf_record *h = &w.rs.rec[w.jobs[jj].rec];
			if ((int)h->task == hi && h->end_ns > r->start_ns && h->end_ns <= r->end_ns)
				hi_ends++;
		}
		double tol = 0.05 * (double)want > 20000 ? 0.05 * (double)want : 20000;
		RTF_CMP_INT(by_hi, >=, want - (int64_t)tol);
		RTF_CMP_INT(by_hi, <=, want + (int64_t)tol + hi_ends * 250000);
		checked++;
	}
	RTF_CMP_INT(checked, >=, 15);
	rtf_why_free(&w);
}

/* A child at SCHED_FIFO 60 on CPU 0 spins 1 ms every 5 ms (its spins recorded in
 * shared memory); the task (SCHED_FIFO 10) spins 30 ms every 50 ms there. Together they
 * stay at 0.8 of the CPU, under the kernel's 0.95 real-time limit: at 1.0 the limit
 * throttles both, and a spin's user-space [a, b] then holds throttled time that the
 * kernel trace rightly does not call preemption. */
RTF_TEST(foreign_interferer_is_named_and_attributed)
{
	static const char y[] = "name: why-foreign\n"
				"duration: 1s\n"
				"scheduler: rm\n"
				"cpus: [0]\n"
				"tasks:\n"
				"  - name: victim\n"
				"    kind: load\n"
				"    period: 50ms\n"
				"    wcet: 35ms\n"
				"    load: {exec: 30ms}\n";
	enum { MAXSPIN = 4096 };
	struct shm {
		_Atomic int n;
		int64_t a[MAXSPIN], b[MAXSPIN];
	} *sh = mmap(NULL, sizeof(*sh), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
	RTF_ASSERT(sh != MAP_FAILED);
	atomic_store(&sh->n, 0);
	int64_t stop = mono_ns() + 4 * 1000000000LL;
	pid_t child = fork();
	RTF_ASSERT(child >= 0);
	if (child == 0) {
		prctl(PR_SET_NAME, "rtf-interferer", 0, 0, 0);
		cpu_set_t cs;
		CPU_ZERO(&cs);
		CPU_SET(0, &cs);
		sched_setaffinity(0, sizeof(cs), &cs);
		struct sched_param sp = { .sched_priority = 60 };
		if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
			_exit(3);
		int64_t next = mono_ns();
		while (next < stop) {
			next += 5000000;
			struct timespec ts = { next / 1000000000, next % 1000000000 };
			clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
			int64_t a = mono_ns(), b = a;
			while (b - a < 1000000)
				b = mono_ns();
			int k = atomic_load(&sh->n);
			if (k < MAXSPIN) {
				sh->a[k] = a;
				sh->b[k] = b;
				atomic_store(&sh->n, k + 1);
			}
		}
		_exit(0);
	}
	char dir[600];
	int rc = run_set("why-foreign", y, "--prio-range 10-20", dir, sizeof(dir));
	kill(child, SIGKILL);
	int st;
	waitpid(child, &st, 0);
	RTF_EQ_INT(rc, 0);
	int64_t t0 = summary_i64(dir, "t0_monotonic_ns");
	struct rtf_why w;
	load_traced(dir, &w);
	/* the spin time that fell inside the victim's jobs [s, f] */
	int64_t want = 0;
	int n = atomic_load(&sh->n);
	for (size_t ji = 0; ji < w.n_jobs; ji++) {
		const struct rtf_record *r = &w.rs.rec[w.jobs[ji].rec];
		int64_t s = t0 + r->start_ns, f = t0 + r->end_ns;
		for (int k = 0; k < n; k++) {
			int64_t a = sh->a[k] > s ? sh->a[k] : s, b = sh->b[k] < f ? sh->b[k] : f;
			if (b > a)
				want += b - a;
		}
	}
	int64_t got = 0;
	bool named = false;
	for (size_t i = 0; i < w.n_iv; i++) {
		const struct rtf_why_interval *iv = &w.iv[i];
		if (iv->who < 0 || iv->part != RTF_WHY_PREEMPTED)
			continue;
		const struct rtf_why_who *h = &w.who[iv->who];
		if (h->pid == child) {
			RTF_EQ_STR(h->name, "rtf-interferer");
			RTF_EQ_INT(h->kind, RTF_WHO_PROCESS);
			RTF_EQ_STR(h->policy, "SCHED_FIFO");
			RTF_EQ_INT(h->priority, 60);
			named = true;
			got += iv->end_ns - iv->start_ns;
		}
	}
	RTF_ASSERT(named);
	RTF_CMP_INT(want, >, 50 * 1000000LL); /* ~7 spins of 1 ms per job, 20 jobs */
	RTF_NEAR(got, want, 0.10 * (double)want);
	rtf_why_free(&w);
	munmap(sh, sizeof(*sh));
}

/* rtframe's own threads are named runtime, never another process. The run is confined
 * to CPU 0 (taskset), so no CPU is left to keep its own threads off the task's
 * (step_housekeeping): the main thread, waking every 10 ms, shares CPU 0 with a fair
 * task that is busy 8 ms of every 10. */
RTF_TEST(own_threads_are_runtime_not_foreign)
{
	static const char y[] = "name: why-own\n"
				"duration: 1s\n"
				"scheduler: other\n"
				"cpus: [0]\n"
				"tasks:\n"
				"  - name: busy\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    wcet: 9ms\n"
				"    cpu: 0\n"
				"    load: {exec: 8ms}\n";
	char dir[600];
	snprintf(dir, sizeof(dir), "%s/why-own", rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_runf(out, sizeof(out), "taskset -c 0 %s run %s --out %s --no-trace",
				 rtf_test_rtframe(), rtf_test_write_tmp("why-own.yaml", y), dir),
		   0);
	/* the trace's list of the run's own threads, the watchdog among them */
	char cmd[1024];
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | "
		 "grep -o 'rtframe own .*'", dir);
	FILE *pp = popen(cmd, "r");
	RTF_ASSERT(pp);
	int own[64];
	size_t n_own = 0;
	bool watchdog = false;
	char line[256];
	while (fgets(line, sizeof(line), pp) && n_own < 64) {
		line[strcspn(line, "\n")] = '\0';
		struct rtf_why_marker m;
		RTF_EQ_INT(rtf_why_marker_parse(line, &m), RTF_MARK_OWN);
		own[n_own++] = m.tid;
		watchdog |= strcmp(m.name, "rtf-watchdog") == 0;
	}
	pclose(pp);
	RTF_CMP_INT(n_own, >=, 2); /* at least the main thread and the watchdog */
	RTF_ASSERT(watchdog);
	struct rtf_why w;
	load_traced(dir, &w);
	check_parts_add_up(&w);
	check_holders_named(&w);
	size_t runtime = 0;
	for (size_t i = 0; i < w.n_who; i++) {
		const struct rtf_why_who *h = &w.who[i];
		bool is_own = false;
		for (size_t k = 0; k < n_own; k++)
			is_own |= h->pid == own[k];
		if (h->kind == RTF_WHO_RUNTIME) {
			RTF_ASSERT(is_own);
			runtime++;
		} else if (is_own && h->kind != RTF_WHO_TASK) {
			rtf_test_fail(__FILE__, __LINE__, "own thread %s %d named as a %s", h->name,
				      h->pid, rtf_why_kind_name(h->kind));
		}
	}
	RTF_CMP_INT(runtime, >=, 1);
	/* and the time they held the task's CPU is theirs */
	int64_t held = 0;
	for (size_t i = 0; i < w.n_iv; i++) {
		const struct rtf_why_interval *iv = &w.iv[i];
		if (iv->who >= 0 && w.who[iv->who].kind == RTF_WHO_RUNTIME &&
		    (iv->part == RTF_WHY_PREEMPTED || iv->part == RTF_WHY_REL_WAIT))
			held += iv->end_ns - iv->start_ns;
	}
	RTF_CMP_INT(held, >, 0);
	rtf_why_free(&w);
}

/* Utilization 0.99 (1.0 by wcet) on CPU 0 against the kernel's default 0.95 limit: within two
 * seconds the limit is reached and real-time tasks wait; a fair thread of this test
 * on that CPU takes the reserved share. The sysctl is never changed. */
RTF_TEST(rt_throttling_is_named)
{
	char rt[64];
	FILE *f = fopen("/proc/sys/kernel/sched_rt_runtime_us", "r");
	RTF_ASSERT(f && fgets(rt, sizeof(rt), f));
	fclose(f);
	RTF_ASSERT(atoi(rt) > 0); /* throttling enabled (the kernel's default) */
	/* 3 s: the kernel (a fair server since Linux 6.12) grants the fair thread its
	 * share once it has starved for 950 ms of a 1 s period whose phase is its own;
	 * when the thread ran just before the set started, that period's share may be
	 * spent, and the first refusal comes up to about 2 s in (a 1.5 s run once saw
	 * none) */
	static const char y[] = "name: why-throttle\n"
				"duration: 3s\n"
				"scheduler: rm\n"
				"cpus: [0]\n"
				"tasks:\n"
				"  - name: hog\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    wcet: 10ms\n"
				"    load: {exec: 9900us}\n";
	pid_t child = fork();
	RTF_ASSERT(child >= 0);
	if (child == 0) { /* a fair spinner on CPU 0, bounded to 10 s */
		cpu_set_t cs;
		CPU_ZERO(&cs);
		CPU_SET(0, &cs);
		sched_setaffinity(0, sizeof(cs), &cs);
		int64_t end = mono_ns() + 10 * 1000000000LL;
		while (mono_ns() < end)
			;
		_exit(0);
	}
	char dir[600];
	int rc = run_set("why-throttle", y, NULL, dir, sizeof(dir));
	kill(child, SIGKILL);
	waitpid(child, NULL, 0);
	RTF_EQ_INT(rc, 0);
	struct rtf_why w;
	struct rtf_diag d = { .msg = "" };
	struct rtf_why_opts o = { .job = -1, .misses_only = true };
	RTF_EQ_INT(rtf_why_load(dir, &o, &w, &d), 0);
	RTF_CMP_INT(w.n_jobs, >=, 1);
	size_t thr = 0;
	for (size_t i = 0; i < w.n_jobs; i++)
		thr += w.jobs[i].cause == RTF_CAUSE_THROTTLING;
	RTF_CMP_INT(thr, >=, 1);
	char v[512];
	rtf_why_verdict(&w, v, sizeof(v));
	RTF_HAS_STR(v, "rt-throttling");
	rtf_why_free(&w);
	/* the environment check warned before the summary */
	RTF_HAS_STR(out, "throttling limit");
}

RTF_TEST(concurrent_runs_keep_separate_instances)
{
	static const char ya[] = "name: why-a\nduration: 800ms\nscheduler: rm\ncpus: [0]\n"
				 "tasks:\n  - name: alpha\n    kind: load\n    period: 10ms\n"
				 "    wcet: 1ms\n    load: {exec: 500us}\n";
	static const char yb[] = "name: why-b\nduration: 800ms\nscheduler: rm\ncpus: [0]\n"
				 "tasks:\n  - name: beta\n    kind: load\n    period: 10ms\n"
				 "    wcet: 1ms\n    load: {exec: 500us}\n";
	char da[600], db[600], cmd[4096];
	const char *ca = rtf_test_write_tmp("a.yaml", ya), *cb = rtf_test_write_tmp("b.yaml", yb);
	snprintf(da, sizeof(da), "%s/ra", rtf_test_tmpdir());
	snprintf(db, sizeof(db), "%s/rb", rtf_test_tmpdir());
	snprintf(cmd, sizeof(cmd),
		 "%s run %s --out %s --no-trace --quiet & %s run %s --out %s --no-trace --quiet & "
		 "wait %%1; a=$?; wait %%2; b=$?; exit $((a + b))",
		 rtf_test_rtframe(), ca, da, rtf_test_rtframe(), cb, db);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	char ia[64], ib[64];
	instance_of(da, ia, sizeof(ia));
	instance_of(db, ib, sizeof(ib));
	RTF_ASSERT(strcmp(ia, ib) != 0);
	/* each trace holds its own run's markers only */
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | grep -c 'rtframe task 0 alpha'; "
		 "trace-cmd report %s/kernel/trace.dat 2>&1 | grep -c 'rtframe task 0 beta'", da, da);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_EQ_STR(out, "1\n0\n");
	snprintf(cmd, sizeof(cmd), "trace-cmd report %s/kernel/trace.dat 2>&1 | grep -c 'rtframe task 0 beta'; "
		 "trace-cmd report %s/kernel/trace.dat 2>&1 | grep -c 'rtframe task 0 alpha'", db, db);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_EQ_STR(out, "1\n0\n");
	RTF_ASSERT(!instance_exists(ia));
	RTF_ASSERT(!instance_exists(ib));
}

RTF_TEST(no_instance_left_after_sigint_or_a_failed_run)
{
	static const char y[] = "name: why-int\nduration: 20s\nscheduler: rm\ncpus: [0]\n"
				"tasks:\n  - name: t\n    kind: load\n    period: 10ms\n"
				"    wcet: 1ms\n    load: {exec: 200us}\n";
	char dir[600], cmd[2048];
	const char *cfg = rtf_test_write_tmp("int.yaml", y);
	snprintf(dir, sizeof(dir), "%s/rint", rtf_test_tmpdir());
	/* SIGINT once the run is under way (its summary says interrupted); exec'd
	 * from here, since a shell's background job would ignore SIGINT */
	pid_t pid = fork();
	RTF_ASSERT(pid >= 0);
	if (pid == 0) {
		signal(SIGINT, SIG_DFL);
		int nul = open("/dev/null", O_WRONLY);
		dup2(nul, 1);
		execl(rtf_test_rtframe(), "rtframe", "run", cfg, "--out", dir, "--no-trace", "--quiet",
		      (char *)NULL);
		_exit(127);
	}
	sleep(1);
	RTF_EQ_INT(kill(pid, SIGINT), 0);
	int st = 0;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	RTF_ASSERT(WIFEXITED(st));
	RTF_EQ_INT(WEXITSTATUS(st), 1); /* interrupted: exit 1, directory kept */
	snprintf(cmd, sizeof(cmd), "grep -c '\"status\":\"interrupted\"' %s/summary.json", dir);
	rtf_test_run(cmd, out, sizeof(out));
	RTF_EQ_STR(out, "1\n");
	char inst[64];
	instance_of(dir, inst, sizeof(inst));
	RTF_ASSERT(!instance_exists(inst));
	/* a failed run: a runaway job (40 ms of work in a 5 ms period, far past the end
	 * of a 100 ms run plus the watchdog's grace) fails it, exit 1 */
	static const char yf[] = "name: why-fail\nduration: 100ms\nscheduler: rm\ncpus: [0]\n"
				 "tasks:\n  - name: runaway\n    kind: load\n    period: 5ms\n"
				 "    wcet: 1ms\n    load: {exec: 900ms}\n";
	char fdir[600];
	RTF_EQ_INT(run_set("why-fail", yf, NULL, fdir, sizeof(fdir)), 1);
	instance_of(fdir, inst, sizeof(inst));
	RTF_ASSERT(!instance_exists(inst));
}

RTF_TEST(kernel_trace_off_fills_schedstat_columns)
{
	char dir[600];
	RTF_EQ_INT(run_set("why-off", two_rm, "--kernel-trace off", dir, sizeof(dir)), 0);
	char p[800];
	snprintf(p, sizeof(p), "%s/kernel/trace.dat", dir);
	struct stat st;
	RTF_ASSERT(stat(p, &st) != 0);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_load(dir, &rs, &d), 0);
	RTF_ASSERT(rs.sched_cols);
	int64_t waits = 0, pre = 0;
	for (size_t i = 0; i < rs.n; i++) {
		RTF_CMP_INT(rs.rec[i].wait_ns, >=, 0);
		RTF_CMP_INT(rs.rec[i].preemptions, >=, 0);
		RTF_CMP_INT(rs.rec[i].wait_ns, <=, rs.rec[i].end_ns + 1000000000LL);
		waits += rs.rec[i].wait_ns;
		pre += rs.rec[i].preemptions;
	}
	/* lo is preempted by hi in every one of its jobs (see the case above) */
	RTF_CMP_INT(pre, >=, 15);
	RTF_CMP_INT(waits, >, 0);
	rtf_recset_free(&rs);
	char cmd[1024];
	snprintf(cmd, sizeof(cmd), "%s why %s", rtf_test_rtframe(), dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "kernel trace: none");
	RTF_HAS_STR(out, "cannot be attributed");
	RTF_HAS_STR(out, "involuntary switches");
	snprintf(cmd, sizeof(cmd), "%s why %s --json", rtf_test_rtframe(), dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "\"not_attributable\":[\"preempted\",\"blocked\",\"interferers\"]");
	char *s = summary_of(dir);
	RTF_HAS_STR(s, "\"recorded\":false");
	RTF_HAS_STR(s, "\"why_not\":\"--kernel-trace off\"");
	free(s);
	/* bad value: exit 2 naming the option */
	snprintf(cmd, sizeof(cmd), "%s run %s/why-off.yaml --kernel-trace sometimes",
		 rtf_test_rtframe(), rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "--kernel-trace");
}

/* the integer after "KEY": in the summary.json object of task NAME (tasks[] holds
 * "task" first); -1 for null */
static int64_t task_i64(const char *summary, const char *name, const char *key)
{
	char k[128];
	snprintf(k, sizeof(k), "{\"task\":\"%s\"", name);
	const char *q = strstr(summary, k);
	RTF_ASSERT(q);
	snprintf(k, sizeof(k), "\"%s\":", key);
	q = strstr(q, k);
	RTF_ASSERT(q);
	q += strlen(k);
	return strncmp(q, "null", 4) == 0 ? -1 : strtoll(q, NULL, 10);
}

/* Under edf, task a's jobs run 15 ms of CPU on a 5 ms budget: the CBS throttles each
 * of them, and with SCHED_FLAG_DL_OVERRUN the kernel signals an exhaustion when a tick
 * next finds the thread running; a 5 ms budget is longer than the tick (4 ms at
 * HZ=250, 1 ms at 1000), so every run of a after the first is seen by one. Task b
 * stays within its budget. `why` names the misses `budget` from the kernel trace. */
RTF_TEST(edf_budget_overruns_are_counted)
{
	static const char y[] = "name: why-budget\n"
				"duration: 500ms\n"
				"scheduler: edf\n"
				"tasks:\n"
				"  - name: a\n"
				"    kind: load\n"
				"    period: 20ms\n"
				"    wcet: 5ms\n"
				"    load: {exec: 15ms}\n"
				"  - name: b\n"
				"    kind: load\n"
				"    period: 20ms\n"
				"    wcet: 2ms\n"
				"    load: {exec: 200us}\n";
	char dir[600];
	RTF_EQ_INT(run_set("why-budget", y, "", dir, sizeof(dir)), 0);
	char *s = summary_of(dir);
	/* one exhaustion per 20 ms period while a runs (25 in 500 ms), each signalled
	 * once a tick finds a running again: at least one */
	RTF_CMP_INT(task_i64(s, "a", "budget_overruns"), >=, 1);
	RTF_EQ_INT(task_i64(s, "b", "budget_overruns"), 0);
	RTF_CMP_INT(task_i64(s, "a", "misses"), >=, 5);
	const char *kt = strstr(s, "\"kernel_trace\":{");
	RTF_ASSERT(kt);
	const char *rec = strstr(kt, "\"recorded\":");
	RTF_ASSERT(rec);
	bool traced = strncmp(rec + strlen("\"recorded\":"), "true", 4) == 0;
	free(s);
	if (!traced)
		return; /* tracefs unusable here: the counts above are the whole check */
	char cmd[1024];
	snprintf(cmd, sizeof(cmd), "%s why %s --task a --json", rtf_test_rtframe(), dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	const char *mc = strstr(out, "\"miss_causes\":{");
	RTF_ASSERT(mc);
	RTF_HAS_STR(mc, "\"budget\":");
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
