/* test_config.c - the YAML task-set loader through its C API (rtf_config.h).
 *
 * The binary registers its own task kinds and scheduler, so it depends on nobody
 * else's plugins: kind `probe` has a block exercising every libcyaml value type the
 * validator handles (float, int16, bool, enum, fixed and bounded lists, nested
 * mapping, flags, string, list of mappings), kind `other` a one-key block, kind
 * `bare` no block; scheduler `tsched` accepts anything.
 *
 * Every error class of the loader has a case that checks the code, the file, the
 * line and the key named in the one-line message. Fixtures: tests/data/config/.
 */
#include <dirent.h>
#include <errno.h>
#include <stdbool.h>
#include <sys/stat.h>
#include <unistd.h>

#include "json_mini.h"
#include "rtf_config.h"
#include "rtf_sched.h"
#include "rtf_task.h"
#include "rtf_test.h"
#include "rtf_time.h"

/* ---- the probe kind ---- */

struct probe_inner {
	int32_t a;
};

struct probe_step {
	char *at;
	double v;
};

enum probe_mode { PROBE_SLOW, PROBE_FAST };

struct probe_block {
	double gain;
	int16_t *count;
	bool flag;
	int mode;
	double vec[3];
	int32_t *list;
	uint32_t list_count;
	struct probe_inner *inner;
	unsigned opts;
	char *label;
	struct probe_step *steps;
	uint32_t steps_count;
};

static const cyaml_strval_t probe_modes[] = { { "slow", PROBE_SLOW }, { "fast", PROBE_FAST } };
static const cyaml_strval_t probe_opts[] = { { "red", 1 }, { "green", 2 }, { "blue", 4 } };
static const cyaml_schema_value_t probe_double = { CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double) };
static const cyaml_schema_value_t probe_int = { CYAML_VALUE_INT(CYAML_FLAG_DEFAULT, int32_t) };
static const cyaml_schema_field_t probe_inner_fields[] = {
	CYAML_FIELD_INT("a", CYAML_FLAG_DEFAULT, struct probe_inner, a),
	CYAML_FIELD_END,
};
static const cyaml_schema_field_t probe_step_fields[] = {
	CYAML_FIELD_STRING_PTR("at", CYAML_FLAG_POINTER, struct probe_step, at, 0, CYAML_UNLIMITED),
	CYAML_FIELD_FLOAT("v", CYAML_FLAG_DEFAULT, struct probe_step, v),
	CYAML_FIELD_END,
};
static const cyaml_schema_value_t probe_step_schema = {
	CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct probe_step, probe_step_fields),
};
static const cyaml_schema_field_t probe_fields[] = {
	CYAML_FIELD_FLOAT("gain", CYAML_FLAG_DEFAULT, struct probe_block, gain),
	CYAML_FIELD_INT_PTR("count", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct probe_block,
			    count),
	CYAML_FIELD_BOOL("flag", CYAML_FLAG_OPTIONAL, struct probe_block, flag),
	CYAML_FIELD_ENUM("mode", CYAML_FLAG_OPTIONAL | CYAML_FLAG_STRICT, struct probe_block, mode,
			 probe_modes, 2),
	CYAML_FIELD_SEQUENCE_FIXED("vec", CYAML_FLAG_OPTIONAL, struct probe_block, vec,
				   &probe_double, 3),
	CYAML_FIELD_SEQUENCE("list", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct probe_block,
			     list, &probe_int, 0, 4),
	CYAML_FIELD_MAPPING_PTR("inner", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
				struct probe_block, inner, probe_inner_fields),
	CYAML_FIELD_FLAGS("opts", CYAML_FLAG_OPTIONAL | CYAML_FLAG_STRICT, struct probe_block, opts,
			  probe_opts, 3),
	CYAML_FIELD_STRING_PTR("label", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
			       struct probe_block, label, 0, CYAML_UNLIMITED),
	CYAML_FIELD_SEQUENCE("steps", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct probe_block,
			     steps, &probe_step_schema, 0, CYAML_UNLIMITED),
	CYAML_FIELD_END,
};
static const cyaml_schema_value_t probe_schema = {
	CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct probe_block, probe_fields),
};

struct other_block {
	int32_t n;
};
static const cyaml_schema_field_t other_fields[] = {
	CYAML_FIELD_INT("n", CYAML_FLAG_DEFAULT, struct other_block, n),
	CYAML_FIELD_END,
};
static const cyaml_schema_value_t other_schema = {
	CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct other_block, other_fields),
};

static int kind_init(const struct rtf_task *t, const struct rtf_task_env *e, void **state,
		     struct rtf_diag *d)
{
	*state = NULL;
	return 0;
}

static int kind_job(void *state, const struct rtf_job_info *job)
{
	return 0;
}

static const struct rtf_task_kind kind_probe = {
	.version = RTF_TASK_KIND_VERSION,
	.name = "probe",
	.summary = "test kind with a block of every value type",
	.block_schema = &probe_schema,
	.init = kind_init,
	.job = kind_job,
};
static const struct rtf_task_kind kind_other = {
	.version = RTF_TASK_KIND_VERSION,
	.name = "other",
	.summary = "test kind with a small block",
	.block_schema = &other_schema,
	.init = kind_init,
	.job = kind_job,
};
static const struct rtf_task_kind kind_bare = {
	.version = RTF_TASK_KIND_VERSION,
	.name = "bare",
	.summary = "test kind without a block",
	.init = kind_init,
	.job = kind_job,
};

static int tsched_assign(struct rtf_taskset *set, const struct rtf_sched_ctx *ctx,
			 struct rtf_diag *d)
{
	return 0;
}

static const struct rtf_sched_ops tsched = {
	.version = RTF_SCHED_VERSION,
	.name = "tsched",
	.summary = "test scheduler",
	.assign = tsched_assign,
};

__attribute__((constructor)) static void register_test_plugins(void)
{
	if (rtf_kind_register(&kind_probe) < 0 || rtf_kind_register(&kind_other) < 0 ||
	    rtf_kind_register(&kind_bare) < 0 || rtf_sched_register(&tsched) < 0) {
		fprintf(stderr, "test_config: cannot register the test kinds/scheduler\n");
		exit(1);
	}
}

/* ---- helpers ---- */

static const char *fixture(const char *name)
{
	static char path[4096];
	snprintf(path, sizeof(path), "%s/tests/data/config/%s", rtf_test_srcdir(), name);
	return path;
}

static const char *write_tmp(const char *name, const char *text)
{
	static char path[4096];
	snprintf(path, sizeof(path), "%s/%s", rtf_test_tmpdir(), name);
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f != NULL);
	fputs(text, f);
	RTF_ASSERT(fclose(f) == 0);
	return path;
}

static struct rtf_taskset *load_ok_ov(const char *path, const struct rtf_override *ov,
				      size_t n_ov)
{
	struct rtf_taskset *set = NULL;
	struct rtf_diag diag = { .msg = "" };
	int rc = rtf_config_load(path, ov, n_ov, &set, &diag);
	if (rc != 0 || !set)
		rtf_test_fail(__FILE__, __LINE__, "loading %s failed (%d): %s", path, rc, diag.msg);
	RTF_EQ_STR(diag.msg, "");
	return set;
}

static struct rtf_taskset *load_ok(const char *name)
{
	return load_ok_ov(fixture(name), NULL, 0);
}

/* Load must fail with a negative code, no set, and a one-line message that ends
 * with `want` right after "<path>" (want starts with ":LINE: ..." or ": ..."). */
static void expect_bad_path(const char *path, const struct rtf_override *ov, size_t n_ov,
			    const char *want)
{
	struct rtf_taskset *set = (struct rtf_taskset *)1;
	struct rtf_diag diag = { .msg = "" };
	int rc = rtf_config_load(path, ov, n_ov, &set, &diag);
	if (rc >= 0)
		rtf_test_fail(__FILE__, __LINE__, "%s loaded (rc %d) but must fail with \"%s\"", path,
			      rc, want);
	RTF_ASSERT(set == NULL);
	RTF_ASSERT(strchr(diag.msg, '\n') == NULL);
	char full[4096];
	if (want[0] == ':')
		snprintf(full, sizeof(full), "%s%s", path, want);
	else
		snprintf(full, sizeof(full), "%s", want);
	if (strncmp(diag.msg, full, strlen(full)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "message\n  \"%s\"\ndoes not start with\n  \"%s\"",
			      diag.msg, full);
}

static void expect_bad(const char *name, const char *want)
{
	expect_bad_path(fixture(name), NULL, 0, want);
}

static const struct probe_block *probe_of(const struct rtf_task *t)
{
	RTF_EQ_STR(t->kind->name, "probe");
	RTF_ASSERT(t->block != NULL);
	return t->block;
}

/* ---- good files ---- */

RTF_TEST(good_minimal_defaults)
{
	struct rtf_taskset *s = load_ok("good-minimal.yaml");
	RTF_EQ_STR(s->name, "base");
	RTF_EQ_INT(s->duration_ns, 2 * RTF_NS_PER_S);
	RTF_EQ_STR(s->scheduler, "tsched");
	RTF_ASSERT(s->partition == NULL);
	RTF_EQ_INT(s->n_tasks, 1);
	const struct rtf_task *t = &s->tasks[0];
	RTF_EQ_STR(t->name, "a");
	RTF_EQ_INT(t->period_ns, 10 * RTF_NS_PER_MS);
	RTF_EQ_INT(t->deadline_ns, t->period_ns); /* D defaults to T */
	RTF_EQ_INT(t->wcet_ns, 0);
	RTF_EQ_INT(t->bcet_ns, 0);
	RTF_EQ_INT(t->offset_ns, 0);
	RTF_EQ_INT(t->jitter_ns, 0);
	RTF_EQ_INT(t->blocking_ns, 0);
	RTF_ASSERT(!t->has_priority);
	RTF_EQ_INT(t->cpu, -1);
	RTF_EQ_INT(t->on_overrun, RTF_OVERRUN_CONTINUE);
	RTF_EQ_INT(t->line, 6);
	const struct probe_block *b = probe_of(t);
	RTF_NEAR(b->gain, 1.5, 0);
	RTF_ASSERT(b->count == NULL);
	RTF_ASSERT(b->inner == NULL);
	RTF_EQ_INT(b->list_count, 0);
	/* cpus default: every online CPU, in order */
	RTF_ASSERT(!s->cpus_given);
	RTF_EQ_INT(s->n_cpus, sysconf(_SC_NPROCESSORS_ONLN));
	for (unsigned i = 1; i < s->n_cpus; i++)
		RTF_CMP_INT(s->cpus[i], >, s->cpus[i - 1]);
	rtf_taskset_free(s);
}

static void check_full(const struct rtf_taskset *s)
{
	RTF_EQ_STR(s->name, "full-set.v2");
	RTF_EQ_INT(s->duration_ns, 1500 * RTF_NS_PER_MS);
	RTF_EQ_STR(s->scheduler, "tsched:7");
	RTF_EQ_STR(s->partition, "worst-fit");
	RTF_ASSERT(s->cpus_given);
	RTF_EQ_INT(s->n_cpus, 2);
	RTF_EQ_INT(s->cpus[0], 0);
	RTF_EQ_INT(s->cpus[1], 1);
	RTF_EQ_INT(s->n_tasks, 3);

	const struct rtf_task *p = &s->tasks[0];
	RTF_EQ_STR(p->name, "plant");
	RTF_EQ_INT(p->period_ns, 25 * RTF_NS_PER_MS);
	RTF_EQ_INT(p->deadline_ns, 20 * RTF_NS_PER_MS);
	RTF_EQ_INT(p->wcet_ns, 5 * RTF_NS_PER_MS);
	RTF_EQ_INT(p->bcet_ns, 1500 * RTF_NS_PER_US);
	RTF_EQ_INT(p->offset_ns, RTF_NS_PER_MS);
	RTF_EQ_INT(p->jitter_ns, 100 * RTF_NS_PER_US);
	RTF_EQ_INT(p->blocking_ns, 200);
	RTF_ASSERT(p->has_priority);
	RTF_EQ_INT(p->priority, -19);
	RTF_EQ_INT(p->cpu, 1);
	RTF_EQ_INT(p->on_overrun, RTF_OVERRUN_SKIP);
	const struct probe_block *b = probe_of(p);
	RTF_NEAR(b->gain, 0.0116, 0);
	RTF_ASSERT(b->count != NULL);
	RTF_EQ_INT(*b->count, -300);
	RTF_ASSERT(b->flag);
	RTF_EQ_INT(b->mode, PROBE_FAST);
	RTF_NEAR(b->vec[0], 1.25, 0);
	RTF_NEAR(b->vec[1], -2.5, 0);
	RTF_NEAR(b->vec[2], 3e-3, 0);
	RTF_EQ_INT(b->list_count, 3);
	RTF_EQ_INT(b->list[0], 4);
	RTF_EQ_INT(b->list[1], 16);
	RTF_EQ_INT(b->list[2], -7);
	RTF_ASSERT(b->inner != NULL);
	RTF_EQ_INT(b->inner->a, 2147483647);
	RTF_EQ_INT(b->opts, 1 | 4);
	RTF_EQ_STR(b->label, "quoted, with: punctuation # and a hash");
	RTF_EQ_INT(b->steps_count, 2);
	RTF_EQ_STR(b->steps[0].at, "5s");
	RTF_NEAR(b->steps[1].v, -1.0, 0);

	const struct rtf_task *c = &s->tasks[1];
	RTF_EQ_STR(c->name, "ctl_2");
	RTF_EQ_STR(c->kind->name, "other");
	RTF_EQ_INT(((const struct other_block *)c->block)->n, 3);
	RTF_EQ_INT(c->deadline_ns, 10 * RTF_NS_PER_MS);
	RTF_EQ_INT(c->wcet_ns, 2 * RTF_NS_PER_MS);

	const struct rtf_task *i = &s->tasks[2];
	RTF_EQ_STR(i->kind->name, "bare");
	RTF_ASSERT(i->block == NULL);
	RTF_NEAR(rtf_taskset_util(s), 0.2 + 0.2, 1e-12);
}

RTF_TEST(good_full_every_field)
{
	struct rtf_taskset *s = load_ok("good-full.yaml");
	check_full(s);
	RTF_EQ_INT(s->tasks[0].line, 8);
	RTF_EQ_INT(s->tasks[1].line, 39);
	RTF_EQ_INT(s->tasks[2].line, 45);
	rtf_taskset_free(s);
}

RTF_TEST(good_anchors_and_aliases)
{
	struct rtf_taskset *s = load_ok("good-anchors.yaml");
	RTF_EQ_INT(s->n_tasks, 2);
	RTF_NEAR(probe_of(&s->tasks[0])->gain, 2.0, 0);
	RTF_NEAR(probe_of(&s->tasks[1])->gain, 2.0, 0);
	RTF_NEAR(probe_of(&s->tasks[1])->vec[2], 3.0, 0);
	rtf_taskset_free(s);
}

RTF_TEST(key_lines)
{
	struct rtf_taskset *s = load_ok("good-full.yaml");
	RTF_EQ_INT(rtf_config_line(s, "name"), 2);
	RTF_EQ_INT(rtf_config_line(s, "duration"), 3);
	RTF_EQ_INT(rtf_config_line(s, "cpus"), 5);
	RTF_EQ_INT(rtf_config_line(s, "tasks"), 7);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant"), 8);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.period"), 10);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.probe"), 20);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.probe.vec"), 25);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.probe.list.1"), 28);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.probe.inner.a"), 31);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.probe.steps.1.at"), 37);
	RTF_EQ_INT(rtf_config_line(s, "tasks.ctl_2.other.n"), 44);
	RTF_EQ_INT(rtf_config_line(s, "tasks.1.other.n"), 44); /* by index too */
	/* the nearest enclosing key that exists */
	RTF_EQ_INT(rtf_config_line(s, "tasks.idle.deadline"), 45);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.probe.nosuch"), 20);
	RTF_EQ_INT(rtf_config_line(s, "tasks.nosuch.period"), 7);
	RTF_EQ_INT(rtf_config_line(s, "nosuch"), 0);
	rtf_taskset_free(s);
}

/* ---- empty and malformed files ---- */

RTF_TEST(bad_empty_file)
{
	expect_bad("bad-empty.yaml", ":1: empty file");
	expect_bad("bad-comments-only.yaml", ":1: empty file");
}

RTF_TEST(bad_missing_file)
{
	char path[4096];
	snprintf(path, sizeof(path), "%s/does-not-exist.yaml", rtf_test_tmpdir());
	struct rtf_taskset *s = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(path, NULL, 0, &s, &d), -ENOENT);
	RTF_HAS_STR(d.msg, "does-not-exist.yaml: cannot read task set");
	expect_bad_path(rtf_test_tmpdir(), NULL, 0, ": is a directory");
}

RTF_TEST(bad_yaml_syntax)
{
	expect_bad("bad-syntax.yaml", ":9: YAML syntax error: did not find expected ',' or ']'");
}

RTF_TEST(bad_deep_nesting_refused_before_parsing)
{
	/* 100,000 nested brackets: libyaml's scanner alone would take tens of seconds;
	 * refused at the 65th level with FILE:LINE */
	size_t n = 100000;
	char *text = malloc(n + 32);
	RTF_ASSERT(text != NULL);
	memset(text, '[', n);
	text[n] = '\0';
	const char *p = write_tmp("deep.yaml", text);
	free(text);
	expect_bad_path(p, NULL, 0, ":1: nesting deeper than 64 levels");
	/* block nesting counts the same */
	char block[64 * 140 + 64] = "a:\n";
	for (int i = 1; i < 70; i++) {
		size_t used = strlen(block);
		snprintf(block + used, sizeof(block) - used, "%*sb:\n", 2 * i, "");
	}
	expect_bad_path(write_tmp("deepblock.yaml", block), NULL, 0,
			":65: nesting deeper than 64 levels");
}

RTF_TEST(bad_utf8_and_control_characters_name_the_line)
{
	expect_bad_path(write_tmp("utf8.yaml", "name: x\nduration: 1s\nscheduler: \xff\n"), NULL, 0,
			":3: YAML syntax error: invalid leading UTF-8 octet");
	expect_bad_path(write_tmp("ctl.yaml", "name: x\n\nduration: 1s\x01\n"), NULL, 0,
			":3: YAML syntax error: control characters are not allowed");
}

RTF_TEST(bad_nul_inside_a_value)
{
	/* "10ms\0" must not be read as 10ms */
	expect_bad_path(write_tmp("nul.yaml", "name: x\nscheduler: rm\nduration: \"10ms\\0\"\n"),
			NULL, 0, ":3: a value contains a NUL character");
}

RTF_TEST(bad_two_documents)
{
	expect_bad("bad-two-documents.yaml", ":11: a second YAML document");
}

RTF_TEST(bad_top_level_not_mapping)
{
	expect_bad("bad-top-not-mapping.yaml", ":2: (top level): expected a mapping, got a list");
}

/* ---- keys ---- */

RTF_TEST(bad_unknown_keys)
{
	expect_bad("bad-unknown-top-key.yaml",
		   ":4: sheduler: unknown key (did you mean 'scheduler'?)");
	expect_bad("bad-unknown-task-key.yaml",
		   ":9: tasks.a.priorty: unknown key (did you mean 'priority'?)");
	expect_bad("bad-unknown-block-key.yaml",
		   ":11: tasks.a.probe.gian: unknown key (did you mean 'gain'?)");
	expect_bad("bad-unknown-key-far.yaml",
		   ":9: tasks.a.colour: unknown key (known keys: name, kind, period");
}

RTF_TEST(bad_missing_keys_point_at_owner)
{
	/* libcyaml would point at the last key it read; we point at the mapping's key */
	expect_bad("bad-missing-top-key.yaml", ":2: duration: missing required key");
	expect_bad("bad-missing-period.yaml", ":6: tasks.a.period: missing required key");
	expect_bad("bad-missing-block-key.yaml", ":9: tasks.a.probe.gain: missing required key");
}

RTF_TEST(bad_duplicate_key)
{
	expect_bad("bad-duplicate-key.yaml",
		   ":9: tasks.a.period: duplicate key (first given on line 8)");
}

/* ---- types ---- */

RTF_TEST(bad_wrong_types)
{
	expect_bad("bad-type-tasks.yaml", ":5: tasks: expected a list, got '3'");
	expect_bad("bad-type-period.yaml", ":8: tasks.a.period: expected a string, got a list");
	expect_bad("bad-type-block.yaml", ":9: tasks.a.probe: expected a mapping, got '3'");
	expect_bad("bad-null-block.yaml", ":9: tasks.a.probe: no value; expected a mapping");
	expect_bad("bad-type-key.yaml", ":9: tasks.a: a key must be a plain name, not a list");
}

RTF_TEST(bad_integers)
{
	expect_bad("bad-int-junk.yaml", ":9: tasks.a.priority: '1x' is not an integer");
	expect_bad("bad-int-range.yaml",
		   ":9: tasks.a.priority: 3000000000 is out of range -2147483648..2147483647");
	expect_bad("bad-int-octal.yaml", ":11: tasks.a.probe.count: '010' has a leading zero");
	expect_bad("bad-block-int-range.yaml",
		   ":11: tasks.a.probe.count: 40000 is out of range -32768..32767");
	expect_bad("bad-cpu-negative.yaml", ":9: tasks.a.cpu: CPU -2 is out of range 0..1023 (or -1: not pinned)");
	expect_bad("bad-cpu-range.yaml", ":9: tasks.a.cpu: CPU 5000 is out of range 0..1023 (or -1: not pinned)");
}

RTF_TEST(bad_cpus)
{
	expect_bad("bad-cpu-not-listed.yaml", ":10: tasks.a.cpu: CPU 1 is not in the set's cpus");
	expect_bad("bad-cpus-twice.yaml", ":8: cpus.2: CPU 0 is listed twice");
}

RTF_TEST(bad_floats_bools_enums)
{
	expect_bad("bad-float-junk.yaml", ":10: tasks.a.probe.gain: '1.5x' is not a number");
	expect_bad("bad-float-range.yaml",
		   ":10: tasks.a.probe.gain: 1e999 is out of range for a double");
	expect_bad("bad-bool.yaml", ":11: tasks.a.probe.flag: 'maybe' is not a boolean");
	expect_bad("bad-enum.yaml",
		   ":11: tasks.a.probe.mode: 'medium' is not one of: slow, fast");
	expect_bad("bad-overrun.yaml",
		   ":9: tasks.a.on_overrun: 'drop' is not one of: continue, skip");
	expect_bad("bad-partition.yaml",
		   ":5: partition: 'next-fit' is not one of: first-fit, worst-fit, best-fit");
}

RTF_TEST(bad_list_lengths)
{
	expect_bad("bad-list-short.yaml",
		   ":11: tasks.a.probe.vec: expected a list of exactly 3, got 2");
	expect_bad("bad-list-long.yaml",
		   ":11: tasks.a.probe.list: expected a list of at most 4, got 5");
	expect_bad("bad-no-tasks.yaml", ":5: tasks: expected a list of at least 1, got 0");
	/* a bad entry is reported on its own line */
	expect_bad("bad-list-entry.yaml", ":13: tasks.a.probe.vec.1: 'x' is not a number");
}

RTF_TEST(bad_flags_reported_by_libcyaml)
{
	/* flags are left to libcyaml: its log and backtrace become one line */
	struct rtf_taskset *s = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_CMP_INT(rtf_config_load(fixture("bad-flags.yaml"), NULL, 0, &s, &d), <, 0);
	RTF_ASSERT(s == NULL);
	RTF_ASSERT(strchr(d.msg, '\n') == NULL);
	RTF_HAS_STR(d.msg, "bad-flags.yaml:11: tasks.a.probe.opts");
	RTF_HAS_STR(d.msg, "purple");
}

/* ---- references ---- */

RTF_TEST(bad_scheduler_name)
{
	expect_bad("bad-scheduler.yaml", ":4: scheduler: unknown scheduler 'nosuch' (known: ");
	struct rtf_diag d = { .msg = "" };
	struct rtf_taskset *s = NULL;
	rtf_config_load(fixture("bad-scheduler.yaml"), NULL, 0, &s, &d);
	RTF_HAS_STR(d.msg, "tsched");
}

RTF_TEST(scheduler_argument_not_checked_here)
{
	/* "tsched:7" in good-full.yaml: only the name part is looked up */
	struct rtf_override ov = { "scheduler", "tsched:anything", NULL };
	struct rtf_taskset *s = load_ok_ov(fixture("good-minimal.yaml"), &ov, 1);
	RTF_EQ_STR(s->scheduler, "tsched:anything");
	rtf_taskset_free(s);
}

RTF_TEST(bad_kind_name)
{
	expect_bad("bad-kind.yaml", ":7: tasks.a.kind: unknown kind 'quadrotr' (known: ");
}

RTF_TEST(bad_duplicate_task_names)
{
	expect_bad("bad-duplicate-task.yaml",
		   ":11: tasks.a: duplicate task name (first used on line 6)");
}

RTF_TEST(bad_names)
{
	expect_bad("bad-set-name.yaml", ":2: name: '../evil' is not a valid task-set name");
	expect_bad("bad-task-name.yaml", ":6: tasks: task name 'a.b' is not valid");
}

/* ---- relations ---- */

RTF_TEST(bad_deadline_longer_than_period)
{
	expect_bad("bad-deadline.yaml",
		   ":9: tasks.a.deadline: deadline 30ms is longer than period 10ms");
}

RTF_TEST(bad_wcet_exceeds_deadline)
{
	expect_bad("bad-wcet.yaml", ":10: tasks.a.wcet: wcet 9ms exceeds the deadline 8ms");
	expect_bad("bad-wcet-period.yaml",
		   ":9: tasks.a.wcet: wcet 11ms exceeds the deadline 10ms (= period)");
}

RTF_TEST(bad_bcet)
{
	expect_bad("bad-bcet.yaml", ":10: tasks.a.bcet: bcet 3ms exceeds wcet 2ms");
	expect_bad("bad-bcet-alone.yaml", ":9: tasks.a.bcet: bcet is given without wcet");
}

RTF_TEST(bad_zero_period)
{
	expect_bad("bad-period-zero.yaml", ":8: tasks.a.period: period must be greater than 0");
}

/* ---- kind blocks ---- */

RTF_TEST(bad_block_of_other_kind)
{
	expect_bad("bad-block-mismatch.yaml",
		   ":9: tasks.a.other: block 'other' does not match kind 'probe'");
}

RTF_TEST(bad_two_blocks)
{
	expect_bad("bad-two-blocks.yaml",
		   ":11: tasks.a.other: block 'other' does not match kind 'probe'");
}

RTF_TEST(bad_block_for_kind_without_block)
{
	expect_bad("bad-block-blockless.yaml",
		   ":9: tasks.a.bare: kind 'bare' takes no parameter block");
}

/* a plugin's kind used without --plugin: its block is not an "unknown key" */
RTF_TEST(bad_block_of_unregistered_kind_asks_for_the_plugin)
{
	const char *p = write_tmp("plugkind.yaml", "name: x\nduration: 1s\nscheduler: tsched\n"
						   "tasks:\n  - name: a\n    kind: counter\n"
						   "    period: 1ms\n    counter: {step: 1}\n");
	expect_bad_path(p, NULL, 0,
			":8: tasks.a.counter: kind 'counter' is not built in: it needs --plugin "
			"FILE.so (the plugin that provides it)");
}

RTF_TEST(block_absent_is_null)
{
	const char *p = write_tmp("noblock.yaml", "name: x\nduration: 1s\nscheduler: tsched\n"
						  "tasks:\n  - {name: a, kind: probe, period: 1ms}\n");
	struct rtf_taskset *s = load_ok_ov(p, NULL, 0);
	RTF_ASSERT(s->tasks[0].block == NULL); /* the kind's init decides what that means */
	rtf_taskset_free(s);
}

/* ---- durations ---- */

RTF_TEST(values_whose_release_arithmetic_could_overflow_are_refused)
{
	/* period or offset near the int64 limit: a false runaway, negative start times
	 * and millions of skipped jobs in a run; refused at load, at the edges */
	const char *p = write_tmp("edge.yaml", "name: x\nduration: 1s\nscheduler: tsched\n"
					       "tasks:\n  - {name: a, kind: probe, period: 1ms}\n");
	struct rtf_override ov = { .key = "tasks.a.period", .value = "9223372036s" };
	expect_bad_path(p, &ov, 1, ":5: tasks.a: offset + duration + 4 periods + deadline exceed");
	ov = (struct rtf_override){ .key = "tasks.a.offset", .value = "9223372036s" };
	expect_bad_path(p, &ov, 1, ":5: tasks.a: offset + duration + 4 periods + deadline exceed");
	ov = (struct rtf_override){ .key = "duration", .value = "9223372036s" };
	expect_bad_path(p, &ov, 1, ":2: duration: longer than rtframe's time range");
	/* the limit: offset + 1 s + 4 ms + 1 ms = RTF_TIME_RANGE_NS passes, 1 ns more does not */
	char off[64];
	snprintf(off, sizeof(off), "%lldns", (long long)(RTF_TIME_RANGE_NS - 1005000000LL));
	ov = (struct rtf_override){ .key = "tasks.a.offset", .value = off };
	struct rtf_taskset *s = load_ok_ov(p, &ov, 1);
	rtf_taskset_free(s);
	snprintf(off, sizeof(off), "%lldns", (long long)(RTF_TIME_RANGE_NS - 1005000000LL + 1));
	ov = (struct rtf_override){ .key = "tasks.a.offset", .value = off };
	expect_bad_path(p, &ov, 1, ":5: tasks.a: offset + duration");
}

RTF_TEST(bad_durations)
{
	expect_bad("bad-duration-bare.yaml",
		   ":8: tasks.a.period: '25' has no unit (use ns, us, ms or s)");
	expect_bad("bad-duration-negative.yaml", ":8: tasks.a.period: '-5ms' is negative");
	expect_bad("bad-duration-unit.yaml", ":3: duration: '2min' has an unknown unit 'min'");
	expect_bad("bad-duration-junk.yaml", ":9: tasks.a.offset: '5ms!' has trailing junk");
	expect_bad("bad-duration-overflow.yaml", ":9: tasks.a.jitter: '99999999999s' overflows");
	expect_bad("bad-duration-fine.yaml", ":9: tasks.a.blocking: '1.5ns' is finer than 1 ns");
	expect_bad("bad-duration-empty.yaml", ":9: tasks.a.wcet: empty duration");
}

/* ---- overrides ---- */

RTF_TEST(override_parse)
{
	char a[] = "tasks.a.period=5ms", b[] = "cpus=0,1", c[] = "name=";
	struct rtf_override ov;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_override_parse(a, &ov, &d), 0);
	RTF_EQ_STR(ov.key, "tasks.a.period");
	RTF_EQ_STR(ov.value, "5ms");
	RTF_EQ_INT(rtf_override_parse(b, &ov, &d), 0);
	RTF_EQ_STR(ov.value, "0,1"); /* only the first '=' splits */
	RTF_EQ_INT(rtf_override_parse(c, &ov, &d), 0);
	RTF_EQ_STR(ov.value, "");
	RTF_EQ_STR(d.msg, "");

	char e1[] = "duration";
	RTF_CMP_INT(rtf_override_parse(e1, &ov, &d), <, 0);
	RTF_HAS_STR(d.msg, "--set duration: expected KEY=VALUE");
	char e2[] = "=5s";
	d.msg[0] = '\0';
	RTF_CMP_INT(rtf_override_parse(e2, &ov, &d), <, 0);
	RTF_HAS_STR(d.msg, "--set =5s: expected KEY=VALUE");
	char e3[] = "tasks..period=5ms";
	d.msg[0] = '\0';
	RTF_CMP_INT(rtf_override_parse(e3, &ov, &d), <, 0);
	RTF_HAS_STR(d.msg, "--set tasks..period: malformed key");
}

RTF_TEST(override_top_level_and_tasks)
{
	struct rtf_override ov[] = {
		{ "duration", "5s", NULL },
		{ "name", "renamed", NULL },
		{ "scheduler", "tsched:3", NULL },
		{ "partition", "first-fit", NULL },
		{ "cpus", "1,0", NULL },
		{ "tasks.plant.period", "50ms", NULL },
		{ "tasks.plant.priority", "7", NULL },
		{ "tasks.plant.on_overrun", "continue", NULL },
		{ "tasks.plant.cpu", "-1", NULL },               /* unpins (the file says 1) */
		{ "tasks.idle.deadline", "500ms", NULL },       /* not in the file: added */
		{ "tasks.ctl_2.other.n", "9", NULL },
	};
	struct rtf_taskset *s = load_ok_ov(fixture("good-full.yaml"), ov, 11);
	RTF_EQ_INT(s->duration_ns, 5 * RTF_NS_PER_S);
	RTF_EQ_STR(s->name, "renamed");
	RTF_EQ_STR(s->scheduler, "tsched:3");
	RTF_EQ_STR(s->partition, "first-fit");
	RTF_EQ_INT(s->n_cpus, 2);
	RTF_EQ_INT(s->cpus[0], 1);
	RTF_EQ_INT(s->tasks[0].period_ns, 50 * RTF_NS_PER_MS);
	RTF_EQ_INT(s->tasks[0].priority, 7);
	RTF_EQ_INT(s->tasks[0].on_overrun, RTF_OVERRUN_CONTINUE);
	RTF_EQ_INT(s->tasks[0].cpu, -1);
	RTF_EQ_INT(s->tasks[2].deadline_ns, 500 * RTF_NS_PER_MS);
	RTF_EQ_INT(((const struct other_block *)s->tasks[1].block)->n, 9);
	/* untouched keys keep their lines */
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.wcet"), 12);
	RTF_EQ_INT(rtf_config_line(s, "tasks.plant.period"), 10);
	RTF_EQ_INT(rtf_config_line(s, "tasks.idle.deadline"), 45); /* added: its task's line */
	rtf_taskset_free(s);
}

RTF_TEST(override_kind_block_fields)
{
	struct rtf_override ov[] = {
		{ "tasks.plant.probe.gain", "2.5", NULL },
		{ "tasks.plant.probe.vec", "[3.4, 3.4,3.4]", NULL },
		{ "tasks.plant.probe.list", "1,2", NULL },
		{ "tasks.plant.probe.label", "a b, c: d", NULL },
		{ "tasks.plant.probe.steps.1.at", "9s", NULL },
		{ "tasks.plant.probe.mode", "slow", NULL },
	};
	struct rtf_taskset *s = load_ok_ov(fixture("good-full.yaml"), ov, 6);
	const struct probe_block *b = probe_of(&s->tasks[0]);
	RTF_NEAR(b->gain, 2.5, 0);
	RTF_NEAR(b->vec[0], 3.4, 0);
	RTF_NEAR(b->vec[2], 3.4, 0);
	RTF_EQ_INT(b->list_count, 2);
	RTF_EQ_INT(b->list[1], 2);
	RTF_EQ_STR(b->label, "a b, c: d");
	RTF_EQ_STR(b->steps[1].at, "9s");
	RTF_EQ_INT(b->mode, PROBE_SLOW);
	rtf_taskset_free(s);

	/* blocks and nested mappings the file does not have are created */
	struct rtf_override ov2[] = {
		{ "tasks.a.probe.inner.a", "-4", NULL },
		{ "tasks.a.probe.vec", "1,2,3", NULL },
	};
	s = load_ok_ov(fixture("good-minimal.yaml"), ov2, 2);
	b = probe_of(&s->tasks[0]);
	RTF_ASSERT(b->inner != NULL);
	RTF_EQ_INT(b->inner->a, -4);
	RTF_NEAR(b->vec[1], 2, 0);
	rtf_taskset_free(s);

	const char *p = write_tmp("noblock2.yaml", "name: x\nduration: 1s\nscheduler: tsched\n"
						   "tasks:\n  - {name: a, kind: probe, period: 1ms}\n");
	struct rtf_override ov3 = { "tasks.a.probe.gain", "4", NULL };
	s = load_ok_ov(p, &ov3, 1);
	RTF_NEAR(probe_of(&s->tasks[0])->gain, 4, 0);
	rtf_taskset_free(s);
}

RTF_TEST(override_bad_paths)
{
	const char *f = fixture("good-full.yaml");
	struct rtf_override o;
	o = (struct rtf_override){ "durration", "5s", NULL };
	expect_bad_path(f, &o, 1, "--set durration: no such key 'durration' (known: name, duration");
	o = (struct rtf_override){ "tasks.nosuch.period", "5ms", NULL };
	expect_bad_path(f, &o, 1,
			"--set tasks.nosuch.period: no such key 'nosuch' (entries: plant, ctl_2, idle)");
	o = (struct rtf_override){ "tasks.plant.perod", "5ms", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.perod: no such key 'perod'");
	o = (struct rtf_override){ "tasks.plant.other.n", "1", NULL };
	expect_bad_path(f, &o, 1,
			"--set tasks.plant.other.n: no such key 'other' (this task is of kind 'probe')");
	o = (struct rtf_override){ "tasks.plant.probe.gian", "1", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.probe.gian: no such key 'gian'");
	o = (struct rtf_override){ "tasks.plant.probe", "1", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.probe: 'probe' is a mapping");
	o = (struct rtf_override){ "tasks.plant", "1", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant: 'plant' is a whole entry");
	o = (struct rtf_override){ "duration.x", "1", NULL };
	expect_bad_path(f, &o, 1, "--set duration.x: no such key 'x' ('duration' is a value)");
	o = (struct rtf_override){ "tasks.plant.probe.steps", "1", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.probe.steps: 'steps' is a list of mappings");
	o = (struct rtf_override){ "tasks.plant.probe.steps.5.at", "1s", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.probe.steps.5.at: no such key '5'");
	o = (struct rtf_override){ "cpus", "0,,1", NULL };
	expect_bad_path(f, &o, 1, "--set cpus: empty entry in list value '0,,1'");
	o = (struct rtf_override){ "name", "a\x8f\xd1", NULL };
	expect_bad_path(f, &o, 1, "--set name: value is not valid UTF-8 text");
	o = (struct rtf_override){ "cpus", "0,\xff", NULL };
	expect_bad_path(f, &o, 1, "--set cpus: value is not valid UTF-8 text");
}

RTF_TEST(override_bad_values_name_the_override)
{
	const char *f = fixture("good-full.yaml");
	struct rtf_override o;
	o = (struct rtf_override){ "tasks.plant.priority", "1x", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.priority: '1x' is not an integer");
	o = (struct rtf_override){ "duration", "5", NULL };
	expect_bad_path(f, &o, 1, "--set duration: '5' has no unit");
	o = (struct rtf_override){ "tasks.plant.probe.vec", "1,2", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.probe.vec: expected a list of exactly 3, got 2");
	o = (struct rtf_override){ "scheduler", "nosuch", NULL };
	expect_bad_path(f, &o, 1, "--set scheduler: unknown scheduler 'nosuch'");
	o = (struct rtf_override){ "tasks.plant.deadline", "30ms", NULL };
	expect_bad_path(f, &o, 1,
			"--set tasks.plant.deadline: deadline 30ms is longer than period 25ms");
	/* an override creating a block with a missing required key */
	o = (struct rtf_override){ "tasks.plant.probe.inner.b", "1", NULL };
	expect_bad_path(f, &o, 1, "--set tasks.plant.probe.inner.b: no such key 'b'");
}

RTF_TEST(override_keeps_lines_of_file_errors)
{
	/* an override applied, then an error from the file still names the file's line */
	struct rtf_override o = { "duration", "9s", NULL };
	expect_bad_path(fixture("bad-deadline.yaml"), &o, 1,
			":9: tasks.a.deadline: deadline 30ms is longer than period 10ms");
	/* overriding the period makes the file's deadline the offender, at its line */
	o = (struct rtf_override){ "tasks.a.period", "5ms", NULL };
	const char *p = write_tmp("dl.yaml", "name: x\nduration: 1s\nscheduler: tsched\ntasks:\n"
					     "  - name: a\n    kind: bare\n    period: 10ms\n"
					     "    deadline: 8ms\n");
	expect_bad_path(p, &o, 1, ":8: tasks.a.deadline: deadline 8ms is longer than period 5ms");
	/* and an override can repair a bad file */
	o = (struct rtf_override){ "tasks.a.deadline", "5ms", NULL };
	struct rtf_taskset *s = load_ok_ov(fixture("bad-deadline.yaml"), &o, 1);
	RTF_EQ_INT(s->tasks[0].deadline_ns, 5 * RTF_NS_PER_MS);
	rtf_taskset_free(s);
}

RTF_TEST(override_adds_missing_top_level_keys)
{
	struct rtf_override o[] = { { "cpus", "[0]", NULL }, { "partition", "first-fit", NULL } };
	struct rtf_taskset *s = load_ok_ov(fixture("good-minimal.yaml"), o, 2);
	RTF_ASSERT(s->cpus_given);
	RTF_EQ_INT(s->n_cpus, 1);
	RTF_EQ_INT(s->cpus[0], 0);
	RTF_EQ_STR(s->partition, "first-fit");
	rtf_taskset_free(s);
	/* and a missing required key can be supplied: the file lacks duration */
	struct rtf_override d = { "duration", "3s", NULL };
	s = load_ok_ov(fixture("bad-missing-top-key.yaml"), &d, 1);
	RTF_EQ_INT(s->duration_ns, 3 * RTF_NS_PER_S);
	rtf_taskset_free(s);
}

RTF_TEST(override_later_wins)
{
	struct rtf_override o[] = { { "duration", "3s", NULL }, { "duration", "4s", NULL } };
	struct rtf_taskset *s = load_ok_ov(fixture("good-minimal.yaml"), o, 2);
	RTF_EQ_INT(s->duration_ns, 4 * RTF_NS_PER_S);
	rtf_taskset_free(s);
}

/* ---- saving ---- */

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	RTF_ASSERT(f != NULL);
	static char buf[65536];
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return strdup(buf);
}

static void expect_equal_sets(const struct rtf_taskset *a, const struct rtf_taskset *b)
{
	RTF_EQ_STR(a->name, b->name);
	RTF_EQ_INT(a->duration_ns, b->duration_ns);
	RTF_EQ_STR(a->scheduler, b->scheduler);
	RTF_EQ_INT(a->cpus_given, b->cpus_given);
	RTF_EQ_INT(a->n_cpus, b->n_cpus);
	for (unsigned i = 0; i < a->n_cpus; i++)
		RTF_EQ_INT(a->cpus[i], b->cpus[i]);
	RTF_ASSERT((a->partition == NULL) == (b->partition == NULL));
	if (a->partition)
		RTF_EQ_STR(a->partition, b->partition);
	RTF_EQ_INT(a->n_tasks, b->n_tasks);
	for (unsigned i = 0; i < a->n_tasks; i++) {
		const struct rtf_task *x = &a->tasks[i], *y = &b->tasks[i];
		RTF_EQ_STR(x->name, y->name);
		RTF_ASSERT(x->kind == y->kind);
		RTF_EQ_INT(x->period_ns, y->period_ns);
		RTF_EQ_INT(x->deadline_ns, y->deadline_ns);
		RTF_EQ_INT(x->wcet_ns, y->wcet_ns);
		RTF_EQ_INT(x->bcet_ns, y->bcet_ns);
		RTF_EQ_INT(x->offset_ns, y->offset_ns);
		RTF_EQ_INT(x->jitter_ns, y->jitter_ns);
		RTF_EQ_INT(x->blocking_ns, y->blocking_ns);
		RTF_EQ_INT(x->has_priority, y->has_priority);
		RTF_EQ_INT(x->priority, y->priority);
		RTF_EQ_INT(x->cpu, y->cpu);
		RTF_EQ_INT(x->on_overrun, y->on_overrun);
		RTF_ASSERT((x->block == NULL) == (y->block == NULL));
	}
}

RTF_TEST(save_round_trip)
{
	struct rtf_taskset *a = load_ok("good-full.yaml");
	char p1[4096], p2[4096];
	snprintf(p1, sizeof(p1), "%s/saved1.yaml", rtf_test_tmpdir());
	snprintf(p2, sizeof(p2), "%s/saved2.yaml", rtf_test_tmpdir());
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_save(a, p1, &d), 0);
	struct rtf_taskset *b = load_ok_ov(p1, NULL, 0);
	expect_equal_sets(a, b);
	check_full(b); /* every block value survived, including floats and flags */
	/* saving the reloaded set gives the same text, except the source-file comment */
	RTF_EQ_INT(rtf_config_save(b, p2, &d), 0);
	char *t1 = slurp(p1), *t2 = slurp(p2);
	RTF_ASSERT(strchr(t1, '\n') && strchr(t2, '\n'));
	RTF_EQ_STR(strchr(strchr(t1, '\n') + 1, '\n'), strchr(strchr(t2, '\n') + 1, '\n'));
	/* durations are exact strings, defaults explicit */
	RTF_HAS_STR(t1, "bcet: 1500us");
	RTF_HAS_STR(t1, "cpus: [0, 1]"); /* lists of scalars in flow style */
	RTF_HAS_STR(t1, "list: [4, 16, -7]");
	RTF_HAS_STR(t1, "duration: 1500ms");
	RTF_ASSERT(strstr(t1, "deadline: 10ms") != NULL); /* ctl_2's default D, written */
	free(t1);
	free(t2);
	rtf_taskset_free(a);
	rtf_taskset_free(b);
}

/* release_lead: a duration shorter than the period, or auto; saved as given */
RTF_TEST(release_lead_is_a_duration_below_the_period_or_auto)
{
	struct rtf_taskset *a = load_ok("good-minimal.yaml");
	RTF_EQ_INT(a->tasks[0].release_lead_ns, 0);
	rtf_taskset_free(a);
	struct rtf_override fx[] = { { "tasks.a.release_lead", "250us", NULL } };
	a = load_ok_ov(fixture("good-minimal.yaml"), fx, 1);
	RTF_EQ_INT(a->tasks[0].release_lead_ns, 250000);
	char p[4096];
	snprintf(p, sizeof(p), "%s/saved-lead.yaml", rtf_test_tmpdir());
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_save(a, p, &d), 0);
	char *t = slurp(p);
	RTF_HAS_STR(t, "release_lead: 250us");
	free(t);
	rtf_taskset_free(a);
	struct rtf_override au[] = { { "tasks.a.release_lead", "auto", NULL } };
	a = load_ok_ov(fixture("good-minimal.yaml"), au, 1);
	RTF_EQ_INT(a->tasks[0].release_lead_ns, RTF_LEAD_AUTO);
	RTF_EQ_INT(rtf_config_save(a, p, &d), 0);
	struct rtf_taskset *b = load_ok_ov(p, NULL, 0);
	RTF_EQ_INT(b->tasks[0].release_lead_ns, RTF_LEAD_AUTO);
	rtf_taskset_free(a);
	rtf_taskset_free(b);
	const char *y = "name: x\n"
			"duration: 1s\n"
			"scheduler: tsched\n"
			"tasks:\n"
			"  - name: a\n"
			"    kind: probe\n"
			"    period: 10ms\n"
			"    release_lead: %s\n"
			"    probe: {gain: 1}\n";
	static const struct {
		const char *value, *want;
	} bad[] = {
		{ "10ms", ":8: tasks.a.release_lead: release_lead 10ms must be shorter than the "
			  "period 10ms" },
		{ "20ms", ":8: tasks.a.release_lead: release_lead 20ms must be shorter" },
		{ "100", ":8: tasks.a.release_lead: " },
		{ "autox", ":8: tasks.a.release_lead: " },
	};
	for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		char text[512];
		snprintf(text, sizeof(text), y, bad[i].value);
		expect_bad_path(write_tmp("lead.yaml", text), NULL, 0, bad[i].want);
	}
}

RTF_TEST(save_round_trip_defaults_and_overrides)
{
	struct rtf_override o[] = { { "tasks.a.probe.gain", "0.1", NULL }, { "tasks.a.wcet", "1ms", NULL } };
	struct rtf_taskset *a = load_ok_ov(fixture("good-minimal.yaml"), o, 2);
	char p[4096];
	snprintf(p, sizeof(p), "%s/saved3.yaml", rtf_test_tmpdir());
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_save(a, p, &d), 0);
	struct rtf_taskset *b = load_ok_ov(p, NULL, 0);
	expect_equal_sets(a, b);
	RTF_NEAR(probe_of(&b->tasks[0])->gain, 0.1, 0); /* exact double */
	RTF_ASSERT(!b->cpus_given); /* default cpus stay the default */
	rtf_taskset_free(a);
	rtf_taskset_free(b);
}

RTF_TEST(save_unwritable_path)
{
	struct rtf_taskset *a = load_ok("good-minimal.yaml");
	struct rtf_diag d = { .msg = "" };
	char p[4096];
	snprintf(p, sizeof(p), "%s/no/such/dir/x.yaml", rtf_test_tmpdir());
	RTF_CMP_INT(rtf_config_save(a, p, &d), <, 0);
	RTF_HAS_STR(d.msg, "x.yaml: cannot write");
	rtf_taskset_free(a);
}

/* ---- printing ---- */

RTF_TEST(print_table)
{
	struct rtf_taskset *s = load_ok("good-full.yaml");
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	rtf_taskset_print(f, s);
	fclose(f);
	RTF_HAS_STR(buf, "task set 'full-set.v2'");
	RTF_HAS_STR(buf, "scheduler tsched:7, cpus 0-1, duration 1500ms, partition worst-fit");
	/* plant: C 5ms, T 25ms, D 20ms, offset 1ms, cpu 1, prio -19, U 0.2 */
	RTF_HAS_STR(buf, "plant            probe       5ms       25ms      20ms      1ms       1    -19   0.2000");
	RTF_HAS_STR(buf, "ctl_2            other       2ms       10ms      10ms      0ns       -    -     0.2000");
	RTF_HAS_STR(buf, "idle             bare        -         1s        1s");
	RTF_HAS_STR(buf, "total utilization 0.4000 over 3 tasks (1 without wcet, counted as 0)");
	free(buf);
	rtf_taskset_free(s);
}

RTF_TEST(free_null_is_safe)
{
	rtf_taskset_free(NULL);
	RTF_EQ_INT(rtf_config_line(NULL, "name"), 0);
}

/* ---- the command line: rtframe check (real kinds and schedulers: load, rm) ---- */

static int check_cli(const char *args, char *out, size_t cap)
{
	char cmd[8192];
	snprintf(cmd, sizeof(cmd), "cd '%s/tests/data/config' && '%s' check %s", rtf_test_srcdir(),
		 rtf_test_rtframe(), args);
	return rtf_test_run(cmd, out, cap);
}

/* exit status 2 and exactly one line "rtframe: <want>..." */
static void cli_bad(const char *args, const char *want)
{
	char out[8192];
	int rc = check_cli(args, out, sizeof(out));
	if (rc != 2)
		rtf_test_fail(__FILE__, __LINE__, "rtframe check %s: exit %d, expected 2; output: %s",
			      args, rc, out);
	char full[1024];
	snprintf(full, sizeof(full), "rtframe: %s", want);
	if (strncmp(out, full, strlen(full)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe check %s said\n  %s\nexpected it to start with\n  %s",
			      args, out, full);
	char *nl = strchr(out, '\n');
	RTF_ASSERT(nl != NULL && nl[1] == '\0'); /* one line */
}

RTF_TEST(cli_good_file)
{
	char out[8192];
	RTF_EQ_INT(check_cli("cli-good.yaml", out, sizeof(out)), 0);
	RTF_HAS_STR(out, "task set 'cli' (cli-good.yaml)");
	RTF_HAS_STR(out, "scheduler rm");
	RTF_HAS_STR(out, "burn             load        3ms       10ms      10ms");
	RTF_HAS_STR(out, "bg               load        4ms       40ms      30ms");
	RTF_HAS_STR(out, "total utilization 0.4000 over 2 tasks");
}

RTF_TEST(cli_bad_files_exit_2_one_line)
{
	cli_bad("cli-bad-unknown-key.yaml",
		"cli-bad-unknown-key.yaml:9: tasks.burn.perod: unknown key (did you mean 'period'?)");
	cli_bad("cli-bad-duration.yaml", "cli-bad-duration.yaml:8: tasks.burn.period: '10' has no unit");
	cli_bad("cli-bad-wcet.yaml",
		"cli-bad-wcet.yaml:9: tasks.burn.wcet: wcet 12ms exceeds the deadline 10ms");
	cli_bad("cli-bad-kind.yaml", "cli-bad-kind.yaml:7: tasks.burn.kind: unknown kind 'lod'");
	cli_bad("cli-bad-scheduler.yaml",
		"cli-bad-scheduler.yaml:4: scheduler: unknown scheduler 'rn' (known: rm");
	cli_bad("cli-bad-block.yaml",
		"cli-bad-block.yaml:9: tasks.burn.quadrotor: block 'quadrotor' does not match kind 'load'");
	cli_bad("cli-bad-priority.yaml",
		"cli-bad-priority.yaml:9: tasks.burn.priority: '5x' is not an integer");
	cli_bad("bad-empty.yaml", "bad-empty.yaml:1: empty file");
	cli_bad("no-such-file.yaml", "no-such-file.yaml: cannot read task set");
}

/* A task set written to the test's tmpdir; its path in path. */
static void write_set(const char *name, const char *text, char *path, size_t len)
{
	snprintf(path, len, "%s/%s", rtf_test_tmpdir(), name);
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f != NULL);
	fputs(text, f);
	RTF_EQ_INT(fclose(f), 0);
}

/* rtframe check on path: exit 2 and exactly the line "rtframe: PATH:want". */
static void cli_bad_kind(const char *path, const char *want)
{
	char out[8192], full[8192];
	int rc = check_cli(path, out, sizeof(out));
	if (rc != 2)
		rtf_test_fail(__FILE__, __LINE__, "rtframe check %s: exit %d, expected 2; output: %s",
			      path, rc, out);
	snprintf(full, sizeof(full), "rtframe: %s:%s", path, want);
	/* a warning line (exec without wcet, ...) may come before the error */
	char *e = out, *nl0;
	while (strstr(e, ": warning: ") && (nl0 = strchr(e, '\n')) &&
	       strstr(e, ": warning: ") < nl0)
		e = nl0 + 1;
	if (e != out)
		memmove(out, e, strlen(e) + 1);
	if (strncmp(out, full, strlen(full)) != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe check said\n  %s\nexpected it to start with\n  %s",
			      out, full);
	char *nl = strchr(out, '\n');
	RTF_ASSERT(nl != NULL && nl[1] == '\0'); /* one line, nothing printed before it */
}

/* Errors only a kind's init (or link) sees are check's errors too, not only run's. */
RTF_TEST(cli_kind_blocks_are_checked_like_a_run)
{
	char path[4096];
	write_set("kind-bad-fleet.yaml",
		  "name: k\n"
		  "duration: 1s\n"
		  "scheduler: rm\n"
		  "tasks:\n"
		  "  - name: plant\n"
		  "    kind: quadrotor\n"
		  "    period: 10ms\n"
		  "    quadrotor:\n"
		  "      fleet: 0\n",
		  path, sizeof(path));
	cli_bad_kind(path, "9: tasks.plant.quadrotor.fleet: must be between 1 and");
	write_set("kind-bad-exec.yaml",
		  "name: k\n"
		  "duration: 1s\n"
		  "scheduler: rm\n"
		  "tasks:\n"
		  "  - name: burn\n"
		  "    kind: load\n"
		  "    period: 10ms\n"
		  "    load:\n"
		  "      exec: 3 ms please\n",
		  path, sizeof(path));
	cli_bad_kind(path, "9: tasks.burn.load.exec: '3 ms please' is not a duration");
	write_set("kind-bad-exec-range.yaml",
		  "name: k\n"
		  "duration: 1s\n"
		  "scheduler: rm\n"
		  "tasks:\n"
		  "  - name: burn\n"
		  "    kind: load\n"
		  "    period: 10ms\n"
		  "    load: {exec: 0us}\n",
		  path, sizeof(path));
	cli_bad_kind(path, "8: tasks.burn.load.exec: 0us is outside");
	/* link: a controller whose plant is not a quadrotor task */
	write_set("kind-bad-link.yaml",
		  "name: k\n"
		  "duration: 1s\n"
		  "scheduler: rm\n"
		  "tasks:\n"
		  "  - name: burn\n"
		  "    kind: load\n"
		  "    period: 10ms\n"
		  "    load: {exec: 1ms}\n"
		  "  - name: ctl\n"
		  "    kind: controller\n"
		  "    period: 10ms\n"
		  "    controller:\n"
		  "      plant: burn\n",
		  path, sizeof(path));
	cli_bad_kind(path, "13: tasks.ctl.controller.plant: task 'burn' is a load task");
	/* the same values through --set are named as well */
	char out[8192], args[4096 + 64];
	write_set("kind-good.yaml",
		  "name: k\n"
		  "duration: 1s\n"
		  "scheduler: rm\n"
		  "tasks:\n"
		  "  - name: plant\n"
		  "    kind: quadrotor\n"
		  "    period: 10ms\n"
		  "    quadrotor:\n"
		  "      fleet: 3\n",
		  path, sizeof(path));
	RTF_EQ_INT(check_cli(path, out, sizeof(out)), 0);
	snprintf(args, sizeof(args), "%s --set tasks.plant.quadrotor.fleet=0", path);
	RTF_EQ_INT(check_cli(args, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "tasks.plant.quadrotor.fleet: must be between 1 and");
}

RTF_TEST(cli_overrides)
{
	char out[8192];
	RTF_EQ_INT(check_cli("cli-good.yaml --set tasks.burn.wcet=1ms --set=duration=3s --scheduler edf",
			     out, sizeof(out)),
		   0);
	RTF_HAS_STR(out, "scheduler edf");
	RTF_HAS_STR(out, "duration 3s");
	RTF_HAS_STR(out, "burn             load        1ms");
	/* --scheduler wins over --set scheduler= whatever the order */
	RTF_EQ_INT(check_cli("cli-good.yaml --scheduler edf --set scheduler=rm", out, sizeof(out)), 0);
	RTF_HAS_STR(out, "scheduler edf");
	cli_bad("cli-good.yaml --set tasks.burn.load.exex=1ms",
		"--set tasks.burn.load.exex: no such key 'exex' (known: exec");
	cli_bad("cli-good.yaml --set tasks.nope.period=1ms", "--set tasks.nope.period: no such key 'nope'");
	cli_bad("cli-good.yaml --set duration", "--set duration: expected KEY=VALUE");
	cli_bad("cli-good.yaml --scheduler nosuch", "--scheduler: unknown scheduler 'nosuch'");
	cli_bad("cli-good.yaml --set tasks.burn.deadline=20ms",
		"--set tasks.burn.deadline: deadline 20ms is longer than period 10ms");
}

RTF_TEST(cli_json)
{
	char out[16384];
	RTF_EQ_INT(check_cli("cli-good.yaml --json", out, sizeof(out)), 0);
	struct jm root;
	if (!jm_parse(out, &root))
		rtf_test_fail(__FILE__, __LINE__, "not one JSON document: %s", out);
	RTF_EQ_INT(jm_get(&root, "file_version")->num, 1);
	RTF_EQ_STR(jm_get(&root, "name")->str, "cli");
	RTF_EQ_STR(jm_get(&root, "scheduler")->str, "rm");
	RTF_NEAR(jm_get(&root, "utilization")->num, 0.4, 1e-12);
	struct jm *tasks = jm_get(&root, "tasks");
	RTF_ASSERT(tasks && tasks->t == JM_ARR);
	RTF_EQ_INT(tasks->n, 2);
	struct jm *bg = &tasks->items[1];
	RTF_EQ_STR(jm_get(bg, "task")->str, "bg");
	RTF_EQ_STR(jm_get(bg, "kind")->str, "load");
	RTF_ASSERT(jm_get(bg, "wcet_ns")->is_int);
	RTF_EQ_INT(jm_get(bg, "wcet_ns")->num, 4000000);
	RTF_EQ_INT(jm_get(bg, "period_ns")->num, 40000000);
	RTF_EQ_INT(jm_get(bg, "deadline_ns")->num, 30000000);
	RTF_NEAR(jm_get(bg, "utilization")->num, 0.1, 1e-15);
	jm_free(&root);
}

RTF_TEST(cli_usage_and_help)
{
	char out[16384];
	RTF_EQ_INT(check_cli("--help", out, sizeof(out)), 0);
	RTF_HAS_STR(out, "SYNOPSIS");
	RTF_HAS_STR(out, "EXIT STATUS");
	RTF_HAS_STR(out, "EXAMPLES");
	RTF_EQ_INT(check_cli("", out, sizeof(out)), 2);
	RTF_HAS_STR(out, "missing CONFIG");
	RTF_EQ_INT(check_cli("cli-good.yaml --frobnicate", out, sizeof(out)), 2);
	RTF_HAS_STR(out, "unknown option '--frobnicate'");
	RTF_ASSERT(strstr(out, "did you mean") == NULL); /* nothing near: no hint */
	/* a near miss of an option gets the hint keys get, --opt=VALUE included */
	RTF_EQ_INT(check_cli("cli-good.yaml --schedular rm", out, sizeof(out)), 2);
	RTF_HAS_STR(out, "unknown option '--schedular' (did you mean '--scheduler'?)");
	RTF_EQ_INT(check_cli("cli-good.yaml --sett=x=1", out, sizeof(out)), 2);
	RTF_HAS_STR(out, "unknown option '--sett' (did you mean '--set'?)");
	RTF_EQ_INT(check_cli("cli-good.yaml cli-good.yaml", out, sizeof(out)), 2);
	RTF_EQ_INT(check_cli("cli-good.yaml --set", out, sizeof(out)), 2);
	RTF_HAS_STR(out, "option --set needs a value");
	RTF_EQ_INT(check_cli("cli-good.yaml --plugin ./no-such-plugin.so", out, sizeof(out)), 2);
	RTF_HAS_STR(out, "no-such-plugin.so");
}

RTF_TEST(cli_shipped_configs_are_valid)
{
	char dir[4096];
	snprintf(dir, sizeof(dir), "%s/configs", rtf_test_srcdir());
	DIR *d = opendir(dir);
	RTF_ASSERT(d != NULL);
	int n = 0;
	struct dirent *e;
	while ((e = readdir(d)) != NULL) {
		size_t len = strlen(e->d_name);
		if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0)
			continue;
		char cmd[8192], out[8192];
		snprintf(cmd, sizeof(cmd), "'%s' check '%s/%s'", rtf_test_rtframe(), dir, e->d_name);
		int rc = rtf_test_run(cmd, out, sizeof(out));
		if (rc != 0)
			rtf_test_fail(__FILE__, __LINE__, "configs/%s: exit %d: %s", e->d_name, rc, out);
		/* and the saved form of each shipped config loads back equal */
		struct rtf_taskset *a = NULL, *b = NULL;
		struct rtf_diag diag = { .msg = "" };
		char path[8192], saved[8192];
		snprintf(path, sizeof(path), "%s/%s", dir, e->d_name);
		snprintf(saved, sizeof(saved), "%s/shipped-%s", rtf_test_tmpdir(), e->d_name);
		RTF_EQ_INT(rtf_config_load(path, NULL, 0, &a, &diag), 0);
		RTF_EQ_INT(rtf_config_save(a, saved, &diag), 0);
		if (rtf_config_load(saved, NULL, 0, &b, &diag) != 0)
			rtf_test_fail(__FILE__, __LINE__, "saved configs/%s does not load: %s", e->d_name,
				      diag.msg);
		expect_equal_sets(a, b);
		rtf_taskset_free(a);
		rtf_taskset_free(b);
		n++;
	}
	closedir(d);
	RTF_CMP_INT(n, >=, 1);
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
