/* fx_sim.h - one simulation of an fx_taskset.h set with records, and the asserts the
 * simulator tests check a schedule with, job by job. Header-only; include after
 * fx_taskset.h. */
#ifndef RTF_FX_SIM_H
#define RTF_FX_SIM_H

#include "fx_taskset.h"
#include "rtf_record.h"
#include "rtf_sim.h"

#define MS RTF_NS_PER_MS

/* Assign f with sched and simulate it with options o (NULL: the defaults), records
 * into rs; fails the test on error. Returns the simulator (rtf_sim_destroy it). */
static inline struct rtf_sim *fx_simulate(struct fx *f, const char *sched,
					  const struct rtf_sim_opts *o, struct rtf_recset *rs,
					  struct rtf_sim_result *res)
{
	const struct rtf_sched_ops *ops = fx_assign(f, sched);
	struct rtf_sim *sim = rtf_sim_create();
	RTF_ASSERT(sim);
	struct rtf_diag d = { .msg = "" };
	struct rtf_sim_opts dflt = { 0 };
	rtf_recset_init(rs);
	int rc = rtf_sim_exec(sim, &f->set, ops, o ? o : &dflt, rs, res, &d);
	if (rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "simulate: %d %s", rc, d.msg);
	return sim;
}

/* The record of job `job` of task number `task`; fails the test without one. */
static inline const struct rtf_record *fx_rec(const struct rtf_recset *rs, unsigned task,
					      int64_t job)
{
	for (size_t i = 0; i < rs->n; i++)
		if (rs->rec[i].task == task && rs->rec[i].job == job)
			return &rs->rec[i];
	rtf_test_fail(__FILE__, __LINE__, "no record of task %u job %lld", task, (long long)job);
}

/* Assert one job: arrival, start, end (ms) and the cpu it ended on. */
#define JOB(rs, task, job, arr, st, end, cpu_)                                  \
	do {                                                                     \
		const struct rtf_record *r_ = fx_rec(rs, task, job);             \
		RTF_EQ_INT(r_->arrival_ns, (int64_t)((arr) * MS));               \
		RTF_EQ_INT(r_->start_ns, (int64_t)((st) * MS));                  \
		RTF_EQ_INT(r_->end_ns, (int64_t)((end) * MS));                   \
		RTF_EQ_INT(r_->cpu, cpu_);                                       \
	} while (0)

#endif
