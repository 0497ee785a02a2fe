/* config.c - loading, overriding, saving and printing YAML task sets (rtf_config.h).
 *
 * rtf_config_load runs the pipeline described in config_priv.h: libyaml tree ->
 * single entries of list keys wrapped -> `--set` overrides -> strict schema
 * validation -> libcyaml -> the semantic checks
 * below -> struct rtf_taskset. The semantic checks are the ones no schema can say:
 *   durations   strings with a unit (rtf_duration_parse), told apart for the
 *               message: no unit, unknown unit, trailing junk, negative, overflow,
 *               finer than 1 ns
 *   names       set and task names are safe in run-directory names, key paths and
 *               CSV fields; task names are unique
 *   references  `kind` names a registered task kind, `scheduler` a registered
 *               policy (only the NAME of "NAME:ARG" is checked here)
 *   relations   period > 0, deadline defaults to period and 0 < D <= T,
 *               wcet <= D, bcet <= wcet (bcet needs wcet), cpu in `cpus`
 *   blocks      a task carries at most the block of its own kind
 * Kind blocks are only checked against the kind's schema here; the kind's init
 * validates their meaning when a run or simulation starts.
 *
 * Guarantee (rtf_config.h): a set is returned only when valid; otherwise diag holds
 * one line "FILE:LINE: KEY.PATH: what is wrong" and the code is negative.
 */
#include "config_priv.h"

#include <errno.h>
#include <limits.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rtf_core.h"
#include "rtf_sched.h"
#include "rtf_time.h"
#include "rtf_why.h"

/* ---- --set ---- */

int rtf_override_parse(char *arg, struct rtf_override *ov, struct rtf_diag *diag)
{
	char *eq = arg ? strchr(arg, '=') : NULL;
	ov->origin = NULL; /* "--set KEY" in messages */
	if (!eq || eq == arg)
		return rtf_diag_set(diag, RTF_E_CONFIG, NULL, 0,
				    "--set %s: expected KEY=VALUE (e.g. duration=5s, "
				    "tasks.plant.period=10ms)",
				    arg ? arg : "");
	*eq = '\0';
	for (const char *p = arg; *p; p++) {
		bool bad_char = (unsigned char)*p <= ' ' || *p == 0x7f;
		bool empty_part = *p == '.' && (p == arg || p[1] == '.' || p[1] == '\0');
		if (bad_char || empty_part) {
			*eq = '=';
			eq[0] = '\0';
			int rc = rtf_diag_set(diag, RTF_E_CONFIG, NULL, 0,
					      "--set %s: malformed key (dotted path such as "
					      "tasks.NAME.period)",
					      arg);
			eq[0] = '=';
			return rc;
		}
	}
	ov->key = arg;
	ov->value = eq + 1;
	return 0;
}

/* ---- helpers ---- */

struct load {
	struct rtf_taskset *set;
	struct cfg_priv *priv;
	struct cfg_doc *d;
	struct rtf_diag *diag;
};

/* Report at `key` of mapping node map (its value decides file vs --set origin); when
 * the key is absent, at the mapping itself. */
static int at_key(struct load *L, int map, const char *key, const char *path,
		  const char *fmt, ...) __attribute__((format(printf, 5, 6)));

static int at_key(struct load *L, int map, const char *key, const char *path,
		  const char *fmt, ...)
{
	int key_node = 0;
	int val = cfg_map_get(L->d, map, key, strlen(key), &key_node);
	va_list ap;
	va_start(ap, fmt);
	if (val)
		cfg_verr(L->d, L->diag, RTF_E_CONFIG, val, cfg_node_line(L->d, key_node), path,
			 fmt, ap);
	else
		cfg_verr(L->d, L->diag, RTF_E_CONFIG, map, cfg_node_line(L->d, map), path, fmt,
			 ap);
	va_end(ap);
	return RTF_E_CONFIG;
}

static int item_err(struct cfg_doc *d, struct rtf_diag *diag, int node, int line,
		    const char *path, const char *fmt, ...) __attribute__((format(printf, 6, 7)));

static int item_err(struct cfg_doc *d, struct rtf_diag *diag, int node, int line,
		    const char *path, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	cfg_verr(d, diag, RTF_E_CONFIG, node, line, path, fmt, ap);
	va_end(ap);
	return RTF_E_CONFIG;
}

static bool is_unit(const char *s, size_t n)
{
	return (n == 2 && (!strncmp(s, "ns", 2) || !strncmp(s, "us", 2) || !strncmp(s, "ms", 2))) ||
	       (n == 1 && s[0] == 's');
}

/* Why rtf_duration_parse refused s, for the message. */
static void duration_problem(const char *s, int rc, char *buf, size_t len)
{
	if (rc == -ERANGE) {
		snprintf(buf, len, "'%s' overflows (at most 9223372036854775807ns, about 292 years)",
			 s);
		return;
	}
	if (!s[0]) {
		snprintf(buf, len, "empty duration; write a number with a unit, e.g. 25ms");
		return;
	}
	if (s[0] == '-') {
		snprintf(buf, len, "'%s' is negative; durations are >= 0", s);
		return;
	}
	size_t i = strspn(s, "0123456789");
	if (i == 0) {
		snprintf(buf, len, "'%s' is not a duration; write a number with a unit, e.g. 25ms",
			 s);
		return;
	}
	if (s[i] == '.') {
		size_t f = strspn(s + i + 1, "0123456789");
		if (f == 0) {
			snprintf(buf, len, "'%s' has no digits after the decimal point", s);
			return;
		}
		i += 1 + f;
	}
	const char *u = s + i;
	size_t alpha = strspn(u, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ");
	if (!u[0])
		snprintf(buf, len, "'%s' has no unit (use ns, us, ms or s)", s);
	else if (alpha && !u[alpha] && !is_unit(u, alpha))
		snprintf(buf, len, "'%s' has an unknown unit '%s' (use ns, us, ms or s)", s, u);
	else if (is_unit(u, alpha) && !u[alpha])
		snprintf(buf, len, "'%s' is finer than 1 ns", s);
	else
		snprintf(buf, len, "'%s' has trailing junk after the number (write e.g. 25ms)", s);
}

static int get_duration(struct load *L, int map, const char *key, const char *path,
			const char *text, int64_t *out)
{
	int rc = rtf_duration_parse(text, out);
	if (rc == 0)
		return 0;
	char why[256];
	duration_problem(text, rc, why, sizeof(why));
	return at_key(L, map, key, path, "%s", why);
}

/* Names end up in run-directory names, key paths (dotted), CSV fields and thread
 * names, so they are restricted to a safe alphabet. */
static bool valid_name(const char *s, const char *extra)
{
	if (!s || !s[0] || strlen(s) > 64)
		return false;
	for (const char *p = s; *p; p++) {
		char c = *p;
		if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
		      c == '_' || c == '-' || (c && strchr(extra, c))))
			return false;
	}
	return s[0] != '.' && s[0] != '-';
}

static char *xstrdup(const char *s)
{
	return s ? strdup(s) : NULL;
}

/* Online CPUs from sysfs ("0-3,5"); falls back to 0..n-1. */
static int online_cpus(int **cpus, unsigned *n)
{
	long nproc = sysconf(_SC_NPROCESSORS_ONLN);
	if (nproc < 1)
		nproc = 1;
	int cap = CPU_SETSIZE;
	int *v = calloc((size_t)cap, sizeof(int));
	if (!v)
		return -ENOMEM;
	unsigned cnt = 0;
	FILE *f = fopen("/sys/devices/system/cpu/online", "r");
	if (f) {
		int a, b;
		char sep;
		while (fscanf(f, "%d", &a) == 1) {
			b = a;
			if (fscanf(f, "%c", &sep) == 1 && sep == '-') {
				if (fscanf(f, "%d", &b) != 1)
					break;
				if (fscanf(f, "%c", &sep) != 1)
					sep = '\n';
			}
			for (int c = a; c <= b && c >= 0 && c < cap; c++)
				v[cnt++] = c;
			if (sep != ',')
				break;
		}
		fclose(f);
	}
	if (cnt == 0)
		for (long c = 0; c < nproc && c < cap; c++)
			v[cnt++] = (int)c;
	*cpus = v;
	*n = cnt;
	return 0;
}

static void name_list(char *buf, size_t len, bool kinds)
{
	size_t n = 0;
	buf[0] = '\0';
	for (unsigned i = 0; n < len; i++) {
		const char *name;
		if (kinds) {
			const struct rtf_task_kind *k = rtf_kind_at(i);
			name = k ? k->name : NULL;
		} else {
			const struct rtf_sched_ops *o = rtf_sched_at(i);
			name = o ? o->name : NULL;
		}
		if (!name)
			break;
		n += (size_t)snprintf(buf + n, len - n, "%s%s", i ? ", " : "", name);
	}
	if (!buf[0])
		snprintf(buf, len, "none registered");
}

/* ---- semantic checks and the resolved set ---- */

static int resolve_task(struct load *L, unsigned i, int entry)
{
	struct cfg_task_raw *r = &L->priv->raw->tasks[i];
	struct rtf_task *t = &L->set->tasks[i];
	char path[160], p[200];
	snprintf(path, sizeof(path), "tasks.%s", r->name);

	if (!valid_name(r->name, ""))
		return at_key(L, entry, "name", "tasks", "task name '%s' is not valid (1-64 of "
			      "letters, digits, '_', '-'; not starting with '-')",
			      r->name);
	for (unsigned j = 0; j < i; j++)
		if (!strcmp(L->priv->raw->tasks[j].name, r->name))
			return at_key(L, entry, "name", path,
				      "duplicate task name (first used on line %d)",
				      L->set->tasks[j].line);
	t->name = xstrdup(r->name);
	t->line = cfg_node_line(L->d, entry);
	t->cpu = -1;

	snprintf(p, sizeof(p), "%s.kind", path);
	t->kind = rtf_kind_find(r->kind);
	if (!t->kind) {
		char known[400];
		name_list(known, sizeof(known), true);
		return at_key(L, entry, "kind", p, "unknown kind '%s' (known: %s)", r->kind, known);
	}

	snprintf(p, sizeof(p), "%s.period", path);
	if (get_duration(L, entry, "period", p, r->period, &t->period_ns) < 0)
		return RTF_E_CONFIG;
	if (t->period_ns <= 0)
		return at_key(L, entry, "period", p, "period must be greater than 0");

	t->deadline_ns = t->period_ns;
	snprintf(p, sizeof(p), "%s.deadline", path);
	if (r->deadline) {
		if (get_duration(L, entry, "deadline", p, r->deadline, &t->deadline_ns) < 0)
			return RTF_E_CONFIG;
		char dl[32], per[32];
		rtf_duration_format(t->deadline_ns, dl, sizeof(dl));
		rtf_duration_format(t->period_ns, per, sizeof(per));
		if (t->deadline_ns <= 0)
			return at_key(L, entry, "deadline", p, "deadline must be greater than 0");
		if (t->deadline_ns > t->period_ns)
			return at_key(L, entry, "deadline", p,
				      "deadline %s is longer than period %s (D <= T is required)",
				      dl, per);
	}
	snprintf(p, sizeof(p), "%s.wcet", path);
	if (r->wcet) {
		if (get_duration(L, entry, "wcet", p, r->wcet, &t->wcet_ns) < 0)
			return RTF_E_CONFIG;
		if (t->wcet_ns > t->deadline_ns) {
			char c[32], dl[32];
			rtf_duration_format(t->wcet_ns, c, sizeof(c));
			rtf_duration_format(t->deadline_ns, dl, sizeof(dl));
			return at_key(L, entry, "wcet", p,
				      "wcet %s exceeds the deadline %s%s (C <= D is required)", c,
				      dl, r->deadline ? "" : " (= period)");
		}
	}
	snprintf(p, sizeof(p), "%s.bcet", path);
	if (r->bcet) {
		if (get_duration(L, entry, "bcet", p, r->bcet, &t->bcet_ns) < 0)
			return RTF_E_CONFIG;
		if (!r->wcet)
			return at_key(L, entry, "bcet", p, "bcet is given without wcet");
		if (t->bcet_ns > t->wcet_ns) {
			char b[32], c[32];
			rtf_duration_format(t->bcet_ns, b, sizeof(b));
			rtf_duration_format(t->wcet_ns, c, sizeof(c));
			return at_key(L, entry, "bcet", p, "bcet %s exceeds wcet %s", b, c);
		}
	}
	static const char *const extra[] = { "offset", "jitter", "blocking" };
	for (int k = 0; k < 3; k++) {
		char *text = k == 0 ? r->offset : k == 1 ? r->jitter : r->blocking;
		int64_t *dst = k == 0 ? &t->offset_ns : k == 1 ? &t->jitter_ns : &t->blocking_ns;
		snprintf(p, sizeof(p), "%s.%s", path, extra[k]);
		if (text && get_duration(L, entry, extra[k], p, text, dst) < 0)
			return RTF_E_CONFIG;
	}
	if (r->release_lead) {
		snprintf(p, sizeof(p), "%s.release_lead", path);
		if (strcmp(r->release_lead, "auto") == 0)
			t->release_lead_ns = RTF_LEAD_AUTO;
		else if (get_duration(L, entry, "release_lead", p, r->release_lead,
				      &t->release_lead_ns) < 0)
			return RTF_E_CONFIG;
		if (t->release_lead_ns >= t->period_ns) {
			char a[32], per[32];
			rtf_duration_format(t->release_lead_ns, a, sizeof(a));
			rtf_duration_format(t->period_ns, per, sizeof(per));
			return at_key(L, entry, "release_lead", p,
				      "release_lead %s must be shorter than the period %s", a, per);
		}
	}
	if (r->priority) {
		t->priority = *r->priority;
		t->has_priority = true;
	}
	/* cpu: -1 is "not pinned", as when the key is absent, so that
	 * `--set tasks.X.cpu=-1` can unpin a task the file pins */
	if (r->cpu && *r->cpu != -1) {
		snprintf(p, sizeof(p), "%s.cpu", path);
		if (*r->cpu < 0 || *r->cpu >= CPU_SETSIZE)
			return at_key(L, entry, "cpu", p,
				      "CPU %d is out of range 0..%d (or -1: not pinned)", *r->cpu,
				      CPU_SETSIZE - 1);
		bool listed = !L->set->cpus_given;
		for (unsigned c = 0; !listed && c < L->set->n_cpus; c++)
			listed = L->set->cpus[c] == (int)*r->cpu;
		if (!listed)
			return at_key(L, entry, "cpu", p, "CPU %d is not in the set's cpus",
				      *r->cpu);
		t->cpu = (int)*r->cpu;
	}
	t->on_overrun = r->on_overrun ? (enum rtf_overrun)*r->on_overrun : RTF_OVERRUN_CONTINUE;

	/* a task carries the block of its own kind, and no other */
	const struct cfg_schema *s = &L->priv->schema;
	for (unsigned k = 0; k < s->n_kinds; k++) {
		if (!r->blocks[k])
			continue;
		if (s->kinds[k] == t->kind) {
			t->block = r->blocks[k];
			continue;
		}
		snprintf(p, sizeof(p), "%s.%s", path, s->kinds[k]->name);
		return at_key(L, entry, s->kinds[k]->name, p,
			      "block '%s' does not match kind '%s' (a task has one block, named "
			      "after its kind)",
			      s->kinds[k]->name, t->kind->name);
	}
	return cfg_resolve_body(L->d, r, t, entry, L->set, L->diag);
}

/* chains: names unique and valid, at least two tasks, each a task of the set, none
 * following itself; the deadline a positive duration. */
static int resolve_chains(struct load *L)
{
	struct cfg_set_raw *r = L->priv->raw;
	struct rtf_taskset *set = L->set;
	struct cfg_doc *d = L->d;
	if (!r->chains_count)
		return 0;
	set->chains = calloc(r->chains_count, sizeof(*set->chains));
	if (!set->chains)
		return -ENOMEM;
	set->n_chains = r->chains_count;
	int seq = cfg_map_get(d, 1, "chains", 6, NULL);
	for (unsigned i = 0; i < r->chains_count; i++) {
		struct cfg_chain_raw *c = &r->chains[i];
		struct rtf_chain *ch = &set->chains[i];
		int entry = cfg_node(d, seq)->data.sequence.items.start[i];
		char path[160], p[200];
		snprintf(path, sizeof(path), "chains.%s", c->name);
		ch->line = cfg_node_line(d, entry);
		if (!valid_name(c->name, ""))
			return at_key(L, entry, "name", "chains", "chain name '%s' is not valid (1-64 "
				      "of letters, digits, '_', '-'; not starting with '-')", c->name);
		for (unsigned j = 0; j < i; j++)
			if (!strcmp(r->chains[j].name, c->name))
				return at_key(L, entry, "name", path,
					      "duplicate chain name (first used on line %d)",
					      set->chains[j].line);
		ch->name = xstrdup(c->name);
		snprintf(p, sizeof(p), "%s.tasks", path);
		if (c->tasks_count < 2)
			return at_key(L, entry, "tasks", p, "a chain needs at least two tasks "
				      "(it links a task's output to another's input)");
		ch->tasks = calloc(c->tasks_count, sizeof(*ch->tasks));
		if (!ch->tasks)
			return -ENOMEM;
		ch->n_tasks = c->tasks_count;
		int tseq = cfg_map_get(d, entry, "tasks", 5, NULL);
		for (uint32_t k = 0; k < c->tasks_count; k++) {
			int item = cfg_node(d, tseq)->data.sequence.items.start[k];
			char pk[220];
			snprintf(pk, sizeof(pk), "%s.%u", p, k);
			unsigned ti = set->n_tasks;
			for (unsigned j = 0; j < set->n_tasks; j++)
				if (!strcmp(set->tasks[j].name, c->tasks[k]))
					ti = j;
			if (ti == set->n_tasks)
				return item_err(d, L->diag, item, cfg_node_line(d, item), pk,
						"unknown task '%s' (not in tasks:)", c->tasks[k]);
			if (k > 0 && ch->tasks[k - 1] == ti)
				return item_err(d, L->diag, item, cfg_node_line(d, item), pk,
						"task '%s' follows itself (a task reads its own "
						"output only through another task)", c->tasks[k]);
			ch->tasks[k] = ti;
		}
		if (c->deadline) {
			snprintf(p, sizeof(p), "%s.deadline", path);
			if (get_duration(L, entry, "deadline", p, c->deadline, &ch->deadline_ns) < 0)
				return RTF_E_CONFIG;
			if (ch->deadline_ns <= 0)
				return at_key(L, entry, "deadline", p, "deadline must be greater than 0");
		}
	}
	return 0;
}

static int resolve(struct load *L)
{
	struct cfg_set_raw *r = L->priv->raw;
	struct rtf_taskset *set = L->set;
	struct cfg_doc *d = L->d;

	if (!valid_name(r->name, ".+"))
		return at_key(L, 1, "name", "name",
			      "'%s' is not a valid task-set name (1-64 of letters, digits, '_', "
			      "'-', '.', '+'; it names run directories)",
			      r->name);
	set->name = xstrdup(r->name);
	if (get_duration(L, 1, "duration", "duration", r->duration, &set->duration_ns) < 0)
		return RTF_E_CONFIG;
	if (set->duration_ns <= 0)
		return at_key(L, 1, "duration", "duration", "duration must be greater than 0");

	if (!rtf_sched_find(r->scheduler)) {
		char known[400];
		name_list(known, sizeof(known), false);
		const char *colon = strchr(r->scheduler, ':');
		return at_key(L, 1, "scheduler", "scheduler", "unknown scheduler '%.*s' (known: %s)",
			      (int)(colon ? (size_t)(colon - r->scheduler) : strlen(r->scheduler)),
			      r->scheduler, known);
	}
	set->scheduler = xstrdup(r->scheduler);
	if (r->partition)
		set->partition = xstrdup(cfg_partition_strings[*r->partition].str);

	if (r->cpus) {
		set->cpus = calloc(r->cpus_count, sizeof(int));
		if (!set->cpus)
			return -ENOMEM;
		int seq = cfg_map_get(d, 1, "cpus", 4, NULL);
		for (uint32_t i = 0; i < r->cpus_count; i++) {
			char p[32];
			snprintf(p, sizeof(p), "cpus.%u", i);
			int item = cfg_node(d, seq)->data.sequence.items.start[i];
			int line = cfg_node_line(d, item);
			if (r->cpus[i] >= CPU_SETSIZE)
				return item_err(d, L->diag, item, line, p,
						   "CPU %u is out of range 0..%d", r->cpus[i],
						   CPU_SETSIZE - 1);
			for (uint32_t j = 0; j < i; j++)
				if (r->cpus[j] == r->cpus[i])
					return item_err(d, L->diag, item, line, p,
							   "CPU %u is listed twice", r->cpus[i]);
			set->cpus[i] = (int)r->cpus[i];
		}
		set->n_cpus = r->cpus_count;
		set->cpus_given = true;
	} else if (online_cpus(&set->cpus, &set->n_cpus) < 0) {
		return -ENOMEM;
	}

	int rrc = cfg_resolve_resources(d, r, set, L->diag);
	if (rrc < 0)
		return rrc;
	set->tasks = calloc(r->tasks_count, sizeof(*set->tasks));
	if (!set->tasks)
		return -ENOMEM;
	set->n_tasks = r->tasks_count;
	int seq = cfg_map_get(d, 1, "tasks", 5, NULL);
	for (unsigned i = 0; i < r->tasks_count; i++) {
		int rc = resolve_task(L, i, cfg_node(d, seq)->data.sequence.items.start[i]);
		if (rc < 0)
			return rc;
	}
	int crc = resolve_chains(L);
	if (crc < 0)
		return crc;
	int lrc = cfg_check_locks(d, set, L->diag);
	if (lrc < 0)
		return lrc;
	return rtf_config_check_time(set, set->duration_ns, L->diag);
}

int rtf_config_check_time(const struct rtf_taskset *set, int64_t duration_ns,
			  struct rtf_diag *diag)
{
	/* the run computes t0 + offset + k T for every release up to the end, adds D,
	 * and its watchdog waits some periods past the end: with offset + duration +
	 * 4 T + D below RTF_TIME_RANGE_NS, none of that can overflow int64 (t0, the
	 * monotonic clock, is far below the other 3/4 of the range) */
	const char *file = set->path ? set->path : NULL;
	if (duration_ns > RTF_TIME_RANGE_NS)
		return rtf_diag_set(diag, RTF_E_CONFIG, file, rtf_config_line(set, "duration"),
				    "duration: longer than rtframe's time range (%lld s, about 73 "
				    "years)", (long long)(RTF_TIME_RANGE_NS / 1000000000));
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		int64_t sum = duration_ns, x;
		bool over = __builtin_add_overflow(sum, t->offset_ns, &sum) ||
			    __builtin_mul_overflow(t->period_ns, 4, &x) ||
			    __builtin_add_overflow(sum, x, &sum) ||
			    __builtin_add_overflow(sum, t->deadline_ns, &sum) ||
			    __builtin_add_overflow(sum, t->jitter_ns, &sum) || sum > RTF_TIME_RANGE_NS;
		if (over)
			return rtf_diag_set(diag, RTF_E_CONFIG, file, t->line, "tasks.%s: offset + "
					    "duration + 4 periods + deadline exceed rtframe's time range "
					    "(%lld s, about 73 years): the release arithmetic would "
					    "overflow", t->name, (long long)(RTF_TIME_RANGE_NS / 1000000000));
	}
	return 0;
}

/* A kind's block key that takes a list of mappings may be written as one mapping
 * (rtf_task_kind.single_entry_lists): wrap such a mapping in a new one-entry list
 * node, so that `--set`, the validator and libcyaml all see the list. The mapping
 * keeps its node and its lines, so every message about its keys points into the
 * file. 0 or -ENOMEM. */
static int wrap_pair_value(struct cfg_doc *d, int map, const char *key, size_t len)
{
	int val = cfg_map_get(d, map, key, len, NULL);
	if (!val || cfg_node(d, val)->type != YAML_MAPPING_NODE)
		return 0;
	int seq = yaml_document_add_sequence(&d->doc, NULL, YAML_FLOW_SEQUENCE_STYLE);
	if (!seq || !yaml_document_append_sequence_item(&d->doc, seq, val))
		return -ENOMEM;
	yaml_node_t *m = cfg_node(d, map); /* adding nodes may move the node array */
	for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++)
		if (p->value == val) {
			p->value = seq;
			break;
		}
	return 0;
}

static int single_entry_lists(struct cfg_doc *d, const struct cfg_schema *sch)
{
	int tasks = cfg_map_get(d, 1, "tasks", 5, NULL);
	yaml_node_t *tn = cfg_node(d, tasks);
	if (!tn || tn->type != YAML_SEQUENCE_NODE)
		return 0; /* the validator says what is wrong */
	size_t n = (size_t)(tn->data.sequence.items.top - tn->data.sequence.items.start);
	for (size_t i = 0; i < n; i++) {
		int entry = cfg_node(d, tasks)->data.sequence.items.start[i];
		for (unsigned k = 0; k < sch->n_kinds; k++) {
			const char *const *keys = rtf_kind_single_entry_lists(sch->kinds[k]);
			const char *kname = sch->kinds[k]->name;
			int block = keys ? cfg_map_get(d, entry, kname, strlen(kname), NULL) : 0;
			for (unsigned j = 0; block && keys[j]; j++) {
				/* walk the dotted path through mappings to the key's owner */
				int owner = block;
				const char *p = keys[j], *dot;
				while (owner && (dot = strchr(p, '.')) != NULL) {
					owner = cfg_map_get(d, owner, p, (size_t)(dot - p), NULL);
					if (owner && cfg_node(d, owner)->type != YAML_MAPPING_NODE)
						owner = 0;
					p = dot + 1;
				}
				if (owner && wrap_pair_value(d, owner, p, strlen(p)) < 0)
					return -ENOMEM;
			}
		}
	}
	return 0;
}

int rtf_config_load(const char *path, const struct rtf_override *ov, size_t n_ov,
		    struct rtf_taskset **out, struct rtf_diag *diag)
{
	*out = NULL;
	struct rtf_taskset *set = calloc(1, sizeof(*set));
	struct cfg_priv *priv = calloc(1, sizeof(*priv));
	if (!set || !priv) {
		free(set);
		free(priv);
		return rtf_diag_set(diag, -ENOMEM, path, 0, "out of memory");
	}
	set->priv = priv;
	set->path = xstrdup(path);
	struct cfg_doc *d = &priv->doc;
	d->file = set->path;
	d->cur_ov = -1;
	d->budget = CFG_WALK_BUDGET;
	struct load L = { .set = set, .priv = priv, .d = d, .diag = diag };
	char *text = NULL;
	size_t len = 0;

	int rc = cfg_doc_load(d, path, diag);
	if (rc < 0)
		goto fail;
	cfg_schema_build(&priv->schema);
	d->task_schema = &priv->schema.task_value;
	if ((rc = single_entry_lists(d, &priv->schema)) < 0) {
		rc = rtf_diag_set(diag, rc, path, 0, "out of memory");
		goto fail;
	}
	rc = cfg_override_apply(d, &priv->schema, ov, n_ov, diag);
	if (rc < 0)
		goto fail;
	struct cfg_path root = { .len = 0 };
	root.buf[0] = '\0';
	rc = cfg_validate(d, &priv->schema.set_value, 1, cfg_node_line(d, 1), &root, diag);
	if (rc < 0)
		goto fail;
	rc = cfg_doc_emit(d, &text, &len);
	if (rc < 0) {
		rc = rtf_diag_set(diag, rc, path, 0, "cannot re-emit the document: %s",
				  rtf_strerror(rc));
		goto fail;
	}
	rc = cfg_cyaml_load(d, &priv->schema, text, len, &priv->raw, diag);
	free(text);
	if (rc < 0)
		goto fail;
	rc = resolve(&L);
	if (rc < 0) {
		if (rc == -ENOMEM)
			rtf_diag_set(diag, rc, path, 0, "out of memory");
		goto fail;
	}
	*out = set;
	return 0;
fail:
	rtf_taskset_free(set);
	return rc;
}

int64_t *rtf_config_run_wcets(const char *run, const struct rtf_recset *rs)
{
	char p[PATH_MAX];
	if ((size_t)snprintf(p, sizeof(p), "%s/config.yaml", run) >= sizeof(p) || !rtf__is_file(p))
		return NULL;
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	if (rtf_config_load(p, NULL, 0, &set, &d) < 0)
		return NULL;
	int64_t *w = rtf_why_wcets(set, rs);
	rtf_taskset_free(set);
	return w;
}

int rtf_config_line(const struct rtf_taskset *set, const char *key_path)
{
	if (!set || !set->priv)
		return 0;
	struct cfg_priv *priv = set->priv;
	return cfg_doc_path_line(&priv->doc, key_path);
}

void rtf_taskset_free(struct rtf_taskset *set)
{
	if (!set)
		return;
	struct cfg_priv *priv = set->priv;
	if (priv) {
		if (priv->raw)
			cyaml_free(cfg_cyaml_config(), &priv->schema.set_value, priv->raw, 0);
		cfg_doc_free(&priv->doc);
		free(priv);
	}
	for (unsigned i = 0; set->tasks && i < set->n_tasks; i++) {
		free(set->tasks[i].name);
		free(set->tasks[i].body);
	}
	for (unsigned i = 0; set->resources && i < set->n_resources; i++)
		free(set->resources[i].name);
	free(set->resources);
	free(set->tasks);
	for (unsigned i = 0; set->chains && i < set->n_chains; i++) {
		free(set->chains[i].name);
		free(set->chains[i].tasks);
	}
	free(set->chains);
	free(set->name);
	free(set->path);
	free(set->scheduler);
	free(set->cpus);
	free(set->partition);
	free(set);
}

/* ---- saving ---- */

struct save_task_text {
	char period[32], deadline[32], wcet[32], bcet[32], offset[32], jitter[32],
		blocking[32], release_lead[32];
	int32_t priority;
	int32_t cpu;
	int overrun;
};

int rtf_config_write(const struct rtf_taskset *set, FILE *out, struct rtf_diag *diag)
{
	const char *file = set->path ? set->path : "(task set)";
	struct cfg_schema *s = calloc(1, sizeof(*s));
	struct cfg_task_raw *tasks = calloc(set->n_tasks ? set->n_tasks : 1, sizeof(*tasks));
	struct save_task_text *txt = calloc(set->n_tasks ? set->n_tasks : 1, sizeof(*txt));
	uint32_t *cpus = calloc(set->n_cpus ? set->n_cpus : 1, sizeof(*cpus));
	struct cfg_arena *arena = NULL;
	struct cfg_chain_raw *chains = calloc(set->n_chains ? set->n_chains : 1, sizeof(*chains));
	char (*chain_dl)[32] = calloc(set->n_chains ? set->n_chains : 1, sizeof(*chain_dl));
	char **chain_names = NULL;
	unsigned n_names = 0;
	for (unsigned i = 0; i < set->n_chains; i++)
		n_names += set->chains[i].n_tasks;
	chain_names = calloc(n_names ? n_names : 1, sizeof(*chain_names));
	int rc = 0;
	if (!s || !tasks || !txt || !cpus || !chains || !chain_dl || !chain_names) {
		rc = rtf_diag_set(diag, -ENOMEM, file, 0, "out of memory");
		goto out;
	}
	cfg_schema_build(s);
	char duration[32];
	rtf_duration_format(set->duration_ns, duration, sizeof(duration));
	int partition = 0;
	struct cfg_set_raw raw = {
		.name = set->name,
		.duration = duration,
		.scheduler = set->scheduler,
		.tasks = tasks,
		.tasks_count = set->n_tasks,
	};
	if (set->partition) {
		partition = strcmp(set->partition, "worst-fit") == 0  ? CFG_PART_WORST_FIT
			    : strcmp(set->partition, "best-fit") == 0 ? CFG_PART_BEST_FIT
								      : CFG_PART_FIRST_FIT;
		raw.partition = &partition;
	}
	if (set->cpus_given) {
		for (unsigned i = 0; i < set->n_cpus; i++)
			cpus[i] = (uint32_t)set->cpus[i];
		raw.cpus = cpus;
		raw.cpus_count = set->n_cpus;
	}
	for (unsigned i = 0, nn = 0; i < set->n_chains; i++) {
		const struct rtf_chain *ch = &set->chains[i];
		chains[i].name = ch->name;
		chains[i].tasks = &chain_names[nn];
		chains[i].tasks_count = ch->n_tasks;
		for (unsigned k = 0; k < ch->n_tasks; k++)
			chain_names[nn++] = set->tasks[ch->tasks[k]].name;
		if (ch->deadline_ns) {
			rtf_duration_format(ch->deadline_ns, chain_dl[i], sizeof(chain_dl[i]));
			chains[i].deadline = chain_dl[i];
		}
	}
	if (set->n_chains) {
		raw.chains = chains;
		raw.chains_count = set->n_chains;
	}
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		struct cfg_task_raw *r = &tasks[i];
		struct save_task_text *x = &txt[i];
		r->name = t->name;
		r->kind = (char *)(t->kind ? t->kind->name : "");
		rtf_duration_format(t->period_ns, x->period, sizeof(x->period));
		rtf_duration_format(t->deadline_ns, x->deadline, sizeof(x->deadline));
		rtf_duration_format(t->offset_ns, x->offset, sizeof(x->offset));
		r->period = x->period;
		r->deadline = x->deadline;
		r->offset = x->offset;
		if (t->wcet_ns) {
			rtf_duration_format(t->wcet_ns, x->wcet, sizeof(x->wcet));
			r->wcet = x->wcet;
		}
		if (t->bcet_ns) {
			rtf_duration_format(t->bcet_ns, x->bcet, sizeof(x->bcet));
			r->bcet = x->bcet;
		}
		if (t->jitter_ns) {
			rtf_duration_format(t->jitter_ns, x->jitter, sizeof(x->jitter));
			r->jitter = x->jitter;
		}
		if (t->blocking_ns) {
			rtf_duration_format(t->blocking_ns, x->blocking, sizeof(x->blocking));
			r->blocking = x->blocking;
		}
		if (t->release_lead_ns) {
			if (t->release_lead_ns == RTF_LEAD_AUTO)
				snprintf(x->release_lead, sizeof(x->release_lead), "auto");
			else
				rtf_duration_format(t->release_lead_ns, x->release_lead,
						    sizeof(x->release_lead));
			r->release_lead = x->release_lead;
		}
		if (t->has_priority) {
			x->priority = t->priority;
			r->priority = &x->priority;
		}
		if (t->cpu >= 0) {
			x->cpu = (int32_t)t->cpu;
			r->cpu = &x->cpu;
		}
		x->overrun = (int)t->on_overrun;
		r->on_overrun = &x->overrun;
		for (unsigned k = 0; t->block && k < s->n_kinds; k++)
			if (s->kinds[k] == t->kind)
				r->blocks[k] = (void *)t->block;
		/* body, arrival: as loaded (the loader's raw tree, --set applied) */
		const struct cfg_priv *pv = set->priv;
		if (pv && pv->raw && i < pv->raw->tasks_count) {
			const struct cfg_task_raw *lr = &pv->raw->tasks[i];
			r->arrival = lr->arrival;
			r->sporadic = lr->sporadic;
			r->body = lr->body;
			r->body_count = lr->body_count;
		}
	}
	const struct cfg_priv *pv = set->priv;
	if (pv && pv->raw) {
		raw.resources = pv->raw->resources;
		raw.resources_count = pv->raw->resources_count;
	}
	char *yaml = NULL;
	size_t len = 0;
	cyaml_schema_value_t save_schema;
	int crc = cfg_schema_save_copy(&s->set_value, &save_schema, &arena);
	if (crc < 0) {
		rc = rtf_diag_set(diag, crc, file, 0, "cannot write task set: %s", rtf_strerror(crc));
		goto out;
	}
	cyaml_err_t err = cyaml_save_data(&yaml, &len, cfg_cyaml_config(), &save_schema, &raw, 0);
	if (err != CYAML_OK) {
		rc = rtf_diag_set(diag, RTF_E_CONFIG, file, 0, "cannot write task set: %s",
				  cyaml_strerror(err));
		goto out;
	}
	fprintf(out, "# rtframe task set '%s', resolved from ", set->name);
	for (const char *p = file; *p; p++) /* a comment stays one line */
		fputc((unsigned char)*p < 0x20 ? '?' : *p, out);
	fprintf(out, ": every default made explicit,\n"
		     "# durations exact. `rtframe check` on this file gives the same set.\n");
	if (fwrite(yaml, 1, len, out) != len)
		rc = rtf_diag_set(diag, -EIO, file, 0, "write error");
	cyaml_mem(NULL, yaml, 0);
out:
	cfg_arena_free(arena);
	free(s);
	free(tasks);
	free(txt);
	free(cpus);
	free(chains);
	free(chain_dl);
	free(chain_names);
	return rc;
}

int rtf_config_save(const struct rtf_taskset *set, const char *path, struct rtf_diag *diag)
{
	FILE *f = fopen(path, "w");
	if (!f) {
		int e = errno;
		return rtf_diag_set(diag, -e, path, 0, "cannot write: %s", strerror(e));
	}
	int rc = rtf_config_write(set, f, diag);
	if (fflush(f) != 0 || ferror(f)) {
		int e = errno ? errno : EIO;
		if (rc == 0)
			rc = rtf_diag_set(diag, -e, path, 0, "write error: %s", strerror(e));
	}
	if (fclose(f) != 0 && rc == 0) {
		int e = errno;
		rc = rtf_diag_set(diag, -e, path, 0, "write error: %s", strerror(e));
	}
	return rc;
}

/* ---- printing ---- */

static void print_cpus(FILE *out, const int *cpus, unsigned n)
{
	for (unsigned i = 0; i < n;) {
		unsigned j = i;
		while (j + 1 < n && cpus[j + 1] == cpus[j] + 1)
			j++;
		fprintf(out, "%s%d", i ? "," : "", cpus[i]);
		if (j > i)
			fprintf(out, "-%d", cpus[j]);
		i = j + 1;
	}
}

void rtf_taskset_print(FILE *out, const struct rtf_taskset *set)
{
	char dur[32];
	rtf_duration_format(set->duration_ns, dur, sizeof(dur));
	fprintf(out, "task set '%s' (%s)\n", set->name, set->path ? set->path : "-");
	fprintf(out, "  scheduler %s, cpus ", set->scheduler);
	print_cpus(out, set->cpus, set->n_cpus);
	fprintf(out, "%s, duration %s", set->cpus_given ? "" : " (all online)", dur);
	if (set->partition)
		fprintf(out, ", partition %s", set->partition);
	fprintf(out, "\n\n");
	fprintf(out, "  %-16s %-11s %-9s %-9s %-9s %-9s %-4s %-5s %s\n", "task", "kind",
		"C (wcet)", "T", "D", "offset", "cpu", "prio", "U = C/T");
	unsigned no_wcet = 0, from_body = 0;
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		char c[32] = "-", T[32], D[32], O[32], cpu[16] = "-", prio[16] = "-",
		     u[32] = "-";
		if (t->wcet_ns) {
			rtf_duration_format(t->wcet_ns, c, sizeof(c));
			if (t->wcet_from_body) {
				size_t l = strlen(c);
				snprintf(c + l, sizeof(c) - l, "*");
				from_body++;
			}
			snprintf(u, sizeof(u), "%.4f", rtf_task_util(t));
		} else {
			no_wcet++;
		}
		rtf_duration_format(t->period_ns, T, sizeof(T));
		rtf_duration_format(t->deadline_ns, D, sizeof(D));
		rtf_duration_format(t->offset_ns, O, sizeof(O));
		if (t->cpu >= 0)
			snprintf(cpu, sizeof(cpu), "%d", t->cpu);
		if (t->has_priority)
			snprintf(prio, sizeof(prio), "%d", t->priority);
		fprintf(out, "  %-16s %-11s %-9s %-9s %-9s %-9s %-4s %-5s %s\n", t->name,
			t->kind ? t->kind->name : "?", c, T, D, O, cpu, prio, u);
	}
	fprintf(out, "\n  total utilization %.4f over %u task%s", rtf_taskset_util(set),
		set->n_tasks, set->n_tasks == 1 ? "" : "s");
	if (no_wcet)
		fprintf(out, " (%u without wcet, counted as 0)", no_wcet);
	fprintf(out, "\n");
	if (from_body)
		fprintf(out, "  * wcet not given: the sum of the body's compute phases\n");
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		if (!t->release_lead_ns)
			continue;
		/* the value as written, and how long before l the thread wakes */
		char a[32], when[160], key[128];
		if (t->release_lead_ns == RTF_LEAD_AUTO) {
			char cap[32];
			rtf_duration_format(t->period_ns / RTF_LEAD_AUTO_CAP_DIV, cap, sizeof(cap));
			snprintf(a, sizeof(a), "auto");
			snprintf(when, sizeof(when), "before each arrival l by the largest of its "
				 "last %d wake-up delays (at most %s)", RTF_LEAD_WINDOW, cap);
		} else {
			rtf_duration_format(t->release_lead_ns, a, sizeof(a));
			snprintf(when, sizeof(when), "%s before each arrival l", a);
		}
		snprintf(key, sizeof(key), "tasks.%s.release_lead", t->name);
		fprintf(out, "  note: %s:%d: %s: %s: at run its thread wakes %s and spins to l "
			"at its priority, CPU time that the analysis and simulate do not count\n",
			set->path ? set->path : "-", rtf_config_line(set, key), key, a, when);
	}
	for (unsigned r = 0; r < set->n_resources; r++) {
		bool used = false;
		for (unsigned i = 0; i < set->n_tasks && !used; i++)
			for (unsigned k = 0; k < set->tasks[i].n_body && !used; k++)
				used = set->tasks[i].body[k].type == RTF_OP_LOCK &&
				       set->tasks[i].body[k].res == r;
		if (!used)
			fprintf(out, "  warning: %s:%d: resources.%s: used by no task\n",
				set->path ? set->path : "-", set->resources[r].line,
				set->resources[r].name);
	}
}
