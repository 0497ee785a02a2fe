/* trace_lttng.c - the tracing API (rtf_trace.h) with LTTng-UST and liblttng-ctl.
 *
 * Events: each rtf_trace_*() event call is one LTTng-UST tracepoint of the provider
 * `rtframe` (rtf_tp.h), called through the table of the provider module
 * rtframe-lttng-ust.so (trace_tp.c, rtf_tp_ops.h). This file does not link
 * liblttng-ust: rtf_trace_load() (a run calls it before locking its memory) or
 * else rtf_trace_begin() loads the module (and with it liblttng-ust) once
 * rtf_trace_env_check() has passed; before that, and in every process that never
 * begins a trace, an event call is a NULL check and no LTTng-UST code (nor any
 * plugin LTTNG_UST_CLOCK_PLUGIN / LTTNG_UST_GETCPU_PLUGIN names) is in the
 * process. The module, once loaded, stays. A tracepoint never blocks,
 * allocates, locks or prints: the channel is in discard mode (overwrite = 0) with a
 * zero blocking timeout, so a full buffer drops the event and LTTng counts it;
 * nothing can stall a real-time thread. rtf_trace_job() also bumps a per-task
 * counter (one writer per slot, preallocated) so the end of the run can prove that
 * every job event reached the trace.
 *
 * Session control (main thread only, before the first release / after the last
 * join), rtf_trace_begin():
 *   1. starts `lttng-sessiond --daemonize` (by the absolute path of rtf_helper.h,
 *      never from PATH; without a shell) when no
 *      session daemon is alive, and remembers its pid to stop exactly that one;
 *   2. creates session "rtframe-PID-N" writing to DIR, tracking only this process
 *      (vpid tracker), so concurrent rtframe runs never record each other;
 *   3. one UST channel "rtframe", per-uid buffers, discard mode, 16 sub-buffers
 *      sized from the event rate (see size_channel()), contexts vpid, vtid and
 *      procname, events rtframe:*;
 *   4. starts it, then waits (bounded) until this process has registered with the
 *      daemon and its rtframe tracepoints are enabled (LTTng-UST's listener thread
 *      registers asynchronously), so the first job events are not lost;
 *   5. only when the options' extra contexts name one that may leave the channel
 *      recording nothing (the perf counters: seen with hardware counters in VMs),
 *      proves the channel records before the run: emits rtframe:session_check,
 *      stops (stopping waits for the data to be flushed), reads the trace back
 *      with the babeltrace2 reader and requires the event there, then starts
 *      again, so such a channel is an error before the run, not an empty trace.
 *      Without such a context the proof comes at the end (rtf_trace_end's count
 *      of the job events), which catches the same failure without the
 *      stop-read-start round trip (about 5 ms, and 200 ms whenever the daemon's
 *      stop waits a flush period) in every run's set-up.
 * rtf_trace_end(): stops (flushes), reads the channel's discarded-event and
 * lost-packet counts, checks that the trace holds as many rtframe:job events as
 * were emitted (a channel that recorded none of them is reported as recording
 * nothing), destroys the session (without waiting for the daemon's own 500 ms
 * check of its last rotation: the data is flushed and read by then), makes the
 * trace files 0644 / folders 0755,
 * and stops the daemon it started (left running, and said so, when another
 * session appeared on it meanwhile). Every failure or loss is reported: begin
 * fails with a diag; end marks stats->complete = false with a one-line warning.
 *
 * External mode (--trace-external): only events; the user's own session records.
 *
 * liblttng-ctl is not linked: its functions are trampolines that load it on first
 * use (lttng_ctl_lazy.h), so only a process that controls a session (or sweeps
 * stale ones) maps it; rtf_trace_begin names it when it cannot be loaded. The
 * clean-ups (rtf_trace_sweep_dead, rtf_trace_destroy_stale) then find no daemon
 * and do nothing, as without a daemon.
 */
#include "rtf_trace.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <inttypes.h>
#include <limits.h>
#include <lttng/lttng.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "rtf_build.h"
#include "rtf_core.h"
#include "rtf_task.h"
#include "rtf_time.h"
#include "rtf_tp_build.h"
#include "rtf_tp_ops.h"
#if RTF_HAVE_BABELTRACE2
#include "rtf_trace_read.h"
#endif
#include "rtf_helper.h"
#include "lttng_ctl_lazy.h"
#include "rtf_json.h"
#include "rtf_stale.h"

#define CHANNEL "rtframe"
#define METADATA_TIMER_US 100000 /* the metadata channel's switch timer (session_enable) */
#define EV_BYTES 128            /* upper bound of one job event: header, contexts, payload */
#define REGISTER_TIMEOUT_NS (10 * RTF_NS_PER_S)
#define SESSIOND_TIMEOUT_NS (10 * RTF_NS_PER_S)
#define ENABLE_TIMEOUT_NS (1 * RTF_NS_PER_S)
#define STOP_TIMEOUT_NS (30 * RTF_NS_PER_S)

struct job_count {
	uint64_t n;
	char pad[56];           /* one cache line per task: each has its own writer */
};

struct rtf_trace_session {
	char name[64];
	char dir[PATH_MAX];
	struct lttng_domain dom;
	struct lttng_handle *handle;
	pid_t sessiond_pid;     /* > 0: the daemon we started */
	bool created, started;
	uint64_t subbuf_size, num_subbuf;
};

/* Read by the event calls of every thread; written only by begin/end, which run
 * while no real-time thread exists. */
static struct job_count *g_counts;
static uint32_t g_n_counts;
static uint64_t g_other_count;  /* ids beyond the set (atomic) */
static uint32_t g_n_tasks;
static uint64_t *g_end_jobs;    /* run_end's per-task counts (allocated with g_counts) */
static bool g_external;
static unsigned g_seq;
static const volatile int *g_stop; /* rtf_trace_opts.stop during rtf_trace_begin */
/* The provider module's table: NULL until tp_load loaded it (written once by
 * the main thread before any real-time thread exists, then never changed). */
static const struct rtf_tp_ops *g_tp;

static const struct rtf_tp_ops *tp(void)
{
	return __atomic_load_n(&g_tp, __ATOMIC_ACQUIRE);
}

static int tp_load(struct rtf_diag *diag);

/* A stop was requested during rtf_trace_begin: its waits give up. */
static bool stopping(void)
{
	return g_stop && *g_stop;
}

bool rtf_trace_available(void)
{
	return true;
}

/* ---- small helpers ------------------------------------------------------------ */

static void sleep_ms(int ms)
{
	struct timespec ts = { .tv_sec = ms / 1000, .tv_nsec = (long)(ms % 1000) * 1000000L };
	while (nanosleep(&ts, &ts) < 0 && errno == EINTR)
		;
}

static int mkdir_p(const char *path)
{
	char tmp[PATH_MAX];
	if (snprintf(tmp, sizeof(tmp), "%s", path) >= (int)sizeof(tmp))
		return -ENAMETOOLONG;
	for (char *p = tmp + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		if (mkdir(tmp, 0755) < 0 && errno != EEXIST)
			return -errno;
		*p = '/';
	}
	if (mkdir(tmp, 0755) < 0 && errno != EEXIST)
		return -errno;
	struct stat st;
	if (lstat(tmp, &st) < 0)
		return -errno;
	return S_ISDIR(st.st_mode) ? 0 : -ENOTDIR;
}

static int rm_entry(const char *p, const struct stat *st, int flag, struct FTW *ftw)
{
	return remove(p) < 0 ? -1 : 0;
}

static int chmod_entry(const char *p, const struct stat *st, int flag, struct FTW *ftw)
{
	if (flag == FTW_D || flag == FTW_DP)
		chmod(p, 0755);
	else if (flag == FTW_F)
		chmod(p, 0644);
	return 0; /* symlinks (FTW_SL) are left alone: FTW_PHYS never follows them */
}

/* /proc/PID/comm == name, and the process is not a zombie. */
static bool proc_is(pid_t pid, const char *name)
{
	char p[64], buf[256];
	snprintf(p, sizeof(p), "/proc/%d/stat", (int)pid);
	FILE *f = fopen(p, "r");
	if (!f)
		return false;
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	fclose(f);
	buf[n] = '\0';
	char *open = strchr(buf, '('), *close = strrchr(buf, ')');
	if (!open || !close || close < open || close[1] != ' ')
		return false;
	*close = '\0';
	return strncmp(open + 1, name, 15) == 0 && close[2] != 'Z';
}

/* lttng_stop_tracing() polls for pending data every 200 ms; this polls every 5 ms
 * (bounded), which matters twice per run (the check in begin, and end). */
static int session_stop(const char *name)
{
	int ret = lttng_stop_tracing_no_wait(name);
	if (ret < 0)
		return ret;
	int64_t deadline = rtf_now_ns() + STOP_TIMEOUT_NS;
	for (;;) {
		ret = lttng_data_pending(name);
		if (ret <= 0)
			return ret;
		if (rtf_now_ns() > deadline)
			return -ETIMEDOUT;
		if (stopping())
			return -EINTR;
		sleep_ms(5);
	}
}

/* Destroy; with wait, until the daemon says it is done (lttng_destroy_session()
 * sleeps in steps). The daemon ends a session that has been started by rotating it
 * to a null trace chunk and checks that rotation every 500 ms, so a waiting destroy
 * takes about 500 ms. A run's end does not wait: by then its data is flushed
 * (session_stop), the trace read back and counted, and the daemon finishes the
 * rest on its own (or on its SIGTERM, stop_sessiond). */
static int session_destroy(const char *name, bool wait)
{
	struct lttng_destruction_handle *h = NULL;
	enum lttng_error_code ec = lttng_destroy_session_ext(name, &h);
	if (ec != LTTNG_OK)
		return -(int)ec;
	enum lttng_error_code result = LTTNG_OK;
	int rc = 0;
	if (wait && lttng_destruction_handle_wait_for_completion(
			    h, (int)(STOP_TIMEOUT_NS / RTF_NS_PER_MS)) !=
			    LTTNG_DESTRUCTION_HANDLE_STATUS_COMPLETED)
		rc = -ETIMEDOUT;
	else if (wait &&
		 lttng_destruction_handle_get_result(h, &result) ==
			 LTTNG_DESTRUCTION_HANDLE_STATUS_OK &&
		 result != LTTNG_OK)
		rc = -(int)result;
	lttng_destruction_handle_destroy(h);
	return rc;
}

/* lttng_strerror() for LTTng codes, strerror() for our own -ETIMEDOUT */
static const char *lttng_err(int ret)
{
	return ret == -ETIMEDOUT ? "timed out" : lttng_strerror(ret);
}

/* ---- the session daemon we may start ----------------------------------------- */

/* rtf_trace_hold_daemon: while g_hold_dir is set, a daemon a session starts gets its
 * pidfile there (not in the session's directory) and outlives the session, in
 * g_held_pid, for the next one; rtf_trace_release_daemon stops it. */
static char g_hold_dir[PATH_MAX];
static pid_t g_held_pid;

static int spawn_sessiond(struct rtf_trace_session *s, struct rtf_diag *diag)
{
	char pidfile[PATH_MAX + 32], pidarg[PATH_MAX + 48];
	snprintf(pidfile, sizeof(pidfile), "%s/.lttng-sessiond.pid",
		 g_hold_dir[0] ? g_hold_dir : s->dir);
	snprintf(pidarg, sizeof(pidarg), "--pidfile=%s", pidfile);
	unlink(pidfile);
	/* by absolute path only (rtf_helper.h): argv[0] holds a '/', so no PATH search */
	char prog[PATH_MAX];
	struct rtf_diag hd = { .msg = "" };
	int hrc = rtf_helper_path(RTF_HELPER_LTTNG_SESSIOND, prog, sizeof(prog), &hd);
	if (hrc == -ENOENT)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "no LTTng session daemon is running and no lttng-sessiond was "
				    "found when rtframe was built (install lttng-tools and rebuild, "
				    "set RTF_LTTNG_SESSIOND, or use --no-trace)");
	if (hrc < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "no LTTng session daemon is "
				    "running, and %s", hd.msg);
	char *argv[] = { prog, "--daemonize", "--no-kernel", pidarg, NULL };

	int errpipe[2];
	if (pipe2(errpipe, O_CLOEXEC) < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot start lttng-sessiond: "
				    "pipe: %s", strerror(errno));
	/* The runtime may block or catch signals; the daemon must start with defaults
	 * (SIGTERM is how we stop it), in its own process group (not hit by ^C). */
	const struct rtf__spawn_opts so = { .dir_fd = -1, .stderr_fd = errpipe[1],
					    .null_stdio = true, .detach = true };
	pid_t pid;
	int e = rtf__spawn(&so, argv, &pid);
	close(errpipe[1]);
	if (e != 0) {
		close(errpipe[0]);
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "no LTTng session daemon is running and 'lttng-sessiond' could "
				    "not be started: %s (install lttng-tools, or use --no-trace)",
				    strerror(e));
	}
	/* --daemonize: the launcher exits once the daemon is ready */
	int st = 0;
	bool exited = false;
	int64_t deadline = rtf_now_ns() + SESSIOND_TIMEOUT_NS;
	while (rtf_now_ns() < deadline && !stopping()) {
		pid_t w = waitpid(pid, &st, WNOHANG);
		if (w == pid || (w < 0 && errno == ECHILD)) {
			exited = true;
			if (w < 0)
				st = 0; /* SIGCHLD ignored by the caller: status unknown */
			break;
		}
		sleep_ms(10);
	}
	char err[512] = "";
	struct pollfd pfd = { .fd = errpipe[0], .events = POLLIN };
	size_t used = 0;
	while (used < sizeof(err) - 1 && poll(&pfd, 1, 100) > 0) {
		ssize_t n = read(errpipe[0], err + used, sizeof(err) - 1 - used);
		if (n <= 0)
			break;
		used += (size_t)n;
	}
	err[used] = '\0';
	close(errpipe[0]);
	for (char *p = err; *p; p++)
		if (*p == '\n' || *p == '\r')
			*p = used && p[1] ? ' ' : '\0';
	if (!exited) {
		kill(pid, SIGKILL);
		waitpid(pid, NULL, 0);
		unlink(pidfile);
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "lttng-sessiond --daemonize did not become ready within %d s%s%s",
				    (int)(SESSIOND_TIMEOUT_NS / RTF_NS_PER_S), err[0] ? ": " : "", err);
	}
	if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
		unlink(pidfile);
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "lttng-sessiond failed to start (%s %d)%s%s",
				    WIFEXITED(st) ? "exit status" : "signal",
				    WIFEXITED(st) ? WEXITSTATUS(st) : WTERMSIG(st), err[0] ? ": " : "",
				    err);
	}
	FILE *f = fopen(pidfile, "r");
	int dpid = 0;
	if (f) {
		if (fscanf(f, "%d", &dpid) != 1)
			dpid = 0;
		fclose(f);
	}
	unlink(pidfile);
	if (dpid <= 0 || !proc_is(dpid, "lttng-sessiond"))
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "lttng-sessiond started but its pid file %s was not usable",
				    pidfile);
	s->sessiond_pid = dpid;
	while (lttng_session_daemon_alive() != 1) {
		if (stopping())
			return rtf_diag_set(diag, -EINTR, NULL, 0, "interrupted");
		if (rtf_now_ns() > deadline)
			return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
					    "lttng-sessiond (pid %d) started but does not answer", dpid);
		sleep_ms(10);
	}
	return 0;
}

/* Stop the daemon pid that we started (only that one); own: the name of our session
 * whose destruction was not waited for, which is not another's (NULL: none). Returns
 * a note or NULL. */
static const char *stop_daemon(pid_t pid, const char *own, char *note, size_t len)
{
	if (pid <= 0)
		return NULL;
	if (!proc_is(pid, "lttng-sessiond"))
		return NULL; /* already gone (killed during the run: reported elsewhere) */
	/* another program's session on it (a second rtframe run, a user's session):
	 * give it a moment to end, else leave the daemon to it */
	int n = 0;
	for (int i = 0; i < 300; i++) {
		struct lttng_session *list = NULL;
		int all = lttng_list_sessions(&list);
		n = 0; /* ours, whose destruction rtf_trace_end did not wait for, aside */
		for (int k = 0; k < all; k++)
			n += !own || strcmp(list[k].name, own) != 0;
		free(list);
		if (n <= 0)
			break;
		sleep_ms(10);
	}
	if (n > 0) {
		snprintf(note, len, "left the lttng-sessiond it started (pid %d) running: %d other "
			 "session(s) use it", (int)pid, n);
		return note;
	}
	kill(pid, SIGTERM);
	int64_t deadline = rtf_now_ns() + SESSIOND_TIMEOUT_NS;
	while (proc_is(pid, "lttng-sessiond") && rtf_now_ns() < deadline)
		sleep_ms(10);
	if (proc_is(pid, "lttng-sessiond")) {
		kill(pid, SIGKILL);
		snprintf(note, len, "lttng-sessiond (pid %d) ignored SIGTERM and was killed", (int)pid);
		return note;
	}
	return NULL;
}

/* The session's end: the daemon it started is stopped, or kept while one is held. */
static const char *stop_sessiond(struct rtf_trace_session *s, char *note, size_t len)
{
	pid_t pid = s->sessiond_pid;
	s->sessiond_pid = 0;
	if (pid > 0 && g_hold_dir[0]) {
		g_held_pid = pid;
		return NULL;
	}
	return stop_daemon(pid, s->name, note, len);
}

void rtf_trace_hold_daemon(const char *dir)
{
	if (!dir || !realpath(dir, g_hold_dir))
		g_hold_dir[0] = '\0';
}

const char *rtf_trace_release_daemon(char *note, size_t len)
{
	g_hold_dir[0] = '\0';
	pid_t pid = g_held_pid;
	g_held_pid = 0;
	return stop_daemon(pid, NULL, note, len);
}

/* ---- channel sizing ----------------------------------------------------------- */

static uint64_t pow2_at_least(double x)
{
	uint64_t p = 1;
	while ((double)p < x && p < (UINT64_C(1) << 40))
		p <<= 1;
	return p;
}

/* Per-CPU buffer = 16 sub-buffers. It must absorb what one CPU can produce while
 * the consumer daemon lags, with a factor 2 of margin: one second of the whole
 * set's events (all tasks may share one CPU), or the whole run when that is less.
 * Floor: 64 KiB sub-buffers (1 MiB per CPU, what every set below 4096 events/s
 * gets). Measured basis (a 2-core VM; one thread emitting job events, so one CPU's
 * buffer takes them all): 1 MiB per CPU lost no event at sustained rates of
 * 7 k, 46 k, 100 k and about 300 k events/s (groups of 10-64 events between
 * sleeps, 2-9 s each), i.e. 70 times the highest rate it is given; it lost
 * events only in an unpaced burst (50 k events at about 3 M events/s, 7 k of them
 * discarded, while bursts of 20 k and 200 k lost none), a rate no job set
 * reaches. Real runs: bench/configs/tasks100.yaml (5 s) and trace-cost.yaml
 * (10 s, 1950 events/s) discarded none. The earlier floor of 1 MiB
 * sub-buffers above 1000 events/s (16 MiB per CPU) came from the default
 * channel (4 x 512 KiB) losing at high rates, which this rule's 16 sub-buffers
 * sized from the rate do not; it made a 100-task set at 2929 events/s lock 32 MiB
 * of buffers where 2 MiB holds 3.5 s of its events.
 * Ceiling: 16 MiB sub-buffers. */
#define SUBBUF_FLOOR (UINT64_C(64) << 10)
static void size_channel(double rate, int64_t duration_ns, uint64_t *subbuf, uint64_t *num)
{
	double dur_s = duration_ns > 0 ? (double)duration_ns / 1e9 : 60.0;
	double window = rate * EV_BYTES * 1.0, whole = rate * EV_BYTES * (dur_s + 1.0);
	double need = 2.0 * (window < whole ? window : whole);
	uint64_t sb = pow2_at_least(need / 16.0);
	if (sb < SUBBUF_FLOOR)
		sb = SUBBUF_FLOOR;
	if (sb > UINT64_C(16) << 20)
		sb = UINT64_C(16) << 20;
	*subbuf = sb;
	*num = 16;
}

static double set_event_rate(const struct rtf_taskset *set)
{
	double r = 0;
	for (unsigned i = 0; set && i < set->n_tasks; i++)
		if (set->tasks[i].period_ns > 0)
			r += 1e9 / (double)set->tasks[i].period_ns;
	return r;
}

/* ---- contexts ----------------------------------------------------------------- */

static int context_parse(const char *name, struct lttng_event_context *ctx)
{
	memset(ctx, 0, sizeof(*ctx));
	static const struct {
		const char *name;
		enum lttng_event_context_type type;
		uint32_t perf_type;
		uint64_t perf_config;
	} tab[] = { /* every LTTNG_EVENT_CONTEXT_PERF_* may leave the channel recording
		     * nothing (see context_may_record_nothing) */
		{ "vpid", LTTNG_EVENT_CONTEXT_VPID, 0, 0 },
		{ "vtid", LTTNG_EVENT_CONTEXT_VTID, 0, 0 },
		{ "procname", LTTNG_EVENT_CONTEXT_PROCNAME, 0, 0 },
		{ "pthread_id", LTTNG_EVENT_CONTEXT_PTHREAD_ID, 0, 0 },
		{ "ip", LTTNG_EVENT_CONTEXT_IP, 0, 0 },
		/* perf_event_attr type 0 = PERF_TYPE_HARDWARE, 1 = PERF_TYPE_SOFTWARE */
		{ "perf:thread:cpu-cycles", LTTNG_EVENT_CONTEXT_PERF_THREAD_COUNTER, 0, 0 },
		{ "perf:thread:instructions", LTTNG_EVENT_CONTEXT_PERF_THREAD_COUNTER, 0, 1 },
		{ "perf:thread:cache-misses", LTTNG_EVENT_CONTEXT_PERF_THREAD_COUNTER, 0, 3 },
		{ "perf:thread:page-fault", LTTNG_EVENT_CONTEXT_PERF_THREAD_COUNTER, 1, 2 },
	};
	for (size_t i = 0; i < sizeof(tab) / sizeof(tab[0]); i++) {
		if (strcmp(tab[i].name, name) != 0)
			continue;
		ctx->ctx = tab[i].type;
		if (tab[i].type == LTTNG_EVENT_CONTEXT_PERF_THREAD_COUNTER) {
			ctx->u.perf_counter.type = tab[i].perf_type;
			ctx->u.perf_counter.config = tab[i].perf_config;
			snprintf(ctx->u.perf_counter.name, sizeof(ctx->u.perf_counter.name), "%s",
				 name + strlen("perf:"));
			for (char *p = ctx->u.perf_counter.name; *p; p++)
				if (*p == ':' || *p == '-')
					*p = '_';
		}
		return 0;
	}
	return -EINVAL;
}

/* Whether one of the contexts of the comma-separated list may leave the channel
 * recording nothing in this process: a perf counter the machine cannot provide (a
 * hardware counter in a VM) makes LTTng-UST fail the channel's set-up in the
 * process, which then records nothing and says nothing. */
static bool context_may_record_nothing(const char *list)
{
	char buf[512], *save = NULL;
	snprintf(buf, sizeof(buf), "%s", list ? list : "");
	for (char *c = strtok_r(buf, ",", &save); c; c = strtok_r(NULL, ",", &save)) {
		struct lttng_event_context ctx;
		if (context_parse(c, &ctx) == 0 &&
		    ctx.ctx == LTTNG_EVENT_CONTEXT_PERF_THREAD_COUNTER)
			return true;
	}
	return false;
}

static int add_context(struct rtf_trace_session *s, const char *name, struct rtf_diag *diag)
{
	struct lttng_event_context ctx;
	if (context_parse(name, &ctx) < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "unknown LTTng context '%s' (known: vpid, vtid, procname, "
				    "pthread_id, ip, perf:thread:cpu-cycles, perf:thread:instructions, "
				    "perf:thread:cache-misses, perf:thread:page-fault)", name);
	int ret = lttng_add_context(s->handle, &ctx, NULL, CHANNEL);
	if (ret < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "LTTng refused context '%s' on "
				    "channel %s: %s", name, CHANNEL, lttng_strerror(ret));
	return 0;
}

/* ---- begin -------------------------------------------------------------------- */

/* Wait until this process is registered with the session daemon and its rtframe
 * tracepoints are enabled by the session. Registration may take a while (the
 * listener thread retries); once registered, enabling follows within milliseconds
 * unless the session's channel could not be set up in this process. */
static int wait_registered(struct rtf_trace_session *s, struct rtf_diag *diag)
{
	pid_t me = getpid();
	int64_t registered_at = 0, now;
	int64_t deadline = rtf_now_ns() + REGISTER_TIMEOUT_NS;
	for (;;) {
		if (!registered_at) {
			struct lttng_event *ev = NULL;
			int n = lttng_list_tracepoints(s->handle, &ev);
			for (int i = 0; i < n; i++)
				if (ev[i].pid == me && strncmp(ev[i].name, "rtframe:", 8) == 0)
					registered_at = rtf_now_ns();
			free(ev);
		}
		if (registered_at && tp()->enabled(RTF_TP_EV_SESSION_CHECK) &&
		    tp()->enabled(RTF_TP_EV_JOB))
			return 0;
		now = rtf_now_ns();
		if (now > deadline || (registered_at && now - registered_at > ENABLE_TIMEOUT_NS))
			break;
		if (stopping())
			return rtf_diag_set(diag, -EINTR, NULL, 0, "interrupted");
		sleep_ms(5);
	}
	if (registered_at)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "LTTng channel %s records nothing: this process registered with "
				    "lttng-sessiond but the session's channel could not be set up in "
				    "it, so its rtframe tracepoints stayed disabled (a context this "
				    "machine cannot provide, such as a hardware perf counter in a VM, "
				    "does this)", CHANNEL);
	return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
			    "this process (pid %d) did not register with lttng-sessiond within "
			    "%d s, so its events would be lost (a session daemon of another user, "
			    "or a different LTTNG_HOME?)", (int)me,
			    (int)(REGISTER_TIMEOUT_NS / RTF_NS_PER_S));
}

/* Prove the channel records: emit, stop (flushes), read back, start again. */
static int check_records(struct rtf_trace_session *s, struct rtf_diag *diag)
{
#if RTF_HAVE_BABELTRACE2
	uint64_t emitted = 0;
	struct rtf_trace_info info = { 0 };
	struct rtf_diag rd = { .msg = "" };
	for (int attempt = 0; attempt < 4; attempt++) {
		if (attempt > 0) {
			int ret = lttng_start_tracing(s->name);
			if (ret < 0)
				return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
						    "cannot restart LTTng session %s: %s", s->name,
						    lttng_strerror(ret));
			sleep_ms(20 * attempt);
		}
		for (int i = 0; i < 4; i++, emitted++)
			tp()->session_check(emitted);
		int ret = session_stop(s->name);
		if (ret < 0)
			return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
					    "cannot stop LTTng session %s: %s", s->name,
					    lttng_err(ret));
		rd.msg[0] = '\0';
		if (rtf_trace_count(s->dir, "rtframe:session_check", &info, &rd) == 0 &&
		    info.counted > 0)
			break;
	}
	if (info.counted == 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0,
				    "LTTng channel %s records nothing: %" PRIu64 " rtframe:session_check "
				    "events emitted, none in %s%s%s (a context this machine cannot "
				    "provide, such as a hardware perf counter in a VM, does this)",
				    CHANNEL, emitted, s->dir, rd.msg[0] ? ": " : "", rd.msg);
	int ret = lttng_start_tracing(s->name);
	if (ret < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot restart LTTng session %s: %s",
				    s->name, lttng_strerror(ret));
#else
	(void)s;
	(void)diag;
#endif
	return 0;
}

static void session_free(struct rtf_trace_session *s)
{
	if (!s)
		return;
	if (s->created)
		session_destroy(s->name, true);
	if (s->handle)
		lttng_destroy_handle(s->handle);
	char note[256];
	stop_sessiond(s, note, sizeof(note));
	free(s);
}

static int clear_old_trace(const char *dir, struct rtf_diag *diag)
{
	/* a previous trace in this directory (rtframe run --force) would be read as a
	 * second run: remove what lttng wrote there (ust/ and kernel/), nothing else */
	static const char *const subs[] = { "ust", "kernel" };
	for (size_t i = 0; i < 2; i++) {
		char p[PATH_MAX + 16];
		struct stat st;
		snprintf(p, sizeof(p), "%s/%s", dir, subs[i]);
		if (lstat(p, &st) != 0)
			continue;
		if (nftw(p, rm_entry, 16, FTW_DEPTH | FTW_PHYS) != 0)
			return rtf_diag_set(diag, RTF_E_TRACING, p, 0,
					    "cannot remove the previous trace: %s", strerror(errno));
	}
	return 0;
}

/* Record this process only (the session's vpid tracker). */
static int session_track_self(struct rtf_trace_session *s, struct rtf_diag *diag)
{
	struct lttng_process_attr_tracker_handle *th = NULL;
	enum lttng_error_code ec = lttng_session_get_tracker_handle(
		s->name, LTTNG_DOMAIN_UST, LTTNG_PROCESS_ATTR_VIRTUAL_PROCESS_ID, &th);
	if (ec != LTTNG_OK ||
	    lttng_process_attr_tracker_handle_set_tracking_policy(th, LTTNG_TRACKING_POLICY_INCLUDE_SET) !=
		    LTTNG_PROCESS_ATTR_TRACKER_HANDLE_STATUS_OK ||
	    lttng_process_attr_virtual_process_id_tracker_handle_add_pid(th, getpid()) !=
		    LTTNG_PROCESS_ATTR_TRACKER_HANDLE_STATUS_OK) {
		lttng_process_attr_tracker_handle_destroy(th);
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot restrict LTTng session "
				    "%s to this process (vpid tracker)", s->name);
	}
	lttng_process_attr_tracker_handle_destroy(th);
	return 0;
}

/* The discard-mode channel sized for the set's event rate, the rtframe:* events
 * and the contexts (vpid, vtid, procname, then rtf_trace_opts.extra_contexts). */
static int session_enable(struct rtf_trace_session *s, const struct rtf_taskset *set,
			  const struct rtf_trace_opts *opts, struct rtf_diag *diag)
{
	int rc;
	double rate = opts ? opts->events_per_sec : 0;
	double own = set_event_rate(set);
	if (own > rate)
		rate = own;
	size_channel(rate, opts && opts->duration_ns > 0 ? opts->duration_ns
							 : set ? set->duration_ns : 0,
		     &s->subbuf_size, &s->num_subbuf);
	/* The metadata channel first, so its attributes are ours: LTTng's defaults (two
	 * pages) plus a switch timer. Without one the consumer daemon is given the
	 * metadata only when the session stops, and that push waits for the consumer
	 * to have written it in steps of 200 ms (lttng-consumerd's metadata
	 * availability wait): every run's end took 200 ms longer. With it the consumer
	 * asks for the metadata itself within METADATA_TIMER_US of the start, and at
	 * the stop nothing is left to push. */
	struct lttng_channel *ch = lttng_channel_create(&s->dom);
	if (!ch)
		return rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
	snprintf(ch->name, sizeof(ch->name), "metadata");
	ch->attr.overwrite = 0;
	ch->attr.subbuf_size = (uint64_t)sysconf(_SC_PAGESIZE);
	ch->attr.num_subbuf = 2;
	ch->attr.switch_timer_interval = METADATA_TIMER_US;
	ch->attr.output = LTTNG_EVENT_MMAP;
	int ret = lttng_enable_channel(s->handle, ch);
	lttng_channel_destroy(ch);
	if (ret < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot create the LTTng "
				    "metadata channel of session %s: %s", s->name, lttng_strerror(ret));
	ch = lttng_channel_create(&s->dom);
	if (!ch)
		return rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
	snprintf(ch->name, sizeof(ch->name), "%s", CHANNEL);
	ch->attr.overwrite = 0; /* discard mode: a full buffer drops (and counts) events */
	ch->attr.subbuf_size = s->subbuf_size;
	ch->attr.num_subbuf = s->num_subbuf;
	ch->attr.output = LTTNG_EVENT_MMAP;
	ret = lttng_channel_set_blocking_timeout(ch, 0); /* never block a writer */
	if (ret == 0)
		ret = lttng_enable_channel(s->handle, ch);
	lttng_channel_destroy(ch);
	if (ret < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot create LTTng channel %s "
				    "(%" PRIu64 " x %" PRIu64 " KiB per CPU): %s", CHANNEL,
				    s->num_subbuf, s->subbuf_size >> 10, lttng_strerror(ret));
	struct lttng_event *ev = lttng_event_create();
	if (!ev)
		return rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
	ev->type = LTTNG_EVENT_TRACEPOINT;
	ev->loglevel_type = LTTNG_EVENT_LOGLEVEL_ALL;
	snprintf(ev->name, sizeof(ev->name), "rtframe:*");
	ret = lttng_enable_event_with_exclusions(s->handle, ev, CHANNEL, NULL, 0, NULL);
	lttng_event_destroy(ev);
	if (ret < 0)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot enable events rtframe:* "
				    "in LTTng session %s: %s", s->name, lttng_strerror(ret));
	static const char *const contexts[] = { "vpid", "vtid", "procname" };
	for (size_t i = 0; i < sizeof(contexts) / sizeof(contexts[0]); i++)
		if ((rc = add_context(s, contexts[i], diag)) < 0)
			return rc;
	if (opts && opts->extra_contexts) {
		char buf[512], *save = NULL;
		snprintf(buf, sizeof(buf), "%s", opts->extra_contexts);
		for (char *c = strtok_r(buf, ",", &save); c; c = strtok_r(NULL, ",", &save))
			if ((rc = add_context(s, c, diag)) < 0)
				return rc;
	}
	return 0;
}

static int trace_begin(const struct rtf_taskset *set, const char *dir,
		       const struct rtf_trace_opts *opts, struct rtf_trace_session **sess,
		       struct rtf_diag *diag);

int rtf_trace_begin(const struct rtf_taskset *set, const char *dir,
		    const struct rtf_trace_opts *opts, struct rtf_trace_session **sess,
		    struct rtf_diag *diag)
{
	*sess = NULL;
	int lrc = tp_load(diag);
	if (lrc < 0)
		return lrc;
	g_n_tasks = set ? set->n_tasks : 0;
	g_external = opts && opts->external;
	if (g_external)
		return 0;
	g_stop = opts ? opts->stop : NULL;
	int brc = trace_begin(set, dir, opts, sess, diag);
	g_stop = NULL;
	return brc;
}

static int trace_begin(const struct rtf_taskset *set, const char *dir,
		       const struct rtf_trace_opts *opts, struct rtf_trace_session **sess,
		       struct rtf_diag *diag)
{
	if (!dir || !*dir)
		return rtf_diag_set(diag, -EINVAL, NULL, 0, "no trace directory given");
	/* liblttng-ctl is loaded here, on first use (lttng_ctl_lazy.h): one that cannot
	 * be is named before anything is created */
	const char *ctl_err = rtf__lttng_ctl_error();
	if (ctl_err)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot control an LTTng "
				    "session: %s", ctl_err);

	struct rtf_trace_session *s = calloc(1, sizeof(*s));
	struct job_count *counts = calloc(g_n_tasks ? g_n_tasks : 1, sizeof(*counts));
	free(g_end_jobs);
	g_end_jobs = calloc(g_n_tasks ? g_n_tasks : 1, sizeof(*g_end_jobs));
	if (!s || !counts || !g_end_jobs) {
		free(s);
		free(counts);
		return rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
	}
	int rc = mkdir_p(dir);
	if (rc < 0) {
		free(s);
		free(counts);
		return rtf_diag_set(diag, RTF_E_TRACING, dir, 0, "cannot create the trace "
				    "directory: %s", strerror(-rc));
	}
	if (!realpath(dir, s->dir)) {
		rc = rtf_diag_set(diag, RTF_E_TRACING, dir, 0, "%s", strerror(errno));
		goto fail;
	}
	if ((rc = clear_old_trace(s->dir, diag)) < 0)
		goto fail;
	snprintf(s->name, sizeof(s->name), "rtframe-%d-%u", (int)getpid(), g_seq++);

	int alive = lttng_session_daemon_alive();
	if (alive < 0) {
		rc = rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot ask whether an LTTng "
				  "session daemon runs: %s", lttng_strerror(alive));
		goto fail;
	}
	if (alive == 0) {
		struct rtf_diag sd = { .msg = "" };
		if ((rc = spawn_sessiond(s, &sd)) < 0) {
			/* another program may have started one at the same moment (two
			 * rtframe runs at once): wait for it to answer and use it; it is
			 * not ours to stop */
			int64_t until = rtf_now_ns() + SESSIOND_TIMEOUT_NS;
			while (lttng_session_daemon_alive() != 1 && rtf_now_ns() < until &&
			       !stopping())
				sleep_ms(10);
			if (lttng_session_daemon_alive() != 1) {
				rtf_diag_set(diag, rc, NULL, 0, "%s", sd.msg);
				goto fail;
			}
			s->sessiond_pid = 0;
		}
	}

	struct lttng_session_descriptor *desc = lttng_session_descriptor_local_create(s->name, s->dir);
	if (!desc) {
		rc = rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
		goto fail;
	}
	enum lttng_error_code ec = lttng_create_session_ext(desc);
	lttng_session_descriptor_destroy(desc);
	if (ec != LTTNG_OK) {
		rc = rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot create LTTng session %s "
				  "writing to %s: %s", s->name, s->dir, lttng_strerror(-(int)ec));
		goto fail;
	}
	s->created = true;
	s->dom.type = LTTNG_DOMAIN_UST;
	s->dom.buf_type = LTTNG_BUFFER_PER_UID;
	if (!(s->handle = lttng_create_handle(s->name, &s->dom))) {
		rc = rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
		goto fail;
	}

	if ((rc = session_track_self(s, diag)) < 0 ||
	    (rc = session_enable(s, set, opts, diag)) < 0)
		goto fail;
	int ret;
	if ((ret = lttng_start_tracing(s->name)) < 0) {
		rc = rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot start LTTng session %s: %s",
				  s->name, lttng_strerror(ret));
		goto fail;
	}
	s->started = true;
	if ((rc = wait_registered(s, diag)) < 0 ||
	    (context_may_record_nothing(opts ? opts->extra_contexts : NULL) &&
	     (rc = check_records(s, diag)) < 0))
		goto fail;

	__atomic_store_n(&g_other_count, 0, __ATOMIC_RELAXED);
	g_n_counts = g_n_tasks;
	__atomic_store_n(&g_counts, counts, __ATOMIC_RELEASE);
	*sess = s;
	return 0;
fail:
	free(counts);
	session_free(s);
	if (stopping())
		return -EINTR;
	return rc < 0 ? rc : RTF_E_TRACING;
}

/* ---- end ---------------------------------------------------------------------- */

static void add_warning(struct rtf_trace_stats *st, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static void add_warning(struct rtf_trace_stats *st, const char *fmt, ...)
{
	size_t used = strlen(st->warning);
	if (used + 3 >= sizeof(st->warning))
		return;
	if (used)
		used += (size_t)snprintf(st->warning + used, sizeof(st->warning) - used, "; ");
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(st->warning + used, sizeof(st->warning) - used, fmt, ap);
	va_end(ap);
}

int rtf_trace_end(struct rtf_trace_session *s, struct rtf_trace_stats *stats)
{
	struct rtf_trace_stats local;
	struct rtf_trace_stats *st = stats ? stats : &local;
	memset(st, 0, sizeof(*st));
	struct job_count *counts = __atomic_exchange_n(&g_counts, NULL, __ATOMIC_ACQ_REL);
	uint64_t emitted = __atomic_load_n(&g_other_count, __ATOMIC_RELAXED);
	for (uint32_t i = 0; counts && i < g_n_counts; i++)
		emitted += counts[i].n;
	free(counts);
	if (!s) {
		if (g_external) {
			st->complete = tp() && tp()->enabled(RTF_TP_EV_JOB);
			if (!st->complete)
				add_warning(st, "--trace-external: no LTTng session had rtframe:job "
					    "enabled at the end of the run; events may not have been "
					    "recorded");
		}
		g_external = false;
		return 0;
	}
	st->complete = true;
	bool alive = lttng_session_daemon_alive() == 1;
	if (!alive) {
		st->complete = false;
		add_warning(st, "the LTTng session daemon vanished during the run: the trace in %s "
			    "is incomplete (instances.csv is not affected)", s->dir);
	} else {
		int ret = session_stop(s->name); /* waits until the data is flushed */
		if (ret < 0) {
			st->complete = false;
			add_warning(st, "cannot stop LTTng session %s: %s; trace incomplete",
				    s->name, lttng_err(ret));
		}
		struct lttng_channel *ch = NULL;
		int n = lttng_list_channels(s->handle, &ch);
		bool found = false;
		for (int i = 0; i < n; i++) {
			if (strcmp(ch[i].name, CHANNEL) != 0)
				continue;
			found = true;
			if (lttng_channel_get_discarded_event_count(&ch[i], &st->discarded) < 0 ||
			    lttng_channel_get_lost_packet_count(&ch[i], &st->lost_packets) < 0) {
				st->complete = false;
				add_warning(st, "LTTng did not report the discarded-event count");
			}
		}
		free(ch);
		if (!found) {
			st->complete = false;
			add_warning(st, "LTTng session %s lost its channel %s: %s", s->name, CHANNEL,
				    n < 0 ? lttng_strerror(n) : "not listed");
		}
		if (st->discarded || st->lost_packets) {
			st->complete = false;
			add_warning(st, "LTTng discarded %" PRIu64 " events and lost %" PRIu64
				    " packets (%" PRIu64 " x %" PRIu64 " KiB per CPU): trace incomplete",
				    st->discarded, st->lost_packets, s->num_subbuf,
				    s->subbuf_size >> 10);
		}
	}
#if RTF_HAVE_BABELTRACE2
	/* end to end: every job event emitted must be in the trace */
	if (st->complete) {
		struct rtf_trace_info info;
		struct rtf_diag rd = { .msg = "" };
		if (rtf_trace_count(s->dir, "rtframe:job", &info, &rd) < 0) {
			st->complete = false;
			add_warning(st, "the trace cannot be read back: %s", rd.msg);
		} else if (info.counted == 0 && emitted > 0) {
			st->complete = false;
			add_warning(st, "LTTng channel %s recorded nothing: the trace holds none of "
				    "the %" PRIu64 " job events emitted", CHANNEL, emitted);
		} else if (info.counted != emitted) {
			st->complete = false;
			add_warning(st, "the trace holds %" PRIu64 " of %" PRIu64 " job events",
				    info.counted, emitted);
		} else if (info.discarded_events || info.discarded_packets) {
			st->complete = false;
			add_warning(st, "the trace reports %" PRIu64 " discarded events",
				    info.discarded_events + info.discarded_packets);
		}
	}
#endif
	if (alive) {
		int ret = session_destroy(s->name, false);
		if (ret < 0)
			add_warning(st, "cannot destroy LTTng session %s: %s", s->name,
				    lttng_err(ret));
	}
	s->created = false;
	nftw(s->dir, chmod_entry, 16, FTW_PHYS);
	char note[256];
	const char *msg = stop_sessiond(s, note, sizeof(note));
	if (msg)
		add_warning(st, "%s", msg);
	session_free(s);
	return 0;
}

/* ---- events (any thread; real-time safe) -------------------------------------- */

void rtf_trace_run_begin(const char *set_name, const char *scheduler, int64_t duration_ns,
			 int64_t t0_ns)
{
	const struct rtf_tp_ops *t = tp();
	if (t)
		t->run_begin(set_name ? set_name : "", scheduler ? scheduler : "", duration_ns,
			     g_n_tasks, t0_ns);
}

/* Called by the main thread after the last join (no job event can follow): the
 * per-task counts of the job events emitted go with it (see rtf_tp.h). */
void rtf_trace_run_end(const char *set_name, uint64_t jobs, uint64_t misses, int interrupted)
{
	const struct rtf_tp_ops *t = tp();
	if (!t)
		return;
	struct job_count *counts = __atomic_load_n(&g_counts, __ATOMIC_ACQUIRE);
	uint32_t n = 0;
	if (counts && g_end_jobs && g_n_counts <= RTF_TP_MAX_TASK_JOBS &&
	    __atomic_load_n(&g_other_count, __ATOMIC_RELAXED) == 0) {
		n = g_n_counts;
		for (uint32_t i = 0; i < n; i++)
			g_end_jobs[i] = __atomic_load_n(&counts[i].n, __ATOMIC_RELAXED);
	}
	static const uint64_t none[1];
	t->run_end(set_name ? set_name : "", jobs, misses, (int32_t)interrupted, n,
		   n ? g_end_jobs : none);
}

void rtf_trace_task(uint32_t task_id, const struct rtf_task *task)
{
	const struct rtf_tp_ops *t = tp();
	if (!t)
		return;
	struct rtf_tp_task_attr a = {
		.period_ns = task->period_ns,
		.deadline_ns = task->deadline_ns,
		.wcet_ns = task->wcet_ns,
		.offset_ns = task->offset_ns,
		.policy = task->as.policy,
		.priority = task->as.priority,
		.nice = task->as.nice,
		.cpu = task->as.cpu,
	};
	t->task(task_id, task->name ? task->name : "",
		task->kind && task->kind->name ? task->kind->name : "", &a);
}

void rtf_trace_job(uint32_t task_id, int64_t job, int64_t l, int64_t s, int64_t f, int64_t c,
		   int64_t d, int32_t cpu, const int64_t *origin, uint32_t n_origin)
{
	const struct rtf_tp_ops *t = tp();
	if (!t)
		return;
	/* int64_t and uint64_t share size and representation: -1 reads as UINT64_MAX.
	 * No stamps is written as the one stamp -1, never as an empty sequence: babeltrace2's
	 * ctf plugin read past an empty origin_ns (a SEGV seen in the ASan build); the
	 * reader (tcc/trace_reader.c) takes [-1] back as no stamps. */
	static const uint64_t no_origin = UINT64_MAX;
	const uint64_t *o = (const uint64_t *)(const void *)origin;
	if (n_origin == 0) {
		o = &no_origin;
		n_origin = 1;
	}
	t->job(task_id, job, l, s, f, c, d, cpu, o, n_origin);
	struct job_count *counts = __atomic_load_n(&g_counts, __ATOMIC_ACQUIRE);
	if (!counts)
		return;
	if (task_id < g_n_counts) /* one thread per task: a single writer per slot */
		__atomic_store_n(&counts[task_id].n, counts[task_id].n + 1, __ATOMIC_RELAXED);
	else
		__atomic_fetch_add(&g_other_count, 1, __ATOMIC_RELAXED);
}

void rtf_trace_overrun(uint32_t task_id, int64_t job, int64_t lateness_ns)
{
	const struct rtf_tp_ops *t = tp();
	if (t)
		t->overrun(task_id, job, lateness_ns);
}

void rtf_trace_skip(uint32_t task_id, int64_t job, int64_t skipped)
{
	const struct rtf_tp_ops *t = tp();
	if (t)
		t->skip(task_id, job, skipped);
}

void rtf_trace_lock(enum rtf_trace_lock_event ev, uint32_t task_id, int64_t job,
		    const char *resource, int64_t t_ns)
{
	const struct rtf_tp_ops *t = tp();
	if (!t)
		return;
	t->lock(ev == RTF_TRACE_LOCK_REQUEST   ? RTF_TP_LOCK_REQUEST
		: ev == RTF_TRACE_LOCK_ACQUIRE ? RTF_TP_LOCK_ACQUIRE
					       : RTF_TP_LOCK_RELEASE,
		task_id, job, resource, t_ns);
}

/* ---- names, stale sessions, buffer sizes --------------------------------------- */

const char *rtf_trace_session_name(const struct rtf_trace_session *sess)
{
	return sess ? sess->name : "";
}

/* Whether process pid's command line has the argument arg. */
static bool cmdline_has(pid_t pid, const char *arg)
{
	char p[64], cmd[8192];
	snprintf(p, sizeof(p), "/proc/%d/cmdline", (int)pid);
	FILE *f = fopen(p, "re");
	if (!f)
		return false;
	size_t n = fread(cmd, 1, sizeof(cmd) - 1, f);
	fclose(f);
	cmd[n] = '\0';
	for (size_t i = 0; i < n; i += strlen(cmd + i) + 1)
		if (strcmp(cmd + i, arg) == 0)
			return true;
	return false;
}

/* The lttng-sessiond a dead run started: spawn_sessiond gave it the pidfile
 * TRACE_DIR/.lttng-sessiond.pid on its command line (the run removes the file once
 * it has read the pid, so the command line is what is left). Stopped, by its pid,
 * only when no session is left on it, as the run itself would have done at its end
 * (stop_sessiond). */
static void stop_dead_runs_sessiond(const char *trace_dir)
{
	/* the run's own (TRACE_DIR), or the one a multi-run command held for all its
	 * runs (rtf_trace_hold_daemon: in DIR, with the runs in DIR/RUN/trace) */
	char arg[PATH_MAX + 48], held[PATH_MAX + 48], up[PATH_MAX];
	snprintf(arg, sizeof(arg), "--pidfile=%s/.lttng-sessiond.pid", trace_dir);
	snprintf(up, sizeof(up), "%s", trace_dir);
	for (int i = 0; i < 2; i++) {
		char *slash = strrchr(up, '/');
		if (slash)
			*slash = '\0';
	}
	snprintf(held, sizeof(held), "--pidfile=%s/.lttng-sessiond.pid", up);
	DIR *d = opendir("/proc");
	if (!d)
		return;
	pid_t dpid = 0;
	struct dirent *e;
	while (!dpid && (e = readdir(d))) {
		char *end;
		long v = strtol(e->d_name, &end, 10);
		if (*end || v <= 1)
			continue;
		if (proc_is((pid_t)v, "lttng-sessiond") &&
		    (cmdline_has((pid_t)v, arg) || (up[0] && cmdline_has((pid_t)v, held))))
			dpid = (pid_t)v;
	}
	closedir(d);
	if (!dpid)
		return; /* the run used a daemon that was already running: not its own */
	struct lttng_session *list = NULL;
	int left = lttng_list_sessions(&list);
	free(list);
	if (left != 0)
		return; /* another program's session uses it (or it does not answer) */
	kill(dpid, SIGTERM);
	int64_t deadline = rtf_now_ns() + SESSIOND_TIMEOUT_NS;
	while (proc_is(dpid, "lttng-sessiond") && rtf_now_ns() < deadline)
		sleep_ms(10);
}

int rtf_trace_destroy_stale(const char *trace_dir, int pid, char *note, size_t len)
{
	if (note && len)
		note[0] = '\0';
	char want[PATH_MAX];
	if (!trace_dir || !realpath(trace_dir, want))
		return 0; /* no trace directory: no session can write there */
	if (lttng_session_daemon_alive() != 1)
		return 0;
	char prefix[32];
	if (pid > 0)
		snprintf(prefix, sizeof(prefix), "rtframe-%d-", pid);
	else
		snprintf(prefix, sizeof(prefix), "rtframe-");
	struct lttng_session *list = NULL;
	int n = lttng_list_sessions(&list);
	int destroyed = 0, rc = 0;
	for (int i = 0; i < n; i++) {
		if (strncmp(list[i].name, prefix, strlen(prefix)) != 0)
			continue;
		char have[PATH_MAX];
		if (!realpath(list[i].path, have) || strcmp(have, want) != 0)
			continue; /* another run's session: not ours to touch */
		session_stop(list[i].name); /* flushes the buffers into the trace */
		int ret = session_destroy(list[i].name, true);
		if (ret < 0) {
			if (note && len)
				snprintf(note, len, "cannot destroy LTTng session %s: %s", list[i].name,
					 lttng_err(ret));
			rc = RTF_E_TRACING;
			continue;
		}
		destroyed++;
	}
	free(list);
	if (rc == 0)
		stop_dead_runs_sessiond(want);
	nftw(want, chmod_entry, 16, FTW_PHYS);
	return rc < 0 ? rc : destroyed;
}

int rtf_trace_sweep_dead(FILE *msg)
{
	if (lttng_session_daemon_alive() != 1)
		return 0;
	struct lttng_session *list = NULL;
	int n = lttng_list_sessions(&list);
	int removed = 0;
	for (int i = 0; i < n; i++) {
		int pid;
		unsigned seq;
		char tail;
		if (sscanf(list[i].name, "rtframe-%d-%u%c", &pid, &seq, &tail) != 2)
			continue; /* not named by rtframe */
		uint64_t created = 0;
		if (lttng_session_get_creation_time(&list[i], &created) != LTTNG_OK)
			created = 0;
		if (!rtf_stale_pid_gone(pid, (int64_t)created))
			continue; /* a live run's session, or ours */
		session_stop(list[i].name); /* flushes what the buffers held into its trace */
		int ret = session_destroy(list[i].name, true);
		if (ret < 0) {
			if (msg)
				fprintf(msg, "rtframe: WARNING: cannot remove the stale LTTng session "
					     "%s (process %d is gone): %s\n",
					list[i].name, pid, lttng_err(ret));
			continue;
		}
		if (list[i].path[0] == '/')
			nftw(list[i].path, chmod_entry, 16, FTW_PHYS);
		removed++;
		if (msg)
			fprintf(msg, "rtframe: removed stale LTTng session %s (process %d is gone; "
				     "its trace: %s)\n",
				list[i].name, pid, list[i].path[0] ? list[i].path : "none");
	}
	free(list);
	return removed;
}

/* ---- LTTng-UST plugins named by the environment, and the provider module ------- */

/* liblttng-ust reads these in its constructor, which runs when tp_load() loads the
 * provider module, and dlopens the file named. Captured when the module is loaded
 * (or, in a process that never loads it, when first asked), so the summary says
 * what liblttng-ust saw. */
static struct ust_plugin {
	const char *what, *var, *init;
	bool set;
	char path[PATH_MAX];
} ust_plugins[] = {
	{ "clock", "LTTNG_UST_CLOCK_PLUGIN", "lttng_ust_clock_plugin_init", false, "" },
	{ "getcpu", "LTTNG_UST_GETCPU_PLUGIN", "lttng_ust_getcpu_plugin_init", false, "" },
};
#define N_UST_PLUGINS (sizeof(ust_plugins) / sizeof(ust_plugins[0]))
static bool ust_captured;

static void ust_plugins_capture(void)
{
	if (ust_captured)
		return;
	ust_captured = true;
	for (size_t i = 0; i < N_UST_PLUGINS; i++) {
		const char *v = getenv(ust_plugins[i].var);
		ust_plugins[i].set = v && *v;
		snprintf(ust_plugins[i].path, sizeof(ust_plugins[i].path), "%s",
			 ust_plugins[i].set ? v : "");
	}
}

int rtf_trace_env_check(struct rtf_diag *diag)
{
	if (geteuid() != 0 || rtf_helper_env_trusted())
		return 0;
	char named[2 * PATH_MAX + 64] = "";
	size_t used = 0;
	int found = 0;
	for (size_t i = 0; i < N_UST_PLUGINS; i++) {
		const char *v = getenv(ust_plugins[i].var);
		if (!v || !*v)
			continue;
		int w = snprintf(named + used, sizeof(named) - used, "%s%s=%s",
				 found ? " and " : "", ust_plugins[i].var, v);
		found++;
		if (w < 0 || (size_t)w >= sizeof(named) - used)
			break;
		used += (size_t)w;
	}
	if (!found)
		return 0;
	return rtf_diag_set(diag, -EPERM, NULL, 0,
			    "%s %s set; running as root, rtframe does not trace with plugins "
			    "named by the environment (unset the variable, give --no-trace, or "
			    "give --trust-env before the command to allow it)",
			    named, found > 1 ? "are" : "is");
}

/* The provider module's absolute path: the one built beside this program when it
 * runs from its build tree, else the installed one (never a path from the
 * environment, never a search). */
static void tp_module_path(char *buf, size_t len)
{
	char exe[PATH_MAX], root[PATH_MAX];
	ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
	if (n > 0 && realpath(RTF_TP_BUILD_ROOT, root)) {
		exe[n] = '\0';
		size_t rl = strlen(root);
		if (strncmp(exe, root, rl) == 0 && exe[rl] == '/') {
			snprintf(buf, len, "%s", RTF_TP_MODULE_BUILT);
			return;
		}
	}
	snprintf(buf, len, "%s", RTF_TP_MODULE_INSTALLED);
}

int rtf_trace_load(struct rtf_diag *diag)
{
	return tp_load(diag);
}

/* Load the provider module once, after rtf_trace_env_check. */
static int tp_load(struct rtf_diag *diag)
{
	if (tp())
		return 0;
	int rc = rtf_trace_env_check(diag);
	if (rc < 0)
		return rc;
	ust_captured = false;
	ust_plugins_capture(); /* what liblttng-ust is about to read */
	char path[PATH_MAX];
	tp_module_path(path, sizeof(path));
	void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!h)
		return rtf_diag_set(diag, RTF_E_TRACING, NULL, 0, "cannot load the LTTng-UST "
				    "provider module: %s", dlerror());
	const struct rtf_tp_ops *ops = dlsym(h, RTF_TP_OPS_SYMBOL);
	if (!ops || ops->abi != RTF_TP_ABI) {
		dlclose(h);
		return rtf_diag_set(diag, RTF_E_TRACING, path, 0, "not the LTTng-UST provider "
				    "module of this rtframe (no %s of ABI %d)", RTF_TP_OPS_SYMBOL,
				    RTF_TP_ABI);
	}
	/* never closed: liblttng-ust's threads and registrations stay with it */
	__atomic_store_n(&g_tp, ops, __ATOMIC_RELEASE);
	return 0;
}

/* Whether the plugin is in this process (RTLD_NOLOAD loads nothing) and, if so,
 * whether it has the init function liblttng-ust calls to install it. */
static void ust_plugin_state(const struct ust_plugin *pl, bool *loaded, bool *in_effect)
{
	*loaded = *in_effect = false;
	void *h = dlopen(pl->path, RTLD_LAZY | RTLD_NOLOAD);
	if (!h)
		return;
	*loaded = true;
	*in_effect = dlsym(h, pl->init) != NULL;
	dlclose(h);
}

void rtf_trace_ust_plugins_json(FILE *m)
{
	ust_plugins_capture();
	fputs("\"lttng_ust_plugins\":{", m);
	for (size_t i = 0; i < N_UST_PLUGINS; i++) {
		const struct ust_plugin *pl = &ust_plugins[i];
		fprintf(m, "%s\"%s\":", i ? "," : "", pl->what);
		if (!pl->set) {
			fputs("null", m);
			continue;
		}
		bool loaded, eff;
		ust_plugin_state(pl, &loaded, &eff);
		fputs("{\"variable\":", m);
		rtf_json_str(m, pl->var);
		fputs(",\"path\":", m);
		rtf_json_str(m, pl->path);
		fprintf(m, ",\"loaded\":%s,\"in_effect\":%s}", loaded ? "true" : "false",
			eff ? "true" : "false");
	}
	fputc('}', m);
}

int rtf_trace_ust_plugins_warning(char *buf, size_t len)
{
	size_t n = 0;
	int found = 0;
	if (len)
		buf[0] = '\0';
	ust_plugins_capture();
	for (size_t i = 0; i < N_UST_PLUGINS && len; i++) {
		const struct ust_plugin *pl = &ust_plugins[i];
		if (!pl->set)
			continue;
		bool loaded, eff;
		ust_plugin_state(pl, &loaded, &eff);
		int w = snprintf(buf + n, len - n, "%s%s=%s %s", found ? "; " : "", pl->var,
				 pl->path,
				 eff      ? "is in effect: the trace's timestamps or CPU numbers come "
					    "from it, not from LTTng-UST"
				 : loaded ? "was loaded (its constructor ran) but is not in effect"
					  : "was not loaded");
		found++;
		if (w < 0 || (size_t)w >= len - n)
			break;
		n += (size_t)w;
	}
	return found;
}

uint64_t rtf_trace_buffer_bytes(const struct rtf_taskset *set, int64_t duration_ns)
{
	uint64_t sb, num;
	size_channel(set_event_rate(set), duration_ns, &sb, &num);
	return sb * num;
}
