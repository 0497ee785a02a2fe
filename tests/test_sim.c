/* test_sim.c - the discrete-event simulator, schedules checked job by job.
 *
 * Each schedule below is worked out by hand in its comment (times in ms): which job
 * runs when, where it is preempted, when it ends. The sets go through the real
 * scheduler plugins (rm, edf, llf) as `rtframe simulate` does. The last cases
 * cross-check simulation against the analysis on random task sets: with a
 * synchronous release and D <= T, simulating the first busy period is exact, so the
 * simulator and RTA / QPA must agree on every set.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fx_sim.h"
#include "fx_taskset.h"
#include "json_mini.h"
#include "rtf_analysis.h"
#include "rtf_record.h"
#include "rtf_sched.h"
#include "rtf_sim.h"
#include "rtf_taskgen.h"
#include "rtf_test.h"
#include "rtf_time.h"

/* RM on T = 4, 6, C = 2, 3 (U = 1), 12 ms:
 *   0-2 t1#0 | 2-4 t2#0 | 4-6 t1#1 preempts t2#0 (1 left) | 6-7 t2#0 ends at 7 > 6: miss
 *   t2#1 (arrived 6) starts 7 | 8-10 t1#2 preempts it | 10-12 t2#1 ends at 12 = deadline. */
RTF_TEST(rm_schedule_misses)
{
	struct fx f;
	double C[] = { 2, 3 }, T[] = { 4, 6 };
	fx_build(&f, 2, C, T, NULL, 1, 12);
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "rm", &o, &rs, &res);
	RTF_EQ_INT(rs.n, 5);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 0, 1, 4, 4, 6, 0);
	JOB(&rs, 0, 2, 8, 8, 10, 0);
	JOB(&rs, 1, 0, 0, 2, 7, 0);
	JOB(&rs, 1, 1, 6, 7, 12, 0);
	RTF_EQ_INT(res.jobs, 5);
	RTF_EQ_INT(res.misses, 1);
	RTF_EQ_INT(res.task[1].misses, 1);
	RTF_EQ_INT(res.task[1].preemptions, 2);
	RTF_EQ_INT(res.task[0].preemptions, 0);
	RTF_EQ_INT(res.preemptions, 2);
	RTF_EQ_INT(res.task[1].max_response_ns, 7 * MS);
	RTF_EQ_INT(res.first_miss_ns, 6 * MS);
	RTF_EQ_INT(fx_rec(&rs, 1, 0)->exec_ns, 3 * MS);
	RTF_EQ_INT(fx_rec(&rs, 1, 0)->deadline_ns, 6 * MS);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* EDF on the same set, U = 1, no miss:
 *   0-2 t1#0 (d4) | 2-5 t2#0 (d6; t1#1 at 4 has d8, no preemption) | 5-7 t1#1 |
 *   7-10 t2#1 (d12) | t1#2 at 8 has d12 too: equal keys never preempt | 10-12 t1#2. */
RTF_TEST(edf_schedule_full_utilization)
{
	struct fx f;
	double C[] = { 2, 3 }, T[] = { 4, 6 };
	fx_build(&f, 2, C, T, NULL, 1, 12);
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "edf", &o, &rs, &res);
	RTF_EQ_INT(rs.n, 5);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 2, 5, 0);
	JOB(&rs, 0, 1, 4, 5, 7, 0);
	JOB(&rs, 1, 1, 6, 7, 10, 0);
	JOB(&rs, 0, 2, 8, 10, 12, 0);
	RTF_EQ_INT(res.misses, 0);
	RTF_EQ_INT(res.preemptions, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
	/* and over 100 hyperperiods: still no miss, every job ran */
	fx_build(&f, 2, C, T, NULL, 1, 1200);
	o.duration_ns = 0;
	sim = fx_simulate(&f, "edf", &o, &rs, &res);
	RTF_EQ_INT(res.jobs, 300 + 200);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* EDF with constrained deadlines misses late in the busy period (QPA: h(11) = 12):
 * t1 C=2 T=4 D=3, t2 C=3 T=6 D=5:
 *   0-2 t1#0 | 2-5 t2#0 | 5-7 t1#1 (d7) | 7-10 t2#1 (d11) | t1#2 (arr 8, d11) waits:
 *   equal deadline | 10-12 t1#2 ends 12 > 11. */
RTF_TEST(edf_constrained_miss_matches_qpa)
{
	struct fx f;
	double C[] = { 2, 3 }, T[] = { 4, 6 }, D[] = { 3, 5 };
	fx_build(&f, 2, C, T, D, 1, 12);
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "edf", &o, &rs, &res);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 2, 5, 0);
	JOB(&rs, 0, 1, 4, 5, 7, 0);
	JOB(&rs, 1, 1, 6, 7, 10, 0);
	JOB(&rs, 0, 2, 8, 10, 12, 0);
	RTF_EQ_INT(res.misses, 1);
	RTF_EQ_INT(res.first_miss_ns, 11 * MS);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* Global EDF on 2 CPUs with a migration: A C=2 D=10, B C=4 D=10 at 0, X C=3 D=5 at 1.
 *   0: A -> cpu0, B -> cpu1 | 1: X (d6) displaces the worse of the equal-deadline pair,
 *   B (higher index), on cpu1 | 2: A ends, B resumes on the idle cpu0: a migration,
 *   3 ms left -> ends 5 | X ends 4 on cpu1. */
RTF_TEST(global_edf_migration)
{
	struct fx f;
	double C[] = { 2, 4, 3 }, T[] = { 10, 10, 10 }, D[] = { 10, 10, 5 };
	fx_build(&f, 3, C, T, D, 2, 10);
	f.tasks[2].offset_ns = 1 * MS;
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "edf", &o, &rs, &res);
	RTF_EQ_INT(rs.n, 3);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 0, 5, 0);
	JOB(&rs, 2, 0, 1, 1, 4, 1);
	RTF_EQ_INT(res.task[1].preemptions, 1);
	RTF_EQ_INT(res.task[1].migrations, 1);
	RTF_EQ_INT(res.migrations, 1);
	RTF_EQ_INT(res.preemptions, 1);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* Partitioned RM: t1, t2 on cpu 0 (the RM-misses pair), t3 alone on cpu 1. */
RTF_TEST(partitioned_rm)
{
	struct fx f;
	double C[] = { 2, 3, 9 }, T[] = { 4, 6, 10 };
	fx_build(&f, 3, C, T, NULL, 2, 12);
	f.tasks[0].cpu = 0;
	f.tasks[1].cpu = 0;
	f.tasks[2].cpu = 1;
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "rm", &o, &rs, &res);
	JOB(&rs, 1, 0, 0, 2, 7, 0);
	JOB(&rs, 2, 0, 0, 0, 9, 1);
	JOB(&rs, 2, 1, 10, 10, 19, 1); /* released before 12, drained after */
	RTF_EQ_INT(res.misses, 1);
	RTF_EQ_INT(res.task[2].misses, 0);
	RTF_EQ_INT(res.migrations, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* LLF differs from EDF: A C=1 D=4 (laxity 3), B C=5 D=6 (laxity 1), one job each.
 *   0: B runs (least laxity); A's laxity falls 3 - t and reaches B's 1 at t = 2; A has
 *   the earlier deadline, so it takes over: 2-3 A | 3-6 B (ends at its deadline).
 *   While A runs, B's laxity falls below A's, but B's deadline is later: no crossing
 *   event, no thrashing. EDF instead runs A 0-1, B 1-6. */
RTF_TEST(llf_schedule)
{
	struct fx f;
	double C[] = { 1, 5 }, T[] = { 100, 100 }, D[] = { 4, 6 };
	fx_build(&f, 2, C, T, D, 1, 10);
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "llf", &o, &rs, &res);
	JOB(&rs, 0, 0, 0, 2, 3, 0);
	JOB(&rs, 1, 0, 0, 0, 6, 0);
	RTF_EQ_INT(res.task[1].preemptions, 1);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
	sim = fx_simulate(&f, "edf", &o, &rs, &res);
	JOB(&rs, 0, 0, 0, 0, 1, 0);
	JOB(&rs, 1, 0, 0, 1, 6, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* LLF never thrashes: on a loaded set the events stay a small multiple of the jobs,
 * and as an optimal uniprocessor policy it meets every deadline EDF meets. */
RTF_TEST(llf_no_thrashing)
{
	struct fx f;
	double C[] = { 2, 3, 1.5 }, T[] = { 5, 7, 11 };
	fx_build(&f, 3, C, T, NULL, 1, 5 * 7 * 11 * 4);
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "llf", &o, &rs, &res); /* U = 0.4 + 0.4286 + 0.136 = 0.965 */
	RTF_EQ_INT(res.misses, 0);
	RTF_CMP_INT(res.events, <, 6 * res.jobs);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* Overruns, with the runtime's rules. RM, A C=3 T=4, B C=3 T=6, duration 12:
 *   0-3 A#0 | 3-4 B#0 | 4-7 A#1 | B#1 arrives 6 while B#0 runs: pending | 7-8 B#0 |
 *   8-11 A#2 | 11-12 B#0 ends at 12 (late). Then B#1 (arr 6, d 12) is pending:
 *   skip: its period has elapsed (6 + 6 <= 12), dropped; releases have also ended
 *   (12 >= 12), so it counts as dropped too. continue: dropped anyway after the end,
 *   its deadline has passed.
 * Duration 13 (A#3 and B#2 arrive at 12, before the end):
 *   skip: B#1 skipped (not dropped: the run has not ended); A#3 12-15, B#2 15-18.
 *   continue: B#1 runs, after A#3: 15-18 (late); at 18 B#2 (d 18) is pending after
 *   the end with its deadline passed: dropped. */
RTF_TEST(overrun_skip_and_continue)
{
	struct fx f;
	double C[] = { 3, 3 }, T[] = { 4, 6 };
	fx_build(&f, 2, C, T, NULL, 1, 12);
	f.tasks[1].on_overrun = RTF_OVERRUN_SKIP;
	struct rtf_sim_opts o = { 0 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "rm", &o, &rs, &res);
	JOB(&rs, 1, 0, 0, 3, 12, 0);
	RTF_EQ_INT(rs.n, 4);
	RTF_EQ_INT(res.task[1].skipped, 1);
	RTF_EQ_INT(res.task[1].dropped, 1); /* 12 >= the end: also "dropped" */
	RTF_EQ_INT(res.skipped, 1);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	fx_build(&f, 2, C, T, NULL, 1, 13);
	f.tasks[1].on_overrun = RTF_OVERRUN_SKIP;
	sim = fx_simulate(&f, "rm", &o, &rs, &res);
	RTF_EQ_INT(res.task[1].skipped, 1);
	RTF_EQ_INT(res.task[1].dropped, 0);
	JOB(&rs, 0, 3, 12, 12, 15, 0);
	JOB(&rs, 1, 2, 12, 15, 18, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	fx_build(&f, 2, C, T, NULL, 1, 12);
	sim = fx_simulate(&f, "rm", &o, &rs, &res);
	RTF_EQ_INT(rs.n, 4);
	RTF_EQ_INT(res.task[1].skipped, 1);
	RTF_EQ_INT(res.task[1].dropped, 1);
	RTF_EQ_INT(res.task[1].misses, 1); /* B#0 late; the dropped one is counted in skipped */
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	fx_build(&f, 2, C, T, NULL, 1, 13);
	sim = fx_simulate(&f, "rm", &o, &rs, &res);
	JOB(&rs, 1, 1, 6, 15, 18, 0);
	RTF_EQ_INT(res.task[1].skipped, 1);
	RTF_EQ_INT(res.task[1].dropped, 1);
	RTF_EQ_INT(res.task[1].misses, 2);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

static int cmp_task_job(const void *a, const void *b)
{
	const struct rtf_record *x = a, *y = b;
	if (x->task != y->task)
		return x->task < y->task ? -1 : 1;
	return (x->job > y->job) - (x->job < y->job);
}

/* records_by_task: the same records as completion order, sorted by task then job,
 * also when releases of the first task never complete (skipped, dropped at the end):
 * their room is closed up; the result's records_by_task says the order. */
RTF_TEST(records_by_task_same_records_sorted)
{
	static const char *const scheds[] = { "rm", "edf", "llf" };
	double C[] = { 3, 3, 1 }, T[] = { 6, 4, 5 };
	int cases = 0;
	for (unsigned k = 0; k < 3; k++)
		for (unsigned ncpu = 1; ncpu <= 2; ncpu++) {
			struct fx f;
			fx_build(&f, 3, C, T, NULL, ncpu, 61);
			f.tasks[0].on_overrun = RTF_OVERRUN_SKIP;
			if (ncpu == 2) { /* overload two CPUs too */
				f.tasks[0].wcet_ns = 6 * MS;
				f.tasks[1].wcet_ns = 4 * MS;
				f.tasks[2].wcet_ns = 5 * MS;
			}
			struct rtf_sim_opts o = { 0 }, ob = { .records_by_task = true };
			struct rtf_recset rs, rb;
			struct rtf_sim_result res, resb;
			struct rtf_sim *sim, *simb;
			sim = fx_simulate(&f, scheds[k], &o, &rs, &res);
			simb = fx_simulate(&f, scheds[k], &ob, &rb, &resb);
			RTF_CMP_INT(res.task[0].skipped, >, 0); /* the first task's room has gaps */
			/* the result says which order the records are in */
			RTF_EQ_INT(res.records_by_task, false);
			RTF_EQ_INT(resb.records_by_task, true);
			qsort(rs.rec, rs.n, sizeof(*rs.rec), cmp_task_job);
			RTF_EQ_INT(rb.n, rs.n);
			RTF_EQ_INT(resb.jobs, res.jobs);
			for (size_t i = 0; i < rs.n; i++)
				RTF_EQ_INT(memcmp(&rb.rec[i], &rs.rec[i], sizeof(rs.rec[i])), 0);
			cases++;
			rtf_recset_free(&rs);
			rtf_recset_free(&rb);
			rtf_sim_destroy(sim);
			rtf_sim_destroy(simb);
		}
	RTF_EQ_INT(cases, 6);
}

/* The whole CSV of rs, as rtf_recset_write_csv writes it (free it). */
static char *csv_of(const struct rtf_recset *rs, size_t *len)
{
	char *buf = NULL;
	FILE *f = open_memstream(&buf, len);
	RTF_ASSERT(f);
	RTF_EQ_INT(rtf_recset_write_csv(rs, f), 0);
	fclose(f);
	return buf;
}

/* Compact records (20 bytes, rs->jrec) hold what full ones hold: the same CSV bytes
 * and the same statistics on the sets above (gaps from skipped jobs, two CPUs,
 * uniform execution times, a phase), and a set whose responses grow past 2^32 ns
 * (4.3 s) widens them to full records on the way, with the same records still. */
RTF_TEST(compact_records_hold_the_same_values)
{
	static const char *const scheds[] = { "rm", "edf", "llf" };
	int cases = 0, widened = 0;
	for (unsigned k = 0; k < 4; k++)
		for (unsigned ncpu = 1; ncpu <= 2; ncpu++) {
			struct fx f;
			const bool overload = k == 3;
			double C[] = { 3, 3, 1 }, T[] = { 6, 4, 5 }, Co[] = { 3 }, To[] = { 2 };
			if (overload) /* one task, U = 1.5: job k starts at 3k, response k + 3 ms */
				fx_build(&f, 1, Co, To, NULL, 1, ncpu == 1 ? 15000 : 60);
			else
				fx_build(&f, 3, C, T, NULL, ncpu, 61);
			struct rtf_sim_opts of = { .records_by_task = true }, oc = of;
			oc.compact = true;
			if (!overload) {
				f.tasks[0].on_overrun = RTF_OVERRUN_SKIP;
				f.tasks[2].offset_ns = 1 * MS;
				f.tasks[1].bcet_ns = 1 * MS;
				f.tasks[0].bcet_ns = f.tasks[0].wcet_ns / 2;
				f.tasks[2].bcet_ns = f.tasks[2].wcet_ns / 2;
				of.etm = oc.etm = ncpu == 2 ? RTF_ETM_UNIFORM : RTF_ETM_WCET;
			}
			struct rtf_recset rf, rc;
			struct rtf_sim_result resf, resc;
			struct rtf_sim *simf = fx_simulate(&f, scheds[k % 3], &of, &rf, &resf);
			struct rtf_sim *simc = fx_simulate(&f, scheds[k % 3], &oc, &rc, &resc);
			RTF_ASSERT(rf.jrec == NULL && rf.n > 0);
			RTF_EQ_INT(rc.n, rf.n);
			RTF_EQ_INT(resc.records_by_task, true);
			const bool long_resp = overload && ncpu == 1; /* ends past 4.3 s late */
			if (long_resp) {
				RTF_ASSERT(rc.jrec == NULL && rc.jtask == NULL); /* widened */
				for (size_t i = 0; i < rf.n; i++)
					RTF_EQ_INT(memcmp(&rc.rec[i], &rf.rec[i], sizeof(rf.rec[i])), 0);
				widened++;
			} else {
				RTF_ASSERT(rc.jrec && rc.jtask);
				for (size_t i = 0; i < rf.n; i++) {
					struct rtf_jobhead h;
					rtf_jobrec_unpack(&rc.jrec[i], rc.jtask, &h);
					RTF_EQ_INT(memcmp(&h, &rf.rec[i], sizeof(h)), 0);
				}
			}
			size_t nf, nc;
			char *cf = csv_of(&rf, &nf), *cc = csv_of(&rc, &nc);
			RTF_EQ_INT(nc, nf);
			RTF_EQ_INT(memcmp(cf, cc, nf), 0);
			free(cf);
			free(cc);
			struct rtf_task_stats sf[3], sc[3];
			int hf[3], hc[3];
			RTF_EQ_INT(rtf_recset_stats_all(&rf, sf, hf), 0);
			RTF_EQ_INT(rtf_recset_stats_all(&rc, sc, hc), 0);
			for (unsigned t = 0; t < rf.n_tasks; t++) {
				RTF_EQ_INT(hc[t], hf[t]);
				RTF_EQ_INT(sc[t].jobs, sf[t].jobs);
				RTF_EQ_INT(sc[t].misses, sf[t].misses);
				RTF_EQ_INT(sc[t].rel_deadline_ns, sf[t].rel_deadline_ns);
				RTF_EQ_INT(sc[t].response.max, sf[t].response.max);
				RTF_EQ_INT(sc[t].response.p99, sf[t].response.p99);
				RTF_EQ_INT(sc[t].latency.p50, sf[t].latency.p50);
				RTF_EQ_INT(sc[t].exec.min, sf[t].exec.min);
				RTF_ASSERT(sc[t].exec.mean == sf[t].exec.mean);
			}
			if (long_resp)
				RTF_CMP_INT(sf[0].response.max, >, (int64_t)UINT32_MAX);
			cases++;
			rtf_recset_free(&rf);
			rtf_recset_free(&rc);
			rtf_sim_destroy(simf);
			rtf_sim_destroy(simc);
		}
	RTF_EQ_INT(cases, 8);
	RTF_EQ_INT(widened, 1);
}

/* Repetition (rtf_sim.h): copying a hyperperiod that ends idle gives exactly the
 * records and counts of simulating every instant (opts.no_repeat), under every
 * policy that says its schedule only shifts with the releases, on one and two CPUs,
 * with skipped releases and a phase below its period, with full and compact records
 * by task and full records in completion order; and it does repeat where it can (the
 * copies are counted), and not where the set never idles at a hyperperiod's end. */
RTF_TEST(repeated_hyperperiods_give_the_records_of_every_instant)
{
	static const char *const scheds[] = { "rm", "dm", "edf", "llf", "edzl", "gfp", "pedf" };
	int cases = 0, repeated = 0, not_repeated = 0;
	for (size_t k = 0; k < sizeof(scheds) / sizeof(scheds[0]); k++)
		for (unsigned shape = 0; shape < 4; shape++)
			for (unsigned mode = 0; mode < 3; mode++) {
				if (shape == 3 && strcmp(scheds[k], "pedf") == 0)
					continue; /* partitioning refuses an overloaded CPU */
				struct fx f;
				/* shape 0: U 0.9 on one CPU; 1: two CPUs, U 1.5; 2: a phase of 1 ms
				 * (T 4) and a skipping task; 3: overloaded (U 1.25), never idle */
				double C[] = { 1, 2, 3, 2 }, T[] = { 4, 8, 10, 20 };
				double C3[] = { 2, 3 }, T3[] = { 4, 4 };
				const unsigned ncpu = shape == 1 ? 2 : 1;
				if (shape == 3)
					fx_build(&f, 2, C3, T3, NULL, 1, 400);
				else
					fx_build(&f, 4, C, T, NULL, ncpu, 401);
				if (shape == 1)
					f.tasks[2].wcet_ns = 6 * MS;
				if (shape == 2) {
					f.tasks[0].offset_ns = 1 * MS;
					f.tasks[1].on_overrun = RTF_OVERRUN_SKIP;
				}
				if (shape == 3)
					f.tasks[1].on_overrun = RTF_OVERRUN_SKIP;
				struct rtf_sim_opts o = { .records_by_task = mode < 2, .compact = mode == 1 };
				struct rtf_sim_opts every = o;
				every.no_repeat = true;
				struct rtf_recset ra, rb;
				struct rtf_sim_result a, b;
				struct rtf_sim *sa = fx_simulate(&f, scheds[k], &o, &ra, &a);
				struct rtf_sim *sb = fx_simulate(&f, scheds[k], &every, &rb, &b);
				RTF_EQ_INT(b.repeat_copies, 0);
				if (a.repeat_copies) {
					repeated++;
					RTF_CMP_INT(a.repeat_ns, >=, 20 * MS); /* a multiple of the lcm */
					RTF_EQ_INT(a.repeat_ns % (20 * MS), 0);
				} else {
					not_repeated++;
				}
				RTF_EQ_INT(shape == 3 ? 0 : 1, a.repeat_copies > 0);
				RTF_EQ_INT(a.jobs, b.jobs);
				RTF_EQ_INT(a.misses, b.misses);
				RTF_EQ_INT(a.skipped, b.skipped);
				RTF_EQ_INT(a.dropped, b.dropped);
				RTF_EQ_INT(a.preemptions, b.preemptions);
				RTF_EQ_INT(a.migrations, b.migrations);
				RTF_EQ_INT(a.events, b.events);
				RTF_EQ_INT(a.end_ns, b.end_ns);
				RTF_EQ_INT(a.first_miss_ns, b.first_miss_ns);
				RTF_EQ_INT(a.records_by_task, b.records_by_task);
				for (unsigned t = 0; t < a.n_tasks; t++)
					RTF_EQ_INT(memcmp(&a.task[t], &b.task[t], sizeof(a.task[t])), 0);
				RTF_EQ_INT(ra.n, rb.n);
				RTF_CMP_INT(ra.n, >, 100);
				if (mode == 1)
					RTF_ASSERT(ra.jrec && rb.jrec);
				size_t na, nb;
				char *ca = csv_of(&ra, &na), *cb = csv_of(&rb, &nb);
				RTF_EQ_INT(na, nb);
				RTF_EQ_INT(memcmp(ca, cb, na), 0);
				free(ca);
				free(cb);
				cases++;
				rtf_recset_free(&ra);
				rtf_recset_free(&rb);
				rtf_sim_destroy(sa);
				rtf_sim_destroy(sb);
			}
	/* records in completion order into a recset whose own task table comes first
	 * (the set's task i is its task i + 1): the copies shift job indices by their
	 * own task's period */
	{
		struct fx f;
		double C[] = { 1, 2, 3, 2 }, T[] = { 4, 8, 10, 20 };
		fx_build(&f, 4, C, T, NULL, 1, 401);
		const struct rtf_sched_ops *ops = fx_assign(&f, "rm");
		struct rtf_sim_opts o = { 0 }, every = { .no_repeat = true };
		struct rtf_recset ra, rb;
		struct rtf_sim_result a, b;
		struct rtf_diag d = { .msg = "" };
		struct rtf_sim *sim = rtf_sim_create();
		RTF_ASSERT(sim);
		rtf_recset_init(&ra);
		rtf_recset_init(&rb);
		RTF_EQ_INT(rtf_recset_task(&ra, "other"), 0);
		RTF_EQ_INT(rtf_recset_task(&rb, "other"), 0);
		RTF_EQ_INT(rtf_sim_exec(sim, &f.set, ops, &o, &ra, &a, &d), 0);
		RTF_CMP_INT(a.repeat_copies, >, 0);
		RTF_EQ_INT(rtf_sim_exec(sim, &f.set, ops, &every, &rb, &b, &d), 0);
		RTF_EQ_INT(ra.n, rb.n);
		for (size_t i = 0; i < ra.n; i++)
			RTF_EQ_INT(memcmp(&ra.rec[i], &rb.rec[i], sizeof(ra.rec[i])), 0);
		rtf_recset_free(&ra);
		rtf_recset_free(&rb);
		rtf_sim_destroy(sim);
	}
	RTF_EQ_INT(cases, 7 * 4 * 3 - 3);
	RTF_EQ_INT(repeated, 7 * 3 * 3);
	RTF_EQ_INT(not_repeated, 6 * 3);
}

static int key_calls;

static int64_t counting_rank_key(const struct rtf_sim_job *job, int64_t now_ns)
{
	(void)now_ns;
	key_calls++;
	return job->task->as.rank;
}

/* RTF_SCHED_KEY_PER_TASK (version 5): the simulator asks a table with the flag for
 * each task's key once, at set-up, and a table of version 4 with the same bit set
 * (not a flag then) at every release; the schedules are the same. */
RTF_TEST(key_per_task_flag_asks_once_per_task)
{
	double C[] = { 1, 2, 3 }, T[] = { 4, 6, 12 };
	struct fx f;
	fx_build(&f, 3, C, T, NULL, 1, 120);
	const struct rtf_sched_ops *rm = fx_assign(&f, "rm");
	RTF_ASSERT(RTF_SCHED_FLAG(rm, RTF_SCHED_KEY_PER_TASK, 5u));
	RTF_ASSERT(!RTF_SCHED_FLAG(rtf_sched_find("edf"), RTF_SCHED_KEY_PER_TASK, 5u));
	struct rtf_sched_ops once = *rm, every = *rm;
	once.sim_key = every.sim_key = counting_rank_key;
	every.version = 4;
	struct rtf_sim_opts o = { .records_by_task = true };
	struct rtf_recset a, b;
	struct rtf_sim_result ra, rb;
	struct rtf_diag d = { .msg = "" };
	struct rtf_sim *sim = rtf_sim_create();
	RTF_ASSERT(sim);
	rtf_recset_init(&a);
	rtf_recset_init(&b);
	key_calls = 0;
	RTF_EQ_INT(rtf_sim_exec(sim, &f.set, &once, &o, &a, &ra, &d), 0);
	RTF_EQ_INT(key_calls, 3);
	key_calls = 0;
	RTF_EQ_INT(rtf_sim_exec(sim, &f.set, &every, &o, &b, &rb, &d), 0);
	RTF_EQ_INT(key_calls, 30 + 20 + 10); /* one per release in 120 ms */
	RTF_EQ_INT(a.n, b.n);
	RTF_EQ_INT(ra.preemptions, rb.preemptions);
	RTF_CMP_INT(ra.preemptions, >, 0);
	for (size_t i = 0; i < a.n; i++)
		RTF_EQ_INT(memcmp(&a.rec[i], &b.rec[i], sizeof(a.rec[i])), 0);
	rtf_recset_free(&a);
	rtf_recset_free(&b);
	rtf_sim_destroy(sim);
}

static void exec_times(struct fx *f, uint64_t seed, int64_t *out, size_t n_out, unsigned task)
{
	struct rtf_sim_opts o = { .etm = RTF_ETM_UNIFORM, .seed = seed };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(f, "edf", &o, &rs, &res);
	size_t k = 0;
	for (int64_t j = 0; k < n_out; j++, k++)
		out[k] = fx_rec(&rs, task, j)->exec_ns;
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

RTF_TEST(uniform_etm_seeded_per_task)
{
	struct fx f;
	double C[] = { 2, 3, 1 }, T[] = { 10, 15, 30 };
	fx_build(&f, 2, C, T, NULL, 1, 300);
	f.tasks[0].bcet_ns = 1 * MS;
	f.tasks[1].bcet_ns = 3 * MS / 2;
	int64_t a[20], b[20], c[20];
	exec_times(&f, 7, a, 20, 0);
	exec_times(&f, 7, b, 20, 0);
	RTF_ASSERT(memcmp(a, b, sizeof(a)) == 0);
	int differ = 0;
	for (int i = 0; i < 20; i++) {
		RTF_CMP_INT(a[i], >=, 1 * MS);
		RTF_CMP_INT(a[i], <=, 2 * MS);
		differ |= a[i] != a[0];
	}
	RTF_ASSERT(differ);
	exec_times(&f, 8, c, 20, 0);
	RTF_ASSERT(memcmp(a, c, sizeof(a)) != 0);
	/* a third task does not change t1's stream (per-task streams by name) */
	fx_build(&f, 3, C, T, NULL, 1, 300);
	f.tasks[0].bcet_ns = 1 * MS;
	f.tasks[1].bcet_ns = 3 * MS / 2;
	f.tasks[2].bcet_ns = 1 * MS / 2;
	exec_times(&f, 7, c, 20, 0);
	RTF_ASSERT(memcmp(a, c, sizeof(a)) == 0);
}

RTF_TEST(trace_etm_resamples_measured_times)
{
	struct rtf_recset tr;
	rtf_recset_init(&tr);
	int t1 = rtf_recset_task(&tr, "t1");
	int t2 = rtf_recset_task(&tr, "t2");
	const int64_t vals[] = { 1100000, 1300000, 1700000 };
	for (int k = 0; k < 30; k++) {
		struct rtf_record r = { .task = (uint32_t)(k % 2 ? t2 : t1), .job = k / 2,
					.exec_ns = k % 2 ? 500000 : vals[(k / 2) % 3] };
		RTF_EQ_INT(rtf_recset_add(&tr, &r), 0);
	}
	struct fx f;
	double C[] = { 2, 3 }, T[] = { 10, 15 };
	fx_build(&f, 2, C, T, NULL, 1, 1000);
	struct rtf_sim_opts o = { .etm = RTF_ETM_TRACE, .trace = &tr, .seed = 3 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "rm", &o, &rs, &res);
	int seen[3] = { 0 };
	for (size_t i = 0; i < rs.n; i++) {
		const struct rtf_record *r = &rs.rec[i];
		if (r->task == 1) {
			RTF_EQ_INT(r->exec_ns, 500000);
			continue;
		}
		int hit = 0;
		for (int v = 0; v < 3; v++)
			if (r->exec_ns == vals[v]) {
				seen[v]++;
				hit = 1;
			}
		RTF_ASSERT(hit);
	}
	RTF_ASSERT(seen[0] && seen[1] && seen[2]); /* 100 draws from 3 values */
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
	/* a task the trace does not have is an error naming it */
	f.tasks[1].name = "nope";
	const struct rtf_sched_ops *ops = fx_assign(&f, "rm");
	sim = rtf_sim_create();
	struct rtf_diag d = { .msg = "" };
	RTF_CMP_INT(rtf_sim_exec(sim, &f.set, ops, &o, NULL, &res, &d), <, 0);
	RTF_HAS_STR(d.msg, "'nope'");
	rtf_sim_destroy(sim);
	rtf_recset_free(&tr);
}

RTF_TEST(bad_input_is_refused)
{
	struct fx f;
	double C[] = { 2, 3 }, T[] = { 10, 15 };
	fx_build(&f, 2, C, T, NULL, 1, 100);
	const struct rtf_sched_ops *ops = fx_assign(&f, "rm");
	struct rtf_sim *sim = rtf_sim_create();
	struct rtf_sim_result res;
	struct rtf_diag d = { .msg = "" };
	struct rtf_sim_opts o = { .etm = RTF_ETM_UNIFORM };
	RTF_CMP_INT(rtf_sim_exec(sim, &f.set, ops, &o, NULL, &res, &d), <, 0);
	RTF_HAS_STR(d.msg, "bcet");
	d.msg[0] = 0;
	f.tasks[0].wcet_ns = 0;
	o.etm = RTF_ETM_WCET;
	RTF_CMP_INT(rtf_sim_exec(sim, &f.set, ops, &o, NULL, &res, &d), <, 0);
	RTF_HAS_STR(d.msg, "wcet");
	d.msg[0] = 0;
	const struct rtf_sched_ops *other = rtf_sched_find("other");
	RTF_ASSERT(other);
	RTF_CMP_INT(rtf_sim_exec(sim, &f.set, other, &o, NULL, &res, &d), <, 0);
	RTF_HAS_STR(d.msg, "cannot be simulated");
	enum rtf_etm_kind k;
	const char *path;
	d.msg[0] = 0;
	RTF_EQ_INT(rtf_etm_parse("trace:runs/x", &k, &path, &d), 0);
	RTF_EQ_INT(k, RTF_ETM_TRACE);
	RTF_EQ_STR(path, "runs/x");
	RTF_CMP_INT(rtf_etm_parse("gauss", &k, &path, &d), <, 0);
	RTF_HAS_STR(d.msg, "gauss");
	rtf_sim_destroy(sim);
}

/* The busy-period modes the experiments use: stop at idle, stop at the first miss. */
RTF_TEST(stop_conditions)
{
	struct fx f;
	double C[] = { 2, 3 }, T[] = { 4, 6 };
	fx_build(&f, 2, C, T, NULL, 1, 1000);
	const struct rtf_sched_ops *rm = fx_assign(&f, "rm");
	struct rtf_sim *sim = rtf_sim_create();
	struct rtf_sim_result res;
	struct rtf_diag d = { .msg = "" };
	struct rtf_sim_opts o = { .stop_at_first_miss = true };
	RTF_EQ_INT(rtf_sim_exec(sim, &f.set, rm, &o, NULL, &res, &d), 0);
	RTF_ASSERT(res.stopped_at_miss);
	RTF_EQ_INT(res.end_ns, 6 * MS); /* t2#0 still has 1 ms left at its deadline 6 */
	RTF_EQ_INT(res.first_miss_ns, 6 * MS);
	/* C = 1, 1.5: the synchronous busy period is 1 + 1.5 = 2.5 */
	double C2[] = { 1, 1.5 };
	fx_build(&f, 2, C2, T, NULL, 1, 1000);
	rm = fx_assign(&f, "rm");
	struct rtf_sim_opts o2 = { .stop_at_idle = true };
	RTF_EQ_INT(rtf_sim_exec(sim, &f.set, rm, &o2, NULL, &res, &d), 0);
	RTF_EQ_INT(res.end_ns, 5 * MS / 2); /* w = 1 + 1.5 = 2.5 */
	RTF_EQ_INT(res.jobs, 2);
	struct rtf_sim_opts o3 = { .horizon_ns = 7 * MS };
	RTF_EQ_INT(rtf_sim_exec(sim, &f.set, rm, &o3, NULL, &res, &d), 0);
	RTF_ASSERT(res.truncated);
	RTF_EQ_INT(res.end_ns, 7 * MS);
	rtf_sim_destroy(sim);
}

/* Random sets: simulation of the synchronous busy period agrees with RTA (rm) and QPA
 * (edf) on every set, and the first job of each task has exactly the RTA response. */
RTF_TEST(simulation_agrees_with_analysis)
{
	struct rtf_taskgen_opts go = { .n = 6, .method = RTF_UTIL_UUNIFAST_DISCARD,
				       .dist = RTF_PERIOD_LOGUNIFORM, .period_min_ns = 1 * MS,
				       .period_max_ns = 100 * MS, .granularity_ns = 100 * 1000 };
	struct rtf_sim *sim = rtf_sim_create();
	const struct rtf_sched_ops *rm = rtf_sched_find("rm"), *edf = rtf_sched_find("edf");
	RTF_ASSERT(rm && edf);
	unsigned agree_rm = 0, agree_edf = 0, sets = 0, rm_yes = 0, rm_no = 0;
	for (unsigned step = 0; step < 6; step++) {
		go.util = 0.7 + 0.05 * step; /* up to 0.95: U = 1 has no finite busy period */
		for (unsigned j = 0; j < 40; j++, sets++) {
			uint64_t rng = rtf_seed_mix(99, step, j);
			struct rtf_gen_task g[6];
			go.constrained = j % 2;
			RTF_EQ_INT(rtf_taskgen(&go, &rng, g), 0);
			struct fx f;
			double C[6], T[6], D[6];
			for (int i = 0; i < 6; i++) {
				C[i] = (double)g[i].C / MS;
				T[i] = (double)g[i].T / MS;
				D[i] = (double)g[i].D / MS;
			}
			fx_build(&f, 6, C, T, D, 1, 1e5); /* releases during 100 s */
			for (int i = 0; i < 6; i++) { /* exact ns, not via double ms */
				f.tasks[i].wcet_ns = g[i].C;
				f.tasks[i].period_ns = g[i].T;
				f.tasks[i].deadline_ns = g[i].D;
			}
			int64_t Cs[6], Ts[6], Ds[6], R[6];
			int rank[6];
			fx_assign(&f, "rm");
			for (int i = 0; i < 6; i++) {
				Cs[i] = g[i].C;
				Ts[i] = g[i].T;
				Ds[i] = g[i].D;
				rank[i] = f.tasks[i].as.rank;
			}
			int rta = rtf_rta(6, Cs, Ts, Ds, NULL, NULL, rank, R);
			struct rtf_sim_opts o = { .stop_at_first_miss = true, .stop_at_idle = true };
			struct rtf_sim_result res;
			struct rtf_diag d = { .msg = "" };
			struct rtf_recset rs;
			rtf_recset_init(&rs);
			RTF_EQ_INT(rtf_sim_exec(sim, &f.set, rm, &o, &rs, &res, &d), 0);
			RTF_CMP_INT(res.end_ns, <, f.set.duration_ns);
			int sim_ok = res.misses == 0;
			agree_rm += sim_ok == rta;
			rm_yes += rta;
			rm_no += !rta;
			if (sim_ok && rta)
				for (unsigned i = 0; i < 6; i++)
					RTF_EQ_INT(fx_rec(&rs, i, 0)->end_ns, R[i]); /* critical instant */
			rtf_recset_free(&rs);
			fx_assign(&f, "edf");
			int qpa = rtf_qpa(6, Cs, Ts, Ds, 0, NULL, NULL);
			RTF_CMP_INT(qpa, >=, 0);
			struct rtf_sim_opts o2 = { .stop_at_first_miss = true, .stop_at_idle = true };
			RTF_EQ_INT(rtf_sim_exec(sim, &f.set, edf, &o2, NULL, &res, &d), 0);
			/* the busy period (or the miss) came before releases stopped */
			RTF_CMP_INT(res.end_ns, <, f.set.duration_ns);
			agree_edf += (res.misses == 0) == qpa;
		}
	}
	RTF_EQ_INT(agree_rm, sets);
	RTF_EQ_INT(agree_edf, sets);
	RTF_CMP_INT(rm_yes, >, 10); /* both outcomes occur, so the agreement means something */
	RTF_CMP_INT(rm_no, >, 10);
	rtf_sim_destroy(sim);
}

/* ---- the command line: simulate and experiment ---------------------------------- */

static char out[1 << 16];

/* a command line, its output into out */
#define sh(...) rtf_test_runf(out, sizeof(out), __VA_ARGS__)

/* The file at path (malloc'd), or fail naming it. */
static char *slurp(const char *path)
{
	char *b = rtf_test_slurp(path, NULL);
	if (!b)
		rtf_test_fail(__FILE__, __LINE__, "cannot open %s", path);
	return b;
}

RTF_TEST(cli_simulate_refuses_what_check_and_run_refuse)
{
	/* the kinds' own checks of their blocks (here: a controller naming no plant) are
	 * made by simulate as by check and run: no run directory for a bad set */
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir(), *src = rtf_test_srcdir();
	const char *bad = "--set tasks.controller.controller.plant=nosuch";
	RTF_EQ_INT(sh("%s check %s/configs/mixed-rm.yaml %s 2>&1", rf, src, bad), 2);
	RTF_HAS_STR(out, "mixed-rm.yaml:41: tasks.controller.controller.plant");
	RTF_EQ_INT(sh("%s simulate %s/configs/mixed-rm.yaml %s --out %s/sbad 2>&1", rf, src, bad,
		      tmp), 2);
	RTF_HAS_STR(out, "mixed-rm.yaml:41: tasks.controller.controller.plant");
	char p[512];
	snprintf(p, sizeof(p), "%s/sbad", tmp);
	RTF_ASSERT(access(p, F_OK) != 0);
}

/* --no-records: no instances.csv, and the summary counts exactly what a simulation
 * with records counts (an overloaded set: late jobs and skipped releases). */
RTF_TEST(cli_simulate_no_records_counts_the_same)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	char y[512];
	snprintf(y, sizeof(y), "%s/ov.yaml", tmp);
	FILE *f = fopen(y, "w");
	RTF_ASSERT(f);
	fputs("name: ov\nduration: 5s\nscheduler: rm\ntasks:\n"
	      "  - {name: a, kind: load, period: 10ms, wcet: 6ms, cpu: 0, load: {exec: 1ms}}\n"
	      "  - {name: b, kind: load, period: 25ms, wcet: 12ms, cpu: 0, on_overrun: skip,\n"
	      "     load: {exec: 1ms}}\n", f);
	RTF_EQ_INT(fclose(f), 0);
	RTF_EQ_INT(sh("%s simulate %s --out %s/nr1 --quiet", rf, y, tmp), 0);
	RTF_EQ_INT(sh("%s simulate %s --out %s/nr2 --quiet --no-records", rf, y, tmp), 0);
	char p[512];
	snprintf(p, sizeof(p), "%s/nr2/instances.csv", tmp);
	RTF_ASSERT(access(p, F_OK) != 0);
	struct jm a, b;
	snprintf(p, sizeof(p), "%s/nr1/summary.json", tmp);
	char *ja = slurp(p);
	snprintf(p, sizeof(p), "%s/nr2/summary.json", tmp);
	char *jb = slurp(p);
	RTF_ASSERT(jm_parse(ja, &a) && jm_parse(jb, &b));
	static const char *const top[] = { "jobs", "misses", "skipped", "elapsed_ns" };
	for (size_t k = 0; k < 4; k++)
		RTF_EQ_INT(jm_get(&b, top[k])->num, jm_get(&a, top[k])->num);
	RTF_CMP_INT(jm_get(&a, "misses")->num, >, 0);
	RTF_CMP_INT(jm_get(&a, "skipped")->num, >, 0);
	struct jm *ta = jm_get(&a, "tasks"), *tb = jm_get(&b, "tasks");
	RTF_EQ_INT(tb->n, ta->n);
	static const char *const per[] = { "jobs", "misses", "late", "skipped", "dropped_at_end",
					   "preemptions" };
	for (size_t i = 0; i < ta->n; i++) {
		for (size_t k = 0; k < 6; k++)
			RTF_EQ_INT(jm_get(&tb->items[i], per[k])->num, jm_get(&ta->items[i], per[k])->num);
		RTF_EQ_INT(jm_get(&tb->items[i], "hrts")->b, jm_get(&ta->items[i], "hrts")->b);
		RTF_EQ_INT(jm_get(&tb->items[i], "exec")->t, JM_NULL);
	}
	jm_free(&a);
	jm_free(&b);
	free(ja);
	free(jb);
}

/* --no-repeat simulates every instant: the same instances.csv byte for byte, and
 * summary.json's simulation.repeated says what the default copied (null here). */
RTF_TEST(cli_simulate_repeats_hyperperiods_unless_told_not_to)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	char p[512];
	const char *y = rtf_test_write_tmp(
		"rep.yaml", "name: rep\nduration: 2s\nscheduler: edf\ntasks:\n"
			    "  - {name: a, kind: load, period: 4ms, wcet: 1ms, load: {exec: 1ms}}\n"
			    "  - {name: b, kind: load, period: 10ms, wcet: 3ms, load: {exec: 1ms}}\n"
			    "  - {name: c, kind: load, period: 25ms, wcet: 9ms, load: {exec: 1ms}}\n");
	RTF_EQ_INT(sh("%s simulate %s --out %s/rep1 --quiet", rf, y, tmp), 0);
	RTF_EQ_INT(sh("%s simulate %s --out %s/rep2 --quiet --no-repeat", rf, y, tmp), 0);
	snprintf(p, sizeof(p), "%s/rep1/instances.csv", tmp);
	char *a = slurp(p);
	snprintf(p, sizeof(p), "%s/rep2/instances.csv", tmp);
	char *b = slurp(p);
	RTF_EQ_STR(a, b);
	RTF_CMP_INT(strlen(a), >, 500 * 20);
	free(a);
	free(b);
	snprintf(p, sizeof(p), "%s/rep1/summary.json", tmp);
	a = slurp(p);
	RTF_HAS_STR(a, "\"repeated\":{\"period_ns\":100000000,\"copies\":19}");
	free(a);
	snprintf(p, sizeof(p), "%s/rep2/summary.json", tmp);
	b = slurp(p);
	RTF_HAS_STR(b, "\"repeated\":null");
	free(b);
}

RTF_TEST(cli_simulate_writes_a_run_directory)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir(), *src = rtf_test_srcdir();
	RTF_EQ_INT(sh("%s simulate %s/configs/mixed-rm.yaml --duration 1s --out %s/s1", rf, src, tmp),
		   0);
	RTF_HAS_STR(out, "simulation written to");
	char p[512];
	snprintf(p, sizeof(p), "%s/s1/instances.csv", tmp);
	char *csv = slurp(p);
	RTF_ASSERT(!strncmp(csv, RTF_CSV_HEADER "\n", strlen(RTF_CSV_HEADER) + 1));
	snprintf(p, sizeof(p), "%s/s1/summary.json", tmp);
	char *js = slurp(p);
	struct jm doc;
	RTF_ASSERT(jm_parse(js, &doc));
	RTF_EQ_STR(jm_get(&doc, "mode")->str, "simulate");
	RTF_EQ_INT(jm_get(&doc, "real_time")->b, 0);
	RTF_EQ_INT(jm_get(&doc, "duration_ns")->num, RTF_NS_PER_S);
	struct jm *tasks = jm_get(&doc, "tasks");
	RTF_CMP_INT(tasks->n, >, 0);
	RTF_EQ_INT(jm_get(&tasks->items[0], "preemptions")->t, JM_NUM);
	RTF_EQ_INT(jm_get(&tasks->items[0], "migrations")->t, JM_NUM);
	RTF_EQ_STR(jm_get(jm_get(&doc, "simulation"), "etm")->str, "wcet");
	/* every job of the CSV is counted in the summary */
	size_t rows = 0;
	for (char *c = csv; *c; c++)
		rows += *c == '\n';
	RTF_EQ_INT(jm_get(&doc, "jobs")->num, rows - 1);
	jm_free(&doc);
	/* the analyses read it like a run */
	RTF_EQ_INT(sh("%s tcc %s/s1 --json", rf, tmp), 0);
	/* config.yaml is the resolved set, loadable again, with the simulated duration */
	RTF_EQ_INT(sh("%s check %s/s1/config.yaml --json", rf, tmp), 0);
	RTF_HAS_STR(out, "\"duration_ns\":1000000000");
	/* an existing directory is kept without --force */
	RTF_EQ_INT(sh("%s simulate %s/configs/mixed-rm.yaml --out %s/s1", rf, src, tmp), 2);
	RTF_EQ_INT(sh("%s simulate %s/configs/mixed-rm.yaml --out %s/s1 --force --quiet", rf, src,
		      tmp),
		   0);
	free(csv);
	free(js);
}

RTF_TEST(cli_simulate_seeds_and_models)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	RTF_EQ_INT(sh("%s taskgen --tasks 5 --util 0.8 --bcet-ratio 0.3 --periods "
		      "loguniform:1ms-20ms --duration 2s --output %s/set.yaml",
		      rf, tmp),
		   0);
	const char *q = "--quiet --etm uniform";
	RTF_EQ_INT(sh("%s simulate %s/set.yaml %s --seed 5 --out %s/a", rf, tmp, q, tmp), 0);
	RTF_EQ_INT(sh("%s simulate %s/set.yaml %s --seed 5 --out %s/b", rf, tmp, q, tmp), 0);
	RTF_EQ_INT(sh("%s simulate %s/set.yaml %s --seed 6 --out %s/c", rf, tmp, q, tmp), 0);
	RTF_EQ_INT(sh("cmp %s/a/instances.csv %s/b/instances.csv", tmp, tmp), 0);
	RTF_EQ_INT(sh("cmp -s %s/a/instances.csv %s/c/instances.csv", tmp, tmp), 1);
	/* replay the measured (here: simulated) execution times under edf */
	RTF_EQ_INT(sh("%s simulate %s/set.yaml --quiet --scheduler edf --etm trace:%s/a "
		      "--out %s/d",
		      rf, tmp, tmp, tmp),
		   0);
	/* llf is simulation-only, but simulates */
	RTF_EQ_INT(sh("%s simulate %s/set.yaml --quiet --scheduler llf --out %s/e", rf, tmp, tmp),
		   0);
	/* bad input: exit 2 and a message naming the problem */
	RTF_EQ_INT(sh("%s simulate %s/set.yaml --etm gauss", rf, tmp), 2);
	RTF_HAS_STR(out, "gauss");
	RTF_EQ_INT(sh("%s simulate %s/set.yaml --scheduler other --out %s/f", rf, tmp, tmp), 2);
	RTF_HAS_STR(out, "cannot be simulated");
	RTF_EQ_INT(sh("%s simulate %s/set.yaml --etm trace:%s/nonexistent", rf, tmp, tmp), 2);
	RTF_EQ_INT(sh("%s simulate %s/set.yaml --duration 10", rf, tmp), 2);
	RTF_EQ_INT(sh("%s simulate", rf), 2);
	RTF_EQ_INT(sh("%s simulate --help", rf), 0);
	RTF_HAS_STR(out, "EXAMPLES");
}

/* Column `name` of the CSV row for utilization `u` (as printed). */
static long csv_count(const char *csv, const char *name, const char *u)
{
	const char *hdr = strstr(csv, "utilization,");
	RTF_ASSERT(hdr);
	int col = -1, c = 0;
	size_t nl = strlen(name);
	for (const char *p = hdr; *p && *p != '\n'; c++) {
		const char *e = p;
		while (*e && *e != ',' && *e != '\n')
			e++;
		if ((size_t)(e - p) == nl && !strncmp(p, name, nl))
			col = c;
		p = *e == ',' ? e + 1 : e;
	}
	if (col < 0)
		rtf_test_fail(__FILE__, __LINE__, "no column %s", name);
	char key[64];
	snprintf(key, sizeof(key), "\n%s,", u);
	const char *row = strstr(hdr, key);
	if (!row)
		rtf_test_fail(__FILE__, __LINE__, "no row %s", u);
	row++;
	for (int k = 0; k < col; k++)
		row = strchr(row, ',') + 1;
	return strtol(row, NULL, 10);
}

RTF_TEST(cli_experiment_deterministic_threads_and_shards)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	const char *args = "--sets 40 --util 0.6:0.95:0.05 --seed 3 --deadlines constrained "
			   "--tests rm-ll,rm-hyperbolic,rm-rta,dm-rta,sim-dm,edf,sim-edf,sim-llf "
			   "--quiet";
	RTF_EQ_INT(sh("OMP_NUM_THREADS=1 %s experiment %s --out %s/t1.csv", rf, args, tmp), 0);
	RTF_EQ_INT(sh("OMP_NUM_THREADS=2 %s experiment %s --out %s/t2.csv", rf, args, tmp), 0);
	RTF_EQ_INT(sh("cmp %s/t1.csv %s/t2.csv", tmp, tmp), 0);
	RTF_EQ_INT(sh("%s experiment %s --threads 2 > %s/t3.csv", rf, args, tmp), 0);
	RTF_EQ_INT(sh("cmp %s/t1.csv %s/t3.csv", tmp, tmp), 0);
	for (int i = 0; i < 3; i++)
		RTF_EQ_INT(sh("%s experiment %s --shard %d/3 --out %s/p%d.csv", rf, args, i, tmp, i),
			   0);
	RTF_EQ_INT(sh("%s experiment merge %s/p1.csv %s/p2.csv %s/p0.csv --out %s/m.csv", rf, tmp,
		      tmp, tmp, tmp),
		   0);
	RTF_EQ_INT(sh("cmp %s/t1.csv %s/m.csv", tmp, tmp), 0);
	/* a missing or repeated slice, or a slice of another experiment, is refused */
	RTF_EQ_INT(sh("%s experiment merge %s/p0.csv %s/p1.csv", rf, tmp, tmp), 2);
	RTF_EQ_INT(sh("%s experiment merge %s/p0.csv %s/p1.csv %s/p1.csv", rf, tmp, tmp, tmp), 2);
	RTF_EQ_INT(sh("%s experiment %s --shard 2/3 --seed 4 --out %s/q2.csv && %s experiment "
		      "merge %s/p0.csv %s/p1.csv %s/q2.csv",
		      rf, args, tmp, rf, tmp, tmp, tmp),
		   2);
	RTF_HAS_STR(out, "parameters differ");
	RTF_EQ_INT(sh("%s experiment merge %s/t1.csv", rf, tmp), 2); /* not a shard */

	/* the simulations agree with the exact analyses they should agree with */
	char *csv = slurp(strcat(strcpy((char[512]){ 0 }, tmp), "/t1.csv"));
	const char *us[] = { "0.6", "0.7", "0.8", "0.9", "0.95" };
	long varied = 0;
	for (int k = 0; k < 5; k++) {
		RTF_EQ_INT(csv_count(csv, "sim-dm_accepted", us[k]),
			   csv_count(csv, "dm-rta_accepted", us[k]));
		RTF_EQ_INT(csv_count(csv, "sim-edf_accepted", us[k]),
			   csv_count(csv, "edf_accepted", us[k]));
		RTF_EQ_INT(csv_count(csv, "sim-llf_accepted", us[k]), /* LLF is optimal too */
			   csv_count(csv, "edf_accepted", us[k]));
		/* dominance: LL <= hyperbolic <= RTA(rm) <= EDF */
		RTF_CMP_INT(csv_count(csv, "rm-ll_accepted", us[k]), <=,
			    csv_count(csv, "rm-hyperbolic_accepted", us[k]));
		RTF_CMP_INT(csv_count(csv, "rm-hyperbolic_accepted", us[k]), <=,
			    csv_count(csv, "rm-rta_accepted", us[k]));
		RTF_CMP_INT(csv_count(csv, "rm-rta_accepted", us[k]), <=,
			    csv_count(csv, "edf_accepted", us[k]));
		RTF_CMP_INT(csv_count(csv, "dm-rta_accepted", us[k]), >=,
			    csv_count(csv, "rm-rta_accepted", us[k])); /* DM optimal for D <= T */
		varied += csv_count(csv, "edf_accepted", us[k]) != 40;
	}
	RTF_CMP_INT(varied, >, 0);
	free(csv);

	/* the plot script (and the SVG, with gnuplot) */
	RTF_EQ_INT(sh("%s experiment --sets 5 --util 0.5:0.7:0.1 --quiet --out %s/x.csv "
		      "--plot %s/x.svg",
		      rf, tmp, tmp),
		   0);
	RTF_EQ_INT(sh("grep -c \"with linespoints\" %s/x.gp", tmp), 0);
	RTF_HAS_STR(out, "6");
	/* undecided sets are marked, not drawn as 0: at U = 1 the simulations stop at
	 * their horizon (every sim-edf set undecided): the data row holds sim-edf's
	 * ratio 0 and its bar from 0 up to 1, edf-qpa's marks NaN (none) */
	RTF_EQ_INT(sh("%s experiment --sets 10 --util 1 --tests sim-edf,edf-qpa --threads 1 --quiet "
		      "--out %s/u.csv --plot %s/u.svg && grep -c \"yerrorbars.*sim-edf: undecided\" "
		      "%s/u.gp && grep -c \"^1 0.000000 [0-9.]* 0.000000 1.000000 NaN NaN$\" %s/u.gp",
		      rf, tmp, tmp, tmp, tmp),
		   0);
	RTF_HAS_STR(out, "1\n1\n");
	RTF_EQ_INT(sh("grep -c \"edf-qpa: undecided\" %s/u.gp", tmp), 1); /* QPA decided all */
	/* the documented Slurm script, in its local mode (GNU parallel or a loop) */
	RTF_EQ_INT(sh("OUT=%s/sl ARGS='--sets 20 --util 0.6:0.9:0.1 --seed 2' RTFRAME=%s "
		      "bash %s/bench/slurm-experiment.sh local 3 && %s experiment --sets 20 "
		      "--util 0.6:0.9:0.1 --seed 2 --quiet --out %s/sl/full.csv && "
		      "cmp %s/sl/full.csv %s/sl/acc.csv",
		      tmp, rf, rtf_test_srcdir(), rf, tmp, tmp, tmp),
		   0);
	/* bad input */
	RTF_EQ_INT(sh("%s experiment --tests rm-qpa", rf), 2);
	RTF_HAS_STR(out, "not an EDF scheduler");
	RTF_EQ_INT(sh("%s experiment --tests nosuch-rta", rf), 2);
	RTF_EQ_INT(sh("%s experiment --tests other", rf), 2);
	RTF_EQ_INT(sh("%s experiment --util 1:0.5:0.1", rf), 2);
	RTF_EQ_INT(sh("%s experiment --shard 3/3", rf), 2);
	RTF_EQ_INT(sh("%s experiment --help", rf), 0);
	RTF_HAS_STR(out, "SYNOPSIS");
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
