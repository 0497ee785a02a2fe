/* sim_pfair.c - the simulator's Pfair engine: a set whose policy sets
 * RTF_SCHED_SIM_PFAIR (pd2) runs quantum by quantum under PD2's priorities.
 *
 * Model (Baruah et al. 1996; PD2: Anderson & Srinivasan 2001, 2004). Time is cut into
 * quanta of Q ns, Q the greatest common divisor of every task's wcet, period and
 * offset, so a task is e = C/Q quanta of work every p = T/Q quanta, weight w = e/p.
 * Its i-th quantum of work over its whole life (subtask T_i, i = 1, 2, ...) has the
 * window [r(T_i), d(T_i)) with, in quanta since the task's offset,
 *     r(T_i) = floor((i - 1) / w),   d(T_i) = ceil(i / w),
 * so job k (subtasks k e + 1 .. (k + 1) e) lies between its arrival and its deadline.
 * In each quantum the (at most) m eligible subtasks of highest priority run, one
 * per CPU; T_i is eligible once r(T_i) has come and T_(i-1) has run. PD2's order:
 *   1. the earlier pseudo-deadline d(T_i);
 *   2. at equal d, b(T_i) = 1 first, b(T_i) = ceil(i/w) - floor(i/w) (the window
 *      overlaps the next one);
 *   3. at equal d and b = 1, the later group deadline D(T_i) first: for a heavy task
 *      (w >= 1/2, w < 1) D(T_i) = ceil(ceil(d(T_i) (1 - w)) / (1 - w)), the end of the
 *      cascade of length-2 windows T_i starts; 0 for a light task, and later than
 *      anything for w = 1;
 *   4. the task's index in the set.
 * PD2 meets every pseudo-deadline, hence every deadline, of a periodic set with
 * implicit deadlines whenever U <= m (it is optimal; the policy's assign op refuses
 * D != T). A job whose execution time is below its wcet (--etm uniform) ends in its
 * last quantum, at start + remaining, and the CPU stays idle for the rest of that
 * quantum; its unused subtasks are dropped, so the next job starts at its own arrival.
 * Measured times (--etm trace) are refused: above the wcet they do not fit a job's
 * e quanta.
 *
 * A job's records and counters mean what they mean in sim.c: start = its first
 * quantum, end = its completion, cpu = the CPU of its last quantum; a preemption is
 * a quantum in which an unfinished job that ran in the quantum before does not run
 * (Pfair takes a job off its CPU at every quantum boundary where its window has
 * not opened, so the counts are high by nature); a migration is a quantum on another
 * CPU than the job's previous one. The CPU of a job that runs again in the next quantum
 * stays the same; the others take their previous CPU when it is free, else the
 * lowest free one. Releases, backlog, on_overrun: skip and the drops after the end
 * follow sim.c (rtf_sim.h). Quanta where no subtask is eligible are skipped in one
 * step. A simulation longer than RTF_PFAIR_MAX_QUANTA quanta is refused (bad input:
 * times with a tiny common divisor), not run for hours.
 *
 * Guarantees: deterministic (same set, options and seed, same result: exec times
 * from the per-task stream sim.c seeds the same way); memory is one array per run;
 * integer arithmetic only (the windows' products are checked against overflow).
 */
#include "rtf_sim.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_core.h"
#include "rtf_wide.h"

#define INF INT64_MAX
#define RTF_PFAIR_MAX_QUANTA INT64_C(400000000) /* a few seconds of simulation */

struct ptask {
	int64_t e, p, o;        /* wcet, period, offset in quanta */
	int64_t C, bcet, T, D, off; /* ns */
	int skip;
	uint64_t rng;
	int64_t next_k;         /* next release index; arrivals < dur only */
	int64_t next_arr;       /* its arrival (ns), INF when none */
	int active;             /* a job is active (k) */
	int64_t k, pending;
	int64_t done;           /* quanta the active job has run */
	int64_t exec, rem, start_ns;
	int cpu_slot;           /* CPU slot of the job's last quantum, -1 none */
	int64_t ran_at;         /* quantum index it last ran in, -1 none */
	int rec_task;
	/* the eligible subtask's priority, this quantum */
	int64_t pd, gd;
	int b;
	int sel;                /* CPU slot chosen this quantum, -1 none */
};

static uint64_t fnv1a(const char *s)
{
	uint64_t h = UINT64_C(0xcbf29ce484222325);
	for (; s && *s; s++)
		h = (h ^ (unsigned char)*s) * UINT64_C(0x100000001b3);
	return h;
}

static int64_t cdiv(int64_t a, int64_t b) /* ceil(a / b), a >= 0, b > 0 */
{
	return a / b + (a % b != 0);
}

/* The PD2 quantities of subtask i (1-based) of a task of weight e/p, relative to its
 * offset; *b and *gd may be NULL. */
void rtf__pfair_window(int64_t e, int64_t p, int64_t i, int64_t *r, int64_t *d, int *b,
		       int64_t *gd)
{
	*r = (i - 1) * p / e;
	*d = cdiv(i * p, e);
	if (b)
		*b = (i * p) % e != 0;
	if (!gd)
		return;
	if (2 * e < p)
		*gd = 0;             /* light task */
	else if (e == p)
		*gd = INF;           /* weight 1: every window is one quantum */
	else                         /* ceil(ceil(d (p - e) / p) p / (p - e)) */
		*gd = cdiv(cdiv(*d * (p - e), p) * p, p - e);
}

/* Does task x's eligible subtask go before task y's (PD2)? */
static int pd2_before(const struct ptask *tk, unsigned x, unsigned y)
{
	const struct ptask *a = &tk[x], *c = &tk[y];
	if (a->pd != c->pd)
		return a->pd < c->pd;
	if (a->b != c->b)
		return a->b > c->b;
	if (a->b && a->gd != c->gd)
		return a->gd > c->gd;
	return x < y;
}

static void draw(struct ptask *t, enum rtf_etm_kind etm)
{
	if (etm == RTF_ETM_UNIFORM) {
		uint64_t span = (uint64_t)(t->C - t->bcet) + 1;
		t->exec = t->bcet + (int64_t)rtf__mulhi64(rtf_splitmix64(&t->rng), span);
	} else {
		t->exec = t->C;
	}
}

struct run {
	struct ptask *tk;
	unsigned n, m;
	const int *cpu_id;
	int64_t Q, dur;
	enum rtf_etm_kind etm;
	struct rtf_sim_task_stats *st;
	struct rtf_recset *rs;
	struct rtf_sim_result *res;
	int rec_err;
};

static void activate(struct run *r, struct ptask *t, int64_t k)
{
	t->active = 1;
	t->k = k;
	t->done = 0;
	draw(t, r->etm);
	t->rem = t->exec;
	t->start_ns = -1;
	t->cpu_slot = -1;
}

static void release(struct run *r, struct ptask *t)
{
	if (!t->active && t->pending == 0)
		activate(r, t, t->next_k);
	else
		t->pending++;
	t->next_k++;
	t->next_arr = t->off + t->next_k * t->T;
	if (t->next_arr >= r->dur)
		t->next_arr = INF;
}

static void complete(struct run *r, unsigned i, int64_t now)
{
	struct ptask *t = &r->tk[i];
	struct rtf_sim_task_stats *st = &r->st[i];
	int64_t arr = t->off + t->k * t->T, dl = arr + t->D;
	st->jobs++;
	r->res->jobs++;
	if (now - arr > st->max_response_ns)
		st->max_response_ns = now - arr;
	if (now > dl) {
		st->misses++;
		r->res->misses++;
		if (r->res->first_miss_ns < 0)
			r->res->first_miss_ns = dl;
	}
	if (r->rs) {
		struct rtf_record rec = {
			.task = (uint32_t)t->rec_task,
			.cpu = r->cpu_id[t->cpu_slot],
			.job = t->k,
			.arrival_ns = arr,
			.start_ns = t->start_ns,
			.end_ns = now,
			.exec_ns = t->exec,
			.deadline_ns = dl,
		};
		if (rtf_recset_add(r->rs, &rec) < 0)
			r->rec_err = -ENOMEM;
	}
	t->active = 0;
	/* the next pending job, with sim.c's drops */
	for (int64_t k = t->k + 1; t->pending > 0; k++) {
		int64_t a = t->off + k * t->T;
		int after_end = now >= r->dur;
		t->pending--;
		if ((t->skip && a + t->T <= now) || (after_end && a + t->D <= now)) {
			st->skipped++;
			r->res->skipped++;
			if (after_end) {
				st->dropped++;
				r->res->dropped++;
			}
			continue;
		}
		activate(r, t, k);
		break;
	}
}

/* The release (in quanta, absolute) of the active job's next subtask. */
static int64_t next_subtask(const struct ptask *t, int64_t *pd, int *b, int64_t *gd)
{
	int64_t rr, dd;
	rtf__pfair_window(t->e, t->p, t->k * t->e + t->done + 1, &rr, &dd, b, gd);
	if (pd)
		*pd = t->o + dd;
	if (gd && *gd != 0 && *gd != INF)
		*gd += t->o;
	return t->o + rr;
}

static int setup(struct run *r, const struct rtf_taskset *set, const struct rtf_sim_opts *o,
		 struct rtf_diag *d)
{
	if (o->etm == RTF_ETM_TRACE)
		return rtf_diag_set(d, -EINVAL, NULL, 0,
				    "--etm trace: scheduler '%s' simulates with --etm wcet or uniform "
				    "(a Pfair schedule gives each job wcet/quantum quanta; measured "
				    "times above the wcet do not fit)",
				    set->scheduler ? set->scheduler : "pd2");
	int64_t Q = 0;
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (t->wcet_ns <= 0 || t->period_ns <= 0)
			return rtf_diag_set(d, -EINVAL, set->path, t->line,
					    "task '%s': a Pfair simulation needs wcet and period > 0",
					    t->name);
		if (t->deadline_ns != t->period_ns)
			return rtf_diag_set(d, -EINVAL, set->path, t->line,
					    "task '%s': a Pfair simulation needs deadline = period "
					    "(implicit deadlines)",
					    t->name);
		if (o->etm == RTF_ETM_UNIFORM && (t->bcet_ns <= 0 || t->bcet_ns > t->wcet_ns))
			return rtf_diag_set(d, -EINVAL, set->path, t->line,
					    "task '%s': --etm uniform needs bcet with 0 < bcet <= wcet",
					    t->name);
		Q = rtf__gcd64(rtf__gcd64(rtf__gcd64(Q, t->wcet_ns), t->period_ns), t->offset_ns);
	}
	r->Q = Q > 0 ? Q : 1;
	int64_t span = o->horizon_ns > 0 && o->horizon_ns < r->dur ? o->horizon_ns : r->dur;
	if (span / r->Q > RTF_PFAIR_MAX_QUANTA)
		return rtf_diag_set(d, -E2BIG, set->path, 0,
				    "a Pfair simulation of %lld ns in quanta of %lld ns (the greatest "
				    "common divisor of the wcets, periods and offsets) would take "
				    "more than %lld quanta; round them to a coarser common unit",
				    (long long)span, (long long)r->Q, (long long)RTF_PFAIR_MAX_QUANTA);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *rt = &set->tasks[i];
		struct ptask *t = &r->tk[i];
		memset(t, 0, sizeof(*t));
		t->C = rt->wcet_ns;
		t->bcet = rt->bcet_ns;
		t->T = rt->period_ns;
		t->D = rt->deadline_ns;
		t->off = rt->offset_ns;
		t->e = t->C / r->Q;
		t->p = t->T / r->Q;
		t->o = t->off / r->Q;
		t->skip = rt->on_overrun == RTF_OVERRUN_SKIP;
		t->rng = o->seed ^ fnv1a(rt->name);
		(void)rtf_splitmix64(&t->rng);
		t->cpu_slot = -1;
		t->ran_at = -1;
		t->next_arr = t->off < r->dur ? t->off : INF;
		/* i p must not overflow for any subtask before the horizon */
		int64_t max_i = (r->dur / t->T + 2) * t->e + 1;
		if (t->p > 0 && max_i > INT64_MAX / 2 / t->p)
			return rtf_diag_set(d, -EOVERFLOW, set->path, rt->line,
					    "task '%s': too many quanta of %lld ns for a Pfair "
					    "simulation of this length",
					    rt->name, (long long)r->Q);
		r->st[i] = (struct rtf_sim_task_stats){ .max_response_ns = -1 };
		if (r->rs) {
			int rc = rtf_recset_task(r->rs, rt->name);
			if (rc < 0)
				return rc;
			t->rec_task = rc;
		}
	}
	return 0;
}

int rtf__sim_pfair_exec(const struct rtf_taskset *set, const struct rtf_sim_opts *o,
			int64_t dur, struct rtf_sim_task_stats *st, struct rtf_recset *rs,
			struct rtf_sim_result *res, struct rtf_diag *diag)
{
	const unsigned n = set->n_tasks;
	static const int cpu0 = 0;
	struct run r = {
		.n = n,
		.m = set->n_cpus ? set->n_cpus : 1,
		.cpu_id = set->n_cpus ? set->cpus : &cpu0,
		.dur = dur,
		.etm = o->etm,
		.st = st,
		.rs = rs,
		.res = res,
	};
	r.tk = calloc(n ? n : 1, sizeof(*r.tk));
	int *taken = calloc(r.m, sizeof(*taken));
	unsigned *ch = calloc(r.m, sizeof(*ch)); /* the tasks chosen for a quantum */
	int rc = -ENOMEM;
	if (!r.tk || !taken || !ch)
		goto out;
	if ((rc = setup(&r, set, o, diag)) < 0)
		goto out;
	const int64_t Q = r.Q;
	const int64_t horizon = o->horizon_ns > 0 ? o->horizon_ns : INF;
	int64_t q = 0, now = 0; /* the quantum [q Q, (q + 1) Q) */
	int busy = 0;
	for (;;) {
		now = q * Q;
		if (now >= horizon) {
			for (unsigned i = 0; i < n; i++)
				res->truncated |= r.tk[i].active || r.tk[i].next_arr != INF;
			now = horizon;
			break;
		}
		for (unsigned i = 0; i < n; i++)
			while (r.tk[i].next_arr <= now)
				release(&r, &r.tk[i]);
		if (o->stop_at_first_miss) {
			int late = 0;
			for (unsigned i = 0; i < n; i++)
				late |= r.tk[i].active &&
					r.tk[i].off + r.tk[i].k * r.tk[i].T + r.tk[i].D <= now;
			if (res->misses || late)
				break;
		}
		/* eligible subtasks and their priorities */
		unsigned n_elig = 0, n_active = 0;
		int64_t next_q = INF; /* the next quantum where something happens */
		for (unsigned i = 0; i < n; i++) {
			struct ptask *t = &r.tk[i];
			t->sel = -1;
			t->pd = INF;
			if (t->next_arr != INF && cdiv(t->next_arr, Q) < next_q)
				next_q = cdiv(t->next_arr, Q);
			if (!t->active)
				continue;
			n_active++;
			int64_t rel = next_subtask(t, &t->pd, &t->b, &t->gd);
			if (rel > q) {
				if (rel < next_q)
					next_q = rel;
				t->pd = INF; /* its window has not opened */
				continue;
			}
			n_elig++;
		}
		if (o->stop_at_idle) {
			if (n_active)
				busy = 1;
			else if (busy)
				break;
		}
		/* the m best eligible, PD2 order */
		unsigned n_ch = 0;
		while (n_ch < r.m && n_ch < n_elig) {
			int best = -1;
			for (unsigned i = 0; i < n; i++)
				if (r.tk[i].pd != INF && r.tk[i].sel < 0 &&
				    (best < 0 || pd2_before(r.tk, i, (unsigned)best)))
					best = (int)i;
			r.tk[best].sel = (int)r.m; /* chosen, CPU not yet known */
			ch[n_ch++] = (unsigned)best;
		}
		/* CPUs: stay where it ran the quantum before, else its last CPU, else the
		 * lowest free one */
		memset(taken, 0, r.m * sizeof(*taken));
		for (unsigned k = 0; k < n_ch; k++) {
			struct ptask *t = &r.tk[ch[k]];
			if (t->ran_at == q - 1 && t->cpu_slot >= 0 && !taken[t->cpu_slot]) {
				t->sel = t->cpu_slot;
				taken[t->sel] = 1;
			}
		}
		for (unsigned k = 0; k < n_ch; k++) {
			struct ptask *t = &r.tk[ch[k]];
			if (t->sel < (int)r.m)
				continue;
			if (t->cpu_slot >= 0 && !taken[t->cpu_slot]) {
				t->sel = t->cpu_slot;
			} else {
				unsigned c = 0;
				while (taken[c])
					c++;
				t->sel = (int)c;
			}
			taken[t->sel] = 1;
		}
		/* preemptions: ran the quantum before, unfinished, not running now */
		for (unsigned i = 0; i < n; i++) {
			struct ptask *t = &r.tk[i];
			if (t->active && t->ran_at == q - 1 && t->start_ns >= 0 && t->sel < 0) {
				st[i].preemptions++;
				res->preemptions++;
			}
		}
		if (n_ch == 0) {
			if (next_q == INF)
				break; /* nothing active, nothing to release */
			q = next_q > q ? next_q : q + 1;
			continue;
		}
		res->events++;
		/* run the quantum */
		int64_t last_end = now;
		for (unsigned k = 0; k < n_ch; k++) {
			unsigned i = ch[k];
			struct ptask *t = &r.tk[i];
			if (t->start_ns < 0)
				t->start_ns = now;
			else if (t->cpu_slot != t->sel) {
				st[i].migrations++;
				res->migrations++;
			}
			t->cpu_slot = t->sel;
			t->ran_at = q;
			t->done++;
			if (t->rem > Q) {
				t->rem -= Q;
				continue;
			}
			int64_t end = now + t->rem;
			t->rem = 0;
			if (end > last_end)
				last_end = end;
			complete(&r, i, end);
		}
		res->end_ns = last_end;
		busy = 1;
		q++;
	}
	/* unfinished jobs already past their deadline at the stop are misses too */
	for (unsigned i = 0; i < n; i++) {
		struct ptask *t = &r.tk[i];
		if (!t->active)
			continue;
		int64_t late = 0;
		for (int64_t p = 0; p <= t->pending; p++)
			if (t->off + (t->k + p) * t->T + t->D <= now)
				late++;
			else
				break;
		if (late) {
			st[i].misses += (uint64_t)late;
			res->misses += (uint64_t)late;
			if (res->first_miss_ns < 0)
				res->first_miss_ns = t->off + t->k * t->T + t->D;
		}
	}
	res->stopped_at_miss = o->stop_at_first_miss && res->misses > 0;
	if (res->end_ns < now && (o->stop_at_first_miss || res->truncated || o->stop_at_idle))
		res->end_ns = now;
	rc = r.rec_err ? rtf_diag_set(diag, r.rec_err, NULL, 0,
				      "out of memory for the simulation's records")
		       : 0;
out:
	free(r.tk);
	free(taken);
	free(ch);
	return rc;
}
