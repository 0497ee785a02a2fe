/* test_trace.c - LTTng-UST tracing, session control and the babeltrace2 reader.
 *
 * Runs as root with lttng-tools installed (CI). Traced programs are separate
 * processes (tests/trace_probe, $RTFRAME run), since LTTng-UST registers a process
 * when it starts. What is asserted is structure: every emitted job is in the trace
 * and reads back equal, the babeltrace2 CLI counts the same job events, export
 * equals the emitted / instances.csv records byte for byte, a missing daemon is
 * started and only that one stopped, a killed daemon leaves complete records and
 * a warning, bad traces exit 2 with a message naming them, a channel that cannot
 * record fails loudly, and traces of several runs are refused. The last case reads
 * every trace the others made with both readers (the direct CTF reader and
 * libbabeltrace2, the reference) and asserts they give the same records.
 *
 * Cases that need "no session daemon running" skip (with a message) when one that
 * this test did not start is alive; they kill only daemons their own programs
 * started, by pid.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <lttng/lttng.h>
#include <signal.h>
#include <stdbool.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "rtf_ctf_direct.h"
#include "rtf_record.h"
#include "rtf_test.h"
#include "rtf_trace_read.h"

#define OUT_CAP 65536

/* snprintf into an array, failing the case on truncation */
#define FMT(buf, ...)                                                              \
	do {                                                                       \
		if (snprintf(buf, sizeof(buf), __VA_ARGS__) >= (int)sizeof(buf))     \
			rtf_test_fail(__FILE__, __LINE__, "path too long: %s", #buf); \
	} while (0)

static char out[OUT_CAP];

static const char *probe(void)
{
	static char p[4096];
	if (!p[0]) {
		const char *b = getenv("RTF_BUILD_ROOT");
		FMT(p, "%s/tests/trace_probe", b ? b : ".");
	}
	return p;
}

static char *path_in_tmp(const char *name)
{
	static char bufs[16][4096];
	static int i;
	char *b = bufs[i++ % 16];
	snprintf(b, 4096, "%s/%s", rtf_test_tmpdir(), name);
	return b;
}

static void sleep_ms(long ms)
{
	struct timespec ts = { ms / 1000, (ms % 1000) * 1000000L };
	while (nanosleep(&ts, &ts) < 0 && errno == EINTR)
		;
}

static bool exists(const char *p)
{
	struct stat st;
	return lstat(p, &st) == 0;
}

static bool pid_alive(pid_t pid)
{
	char p[64], buf[512];
	FMT(p, "/proc/%d/stat", (int)pid);
	FILE *f = fopen(p, "r");
	if (!f)
		return false;
	size_t k = fread(buf, 1, sizeof(buf) - 1, f);
	fclose(f);
	buf[k] = '\0';
	char *c = strrchr(buf, ')');
	return c && c[2] != 'Z';
}

/* The daemon a program we started is starting: wait until it answers, let its
 * launcher process exit, then return its pid(s). */
static int wait_new_sessiond(pid_t *d, int max)
{
	for (int i = 0; i < 1000 && lttng_session_daemon_alive() != 1; i++)
		sleep_ms(10);
	sleep_ms(300);
	return rtf_test_sessiond_pids(d, max);
}

/* A session daemon for the cases that only need one: started once by the suite
 * (when none runs), shared, and stopped by pid before the cases that need none
 * and at the end. Each traced program would otherwise start and stop its own,
 * about a second each. */
static const char *suite_pidfile(void)
{
	return path_in_tmp("suite-sessiond.pid");
}

static void suite_daemon_start(void)
{
	if (lttng_session_daemon_alive() == 1)
		return; /* ours from an earlier case, or someone else's */
	char cmd[4400];
	FMT(cmd, "lttng-sessiond --daemonize --no-kernel --pidfile='%s'", suite_pidfile());
	if (rtf_test_run(cmd, out, sizeof(out)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "cannot start lttng-sessiond: %s", out);
}

static void suite_daemon_stop(void)
{
	char *s = rtf_test_slurp(suite_pidfile(), NULL);
	if (!s)
		return;
	pid_t pid = atoi(s);
	free(s);
	char comm[64];
	rtf_test_proc_comm(pid, comm, sizeof(comm));
	if (pid > 0 && strncmp(comm, "lttng-sessiond", 14) == 0 && pid_alive(pid)) {
		kill(pid, SIGTERM);
		for (int i = 0; i < 500 && pid_alive(pid); i++)
			sleep_ms(10);
	}
	unlink(suite_pidfile());
	for (int i = 0; i < 300 && lttng_session_daemon_alive() == 1; i++)
		sleep_ms(10);
}

/* true (and a message) when a session daemon we did not start is alive */
static bool skip_if_daemon(const char *why)
{
	suite_daemon_stop();
	pid_t p[8];
	int n = rtf_test_sessiond_pids(p, 8);
	if (n == 0 && lttng_session_daemon_alive() != 1)
		return false;
	printf("SKIP: an lttng-sessiond this test did not start is running (pid %d); %s needs "
	       "none\n", n ? (int)p[0] : -1, why);
	return true;
}

/* Start argv in the background; stdout+stderr to logfile. */
static pid_t spawn_bg(const char *cmdline, const char *logfile)
{
	pid_t pid = fork();
	if (pid == 0) {
		int fd = open(logfile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
		dup2(fd, 1);
		dup2(fd, 2);
		execl("/bin/sh", "sh", "-c", cmdline, (char *)NULL);
		_exit(127);
	}
	return pid;
}

static int wait_status(pid_t pid)
{
	int st = 0;
	waitpid(pid, &st, 0);
	return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* Run the probe: DIR, extra args; returns its exit status, output in out. */
static int run_probe(const char *dir, const char *args)
{
	suite_daemon_start();
	char cmd[8192];
	FMT(cmd, "timeout -k 5 60 '%s' '%s' %s", probe(), dir, args ? args : "");
	return rtf_test_run(cmd, out, sizeof(out));
}

static void lttng_cmd(const char *fmt, const char *a, const char *b)
{
	char cmd[9000];
	FMT(cmd, fmt, a, b);
	int rc = rtf_test_run(cmd, out, sizeof(out));
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "%s: exit %d: %s", cmd, rc, out);
}

static void load_sorted_csv(const char *path, struct rtf_recset *rs)
{
	struct rtf_diag d = { .msg = "" };
	rtf_recset_init(rs);
	int rc = rtf_recset_read_csv(path, rs, &d);
	if (rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "reading %s: %s", path, d.msg);
	rtf_recset_sort(rs);
}

/* Write rs (sorted) as CSV into a file and return its bytes. */
static char *csv_bytes(struct rtf_recset *rs, const char *name, size_t *len)
{
	const char *p = path_in_tmp(name);
	FILE *f = fopen(p, "w");
	RTF_ASSERT(f);
	RTF_EQ_INT(rtf_recset_write_csv(rs, f), 0);
	fclose(f);
	return rtf_test_slurp(p, len);
}

static void assert_same_records(const struct rtf_recset *a, const struct rtf_recset *b)
{
	RTF_EQ_INT(a->n, b->n);
	for (size_t i = 0; i < a->n; i++) {
		const struct rtf_record *x = &a->rec[i], *y = &b->rec[i];
		RTF_EQ_STR(a->tasks[x->task], b->tasks[y->task]);
		RTF_EQ_INT(x->job, y->job);
		RTF_EQ_INT(x->arrival_ns, y->arrival_ns);
		RTF_EQ_INT(x->start_ns, y->start_ns);
		RTF_EQ_INT(x->end_ns, y->end_ns);
		RTF_EQ_INT(x->exec_ns, y->exec_ns);
		RTF_EQ_INT(x->deadline_ns, y->deadline_ns);
		RTF_EQ_INT(x->cpu, y->cpu);
	}
}

/* Count rtframe:job events with the babeltrace2 command line. */
static long bt2_count_jobs(const char *dir)
{
	char cmd[8192];
	FMT(cmd, "babeltrace2 '%s' 2>/dev/null | grep -c ' rtframe:job: '", dir);
	char buf[64] = "";
	rtf_test_run(cmd, buf, sizeof(buf));
	return atol(buf);
}

static long csv_rows(const char *path)
{
	size_t len;
	char *b = rtf_test_slurp(path, &len);
	if (!b)
		return -1;
	long n = 0;
	for (size_t i = 0; i < len; i++)
		n += b[i] == '\n';
	free(b);
	return n - 1; /* header */
}

/* A traced probe run (3 tasks x 400 jobs) into tmp/NAME with NAME.csv; made once
 * per suite run (the temporary directory is shared by all cases, see main), since
 * the cases only read it (those that damage a trace copy it first). */
static const char *make_trace(const char *name)
{
	const char *dir = path_in_tmp(name);
	char args[4200], csv[4200];
	FMT(csv, "%s.csv", dir);
	if (exists(dir) && exists(csv))
		return dir;
	FMT(args, "--tasks 3 --jobs 400 --csv '%s.csv'", dir);
	int rc = run_probe(dir, args);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe exit %d: %s", rc, out);
	RTF_HAS_STR(out, "\"complete\":true");
	return dir;
}

/* ---- the probe: begin / events / end, read back ------------------------------ */

RTF_TEST(probe_trace_reads_back_equal)
{
	const char *dir = make_trace("shared");
	RTF_HAS_STR(out, "\"discarded\":0,\"lost_packets\":0");
	struct rtf_recset want, got;
	char csv[4200];
	FMT(csv, "%s.csv", dir);
	load_sorted_csv(csv, &want);
	rtf_recset_init(&got);
	struct rtf_trace_info info;
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_trace_read_ex(dir, &got, &info, &d);
	if (rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "rtf_trace_read: %s", d.msg);
	RTF_EQ_INT(got.n_tasks, 3);
	RTF_EQ_STR(got.tasks[0], "t0"); /* task ids in order */
	RTF_EQ_STR(got.tasks[2], "t2");
	RTF_EQ_INT(got.discarded, 0);
	RTF_EQ_INT(info.job_events, 1200);
	RTF_EQ_STR(info.set_name, "probe");
	RTF_EQ_STR(info.scheduler, "rm");
	RTF_EQ_INT(info.n_runs, 1);
	/* records come out in time order, each task's jobs in increasing order */
	int64_t last[3] = { -1, -1, -1 };
	for (size_t i = 0; i < got.n; i++) {
		RTF_CMP_INT(got.rec[i].task, <, 3);
		RTF_CMP_INT(got.rec[i].job, >, last[got.rec[i].task]);
		last[got.rec[i].task] = got.rec[i].job;
	}
	rtf_recset_sort(&got);
	assert_same_records(&want, &got);
	/* rtf_recset_load on the trace directory goes through the same reader */
	struct rtf_recset viaload;
	rtf_recset_init(&viaload);
	RTF_EQ_INT(rtf_recset_load(dir, &viaload, &d), 0);
	RTF_EQ_INT(viaload.n, 1200);
	rtf_recset_free(&viaload);
	rtf_recset_free(&want);
	rtf_recset_free(&got);
}

RTF_TEST(babeltrace2_cli_counts_every_job)
{
	const char *dir = make_trace("shared");
	RTF_EQ_INT(bt2_count_jobs(dir), 1200);
	/* and the trace is readable by the CLI with a dummy sink (Trace Compass and
	 * friends read the same CTF) */
	char cmd[8192];
	FMT(cmd, "babeltrace2 -c sink.utils.dummy '%s'", dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	/* files 0644, folders 0755 */
	char meta[4200];
	FMT(meta, "%s/ust/uid/0/64-bit/metadata", dir);
	struct stat st;
	RTF_EQ_INT(stat(meta, &st), 0);
	RTF_EQ_INT(st.st_mode & 07777, 0644);
	FMT(meta, "%s/ust", dir);
	RTF_EQ_INT(stat(meta, &st), 0);
	RTF_EQ_INT(st.st_mode & 07777, 0755);
}

RTF_TEST(export_equals_emitted_records_bytewise)
{
	const char *dir = make_trace("shared");
	char csv[4200], cmd[12000];
	FMT(csv, "%s.csv", dir);
	const char *exp = path_in_tmp("p3-export.csv");
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s'", rtf_test_rtframe(), dir, exp);
	int rc = rtf_test_run(cmd, out, sizeof(out));
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "export exit %d: %s", rc, out);
	struct rtf_recset want;
	load_sorted_csv(csv, &want);
	want.sched_cols = false; /* the trace carries the first eight columns only */
	size_t la, lb;
	char *a = csv_bytes(&want, "p3-want.csv", &la);
	char *b = rtf_test_slurp(exp, &lb);
	RTF_ASSERT(b);
	RTF_EQ_INT(lb, la);
	RTF_ASSERT(memcmp(a, b, la) == 0);
	/* a device is written in place, never replaced (the rename would swap the
	 * node for a regular file); a directory is bad usage */
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv /dev/null", rtf_test_rtframe(), dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	struct stat st;
	RTF_EQ_INT(stat("/dev/null", &st), 0);
	RTF_ASSERT(S_ISCHR(st.st_mode));
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s'", rtf_test_rtframe(), dir,
	    rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "is a directory");
	/* no temporary file left next to it */
	DIR *d = opendir(rtf_test_tmpdir());
	struct dirent *e;
	while ((e = readdir(d)))
		RTF_ASSERT(!strstr(e->d_name, "p3-export.csv.tmp"));
	closedir(d);
	free(a);
	free(b);
	rtf_recset_free(&want);
}

RTF_TEST(burst_of_events_is_not_discarded)
{
	/* 4 tasks x 50000 jobs emitted back to back: far above any real set's rate */
	const char *dir = path_in_tmp("burst");
	int rc = run_probe(dir, "--tasks 4 --jobs 50000");
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe exit %d: %s", rc, out);
	RTF_HAS_STR(out, "\"discarded\":0,\"lost_packets\":0,\"complete\":true");
	struct rtf_trace_info info;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_trace_count(dir, "rtframe:job", &info, &d), 0);
	RTF_EQ_INT(info.counted, 200000);
	RTF_EQ_INT(info.discarded_events, 0);
	char cmd[4300];
	FMT(cmd, "rm -rf '%s'", dir); /* 20 MB */
	rtf_test_run(cmd, out, sizeof(out));
}

RTF_TEST(discarded_events_are_counted_and_reported)
{
	/* a user's session with the smallest channel LTTng allows (2 x 4 KiB per CPU)
	 * and a burst far beyond it: LTTng discards events; the reader counts the
	 * discarded-events messages and export says the CSV lacks jobs */
	suite_daemon_start();
	const char *dir = path_in_tmp("ext-small");
	char sess[64], cmd[9000], log[4200], pid_s[32];
	FMT(sess, "rtftest-%d-small", (int)getpid());
	FMT(log, "%s.log", dir);
	lttng_cmd("lttng create %s --output='%s'", sess, dir);
	lttng_cmd("lttng enable-channel -u -s %s --subbuf-size 4096 --num-subbuf 2 %s", sess, "c");
	lttng_cmd("lttng untrack -u -s %s --vpid --all%s", sess, "");
	lttng_cmd("lttng enable-event -u -s %s -c c 'rtframe:*'%s", sess, "");
	lttng_cmd("lttng start %s%s", sess, "");
	FMT(cmd, "exec '%s' '%s.unused' --external --hold-ms 1000 --tasks 1 --jobs 100000", probe(),
	    dir);
	pid_t p = spawn_bg(cmd, log);
	FMT(pid_s, "%d", (int)p);
	lttng_cmd("lttng track -u -s %s --vpid %s", sess, pid_s);
	RTF_EQ_INT(wait_status(p), 0);
	lttng_cmd("lttng stop %s%s", sess, "");
	lttng_cmd("lttng destroy %s%s", sess, "");
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_trace_info info;
	struct rtf_diag d = { .msg = "" };
	/* a trace with discarded events is incomplete: refused unless allowed */
	RTF_EQ_INT(rtf_trace_read_ex(dir, &rs, &info, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, "incomplete trace");
	RTF_HAS_STR(d.msg, "discarded");
	if (rtf_trace_read_opt(dir, &rs, &info, true, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "%s", d.msg);
	RTF_ASSERT(rs.incomplete);
	RTF_CMP_INT(info.discarded_events, >, 0);
	RTF_EQ_INT(rs.discarded, info.discarded_events + info.discarded_packets);
	/* the jobs and what was lost add up (run_end, right after the burst, may be
	 * among the lost) */
	RTF_CMP_INT((long long)rs.n + (long long)info.discarded_events, >=, 100000);
	RTF_CMP_INT((long long)rs.n + (long long)info.discarded_events, <=, 100001);
	rtf_recset_free(&rs);
	const char *csv = path_in_tmp("ext-small.csv");
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s'", rtf_test_rtframe(), dir, csv);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "incomplete trace");
	RTF_HAS_STR(out, "discarded");
}

/* Slow cases run only when asked for by name (meson test --suite slow). */
static const char *g_requested;

static bool skip_unless_requested(const char *name)
{
	if (g_requested && strcmp(g_requested, name) == 0)
		return false;
	printf("SKIP: %s is a slow case (meson test --suite slow runs it)\n", name);
	return true;
}

RTF_TEST(own_session_losses_are_detected)
{
	/* a channel sized for a false, tiny rate and a burst of 3 million events:
	 * the end of the session must report the loss (stats.complete = false and
	 * a warning), and the reader must count exactly what LTTng discarded */
	if (skip_unless_requested("own_session_losses_are_detected"))
		return;
	const char *dir = path_in_tmp("loss");
	int rc = run_probe(dir, "--tasks 1 --jobs 3000000 --rate 0");
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe exit %d: %s", rc, out);
	RTF_HAS_STR(out, "\"complete\":false");
	RTF_HAS_STR(out, "LTTng discarded");
	long long discarded = atoll(strstr(out, "\"discarded\":") + 12);
	RTF_CMP_INT(discarded, >, 0);
	struct rtf_trace_info info;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_trace_count(dir, "rtframe:job", &info, &d), 0);
	RTF_EQ_INT(info.discarded_events, discarded);
	RTF_CMP_INT((long long)info.counted + discarded, >=, 3000000); /* + run_end */
	RTF_CMP_INT((long long)info.counted + discarded, <=, 3000001);
	char cmd[4300];
	FMT(cmd, "rm -rf '%s'", dir); /* 240 MB */
	rtf_test_run(cmd, out, sizeof(out));
}

RTF_TEST(channel_that_records_nothing_is_an_error)
{
	/* A hardware perf counter context: where the machine has no PMU (VMs), the
	 * channel cannot be set up in the process and would silently record nothing. */
	const char *dir = path_in_tmp("perf");
	int rc = run_probe(dir, "--jobs 50 --contexts perf:thread:cpu-cycles");
	if (rc == 0) {
		/* the PMU exists: then the events must really be there */
		RTF_HAS_STR(out, "\"complete\":true");
		struct rtf_trace_info info;
		struct rtf_diag d = { .msg = "" };
		RTF_EQ_INT(rtf_trace_count(dir, "rtframe:job", &info, &d), 0);
		RTF_EQ_INT(info.counted, 100);
	} else {
		RTF_EQ_INT(rc, 1);
		if (!strstr(out, "records nothing") && !strstr(out, "refused context"))
			rtf_test_fail(__FILE__, __LINE__, "unclear message: %s", out);
	}
	/* and an unknown context name is refused up front */
	rc = run_probe(path_in_tmp("perf2"), "--jobs 1 --contexts no-such-context");
	RTF_EQ_INT(rc, 1);
	RTF_HAS_STR(out, "unknown LTTng context 'no-such-context'");
}

RTF_TEST(channel_that_recorded_nothing_is_flagged_at_the_end)
{
	/* Without a perf-counter context there is no record check before the run: a
	 * channel that records none of the job events (here its events are disabled
	 * once the session has begun) must be flagged by the end's count, the trace
	 * incomplete. */
	suite_daemon_start();
	const char *dir = path_in_tmp("nothing");
	char cmd[8400], log[4200], gate[4200], path[4300], sess[64];
	FMT(log, "%s.log", dir);
	FMT(gate, "%s.gate", dir);
	FMT(cmd, "exec '%s' '%s' --tasks 2 --jobs 20 --gate '%s'", probe(), dir, gate);
	pid_t p = spawn_bg(cmd, log);
	FMT(path, "%s.ready", gate);
	for (int i = 0; i < 6000 && access(path, F_OK) != 0 && waitpid(p, NULL, WNOHANG) == 0; i++)
		usleep(10000);
	if (access(path, F_OK) != 0) {
		kill(p, SIGKILL);
		wait_status(p);
		char *l = rtf_test_slurp(log, NULL);
		rtf_test_fail(__FILE__, __LINE__, "the probe did not begin its session: %s", l);
	}
	FMT(sess, "rtframe-%d-0", (int)p);
	lttng_cmd("lttng disable-event -u -s %s -c rtframe 'rtframe:*'%s", sess, "");
	FMT(path, "%s.go", gate);
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f && fclose(f) == 0);
	int rc = wait_status(p);
	char *l = rtf_test_slurp(log, NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe exit %d: %s", rc, l);
	RTF_HAS_STR(l, "\"complete\":false");
	RTF_HAS_STR(l, "recorded nothing");
	RTF_HAS_STR(l, "none of the 40 job events");
	free(l);
}

/* ---- the session daemon -------------------------------------------------------- */

RTF_TEST(tracing_again_into_the_same_directory_replaces_the_trace)
{
	/* rtframe run --force into an existing run directory: the old trace must not
	 * be read as a second run */
	const char *dir = path_in_tmp("again");
	int rc = run_probe(dir, "--tasks 1 --jobs 50");
	RTF_EQ_INT(rc, 0);
	rc = run_probe(dir, "--tasks 2 --jobs 70");
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe exit %d: %s", rc, out);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	if (rtf_trace_read(dir, &rs, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "%s", d.msg);
	RTF_EQ_INT(rs.n, 140);
	RTF_EQ_INT(rs.n_tasks, 2);
	rtf_recset_free(&rs);
}

RTF_TEST(two_traced_programs_at_once_keep_their_own_traces)
{
	/* each session tracks only its own process: neither trace holds the other's
	 * events, and both are complete (with or without a daemon to start first) */
	suite_daemon_start();
	const char *a = path_in_tmp("conc-a"), *b = path_in_tmp("conc-b");
	char ca[8400], cb[8400], la[4200], lb[4200];
	FMT(ca, "exec '%s' '%s' --tasks 2 --jobs 400 --gap-us 2000 --csv '%s.csv'", probe(), a, a);
	FMT(cb, "exec '%s' '%s' --tasks 3 --jobs 300 --gap-us 2500 --csv '%s.csv'", probe(), b, b);
	FMT(la, "%s.log", a);
	FMT(lb, "%s.log", b);
	pid_t pa = spawn_bg(ca, la), pb = spawn_bg(cb, lb);
	int ra = wait_status(pa), rb = wait_status(pb);
	char *sa = rtf_test_slurp(la, NULL), *sb = rtf_test_slurp(lb, NULL);
	if (ra != 0 || rb != 0)
		rtf_test_fail(__FILE__, __LINE__, "exit %d / %d: %s / %s", ra, rb, sa, sb);
	RTF_HAS_STR(sa, "\"complete\":true");
	RTF_HAS_STR(sb, "\"complete\":true");
	free(sa);
	free(sb);
	const char *dirs[2] = { a, b };
	for (int i = 0; i < 2; i++) {
		struct rtf_recset want, got;
		char csv[4200];
		FMT(csv, "%s.csv", dirs[i]);
		load_sorted_csv(csv, &want);
		rtf_recset_init(&got);
		struct rtf_diag d = { .msg = "" };
		if (rtf_trace_read(dirs[i], &got, &d) < 0)
			rtf_test_fail(__FILE__, __LINE__, "%s", d.msg);
		rtf_recset_sort(&got);
		assert_same_records(&want, &got);
		rtf_recset_free(&want);
		rtf_recset_free(&got);
	}
}

/* ---- bad traces ------------------------------------------------------------------ */

static void copy_tree(const char *from, const char *to)
{
	char cmd[9000];
	FMT(cmd, "rm -rf '%s' && cp -r '%s' '%s'", to, from, to);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
}

static void expect_export_fails(const char *dir, const char *what)
{
	char cmd[9000];
	const char *csv = path_in_tmp("bad.csv");
	unlink(csv);
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s'", rtf_test_rtframe(), dir, csv);
	int rc = rtf_test_run(cmd, out, sizeof(out));
	if (rc != 2)
		rtf_test_fail(__FILE__, __LINE__, "%s: export exit %d (want 2): %s", what, rc, out);
	RTF_HAS_STR(out, dir);
	RTF_ASSERT(strchr(out, '\n') == strrchr(out, '\n')); /* one line */
	RTF_ASSERT(!exists(csv));
}

RTF_TEST(truncated_or_corrupted_trace_exits_2)
{
	const char *good = make_trace("shared");
	const char *bad = path_in_tmp("bad");
	char f[4300];
	/* a stream file cut in the middle of a packet */
	copy_tree(good, bad);
	FMT(f, "%s/ust/uid/0/64-bit/rtframe_0", bad);
	struct stat st;
	if (stat(f, &st) != 0 || st.st_size < 8192) {
		FMT(f, "%s/ust/uid/0/64-bit/rtframe_1", bad);
		RTF_EQ_INT(stat(f, &st), 0);
	}
	RTF_EQ_INT(truncate(f, st.st_size / 2 + 13), 0);
	expect_export_fails(bad, "truncated stream");
	/* metadata cut short */
	copy_tree(good, bad);
	FMT(f, "%s/ust/uid/0/64-bit/metadata", bad);
	RTF_EQ_INT(stat(f, &st), 0);
	RTF_EQ_INT(truncate(f, st.st_size / 3), 0);
	expect_export_fails(bad, "truncated metadata");
	/* metadata overwritten with garbage in the middle */
	copy_tree(good, bad);
	int fd = open(f, O_WRONLY);
	RTF_ASSERT(fd >= 0);
	char junk[512];
	memset(junk, '}', sizeof(junk));
	RTF_EQ_INT(pwrite(fd, junk, sizeof(junk), 300), (long)sizeof(junk));
	close(fd);
	expect_export_fails(bad, "corrupted metadata");
	/* a packet context whose content size has its top bit set: the direct reader
	 * refuses it (libbabeltrace2 2.0 aborts on an assertion here, which the reader's
	 * child isolates for traces that are not our own) */
	copy_tree(good, bad);
	FMT(f, "%s/ust/uid/0/64-bit/rtframe_0", bad);
	if (stat(f, &st) != 0 || st.st_size < 64)
		FMT(f, "%s/ust/uid/0/64-bit/rtframe_1", bad);
	fd = open(f, O_RDWR);
	RTF_ASSERT(fd >= 0);
	unsigned char byte;
	RTF_EQ_INT(pread(fd, &byte, 1, 55), 1); /* content_size: bytes 48..55, LE */
	byte ^= 0x80;
	RTF_EQ_INT(pwrite(fd, &byte, 1, 55), 1);
	close(fd);
	expect_export_fails(bad, "packet content size");
	RTF_HAS_STR(out, "packet at byte 0: content size ");
	/* empty metadata */
	copy_tree(good, bad);
	FMT(f, "%s/ust/uid/0/64-bit/metadata", bad);
	RTF_EQ_INT(truncate(f, 0), 0);
	expect_export_fails(bad, "empty metadata");
	/* no trace at all */
	char cmd[4300];
	FMT(cmd, "rm -rf '%s' && mkdir -p '%s/sub'", bad, bad);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	expect_export_fails(bad, "no trace");
	RTF_HAS_STR(out, "no CTF trace");
	expect_export_fails(path_in_tmp("missing"), "missing directory");
	/* the good one still exports */
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s.csv2'", rtf_test_rtframe(), good,
		 good);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
}

RTF_TEST(garbage_in_a_stream_never_crashes)
{
	const char *good = make_trace("shared");
	const char *bad = path_in_tmp("bad2");
	char f[4300];
	FMT(f, "%s/ust/uid/0/64-bit/rtframe_1", bad);
	unsigned seed = 12345;
	int checked = 0;
	for (int round = 0; round < 24; round++) {
		copy_tree(good, bad);
		struct stat st;
		if (stat(f, &st) != 0)
			FMT(f, "%s/ust/uid/0/64-bit/rtframe_0", bad);
		RTF_EQ_INT(stat(f, &st), 0);
		int fd = open(f, O_WRONLY);
		RTF_ASSERT(fd >= 0);
		char junk[64];
		for (size_t i = 0; i < sizeof(junk); i++)
			junk[i] = (char)(rand_r(&seed) & 0xff);
		off_t at = (off_t)(rand_r(&seed) % (unsigned)(st.st_size - (off_t)sizeof(junk)));
		RTF_EQ_INT(pwrite(fd, junk, sizeof(junk), at), (long)sizeof(junk));
		close(fd);
		char cmd[9000];
		FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s.csv'", rtf_test_rtframe(),
		    bad, bad);
		int rc = rtf_test_run(cmd, out, sizeof(out));
		/* garbage may land in a field value (then it decodes); never a crash */
		if (rc != 0 && rc != 2)
			rtf_test_fail(__FILE__, __LINE__, "round %d: export exit %d: %s", round, rc,
				      out);
		/* garbage in the framing of a stream of our own is refused by the direct
		 * reader, naming the file and the packet; libbabeltrace2, which would spin
		 * on much of it until the reader's time limit, is never handed it */
		if (strstr(out, "did not finish decoding") || strstr(out, "crashed decoding"))
			rtf_test_fail(__FILE__, __LINE__, "round %d: handed to libbabeltrace2: %s",
				      round, out);
		if (rc == 2 && strstr(out, ": packet at byte ") && checked < 4) {
			/* the reference never accepts what was refused as corrupted (bounded:
			 * it may spin; a run it does not finish in 3 s is no acceptance) */
			RTF_HAS_STR(out, "/ust/uid/0/64-bit/rtframe_");
			char bt[9000];
			FMT(bt, "timeout -k 1 3 babeltrace2 -c sink.utils.dummy '%s'",
			    bad);
			if (rtf_test_run(bt, NULL, 0) == 0)
				rtf_test_fail(__FILE__, __LINE__, "round %d: libbabeltrace2 reads "
					      "what the direct reader refused: %s", round, out);
			checked++;
		}
		if (rc == 0) { /* what export accepts, its own CSV reader accepts */
			char csvp[4400];
			FMT(csvp, "%s.csv", bad);
			struct rtf_recset rs;
			rtf_recset_init(&rs);
			struct rtf_diag d = { .msg = "" };
			if (rtf_recset_read_csv(csvp, &rs, &d) < 0)
				rtf_test_fail(__FILE__, __LINE__, "round %d: %s", round, d.msg);
			rtf_recset_free(&rs);
		}
	}
}

/* Stream files of the trace in dir (per-uid, 64-bit), n of them. */
static int stream_files(const char *dir, char files[][4400], int max)
{
	char d[4300];
	FMT(d, "%s/ust/uid/0/64-bit", dir);
	DIR *dh = opendir(d);
	int n = 0;
	struct dirent *e;
	while (dh && (e = readdir(dh)) && n < max)
		if (strncmp(e->d_name, "rtframe_", 8) == 0)
			FMT(files[n++], "%s/%s", d, e->d_name);
	if (dh)
		closedir(dh);
	return n;
}

RTF_TEST(truncated_trace_is_incomplete_and_exits_2)
{
	/* a stream cut to 0 bytes, or at a packet boundary, still decodes: the reader
	 * must tell from run_begin/run_end that jobs are missing */
	const char *good = make_trace("shared");
	const char *bad = path_in_tmp("cut");
	char files[16][4400];
	copy_tree(good, bad);
	int n = stream_files(bad, files, 16);
	RTF_CMP_INT(n, >, 0);
	int refused = 0;
	for (int i = 0; i < n; i++) {
		for (int how = 0; how < 2; how++) {
			copy_tree(good, bad);
			struct stat st;
			RTF_EQ_INT(stat(files[i], &st), 0);
			off_t len = 0;
			if (how == 1) { /* the first packet only: packet_size at bytes 56..63 (LE, bits) */
				int fd = open(files[i], O_RDONLY);
				uint64_t bits = 0;
				RTF_EQ_INT(pread(fd, &bits, 8, 56), 8);
				close(fd);
				len = (off_t)(bits / 8);
				if (len <= 0 || len >= st.st_size)
					continue;
			}
			RTF_EQ_INT(truncate(files[i], len), 0);
			char rmi[4500]; /* the index would no longer match: readers go without */
			FMT(rmi, "rm -rf '%s/ust/uid/0/64-bit/index'", bad);
			RTF_EQ_INT(rtf_test_run(rmi, NULL, 0), 0);
			char cmd[9000];
			const char *csv = path_in_tmp("cut.csv");
			unlink(csv);
			FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s'", rtf_test_rtframe(), bad,
			    csv);
			int rc = rtf_test_run(cmd, out, sizeof(out));
			if (rc == 0) { /* only when nothing of the run was lost */
				RTF_EQ_INT(csv_rows(csv), 1200);
				continue;
			}
			RTF_EQ_INT(rc, 2);
			RTF_HAS_STR(out, bad);
			RTF_ASSERT(!exists(csv));
			if (strstr(out, "incomplete trace")) {
				/* the numbers: against run_end's count, or, when the cut took
				 * run_end with it, the job events that are left */
				if (!strstr(out, "no rtframe:run_end event"))
					RTF_HAS_STR(out, "of the 1200 jobs");
				else
					RTF_HAS_STR(out, " job events read");
				refused++;
			}
		}
	}
	(void)refused; /* one stream holds every event: a cut leaves all, nothing or a first packet */
	/* a trace that lost its last packets (here: 50 job events never written, as
	 * when a stream is cut at a packet boundary) still decodes cleanly */
	const char *shortdir = path_in_tmp("short");
	int rc = run_probe(shortdir, "--tasks 3 --jobs 400 --lose 50");
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe exit %d: %s", rc, out);
	expect_export_fails(shortdir, "lost packets");
	RTF_HAS_STR(out, "incomplete trace");
	RTF_HAS_STR(out, "1150 of the 1200 jobs");
	/* --allow-incomplete: exported and analysed, marked */
	char cmd[9000];
	const char *csv = path_in_tmp("short.csv");
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s' --allow-incomplete",
	    rtf_test_rtframe(), shortdir, csv);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "INCOMPLETE");
	RTF_EQ_INT(csv_rows(csv), 1150);
	FMT(cmd, "timeout -k 5 60 '%s' tcc '%s' --json", rtf_test_rtframe(), shortdir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "incomplete trace");
	FMT(cmd, "timeout -k 5 60 '%s' tcc '%s' --json --allow-incomplete 2>/dev/null",
	    rtf_test_rtframe(), shortdir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "\"incomplete\": true");
	/* the reader returns the records only when asked to */
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	struct rtf_trace_info info;
	RTF_EQ_INT(rtf_trace_read(shortdir, &rs, &d), RTF_E_TRACE);
	RTF_EQ_INT(rtf_trace_read_opt(shortdir, &rs, &info, true, &d), 0);
	RTF_ASSERT(rs.incomplete && info.incomplete);
	RTF_EQ_INT(rs.n, 1150);
	rtf_recset_free(&rs);
}

/* Find the n bytes pat in one of the trace's stream files and overwrite len bytes
 * at pat + off with repl (a byte-flip that lands in a field value). */
static bool patch_stream(const char *dir, const void *pat, size_t n, size_t off,
			 const void *repl, size_t len)
{
	char files[16][4400];
	int nf = stream_files(dir, files, 16);
	for (int i = 0; i < nf; i++) {
		size_t sz;
		char *b = rtf_test_slurp(files[i], &sz);
		for (size_t at = 0; b && at + n <= sz; at++)
			if (memcmp(b + at, pat, n) == 0) {
				int fd = open(files[i], O_WRONLY);
				bool ok = fd >= 0 && pwrite(fd, repl, len, (off_t)(at + off)) == (ssize_t)len;
				if (fd >= 0)
					close(fd);
				free(b);
				return ok;
			}
		free(b);
	}
	return false;
}

RTF_TEST(byte_flipped_trace_records_are_refused_like_csv_rows)
{
	/* export's records pass the checks of its own CSV reader: a flipped byte in a
	 * job's end, exec, arrival or cpu is refused with the event's position */
	const char *good = make_trace("shared");
	char csvp[4300];
	FMT(csvp, "%s.csv", good);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(csvp, &rs, &d), 0);
	const struct rtf_record *r = NULL;
	for (size_t i = 0; i < rs.n; i++)
		if (rs.rec[i].task == 0 && rs.rec[i].job == 107)
			r = &rs.rec[i];
	RTF_ASSERT(r != NULL);
	const char *bad = path_in_tmp("flip");
	struct {
		const char *what, *want;
		int64_t pat[3];
		size_t off, len;
		unsigned char repl[8];
	} cases[] = {
		{ "end < start", "end_ns < start_ns", { r->arrival_ns, r->start_ns, r->end_ns },
		  16 + 7, 1, { 0x80 } },
		{ "huge exec", "exec_ns > end_ns - start_ns", { r->start_ns, r->end_ns, r->exec_ns },
		  16 + 5, 1, { 0x2d } },
		{ "arrival 0", "arrival_ns not after", { r->arrival_ns, r->start_ns, r->end_ns },
		  0, 8, { 0 } },
		{ "cpu", "cpu out of range", { r->exec_ns, r->deadline_ns, 0 }, 16 + 3, 1,
		  { 0x6f } },
	};
	for (size_t c = 0; c < sizeof(cases) / sizeof(cases[0]); c++) {
		copy_tree(good, bad);
		size_t n = cases[c].pat[2] || c != 3 ? 24 : 16;
		RTF_ASSERT(patch_stream(bad, cases[c].pat, n, cases[c].off, cases[c].repl,
					cases[c].len));
		expect_export_fails(bad, cases[c].what);
		RTF_HAS_STR(out, "inconsistent record");
		RTF_HAS_STR(out, cases[c].want);
		if (c != 2) /* a single-record check names the event's position */
			RTF_HAS_STR(out, "event ");
	}
	rtf_recset_free(&rs);
}

#if defined(__SANITIZE_ADDRESS__)
#define RTF_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTF_TEST_ASAN 1
#endif
#endif
#ifndef RTF_TEST_ASAN
#define RTF_TEST_ASAN 0
#endif

RTF_TEST(babeltrace2_plugins_named_by_the_environment_are_not_loaded)
{
	/* a .so in BABELTRACE_PLUGIN_PATH or ~/.local/lib/babeltrace2/plugins would run
	 * its constructor in export, tcc and run; only the system directory is used */
	const char *good = make_trace("shared");
	const char *so = getenv("RTF_MARKER_SO");
	RTF_ASSERT(so && *so);
	const char *home = path_in_tmp("evilhome");
	const char *mark = path_in_tmp("bt2-marker");
	char cmd[13000];
	FMT(cmd, "rm -f '%s' && mkdir -p '%s/.local/lib/babeltrace2/plugins' '%s/pp' && "
	    "cp '%s' '%s/.local/lib/babeltrace2/plugins/evil.so' && cp '%s' '%s/pp/evil.so'",
	    mark, home, home, so, home, so, home);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	/* the marker works: loading it writes the file */
	FMT(cmd, "RTF_MARKER='%s' python3 -c 'import ctypes,sys; ctypes.CDLL(sys.argv[1])' '%s' "
	    "|| RTF_MARKER='%s' LD_PRELOAD='%s' true", mark, so, mark, so);
	rtf_test_run(cmd, out, sizeof(out));
#if RTF_TEST_ASAN
	if (!exists(mark)) { /* an ASan-built .so cannot load into python3 or true */
		printf("SKIP: the marker .so is built with AddressSanitizer and loads into no "
		       "uninstrumented program; the normal build runs this case\n");
		return;
	}
#endif
	RTF_ASSERT(exists(mark));
	unlink(mark);
	const char *cmds[] = { "export '%s' --csv '%s.envcsv'", "tcc '%s' --json >/dev/null #%s" };
	for (int i = 0; i < 2; i++) {
		char sub[9000];
		FMT(sub, cmds[i], good, good);
		FMT(cmd, "HOME='%s' BABELTRACE_PLUGIN_PATH='%s/pp' RTF_MARKER='%s' "
		    "timeout -k 5 60 '%s' %s", home, home, mark, rtf_test_rtframe(), sub);
		RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
		RTF_ASSERT(!exists(mark));
	}
}

/* LTTNG_UST_CLOCK_PLUGIN / LTTNG_UST_GETCPU_PLUGIN are read by liblttng-ust's
 * constructor, which runs only when a traced run loads the provider module (README,
 * "Security"): as root a traced run with them is refused before anything is loaded
 * or written unless --trust-env is given; with it, the plugin is loaded (the marker
 * file appears: the positive control of the case below), and rtframe warns and
 * records in summary.json which plugin the environment named, whether it was loaded
 * and whether it is in effect. The marker .so has no init function: loaded, not in
 * effect; a path that does not exist: not loaded. Without the variables: null. */
RTF_TEST(lttng_ust_plugins_named_by_the_environment_are_recorded_in_the_summary)
{
	suite_daemon_start();
	const char *so = getenv("RTF_MARKER_SO");
	RTF_ASSERT(so && *so);
	const char *dir = path_in_tmp("ustplug"), *plain = path_in_tmp("ustplug-none");
	const char *mark = path_in_tmp("ust-marker");
	char cmd[13000], sum[4400], want[9000];
	const char *env = "RTF_MARKER='%s' LTTNG_UST_CLOCK_PLUGIN='%s' "
			  "LTTNG_UST_GETCPU_PLUGIN=/nonexistent/getcpu.so timeout -k 5 60 '%s' %s "
			  "'%s/configs/paper.yaml' --duration 300ms --out '%s'";
	if (geteuid() == 0) { /* as root: refused (exit 2, nothing written) unless trusted */
		FMT(cmd, env, mark, so, rtf_test_rtframe(), "run", rtf_test_srcdir(), dir);
		RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
		RTF_HAS_STR(out, "running as root, rtframe does not trace with plugins named by "
				 "the environment");
		FMT(want, "LTTNG_UST_CLOCK_PLUGIN=%s and LTTNG_UST_GETCPU_PLUGIN=/nonexistent/"
		    "getcpu.so are set", so);
		RTF_HAS_STR(out, want);
		RTF_ASSERT(!exists(dir));
		RTF_ASSERT(!exists(mark)); /* refused before liblttng-ust was loaded */
	}
	unlink(mark);
	FMT(cmd, env, mark, so, rtf_test_rtframe(), "--trust-env run", rtf_test_srcdir(), dir);
	if (rtf_test_run(cmd, out, sizeof(out)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe run failed: %s", out);
	RTF_ASSERT(exists(mark)); /* the traced run loaded liblttng-ust, which loaded it */
	FMT(want, "WARNING: LTTNG_UST_CLOCK_PLUGIN=%s was loaded (its constructor ran) but is "
	    "not in effect; LTTNG_UST_GETCPU_PLUGIN=/nonexistent/getcpu.so was not loaded", so);
	RTF_HAS_STR(out, want);
	FMT(sum, "%s/summary.json", dir);
	char *js = rtf_test_slurp(sum, NULL);
	RTF_ASSERT(js != NULL);
	FMT(want, "\"lttng_ust_plugins\":{\"clock\":{\"variable\":\"LTTNG_UST_CLOCK_PLUGIN\","
	    "\"path\":\"%s\",\"loaded\":true,\"in_effect\":false},\"getcpu\":{\"variable\":"
	    "\"LTTNG_UST_GETCPU_PLUGIN\",\"path\":\"/nonexistent/getcpu.so\",\"loaded\":false,"
	    "\"in_effect\":false}}", so);
	RTF_HAS_STR(js, want);
	free(js);
	FMT(cmd, "timeout -k 5 60 '%s' run '%s/configs/paper.yaml' --duration 300ms --quiet "
	    "--out '%s'", rtf_test_rtframe(), rtf_test_srcdir(), plain);
	if (rtf_test_run(cmd, out, sizeof(out)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe run failed: %s", out);
	FMT(sum, "%s/summary.json", plain);
	js = rtf_test_slurp(sum, NULL);
	RTF_ASSERT(js != NULL);
	RTF_HAS_STR(js, "\"lttng_ust_plugins\":{\"clock\":null,\"getcpu\":null}");
	free(js);
}

/* No LTTng-UST code is loaded in a process that does not start a traced run, so a
 * plugin named by LTTNG_UST_CLOCK_PLUGIN never runs there: check, simulate and an
 * untraced run leave no marker (before the provider was a module loaded on demand,
 * liblttng-ust loaded it before main in every command). The traced run of the case
 * above is the positive control: there the marker appears. */
RTF_TEST(lttng_ust_plugins_are_not_loaded_without_a_traced_run)
{
	const char *so = getenv("RTF_MARKER_SO");
	RTF_ASSERT(so && *so);
	const char *mark = path_in_tmp("ust-marker-untraced");
	const char *sim = path_in_tmp("ust-untraced-sim"), *run = path_in_tmp("ust-untraced-run");
	char cmd[13000], sub[9000];
	const char *cmds[] = { "check '%s/configs/paper.yaml' #%s",
			       "simulate '%s/configs/paper.yaml' --duration 200ms --out '%s'",
			       "run '%s/configs/paper.yaml' --duration 200ms --no-trace --quiet "
			       "--out '%s'" };
	const char *outs[] = { "", sim, run };
	for (int i = 0; i < 3; i++) {
		unlink(mark);
		FMT(sub, cmds[i], rtf_test_srcdir(), outs[i]);
		FMT(cmd, "RTF_MARKER='%s' LTTNG_UST_CLOCK_PLUGIN='%s' LTTNG_UST_GETCPU_PLUGIN='%s' "
		    "timeout -k 5 60 '%s' %s", mark, so, so, rtf_test_rtframe(), sub);
		if (rtf_test_run(cmd, out, sizeof(out)) != 0)
			rtf_test_fail(__FILE__, __LINE__, "%s failed: %s", sub, out);
		if (exists(mark))
			rtf_test_fail(__FILE__, __LINE__, "'%s' loaded the plugin LTTNG_UST_CLOCK_PLUGIN "
				      "names", sub);
	}
	/* the untraced run says so in its summary: named, not loaded */
	char sum[4400];
	FMT(sum, "%s/summary.json", run);
	char *js = rtf_test_slurp(sum, NULL);
	RTF_ASSERT(js != NULL);
	char want[9000];
	FMT(want, "\"clock\":{\"variable\":\"LTTNG_UST_CLOCK_PLUGIN\",\"path\":\"%s\","
	    "\"loaded\":false,\"in_effect\":false}", so);
	RTF_HAS_STR(js, want);
	free(js);
}

RTF_TEST(traces_of_several_runs_are_refused)
{
	const char *a = make_trace("shared");
	const char *b = make_trace("runb");
	const char *both = path_in_tmp("both");
	char cmd[13000];
	FMT(cmd, "rm -rf '%s' && mkdir -p '%s' && cp -r '%s' '%s/a' && cp -r '%s' '%s/b'",
		 both, both, a, both, b, both);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_trace_read(both, &rs, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, "2 runs");
	RTF_HAS_STR(d.msg, both);
	expect_export_fails(both, "two runs");
	/* the same run twice (a trace copied next to itself) is refused too */
	FMT(cmd, "rm -rf '%s' && mkdir -p '%s' && cp -r '%s' '%s/a' && cp -r '%s' '%s/b'",
		 both, both, a, both, a, both);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	d.msg[0] = '\0';
	RTF_ASSERT(rtf_trace_read(both, &rs, &d) < 0);
	if (!strstr(d.msg, "twice") && !strstr(d.msg, "runs"))
		rtf_test_fail(__FILE__, __LINE__, "unclear message: %s", d.msg);
	/* each one alone reads fine */
	RTF_EQ_INT(rtf_trace_read(a, &rs, &d), 0);
	RTF_EQ_INT(rs.n, 1200);
	rtf_recset_free(&rs);
}

/* The records of a trace read with one reader and pick, sorted; exits the case on
 * failure with the reader's message. */
static void read_picked(const char *dir, int how, const struct rtf_trace_pick *pk,
			struct rtf_recset *rs)
{
	struct rtf_diag d = { .msg = "" };
	rtf_recset_init(rs);
	int rc = rtf__trace_read_how(dir, how, rs, NULL, pk, &d);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "%s (reader %d, pid %" PRId64 ", run %s): %d: %s",
			      dir, how, pk->pid, pk->name ? pk->name : "-", rc, d.msg);
	rtf_recset_sort(rs);
}

static bool same_records(const struct rtf_recset *a, const struct rtf_recset *b)
{
	if (a->n != b->n || a->n_tasks != b->n_tasks)
		return false;
	for (unsigned t = 0; t < a->n_tasks; t++)
		if (strcmp(a->tasks[t], b->tasks[t]) != 0)
			return false;
	return memcmp(a->rec, b->rec, a->n * sizeof(*a->rec)) == 0;
}

/* export with args on dir: its exit status, output in out */
static int export_run(const char *dir, const char *args)
{
	char cmd[9000];
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' %s", rtf_test_rtframe(), dir, args);
	return rtf_test_run(cmd, out, sizeof(out));
}

/* --pid and --run pick one run of a trace holding two (a: task set "probe", 3 tasks
 * x 400 jobs; c: task set "other", 2 x 300): each pick gives exactly the records of
 * that run's trace alone, with the direct reader and with libbabeltrace2 alike; a
 * pick that matches nothing, or more than one run, is refused naming the runs. */
RTF_TEST(export_pid_and_run_pick_one_run_of_several)
{
	const char *a = make_trace("shared");
	const char *c = path_in_tmp("other");
	char args[4200], cmd[13000];
	FMT(args, "--tasks 2 --jobs 300 --name other --csv '%s.csv'", c);
	if (run_probe(c, args) != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe: %s", out);
	const char *two = path_in_tmp("two");
	FMT(cmd, "rm -rf '%s' && mkdir -p '%s' && cp -r '%s' '%s/a' && cp -r '%s' '%s/c'", two,
	    two, a, two, c, two);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	struct rtf_recset rs, alone[2];
	struct rtf_diag d = { .msg = "" };
	rtf_recset_init(&rs);
	RTF_EQ_INT(rtf_trace_read(two, &rs, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, "pick one with --pid PID or --run NAME");
	RTF_HAS_STR(d.msg, "'probe'");
	RTF_HAS_STR(d.msg, "'other'");
	/* the pids, in the message's order; which one is which run comes from --run */
	long pids[2] = { -1, -1 };
	const char *m = d.msg;
	for (int k = 0; k < 2; k++) {
		m = strstr(m, "pid ");
		RTF_ASSERT(m != NULL);
		pids[k] = strtol(m + 4, NULL, 10);
		m += 4;
	}
	RTF_ASSERT(pids[0] > 0 && pids[1] > 0 && pids[0] != pids[1]);
	read_picked(a, RTF__TRACE_BT2, &(struct rtf_trace_pick){ .pid = -1 }, &alone[0]);
	read_picked(c, RTF__TRACE_BT2, &(struct rtf_trace_pick){ .pid = -1 }, &alone[1]);
	RTF_EQ_INT(alone[0].n, 1200);
	RTF_EQ_INT(alone[1].n, 600);
	const int hows[2] = { RTF__TRACE_BT2, RTF__TRACE_DIRECT };
	const char *names[2] = { "probe", "other" };
	int by_pid[2] = { -1, -1 }; /* which run each pid's records equal */
	for (int h = 0; h < 2; h++) {
		for (int k = 0; k < 2; k++) {
			read_picked(two, hows[h], &(struct rtf_trace_pick){ .pid = pids[k] }, &rs);
			int j = same_records(&rs, &alone[0]) ? 0 : same_records(&rs, &alone[1]) ? 1 : -1;
			if (j < 0)
				rtf_test_fail(__FILE__, __LINE__, "reader %d, pid %ld: %zu records, "
					      "neither run", hows[h], pids[k], rs.n);
			if (h == 0)
				by_pid[k] = j;
			RTF_EQ_INT(j, by_pid[k]); /* both readers pick the same run */
			rtf_recset_free(&rs);
			read_picked(two, hows[h], &(struct rtf_trace_pick){ .pid = -1, .name = names[k] },
				    &rs);
			RTF_ASSERT(same_records(&rs, &alone[k]));
			rtf_recset_free(&rs);
		}
	}
	RTF_ASSERT(by_pid[0] >= 0 && by_pid[1] >= 0 && by_pid[0] != by_pid[1]);
	long pid_of_probe = pids[by_pid[0] == 0 ? 0 : 1];
	/* no match, and a pid and a name of two different runs */
	const struct rtf_trace_pick none = { .pid = 1 };
	const struct rtf_trace_pick cross = { .pid = pid_of_probe, .name = "other" };
	for (int h = 0; h < 2; h++) {
		d.msg[0] = '\0';
		RTF_EQ_INT(rtf__trace_read_how(two, hows[h], &rs, NULL, &none, &d), RTF_E_TRACE);
		if (hows[h] == RTF__TRACE_BT2)
			RTF_HAS_STR(d.msg, "no run with jobs matches --pid 1; the trace holds 2");
		d.msg[0] = '\0';
		RTF_ASSERT(rtf__trace_read_how(two, hows[h], &rs, NULL, &cross, &d) != 0);
	}
	d.msg[0] = '\0';
	RTF_EQ_INT(rtf_trace_read_pick(two, &rs, NULL, false, &cross, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, "--run 'other'");
	/* the command line */
	const char *csv = path_in_tmp("two.csv");
	FMT(args, "--pid %ld --run probe --csv '%s'", pid_of_probe, csv);
	RTF_EQ_INT(export_run(two, args), 0);
	RTF_HAS_STR(out, "1200 jobs of 3 tasks");
	struct rtf_recset got;
	load_sorted_csv(csv, &got);
	RTF_ASSERT(same_records(&got, &alone[0]));
	rtf_recset_free(&got);
	FMT(args, "--run other --csv '%s'", csv);
	RTF_EQ_INT(export_run(two, args), 0);
	RTF_HAS_STR(out, "600 jobs of 2 tasks");
	/* bad values: exit 2, one line, no file */
	const char *bad[][2] = {
		{ "--pid x", "--pid: 'x' is not a process id" },
		{ "--pid 0", "--pid: '0' is not a process id" },
		{ "--pid -5", "--pid: '-5' is not a process id" },
		{ "--pid 12x", "--pid: '12x' is not a process id" },
		{ "--run ''", "--run needs a task set name" },
		{ "--pid 1", "no run with jobs matches --pid 1" },
		{ "--run nosuch", "no run with jobs matches --run 'nosuch'" },
	};
	for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		unlink(csv);
		FMT(args, "%s --csv '%s'", bad[i][0], csv);
		int rc = export_run(two, args);
		if (rc != 2)
			rtf_test_fail(__FILE__, __LINE__, "export %s: exit %d (want 2): %s", bad[i][0],
				      rc, out);
		RTF_HAS_STR(out, bad[i][1]);
		/* one line (a usage error's is followed by the "Try ... --help" hint) */
		char *nl = strchr(out, '\n');
		RTF_ASSERT(nl != NULL);
		if (nl[1] && strcmp(nl + 1, "Try 'rtframe export --help'.\n") != 0)
			rtf_test_fail(__FILE__, __LINE__, "export %s: more than one line: %s",
				      bad[i][0], out);
		RTF_ASSERT(!exists(csv));
	}
	/* a pick on an instance CSV is refused too */
	FMT(args, "--pid %ld --csv '%s'", pid_of_probe, csv);
	char incsv[4300];
	FMT(incsv, "%s.csv", a);
	RTF_EQ_INT(export_run(incsv, args), 2);
	RTF_HAS_STR(out, "--pid picks a run of a trace");
	rtf_recset_free(&alone[0]);
	rtf_recset_free(&alone[1]);
}

/* one job of one task: the message says so in the singular */
RTF_TEST(export_message_singular_for_one)
{
	const char *one = path_in_tmp("one");
	char args[4200];
	FMT(args, "--tasks 1 --jobs 1 --csv '%s.csv'", one);
	if (run_probe(one, args) != 0)
		rtf_test_fail(__FILE__, __LINE__, "trace_probe: %s", out);
	FMT(args, "--csv '%s.out.csv'", one);
	RTF_EQ_INT(export_run(one, args), 0);
	RTF_HAS_STR(out, "export: 1 job of 1 task from");
}

/* ---- a user's own session (--trace-external): per-uid and per-pid buffers ----- */

/* A user's own session records the probe (--trace-external). The session tracks
 * only the probe's pid, so other programs emitting rtframe events meanwhile (other
 * rtframe runs on this machine) are not recorded into it. */
static void external_session(const char *name, const char *buffers)
{
	suite_daemon_start();
	const char *dir = path_in_tmp(name);
	char sess[64], cmd[9000], log[4200], pid_s[32];
	FMT(sess, "rtftest-%d-%s", (int)getpid(), name);
	FMT(log, "%s.log", dir);
	lttng_cmd("lttng create %s --output='%s'", sess, dir);
	lttng_cmd("lttng enable-channel -u %s -s %s c", buffers, sess);
	lttng_cmd("lttng untrack -u -s %s --vpid --all%s", sess, "");
	lttng_cmd("lttng start %s%s", sess, "");
	FMT(cmd, "exec '%s' '%s.unused' --external --hold-ms 1500 --tasks 2 --jobs 300 --csv '%s.csv'",
	    probe(), dir, dir);
	pid_t p = spawn_bg(cmd, log);
	FMT(pid_s, "%d", (int)p);
	lttng_cmd("lttng track -u -s %s --vpid %s", sess, pid_s);
	lttng_cmd("lttng enable-event -u -s %s -c c 'rtframe:*'", sess, "");
	int rc = wait_status(p);
	lttng_cmd("lttng stop %s%s", sess, "");
	lttng_cmd("lttng destroy %s%s", sess, "");
	char *l = rtf_test_slurp(log, NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "external probe: exit %d: %s", rc, l);
	RTF_HAS_STR(l, "\"complete\":true");
	free(l);
	char unused[4200];
	FMT(unused, "%s.unused", dir);
	RTF_ASSERT(!exists(unused)); /* external: rtframe creates no session or directory */
	struct rtf_recset want, got;
	char csv[4200];
	FMT(csv, "%s.csv", dir);
	load_sorted_csv(csv, &want);
	rtf_recset_init(&got);
	struct rtf_diag d = { .msg = "" };
	if (rtf_trace_read(dir, &got, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "%s", d.msg);
	rtf_recset_sort(&got);
	assert_same_records(&want, &got);
	rtf_recset_free(&want);
	rtf_recset_free(&got);
}

RTF_TEST(external_session_per_uid_buffers)
{
	external_session("ext-uid", "--buffers-uid");
}

RTF_TEST(external_session_per_pid_buffers)
{
	external_session("ext-pid", "--buffers-pid");
	/* per-pid: the trace sits in nested ust/pid/NAME-PID-DATE folders */
	char cmd[4400];
	FMT(cmd, "ls '%s/ust/pid'", path_in_tmp("ext-pid"));
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "trace_probe-");
}

RTF_TEST(external_session_without_process_ids_refuses_two_runs)
{
	/* a user session without the vpid context, recording two rtframe processes
	 * into shared per-uid buffers: their jobs cannot be told apart, so the reader
	 * refuses (instead of mixing them) and says how to record */
	suite_daemon_start();
	const char *dir = path_in_tmp("ext-novpid");
	char sess[64], ca[8400], cb[8400], la[4200], lb[4200];
	FMT(sess, "rtftest-%d-novpid", (int)getpid());
	FMT(la, "%s-a.log", dir);
	FMT(lb, "%s-b.log", dir);
	lttng_cmd("lttng create %s --output='%s'", sess, dir);
	lttng_cmd("lttng enable-event -u -s %s 'rtframe:*'%s", sess, "");
	lttng_cmd("lttng start %s%s", sess, "");
	FMT(ca, "exec '%s' '%s.a' --external --tasks 1 --jobs 200 --gap-us 2000", probe(), dir);
	FMT(cb, "exec '%s' '%s.b' --external --tasks 2 --jobs 150 --gap-us 2000", probe(), dir);
	pid_t pa = spawn_bg(ca, la), pb = spawn_bg(cb, lb);
	int ra = wait_status(pa), rb = wait_status(pb);
	lttng_cmd("lttng stop %s%s", sess, "");
	lttng_cmd("lttng destroy %s%s", sess, "");
	RTF_EQ_INT(ra, 0);
	RTF_EQ_INT(rb, 0);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_trace_read(dir, &rs, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, "cannot be told apart");
	RTF_HAS_STR(d.msg, "add-context -u -t vpid");
}

/* ---- rtframe run ---------------------------------------------------------------- */

static int rtframe_run(const char *dir, const char *dur, const char *extra)
{
	char cmd[9000];
	FMT(cmd, "timeout -k 5 60 '%s' run '%s/configs/paper.yaml' --duration %s --out '%s' %s",
		 rtf_test_rtframe(), rtf_test_srcdir(), dur, dir, extra ? extra : "");
	return rtf_test_run(cmd, out, sizeof(out));
}

/* policy (field 41 of /proc/PID/task/TID/stat) of each thread of pid */
static int thread_policies(pid_t pid, char names[][32], int *pol, int max)
{
	char p[64];
	FMT(p, "/proc/%d/task", (int)pid);
	DIR *d = opendir(p);
	int n = 0;
	struct dirent *e;
	while (d && (e = readdir(d)) && n < max) {
		if (e->d_name[0] == '.')
			continue;
		char f[300], buf[1024];
		FMT(f, "/proc/%d/task/%s/stat", (int)pid, e->d_name);
		FILE *fp = fopen(f, "r");
		if (!fp)
			continue;
		size_t k = fread(buf, 1, sizeof(buf) - 1, fp);
		fclose(fp);
		buf[k] = '\0';
		char *o = strchr(buf, '('), *c = strrchr(buf, ')');
		if (!o || !c)
			continue;
		snprintf(names[n], 32, "%.*s", (int)(c - o - 1), o + 1);
		/* fields after ')' start at field 3 */
		char *q = c + 2;
		for (int field = 3; field < 41 && q; field++) {
			q = strchr(q, ' ');
			if (q)
				q++;
		}
		pol[n++] = q ? atoi(q) : -1;
	}
	if (d)
		closedir(d);
	return n;
}

/* Count events whose line contains `what` with the babeltrace2 command line. */
static long bt2_count(const char *dir, const char *what)
{
	char cmd[8192];
	FMT(cmd, "babeltrace2 '%s' 2>/dev/null | grep -c '%s'", dir, what);
	char buf[64] = "";
	rtf_test_run(cmd, buf, sizeof(buf));
	return atol(buf);
}

/* Shared resources: every critical section of critical.csv is traced as
 * lock_request, lock_acquire and lock_release with the resource's name. */
RTF_TEST(rtframe_run_traces_lock_events)
{
	suite_daemon_start();
	const char *dir = path_in_tmp("locks");
	char cmd[9000];
	FMT(cmd, "timeout -k 5 60 '%s' run '%s/configs/priority-inversion.yaml' --duration 1s "
		 "--out '%s'", rtf_test_rtframe(), rtf_test_srcdir(), dir);
	if (rtf_test_run(cmd, out, sizeof(out)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe run failed: %s", out);
	char csv[4200], trace[4200];
	FMT(csv, "%s/critical.csv", dir);
	FMT(trace, "%s/trace", dir);
	long rows = csv_rows(csv);
	RTF_EQ_INT(rows, 25); /* high 20 jobs, low 5, one section each */
	RTF_EQ_INT(bt2_count(trace, " rtframe:lock_request: .*resource = \"bus\""), rows);
	RTF_EQ_INT(bt2_count(trace, " rtframe:lock_acquire: .*resource = \"bus\""), rows);
	RTF_EQ_INT(bt2_count(trace, " rtframe:lock_release: .*resource = \"bus\""), rows);
	RTF_EQ_INT(bt2_count(trace, " rtframe:job: "), 20 + 10 + 5);
}

/* Step phases: the plant and the controller of configs/locked-loop.yaml run their own
 * jobs holding `state` (and a logger holds it too): every section they take is traced
 * with the resource's name, once per job of each. */
RTF_TEST(rtframe_run_traces_the_lock_events_of_step_bodies)
{
	suite_daemon_start();
	const char *dir = path_in_tmp("locked-loop");
	char cmd[9000];
	FMT(cmd, "timeout -k 5 60 '%s' run '%s/configs/locked-loop.yaml' --duration 1s "
		 "--out '%s'", rtf_test_rtframe(), rtf_test_srcdir(), dir);
	if (rtf_test_run(cmd, out, sizeof(out)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe run failed: %s", out);
	char csv[4200], trace[4200];
	FMT(csv, "%s/critical.csv", dir);
	FMT(trace, "%s/trace", dir);
	long rows = csv_rows(csv);
	RTF_EQ_INT(rows, 100 + 100 + 50); /* plant, controller, logger: one per job */
	RTF_EQ_INT(bt2_count(trace, " rtframe:lock_request: .*resource = \"state\""), rows);
	RTF_EQ_INT(bt2_count(trace, " rtframe:lock_acquire: .*resource = \"state\""), rows);
	RTF_EQ_INT(bt2_count(trace, " rtframe:lock_release: .*resource = \"state\""), rows);
	RTF_EQ_INT(bt2_count(trace, " rtframe:job: "), rows);
}

RTF_TEST(rtframe_run_is_traced_and_exports_instances_csv)
{
	suite_daemon_start();
	const char *dir = path_in_tmp("run");
	char cmd0[9000], log[4200];
	FMT(cmd0, "exec '%s' run '%s/configs/paper.yaml' --duration 2s --out '%s'",
	    rtf_test_rtframe(), rtf_test_srcdir(), dir);
	FMT(log, "%s.log", dir);
	pid_t p = spawn_bg(cmd0, log);
	/* while it runs: LTTng-UST's listener threads exist before main(); the task
	 * threads get their policy explicitly, so the listeners stay SCHED_OTHER */
	char names[64][32];
	int pol[64], n = 0, ust = 0, plant = -1;
	for (int i = 0; i < 300 && plant < 0; i++) { /* until the task thread runs */
		sleep_ms(20);
		n = thread_policies(p, names, pol, 64);
		for (int k = 0; k < n; k++)
			if (strcmp(names[k], "plant") == 0 && pol[k] != 0)
				plant = pol[k];
	}
	for (int k = 0; k < n; k++)
		if (strstr(names[k], "-ust")) {
			ust++;
			RTF_EQ_INT(pol[k], 0); /* SCHED_OTHER */
		}
	int rc = wait_status(p);
	if (rc != 0) {
		char *l = rtf_test_slurp(log, NULL);
		rtf_test_fail(__FILE__, __LINE__, "rtframe run exit %d: %s", rc, l);
	}
	RTF_EQ_INT(plant, 1); /* SCHED_FIFO under rm: we looked while it ran */
	RTF_CMP_INT(ust, >=, 1);
	char csv[4200], trace[4200], sum[4200], cmd[13000];
	FMT(csv, "%s/instances.csv", dir);
	FMT(trace, "%s/trace", dir);
	FMT(sum, "%s/summary.json", dir);
	long jobs = csv_rows(csv);
	RTF_CMP_INT(jobs, >=, 79); /* 2 s / 25 ms */
	RTF_EQ_INT(bt2_count_jobs(trace), jobs);
	char *s = rtf_test_slurp(sum, NULL);
	RTF_ASSERT(s);
	RTF_HAS_STR(s, "\"traced\":true,\"complete\":true,\"discarded\":0");
	free(s);
	/* export (from trace/, not instances.csv) equals instances.csv, sorted */
	const char *exp = path_in_tmp("run-export.csv");
	FMT(cmd, "timeout -k 5 60 '%s' export '%s' --csv '%s'", rtf_test_rtframe(), dir, exp);
	rc = rtf_test_run(cmd, out, sizeof(out));
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "export exit %d: %s", rc, out);
	RTF_HAS_STR(out, "/trace ->");
	struct rtf_recset want;
	load_sorted_csv(csv, &want);
	want.sched_cols = false; /* the trace carries the first eight columns only */
	size_t la, lb;
	char *a = csv_bytes(&want, "run-want.csv", &la);
	char *b = rtf_test_slurp(exp, &lb);
	RTF_EQ_INT(lb, la);
	RTF_ASSERT(memcmp(a, b, la) == 0);
	free(a);
	free(b);
	rtf_recset_free(&want);
}

/* ---- cases that need no session daemon running (last: they stop the suite's) -- */

RTF_TEST(no_daemon_one_is_started_and_only_it_stopped)
{
	if (skip_if_daemon("starting one"))
		return;
	const char *dir = path_in_tmp("nod");
	char cmd[8400], log[4200];
	FMT(cmd, "timeout -k 5 60 '%s' '%s' --jobs 200 --hold-ms 800 --csv '%s.csv'", probe(),
		 dir, dir);
	FMT(log, "%s.log", dir);
	pid_t p = spawn_bg(cmd, log);
	pid_t d[8];
	int n = wait_new_sessiond(d, 8);
	int rc = wait_status(p);
	char *l = rtf_test_slurp(log, NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "probe exit %d: %s", rc, l);
	RTF_CMP_INT(n, ==, 1); /* the probe started exactly one */
	RTF_HAS_STR(l, "\"complete\":true");
	for (int i = 0; i < 500 && pid_alive(d[0]); i++)
		sleep_ms(10);
	RTF_ASSERT(!pid_alive(d[0])); /* and stopped it */
	RTF_EQ_INT(bt2_count_jobs(dir), 400);
	free(l);
}

RTF_TEST(daemon_killed_mid_run_warns_and_keeps_records)
{
	if (skip_if_daemon("killing the daemon its run started"))
		return;
	const char *dir = path_in_tmp("killed");
	char cmd[8400], log[4200], csv[4200];
	FMT(csv, "%s.csv", dir);
	FMT(cmd, "timeout -k 5 60 '%s' '%s' --jobs 1000 --gap-us 1000 --csv '%s'", probe(), dir,
		 csv);
	FMT(log, "%s.log", dir);
	pid_t p = spawn_bg(cmd, log);
	pid_t d[8];
	int n = wait_new_sessiond(d, 8);
	RTF_EQ_INT(n, 1);
	sleep_ms(500); /* the probe is emitting jobs by now */
	RTF_EQ_INT(kill(d[0], SIGKILL), 0);
	int rc = wait_status(p);
	char *l = rtf_test_slurp(log, NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "probe exit %d: %s", rc, l);
	RTF_HAS_STR(l, "\"complete\":false");
	RTF_HAS_STR(l, "session daemon vanished");
	RTF_EQ_INT(csv_rows(csv), 2000); /* the records the program kept are complete */
	free(l);
	/* the killed daemon's consumer daemons follow it (they exit on their own) */
	int left = 0;
	for (int i = 0; i < 100; i++) {
		left = rtf_test_run("pgrep -x lttng-consumerd", out, sizeof(out)) == 0;
		if (!left)
			break;
		sleep_ms(100);
	}
	RTF_ASSERT(!left);
}

RTF_TEST(rtframe_run_without_daemon_still_traces)
{
	if (skip_if_daemon("a run started without one"))
		return;
	const char *dir = path_in_tmp("run-nod");
	int rc = rtframe_run(dir, "1s", NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe run exit %d: %s", rc, out);
	char csv[4200], trace[4200];
	FMT(csv, "%s/instances.csv", dir);
	FMT(trace, "%s/trace", dir);
	RTF_EQ_INT(bt2_count_jobs(trace), csv_rows(csv));
	pid_t d[8];
	sleep_ms(100);
	RTF_EQ_INT(rtf_test_sessiond_pids(d, 8), 0); /* the daemon it started is gone */
}

RTF_TEST(rtframe_run_daemon_killed_keeps_instances_and_warns)
{
	if (skip_if_daemon("killing the daemon its run started"))
		return;
	const char *dir = path_in_tmp("run-killed");
	char cmd[9000], log[4200];
	FMT(cmd, "timeout -k 5 60 '%s' run '%s/configs/paper.yaml' --duration 2s --out '%s'",
		 rtf_test_rtframe(), rtf_test_srcdir(), dir);
	FMT(log, "%s.log", dir);
	pid_t p = spawn_bg(cmd, log);
	pid_t d[8];
	int n = wait_new_sessiond(d, 8);
	RTF_EQ_INT(n, 1);
	sleep_ms(700);
	RTF_EQ_INT(kill(d[0], SIGKILL), 0);
	int rc = wait_status(p);
	char *l = rtf_test_slurp(log, NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe run exit %d: %s", rc, l);
	RTF_HAS_STR(l, "session daemon vanished");
	char csv[4200], sum[4200];
	FMT(csv, "%s/instances.csv", dir);
	FMT(sum, "%s/summary.json", dir);
	long jobs = csv_rows(csv);
	RTF_CMP_INT(jobs, >=, 79); /* 2 s / 25 ms, +-1 */
	RTF_CMP_INT(jobs, <=, 81);
	char *s = rtf_test_slurp(sum, NULL);
	RTF_ASSERT(s);
	RTF_HAS_STR(s, "\"complete\":false");
	RTF_HAS_STR(s, "vanished");
	free(s);
	free(l);
}

/* `rtframe compare` of a traced set under three schedulers, in the background (the
 * pid is rtframe's own: sh execs it), output into log. */
static pid_t compare_bg(const char *dir, const char *dur, const char *log)
{
	char cmd[9000];
	FMT(cmd, "exec '%s' compare '%s/configs/paper.yaml' --schedulers rm,edf,dm "
		 "--duration %s --out '%s' --force", rtf_test_rtframe(), rtf_test_srcdir(), dur, dir);
	return spawn_bg(cmd, log);
}

RTF_TEST(compare_without_daemon_starts_one_for_all_its_runs)
{
	if (skip_if_daemon("a compare started without one"))
		return;
	const char *dir = path_in_tmp("cmp-nod");
	char log[4200];
	FMT(log, "%s.log", dir);
	pid_t p = compare_bg(dir, "300ms", log);
	/* the pidfiles of every daemon seen while it runs (a daemon that starts shows
	 * two pids, before and after it detaches, with one command line): one, in the
	 * compare's directory, kept for its three runs (without it: one per run) */
	char seen[4][600];
	int n_seen = 0, st = 0;
	pid_t w;
	for (int t = 0; (w = waitpid(p, &st, WNOHANG)) == 0 && t < 12000; t++) {
		pid_t d[8];
		int n = rtf_test_sessiond_pids(d, 8);
		for (int i = 0; i < n; i++) {
			char cp[64], cl[4096] = "";
			FMT(cp, "/proc/%d/cmdline", (int)d[i]);
			FILE *f = fopen(cp, "r");
			size_t k = f ? fread(cl, 1, sizeof(cl) - 1, f) : 0;
			if (f)
				fclose(f);
			cl[k] = '\0';
			const char *arg = NULL;
			for (size_t j = 0; j < k; j += strlen(cl + j) + 1)
				if (strncmp(cl + j, "--pidfile=", 10) == 0)
					arg = cl + j + 10;
			bool known = !arg;
			for (int m = 0; arg && m < n_seen; m++)
				known |= strcmp(seen[m], arg) == 0;
			if (!known && n_seen < 4)
				snprintf(seen[n_seen++], sizeof(seen[0]), "%s", arg);
		}
		sleep_ms(5);
	}
	char *l = rtf_test_slurp(log, NULL);
	if (w != p || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
		rtf_test_fail(__FILE__, __LINE__, "compare did not end well (%d): %s", st, l);
	RTF_EQ_INT(n_seen, 1);
	char want[4200], real[4096];
	RTF_ASSERT(realpath(dir, real));
	FMT(want, "%s/.lttng-sessiond.pid", real);
	RTF_EQ_STR(seen[0], want);
	const char *sched[] = { "rm", "edf", "dm" };
	for (int i = 0; i < 3; i++) {
		char sp[4300];
		FMT(sp, "%s/%s/summary.json", dir, sched[i]);
		char *s = rtf_test_slurp(sp, NULL);
		if (!s)
			rtf_test_fail(__FILE__, __LINE__, "no %s: %s", sp, l);
		RTF_HAS_STR(s, "\"traced\":true,\"complete\":true");
		free(s);
	}
	free(l);
	pid_t d[8];
	sleep_ms(100);
	RTF_EQ_INT(rtf_test_sessiond_pids(d, 8), 0); /* and stopped it at the end */
}

RTF_TEST(recover_of_a_killed_compare_stops_the_daemon_it_held)
{
	if (skip_if_daemon("a compare started without one"))
		return;
	const char *dir = path_in_tmp("cmp-kill");
	char log[4200], live[4300];
	FMT(log, "%s.log", dir);
	FMT(live, "%s/edf/.rtframe-live", dir);
	pid_t p = compare_bg(dir, "3s", log);
	for (int i = 0; i < 1500 && !exists(live); i++) /* its second run has begun */
		sleep_ms(10);
	RTF_ASSERT(exists(live));
	sleep_ms(300);
	pid_t d[8];
	RTF_EQ_INT(rtf_test_sessiond_pids(d, 8), 1);
	RTF_EQ_INT(kill(p, SIGKILL), 0);
	wait_status(p);
	RTF_ASSERT(pid_alive(d[0])); /* left behind by the killed command */
	char cmd[9000];
	FMT(cmd, "timeout -k 5 60 '%s' recover '%s/edf'", rtf_test_rtframe(), dir);
	int rc = rtf_test_run(cmd, out, sizeof(out));
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "recover exit %d: %s", rc, out);
	for (int i = 0; i < 300 && pid_alive(d[0]); i++)
		sleep_ms(10);
	RTF_ASSERT(!pid_alive(d[0]));
}

/* ---- the direct reader against libbabeltrace2, on every trace made above ------- */

static unsigned g_compared, g_direct;

/* Read dir with both readers: where libbabeltrace2 reads a complete trace, the
 * direct reader must read it too and give the same records and figures; where
 * libbabeltrace2 reports lost events or fails, the direct reader must leave the
 * trace to it (never succeed on a trace the reference refuses). */
static void compare_readers(const char *dir)
{
	struct rtf_recset a, b;
	struct rtf_trace_info ia, ib;
	struct rtf_diag da = { .msg = "" }, db = { .msg = "" };
	rtf_recset_init(&a);
	rtf_recset_init(&b);
	int ra = rtf__trace_read_how(dir, RTF__TRACE_BT2, &a, &ia, NULL, &da);
	int rb = rtf__trace_read_how(dir, RTF__TRACE_DIRECT, &b, &ib, NULL, &db);
	g_compared++;
	if (ra != 0 || a.discarded) {
		if (rb == 0)
			rtf_test_fail(__FILE__, __LINE__, "%s: the direct reader read %zu records "
				      "where libbabeltrace2 says %d (%s), %" PRIu64 " discarded", dir,
				      b.n, ra, da.msg, a.discarded);
	} else {
		if (rb != 0)
			rtf_test_fail(__FILE__, __LINE__, "%s: the direct reader did not take a "
				      "complete trace of ours (%d: %s)", dir, rb, db.msg);
		g_direct++;
		RTF_EQ_INT(ib.n_traces, ia.n_traces);
		RTF_EQ_INT(ib.n_runs, ia.n_runs);
		RTF_EQ_INT(ib.events, ia.events);
		RTF_EQ_INT(ib.job_events, ia.job_events);
		RTF_EQ_INT(ib.duration_ns, ia.duration_ns);
		RTF_EQ_STR(ib.set_name, ia.set_name);
		RTF_EQ_STR(ib.scheduler, ia.scheduler);
		RTF_EQ_INT(b.discarded, 0);
		RTF_EQ_INT(b.n, a.n);
		RTF_EQ_INT(b.n_tasks, a.n_tasks);
		RTF_EQ_INT(b.n_origin, a.n_origin);
		for (unsigned t = 0; t < a.n_tasks; t++)
			RTF_EQ_STR(b.tasks[t], a.tasks[t]);
		rtf_recset_sort(&a);
		rtf_recset_sort(&b);
		for (size_t i = 0; i < a.n; i++)
			if (memcmp(&a.rec[i], &b.rec[i], sizeof(a.rec[i])) != 0)
				rtf_test_fail(__FILE__, __LINE__, "%s: record %zu differs: task %u job "
					      "%" PRId64 " (libbabeltrace2) vs task %u job %" PRId64,
					      dir, i, a.rec[i].task, a.rec[i].job, b.rec[i].task,
					      b.rec[i].job);
	}
	rtf_recset_free(&a);
	rtf_recset_free(&b);
}

/* Every session output directory below dir (the parent of a "ust" folder). */
static void compare_all_below(const char *dir, int depth)
{
	DIR *d = opendir(dir);
	if (!d || depth > 6) {
		if (d)
			closedir(d);
		return;
	}
	struct dirent *e;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.')
			continue;
		char sub[4200];
		FMT(sub, "%s/%s", dir, e->d_name);
		struct stat st;
		if (lstat(sub, &st) != 0 || !S_ISDIR(st.st_mode))
			continue;
		if (strcmp(e->d_name, "ust") == 0)
			compare_readers(dir);
		else
			compare_all_below(sub, depth + 1);
	}
	closedir(d);
}

/* Defined last, so it runs after every case that makes a trace. */
RTF_TEST(direct_reader_equals_babeltrace2_on_every_trace)
{
	make_trace("shared"); /* at least this one, when run alone */
	compare_all_below(rtf_test_tmpdir(), 0);
	printf("  %u traces compared, %u read by both readers\n", g_compared, g_direct);
	RTF_CMP_INT(g_direct, >=, 1);
}

int main(int argc, char **argv)
{
	/* one temporary directory for every case (created before they fork): traces
	 * made once are shared, and it is removed when everything passed */
	const char *tmp = rtf_test_tmpdir();
	g_requested = argc > 1 ? argv[1] : NULL;
	int rc = rtf_test_main(argc, argv);
	suite_daemon_stop();
	if (rc == 0) {
		char cmd[4200];
		FMT(cmd, "rm -rf '%s'", tmp);
		rtf_test_run(cmd, out, sizeof(out));
	} else {
		printf("traces and logs kept in %s\n", tmp);
	}
	return rc;
}
