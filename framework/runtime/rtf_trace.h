/* rtf_trace.h - what the runtime calls to trace a run with LTTng-UST.
 *
 * No LTTng-UST code is in the process until rtf_trace_begin() loads the provider
 * module (rtf_tp_ops.h); event calls before that, or in a process that never
 * traces, do nothing.
 *
 * Two halves:
 *  - session control (main thread, before the first release and after the last
 *    join): rtf_trace_begin() creates and starts an LTTng session writing to a
 *    directory, rtf_trace_end() stops it, collects discarded-event counts and
 *    destroys it;
 *  - events (any thread, including real-time ones): plain calls that cost one
 *    tracepoint each and never block, allocate or print.
 * Built without LTTng (meson -Dlttng=disabled), the same functions exist and do
 * nothing; rtf_trace_available() says which build this is.
 */
#ifndef RTF_TRACE_H
#define RTF_TRACE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "rtf_error.h"
#include "rtf_taskset.h"

struct rtf_trace_session;

struct rtf_trace_opts {
	bool external;           /* session controlled by the user: only emit events */
	double events_per_sec;   /* expected event rate, to size the channel */
	int64_t duration_ns;
	/* Optional, NULL by default: extra LTTng contexts, comma-separated ("pthread_id",
	 * "perf:thread:cpu-cycles", ...). The channel is verified to record with them;
	 * one that makes it record nothing fails rtf_trace_begin. */
	const char *extra_contexts;
	/* Optional: when *stop becomes non-zero (a stop signal during start-up),
	 * rtf_trace_begin gives up within about 10 ms of its waits and returns -EINTR,
	 * leaving no session behind. */
	const volatile int *stop;
};

struct rtf_trace_stats {
	uint64_t discarded;      /* events the tracer dropped (liblttng-ctl, after stop) */
	uint64_t lost_packets;
	bool complete;           /* false when anything was lost or a step failed */
	char warning[256];       /* non-empty: one line for the summary and console */
};

bool rtf_trace_available(void);

/* Start tracing into dir (created). On failure diag says why (no session daemon
 * could be started, channel or context refused). *sess is NULL when external. */
int rtf_trace_begin(const struct rtf_taskset *set, const char *dir,
		    const struct rtf_trace_opts *opts, struct rtf_trace_session **sess,
		    struct rtf_diag *diag);
/* Stop, count what was lost, destroy. Safe with sess == NULL. Returns 0: every
 * problem (daemon gone, events discarded, trace not readable back) is reported in
 * stats as complete = false plus a one-line warning, since the run itself is valid. */
int rtf_trace_end(struct rtf_trace_session *sess, struct rtf_trace_stats *stats);
/* The session's name ("rtframe-PID-N"); "" for NULL. */
const char *rtf_trace_session_name(const struct rtf_trace_session *sess);
/* rtframe recover: stop (which flushes what the dead process's buffers hold to the
 * trace) and destroy every LTTng session named "rtframe-PID-..." (pid > 0; any
 * rtframe- session when pid is 0) whose output directory is trace_dir, and only
 * those: a session of another process or of another run directory is never
 * touched. Then the lttng-sessiond that run started (its command line names the
 * pidfile trace_dir/.lttng-sessiond.pid) is stopped when no session is left on
 * it, as the run would have done at its end. Returns how many
 * were destroyed (0 also when no session daemon runs), <0 with a note when one
 * could not be destroyed. */
int rtf_trace_destroy_stale(const char *trace_dir, int pid, char *note, size_t len);
/* rtframe run's start-up sweep (rtf_stale.h): stop and destroy every LTTng session
 * named "rtframe-PID-N" whose process PID is gone (rtf_stale_pid_gone, with the
 * session's creation time), printing one line per session to msg (NULL: silent);
 * sessions of live processes, of this one, and of other names are never touched.
 * Returns how many were removed (0 also without a session daemon or LTTng). */
int rtf_trace_sweep_dead(FILE *msg);
/* For a command that runs several traced runs one after another (compare and
 * sweep): a session daemon the first run starts (none was alive) is kept for
 * the next runs instead of being stopped and started again for each (about 2 s a
 * run here), with its pidfile in dir (the command's directory, whose runs are
 * dir/RUN: rtf_trace_destroy_stale of a killed run stops it as its own).
 * rtf_trace_release_daemon stops it when no session is left on it (else leaves it,
 * returning a note, as a run's end does); call it on every way out. */
void rtf_trace_hold_daemon(const char *dir);
const char *rtf_trace_release_daemon(char *note, size_t len);
/* The LTTng-UST plugins named by the environment: liblttng-ust reads
 * LTTNG_UST_CLOCK_PLUGIN and LTTNG_UST_GETCPU_PLUGIN in its constructor and dlopens
 * the file named. liblttng-ust is not linked into rtframe: it comes with the
 * provider module (rtf_tp_ops.h) that rtf_trace_begin() loads, so the variables
 * take effect only in a traced run, and only after rtf_trace_env_check() passed.
 * rtf_trace_env_check: as root without --trust-env (rtf_helper_env_trusted) either
 * variable set is refused, -EPERM with a one-line diag naming it; else 0. It loads
 * nothing; rtf_trace_begin calls it again before loading the module.
 * json writes the member "lttng_ust_plugins":{"clock":P,"getcpu":P} (no comma
 * before), P null when the variable is unset (and always without LTTng), else
 * {"variable","path","loaded": in this process, "in_effect": loaded and it has the
 * init function liblttng-ust installs it with}. warning puts one line naming each
 * variable set and its state into buf and returns how many are set (0: buf ""). */
int rtf_trace_env_check(struct rtf_diag *diag);
/* Load the provider module now (once; rtf_trace_env_check first, and its refusal
 * returned as is; RTF_E_TRACING with diag when the module cannot be loaded).
 * rtf_trace_begin does it when not done yet. */
int rtf_trace_load(struct rtf_diag *diag);
void rtf_trace_ust_plugins_json(FILE *m);
int rtf_trace_ust_plugins_warning(char *buf, size_t len);
/* Bytes of LTTng ring buffer a run of set for duration_ns maps per CPU (0 without
 * LTTng): what rtf_trace_begin sizes for the set's event rate. */
uint64_t rtf_trace_buffer_bytes(const struct rtf_taskset *set, int64_t duration_ns);

/* Events. Times are CLOCK_MONOTONIC ns relative to the run's t0, as in instances.csv. */
/* t0_ns: the run's t0 on CLOCK_MONOTONIC (LTTng's default clock), so the relative
 * times of the job events can be placed on the trace's own time axis. */
void rtf_trace_run_begin(const char *set_name, const char *scheduler, int64_t duration_ns,
			 int64_t t0_ns);
void rtf_trace_run_end(const char *set_name, uint64_t jobs, uint64_t misses, int interrupted);
void rtf_trace_task(uint32_t task_id, const struct rtf_task *task);
/* origin[0..n_origin): the origin stamps the job took per chain (rtf_record.h
 * origin_ns, -1 none); the event carries them as unsigned 64-bit values, -1 as
 * UINT64_MAX. */
void rtf_trace_job(uint32_t task_id, int64_t job, int64_t l, int64_t s, int64_t f, int64_t c,
		   int64_t d, int32_t cpu, const int64_t *origin, uint32_t n_origin);
void rtf_trace_overrun(uint32_t task_id, int64_t job, int64_t lateness_ns);
void rtf_trace_skip(uint32_t task_id, int64_t job, int64_t skipped);
enum rtf_trace_lock_event { RTF_TRACE_LOCK_REQUEST, RTF_TRACE_LOCK_ACQUIRE, RTF_TRACE_LOCK_RELEASE };
/* lock_request / lock_acquire / lock_release of a shared resource by job `job` */
void rtf_trace_lock(enum rtf_trace_lock_event ev, uint32_t task_id, int64_t job,
		    const char *resource, int64_t t_ns);

#endif
