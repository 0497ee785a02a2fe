/* config_schema.c - the task-set schema (libcyaml), a strict validator that walks the
 * YAML node tree against any libcyaml schema, and the bridge to cyaml_load_data.
 *
 * The schema is built per load: the fixed task keys plus one optional mapping per
 * registered task kind that has a block_schema, named after the kind, so kinds from
 * plugins get their block like built-ins do.
 *
 * The validator is stricter than libcyaml 1.3.1 and reports at the offending key:
 *   integers   [+-]?(0|[1-9][0-9]*) or 0x[0-9a-f]+, within the C type's range
 *              (libcyaml takes "1x" as 1 and "010" as octal 8)
 *   floats     a complete decimal number, finite and within the type's range
 *              (libcyaml takes "1.5x" as 1.5 and "1e999" as inf)
 *   booleans   true/false/yes/no/on/off (libcyaml takes "maybe" as true)
 *   enums      one of the listed names (or an integer when not CYAML_FLAG_STRICT)
 *   mappings   unknown, duplicate and missing required keys
 *   sequences  exact length (fixed) or min..max entries
 * Flags and bitfield values are left to libcyaml; should libcyaml reject what the
 * validator passed, its log (message + backtrace) is turned into one diag line.
 */
#include "config_priv.h"
#include "rtf_core.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

const cyaml_strval_t cfg_overrun_strings[2] = {
	{ "continue", RTF_OVERRUN_CONTINUE },
	{ "skip", RTF_OVERRUN_SKIP },
};

const cyaml_strval_t cfg_partition_strings[3] = {
	{ "first-fit", CFG_PART_FIRST_FIT },
	{ "worst-fit", CFG_PART_WORST_FIT },
	{ "best-fit", CFG_PART_BEST_FIT },
};

static const cyaml_schema_value_t cpu_id_schema = {
	CYAML_VALUE_UINT(CYAML_FLAG_DEFAULT, uint32_t),
};

#define OPT (CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL)

/* chains: [{name, tasks: [a, b, ...], deadline}]; relations are checked by config.c */
static const cyaml_schema_value_t chain_task_schema = {
	CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, CYAML_UNLIMITED),
};
static const cyaml_schema_field_t chain_fields[] = {
	CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct cfg_chain_raw, name, 0,
			       CYAML_UNLIMITED),
	CYAML_FIELD_SEQUENCE("tasks", CYAML_FLAG_POINTER, struct cfg_chain_raw, tasks,
			     &chain_task_schema, 1, CYAML_UNLIMITED),
	CYAML_FIELD_STRING_PTR("deadline", OPT, struct cfg_chain_raw, deadline, 0,
			       CYAML_UNLIMITED),
	CYAML_FIELD_END
};
static const cyaml_schema_value_t chain_schema = {
	CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct cfg_chain_raw, chain_fields),
};
#define DUR(key, member)                                                            \
	(cyaml_schema_field_t)CYAML_FIELD_STRING_PTR(key, OPT, struct cfg_task_raw, member, \
						     0, CYAML_UNLIMITED)

void cfg_schema_build(struct cfg_schema *s)
{
	memset(s, 0, sizeof(*s));
	cyaml_schema_field_t *f = s->task_fields;
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER,
							    struct cfg_task_raw, name, 0,
							    CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_STRING_PTR("kind", CYAML_FLAG_POINTER,
							    struct cfg_task_raw, kind, 0,
							    CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_STRING_PTR("period", CYAML_FLAG_POINTER,
							    struct cfg_task_raw, period, 0,
							    CYAML_UNLIMITED);
	*f++ = DUR("deadline", deadline);
	*f++ = DUR("wcet", wcet);
	*f++ = DUR("bcet", bcet);
	*f++ = DUR("offset", offset);
	*f++ = DUR("jitter", jitter);
	*f++ = DUR("blocking", blocking);
	*f++ = DUR("release_lead", release_lead);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_INT_PTR("priority", OPT, struct cfg_task_raw,
							 priority);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_INT_PTR("cpu", OPT, struct cfg_task_raw, cpu);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_ENUM_PTR("on_overrun", OPT | CYAML_FLAG_STRICT,
							  struct cfg_task_raw, on_overrun,
							  cfg_overrun_strings, 2);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_ENUM_PTR("arrival", OPT | CYAML_FLAG_STRICT,
							  struct cfg_task_raw, arrival,
							  cfg_arrival_strings, 2);
	*f++ = (cyaml_schema_field_t){ .key = "sporadic",
				       .data_offset = offsetof(struct cfg_task_raw, sporadic),
				       .value = cfg_sporadic_value };
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_SEQUENCE("body", OPT, struct cfg_task_raw, body,
							  &cfg_phase_value, 1, 256);
	const struct rtf_task_kind *k;
	for (unsigned i = 0; (k = rtf_kind_at(i)) != NULL && s->n_kinds < CFG_MAX_KINDS; i++) {
		if (!k->block_schema || cfg_schema_field(s->task_fields, k->name,
							 strlen(k->name)))
			continue; /* no block, or a kind named like a task key */
		unsigned slot = s->n_kinds++;
		s->kinds[slot] = k;
		f->key = k->name;
		f->data_offset = (uint32_t)(offsetof(struct cfg_task_raw, blocks) +
					    slot * sizeof(void *));
		f->value = *k->block_schema;
		f->value.flags = (enum cyaml_flag)(f->value.flags | OPT);
		f++;
	}
	f->key = NULL; /* CYAML_FIELD_END */
	s->task_value = (cyaml_schema_value_t){
		CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct cfg_task_raw, s->task_fields),
	};

	f = s->set_fields;
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER,
							    struct cfg_set_raw, name, 0,
							    CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_STRING_PTR("duration", CYAML_FLAG_POINTER,
							    struct cfg_set_raw, duration, 0,
							    CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_STRING_PTR("scheduler", CYAML_FLAG_POINTER,
							    struct cfg_set_raw, scheduler, 0,
							    CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_SEQUENCE("cpus", OPT, struct cfg_set_raw, cpus,
							  &cpu_id_schema, 1, CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_ENUM_PTR("partition", OPT | CYAML_FLAG_STRICT,
							  struct cfg_set_raw, partition,
							  cfg_partition_strings, 3);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_SEQUENCE("tasks", CYAML_FLAG_POINTER,
							  struct cfg_set_raw, tasks, &s->task_value,
							  1, CYAML_UNLIMITED);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_SEQUENCE("resources", OPT, struct cfg_set_raw,
							  resources, &cfg_resource_value, 1,
							  64);
	*f++ = (cyaml_schema_field_t)CYAML_FIELD_SEQUENCE("chains", OPT, struct cfg_set_raw,
							  chains, &chain_schema, 0,
							  CYAML_UNLIMITED);
	f->key = NULL;
	s->set_value = (cyaml_schema_value_t){
		CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct cfg_set_raw, s->set_fields),
	};
}

int cfg_schema_kind_slot(const struct cfg_schema *s, const char *key)
{
	for (unsigned i = 0; i < s->n_kinds; i++)
		if (strcmp(s->kinds[i]->name, key) == 0)
			return (int)i;
	return -1;
}

const cyaml_schema_field_t *cfg_schema_field(const cyaml_schema_field_t *fields,
					     const char *key, size_t len)
{
	for (const cyaml_schema_field_t *f = fields; f && f->key; f++)
		if (strlen(f->key) == len && memcmp(f->key, key, len) == 0)
			return f;
	return NULL;
}

/* ---- strict scalar syntax ---- */

static const char *node_type_word(yaml_node_t *n)
{
	switch (n->type) {
	case YAML_SCALAR_NODE: return "a scalar";
	case YAML_SEQUENCE_NODE: return "a list";
	case YAML_MAPPING_NODE: return "a mapping";
	default: return "nothing";
	}
}

static const char *schema_type_word(const cyaml_schema_value_t *s)
{
	switch (s->type) {
	case CYAML_INT: return "an integer";
	case CYAML_UINT: return "a non-negative integer";
	case CYAML_BOOL: return "true or false";
	case CYAML_ENUM: return "a name";
	case CYAML_FLAGS: return "a list of flag names";
	case CYAML_FLOAT: return "a number";
	case CYAML_STRING: return "a string";
	case CYAML_MAPPING: return "a mapping";
	case CYAML_BITFIELD: return "a mapping of bit fields";
	case CYAML_SEQUENCE:
	case CYAML_SEQUENCE_FIXED: return "a list";
	default: return "a value";
	}
}

/* Parse an integer strictly. -EINVAL: syntax (why says which); -ERANGE: range. */
static int parse_int(const char *v, bool is_signed, uint32_t size, const char **why,
		     char *range, size_t range_len)
{
	const char *p = v;
	bool neg = false;
	if (*p == '+' || *p == '-') {
		neg = *p == '-';
		p++;
	}
	uint64_t mag = 0;
	bool over = false;
	*why = "is not an integer";
	if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
		p += 2;
		if (!*p)
			return -EINVAL;
		for (; *p; p++) {
			int d;
			if (*p >= '0' && *p <= '9')
				d = *p - '0';
			else if (*p >= 'a' && *p <= 'f')
				d = *p - 'a' + 10;
			else if (*p >= 'A' && *p <= 'F')
				d = *p - 'A' + 10;
			else
				return -EINVAL;
			if (mag > (UINT64_MAX >> 4))
				over = true;
			mag = (mag << 4) | (uint64_t)d;
		}
	} else {
		if (!(*p >= '0' && *p <= '9'))
			return -EINVAL;
		if (p[0] == '0' && p[1]) {
			*why = "has a leading zero (libcyaml would read it as octal); write it "
			       "without";
			return -EINVAL;
		}
		for (; *p; p++) {
			if (!(*p >= '0' && *p <= '9'))
				return -EINVAL;
			unsigned d = (unsigned)(*p - '0');
			if (mag > (UINT64_MAX - d) / 10)
				over = true;
			else
				mag = mag * 10 + d;
		}
	}
	unsigned bits = size >= 8 ? 64 : size * 8;
	if (is_signed) {
		uint64_t max = bits == 64 ? (uint64_t)INT64_MAX : (UINT64_C(1) << (bits - 1)) - 1;
		snprintf(range, range_len, "%lld..%llu", -(long long)max - 1,
			 (unsigned long long)max);
		if (over || (!neg && mag > max) || (neg && mag > max + 1))
			return -ERANGE;
	} else {
		uint64_t max = bits == 64 ? UINT64_MAX : (UINT64_C(1) << bits) - 1;
		snprintf(range, range_len, "0..%llu", (unsigned long long)max);
		if (over || mag > max || (neg && mag != 0))
			return -ERANGE;
		if (neg) {
			*why = "has a sign; expected a non-negative integer";
			return -EINVAL;
		}
	}
	return 0;
}

static int parse_float(const char *v, uint32_t size, double *out)
{
	if (!*v || strspn(v, "0123456789+-.eE") != strlen(v) || !strpbrk(v, "0123456789"))
		return -EINVAL;
	char *end;
	errno = 0;
	double x = strtod(v, &end);
	if (*end)
		return -EINVAL;
	if (!isfinite(x) || (errno == ERANGE && fabs(x) > 1.0))
		return -ERANGE;
	if (size == sizeof(float) && fabs(x) > FLT_MAX)
		return -ERANGE;
	*out = x;
	return 0;
}

static int parse_bool(const char *v)
{
	static const char *const yes[] = { "true", "yes", "on" };
	static const char *const no[] = { "false", "no", "off" };
	for (int i = 0; i < 3; i++) {
		if (!strcasecmp(v, yes[i]))
			return 1;
		if (!strcasecmp(v, no[i]))
			return 0;
	}
	return -1;
}

static unsigned edit_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	return la > 31 || lb > 31 ? 99 : rtf__edit_distance(a, la, b, lb);
}

/* " (did you mean 'x'?)" or " (known keys: a, b, ...)" */
static void key_hint(const cyaml_schema_field_t *fields, const char *key, char *buf, size_t len)
{
	const char *best = NULL;
	unsigned best_d = 3;
	for (const cyaml_schema_field_t *f = fields; f->key; f++) {
		unsigned dist = edit_distance(key, f->key);
		if (dist < best_d) {
			best_d = dist;
			best = f->key;
		}
	}
	if (best) {
		snprintf(buf, len, " (did you mean '%s'?)", best);
		return;
	}
	size_t n = (size_t)snprintf(buf, len, " (known keys:");
	for (const cyaml_schema_field_t *f = fields; f->key && n < len; f++)
		n += (size_t)snprintf(buf + n, len - n, "%s %s", f == fields ? "" : ",", f->key);
	if (n < len)
		snprintf(buf + n, len - n, ")");
}

static void enum_list(const cyaml_schema_value_t *s, char *buf, size_t len)
{
	size_t n = 0;
	buf[0] = '\0';
	for (uint32_t i = 0; i < s->enumeration.count && n < len; i++)
		n += (size_t)snprintf(buf + n, len - n, "%s%s", i ? ", " : "",
				      s->enumeration.strings[i].str);
}

/* ---- the validator ---- */

static int validate(struct cfg_doc *d, const cyaml_schema_value_t *s, int node, int keyline,
		    struct cfg_path *path, int depth, struct rtf_diag *diag);

static int validate_mapping(struct cfg_doc *d, const cyaml_schema_value_t *s, int node,
			    int keyline, struct cfg_path *path, int depth, struct rtf_diag *diag)
{
	const cyaml_schema_field_t *fields = s->mapping.fields;
	size_t n_fields = 0;
	while (fields[n_fields].key)
		n_fields++;
	bool seen[256] = { false };
	if (n_fields > 256)
		n_fields = 256;
	size_t n_pairs = (size_t)(cfg_node(d, node)->data.mapping.pairs.top -
				  cfg_node(d, node)->data.mapping.pairs.start);
	for (size_t i = 0; i < n_pairs; i++) {
		yaml_node_pair_t pr = cfg_node(d, node)->data.mapping.pairs.start[i];
		const char *key = cfg_scalar(d, pr.key);
		int kline = cfg_node_line(d, pr.key);
		if (!key)
			return cfg_err(d, diag, RTF_E_CONFIG, pr.key, kline, path,
				       "a key must be a plain name, not %s",
				       node_type_word(cfg_node(d, pr.key)));
		size_t klen = cfg_node(d, pr.key)->data.scalar.length;
		size_t old = cfg_path_push(path, key, klen);
		for (size_t j = 0; j < i; j++) {
			yaml_node_pair_t pj = cfg_node(d, node)->data.mapping.pairs.start[j];
			const char *kj = cfg_scalar(d, pj.key);
			if (kj && !strcmp(kj, key))
				return cfg_err(d, diag, RTF_E_CONFIG, pr.key, kline, path,
					       "duplicate key (first given on line %d)",
					       cfg_node_line(d, pj.key));
		}
		const cyaml_schema_field_t *f = cfg_schema_field(fields, key, klen);
		if (!f) {
			const struct rtf_task_kind *k;
			if (s == d->task_schema && (k = rtf_kind_find(key)) != NULL)
				return cfg_err(d, diag, RTF_E_CONFIG, pr.key, kline, path,
					       "kind '%s' takes no parameter block", k->name);
			/* the block of the task's own kind, a kind no plugin has registered:
			 * say what is missing rather than "unknown key" */
			for (size_t j = 0; s == d->task_schema && j < n_pairs; j++) {
				yaml_node_pair_t pj = cfg_node(d, node)->data.mapping.pairs.start[j];
				const char *kj = cfg_scalar(d, pj.key), *vj = cfg_scalar(d, pj.value);
				if (kj && vj && strcmp(kj, "kind") == 0 && strcmp(vj, key) == 0)
					return cfg_err(d, diag, RTF_E_CONFIG, pr.key, kline, path,
						       "kind '%s' is not built in: it needs --plugin "
						       "FILE.so (the plugin that provides it)",
						       key);
			}
			char hint[400];
			key_hint(fields, key, hint, sizeof(hint));
			return cfg_err(d, diag, RTF_E_CONFIG, pr.key, kline, path, "unknown key%s",
				       hint);
		}
		size_t fi = (size_t)(f - fields);
		if (fi < n_fields)
			seen[fi] = true;
		int rc = validate(d, &f->value, pr.value, kline, path, depth + 1, diag);
		if (rc < 0)
			return rc;
		cfg_path_pop(path, old);
	}
	for (size_t i = 0; i < n_fields; i++) {
		if (seen[i] || (fields[i].value.flags & CYAML_FLAG_OPTIONAL))
			continue;
		size_t old = cfg_path_push(path, fields[i].key, strlen(fields[i].key));
		int rc = cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path, "missing required key");
		cfg_path_pop(path, old);
		return rc;
	}
	return 0;
}

static int validate_sequence(struct cfg_doc *d, const cyaml_schema_value_t *s, int node,
			     int keyline, struct cfg_path *path, int depth, struct rtf_diag *diag)
{
	yaml_node_t *n = cfg_node(d, node);
	size_t cnt = (size_t)(n->data.sequence.items.top - n->data.sequence.items.start);
	uint32_t min = s->sequence.min, max = s->sequence.max;
	if (s->type == CYAML_SEQUENCE_FIXED && cnt != max)
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
			       "expected a list of exactly %u, got %zu", max, cnt);
	if (cnt < min)
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
			       "expected a list of at least %u, got %zu", min, cnt);
	if (max != CYAML_UNLIMITED && cnt > max)
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
			       "expected a list of at most %u, got %zu", max, cnt);
	for (size_t i = 0; i < cnt; i++) {
		int item = cfg_node(d, node)->data.sequence.items.start[i];
		char comp[80];
		cfg_seq_comp(d, item, (unsigned)i, comp, sizeof(comp));
		size_t old = cfg_path_push(path, comp, strlen(comp));
		int line = cfg_node_line(d, item);
		int rc = validate(d, s->sequence.entry, item, line ? line : keyline, path,
				  depth + 1, diag);
		if (rc < 0)
			return rc;
		cfg_path_pop(path, old);
	}
	return 0;
}

static int validate_scalar(struct cfg_doc *d, const cyaml_schema_value_t *s, int node,
			   int keyline, struct cfg_path *path, struct rtf_diag *diag)
{
	const char *v = cfg_scalar(d, node);
	const char *why = NULL;
	char range[64] = "";
	switch (s->type) {
	case CYAML_INT:
	case CYAML_UINT: {
		int rc = parse_int(v, s->type == CYAML_INT, s->data_size, &why, range,
				   sizeof(range));
		if (rc == -ERANGE)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "%s is out of range %s", v, range);
		if (rc < 0)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path, "'%s' %s", v,
				       why);
		return 0;
	}
	case CYAML_FLOAT: {
		double x;
		int rc = parse_float(v, s->data_size, &x);
		if (rc == -ERANGE)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "%s is out of range for a %s", v,
				       s->data_size == sizeof(float) ? "float" : "double");
		if (rc < 0)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "'%s' is not a number", v);
		return 0;
	}
	case CYAML_BOOL:
		if (parse_bool(v) < 0)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "'%s' is not a boolean (true or false)", v);
		return 0;
	case CYAML_ENUM: {
		for (uint32_t i = 0; i < s->enumeration.count; i++) {
			const char *str = s->enumeration.strings[i].str;
			if ((s->flags & CYAML_FLAG_CASE_INSENSITIVE) ? !strcasecmp(str, v)
								     : !strcmp(str, v))
				return 0;
		}
		if (!(s->flags & CYAML_FLAG_STRICT) &&
		    parse_int(v, true, s->data_size, &why, range, sizeof(range)) == 0)
			return 0;
		char list[400];
		enum_list(s, list, sizeof(list));
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
			       "'%s' is not one of: %s", v, list);
	}
	case CYAML_STRING: {
		size_t len = strlen(v);
		if (len < s->string.min)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "'%s' is shorter than %u characters", v, s->string.min);
		if (s->string.max != CYAML_UNLIMITED && len > s->string.max)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "'%.40s' is longer than %u characters", v, s->string.max);
		return 0;
	}
	default:
		return 0;
	}
}

static int validate(struct cfg_doc *d, const cyaml_schema_value_t *s, int node, int keyline,
		    struct cfg_path *path, int depth, struct rtf_diag *diag)
{
	yaml_node_t *n = cfg_node(d, node);
	if (!n)
		return cfg_err(d, diag, RTF_E_CONFIG, 0, keyline, path, "missing value");
	if (--d->budget < 0)
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
			       "document too large (more than %d values, counting aliases)",
			       CFG_WALK_BUDGET);
	if (depth > 32)
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path, "nested too deeply");
	if ((s->flags & (1 << 2)) /* CYAML_FLAG_POINTER_NULL */ && cfg_node_is_null(d, node))
		return 0;
	yaml_node_type_t want;
	switch (s->type) {
	case CYAML_MAPPING:
	case CYAML_BITFIELD: want = YAML_MAPPING_NODE; break;
	case CYAML_SEQUENCE:
	case CYAML_SEQUENCE_FIXED:
	case CYAML_FLAGS: want = YAML_SEQUENCE_NODE; break;
	case CYAML_IGNORE: return 0;
	default: want = YAML_SCALAR_NODE; break;
	}
	if (n->type != want) {
		if (n->type == YAML_SCALAR_NODE && cfg_node_is_null(d, node))
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "no value; expected %s", schema_type_word(s));
		if (n->type == YAML_SCALAR_NODE)
			return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path,
				       "expected %s, got '%.40s'", schema_type_word(s),
				       cfg_scalar(d, node));
		return cfg_err(d, diag, RTF_E_CONFIG, node, keyline, path, "expected %s, got %s",
			       schema_type_word(s), node_type_word(n));
	}
	switch (s->type) {
	case CYAML_MAPPING:
		return validate_mapping(d, s, node, keyline, path, depth, diag);
	case CYAML_SEQUENCE:
	case CYAML_SEQUENCE_FIXED:
		return validate_sequence(d, s, node, keyline, path, depth, diag);
	case CYAML_FLAGS:
	case CYAML_BITFIELD:
		return 0; /* names and widths are libcyaml's to check */
	default:
		return validate_scalar(d, s, node, keyline, path, diag);
	}
}

int cfg_validate(struct cfg_doc *d, const cyaml_schema_value_t *s, int node, int keyline,
		 struct cfg_path *path, struct rtf_diag *diag)
{
	return validate(d, s, node, keyline, path, 0, diag);
}

/* ---- a copy of a schema for saving: lists of scalars in flow style ---- */

struct cfg_arena {
	void **ptrs;
	size_t n, cap;
};

static void *arena_alloc(struct cfg_arena *a, size_t size)
{
	if (a->n == a->cap) {
		size_t cap = a->cap ? a->cap * 2 : 64;
		void **p = realloc(a->ptrs, cap * sizeof(*p));
		if (!p)
			return NULL;
		a->ptrs = p;
		a->cap = cap;
	}
	void *m = calloc(1, size);
	if (m)
		a->ptrs[a->n++] = m;
	return m;
}

static bool scalar_schema(const cyaml_schema_value_t *v)
{
	return v->type != CYAML_MAPPING && v->type != CYAML_SEQUENCE &&
	       v->type != CYAML_SEQUENCE_FIXED && v->type != CYAML_BITFIELD &&
	       v->type != CYAML_FLAGS;
}

/* Copy v into dst, recursively; 0 or -ENOMEM/-ELOOP. */
static int flow_copy(struct cfg_arena *a, const cyaml_schema_value_t *v, cyaml_schema_value_t *dst,
		     int depth)
{
	if (depth > 32)
		return -ELOOP;
	*dst = *v;
	if (v == &cfg_phase_value) /* recursive, and holds no list of scalars: shared */
		return 0;
	if ((v->type == CYAML_SEQUENCE || v->type == CYAML_SEQUENCE_FIXED) &&
	    scalar_schema(v->sequence.entry))
		dst->flags = (enum cyaml_flag)((dst->flags | CYAML_FLAG_FLOW) & ~CYAML_FLAG_BLOCK);
	if (v->type == CYAML_FLAGS)
		dst->flags = (enum cyaml_flag)((dst->flags | CYAML_FLAG_FLOW) & ~CYAML_FLAG_BLOCK);
	if (v->type == CYAML_SEQUENCE || v->type == CYAML_SEQUENCE_FIXED) {
		cyaml_schema_value_t *e = arena_alloc(a, sizeof(*e));
		if (!e)
			return -ENOMEM;
		int rc = flow_copy(a, v->sequence.entry, e, depth + 1);
		if (rc < 0)
			return rc;
		dst->sequence.entry = e;
	} else if (v->type == CYAML_MAPPING) {
		size_t n = 0;
		while (v->mapping.fields[n].key)
			n++;
		cyaml_schema_field_t *f = arena_alloc(a, (n + 1) * sizeof(*f));
		if (!f)
			return -ENOMEM;
		for (size_t i = 0; i < n; i++) {
			f[i] = v->mapping.fields[i];
			int rc = flow_copy(a, &v->mapping.fields[i].value, &f[i].value, depth + 1);
			if (rc < 0)
				return rc;
		}
		dst->mapping.fields = f; /* f[n] is the zeroed CYAML_FIELD_END */
	}
	return 0;
}

int cfg_schema_save_copy(const cyaml_schema_value_t *v, cyaml_schema_value_t *dst,
			 struct cfg_arena **arena)
{
	struct cfg_arena *a = calloc(1, sizeof(*a));
	*arena = a;
	if (!a)
		return -ENOMEM;
	return flow_copy(a, v, dst, 0);
}

void cfg_arena_free(struct cfg_arena *a)
{
	if (!a)
		return;
	for (size_t i = 0; i < a->n; i++)
		free(a->ptrs[i]);
	free(a->ptrs);
	free(a);
}

/* ---- libcyaml ---- */

struct cy_log {
	char text[2048];
	size_t len;
};

static void cy_log_fn(cyaml_log_t level, void *ctx, const char *fmt, va_list args)
{
	struct cy_log *l = ctx;
	if (level < CYAML_LOG_ERROR || l->len + 1 >= sizeof(l->text))
		return;
	int n = vsnprintf(l->text + l->len, sizeof(l->text) - l->len, fmt, args);
	if (n > 0)
		l->len += (size_t)n < sizeof(l->text) - l->len ? (size_t)n
							       : sizeof(l->text) - l->len - 1;
}

static const cyaml_config_t quiet_config = {
	.log_fn = NULL,
	.mem_fn = cyaml_mem,
	.log_level = CYAML_LOG_ERROR,
	.flags = CYAML_CFG_DEFAULT,
};

const cyaml_config_t *cfg_cyaml_config(void)
{
	return &quiet_config;
}

/* libcyaml logs "Load: MESSAGE\n", "Load: Backtrace:\n", then innermost-first lines
 * "  in mapping field 'K' (line: L, column: C)" / "  in sequence entry 'I' (...)" /
 * "  in mapping (...)". Make that "FILE:L: PATH: MESSAGE". */
static int cy_error(struct cfg_doc *d, const struct cy_log *l, cyaml_err_t err,
		    struct rtf_diag *diag)
{
	char msg[512] = "";
	const char *p = l->text;
	const char *nl = strchr(p, '\n');
	if (nl) {
		size_t n = (size_t)(nl - p);
		if (!strncmp(p, "Load: ", 6)) {
			p += 6;
			n -= 6;
		}
		snprintf(msg, sizeof(msg), "%.*s", (int)n, p);
	}
	if (!msg[0])
		snprintf(msg, sizeof(msg), "%s", cyaml_strerror(err));
	/* collect backtrace frames */
	struct {
		char key[80];
		int is_entry;
		int line;
	} fr[32];
	int nf = 0;
	for (const char *q = strstr(l->text, "  in "); q && nf < 32; q = strstr(q + 1, "  in ")) {
		const char *ln = strstr(q, "(line: ");
		const char *eol = strchr(q, '\n');
		if (!ln || (eol && ln > eol))
			continue;
		fr[nf].line = atoi(ln + 7);
		fr[nf].key[0] = '\0';
		fr[nf].is_entry = !strncmp(q, "  in sequence entry '", 21);
		const char *k = fr[nf].is_entry ? q + 21
			       : !strncmp(q, "  in mapping field '", 20) ? q + 20 : NULL;
		if (k) {
			const char *end = strchr(k, '\'');
			if (end && end < ln)
				snprintf(fr[nf].key, sizeof(fr[nf].key), "%.*s", (int)(end - k), k);
		}
		nf++;
	}
	/* rebuild the key path through the document, outermost first */
	struct cfg_path path = { .len = 0 };
	path.buf[0] = '\0';
	int node = 1;
	for (int i = nf - 1; i >= 0; i--) {
		if (!fr[i].key[0])
			continue;
		yaml_node_t *n = cfg_node(d, node);
		int next = 0;
		char comp[80];
		snprintf(comp, sizeof(comp), "%s", fr[i].key);
		if (n && fr[i].is_entry && n->type == YAML_SEQUENCE_NODE) {
			/* libcyaml names an entry by its count so far: index + 1 while the
			 * entry is being read (the case that reaches us) */
			unsigned idx = (unsigned)atoi(fr[i].key);
			idx = idx ? idx - 1 : 0;
			size_t cnt = (size_t)(n->data.sequence.items.top - n->data.sequence.items.start);
			if (idx < cnt) {
				next = n->data.sequence.items.start[idx];
				cfg_seq_comp(d, next, idx, comp, sizeof(comp));
			}
		} else if (n && n->type == YAML_MAPPING_NODE) {
			next = cfg_map_get(d, node, fr[i].key, strlen(fr[i].key), NULL);
		}
		cfg_path_push(&path, comp, strlen(comp));
		node = next;
	}
	int line = nf ? fr[0].line : 0;
	if (path.len)
		return rtf_diag_set(diag, RTF_E_CONFIG, d->file, line, "%s: %s", path.buf, msg);
	return rtf_diag_set(diag, RTF_E_CONFIG, d->file, line, "%s", msg);
}

int cfg_cyaml_load(struct cfg_doc *d, const struct cfg_schema *s, const char *text,
		   size_t len, struct cfg_set_raw **raw, struct rtf_diag *diag)
{
	struct cy_log log = { .len = 0 };
	log.text[0] = '\0';
	cyaml_config_t cfg = quiet_config;
	cfg.log_fn = cy_log_fn;
	cfg.log_ctx = &log;
	*raw = NULL;
	cyaml_err_t err = cyaml_load_data((const uint8_t *)text, len, &cfg, &s->set_value,
					  (cyaml_data_t **)raw, NULL);
	if (err != CYAML_OK) {
		*raw = NULL;
		if (err == CYAML_ERR_OOM)
			return rtf_diag_set(diag, -ENOMEM, d->file, 0, "out of memory");
		return cy_error(d, &log, err, diag);
	}
	if (!*raw)
		return rtf_diag_set(diag, RTF_E_CONFIG, d->file, 1, "empty file");
	return 0;
}
