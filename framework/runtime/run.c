/* run.c - rtf_run_execute: run a task set for real (see rtf_run.h, run_thread.c).
 *
 * Order of a run, and what each step guarantees:
 *   1. scheduler: resolve, configure with the ":ARG", assign, admit (e.g. the
 *      SCHED_DEADLINE bandwidth); a refusal here starts nothing.
 *   2. run directory (refused if it exists, unless --force), config.yaml, and a
 *      check that the disk can hold the records.
 *   3. the leftovers of dead rtframe processes (rtf_stale.h: LTTng sessions, ftrace
 *      instances, cpusets) removed, one stderr line each; mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) (prefault.c: what the job path
 *      uses is made resident after step 4), then every kind's init and link, then the
 *      record buffers (one per task, sized duration/period + 2, prefaulted), then
 *      /dev/cpu_dma_latency held at 0 (as cyclictest does) for a real-time run.
 *   4. tracing (LTTng session) when built with it and not --no-trace; the machine's
 *      environment (rtf_env.h) and the kernel trace (rtf_ktrace.h: a private ftrace
 *      instance on the run's CPUs) unless --kernel-trace off; without it each job's
 *      schedstat counters (wait_ns, preemptions).
 *   5. for a policy flagged RTF_SCHED_CPU_DOMAINS (pedf), one exclusive cpuset per
 *      CPU of the set (rtf_cpuset.h), removed again in exec_finish whatever the
 *      run's end (normal, SIGINT/SIGTERM, a failure); each thread joins its CPU's
 *      cpuset before apply, and summary.json gets "domains" as the kernel reports.
 *      Then one thread per task, created with explicit SCHED_OTHER attributes (so nothing
 *      inherits a real-time policy from rtframe) and the stop signals blocked; each
 *      runs thread_init, then the plugin's apply ("create, then raise"), reads back
 *      the kernel's view and waits at a gate. Only when every thread applied its
 *      policy is a common t0 chosen; if any failed, no task releases at all.
 *   6. when every task is pinned and CPUs are left over, rtframe's own threads move
 *      to those (step_housekeeping, summary.json "housekeeping_cpus"); then the
 *      watchdog (SCHED_FIFO above every task), then the release.
 *   7. the main thread stays SCHED_OTHER: it shows the progress line, turns SIGINT,
 *      SIGTERM, SIGHUP or SIGQUIT into "stop releasing" and wakes sleeping threads for it.
 *   8. join, stop tracing, write kernel/trace.dat and remove the ftrace instance
 *      (whatever happened: also after a signal or a failure), write instances.csv
 *      then summary.json (last: its presence
 *      means every other file is complete), print the console summary.
 * A thread the watchdog abandoned (runaway job) is never joined and its kind state,
 * records and channels are deliberately leaked: it may still touch them. Under
 * AddressSanitizer the two roots of what is kept (the run, and through it the task
 * table, states and records; the channel registry and its channels) are marked for
 * LeakSanitizer, so its reports stay about real leaks.
 */
#include "rtf_fixed_prio.h"
#include "rtf_run.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/statvfs.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include "rtf_chan_registry.h"
#include "rtf_config.h"
#include "rtf_core.h"
#include "rtf_build.h" /* RTF_VERSION */
#include "rtf_env.h"
#include "rtf_json.h"
#include "rtf_ktrace.h"
#include "rtf_rundir.h"
#include "rtf_summary.h"
#include "rtf_trace.h"
#include "rtf_why.h"
#include "run_priv.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTF_RUN_LSAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(RTF_RUN_LSAN)
#define RTF_RUN_LSAN 1
#endif
#ifdef RTF_RUN_LSAN
#include <sanitizer/lsan_interface.h>
#endif

const char *rtf_sched_policy_name(int policy)
{
	const char *n = rtf__policy_name(policy);
	return n ? n : "unknown";
}

/* ---- signals: SIGINT/SIGTERM/SIGHUP/SIGQUIT stop releasing (a closed terminal or an
 * ssh drop ends the run like ^C: instances.csv, summary.json, the LTTng session
 * destroyed); a private signal wakes sleepers ---- */

static struct run *_Atomic current_run;

static void on_stop_signal(int sig)
{
	struct run *r = atomic_load(&current_run);
	if (!r)
		return;
	int none = 0;
	atomic_compare_exchange_strong(&r->signo, &none, sig);
	rtf_run_request_stop(r);
}

static void on_wake_signal(int sig)
{
	(void)sig; /* only interrupts clock_nanosleep */
}

static const int stop_signals[] = { SIGINT, SIGTERM, SIGHUP, SIGQUIT };
#define N_STOP_SIGNALS (sizeof(stop_signals) / sizeof(stop_signals[0]))

struct saved_signals {
	struct sigaction stop[N_STOP_SIGNALS], wake, xcpu;
	bool installed;
};

static void signals_install(struct run *r, struct saved_signals *sv)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof(sa));
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_stop_signal; /* no SA_RESTART: the main loop's sleep returns */
	atomic_store(&current_run, r);
	for (size_t i = 0; i < N_STOP_SIGNALS; i++) {
		sigaction(stop_signals[i], &sa, &sv->stop[i]);
		/* started ignoring it (a background job's ^C, nohup's SIGHUP): keep that */
		if (sv->stop[i].sa_handler == SIG_IGN)
			sigaction(stop_signals[i], &sv->stop[i], NULL);
	}
	sa.sa_handler = on_wake_signal;
	sa.sa_flags = SA_RESTART; /* clock_nanosleep returns EINTR regardless */
	sigaction(r->wake_sig, &sa, &sv->wake);
	/* before any task thread applies its policy: rtf_assign_apply asks for
	 * SCHED_FLAG_DL_OVERRUN only when SIGXCPU is handled (its default dumps core) */
	sa.sa_handler = rtf_run_on_dl_overrun;
	sigaction(SIGXCPU, &sa, &sv->xcpu);
	sv->installed = true;
}

static void signals_restore(struct run *r, struct saved_signals *sv)
{
	if (!sv->installed)
		return;
	for (size_t i = 0; i < N_STOP_SIGNALS; i++)
		sigaction(stop_signals[i], &sv->stop[i], NULL);
	sigaction(r->wake_sig, &sv->wake, NULL);
	sigaction(SIGXCPU, &sv->xcpu, NULL);
	atomic_store(&current_run, NULL);
	sv->installed = false;
}

/* ---- helpers ---- */

static void warn_add(char *buf, size_t len, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void warn_add(char *buf, size_t len, const char *fmt, ...)
{
	size_t n = strlen(buf);
	if (n && n + 2 < len) {
		memcpy(buf + n, "; ", 3);
		n += 2;
	}
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf + n, len - n, fmt, ap);
	va_end(ap);
}

static size_t releases_of(const struct rtf_task *t, int64_t duration)
{
	if (t->period_ns <= 0 || t->offset_ns >= duration)
		return 0;
	int64_t span = duration - t->offset_ns;
	return (size_t)((span + t->period_ns - 1) / t->period_ns); /* l_k < end */
}

static int64_t read_proc_i64(const char *path, int64_t dflt)
{
	FILE *f = fopen(path, "r");
	long long v;
	if (!f)
		return dflt;
	int ok = fscanf(f, "%lld", &v) == 1;
	fclose(f);
	return ok ? (int64_t)v : dflt;
}

/* Like cyclictest: while a real-time run lasts, ask the PM QoS layer for zero CPU
 * wake-up latency (no deep C-states) by holding /dev/cpu_dma_latency open with 0
 * written to it; closing the fd drops the request. -1 when not possible. */
static int dma_latency_hold(void)
{
	int fd = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
	if (fd < 0)
		return -1;
	int32_t zero = 0;
	if (write(fd, &zero, sizeof(zero)) != (ssize_t)sizeof(zero)) {
		close(fd);
		return -1;
	}
	return fd;
}

/* One line for a task whose set-up failed. */
static int setup_error(struct run *r, struct run_task *rt, struct rtf_diag *diag)
{
	const struct rtf_task *t = rt->task;
	if (rt->init_rc < 0)
		return rtf_diag_set(diag, rt->init_rc, NULL, 0,
				    "task '%s': thread_init of kind '%s' failed: %s", t->name,
				    t->kind->name, rtf_strerror(rt->init_rc));
	int rc = rt->apply_rc;
	const char *why = rt->diag.msg[0] ? rt->diag.msg : rtf_strerror(rc);
	const bool nopriv = rc == -EPERM || rc == RTF_E_NOPRIV;
	const bool unsched = rc == -EBUSY || rc == RTF_E_UNSCHED;
	/* the kernel's refusals are worded by the scheduler that asked (for the built-in
	 * ones rtf_assign_apply, schedulers/fixed_prio.c), not again here */
	if ((nopriv || unsched) && rt->diag.msg[0])
		return rtf_diag_set(diag, nopriv ? RTF_E_NOPRIV : RTF_E_UNSCHED, NULL, 0, "%s", why);
	if (nopriv) {
		return rtf_diag_set(diag, RTF_E_NOPRIV, NULL, 0,
				    "task '%s': cannot set its %s scheduling policy (%s): real-time "
				    "policies need root or CAP_SYS_NICE (for SCHED_FIFO also an "
				    "rtprio limit, ulimit -r); use --best-effort to run under "
				    "SCHED_OTHER with results flagged not real-time",
				    t->name, rtf_sched_policy_name(t->as.policy), why);
	}
	return rtf_diag_set(diag, unsched ? RTF_E_UNSCHED : rc < 0 ? rc : -EIO, NULL, 0,
			    "task '%s': scheduler '%s' could not apply its policy: %s", t->name,
			    r->ops->name, why);
}

/* config.yaml through the run directory (tmp + rename, no symlink followed): the
 * loader's saver writes by path, so it is handed the already-open tmp file. */
static int write_config(struct rtf_rundir *rd, const struct rtf_taskset *set,
			struct rtf_diag *diag)
{
	FILE *f = rtf_rundir_fopen(rd, "config.yaml", diag);
	if (!f)
		return -EIO;
	char p[64];
	snprintf(p, sizeof(p), "/proc/self/fd/%d", fileno(f));
	char alt[PATH_MAX + 16];
	if (access(p, W_OK) != 0) {
		snprintf(alt, sizeof(alt), "%s/config.yaml.tmp", rd->path);
		snprintf(p, sizeof(p), "%s", "");
	}
	int rc = rtf_config_save(set, p[0] ? p : alt, diag);
	if (rc < 0) {
		rtf_rundir_abort(rd, f, "config.yaml");
		return rc;
	}
	if (fseek(f, 0, SEEK_END) != 0) /* keep our FILE consistent with the saver's writes */
		clearerr(f);
	return rtf_rundir_commit(rd, f, "config.yaml", diag);
}

/* A CPU set as a JSON array of CPU numbers, "[0,2]"; "[]" for NULL. */
static void json_cpu_list(FILE *m, const cpu_set_t *cpus)
{
	fputc('[', m);
	for (int c = 0, first = 1; cpus && c < CPU_SETSIZE; c++)
		if (CPU_ISSET(c, cpus)) {
			fprintf(m, first ? "%d" : ",%d", c);
			first = 0;
		}
	fputc(']', m);
}

/* ",\"assigned\":{...},\"kernel\":{...}": what the task was given, known from its
 * release on (also in the live file, for rtframe recover) */
static void task_sched_json(FILE *m, struct run_task *rt)
{
	const struct rtf_assign *a = &rt->task->as;
	fprintf(m,
		",\"assigned\":{\"policy\":\"%s\",\"priority\":%d,\"nice\":%d,\"cpu\":%d,"
		"\"runtime_ns\":%" PRId64 ",\"deadline_ns\":%" PRId64 ",\"period_ns\":%" PRId64
		",\"rank\":%d}",
		rtf_sched_policy_name(a->policy), a->priority, a->nice, a->cpu, a->dl_runtime_ns,
		a->dl_deadline_ns, a->dl_period_ns, a->rank);
	if (rt->created && rt->kattr_rc == 0) {
		const struct rtf_sched_attr *k = &rt->kattr;
		fprintf(m,
			",\"kernel\":{\"policy\":\"%s\",\"policy_id\":%u,\"priority\":%u,\"nice\":%d,"
			"\"runtime_ns\":%" PRIu64 ",\"deadline_ns\":%" PRIu64 ",\"period_ns\":%" PRIu64
			",\"flags\":%" PRIu64 ",\"cpus\":",
			rtf_sched_policy_name((int)k->sched_policy), k->sched_policy,
			k->sched_priority, k->sched_nice, k->sched_runtime, k->sched_deadline,
			k->sched_period, k->sched_flags);
		json_cpu_list(m, rt->cpus_rc == 0 ? &rt->cpus : NULL);
		fputc('}', m);
	} else {
		fputs(",\"kernel\":null", m);
	}
}

/* ",\"assigned\":{...},\"kernel\":{...},..." plus the kind's report, for summary.json */
static char *task_extra(struct run_task *rt, bool report)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	if (!m)
		return NULL;
	task_sched_json(m, rt);
	/* SCHED_DEADLINE with SCHED_FLAG_DL_OVERRUN: the SIGXCPUs the kernel sent for
	 * budget exhaustions (the CBS throttled the thread: why's `budget` cause). The
	 * kernel checks the flag from its tick while the thread runs, so the count is a
	 * lower bound (a budget shorter than the tick can run out unseen); null where
	 * nothing counts them */
	if (rt->created && rt->kattr_rc == 0 && rt->kattr.sched_policy == SCHED_DEADLINE &&
	    (rt->kattr.sched_flags & SCHED_FLAG_DL_OVERRUN))
		fprintf(m, ",\"budget_overruns\":%" PRIu64, atomic_load(&rt->dl_overruns));
	else
		fputs(",\"budget_overruns\":null", m);
	/* release_lead: what the spin to l cost, and the wake-ups it did not anticipate */
	if (rt->task->release_lead_ns)
		fprintf(m, ",\"release_lead\":{\"auto\":%s,\"lead_ns\":%" PRId64
			",\"spin_ns\":%" PRId64 ",\"late\":%" PRIu64 "}",
			rt->task->release_lead_ns == RTF_LEAD_AUTO ? "true" : "false",
			rt->lead_ns, rt->lead_spin_ns, rt->lead_late);
	else
		fputs(",\"release_lead\":null", m);
	fprintf(m, ",\"records_truncated\":%s,\"unrecorded_jobs\":%" PRIu64 ",\"runaway\":%s",
		atomic_load(&rt->unrecorded) ? "true" : "false", atomic_load(&rt->unrecorded),
		atomic_load(&rt->abandoned) ? "true" : "false");
	char *blocked = rtf_locks_task_json(&rt->run->locks, rt->idx);
	if (blocked)
		fputs(blocked, m);
	free(blocked);
	if (report && rt->inited)
		rtf_kind_report(rt->task->kind, rt->state, m);
	if (fclose(m) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

/* The progress line: on a terminal redrawn in place (final: ended by a newline);
 * elsewhere only the final one, as a plain line. */
static void progress_line(struct run *r, const char *label, bool final, bool tty)
{
	int64_t now = rtf_now_ns(), el = now > r->t0 ? now - r->t0 : 0;
	if (el > r->end - r->t0)
		el = r->end - r->t0;
	uint64_t jobs = 0, miss = 0, skip = 0;
	for (unsigned i = 0; i < r->n; i++) {
		jobs += atomic_load_explicit(&r->t[i].jobs, memory_order_relaxed);
		miss += atomic_load_explicit(&r->t[i].late, memory_order_relaxed);
		skip += atomic_load_explicit(&r->t[i].skipped, memory_order_relaxed);
	}
	char e[16], d[16];
	rtf_duration_human(el, e, sizeof(e));
	rtf_duration_human(r->end - r->t0, d, sizeof(d));
	fprintf(stderr, "%s%s  %s / %s  jobs %" PRIu64 "  misses %" PRIu64 "%s",
		tty ? "\r\033[K" : "", label ? label : r->set->name, e, d, jobs, miss + skip,
		final ? "\n" : "");
	fflush(stderr);
}

static bool task_finished(struct run_task *rt)
{
	return !rt->created || atomic_load(&rt->abandoned) ||
	       atomic_load_explicit(&rt->phase, memory_order_acquire) == RTF_PH_DONE;
}

/* rtf_sched_prepare's vet for a real run: a simulation-only policy is refused, and
 * the run's duration (the set's, or --duration) must be positive. */
struct run_vet {
	struct rtf_taskset *set;
	const struct rtf_run_opts *opts;
};

static int run_vet(const struct rtf_sched_ops *ops, void *arg, struct rtf_diag *diag)
{
	struct run_vet *v = arg;
	struct rtf_taskset *set = v->set;
	if (!RTF_SCHED_HAS(ops, apply, 1u))
		return rtf_diag_set(diag, RTF_E_NOTSUP, set->path,
				    rtf_config_line(set, "scheduler"),
				    "scheduler '%s' is simulation-only (it has no apply op); use "
				    "rtframe simulate",
				    ops->name);
	if (v->opts->duration_ns > 0)
		set->duration_ns = v->opts->duration_ns;
	if (set->duration_ns <= 0)
		return rtf_diag_set(diag, -EINVAL, set->path, rtf_config_line(set, "duration"),
				    "duration must be > 0");
	return 0;
}

/* ---- the run: one function per step, in the order of the file header ---- */

/* What the steps share. Each step returns where the run goes next. */
struct exec {
	struct run *r;
	struct rtf_taskset *set;
	const struct rtf_run_opts *opts;
	struct rtf_run_result *res;
	struct rtf_diag *diag;
	int rc;
	struct rtf_rundir rd;
	struct rtf_chan_registry *reg;
	struct rtf_trace_session *sess;
	struct rtf_trace_stats tst;
	struct saved_signals sv;
	bool traced, locked, gate_init, leak;
	int dma_fd;
	int64_t t_done;
	size_t total_cap;
	int max_prio;
	sigset_t old_mask; /* the main thread's own mask (the stop signals not blocked) */
	char warning[1024];
	struct rtf_recset rs;
	struct rtf_env *env;    /* NULL when it could not be allocated */
	char kt_why[1100];      /* why the kernel trace is not recorded */
	char kt_name[32];       /* its instance */
	/* the kernel trace's instance is set up on a thread of its own (kt_start_main)
	 * while the LTTng session begins and the memory is made resident: its tracefs
	 * writes wait on the kernel (resizing and clearing the ring buffers, about 45 ms
	 * here), not on a CPU. kt_join() takes its result before anything uses r->kt. */
	pthread_t kt_thr;
	bool kt_started;
	int kt_rc;
	cpu_set_t kt_cpus;
	struct rtf_diag kt_diag;
	struct rtf_ktrace_stats kst;
	const char *stopped_in; /* the start-up step a stop signal ended, NULL none */
	/* housekeeping (step_housekeeping): the CPUs rtframe's own threads were moved
	 * to, and the main thread's affinity before, restored at the end */
	bool hk_on;
	cpu_set_t hk, hk_saved;
	char session[64];       /* the LTTng session's name, for the live file */
};

enum exec_next {
	EXEC_GO,      /* the next step */
	EXEC_BAD,     /* refused before the run directory exists */
	EXEC_DISCARD, /* refused after the run directory was created */
	EXEC_FINI,    /* failed before or at the start: nothing is kept */
	EXEC_TRACE,   /* threads are done (or never released): stop tracing */
	EXEC_KEPT,    /* results written: keep the run directory */
	EXEC_STOP,    /* a stop signal during start-up: nothing is released, results kept */
};

/* A stop signal arrived during start-up: the step `where` ends it (see step_stopped). */
static enum exec_next start_stop(struct exec *x, const char *where)
{
	if (!x->stopped_in)
		x->stopped_in = where;
	return EXEC_STOP;
}

/* The live file (RTF_RUN_LIVE): what `rtframe recover` needs to know of a run
 * whose process died: its pid, its LTTng session, its t0, and from the release on
 * the summary.json members known then ("summary ..." and "task I ..." lines, one
 * line of JSON members each). Rewritten (tmp + rename)
 * as the run learns them; removed with the stream when the run completes. */
static char *top_extra_json(struct exec *x, const char *kt_why);
static char *domains_json(struct exec *x);

static void live_write(struct exec *x)
{
	struct rtf_diag d = { .msg = "" };
	FILE *f = rtf_rundir_fopen(&x->rd, RTF_RUN_LIVE, &d);
	if (!f)
		return; /* best effort: recover then finds the session by its directory */
	fprintf(f, "pid %d\n", (int)getpid());
	if (x->session[0])
		fprintf(f, "session %s\n", x->session);
	if (x->r->go == 1) {
		fprintf(f, "t0_monotonic_ns %" PRId64 "\nreal_time %d\nbest_effort %d\n", x->r->t0,
			x->res->real_time ? 1 : 0, x->r->ctx.best_effort ? 1 : 0);
		/* summary.json's members known from the release on, each one line of JSON
		 * (strings escaped): the run's own (seed, locks, environment, the kernel
		 * trace's mode) and per task what it was given and what the kernel says */
		char *top = top_extra_json(x, x->r->kt ? "the run was killed before it wrote "
						       "kernel/trace.dat"
						     : NULL);
		char *dom = domains_json(x);
		if (top)
			fprintf(f, "summary %s%s\n", top, dom ? dom : "");
		free(top);
		free(dom);
		for (unsigned i = 0; i < x->r->n; i++) {
			fprintf(f, "task %u ", i);
			task_sched_json(f, &x->r->t[i]);
			fputc('\n', f);
		}
	}
	if (rtf_rundir_commit(&x->rd, f, RTF_RUN_LIVE, &d) < 0)
		return;
}

/* release_lead spins at the thread's own priority: under SCHED_DEADLINE the spin
 * would run on the job's runtime (and the CBS could throttle the job before l) */
static int lead_vet(const struct rtf_taskset *set, struct rtf_diag *diag)
{
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (!t->release_lead_ns || t->as.policy != SCHED_DEADLINE)
			continue;
		char key[128];
		snprintf(key, sizeof(key), "tasks.%s.release_lead", t->name);
		return rtf_diag_set(diag, RTF_E_CONFIG, set->path, rtf_config_line(set, key),
				    "tasks.%s.release_lead: cannot run under scheduler '%s' "
				    "(SCHED_DEADLINE): the spin to each arrival would consume the "
				    "job's runtime; use a fixed-priority scheduler (rm, dm, fifo) "
				    "or drop release_lead",
				    t->name, set->scheduler);
	}
	return 0;
}

int rtf_run_vet(const struct rtf_taskset *set, bool best_effort, struct rtf_diag *diag)
{
	int rc = lead_vet(set, diag);
	return rc < 0 ? rc : rtf_locks_vet(set, best_effort, diag);
}

/* 1. scheduler: prepare (vet, configure, assign), admit, the task table */
static enum exec_next step_scheduler(struct exec *x)
{
	struct run *r = x->r;
	struct rtf_sched_ctx base = x->opts->sched;
	base.best_effort = x->opts->best_effort || x->opts->sched.best_effort;
	base.line_of = rtf_config_line;
	struct run_vet vet = { .set = x->set, .opts = x->opts };
	/* the task limit first: nothing below should have to work through 10,000 tasks */
	if ((x->rc = rtf_run_check_tasks(x->set, x->opts->max_tasks, x->diag)) < 0)
		return EXEC_BAD;
	/* LTTng-UST's plugin variables (rtf_trace.h): liblttng-ust, which reads them, is
	 * loaded only when the trace begins; as root a traced run with either set is
	 * refused here, before anything is written, unless --trust-env */
	if (!x->opts->no_trace && rtf_trace_available() &&
	    (x->rc = rtf_trace_env_check(x->diag)) < 0)
		return EXEC_BAD;
	if ((x->rc = rtf_sched_prepare(x->set, &base, run_vet, &vet, &r->ops, &r->ctx, x->diag)) <
	    0)
		return EXEC_BAD;
	/* what the run will lock, against what this process may lock (limits.c) */
	bool traced = !x->opts->no_trace && !x->opts->trace_external;
	if ((x->rc = rtf_run_check_memory(x->set, 0, traced, r->ctx.best_effort, x->diag)) < 0) {
		x->res->failed = 1;
		return EXEC_BAD;
	}
	if ((x->rc = rtf_sched_cpus_present(x->set, &r->ctx, x->diag)) < 0)
		return EXEC_BAD;
	if (!r->ctx.best_effort && (x->rc = rtf_sched_admit(r->ops, x->set, &r->ctx, x->diag)) < 0) {
		int rc = x->rc;
		if (rc == -EBUSY || rc == RTF_E_UNSCHED || rc == -EPERM || rc == RTF_E_NOPRIV)
			x->res->failed = 1;
		return EXEC_BAD;
	}
	r->n = x->set->n_tasks;
	r->t = calloc(r->n ? r->n : 1, sizeof(*r->t));
	if (!r->t) {
		x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0, "out of memory");
		return EXEC_BAD;
	}
	int64_t maxT = 0;
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		rt->run = r;
		rt->task = &x->set->tasks[i];
		rt->idx = i;
		rt->cap = releases_of(rt->task, x->set->duration_ns) + 2;
		atomic_init(&rt->cur_job, -1);
		x->total_cap += rt->cap;
		if (rt->task->period_ns > maxT)
			maxT = rt->task->period_ns;
	}
	r->grace = maxT > RTF_RUN_GRACE_NS ? maxT : RTF_RUN_GRACE_NS;
	/* a resource used by no task: the same warning as check gives */
	for (unsigned k = 0; k < x->set->n_resources; k++) {
		bool used = false;
		for (unsigned i = 0; i < r->n && !used; i++)
			used = rtf__body_uses(&x->set->tasks[i], k);
		if (!used)
			warn_add(x->warning, sizeof(x->warning), "%s:%d: resources.%s: used by no task",
				 x->set->path ? x->set->path : "-", x->set->resources[k].line,
				 x->set->resources[k].name);
	}
	/* --best-effort runs every thread SCHED_OTHER: no ceiling (its lock would fail
	 * with EINVAL in the first critical section), and no release_lead under
	 * SCHED_DEADLINE; refused before anything runs */
	if ((x->rc = rtf_run_vet(x->set, r->ctx.best_effort, x->diag)) < 0)
		return EXEC_BAD;
	/* the locks need the assigned priorities (ceilings); refused before any output */
	size_t *caps = calloc(r->n ? r->n : 1, sizeof(*caps));
	if (!caps) {
		x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0, "out of memory");
		return EXEC_BAD;
	}
	for (unsigned i = 0; i < r->n; i++)
		caps[i] = r->t[i].cap;
	x->rc = rtf_locks_init(&r->locks, x->set, caps, x->diag);
	free(caps);
	if (x->rc < 0)
		return EXEC_BAD;
	r->locks_init = true;
	return EXEC_GO;
}

/* 2a. the run directory: --out, or the first free default path */
static int rundir_create(struct exec *x)
{
	if (x->opts->out_dir)
		return rtf_rundir_create(&x->rd, x->opts->out_dir, x->opts->force, x->diag);
	char base[PATH_MAX - 8], p[PATH_MAX];
	int rc = rtf_rundir_default_path(base, sizeof(base), x->set->name);
	if (rc < 0) {
		rtf_diag_set(x->diag, rc, NULL, 0, "cannot make a default output path");
		return rc;
	}
	for (int k = 1; k < 100; k++) {
		if (k == 1)
			snprintf(p, sizeof(p), "%s", base);
		else
			snprintf(p, sizeof(p), "%s-%d", base, k);
		struct rtf_diag d2 = { .msg = "" };
		rc = rtf_rundir_create(&x->rd, p, false, &d2);
		if (rc != RTF_E_EXISTS) {
			if (rc < 0)
				rtf_diag_set(x->diag, rc, NULL, 0, "%s", d2.msg);
			break;
		}
	}
	if (rc == RTF_E_EXISTS)
		rtf_diag_set(x->diag, rc, NULL, 0, "%s and 98 variants of it exist; use --out", base);
	return rc;
}

/* 2. run directory, signal handlers, config.yaml, free space for the records */
static enum exec_next step_rundir(struct exec *x)
{
	struct run *r = x->r;
	if ((x->rc = rundir_create(x)) < 0)
		return EXEC_BAD;
	snprintf(x->res->out_dir, sizeof(x->res->out_dir), "%s", x->rd.path);
	signals_install(r, &x->sv);
	if ((x->rc = write_config(&x->rd, x->set, x->diag)) < 0) {
		x->res->failed = 1;
		return EXEC_DISCARD;
	}
	live_write(x);
	struct statvfs vfs;
	if (fstatvfs(x->rd.fd, &vfs) == 0) {
		/* ~60 bytes per CSV row (96 allowed), the summary ~4 KiB per task */
		uint64_t need = (uint64_t)x->total_cap * 96u + (uint64_t)r->n * 4096u + 65536u;
		uint64_t have = (uint64_t)vfs.f_bavail * vfs.f_frsize;
		if (have < need) {
			x->rc = rtf_diag_set(x->diag, -ENOSPC, NULL, 0,
					     "%s: not enough free space for this run's records (need "
					     "about %" PRIu64 " KiB, %" PRIu64 " KiB free)",
					     x->rd.path, need / 1024, have / 1024);
			x->res->failed = 1;
			return EXEC_DISCARD;
		}
	}
	return EXEC_GO;
}

/* The step phase of a body (RTF_KIND_STEP): the kind's own job, on the task's thread. */
static int body_step(void *ctx, const struct rtf_job_info *job)
{
	struct run_task *rt = ctx;
	return rtf_kind_job(rt->task->kind, rt->state, job);
}

/* 3a. every kind's init, then every kind's link */
static enum exec_next kinds_init(struct exec *x)
{
	struct run *r = x->r;
	struct rtf_taskset *set = x->set;
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (rtf_run_stopping(r))
			return start_stop(x, "kinds");
		struct rtf_task_env env;
		rtf_task_env_init(&env, set, i, x->opts->seed, x->reg);
		env.locks = rtf_locks_of(&r->locks, i);
		x->rc = rtf_kind_init(rt->task->kind, rt->task, &env, &rt->state, x->diag);
		if (x->rc < 0) {
			rtf_diag_set(x->diag, x->rc, set->path, rt->task->line,
				     "task '%s': kind '%s' init failed: %s", rt->task->name,
				     rt->task->kind->name, rtf_strerror(x->rc));
			return EXEC_FINI; /* bad input: exit 2 */
		}
		rt->inited = true;
		if ((rtf_kind_flags(rt->task->kind) & RTF_KIND_STEP) && rt->task->n_body)
			rt->body = (struct rtf_body_exec){ .task = rt->task, .locks = env.locks,
							   .step = body_step, .step_ctx = rt };
	}
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (rtf_run_stopping(r))
			return start_stop(x, "kinds");
		struct rtf_task_env env;
		rtf_task_env_init(&env, set, i, x->opts->seed, x->reg);
		if ((x->rc = rtf_kind_link(rt->task->kind, rt->state, &env, x->diag)) < 0) {
			rtf_diag_set(x->diag, x->rc, set->path, rt->task->line,
				     "task '%s': kind '%s' link failed: %s", rt->task->name,
				     rt->task->kind->name, rtf_strerror(x->rc));
			return EXEC_FINI;
		}
	}
	return EXEC_GO;
}

/* 3. the leftovers of dead runs swept, memory locked, kinds, record buffers
 * (prefaulted), cpu_dma_latency */
static void run_cpus_of(const struct rtf_taskset *set, cpu_set_t *cpus);

static void *kt_start_main(void *p)
{
	struct exec *x = p;
	x->kt_rc = rtf_ktrace_start(&x->r->kt, &x->kt_cpus, 0, &x->kt_diag);
	return NULL;
}

/* Start the kernel trace's set-up (unless --kernel-trace off); the stop signals stay
 * with the main thread. Where no thread can be made, it is done in kt_join(). */
static void kt_begin(struct exec *x)
{
	if ((enum rtf_ktrace_mode)x->opts->kernel_trace == RTF_KTRACE_OFF)
		return;
	static bool cleanup_registered;
	if (!cleanup_registered)
		cleanup_registered = atexit(rtf_ktrace_emergency_cleanup) == 0;
	run_cpus_of(x->set, &x->kt_cpus);
	x->kt_diag.msg[0] = '\0';
	/* libtracefs loaded here: on the thread, its dlopen waited for the loader while
	 * this thread's rtf_trace_load ran the LTTng-UST provider's constructor (its
	 * registration with the session daemon), and the set-up took 15-18 ms longer */
	rtf_ktrace_load();
	sigset_t block, old;
	sigemptyset(&block);
	for (size_t i = 0; i < N_STOP_SIGNALS; i++)
		sigaddset(&block, stop_signals[i]);
	pthread_sigmask(SIG_BLOCK, &block, &old);
	x->kt_started = pthread_create(&x->kt_thr, NULL, kt_start_main, x) == 0;
	pthread_sigmask(SIG_SETMASK, &old, NULL);
}

/* The kernel trace's set-up result: r->kt, x->kt_rc and x->kt_diag are the thread's
 * (or, when no thread was made, this call's) from here on. Idempotent. */
static void kt_join(struct exec *x)
{
	if (x->kt_started) {
		pthread_join(x->kt_thr, NULL);
		x->kt_started = false;
	}
}

static enum exec_next step_setup(struct exec *x)
{
	struct run *r = x->r;
	/* what dead rtframe processes left (rtf_stale.h): removed, one line each */
	rtf_trace_sweep_dead(stderr);
	rtf_ktrace_sweep_dead(stderr);
	rtf_cpuset_sweep_dead(stderr);
	kt_begin(x);
	/* the LTTng-UST provider module (rtf_tp_ops.h), loaded before the memory is
	 * locked: under mlockall liblttng-ust's start-up takes 2-3 times longer. The
	 * environment check passed in step_scheduler; a module that cannot be loaded
	 * is reported by rtf_trace_begin, which tries again */
	if (!x->opts->no_trace && rtf_trace_available()) {
		struct rtf_diag ld = { .msg = "" };
		(void)rtf_trace_load(&ld);
	}
	if (rtf_run_mlock() == 0) {
		x->locked = true;
	} else if (!r->ctx.best_effort) {
		x->rc = rtf_diag_set(x->diag, RTF_E_NOPRIV, NULL, 0,
				     "mlockall failed (%s): locking memory needs root or "
				     "CAP_IPC_LOCK (or a large enough ulimit -l); use --best-effort "
				     "to run anyway",
				     strerror(errno));
		x->res->failed = 1;
		return EXEC_DISCARD;
	} else {
		warn_add(x->warning, sizeof(x->warning), "memory not locked (mlockall: %s)",
			 strerror(errno));
	}
	if (!(x->reg = rtf_chan_registry_new(x->set))) {
		x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0, "out of memory");
		return EXEC_FINI;
	}
	enum exec_next kn = kinds_init(x);
	if (kn != EXEC_GO)
		return kn == EXEC_STOP ? kn : EXEC_FINI;
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (rtf_run_stopping(r))
			return start_stop(x, "records");
		rt->rec = calloc(rt->cap, sizeof(*rt->rec));
		if (!rt->rec) {
			x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0,
					     "task '%s': cannot allocate records for %zu jobs "
					     "(shorten the duration)",
					     rt->task->name, rt->cap);
			x->res->failed = 1;
			return EXEC_FINI;
		}
		memset(rt->rec, 0, rt->cap * sizeof(*rt->rec)); /* prefault */
	}
	if (rtf__run_origin_init(r) < 0) {
		x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0, "out of memory (chain stamps)");
		x->res->failed = 1;
		return EXEC_FINI;
	}
	/* the records reach the run directory while the run runs (stream.c) */
	int src = rtf_run_stream_open(r, x->rd.fd);
	if (src == 0)
		src = rtf_run_stream_start(r);
	if (src < 0) {
		rtf_run_stream_stop(r);
		warn_add(x->warning, sizeof(x->warning),
			 "the records are not streamed to %s (%s): a killed run cannot be "
			 "recovered from it", RTF_RUN_STREAM, strerror(-src));
	}
	if (read_proc_i64("/proc/sys/kernel/sched_rt_runtime_us", 0) < 0)
		warn_add(x->warning, sizeof(x->warning),
			 "kernel RT throttling is disabled (sched_rt_runtime_us = -1): a runaway "
			 "job holds its CPU until the watchdog demotes it");
	if (!r->ctx.best_effort && (x->dma_fd = dma_latency_hold()) < 0)
		warn_add(x->warning, sizeof(x->warning),
			 "could not hold /dev/cpu_dma_latency at 0: CPU idle states may add "
			 "wake-up latency");
	return EXEC_GO;
}

/* 4. tracing, unless --no-trace or built without it */
static enum exec_next step_trace_begin(struct exec *x)
{
	if (x->opts->no_trace || !rtf_trace_available())
		return EXEC_GO;
	char abs[PATH_MAX], tdir[PATH_MAX + 8];
	if (!realpath(x->rd.path, abs))
		snprintf(abs, sizeof(abs), "%s", x->rd.path);
	snprintf(tdir, sizeof(tdir), "%s/trace", abs);
	double rate = 0;
	for (unsigned i = 0; i < x->r->n; i++)
		rate += 1e9 / (double)x->set->tasks[i].period_ns;
	struct rtf_trace_opts to = { .external = x->opts->trace_external,
				     .events_per_sec = rate,
				     .duration_ns = x->set->duration_ns,
				     .stop = &x->r->stop_flag };
	if (rtf_run_stopping(x->r))
		return start_stop(x, "trace");
	if ((x->rc = rtf_trace_begin(x->set, tdir, &to, &x->sess, x->diag)) < 0) {
		if (rtf_run_stopping(x->r)) { /* interrupted while LTTng started */
			x->rc = 0;
			x->diag->msg[0] = '\0';
			return start_stop(x, "trace");
		}
		struct rtf_diag d2 = { .msg = "" };
		rtf_diag_set(&d2, x->rc, NULL, 0, "tracing could not start: %s (use --no-trace "
			     "to run without tracing)", x->diag->msg[0] ? x->diag->msg : rtf_strerror(x->rc));
		*x->diag = d2;
		x->res->failed = 1;
		return EXEC_FINI;
	}
	x->traced = true;
	/* the plugins the environment named, now that liblttng-ust has read them */
	char uw[2 * PATH_MAX + 256];
	if (rtf_trace_ust_plugins_warning(uw, sizeof(uw)) > 0)
		warn_add(x->warning, sizeof(x->warning), "%s", uw);
	if (x->sess) {
		snprintf(x->session, sizeof(x->session), "%s", rtf_trace_session_name(x->sess));
		live_write(x);
	}
	return EXEC_GO;
}

/* The run's CPUs: the tasks' assigned CPUs; an unpinned task's are the set's cpus
 * (or the process's affinity when the set names none). */
static void run_cpus_of(const struct rtf_taskset *set, cpu_set_t *cpus)
{
	CPU_ZERO(cpus);
	bool all = set->n_tasks == 0;
	for (unsigned i = 0; i < set->n_tasks; i++) {
		int c = set->tasks[i].as.cpu;
		if (c >= 0 && c < CPU_SETSIZE) {
			CPU_SET(c, cpus);
		} else if (set->n_cpus > 0) {
			for (unsigned k = 0; k < set->n_cpus; k++)
				if (set->cpus[k] >= 0 && set->cpus[k] < CPU_SETSIZE)
					CPU_SET(set->cpus[k], cpus);
		} else {
			all = true;
		}
	}
	if (all && sched_getaffinity(0, sizeof(*cpus), cpus) != 0)
		CPU_ZERO(cpus);
}

/* 4b. the machine, and the kernel's view (rtf_ktrace.h). The tasks' threads write
 * their markers from set-up on, so this starts before they exist. --kernel-trace on
 * fails the run when it cannot record; auto notes why not. */
static enum exec_next step_kernel_trace_begin(struct exec *x)
{
	if (rtf_run_stopping(x->r))
		return start_stop(x, "prefault");
	cpu_set_t cpus;
	run_cpus_of(x->set, &cpus);
	x->env = calloc(1, sizeof(*x->env));
	if (x->env) {
		rtf_env_capture(x->env, &cpus);
		rtf_env_sample_rt(x->env);
	}
	enum rtf_ktrace_mode mode = (enum rtf_ktrace_mode)x->opts->kernel_trace;
	if (mode == RTF_KTRACE_OFF) {
		snprintf(x->kt_why, sizeof(x->kt_why), "--kernel-trace off");
	} else {
		bool threaded = x->kt_started;
		kt_join(x); /* begun in step_setup (kt_begin) */
		if (!threaded && !x->r->kt) /* no thread could be made: here, then */
			kt_start_main(x);
		const struct rtf_diag kd = x->kt_diag;
		int krc = x->kt_rc;
		if (krc < 0 && mode == RTF_KTRACE_ON) {
			x->rc = rtf_diag_set(x->diag, krc, NULL, 0,
					     "kernel trace could not start: %s (use --kernel-trace "
					     "auto or off to run without it)",
					     kd.msg[0] ? kd.msg : rtf_strerror(krc));
			x->res->failed = 1;
			return EXEC_FINI;
		}
		if (krc < 0)
			snprintf(x->kt_why, sizeof(x->kt_why), "%s",
				 kd.msg[0] ? kd.msg : rtf_strerror(krc));
		snprintf(x->kt_name, sizeof(x->kt_name), "%s", rtf_ktrace_name(x->r->kt));
	}
	/* without the kernel trace, per-job schedstat counters (rtf_record.h) */
	x->r->sched_cols = x->r->kt == NULL;
	return EXEC_GO;
}

/* 5a. one SCHED_OTHER-born thread per task, the stop signals blocked in them; returns
 * how many were created (x->rc and the result's <0 on a failed pthread_create) */
static unsigned threads_create(struct exec *x, int *create_rc)
{
	struct run *r = x->r;
	sigset_t block;
	sigemptyset(&block);
	for (size_t i = 0; i < N_STOP_SIGNALS; i++)
		sigaddset(&block, stop_signals[i]);
	pthread_sigmask(SIG_SETMASK, NULL, &x->old_mask);
	pthread_attr_t at;
	pthread_attr_init(&at);
	pthread_attr_setinheritsched(&at, PTHREAD_EXPLICIT_SCHED);
	pthread_attr_setschedpolicy(&at, SCHED_OTHER);
	struct sched_param sp = { .sched_priority = 0 };
	pthread_attr_setschedparam(&at, &sp);
	pthread_attr_setstacksize(&at, RTF_RUN_STACK_SIZE);
	*create_rc = 0;
	for (unsigned i = 0; i < r->n && *create_rc == 0 && !rtf_run_stopping(r); i++) {
		struct run_task *rt = &r->t[i];
		/* blocked only around the creation, which the new thread inherits: the main
		 * thread itself takes a stop signal between two creations and at the gate */
		pthread_sigmask(SIG_BLOCK, &block, NULL);
		*create_rc = -pthread_create(&rt->th, &at, rtf_run_task_main, rt);
		pthread_sigmask(SIG_SETMASK, &x->old_mask, NULL);
		rt->created = *create_rc == 0;
		if (*create_rc < 0)
			x->rc = rtf_diag_set(x->diag, *create_rc, NULL, 0, "task '%s': cannot create "
					     "its thread: %s", rt->task->name, strerror(-*create_rc));
	}
	pthread_attr_destroy(&at);
	unsigned n_created = 0;
	for (unsigned i = 0; i < r->n; i++)
		n_created += r->t[i].created;
	return n_created;
}

/* 5b. nothing is released: open the gate with "abort" and join what was created */
static enum exec_next threads_abort(struct exec *x, bool failed)
{
	struct run *r = x->r;
	r->go = -1;
	pthread_cond_broadcast(&r->cv);
	pthread_mutex_unlock(&r->mu);
	pthread_sigmask(SIG_SETMASK, &x->old_mask, NULL);
	for (unsigned i = 0; i < r->n; i++) {
		if (!r->t[i].created)
			continue;
		struct timespec jl;
		clock_gettime(CLOCK_REALTIME, &jl);
		jl.tv_sec += 5;
		if (pthread_timedjoin_np(r->t[i].th, NULL, &jl) != 0) {
			pthread_detach(r->t[i].th);
			x->leak = true; /* stuck in thread_init: its state stays allocated */
		}
	}
	if (!failed)
		return start_stop(x, "threads");
	x->res->failed = 1;
	return EXEC_TRACE;
}

/* 5. threads and the gate: every created thread has applied its policy (or failed).
 * Returns EXEC_GO with r->mu held; x->old_mask is the main thread's own mask. */
static enum exec_next step_threads(struct exec *x)
{
	struct run *r = x->r;
	if ((r->ops->flags & RTF_SCHED_CPU_DOMAINS) && !r->ctx.best_effort) {
		r->domains = calloc(1, sizeof(*r->domains));
		if (!r->domains) {
			x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0, "out of memory");
			x->res->failed = 1;
			return EXEC_FINI;
		}
		if ((x->rc = rtf_cpuset_domains_create(r->domains, x->set->cpus, x->set->n_cpus,
						       x->diag)) < 0) {
			free(r->domains);
			r->domains = NULL;
			x->res->failed = 1;
			return EXEC_FINI;
		}
	}
	pthread_mutex_init(&r->mu, NULL);
	pthread_condattr_t ca;
	pthread_condattr_init(&ca);
	pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
	pthread_cond_init(&r->cv, &ca);
	pthread_condattr_destroy(&ca);
	x->gate_init = true;
	int create_rc;
	unsigned n_created = threads_create(x, &create_rc);

	pthread_mutex_lock(&r->mu);
	const int64_t lim = rtf_now_ns() + RTF_RUN_READY_TIMEOUT_NS;
	int wrc = 0;
	/* in steps of 50 ms at most, so a stop signal ends the wait */
	while (r->ready < n_created && wrc != ETIMEDOUT && !rtf_run_stopping(r)) {
		int64_t step = rtf_now_ns() + 50 * RTF_NS_PER_MS;
		struct timespec ts = rtf_ns_to_ts(step < lim ? step : lim);
		wrc = pthread_cond_timedwait(&r->cv, &r->mu, &ts);
		if (wrc == ETIMEDOUT && step < lim)
			wrc = 0;
	}
	if (rtf_run_stopping(r))
		return threads_abort(x, false);
	bool abort_run = create_rc < 0 || r->ready < n_created;
	if (r->ready < n_created && create_rc == 0)
		x->rc = rtf_diag_set(x->diag, -ETIMEDOUT, NULL, 0,
				     "%u of %u task threads did not finish set-up (thread_init, "
				     "apply) within 30 s",
				     n_created - r->ready, n_created);
	for (unsigned i = 0; !abort_run && i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (rt->init_rc < 0 || rt->apply_rc < 0) {
			x->rc = setup_error(r, rt, x->diag);
			abort_run = true;
		}
	}
	if (abort_run)
		return threads_abort(x, true);
	/* the kernel's view decides the watchdog's priority and the real_time flag */
	bool all_rt = !r->ctx.best_effort;
	x->max_prio = 0;
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		uint32_t p = rt->kattr_rc == 0 ? rt->kattr.sched_policy : SCHED_OTHER;
		if (p == SCHED_FIFO || p == SCHED_RR) {
			if ((int)rt->kattr.sched_priority > x->max_prio)
				x->max_prio = (int)rt->kattr.sched_priority;
		} else if (p != SCHED_DEADLINE) {
			all_rt = false;
		}
		if (rt->fallback_other)
			warn_add(x->warning, sizeof(x->warning),
				 "task '%s': the scheduler's apply failed under --best-effort, "
				 "plain SCHED_OTHER used",
				 rt->task->name);
	}
	x->res->real_time = all_rt;
	return EXEC_GO;
}

/* 6a. housekeeping. When every task is pinned to a CPU (as.cpu >= 0: fixed by the
 * set or by the scheduler's assign) and CPUs of this process's own set are left
 * over, rtframe's own non-real-time threads are kept on those: the main thread
 * (progress, stop requests, the environment samples, the results), the record
 * stream's writer, and the threads the main thread creates from here on (the
 * watchdog). This is what cyclictest's --mainaffinity does for its main thread:
 * on a kernel without full preemption (environment.preempt_mode none or
 * voluntary) a system call of theirs on a task's CPU, a write(2) or an fdatasync,
 * delays the task's wake-up until it reaches a preemption point, and on any kernel
 * their wake-ups and cache traffic are on that CPU. Task threads, their OpenMP
 * teams and libraries' own threads keep their affinity. Best effort: when the
 * kernel refuses, nothing moves and summary.json says null. The main thread gets
 * its affinity back in exec_finish (compare and sweep run again from it). */
static void step_housekeeping(struct exec *x)
{
	cpu_set_t own, hk;
	if (sched_getaffinity(0, sizeof(own), &own) < 0)
		return;
	hk = own;
	for (unsigned i = 0; i < x->r->n; i++) {
		int c = x->set->tasks[i].as.cpu;
		if (c < 0 || c >= CPU_SETSIZE)
			return; /* a task that may run on any CPU: none is free of tasks */
		CPU_CLR(c, &hk);
	}
	if (CPU_COUNT(&hk) == 0 || sched_setaffinity(0, sizeof(hk), &hk) < 0)
		return;
	x->hk_saved = own;
	x->hk = hk;
	x->hk_on = true;
	(void)rtf_run_stream_affinity(x->r, &hk); /* a refusal leaves the writer as it was */
}

/* 6. the watchdog (SCHED_FIFO above every task, else SCHED_OTHER), then the release;
 * called with r->mu held (step_threads), which it releases */
static void step_release(struct exec *x)
{
	struct run *r = x->r;
	pthread_attr_t at;
	struct sched_param sp = { .sched_priority = 0 };
	pthread_attr_init(&at);
	pthread_attr_setinheritsched(&at, PTHREAD_EXPLICIT_SCHED);
	pthread_attr_setstacksize(&at, 256 * 1024);
	sigset_t block; /* the watchdog is born with the stop signals blocked, as the tasks */
	sigemptyset(&block);
	for (size_t i = 0; i < N_STOP_SIGNALS; i++)
		sigaddset(&block, stop_signals[i]);
	pthread_sigmask(SIG_BLOCK, &block, NULL);
	r->t0 = rtf_now_ns() + RTF_RUN_LEAD_NS;
	r->locks.t0 = r->t0;
	r->end = r->t0 + x->set->duration_ns;
	int wd_prio = x->max_prio + 1 > 99 ? 99 : x->max_prio + 1;
	if (!r->ctx.best_effort) {
		pthread_attr_setschedpolicy(&at, SCHED_FIFO);
		sp.sched_priority = wd_prio;
		pthread_attr_setschedparam(&at, &sp);
		r->wd_created = pthread_create(&r->wd, &at, rtf_run_watchdog_main, r) == 0;
	}
	if (!r->wd_created) {
		pthread_attr_setschedpolicy(&at, SCHED_OTHER);
		sp.sched_priority = 0;
		pthread_attr_setschedparam(&at, &sp);
		r->wd_created = pthread_create(&r->wd, &at, rtf_run_watchdog_main, r) == 0;
		if (!r->ctx.best_effort)
			warn_add(x->warning, sizeof(x->warning),
				 "the watchdog could not get SCHED_FIFO %d and runs SCHED_OTHER",
				 wd_prio);
	}
	pthread_attr_destroy(&at);
	if (!r->wd_created)
		warn_add(x->warning, sizeof(x->warning),
			 "no watchdog thread (pthread_create failed)");
	pthread_sigmask(SIG_SETMASK, &x->old_mask, NULL);
	rtf_trace_run_begin(x->set->name, x->set->scheduler, x->set->duration_ns, r->t0);
	for (unsigned i = 0; i < r->n; i++)
		rtf_trace_task(i, &x->set->tasks[i]);
	r->go = 1;
	pthread_cond_broadcast(&r->cv);
	pthread_mutex_unlock(&r->mu);
	live_write(x); /* t0, now that it is known (main thread, off the job path) */
}

/* 7. wait: progress line, stop requests, until every task is done; then join */
static void step_wait(struct exec *x)
{
	struct run *r = x->r;
	bool progress = x->opts->progress, live = progress && isatty(STDERR_FILENO);
	const char *label = x->opts->progress_label;
	int64_t next_print = r->t0, next_sample = r->t0 + RTF_NS_PER_S;
	bool stop_seen = false;
	for (;;) {
		bool all = true;
		for (unsigned i = 0; i < r->n; i++)
			all &= task_finished(&r->t[i]);
		if (all)
			break;
		if (r->stop_flag) {
			/* wake the sleepers (again every tick: one may have been between its
			 * end check and its clock_nanosleep when the last signal came) */
			for (unsigned i = 0; i < r->n; i++)
				if (!task_finished(&r->t[i]) &&
				    atomic_load(&r->t[i].phase) == RTF_PH_SLEEP)
					pthread_kill(r->t[i].th, r->wake_sig);
			if (!stop_seen && r->wd_created)
				pthread_kill(r->wd, r->wake_sig); /* the end moved: recompute */
			stop_seen = true;
		}
		int64_t now = rtf_now_ns();
		if (x->env && now >= next_sample) { /* other processes' real-time threads */
			rtf_env_sample_rt(x->env);
			next_sample = now + RTF_NS_PER_S;
		}
		if (live && now >= next_print) {
			progress_line(r, label, false, true);
			next_print = now + 250 * RTF_NS_PER_MS;
		}
		struct timespec tick = rtf_ns_to_ts(RTF_RUN_SUPERVISOR_TICK_NS);
		nanosleep(&tick, NULL); /* EINTR on a stop signal: handled next round */
	}
	x->t_done = rtf_now_ns();
	if (progress)
		progress_line(r, label, true, live);
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (atomic_load(&rt->abandoned)) {
			pthread_detach(rt->th);
			x->leak = true;
		} else {
			pthread_join(rt->th, NULL);
		}
	}
	if (r->wd_created) {
		atomic_store(&r->wd_quit, true);
		pthread_kill(r->wd, r->wake_sig);
		pthread_join(r->wd, NULL);
	}
	int src = rtf_run_stream_stop(r); /* its last pass: every record is in the stream */
	/* the two are rtframe's, not another process's, in `rtframe why` */
	rtf_ktrace_note_own(r->kt, atomic_load(&r->wd_tid), "rtf-watchdog");
	rtf_ktrace_note_own(r->kt, atomic_load(&r->stream_tid), "rtf-stream");
	if (src < 0)
		warn_add(x->warning, sizeof(x->warning), "streaming the records to %s failed: %s",
			 RTF_RUN_STREAM, strerror(-src));
	x->res->interrupted = atomic_load(&r->signo) != 0;

	uint64_t jobs = 0, misses = 0;
	for (unsigned i = 0; i < r->n; i++) {
		jobs += atomic_load(&r->t[i].jobs);
		misses += atomic_load(&r->t[i].late) + atomic_load(&r->t[i].skipped);
	}
	rtf_trace_run_end(x->set->name, jobs, misses, x->res->interrupted);
}

/* 7b. a stop signal ended the start-up (x->stopped_in): nothing was released; the
 * run directory gets its results all the same (no job, status interrupted, "released":
 * false), after the steps that were begun are undone by the usual end */
static enum exec_next step_stopped(struct exec *x)
{
	struct run *r = x->r;
	kt_join(x); /* a stop before step_kernel_trace_begin: its instance is removed next */
	int64_t now = rtf_now_ns();
	r->t0 = r->end = now;
	x->t_done = now;
	x->res->interrupted = true;
	rtf_run_stream_stop(r);
	return EXEC_TRACE;
}

/* 8a. the kernel trace: kernel/trace.dat when the run was released, then the
 * instance is removed whatever happened (abandoned threads may still write markers:
 * they then write to /dev/null); losses become warnings */
static void step_kernel_trace_end(struct exec *x)
{
	struct run *r = x->r;
	if (!r->kt)
		return;
	if (r->go == 1) {
		char kdir[PATH_MAX], kpath[PATH_MAX + 16];
		struct rtf_diag kd = { .msg = "" };
		int krc = rtf_rundir_subdir(&x->rd, "kernel", kdir, sizeof(kdir), &kd);
		if (krc == 0) {
			snprintf(kpath, sizeof(kpath), "%s/trace.dat", kdir);
			krc = rtf_ktrace_finish(r->kt, kpath, &x->kst, &kd);
		}
		if (krc < 0) {
			snprintf(x->kt_why, sizeof(x->kt_why), "%s",
				 kd.msg[0] ? kd.msg : rtf_strerror(krc));
			warn_add(x->warning, sizeof(x->warning),
				 "the kernel trace could not be written: %s", x->kt_why);
		} else {
			x->res->kernel_traced = true;
			x->res->kernel_lost = x->kst.lost;
			if (x->kst.lost > 0)
				warn_add(x->warning, sizeof(x->warning),
					 "the kernel trace LOST %" PRIu64 " events: kernel/trace.dat is "
					 "incomplete; instances.csv is complete",
					 x->kst.lost);
		}
	}
	if (x->leak)
		rtf_ktrace_detach(r->kt);
	else
		rtf_ktrace_destroy(r->kt);
	r->kt = NULL;
}

/* 8a. stop tracing; its losses become warnings. EXEC_FINI when nothing ran. */
static enum exec_next step_trace_end(struct exec *x)
{
	struct rtf_trace_stats *tst = &x->tst;
	memset(tst, 0, sizeof(*tst));
	if (x->traced) {
		if (rtf_trace_end(x->sess, tst) < 0 && !tst->warning[0])
			snprintf(tst->warning, sizeof(tst->warning), "tracing did not stop cleanly");
		x->sess = NULL;
		x->res->trace_discarded = tst->discarded;
		if (tst->warning[0])
			warn_add(x->warning, sizeof(x->warning), "%s", tst->warning);
		if (tst->discarded > 0 || tst->lost_packets > 0)
			warn_add(x->warning, sizeof(x->warning),
				 "the trace LOST %" PRIu64 " events (%" PRIu64
				 " packets): trace incomplete; instances.csv is complete",
				 tst->discarded, tst->lost_packets);
	}
	if (x->res->failed && x->r->go != 1)
		return EXEC_FINI; /* nothing ran */
	return EXEC_GO;
}

/* Per-task results gathered from the threads, for the summary. */
struct exec_tally {
	uint64_t *skipped, *dropped;
	bool *runaway;
	char **extra;
	char failmsg[1024];
};

/* 8b. the records of every task into x->rs, the counters into the result, the first
 * failure into t->failmsg; 0 or -ENOMEM (x->rc and diag set) */
static int results_collect(struct exec *x, struct exec_tally *t)
{
	struct run *r = x->r;
	struct rtf_run_result *res = x->res;
	t->skipped = calloc(r->n ? r->n : 1, sizeof(*t->skipped));
	t->dropped = calloc(r->n ? r->n : 1, sizeof(*t->dropped));
	t->extra = calloc(r->n ? r->n : 1, sizeof(*t->extra));
	t->runaway = calloc(r->n ? r->n : 1, sizeof(*t->runaway));
	size_t total = 0;
	for (unsigned i = 0; i < r->n; i++)
		total += atomic_load_explicit(&r->t[i].n, memory_order_acquire);
	if (!t->skipped || !t->dropped || !t->extra || !t->runaway ||
	    rtf_recset_reserve(&x->rs, total) < 0) {
		free(t->runaway);
		free(t->skipped);
		free(t->dropped);
		free(t->extra);
		x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0,
				     "out of memory collecting the records");
		res->failed = 1;
		return -ENOMEM;
	}
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (rtf_recset_task(&x->rs, rt->task->name) != (int)i) {
			x->rc = rtf_diag_set(x->diag, -ENOMEM, NULL, 0, "out of memory");
			res->failed = 1;
		}
		size_t n = atomic_load_explicit(&rt->n, memory_order_acquire);
		for (size_t j = 0; j < n; j++)
			x->rs.rec[x->rs.n++] = rt->rec[j];
		t->skipped[i] = atomic_load(&rt->skipped);
		t->dropped[i] = atomic_load(&rt->dropped);
		/* a runaway job never ended: one more job, and a miss */
		t->runaway[i] = atomic_load(&rt->abandoned);
		res->jobs += atomic_load(&rt->jobs) + (t->runaway[i] ? 1 : 0);
		res->misses += atomic_load(&rt->late) + t->skipped[i] + (t->runaway[i] ? 1 : 0);
		res->skipped += t->skipped[i];
		t->extra[i] = task_extra(rt, !atomic_load(&rt->abandoned));
		if (atomic_load(&rt->unrecorded))
			warn_add(x->warning, sizeof(x->warning),
				 "task '%s': record buffer full, %" PRIu64 " jobs not recorded",
				 rt->task->name, atomic_load(&rt->unrecorded));
		if (rt->job_rc < 0 && !t->failmsg[0])
			snprintf(t->failmsg, sizeof(t->failmsg), "task '%s' job %" PRId64
				 " failed: %s", rt->task->name, rt->job_rc_k,
				 rtf_strerror(rt->job_rc));
		if (rt->loop_rc < 0 && !t->failmsg[0])
			snprintf(t->failmsg, sizeof(t->failmsg),
				 "task '%s': clock_nanosleep failed: %s", rt->task->name,
				 rtf_strerror(rt->loop_rc));
	}
	if (atomic_load(&r->wd_fired) > 0)
		snprintf(t->failmsg, sizeof(t->failmsg), "%s", r->wd_msg);
	if (atomic_load(&r->failed) && !t->failmsg[0])
		snprintf(t->failmsg, sizeof(t->failmsg), "the run failed");
	res->failed = t->failmsg[0] != 0;
	return 0;
}

/* 8c. instances.csv, then summary.json (last: its presence means every other file
 * is complete); 0 or <0 with diag */
static int results_write(struct exec *x, const struct rtf_summary_meta *meta)
{
	struct rtf_rundir *rd = &x->rd;
	int rc, wrc2 = 0;
	FILE *f = rtf_rundir_fopen(rd, "instances.csv", x->diag);
	if (!f || (wrc2 = rtf_recset_write_csv(&x->rs, f)) < 0) {
		if (f) {
			rtf_rundir_abort(rd, f, "instances.csv");
			rtf_diag_set(x->diag, wrc2, NULL, 0, "%s/instances.csv: cannot write: %s",
				     rd->path, strerror(-wrc2));
		}
		return wrc2 < 0 ? wrc2 : -EIO;
	}
	if ((rc = rtf_rundir_commit(rd, f, "instances.csv", x->diag)) != 0)
		return rc;
	if (x->set->n_resources) {
		f = rtf_rundir_fopen(rd, "critical.csv", x->diag);
		if (!f || (wrc2 = rtf_locks_write_csv(&x->r->locks, f)) < 0) {
			if (f) {
				rtf_rundir_abort(rd, f, "critical.csv");
				rtf_diag_set(x->diag, wrc2, NULL, 0,
					     "%s/critical.csv: cannot write: %s", rd->path,
					     strerror(-wrc2));
			}
			return wrc2 < 0 ? wrc2 : -EIO;
		}
		if ((rc = rtf_rundir_commit(rd, f, "critical.csv", x->diag)) != 0)
			return rc;
	}
	if ((rc = rtf_chains_write_rundir(rd, x->set, &x->rs, x->diag)) != 0)
		return rc;
	f = rtf_rundir_fopen(rd, "summary.json", x->diag);
	if (!f || (wrc2 = rtf_summary_write_json(f, meta, x->set, &x->rs)) < 0) {
		if (f) {
			rtf_rundir_abort(rd, f, "summary.json");
			rtf_diag_set(x->diag, wrc2, NULL, 0, "%s/summary.json: cannot write: %s",
				     rd->path, rtf_strerror(wrc2));
		}
		return wrc2 < 0 ? wrc2 : -EIO;
	}
	if ((rc = rtf_rundir_commit(rd, f, "summary.json", x->diag)) != 0)
		return rc;
	/* complete: the stream and the live file have served (instances.csv holds it all) */
	unlinkat(rd->fd, RTF_RUN_STREAM, 0);
	unlinkat(rd->fd, RTF_RUN_LIVE, 0);
	return 0;
}

/* Before the summary: what in the environment would disturb the results (foreign
 * real-time threads, throttling the set's utilization can hit, the governor). */
static void env_warn(struct exec *x)
{
	if (!x->env)
		return;
	const struct rtf_taskset *set = x->set;
	double util = 0, spread = 0;
	long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
	for (unsigned i = 0; i < set->n_tasks; i++)
		if (set->tasks[i].as.cpu < 0)
			spread += rtf_task_util(&set->tasks[i]);
	/* unpinned tasks spread over the set's cpus (all online CPUs by default) */
	spread /= (double)(set->n_cpus > 0 ? set->n_cpus : ncpu > 0 ? ncpu : 1);
	for (long c = 0; c < ncpu; c++) {
		double u = spread;
		for (unsigned i = 0; i < set->n_tasks; i++)
			if (set->tasks[i].as.cpu == c)
				u += rtf_task_util(&set->tasks[i]);
		if (u > util)
			util = u;
	}
	char ew[768];
	rtf_env_warnings(x->env, x->res->real_time ? util : 0, ew, sizeof(ew));
	if (ew[0]) {
		warn_add(x->warning, sizeof(x->warning), "%s", ew);
		if (!x->opts->quiet)
			fprintf(stderr, "rtframe: WARNING: %s\n", ew);
	}
}

/* summary.json's run-level members: the run's flags, "kernel_trace", "environment".
 * malloc'd; NULL when out of memory (the summary then lacks them). */
/* kt_why: what "why_not" says when the kernel trace is not recorded (NULL: the
 * reason the run has, x->kt_why) */
static char *top_extra_json(struct exec *x, const char *kt_why)
{
	struct run *r = x->r;
	char *buf = NULL;
	size_t len = 0;
	FILE *tx = open_memstream(&buf, &len);
	if (!tx)
		return NULL;
	fprintf(tx,
		",\"best_effort\":%s,\"memory_locked\":%s,\"cpu_dma_latency_zero\":%s,"
		"\"seed\":%" PRIu64 ",\"t0_monotonic_ns\":%" PRId64,
		r->ctx.best_effort ? "true" : "false", x->locked ? "true" : "false",
		x->dma_fd >= 0 ? "true" : "false", x->opts->seed, r->t0);
	/* the CPUs rtframe's own threads were kept on (step_housekeeping), or null */
	fputs(",\"housekeeping_cpus\":", tx);
	if (x->hk_on)
		json_cpu_list(tx, &x->hk);
	else
		fputs("null", tx);
	/* released: the tasks got their start; false when a stop signal ended the
	 * start-up in step "interrupted_in" (kinds, records, trace, prefault, threads) */
	fprintf(tx, ",\"released\":%s,\"interrupted_in\":", r->go == 1 ? "true" : "false");
	rtf_json_str_or_null(tx, x->stopped_in);
	bool rec = x->res->kernel_traced;
	fprintf(tx, ",\"kernel_trace\":{\"mode\":\"%s\",\"recorded\":%s,\"instance\":",
		rtf_ktrace_mode_name((enum rtf_ktrace_mode)x->opts->kernel_trace),
		rec ? "true" : "false");
	rtf_json_str_or_null(tx, x->kt_name[0] ? x->kt_name : NULL);
	fputs(",\"why_not\":", tx);
	rtf_json_str_or_null(tx, rec ? NULL : kt_why ? kt_why : x->kt_why);
	fprintf(tx, ",\"file\":%s,\"events\":%" PRIu64 ",\"lost\":%" PRIu64
		    ",\"complete\":%s,\"sched_counters\":%s}",
		rec ? "\"kernel/trace.dat\"" : "null", x->kst.events, x->kst.lost,
		rec && x->kst.complete ? "true" : "false", r->sched_cols ? "true" : "false");
	/* "environment": where the run ran (kernel, machine, CPUs, rtframe version, the
	 * wall-clock start: rtframe report's header), then what could disturb it */
	struct utsname u;
	bool un = uname(&u) == 0;
	char kernel[200] = "", when[40] = "";
	if (un)
		snprintf(kernel, sizeof(kernel), "%s %s", u.sysname, u.release);
	time_t now = time(NULL) - (time_t)((rtf_now_ns() - r->t0) / RTF_NS_PER_S);
	struct tm tm;
	if (gmtime_r(&now, &tm))
		strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", &tm);
	fputs(",\"environment\":{\"kernel\":", tx);
	rtf_json_str(tx, kernel);
	fputs(",\"kernel_version\":", tx);
	rtf_json_str(tx, un ? u.version : "");
	fputs(",\"machine\":", tx);
	rtf_json_str(tx, un ? u.machine : "");
	fprintf(tx, ",\"cpus_online\":%ld,\"rtframe\":", sysconf(_SC_NPROCESSORS_ONLN));
	rtf_json_str(tx, RTF_VERSION);
	fputs(",\"started_utc\":", tx);
	rtf_json_str(tx, when);
	fputc(',', tx);
	rtf_trace_ust_plugins_json(tx); /* which LTTng-UST plugins the environment named */
	if (x->env) {
		fputc(',', tx);
		rtf_env_write_members(x->env, tx);
	}
	fputc('}', tx);
	if (fclose(tx) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

/* ",\"domains\":[...]": each cpuset made for the run with the CPUs the kernel
 * reports for it and its tasks, each with the mask its thread read back
 * (sched_getaffinity after apply); NULL without domains */
static char *domains_json(struct exec *x)
{
	struct run *r = x->r;
	if (!r->domains)
		return NULL;
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	if (!m)
		return NULL;
	fputs(",\"domains\":[", m);
	for (unsigned i = 0; i < r->domains->n; i++) {
		fputs(i ? "," : "", m);
		rtf_cpuset_domain_json(r->domains, i, m);
		fputs(",\"tasks\":[", m);
		for (unsigned k = 0, first = 1; k < r->n; k++) {
			struct run_task *rt = &r->t[k];
			if (rt->task->as.cpu != r->domains->cpu[i])
				continue;
			fputs(first ? "{\"task\":" : ",{\"task\":", m);
			first = 0;
			rtf_json_str(m, rt->task->name);
			fputs(",\"affinity\":", m);
			json_cpu_list(m, rt->created && rt->cpus_rc == 0 ? &rt->cpus : NULL);
			fputc('}', m);
		}
		fputs("]}", m);
	}
	fputc(']', m);
	if (fclose(m) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

/* The one-line verdict of `rtframe why` under the summary. */
static void print_verdict(const char *dir, const struct rtf_taskset *set)
{
	struct rtf_recset rs0;
	rtf_recset_init(&rs0);
	struct rtf_diag d = { .msg = "" };
	if (rtf_recset_load(dir, &rs0, &d) < 0)
		return;
	int64_t *wc = rtf_why_wcets(set, &rs0);
	rtf_recset_free(&rs0);
	struct rtf_why_opts o = { .job = -1, .wcet_ns = wc };
	struct rtf_why w;
	if (rtf_why_load(dir, &o, &w, &d) == 0) {
		char v[512];
		rtf_why_verdict(&w, v, sizeof(v));
		printf("why: %s (rtframe why %s)\n", v, dir);
		rtf_why_free(&w);
	}
	free(wc);
}

/* The control reports of the tasks that measured one (the kind's `control` op),
 * while their states live; names[i] is the task. Returns how many. */
static unsigned control_collect(struct run *r, const char **names,
				struct rtf_control_report *reps)
{
	unsigned n = 0;
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (rt->inited && rtf_kind_control(rt->task->kind, rt->state, &reps[n]) == 0)
			names[n++] = rt->task->name;
	}
	return n;
}

/* 8. results: collect, write the files, print the console summary */
static enum exec_next step_results(struct exec *x)
{
	struct run *r = x->r;
	struct rtf_run_result *res = x->res;
	struct exec_tally t = { .failmsg = "" };
	if (results_collect(x, &t) < 0)
		return EXEC_FINI;

	/* the run lasted until its end (or the stop), or until its last job ended */
	int64_t until = rtf_run_end_eff(r) > x->t_done ? rtf_run_end_eff(r) : x->t_done;
	int64_t elapsed = until > r->t0 ? until - r->t0 : 0;
	struct rtf_summary_meta meta = {
		.mode = "run",
		.scheduler = x->set->scheduler,
		.duration_ns = x->set->duration_ns,
		.elapsed_ns = elapsed,
		.interrupted = res->interrupted,
		.real_time = res->real_time,
		.traced = x->traced,
		.trace_complete = x->traced && x->tst.complete && x->tst.discarded == 0,
		.trace_discarded = x->tst.discarded,
		.warning = x->warning[0] ? x->warning : NULL,
		.skipped = t.skipped,
		.task_extra_json = (const char *const *)t.extra,
		.failed = res->failed,
		.error = t.failmsg[0] ? t.failmsg : NULL,
		.dropped = t.dropped,
		.runaway = t.runaway,
		.unschedulable = rtf_summary_unschedulable(x->set, r->ops),
	};
	if (x->env)
		rtf_env_end(x->env);
	env_warn(x);
	meta.warning = x->warning[0] ? x->warning : NULL;
	char *top_extra = top_extra_json(x, NULL);
	char *res_json = x->set->n_resources ? rtf_locks_set_json(&r->locks) : NULL;
	char *dom_json = domains_json(x);
	char *top_all = NULL;
	if (top_extra && (res_json || dom_json) &&
	    asprintf(&top_all, "%s%s%s", top_extra, res_json ? res_json : "",
		     dom_json ? dom_json : "") < 0)
		top_all = NULL;
	free(res_json);
	free(dom_json);
	/* "control": the closed loops' flight quality */
	const char **cnames = calloc(r->n ? r->n : 1, sizeof(*cnames));
	struct rtf_control_report *creps = calloc(r->n ? r->n : 1, sizeof(*creps));
	unsigned n_ctl = cnames && creps ? control_collect(r, cnames, creps) : 0;
	res->n_control = 0;
	for (unsigned i = 0; i < n_ctl && i < RTF_RUN_CONTROL_MAX; i++) {
		struct rtf_run_control *rc = &res->control[res->n_control++];
		snprintf(rc->task, sizeof(rc->task), "%s", cnames[i]);
		rc->r = creps[i];
		rc->r.changes = NULL;
		rc->r.n_changes = 0;
		rc->settling_worst_ns = rtf_control_worst_settling(&creps[i]);
	}
	if (n_ctl) {
		char *cbuf = NULL, *joined = NULL;
		size_t clen = 0;
		FILE *cm = open_memstream(&cbuf, &clen);
		if (cm) {
			rtf_summary_control_json(cm, cnames, creps, n_ctl);
			if (fclose(cm) == 0 && asprintf(&joined, "%s%s",
							top_all ? top_all : top_extra ? top_extra : "",
							cbuf) >= 0) {
				free(top_all);
				top_all = joined;
			}
		}
		free(cbuf);
	}
	meta.extra_json = top_all ? top_all : top_extra;
	x->rs.sched_cols = true; /* wait_ns, preemptions: -1 when the kernel trace was used */
	x->rs.n_origin = r->n_origin; /* origin_ns of the first chains (origin.c) */

	x->rc = results_write(x, &meta);
	if (!x->opts->quiet) {
		rtf_summary_print(stdout, &meta, x->set, &x->rs);
		rtf_summary_control_print(stdout, cnames, creps, n_ctl);
		rtf_locks_print(&r->locks, stdout);
		if (x->rc == 0)
			print_verdict(x->rd.path, x->set);
	}
	if (x->traced && (x->tst.discarded > 0 || x->tst.lost_packets > 0))
		fprintf(stderr, "rtframe: WARNING: the trace lost %" PRIu64 " events; %s/trace is "
			"INCOMPLETE (instances.csv is complete)\n", x->tst.discarded, x->rd.path);
	if (x->rc < 0) {
		res->failed = 1; /* a write error: nothing is left looking complete */
	} else if (res->failed) {
		x->rc = rtf_diag_set(x->diag, atomic_load(&r->wd_fired) ? -ETIMEDOUT : -ECANCELED,
				     NULL, 0, "%s (partial results in %s)", t.failmsg, x->rd.path);
	}
	free(top_all);
	free(cnames);
	free(creps);
	for (unsigned i = 0; i < r->n; i++)
		free(t.extra[i]);
	free(t.extra);
	free(t.skipped);
	free(t.dropped);
	free(top_extra);
	free(t.runaway);
	return EXEC_KEPT;
}

/* The end of every run, by how far it got: release what the steps took (a thread
 * that may still run keeps its state, see the file header) and return x->rc. */
static int exec_finish(struct exec *x, enum exec_next how)
{
	struct run *r = x->r;
	kt_join(x); /* a run that failed before step_kernel_trace_begin */
	rtf_run_stream_stop(r); /* before any record buffer is freed; no-op when stopped */
	if (r->domains) {
		/* every task thread is joined or abandoned by now */
		rtf_cpuset_domains_destroy(r->domains);
		free(r->domains);
		r->domains = NULL;
	}
	if (r->kt) { /* a run that ended before step_kernel_trace_end: remove it now */
		if (x->leak)
			rtf_ktrace_detach(r->kt);
		else
			rtf_ktrace_destroy(r->kt);
		r->kt = NULL;
	}
	free(x->env);
	x->env = NULL;
	if (how == EXEC_DISCARD) {
		signals_restore(r, &x->sv);
		rtf_rundir_discard(&x->rd);
		how = EXEC_BAD;
	}
	if (how == EXEC_BAD) {
		if (r->locks_init)
			rtf_locks_fini(&r->locks);
		free(r->t);
		free(r);
		return x->rc;
	}
	if (how == EXEC_FINI) {
		/* failed before or at the start: nothing ran, nothing of it is kept */
		if (x->sess) {
			struct rtf_trace_stats ignore;
			rtf_trace_end(x->sess, &ignore);
		}
		rtf_rundir_discard(&x->rd);
		x->res->out_dir[0] = '\0';
	}
	signals_restore(r, &x->sv);
	for (unsigned i = 0; r->t && i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (atomic_load(&rt->abandoned) || (rt->created && !task_finished(rt)))
			continue; /* may still run: leave its state and records alone */
		if (rt->inited)
			rtf_kind_fini(rt->task->kind, rt->state);
		free(rt->rec);
	}
	if (!x->leak) {
		if (r->locks_init)
			rtf_locks_fini(&r->locks);
		rtf_chan_registry_free(x->reg);
		if (x->gate_init) {
			pthread_mutex_destroy(&r->mu);
			pthread_cond_destroy(&r->cv);
		}
	}
	if (x->dma_fd >= 0)
		close(x->dma_fd);
	if (x->hk_on)
		(void)sched_setaffinity(0, sizeof(x->hk_saved), &x->hk_saved);
	if (x->locked)
		munlockall();
	rtf_rundir_close(&x->rd);
	rtf_recset_free(&x->rs);
	if (!x->leak) {
		rtf__run_origin_free(r);
		free(r->t);
		free(r);
	}
#ifdef RTF_RUN_LSAN
	else {
		/* kept on purpose for a thread that may still use it (see the file header):
		 * not a leak to report, while that thread runs or after it has ended */
		__lsan_ignore_object(r);
		if (x->reg)
			__lsan_ignore_object(x->reg);
	}
#endif
	return x->rc;
}

int rtf_run_execute(struct rtf_taskset *set, const struct rtf_run_opts *opts,
		    struct rtf_run_result *res, struct rtf_diag *diag)
{
	memset(res, 0, sizeof(*res));
	struct run *r = calloc(1, sizeof(*r));
	if (!r)
		return rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
	struct exec x = { .r = r, .set = set, .opts = opts, .res = res, .diag = diag,
			  .rd = { .fd = -1 }, .dma_fd = -1, .warning = "" };
	rtf_recset_init(&x.rs);
	r->set = set;
	r->opts = opts;
	atomic_init(&r->stop_ns, INT64_MAX);
	r->wake_sig = SIGRTMIN + 6;

	enum exec_next next = step_scheduler(&x);
	if (next == EXEC_GO)
		next = step_rundir(&x);
	if (next == EXEC_GO)
		next = step_setup(&x);
	if (next == EXEC_GO && rtf_run_stopping(r))
		next = start_stop(&x, "setup");
	if (next == EXEC_GO)
		next = step_trace_begin(&x);
	if (next == EXEC_GO && x.locked)
		rtf_run_prefault(&r->stop_flag); /* what the job path uses, resident (prefault.c) */
	if (next == EXEC_GO)
		next = step_kernel_trace_begin(&x);
	if (next == EXEC_GO)
		next = step_threads(&x);
	if (next == EXEC_GO) {
		step_housekeeping(&x);
		step_release(&x);
		step_wait(&x);
		next = EXEC_TRACE;
	}
	if (next == EXEC_STOP)
		next = step_stopped(&x);
	if (next == EXEC_TRACE) {
		step_kernel_trace_end(&x);
		next = step_trace_end(&x);
	}
	if (next == EXEC_GO)
		next = step_results(&x);
	int rc = exec_finish(&x, next);
	/* a run that failed (could not start, or did not complete) is exit 1 */
	return res->failed && rc < 0 ? rtf_diag_fail(diag, rc) : rc;
}
