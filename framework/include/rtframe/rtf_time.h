/* rtf_time.h - time in rtframe: int64 nanoseconds everywhere.
 *
 * Every time value in rtframe (task parameters, instance records, trace fields) is an
 * int64_t count of nanoseconds. Absolute times come from CLOCK_MONOTONIC; execution
 * times from the calling thread's CPU clock (CLOCK_THREAD_CPUTIME_ID), so preemption
 * is not counted, as the paper defines execution time c.
 *
 * The inline helpers are async-signal-safe and allocation-free: they may be used on
 * the real-time job path. Parsing and formatting (time.c) are not for that path.
 */
#ifndef RTF_TIME_H
#define RTF_TIME_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#define RTF_NS_PER_US INT64_C(1000)
#define RTF_NS_PER_MS INT64_C(1000000)
#define RTF_NS_PER_S  INT64_C(1000000000)

static inline int64_t rtf_ts_to_ns(const struct timespec *ts)
{
	return (int64_t)ts->tv_sec * RTF_NS_PER_S + ts->tv_nsec;
}

static inline struct timespec rtf_ns_to_ts(int64_t ns)
{
	struct timespec ts = { .tv_sec = (time_t)(ns / RTF_NS_PER_S),
			       .tv_nsec = (long)(ns % RTF_NS_PER_S) };
	if (ts.tv_nsec < 0) {
		ts.tv_sec -= 1;
		ts.tv_nsec += RTF_NS_PER_S;
	}
	return ts;
}

/* CLOCK_MONOTONIC now, in ns. */
static inline int64_t rtf_now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return rtf_ts_to_ns(&ts);
}

/* One step of a busy-wait: the CPU's spin-loop hint (x86 pause, arm yield), which
 * lets a sibling hyperthread run and saves power; nothing elsewhere. */
static inline void rtf_cpu_relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
	__builtin_ia32_pause();
#elif defined(__aarch64__) || (defined(__arm__) && __ARM_ARCH >= 7)
	__asm__ __volatile__("yield" ::: "memory");
#endif
}

/* CPU time consumed by the calling thread, in ns. */
static inline int64_t rtf_thread_cpu_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return rtf_ts_to_ns(&ts);
}

/* Sleep until the absolute CLOCK_MONOTONIC time t_ns; retried on EINTR unless
 * *stop becomes non-zero (stop may be NULL). Returns 0, or -EINTR when stopped. */
int rtf_sleep_until(int64_t t_ns, const volatile int *stop);

/* Parse a duration string with a unit: "25ms", "1.5s", "200us", "100ns".
 * Units: ns, us, ms, s. Rejects: a bare number, a negative value, an unknown unit,
 * trailing junk, an empty string, a value that overflows int64 ns, and a fraction
 * finer than 1 ns. Returns 0, or -EINVAL / -ERANGE. */
int rtf_duration_parse(const char *s, int64_t *out_ns);

/* Format ns as the shortest exact duration string that rtf_duration_parse reads back
 * ("25ms", "1500us", "0ns"). Returns the snprintf length. */
int rtf_duration_format(int64_t ns, char *buf, size_t len);

/* Format ns for humans with 3 significant digits ("1.23ms", "25.0ms", "812ns"). */
int rtf_duration_human(int64_t ns, char *buf, size_t len);

#endif
