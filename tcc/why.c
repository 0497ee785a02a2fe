/* why.c - per-job attribution of response times from instance records and a kernel
 * trace (rtf_why.h). One pass over the trace, in time order, keeps for every CPU who
 * holds it (the thread switched in, or an IRQ/softirq on top of it) and for every
 * thread of the run its state (running, runnable, sleeping) and CPU; each change cuts
 * that thread's timeline into segments. Jobs then take the segments that overlap
 * [l, f], clipped at l, s and f, so the intervals of a job tile it exactly.
 *
 * Guarantee: for every attributed job, the sum of part_ns equals end_ns - arrival_ns.
 */
#include "rtf_why.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_build.h"
#include "rtf_core.h"
#include "rtf_json.h"

static const char *const part_names[RTF_WHY_NPARTS] = {
	"release-wakeup", "release-wait", "release-run", "exec", "preempted", "blocked",
	"untraced",
};
static const char *const kind_names[] = { "task", "process", "kthread", "irq", "softirq",
					   "runtime" };
static const char *const cause_names[RTF_CAUSE_N] = {
	"interference-own", "interference-foreign", "interference-runtime", "kernel", "rt-throttling", "budget",
	"overrun", "release-late", "unknown",
};

const char *rtf_why_part_name(enum rtf_why_part p) { return part_names[p]; }
const char *rtf_why_kind_name(enum rtf_why_kind k) { return kind_names[k]; }
const char *rtf_why_cause_name(enum rtf_why_cause c) { return cause_names[c]; }

void rtf_why_free(struct rtf_why *w)
{
	rtf_recset_free(&w->rs);
	free(w->jobs);
	free(w->who);
	free(w->iv);
	memset(w, 0, sizeof(*w));
}

static bool selected(const struct rtf_recset *rs, const struct rtf_record *r,
		     const struct rtf_why_opts *o)
{
	if (o && o->task && strcmp(rs->tasks[r->task], o->task) != 0)
		return false;
	if (o && o->job >= 0 && r->job != o->job)
		return false;
	if (o && o->misses_only && !rtf_record_missed(r))
		return false;
	return true;
}

/* the selected jobs, with the parts the records alone give */
static int jobs_from_records(struct rtf_why *w, const struct rtf_why_opts *o)
{
	size_t n = 0;
	for (size_t i = 0; i < w->rs.n; i++)
		n += selected(&w->rs, &w->rs.rec[i], o);
	w->jobs = calloc(n ? n : 1, sizeof(*w->jobs));
	if (!w->jobs)
		return -ENOMEM;
	for (size_t i = 0; i < w->rs.n; i++) {
		const struct rtf_record *r = &w->rs.rec[i];
		if (!selected(&w->rs, r, o))
			continue;
		struct rtf_why_job *j = &w->jobs[w->n_jobs++];
		j->rec = (uint32_t)i;
		j->missed = rtf_record_missed(r);
		j->cause = RTF_CAUSE_UNKNOWN;
		j->cause_who = -1;
	}
	return 0;
}

static int64_t wcet_of(const struct rtf_why_opts *o, unsigned task)
{
	return o && o->wcet_ns ? o->wcet_ns[task] : 0;
}

/* Without a trace: release = s - l, exec = c, the rest of f - s untraced (preempted
 * and blocked cannot be told apart). */
static void attribute_without_trace(struct rtf_why *w, const struct rtf_why_opts *o)
{
	for (size_t i = 0; i < w->n_jobs; i++) {
		struct rtf_why_job *j = &w->jobs[i];
		const struct rtf_record *r = &w->rs.rec[j->rec];
		int64_t exec = r->exec_ns < r->end_ns - r->start_ns ? r->exec_ns
								    : r->end_ns - r->start_ns;
		int64_t wait = w->rs.sched_cols && r->wait_ns >= 0 ? r->wait_ns : 0;
		if (wait > r->start_ns - r->arrival_ns)
			wait = r->start_ns - r->arrival_ns;
		j->part_ns[RTF_WHY_REL_WAIT] = wait;
		j->part_ns[RTF_WHY_REL_WAKEUP] = r->start_ns - r->arrival_ns - wait;
		j->part_ns[RTF_WHY_EXEC] = exec;
		j->part_ns[RTF_WHY_UNTRACED] = r->end_ns - r->start_ns - exec;
		int64_t wc = wcet_of(o, r->task);
		if (j->missed && wc > 0 && exec > wc) {
			j->cause = RTF_CAUSE_OVERRUN;
			j->cause_ns[RTF_CAUSE_OVERRUN] = exec - wc;
		}
	}
}

int rtf_why_load(const char *run, const struct rtf_why_opts *o, struct rtf_why *w,
		 struct rtf_diag *diag)
{
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	int rc = rtf_recset_load(run, &rs, diag);
	if (rc < 0)
		return rc;
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/kernel/trace.dat", run);
	return rtf_why_analyse(&rs, rtf__is_dir(run) && rtf__is_file(p) ? p : NULL, o, w, diag);
}

static void classify_causes(struct rtf_why *w, const struct rtf_why_opts *o);

#if RTF_HAVE_KTRACE
/* libtraceevent's header has an enumerator outside int's range (ISO C, -Wpedantic) */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#include <trace-cmd.h>
#pragma GCC diagnostic pop
#include "tracecmd_lazy.h"

enum { ST_UNKNOWN = 0, ST_RUN, ST_RUNNABLE, ST_SLEEP };

struct seg {
	int64_t a, b;           /* absolute mono ns */
	uint8_t st;
	bool throttled, budget;
	int16_t cpu;
	int32_t who;            /* holder of its CPU; -1 itself */
};

struct thr {
	int tid;
	unsigned task;          /* index into rs.tasks */
	int st, cpu, prio;      /* kernel prio: <0 deadline, <100 rt, else fair */
	int64_t since;
	struct seg *seg;
	size_t n_seg, cap_seg;
	int64_t *wake;          /* sched_waking times */
	size_t n_wake, cap_wake;
	int64_t *mig;           /* migration times */
	size_t n_mig, cap_mig;
	bool dl_throttled;      /* SCHED_DEADLINE, switched out runnable to a non-deadline
	                         * thread: its budget is exhausted until it runs again */
};

struct cpu_state {
	int pid, prio;
	char comm[20];
	int irq_who, softirq_who; /* -1 none */
	int who;                /* interned holder for curr */
	bool rt_throttled;      /* a real-time thread was switched out runnable in favour
	                         * of a fair or idle one: only RT throttling does that;
	                         * until a real-time thread runs here again */
};

struct rtpol {
	int tid, prio;
	char policy[16];
};

struct an {
	struct rtf_why *w;
	struct tep_handle *tep;
	int id_switch, id_waking, id_wakeup, id_mig, id_irq_in, id_irq_out, id_sirq_in,
		id_sirq_out, id_print;
	struct tep_event *ev_switch, *ev_waking, *ev_wakeup, *ev_mig, *ev_irq_in,
		*ev_sirq_in, *ev_print;
	struct cpu_state *cpu;
	int ncpu;
	struct thr *thr;
	size_t n_thr;
	struct rtpol *rt;
	size_t n_rt;
	int *own; /* tids of the run's own threads ("rtframe own" markers) */
	size_t n_own;
	int64_t t0;
	bool have_t0;
	int64_t last_ts;
	int err;
};

static int64_t fval(struct tep_event *ev, const char *name, struct tep_record *r)
{
	unsigned long long v = 0;
	if (!ev || tep_get_field_val(NULL, ev, name, r, &v, 0) != 0)
		return -1;
	return (int64_t)v;
}

static void fstr(struct tep_event *ev, const char *name, struct tep_record *r, char *out,
		 size_t len)
{
	int n = 0;
	out[0] = '\0';
	const char *p = ev ? tep_get_field_raw(NULL, ev, name, r, &n, 0) : NULL;
	if (!p || n <= 0)
		return;
	size_t m = strnlen(p, (size_t)n);
	if (m >= len)
		m = len - 1;
	memcpy(out, p, m);
	out[m] = '\0';
}

static struct thr *thr_of(struct an *a, int tid)
{
	for (size_t i = 0; i < a->n_thr; i++)
		if (a->thr[i].tid == tid)
			return &a->thr[i];
	return NULL;
}

static const struct rtpol *rt_of(struct an *a, int tid)
{
	for (size_t i = 0; i < a->n_rt; i++)
		if (a->rt[i].tid == tid)
			return &a->rt[i];
	return NULL;
}

static bool is_kthread_comm(const char *c, int pid)
{
	static const char *const pre[] = { "kworker/", "ksoftirqd/", "migration/", "rcu",
					   "kthreadd", "irq/", "watchdog/", "cpuhp/", "kcompactd",
					   "kswapd", "khugepaged", "jbd2/", "idle_inject/",
					   "scsi_", "kauditd", "oom_reaper", "swapper", "kdamond",
					   "kthrotld", "khungtaskd", "writeback" };
	if (pid == 0 || pid == 2)
		return true;
	for (size_t i = 0; i < sizeof(pre) / sizeof(pre[0]); i++)
		if (strncmp(c, pre[i], strlen(pre[i])) == 0)
			return true;
	return false;
}

/* Interned holder: (kind, pid, name). Returns index or -1 on allocation failure. */
static int intern(struct an *a, enum rtf_why_kind kind, int pid, int kprio, const char *name)
{
	struct rtf_why *w = a->w;
	for (size_t i = w->n_who; i-- > 0;)
		if (w->who[i].kind == kind && w->who[i].pid == pid &&
		    strcmp(w->who[i].name, name) == 0)
			return (int)i;
	if ((w->n_who & (w->n_who - 1)) == 0) {
		struct rtf_why_who *nw = realloc(w->who, (w->n_who ? 2 * w->n_who : 16) *
								 sizeof(*nw));
		if (!nw) {
			a->err = -ENOMEM;
			return -1;
		}
		w->who = nw;
	}
	struct rtf_why_who *h = &w->who[w->n_who];
	memset(h, 0, sizeof(*h));
	h->kind = kind;
	h->pid = pid;
	snprintf(h->name, sizeof(h->name), "%s", name);
	if (kind == RTF_WHO_IRQ || kind == RTF_WHO_SOFTIRQ) {
		h->pid = -1;
	} else if (pid <= 0) {
		/* the idle task (pid 0) or the unknown holder before a CPU's first switch:
		 * no scheduling policy of its own */
	} else {
		const struct rtpol *rp = rt_of(a, pid);
		if (rp) {
			snprintf(h->policy, sizeof(h->policy), "%s", rp->policy);
			h->priority = rp->prio;
		} else if (kprio < 0) {
			snprintf(h->policy, sizeof(h->policy), "SCHED_DEADLINE");
		} else if (kprio < 100) {
			snprintf(h->policy, sizeof(h->policy), "SCHED_FIFO");
			h->priority = 99 - kprio;
		} else {
			snprintf(h->policy, sizeof(h->policy), "SCHED_OTHER");
			h->priority = kprio - 120;
		}
	}
	return (int)w->n_who++;
}

static int who_of_thread(struct an *a, int pid, int kprio, const char *comm)
{
	struct thr *t = thr_of(a, pid);
	if (t)
		return intern(a, RTF_WHO_TASK, pid, kprio, a->w->rs.tasks[t->task]);
	/* a thread named as a task but not its thread: one of the task's OpenMP team
	 * (load's threads:), which inherits the comm of the task's thread; a holder of
	 * the task, merged with the task's thread */
	for (size_t i = 0; comm[0] && i < a->n_thr; i++) {
		const char *tn = a->w->rs.tasks[a->thr[i].task];
		if (strncmp(comm, tn, 15) == 0 && strlen(comm) == (strlen(tn) < 15 ? strlen(tn) : 15))
			return intern(a, RTF_WHO_TASK, a->thr[i].tid, kprio, tn);
	}
	for (size_t i = 0; pid > 0 && i < a->n_own; i++)
		if (a->own[i] == pid) /* the run's main thread, watchdog, tracer's... */
			return intern(a, RTF_WHO_RUNTIME, pid, kprio, comm);
	if (pid == 0) { /* the CPU idled (swapper/N): under rt-throttling, refused */
		char nm[48];
		snprintf(nm, sizeof(nm), "idle (%s)", comm[0] ? comm : "swapper");
		return intern(a, RTF_WHO_KTHREAD, 0, kprio, nm);
	}
	return intern(a, is_kthread_comm(comm, pid) ? RTF_WHO_KTHREAD : RTF_WHO_PROCESS, pid,
		      kprio, comm);
}

static int cpu_holder(struct an *a, int cpu, int *kprio)
{
	struct cpu_state *c = &a->cpu[cpu];
	*kprio = c->prio;
	if (c->irq_who >= 0)
		return c->irq_who;
	if (c->softirq_who >= 0)
		return c->softirq_who;
	return c->who;
}

/* Close thread t's open segment at ts and open the next one from its state now. */
static void thr_cut(struct an *a, struct thr *t, int64_t ts)
{
	if (t->since < ts && t->st != ST_UNKNOWN) {
		struct seg s = { .a = t->since, .b = ts, .st = (uint8_t)t->st, .cpu = (int16_t)t->cpu,
				 .who = -1 };
		if (t->cpu >= 0 && t->cpu < a->ncpu) {
			int hprio;
			int h = cpu_holder(a, t->cpu, &hprio);
			struct cpu_state *c = &a->cpu[t->cpu];
			bool irq = c->irq_who >= 0 || c->softirq_who >= 0;
			if (t->st == ST_RUN && irq) {
				s.st = ST_RUNNABLE; /* an IRQ on top of it: preempted by the IRQ */
				s.who = h;
			} else if (t->st == ST_RUNNABLE) {
				if (!irq && c->pid == t->tid) {
					s.st = ST_RUN;
				} else {
					s.who = h;
					bool lower = !irq && (c->pid == 0 || hprio >= 100);
					/* an idle CPU while a real-time thread is runnable: throttling */
					s.throttled = lower && t->prio >= 0 && t->prio < 100 &&
						      (c->rt_throttled || c->pid == 0);
					s.budget = t->prio < 0 && t->dl_throttled;
				}
			} else if (t->st == ST_SLEEP) {
				s.who = -1;
			}
		}
		if (t->n_seg == t->cap_seg) {
			size_t nc = t->cap_seg ? 2 * t->cap_seg : 256;
			struct seg *ns = realloc(t->seg, nc * sizeof(*ns));
			if (!ns) {
				a->err = -ENOMEM;
				return;
			}
			t->seg = ns;
			t->cap_seg = nc;
		}
		t->seg[t->n_seg++] = s;
	}
	t->since = ts;
}

static void cut_cpu(struct an *a, int cpu, int64_t ts)
{
	for (size_t i = 0; i < a->n_thr; i++)
		if (a->thr[i].cpu == cpu)
			thr_cut(a, &a->thr[i], ts);
}

static void push_ts(struct an *a, int64_t **v, size_t *n, size_t *cap, int64_t ts)
{
	if (*n == *cap) {
		size_t nc = *cap ? 2 * *cap : 256;
		int64_t *nv = realloc(*v, nc * sizeof(*nv));
		if (!nv) {
			a->err = -ENOMEM;
			return;
		}
		*v = nv;
		*cap = nc;
	}
	(*v)[(*n)++] = ts;
}

enum rtf_why_mark rtf_why_marker_parse(const char *line, struct rtf_why_marker *m)
{
	memset(m, 0, sizeof(*m));
	m->l = m->s = m->f = -1;
	long long x, y, sv = -1, fv = -1;
	unsigned idx;
	char tail;
	if (strncmp(line, "rtframe ", 8) != 0)
		return RTF_MARK_NONE;
	const char *p = line + 8;
	/* "%c" after the last field: trailing text makes the line none of ours */
	if (sscanf(p, "t0 %lld %c", &x, &tail) == 1) {
		m->t0 = x;
		m->kind = RTF_MARK_T0;
	} else if (sscanf(p, "task %u %63s %c", &idx, m->name, &tail) == 2) {
		m->idx = idx;
		m->kind = RTF_MARK_TASK;
	} else if (sscanf(p, "rt %d %15s %d %63s", &m->tid, m->policy, &m->prio, m->name) == 4) {
		m->kind = RTF_MARK_RT; /* COMM may hold spaces: the first word is kept */
	} else if (sscanf(p, "own %d %63s", &m->tid, m->name) == 2) {
		m->kind = RTF_MARK_OWN;
	} else if (sscanf(p, "job %u %lld %lld %lld %lld %c", &idx, &x, &y, &sv, &fv, &tail) ==
		   5) {
		m->kind = RTF_MARK_JOB; /* after f, one per job */
	} else if (sscanf(p, "job %u %lld %lld %c", &idx, &x, &y, &tail) == 3) {
		m->kind = RTF_MARK_JOB; /* before s, the two-marker form */
		sv = fv = -1;
	} else if (sscanf(p, "release %u %lld %lld %c", &idx, &x, &y, &tail) == 3) {
		m->kind = RTF_MARK_RELEASE;
	} else if (sscanf(p, "skip %u %lld %lld %c", &idx, &x, &y, &tail) == 3) {
		m->kind = RTF_MARK_SKIP;
	} else if (sscanf(p, "start %u %lld %c", &idx, &x, &tail) == 2) {
		m->kind = RTF_MARK_START;
	} else if (sscanf(p, "end %u %lld %c", &idx, &x, &tail) == 2) {
		m->kind = RTF_MARK_END;
	} else {
		memset(m, 0, sizeof(*m));
		m->l = m->s = m->f = -1;
		return RTF_MARK_NONE;
	}
	if (m->kind >= RTF_MARK_JOB) {
		m->idx = idx;
		m->k = x;
		m->l = m->kind == RTF_MARK_START || m->kind == RTF_MARK_END ? -1 : y;
		m->s = sv;
		m->f = fv;
	}
	return m->kind;
}

static void on_marker(struct an *a, int pid, const char *msg)
{
	struct rtf_why_marker m;
	switch (rtf_why_marker_parse(msg, &m)) {
	case RTF_MARK_T0:
		a->t0 = m.t0;
		a->have_t0 = true;
		break;
	case RTF_MARK_TASK: {
		int ti = -1;
		for (unsigned i = 0; i < a->w->rs.n_tasks; i++)
			if (strcmp(a->w->rs.tasks[i], m.name) == 0)
				ti = (int)i;
		if (ti < 0 || thr_of(a, pid))
			return;
		struct thr *nt = realloc(a->thr, (a->n_thr + 1) * sizeof(*nt));
		if (!nt) {
			a->err = -ENOMEM;
			return;
		}
		a->thr = nt;
		struct thr *t = &a->thr[a->n_thr++];
		memset(t, 0, sizeof(*t));
		t->tid = pid;
		t->task = (unsigned)ti;
		t->cpu = -1;
		t->prio = 120;
		/* the marker is written by the running thread itself */
		t->st = ST_RUN;
		t->since = a->last_ts;
		break;
	}
	case RTF_MARK_RT: {
		struct rtpol *nr = realloc(a->rt, (a->n_rt + 1) * sizeof(*nr));
		if (!nr) {
			a->err = -ENOMEM;
			return;
		}
		a->rt = nr;
		a->rt[a->n_rt].tid = m.tid;
		a->rt[a->n_rt].prio = m.prio;
		snprintf(a->rt[a->n_rt].policy, sizeof(a->rt[a->n_rt].policy), "%s", m.policy);
		a->n_rt++;
		/* holders interned before this marker: name their policy now */
		for (size_t i = 0; i < a->w->n_who; i++)
			if (a->w->who[i].pid == m.tid && a->w->who[i].kind != RTF_WHO_IRQ &&
			    a->w->who[i].kind != RTF_WHO_SOFTIRQ) {
				snprintf(a->w->who[i].policy, sizeof(a->w->who[i].policy), "%s",
					 m.policy);
				a->w->who[i].priority = m.prio;
			}
		break;
	}
	case RTF_MARK_OWN: {
		int *no = realloc(a->own, (a->n_own + 1) * sizeof(*no));
		if (!no) {
			a->err = -ENOMEM;
			return;
		}
		a->own = no;
		a->own[a->n_own++] = m.tid;
		break;
	}
	case RTF_MARK_JOB:
	case RTF_MARK_START: /* the three-marker form's start; its release is not needed */
		a->w->n_job_marks++;
		break;
	case RTF_MARK_SKIP:
		a->w->n_skip_marks++;
		break;
	default:
		break;
	}
}

static const char *const softirq_names[] = { "HI", "TIMER", "NET_TX", "NET_RX", "BLOCK",
					     "IRQ_POLL", "TASKLET", "SCHED", "HRTIMER", "RCU" };

/* Task-thread markers must come first: a pre-pass collects them (and t0). */
static int pass_markers(struct tracecmd_input *h, struct tep_record *r, int cpu, void *data)
{
	struct an *a = data;
	if (tep_data_type(a->tep, r) != a->id_print)
		return 0;
	char msg[160] = "";
	/* print's buf is char buf[] (size 0 in the format): the rest of the record */
	struct tep_format_field *fb = tep_find_field(a->ev_print, "buf");
	if (fb && (int)fb->offset < r->size) {
		size_t n = strnlen((const char *)r->data + fb->offset, (size_t)(r->size - (int)fb->offset));
		if (n >= sizeof(msg))
			n = sizeof(msg) - 1;
		memcpy(msg, (const char *)r->data + fb->offset, n);
		msg[n] = '\0';
	}
	a->last_ts = (int64_t)r->ts;
	int pid = tep_data_pid(a->tep, r);
	on_marker(a, pid, msg);
	return 0;
}

static int pass_events(struct tracecmd_input *h, struct tep_record *r, int cpu, void *data)
{
	struct an *a = data;
	if (a->err || cpu < 0 || cpu >= a->ncpu)
		return 0;
	int64_t ts = (int64_t)r->ts;
	a->last_ts = ts;
	if (r->missed_events > 0)
		a->w->lost += (uint64_t)r->missed_events;
	else if (r->missed_events < 0)
		a->w->lost++; /* lost, count unknown */
	int id = tep_data_type(a->tep, r);
	struct cpu_state *c = &a->cpu[cpu];
	if (id == a->id_switch) {
		int prev = (int)fval(a->ev_switch, "prev_pid", r);
		int64_t pstate = fval(a->ev_switch, "prev_state", r);
		int next = (int)fval(a->ev_switch, "next_pid", r);
		int nprio = (int)fval(a->ev_switch, "next_prio", r);
		int pprio = (int)fval(a->ev_switch, "prev_prio", r);
		cut_cpu(a, cpu, ts);
		struct thr *pt = thr_of(a, prev);
		bool prev_runnable = (pstate & 0xff) == 0 && prev != 0;
		if (prev_runnable && pprio >= 0 && pprio < 100 && (next == 0 || nprio >= 100))
			c->rt_throttled = true;
		if (next != 0 && nprio < 100)
			c->rt_throttled = false;
		if (pt) {
			if (pt->cpu != cpu)
				thr_cut(a, pt, ts);
			pt->cpu = cpu;
			pt->prio = pprio;
			pt->st = prev_runnable ? ST_RUNNABLE : ST_SLEEP;
			pt->dl_throttled = prev_runnable && pprio < 0 && nprio >= 0;
		}
		c->pid = next;
		c->prio = nprio;
		fstr(a->ev_switch, "next_comm", r, c->comm, sizeof(c->comm));
		c->who = who_of_thread(a, next, nprio, c->comm);
		struct thr *nt = thr_of(a, next);
		if (nt) {
			if (nt->cpu != cpu)
				thr_cut(a, nt, ts);
			nt->st = ST_RUN;
			nt->cpu = cpu;
			nt->prio = nprio;
			nt->dl_throttled = false;
		}
	} else if (id == a->id_waking || id == a->id_wakeup) {
		struct tep_event *ev = id == a->id_waking ? a->ev_waking : a->ev_wakeup;
		struct thr *t = thr_of(a, (int)fval(ev, "pid", r));
		if (t && t->st != ST_RUN) {
			int tc = (int)fval(ev, "target_cpu", r);
			thr_cut(a, t, ts);
			if (t->st != ST_RUNNABLE && id == a->id_waking)
				push_ts(a, &t->wake, &t->n_wake, &t->cap_wake, ts);
			t->st = ST_RUNNABLE;
			if (tc >= 0 && tc < a->ncpu)
				t->cpu = tc;
		}
	} else if (id == a->id_mig) {
		struct thr *t = thr_of(a, (int)fval(a->ev_mig, "pid", r));
		if (t) {
			int dc = (int)fval(a->ev_mig, "dest_cpu", r);
			thr_cut(a, t, ts);
			if (dc >= 0 && dc < a->ncpu)
				t->cpu = dc;
			push_ts(a, &t->mig, &t->n_mig, &t->cap_mig, ts);
		}
	} else if (id == a->id_irq_in) {
		char nm[40], full[48];
		fstr(a->ev_irq_in, "name", r, nm, sizeof(nm));
		snprintf(full, sizeof(full), "irq:%s", nm[0] ? nm : "?");
		cut_cpu(a, cpu, ts);
		c->irq_who = intern(a, RTF_WHO_IRQ, -1, 0, full);
	} else if (id == a->id_irq_out) {
		cut_cpu(a, cpu, ts);
		c->irq_who = -1;
	} else if (id == a->id_sirq_in) {
		int64_t vec = fval(a->ev_sirq_in, "vec", r);
		char full[48];
		snprintf(full, sizeof(full), "softirq:%s",
			 vec >= 0 && vec < 10 ? softirq_names[vec] : "?");
		cut_cpu(a, cpu, ts);
		c->softirq_who = intern(a, RTF_WHO_SOFTIRQ, -1, 0, full);
	} else if (id == a->id_sirq_out) {
		cut_cpu(a, cpu, ts);
		c->softirq_who = -1;
	}
	return 0;
}

static int ev_id(struct tep_handle *tep, const char *sys, const char *name,
		 struct tep_event **ev)
{
	*ev = tep_find_event_by_name(tep, sys, name);
	return *ev ? (*ev)->id : -2;
}

static void add_iv(struct rtf_why *w, struct rtf_why_job *j, uint32_t ji, int part,
		   const struct seg *s, int64_t a, int64_t b, int64_t t0, int *err)
{
	if (b <= a)
		return;
	j->part_ns[part] += b - a;
	if (w->n_iv % 1024 == 0) {
		struct rtf_why_interval *n = realloc(w->iv, (w->n_iv + 1024) * sizeof(*n));
		if (!n) {
			*err = -ENOMEM;
			return;
		}
		w->iv = n;
	}
	struct rtf_why_interval *iv = &w->iv[w->n_iv++];
	memset(iv, 0, sizeof(*iv));
	iv->job = ji;
	iv->part = (uint8_t)part;
	iv->cpu = s ? s->cpu : -1;
	iv->who = s ? s->who : -1;
	iv->throttled = s && s->throttled;
	iv->budget = s && s->budget;
	iv->start_ns = a - t0;
	iv->end_ns = b - t0;
}

/* Cut job [L, F] of thread t into intervals (absolute times). */
static void attribute_job(struct an *a, struct thr *t, size_t *cursor, uint32_t ji)
{
	struct rtf_why *w = a->w;
	struct rtf_why_job *j = &w->jobs[ji];
	const struct rtf_record *r = &w->rs.rec[j->rec];
	const int64_t L = a->t0 + r->arrival_ns, S = a->t0 + r->start_ns, F = a->t0 + r->end_ns;
	/* wake-up point: the first sched_waking in [L, S] when the thread slept at L */
	int64_t W = L;
	size_t k = 0;
	bool slept = false;
	for (size_t i = *cursor; i < t->n_seg; i++)
		if (t->seg[i].a <= L && t->seg[i].b > L) {
			slept = t->seg[i].st == ST_SLEEP;
			break;
		}
	if (slept)
		for (k = 0; k < t->n_wake; k++)
			if (t->wake[k] >= L && t->wake[k] <= S) {
				W = t->wake[k];
				break;
			}
	int64_t pos = L;
	while (*cursor < t->n_seg && t->seg[*cursor].b <= L)
		(*cursor)++;
	for (size_t i = *cursor; i < t->n_seg && pos < F; i++) {
		const struct seg *s = &t->seg[i];
		if (s->a >= F)
			break;
		int64_t a0 = s->a > pos ? s->a : pos, b0 = s->b < F ? s->b : F;
		if (a0 > pos) { /* a gap in the trace: release before s, untraced after */
			int64_t m = S < pos ? pos : S > a0 ? a0 : S;
			add_iv(w, j, ji, RTF_WHY_REL_WAKEUP, NULL, pos, m, a->t0, &a->err);
			add_iv(w, j, ji, RTF_WHY_UNTRACED, NULL, m, a0, a->t0, &a->err);
		}
		/* the cut points inside [a0, b0): W and S */
		int64_t cuts[4] = { a0, 0, 0, b0 };
		int nc = 1;
		if (W > a0 && W < b0)
			cuts[nc++] = W;
		if (S > a0 && S < b0 && S != W)
			cuts[nc++] = S;
		if (nc == 3 && cuts[1] > cuts[2]) {
			int64_t x = cuts[1];
			cuts[1] = cuts[2];
			cuts[2] = x;
		}
		cuts[nc] = b0;
		for (int c = 0; c < nc; c++) {
			int64_t x = cuts[c], y = cuts[c + 1];
			int part;
			if (x < W && x < S)
				part = RTF_WHY_REL_WAKEUP;
			else if (x < S)
				part = s->st == ST_RUN ? RTF_WHY_REL_RUN : RTF_WHY_REL_WAIT;
			else
				part = s->st == ST_RUN ? RTF_WHY_EXEC
				       : s->st == ST_RUNNABLE ? RTF_WHY_PREEMPTED
							      : RTF_WHY_BLOCKED;
			add_iv(w, j, ji, part, s, x, y, a->t0, &a->err);
		}
		pos = b0;
	}
	if (pos < F) { /* the trace ended or lost this part */
		if (pos < S) {
			add_iv(w, j, ji, RTF_WHY_REL_WAKEUP, NULL, pos, S, a->t0, &a->err);
			pos = S;
		}
		add_iv(w, j, ji, RTF_WHY_UNTRACED, NULL, pos, F, a->t0, &a->err);
	}
	for (size_t m = 0; m < t->n_mig; m++)
		j->migrations += t->mig[m] >= L && t->mig[m] < F;
	/* back up so the next job (which may overlap this one's tail) sees its segments */
}

static int analyse_trace(struct rtf_why *w, const char *path, struct rtf_diag *diag)
{
	/* libtraceevent and libtracecmd are loaded here, on first use
	 * (tracecmd_lazy.h): one that cannot be is named */
	const char *cmd_err = rtf__tracecmd_error();
	if (cmd_err)
		return rtf_diag_set(diag, RTF_E_TRACE, path, 0, "cannot read the kernel trace: %s",
				    cmd_err);
	tracecmd_set_loglevel(TEP_LOG_NONE);
	struct tracecmd_input *h = tracecmd_open(path, TRACECMD_FL_LOAD_NO_PLUGINS);
	if (!h)
		return rtf_diag_set(diag, RTF_E_TRACE, path, 0,
				    "cannot open as a trace-cmd trace.dat file");
	struct an a = { .w = w, .tep = tracecmd_get_tep(h) };
	a.id_switch = ev_id(a.tep, "sched", "sched_switch", &a.ev_switch);
	a.id_waking = ev_id(a.tep, "sched", "sched_waking", &a.ev_waking);
	a.id_wakeup = ev_id(a.tep, "sched", "sched_wakeup", &a.ev_wakeup);
	a.id_mig = ev_id(a.tep, "sched", "sched_migrate_task", &a.ev_mig);
	a.id_irq_in = ev_id(a.tep, "irq", "irq_handler_entry", &a.ev_irq_in);
	struct tep_event *tmp;
	a.id_irq_out = ev_id(a.tep, "irq", "irq_handler_exit", &tmp);
	a.id_sirq_in = ev_id(a.tep, "irq", "softirq_entry", &a.ev_sirq_in);
	a.id_sirq_out = ev_id(a.tep, "irq", "softirq_exit", &tmp);
	a.id_print = ev_id(a.tep, "ftrace", "print", &a.ev_print);
	int rc = 0;
	if (a.id_switch < 0 || a.id_print < 0) {
		rc = rtf_diag_set(diag, RTF_E_TRACE, path, 0,
				  "no sched_switch or marker (ftrace print) events in this trace");
		goto out;
	}
	a.ncpu = tep_get_cpus(a.tep);
	if (a.ncpu <= 0)
		a.ncpu = 1;
	a.cpu = calloc((size_t)a.ncpu, sizeof(*a.cpu));
	if (!a.cpu) {
		rc = -ENOMEM;
		goto out;
	}
	tracecmd_iterate_events(h, NULL, 0, pass_markers, &a);
	if (!a.have_t0) {
		rc = rtf_diag_set(diag, RTF_E_TRACE, path, 0,
				  "no 'rtframe t0' marker: not a kernel trace of an rtframe run");
		goto out;
	}
	for (size_t i = 0; i < a.n_thr; i++) {
		a.thr[i].st = ST_UNKNOWN; /* known from its first event in the second pass */
		a.thr[i].since = 0;
	}
	for (int c = 0; c < a.ncpu; c++) {
		a.cpu[c].irq_who = a.cpu[c].softirq_who = -1;
		a.cpu[c].who = intern(&a, RTF_WHO_KTHREAD, -1, 120, "unknown");
		a.cpu[c].pid = -1;
		a.cpu[c].prio = 120;
	}
	/* second pass: rewind by reopening (iterate_events consumes the handle) */
	tracecmd_close(h);
	h = tracecmd_open(path, TRACECMD_FL_LOAD_NO_PLUGINS);
	if (!h) {
		rc = rtf_diag_set(diag, RTF_E_TRACE, path, 0, "cannot reopen");
		goto out;
	}
	a.tep = tracecmd_get_tep(h);
	a.id_switch = ev_id(a.tep, "sched", "sched_switch", &a.ev_switch);
	a.id_waking = ev_id(a.tep, "sched", "sched_waking", &a.ev_waking);
	a.id_wakeup = ev_id(a.tep, "sched", "sched_wakeup", &a.ev_wakeup);
	a.id_mig = ev_id(a.tep, "sched", "sched_migrate_task", &a.ev_mig);
	a.id_irq_in = ev_id(a.tep, "irq", "irq_handler_entry", &a.ev_irq_in);
	a.id_irq_out = ev_id(a.tep, "irq", "irq_handler_exit", &tmp);
	a.id_sirq_in = ev_id(a.tep, "irq", "softirq_entry", &a.ev_sirq_in);
	a.id_sirq_out = ev_id(a.tep, "irq", "softirq_exit", &tmp);
	a.id_print = ev_id(a.tep, "ftrace", "print", &a.ev_print);
	/* a thread's state is unknown until its first sched event; the first switch on
	 * its CPU or its own waking sets it (segments start there) */
	for (size_t i = 0; i < a.n_thr; i++)
		a.thr[i].cpu = -1;
	tracecmd_iterate_events(h, NULL, 0, pass_events, &a);
	for (size_t i = 0; i < a.n_thr; i++)
		thr_cut(&a, &a.thr[i], a.last_ts);
	if (a.err) {
		rc = a.err;
		goto out;
	}
	w->have_trace = true;
	w->t0_mono_ns = a.t0;
	w->complete = w->lost == 0;
	/* jobs, per task in record order: records are per task in job order */
	for (size_t i = 0; i < a.n_thr; i++) {
		size_t cursor = 0;
		for (size_t ji = 0; ji < w->n_jobs; ji++)
			if (w->rs.rec[w->jobs[ji].rec].task == a.thr[i].task) {
				size_t c0 = cursor;
				attribute_job(&a, &a.thr[i], &cursor, (uint32_t)ji);
				cursor = c0; /* jobs overlap under on_overrun: continue */
				const struct rtf_record *r = &w->rs.rec[w->jobs[ji].rec];
				while (cursor < a.thr[i].n_seg &&
				       a.thr[i].seg[cursor].b <= a.t0 + r->arrival_ns)
					cursor++;
			}
	}
	/* jobs of tasks whose thread never appeared: all untraced */
	for (size_t ji = 0; ji < w->n_jobs; ji++) {
		struct rtf_why_job *j = &w->jobs[ji];
		int64_t sum = 0;
		for (int p = 0; p < RTF_WHY_NPARTS; p++)
			sum += j->part_ns[p];
		const struct rtf_record *r = &w->rs.rec[j->rec];
		if (sum == 0 && r->end_ns > r->arrival_ns) {
			w->complete = false;
			add_iv(w, j, (uint32_t)ji, RTF_WHY_REL_WAKEUP, NULL, a.t0 + r->arrival_ns,
			       a.t0 + r->start_ns, a.t0, &a.err);
			add_iv(w, j, (uint32_t)ji, RTF_WHY_UNTRACED, NULL, a.t0 + r->start_ns,
			       a.t0 + r->end_ns, a.t0, &a.err);
		}
		if (j->part_ns[RTF_WHY_UNTRACED] > 0)
			w->complete = false;
	}
	rc = a.err;
out:
	for (size_t i = 0; i < a.n_thr; i++) {
		free(a.thr[i].seg);
		free(a.thr[i].wake);
		free(a.thr[i].mig);
	}
	free(a.thr);
	free(a.rt);
	free(a.own);
	free(a.cpu);
	tracecmd_close(h);
	return rc;
}
#endif

int rtf_why_analyse(struct rtf_recset *rs, const char *trace_dat, const struct rtf_why_opts *o,
		    struct rtf_why *w, struct rtf_diag *diag)
{
	memset(w, 0, sizeof(*w));
	w->rs = *rs;
	rtf_recset_init(rs);
	int rc = jobs_from_records(w, o);
	if (rc < 0)
		goto fail;
	if (!trace_dat) {
		snprintf(w->no_trace, sizeof(w->no_trace), "the run has no kernel/trace.dat");
	} else {
#if RTF_HAVE_KTRACE
		rc = analyse_trace(w, trace_dat, diag);
		if (rc < 0)
			goto fail;
#else
		snprintf(w->no_trace, sizeof(w->no_trace),
			 "this rtframe was built without libtracecmd (-Dkernel_trace)");
#endif
	}
	if (!w->have_trace)
		attribute_without_trace(w, o);
	else
		classify_causes(w, o);
	return 0;
fail:
	rtf_why_free(w);
	return rc;
}

static void classify_causes(struct rtf_why *w, const struct rtf_why_opts *o)
{
	/* per job: contribution of each cause, from its intervals */
	int64_t *best_who_ns = calloc(w->n_who ? w->n_who : 1, sizeof(*best_who_ns));
	for (size_t i = 0; i < w->n_iv; i++) {
		const struct rtf_why_interval *iv = &w->iv[i];
		struct rtf_why_job *j = &w->jobs[iv->job];
		int64_t d = iv->end_ns - iv->start_ns;
		int c = -1;
		if (iv->part == RTF_WHY_REL_WAKEUP)
			c = RTF_CAUSE_RELEASE_LATE;
		else if ((iv->part == RTF_WHY_REL_WAIT || iv->part == RTF_WHY_PREEMPTED) &&
			 iv->who >= 0) {
			if (iv->budget)
				c = RTF_CAUSE_BUDGET;
			else if (iv->throttled)
				c = RTF_CAUSE_THROTTLING;
			else
				switch (w->who[iv->who].kind) {
				case RTF_WHO_TASK: c = RTF_CAUSE_OWN; break;
				case RTF_WHO_PROCESS: c = RTF_CAUSE_FOREIGN; break;
				case RTF_WHO_RUNTIME: c = RTF_CAUSE_RUNTIME; break;
				default: c = RTF_CAUSE_KERNEL; break;
				}
		}
		if (c >= 0)
			j->cause_ns[c] += d;
	}
	for (size_t ji = 0; ji < w->n_jobs; ji++) {
		struct rtf_why_job *j = &w->jobs[ji];
		const struct rtf_record *r = &w->rs.rec[j->rec];
		int64_t wc = wcet_of(o, r->task);
		if (wc > 0 && j->part_ns[RTF_WHY_EXEC] > wc)
			j->cause_ns[RTF_CAUSE_OVERRUN] = j->part_ns[RTF_WHY_EXEC] - wc;
		if (!j->missed)
			continue;
		int best = RTF_CAUSE_UNKNOWN;
		int64_t bv = 0;
		for (int c = 0; c < RTF_CAUSE_UNKNOWN; c++)
			if (j->cause_ns[c] > bv) {
				bv = j->cause_ns[c];
				best = c;
			}
		j->cause = (enum rtf_why_cause)best;
	}
	/* the largest holder of each missed job's cause */
	if (best_who_ns) {
		for (size_t ji = 0; ji < w->n_jobs; ji++)
			w->jobs[ji].cause_who = -1;
		size_t i = 0;
		while (i < w->n_iv) {
			uint32_t ji = w->iv[i].job;
			size_t e = i;
			memset(best_who_ns, 0, w->n_who * sizeof(*best_who_ns));
			for (; e < w->n_iv && w->iv[e].job == ji; e++)
				if (w->iv[e].who >= 0 && (w->iv[e].part == RTF_WHY_REL_WAIT ||
							  w->iv[e].part == RTF_WHY_PREEMPTED))
					best_who_ns[w->iv[e].who] += w->iv[e].end_ns - w->iv[e].start_ns;
			struct rtf_why_job *j = &w->jobs[ji];
			int64_t bv = 0;
			for (size_t k = i; k < e; k++) {
				const struct rtf_why_interval *iv = &w->iv[k];
				if (iv->who < 0 || !j->missed)
					continue;
				enum rtf_why_kind kd = w->who[iv->who].kind;
				bool match = j->cause == RTF_CAUSE_OWN ? kd == RTF_WHO_TASK
					     : j->cause == RTF_CAUSE_FOREIGN ? kd == RTF_WHO_PROCESS
					     : j->cause == RTF_CAUSE_RUNTIME ? kd == RTF_WHO_RUNTIME
					     : j->cause == RTF_CAUSE_KERNEL
						     ? kd != RTF_WHO_TASK && kd != RTF_WHO_PROCESS &&
							       kd != RTF_WHO_RUNTIME
						     : false;
				if (match && best_who_ns[iv->who] > bv) {
					bv = best_who_ns[iv->who];
					j->cause_who = iv->who;
				}
			}
			i = e;
		}
	}
	free(best_who_ns);
}

/* --- outputs ------------------------------------------------------------------- */

static int64_t release_of(const struct rtf_why_job *j)
{
	return j->part_ns[RTF_WHY_REL_WAKEUP] + j->part_ns[RTF_WHY_REL_WAIT] +
	       j->part_ns[RTF_WHY_REL_RUN];
}

enum { AGG_RELEASE, AGG_EXEC, AGG_PREEMPTED, AGG_BLOCKED, AGG_N };
static const char *const agg_names[AGG_N] = { "release", "exec", "preempted", "blocked" };

static int64_t agg_of(const struct rtf_why_job *j, int a)
{
	switch (a) {
	case AGG_RELEASE: return release_of(j);
	case AGG_EXEC: return j->part_ns[RTF_WHY_EXEC];
	case AGG_PREEMPTED: return j->part_ns[RTF_WHY_PREEMPTED];
	default: return j->part_ns[RTF_WHY_BLOCKED];
	}
}

struct inter {
	int32_t who;
	int64_t ns;
	size_t jobs;
	int64_t last_job;
};

struct task_sum {
	size_t jobs, misses;
	struct rtf_dist d[AGG_N];
	int64_t sum[AGG_N];
	size_t cause[RTF_CAUSE_N];
	struct inter *in;       /* sorted by ns, descending */
	size_t n_in;
};

static int cmp_inter(const void *a, const void *b)
{
	const struct inter *x = a, *y = b;
	return (x->ns < y->ns) - (x->ns > y->ns);
}

static int task_summary(const struct rtf_why *w, unsigned ti, struct task_sum *ts)
{
	memset(ts, 0, sizeof(*ts));
	size_t n = 0;
	for (size_t i = 0; i < w->n_jobs; i++)
		n += w->rs.rec[w->jobs[i].rec].task == ti;
	ts->jobs = n;
	if (n == 0)
		return 0;
	int64_t *v = malloc(n * sizeof(*v));
	ts->in = calloc(w->n_who ? w->n_who : 1, sizeof(*ts->in));
	if (!v || !ts->in) {
		free(v);
		free(ts->in);
		ts->in = NULL;
		return -ENOMEM;
	}
	for (int a = 0; a < AGG_N; a++) {
		size_t k = 0;
		for (size_t i = 0; i < w->n_jobs; i++)
			if (w->rs.rec[w->jobs[i].rec].task == ti) {
				v[k++] = agg_of(&w->jobs[i], a);
				ts->sum[a] += agg_of(&w->jobs[i], a);
			}
		ts->d[a] = rtf_dist_of(v, n);
	}
	free(v);
	for (size_t i = 0; i < w->n_jobs; i++) {
		const struct rtf_why_job *j = &w->jobs[i];
		if (w->rs.rec[j->rec].task != ti || !j->missed)
			continue;
		ts->misses++;
		ts->cause[j->cause]++;
	}
	for (size_t k = 0; k < w->n_who; k++) {
		ts->in[k].who = (int32_t)k;
		ts->in[k].last_job = -1;
	}
	for (size_t i = 0; i < w->n_iv; i++) {
		const struct rtf_why_interval *iv = &w->iv[i];
		if (iv->who < 0 || w->rs.rec[w->jobs[iv->job].rec].task != ti)
			continue;
		if (iv->part != RTF_WHY_REL_WAIT && iv->part != RTF_WHY_PREEMPTED)
			continue;
		struct inter *in = &ts->in[iv->who];
		in->ns += iv->end_ns - iv->start_ns;
		if (in->last_job != (int64_t)iv->job) {
			in->jobs++;
			in->last_job = iv->job;
		}
	}
	qsort(ts->in, w->n_who, sizeof(*ts->in), cmp_inter);
	ts->n_in = 0;
	while (ts->n_in < w->n_who && ts->in[ts->n_in].ns > 0)
		ts->n_in++;
	return 0;
}

static void fmt_ns(int64_t ns, char *b, size_t len)
{
	if (ns < 10000)
		snprintf(b, len, "%" PRId64 "ns", ns);
	else if (ns < 10000000)
		snprintf(b, len, "%.1fus", (double)ns / 1e3);
	else if (ns < 10000000000LL)
		snprintf(b, len, "%.2fms", (double)ns / 1e6);
	else
		snprintf(b, len, "%.2fs", (double)ns / 1e9);
}

static void who_label(const struct rtf_why_who *h, char *b, size_t len)
{
	if (h->kind == RTF_WHO_IRQ || h->kind == RTF_WHO_SOFTIRQ)
		snprintf(b, len, "%s", h->name);
	else if (h->kind == RTF_WHO_TASK)
		snprintf(b, len, "%s (task)", h->name);
	else if (h->kind == RTF_WHO_RUNTIME)
		snprintf(b, len, "%s %d %s %d (runtime)", h->name, h->pid,
			 h->policy[0] ? h->policy : "?", h->priority);
	else if (!h->policy[0]) /* the idle task, the unknown holder */
		snprintf(b, len, "%s", h->name);
	else
		snprintf(b, len, "%s %d %s %d", h->name, h->pid, h->policy, h->priority);
}

#define TOP_INTERFERERS 5

int rtf_why_print_table(const struct rtf_why *w, FILE *out)
{
	if (w->have_trace)
		fprintf(out, "kernel trace: %s", w->complete ? "complete" : "INCOMPLETE");
	else
		fprintf(out, "kernel trace: none (%s); from schedstat: release split into "
			     "run-queue wait and the rest; who held the CPU, and preempted vs "
			     "blocked, cannot be attributed", w->no_trace);
	if (w->lost)
		fprintf(out, ", %" PRIu64 " events LOST", w->lost);
	fputc('\n', out);
	for (unsigned ti = 0; ti < w->rs.n_tasks; ti++) {
		struct task_sum ts;
		if (task_summary(w, ti, &ts) < 0)
			return -ENOMEM;
		if (ts.jobs == 0) {
			free(ts.in);
			continue;
		}
		fprintf(out, "\ntask %s: %zu job%s, %zu missed\n", w->rs.tasks[ti], ts.jobs,
			ts.jobs == 1 ? "" : "s",
			ts.misses);
		fprintf(out, "  %-10s %10s %10s %10s\n", "part", "p50", "p99", "max");
		for (int a = 0; a < AGG_N; a++) {
			if (!w->have_trace && (a == AGG_PREEMPTED || a == AGG_BLOCKED))
				continue;
			char p50[32], p99[32], mx[32];
			fmt_ns(ts.d[a].p50, p50, sizeof(p50));
			fmt_ns(ts.d[a].p99, p99, sizeof(p99));
			fmt_ns(ts.d[a].max, mx, sizeof(mx));
			fprintf(out, "  %-10s %10s %10s %10s\n", agg_names[a], p50, p99, mx);
		}
		if (!w->have_trace) {
			int64_t waitsum = 0, pre = 0;
			for (size_t i = 0; i < w->n_jobs; i++) {
				const struct rtf_record *r = &w->rs.rec[w->jobs[i].rec];
				if (r->task == ti && w->rs.sched_cols) {
					waitsum += r->wait_ns > 0 ? r->wait_ns : 0;
					pre += r->preemptions > 0 ? r->preemptions : 0;
				}
			}
			char ws[32];
			fmt_ns(waitsum, ws, sizeof(ws));
			if (w->rs.sched_cols)
				fprintf(out, "  run-queue wait %s in total, %" PRId64
					     " involuntary switches (not attributable to a holder)\n",
					ws, pre);
			else
				fprintf(out, "  no wait_ns/preemptions columns either: only "
					     "release and exec are known\n");
		}
		if (ts.n_in) {
			fprintf(out, "  top interferers:\n");
			for (size_t k = 0; k < ts.n_in && k < TOP_INTERFERERS; k++) {
				char lab[96], ns[32];
				who_label(&w->who[ts.in[k].who], lab, sizeof(lab));
				fmt_ns(ts.in[k].ns, ns, sizeof(ns));
				fprintf(out, "    %-40s %10s in %zu job%s\n", lab, ns, ts.in[k].jobs,
					ts.in[k].jobs == 1 ? "" : "s");
			}
		}
		if (ts.misses) {
			fprintf(out, "  miss causes:");
			for (int c = 0; c < RTF_CAUSE_N; c++)
				if (ts.cause[c])
					fprintf(out, " %s %zu", cause_names[c], ts.cause[c]);
			fputc('\n', out);
		}
		free(ts.in);
	}
	return ferror(out) ? -EIO : 0;
}

int rtf_why_print_json(const struct rtf_why *w, const char *run, FILE *out)
{
	fprintf(out, "{\"file_version\":1,\"run\":");
	rtf_json_str(out, run);
	fprintf(out, ",\"kernel_trace\":{\"complete\":%s,\"lost\":%" PRIu64,
		w->have_trace && w->complete ? "true" : "false", w->lost);
	if (!w->have_trace) {
		fprintf(out, ",\"none\":");
		rtf_json_str(out, w->no_trace);
		fprintf(out, ",\"not_attributable\":[\"preempted\",\"blocked\",\"interferers\"]");
	}
	fprintf(out, "},\"tasks\":[");
	bool first = true;
	for (unsigned ti = 0; ti < w->rs.n_tasks; ti++) {
		struct task_sum ts;
		if (task_summary(w, ti, &ts) < 0)
			return -ENOMEM;
		if (ts.jobs == 0) {
			free(ts.in);
			continue;
		}
		fprintf(out, "%s{\"task\":", first ? "" : ",");
		first = false;
		rtf_json_str(out, w->rs.tasks[ti]);
		fprintf(out, ",\"jobs\":%zu,\"misses\":%zu,\"parts_ns\":{", ts.jobs, ts.misses);
		for (int a = 0; a < AGG_N; a++) {
			if (!w->have_trace && (a == AGG_PREEMPTED || a == AGG_BLOCKED)) {
				fprintf(out, "%s\"%s\":null", a ? "," : "", agg_names[a]);
				continue;
			}
			fprintf(out, "%s\"%s\":{\"p50\":%" PRId64 ",\"p99\":%" PRId64
				     ",\"max\":%" PRId64 ",\"sum\":%" PRId64 "}",
				a ? "," : "", agg_names[a], ts.d[a].p50, ts.d[a].p99, ts.d[a].max,
				ts.sum[a]);
		}
		fprintf(out, "},\"interferers\":[");
		for (size_t k = 0; k < ts.n_in; k++) {
			const struct rtf_why_who *h = &w->who[ts.in[k].who];
			fprintf(out, "%s{\"who\":", k ? "," : "");
			rtf_json_str(out, h->name);
			fprintf(out, ",\"kind\":\"%s\",\"pid\":", kind_names[h->kind]);
			if (h->pid >= 0)
				fprintf(out, "%d", h->pid);
			else
				fputs("null", out);
			fputs(",\"policy\":", out);
			if (h->policy[0]) {
				rtf_json_str(out, h->policy);
				fprintf(out, ",\"priority\":%d", h->priority);
			} else {
				fputs("null,\"priority\":null", out);
			}
			fprintf(out, ",\"ns\":%" PRId64 ",\"jobs\":%zu}", ts.in[k].ns, ts.in[k].jobs);
		}
		fprintf(out, "],\"miss_causes\":{");
		bool f2 = true;
		for (int c = 0; c < RTF_CAUSE_N; c++)
			if (ts.cause[c]) {
				fprintf(out, "%s\"%s\":%zu", f2 ? "" : ",", cause_names[c], ts.cause[c]);
				f2 = false;
			}
		fprintf(out, "}}");
		free(ts.in);
	}
	fprintf(out, "]}\n");
	return ferror(out) ? -EIO : 0;
}

int rtf_why_write_csv(const struct rtf_why *w, FILE *out)
{
	fputs("task,job,part,who,kind,pid,policy,priority,cpu,start_ns,end_ns\n", out);
	for (size_t i = 0; i < w->n_iv; i++) {
		const struct rtf_why_interval *iv = &w->iv[i];
		const struct rtf_record *r = &w->rs.rec[w->jobs[iv->job].rec];
		fprintf(out, "%s,%" PRId64 ",%s,", w->rs.tasks[r->task], r->job, part_names[iv->part]);
		if (iv->who >= 0) {
			const struct rtf_why_who *h = &w->who[iv->who];
			fprintf(out, "%s,%s,", h->name, kind_names[h->kind]);
			if (h->pid >= 0)
				fprintf(out, "%d", h->pid);
			fprintf(out, ",%s,", h->policy);
			if (h->policy[0])
				fprintf(out, "%d", h->priority);
		} else {
			fputs(",,,,", out);
		}
		fprintf(out, ",%d,%" PRId64 ",%" PRId64 "\n", iv->cpu, iv->start_ns, iv->end_ns);
	}
	/* without a trace: one row per known part of each job (no holder) */
	if (!w->have_trace)
		for (size_t ji = 0; ji < w->n_jobs; ji++) {
			const struct rtf_why_job *j = &w->jobs[ji];
			const struct rtf_record *r = &w->rs.rec[j->rec];
			int64_t pos = r->arrival_ns;
			static const int order[] = { RTF_WHY_REL_WAKEUP, RTF_WHY_REL_WAIT, RTF_WHY_EXEC,
						     RTF_WHY_UNTRACED };
			for (size_t k = 0; k < 4; k++) {
				int64_t d = j->part_ns[order[k]];
				if (d <= 0)
					continue;
				fprintf(out, "%s,%" PRId64 ",%s,,,,,,%d,%" PRId64 ",%" PRId64 "\n",
					w->rs.tasks[r->task], r->job, part_names[order[k]], r->cpu,
					pos, pos + d);
				pos += d;
			}
		}
	return ferror(out) ? -EIO : 0;
}

void rtf_why_verdict(const struct rtf_why *w, char *buf, size_t len)
{
	size_t cnt[RTF_CAUSE_N] = { 0 }, total = 0;
	for (size_t i = 0; i < w->n_jobs; i++)
		if (w->jobs[i].missed) {
			cnt[w->jobs[i].cause]++;
			total++;
		}
	if (total == 0) {
		snprintf(buf, len, "misses: none");
		return;
	}
	size_t n = (size_t)snprintf(buf, len, "misses:");
	bool first = true;
	for (;;) { /* causes by count, descending */
		int best = -1;
		for (int c = 0; c < RTF_CAUSE_N; c++)
			if (cnt[c] && (best < 0 || cnt[c] > cnt[best]))
				best = c;
		if (best < 0 || n >= len)
			break;
		n += (size_t)snprintf(buf + n, len - n, "%s %zu %s", first ? "" : ",", cnt[best],
				      cause_names[best]);
		first = false;
		/* the holder that most often carried this cause */
		if (best == RTF_CAUSE_FOREIGN || best == RTF_CAUSE_KERNEL || best == RTF_CAUSE_OWN ||
		    best == RTF_CAUSE_RUNTIME) {
			size_t *hits = calloc(w->n_who ? w->n_who : 1, sizeof(*hits));
			int hb = -1;
			for (size_t i = 0; hits && i < w->n_jobs; i++)
				if (w->jobs[i].missed && (int)w->jobs[i].cause == best &&
				    w->jobs[i].cause_who >= 0) {
					int h = w->jobs[i].cause_who;
					if (++hits[h] > (hb >= 0 ? hits[hb] : 0))
						hb = h;
				}
			if (hb >= 0 && n < len) {
				char lab[96];
				who_label(&w->who[hb], lab, sizeof(lab));
				n += (size_t)snprintf(buf + n, len - n, " (%s)", lab);
			}
			free(hits);
		}
		cnt[best] = 0;
	}
	if (!w->have_trace && n < len)
		snprintf(buf + n, len - n, " (no kernel trace: %s)", w->no_trace);
}

void rtf_why_outside(const struct rtf_why *w, struct rtf_why_outside *out)
{
	*out = (struct rtf_why_outside){ 0 };
	for (size_t i = 0; i < w->n_jobs; i++) {
		int64_t f = w->jobs[i].cause_ns[RTF_CAUSE_FOREIGN];
		int64_t k = w->jobs[i].cause_ns[RTF_CAUSE_KERNEL];
		out->foreign_ns += f;
		out->kernel_ns += k;
		out->foreign_jobs += f > 0;
		out->kernel_jobs += k > 0;
	}
}

void rtf_why_task_causes(const struct rtf_why *w, unsigned ti, size_t cnt[RTF_CAUSE_N])
{
	memset(cnt, 0, RTF_CAUSE_N * sizeof(*cnt));
	for (size_t i = 0; i < w->n_jobs; i++)
		if (w->jobs[i].missed && w->rs.rec[w->jobs[i].rec].task == ti)
			cnt[w->jobs[i].cause]++;
}

int64_t *rtf_why_wcets(const struct rtf_taskset *set, const struct rtf_recset *rs)
{
	int64_t *w = calloc(rs->n_tasks ? rs->n_tasks : 1, sizeof(*w));
	for (unsigned i = 0; w && i < rs->n_tasks; i++)
		for (unsigned k = 0; k < set->n_tasks; k++)
			if (strcmp(set->tasks[k].name, rs->tasks[i]) == 0)
				w[i] = set->tasks[k].wcet_ns;
	return w;
}

void rtf_why_interference(const struct rtf_why *w, int64_t *foreign_ns, int64_t *kernel_ns)
{
	struct rtf_why_outside o;
	rtf_why_outside(w, &o);
	*foreign_ns = o.foreign_ns;
	*kernel_ns = o.kernel_ns;
}
