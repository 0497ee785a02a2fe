/* sim.c - the discrete-event simulator (see rtf_sim.h for the model).
 *
 * State: every task has at most one active job (its oldest unfinished release; later
 * releases wait as a backlog count, since a task is one thread). Three kinds of
 * binary heap, all sized at start:
 *   rel     the release calendar: one entry per release group (the tasks that share
 *           offset and period, so release at the same instants), by (next arrival,
 *           group); a group's tasks release in task order, and tasks of several
 *           groups due at one instant release in task order too, as one heap of
 *           tasks would give them
 *   local   per CPU slot, ready jobs pinned to that CPU, by (key, sec, task index)
 *   global  ready jobs that may run on any CPU of the set, same order
 * Running jobs sit in their CPU slot, not in a heap. An event instant processes, in
 * order: completions, releases, the dynamic-key refresh, the dispatch decision.
 * The next instant is the earliest of: next arrival, earliest completion, (dynamic
 * keys) earliest key crossing, (stop at first miss) earliest active deadline.
 *
 *   idle --release--> ready --dispatch--> running --completion--> idle | ready (backlog)
 *                       ^                    |
 *                       +----preemption------+
 */
#include "rtf_sim.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_core.h"
#include "rtf_wide.h" /* 64x64 -> 128-bit products */

#define INF INT64_MAX

/* The key of a job promoted at zero laxity: below every key a plugin gives (ranks and
 * absolute deadlines are >= 0) and the same for all promoted jobs, so none displaces
 * another (equal keys never preempt); their sec is the deadline, so a free CPU goes
 * to the earliest deadline among them. */
#define ZL_KEY (INT64_MIN / 2)


enum { ST_IDLE = 0, ST_READY = 1, ST_RUN = 2 };

struct stask {
	/* hot: heap comparisons */
	int64_t key, sec;
	/* parameters */
	int64_t T, D, off, C, bcet;
	int64_t key0;           /* RTF_SCHED_KEY_PER_TASK: the task's key, from setup */
	int aff;                /* slot index, or -1 for global */
	int state;
	int slot;               /* running slot, else last slot; -1 never ran */
	int skip;               /* on_overrun: skip */
	int zl;                 /* zero laxity reached (RTF_SCHED_ZERO_LAXITY) */
	int64_t next_k;         /* index of the next release */
	int64_t pending;        /* released, not yet active */
	int64_t start_ns;       /* first dispatch of the active job; -1 not yet */
	int64_t disp_ns;        /* last dispatch */
	uint64_t rng;
	const int64_t *samp;
	size_t n_samp;
	int rec_task;           /* task index in the recset */
	size_t rec_at, rec_end; /* by_task: next record slot of this task, end of its room */
	struct rtf_sim_job job; /* the active job, as plugins see it */
};

/* Heap entries carry their keys, so comparisons never touch the task array. */
struct hent {
	int64_t key, sec;       /* rel heap: key = arrival, sec = 0 */
	uint32_t idx;           /* task index */
	uint32_t pad;
};

struct heap {
	struct hent *a;
	unsigned n;
};

/* A release group: tasks with the same offset and period. Every member releases at
 * off + k T for k = 0, 1, ... while that is before the duration, all at once. */
struct rgroup {
	int64_t off, T;
	int64_t next_k;         /* index of the members' next release */
	uint32_t first, n;      /* members: grp_task[first .. first + n), ascending */
};

struct slot {
	int cpu;                /* CPU id */
	int global_ok;          /* part of set->cpus: global tasks may run here */
	int run;                /* task index, or -1 idle */
	int prev;               /* what ran before the current decision */
	int64_t finish;         /* completion time of the running job */
	struct heap local;
};

struct rtf_sim {
	struct stask *tk;
	unsigned cap_tasks;
	struct slot *sl;
	unsigned cap_slots;
	struct hent *heap_mem;  /* (cap_slots + 2) * cap_tasks */
	size_t cap_heap;
	int64_t **samples;      /* per task, trace model */
	size_t *n_samples;
	unsigned cap_samples;
	struct rtf_sim_task_stats *st;
	/* release calendar, cap_cal tasks: groups, members, scratch for one instant */
	struct rgroup *grp;
	uint32_t *grp_task;
	uint32_t *due;          /* groups due at the current instant */
	uint64_t *due_bits;     /* tasks due at the current instant, one bit each; all 0
	                         * between instants */
	unsigned cap_cal, n_grp;
	/* current run */
	unsigned n, m;
	struct heap rel, glob;
	const struct rtf_sched_ops *ops;
	int dynamic;
	int key_per_task;       /* RTF_SCHED_KEY_PER_TASK: stask.key0 is every job's key */
	int zl;                 /* RTF_SCHED_ZERO_LAXITY: the EDZL promotion */
	enum rtf_etm_kind etm;
	struct rtf_recset *rs;
	struct rtf_sim_result *res;
	int64_t dur;            /* releases happen before this time */
	int rec_err;            /* records could not grow */
	int by_task;            /* records go to their task's room (records_by_task) */
	struct rtf_jobrec *jrec; /* by_task and compact: that room is rs->jrec */
};

/* ---- heaps ------------------------------------------------------------------ */

static inline int hent_less(const struct hent *x, const struct hent *y)
{
	if (x->key != y->key)
		return x->key < y->key;
	if (x->sec != y->sec)
		return x->sec < y->sec;
	return x->idx < y->idx;
}

/* The sifts take the entry being placed as a value, not from the array: an entry
 * just stored field by field and read back whole at once cannot be forwarded from
 * the store buffer, and that stall was the most expensive instruction of a release
 * and of a completion. */
static inline __attribute__((always_inline)) void heap_sift_up(struct heap *h, unsigned i,
							       struct hent v)
{
	while (i) {
		unsigned p = (i - 1) / 2;
		if (!hent_less(&v, &h->a[p]))
			break;
		h->a[i] = h->a[p];
		i = p;
	}
	h->a[i] = v;
}

static inline __attribute__((always_inline)) void heap_sift_down(struct heap *h, unsigned i,
								 struct hent v)
{
	for (;;) {
		unsigned c = 2 * i + 1;
		if (c >= h->n)
			break;
		if (c + 1 < h->n && hent_less(&h->a[c + 1], &h->a[c]))
			c++;
		if (!hent_less(&h->a[c], &v))
			break;
		h->a[i] = h->a[c];
		i = c;
	}
	h->a[i] = v;
}

static inline void heap_push(struct heap *h, int64_t key, int64_t sec, uint32_t idx)
{
	heap_sift_up(h, h->n++, (struct hent){ .key = key, .sec = sec, .idx = idx });
}

static inline void heap_pop(struct heap *h)
{
	if (--h->n)
		heap_sift_down(h, 0, h->a[h->n]);
}

/* The least entry's key becomes key (a larger one): it moves down to its place. */
static inline void heap_rekey_top(struct heap *h, int64_t key)
{
	struct hent v = h->a[0];
	v.key = key;
	heap_sift_down(h, 0, v);
}

static void heap_heapify(struct heap *h)
{
	for (unsigned i = h->n / 2; i-- > 0;)
		heap_sift_down(h, i, h->a[i]);
}

/* Total order of jobs: (key, sec, index), as in the heaps. */
static inline int job_less(const struct stask *tk, uint32_t x, uint32_t y)
{
	const struct stask *a = &tk[x], *b = &tk[y];
	if (a->key != b->key)
		return a->key < b->key;
	if (a->sec != b->sec)
		return a->sec < b->sec;
	return x < y;
}

/* ---- setup ------------------------------------------------------------------ */

struct rtf_sim *rtf_sim_create(void)
{
	return calloc(1, sizeof(struct rtf_sim));
}

static void free_samples(struct rtf_sim *s)
{
	for (unsigned i = 0; i < s->cap_samples; i++)
		free(s->samples[i]);
	free(s->samples);
	free(s->n_samples);
	s->samples = NULL;
	s->n_samples = NULL;
	s->cap_samples = 0;
}

void rtf_sim_destroy(struct rtf_sim *sim)
{
	if (!sim)
		return;
	free(sim->tk);
	free(sim->sl);
	free(sim->heap_mem);
	free(sim->st);
	free(sim->grp);
	free(sim->grp_task);
	free(sim->due);
	free(sim->due_bits);
	free_samples(sim);
	free(sim);
}

static int grow(struct rtf_sim *s, unsigned n, unsigned m)
{
	if (n > s->cap_tasks) {
		void *a = realloc(s->tk, n * sizeof(*s->tk));
		void *b = a ? realloc(s->st, n * sizeof(*s->st)) : NULL;
		if (a)
			s->tk = a;
		if (b)
			s->st = b;
		if (!a || !b)
			return -ENOMEM;
		s->cap_tasks = n;
	}
	if (m > s->cap_slots) {
		void *a = realloc(s->sl, m * sizeof(*s->sl));
		if (!a)
			return -ENOMEM;
		s->sl = a;
		s->cap_slots = m;
	}
	if (n > s->cap_cal) {
		free(s->grp);
		free(s->grp_task);
		free(s->due);
		free(s->due_bits);
		s->grp = malloc(n * sizeof(*s->grp));
		s->grp_task = malloc(n * sizeof(*s->grp_task));
		s->due = malloc(n * sizeof(*s->due));
		s->due_bits = calloc(n / 64 + 1, sizeof(*s->due_bits));
		if (!s->grp || !s->grp_task || !s->due || !s->due_bits) {
			s->cap_cal = 0;
			return -ENOMEM;
		}
		s->cap_cal = n;
	}
	size_t need = ((size_t)m + 2) * n;
	if (need > s->cap_heap) {
		void *a = realloc(s->heap_mem, need * sizeof(*s->heap_mem));
		if (!a)
			return -ENOMEM;
		s->heap_mem = a;
		s->cap_heap = need;
	}
	return 0;
}

int rtf_etm_parse(const char *spec, enum rtf_etm_kind *kind, const char **trace_path,
		  struct rtf_diag *diag)
{
	*trace_path = NULL;
	if (!spec || strcmp(spec, "wcet") == 0) {
		*kind = RTF_ETM_WCET;
		return 0;
	}
	if (strcmp(spec, "uniform") == 0) {
		*kind = RTF_ETM_UNIFORM;
		return 0;
	}
	if (strncmp(spec, "trace:", 6) == 0 && spec[6]) {
		*kind = RTF_ETM_TRACE;
		*trace_path = spec + 6;
		return 0;
	}
	return rtf_diag_set(diag, -EINVAL, NULL, 0,
			    "--etm: unknown execution-time model '%s' (wcet, uniform, trace:RUN)",
			    spec);
}

const char *rtf_etm_name(enum rtf_etm_kind kind)
{
	switch (kind) {
	case RTF_ETM_UNIFORM: return "uniform";
	case RTF_ETM_TRACE: return "trace";
	default: return "wcet";
	}
}

static uint64_t fnv1a(const char *s)
{
	uint64_t h = UINT64_C(0xcbf29ce484222325);
	for (; s && *s; s++)
		h = (h ^ (unsigned char)*s) * UINT64_C(0x100000001b3);
	return h;
}

static int load_samples(struct rtf_sim *s, const struct rtf_taskset *set,
			const struct rtf_recset *tr, struct rtf_diag *diag)
{
	free_samples(s);
	s->samples = calloc(set->n_tasks, sizeof(*s->samples));
	s->n_samples = calloc(set->n_tasks, sizeof(*s->n_samples));
	if (!s->samples || !s->n_samples)
		return -ENOMEM;
	s->cap_samples = set->n_tasks;
	for (unsigned i = 0; i < set->n_tasks; i++) {
		int ti = -1;
		for (unsigned k = 0; k < tr->n_tasks; k++)
			if (strcmp(tr->tasks[k], set->tasks[i].name) == 0)
				ti = (int)k;
		size_t cnt = 0;
		for (size_t r = 0; ti >= 0 && r < tr->n; r++)
			cnt += tr->rec[r].task == (uint32_t)ti;
		if (!cnt)
			return rtf_diag_set(diag, -EINVAL, set->path, set->tasks[i].line,
					    "task '%s': the trace given to --etm trace: has no "
					    "records of this task",
					    set->tasks[i].name);
		if (!(s->samples[i] = malloc(cnt * sizeof(int64_t))))
			return -ENOMEM;
		for (size_t r = 0; r < tr->n; r++)
			if (tr->rec[r].task == (uint32_t)ti)
				s->samples[i][s->n_samples[i]++] = tr->rec[r].exec_ns;
	}
	return 0;
}

/* Execution time of the next job of task i. */
static inline int64_t draw_exec(struct rtf_sim *s, struct stask *t)
{
	switch (s->etm) {
	case RTF_ETM_UNIFORM: {
		uint64_t span = (uint64_t)(t->C - t->bcet) + 1;
		uint64_t x = rtf_splitmix64(&t->rng);
		return t->bcet + (int64_t)rtf__mulhi64(x, span);
	}
	case RTF_ETM_TRACE: {
		uint64_t x = rtf_splitmix64(&t->rng);
		return t->samp[rtf__mulhi64(x, t->n_samp)];
	}
	default:
		return t->C;
	}
}

/* ---- job life cycle --------------------------------------------------------- */

static inline struct heap *heap_of(struct rtf_sim *s, const struct stask *t)
{
	return t->aff >= 0 ? &s->sl[t->aff].local : &s->glob;
}

static void activate(struct rtf_sim *s, uint32_t i, int64_t k, int64_t now)
{
	struct stask *t = &s->tk[i];
	int64_t arr = t->off + k * t->T;
	t->job.k = k;
	t->job.release_ns = arr;
	t->job.deadline_ns = arr + t->D;
	t->job.exec_ns = draw_exec(s, t);
	t->job.remaining_ns = t->job.exec_ns;
	t->job.cpu = -1;
	t->start_ns = -1;
	t->slot = -1;
	rtf_sched_on_release(s->ops, &t->job, now);
	t->key = s->key_per_task ? t->key0 : rtf_sched_sim_key(s->ops, &t->job, now);
	t->sec = s->dynamic ? t->job.deadline_ns : arr;
	t->zl = 0;
	if (s->zl && t->job.deadline_ns - now - t->job.remaining_ns <= 0) {
		t->zl = 1;
		t->key = ZL_KEY;
		t->sec = t->job.deadline_ns;
	}
	t->state = ST_READY;
	heap_push(heap_of(s, t), t->key, t->sec, i);
}

/* A value did not fit a compact record (rtf_jobrec_pack): the records kept so far
 * become full records in the same rooms, and so does every later one. */
static int widen_records(struct rtf_sim *s)
{
	const size_t total = s->n ? s->tk[s->n - 1].rec_end : 0;
	if (rtf_recset_reserve(s->rs, total) < 0)
		return -ENOMEM;
	size_t room = 0; /* task i's room starts where task i - 1's ends */
	for (unsigned i = 0; i < s->n; i++) {
		for (size_t r = room; r < s->tk[i].rec_at; r++) {
			struct rtf_jobhead h;
			rtf_jobrec_unpack(&s->jrec[r], s->rs->jtask, &h);
			s->rs->rec[r] = (struct rtf_record){ 0 };
			memcpy(&s->rs->rec[r], &h, sizeof(h));
		}
		room = s->tk[i].rec_end;
	}
	free(s->jrec);
	free(s->rs->jtask);
	s->jrec = s->rs->jrec = NULL;
	s->rs->jtask = NULL;
	return 0;
}

static void complete(struct rtf_sim *s, unsigned c, int64_t now)
{
	struct slot *sl = &s->sl[c];
	uint32_t i = (uint32_t)sl->run;
	struct stask *t = &s->tk[i];
	struct rtf_sim_task_stats *st = &s->st[i];
	t->job.remaining_ns = 0;
	sl->run = -1;
	t->state = ST_IDLE;
	st->jobs++;
	s->res->jobs++;
	int64_t resp = now - t->job.release_ns;
	if (resp > st->max_response_ns)
		st->max_response_ns = resp;
	if (now > t->job.deadline_ns) {
		st->misses++;
		s->res->misses++;
		if (s->res->first_miss_ns < 0)
			s->res->first_miss_ns = t->job.deadline_ns;
	}
	if (s->jrec && t->rec_at < t->rec_end &&
	    rtf_jobrec_pack(&s->jrec[t->rec_at], (uint32_t)t->rec_task, sl->cpu, t->job.k,
			    t->job.release_ns, t->start_ns, now, t->job.exec_ns)) {
		t->rec_at++; /* compact, by task (below) */
	} else if (s->rs && (!s->jrec || t->rec_at >= t->rec_end || widen_records(s) == 0)) {
		/* its head is a struct rtf_jobhead (rtf_record.h), the rest unmeasured */
		const struct rtf_record r = {
			.task = (uint32_t)t->rec_task,
			.cpu = sl->cpu,
			.job = t->job.k,
			.arrival_ns = t->job.release_ns,
			.start_ns = t->start_ns,
			.end_ns = now,
			.exec_ns = t->job.exec_ns,
			.deadline_ns = t->job.deadline_ns,
		};
		/* room for every release up to the horizon was reserved; only a run that
		 * stops early (stop_at_idle, a miss) reserves less and grows by doubling.
		 * By task, each task has room for exactly its releases, and a completed
		 * job is one of them. */
		if (s->by_task) {
			if (t->rec_at < t->rec_end)
				s->rs->rec[t->rec_at++] = r;
			else
				s->rec_err = -EOVERFLOW;
		} else if (s->rs->n == s->rs->cap && rtf_recset_reserve(s->rs, s->rs->cap + 1) < 0) {
			s->rec_err = -ENOMEM;
		} else {
			s->rs->rec[s->rs->n++] = r;
		}
	} else if (s->rs) {
		s->rec_err = -ENOMEM; /* widening failed */
	}
	rtf_sched_on_complete(s->ops, &t->job, now);
	/* The next pending job, as the runtime's release loop decides (run_thread.c):
	 * with on_overrun: skip a job whose whole period has elapsed is dropped; after
	 * the end of releases, a job whose deadline has passed is dropped; both count as
	 * skipped (the second also as dropped). */
	for (int64_t k = t->job.k + 1; t->pending > 0; k++) {
		int64_t arr = t->off + k * t->T;
		int after_end = now >= s->dur;
		t->pending--;
		if ((t->skip && arr + t->T <= now) || (after_end && arr + t->D <= now)) {
			st->skipped++;
			s->res->skipped++;
			if (after_end) {
				st->dropped++;
				s->res->dropped++;
			}
			continue;
		}
		activate(s, i, k, now);
		break;
	}
}

static void release(struct rtf_sim *s, uint32_t i, int64_t now)
{
	struct stask *t = &s->tk[i];
	if (t->state == ST_IDLE && t->pending == 0)
		activate(s, i, t->next_k, now);
	else
		t->pending++;
	t->next_k++;
}

/* Release every task due at now, in task order, and move each due group to its next
 * arrival (off the calendar after its last one before the duration). */
static void release_due(struct rtf_sim *s, int64_t now)
{
	unsigned nd = 0;
	while (s->rel.n && s->rel.a[0].key == now) {
		uint32_t gi = s->rel.a[0].idx;
		struct rgroup *g = &s->grp[gi];
		s->due[nd++] = gi;
		g->next_k++;
		int64_t next = g->off + g->next_k * g->T;
		if (next >= s->dur) {
			heap_pop(&s->rel);
		} else {
			heap_rekey_top(&s->rel, next);
		}
	}
	if (nd == 1) { /* one group: its members are in task order already */
		const struct rgroup *g = &s->grp[s->due[0]];
		for (uint32_t k = 0; k < g->n; k++)
			release(s, s->grp_task[g->first + k], now);
		return;
	}
	/* several groups: merge their members into task order through a bitmap */
	unsigned lo = UINT_MAX, hi = 0;
	for (unsigned d = 0; d < nd; d++) {
		const struct rgroup *g = &s->grp[s->due[d]];
		const uint32_t *mem = &s->grp_task[g->first];
		for (uint32_t k = 0; k < g->n; k++)
			s->due_bits[mem[k] / 64] |= (uint64_t)1 << (mem[k] % 64);
		if (mem[0] / 64 < lo)
			lo = mem[0] / 64;
		if (mem[g->n - 1] / 64 > hi)
			hi = mem[g->n - 1] / 64;
	}
	for (unsigned w = lo; w <= hi; w++) {
		uint64_t b = s->due_bits[w];
		s->due_bits[w] = 0;
		for (; b; b &= b - 1)
			release(s, w * 64 + (uint32_t)__builtin_ctzll(b), now);
	}
}

static inline void run_on(struct rtf_sim *s, unsigned c, uint32_t i, int64_t now)
{
	struct stask *t = &s->tk[i];
	struct slot *sl = &s->sl[c];
	if (t->start_ns < 0)
		t->start_ns = now;
	if (t->job.cpu >= 0 && t->job.cpu != sl->cpu) {
		s->st[i].migrations++;
		s->res->migrations++;
	}
	t->job.cpu = sl->cpu;
	t->slot = (int)c;
	t->state = ST_RUN;
	t->disp_ns = now;
	sl->run = (int)i;
	sl->finish = now + t->job.remaining_ns;
}

static inline void take_off(struct rtf_sim *s, unsigned c, int64_t now)
{
	struct slot *sl = &s->sl[c];
	uint32_t i = (uint32_t)sl->run;
	struct stask *t = &s->tk[i];
	t->job.remaining_ns -= now - t->disp_ns;
	t->state = ST_READY;
	sl->run = -1;
	heap_push(heap_of(s, t), t->key, t->sec, i);
}

/* Does waiting job x beat running job y? Equal keys never preempt; dynamic keys
 * break ties by the earlier deadline (sec). */
static inline int beats(const struct rtf_sim *s, uint32_t x, uint32_t y)
{
	const struct stask *a = &s->tk[x], *b = &s->tk[y];
	if (a->key != b->key)
		return a->key < b->key;
	return s->dynamic && a->sec < b->sec;
}

static void decide(struct rtf_sim *s, int64_t now)
{
	const unsigned m = s->m;
	for (unsigned c = 0; c < m; c++)
		s->sl[c].prev = s->sl[c].run;
	for (int changed = 1; changed;) {
		changed = 0;
		for (unsigned c = 0; c < m; c++) {
			struct slot *sl = &s->sl[c];
			if (!sl->local.n)
				continue;
			/* the heap entry carries the job's key and sec */
			const struct hent *top = &sl->local.a[0];
			const uint32_t i = top->idx;
			if (sl->run >= 0) {
				const struct stask *r = &s->tk[sl->run];
				if (top->key != r->key ? top->key > r->key
						       : !(s->dynamic && top->sec < r->sec))
					continue; /* !beats(s, i, sl->run) */
				take_off(s, c, now); /* pushes a job above top: a[0] stays */
			}
			heap_pop(&sl->local);
			run_on(s, c, i, now);
			changed = 1;
		}
		/* Without global jobs one pass is final: what a slot now runs was its heap's
		 * least job, so neither the rest nor the job it displaced beats it. */
		if (!s->glob.n)
			break;
		uint32_t g = s->glob.a[0].idx;
		int best = -1, last = s->tk[g].slot;
		if (last >= 0 && s->sl[last].global_ok && s->sl[last].run < 0)
			best = last;
		for (unsigned c = 0; c < m && best < 0; c++)
			if (s->sl[c].global_ok && s->sl[c].run < 0)
				best = (int)c;
		if (best < 0) { /* no idle CPU: the worst running job it may displace */
			for (unsigned c = 0; c < m; c++) {
				if (!s->sl[c].global_ok)
					continue;
				if (best < 0 || job_less(s->tk, (uint32_t)s->sl[best].run,
							 (uint32_t)s->sl[c].run))
					best = (int)c;
			}
			if (best < 0 || !beats(s, g, (uint32_t)s->sl[best].run))
				continue;
			take_off(s, (unsigned)best, now);
		}
		heap_pop(&s->glob);
		run_on(s, (unsigned)best, g, now);
		changed = 1;
	}
	for (unsigned c = 0; c < m; c++) {
		int p = s->sl[c].prev;
		if (p >= 0 && s->tk[p].state == ST_READY) {
			s->st[p].preemptions++;
			s->res->preemptions++;
		}
	}
}

/* Dynamic keys: bring running jobs' remaining time to now, re-evaluate every key. */
static void refresh_keys(struct rtf_sim *s, int64_t now)
{
	for (unsigned c = 0; c < s->m; c++) {
		int r = s->sl[c].run;
		if (r < 0)
			continue;
		struct stask *t = &s->tk[r];
		t->job.remaining_ns -= now - t->disp_ns;
		t->disp_ns = now;
	}
	for (unsigned i = 0; i < s->n; i++)
		if (s->tk[i].state != ST_IDLE)
			s->tk[i].key = s->tk[i].zl ? ZL_KEY
						   : rtf_sched_sim_key(s->ops, &s->tk[i].job, now);
	for (unsigned c = 0; c <= s->m; c++) {
		struct heap *h = c < s->m ? &s->sl[c].local : &s->glob;
		for (unsigned k = 0; k < h->n; k++)
			h->a[k].key = s->tk[h->a[k].idx].key;
		heap_heapify(h);
	}
}

/* ---- zero laxity (RTF_SCHED_ZERO_LAXITY, EDZL) ------------------------------ *
 * A running job's laxity d - now - remaining stays constant and a waiting job's falls
 * by 1 per ns, so a job is promoted at activation or while it waits, at the instant
 * d - remaining, and stays promoted until it completes. The promoted key (ZL_KEY)
 * beats every other key, so the promoted job takes an idle CPU or displaces the
 * running job with the largest key, as any better job does (decide); promoted jobs
 * never displace each other (one of them misses either way). */

/* Promote the waiting jobs whose laxity has reached zero; re-sort the heaps. */
static void promote_zero_laxity(struct rtf_sim *s, int64_t now)
{
	int changed = 0;
	for (unsigned i = 0; i < s->n; i++) {
		struct stask *t = &s->tk[i];
		if (t->state != ST_READY || t->zl ||
		    t->job.deadline_ns - now - t->job.remaining_ns > 0)
			continue;
		t->zl = 1;
		t->key = ZL_KEY;
		t->sec = t->job.deadline_ns;
		changed = 1;
	}
	if (!changed)
		return;
	for (unsigned c = 0; c <= s->m; c++) {
		struct heap *h = c < s->m ? &s->sl[c].local : &s->glob;
		for (unsigned k = 0; k < h->n; k++) {
			h->a[k].key = s->tk[h->a[k].idx].key;
			h->a[k].sec = s->tk[h->a[k].idx].sec;
		}
		heap_heapify(h);
	}
}

/* The earliest instant a waiting job reaches zero laxity; INF when none will. */
static int64_t next_zero_laxity(const struct rtf_sim *s)
{
	int64_t best = INF;
	for (unsigned i = 0; i < s->n; i++) {
		const struct stask *t = &s->tk[i];
		if (t->state == ST_READY && !t->zl &&
		    t->job.deadline_ns - t->job.remaining_ns < best)
			best = t->job.deadline_ns - t->job.remaining_ns;
	}
	return best;
}

/* Earliest time a waiting job's key (falling 1/ns) reaches a running job's key
 * on a CPU it may use, counting only crossings in favour of an earlier deadline. */
static int64_t next_crossing(const struct rtf_sim *s, int64_t now)
{
	int64_t best = INF;
	for (unsigned c = 0; c < s->m; c++) {
		const struct slot *sl = &s->sl[c];
		if (sl->run < 0)
			continue;
		const struct stask *r = &s->tk[sl->run];
		for (int h = 0; h < 2; h++) {
			const struct heap *hp = h ? &s->glob : &sl->local;
			if (h && !sl->global_ok)
				continue;
			for (unsigned k = 0; k < hp->n; k++) {
				const struct stask *w = &s->tk[hp->a[k].idx];
				if (w->sec < r->sec && w->key > r->key && now + (w->key - r->key) < best)
					best = now + (w->key - r->key);
			}
		}
	}
	return best;
}

/* ---- the run ---------------------------------------------------------------- */

static int slot_of_cpu(const struct rtf_sim *s, int cpu)
{
	for (unsigned c = 0; c < s->m; c++)
		if (s->sl[c].cpu == cpu)
			return (int)c;
	return -1;
}

static int cmp_release(const void *a, const void *b, void *arg)
{
	const struct stask *tk = arg;
	uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
	if (tk[x].off != tk[y].off)
		return tk[x].off < tk[y].off ? -1 : 1;
	if (tk[x].T != tk[y].T)
		return tk[x].T < tk[y].T ? -1 : 1;
	return (x > y) - (x < y);
}

/* The release calendar: the tasks that release before dur, grouped by (offset,
 * period), each group's members ascending, every group on the rel heap at its first
 * arrival. */
static void build_calendar(struct rtf_sim *s, int64_t dur)
{
	unsigned n = 0;
	for (uint32_t i = 0; i < s->n; i++)
		if (s->tk[i].off < dur)
			s->grp_task[n++] = i;
	qsort_r(s->grp_task, n, sizeof(*s->grp_task), cmp_release, s->tk);
	s->n_grp = 0;
	for (unsigned k = 0; k < n; k++) {
		const struct stask *t = &s->tk[s->grp_task[k]];
		struct rgroup *g = s->n_grp ? &s->grp[s->n_grp - 1] : NULL;
		if (g && g->off == t->off && g->T == t->T) {
			g->n++;
			continue;
		}
		s->grp[s->n_grp] = (struct rgroup){ .off = t->off, .T = t->T, .first = k, .n = 1 };
		heap_push(&s->rel, t->off, 0, s->n_grp);
		s->n_grp++;
	}
}

static int setup(struct rtf_sim *s, const struct rtf_taskset *set, const struct rtf_sched_ops *ops,
		 const struct rtf_sim_opts *o, int64_t dur, struct rtf_diag *diag)
{
	const unsigned n = set->n_tasks;
	unsigned m_max = (set->n_cpus ? set->n_cpus : 1) + n;
	int rc = grow(s, n ? n : 1, m_max);
	if (rc < 0)
		return rc;
	s->n = n;
	s->ops = ops;
	s->dynamic = (ops->flags & RTF_SCHED_KEY_DYNAMIC) != 0;
	s->key_per_task = !s->dynamic && RTF_SCHED_FLAG(ops, RTF_SCHED_KEY_PER_TASK, 5u);
	s->zl = RTF_SCHED_FLAG(ops, RTF_SCHED_ZERO_LAXITY, 3u);
	s->etm = o->etm;
	/* CPU slots: the set's cpus (global tasks may use them), then CPUs that only
	 * pinned tasks name. */
	s->m = 0;
	if (set->n_cpus == 0)
		s->sl[s->m++] = (struct slot){ .cpu = 0, .global_ok = 1 };
	for (unsigned c = 0; c < set->n_cpus; c++)
		if (slot_of_cpu(s, set->cpus[c]) < 0)
			s->sl[s->m++] = (struct slot){ .cpu = set->cpus[c], .global_ok = 1 };
	for (unsigned i = 0; i < n; i++)
		if (set->tasks[i].as.cpu >= 0 && slot_of_cpu(s, set->tasks[i].as.cpu) < 0)
			s->sl[s->m++] = (struct slot){ .cpu = set->tasks[i].as.cpu, .global_ok = 0 };
	unsigned n_global_ok = 0;
	int only_global = -1;
	struct hent *mem = s->heap_mem;
	for (unsigned c = 0; c < s->m; c++) {
		s->sl[c].run = -1;
		s->sl[c].prev = -1;
		s->sl[c].local = (struct heap){ mem, 0 };
		mem += n;
		if (s->sl[c].global_ok) {
			n_global_ok++;
			only_global = (int)c;
		}
	}
	s->glob = (struct heap){ mem, 0 };
	mem += n;
	s->rel = (struct heap){ mem, 0 };
	if (o->etm == RTF_ETM_TRACE) {
		if (!o->trace)
			return rtf_diag_set(diag, -EINVAL, NULL, 0, "--etm trace: no trace given");
		if ((rc = load_samples(s, set, o->trace, diag)) < 0)
			return rc;
	}
	for (unsigned i = 0; i < n; i++) {
		const struct rtf_task *rt = &set->tasks[i];
		struct stask *t = &s->tk[i];
		memset(t, 0, sizeof(*t));
		if (rt->period_ns <= 0 || rt->deadline_ns <= 0)
			return rtf_diag_set(diag, -EINVAL, set->path, rt->line,
					    "task '%s': period and deadline must be positive", rt->name);
		if (o->etm != RTF_ETM_TRACE && rt->wcet_ns <= 0)
			return rtf_diag_set(diag, -EINVAL, set->path, rt->line,
					    "task '%s': wcet is required to simulate with --etm %s "
					    "(or replay measured times with --etm trace:RUN)",
					    rt->name, rtf_etm_name(o->etm));
		if (o->etm == RTF_ETM_UNIFORM && (rt->bcet_ns <= 0 || rt->bcet_ns > rt->wcet_ns))
			return rtf_diag_set(diag, -EINVAL, set->path, rt->line,
					    "task '%s': --etm uniform needs bcet with 0 < bcet <= wcet",
					    rt->name);
		t->T = rt->period_ns;
		t->D = rt->deadline_ns;
		t->off = rt->offset_ns;
		t->C = rt->wcet_ns;
		t->bcet = rt->bcet_ns;
		t->skip = rt->on_overrun == RTF_OVERRUN_SKIP;
		t->aff = rt->as.cpu >= 0 ? slot_of_cpu(s, rt->as.cpu)
					 : (n_global_ok == 1 ? only_global : -1);
		t->slot = -1;
		t->start_ns = -1;
		t->rng = o->seed ^ fnv1a(rt->name);
		(void)rtf_splitmix64(&t->rng);
		if (o->etm == RTF_ETM_TRACE) {
			t->samp = s->samples[i];
			t->n_samp = s->n_samples[i];
		}
		t->job.task = rt;
		t->job.task_index = i;
		t->job.cpu = -1;
		if (s->key_per_task) /* a job of the task, as at its first release */
			t->key0 = rtf_sched_sim_key(ops, &t->job, 0);
		s->st[i] = (struct rtf_sim_task_stats){ .max_response_ns = -1 };
	}
	build_calendar(s, dur);
	return 0;
}

static int reserve_records(struct rtf_sim *s, const struct rtf_taskset *set, int64_t dur,
			   const struct rtf_sim_opts *o)
{
	if (o->horizon_ns > 0 && o->horizon_ns < dur)
		dur = o->horizon_ns + 1;
	size_t total = 0;
	s->by_task = o->records_by_task && !o->stop_at_idle && !o->stop_at_first_miss;
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		int rc = rtf_recset_task(s->rs, t->name);
		if (rc < 0)
			return rc;
		s->tk[i].rec_task = rc;
		s->tk[i].rec_at = total;
		if (t->offset_ns < dur)
			total += (size_t)((dur - t->offset_ns - 1) / t->period_ns + 1);
		s->tk[i].rec_end = total;
	}
	if ((o->stop_at_idle || o->stop_at_first_miss) && total > 4096)
		total = 4096; /* it usually stops long before; grows if not */
	bool own_index = true; /* record task i is the set's task i (fresh rs) */
	for (unsigned i = 0; i < set->n_tasks; i++)
		own_index &= s->tk[i].rec_task == (int)i;
	if (s->by_task && o->compact && own_index && set->n_tasks <= UINT16_MAX + 1u) {
		s->rs->jtask = malloc((set->n_tasks ? set->n_tasks : 1) * sizeof(*s->rs->jtask));
		if (!s->rs->jtask || !(s->jrec = malloc((total ? total : 1) * sizeof(*s->jrec)))) {
			free(s->rs->jtask);
			s->rs->jtask = NULL;
			return -ENOMEM;
		}
		for (unsigned i = 0; i < set->n_tasks; i++) /* activate(): l = off + k T, d = l + D */
			s->rs->jtask[i] = (struct rtf_jobrec_task){ .off_ns = s->tk[i].off,
								    .period_ns = s->tk[i].T,
								    .rel_deadline_ns = s->tk[i].D };
		rtf__advise_huge(s->jrec, total * sizeof(*s->jrec));
		s->rs->jrec = s->jrec;
		return 0;
	}
	return rtf_recset_reserve(s->rs, total);
}

/* by_task: close the gaps left by releases that never completed, in task order. */
static void compact_by_task(struct rtf_sim *s)
{
	size_t n = 0, at = 0;
	for (unsigned i = 0; i < s->n; i++) {
		const struct stask *t = &s->tk[i];
		size_t cnt = t->rec_at - at;
		if (cnt && n != at && s->jrec)
			memmove(&s->jrec[n], &s->jrec[at], cnt * sizeof(*s->jrec));
		else if (cnt && n != at)
			memmove(&s->rs->rec[n], &s->rs->rec[at], cnt * sizeof(*s->rs->rec));
		n += cnt;
		at = t->rec_end;
	}
	s->rs->n = n;
}

/* ---- repetition (rtf_sim.h) -------------------------------------------------- */

/* The hyperperiod when the schedule may repeat (see rtf_sim.h), else 0; so large a
 * one that two do not fit in the duration counts as none. */
static int64_t repeat_hyperperiod(const struct rtf_sim *s, const struct rtf_sim_opts *o,
				  int64_t dur)
{
	const struct rtf_sched_ops *ops = s->ops;
	if (o->no_repeat || o->stop_at_first_miss || o->stop_at_idle || o->horizon_ns > 0 ||
	    s->etm != RTF_ETM_WCET || !RTF_SCHED_FLAG(ops, RTF_SCHED_SIM_SHIFT_INVARIANT, 5u) ||
	    RTF_SCHED_HAS(ops, on_release, 1u) || RTF_SCHED_HAS(ops, on_complete, 1u) ||
	    s->n == 0)
		return 0;
	int64_t h = 1;
	for (unsigned i = 0; i < s->n; i++) {
		const struct stask *t = &s->tk[i];
		if (t->off < 0 || t->off >= t->T || dur / t->T >= (int64_t)UINT32_MAX)
			return 0; /* (compact records hold job indices below 2^32) */
		int64_t q = t->T / rtf__gcd64(h, t->T);
		if (h > dur / 2 / q)
			return 0;
		h *= q;
	}
	return h;
}

/* Every CPU idle and no job released or pending: the state of time 0. */
static int all_idle(const struct rtf_sim *s)
{
	for (unsigned i = 0; i < s->n; i++)
		if (s->tk[i].state != ST_IDLE || s->tk[i].pending)
			return 0;
	return 1;
}

/* Record r of a copy dk jobs and d ns later. */
static inline struct rtf_record shifted(const struct rtf_record *r, int64_t dk, int64_t d)
{
	struct rtf_record x = *r;
	x.job += dk;
	x.arrival_ns += d;
	x.start_ns += d;
	x.end_ns += d;
	x.deadline_ns += d;
	return x;
}

/* The schedule of [0, b) repeats: copy its records and counts, shifted, w - 1 times,
 * and move the calendar and the tasks' release indices to w b. */
static int repeat_schedule(struct rtf_sim *s, int64_t b, int64_t w)
{
	const uint64_t copies = (uint64_t)(w - 1);
	size_t room = 0;
	if (s->rs && !s->by_task && rtf_recset_reserve(s->rs, s->rs->n * (size_t)w) < 0)
		return -ENOMEM;
	const size_t n0 = s->rs ? s->rs->n : 0; /* completion order: [0, n0) is [0, b) */
	for (unsigned i = 0; i < s->n; i++) {
		struct stask *t = &s->tk[i];
		const int64_t per = b / t->T; /* releases of task i in each copy */
		if (s->rs && s->by_task) {
			const size_t cnt = t->rec_at - room;
			for (uint64_t c = 1; c <= copies; c++)
				for (size_t r = room; r < room + cnt; r++) {
					if (s->jrec) {
						struct rtf_jobrec x = s->jrec[r];
						x.job += (uint32_t)((int64_t)c * per);
						s->jrec[t->rec_at++] = x;
					} else {
						s->rs->rec[t->rec_at++] =
							shifted(&s->rs->rec[r], (int64_t)c * per,
								(int64_t)c * b);
					}
				}
			room = t->rec_end;
		}
		t->next_k += (int64_t)copies * per;
		struct rtf_sim_task_stats *st = &s->st[i];
		st->jobs *= (uint64_t)w;
		st->misses *= (uint64_t)w;
		st->skipped *= (uint64_t)w;
		st->preemptions *= (uint64_t)w;
		st->migrations *= (uint64_t)w;
	}
	/* completion order: a record names its task by its index in the recset, which
	 * need not be the set's (a recset with tasks of its own) */
	int64_t *per_rec = NULL;
	if (s->rs && !s->by_task && n0) {
		if (!(per_rec = calloc(s->rs->n_tasks ? s->rs->n_tasks : 1, sizeof(*per_rec))))
			return -ENOMEM;
		for (unsigned i = 0; i < s->n; i++)
			per_rec[s->tk[i].rec_task] = b / s->tk[i].T;
	}
	if (per_rec)
		for (uint64_t c = 1; c <= copies; c++)
			for (size_t r = 0; r < n0; r++) {
				const struct rtf_record *x = &s->rs->rec[r];
				s->rs->rec[s->rs->n++] =
					shifted(x, (int64_t)c * per_rec[x->task], (int64_t)c * b);
			}
	free(per_rec);
	struct rtf_sim_result *res = s->res;
	res->jobs *= (uint64_t)w;
	res->misses *= (uint64_t)w;
	res->skipped *= (uint64_t)w;
	res->preemptions *= (uint64_t)w;
	res->migrations *= (uint64_t)w;
	res->events *= (uint64_t)w;
	res->repeat_ns = b;
	res->repeat_copies = copies;
	/* the calendar: every group w - 1 copies on, off it if that is past the end */
	unsigned k = 0;
	for (unsigned e = 0; e < s->rel.n; e++) {
		struct hent h = s->rel.a[e];
		struct rgroup *g = &s->grp[h.idx];
		g->next_k += (int64_t)copies * (b / g->T);
		h.key = g->off + g->next_k * g->T;
		if (h.key < s->dur)
			s->rel.a[k++] = h;
	}
	s->rel.n = k;
	heap_heapify(&s->rel);
	return 0;
}

/* The first task that needs the body simulator, or -1. */
static int first_phased_task(const struct rtf_taskset *set)
{
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (t->arrival == RTF_ARRIVAL_SPORADIC)
			return (int)i;
		for (unsigned k = 0; k < t->n_body; k++)
			if (t->body[k].type != RTF_OP_COMPUTE && t->body[k].type != RTF_OP_STEP)
				return (int)i; /* a step is CPU time like compute */
	}
	return -1;
}

bool rtf_sim_needs_phases(const struct rtf_taskset *set)
{
	return first_phased_task(set) >= 0;
}

int rtf_sim_exec(struct rtf_sim *s, const struct rtf_taskset *set,
		 const struct rtf_sched_ops *ops, const struct rtf_sim_opts *o,
		 struct rtf_recset *rs, struct rtf_sim_result *res, struct rtf_diag *diag)
{
	memset(res, 0, sizeof(*res));
	res->first_miss_ns = -1;
	if (!RTF_SCHED_HAS(ops, sim_key, 1u))
		return rtf_diag_set(diag, RTF_E_NOTSUP, NULL, 0,
				    "scheduler '%s' cannot be simulated (it has no sim_key hook)",
				    ops->name);
	int64_t dur = o->duration_ns > 0 ? o->duration_ns : set->duration_ns;
	if (dur <= 0)
		return rtf_diag_set(diag, -EINVAL, set->path, 0,
				    "duration: the simulation needs a positive duration");
	const int ph = first_phased_task(set);
	if (ph >= 0 && (RTF_SCHED_FLAG(ops, RTF_SCHED_SIM_PFAIR, 3u) ||
			RTF_SCHED_FLAG(ops, RTF_SCHED_ZERO_LAXITY, 3u)))
		return rtf_diag_set(diag, RTF_E_NOTSUP, set->path, set->tasks[ph].line,
				    "tasks.%s: scheduler '%s' cannot simulate task bodies (locks, "
				    "suspension) or sporadic arrivals: the simulator of those has "
				    "no %s",
				    set->tasks[ph].name, ops->name,
				    RTF_SCHED_FLAG(ops, RTF_SCHED_SIM_PFAIR, 3u) ? "Pfair quanta"
										 : "zero-laxity rule");
	if (RTF_SCHED_FLAG(ops, RTF_SCHED_SIM_PFAIR, 3u)) { /* quantum-driven: sim_pfair.c */
		int rc = grow(s, set->n_tasks ? set->n_tasks : 1, 1);
		if (rc < 0)
			return rc;
		res->n_tasks = set->n_tasks;
		res->task = s->st;
		return rtf__sim_pfair_exec(set, o, dur, s->st, rs, res, diag);
	}
	if (ph >= 0) {
		int rc = grow(s, set->n_tasks ? set->n_tasks : 1, 1);
		if (rc < 0)
			return rc;
		res->n_tasks = set->n_tasks;
		res->task = s->st;
		if (rs)
			for (unsigned i = 0; i < set->n_tasks; i++)
				if (rtf_recset_task(rs, set->tasks[i].name) != (int)i)
					return -ENOMEM;
		return rtf__sim_phased_exec(set, ops, o, dur, s->st, rs, res, diag);
	}
	int rc = setup(s, set, ops, o, dur, diag);
	if (rc < 0)
		return rc;
	s->rs = rs;
	s->res = res;
	s->dur = dur;
	s->rec_err = 0;
	s->by_task = 0;
	s->jrec = NULL;
	if (rs && (rc = reserve_records(s, set, dur, o)) < 0)
		return rc;
	res->n_tasks = set->n_tasks;
	res->task = s->st;

	const int64_t horizon = o->horizon_ns > 0 ? o->horizon_ns : INF;
	/* fixed for the run: kept in locals, so the loop does not reload them after
	 * every store into the task and slot arrays */
	const bool stop_miss = o->stop_at_first_miss, stop_idle = o->stop_at_idle;
	const int dynamic = s->dynamic, zl = s->zl;
	const unsigned m = s->m, n = s->n;
	struct slot *const sl = s->sl;
	struct stask *const tk = s->tk;
	int64_t now = 0;
	int busy = 0;
	/* repetition (rtf_sim.h): the next multiple of the hyperperiod to look at */
	const int64_t hyper = repeat_hyperperiod(s, o, dur);
	int64_t look_at = hyper > 0 ? hyper : INF;
	for (;;) {
		/* the next event instant */
		int64_t t = s->rel.n ? s->rel.a[0].key : INF;
		for (unsigned c = 0; c < m; c++)
			if (sl[c].run >= 0 && sl[c].finish < t)
				t = sl[c].finish;
		if (dynamic) {
			int64_t x = next_crossing(s, now);
			if (x < t)
				t = x;
		}
		if (zl) {
			int64_t x = next_zero_laxity(s);
			if (x < t)
				t = x;
		}
		if (stop_miss) /* an unfinished job at its deadline has missed */
			for (unsigned i = 0; i < n; i++)
				if (tk[i].state != ST_IDLE && tk[i].job.deadline_ns < t)
					t = tk[i].job.deadline_ns;
		if (t >= look_at) { /* everything before the multiple look_at is done */
			const int64_t b = look_at, w = dur / b;
			look_at = INF;
			if (!all_idle(s))
				look_at = (t / hyper + 1) * hyper; /* the next one after t */
			else if (w >= 2 && (rc = repeat_schedule(s, b, w)) < 0)
				return rc;
			else if (w >= 2) {
				now += (w - 1) * b;
				continue; /* the calendar moved on */
			}
			if (look_at != INF && dur / look_at < 2)
				look_at = INF; /* no whole copy would fit any more */
		}
		if (t == INF)
			break;
		if (t > horizon) {
			now = horizon;
			res->truncated = 1;
			break;
		}
		now = t;
		res->events++;
		for (unsigned c = 0; c < m; c++)
			if (sl[c].run >= 0 && sl[c].finish == now)
				complete(s, c, now);
		release_due(s, now);
		if (stop_miss) {
			if (res->misses)
				break;
			int late = 0; /* completions at now are done, so these are unfinished */
			for (unsigned i = 0; i < n; i++)
				late |= tk[i].state != ST_IDLE && tk[i].job.deadline_ns <= now;
			if (late)
				break;
		}
		if (dynamic)
			refresh_keys(s, now);
		if (zl)
			promote_zero_laxity(s, now);
		decide(s, now);
		if (stop_idle) {
			int idle = 1;
			for (unsigned c = 0; c < m && idle; c++)
				idle = sl[c].run < 0;
			if (!idle)
				busy = 1;
			else if (busy)
				break;
		}
	}
	/* Unfinished jobs already past their deadline at the stop are misses too. */
	for (unsigned i = 0; i < s->n; i++) {
		struct stask *t = &s->tk[i];
		if (t->state == ST_IDLE)
			continue;
		int64_t late = 0;
		if (t->job.deadline_ns <= now && t->job.remaining_ns > 0)
			late++;
		/* backlog: job.k + 1 .. job.k + pending */
		for (int64_t p = 1; p <= t->pending; p++)
			if (t->off + (t->job.k + p) * t->T + t->D <= now)
				late++;
			else
				break;
		if (late) {
			s->st[i].misses += (uint64_t)late;
			res->misses += (uint64_t)late;
			if (res->first_miss_ns < 0)
				res->first_miss_ns = t->job.deadline_ns;
		}
		if (t->state == ST_RUN) /* bring remaining to now for callers */
			t->job.remaining_ns -= now - t->disp_ns;
	}
	res->stopped_at_miss = o->stop_at_first_miss && res->misses > 0;
	res->end_ns = now;
	if (s->rec_err == -EOVERFLOW)
		return rtf_diag_set(diag, s->rec_err, NULL, 0,
				    "internal error: a task completed more jobs than it released");
	if (s->rec_err)
		return rtf_diag_set(diag, s->rec_err, NULL, 0,
				    "out of memory for the simulation's records");
	if (s->rs && s->by_task) {
		compact_by_task(s);
		res->records_by_task = true;
		for (unsigned i = 0; i < s->n; i++)
			res->records_by_task &= s->tk[i].rec_task == (int)i;
	}
	return 0;
}
