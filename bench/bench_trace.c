/* bench_trace.c - what LTTng tracing costs, and how fast traces are read back.
 *
 *   bench_trace [--quick] [--only event|reader|run|lttng-added|kernel|kernel-added|kernel-run] [--events N]
 *               [--rtframe PATH] [--config FILE] [--duration D] [--pairs P]
 *
 * Three measurements, each printed as one JSON line on stdout (medians over
 * repetitions, and the ratio or difference that matters), for bench/run.sh:
 *
 *   trace_event   raw cost of one rtf_trace_job() call: a tight loop of calls with
 *                 the session recording, minus the same loop with no session (the
 *                 disabled tracepoint's branch). The session is real: its own
 *                 lttng-sessiond if none runs, the channel rtframe sizes, and the
 *                 run must end with nothing discarded (reported).
 *   trace_reader  events per second decoding a trace of N job events into instance
 *                 records with rtframe's reader (rtf_trace_read: babeltrace2 graph,
 *                 records, sorting), against `babeltrace2 -c sink.utils.dummy` on
 *                 the same trace (decoding only); ratio = rtframe / babeltrace2.
 *   trace_added   what the LTTng job event adds to s - l and f - l of a job, measured
 *                 in one periodic SCHED_FIFO 80 loop (1 ms, about 10 us of work) whose
 *                 modes rotate every 25 jobs, the session recording throughout: off
 *                 (no event for the job) and on (rtf_trace_job() after f, as runs
 *                 do). response_added_p50_ns = p50(f - l) of on - of off. Needs root.
 *   trace_run     the same task set run with and without tracing (`rtframe run`,
 *                 then `--no-trace`, alternating, P pairs): per task the median
 *                 execution time c and response time f - l of its jobs; the added
 *                 cost per job is traced minus untraced (the tracepoint runs after
 *                 a job's f is taken, so this shows its indirect cost: cache,
 *                 consumer daemon interference). Needs root (real-time policies).
 *
 *   ktrace_job    what the kernel trace adds per job on the job path: the marker
 *                 the release loop writes (one "job" line after f: one write(2) to the
 *                 run's ftrace instance, recording) per job, CPU time of the writing
 *                 thread; the start-up cost (instance created, configured, started)
 *                 and the finish (trace.dat written, instance removed) of a short
 *                 recording; and the schedstat fallback (--kernel-trace off): one
 *                 pread of /proc/thread-self/schedstat and one getrusage(RUSAGE_THREAD)
 *                 per job, as the release loop does after f (and each alone).
 *                 Needs root (tracefs).
 *   ktrace_marker_forms
 *                 the marker forms against each other, per job, each in a fresh
 *                 recording instance (payloads of a typical job): three_text (release,
 *                 start, end: runs of two rounds ago), two_text (job, end: the runs
 *                 before this form), two_short (the same with 5-byte prefixes),
 *                 two_raw (trace_marker_raw, binary payloads), one_text (the job
 *                 marker with l, s, f after f: what runs write now) and devnull_write
 *                 (a write(2) of the same length to /dev/null: the system call's floor
 *                 on this machine).
 *   ktrace_added  what the kernel trace adds to s - l and f - l of a job, measured in
 *                 one periodic SCHED_FIFO 80 loop (1 ms, about 10 us of work) whose
 *                 modes rotate every 25 jobs: off (the instance not recording), on
 *                 (recording, the one marker after f), prev (recording, the two
 *                 markers of the form before) and schedstat (the fallback's reads
 *                 after f). response_added_p50_ns = p50(f - l) of a mode - of off.
 *                 Needs root.
 *   ktrace_run    as trace_run, with the kernel trace on against off (LTTng off in
 *                 both); response_added_ns is what the kernel trace (its events and
 *                 the marker) adds to f - l per job.
 *
 * Not a test: nothing is asserted; numbers depend on the machine.
 */
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <inttypes.h>
#include <spawn.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rtf_json.h"
#include "rtf_ktrace.h"
#include "rtf_record.h"
#include "rtf_time.h"
#include "rtf_trace.h"
#include "rtf_trace_read.h"

extern char **environ;

static bool g_locked;

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof(*v), cmp_double);
	return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

static int rm_entry(const char *p, const struct stat *st, int flag, struct FTW *ftw)
{
	return remove(p);
}

static void rm_tree(const char *p)
{
	nftw(p, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

/* a one-task set for the in-process measurements */
static struct rtf_task bench_task = { .name = "bench", .period_ns = RTF_NS_PER_MS,
				      .deadline_ns = RTF_NS_PER_MS, .cpu = -1,
				      .as = { .cpu = -1 } };
static struct rtf_taskset bench_set = { .name = "bench", .duration_ns = RTF_NS_PER_S,
					.scheduler = "other", .tasks = &bench_task,
					.n_tasks = 1 };

static int begin(const char *dir, double rate, struct rtf_trace_session **s)
{
	struct rtf_trace_opts o = { .events_per_sec = rate, .duration_ns = RTF_NS_PER_S };
	struct rtf_diag d = { .msg = "" };
	if (rtf_trace_begin(&bench_set, dir, &o, s, &d) < 0) {
		fprintf(stderr, "bench_trace: %s\n", d.msg);
		return -1;
	}
	rtf_trace_run_begin(bench_set.name, bench_set.scheduler, bench_set.duration_ns, rtf_now_ns());
	rtf_trace_task(0, &bench_task);
	return 0;
}

static void emit(int64_t first, int64_t n)
{
	for (int64_t k = first; k < first + n; k++)
		rtf_trace_job(0, k, k * 1000000, k * 1000000 + 5000, k * 1000000 + 250000,
			      240000 + (k & 1023), k * 1000000 + 1000000, (int32_t)(k & 1), NULL, 0);
}

/* CPU time of this thread per call (the consumer daemon, which empties the
 * buffers concurrently, may preempt the loop: that is not the call's cost), and
 * wall time per call */
static double loop_ns_per_event(int64_t first, int64_t n, double *wall)
{
	int64_t t = rtf_now_ns(), c = rtf_thread_cpu_ns();
	emit(first, n);
	double cpu = (double)(rtf_thread_cpu_ns() - c) / (double)n;
	*wall = (double)(rtf_now_ns() - t) / (double)n;
	return cpu;
}

static int bench_event(const char *tmp, bool quick)
{
	int reps = quick ? 5 : 11;
	int64_t n = quick ? 20000 : 100000;
	double traced[16], untraced[16], traced_wall[16], untraced_wall[16];
	/* untraced: no session, the tracepoint is disabled (a load and a branch) */
	for (int r = 0; r < reps; r++)
		untraced[r] = loop_ns_per_event(0, n, &untraced_wall[r]);
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/event", tmp);
	struct rtf_trace_session *s;
	if (begin(dir, (double)n * reps * 2, &s) < 0)
		return -1;
	for (int r = 0; r < reps; r++)
		traced[r] = loop_ns_per_event((int64_t)r * n, n, &traced_wall[r]);
	rtf_trace_run_end(bench_set.name, (uint64_t)(n * reps), 0, 0);
	struct rtf_trace_stats st;
	rtf_trace_end(s, &st);
	double t = median(traced, reps), u = median(untraced, reps);
	double tw = median(traced_wall, reps), uw = median(untraced_wall, reps);
	printf("{\"bench\":\"trace_event\",\"events_per_rep\":%" PRId64 ",\"reps\":%d,"
	       "\"traced_ns_per_event_p50\":%.1f,\"untraced_ns_per_event_p50\":%.2f,"
	       "\"added_ns_per_event\":%.1f,\"added_wall_ns_per_event\":%.1f,"
	       "\"memory_locked\":%s,\"discarded\":%" PRIu64 ",\"complete\":%s}\n",
	       n, reps, t, u, t - u, tw - uw, g_locked ? "true" : "false", st.discarded,
	       st.complete ? "true" : "false");
	fflush(stdout);
	return 0;
}

/* --- the marker forms measured against each other (bench_marker_forms) --------- */

enum { FORM_THREE_TEXT, FORM_TWO_TEXT, FORM_TWO_SHORT, FORM_TWO_RAW, FORM_ONE_TEXT,
       FORM_DEVNULL, FORM_N };
static const char *const form_names[FORM_N] = { "three_text", "two_text", "two_short",
						"two_raw", "one_text", "devnull_write" };

struct raw_job { /* trace_marker_raw: a 4-byte id, then the payload */
	uint32_t id;
	uint32_t idx;
	int64_t k, l;
};

/* One job's markers in form f (payloads of a typical job, formatted beforehand: the
 * kernel's cost, which depends on the count and the length, not the digits). Returns
 * the number of writes that failed (buffer full). */
static int form_job(int f, int fd, int raw_fd)
{
	static const char rel[] = "rtframe release 0 12345 123450000000";
	static const char sta[] = "rtframe start 0 12345";
	static const char job[] = "rtframe job 0 12345 123450000000";
	static const char one[] = "rtframe job 0 12345 123450000000 123450000035 123450000090";
	static const char end[] = "rtframe end 0 12345";
	static const char sjob[] = "rtf j 0 12345 123450000000";
	static const char send[] = "rtf e 0 12345";
	static const struct raw_job rj = { .id = 0x72746601, .idx = 0, .k = 12345,
					   .l = 123450000000 };
	static const struct raw_job re = { .id = 0x72746602, .idx = 0, .k = 12345 };
	int bad = 0;
#define W(fd_, p_, n_) (bad += write((fd_), (p_), (n_)) != (ssize_t)(n_))
	switch (f) {
	case FORM_THREE_TEXT:
		W(fd, rel, sizeof(rel) - 1);
		W(fd, sta, sizeof(sta) - 1);
		W(fd, end, sizeof(end) - 1);
		break;
	case FORM_TWO_TEXT:
		W(fd, job, sizeof(job) - 1);
		W(fd, end, sizeof(end) - 1);
		break;
	case FORM_TWO_SHORT:
		W(fd, sjob, sizeof(sjob) - 1);
		W(fd, send, sizeof(send) - 1);
		break;
	case FORM_TWO_RAW:
		W(raw_fd, &rj, sizeof(rj));
		W(raw_fd, &re, offsetof(struct raw_job, l));
		break;
	case FORM_ONE_TEXT:
	case FORM_DEVNULL:
		W(fd, one, sizeof(one) - 1);
		break;
	}
#undef W
	return bad;
}

/* Each form in a fresh instance (recording, as in a run), CPU time per job. */
static int bench_marker_forms(bool quick, const cpu_set_t *one)
{
	int reps = quick ? 3 : 7;
	int64_t jobs = 10000;
	double v[FORM_N][16];
	uint64_t failed = 0;
	for (int r = 0; r < reps; r++)
		for (int i = 0; i < FORM_N; i++) {
			int f = (i + r) % FORM_N; /* rotate the order, so drift hurts all alike */
			struct rtf_ktrace *kt = NULL;
			struct rtf_diag d = { .msg = "" };
			int fd = -1, raw_fd = -1;
			if (f == FORM_DEVNULL) {
				fd = open("/dev/null", O_WRONLY | O_CLOEXEC);
			} else {
				if (rtf_ktrace_start(&kt, one, 0, &d) < 0) {
					fprintf(stderr, "bench_trace: kernel trace: %s\n", d.msg);
					return -1;
				}
				char p[4200];
				snprintf(p, sizeof(p), "%s/trace_marker", rtf_ktrace_dir(kt));
				fd = open(p, O_WRONLY | O_CLOEXEC);
				snprintf(p, sizeof(p), "%s/trace_marker_raw", rtf_ktrace_dir(kt));
				raw_fd = open(p, O_WRONLY | O_CLOEXEC);
			}
			if (fd < 0 || (f == FORM_TWO_RAW && raw_fd < 0)) {
				fprintf(stderr, "bench_trace: cannot open the markers of %s\n",
					rtf_ktrace_dir(kt));
				return -1;
			}
			int64_t c = rtf_thread_cpu_ns();
			for (int64_t k = 0; k < jobs; k++)
				failed += (uint64_t)form_job(f, fd, raw_fd);
			v[f][r] = (double)(rtf_thread_cpu_ns() - c) / (double)jobs;
			close(fd);
			if (raw_fd >= 0)
				close(raw_fd);
			rtf_ktrace_destroy(kt);
		}
	printf("{\"bench\":\"ktrace_marker_forms\",\"reps\":%d,\"jobs_per_rep\":%" PRId64,
	       reps, jobs);
	for (int f = 0; f < FORM_N; f++)
		printf(",\"%s_ns_per_job_p50\":%.1f", form_names[f], median(v[f], reps));
	printf(",\"failed_writes\":%" PRIu64 "}\n", failed);
	fflush(stdout);
	return 0;
}

static int bench_kernel(const char *tmp, bool quick)
{
	int reps = quick ? 5 : 11;
	int64_t n = quick ? 20000 : 100000;
	double job[16], ss[16], start_ms[16], finish_ms[16];
	char path[4200];
	snprintf(path, sizeof(path), "%s/trace.dat", tmp);
	cpu_set_t one;
	CPU_ZERO(&one);
	CPU_SET(sched_getcpu() >= 0 ? sched_getcpu() : 0, &one);
	sched_setaffinity(0, sizeof(one), &one);
	uint64_t lost = 0;
	for (int r = 0; r < reps; r++) {
		struct rtf_ktrace *kt;
		struct rtf_diag d = { .msg = "" };
		int64_t t0 = rtf_now_ns();
		if (rtf_ktrace_start(&kt, &one, 0, &d) < 0) {
			fprintf(stderr, "bench_trace: kernel trace: %s\n", d.msg);
			return -1;
		}
		start_ms[r] = (double)(rtf_now_ns() - t0) / 1e6;
		rtf_ktrace_mark_t0(kt, t0);
		/* as many jobs as fit the default buffer without loss */
		int64_t jobs = n / 10, c = rtf_thread_cpu_ns();
		for (int64_t k = 0; k < jobs; k++) /* as the release loop writes it */
			rtf_ktrace_mark_job(kt, 0, k, k * 1000000, k * 1000000 + 35000,
					    k * 1000000 + 90000);
		job[r] = (double)(rtf_thread_cpu_ns() - c) / (double)jobs;
		struct rtf_ktrace_stats st;
		t0 = rtf_now_ns();
		if (rtf_ktrace_finish(kt, path, &st, &d) < 0)
			fprintf(stderr, "bench_trace: kernel trace: %s\n", d.msg);
		rtf_ktrace_destroy(kt);
		finish_ms[r] = (double)(rtf_now_ns() - t0) / 1e6;
		lost += st.lost;
		unlink(path);
	}
	/* the schedstat fallback: both reads per job, then each alone */
	double ss_pread[16], ss_rusage[16];
	int fd = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
	for (int r = 0; r < reps && fd >= 0; r++) {
		for (int which = 0; which < 3; which++) {
			int64_t c = rtf_thread_cpu_ns();
			for (int64_t k = 0; k < n; k++) {
				if (which != 2) {
					char b[96];
					ssize_t m = pread(fd, b, sizeof(b) - 1, 0);
					if (m > 0)
						b[m] = '\0';
				}
				if (which != 1) {
					struct rusage ru;
					getrusage(RUSAGE_THREAD, &ru);
				}
			}
			double v = (double)(rtf_thread_cpu_ns() - c) / (double)n;
			(which == 0 ? ss : which == 1 ? ss_pread : ss_rusage)[r] = v;
		}
	}
	if (fd >= 0)
		close(fd);
	printf("{\"bench\":\"ktrace_job\",\"reps\":%d,\"markers_ns_per_job_p50\":%.1f,"
	       "\"start_ms_p50\":%.2f,\"finish_ms_p50\":%.2f,\"lost\":%" PRIu64
	       ",\"schedstat_ns_per_job_p50\":%.1f,\"schedstat_pread_ns_p50\":%.1f,"
	       "\"getrusage_ns_p50\":%.1f,\"target_ns_per_job\":1000}\n",
	       reps, median(job, reps), median(start_ms, reps), median(finish_ms, reps), lost,
	       fd >= 0 ? median(ss, reps) : -1.0, fd >= 0 ? median(ss_pread, reps) : -1.0,
	       fd >= 0 ? median(ss_rusage, reps) : -1.0);
	fflush(stdout);
	return bench_marker_forms(quick, &one);
}

/* --- what the kernel trace adds to a job, interleaved (bench_kernel_added) ------ */

/* Modes of the periodic loop, rotated every BLOCK jobs so that drift of the machine
 * hits all alike: off (instance's tracing_on 0, no marker: what --kernel-trace off
 * costs, less the schedstat reads), on (recording, the one "job" marker after f: what
 * runs do), prev (recording, "job" before s and "end" after f: the form before this
 * one) and schedstat (not recording; the pread and getrusage after f of the fallback).
 * In the off and schedstat modes the instance's events still fire their probes into
 * a disabled buffer: the probe call, tens of ns, stays in both sides. */
enum { AM_OFF, AM_ON, AM_PREV, AM_SCHEDSTAT, AM_N };
static const char *const am_names[AM_N] = { "off", "on", "prev", "schedstat" };

static int cmp_i64(const void *a, const void *b)
{
	int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
	return (x > y) - (x < y);
}

static int64_t pct_i64(int64_t *v, size_t n, int p)
{
	if (!n)
		return -1;
	qsort(v, n, sizeof(*v), cmp_i64);
	size_t i = (size_t)((p * n + 99) / 100); /* nearest rank */
	return v[i ? i - 1 : 0];
}

static volatile uint64_t spin_sink;
static void spin(uint64_t iters)
{
	uint64_t x = 0;
	for (uint64_t i = 0; i < iters; i++)
		x += i * 2654435761u;
	spin_sink = x;
}

/* The interleaved loops' set-up: this thread pinned to its CPU (*one) at SCHED_FIFO
 * 80, and the spin iterations of about 10 us of work (a fixed count, not a clock). */
static int rt_loop_begin(const char *what, cpu_set_t *one, uint64_t *iters)
{
	CPU_ZERO(one);
	CPU_SET(sched_getcpu() >= 0 ? sched_getcpu() : 0, one);
	sched_setaffinity(0, sizeof(*one), one);
	struct sched_param sp = { .sched_priority = 80 };
	if (sched_setscheduler(0, SCHED_FIFO, &sp) < 0) {
		fprintf(stderr, "bench_trace: %s needs SCHED_FIFO (root): %s\n", what,
			strerror(errno));
		return -1;
	}
	*iters = 1000;
	for (;;) {
		int64_t c = rtf_thread_cpu_ns();
		spin(*iters);
		if (rtf_thread_cpu_ns() - c >= 10000)
			break;
		*iters *= 2;
	}
	return 0;
}

static void rt_loop_end(void)
{
	struct sched_param sp = { .sched_priority = 0 };
	sched_setscheduler(0, SCHED_OTHER, &sp);
}

/* Sleep to l (absolute CLOCK_MONOTONIC), as the release loop does. */
static void sleep_to(int64_t l)
{
	struct timespec ts = { .tv_sec = l / RTF_NS_PER_S, .tv_nsec = l % RTF_NS_PER_S };
	while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR)
		;
}

/* Each mode's release (s - l) and response (f - l) samples, room for jobs of each;
 * false when one could not be allocated (samples_free frees what was). */
static bool samples_alloc(int64_t **rel, int64_t **resp, int n_modes, int64_t jobs)
{
	bool ok = true;
	for (int m = 0; m < n_modes; m++) {
		rel[m] = calloc((size_t)jobs, sizeof(int64_t));
		resp[m] = calloc((size_t)jobs, sizeof(int64_t));
		ok = ok && rel[m] && resp[m];
	}
	return ok;
}

static void samples_free(int64_t **rel, int64_t **resp, int n_modes)
{
	for (int m = 0; m < n_modes; m++) {
		free(rel[m]);
		free(resp[m]);
	}
}

/* The modes' figures, as "NAME":{jobs, release and response p50 and p99}; sorts the
 * samples. */
static void print_modes(const char *const *names, int n_modes, int64_t **rel, int64_t **resp,
			const size_t *n, int64_t *f50)
{
	for (int m = 0; m < n_modes; m++) {
		int64_t r50 = pct_i64(rel[m], n[m], 50), r99 = pct_i64(rel[m], n[m], 99);
		f50[m] = pct_i64(resp[m], n[m], 50);
		int64_t f99 = pct_i64(resp[m], n[m], 99);
		printf(",\"%s\":{\"jobs\":%zu,\"release_p50_ns\":%" PRId64
		       ",\"release_p99_ns\":%" PRId64 ",\"response_p50_ns\":%" PRId64
		       ",\"response_p99_ns\":%" PRId64 "}",
		       names[m], n[m], r50, r99, f50[m], f99);
	}
}

static int bench_kernel_added(bool quick)
{
	const int64_t P = RTF_NS_PER_MS, BLOCK = 25;
	const int64_t jobs = quick ? 4000 : 20000; /* over all modes */
	cpu_set_t one;
	uint64_t iters;
	if (rt_loop_begin("kernel-added", &one, &iters) < 0)
		return -1;
	struct rtf_ktrace *kt = NULL;
	struct rtf_diag d = { .msg = "" };
	if (rtf_ktrace_start(&kt, &one, 0, &d) < 0) {
		fprintf(stderr, "bench_trace: kernel trace: %s\n", d.msg);
		return -1;
	}
	char p[4200];
	snprintf(p, sizeof(p), "%s/tracing_on", rtf_ktrace_dir(kt));
	int on_fd = open(p, O_WRONLY | O_CLOEXEC);
	snprintf(p, sizeof(p), "%s/trace_marker", rtf_ktrace_dir(kt));
	int mk_fd = open(p, O_WRONLY | O_CLOEXEC);
	int ss_fd = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
	int64_t *rel[AM_N], *resp[AM_N];
	size_t n[AM_N] = { 0 };
	bool have = samples_alloc(rel, resp, AM_N, jobs);
	if (on_fd < 0 || mk_fd < 0 || ss_fd < 0 || !have) {
		fprintf(stderr, "bench_trace: kernel-added: %s\n",
			have ? "cannot open the instance's files" : "out of memory");
		samples_free(rel, resp, AM_N);
		rtf_ktrace_destroy(kt);
		return -1;
	}
	static const char prev_job[] = "rtframe job 0 12345 123450000000";
	static const char prev_end[] = "rtframe end 0 12345";
	int mode = -1;
	const int64_t t0 = rtf_now_ns() + 10 * P;
	rtf_ktrace_mark_t0(kt, t0);
	for (int64_t k = 0; k < jobs; k++) {
		int want = (int)((k / BLOCK) % AM_N);
		if (want != mode) { /* between jobs, after the previous one's f */
			bool rec = want == AM_ON || want == AM_PREV;
			if (write(on_fd, rec ? "1" : "0", 1) != 1)
				fprintf(stderr, "bench_trace: tracing_on: %s\n", strerror(errno));
			mode = want;
		}
		const int64_t l = t0 + k * P;
		sleep_to(l);
		if (mode == AM_PREV && write(mk_fd, prev_job, sizeof(prev_job) - 1) < 0)
			spin_sink++;
		const int64_t s = rtf_now_ns();
		spin(iters);
		const int64_t f = rtf_now_ns();
		if (mode == AM_ON)
			rtf_ktrace_mark_job(kt, 0, k, l - t0, s - t0, f - t0);
		else if (mode == AM_PREV && write(mk_fd, prev_end, sizeof(prev_end) - 1) < 0)
			spin_sink++;
		else if (mode == AM_SCHEDSTAT) {
			char b[96];
			ssize_t r = pread(ss_fd, b, sizeof(b) - 1, 0);
			struct rusage ru;
			getrusage(RUSAGE_THREAD, &ru);
			spin_sink += (uint64_t)r + (uint64_t)ru.ru_nivcsw;
		}
		if (k >= BLOCK * AM_N) { /* the first round warms up */
			rel[mode][n[mode]] = s - l;
			resp[mode][n[mode]++] = f - l;
		}
	}
	rt_loop_end();
	close(on_fd); /* first: an open file of the instance keeps it from being removed */
	close(mk_fd);
	close(ss_fd);
	rtf_ktrace_destroy(kt); /* nothing written: the recording is not the point */
	int64_t f50[AM_N];
	printf("{\"bench\":\"ktrace_added\",\"period_ns\":%" PRId64 ",\"block\":%" PRId64
	       ",\"work_ns\":10000", P, BLOCK);
	print_modes(am_names, AM_N, rel, resp, n, f50);
	printf(",\"response_added_p50_ns\":{\"on\":%" PRId64 ",\"prev\":%" PRId64
	       ",\"schedstat\":%" PRId64 "},\"target_ns_per_job\":1000}\n",
	       f50[AM_ON] - f50[AM_OFF], f50[AM_PREV] - f50[AM_OFF],
	       f50[AM_SCHEDSTAT] - f50[AM_OFF]);
	fflush(stdout);
	samples_free(rel, resp, AM_N);
	return 0;
}

/* --- what the LTTng job event adds to a job, interleaved (bench_lttng_added) ----- */

/* Modes of the periodic loop, rotated every BLOCK jobs with the session recording
 * throughout: off (no event for the job: the job path of --no-trace, a disabled
 * tracepoint's branch aside) and on (rtf_trace_job() after f, with the fields a run
 * gives it). The session's daemons run in both modes; what their presence costs a
 * job is in trace_run (whole runs, traced against --no-trace), which is noise-bound. */
enum { LM_OFF, LM_ON, LM_N };
static const char *const lm_names[LM_N] = { "off", "on" };

static int bench_lttng_added(const char *tmp, bool quick)
{
	const int64_t P = RTF_NS_PER_MS, BLOCK = 25;
	const int64_t jobs = quick ? 4000 : 20000; /* over both modes */
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/lttng-added", tmp);
	struct rtf_trace_session *ses; /* made before the loop turns real-time */
	if (begin(dir, (double)RTF_NS_PER_S / (double)P, &ses) < 0)
		return -1;
	int64_t *rel[LM_N], *resp[LM_N];
	size_t n[LM_N] = { 0 };
	cpu_set_t one;
	uint64_t iters;
	int rc = -1;
	if (!samples_alloc(rel, resp, LM_N, jobs))
		fprintf(stderr, "bench_trace: lttng-added: out of memory\n");
	else
		rc = rt_loop_begin("lttng-added", &one, &iters);
	uint64_t emitted = 0;
	const int64_t t0 = rtf_now_ns() + 10 * P;
	for (int64_t k = 0; rc == 0 && k < jobs; k++) {
		const int mode = (int)((k / BLOCK) % LM_N);
		const int64_t l = t0 + k * P;
		sleep_to(l);
		const int64_t s = rtf_now_ns();
		spin(iters);
		const int64_t f = rtf_now_ns();
		const int cpu = sched_getcpu();
		if (mode == LM_ON) {
			rtf_trace_job(0, k, l - t0, s - t0, f - t0, f - s, l + P - t0, cpu, NULL, 0);
			emitted++;
		}
		if (k >= BLOCK * LM_N) { /* the first round warms up */
			rel[mode][n[mode]] = s - l;
			resp[mode][n[mode]++] = f - l;
		}
	}
	rt_loop_end();
	rtf_trace_run_end(bench_set.name, emitted, 0, 0);
	struct rtf_trace_stats st = { 0 };
	rtf_trace_end(ses, &st);
	rm_tree(dir);
	if (rc == 0) {
		int64_t f50[LM_N];
		printf("{\"bench\":\"trace_added\",\"period_ns\":%" PRId64 ",\"block\":%" PRId64
		       ",\"work_ns\":10000", P, BLOCK);
		print_modes(lm_names, LM_N, rel, resp, n, f50);
		printf(",\"response_added_p50_ns\":%" PRId64 ",\"events\":%" PRIu64
		       ",\"discarded\":%" PRIu64 ",\"complete\":%s,\"target_ns_per_job\":1000}\n",
		       f50[LM_ON] - f50[LM_OFF], emitted, st.discarded,
		       st.complete ? "true" : "false");
		fflush(stdout);
	}
	samples_free(rel, resp, LM_N);
	return rc;
}

static double run_cmd_s(char *const argv[])
{
	pid_t pid;
	posix_spawn_file_actions_t fa;
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
	posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
	int64_t t = rtf_now_ns();
	int e = posix_spawnp(&pid, argv[0], &fa, NULL, argv, environ);
	posix_spawn_file_actions_destroy(&fa);
	if (e != 0)
		return -1;
	int st = 0;
	waitpid(pid, &st, 0);
	if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
		return -1;
	return (double)(rtf_now_ns() - t) / 1e9;
}

static int bench_reader(const char *tmp, bool quick, int64_t n)
{
	if (n <= 0)
		n = quick ? 100000 : 1000000;
	int reps = quick ? 3 : 5;
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/reader", tmp);
	struct rtf_trace_session *s;
	if (begin(dir, (double)n, &s) < 0)
		return -1;
	emit(0, n);
	rtf_trace_run_end(bench_set.name, (uint64_t)n, 0, 0);
	struct rtf_trace_stats st;
	rtf_trace_end(s, &st);
	struct rtf_trace_info info;
	struct rtf_diag d = { .msg = "" };
	if (rtf_trace_count(dir, NULL, &info, &d) < 0) {
		fprintf(stderr, "bench_trace: %s\n", d.msg);
		return -1;
	}
	double ours[8], bt2[8];
	for (int r = 0; r < reps; r++) {
		struct rtf_recset rs;
		rtf_recset_init(&rs);
		int64_t t = rtf_now_ns();
		if (rtf_trace_read(dir, &rs, &d) < 0) {
			fprintf(stderr, "bench_trace: %s\n", d.msg);
			return -1;
		}
		ours[r] = (double)info.events / ((double)(rtf_now_ns() - t) / 1e9);
		rtf_recset_free(&rs);
		char *argv[] = { "babeltrace2", "-c", "sink.utils.dummy", dir, NULL };
		double sec = run_cmd_s(argv);
		if (sec <= 0) {
			fprintf(stderr, "bench_trace: babeltrace2 -c sink.utils.dummy %s failed\n", dir);
			return -1;
		}
		bt2[r] = (double)info.events / sec;
	}
	double o = median(ours, reps), b = median(bt2, reps);
	printf("{\"bench\":\"trace_reader\",\"events\":%" PRIu64 ",\"job_events\":%" PRId64
	       ",\"reps\":%d,\"rtframe_events_per_s_p50\":%.0f,"
	       "\"babeltrace2_dummy_events_per_s_p50\":%.0f,\"ratio\":%.3f,"
	       "\"trace_complete\":%s}\n",
	       info.events, n, reps, o, b, o / b, st.complete ? "true" : "false");
	fflush(stdout);
	return 0;
}

struct task_med {
	double exec, resp;
};

/* per-task medians of exec and response in run directory dir */
static int run_medians(const char *dir, struct rtf_recset *names, struct task_med *m, int max)
{
	char p[4400];
	if (snprintf(p, sizeof(p), "%s/instances.csv", dir) >= (int)sizeof(p))
		return -1;
	struct rtf_recset rs;
	struct rtf_diag d = { .msg = "" };
	rtf_recset_init(&rs);
	if (rtf_recset_read_csv(p, &rs, &d) < 0) {
		fprintf(stderr, "bench_trace: %s\n", d.msg);
		return -1;
	}
	for (unsigned t = 0; t < rs.n_tasks && (int)t < max; t++) {
		int ti = rtf_recset_task(names, rs.tasks[t]);
		if (ti < 0 || ti >= max)
			continue;
		struct rtf_task_stats ts;
		if (rtf_task_stats(&rs, t, &ts) == 0) {
			m[ti].exec = (double)ts.exec.p50;
			m[ti].resp = (double)ts.response.p50;
		}
	}
	rtf_recset_free(&rs);
	return 0;
}

#define MAX_TASKS 32
#define MAX_PAIRS 16

/* kernel: false compares LTTng on/off (kernel trace off in both), true compares the
 * kernel trace on/off (LTTng off in both) */
static int bench_run(const char *tmp, bool quick, const char *rtframe, const char *config,
		     const char *duration, int pairs, bool kernel)
{
	if (pairs <= 0)
		pairs = quick ? 2 : 5;
	if (pairs > MAX_PAIRS)
		pairs = MAX_PAIRS;
	if (!duration)
		duration = quick ? "2s" : "10s";
	struct rtf_recset names;
	rtf_recset_init(&names);
	static struct task_med med[2][MAX_PAIRS][MAX_TASKS];
	memset(med, 0, sizeof(med));
	for (int p = 0; p < pairs; p++) {
		for (int traced = 1; traced >= 0; traced--) {
			/* alternate which goes first, so drift hurts both alike */
			int which = (p % 2) ? !traced : traced;
			char dir[4200];
			if (snprintf(dir, sizeof(dir), "%s/run-%d-%s", tmp, p,
				     which ? "traced" : "untraced") >= (int)sizeof(dir))
				return -1;
			char *argv[] = { (char *)rtframe, "run", (char *)config, "--duration",
					 (char *)duration, "--out", dir, "--quiet", "--kernel-trace",
					 kernel ? (which ? "on" : "off") : "off",
					 kernel || !which ? "--no-trace" : NULL, NULL };
			if (run_cmd_s(argv) < 0) {
				fprintf(stderr, "bench_trace: %s run %s failed (root needed?)\n",
					rtframe, config);
				return -1;
			}
			if (run_medians(dir, &names, med[which][p], MAX_TASKS) < 0)
				return -1;
			rm_tree(dir);
		}
	}
	printf("{\"bench\":\"%s\",\"config\":", kernel ? "ktrace_run" : "trace_run");
	rtf_json_str(stdout, config);
	printf(",\"duration\":\"%s\",\"pairs\":%d,\"tasks\":[", duration, pairs);
	double sum_e = 0, sum_r = 0;
	for (unsigned t = 0; t < names.n_tasks && t < MAX_TASKS; t++) {
		double v[4][MAX_PAIRS];
		for (int p = 0; p < pairs; p++) {
			v[0][p] = med[1][p][t].exec;
			v[1][p] = med[0][p][t].exec;
			v[2][p] = med[1][p][t].resp;
			v[3][p] = med[0][p][t].resp;
		}
		double et = median(v[0], pairs), eu = median(v[1], pairs);
		double rt = median(v[2], pairs), ru = median(v[3], pairs);
		sum_e += et - eu;
		sum_r += rt - ru;
		printf("%s{\"task\":", t ? "," : "");
		rtf_json_str(stdout, names.tasks[t]);
		printf(",\"exec_p50_ns_traced\":%.0f,\"exec_p50_ns_untraced\":%.0f,"
		       "\"exec_added_ns\":%.0f,\"response_p50_ns_traced\":%.0f,"
		       "\"response_p50_ns_untraced\":%.0f,\"response_added_ns\":%.0f}",
		       et, eu, et - eu, rt, ru, rt - ru);
	}
	unsigned nt = names.n_tasks ? names.n_tasks : 1;
	printf("],\"exec_added_ns_per_job_mean_over_tasks\":%.0f,"
	       "\"response_added_ns_per_job_mean_over_tasks\":%.0f}\n",
	       sum_e / nt, sum_r / nt);
	fflush(stdout);
	rtf_recset_free(&names);
	return 0;
}

int main(int argc, char **argv)
{
	bool quick = false;
	const char *only = NULL, *rtframe = getenv("RTFRAME"), *config = NULL, *duration = NULL;
	int64_t events = 0;
	int pairs = 0;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (strcmp(a, "--quick") == 0)
			quick = true;
		else if (strcmp(a, "--only") == 0 && v)
			only = v, i++;
		else if (strcmp(a, "--events") == 0 && v)
			events = atoll(v), i++;
		else if (strcmp(a, "--rtframe") == 0 && v)
			rtframe = v, i++;
		else if (strcmp(a, "--config") == 0 && v)
			config = v, i++;
		else if (strcmp(a, "--duration") == 0 && v)
			duration = v, i++;
		else if (strcmp(a, "--pairs") == 0 && v)
			pairs = atoi(v), i++;
		else {
			fprintf(stderr, "usage: bench_trace [--quick] [--only event|reader|run|lttng-added|kernel|kernel-added|kernel-run] "
					"[--events N] [--rtframe PATH] [--config FILE] "
					"[--duration D] [--pairs P]\n");
			return 2;
		}
	}
	char cfg[4096];
	if (!config) {
		const char *src = getenv("RTF_SOURCE_ROOT");
		snprintf(cfg, sizeof(cfg), "%s/configs/mixed-rm.yaml", src ? src : ".");
		config = cfg;
	}
	if (!rtframe)
		rtframe = "rtframe";
	const char *base = getenv("TMPDIR");
	char tmpl[4096];
	snprintf(tmpl, sizeof(tmpl), "%s/rtf-bench-trace-XXXXXX", base ? base : "/tmp");
	char *t = mkdtemp(tmpl);
	if (!t) {
		fprintf(stderr, "bench_trace: mkdtemp %s: %s\n", tmpl, strerror(errno));
		return 1;
	}
	/* as `rtframe run` does before its session starts: the tracer's buffers are then
	 * mapped locked and populated, so no page fault lands on the job path */
	g_locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
	if (!g_locked)
		fprintf(stderr, "bench_trace: mlockall failed (%s): event costs include page "
				"faults\n", strerror(errno));
	int rc = 0;
	if (!only || strcmp(only, "event") == 0)
		rc |= bench_event(t, quick) < 0;
	if (!only || strcmp(only, "reader") == 0)
		rc |= bench_reader(t, quick, events) < 0;
	if (!only || strcmp(only, "run") == 0)
		rc |= bench_run(t, quick, rtframe, config, duration, pairs, false) < 0;
	if (!only || strcmp(only, "lttng-added") == 0)
		rc |= bench_lttng_added(t, quick) < 0;
	if (!only || strcmp(only, "kernel") == 0)
		rc |= bench_kernel(t, quick) < 0;
	if (!only || strcmp(only, "kernel-added") == 0)
		rc |= bench_kernel_added(quick) < 0;
	if (!only || strcmp(only, "kernel-run") == 0)
		rc |= bench_run(t, quick, rtframe, config, duration, pairs, true) < 0;
	rm_tree(t);
	return rc;
}
