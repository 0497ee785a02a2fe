/* config_priv.h - internals of the YAML task-set loader (config*.c), not installed.
 *
 * Pipeline of rtf_config_load (config.c):
 *   1. libyaml loads the file into a node tree (config_doc.c); every node keeps the
 *      line it came from, which is where all diagnostics point.
 *   1b. A kind's block key that takes a list of mappings but was given one mapping
 *      (rtf_task_kind.single_entry_lists, e.g. a controller's `setpoint`) is
 *      wrapped into a list of one (config.c), so everything after sees the list.
 *   2. `--set` overrides edit that tree (config_override.c); nodes they create are
 *      "synthetic" (id > n_orig) and remember which override made them.
 *   3. A validator walks the tree against the libcyaml schema (config_schema.c):
 *      unknown / missing / duplicate keys, node types, strict integer, float,
 *      boolean and enum syntax with ranges, sequence lengths. libcyaml 1.3.1 itself
 *      accepts "1x" as 1, "010" as 8 and "maybe" as true, so this pass is the judge.
 *   4. The tree is re-emitted as flow YAML whose keys sit on their original lines
 *      (config_doc.c) and libcyaml loads it into the raw structs below; should
 *      libcyaml still object, its log (message + backtrace) becomes one line.
 *   5. config.c checks the semantics (durations, names, kinds, scheduler, relations)
 *      and builds struct rtf_taskset.
 */
#ifndef RTF_CONFIG_PRIV_H
#define RTF_CONFIG_PRIV_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <cyaml/cyaml.h>
#include <yaml.h>

#include "rtf_config.h"
#include "rtf_task.h"

#define CFG_MAX_KINDS 64       /* block slots per task (tasks/registry.c holds <= 64) */
#define CFG_MAX_FILE (16u << 20) /* refuse task-set files larger than this (README) */
#define CFG_MAX_DEPTH 64         /* refuse deeper nesting, before parsing (README) */
#define CFG_WALK_BUDGET 200000 /* nodes the validator visits at most (alias bombs) */

/* `body:` phases (config_body.c): exactly one of the four keys per entry. */
struct cfg_phase_raw;
struct cfg_crit_raw {
	char *resource;
	char *compute;                 /* either compute ... */
	struct cfg_phase_raw *body;    /* ... or a nested body */
	uint32_t body_count;
};
struct cfg_phase_raw {
	char *compute;
	char *suspend;
	struct cfg_crit_raw *critical;
	char *step;                    /* `step:` (no value): the kind's own job */
};
struct cfg_sporadic_raw {
	char *max;
	int *distribution;             /* enum cfg_distribution */
};
enum cfg_distribution { CFG_DIST_UNIFORM };
struct cfg_resource_raw {
	char *name;
	int *protocol;                 /* enum rtf_lock_protocol */
};

/* What libcyaml fills: durations, names and the scheduler stay strings and are
 * parsed strictly by config.c; optional scalars are pointers (NULL = not given). */
struct cfg_task_raw {
	char *name;
	char *kind;
	char *period;
	char *deadline;
	char *wcet;
	char *bcet;
	char *offset;
	char *jitter;
	char *blocking;
	char *release_lead;
	int32_t *priority;
	int32_t *cpu; /* -1: not pinned, as when omitted */
	int *on_overrun;               /* enum rtf_overrun */
	int *arrival;                  /* enum rtf_arrival */
	struct cfg_sporadic_raw *sporadic;
	struct cfg_phase_raw *body;
	uint32_t body_count;
	void *blocks[CFG_MAX_KINDS];   /* slot i: block of cfg_schema.kinds[i] */
};

enum cfg_partition { CFG_PART_FIRST_FIT, CFG_PART_WORST_FIT, CFG_PART_BEST_FIT };

/* One entry of `chains:` (cause-effect chains, config.c resolve_chains). */
struct cfg_chain_raw {
	char *name;
	char **tasks;
	uint32_t tasks_count;
	char *deadline;                /* optional end-to-end deadline (data age) */
};

struct cfg_set_raw {
	char *name;
	char *duration;
	char *scheduler;
	uint32_t *cpus;
	uint32_t cpus_count;
	int *partition;                /* enum cfg_partition */
	struct cfg_task_raw *tasks;
	uint32_t tasks_count;
	struct cfg_resource_raw *resources;
	uint32_t resources_count;
	struct cfg_chain_raw *chains;  /* optional */
	uint32_t chains_count;
};

/* The schema, built at load time so that kinds registered by plugins have a block. */
struct cfg_schema {
	const struct rtf_task_kind *kinds[CFG_MAX_KINDS]; /* block slot -> kind */
	unsigned n_kinds;
	cyaml_schema_field_t task_fields[20 + CFG_MAX_KINDS];
	cyaml_schema_value_t task_value;
	cyaml_schema_field_t set_fields[12];
	cyaml_schema_value_t set_value;
};

extern const cyaml_strval_t cfg_overrun_strings[2];
extern const cyaml_strval_t cfg_partition_strings[3];

/* The loaded document and what diagnostics need to know about it. */
struct cfg_doc {
	const char *file;              /* as given by the caller, for messages */
	yaml_document_t doc;
	bool loaded;
	int n_orig;                    /* node ids 1..n_orig came from the file */
	int *synth_ov;                 /* [id - n_orig - 1]: override index of a synthetic node */
	int synth_cap;
	const struct rtf_override *ov; /* overrides being applied (for messages) */
	size_t n_ov;
	int cur_ov;                    /* override being applied now, -1 otherwise */
	const cyaml_schema_value_t *task_schema; /* to recognise task entries */
	long budget;                   /* validator nodes left */
};

/* A dotted key path under construction ("tasks.plant.quadrotor.forces"). */
struct cfg_path {
	char buf[512];
	size_t len;
};

size_t cfg_path_push(struct cfg_path *p, const char *comp, size_t comp_len);
void cfg_path_pop(struct cfg_path *p, size_t old_len);
const char *cfg_path_str(const struct cfg_path *p); /* "(top level)" when empty */

/* --- config_schema.c --- */
void cfg_schema_build(struct cfg_schema *s);
/* Index of the kind-block field key in s->kinds, -1 when key is no kind's block. */
int cfg_schema_kind_slot(const struct cfg_schema *s, const char *key);
const cyaml_schema_field_t *cfg_schema_field(const cyaml_schema_field_t *fields,
					     const char *key, size_t len);
/* Validate node against schema value s; path names node, keyline is the line of the
 * key that owns it (0: node's own line). */
int cfg_validate(struct cfg_doc *d, const cyaml_schema_value_t *s, int node, int keyline,
		 struct cfg_path *path, struct rtf_diag *diag);
/* A copy of schema v for cyaml_save_data that writes lists of scalars in flow style
 * ("[1, 2, 3]"); free the copy's memory with cfg_arena_free (also on error). */
struct cfg_arena;
int cfg_schema_save_copy(const cyaml_schema_value_t *v, cyaml_schema_value_t *dst,
			 struct cfg_arena **arena);
void cfg_arena_free(struct cfg_arena *a);
/* Load text with libcyaml; on failure turns libcyaml's log into one diag line. */
int cfg_cyaml_load(struct cfg_doc *d, const struct cfg_schema *s, const char *text,
		   size_t len, struct cfg_set_raw **raw, struct rtf_diag *diag);
const cyaml_config_t *cfg_cyaml_config(void);

/* --- config_doc.c --- */
/* Read and parse path; empty file, syntax errors, several documents are bad input. */
int cfg_doc_load(struct cfg_doc *d, const char *path, struct rtf_diag *diag);
void cfg_doc_free(struct cfg_doc *d);
yaml_node_t *cfg_node(struct cfg_doc *d, int id);
bool cfg_node_synthetic(const struct cfg_doc *d, int id);
int cfg_node_line(struct cfg_doc *d, int id); /* 1-based; 0 for synthetic nodes */
bool cfg_node_is_null(struct cfg_doc *d, int id);
/* Scalar text of a node (NUL-terminated by libyaml) or NULL if not a scalar. */
const char *cfg_scalar(struct cfg_doc *d, int id);
/* Value node of key in mapping node map (0 if absent); *key_node gets the key's id. */
int cfg_map_get(struct cfg_doc *d, int map, const char *key, size_t len, int *key_node);
/* Entry of sequence seq matched by comp: first an entry whose `name` is comp, then a
 * decimal index. 0 if none. */
int cfg_seq_find(struct cfg_doc *d, int seq, const char *comp, size_t len);
/* Path component naming entry i of a sequence: its `name` if it has a scalar one,
 * else the index. */
void cfg_seq_comp(struct cfg_doc *d, int entry, unsigned i, char *buf, size_t len);
/* Line of a key path (rtf_config_line semantics). */
int cfg_doc_path_line(struct cfg_doc *d, const char *path);
/* Emit the tree as flow YAML, each key on its original line. malloc'd text. */
int cfg_doc_emit(struct cfg_doc *d, char **text, size_t *len);
/* Record that node id was made by the current override. */
void cfg_doc_mark_synthetic(struct cfg_doc *d, int id);

/* Diagnostics: report at node (value) with the line of its key. Synthetic nodes are
 * reported as "--set KEY: ..." since they did not come from the file. */
int cfg_err(struct cfg_doc *d, struct rtf_diag *diag, int code, int node, int line,
	    const struct cfg_path *path, const char *fmt, ...)
	__attribute__((format(printf, 7, 8)));
int cfg_verr(struct cfg_doc *d, struct rtf_diag *diag, int code, int node, int line,
	     const char *path, const char *fmt, va_list ap);

/* --- config_body.c --- */
extern const cyaml_schema_value_t cfg_phase_value;    /* one `body:` entry */
extern const cyaml_schema_value_t cfg_sporadic_value; /* `sporadic:` (pointer) */
extern const cyaml_schema_value_t cfg_resource_value; /* one `resources:` entry */
extern const cyaml_strval_t cfg_arrival_strings[2];
/* Resolve `resources:` of the set (names, protocols). */
int cfg_resolve_resources(struct cfg_doc *d, struct cfg_set_raw *raw, struct rtf_taskset *set,
			  struct rtf_diag *diag);
/* Resolve task i's arrival, sporadic and body (entry: its YAML node), after its
 * durations; fills wcet from the body when it was not given. */
int cfg_resolve_body(struct cfg_doc *d, struct cfg_task_raw *r, struct rtf_task *t, int entry,
		     struct rtf_taskset *set, struct rtf_diag *diag);
/* Whole-set checks once every task is resolved: a cycle in the nesting order of
 * critical sections (deadlock). */
int cfg_check_locks(struct cfg_doc *d, struct rtf_taskset *set, struct rtf_diag *diag);

/* --- config_override.c --- */
int cfg_override_apply(struct cfg_doc *d, const struct cfg_schema *s,
		       const struct rtf_override *ov, size_t n_ov, struct rtf_diag *diag);

/* --- config.c --- */
struct cfg_priv {
	struct cfg_doc doc;
	struct cfg_schema schema;
	struct cfg_set_raw *raw;       /* owns every kind block (task->block) */
};

#endif
