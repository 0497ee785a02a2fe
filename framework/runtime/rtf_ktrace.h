/* rtf_ktrace.h - the kernel's scheduling events of a run, in a private ftrace instance.
 *
 * rtf_ktrace_start() (main thread, before the first release) uses tracefs (mounting it
 * when it is not mounted, and unmounting it again at the end), removes instances left
 * by dead rtframe processes, creates its own instance "instances/rtframe-PID" (never the
 * global buffer; made while the global option record-cmd is off, which is put back
 * right after, so the kernel does not copy task names into its saved_cmdlines on every
 * job's release path), limits it to the run's CPUs, sizes its buffers, sets the clock to
 * CLOCK_MONOTONIC (so kernel timestamps and instance records share one timeline), and
 * enables sched_switch, sched_waking (sched_wakeup only where there is no sched_waking),
 * sched_migrate_task, irq_handler_entry/exit and softirq_entry/exit (those the kernel
 * has).
 *
 * Markers: rtf_ktrace_mark_*() write one line into the instance's trace_marker. They
 * are async-signal-safe, allocate nothing, take no lock and cost one write(2); the job
 * path calls one per job, after f, so that it adds nothing to c, f - s or f - l. Lines
 * (what `rtframe why` reads back, see tcc/rtf_why.h, which also reads the forms of
 * runs recorded before: "job IDX K L" before s and "end IDX K" after f, two per job;
 * and earlier "release IDX K L" on waking, "start IDX K" before s and "end IDX K"):
 *     rtframe t0 T0_MONO_NS             the run's timeline origin (a task's thread)
 *     rtframe task IDX NAME             a task's thread (common_pid is its tid)
 *     rtframe job IDX K L S F           job K of task IDX, released at l, started at
 *                                       s, ended at f (ns since t0); the marker's own
 *                                       time is just after f
 *     rtframe skip IDX K L_NS           job K released at l was dropped (never ran)
 *     rtframe rt TID POLICY PRIO COMM   a real-time thread of the machine (at the end)
 *     rtframe own TID COMM              a thread of rtframe's own process (at the end:
 *                                       the live ones, and those noted before they
 *                                       ended): why names them runtime, not foreign
 * The job's start is on the kernel's timeline anyway: the sched_switch to its thread.
 * The text form (not trace_marker_raw) so trace-cmd report and KernelShark show the
 * lines as they are; bench_trace --only kernel measures the forms against each other.
 *
 * rtf_ktrace_finish() stops the instance, writes PATH (trace-cmd's trace.dat format,
 * version 6, so trace-cmd report and KernelShark open it) and counts lost events.
 * rtf_ktrace_destroy() removes the instance (always call it: after a signal, a failed
 * run or a finish that failed). rtf_ktrace_emergency_cleanup() removes it from a
 * signal handler or atexit, async-signal-safe.
 *
 * Built without libtracefs (meson -Dkernel_trace=disabled) the same functions exist,
 * start fails with -ENOTSUP and a reason, markers do nothing.
 */
#ifndef RTF_KTRACE_H
#define RTF_KTRACE_H

#include <sched.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/types.h>

#include "rtf_error.h"

enum rtf_ktrace_mode {
	RTF_KTRACE_AUTO = 0,    /* record when tracefs is usable, else say why not */
	RTF_KTRACE_ON,          /* record or fail the run */
	RTF_KTRACE_OFF,         /* never */
};

/* "on", "off", "auto" -> mode; -EINVAL otherwise. */
int rtf_ktrace_mode_parse(const char *s, enum rtf_ktrace_mode *mode);
const char *rtf_ktrace_mode_name(enum rtf_ktrace_mode mode);

struct rtf_ktrace_stats {
	uint64_t lost;          /* events the ring buffer overwrote or dropped */
	uint64_t events;        /* events recorded (entries read from the buffers) */
	uint64_t bytes;         /* size of the trace data written */
	bool complete;          /* lost == 0 and every CPU's buffer was written */
};

struct rtf_ktrace;

/* cpus: the run's CPUs (NULL or empty: every CPU). buf_kb_per_cpu 0: a default that
 * holds the shipped configs' runs. Returns 0, or <0 with diag saying why not
 * (-ENOTSUP: built without libtracefs; -EACCES/-EPERM: no permission; -ENOENT: no
 * tracefs and it cannot be mounted). */
int rtf_ktrace_start(struct rtf_ktrace **out, const cpu_set_t *cpus, size_t buf_kb_per_cpu,
		     struct rtf_diag *diag);
/* Load libtracefs now, on the calling thread (rtf_ktrace_start loads it otherwise):
 * a thread that is to call rtf_ktrace_start while another one dlopens (the LTTng-UST
 * provider, whose constructor registers with the session daemon inside the loader)
 * does not wait for the loader then. Failures are reported by rtf_ktrace_start. */
void rtf_ktrace_load(void);
/* The instance's name ("rtframe-PID"), "" when none. */
const char *rtf_ktrace_name(const struct rtf_ktrace *kt);
/* The instance's directory in tracefs, "" when none (for the benchmark, which writes
 * other marker forms into it). */
const char *rtf_ktrace_dir(const struct rtf_ktrace *kt);
/* rtframe run's start-up sweep (rtf_stale.h): remove every ftrace instance named
 * "rtframe-PID" whose process is gone (rtf_stale_pid_gone, with the instance's ctime),
 * one line each to msg (NULL: silent); start does the same, to stderr. Needs root and
 * a mounted tracefs (never mounts one); returns how many were removed. */
int rtf_ktrace_sweep_dead(FILE *msg);
/* Marker writers (NULL kt: nothing). Any thread, async-signal-safe. */
void rtf_ktrace_mark_t0(struct rtf_ktrace *kt, int64_t t0_mono_ns);
void rtf_ktrace_mark_task(struct rtf_ktrace *kt, unsigned idx, const char *name);
/* l, s, f: ns since t0 (as in instances.csv) */
void rtf_ktrace_mark_job(struct rtf_ktrace *kt, unsigned idx, int64_t k, int64_t l, int64_t s,
			 int64_t f);
void rtf_ktrace_mark_skip(struct rtf_ktrace *kt, unsigned idx, int64_t k, int64_t l_rel_ns);
/* A thread of this process that runs no task and may end before the finish (the
 * watchdog, the record stream): listed with the live ones as "rtframe own" there.
 * tid <= 0 or NULL kt: nothing; at most RTF_KTRACE_OWN_NOTES are kept. */
#define RTF_KTRACE_OWN_NOTES 8
void rtf_ktrace_note_own(struct rtf_ktrace *kt, pid_t tid, const char *comm);
/* Stop recording, note the machine's real-time threads and this process's threads,
 * write the trace. */
int rtf_ktrace_finish(struct rtf_ktrace *kt, const char *path, struct rtf_ktrace_stats *st,
		      struct rtf_diag *diag);
/* Remove the instance, unmount tracefs when start mounted it, free. NULL: nothing. */
void rtf_ktrace_destroy(struct rtf_ktrace *kt);
/* The same, but kt is not freed and its marker descriptor is pointed at /dev/null:
 * for a run that abandons threads (the watchdog) that may still write markers. */
void rtf_ktrace_detach(struct rtf_ktrace *kt);
/* From a signal handler or atexit: remove the live instance (if any). */
void rtf_ktrace_emergency_cleanup(void);

#endif
