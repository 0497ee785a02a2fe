/* run_priv.h - state shared by the runtime's files (run.c: set-up, output; run_thread.c:
 * the task threads' release loop and the watchdog). Not a public API.
 *
 * Ownership rules (what makes the job path lock-free):
 *  - everything in struct run_task above "job path" is written by the main thread
 *    before the task's thread exists, or by the task's thread before it reports
 *    ready at the gate (mutex + condvar, set-up only), and read by main after that;
 *  - during the run, a task thread writes only its own records and its own atomics;
 *    the main thread and the watchdog only read them (acquire) or flip the run-wide
 *    stop state; nobody takes a lock;
 *  - after the join (or after the watchdog abandoned a thread) main reads records
 *    [0, n) with acquire ordering, never beyond.
 */
#ifndef RTF_RUN_PRIV_H
#define RTF_RUN_PRIV_H

#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

#include "rtf_body.h"
#include "rtf_cpuset.h"
#include "rtf_locks.h"
#include "rtf_record.h"
#include "rtf_run.h"
#include "rtf_rundir.h"
#include "rtf_sched.h"
#include "rtf_sched_os.h"
#include "rtf_task.h"
#include "rtf_time.h"

/* Thread stacks: size, and how much of it is touched (so resident and locked) before
 * the first release. Under mlockall(MCL_ONFAULT) only touched stack pages are
 * resident; a task thread of the shipped kinds was measured using well under
 * 64 KiB (100 load tasks: 4.5 MiB of anonymous memory in all, records included),
 * so 64 KiB covers it twice; a deeper use faults once, and stays locked. */
#define RTF_RUN_STACK_SIZE (512u * 1024u)
#define RTF_RUN_STACK_PREFAULT (64u * 1024u)
/* Memory locking of a run (prefault.c): mlockall with MCL_ONFAULT where the kernel
 * has it (else the full lock), 0 or -1 with errno; then, once everything the job
 * path uses is mapped (after the trace session began), rtf_run_prefault() makes
 * those mappings resident, ending early when *stop becomes non-zero. */
int rtf_run_mlock(void);
void rtf_run_prefault(const volatile int *stop);
/* Lead time between choosing t0 and the first possible release. t0 is chosen once
 * every task thread is set up and waits at the gate, so the lead only covers each
 * thread's wake-up from the gate to its first sleep (microseconds each under a
 * real-time policy; a thread that is late just starts its first job late, which its
 * s - l shows). It was 50 ms, a fifth of an untraced run's start-up. */
#define RTF_RUN_LEAD_NS (20 * RTF_NS_PER_MS)
/* Watchdog grace after the end of the run plus one period: max(this, longest period). */
#define RTF_RUN_GRACE_NS (200 * RTF_NS_PER_MS)
/* The records streamed to the run directory while the run runs (stream.c), and the
 * live file naming the process and its LTTng session (rtframe recover reads both). */
#define RTF_RUN_STREAM RTF_RUNDIR_STREAM
#define RTF_RUN_LIVE RTF_RUNDIR_LIVE
/* How often the writer thread appends what the task threads recorded since. */
#define RTF_RUN_STREAM_PERIOD_NS (200 * RTF_NS_PER_MS)
/* How long appended records may stay in the page cache before the writer thread
 * makes them durable (fdatasync): a power loss loses at most the records appended
 * in the last RTF_RUN_STREAM_SYNC_NS + RTF_RUN_STREAM_PERIOD_NS (stream.c). */
#define RTF_RUN_STREAM_SYNC_NS (1000 * RTF_NS_PER_MS)
/* How often the main thread (on the housekeeping CPUs) wakes while the tasks run, to
 * look at stop requests, the progress line and other processes' real-time threads.
 * 10 ms, as cyclictest's main thread does, rather than the 50 ms it was: on the VMs
 * measured, a vCPU that slept 25 ms while every other vCPU slept too woke its task
 * later than one whose sibling woke every 10 ms (release p99 at 25 ms, untraced,
 * against cyclictest: 1.18x with 50 ms, 0.98x with 10 ms in the same 12 shuffled
 * rounds; bench/run.sh step 1 runs its bench_release_loop peer without and with such
 * a waker, bench/README.md). A wake-up costs a few microseconds of one housekeeping
 * CPU, 100 times a second. */
#define RTF_RUN_SUPERVISOR_TICK_NS (10 * RTF_NS_PER_MS)
/* How long set-up (thread_init, apply) may take before the run is abandoned. */
#define RTF_RUN_READY_TIMEOUT_NS (30 * RTF_NS_PER_S)

enum rtf_run_phase {
	RTF_PH_SETUP = 0, /* thread_init, apply, waiting at the gate */
	RTF_PH_LOOP,      /* between jobs, deciding */
	RTF_PH_SLEEP,     /* in clock_nanosleep until the next release */
	RTF_PH_JOB,       /* inside the kind's job */
	RTF_PH_DONE,      /* loop left; the thread is about to exit */
};

struct run;
struct run_stream;

/* One place of a task in a chain (origin.c): the task is tasks[p] of chain c. At its
 * job's start it takes the stamp of the sample tasks[p-1] last published (in; NULL
 * when p == 0); at its end it publishes the stamp its output carries (out; NULL when
 * p is the chain's last place): its own start when p == 0, else the stamp it took. */
struct run_origin_link {
	_Atomic int64_t *in, *out;
	int64_t took;           /* the stamp taken at this job's start; -1 none */
	int rec;                /* chain index to record it under (the task's last place
				 * p > 0 in chain rec), -1: not recorded */
};

struct run_task {
	struct run *run;
	struct rtf_task *task;
	unsigned idx;
	void *state;            /* the kind's state (init) */
	bool inited;
	/* a body with a `step:` phase (RTF_KIND_STEP kinds): the release loop runs it, the
	 * kind's job at the step; body.task NULL: the job is called directly */
	struct rtf_body_exec body;
	pthread_t th;
	bool created;

	/* set-up results: written by the task's thread before it reaches the gate */
	int init_rc;            /* kind thread_init */
	int apply_rc;           /* scheduler apply */
	struct rtf_diag diag;   /* apply's message */
	bool fallback_other;    /* --best-effort: the plugin's apply failed, SCHED_OTHER used */
	struct rtf_sched_attr kattr; /* the kernel's view after apply (sched_getattr) */
	int kattr_rc;
	cpu_set_t cpus;         /* affinity after apply */
	int cpus_rc;

	/* records: buffer sized before the run, never grown */
	struct rtf_record *rec;
	size_t cap;
	/* the task's places in the chains (origin.c), written by main before the run */
	struct run_origin_link *links;
	unsigned n_links;

	/* job path: written by the task's thread only */
	_Atomic pid_t tid;
	_Atomic size_t n;       /* records written (release) */
	_Atomic uint64_t jobs, late, skipped, dropped, unrecorded;
	_Atomic uint64_t dl_overruns; /* SIGXCPU of SCHED_FLAG_DL_OVERRUN (rtf_run_on_dl_overrun) */
	/* release_lead (run_thread.c): the wall time spun to l, and the jobs whose thread
	 * woke after l all the same; the task's thread writes them, main reads after join */
	int64_t lead_spin_ns;
	uint64_t lead_late;
	int64_t lead_ns; /* the lead in effect at the end (auto: adapted) */
	_Atomic int64_t cur_job; /* job in progress, -1 none */
	_Atomic int phase;      /* enum rtf_run_phase */
	int job_rc;             /* a job's error (<0), read after the thread is done */
	int64_t job_rc_k;
	int loop_rc;            /* the release loop's own error (clock_nanosleep) */

	/* per-job schedstat (kernel trace off): /proc/thread-self/schedstat, opened by the
	 * task's thread at set-up; the values at the previous job's end */
	int schedstat_fd;
	int64_t ss_delay, ss_nivcsw;

	/* watchdog */
	_Atomic bool abandoned; /* demoted and left running; never joined, state leaked */
};

struct run {
	struct rtf_taskset *set;
	/* origin stamps (origin.c): one slot per place of the first RTF_RECORD_ORIGINS
	 * chains, the stamp its task last published (-1: none yet) */
	_Atomic int64_t *origin_slots;
	unsigned n_origin;      /* chains with stamps */
	const struct rtf_run_opts *opts;
	const struct rtf_sched_ops *ops;
	struct rtf_sched_ctx ctx;
	struct run_task *t;
	unsigned n;
	/* one exclusive cpuset per CPU (RTF_SCHED_CPU_DOMAINS), NULL otherwise */
	struct rtf_cpuset_domains *domains;

	/* the start gate (set-up only; never touched on the job path) */
	pthread_mutex_t mu;
	pthread_cond_t cv;
	unsigned ready;         /* threads that finished set-up */
	int go;                 /* 0 wait, 1 release, -1 abort */

	struct rtf_ktrace *kt;  /* the kernel trace (markers), NULL when not recording */
	bool sched_cols;        /* measure wait_ns/preemptions per job (schedstat) */

	int64_t t0;             /* absolute CLOCK_MONOTONIC start of the timeline */
	int64_t end;            /* t0 + duration */
	int64_t grace;
	_Atomic int64_t stop_ns; /* when a stop was requested (INT64_MAX: none) */
	volatile int stop_flag; /* rtf_sleep_until's stop */
	_Atomic int signo;      /* stop signal (INT, TERM, HUP, QUIT) that ended the run, 0 none */
	_Atomic bool failed;    /* a job's error or the watchdog */
	int wake_sig;

	/* watchdog */
	pthread_t wd;
	bool wd_created;
	_Atomic bool wd_quit;
	/* the watchdog's and the record stream's thread ids, for the kernel trace's
	 * list of rtframe's own threads (rtf_ktrace_note_own): both are gone by then */
	_Atomic pid_t wd_tid, stream_tid;
	_Atomic int wd_fired;   /* tasks it abandoned */
	char wd_msg[512];       /* first runaway, written by the watchdog before wd_fired++ */

	/* shared resources: mutexes and critical-section records (rtf_locks.h) */
	struct rtf_locks locks;
	bool locks_init;

	/* the record stream (stream.c), NULL when not streaming */
	struct run_stream *stream;
};

/* stream.c: the non-real-time writer that appends every task's published records
 * [written, n) to RTF_RUN_STREAM in the directory dir_fd every
 * RTF_RUN_STREAM_PERIOD_NS. open creates the file with its header (0 or -errno);
 * start creates the thread (SCHED_OTHER, stop signals blocked; 0 or -errno); stop
 * (idempotent, safe when never opened) makes a last pass, joins it and closes the
 * file, returning the first write error (0 none). Nothing on the job path changes:
 * the writer only reads the records and their release-stored counts. */
int rtf_run_stream_open(struct run *r, int dir_fd);
int rtf_run_stream_start(struct run *r);
int rtf_run_stream_stop(struct run *r);
/* Moves the writer thread to cpus (housekeeping, run.c); 0 or -errno, 0 when there
 * is no writer. */
int rtf_run_stream_affinity(struct run *r, const cpu_set_t *cpus);
/* The writer's flush policy (stream.c), a pure function so that it can be tested:
 * after a pass at now_ns, true when appended bytes are not yet durable (*dirty) and
 * the last fdatasync (or the file's creation) was RTF_RUN_STREAM_SYNC_NS or more
 * before. The caller then syncs and sets *synced_ns = now_ns, *dirty = false. */
bool rtf__run_stream_sync_due(int64_t now_ns, int64_t synced_ns, bool dirty);
/* For tests: the periodic syncs the writer thread made so far (the one at close not
 * counted), and in *first_after_open_ns how long after the file's creation the first
 * one came (-1 none). 0 when not streaming. */
uint64_t rtf__run_stream_syncs(struct run *r, int64_t *first_after_open_ns);
/* Stop requested (a signal, a failure): set-up steps check it between units of work
 * so that start-up ends within about one unit (a task, a wait step). */
static inline bool rtf_run_stopping(const struct run *r)
{
	return r->stop_flag != 0;
}

/* run_thread.c */
struct rtf_ktrace;
void *rtf_run_task_main(void *arg);
/* SIGXCPU handler: counts a SCHED_DEADLINE overrun for the interrupted task thread. */
void rtf_run_on_dl_overrun(int sig);
void *rtf_run_watchdog_main(void *arg);
/* Stop releasing (a signal, a job's error, the watchdog): async-signal-safe. */
void rtf_run_request_stop(struct run *r);
/* min(end of the run, moment a stop was requested) */
static inline int64_t rtf_run_end_eff(struct run *r)
{
	int64_t s = atomic_load_explicit(&r->stop_ns, memory_order_acquire);
	return s < r->end ? s : r->end;
}

/* Origin stamps through chains (origin.c). rtf__run_origin_init: the slots and every
 * task's links, before any thread starts; 0 or -ENOMEM. rtf__run_origin_free: after
 * every thread that may touch them is gone. */
int rtf__run_origin_init(struct run *r);
void rtf__run_origin_free(struct run *r);

/* Job path (the task's own thread): lock-free atomic loads and stores of int64, no
 * allocation, no syscall. Take the input stamps just BEFORE reading s, publish the
 * output stamps just AFTER reading f, so a stamp a job takes was published after the
 * writer's f and before the reader's s (see origin.c for what this implies). */
static inline void rtf__origin_take(struct run_task *rt)
{
	for (unsigned i = 0; i < rt->n_links; i++) {
		struct run_origin_link *k = &rt->links[i];
		k->took = k->in ? atomic_load_explicit(k->in, memory_order_acquire) : -1;
	}
}

static inline void rtf__origin_give(struct run_task *rt, int64_t s_rel, int64_t *rec)
{
	for (unsigned c = 0; c < RTF_RECORD_ORIGINS; c++)
		rec[c] = -1;
	for (unsigned i = 0; i < rt->n_links; i++) {
		struct run_origin_link *k = &rt->links[i];
		if (k->out)
			atomic_store_explicit(k->out, k->in ? k->took : s_rel, memory_order_release);
		if (k->rec >= 0)
			rec[k->rec] = k->took;
	}
}

#endif
