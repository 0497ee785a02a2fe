/* test_locks.c - shared resources, task bodies and sporadic arrivals (issue 13):
 * every new config error with its FILE:LINE message, hand-computed blocking terms
 * (PIP, ICPP, SRP, none), step phases (the share of wcet they count for, a plant and
 * its controller under a lock), the simulator's schedules by hand on one CPU and on
 * two partitioned CPUs, the seeded sporadic stream, the kernel's view of a held
 * priority ceiling, and real runs (critical.csv, ceiling blocked time within the
 * ICPP bound, sporadic arrivals reproducible and never closer than the period).
 * Real-time behaviour is asserted structurally: the run's own timeline, the policy
 * the kernel reports, and the analysis bound - never a wall-clock threshold.
 */
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_analysis.h"
#include "rtf_config.h"
#include "rtf_core.h"
#include "rtf_locks.h"
#include "rtf_record.h"
#include "rtf_run.h"
#include "rtf_sched.h"
#include "rtf_sched_os.h"
#include "rtf_sim.h"
#include "rtf_simrun.h"
#include "rtf_task.h"
#include "rtf_test.h"
#include "rtf_time.h"

static const char *write_tmp(const char *name, const char *text)
{
	static char path[PATH_MAX];
	snprintf(path, sizeof(path), "%s/%s", rtf_test_tmpdir(), name);
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f != NULL);
	fputs(text, f);
	RTF_ASSERT(fclose(f) == 0);
	return path;
}

static struct rtf_taskset *load_text(const char *name, const char *text,
				     const struct rtf_override *ov, size_t n_ov)
{
	const char *p = write_tmp(name, text);
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	if (rtf_config_load(p, ov, n_ov, &set, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "%s does not load: %s", name, d.msg);
	return set;
}

/* The load must fail with "PATH:LINE: " + want at the start of its one line. */
static void expect_bad(const char *name, const char *text, int line, const char *want)
{
	const char *p = write_tmp(name, text);
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_config_load(p, NULL, 0, &set, &d);
	if (rc >= 0)
		rtf_test_fail(__FILE__, __LINE__, "%s loaded but must fail with %s", name, want);
	RTF_ASSERT(set == NULL);
	RTF_ASSERT(strchr(d.msg, '\n') == NULL);
	RTF_EQ_INT(rtf_diag_exit(&d), RTF_EXIT_USAGE);
	char full[PATH_MAX + 600];
	snprintf(full, sizeof(full), "%s:%d: %s", p, line, want);
	if (strncmp(d.msg, full, strlen(full)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "message\n  \"%s\"\ndoes not start with\n  \"%s\"",
			      d.msg, full);
}

#define HEAD "name: t\nduration: 1s\nscheduler: rm\ncpus: [0]\n"

/* ---- the YAML ---- */

RTF_TEST(body_is_flattened_and_wcet_defaults_to_compute_sum)
{
	struct rtf_taskset *s = load_text("ok.yaml", HEAD
		"resources:\n"
		"  - {name: a, protocol: ceiling}\n"
		"  - {name: b}\n"
		"tasks:\n"
		"  - name: x\n"
		"    kind: load\n"
		"    period: 10ms\n"
		"    arrival: sporadic\n"
		"    sporadic: {max: 30ms, distribution: uniform}\n"
		"    body:\n"
		"      - compute: 1ms\n"
		"      - critical: {resource: a, body: [{compute: 2ms}, {critical: {resource: b, compute: 500us}}]}\n"
		"      - suspend: 1ms\n", NULL, 0);
	RTF_EQ_INT(s->n_resources, 2);
	RTF_EQ_INT(s->resources[0].protocol, RTF_LOCK_CEILING);
	RTF_EQ_INT(s->resources[1].protocol, RTF_LOCK_INHERIT); /* the default */
	const struct rtf_task *t = &s->tasks[0];
	static const enum rtf_op_type want[] = { RTF_OP_COMPUTE, RTF_OP_LOCK, RTF_OP_COMPUTE,
						 RTF_OP_LOCK, RTF_OP_COMPUTE, RTF_OP_UNLOCK,
						 RTF_OP_UNLOCK, RTF_OP_SUSPEND };
	RTF_EQ_INT(t->n_body, 8);
	for (unsigned i = 0; i < 8; i++)
		RTF_EQ_INT(t->body[i].type, want[i]);
	RTF_EQ_INT(t->body[3].res, 1);
	RTF_EQ_INT(t->body[6].res, 0);
	RTF_EQ_INT(t->wcet_ns, 3500 * RTF_NS_PER_US);
	RTF_ASSERT(t->wcet_from_body);
	RTF_EQ_INT(t->arrival, RTF_ARRIVAL_SPORADIC);
	RTF_EQ_INT(t->sporadic_max_ns, 30 * RTF_NS_PER_MS);
	RTF_EQ_INT(rtf__body_longest(t, 0), 2500 * RTF_NS_PER_US);
	RTF_EQ_INT(rtf__body_longest(t, 1), 500 * RTF_NS_PER_US);
	RTF_EQ_INT(rtf__body_suspend_ns(t), RTF_NS_PER_MS);
	rtf_taskset_free(s);
}

#define ONE_TASK(body) HEAD "resources:\n  - name: bus\ntasks:\n  - name: x\n    kind: load\n" \
	"    period: 10ms\n" body

RTF_TEST(bad_unknown_resource)
{
	expect_bad("e1.yaml", ONE_TASK("    body:\n      - critical: {resource: bsu, compute: 1ms}\n"),
		   12, "tasks.x.body.0.critical.resource: unknown resource 'bsu' (known: bus)");
}

RTF_TEST(bad_unknown_phase)
{
	expect_bad("e2.yaml", ONE_TASK("    body:\n      - compute: 1ms\n      - spin: 1ms\n"), 13,
		   "tasks.x.body.1.spin: unknown key");
}

RTF_TEST(bad_two_phases_in_one_entry)
{
	expect_bad("e3.yaml", ONE_TASK("    body:\n      - {compute: 1ms, suspend: 1ms}\n"), 12,
		   "tasks.x.body.0: more than one phase in one entry");
}

RTF_TEST(bad_critical_with_compute_and_body)
{
	expect_bad("e4.yaml",
		   ONE_TASK("    body:\n      - critical: {resource: bus, compute: 1ms, body: "
			    "[{compute: 1ms}]}\n"),
		   12, "tasks.x.body.0.critical: give either compute or body, not both");
}

RTF_TEST(bad_compute_sum_exceeds_wcet)
{
	expect_bad("e5.yaml",
		   ONE_TASK("    wcet: 2ms\n    body:\n      - compute: 1ms\n"
			    "      - critical: {resource: bus, compute: 1500us}\n"),
		   12, "tasks.x.body: task 'x': its compute phases sum to 2500us, more than its "
		       "wcet 2ms");
}

RTF_TEST(bad_sporadic_without_arrival)
{
	expect_bad("e6.yaml", ONE_TASK("    sporadic: {max: 20ms}\n    body:\n      - compute: 1ms\n"),
		   11, "tasks.x.sporadic: a sporadic: block needs arrival: sporadic");
}

RTF_TEST(bad_sporadic_arrival_without_block_and_short_max)
{
	expect_bad("e7.yaml", ONE_TASK("    arrival: sporadic\n    body:\n      - compute: 1ms\n"),
		   11, "tasks.x.sporadic: arrival: sporadic needs a sporadic: {max: DURATION} block");
	expect_bad("e8.yaml",
		   ONE_TASK("    arrival: sporadic\n    sporadic: {max: 5ms}\n    body:\n"
			    "      - compute: 1ms\n"),
		   12, "tasks.x.sporadic.max: max 5ms is shorter than the period 10ms");
	expect_bad("e8b.yaml",
		   ONE_TASK("    arrival: sometimes\n    body:\n      - compute: 1ms\n"), 11,
		   "tasks.x.arrival:");
}

RTF_TEST(bad_nested_same_resource)
{
	expect_bad("e9.yaml",
		   ONE_TASK("    body:\n      - critical:\n          resource: bus\n"
			    "          body:\n            - critical: {resource: bus, compute: 1ms}\n"),
		   15, "tasks.x.body.0.critical.body.0.critical.resource: resource 'bus' is "
		       "already held here");
}

RTF_TEST(bad_deadlock_cycle_across_tasks)
{
	expect_bad("e10.yaml", HEAD
		   "resources:\n  - name: a\n  - name: b\n"
		   "tasks:\n"
		   "  - name: one\n    kind: load\n    period: 10ms\n    body:\n"
		   "      - critical: {resource: a, body: [{critical: {resource: b, compute: 1ms}}]}\n"
		   "  - name: two\n    kind: load\n    period: 20ms\n    body:\n"
		   "      - critical: {resource: b, body: [{critical: {resource: a, compute: 1ms}}]}\n",
		   18, "tasks.two.body: taking 'a' while holding 'b' closes the lock-order cycle "
		       "b -> a -> b with task 'one' (line 13): possible deadlock");
	/* the same order in both tasks is fine */
	struct rtf_taskset *s = load_text("ok2.yaml", HEAD
		"resources:\n  - name: a\n  - name: b\n"
		"tasks:\n"
		"  - name: one\n    kind: load\n    period: 10ms\n    body:\n"
		"      - critical: {resource: a, body: [{critical: {resource: b, compute: 1ms}}]}\n"
		"  - name: two\n    kind: load\n    period: 20ms\n    body:\n"
		"      - critical: {resource: a, body: [{critical: {resource: b, compute: 1ms}}]}\n",
		NULL, 0);
	rtf_taskset_free(s);
	/* one task (one thread) taking both orders cannot deadlock itself */
	s = load_text("ok3.yaml", HEAD
		"resources:\n  - name: a\n  - name: b\n"
		"tasks:\n"
		"  - name: one\n    kind: load\n    period: 10ms\n    body:\n"
		"      - critical: {resource: a, body: [{critical: {resource: b, compute: 1ms}}]}\n"
		"      - critical: {resource: b, body: [{critical: {resource: a, compute: 1ms}}]}\n",
		NULL, 0);
	rtf_taskset_free(s);
}

RTF_TEST(bad_resource_names_and_protocols)
{
	expect_bad("e11.yaml", HEAD "resources:\n  - name: a\n  - name: a\ntasks:\n"
		   "  - {name: x, kind: load, period: 10ms, body: [{compute: 1ms}]}\n",
		   7, "resources.1.name: duplicate resource name 'a' (first on line 6)");
	expect_bad("e12.yaml", HEAD "resources:\n  - {name: a, protocol: pcp}\ntasks:\n"
		   "  - {name: x, kind: load, period: 10ms, body: [{compute: 1ms}]}\n",
		   6, "resources.a.protocol:");
}

/* A kind with neither RTF_KIND_BODY nor RTF_KIND_STEP (as a plugin's may be). */
static int nobody_init(const struct rtf_task *task, const struct rtf_task_env *env, void **state,
		       struct rtf_diag *diag)
{
	(void)task, (void)env, (void)diag;
	*state = NULL;
	return 0;
}

static int nobody_job(void *state, const struct rtf_job_info *job)
{
	(void)state, (void)job;
	return 0;
}

static const struct rtf_task_kind nobody_kind = {
	.version = RTF_TASK_KIND_VERSION, .name = "nobody", .summary = "takes no body",
	.init = nobody_init, .job = nobody_job,
};

RTF_TEST(bad_body_on_other_kind_and_load_block_with_body)
{
	RTF_EQ_INT(rtf_kind_register(&nobody_kind), 0);
	expect_bad("e13.yaml", HEAD "tasks:\n  - name: c\n    kind: nobody\n    period: 10ms\n"
		   "    body: [{compute: 1ms}]\n",
		   9, "tasks.c.body: kind 'nobody' takes no body (load tasks run one, and "
		      "quadrotor and controller tasks one with a step: phase");
	/* a controller's body without its step */
	expect_bad("e13b.yaml", HEAD "tasks:\n  - name: c\n    kind: controller\n    period: 10ms\n"
		   "    wcet: 2ms\n    body: [{compute: 1ms}]\n",
		   10, "tasks.c.body: the body of a controller task needs one step: phase");
}

RTF_TEST(protocol_override_and_round_trip)
{
	struct rtf_override ov[] = { { .key = "resources.bus.protocol", .value = "none" } };
	struct rtf_taskset *s = load_text("ov.yaml", ONE_TASK(
		"    body:\n      - critical: {resource: bus, compute: 1ms}\n"), ov, 1);
	RTF_EQ_INT(s->resources[0].protocol, RTF_LOCK_NONE);
	char saved[PATH_MAX];
	snprintf(saved, sizeof(saved), "%s/saved.yaml", rtf_test_tmpdir());
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_save(s, saved, &d), 0);
	struct rtf_taskset *s2 = NULL;
	RTF_EQ_INT(rtf_config_load(saved, NULL, 0, &s2, &d), 0);
	RTF_EQ_INT(s2->n_resources, 1);
	RTF_EQ_INT(s2->resources[0].protocol, RTF_LOCK_NONE);
	RTF_EQ_INT(s2->tasks[0].n_body, 3);
	RTF_EQ_INT(s2->tasks[0].wcet_ns, RTF_NS_PER_MS);
	rtf_taskset_free(s);
	rtf_taskset_free(s2);
}

RTF_TEST(unused_resource_warned_and_wcet_from_body_said)
{
	struct rtf_taskset *s = load_text("unused.yaml", HEAD
		"resources:\n  - name: bus\n  - name: spare\n"
		"tasks:\n  - {name: x, kind: load, period: 10ms, body: [{critical: {resource: bus, "
		"compute: 1ms}}]}\n", NULL, 0);
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	rtf_taskset_print(f, s);
	fclose(f);
	RTF_HAS_STR(buf, "warning: ");
	RTF_HAS_STR(buf, "unused.yaml:7: resources.spare: used by no task");
	RTF_ASSERT(strstr(buf, "resources.bus") == NULL);
	RTF_HAS_STR(buf, "1ms*");
	RTF_HAS_STR(buf, "* wcet not given: the sum of the body's compute phases");
	free(buf);
	rtf_taskset_free(s);
}

/* ---- blocking terms, by hand ----
 * rm on one CPU: h (T 10ms) takes r1 1ms and r2 1ms; m (T 20ms) r1 3ms and r2 2ms;
 * l (T 40ms) r1 4ms and `blocking: 1ms`. Ceilings r1 = r2 = h.
 *   PIP   B_h = min(by task: max_m(3,2) + max_l(4) = 7, by resource: r1 max(3,4) +
 *               r2 max(2) = 6) = 6;  B_m = min(by task 4, by resource 4 + 0) = 4;
 *         B_l = 0 + 1 (its key) = 1
 *   ICPP  B_h = max(3, 2, 4) = 4; B_m = 4; B_l = 1
 *   SRP (edf, m's deadline 5ms: levels m > h > l) B_m = max(h 1, 1, l 4) = 4;
 *         B_h = l's 4 (r1's ceiling is m's level, above h's); B_l = 1
 *   none  h and m share r1 with lower tasks: unbounded; l: 1 */
#define HAND(proto, sched, mdl) "name: hand\nduration: 1s\nscheduler: " sched "\ncpus: [0]\n" \
	"resources:\n  - {name: r1, protocol: " proto "}\n  - {name: r2, protocol: " proto "}\n" \
	"tasks:\n" \
	"  - name: h\n    kind: load\n    period: 10ms\n    body:\n" \
	"      - critical: {resource: r1, compute: 1ms}\n      - critical: {resource: r2, compute: 1ms}\n" \
	"  - name: m\n    kind: load\n    period: 20ms\n" mdl "    body:\n" \
	"      - critical: {resource: r1, compute: 3ms}\n      - critical: {resource: r2, compute: 2ms}\n" \
	"  - name: l\n    kind: load\n    period: 40ms\n    blocking: 1ms\n    body:\n" \
	"      - critical: {resource: r1, compute: 4ms}\n"

static void blocking_of(const char *text, int64_t want_h, int64_t want_m, int64_t want_l)
{
	struct rtf_taskset *s = load_text("hand.yaml", text, NULL, 0);
	struct rtf_check_report rep;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_analysis_check_set(s, NULL, &rep, &d), 0);
	RTF_EQ_INT(rep.blocking_ns[0], want_h);
	RTF_EQ_INT(rep.blocking_ns[1], want_m);
	RTF_EQ_INT(rep.blocking_ns[2], want_l);
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	rtf_check_report_write_json(f, &rep, s, NULL);
	fclose(f);
	RTF_HAS_STR(buf, "\"blocking_ns\": {\"h\": ");
	if (want_h == RTF_BLOCKING_UNBOUNDED) {
		RTF_HAS_STR(buf, "\"h\": null");
		RTF_HAS_STR(buf, "unbounded priority inversion on 'r1'");
		RTF_EQ_INT(rep.schedulable, RTF_SCHEDULABLE_NO);
	}
	free(buf);
	rtf_check_report_free(&rep);
	rtf_taskset_free(s);
}

RTF_TEST(blocking_pip_by_hand)
{
	blocking_of(HAND("inherit", "rm", ""), 6 * RTF_NS_PER_MS, 4 * RTF_NS_PER_MS, RTF_NS_PER_MS);
}

RTF_TEST(blocking_icpp_by_hand)
{
	blocking_of(HAND("ceiling", "rm", ""), 4 * RTF_NS_PER_MS, 4 * RTF_NS_PER_MS, RTF_NS_PER_MS);
}

RTF_TEST(blocking_srp_by_hand)
{
	blocking_of(HAND("ceiling", "edf", "    deadline: 5ms\n"), 4 * RTF_NS_PER_MS,
		    4 * RTF_NS_PER_MS, RTF_NS_PER_MS);
}

RTF_TEST(blocking_none_is_unbounded)
{
	blocking_of(HAND("none", "rm", ""), RTF_BLOCKING_UNBOUNDED, RTF_BLOCKING_UNBOUNDED,
		    RTF_NS_PER_MS);
}


/* ---- the simulator, job by job ----
 * configs/priority-inversion.yaml on one CPU under rm (by hand): low locks bus at 1ms
 * and holds it 8ms; high (from 2ms) computes 1ms and requests bus at 3ms; medium
 * (from 3ms) computes 20ms.
 *   none     medium preempts low: low resumes at 23, releases at 30; high 30..31,
 *            response 29ms, blocked 27ms
 *   inherit  low runs at high's priority 3..10; high acquires at 10, ends at 11
 *   ceiling  low runs at the ceiling from 1ms: high cannot even start until 9,
 *            requests and acquires at 10, ends at 11 (blocked 0 at the lock)
 * medium then runs 11..31 (none: 3..23) and low ends at 32 in every case. */
struct simout {
	struct rtf_simrun sr;
	struct rtf_taskset *set;
};

static void sim_inversion(const char *proto, const char *sched, struct simout *o)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/configs/priority-inversion.yaml", rtf_test_srcdir());
	struct rtf_override ov[] = { { .key = "resources.bus.protocol", .value = proto },
				     { .key = "duration", .value = "200ms" },
				     { .key = "scheduler", .value = sched } };
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(p, ov, 3, &o->set, &d), 0);
	const struct rtf_sched_ops *ops = NULL;
	RTF_EQ_INT(rtf_simrun_assign(o->set, 10, 89, &ops, &d), 0);
	rtf_simrun_init(&o->sr);
	struct rtf_sim_opts so = { .seed = 1 };
	if (rtf_simrun_exec(&o->sr, o->set, ops, &so, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "simulation failed: %s", d.msg);
}

/* job 0 of task `name`: start, end; its first critical section: request, acquire */
static void job0(const struct simout *o, unsigned task, int64_t start, int64_t end)
{
	for (size_t i = 0; i < o->sr.rs.n; i++) {
		const struct rtf_record *r = &o->sr.rs.rec[i];
		if (r->task == task && r->job == 0) {
			RTF_EQ_INT(r->start_ns, start * RTF_NS_PER_MS);
			RTF_EQ_INT(r->end_ns, end * RTF_NS_PER_MS);
			return;
		}
	}
	rtf_test_fail(__FILE__, __LINE__, "task %u has no job 0", task);
}

static void crit0(const struct simout *o, unsigned task, int64_t req, int64_t acq, int64_t rel)
{
	for (size_t i = 0; i < o->sr.crit.n; i++) {
		const struct rtf_sim_crit_rec *c = &o->sr.crit.rec[i];
		if (c->task == task && c->job == 0) {
			RTF_EQ_INT(c->request_ns, req * RTF_NS_PER_MS);
			RTF_EQ_INT(c->acquire_ns, acq * RTF_NS_PER_MS);
			RTF_EQ_INT(c->release_ns, rel * RTF_NS_PER_MS);
			return;
		}
	}
	rtf_test_fail(__FILE__, __LINE__, "task %u has no critical section in job 0", task);
}

static void sim_done(struct simout *o)
{
	rtf_simrun_fini(&o->sr);
	rtf_taskset_free(o->set);
}

RTF_TEST(sim_inversion_none)
{
	struct simout o;
	sim_inversion("none", "rm", &o);
	job0(&o, 2, 0, 32);  /* low */
	crit0(&o, 2, 1, 1, 30);
	job0(&o, 0, 2, 31);  /* high: 29ms, the inversion */
	crit0(&o, 0, 3, 30, 31);
	job0(&o, 1, 3, 23);  /* medium runs through */
	sim_done(&o);
}

RTF_TEST(sim_inversion_inherit)
{
	struct simout o;
	sim_inversion("inherit", "rm", &o);
	crit0(&o, 2, 1, 1, 10);
	job0(&o, 0, 2, 11);
	crit0(&o, 0, 3, 10, 11);
	job0(&o, 1, 11, 31); /* medium waits for high, which waits for low */
	job0(&o, 2, 0, 32);
	sim_done(&o);
}

RTF_TEST(sim_inversion_ceiling_icpp_and_srp)
{
	static const char *const scheds[] = { "rm", "edf" }; /* ICPP, then SRP */
	for (int k = 0; k < 2; k++) {
		struct simout o;
		sim_inversion("ceiling", scheds[k], &o);
		crit0(&o, 2, 1, 1, 9);
		job0(&o, 0, 9, 11); /* cannot start while low holds the ceiling */
		crit0(&o, 0, 10, 10, 11);
		job0(&o, 1, 11, 31);
		job0(&o, 2, 0, 32);
		/* the simulated response of high is within the analysed bound C + B */
		struct rtf_check_report rep;
		struct rtf_diag d = { .msg = "" };
		RTF_EQ_INT(rtf_analysis_check_set(o.set, NULL, &rep, &d), 0);
		RTF_CMP_INT(11 - 2, <=, (o.set->tasks[0].wcet_ns + rep.blocking_ns[0]) / RTF_NS_PER_MS);
		rtf_check_report_free(&rep);
		sim_done(&o);
	}
}

RTF_TEST(sim_sporadic_arrivals_are_the_runs_stream)
{
	static const char text[] = "name: sp\nduration: 400ms\nscheduler: rm\ncpus: [0]\n"
		"tasks:\n  - name: s\n    kind: load\n    period: 5ms\n    arrival: sporadic\n"
		"    sporadic: {max: 15ms}\n    body: [{compute: 200us}]\n";
	struct rtf_taskset *s = load_text("spsim.yaml", text, NULL, 0);
	const struct rtf_sched_ops *ops = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_simrun_assign(s, 10, 89, &ops, &d), 0);
	struct rtf_simrun sr;
	rtf_simrun_init(&sr);
	struct rtf_sim_opts so = { .seed = 42 };
	RTF_EQ_INT(rtf_simrun_exec(&sr, s, ops, &so, &d), 0);
	/* the same stream the run draws from (rtf__arrival_gap), job by job */
	uint64_t rng = rtf__arrival_seed(42, "s");
	int64_t l = 0;
	RTF_CMP_INT(sr.rs.n, >=, 400 / 15);
	for (size_t i = 0; i < sr.rs.n; i++) {
		RTF_EQ_INT(sr.rs.rec[i].arrival_ns, l);
		l += rtf__arrival_gap(&s->tasks[0], &rng);
	}
	RTF_CMP_INT(l, >=, 400 * RTF_NS_PER_MS); /* and no arrival before the end is missing */
	rtf_simrun_fini(&sr);
	rtf_taskset_free(s);
}

/* ---- sporadic arrivals ---- */

RTF_TEST(sporadic_stream_reproducible_and_within_bounds)
{
	struct rtf_task t = { .name = "s", .period_ns = 10 * RTF_NS_PER_MS,
			      .arrival = RTF_ARRIVAL_SPORADIC,
			      .sporadic_max_ns = 30 * RTF_NS_PER_MS };
	uint64_t a = rtf__arrival_seed(7, "s"), b = rtf__arrival_seed(7, "s");
	uint64_t c = rtf__arrival_seed(8, "s");
	int64_t lo = INT64_MAX, hi = 0;
	int differ = 0;
	for (int i = 0; i < 10000; i++) {
		int64_t g = rtf__arrival_gap(&t, &a);
		RTF_EQ_INT(g, rtf__arrival_gap(&t, &b));
		differ |= g != rtf__arrival_gap(&t, &c);
		lo = g < lo ? g : lo;
		hi = g > hi ? g : hi;
	}
	RTF_CMP_INT(lo, >=, t.period_ns);
	RTF_CMP_INT(hi, <=, t.sporadic_max_ns);
	RTF_CMP_INT(hi - lo, >, 15 * RTF_NS_PER_MS); /* spread over the interval */
	RTF_ASSERT(differ);
	t.arrival = RTF_ARRIVAL_PERIODIC;
	RTF_EQ_INT(rtf__arrival_gap(&t, &a), t.period_ns);
}

/* ---- the kernel's view of a held ceiling ---- */

struct holder {
	struct rtf_locks *L;
	pthread_mutex_t mu;
	pthread_cond_t cv;
	int state; /* 0 start, 1 holding, 2 may release, 3 released, 4 may exit */
	pid_t tid;
	int rc;
};

static void *hold_ceiling(void *arg)
{
	struct holder *h = arg;
	struct sched_param sp = { .sched_priority = 10 };
	h->rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
	h->tid = rtf_gettid();
	const struct rtf_lock_ops *ops = rtf_locks_of(h->L, 1);
	if (h->rc == 0)
		h->rc = ops->acquire(ops->ctx, 0, 0);
	pthread_mutex_lock(&h->mu);
	h->state = 1;
	pthread_cond_broadcast(&h->cv);
	while (h->state != 2)
		pthread_cond_wait(&h->cv, &h->mu);
	pthread_mutex_unlock(&h->mu);
	if (h->rc == 0)
		h->rc = ops->release(ops->ctx, 0, 0);
	pthread_mutex_lock(&h->mu);
	h->state = 3;
	pthread_cond_broadcast(&h->cv);
	while (h->state != 4) /* stay alive until the kernel has been asked again */
		pthread_cond_wait(&h->cv, &h->mu);
	pthread_mutex_unlock(&h->mu);
	return NULL;
}

static unsigned kernel_priority(pid_t tid)
{
	struct rtf_sched_attr a = { .size = sizeof(a) };
	RTF_EQ_INT(rtf_sched_getattr(tid, &a), 0);
	RTF_EQ_INT(a.sched_policy, SCHED_FIFO);
	return a.sched_priority;
}

RTF_TEST(kernel_reports_the_ceiling_while_held)
{
	struct rtf_taskset *s = load_text("ceil.yaml", HEAD
		"resources:\n  - {name: bus, protocol: ceiling}\n"
		"tasks:\n"
		"  - {name: hi, kind: load, period: 10ms, body: [{critical: {resource: bus, compute: 1ms}}]}\n"
		"  - {name: lo, kind: load, period: 20ms, body: [{critical: {resource: bus, compute: 1ms}}]}\n",
		NULL, 0);
	s->tasks[0].as = (struct rtf_assign){ .policy = SCHED_FIFO, .priority = 30, .cpu = -1 };
	s->tasks[1].as = (struct rtf_assign){ .policy = SCHED_FIFO, .priority = 10, .cpu = -1 };
	struct rtf_locks L;
	struct rtf_diag d = { .msg = "" };
	size_t caps[2] = { 4, 4 };
	RTF_EQ_INT(rtf_locks_init(&L, s, caps, &d), 0);
	RTF_EQ_INT(L.ceiling[0], 30);
	L.t0 = rtf_now_ns();
	struct holder h = { .L = &L, .mu = PTHREAD_MUTEX_INITIALIZER,
			    .cv = PTHREAD_COND_INITIALIZER };
	pthread_t th;
	RTF_EQ_INT(pthread_create(&th, NULL, hold_ceiling, &h), 0);
	pthread_mutex_lock(&h.mu);
	while (h.state != 1)
		pthread_cond_wait(&h.cv, &h.mu);
	pthread_mutex_unlock(&h.mu);
	RTF_EQ_INT(h.rc, 0);
	RTF_EQ_INT(kernel_priority(h.tid), 30); /* boosted to the ceiling while held */
	pthread_mutex_lock(&h.mu);
	h.state = 2;
	pthread_cond_broadcast(&h.cv);
	while (h.state != 3)
		pthread_cond_wait(&h.cv, &h.mu);
	pthread_mutex_unlock(&h.mu);
	RTF_EQ_INT(h.rc, 0);
	RTF_EQ_INT(kernel_priority(h.tid), 10); /* back to its own after the release */
	pthread_mutex_lock(&h.mu);
	h.state = 4;
	pthread_cond_broadcast(&h.cv);
	pthread_mutex_unlock(&h.mu);
	pthread_join(th, NULL);
	RTF_EQ_INT(atomic_load(&L.task[1].n), 1);
	RTF_CMP_INT(L.task[1].rec[0].release_ns, >=, L.task[1].rec[0].acquire_ns);
	rtf_locks_fini(&L);
	rtf_taskset_free(s);
}

RTF_TEST(ceiling_refused_under_edf)
{
	struct rtf_taskset *s = load_text("ceil-edf.yaml", HEAD
		"resources:\n  - {name: bus, protocol: ceiling}\n"
		"tasks:\n"
		"  - {name: hi, kind: load, period: 10ms, body: [{critical: {resource: bus, compute: 1ms}}]}\n",
		NULL, 0);
	s->tasks[0].as = (struct rtf_assign){ .policy = SCHED_DEADLINE, .cpu = -1 };
	struct rtf_locks L;
	struct rtf_diag d = { .msg = "" };
	size_t caps[1] = { 4 };
	RTF_ASSERT(rtf_locks_init(&L, s, caps, &d) < 0);
	RTF_HAS_STR(d.msg, ":6: resources.bus: protocol ceiling cannot run: task 'hi' is "
			   "SCHED_DEADLINE");
	RTF_HAS_STR(d.msg, "no deadline ceilings");
	rtf_taskset_free(s);
}

/* ---- real runs ---- */

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	int c;
	while ((c = fgetc(f)) != EOF)
		fputc(c, m);
	fclose(f);
	fclose(m);
	return buf;
}

static void run_set(struct rtf_taskset *s, const char *name, uint64_t seed, char *dir,
		    size_t dlen)
{
	snprintf(dir, dlen, "%s/%s.out", rtf_test_tmpdir(), name);
	struct rtf_run_opts o = { .out_dir = dir, .force = true, .no_trace = true, .quiet = true,
				  .seed = seed };
	struct rtf_run_result res;
	struct rtf_diag d = { .msg = "" };
	if (rtf_run_execute(s, &o, &res, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "run %s failed: %s", name, d.msg);
}

RTF_TEST(run_under_ceiling_blocked_within_icpp_bound)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/configs/priority-inversion.yaml", rtf_test_srcdir());
	struct rtf_override ov[] = { { .key = "resources.bus.protocol", .value = "ceiling" },
				     { .key = "duration", .value = "1s" } };
	struct rtf_taskset *s = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(p, ov, 2, &s, &d), 0);
	struct rtf_check_report rep;
	RTF_EQ_INT(rtf_analysis_check_set(s, NULL, &rep, &d), 0);
	const int64_t bound = rep.blocking_ns[0]; /* high: low's 8ms section */
	RTF_EQ_INT(bound, 8 * RTF_NS_PER_MS);
	rtf_check_report_free(&rep);
	char dir[PATH_MAX];
	run_set(s, "inv-ceiling", 1, dir, sizeof(dir));
	char f[PATH_MAX + 32];
	snprintf(f, sizeof(f), "%s/critical.csv", dir);
	char *csv = slurp(f);
	RTF_ASSERT(csv != NULL);
	RTF_ASSERT(strncmp(csv, "task,job,resource,request_ns,acquire_ns,release_ns\n", 51) == 0);
	unsigned high = 0, low = 0;
	for (char *line = strchr(csv, '\n'); line && line[1]; line = strchr(line + 1, '\n')) {
		char task[32];
		long long job, req, acq, rel;
		RTF_EQ_INT(sscanf(line + 1, "%31[^,],%lld,bus,%lld,%lld,%lld", task, &job, &req,
				  &acq, &rel), 5);
		RTF_ASSERT(req <= acq && acq <= rel);
		if (!strcmp(task, "high")) {
			high++;
			RTF_CMP_INT(acq - req, <, bound);
		} else {
			low++;
		}
	}
	RTF_EQ_INT(high, 20); /* one section per job: 1s / 50ms */
	RTF_EQ_INT(low, 5);
	free(csv);
	snprintf(f, sizeof(f), "%s/summary.json", dir);
	char *sum = slurp(f);
	RTF_HAS_STR(sum, "\"blocked\":{\"sections\":20,");
	RTF_HAS_STR(sum, "\"resources\":[{\"name\":\"bus\",\"protocol\":\"ceiling\",\"ceiling\":");
	free(sum);
	rtf_taskset_free(s);
}

static void arrivals(const char *dir, int64_t *out, unsigned *n, unsigned cap)
{
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_recset_read_csv(p, &rs, &d), 0);
	*n = 0;
	for (size_t i = 0; i < rs.n && *n < cap; i++)
		out[(*n)++] = rs.rec[i].arrival_ns;
	rtf_recset_free(&rs);
}

RTF_TEST(run_sporadic_reproducible_never_closer_than_period)
{
	static const char text[] = "name: sp\nduration: 400ms\nscheduler: rm\ncpus: [0]\n"
		"tasks:\n  - name: s\n    kind: load\n    period: 5ms\n    arrival: sporadic\n"
		"    sporadic: {max: 15ms}\n    body: [{compute: 200us}]\n";
	struct rtf_taskset *s = load_text("sp.yaml", text, NULL, 0);
	char d1[PATH_MAX], d2[PATH_MAX], d3[PATH_MAX];
	run_set(s, "sp1", 42, d1, sizeof(d1));
	run_set(s, "sp2", 42, d2, sizeof(d2));
	run_set(s, "sp3", 43, d3, sizeof(d3));
	int64_t a[200], b[200], c[200];
	unsigned na, nb, nc;
	arrivals(d1, a, &na, 200);
	arrivals(d2, b, &nb, 200);
	arrivals(d3, c, &nc, 200);
	RTF_EQ_INT(na, nb);
	RTF_CMP_INT(na, >=, 400 / 15);
	RTF_CMP_INT(na, <, 400 / 5);
	int differ = nc != na;
	for (unsigned i = 0; i < na; i++) {
		RTF_EQ_INT(a[i], b[i]); /* same seed, same arrivals */
		if (i) {
			RTF_CMP_INT(a[i] - a[i - 1], >=, 5 * RTF_NS_PER_MS);
			RTF_CMP_INT(a[i] - a[i - 1], <=, 15 * RTF_NS_PER_MS);
		}
		if (i < nc)
			differ |= a[i] != c[i];
	}
	RTF_ASSERT(differ); /* another seed, other arrivals */
	uint64_t rng = rtf__arrival_seed(42, "s"); /* and they are the simulator's stream */
	int64_t l = 0;
	for (unsigned i = 0; i < na; i++) {
		RTF_EQ_INT(a[i], l);
		l += rtf__arrival_gap(&s->tasks[0], &rng);
	}
	rtf_taskset_free(s);
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}

/* --best-effort runs every thread SCHED_OTHER: a ceiling resource is refused before
 * the run directory exists (it used to fail with EINVAL in the first lock), with the
 * resource's FILE:LINE and exit 2; inherit still runs under --best-effort. */
RTF_TEST(run_refuses_ceiling_with_best_effort_up_front)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/configs/priority-inversion.yaml", rtf_test_srcdir());
	struct rtf_override ov[] = { { .key = "resources.bus.protocol", .value = "ceiling" },
				     { .key = "duration", .value = "100ms" } };
	struct rtf_taskset *s = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(p, ov, 2, &s, &d), 0);
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/be-ceiling.out", rtf_test_tmpdir());
	struct rtf_run_opts o = { .out_dir = dir, .no_trace = true, .quiet = true, .seed = 1,
				  .best_effort = true };
	struct rtf_run_result res;
	RTF_ASSERT(rtf_run_execute(s, &o, &res, &d) < 0);
	RTF_EQ_INT(rtf_diag_exit(&d), RTF_EXIT_USAGE);
	RTF_ASSERT(strchr(d.msg, '\n') == NULL);
	char want[PATH_MAX + 200];
	snprintf(want, sizeof(want), "%s:16: resources.bus: protocol ceiling cannot run with "
		 "--best-effort: task 'high' would run SCHED_OTHER", p);
	RTF_HAS_STR(d.msg, want);
	FILE *f = fopen(dir, "r");
	RTF_ASSERT(f == NULL); /* nothing was created */
	rtf_taskset_free(s);

	ov[0].value = "inherit";
	RTF_EQ_INT(rtf_config_load(p, ov, 2, &s, &d), 0);
	d.msg[0] = '\0';
	if (rtf_run_execute(s, &o, &res, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "inherit under --best-effort: %s", d.msg);
	rtf_taskset_free(s);
}

/* A resource used by no task is the run's warning too (summary.json), not only check's. */
RTF_TEST(run_warns_of_an_unused_resource)
{
	struct rtf_taskset *s = load_text("unused-run.yaml",
		"name: t\nduration: 100ms\nscheduler: rm\ncpus: [0]\n"
		"resources:\n  - name: bus\n  - name: spare\n"
		"tasks:\n  - {name: x, kind: load, period: 10ms, body: [{critical: {resource: bus, "
		"compute: 100us}}]}\n", NULL, 0);
	char dir[PATH_MAX];
	run_set(s, "unused-run", 1, dir, sizeof(dir));
	char f[PATH_MAX + 32];
	snprintf(f, sizeof(f), "%s/summary.json", dir);
	char *sum = slurp(f);
	RTF_ASSERT(sum != NULL);
	RTF_HAS_STR(sum, "unused-run.yaml:7: resources.spare: used by no task");
	RTF_ASSERT(strstr(sum, "resources.bus: used by no task") == NULL);
	free(sum);
	rtf_taskset_free(s);
}

/* ---- step phases: the kind's own job as one phase of its body ---- */

#define PLANT(body) HEAD "resources:\n  - name: bus\ntasks:\n  - name: p\n    kind: quadrotor\n" \
	"    period: 10ms\n" body

RTF_TEST(step_phase_gets_the_rest_of_wcet)
{
	struct rtf_taskset *s = load_text("step.yaml", PLANT("    wcet: 1ms\n    body:\n"
		"      - compute: 100us\n      - critical: {resource: bus, body: [{step}]}\n"), NULL, 0);
	const struct rtf_task *t = &s->tasks[0];
	static const enum rtf_op_type want[] = { RTF_OP_COMPUTE, RTF_OP_LOCK, RTF_OP_STEP,
						 RTF_OP_UNLOCK };
	RTF_EQ_INT(t->n_body, 4);
	for (unsigned i = 0; i < 4; i++)
		RTF_EQ_INT(t->body[i].type, want[i]);
	RTF_EQ_INT(t->body[2].ns, 900 * RTF_NS_PER_US); /* wcet minus the compute phases */
	RTF_EQ_INT(t->body[2].line, 14);
	RTF_EQ_INT(rtf__body_compute_ns(t), RTF_NS_PER_MS);
	RTF_EQ_INT(rtf__body_longest(t, 0), 900 * RTF_NS_PER_US);
	RTF_ASSERT(!t->wcet_from_body);
	/* a run directory's config.yaml keeps the step (written `- step:`) */
	char saved[PATH_MAX];
	snprintf(saved, sizeof(saved), "%s/step-saved.yaml", rtf_test_tmpdir());
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_save(s, saved, &d), 0);
	struct rtf_taskset *s2 = NULL;
	if (rtf_config_load(saved, NULL, 0, &s2, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "the saved set does not load: %s", d.msg);
	RTF_EQ_INT(s2->tasks[0].n_body, 4);
	RTF_EQ_INT(s2->tasks[0].body[2].type, RTF_OP_STEP);
	RTF_EQ_INT(s2->tasks[0].body[2].ns, 900 * RTF_NS_PER_US);
	rtf_taskset_free(s2);
	rtf_taskset_free(s);
	/* the block form `- step:` is the same phase */
	s = load_text("step2.yaml", PLANT("    wcet: 1ms\n    body:\n      - step:\n"), NULL, 0);
	RTF_EQ_INT(s->tasks[0].n_body, 1);
	RTF_EQ_INT(s->tasks[0].body[0].type, RTF_OP_STEP);
	RTF_EQ_INT(s->tasks[0].body[0].ns, RTF_NS_PER_MS);
	rtf_taskset_free(s);
}

RTF_TEST(bad_step_phases)
{
	expect_bad("s1.yaml", ONE_TASK("    body:\n      - compute: 1ms\n      - step:\n"), 13,
		   "tasks.x.body.1.step: kind 'load' has no step");
	expect_bad("s2.yaml", PLANT("    wcet: 1ms\n    body:\n      - step:\n"
				    "      - critical: {resource: bus, body: [{step: }]}\n"),
		   14, "tasks.p.body.1.critical.body.0.step: a second step (the first is on line 13)");
	expect_bad("s3.yaml", PLANT("    wcet: 1ms\n    body: [{compute: 1ms}]\n"), 12,
		   "tasks.p.body: the body of a quadrotor task needs one step: phase");
	expect_bad("s4.yaml", PLANT("    body: [{step: }]\n"), 11,
		   "tasks.p.body: task 'p': a body with a step needs wcet");
	expect_bad("s5.yaml", PLANT("    wcet: 1ms\n    body: [{compute: 1ms}, {step: }]\n"), 12,
		   "tasks.p.body: task 'p': its compute phases sum to 1ms, leaving nothing of its "
		   "wcet 1ms for the step");
	expect_bad("s6.yaml", PLANT("    wcet: 1ms\n    body: [{step: 1ms}]\n"), 12,
		   "tasks.p.body.0.step: step takes no value, not '1ms'");
	expect_bad("s7.yaml", PLANT("    wcet: 1ms\n    body: [{step: , compute: 1ms}]\n"), 12,
		   "tasks.p.body.0: more than one phase in one entry");
}

static void sim_text(const char *name, const char *text, const char *proto, const char *sched,
		     struct simout *o)
{
	struct rtf_override ov[] = { { .key = "resources.bus.protocol", .value = proto },
				     { .key = "scheduler", .value = sched } };
	o->set = load_text(name, text, ov, 2);
	const struct rtf_sched_ops *ops = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_simrun_assign(o->set, 10, 89, &ops, &d), 0);
	rtf_simrun_init(&o->sr);
	struct rtf_sim_opts so = { .seed = 1 };
	if (rtf_simrun_exec(&o->sr, o->set, ops, &so, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "simulation of %s failed: %s", name, d.msg);
}

/* A plant (T 50ms, wcet 10ms, its step holding bus) below a controller (T 25ms, wcet
 * 5ms: 1ms of compute, then its step holding bus), from 2ms, rm, inherit, by hand:
 * the plant locks at 0 and steps; the controller preempts at 2, computes to 3 and
 * requests bus; the plant, boosted, steps its remaining 8ms to 11 and unlocks, and
 * so drops back below the controller before its job returns: the controller steps
 * 11..15, then the plant's job ends at 15 (as a de-boosted thread is preempted at
 * the unlock). The steps take their wcet shares (10ms, 4ms), and check's B for the
 * controller is the plant's whole step. */
#define STEPSET "name: st\nduration: 20ms\nscheduler: rm\ncpus: [0]\n" \
	"resources:\n  - name: bus\ntasks:\n" \
	"  - name: p\n    kind: quadrotor\n    period: 50ms\n    wcet: 10ms\n" \
	"    body: [{critical: {resource: bus, body: [{step: }]}}]\n" \
	"  - name: c\n    kind: controller\n    period: 25ms\n    offset: 2ms\n    wcet: 5ms\n" \
	"    body: [{compute: 1ms}, {critical: {resource: bus, body: [{step: }]}}]\n" \
	"    controller: {plant: p}\n"

RTF_TEST(sim_and_check_count_the_step_as_its_wcet_share)
{
	struct simout o;
	sim_text("stepsim.yaml", STEPSET, "inherit", "rm", &o);
	job0(&o, 0, 0, 15);
	crit0(&o, 0, 0, 0, 11);
	job0(&o, 1, 2, 15);
	crit0(&o, 1, 3, 11, 15);
	for (size_t i = 0; i < o.sr.rs.n; i++) /* exec = wcet: compute + step share */
		RTF_EQ_INT(o.sr.rs.rec[i].exec_ns, o.set->tasks[o.sr.rs.rec[i].task].wcet_ns);
	struct rtf_check_report rep;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_analysis_check_set(o.set, NULL, &rep, &d), 0);
	RTF_EQ_INT(rep.blocking_ns[1], 10 * RTF_NS_PER_MS); /* the plant's step */
	RTF_EQ_INT(rep.blocking_ns[0], 0);
	RTF_CMP_INT(15 - 2, <=, (o.set->tasks[1].wcet_ns + rep.blocking_ns[1]) / RTF_NS_PER_MS);
	rtf_check_report_free(&rep);
	sim_done(&o);
}

/* ---- locks on several CPUs (partitioned), job by job ----
 * rm on CPUs 0 and 1, every task pinned. CPU 0: h (T 10ms, from 1ms: 1ms, then bus
 * 1ms), z (T 40ms: 3ms). CPU 1: m1 (T 20ms, from 1ms: 5ms), l (T 50ms: bus 4ms, then
 * 1ms). Ranks h < m1 < z < l; bus's ceiling is h's rank. By hand:
 *   none     CPU 1: l locks at 0, m1 preempts it 1..6, l holds bus to 9. CPU 0: z 0..1,
 *            h 1..2 and requests bus at 2: it blocks (suspends, no spinning), z runs
 *            2..4, h acquires at 9 and ends at 10
 *   inherit  at 2 l inherits h's rank on CPU 1 and preempts m1: it unlocks at 5, h
 *            acquires at 5 and ends at 6; m1 resumes 5..9
 *   ceiling  l runs at the ceiling from 0, so m1 cannot preempt it: l unlocks at 4, h
 *            (blocked since 2) acquires at 4 and ends at 5; m1 runs 4..9
 * z ends at 4 and l at 10 in every case. */
#define MPSET "name: mp\nduration: 10ms\nscheduler: rm\ncpus: [0, 1]\n" \
	"resources:\n  - name: bus\ntasks:\n" \
	"  - {name: h, kind: load, period: 10ms, offset: 1ms, cpu: 0,\n" \
	"     body: [{compute: 1ms}, {critical: {resource: bus, compute: 1ms}}]}\n" \
	"  - {name: m1, kind: load, period: 20ms, offset: 1ms, cpu: 1, body: [{compute: 5ms}]}\n" \
	"  - {name: z, kind: load, period: 40ms, cpu: 0, body: [{compute: 3ms}]}\n" \
	"  - {name: l, kind: load, period: 50ms, cpu: 1,\n" \
	"     body: [{critical: {resource: bus, compute: 4ms}}, {compute: 1ms}]}\n"

static void mp_common(const struct simout *o)
{
	job0(o, 2, 0, 4);  /* z: runs while h waits for a lock held on the other CPU */
	job0(o, 3, 0, 10); /* l */
	for (size_t i = 0; i < o->sr.rs.n; i++) /* each job on its own CPU */
		RTF_EQ_INT(o->sr.rs.rec[i].cpu, o->set->tasks[o->sr.rs.rec[i].task].cpu);
}

RTF_TEST(sim_two_cpus_none)
{
	struct simout o;
	sim_text("mp.yaml", MPSET, "none", "rm", &o);
	mp_common(&o);
	crit0(&o, 3, 0, 0, 9);
	job0(&o, 1, 1, 6);
	job0(&o, 0, 1, 10);
	crit0(&o, 0, 2, 9, 10);
	sim_done(&o);
}

RTF_TEST(sim_two_cpus_inherit)
{
	struct simout o;
	sim_text("mp.yaml", MPSET, "inherit", "rm", &o);
	mp_common(&o);
	crit0(&o, 3, 0, 0, 5);
	job0(&o, 1, 1, 9);
	job0(&o, 0, 1, 6);
	crit0(&o, 0, 2, 5, 6);
	sim_done(&o);
}

RTF_TEST(sim_two_cpus_ceiling)
{
	struct simout o;
	sim_text("mp.yaml", MPSET, "ceiling", "rm", &o);
	mp_common(&o);
	crit0(&o, 3, 0, 0, 4);
	job0(&o, 1, 4, 9); /* cannot preempt l at the ceiling */
	job0(&o, 0, 1, 5);
	crit0(&o, 0, 2, 4, 5);
	sim_done(&o);
}

/* pedf: inherit across CPUs is simulated (deadline inheritance), a ceiling resource
 * used from two CPUs is refused (SRP is uniprocessor), and so are migrating tasks. */
RTF_TEST(sim_two_cpus_refusals)
{
	struct simout o;
	sim_text("mp.yaml", MPSET, "inherit", "pedf", &o);
	crit0(&o, 0, 2, 5, 6); /* the same schedule: deadlines order the tasks alike */
	sim_done(&o);
	static const char *const bad[][3] = {
		{ MPSET, "ceiling", "resources.bus: protocol ceiling under 'pedf' is SRP, a "
				    "uniprocessor protocol, and its users are on CPUs 0 and 1" },
		{ "name: g\nduration: 10ms\nscheduler: rm\ncpus: [0, 1]\nresources:\n  - name: bus\n"
		  "tasks:\n  - {name: a, kind: load, period: 10ms, body: [{critical: {resource: bus, "
		  "compute: 1ms}}]}\n",
		  "inherit", "tasks.a: bodies with locks or suspension and sporadic arrivals are "
			     "simulated on one CPU or partitioned" },
	};
	for (unsigned k = 0; k < 2; k++) {
		struct rtf_override ov[] = { { .key = "resources.bus.protocol", .value = bad[k][1] },
					     { .key = "scheduler", .value = k ? "rm" : "pedf" } };
		struct rtf_taskset *s = load_text("mpbad.yaml", bad[k][0], ov, 2);
		const struct rtf_sched_ops *ops = NULL;
		struct rtf_diag d = { .msg = "" };
		RTF_EQ_INT(rtf_simrun_assign(s, 10, 89, &ops, &d), 0);
		struct rtf_simrun sr;
		rtf_simrun_init(&sr);
		struct rtf_sim_opts so = { .seed = 1 };
		RTF_ASSERT(rtf_simrun_exec(&sr, s, ops, &so, &d) < 0);
		RTF_HAS_STR(d.msg, bad[k][2]);
		rtf_simrun_fini(&sr);
		rtf_taskset_free(s);
	}
}

/* ---- a real run: the plant and its controller share a lock ---- */

/* The summary's "final_state":{...} of task `name` (a copy), or NULL. */
static char *final_state(const char *summary, const char *name)
{
	char key[64];
	snprintf(key, sizeof(key), "\"task\":\"%s\"", name);
	const char *t = strstr(summary, key);
	const char *f = t ? strstr(t, "\"final_state\":") : NULL;
	const char *e = f ? strstr(f, "]}") : NULL;
	return e ? strndup(f, (size_t)(e + 2 - f)) : NULL;
}

/* configs/locked-loop.yaml (plant and controller each step holding `state`, a logger
 * holding it 1ms) against the same set without bodies: the critical sections are all
 * there, and the plant ends in the same state - the lock changes when a job runs,
 * never what it computes, as long as each period's order (plant, then controller) is
 * kept, which no miss in either run proves. */
RTF_TEST(run_plant_and_controller_under_a_lock_same_final_state)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/configs/locked-loop.yaml", rtf_test_srcdir());
	struct rtf_override ov[] = { { .key = "duration", .value = "1s" } };
	static const char unlocked[] =
		"name: unlocked\nduration: 1s\nscheduler: rm\ncpus: [0]\ntasks:\n"
		"  - name: plant\n    kind: quadrotor\n    period: 10ms\n    wcet: 300us\n"
		"    quadrotor:\n      dt: 10ms\n      initial: {position: [0, 0, 0.5], attitude: "
		"[0, 0, 0], velocity: [0, 0, 0], angular_velocity: [0, 0, 0]}\n"
		"      forces: [3.4335, 3.4335, 3.4335, 3.4335]\n"
		"  - name: controller\n    kind: controller\n    period: 10ms\n    wcet: 300us\n"
		"    controller: {plant: plant, setpoint: {position: [0, 0, 1], yaw: 0}}\n"
		"  - {name: logger, kind: load, period: 20ms, offset: 9500us, wcet: 1ms, "
		"load: {exec: 1ms}}\n";
	struct rtf_taskset *s = NULL;
	struct rtf_diag d = { .msg = "" };
	char dir[PATH_MAX], dir0[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/locked.out", rtf_test_tmpdir());
	snprintf(dir0, sizeof(dir0), "%s/unlocked.out", rtf_test_tmpdir());
	struct rtf_run_opts o = { .no_trace = true, .force = true, .quiet = true, .seed = 1 };
	struct rtf_run_result res, res0;
	/* the precondition of the comparison: every job of both runs in its period. A
	 * machine busy with other work can make a job of this light set late (a miss
	 * here is the host's, not the lock's): the pair is run again, up to three times */
	for (int attempt = 0; attempt < 3; attempt++) {
		RTF_EQ_INT(rtf_config_load(p, ov, 1, &s, &d), 0);
		o.out_dir = dir;
		if (rtf_run_execute(s, &o, &res, &d) < 0)
			rtf_test_fail(__FILE__, __LINE__, "locked run failed: %s", d.msg);
		rtf_taskset_free(s);
		s = load_text("unlocked.yaml", unlocked, NULL, 0);
		o.out_dir = dir0;
		if (rtf_run_execute(s, &o, &res0, &d) < 0)
			rtf_test_fail(__FILE__, __LINE__, "unlocked run failed: %s", d.msg);
		rtf_taskset_free(s);
		if (res.misses + res.skipped + res0.misses + res0.skipped == 0)
			break;
		fprintf(stderr, "attempt %d: %llu + %llu late or skipped jobs, locked + unlocked; "
			"again\n", attempt + 1,
			(unsigned long long)(res.misses + res.skipped),
			(unsigned long long)(res0.misses + res0.skipped));
	}
	RTF_EQ_INT(res.misses + res.skipped, 0);
	RTF_EQ_INT(res0.misses + res0.skipped, 0);
	RTF_EQ_INT(res.jobs, 250);

	char f[PATH_MAX + 32];
	snprintf(f, sizeof(f), "%s/critical.csv", dir);
	char *csv = slurp(f);
	RTF_ASSERT(csv != NULL);
	unsigned n[3] = { 0, 0, 0 };
	static const char *const names[3] = { "plant", "controller", "logger" };
	for (char *line = strchr(csv, '\n'); line && line[1]; line = strchr(line + 1, '\n')) {
		char task[32];
		long long job, req, acq, rel;
		RTF_EQ_INT(sscanf(line + 1, "%31[^,],%lld,state,%lld,%lld,%lld", task, &job, &req,
				  &acq, &rel), 5);
		RTF_ASSERT(req <= acq && acq <= rel);
		for (unsigned k = 0; k < 3; k++)
			n[k] += !strcmp(task, names[k]);
	}
	RTF_EQ_INT(n[0], 100); /* one section per job */
	RTF_EQ_INT(n[1], 100);
	RTF_EQ_INT(n[2], 50);
	free(csv);

	snprintf(f, sizeof(f), "%s/summary.json", dir);
	char *sum = slurp(f);
	snprintf(f, sizeof(f), "%s/summary.json", dir0);
	char *sum0 = slurp(f);
	RTF_ASSERT(sum != NULL && sum0 != NULL);
	RTF_HAS_STR(sum, "\"blocked\":{\"sections\":100,");
	RTF_HAS_STR(sum, "\"resources\":[{\"name\":\"state\",\"protocol\":\"inherit\"");
	char *fs = final_state(sum, "plant"), *fs0 = final_state(sum0, "plant");
	RTF_ASSERT(fs != NULL && fs0 != NULL);
	RTF_HAS_STR(fs, "\"final_state\":{\"t\":1,");
	RTF_EQ_STR(fs, fs0);
	free(fs);
	free(fs0);
	free(sum);
	free(sum0);
}
