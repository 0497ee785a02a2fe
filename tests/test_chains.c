/* test_chains.c - cause-effect chains end to end: the `chains:` block (validation with
 * FILE:LINE and exit 2, a round trip through config.yaml), data age and reaction time
 * on a small simulated schedule computed by hand job by job, the check bounds at or
 * above every simulated value of the shipped closed loop over a sweep of its load and
 * every measured value of a real run, and chains.csv identical between a run
 * directory and `export --chains` of its trace; the origin stamps a run measures
 * (every stamp names a first-task job's start, and the stamp-based data age is never
 * below the rule-based one, framework/runtime/origin.c), and the run's chains.csv,
 * computed from them, equal to export's from the trace and from instances.csv.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "json_mini.h"
#include "rtf_build.h"
#include "rtf_chains.h"
#include "rtf_config.h"
#include "rtf_ctf_direct.h"
#include "rtf_record.h"
#include "rtf_trace_read.h"
#include "rtf_test.h"

#define HEAD                                                                       \
	"name: ch\nduration: 80ms\nscheduler: rm\ncpus: [0]\ntasks:\n"             \
	"  - {name: a, kind: load, period: 10ms, wcet: 1ms, load: {exec: 1ms}}\n"  \
	"  - {name: b, kind: load, period: 20ms, wcet: 2ms, load: {exec: 2ms}}\n"  \
	"  - {name: c, kind: load, period: 40ms, wcet: 4ms, load: {exec: 4ms}}\n"

/* `rtframe check` of text: exit 2 and a message starting with FILE:want */
static void cli_bad(const char *text, const char *want)
{
	const char *f = rtf_test_write_tmp("bad.yaml", text);
	char cmd[8192], out[4096], full[4600];
	snprintf(cmd, sizeof(cmd), "%s check %s", rtf_test_rtframe(), f);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	snprintf(full, sizeof(full), "rtframe: %s%s", f, want);
	RTF_HAS_STR(out, full);
	RTF_ASSERT(strchr(out, '\n') == strrchr(out, '\n')); /* one line */
}

RTF_TEST(config_bad_chains)
{
	cli_bad(HEAD "chains:\n  - name: x\n    tasks: [a, nope]\n",
		":11: chains.x.tasks.1: unknown task 'nope'");
	cli_bad(HEAD "chains:\n  - name: x\n    tasks: [a, b, b, c]\n",
		":11: chains.x.tasks.2: task 'b' follows itself");
	cli_bad(HEAD "chains:\n  - name: x\n    tasks: [a]\n",
		":11: chains.x.tasks: a chain needs at least two tasks");
	cli_bad(HEAD "chains:\n  - name: x\n    tasks: [a, b]\n    deadline: 0ms\n",
		":12: chains.x.deadline: deadline must be greater than 0");
	cli_bad(HEAD "chains:\n  - {name: x, tasks: [a, b]}\n  - {name: x, tasks: [b, c]}\n",
		":11: chains.x: duplicate chain name (first used on line 10)");
	cli_bad(HEAD "chains:\n  - name: x\n    tasks: [a, b]\n    dedline: 1s\n",
		":12: chains.x.dedline: unknown key");
}

RTF_TEST(config_chains_round_trip)
{
	const char *f = rtf_test_write_tmp("ok.yaml", HEAD "chains:\n"
				  "  - {name: up, tasks: [c, b, a], deadline: 70ms}\n"
				  "  - {name: loop, tasks: [a, b, a]}\n");
	struct rtf_taskset *s = NULL, *s2 = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(f, NULL, 0, &s, &d), 0);
	RTF_EQ_INT(s->n_chains, 2);
	RTF_EQ_STR(s->chains[0].name, "up");
	RTF_EQ_INT(s->chains[0].n_tasks, 3);
	RTF_EQ_INT(s->chains[0].tasks[0], 2);
	RTF_EQ_INT(s->chains[0].tasks[2], 0);
	RTF_EQ_INT(s->chains[0].deadline_ns, 70000000);
	RTF_EQ_INT(s->chains[1].deadline_ns, 0);
	RTF_EQ_INT(s->chains[1].tasks[2], 0);
	char p2[4096];
	snprintf(p2, sizeof(p2), "%s/saved.yaml", rtf_test_tmpdir());
	RTF_EQ_INT(rtf_config_save(s, p2, &d), 0);
	RTF_EQ_INT(rtf_config_load(p2, NULL, 0, &s2, &d), 0);
	RTF_EQ_INT(s2->n_chains, 2);
	for (unsigned c = 0; c < 2; c++) {
		RTF_EQ_STR(s2->chains[c].name, s->chains[c].name);
		RTF_EQ_INT(s2->chains[c].n_tasks, s->chains[c].n_tasks);
		RTF_EQ_INT(s2->chains[c].deadline_ns, s->chains[c].deadline_ns);
		for (unsigned k = 0; k < s->chains[c].n_tasks; k++)
			RTF_EQ_INT(s2->chains[c].tasks[k], s->chains[c].tasks[k]);
	}
	rtf_taskset_free(s);
	rtf_taskset_free(s2);
}

/* One CPU, rm, execution times = wcet, all released at 0. The schedule (ms):
 *   a_k  [10k, 10k+1]                      k = 0..7
 *   b_k  [20k+1, 20k+3]                    k = 0..3
 *   c_0  [3, 7], c_1 [43, 47]
 * Chain up = c -> b -> a (slow to fast). Job by job, the a jobs reading back:
 *   a0 (s 0): no b sample yet; a1, a2 (s 10, 20): b0 (f 3) whose start 1 saw no c
 *   sample; a3 (s 30): b1 [21,23] <- c0 (f 7 <= 21): age 31 - 3 = 28; c0 has no
 *   predecessor, so no reaction; a4 (s 40): b1 <- c0: 41 - 3 = 38; a5 (s 50):
 *   b2 [41,43] <- c0 (c1 ends at 47 > 41): 48; a6 (s 60): b2 <- c0: 58; a7 (s 70):
 *   b3 [61,63] <- c1 (f 47): 71 - 43 = 28, and c1 is first used by a7, its
 *   predecessor c0 started at 3: reaction 71 - 3 = 68.
 * Chain down = a -> b -> c: c0 (s 3) <- b0 (f 3, s 1) <- a0 (f 1, s 0): age 7, no
 *   reaction (a0 has no predecessor); c1 (s 43) <- b2 (f 43, s 41) <- a4 (f 41,
 *   s 40): age 7; a4 first used by c1, its predecessor a3 started at 30: 47 - 30 = 17. */
RTF_TEST(simulated_schedule_by_hand)
{
	const char *f = rtf_test_write_tmp("hand.yaml", HEAD "chains:\n"
				  "  - {name: up, tasks: [c, b, a], deadline: 50ms}\n"
				  "  - {name: down, tasks: [a, b, c]}\n");
	char cmd[8192], out[8192], p[4096];
	snprintf(cmd, sizeof(cmd), "%s simulate %s --out %s/sim", rtf_test_rtframe(), f,
		 rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	RTF_HAS_STR(out, "data age p50/p99/max");
	snprintf(p, sizeof(p), "%s/sim/chains.csv", rtf_test_tmpdir());
	char *csv = rtf_test_slurp(p, NULL);
	RTF_ASSERT(csv != NULL);
	RTF_EQ_STR(csv,
		   "chain,instance,first_task,first_job,last_task,last_job,start_ns,end_ns,"
		   "age_ns,reaction_ns\n"
		   "up,0,c,0,a,3,3000000,31000000,28000000,\n"
		   "up,1,c,0,a,4,3000000,41000000,38000000,\n"
		   "up,2,c,0,a,5,3000000,51000000,48000000,\n"
		   "up,3,c,0,a,6,3000000,61000000,58000000,\n"
		   "up,4,c,1,a,7,43000000,71000000,28000000,68000000\n"
		   "down,0,a,0,c,0,0,7000000,7000000,\n"
		   "down,1,a,4,c,1,40000000,47000000,7000000,17000000\n");
	free(csv);

	snprintf(p, sizeof(p), "%s/sim/summary.json", rtf_test_tmpdir());
	char *js = rtf_test_slurp(p, NULL);
	struct jm root;
	RTF_ASSERT(jm_parse(js, &root));
	struct jm *up = jm_get(jm_get(&root, "chains"), "up");
	RTF_ASSERT(up != NULL);
	RTF_EQ_INT((long)jm_get(up, "instances")->num, 5);
	RTF_EQ_INT((long)jm_get(up, "misses")->num, 1); /* age 58 ms > 50 ms */
	jm_free(&root);
	free(js);
}

/* check --json bounds of config under `set` (a --set argument or ""), then simulate it
 * and compare every chain's max age and max reaction with the bounds */
static void bound_above_sim(const char *config, const char *set, double *age_out)
{
	char cmd[8192], out[1 << 16];
	snprintf(cmd, sizeof(cmd), "%s check %s %s --json", rtf_test_rtframe(), config, set);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	struct jm chk;
	RTF_ASSERT(jm_parse(out, &chk));
	struct jm *bounds = jm_get(&chk, "chains");
	RTF_ASSERT(bounds != NULL && bounds->t == JM_OBJ && bounds->n > 0);
	snprintf(cmd, sizeof(cmd), "%s simulate %s %s --out %s/b --force", rtf_test_rtframe(),
		 config, set, rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	char p[4096];
	snprintf(p, sizeof(p), "%s/b/summary.json", rtf_test_tmpdir());
	char *js = rtf_test_slurp(p, NULL);
	struct jm sum;
	RTF_ASSERT(jm_parse(js, &sum));
	struct jm *ch = jm_get(&sum, "chains");
	RTF_EQ_INT(ch->n, bounds->n);
	for (size_t i = 0; i < ch->n; i++) {
		struct jm *b = jm_get(bounds, ch->keys[i]);
		RTF_ASSERT(b != NULL);
		struct jm *age = jm_get(jm_get(&ch->items[i], "age"), "max");
		struct jm *rea = jm_get(jm_get(&ch->items[i], "reaction"), "max");
		RTF_ASSERT(age && rea);
		if (!age_out && jm_get(b, "max_age_ns")->t == JM_NULL)
			continue; /* no response times (e.g. edf here): null, checked below */
		RTF_ASSERT(jm_get(b, "max_age_ns")->t == JM_NUM);
		RTF_CMP_INT((long long)age->num, <=, (long long)jm_get(b, "max_age_ns")->num);
		RTF_CMP_INT((long long)rea->num, <=, (long long)jm_get(b, "max_reaction_ns")->num);
		RTF_CMP_INT((long long)jm_get(b, "max_age_ns")->num, <=,
			    (long long)jm_get(b, "davare_ns")->num);
		if (age_out && i == 0)
			*age_out = age->num;
	}
	jm_free(&sum);
	jm_free(&chk);
	free(js);
}

RTF_TEST(bounds_above_simulation_over_the_load_sweep)
{
	char config[4096];
	snprintf(config, sizeof(config), "%s/configs/closed-loop.yaml", rtf_test_srcdir());
	double prev = 0;
	/* the simulator runs each job for its wcet: sweep both */
	static const char *const loads[] = { "100us", "1ms", "2ms", "3ms" };
	for (unsigned i = 0; i < 4; i++) {
		char set[128];
		double age = 0;
		snprintf(set, sizeof(set), "--set tasks.hog.load.exec=%s --set tasks.hog.wcet=%s",
			 loads[i], loads[i]);
		bound_above_sim(config, set, &age);
		/* the hog is above the loop: more of it, older data */
		RTF_CMP_INT((long long)age, >=, (long long)prev);
		prev = age;
	}
	snprintf(config, sizeof(config), "%s/hand.yaml", rtf_test_tmpdir());
	rtf_test_write_tmp("hand.yaml", HEAD "chains:\n  - {name: up, tasks: [c, b, a]}\n"
		  "  - {name: down, tasks: [a, b, c]}\n  - {name: loop, tasks: [a, c, a]}\n");
	bound_above_sim(config, "", NULL);
	bound_above_sim(config, "--scheduler dm", NULL);
	/* without response times the bounds are null, never a number */
	char cmd[8192], out[1 << 16];
	snprintf(cmd, sizeof(cmd), "%s check %s --scheduler edf --json", rtf_test_rtframe(),
		 config);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	struct jm chk;
	RTF_ASSERT(jm_parse(out, &chk));
	struct jm *up = jm_get(jm_get(&chk, "chains"), "up");
	RTF_ASSERT(up != NULL);
	RTF_EQ_INT(jm_get(up, "davare_ns")->t, JM_NULL);
	RTF_EQ_INT(jm_get(up, "max_age_ns")->t, JM_NULL);
	RTF_EQ_INT(jm_get(up, "max_reaction_ns")->t, JM_NULL);
	jm_free(&chk);
}

/* A real run of the shipped closed loop. The bounds hold for response times R_i:
 * measured ages and reactions must lie within the general (any-CPU) bounds computed
 * from the run's own largest response times (R_n + sum over links of T_w + R_w, and
 * sum of T_i + R_i), and within check's Davare bound whenever no measured response
 * time exceeded the analysed one (a shared machine may stall a run: then the
 * analysis' premise, not the chain code, failed). export --chains of its trace
 * equals its chains.csv. */
static long long task_num(struct jm *sum, const char *task, const char *a, const char *b)
{
	struct jm *tasks = jm_get(sum, "tasks");
	for (size_t i = 0; tasks && i < tasks->n; i++) {
		struct jm *t = &tasks->items[i];
		if (strcmp(jm_get(t, "task")->str, task) == 0) {
			struct jm *v = jm_get(t, a);
			return (long long)(b ? jm_get(v, b)->num : v->num);
		}
	}
	rtf_test_fail(__FILE__, __LINE__, "task %s not in summary.json", task);
	return 0;
}

RTF_TEST(run_within_bounds_and_export_equal)
{
	char cmd[8192], out[1 << 16], p[4096], q[4096];
	const char *src = rtf_test_srcdir(), *tmp = rtf_test_tmpdir();
	snprintf(cmd, sizeof(cmd), "%s check %s/configs/closed-loop.yaml --json",
		 rtf_test_rtframe(), src);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	struct jm chk;
	RTF_ASSERT(jm_parse(out, &chk));
	snprintf(cmd, sizeof(cmd), "%s run %s/configs/closed-loop.yaml --duration 1s --out %s/r",
		 rtf_test_rtframe(), src, tmp);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	snprintf(p, sizeof(p), "%s/r/summary.json", tmp);
	char *js = rtf_test_slurp(p, NULL);
	struct jm sum;
	RTF_ASSERT(jm_parse(js, &sum));
	struct jm *ch = jm_get(&sum, "chains");
	RTF_ASSERT(ch && ch->n == 2);
	for (size_t i = 0; i < ch->n; i++) {
		struct jm *c = &ch->items[i], *tasks = jm_get(c, "tasks");
		long long gen_age = 0, gen_reaction = 0;
		bool as_analysed = true;
		for (size_t k = 0; k < tasks->n; k++) {
			const char *name = tasks->items[k].str;
			long long T = task_num(&sum, name, "period_ns", NULL);
			long long R = task_num(&sum, name, "response", "max");
			struct jm *Ra = jm_get(jm_get(&chk, "response_time_ns"), name);
			as_analysed = as_analysed && Ra && Ra->t == JM_NUM && R <= (long long)Ra->num;
			gen_reaction += T + R;
			gen_age += k + 1 < tasks->n ? T + R : R;
		}
		long long age = (long long)jm_get(jm_get(c, "age"), "max")->num;
		long long reaction = (long long)jm_get(jm_get(c, "reaction"), "max")->num;
		RTF_CMP_INT(age, <=, gen_age);
		RTF_CMP_INT(reaction, <=, gen_reaction);
		if (as_analysed) {
			struct jm *b = jm_get(jm_get(&chk, "chains"), ch->keys[i]);
			RTF_CMP_INT(age, <=, (long long)jm_get(b, "davare_ns")->num);
			RTF_CMP_INT(reaction, <=, (long long)jm_get(b, "davare_ns")->num);
		}
	}
	jm_free(&sum);
	jm_free(&chk);
	free(js);
	snprintf(p, sizeof(p), "%s/r/trace", tmp);
	FILE *t = fopen(p, "r");
	if (!t)
		return; /* built without LTTng: no trace to export */
	fclose(t);
	snprintf(cmd, sizeof(cmd), "%s export %s/r --chains %s/exported.csv", rtf_test_rtframe(),
		 tmp, tmp);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	snprintf(p, sizeof(p), "%s/r/chains.csv", tmp);
	snprintf(q, sizeof(q), "%s/exported.csv", tmp);
	char *a = rtf_test_slurp(p, NULL), *b = rtf_test_slurp(q, NULL);
	RTF_ASSERT(a && b);
	RTF_ASSERT(strlen(a) > 200); /* some instances, not only the header */
	RTF_EQ_STR(a, b);
	free(a);
	free(b);
}

/* A real run of the shipped closed loop records per job the origin stamp it took in
 * each chain (instances.csv origin_ns, two chains). Per chain: every last-task job
 * with a stamp gives an instance (the stamp is the start of a recorded first-task
 * job), and against the rule on the same records each instance's first job is not
 * later and its age not smaller (the bound origin.c derives: a stamp is published
 * after the writer's f and taken before the reader's s). chains.csv of the run (from
 * the stamps) equals export --chains of its trace and of the run directory. */
RTF_TEST(origin_stamps_against_rule_and_export)
{
	char cmd[8192], out[1 << 16], p[4096], q[4096];
	const char *src = rtf_test_srcdir(), *tmp = rtf_test_tmpdir();
	snprintf(cmd, sizeof(cmd), "%s run %s/configs/closed-loop.yaml --duration 1s --quiet "
		 "--out %s/o", rtf_test_rtframe(), src, tmp);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	snprintf(p, sizeof(p), "%s/o/instances.csv", tmp);
	struct rtf_recset rs;
	struct rtf_diag diag = { 0 };
	rtf_recset_init(&rs);
	RTF_EQ_INT(rtf_recset_read_csv(p, &rs, &diag), 0);
	RTF_EQ_INT(rs.n_origin, 2);
	static const char *const chains[2][3] = { { "plant", "controller", "plant" },
						  { "imu", "controller", "plant" } };
	size_t equal = 0;
	for (int c = 0; c < 2; c++) {
		struct rtf_chain_inst *st, *ru;
		size_t n_st, n_ru;
		RTF_EQ_INT(rtf_chain_compute_ex(&rs, chains[c], 3, c, &st, &n_st), 0);
		RTF_EQ_INT(rtf_chain_compute(&rs, chains[c], 3, &ru, &n_ru), 0);
		size_t stamped = 0;
		for (size_t i = 0; i < rs.n; i++)
			stamped += !strcmp(rs.tasks[rs.rec[i].task], "plant") &&
				   rs.rec[i].origin_ns[c] >= 0;
		RTF_CMP_INT(n_st, >, 10);
		RTF_EQ_INT(n_st, stamped);
		RTF_CMP_INT(n_st, <=, n_ru);
		for (size_t i = 0, k = 0; i < n_st; i++) {
			while (k < n_ru && ru[k].last_job < st[i].last_job)
				k++;
			RTF_ASSERT(k < n_ru && ru[k].last_job == st[i].last_job);
			RTF_CMP_INT(st[i].first_job, <=, ru[k].first_job);
			RTF_CMP_INT(st[i].age_ns, >=, ru[k].age_ns);
			RTF_EQ_INT(st[i].age_ns, st[i].end_ns - st[i].start_ns);
			equal += st[i].first_job == ru[k].first_job;
		}
		free(st);
		free(ru);
	}
	RTF_CMP_INT(equal, >, 0);
	rtf_recset_free(&rs);
	snprintf(p, sizeof(p), "%s/o/chains.csv", tmp);
	char *a = rtf_test_slurp(p, NULL);
	RTF_ASSERT(a && strlen(a) > 200);
	/* export the run directory's trace; a build without LTTng wrote none, so
	 * its instances.csv (with the run's config.yaml) is exported instead */
	snprintf(p, sizeof(p), "%s/o/trace", tmp);
	if (access(p, F_OK) == 0)
		snprintf(cmd, sizeof(cmd), "%s export %s/o --chains %s/o-dir.csv",
			 rtf_test_rtframe(), tmp, tmp);
	else
		snprintf(cmd, sizeof(cmd),
			 "%s export %s/o/instances.csv --config %s/o/config.yaml --chains "
			 "%s/o-dir.csv",
			 rtf_test_rtframe(), tmp, tmp, tmp);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	snprintf(q, sizeof(q), "%s/o-dir.csv", tmp);
	char *b = rtf_test_slurp(q, NULL);
	RTF_ASSERT(b != NULL);
	RTF_EQ_STR(a, b);
	free(b);
	snprintf(p, sizeof(p), "%s/o/trace", tmp);
	FILE *t = fopen(p, "r");
	if (t) { /* built with LTTng: the trace's job events carry the stamps too */
		fclose(t);
#if RTF_HAVE_BABELTRACE2
		/* both trace readers take them, equal to the run's own records */
		struct rtf_recset tr[2];
		const int hows[2] = { RTF__TRACE_BT2, RTF__TRACE_DIRECT };
		snprintf(q, sizeof(q), "%s/o/instances.csv", tmp);
		rtf_recset_init(&rs);
		RTF_EQ_INT(rtf_recset_read_csv(q, &rs, &diag), 0);
		rtf_recset_sort(&rs);
		for (int h = 0; h < 2; h++) {
			struct rtf_trace_info info;
			rtf_recset_init(&tr[h]);
			RTF_EQ_INT(rtf__trace_read_how(p, hows[h], &tr[h], &info, NULL, &diag), 0);
			RTF_EQ_INT(tr[h].n_origin, 2);
			RTF_EQ_INT(tr[h].n, rs.n);
			rtf_recset_sort(&tr[h]);
			for (size_t i = 0; i < rs.n; i++)
				for (int c = 0; c < 2; c++)
					RTF_EQ_INT(tr[h].rec[i].origin_ns[c], rs.rec[i].origin_ns[c]);
			rtf_recset_free(&tr[h]);
		}
		rtf_recset_free(&rs);
#endif
		snprintf(cmd, sizeof(cmd), "%s export %s/o/trace --config %s/configs/closed-loop.yaml "
			 "--chains %s/o-trace.csv", rtf_test_rtframe(), tmp, src, tmp);
		RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
		snprintf(q, sizeof(q), "%s/o-trace.csv", tmp);
		b = rtf_test_slurp(q, NULL);
		RTF_ASSERT(b != NULL);
		RTF_EQ_STR(a, b);
		free(b);
	}
	free(a);
}

/* dt != period: check, plant and run warn (FILE:LINE of dt), the shipped file not.
 * The warning is the quadrotor kind's warn op; the commands call it for every task. */
RTF_TEST(dt_period_warning)
{
	char cmd[8192], out[1 << 16], runs[8192];
	const char *src = rtf_test_srcdir();
	snprintf(runs, sizeof(runs), "run --no-trace --quiet --force --duration 30ms%s --out %s/r",
		 geteuid() == 0 ? "" : " --best-effort", rtf_test_tmpdir());
	const char *const cmds[] = { "check", "plant -o /dev/null", runs };
	for (unsigned i = 0; i < 3; i++) {
		snprintf(cmd, sizeof(cmd), "%s %s %s/configs/closed-loop.yaml 2>&1", rtf_test_rtframe(),
			 cmds[i], src);
		RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
		RTF_ASSERT(strstr(out, "warning") == NULL);
		snprintf(cmd, sizeof(cmd), "%s %s %s/configs/closed-loop.yaml --set "
			 "tasks.plant.period=20ms 2>&1", rtf_test_rtframe(), cmds[i], src);
		RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
		RTF_HAS_STR(out, "closed-loop.yaml:47: tasks.plant.quadrotor.dt: dt 10ms differs "
			    "from the period 20ms: simulated time runs at 0.5 times real time");
	}
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
