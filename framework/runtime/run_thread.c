/* run_thread.c - a task's periodic thread (set-up, then the release loop) and the
 * watchdog thread of a run.
 *
 * Release loop (cf. cyclictest's, but counting what cyclictest hides):
 *   arrival l_k = t0 + offset + k * period (sporadic: l_{k+1} = l_k + a gap drawn
 *   from the task's seeded stream, rtf__arrival_gap, in [period, max]), slept to with
 *   clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME); only releases with l_k before
 *   the end of the run (t0 + duration, or the moment of a stop) belong to the run.
 *   Per job: s = now, c0 = thread CPU clock, job(), c1, f = now, cpu = sched_getcpu();
 *   c = c1 - c0, so preemption is excluded (the paper's execution time), and reading
 *   s before c0 and f after c1 keeps c <= f - s.
 *   release_lead (a task's option, 0 by default): the thread sleeps to l - lead
 *   instead, then spins reading the clock until l, so that the wake-up's own delay
 *   (the timer interrupt, leaving idle, the switch) is spent before l rather than
 *   after it: the technique of Xenomai's timer gravity and of KVM's
 *   lapic_timer_advance_ns (which also spins to the deadline). The job still never
 *   starts before l. The cost is CPU time at the task's priority, up to lead per job
 *   (lead_spin_ns), that the analysis does not count; a wake-up later than l all
 *   the same is counted (lead_late). Refused under SCHED_DEADLINE (run.c), where the
 *   spin would consume the job's runtime.
 *
 * When a job k is due (l_k <= now) the loop decides:
 *   on_overrun: continue   it runs, however late (the next one follows at once)
 *   on_overrun: skip       it is dropped when its whole period has elapsed
 *                          (l_{k+1} <= now): it can no longer start on time and a newer
 *                          release is already due; with D <= T its deadline has passed
 *   either mode, after the end of the run: a pending job whose deadline has passed
 *                          is dropped instead of started, so the run ends within about
 *                          one period of its duration even under overload
 * A dropped job is counted (skipped, and dropped when after the end), traced with
 * rtf_trace_skip, and is a miss; it has no row in instances.csv, since it never ran.
 *
 * Kernel trace (r->kt): one marker per job, "job" carrying l, s and f, written into
 * the run's ftrace instance just after f (one write(2), about 1 us of CPU here, that
 * adds nothing to c, f - s or f - l); a dropped job gets "skip" (carrying l) instead.
 * Runs recorded before wrote two per job ("job" before s, "end" after f), and earlier
 * three ("release" on waking, "start" before s, "end"); rtframe why reads every form.
 * Without it (r->sched_cols), after f the thread reads its schedstat run_delay and its
 * involuntary context switches (getrusage RUSAGE_THREAD): the job's wait_ns and
 * preemptions are the increase since the previous job's end (or the set-up).
 *
 * The job path (everything after the gate) allocates nothing, prints nothing and
 * takes no lock: records go into a buffer sized before the run (when full, recording
 * stops for that task and the summary flags it), counters are atomics.
 *
 * Watchdog: a thread above every task (SCHED_FIFO, one above the highest task
 * priority, capped at 99) that sleeps until the end of the run plus one period plus a
 * grace, per task. A task whose thread has not finished by then (a runaway job) is
 * demoted to SCHED_IDLE, abandoned, and the run is marked failed.
 */
#include "run_priv.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>

#include "rtf_core.h"
#include "rtf_ktrace.h"
#include "rtf_trace.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

#ifndef SCHED_IDLE
#define SCHED_IDLE 5
#endif

void rtf_run_request_stop(struct run *r)
{
	int64_t none = INT64_MAX;
	atomic_compare_exchange_strong(&r->stop_ns, &none, rtf_now_ns());
	r->stop_flag = 1;
}

static void __attribute__((noinline)) prefault_stack(void)
{
	volatile unsigned char buf[RTF_RUN_STACK_PREFAULT];
	for (size_t i = 0; i < sizeof(buf); i += 4096)
		buf[i] = 0;
	buf[sizeof(buf) - 1] = 0;
}

static bool policy_is_rt(uint32_t p)
{
	return p == SCHED_FIFO || p == SCHED_RR || p == SCHED_DEADLINE;
}

/* --best-effort when the plugin's apply failed or left a real-time policy: plain
 * SCHED_OTHER, nice 0, pinned to the assigned CPU if any. */
static int apply_other(const struct rtf_task *t)
{
	struct rtf_sched_attr a = { .size = sizeof(a), .sched_policy = SCHED_OTHER };
	int rc = rtf_sched_setattr(0, &a, 0);
	if (rc == 0 && t->as.cpu >= 0) {
		cpu_set_t set;
		CPU_ZERO(&set);
		CPU_SET(t->as.cpu, &set);
		if (sched_setaffinity(0, sizeof(set), &set) < 0)
			rc = -errno;
	}
	return rc;
}

/* run_delay (ns, schedstat's second field) and involuntary switches of this thread;
 * -1 each when unreadable. No allocation: a pread into the stack. */
static void sched_counters(struct run_task *rt, int64_t *delay, int64_t *nivcsw)
{
	*delay = *nivcsw = -1;
	char b[96];
	ssize_t n = rt->schedstat_fd >= 0 ? pread(rt->schedstat_fd, b, sizeof(b) - 1, 0) : -1;
	if (n > 0) {
		b[n] = '\0';
		char *e;
		strtoull(b, &e, 10);
		*delay = (int64_t)strtoull(e, NULL, 10);
	}
	struct rusage ru;
	if (getrusage(RUSAGE_THREAD, &ru) == 0)
		*nivcsw = ru.ru_nivcsw;
}

/* SCHED_FLAG_DL_OVERRUN (requested by rtf_assign_apply when SIGXCPU is handled): the
 * kernel sends SIGXCPU when a SCHED_DEADLINE thread's job exhausts its runtime (the
 * CBS throttles it until the next replenishment). The signal is process-directed, and
 * the kernel hands it to the thread that overran when that thread does not block it
 * (complete_signal prefers the target task), so the handler counts it for the thread
 * it interrupts, through a pointer that only that thread's set-up writes. */
static __thread _Atomic uint64_t *tls_dl_overruns;

void rtf_run_on_dl_overrun(int sig)
{
	(void)sig;
	_Atomic uint64_t *c = tls_dl_overruns;
	if (c)
		atomic_fetch_add_explicit(c, 1, memory_order_relaxed);
}

/* Set-up on the task's own thread: name, stack, thread_init (before the policy is
 * raised), apply, and the kernel's view. Returns at the gate's verdict: 1 go, -1 abort. */
static int thread_setup(struct run_task *rt)
{
	struct run *r = rt->run;
	const struct rtf_task *t = rt->task;
	atomic_store(&rt->tid, rtf_gettid());
	tls_dl_overruns = &rt->dl_overruns;
	char name[16];
	snprintf(name, sizeof(name), "%s", t->name); /* the kernel keeps 15 chars */
	pthread_setname_np(pthread_self(), name);
	/* releases on time under SCHED_OTHER too (real-time policies ignore the slack) */
	prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
	prefault_stack();

	rt->init_rc = rtf_kind_thread_init(t->kind, rt->state);
	if (rt->init_rc == 0 && r->domains && t->as.cpu >= 0) {
		/* into its CPU's root domain before it is raised (RTF_SCHED_CPU_DOMAINS) */
		int jrc = rtf_cpuset_join(r->domains, t->as.cpu, rtf_gettid());
		if (jrc < 0) {
			rt->apply_rc = jrc;
			rtf_diag_set(&rt->diag, jrc, NULL, 0,
				     "task '%s': cannot move its thread into the cpuset of CPU %d: %s",
				     t->name, t->as.cpu, strerror(-jrc));
		}
	}
	if (rt->init_rc == 0 && rt->apply_rc == 0) {
		rt->apply_rc = rtf_sched_apply(r->ops, t, &r->ctx, &rt->diag);
		if (r->ctx.best_effort) {
			struct rtf_sched_attr k = { 0 };
			bool rt_left = rtf_sched_getattr(0, &k) == 0 && policy_is_rt(k.sched_policy);
			if (rt->apply_rc < 0 || rt_left) {
				rt->fallback_other = rt->apply_rc < 0;
				rt->apply_rc = apply_other(t);
				if (rt->apply_rc == 0)
					rt->diag.msg[0] = '\0';
			}
		}
	}
	memset(&rt->kattr, 0, sizeof(rt->kattr));
	rt->kattr.size = sizeof(rt->kattr);
	rt->kattr_rc = rtf_sched_getattr(0, &rt->kattr);
	if (rt->kattr_rc == 0 && r->set->n_resources &&
	    (rt->kattr.sched_policy == SCHED_FIFO || rt->kattr.sched_policy == SCHED_RR)) {
		/* glibc's priority-ceiling mutexes raise and restore the priority it has
		 * cached for the thread (set to SCHED_OTHER at creation); tell it the
		 * policy the scheduler applied, the same values, so that ceilings work */
		struct sched_param sp = { .sched_priority = (int)rt->kattr.sched_priority };
		pthread_setschedparam(pthread_self(), (int)rt->kattr.sched_policy, &sp);
	}
	CPU_ZERO(&rt->cpus);
	rt->cpus_rc = -pthread_getaffinity_np(pthread_self(), sizeof(rt->cpus), &rt->cpus);
	rt->schedstat_fd = -1;
	if (r->sched_cols) {
		rt->schedstat_fd = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
		sched_counters(rt, &rt->ss_delay, &rt->ss_nivcsw);
	}
	rtf_ktrace_mark_task(r->kt, rt->idx, t->name);

	pthread_mutex_lock(&r->mu);
	r->ready++;
	pthread_cond_broadcast(&r->cv);
	while (r->go == 0)
		pthread_cond_wait(&r->cv, &r->mu);
	int go = r->go;
	pthread_mutex_unlock(&r->mu);
	return go;
}

static inline void flush_skips(struct run_task *rt, int64_t *first, int64_t *count)
{
	if (*count > 0)
		rtf_trace_skip(rt->idx, *first, *count);
	*count = 0;
}

static void release_loop(struct run_task *rt)
{
	struct run *r = rt->run;
	const struct rtf_task *t = rt->task;
	const struct rtf_task_kind *kind = t->kind;
	const int64_t T = t->period_ns, D = t->deadline_ns, t0 = r->t0;
	const int64_t base = t0 + t->offset_ns;
	const bool skip_mode = t->on_overrun == RTF_OVERRUN_SKIP;
	/* release_lead (< T, config.c); auto: the largest of the last RTF_LEAD_WINDOW
	 * wake-up delays (wake minus the programmed l - lead), at most T / 4 */
	const bool lead_auto = t->release_lead_ns == RTF_LEAD_AUTO;
	const bool leading = t->release_lead_ns != 0;
	int64_t lead = lead_auto ? 0 : t->release_lead_ns;
	int64_t lead_w[RTF_LEAD_WINDOW] = { 0 };
	unsigned lead_i = 0;
	rt->lead_ns = lead;
	int64_t skip_first = 0, skip_count = 0;
	/* sporadic: l_{k+1} = l_k + gap drawn in [T, max], the same stream as simulate's */
	const bool sporadic = t->arrival == RTF_ARRIVAL_SPORADIC;
	uint64_t arr_rng = rtf__arrival_seed(r->opts->seed, t->name);
	int64_t l_sp = base;
	/* t0 from a task's thread: it runs on the run's CPUs, where the instance records */
	rtf_ktrace_mark_t0(r->kt, t0);

	for (int64_t k = 0;; k++) {
		const int64_t l = sporadic ? l_sp : base + k * T; /* the absolute timeline */
		int64_t end = rtf_run_end_eff(r);
		if (l >= end)
			break;
		int64_t now = rtf_now_ns();
		if (now < l) {
			flush_skips(rt, &skip_first, &skip_count);
			atomic_store_explicit(&rt->phase, RTF_PH_SLEEP, memory_order_relaxed);
			int rc = rtf_sleep_until(l - lead, &r->stop_flag);
			atomic_store_explicit(&rt->phase, RTF_PH_LOOP, memory_order_relaxed);
			if (rc == -EINTR) { /* a stop: look at the end of the run again */
				k--; /* the same release again (l_sp unchanged, no new draw) */
				continue;
			}
			if (rc < 0) {
				rt->loop_rc = rc;
				atomic_store(&r->failed, true);
				rtf_run_request_stop(r);
				break;
			}
			now = rtf_now_ns();
			if (leading) {
				const int64_t due = l - lead;
				if (lead_auto) {
					lead_w[lead_i++ % RTF_LEAD_WINDOW] = now - due;
					int64_t m = 0;
					for (unsigned i = 0; i < RTF_LEAD_WINDOW; i++)
						m = lead_w[i] > m ? lead_w[i] : m;
					lead = m < T / RTF_LEAD_AUTO_CAP_DIV ? m
									: T / RTF_LEAD_AUTO_CAP_DIV;
				}
				if (now < l) { /* on time: spin to l (at most lead) */
					const int64_t woke = now;
					do {
						rtf_cpu_relax();
						now = rtf_now_ns();
					} while (now < l);
					rt->lead_spin_ns += now - woke;
				} else {
					rt->lead_late++;
				}
				rt->lead_ns = lead;
			}
			end = rtf_run_end_eff(r);
		}
		/* job k is released: l <= now */
		bool after_end = now >= end;
		if ((skip_mode && l + T <= now) || (after_end && l + D <= now)) {
			if (skip_count++ == 0)
				skip_first = k;
			atomic_fetch_add_explicit(&rt->skipped, 1, memory_order_relaxed);
			if (after_end)
				atomic_fetch_add_explicit(&rt->dropped, 1, memory_order_relaxed);
			rtf_ktrace_mark_skip(r->kt, rt->idx, k, l - t0);
			if (sporadic)
				l_sp = l + rtf__arrival_gap(t, &arr_rng);
			continue;
		}
		flush_skips(rt, &skip_first, &skip_count);

		const struct rtf_job_info info = {
			.k = k, .arrival_ns = l, .deadline_ns = l + D, .release_rel_ns = l - t0,
		};
		atomic_store_explicit(&rt->cur_job, k, memory_order_relaxed);
		atomic_store_explicit(&rt->phase, RTF_PH_JOB, memory_order_relaxed);
		rtf__origin_take(rt); /* the chains' input stamps, before s (origin.c) */
		const int64_t s = rtf_now_ns();
		const int64_t c0 = rtf_thread_cpu_ns();
		const int jrc = rt->body.task ? rtf_body_job(&rt->body, &info)
					      : rtf_kind_job(kind, rt->state, &info);
		const int64_t c1 = rtf_thread_cpu_ns();
		const int64_t f = rtf_now_ns();
		int64_t origin[RTF_RECORD_ORIGINS];
		rtf__origin_give(rt, s - t0, origin); /* the output stamps, after f */
		const int cpu = sched_getcpu();
		atomic_store_explicit(&rt->phase, RTF_PH_LOOP, memory_order_relaxed);
		rtf_ktrace_mark_job(r->kt, rt->idx, k, l - t0, s - t0, f - t0); /* after f */
		int64_t wait_ns = -1, preempt = -1;
		if (r->sched_cols) {
			int64_t d1, v1;
			sched_counters(rt, &d1, &v1);
			if (d1 >= 0 && rt->ss_delay >= 0)
				wait_ns = d1 - rt->ss_delay;
			if (v1 >= 0 && rt->ss_nivcsw >= 0)
				preempt = v1 - rt->ss_nivcsw;
			rt->ss_delay = d1;
			rt->ss_nivcsw = v1;
		}

		rtf_trace_job(rt->idx, k, l - t0, s - t0, f - t0, c1 - c0, l + D - t0, cpu, origin,
			      r->n_origin);
		if (f > l + D) {
			atomic_fetch_add_explicit(&rt->late, 1, memory_order_relaxed);
			rtf_trace_overrun(rt->idx, k, f - (l + D));
		}
		size_t n = atomic_load_explicit(&rt->n, memory_order_relaxed);
		if (n < rt->cap) {
			rt->rec[n] = (struct rtf_record){
				.task = rt->idx, .cpu = cpu, .job = k, .arrival_ns = l - t0,
				.start_ns = s - t0, .end_ns = f - t0, .exec_ns = c1 - c0,
				.deadline_ns = l + D - t0, .wait_ns = wait_ns, .preemptions = preempt,
			};
			memcpy(rt->rec[n].origin_ns, origin, sizeof(origin));
			atomic_store_explicit(&rt->n, n + 1, memory_order_release);
		} else {
			atomic_fetch_add_explicit(&rt->unrecorded, 1, memory_order_relaxed);
		}
		atomic_fetch_add_explicit(&rt->jobs, 1, memory_order_release);
		atomic_store_explicit(&rt->cur_job, -1, memory_order_relaxed);
		if (sporadic)
			l_sp = l + rtf__arrival_gap(t, &arr_rng);
		if (jrc < 0) {
			rt->job_rc = jrc;
			rt->job_rc_k = k;
			atomic_store(&r->failed, true);
			rtf_run_request_stop(r);
			break;
		}
	}
	flush_skips(rt, &skip_first, &skip_count);
}

void *rtf_run_task_main(void *arg)
{
	struct run_task *rt = arg;
	if (thread_setup(rt) > 0)
		release_loop(rt);
	if (rt->schedstat_fd >= 0)
		close(rt->schedstat_fd);
	rt->schedstat_fd = -1;
	atomic_store_explicit(&rt->phase, RTF_PH_DONE, memory_order_release);
	return NULL;
}

/* Demote a runaway task's thread so it can never hold a CPU again. */
static void demote(struct run *r, struct run_task *rt, int64_t limit_after_end)
{
	struct rtf_sched_attr a = { .size = sizeof(a), .sched_policy = SCHED_IDLE };
	pid_t tid = atomic_load(&rt->tid);
	int rc = tid > 0 ? rtf_sched_setattr(tid, &a, 0) : -ESRCH;
	if (rc < 0) { /* SCHED_IDLE refused: at least plain SCHED_OTHER */
		a.sched_policy = SCHED_OTHER;
		a.sched_nice = 19;
		rc = tid > 0 ? rtf_sched_setattr(tid, &a, 0) : rc;
	}
	atomic_store(&rt->abandoned, true);
	atomic_store(&r->failed, true);
	rtf_run_request_stop(r);
	if (atomic_load(&r->wd_fired) == 0) {
		char lim[16];
		rtf_duration_human(limit_after_end, lim, sizeof(lim));
		int64_t k = atomic_load(&rt->cur_job);
		if (k >= 0)
			snprintf(r->wd_msg, sizeof(r->wd_msg),
				 "task '%s' job %lld did not finish %s after the end of the run "
				 "(one period plus a grace): runaway job; its thread was demoted to "
				 "%s and abandoned",
				 rt->task->name, (long long)k, lim,
				 rc == 0 && a.sched_policy == SCHED_IDLE ? "SCHED_IDLE" : "SCHED_OTHER");
		else
			snprintf(r->wd_msg, sizeof(r->wd_msg),
				 "task '%s' did not stop %s after the end of the run: its thread "
				 "was demoted and abandoned",
				 rt->task->name, lim);
	}
	atomic_fetch_add(&r->wd_fired, 1);
}

void *rtf_run_watchdog_main(void *arg)
{
	struct run *r = arg;
	pthread_setname_np(pthread_self(), "rtf-watchdog");
	atomic_store(&r->wd_tid, rtf_gettid());
	for (;;) {
		if (atomic_load(&r->wd_quit))
			break;
		int64_t base = rtf_run_end_eff(r);
		if (base < r->t0)
			base = r->t0;
		int64_t now = rtf_now_ns(), next = INT64_MAX;
		for (unsigned i = 0; i < r->n; i++) {
			struct run_task *rt = &r->t[i];
			if (!rt->created || atomic_load(&rt->abandoned) ||
			    atomic_load_explicit(&rt->phase, memory_order_acquire) == RTF_PH_DONE)
				continue;
			int64_t lim = base + rt->task->period_ns + r->grace;
			if (now >= lim)
				demote(r, rt, lim - base);
			else if (lim < next)
				next = lim;
		}
		if (next == INT64_MAX) {
			/* every thread is done or abandoned: wait for main to say quit */
			struct timespec ts = rtf_ns_to_ts(now + 100 * RTF_NS_PER_MS);
			clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
			continue;
		}
		struct timespec ts = rtf_ns_to_ts(next);
		clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL); /* EINTR: a kick */
	}
	return NULL;
}
