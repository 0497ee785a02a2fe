/* bench_release_loop.c - the smallest periodic real-time loop, as a second peer for
 * the release latency of bench/run.sh step 1 (rtframe and cyclictest are the others).
 *
 *   bench_release_loop --period US --duration S --cpu N [--priority P] [--exec US]
 *                      [--waker-cpu M --waker-period MS]
 *
 * What it is: the loop every periodic real-time program is built around and nothing
 * else. One thread (the main one): SCHED_FIFO P (default 80), pinned to CPU N,
 * mlockall(MCL_CURRENT | MCL_FUTURE), /dev/cpu_dma_latency held at 0, and for every
 * release l_k = t0 + k * T:
 *
 *   clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, l_k); s = now; latency = s - l_k;
 *   then a job spinning --exec US of the thread's CPU time (default 0: no job)
 *
 * the job rtframe's bench task runs (bench/configs/release.yaml: load, exec 10us).
 * Like rtframe's `on_overrun: skip` and cyclictest, a wake-up later than a whole
 * period skips to the next release still ahead (one sample for the stall). No helper
 * thread, no tracing, no output until the end: the latencies, one per line in ns,
 * are printed after the last release, from a buffer allocated (and locked) before
 * the first.
 *
 * --waker-cpu M --waker-period MS adds one SCHED_OTHER thread pinned to CPU M that
 * only sleeps MS ms in a loop: what cyclictest's main thread does (every 10 ms, to
 * read the statistics) and rtframe's main thread too (RTF_RUN_SUPERVISOR_TICK_NS).
 *
 * Why a second peer: cyclictest differs from any application in more than its
 * release path. The step runs this loop without and with the waker: where the two
 * differ, the difference is the waker's (on the VMs measured, a sibling vCPU that
 * wakes regularly shortens the measured vCPU's wake-ups after a long sleep), not
 * the release path's.
 *
 * Exit status: 0, or 2 for a bad command line, 1 if the loop could not be set up
 * (the error is printed, nothing on stdout). */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <pthread.h>
#include <sched.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

static int64_t clock_ns(clockid_t c)
{
	struct timespec t;
	clock_gettime(c, &t);
	return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

static int parse(const char *opt, const char *s, long lo, long hi, long *out)
{
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (errno || end == s || *end || v < lo || v > hi) {
		fprintf(stderr, "bench_release_loop: --%s: '%s' is not an integer in %ld..%ld\n",
			opt, s, lo, hi);
		return -1;
	}
	*out = v;
	return 0;
}

static void usage(FILE *f)
{
	fprintf(f, "usage: bench_release_loop --period US --duration S --cpu N "
		   "[--priority P] [--exec US] [--waker-cpu M --waker-period MS]\n");
}

static long waker_cpu = -1, waker_ms = 0;

static void *waker(void *arg)
{
	const struct timespec ts = { waker_ms / 1000, (waker_ms % 1000) * 1000000 };
	for (;;)
		nanosleep(&ts, NULL);
	return arg;
}

int main(int argc, char **argv)
{
	static const struct option opts[] = {
		{ "period", required_argument, NULL, 'i' }, { "duration", required_argument, NULL, 'D' },
		{ "cpu", required_argument, NULL, 'a' },    { "priority", required_argument, NULL, 'p' },
		{ "exec", required_argument, NULL, 'e' },   { "help", no_argument, NULL, 'h' },
		{ "waker-cpu", required_argument, NULL, 'w' },
		{ "waker-period", required_argument, NULL, 'W' },
		{ NULL, 0, NULL, 0 },
	};
	long period_us = -1, dur_s = -1, cpu = -1, prio = 80, exec_us = 0;
	int c;
	while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
		int rc = 0;
		switch (c) {
		case 'i': rc = parse("period", optarg, 10, 10000000, &period_us); break;
		case 'D': rc = parse("duration", optarg, 1, 86400, &dur_s); break;
		case 'a': rc = parse("cpu", optarg, 0, CPU_SETSIZE - 1, &cpu); break;
		case 'p': rc = parse("priority", optarg, 1, 99, &prio); break;
		case 'e': rc = parse("exec", optarg, 0, 10000000, &exec_us); break;
		case 'w': rc = parse("waker-cpu", optarg, 0, CPU_SETSIZE - 1, &waker_cpu); break;
		case 'W': rc = parse("waker-period", optarg, 1, 10000, &waker_ms); break;
		case 'h': usage(stdout); return 0;
		default: usage(stderr); return 2;
		}
		if (rc)
			return 2;
	}
	if (optind < argc || period_us < 0 || dur_s < 0 || cpu < 0 ||
	    (waker_cpu < 0) != (waker_ms == 0)) {
		usage(stderr);
		return 2;
	}
	if (exec_us >= period_us) {
		fprintf(stderr, "bench_release_loop: --exec %ld is not shorter than --period %ld\n",
			exec_us, period_us);
		return 2;
	}
	const int64_t T = period_us * 1000, exec = exec_us * 1000;
	const size_t n = (size_t)(dur_s * 1000000 / period_us);
	int64_t *lat = calloc(n ? n : 1, sizeof(*lat));
	cpu_set_t set;
	CPU_ZERO(&set);
	CPU_SET((int)cpu, &set);
	struct sched_param sp = { .sched_priority = (int)prio };
	const char *what = NULL;
	int dma = open("/dev/cpu_dma_latency", O_RDWR | O_CLOEXEC);
	int32_t zero = 0;
	pthread_t wt;
	pthread_attr_t wa;
	cpu_set_t wset;
	CPU_ZERO(&wset);
	if (waker_cpu >= 0)
		CPU_SET((int)waker_cpu, &wset);
	int perr = 0;
	if (!lat)
		what = "calloc";
	else if (waker_cpu >= 0 &&
		 ((perr = pthread_attr_init(&wa)) != 0 ||
		  (perr = pthread_attr_setaffinity_np(&wa, sizeof(wset), &wset)) != 0 ||
		  (perr = pthread_create(&wt, &wa, waker, NULL)) != 0))
		what = "the waker thread", errno = perr;
	else if (sched_setaffinity(0, sizeof(set), &set) != 0)
		what = "sched_setaffinity";
	else if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
		what = "mlockall";
	else if (dma < 0 || write(dma, &zero, sizeof(zero)) != (ssize_t)sizeof(zero))
		what = "/dev/cpu_dma_latency";
	else if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
		what = "sched_setscheduler(SCHED_FIFO)";
	if (what) {
		fprintf(stderr, "bench_release_loop: %s: %s\n", what, strerror(errno));
		return 1;
	}
	size_t got = 0;
	const int64_t t0 = clock_ns(CLOCK_MONOTONIC) + 20 * 1000000;
	for (int64_t k = 0; got < n; k++) { /* n releases l_k in [t0, t0 + duration) */
		const int64_t l = t0 + k * T;
		if (l >= t0 + (int64_t)n * T)
			break;
		const int64_t now = clock_ns(CLOCK_MONOTONIC);
		if (now >= l + T)
			continue; /* a whole period late: skip to the next release still ahead */
		if (now < l) {
			struct timespec ts = { (time_t)(l / 1000000000), (long)(l % 1000000000) };
			while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR)
				;
		}
		lat[got++] = clock_ns(CLOCK_MONOTONIC) - l;
		if (exec > 0) {
			const int64_t c0 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
			while (clock_ns(CLOCK_THREAD_CPUTIME_ID) - c0 < exec)
				;
		}
	}
	for (size_t i = 0; i < got; i++)
		printf("%lld\n", (long long)lat[i]);
	return 0;
}
