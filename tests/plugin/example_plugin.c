/* example_plugin.c - a small out-of-tree rtframe plugin (see meson.build here).
 *
 * It adds what the built-ins do not have:
 *   scheduler `rr`:      rate monotonic on SCHED_RR: priorities by period (shorter
 *                        period, higher priority; ties by declaration order) from the
 *                        top of the --prio-range band (default 10..89), one level
 *                        per task; `cpu:` pins honoured. Equal-priority tasks would
 *                        round-robin, which is why every task gets its own level.
 *   task kind `counter`: each job adds `step` (a whole number, default 1) to a
 *                        counter; the summary reports the count. Its block shows how
 *                        a plugin kind declares a libcyaml schema and validates it.
 * It uses only the installed plugin headers (pkg-config rtframe) and calls back
 * into rtframe (rtf_diag_set), which the executable exports.
 */
#define _GNU_SOURCE
#include <ctype.h>
#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <rtf_plugin.h>
#include <rtf_sched_os.h>

/* ---------------------------------------------------------------- scheduler rr */

static int rr_configure(const char *arg, struct rtf_diag *d)
{
	if (arg)
		return rtf_diag_set(d, -EINVAL, NULL, 0, "scheduler: rr takes no argument ('%s')",
				    arg);
	return 0;
}

static int rr_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
		     struct rtf_diag *d)
{
	int lo = ctx && ctx->prio_min ? ctx->prio_min : 10;
	int hi = ctx && ctx->prio_max ? ctx->prio_max : 89;
	if ((unsigned)(hi - lo + 1) < set->n_tasks)
		return rtf_diag_set(d, -ERANGE, set->path, 0,
				    "scheduler rr: %u tasks need %u SCHED_RR levels, the band "
				    "%d..%d has %d",
				    set->n_tasks, set->n_tasks, lo, hi, hi - lo + 1);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		struct rtf_task *t = &set->tasks[i];
		int rank = 0;
		for (unsigned j = 0; j < set->n_tasks; j++) {
			const struct rtf_task *o = &set->tasks[j];
			if (o->period_ns < t->period_ns || (o->period_ns == t->period_ns && j < i))
				rank++;
		}
		t->as = (struct rtf_assign){
			.policy = SCHED_RR, .priority = hi - rank, .cpu = t->cpu, .rank = rank,
		};
	}
	return 0;
}

static int rr_apply(const struct rtf_task *t, const struct rtf_sched_ctx *ctx,
		    struct rtf_diag *d)
{
	struct rtf_sched_attr a = { .size = sizeof(a), .sched_policy = SCHED_RR,
				    .sched_priority = (uint32_t)t->as.priority };
	if (ctx && ctx->best_effort)
		a = (struct rtf_sched_attr){ .size = sizeof(a), .sched_policy = SCHED_OTHER };
	if (t->as.cpu >= 0) {
		cpu_set_t m;
		CPU_ZERO(&m);
		CPU_SET(t->as.cpu, &m);
		int rc = pthread_setaffinity_np(pthread_self(), sizeof(m), &m);
		if (rc)
			return rtf_diag_set(d, -rc, NULL, 0, "task %s: cannot pin to CPU %d: %s",
					    t->name, t->as.cpu, strerror(rc));
	}
	int rc = rtf_sched_setattr(0, &a, 0);
	if (rc == -EPERM)
		return rtf_diag_set(d, RTF_E_NOPRIV, NULL, 0,
				    "task %s: no privilege for SCHED_RR priority %u (needs root or "
				    "CAP_SYS_NICE); or use --best-effort",
				    t->name, a.sched_priority);
	if (rc < 0)
		return rtf_diag_set(d, rc, NULL, 0, "task %s: sched_setattr: %s", t->name,
				    strerror(-rc));
	struct rtf_sched_attr got = { .size = sizeof(got) };
	rc = rtf_sched_getattr(0, &got);
	if (rc < 0 || got.sched_policy != a.sched_policy ||
	    got.sched_priority != a.sched_priority)
		return rtf_diag_set(d, -EIO, NULL, 0, "task %s: the kernel reports policy %u "
				    "priority %u", t->name, got.sched_policy, got.sched_priority);
	return 0;
}

static int64_t rr_sim_key(const struct rtf_sim_job *job, int64_t now_ns)
{
	(void)now_ns;
	return job->task->as.rank;
}

static const struct rtf_sched_ops rr_ops = {
	.version = RTF_SCHED_VERSION,
	.name = "rr",
	.summary = "rate monotonic on SCHED_RR (example plugin)",
	.flags = RTF_SCHED_FIXED_PRIORITY,
	.configure = rr_configure,
	.assign = rr_assign,
	.apply = rr_apply,
	.sim_key = rr_sim_key,
};

/* --------------------------------------------------------------- kind counter */

struct counter_block {
	char *step;
};

static const cyaml_schema_field_t counter_fields[] = {
	CYAML_FIELD_STRING_PTR("step", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
			       struct counter_block, step, 1, CYAML_UNLIMITED),
	CYAML_FIELD_END
};

static const cyaml_schema_value_t counter_schema = {
	CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct counter_block, counter_fields),
};

struct counter_state {
	unsigned long long step, value, jobs;
};

static int counter_init(const struct rtf_task *task, const struct rtf_task_env *env,
			void **state, struct rtf_diag *diag)
{
	const struct counter_block *b = task->block;
	unsigned long long step = 1;
	if (b && b->step) {
		char *end;
		errno = 0;
		step = strtoull(b->step, &end, 10);
		if (!isdigit((unsigned char)b->step[0]) || *end || errno || step == 0 ||
		    step > 1000000)
			return rtf_diag_set(diag, -EINVAL, env && env->set ? env->set->path : NULL,
					    env && env->line_of ? env->line_of(env, "counter.step")
								: task->line,
					    "tasks.%s.counter.step: '%s' is not a whole number "
					    "1..1000000",
					    task->name, b->step);
	}
	struct counter_state *s = calloc(1, sizeof(*s));
	if (!s)
		return -ENOMEM;
	s->step = step;
	*state = s;
	return 0;
}

static int counter_job(void *vs, const struct rtf_job_info *job)
{
	(void)job;
	struct counter_state *s = vs;
	s->value += s->step;
	s->jobs++;
	return 0;
}

static void counter_report(void *vs, FILE *json)
{
	const struct counter_state *s = vs;
	fprintf(json, ",\"counter\":{\"value\":%llu,\"jobs\":%llu}", s->value, s->jobs);
}

static void counter_fini(void *vs)
{
	free(vs);
}

static const struct rtf_task_kind counter_kind = {
	.version = RTF_TASK_KIND_VERSION,
	.name = "counter",
	.summary = "adds `step` to a counter every job (example plugin)",
	.block_schema = &counter_schema,
	.init = counter_init,
	.job = counter_job,
	.report = counter_report,
	.fini = counter_fini,
};

/* ------------------------------------------------------------------- the table */

static const struct rtf_sched_ops *const schedulers[] = { &rr_ops, NULL };
static const struct rtf_task_kind *const kinds[] = { &counter_kind, NULL };

RTF_PLUGIN_EXPORT const struct rtf_plugin rtframe_plugin = {
	RTF_PLUGIN_HEADER("example"),
	.schedulers = schedulers,
	.kinds = kinds,
};
