/* test_sim_mp.c - the multiprocessor policies in the simulator, job by job on
 * small sets worked out by hand (times in ms, 2 CPUs): global EDF (edf unpinned),
 * global fixed priorities (gfp), partitioned EDF (pedf) and partitioned fixed
 * priorities (rm with partition:), EDZL (edzl) and PD2 Pfair (pd2), each placed by
 * the plugin's assign op; and the refusals of the simulation-only ones by `run`.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fx_sim.h"
#include "fx_taskset.h"
#include "rtf_analysis.h"
#include "rtf_sched.h"
#include "rtf_sim.h"
#include "rtf_test.h"
#include "rtf_time.h"

/* Dhall's effect under global EDF: C = 2, 2, 9, T = D = 10. Equal deadlines go by
 * task order: t1, t2 take cpu 0 and 1 in 0-2, t3 gets cpu 0 at 2 and ends at 11 > 10. */
RTF_TEST(global_edf_dhall)
{
	struct fx f;
	double C[] = { 2, 2, 9 }, T[] = { 10, 10, 10 };
	fx_build(&f, 3, C, T, NULL, 2, 10);
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "edf", NULL, &rs, &res);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 0, 2, 1);
	JOB(&rs, 2, 0, 0, 2, 11, 0);
	RTF_EQ_INT(res.misses, 1);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* (C, T) = (2, 5), (2, 5), (4, 10), 10 ms.
 * gfp (RM, t1 > t2 > t3): 0-2 t1 cpu 0, t2 cpu 1 | 2 t3 on cpu 0 | 5 t1#1 takes the
 * idle cpu 1, t2#1 preempts t3 (the lowest running) on cpu 0 | 7 both end, t3
 * resumes on cpu 0 (its last CPU) and ends at 8: the fp-rta-bc bound R_3 = 8.
 * edf: at 5 t1#1 takes cpu 1; t2#1 (deadline 10) does not preempt t3 (deadline 10:
 * equal keys never preempt), t3 ends at 6 and t2#1 runs 6-8 on cpu 0. */
RTF_TEST(global_fp_vs_global_edf)
{
	struct fx f;
	double C[] = { 2, 2, 4 }, T[] = { 5, 5, 10 };
	fx_build(&f, 3, C, T, NULL, 2, 10);
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "gfp", NULL, &rs, &res);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 0, 2, 1);
	JOB(&rs, 2, 0, 0, 2, 8, 0);
	JOB(&rs, 0, 1, 5, 5, 7, 1);
	JOB(&rs, 1, 1, 5, 5, 7, 0);
	RTF_EQ_INT(res.task[2].preemptions, 1);
	RTF_EQ_INT(res.migrations, 0);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	fx_build(&f, 3, C, T, NULL, 2, 10);
	sim = fx_simulate(&f, "edf", NULL, &rs, &res);
	JOB(&rs, 2, 0, 0, 2, 6, 0);
	JOB(&rs, 0, 1, 5, 5, 7, 1);
	JOB(&rs, 1, 1, 5, 6, 8, 0);
	RTF_EQ_INT(res.preemptions, 0);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* pedf, first-fit by decreasing utilization: t1 (3, 4) -> cpu 0, t2 (3, 4) -> cpu 1
 * (0.75 + 0.75 > 1), t3 (1, 4) -> cpu 0 (1.0). cpu 0: equal deadlines by task order,
 * t1 0-3, t3 3-4; cpu 1: t2 0-3. Every deadline met, no migration; on one CPU the
 * set (U = 1.75) fails, per CPU both EDF tests pass. */
RTF_TEST(partitioned_edf_first_fit)
{
	struct fx f;
	double C[] = { 3, 3, 1 }, T[] = { 4, 4, 4 };
	fx_build(&f, 3, C, T, NULL, 2, 4);
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "pedf", NULL, &rs, &res);
	RTF_EQ_INT(f.tasks[0].as.cpu, 0);
	RTF_EQ_INT(f.tasks[1].as.cpu, 1);
	RTF_EQ_INT(f.tasks[2].as.cpu, 0);
	JOB(&rs, 0, 0, 0, 0, 3, 0);
	JOB(&rs, 2, 0, 0, 3, 4, 0);
	JOB(&rs, 1, 0, 0, 0, 3, 1);
	RTF_EQ_INT(res.misses, 0);
	RTF_EQ_INT(res.migrations, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	struct rtf_check_report rep;
	RTF_EQ_INT(rtf_analysis_run(&f.set, rtf_sched_find("pedf"), &rep), 0);
	unsigned qpa = 0;
	for (unsigned i = 0; i < rep.n_tests; i++)
		if (!strcmp(rep.tests[i].name, "qpa")) {
			RTF_EQ_STR(rtf_verdict_name(rep.tests[i].verdict), "pass");
			qpa++;
		}
	RTF_EQ_INT(qpa, 2);
	RTF_EQ_STR(rtf_schedulable_name(rep.schedulable), "yes");
	rtf_check_report_free(&rep);

	/* one CPU: the placement itself refuses the set, naming the task and loads */
	fx_build(&f, 3, C, T, NULL, 1, 4);
	struct rtf_sched_ctx ctx = { .set = &f.set };
	struct rtf_diag d = { .msg = "" };
	f.set.scheduler = "pedf";
	RTF_EQ_INT(rtf_sched_assign(rtf_sched_find("pedf"), &f.set, &ctx, &d), RTF_E_UNSCHED);
	RTF_HAS_STR(d.msg, "tasks.t2: partition first-fit: utilization 0.750 fits on no CPU");
}

/* rm with partition: worst-fit: utilizations 0.5, 0.5, 0.125 -> t1 cpu 0, t2 cpu 1
 * (least loaded), t3 cpu 0 (tie: the first). cpu 0: t1 0-2, t3 2-3, t1#1 4-6;
 * cpu 1: t2 0-2, t2#1 4-6. */
RTF_TEST(partitioned_fp_worst_fit)
{
	struct fx f;
	double C[] = { 2, 2, 1 }, T[] = { 4, 4, 8 };
	fx_build(&f, 3, C, T, NULL, 2, 8);
	f.set.partition = "worst-fit";
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "rm", NULL, &rs, &res);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 2, 0, 0, 2, 3, 0);
	JOB(&rs, 0, 1, 4, 4, 6, 0);
	JOB(&rs, 1, 0, 0, 0, 2, 1);
	JOB(&rs, 1, 1, 4, 4, 6, 1);
	RTF_EQ_INT(res.misses, 0);
	RTF_EQ_INT(res.migrations, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* A Dhall-like set: a, b (C = 2, T = 10) and h (C = 10, T = 11) on 2 CPUs, U = 1.31.
 * Global EDF: a, b (deadline 10) take both CPUs in 0-2, h (deadline 11) starts at 2
 * and ends at 12 > 11.
 * EDZL: h's laxity 11 - 0 - 10 = 1 reaches zero at 1 while it waits; it displaces
 * the running job with the largest key (a and b tie at deadline 10: b, the later in
 * the set) on cpu 1 and runs 1-11, meeting its deadline. a ends at 2 on cpu 0, b
 * resumes there (a migration) and ends at 3. At 10, a#1 takes the idle cpu 0 (10-12),
 * b#1 waits for h, which ends at 11, and runs 11-13 on cpu 1. */
RTF_TEST(edzl_schedules_a_dhall_set_global_edf_misses)
{
	struct fx f;
	double C[] = { 2, 2, 10 }, T[] = { 10, 10, 11 };
	fx_build(&f, 3, C, T, NULL, 2, 11);
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "edf", NULL, &rs, &res);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 0, 2, 1);
	JOB(&rs, 2, 0, 0, 2, 12, 0);
	RTF_EQ_INT(res.task[2].misses, 1);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	fx_build(&f, 3, C, T, NULL, 2, 11);
	sim = fx_simulate(&f, "edzl", NULL, &rs, &res);
	RTF_EQ_INT(rs.n, 5);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 0, 3, 0);
	JOB(&rs, 2, 0, 0, 1, 11, 1);
	JOB(&rs, 0, 1, 10, 10, 12, 0);
	JOB(&rs, 1, 1, 10, 11, 13, 1);
	RTF_EQ_INT(res.task[1].preemptions, 1);
	RTF_EQ_INT(res.task[1].migrations, 1);
	RTF_EQ_INT(res.preemptions, 1);
	RTF_EQ_INT(res.migrations, 1);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	/* over the hyperperiod (110 ms): no miss under edzl, h misses under edf */
	fx_build(&f, 3, C, T, NULL, 2, 110);
	sim = fx_simulate(&f, "edzl", NULL, &rs, &res);
	RTF_EQ_INT(res.jobs, 32);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
	fx_build(&f, 3, C, T, NULL, 2, 110);
	sim = fx_simulate(&f, "edf", NULL, &rs, &res);
	RTF_CMP_INT(res.task[2].misses, >, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* One CPU, C = D: the job starts at zero laxity and is promoted at its release: b
 * (C = 3, D = T = 3, deadline 3) goes before a (C = 1, D = T = 2, deadline 2), which
 * EDF would run first; a then misses (ends at 4 > 2). Under edf b misses instead. */
RTF_TEST(edzl_promotes_at_release_when_laxity_is_zero)
{
	struct fx f;
	double C[] = { 1, 3 }, T[] = { 2, 3 };
	fx_build(&f, 2, C, T, NULL, 1, 1);
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "edzl", NULL, &rs, &res);
	JOB(&rs, 1, 0, 0, 0, 3, 0);
	JOB(&rs, 0, 0, 0, 3, 4, 0);
	RTF_EQ_INT(res.task[0].misses, 1);
	RTF_EQ_INT(res.task[1].misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* check for edzl: the global EDF tests, said to hold by dominance, and no response
 * bounds (global EDF's are not edzl's). The set passes gfb: densities 0.2, 0.2, 0.2
 * sum to 0.6 <= 2 - 0.2. */
RTF_TEST(edzl_check_uses_the_global_edf_tests)
{
	struct fx f;
	double C[] = { 2, 2, 2 }, T[] = { 10, 10, 10 };
	fx_build(&f, 3, C, T, NULL, 2, 10);
	const struct rtf_sched_ops *ops = fx_assign(&f, "edzl");
	struct rtf_check_report rep;
	RTF_EQ_INT(rtf_analysis_run(&f.set, ops, &rep), 0);
	int gfb = 0;
	for (unsigned i = 0; i < rep.n_tests; i++)
		if (!strcmp(rep.tests[i].name, "gfb")) {
			gfb = 1;
			RTF_EQ_STR(rtf_verdict_name(rep.tests[i].verdict), "pass");
			RTF_HAS_STR(rep.tests[i].detail, "edzl dominates global EDF");
		}
	RTF_EQ_INT(gfb, 1);
	RTF_EQ_STR(rtf_schedulable_name(rep.schedulable), "yes");
	for (unsigned i = 0; i < 3; i++)
		RTF_EQ_INT(rep.response_ns[i], RTF_RESPONSE_NA);
	rtf_check_report_free(&rep);
}

/* PD2's group deadline, closed form (sim_pfair.c), against its definition
 * (Anderson & Srinivasan): the earliest t >= d(T_i) with t = d(T_k) and b(T_k) = 0,
 * or t + 1 = d(T_k) and |w(T_k)| = 3, for some k >= i; for every heavy weight e/p
 * with p < 40 and the subtasks of three jobs. */
RTF_TEST(pd2_group_deadline_matches_its_definition)
{
	unsigned n = 0;
	for (int64_t p = 2; p < 40; p++)
		for (int64_t e = (p + 1) / 2; e < p; e++)
			for (int64_t i = 1; i <= 3 * e; i++) {
				int64_t r, d, gd, want = -1;
				int b;
				rtf__pfair_window(e, p, i, &r, &d, &b, &gd);
				for (int64_t k = i; want < 0; k++) {
					int64_t rk, dk;
					int bk;
					rtf__pfair_window(e, p, k, &rk, &dk, &bk, NULL);
					if (bk == 0)
						want = dk;
					else if (dk - rk == 3 && dk - 1 >= d)
						want = dk - 1;
				}
				if (gd != want)
					rtf_test_fail(__FILE__, __LINE__,
						      "w = %lld/%lld, i = %lld: D = %lld, want %lld",
						      (long long)e, (long long)p, (long long)i,
						      (long long)gd, (long long)want);
				n++;
			}
	RTF_CMP_INT(n, >, 5000);
	/* windows of weight 2/3: [0,2) b=1, [1,3) b=0, [3,5) b=1; light tasks: D = 0 */
	int64_t r, d, gd;
	int b;
	rtf__pfair_window(2, 3, 1, &r, &d, &b, &gd);
	RTF_EQ_INT(r, 0);
	RTF_EQ_INT(d, 2);
	RTF_EQ_INT(b, 1);
	RTF_EQ_INT(gd, 3);
	rtf__pfair_window(2, 3, 2, &r, &d, &b, &gd);
	RTF_EQ_INT(r, 1);
	RTF_EQ_INT(d, 3);
	RTF_EQ_INT(b, 0);
	RTF_EQ_INT(gd, 3);
	rtf__pfair_window(2, 3, 3, &r, &d, &b, &gd);
	RTF_EQ_INT(r, 3);
	RTF_EQ_INT(d, 5);
	RTF_EQ_INT(b, 1);
	RTF_EQ_INT(gd, 6);
	rtf__pfair_window(1, 3, 1, &r, &d, &b, &gd);
	RTF_EQ_INT(r, 0);
	RTF_EQ_INT(d, 3);
	RTF_EQ_INT(b, 0);
	RTF_EQ_INT(gd, 0);
}

/* Three tasks C = 2, T = D = 3 on 2 CPUs: U = 2 = m. Quantum 1 ms (the gcd), weight
 * 2/3, subtask windows as above.
 * Quantum 0: t1, t2, t3 all have T_1 (d 2, b 1, D 3): by index t1 (cpu 0), t2 (cpu 1).
 * Quantum 1: t3's T_1 (d 2) first, then t1's and t2's T_2 (d 3, b 0) by index: t1
 *   stays on cpu 0, t3 takes cpu 1; t2 is taken off unfinished (a preemption).
 * Quantum 2: t2's and t3's T_2: t3 stays on cpu 1, t2 takes cpu 0 (a migration).
 * t1 ends at 2 on cpu 0, t2 at 3 on cpu 0, t3 (start 1) at 3 on cpu 1. Global EDF
 * misses: t1, t2 run 0-2, t3 2-4 > 3. Over 30 ms pd2 misses nothing. */
RTF_TEST(pd2_schedules_full_utilization_in_quanta)
{
	struct fx f;
	double C[] = { 2, 2, 2 }, T[] = { 3, 3, 3 };
	fx_build(&f, 3, C, T, NULL, 2, 3);
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "pd2", NULL, &rs, &res);
	RTF_EQ_INT(rs.n, 3);
	JOB(&rs, 0, 0, 0, 0, 2, 0);
	JOB(&rs, 1, 0, 0, 0, 3, 0);
	JOB(&rs, 2, 0, 0, 1, 3, 1);
	RTF_EQ_INT(res.task[0].preemptions, 0);
	RTF_EQ_INT(res.task[1].preemptions, 1);
	RTF_EQ_INT(res.task[1].migrations, 1);
	RTF_EQ_INT(res.task[2].preemptions, 0);
	RTF_EQ_INT(res.task[2].migrations, 0);
	RTF_EQ_INT(res.misses, 0);
	RTF_EQ_INT(res.events, 3); /* three busy quanta */
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	fx_build(&f, 3, C, T, NULL, 2, 30);
	sim = fx_simulate(&f, "pd2", NULL, &rs, &res);
	RTF_EQ_INT(res.jobs, 30);
	RTF_EQ_INT(res.misses, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
	fx_build(&f, 3, C, T, NULL, 2, 30);
	sim = fx_simulate(&f, "edf", NULL, &rs, &res);
	JOB(&rs, 2, 0, 0, 2, 4, 0);
	RTF_CMP_INT(res.misses, >, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);

	/* check: the exact Pfair bound, U = 2 <= m = 2 */
	fx_build(&f, 3, C, T, NULL, 2, 30);
	const struct rtf_sched_ops *ops = fx_assign(&f, "pd2");
	struct rtf_check_report rep;
	RTF_EQ_INT(rtf_analysis_run(&f.set, ops, &rep), 0);
	RTF_EQ_INT(rep.n_tests, 1);
	RTF_EQ_STR(rep.tests[0].name, "pfair-utilization");
	RTF_EQ_STR(rtf_verdict_name(rep.tests[0].verdict), "pass");
	RTF_EQ_STR(rtf_schedulable_name(rep.schedulable), "yes");
	rtf_check_report_free(&rep);
	/* one more task: U = 2.67 > 2, the test fails */
	double C4[] = { 2, 2, 2, 2 }, T4[] = { 3, 3, 3, 3 };
	fx_build(&f, 4, C4, T4, NULL, 2, 30);
	ops = fx_assign(&f, "pd2");
	RTF_EQ_INT(rtf_analysis_run(&f.set, ops, &rep), 0);
	RTF_EQ_STR(rtf_verdict_name(rep.tests[0].verdict), "fail");
	RTF_EQ_STR(rtf_schedulable_name(rep.schedulable), "no");
	rtf_check_report_free(&rep);
}

/* A light and a heavy task with offsets: t1 (C 1, T 4, weight 1/4, offset 2) and t2
 * (C 3, T 4, weight 3/4) on one CPU, U = 1: quantum 1 ms. t2's windows [0,2) [1,3)
 * [2,4); t1's first window [2,6). q0 t2, q1 t2, q2: t2's T_3 (d 4) before t1's T_1
 * (d 6): t2 ends at 3, t1 runs q3 and ends at 4. No miss over 40 ms. */
RTF_TEST(pd2_offsets_and_light_tasks)
{
	struct fx f;
	double C[] = { 1, 3 }, T[] = { 4, 4 };
	fx_build(&f, 2, C, T, NULL, 1, 4);
	f.tasks[0].offset_ns = 2 * MS;
	struct rtf_recset rs;
	struct rtf_sim_result res;
	struct rtf_sim *sim = fx_simulate(&f, "pd2", NULL, &rs, &res);
	JOB(&rs, 1, 0, 0, 0, 3, 0);
	JOB(&rs, 0, 0, 2, 3, 4, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
	fx_build(&f, 2, C, T, NULL, 1, 40);
	f.tasks[0].offset_ns = 2 * MS;
	sim = fx_simulate(&f, "pd2", NULL, &rs, &res);
	RTF_EQ_INT(res.misses, 0);
	RTF_EQ_INT(res.jobs, 20);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

RTF_TEST(pd2_refuses_what_it_cannot_schedule)
{
	struct fx f;
	double C[] = { 1, 1 }, T[] = { 4, 4 }, D[] = { 4, 3 };
	fx_build(&f, 2, C, T, D, 2, 4);
	f.set.scheduler = "pd2";
	struct rtf_sched_ctx ctx = { .set = &f.set };
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_sched_assign(rtf_sched_find("pd2"), &f.set, &ctx, &d), -EINVAL);
	RTF_HAS_STR(d.msg, "tasks.t2.deadline: pd2 schedules implicit deadlines only");
	fx_build(&f, 2, C, T, NULL, 2, 4);
	f.tasks[1].cpu = 1;
	d.msg[0] = 0;
	RTF_EQ_INT(rtf_sched_assign(rtf_sched_find("pd2"), &f.set, &ctx, &d), -EINVAL);
	RTF_HAS_STR(d.msg, "tasks.t2.cpu");
	/* measured execution times do not fit a Pfair schedule */
	fx_build(&f, 2, C, T, NULL, 2, 4);
	const struct rtf_sched_ops *ops = fx_assign(&f, "pd2");
	struct rtf_sim *sim = rtf_sim_create();
	struct rtf_recset tr;
	rtf_recset_init(&tr);
	struct rtf_sim_opts o = { .etm = RTF_ETM_TRACE, .trace = &tr };
	struct rtf_sim_result res;
	d.msg[0] = 0;
	RTF_CMP_INT(rtf_sim_exec(sim, &f.set, ops, &o, NULL, &res, &d), <, 0);
	RTF_HAS_STR(d.msg, "--etm wcet or uniform");
	rtf_sim_destroy(sim);
	rtf_recset_free(&tr);
}

/* --etm uniform: a job shorter than its wcet ends inside its quantum and leaves the
 * rest of it idle. t1: C = 2, bcet 1, T = 4, so the quantum is 2 ms and each job has
 * one subtask, window [4k, 4k + 4): it runs at its arrival and ends exec_ns later. */
RTF_TEST(pd2_early_completion_ends_inside_the_quantum)
{
	struct fx f;
	double C[] = { 2 }, T[] = { 4 };
	fx_build(&f, 1, C, T, NULL, 1, 40);
	f.tasks[0].bcet_ns = 1 * MS;
	const struct rtf_sched_ops *ops = fx_assign(&f, "pd2");
	struct rtf_sim *sim = rtf_sim_create();
	struct rtf_diag d = { .msg = "" };
	struct rtf_sim_opts o = { .etm = RTF_ETM_UNIFORM, .seed = 7 };
	struct rtf_recset rs;
	struct rtf_sim_result res;
	rtf_recset_init(&rs);
	RTF_EQ_INT(rtf_sim_exec(sim, &f.set, ops, &o, &rs, &res, &d), 0);
	RTF_EQ_INT(rs.n, 10);
	int shorter = 0;
	for (size_t i = 0; i < rs.n; i++) {
		const struct rtf_record *r = &rs.rec[i];
		RTF_EQ_INT(r->start_ns, r->arrival_ns);
		RTF_EQ_INT(r->end_ns, r->start_ns + r->exec_ns);
		RTF_CMP_INT(r->exec_ns, >=, 1 * MS);
		RTF_CMP_INT(r->exec_ns, <=, 2 * MS);
		shorter += r->exec_ns < 2 * MS;
	}
	RTF_CMP_INT(shorter, >, 0);
	rtf_recset_free(&rs);
	rtf_sim_destroy(sim);
}

/* Sporadic arrivals and bodies with locks go to the body simulator, which has
 * neither the zero-laxity rule nor Pfair quanta: both policies refuse such a set,
 * naming the task. */
RTF_TEST(edzl_and_pd2_refuse_sets_for_the_body_simulator)
{
	const char *sched[] = { "edzl", "pd2" };
	for (unsigned k = 0; k < 2; k++) {
		struct fx f;
		double C[] = { 1, 1 }, T[] = { 4, 4 };
		fx_build(&f, 2, C, T, NULL, 1, 8);
		f.tasks[1].arrival = RTF_ARRIVAL_SPORADIC;
		const struct rtf_sched_ops *ops = fx_assign(&f, sched[k]);
		struct rtf_sim *sim = rtf_sim_create();
		struct rtf_diag d = { .msg = "" };
		struct rtf_sim_opts o = { 0 };
		struct rtf_sim_result res;
		RTF_EQ_INT(rtf_sim_exec(sim, &f.set, ops, &o, NULL, &res, &d), RTF_E_NOTSUP);
		RTF_HAS_STR(d.msg, "tasks.t2: scheduler");
		RTF_HAS_STR(d.msg, "cannot simulate task bodies");
		rtf_sim_destroy(sim);
	}
}

/* ---- the command line ------------------------------------------------------ */

static char out[1 << 16];

/* a command line, its output into out */
#define sh(...) rtf_test_runf(out, sizeof(out), __VA_ARGS__)

/* edzl and pd2 simulate; run (and compare, which runs) refuse them before anything
 * starts, naming the scheduler and the line of `scheduler:`, exit 2. */
RTF_TEST(cli_run_refuses_the_simulation_only_policies)
{
	const char *rf = rtf_test_rtframe(), *tmp = rtf_test_tmpdir();
	char p[512];
	snprintf(p, sizeof(p), "%s/set.yaml", tmp);
	FILE *f = fopen(p, "w");
	RTF_ASSERT(f);
	fputs("name: mp\nduration: 30ms\nscheduler: edzl\ncpus: [0, 1]\ntasks:\n"
	      "  - {name: a, kind: load, period: 3ms, wcet: 2ms, load: {exec: 2ms}}\n"
	      "  - {name: b, kind: load, period: 3ms, wcet: 2ms, load: {exec: 2ms}}\n"
	      "  - {name: c, kind: load, period: 3ms, wcet: 2ms, load: {exec: 2ms}}\n",
	      f);
	fclose(f);
	const char *sched[] = { "edzl", "pd2" };
	for (unsigned k = 0; k < 2; k++) {
		RTF_EQ_INT(sh("%s simulate %s --scheduler %s --quiet --out %s/s-%s", rf, p,
			      sched[k], tmp, sched[k]),
			   0);
		RTF_EQ_INT(sh("%s run %s --scheduler %s --out %s/r-%s", rf, p, sched[k], tmp,
			      sched[k]),
			   2);
		char want[128];
		snprintf(want, sizeof(want), ":3: scheduler '%s' is simulation-only", sched[k]);
		RTF_HAS_STR(out, want);
		RTF_EQ_INT(sh("%s compare %s --schedulers %s", rf, p, sched[k]), 2);
		RTF_HAS_STR(out, "simulation-only");
	}
	RTF_EQ_INT(sh("%s check %s --scheduler pd2", rf, p), 0);
	RTF_HAS_STR(out, "pfair-utilization");
	RTF_HAS_STR(out, "schedulable: yes");
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
