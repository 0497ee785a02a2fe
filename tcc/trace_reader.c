/* trace_reader.c - LTTng (CTF) traces of rtframe runs -> instance records, with
 * libbabeltrace2's C API (see rtf_trace_read.h for what it guarantees).
 *
 * The graph is the one `babeltrace2 DIR` builds: one src.ctf.fs component per CTF
 * trace found below DIR (a directory holding a regular `metadata` file; symlinks
 * are not followed), all their stream ports into one flt.utils.muxer (time order
 * across streams, CPUs and processes), and a simple sink of ours
 * (bt_graph_add_simple_sink_component) that decodes the rtframe:* events.
 * Components log nothing; errors are taken from libbabeltrace2's error causes and
 * turned into one line naming DIR. libbabeltrace2 is not linked: it is loaded the
 * first time a trace goes to it (bt2_lazy.h), never for one the direct reader
 * takes in full.
 *
 * Robustness: the metadata's packet framing is checked before libbabeltrace2 sees
 * it, and the decoding itself runs in a forked child with a time limit (see
 * "isolation" below), since libbabeltrace2 2.0 aborts or hangs on some corrupted
 * traces. Values read from the trace are never used as sizes or indexes before
 * they are checked (task ids must have been named by an rtframe:task event).
 *
 * Runs: events are attributed to a process by their vpid context (or the trace's
 * `vpid` environment entry for per-pid buffers); each rtframe:run_begin starts a
 * new run in its process, and task ids and job events belong to the current run
 * of their process. A directory holding more than one run with jobs is refused
 * (the records would be ambiguous); export each run's trace separately.
 *
 * Speed: per event one class lookup (cached by pointer), direct member access by
 * precomputed index, records appended in place into an array sized from the
 * trace (huge pages where the kernel offers them), and no sorting when each
 * task's jobs arrive in order (they do: one thread per task).
 */
#include "rtf_trace_read.h"
#include "bt2_lazy.h"
#include "rtf_ctf_direct.h"

#include <babeltrace2/babeltrace.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <limits.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define MAX_DEPTH 16    /* nesting below DIR searched for traces */
#define MAX_TRACES 4096

enum ev_type { EV_OTHER, EV_RUN_BEGIN, EV_TASK, EV_JOB, EV_RUN_END };

/* Members of the payloads we read, by event type. */
enum { F_TASK_ID, F_JOB, F_L, F_S, F_F, F_C, F_D, F_CPU, F_N_JOB };
static const char *const job_fields[F_N_JOB] = { "task_id",  "job",    "arrival_ns",
						"start_ns", "end_ns", "exec_ns",
						"deadline_ns", "cpu" };
enum { F_TK_ID, F_TK_NAME, F_N_TASK };
static const char *const task_fields[F_N_TASK] = { "task_id", "name" };
enum { F_RB_SET, F_RB_SCHED, F_RB_DUR, F_RB_NT, F_N_RB };
static const char *const rb_fields[F_N_RB] = { "set_name", "scheduler", "duration_ns",
					      "n_tasks" };
enum { F_RE_JOBS, F_N_RE };
static const char *const re_fields[F_N_RE] = { "jobs" };

struct ev_cls {
	const bt_event_class *cls;
	enum ev_type type;
	bool counted;
	uint64_t idx[F_N_JOB];
	bool is_signed[F_N_JOB];
	bool has_task_jobs;     /* run_end: the per-task counts (rtframe >= 0.1 with them) */
	uint64_t task_jobs_idx;
	bool has_origin;        /* job: the origin stamps (origin_ns; traces since issue 14) */
	uint64_t origin_idx;
};

struct stream_cls {
	const bt_stream_class *cls;
	bool has_vpid, vpid_signed;
	uint64_t vpid_idx;
};

struct run {
	int64_t vpid;
	bool has_begin;
	char set_name[128], scheduler[64];
	int64_t duration_ns;
	int64_t n_tasks;        /* run_begin's, -1 unknown */
	bool has_end;
	unsigned n_ends;        /* run_end events met in the run (more than 1: mixed runs) */
	uint64_t end_jobs;      /* run_end's job count */
	uint64_t *end_task_jobs; /* run_end's per-task counts, by task id (NULL: none) */
	uint32_t n_end_task_jobs;
	char **names;           /* by task id */
	uint32_t n_names;
	struct rtf_record *rec; /* .task holds the task id until the end */
	size_t n, cap;
	unsigned n_origin;      /* longest origin_ns of its job events (<= RTF_RECORD_ORIGINS) */
};

struct proc {
	int64_t vpid;
	int cur;                /* index of its current run, -1 none */
};

struct reader {
	const char *dir;
	const char *count_event;
	bool build;
	size_t est_records;     /* initial record capacity of a run */
	bool exiting;           /* in the reader child: leave teardown to _exit */
	struct ev_cls *cls;
	unsigned n_cls, cap_cls;
	struct ev_cls *last_cls;
	struct stream_cls *scls;
	unsigned n_scls, cap_scls;
	const bt_stream *last_stream;
	struct stream_cls *last_scls;
	int64_t last_stream_env_vpid;
	struct run *runs;
	unsigned n_runs, cap_runs;
	struct proc *procs;
	unsigned n_procs, cap_procs;
	struct proc *last_proc;
	struct ev_cls **dcls;    /* the direct reader's classes (stable addresses) */
	unsigned n_dcls, cap_dcls;
	struct rtf_trace_info info;
	const struct rtf_trace_pick *pick; /* the run to return; NULL: the only one */
	int err;
	struct rtf_diag *diag;
};

static int grow(void **p, unsigned *cap, unsigned need, size_t elem)
{
	if (need <= *cap)
		return 0;
	unsigned c = *cap ? *cap * 2 : 8;
	while (c < need)
		c *= 2;
	void *q = realloc(*p, (size_t)c * elem);
	if (!q)
		return -ENOMEM;
	memset((char *)q + (size_t)*cap * elem, 0, (size_t)(c - *cap) * elem);
	*p = q;
	*cap = c;
	return 0;
}

/* Large record arrays are written once, front to back: transparent huge pages
 * (where the kernel offers them on madvise) save most of the page faults. */
static void advise_huge(void *p, size_t n)
{
	const uintptr_t huge = (uintptr_t)2 << 20;
	uintptr_t a = ((uintptr_t)p + huge - 1) & ~(huge - 1), e = ((uintptr_t)p + n) & ~(huge - 1);
	if (e > a)
		madvise((void *)a, e - a, MADV_HUGEPAGE);
}

static int fail(struct reader *r, int code, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static int fail(struct reader *r, int code, const char *fmt, ...)
{
	if (r->err)
		return r->err;
	va_list ap;
	va_start(ap, fmt);
	char msg[900];
	vsnprintf(msg, sizeof(msg), fmt, ap);
	va_end(ap);
	rtf_diag_set(r->diag, code, r->dir, 0, "%s", msg);
	r->err = code;
	return code;
}

/* ---- finding the CTF traces below dir ---------------------------------------- */

struct pathlist {
	char **p;
	unsigned n, cap;
};

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

static int find_traces(struct reader *r, const char *path, int depth, struct pathlist *pl)
{
	char mp[PATH_MAX];
	struct stat st;
	if (snprintf(mp, sizeof(mp), "%s/metadata", path) >= (int)sizeof(mp))
		return fail(r, RTF_E_TRACE, "path too long below it: %.200s", path);
	if (lstat(mp, &st) == 0 && S_ISREG(st.st_mode)) {
		if (pl->n >= MAX_TRACES)
			return fail(r, RTF_E_TRACE, "more than %d CTF traces below it", MAX_TRACES);
		if (grow((void **)&pl->p, &pl->cap, pl->n + 1, sizeof(char *)) < 0 ||
		    !(pl->p[pl->n] = strdup(path)))
			return fail(r, -ENOMEM, "out of memory");
		pl->n++;
		return 0;
	}
	if (depth >= MAX_DEPTH)
		return 0;
	DIR *d = opendir(path);
	if (!d)
		return fail(r, errno == ENOENT ? -ENOENT : RTF_E_TRACE, "cannot open %s: %s", path,
			    strerror(errno));
	struct dirent *e;
	int rc = 0;
	while (rc == 0 && (e = readdir(d))) {
		if (e->d_name[0] == '.' && (!e->d_name[1] || (e->d_name[1] == '.' && !e->d_name[2])))
			continue;
		char sub[PATH_MAX];
		if (snprintf(sub, sizeof(sub), "%s/%s", path, e->d_name) >= (int)sizeof(sub))
			continue;
		if (lstat(sub, &st) == 0 && S_ISDIR(st.st_mode)) /* symlinks: not followed */
			rc = find_traces(r, sub, depth + 1, pl);
	}
	closedir(d);
	return rc;
}

/* ---- metadata sanity (before libbabeltrace2 sees it) ---------------------------- */

/* libbabeltrace2 2.0's packetized-metadata decoder loops forever on a metadata file
 * cut in the middle of a packet, so the packet framing is checked here first:
 * each packet header (CTF 1.8 "metadata packet": magic 0x75D11D57, uuid[16],
 * checksum, content_size and packet_size in bits, 5 one-byte fields) must fit,
 * and so must the packet it announces. Plain-text metadata is left to the parser. */
#define MD_MAGIC 0x75D11D57u
#define MD_HEADER 37

static uint32_t rd32(const unsigned char *p, bool swap)
{
	uint32_t v = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
		     (uint32_t)p[3] << 24;
	return swap ? __builtin_bswap32(v) : v;
}

static int check_metadata(struct reader *r, const char *trace)
{
	char path[PATH_MAX];
	snprintf(path, sizeof(path), "%s/metadata", trace);
	FILE *f = fopen(path, "rb");
	if (!f)
		return fail(r, RTF_E_TRACE, "cannot open %s: %s", path, strerror(errno));
	struct stat st;
	if (fstat(fileno(f), &st) != 0 || st.st_size == 0) {
		fclose(f);
		return fail(r, RTF_E_TRACE, "invalid trace: %s is empty", path);
	}
	unsigned char h[MD_HEADER];
	long long off = 0, size = (long long)st.st_size;
	int rc = 0;
	if (fread(h, 1, 4, f) != 4 || (rd32(h, false) != MD_MAGIC && rd32(h, true) != MD_MAGIC)) {
		fclose(f); /* text metadata (or garbage): the TSDL parser reports it */
		return 0;
	}
	bool swap = rd32(h, false) != MD_MAGIC;
	while (off < size) {
		if (fseeko(f, off, SEEK_SET) != 0 || size - off < MD_HEADER ||
		    fread(h, 1, MD_HEADER, f) != MD_HEADER) {
			rc = fail(r, RTF_E_TRACE, "truncated trace: %s ends inside the header of the "
				  "metadata packet at byte %lld", path, off);
			break;
		}
		uint32_t content = rd32(h + 24, swap), packet = rd32(h + 28, swap);
		if (rd32(h, swap) != MD_MAGIC || packet % 8 || packet / 8 < MD_HEADER ||
		    content > packet || content / 8 < MD_HEADER) {
			rc = fail(r, RTF_E_TRACE, "corrupted trace: bad metadata packet header at "
				  "byte %lld of %s", off, path);
			break;
		}
		if (off + packet / 8 > size) {
			rc = fail(r, RTF_E_TRACE, "truncated trace: the metadata packet at byte %lld "
				  "of %s needs %u bytes, the file has %lld", off, path, packet / 8,
				  size - off);
			break;
		}
		off += packet / 8;
	}
	fclose(f);
	return rc;
}

/* ---- errors from libbabeltrace2 ---------------------------------------------- */

/* The root cause of the current thread's error, as one line. */
static void take_bt_error(char *buf, size_t len)
{
	const bt_error *e = bt_current_thread_take_error();
	if (!e) {
		snprintf(buf, len, "libbabeltrace2 reported an error without a cause");
		return;
	}
	uint64_t n = bt_error_get_cause_count(e);
	buf[0] = '\0';
	/* cause 0 is the innermost (where it went wrong); add the next one for context,
	 * skipping the library's generic ones full of object addresses */
	for (uint64_t i = 0, shown = 0; i < n && shown < 2; i++) {
		const bt_error_cause *c = bt_error_borrow_cause_by_index(e, i);
		const char *m = bt_error_cause_get_message(c);
		if (!m || (shown > 0 && strstr(m, "addr=")))
			continue;
		size_t used = strlen(buf);
		if (used + 4 >= len)
			break;
		snprintf(buf + used, len - used, "%s%s", shown ? " <- " : "", m);
		shown++;
	}
	if (!buf[0])
		snprintf(buf, len, "libbabeltrace2 gave no cause");
	bt_error_release(e);
	for (char *p = buf; *p; p++)
		if (*p == '\n' || *p == '\r' || *p == '\t')
			*p = ' ';
}

/* ---- the sink ---------------------------------------------------------------- */

static int64_t field_int(const bt_field *f, bool is_signed)
{
	return is_signed ? bt_field_integer_signed_get_value(f)
			 : (int64_t)bt_field_integer_unsigned_get_value(f);
}

static int member_index(const bt_field_class *st, const char *name, uint64_t *idx,
			bool *is_signed, bool want_string)
{
	if (!st || bt_field_class_get_type(st) != BT_FIELD_CLASS_TYPE_STRUCTURE)
		return -1;
	uint64_t n = bt_field_class_structure_get_member_count(st);
	for (uint64_t i = 0; i < n; i++) {
		const bt_field_class_structure_member *m =
			bt_field_class_structure_borrow_member_by_index_const(st, i);
		if (strcmp(bt_field_class_structure_member_get_name(m), name) != 0)
			continue;
		bt_field_class_type t = bt_field_class_get_type(
			bt_field_class_structure_member_borrow_field_class_const(m));
		if (want_string) {
			if (t != BT_FIELD_CLASS_TYPE_STRING)
				return -1;
		} else if (!bt_field_class_type_is(t, BT_FIELD_CLASS_TYPE_INTEGER)) {
			return -1;
		}
		*idx = i;
		if (is_signed)
			*is_signed = bt_field_class_type_is(t, BT_FIELD_CLASS_TYPE_SIGNED_INTEGER);
		return 0;
	}
	return -1;
}

/* Index of the integer-array member name of st, or -1. */
static int array_index(const bt_field_class *st, const char *name, uint64_t *idx)
{
	if (!st || bt_field_class_get_type(st) != BT_FIELD_CLASS_TYPE_STRUCTURE)
		return -1;
	uint64_t n = bt_field_class_structure_get_member_count(st);
	for (uint64_t i = 0; i < n; i++) {
		const bt_field_class_structure_member *m =
			bt_field_class_structure_borrow_member_by_index_const(st, i);
		if (strcmp(bt_field_class_structure_member_get_name(m), name) != 0)
			continue;
		const bt_field_class *fc = bt_field_class_structure_member_borrow_field_class_const(m);
		if (!bt_field_class_type_is(bt_field_class_get_type(fc), BT_FIELD_CLASS_TYPE_ARRAY))
			return -1;
		const bt_field_class *el = bt_field_class_array_borrow_element_field_class_const(fc);
		if (!bt_field_class_type_is(bt_field_class_get_type(el),
					    BT_FIELD_CLASS_TYPE_UNSIGNED_INTEGER))
			return -1;
		*idx = i;
		return 0;
	}
	return -1;
}

/* lookup's want: 0 an integer, 1 a string, 2 an array of unsigned integers */
static int setup_cls(struct reader *r, struct ev_cls *c, const char *name,
		     int (*lookup)(const void *ctx, const char *name, uint64_t *idx,
				   bool *is_signed, int want),
		     const void *ctx);

static int bt_member_index(const void *ctx, const char *name, uint64_t *idx, bool *is_signed,
			   int want)
{
	if (want == 2)
		return array_index(ctx, name, idx);
	return member_index(ctx, name, idx, is_signed, want == 1);
}

static struct ev_cls *classify(struct reader *r, const bt_event_class *ec)
{
	if (r->last_cls && r->last_cls->cls == ec)
		return r->last_cls;
	for (unsigned i = 0; i < r->n_cls; i++)
		if (r->cls[i].cls == ec)
			return r->last_cls = &r->cls[i];
	if (grow((void **)&r->cls, &r->cap_cls, r->n_cls + 1, sizeof(*r->cls)) < 0) {
		fail(r, -ENOMEM, "out of memory");
		return NULL;
	}
	r->last_cls = NULL; /* the array may have moved */
	struct ev_cls *c = &r->cls[r->n_cls++];
	memset(c, 0, sizeof(*c));
	c->cls = ec;
	const char *name = bt_event_class_get_name(ec);
	const bt_field_class *pl = bt_event_class_borrow_payload_field_class_const(ec);
	if (setup_cls(r, c, name ? name : "", bt_member_index, pl) < 0)
		return NULL;
	return r->last_cls = c;
}

/* Type and member indexes of class c named name; lookup finds a payload member
 * (in ctx) by name: the same for libbabeltrace2's classes and the direct reader's. */
static int setup_cls(struct reader *r, struct ev_cls *c, const char *name,
		     int (*lookup)(const void *ctx, const char *name, uint64_t *idx,
				   bool *is_signed, int want),
		     const void *ctx)
{
	c->counted = r->count_event && strcmp(name, r->count_event) == 0;
	const char *const *fields = NULL;
	unsigned nf = 0, n_str = 0;
	if (strcmp(name, "rtframe:job") == 0) {
		c->type = EV_JOB, fields = job_fields, nf = F_N_JOB;
		c->has_origin = lookup(ctx, "origin_ns", &c->origin_idx, NULL, 2) == 0;
	} else if (strcmp(name, "rtframe:task") == 0) {
		c->type = EV_TASK, fields = task_fields, nf = F_N_TASK;
		n_str = 1; /* the last nf - n_str fields are strings */
	} else if (strcmp(name, "rtframe:run_begin") == 0) {
		c->type = EV_RUN_BEGIN, fields = rb_fields, nf = F_N_RB;
	} else if (strcmp(name, "rtframe:run_end") == 0) {
		c->type = EV_RUN_END, fields = re_fields, nf = F_N_RE;
		c->has_task_jobs = lookup(ctx, "task_jobs", &c->task_jobs_idx, NULL, 2) == 0;
	}
	for (unsigned i = 0; i < nf; i++) {
		bool want_string = c->type == EV_TASK ? i >= nf - n_str
				   : c->type == EV_RUN_BEGIN ? i < 2
							     : false;
		if (lookup(ctx, fields[i], &c->idx[i], &c->is_signed[i], want_string) < 0)
			return fail(r, RTF_E_TRACE,
				    "event %s has no %s field '%s' (not a trace of this rtframe "
				    "version?)", name, want_string ? "string" : "integer", fields[i]);
	}
	return 0;
}

/* vpid of an event: its vpid context, else its trace's vpid (per-pid buffers),
 * else -1 (unknown: all such events are taken for one process). */
static int64_t event_vpid(struct reader *r, const bt_event *ev)
{
	const bt_stream *s = bt_event_borrow_stream_const(ev);
	if (s != r->last_stream) {
		const bt_stream_class *sc = bt_stream_borrow_class_const(s);
		struct stream_cls *found = NULL;
		for (unsigned i = 0; i < r->n_scls; i++)
			if (r->scls[i].cls == sc)
				found = &r->scls[i];
		if (!found) {
			if (grow((void **)&r->scls, &r->cap_scls, r->n_scls + 1, sizeof(*r->scls)) < 0) {
				fail(r, -ENOMEM, "out of memory");
				return 0;
			}
			found = &r->scls[r->n_scls++];
			found->cls = sc;
			found->has_vpid =
				member_index(bt_stream_class_borrow_event_common_context_field_class_const(sc),
					     "vpid", &found->vpid_idx, &found->vpid_signed, false) == 0;
		}
		r->last_scls = found;
		r->last_stream = s;
		r->last_stream_env_vpid = -1; /* unknown */
		const bt_value *v = bt_trace_borrow_environment_entry_value_by_name_const(
			bt_stream_borrow_trace_const(s), "vpid");
		if (v && bt_value_get_type(v) == BT_VALUE_TYPE_SIGNED_INTEGER)
			r->last_stream_env_vpid = bt_value_integer_signed_get(v);
		else if (v && bt_value_get_type(v) == BT_VALUE_TYPE_UNSIGNED_INTEGER)
			r->last_stream_env_vpid = (int64_t)bt_value_integer_unsigned_get(v);
	}
	if (r->last_scls->has_vpid) {
		const bt_field *cc = bt_event_borrow_common_context_field_const(ev);
		return field_int(bt_field_structure_borrow_member_field_by_index_const(
					 cc, r->last_scls->vpid_idx),
				 r->last_scls->vpid_signed);
	}
	return r->last_stream_env_vpid;
}

static struct run *new_run(struct reader *r, struct proc *p)
{
	if (grow((void **)&r->runs, &r->cap_runs, r->n_runs + 1, sizeof(*r->runs)) < 0) {
		fail(r, -ENOMEM, "out of memory");
		return NULL;
	}
	struct run *run = &r->runs[r->n_runs];
	memset(run, 0, sizeof(*run));
	run->vpid = p->vpid;
	run->duration_ns = -1;
	run->n_tasks = -1;
	p->cur = (int)r->n_runs++;
	return run;
}

static struct proc *get_proc(struct reader *r, int64_t vpid)
{
	if (r->last_proc && r->last_proc->vpid == vpid)
		return r->last_proc;
	for (unsigned i = 0; i < r->n_procs; i++)
		if (r->procs[i].vpid == vpid)
			return r->last_proc = &r->procs[i];
	if (grow((void **)&r->procs, &r->cap_procs, r->n_procs + 1, sizeof(*r->procs)) < 0) {
		fail(r, -ENOMEM, "out of memory");
		return NULL;
	}
	struct proc *p = &r->procs[r->n_procs++];
	p->vpid = vpid;
	p->cur = -1;
	return r->last_proc = p;
}

static struct run *cur_run(struct reader *r, int64_t vpid)
{
	struct proc *p = get_proc(r, vpid);
	if (!p)
		return NULL;
	if (p->cur >= 0)
		return &r->runs[p->cur];
	return new_run(r, p); /* jobs without a run_begin (e.g. a session started late) */
}

static const bt_field *member(const bt_field *pl, const struct ev_cls *c, int i)
{
	return bt_field_structure_borrow_member_field_by_index_const(pl, c->idx[i]);
}

/* Payload values of one event: libbabeltrace2's fields, or the direct reader's. */
struct evsrc {
	const bt_field *pl;
	const struct rtf__ctf_value *v;
};

static inline int64_t src_int(const struct evsrc *s, const struct ev_cls *c, int i)
{
	return s->v ? s->v[c->idx[i]].i : field_int(member(s->pl, c, i), c->is_signed[i]);
}

static inline const char *src_str(const struct evsrc *s, const struct ev_cls *c, int i)
{
	return s->v ? s->v[c->idx[i]].s : bt_field_string_get_value(member(s->pl, c, i));
}

/* Length and element i of the unsigned-integer array member idx. */
static inline uint64_t src_len(const struct evsrc *s, uint64_t idx)
{
	if (s->v)
		return s->v[idx].n;
	return bt_field_array_get_length(
		bt_field_structure_borrow_member_field_by_index_const(s->pl, idx));
}

static inline uint64_t src_elem(const struct evsrc *s, uint64_t idx, uint64_t i)
{
	if (s->v) {
		const unsigned char *e = s->v[idx].arr + i * s->v[idx].elem;
		uint64_t v = 0;
		for (unsigned k = 0; k < s->v[idx].elem; k++)
			v |= (uint64_t)e[k] << (8 * k);
		return v;
	}
	return bt_field_integer_unsigned_get_value(bt_field_array_borrow_element_field_by_index_const(
		bt_field_structure_borrow_member_field_by_index_const(s->pl, idx), i));
}

static void apply_event(struct reader *r, const struct ev_cls *c, int64_t vpid,
			const struct evsrc *src);

static void on_event(struct reader *r, const bt_event *ev)
{
	struct ev_cls *c = classify(r, bt_event_borrow_class_const(ev));
	if (!c)
		return;
	r->info.events++;
	if (c->counted)
		r->info.counted++;
	if (!r->build || c->type == EV_OTHER)
		return;
	int64_t vpid = event_vpid(r, ev);
	if (r->err)
		return;
	struct evsrc src = { .pl = bt_event_borrow_payload_field_const(ev) };
	apply_event(r, c, vpid, &src);
}

/* An rtframe event of class c from process vpid into the runs (either reader's). */
static void apply_event(struct reader *r, const struct ev_cls *c, int64_t vpid,
			const struct evsrc *src)
{
	if (c->type == EV_JOB) {
		struct run *run = cur_run(r, vpid);
		if (!run)
			return;
		if (run->n == run->cap) {
			/* first: room for every job the trace can hold (untouched pages cost
			 * nothing); growing past it doubles */
			size_t cap = run->cap ? run->cap * 2 : r->est_records;
			struct rtf_record *n = realloc(run->rec, cap * sizeof(*n));
			if (!n) {
				fail(r, -ENOMEM, "out of memory");
				return;
			}
			advise_huge(n, cap * sizeof(*n));
			run->rec = n;
			run->cap = cap;
		}
		struct rtf_record *rec = &run->rec[run->n++];
		int64_t tid = src_int(src, c, F_TASK_ID);
		int64_t cpu = src_int(src, c, F_CPU);
		if (tid < 0 || tid > UINT32_MAX - 1 || cpu < INT32_MIN || cpu > INT32_MAX) {
			fail(r, RTF_E_TRACE, "rtframe:job event with task_id %" PRId64 ", cpu %" PRId64
			     " out of range", tid, cpu);
			return;
		}
		rec->task = (uint32_t)tid;
		rec->cpu = (int32_t)cpu;
		rec->job = src_int(src, c, F_JOB);
		rec->arrival_ns = src_int(src, c, F_L);
		rec->start_ns = src_int(src, c, F_S);
		rec->end_ns = src_int(src, c, F_F);
		rec->exec_ns = src_int(src, c, F_C);
		rec->deadline_ns = src_int(src, c, F_D);
		rec->wait_ns = -1;      /* not in the event: unknown, as in a CSV without */
		rec->preemptions = -1;  /* the wait_ns,preemptions columns */
		uint64_t no = c->has_origin ? src_len(src, c->origin_idx) : 0;
		/* the writer's [-1] for "no stamps" (never an empty sequence: trace_lttng.c) */
		if (no == 1 && src_elem(src, c->origin_idx, 0) == UINT64_MAX)
			no = 0;
		if (no > RTF_RECORD_ORIGINS) {
			fail(r, RTF_E_TRACE, "rtframe:job event with %" PRIu64 " origin stamps (at most "
			     "%d)", no, RTF_RECORD_ORIGINS);
			return;
		}
		for (unsigned i = 0; i < RTF_RECORD_ORIGINS; i++)
			rec->origin_ns[i] = i < no ? (int64_t)src_elem(src, c->origin_idx, i) : -1;
		if (no > run->n_origin)
			run->n_origin = (unsigned)no;
		/* the checks of a CSV row (rtf_record_check), with the event's position */
		const char *bad = rtf_record_check(rec, NULL);
		if (bad)
			fail(r, RTF_E_TRACE, "corrupted trace: event %" PRIu64 " (rtframe:job, task id "
			     "%u job %" PRId64 "): inconsistent record: %s", r->info.events, rec->task,
			     rec->job, bad);
	} else if (c->type == EV_TASK) {
		struct run *run = cur_run(r, vpid);
		if (!run)
			return;
		int64_t tid = src_int(src, c, F_TK_ID);
		const char *name = src_str(src, c, F_TK_NAME);
		if (tid < 0 || tid >= 1 << 20 || !name || !*name) {
			fail(r, RTF_E_TRACE, "rtframe:task event with task_id %" PRId64
			     " or an empty name", tid);
			return;
		}
		if ((uint32_t)tid >= run->n_names) {
			uint32_t n = (uint32_t)tid + 1;
			char **names = realloc(run->names, n * sizeof(*names));
			if (!names) {
				fail(r, -ENOMEM, "out of memory");
				return;
			}
			memset(names + run->n_names, 0, (n - run->n_names) * sizeof(*names));
			run->names = names;
			run->n_names = n;
		}
		if (run->names[tid]) {
			if (strcmp(run->names[tid], name) != 0)
				fail(r, RTF_E_TRACE, "task id %" PRId64 " is named both '%s' and '%s' in "
				     "one run of pid %" PRId64, tid, run->names[tid], name, vpid);
			return;
		}
		if (!(run->names[tid] = strdup(name)))
			fail(r, -ENOMEM, "out of memory");
	} else if (c->type == EV_RUN_BEGIN) {
		struct proc *p = get_proc(r, vpid);
		struct run *run = p ? new_run(r, p) : NULL;
		if (!run)
			return;
		run->has_begin = true;
		snprintf(run->set_name, sizeof(run->set_name), "%s",
			 src_str(src, c, F_RB_SET));
		snprintf(run->scheduler, sizeof(run->scheduler), "%s",
			 src_str(src, c, F_RB_SCHED));
		run->duration_ns = src_int(src, c, F_RB_DUR);
		run->n_tasks = src_int(src, c, F_RB_NT);
	} else if (c->type == EV_RUN_END) {
		struct run *run = cur_run(r, vpid);
		if (!run)
			return;
		if (run->n_ends++ > 0) /* reported by check_complete, unless worse is found */
			return;
		run->has_end = true;
		run->end_jobs = (uint64_t)src_int(src, c, F_RE_JOBS);
		if (!c->has_task_jobs)
			return;
		uint64_t n = src_len(src, c->task_jobs_idx);
		if (n == 0)
			return;
		if (n > (1u << 20)) {
			fail(r, RTF_E_TRACE, "rtframe:run_end event with %" PRIu64 " task counts", n);
			return;
		}
		run->end_task_jobs = malloc(n * sizeof(*run->end_task_jobs));
		if (!run->end_task_jobs) {
			fail(r, -ENOMEM, "out of memory");
			return;
		}
		for (uint64_t i = 0; i < n; i++)
			run->end_task_jobs[i] = src_elem(src, c->task_jobs_idx, i);
		run->n_end_task_jobs = (uint32_t)n;
	}
}

static bt_graph_simple_sink_component_consume_func_status consume(bt_message_iterator *it,
								  void *data)
{
	struct reader *r = data;
	bt_message_array_const msgs;
	uint64_t n = 0;
	switch (bt_message_iterator_next(it, &msgs, &n)) {
	case BT_MESSAGE_ITERATOR_NEXT_STATUS_OK:
		break;
	case BT_MESSAGE_ITERATOR_NEXT_STATUS_END:
		return BT_GRAPH_SIMPLE_SINK_COMPONENT_CONSUME_FUNC_STATUS_END;
	case BT_MESSAGE_ITERATOR_NEXT_STATUS_AGAIN:
		return BT_GRAPH_SIMPLE_SINK_COMPONENT_CONSUME_FUNC_STATUS_AGAIN;
	case BT_MESSAGE_ITERATOR_NEXT_STATUS_MEMORY_ERROR:
		return BT_GRAPH_SIMPLE_SINK_COMPONENT_CONSUME_FUNC_STATUS_MEMORY_ERROR;
	default:
		return BT_GRAPH_SIMPLE_SINK_COMPONENT_CONSUME_FUNC_STATUS_ERROR;
	}
	for (uint64_t i = 0; i < n; i++) {
		const bt_message *m = msgs[i];
		if (!r->err) {
			uint64_t cnt = 0;
			switch (bt_message_get_type(m)) {
			case BT_MESSAGE_TYPE_EVENT:
				on_event(r, bt_message_event_borrow_event_const(m));
				break;
			case BT_MESSAGE_TYPE_DISCARDED_EVENTS:
				if (bt_message_discarded_events_get_count(m, &cnt) !=
					    BT_PROPERTY_AVAILABILITY_AVAILABLE ||
				    cnt == 0)
					cnt = 1;
				r->info.discarded_events += cnt;
				break;
			case BT_MESSAGE_TYPE_DISCARDED_PACKETS:
				if (bt_message_discarded_packets_get_count(m, &cnt) !=
					    BT_PROPERTY_AVAILABILITY_AVAILABLE ||
				    cnt == 0)
					cnt = 1;
				r->info.discarded_packets += cnt;
				break;
			default:
				break;
			}
		}
		bt_message_put_ref(m);
	}
	return r->err ? BT_GRAPH_SIMPLE_SINK_COMPONENT_CONSUME_FUNC_STATUS_ERROR
		      : BT_GRAPH_SIMPLE_SINK_COMPONENT_CONSUME_FUNC_STATUS_OK;
}

/* ---- the direct reader's sink (ctf_direct.c) ----------------------------------- */

static int direct_member_index(const void *ctx, const char *name, uint64_t *idx,
			       bool *is_signed, int want)
{
	const struct rtf__ctf_class *cl = ctx;
	for (unsigned i = 0; i < cl->n_fields; i++) {
		const struct rtf__ctf_field *f = &cl->fields[i];
		if (strcmp(f->name, name) != 0)
			continue;
		if (want == 2 ? (f->kind != RTF__CTF_ARRAY && f->kind != RTF__CTF_SEQ) || f->is_signed
		    : want == 1 ? f->kind != RTF__CTF_STRING
				: f->kind != RTF__CTF_INT)
			return -1;
		*idx = i;
		if (is_signed)
			*is_signed = f->is_signed;
		return 0;
	}
	return -1;
}

static void *direct_class(void *data, const struct rtf__ctf_class *cl, int *err)
{
	struct reader *r = data;
	struct ev_cls *c = calloc(1, sizeof(*c));
	if (!c || grow((void **)&r->dcls, &r->cap_dcls, r->n_dcls + 1, sizeof(*r->dcls)) < 0) {
		free(c);
		*err = fail(r, -ENOMEM, "out of memory");
		return NULL;
	}
	r->dcls[r->n_dcls++] = c;
	if ((*err = setup_cls(r, c, cl->name, direct_member_index, cl)) < 0)
		return NULL;
	return c;
}

static int direct_event(void *data, void *cls, int64_t vpid, const struct rtf__ctf_value *v)
{
	struct reader *r = data;
	const struct ev_cls *c = cls;
	r->info.events++;
	if (c->counted)
		r->info.counted++;
	if (r->build && c->type != EV_OTHER) {
		struct evsrc src = { .v = v };
		apply_event(r, c, vpid, &src);
	}
	return r->err;
}

/* ---- the graph --------------------------------------------------------------- */

static int run_graph(struct reader *r, const struct pathlist *pl)
{
	char why[700];
	int rc = 0;
	const bt_plugin *ctf = NULL, *utils = NULL;
	bt_graph *g = NULL;
	bt_value *params = NULL;
	if (bt_plugin_find("ctf", BT_FALSE, BT_FALSE, BT_TRUE, BT_TRUE, BT_FALSE, &ctf) !=
		    BT_PLUGIN_FIND_STATUS_OK ||
	    bt_plugin_find("utils", BT_FALSE, BT_FALSE, BT_TRUE, BT_TRUE, BT_FALSE, &utils) !=
		    BT_PLUGIN_FIND_STATUS_OK) {
		bt_current_thread_clear_error();
		rc = fail(r, RTF_E_TRACE, "libbabeltrace2's ctf or utils plugin is not installed");
		goto out;
	}
	const bt_component_class_source *fs =
		bt_plugin_borrow_source_component_class_by_name_const(ctf, "fs");
	const bt_component_class_filter *mux =
		bt_plugin_borrow_filter_component_class_by_name_const(utils, "muxer");
	if (!fs || !mux) {
		rc = fail(r, RTF_E_TRACE, "libbabeltrace2 lacks src.ctf.fs or flt.utils.muxer");
		goto out;
	}
	g = bt_graph_create(0);
	const bt_component_filter *muxer = NULL;
	const bt_component_sink *sink = NULL;
	if (!g) {
		rc = fail(r, -ENOMEM, "out of memory");
		goto out;
	}
	if (bt_graph_add_filter_component(g, mux, "muxer", NULL, BT_LOGGING_LEVEL_NONE, &muxer) !=
		    BT_GRAPH_ADD_COMPONENT_STATUS_OK ||
	    bt_graph_add_simple_sink_component(g, "rtf-sink", NULL, consume, NULL, r, &sink) !=
		    BT_GRAPH_ADD_COMPONENT_STATUS_OK) {
		take_bt_error(why, sizeof(why));
		rc = fail(r, RTF_E_TRACE, "cannot build the babeltrace2 graph: %s", why);
		goto out;
	}
	/* one src.ctf.fs per trace: given several inputs, src.ctf.fs takes them for
	 * pieces of one trace and refuses traces with different UUIDs */
	uint64_t n_streams = 0;
	for (unsigned t = 0; t < pl->n; t++) {
		bt_value *inputs = NULL;
		params = bt_value_map_create();
		if (!params ||
		    bt_value_map_insert_empty_array_entry(params, "inputs", &inputs) !=
			    BT_VALUE_MAP_INSERT_ENTRY_STATUS_OK ||
		    bt_value_array_append_string_element(inputs, pl->p[t]) !=
			    BT_VALUE_ARRAY_APPEND_ELEMENT_STATUS_OK) {
			rc = fail(r, -ENOMEM, "out of memory");
			goto out;
		}
		char name[32];
		snprintf(name, sizeof(name), "src%u", t);
		const bt_component_source *src = NULL;
		if (bt_graph_add_source_component(g, fs, name, params, BT_LOGGING_LEVEL_NONE, &src) !=
		    BT_GRAPH_ADD_COMPONENT_STATUS_OK) {
			take_bt_error(why, sizeof(why));
			rc = fail(r, RTF_E_TRACE, "invalid or unreadable trace in %s: %s", pl->p[t], why);
			goto out;
		}
		bt_value_put_ref(params);
		params = NULL;
		uint64_t n_out = bt_component_source_get_output_port_count(src);
		for (uint64_t i = 0; i < n_out; i++, n_streams++) {
			const bt_port_output *op =
				bt_component_source_borrow_output_port_by_index_const(src, i);
			uint64_t n_in = bt_component_filter_get_input_port_count(muxer);
			const bt_port_input *ip =
				bt_component_filter_borrow_input_port_by_index_const(muxer, n_in - 1);
			if (bt_graph_connect_ports(g, op, ip, NULL) != BT_GRAPH_CONNECT_PORTS_STATUS_OK) {
				take_bt_error(why, sizeof(why));
				rc = fail(r, RTF_E_TRACE, "cannot connect the babeltrace2 graph: %s", why);
				goto out;
			}
		}
	}
	if (n_streams == 0) {
		rc = fail(r, RTF_E_TRACE, "invalid trace: no data streams in %u CTF trace(s)", pl->n);
		goto out;
	}
	if (bt_graph_connect_ports(g, bt_component_filter_borrow_output_port_by_name_const(muxer, "out"),
				   bt_component_sink_borrow_input_port_by_name_const(sink, "in"),
				   NULL) != BT_GRAPH_CONNECT_PORTS_STATUS_OK) {
		take_bt_error(why, sizeof(why));
		rc = fail(r, RTF_E_TRACE, "cannot connect the babeltrace2 graph: %s", why);
		goto out;
	}
	for (;;) {
		bt_graph_run_status st = bt_graph_run(g);
		if (st == BT_GRAPH_RUN_STATUS_OK)
			break;
		if (st == BT_GRAPH_RUN_STATUS_AGAIN) {
			nanosleep(&(struct timespec){ .tv_nsec = 1000000 }, NULL);
			continue;
		}
		if (r->err) { /* our sink stopped the graph; its message is the one to show */
			bt_current_thread_clear_error();
			rc = r->err;
			goto out;
		}
		take_bt_error(why, sizeof(why));
		rc = fail(r, st == BT_GRAPH_RUN_STATUS_MEMORY_ERROR ? -ENOMEM : RTF_E_TRACE,
			  "invalid or truncated trace: %s", why);
		goto out;
	}
	rc = r->err;
out:
	bt_value_put_ref(params);
	if (!r->exiting) { /* a child that exits next skips the graph's teardown */
		bt_graph_put_ref(g);
		bt_plugin_put_ref(ctf);
		bt_plugin_put_ref(utils);
	}
	return rc;
}

/* ---- records ----------------------------------------------------------------- */

static int cmp_task_job(const void *a, const void *b)
{
	const struct rtf_record *x = a, *y = b;
	if (x->task != y->task)
		return x->task < y->task ? -1 : 1;
	return (x->job > y->job) - (x->job < y->job);
}

/* The run's trace against its own run_begin / run_end counts: r->info.incomplete
 * and a line with the numbers when anything is missing. per_task[id] are the job
 * events read of task id (n ids). */
static void check_complete(struct reader *r, const struct run *one, const uint64_t *per_task,
			   uint32_t n)
{
	char *w = r->info.incomplete_why;
	size_t cap = sizeof(r->info.incomplete_why), used = 0;
#define WHY(...)                                                                         \
	do {                                                                             \
		if (used < cap - 1)                                                      \
			used += (size_t)snprintf(w + used, cap - used, "%s", used ? "; " : ""); \
		if (used < cap - 1)                                                      \
			used += (size_t)snprintf(w + used, cap - used, __VA_ARGS__);     \
	} while (0)
	w[0] = '\0';
	if (!one->has_begin)
		WHY("no rtframe:run_begin event (the start of the trace is missing)");
	uint32_t named = 0;
	for (uint32_t i = 0; i < one->n_names; i++)
		named += one->names[i] != NULL;
	if (one->n_tasks >= 0 && named < one->n_tasks)
		WHY("%u of the %" PRId64 " rtframe:task events", named, one->n_tasks);
	if (!one->has_end) {
		WHY("no rtframe:run_end event (the trace was cut or the run killed); %zu job "
		    "events read", one->n);
	} else if (one->end_jobs != one->n) {
		WHY("%zu of the %" PRIu64 " jobs run_end counts", one->n, one->end_jobs);
	}
	if (one->n_ends > 1)
		WHY("%u rtframe:run_end events in one run", one->n_ends);
	if (r->info.discarded_events || r->info.discarded_packets)
		WHY("%" PRIu64 " events and %" PRIu64 " packets discarded by the tracer",
		    r->info.discarded_events, r->info.discarded_packets);
	if (one->has_end && one->end_task_jobs) {
		unsigned shown = 0, bad = 0;
		for (uint32_t i = 0; i < one->n_end_task_jobs || i < n; i++) {
			uint64_t want = i < one->n_end_task_jobs ? one->end_task_jobs[i] : 0;
			uint64_t got = i < n ? per_task[i] : 0;
			if (want == got)
				continue;
			bad++;
			if (shown++ < 3)
				WHY("task '%s': %" PRIu64 " of %" PRIu64 " jobs",
				    i < one->n_names && one->names[i] ? one->names[i] : "?", got, want);
		}
		if (shown > 3)
			WHY("%u more tasks short", bad - 3);
	}
#undef WHY
	r->info.incomplete = w[0] != '\0';
}

/* run is one the pick asks for (every run when there is no pick) */
static bool picked(const struct rtf_trace_pick *pk, const struct run *run)
{
	if (!pk)
		return true;
	if (pk->pid >= 0 && run->vpid != pk->pid)
		return false;
	if (pk->name && pk->name[0] && (!run->has_begin || strcmp(run->set_name, pk->name) != 0))
		return false;
	return true;
}

static int build_recset(struct reader *r, struct rtf_recset *rs)
{
	struct run *one = NULL;
	unsigned with_jobs = 0, unknown_begins = 0, all_with_jobs = 0;
	const struct rtf_trace_pick *pk = r->pick;
	char list[600] = "", all[600] = "";
	for (unsigned i = 0; i < r->n_runs; i++) {
		struct run *run = &r->runs[i];
		unknown_begins += run->vpid < 0 && run->has_begin;
		if (run->n == 0)
			continue;
		char pid[32] = "?";
		if (run->vpid >= 0)
			snprintf(pid, sizeof(pid), "%" PRId64, run->vpid);
		all_with_jobs++;
		size_t used = strlen(all);
		if (used < sizeof(all) - 80)
			snprintf(all + used, sizeof(all) - used, "%spid %s '%s'",
				 all_with_jobs > 1 ? ", " : "", pid,
				 run->has_begin ? run->set_name : "(no run_begin)");
		if (!picked(pk, run))
			continue;
		with_jobs++;
		one = run;
		used = strlen(list);
		if (used < sizeof(list) - 80)
			snprintf(list + used, sizeof(list) - used, "%spid %s '%s'",
				 with_jobs > 1 ? ", " : "", pid,
				 run->has_begin ? run->set_name : "(no run_begin)");
	}
	/* without a process id, events of two runs (two rtframe processes recorded by
	 * one user session into shared per-uid buffers) cannot be told apart at all */
	if (unknown_begins > 1)
		return fail(r, RTF_E_TRACE, "trace holds %u runs whose events carry no process id, "
			    "so their jobs cannot be told apart; record with the vpid context "
			    "(lttng add-context -u -t vpid) or one process only (lttng track -u "
			    "--vpid PID)", unknown_begins);
	/* a pick that matches no run with jobs names what it asked and what is there */
	if (pk && with_jobs == 0 && all_with_jobs > 0) {
		char want[200] = "";
		if (pk->pid >= 0)
			snprintf(want, sizeof(want), " --pid %" PRId64, pk->pid);
		if (pk->name && pk->name[0])
			snprintf(want + strlen(want), sizeof(want) - strlen(want), " --run '%.100s'",
				 pk->name);
		return fail(r, RTF_E_TRACE, "no run with jobs matches%s; the trace holds %u run%s "
			    "with jobs (%s)%s", want, all_with_jobs, all_with_jobs == 1 ? "" : "s", all,
			    pk->pid >= 0 && strstr(all, "pid ?")
				    ? " (a run whose events carry no vpid context has no pid)"
				    : "");
	}
	for (unsigned i = 0; with_jobs == 0 && i < r->n_runs; i++)
		if (r->runs[i].has_end && r->runs[i].end_jobs > 0)
			return fail(r, RTF_E_TRACE, "incomplete trace: 0 of the %" PRIu64 " jobs "
				    "run_end counts (no rtframe:job event left: the trace was cut)",
				    r->runs[i].end_jobs);
	if (with_jobs == 0)
		return fail(r, RTF_E_TRACE, "no rtframe:job events in %u CTF trace(s) (was the "
			    "rtframe:* tracepoint enabled?)", r->info.n_traces);
	if (with_jobs > 1)
		return fail(r, RTF_E_TRACE, "trace holds %u runs with jobs%s (%s); records would be "
			    "ambiguous: pick one with --pid PID or --run NAME, read each run's own "
			    "trace directory, or record one process only (lttng track -u --vpid "
			    "PID)", with_jobs, pk ? " that match" : "", list);
	/* task id -> index in the record set: ids in increasing order; every job's
	 * task id must have been named by a task event (checked below, before any
	 * id is used as an index: a corrupted id must not size anything) */
	uint32_t max_id = one->n_names ? one->n_names - 1 : 0;
	int *map = calloc((size_t)max_id + 1, sizeof(*map));
	if (!map)
		return fail(r, -ENOMEM, "out of memory");
	struct rtf_recset tmp;
	rtf_recset_init(&tmp);
	int rc = 0;
	for (uint32_t id = 0; id <= max_id; id++) {
		map[id] = -1;
		if (id < one->n_names && one->names[id]) {
			map[id] = rtf_recset_task(&tmp, one->names[id]);
			if (map[id] < 0) {
				rc = fail(r, -ENOMEM, "out of memory");
				goto out;
			}
		}
	}
	/* The records stay in time order (the muxer's), in place: only task ids are
	 * mapped to record-set indices. Each task's jobs come from one thread, so they
	 * are normally in increasing job order already; when not (or when a job
	 * appears twice), the set is sorted by (task, job) and checked again. */
	int64_t *last = malloc((tmp.n_tasks ? tmp.n_tasks : 1) * sizeof(*last));
	if (!last) {
		rc = fail(r, -ENOMEM, "out of memory");
		goto out;
	}
	for (unsigned t = 0; t < tmp.n_tasks; t++)
		last[t] = INT64_MIN;
	uint64_t *per_task = calloc((size_t)max_id + 1, sizeof(*per_task)); /* by task id */
	if (!per_task) {
		free(last);
		rc = fail(r, -ENOMEM, "out of memory");
		goto out;
	}
	bool ordered = true;
	for (size_t i = 0; i < one->n; i++) {
		struct rtf_record *rec = &one->rec[i];
		if (rec->task > max_id || map[rec->task] < 0) {
			free(last);
			free(per_task);
			rc = fail(r, RTF_E_TRACE, "rtframe:job events of task id %u but no rtframe:task "
				  "event naming it (trace incomplete: its start is missing)", rec->task);
			goto out;
		}
		per_task[rec->task]++;
		rec->task = (uint32_t)map[rec->task];
		if (rec->job <= last[rec->task])
			ordered = false;
		last[rec->task] = rec->job;
	}
	free(last);
	check_complete(r, one, per_task, max_id + 1);
	free(per_task);
	if (!ordered)
		qsort(one->rec, one->n, sizeof(*one->rec), cmp_task_job);
	/* each task's jobs against its previous one (rtf_record_check); the records
	 * are now in job order per task (time order, or sorted) */
	size_t *prev = malloc((tmp.n_tasks ? tmp.n_tasks : 1) * sizeof(*prev));
	if (!prev) {
		rc = fail(r, -ENOMEM, "out of memory");
		goto out;
	}
	for (unsigned t = 0; t < tmp.n_tasks; t++)
		prev[t] = SIZE_MAX;
	for (size_t i = 0; i < one->n; i++) {
		const struct rtf_record *b = &one->rec[i];
		const struct rtf_record *a = prev[b->task] != SIZE_MAX ? &one->rec[prev[b->task]] : NULL;
		const char *bad;
		prev[b->task] = i;
		if (a && a->job != b->job && (bad = rtf_record_check(b, a))) {
			free(prev);
			rc = fail(r, RTF_E_TRACE, "corrupted trace: job %" PRId64 " of task '%s': "
				  "inconsistent record: %s", b->job, tmp.tasks[b->task], bad);
			goto out;
		}
	}
	free(prev);
	if (!ordered) {
		for (size_t i = 1; i < one->n; i++)
			if (one->rec[i - 1].task == one->rec[i].task &&
			    one->rec[i - 1].job == one->rec[i].job) {
				rc = fail(r, RTF_E_TRACE, "job %" PRId64 " of task '%s' appears twice "
					  "(the directory holds several traces of the same run?)",
					  one->rec[i].job, tmp.tasks[one->rec[i].task]);
				goto out;
			}
	}
	/* hand the array over */
	free(tmp.rec);
	tmp.rec = one->rec;
	tmp.n = one->n;
	tmp.cap = one->cap;
	one->rec = NULL;
	one->n = one->cap = 0;
	tmp.n_origin = one->n_origin;
	tmp.discarded = r->info.discarded_events + r->info.discarded_packets;
	r->info.job_events = tmp.n;
	r->info.duration_ns = one->duration_ns;
	snprintf(r->info.set_name, sizeof(r->info.set_name), "%s", one->set_name);
	snprintf(r->info.scheduler, sizeof(r->info.scheduler), "%s", one->scheduler);
	rtf_recset_free(rs);
	*rs = tmp;
	rtf_recset_init(&tmp);
out:
	rtf_recset_free(&tmp);
	free(map);
	return rc;
}

/* Bytes of the stream files of the traces found (to bound the decoding time). */
static unsigned long long trace_bytes(const struct pathlist *pl)
{
	unsigned long long total = 0;
	for (unsigned i = 0; i < pl->n; i++) {
		DIR *d = opendir(pl->p[i]);
		struct dirent *e;
		while (d && (e = readdir(d))) {
			char f[PATH_MAX];
			struct stat st;
			if (snprintf(f, sizeof(f), "%s/%s", pl->p[i], e->d_name) < (int)sizeof(f) &&
			    lstat(f, &st) == 0 && S_ISREG(st.st_mode))
				total += (unsigned long long)st.st_size;
		}
		if (d)
			closedir(d);
	}
	return total;
}

/* Read dir with libbabeltrace2 (direct = false; in the reader child) or with the
 * direct reader (direct = true, in this process; RTF__CTF_NOT_MINE when the trace
 * is not one it decodes, with nothing changed; RTF_E_TRACE with diag set and
 * *corrupted (when not NULL) true when its streams are corrupted, see
 * rtf_ctf_direct.h). */
static int read_dir_local(const char *dir, const char *count_event, struct rtf_recset *rs,
			  const struct rtf_trace_pick *pick, struct rtf_trace_info *info,
			  struct rtf_diag *diag, bool direct, bool *corrupted)
{
	struct reader r = { .dir = dir, .count_event = count_event, .build = rs != NULL,
			    .pick = pick, .diag = diag, .exiting = !direct };
	r.info.duration_ns = -1;
	struct pathlist pl = { 0 };
	struct stat st;
	int rc;
	if (stat(dir, &st) != 0) {
		rc = fail(&r, -errno, "%s", strerror(errno));
		goto out;
	}
	if (!S_ISDIR(st.st_mode)) {
		rc = fail(&r, RTF_E_TRACE, "not a directory");
		goto out;
	}
	if ((rc = find_traces(&r, dir, 0, &pl)) < 0)
		goto out;
	if (pl.n == 0) {
		rc = fail(&r, RTF_E_TRACE, "no CTF trace below it (no 'metadata' file found)");
		goto out;
	}
	qsort(pl.p, pl.n, sizeof(*pl.p), cmp_str);
	r.info.n_traces = pl.n;
	for (unsigned i = 0; i < pl.n; i++)
		if ((rc = check_metadata(&r, pl.p[i])) < 0)
			goto out;
	/* a job event takes more than 64 bytes of stream (header, contexts, 56 of
	 * payload), so this bounds the jobs of a run (capped: 2^24, then doubling) */
	r.est_records = (size_t)(trace_bytes(&pl) / 64) + 1024;
	if (r.est_records > ((size_t)1 << 24))
		r.est_records = (size_t)1 << 24;
	if (direct) {
		const struct rtf__ctf_sink sink = { &r, direct_class, direct_event };
		char why[400] = "";
		rc = rtf__ctf_direct_read((const char *const *)pl.p, pl.n, &sink, why, sizeof(why));
		if (rc == RTF__CTF_CORRUPT) {
			rc = fail(&r, RTF_E_TRACE, "invalid or corrupted trace: %s", why);
			if (corrupted)
				*corrupted = true;
		}
		if (rc != 0)
			goto out;
	} else if ((rc = run_graph(&r, &pl)) < 0) {
		goto out;
	}
	r.info.n_runs = r.n_runs;
	if (rs)
		rc = build_recset(&r, rs);
out:
	if (info && rc != RTF__CTF_NOT_MINE)
		*info = r.info;
	for (unsigned i = 0; i < pl.n; i++)
		free(pl.p[i]);
	free(pl.p);
	for (unsigned i = 0; i < r.n_runs; i++) {
		for (uint32_t k = 0; k < r.runs[i].n_names; k++)
			free(r.runs[i].names[k]);
		free(r.runs[i].names);
		free(r.runs[i].rec);
		free(r.runs[i].end_task_jobs);
	}
	free(r.runs);
	free(r.procs);
	for (unsigned i = 0; i < r.n_dcls; i++)
		free(r.dcls[i]);
	free(r.dcls);
	free(r.cls);
	free(r.scls);
	return rc;
}

/* ---- isolation: the decoding runs in a child process ------------------------------ */

/* libbabeltrace2 2.0 aborts on some corrupted packet headers (assertions) and
 * hangs on some truncated metadata: a corrupted trace must give an error, not kill
 * or freeze rtframe (which reads its own trace back at the end of a run, before
 * writing the summary). So the decoding runs in a forked child, bounded in time
 * (30 s + 1 s per 5 MiB of trace). The child writes a small header into a memory
 * file (status, diag, info, task names, the address and count of its records),
 * says it is ready through a pipe and waits; the parent copies the records
 * straight out of the child's memory (process_vm_readv: one copy) and releases
 * it. Where that is not permitted, the child writes the records into the memory
 * file instead. A child that dies or times out is reported as an unreadable trace.
 * Its stderr goes to another memory file, so libbabeltrace2's assertion text
 * becomes part of our one-line message instead of extra console lines. The child
 * takes SIGSEGV and SIGBUS by default (a sanitizer's handler would report the
 * library's faults as ours); a fault in rtframe's own code there still fails the
 * read, and the normal build's tests see it. */
#define WIRE_MAGIC 0x54465452u /* "RTFT" */

static bool put(FILE *f, const void *p, size_t n)
{
	return fwrite(p, 1, n, f) == n;
}

static bool get(FILE *f, void *p, size_t n)
{
	return fread(p, 1, n, f) == n;
}

static bool pwrite_all(int fd, const void *p, size_t n, off_t at)
{
	for (size_t done = 0; done < n;) {
		ssize_t k = pwrite(fd, (const char *)p + done, n - done, at + (off_t)done);
		if (k <= 0)
			return false;
		done += (size_t)k;
	}
	return true;
}

static bool pread_all(int fd, void *p, size_t n, off_t at)
{
	for (size_t done = 0; done < n;) {
		ssize_t k = pread(fd, (char *)p + done, n - done, at + (off_t)done);
		if (k <= 0)
			return false;
		done += (size_t)k;
	}
	return true;
}

static void child_main(int outfd, int ready, int release, const char *dir,
		       const char *count_event, const struct rtf_trace_pick *pick, bool build)
{
	FILE *f = fdopen(outfd, "w");
	if (!f)
		_exit(3);
	struct rtf_recset rs;
	struct rtf_trace_info info;
	struct rtf_diag diag = { .msg = "" };
	rtf_recset_init(&rs);
	int rc = read_dir_local(dir, count_event, build ? &rs : NULL, pick, &info, &diag, false,
				NULL);
	uint32_t magic = WIRE_MAGIC, n_tasks = rs.n_tasks;
	int32_t rc32 = rc;
	uint64_t n = rs.n, disc = rs.discarded, addr = (uint64_t)(uintptr_t)rs.rec;
	uint32_t n_origin = rs.n_origin;
	bool ok = put(f, &magic, sizeof(magic)) && put(f, &rc32, sizeof(rc32)) &&
		  put(f, &diag, sizeof(diag)) && put(f, &info, sizeof(info));
	if (ok && rc == 0 && build) {
		ok = put(f, &n_tasks, sizeof(n_tasks));
		for (uint32_t i = 0; ok && i < n_tasks; i++) {
			uint32_t len = (uint32_t)strlen(rs.tasks[i]);
			ok = put(f, &len, sizeof(len)) && put(f, rs.tasks[i], len);
		}
		ok = ok && put(f, &n, sizeof(n)) && put(f, &addr, sizeof(addr)) &&
		     put(f, &disc, sizeof(disc)) && put(f, &n_origin, sizeof(n_origin));
	}
	ok = ok && put(f, &magic, sizeof(magic)) && fflush(f) == 0;
	long hdr = ftell(f);
	char c = ok ? 'R' : 'E';
	if (write(ready, &c, 1) != 1)
		_exit(3);
	/* wait for the parent: EOF = done (it copied the records), 'W' = write them
	 * after the header (explicit offsets: the file offset is shared with it) */
	if (read(release, &c, 1) == 1 && c == 'W' && ok && rc == 0 && build) {
		ok = hdr > 0 && pwrite_all(fileno(f), rs.rec, rs.n * sizeof(*rs.rec), hdr);
	}
	_exit(ok ? 0 : 3);
}

/* The last line of fd mentioning an assertion or error (the cause of an abort). */
static void last_error_line(int fd, char *buf, size_t len)
{
	char tmp[8192];
	ssize_t n = pread(fd, tmp, sizeof(tmp) - 1, 0);
	if (n <= 0)
		return;
	tmp[n] = '\0';
	char *best = NULL, *save = NULL;
	for (char *l = strtok_r(tmp, "\n", &save); l; l = strtok_r(NULL, "\n", &save))
		if (strstr(l, "Assertion") || strstr(l, "rror"))
			best = l;
	if (!best)
		return;
	char *a = strstr(best, "Assertion");
	snprintf(buf, len, "%s", a ? a : best);
}

/* Copy n bytes at addr in process pid to dst (process_vm_readv, in pieces). */
static bool copy_from_child(pid_t pid, uint64_t addr, void *dst, size_t n)
{
	size_t done = 0;
	while (done < n) {
		struct iovec local = { (char *)dst + done, n - done };
		struct iovec remote = { (void *)(uintptr_t)(addr + done), n - done };
		ssize_t k = process_vm_readv(pid, &local, 1, &remote, 1, 0);
		if (k <= 0)
			return false;
		done += (size_t)k;
	}
	return true;
}

static int read_dir(const char *dir, const char *count_event, struct rtf_recset *rs,
		    const struct rtf_trace_pick *pick, struct rtf_trace_info *info,
		    struct rtf_diag *diag, int how)
{
	struct rtf_trace_info dummy;
	if (!info)
		info = &dummy;
	memset(info, 0, sizeof(*info));
	info->duration_ns = -1;
	/* finding the traces and checking their metadata is safe here, and gives the
	 * child its time limit */
	unsigned limit = 0;
	{
		struct rtf_diag d0 = { .msg = "" };
		struct reader r = { .dir = dir, .diag = &d0 };
		struct pathlist pl = { 0 };
		struct stat st;
		int rc = 0;
		if (stat(dir, &st) != 0)
			rc = fail(&r, -errno, "%s", strerror(errno));
		else if (!S_ISDIR(st.st_mode))
			rc = fail(&r, RTF_E_TRACE, "not a directory");
		else if ((rc = find_traces(&r, dir, 0, &pl)) == 0 && pl.n == 0)
			rc = fail(&r, RTF_E_TRACE, "no CTF trace below it (no 'metadata' file found)");
		for (unsigned i = 0; rc == 0 && i < pl.n; i++)
			rc = check_metadata(&r, pl.p[i]);
		if (rc == 0)
			limit = 30 + (unsigned)(trace_bytes(&pl) / (5u << 20));
		for (unsigned i = 0; i < pl.n; i++)
			free(pl.p[i]);
		free(pl.p);
		if (rc < 0) {
			rtf_diag_set(diag, rc, NULL, 0, "%s", d0.msg);
			return rc;
		}
	}
	/* a trace of our own is read directly, in this process; anything else, and
	 * anything the direct reader does not take in full (metadata it does not know,
	 * several runs, discarded events), goes to libbabeltrace2, whose verdict is the
	 * reference; streams of our own metadata whose framing is corrupted are refused
	 * here (libbabeltrace2 spins on some of them until the time limit below) */
	if (how != RTF__TRACE_BT2) {
		struct rtf_diag dd = { .msg = "" };
		struct rtf_recset drs;
		struct rtf_trace_info di;
		rtf_recset_init(&drs);
		bool corrupted = false;
		int drc = read_dir_local(dir, count_event, rs ? &drs : NULL, pick, &di, &dd, true,
					 &corrupted);
		if (drc == 0) {
			*info = di;
			if (rs) {
				rtf_recset_free(rs);
				*rs = drs;
			}
			return 0;
		}
		rtf_recset_free(&drs);
		if (corrupted) {
			rtf_diag_set(diag, drc, NULL, 0, "%s", dd.msg);
			return drc;
		}
		if (how == RTF__TRACE_DIRECT) {
			if (drc < 0)
				rtf_diag_set(diag, drc, NULL, 0, "%s", dd.msg);
			return drc;
		}
	}
	/* libbabeltrace2 is loaded here, on first use (bt2_lazy.h), in this process so
	 * the child below does not run the dynamic loader; a missing one is named */
	const char *bt_err = rtf__bt2_error();
	if (bt_err)
		return rtf_diag_set(diag, RTF_E_TRACE, dir, 0, "cannot read the trace with "
				    "libbabeltrace2: %s", bt_err);
	int outfd = memfd_create("rtf-trace-reader", MFD_CLOEXEC);
	if (outfd < 0) {
		FILE *t = tmpfile();
		outfd = t ? dup(fileno(t)) : -1;
		if (t)
			fclose(t);
	}
	int errfd = memfd_create("rtf-trace-reader-stderr", MFD_CLOEXEC);
	int ready[2] = { -1, -1 }, release[2] = { -1, -1 };
	int e = 0;
	if (outfd < 0 || pipe2(ready, O_CLOEXEC) < 0 || pipe2(release, O_CLOEXEC) < 0)
		e = errno;
	pid_t pid = -1;
	if (!e) {
		fflush(NULL);
		if ((pid = fork()) < 0)
			e = errno;
	}
	if (pid == 0) {
		if (errfd >= 0)
			dup2(errfd, STDERR_FILENO);
		close(ready[0]);
		close(release[1]);
		signal(SIGALRM, SIG_DFL);
		signal(SIGPIPE, SIG_IGN);
		/* libbabeltrace2's own faults on a corrupted trace end this child and are
		 * reported by the parent as an unreadable trace; a sanitizer runtime's
		 * fault handler (AddressSanitizer installs one) would turn them into a
		 * report of the library's bug instead, so the child has the default */
		signal(SIGSEGV, SIG_DFL);
		signal(SIGBUS, SIG_DFL);
		alarm(limit);
		child_main(dup(outfd), ready[1], release[0], dir, count_event, pick, rs != NULL);
	}
	if (ready[1] >= 0)
		close(ready[1]);
	if (release[0] >= 0)
		close(release[0]);
	if (e) {
		int fds[] = { outfd, errfd, ready[0], release[1] };
		for (size_t i = 0; i < 4; i++)
			if (fds[i] >= 0)
				close(fds[i]);
		return rtf_diag_set(diag, -e, dir, 0, "cannot start the trace reader: %s",
				    strerror(e));
	}

	/* wait until the child has its result (or died) */
	char c = 0;
	ssize_t got;
	while ((got = read(ready[0], &c, 1)) < 0 && errno == EINTR)
		;
	bool ok = got == 1 && c == 'R';
	uint32_t magic = 0;
	int32_t rc32 = 0;
	struct rtf_diag cd = { .msg = "" };
	struct rtf_recset tmp;
	rtf_recset_init(&tmp);
	FILE *f = NULL;
	if (ok) {
		int dfd = dup(outfd);
		f = dfd >= 0 && lseek(dfd, 0, SEEK_SET) == 0 ? fdopen(dfd, "r") : NULL;
		if (!f && dfd >= 0)
			close(dfd);
		ok = f && get(f, &magic, sizeof(magic)) && magic == WIRE_MAGIC &&
		     get(f, &rc32, sizeof(rc32)) && get(f, &cd, sizeof(cd)) &&
		     get(f, info, sizeof(*info));
		cd.msg[sizeof(cd.msg) - 1] = '\0';
	}
	bool copied = true;
	if (ok && rc32 == 0 && rs) {
		uint32_t n_tasks = 0;
		uint64_t n = 0, addr = 0;
		ok = get(f, &n_tasks, sizeof(n_tasks)) && n_tasks < (1u << 20);
		for (uint32_t i = 0; ok && i < n_tasks; i++) {
			uint32_t len = 0;
			char name[4096];
			ok = get(f, &len, sizeof(len)) && len < sizeof(name) && get(f, name, len);
			if (ok) {
				name[len] = '\0';
				ok = rtf_recset_task(&tmp, name) == (int)i;
			}
		}
		uint32_t n_origin = 0;
		ok = ok && get(f, &n, sizeof(n)) && get(f, &addr, sizeof(addr)) &&
		     get(f, &tmp.discarded, sizeof(tmp.discarded)) &&
		     get(f, &n_origin, sizeof(n_origin)) && n_origin <= RTF_RECORD_ORIGINS &&
		     get(f, &magic, sizeof(magic)) && magic == WIRE_MAGIC &&
		     rtf_recset_reserve(&tmp, n) == 0;
		tmp.n_origin = n_origin;
		if (ok) {
			advise_huge(tmp.rec, n * sizeof(*tmp.rec));
			copied = copy_from_child(pid, addr, tmp.rec, n * sizeof(*tmp.rec));
			if (!copied) { /* not permitted here: have the child write them */
				long pos = ftell(f);
				ok = write(release[1], "W", 1) == 1;
				close(release[1]);
				release[1] = -1;
				int st = 0;
				while (waitpid(pid, &st, 0) < 0 && errno == EINTR)
					;
				pid = -1;
				ok = ok && pos > 0 && WIFEXITED(st) && WEXITSTATUS(st) == 0 &&
				     pread_all(outfd, tmp.rec, n * sizeof(*tmp.rec), pos);
			}
			if (ok)
				tmp.n = n;
		}
	} else if (ok) {
		ok = get(f, &magic, sizeof(magic)) && magic == WIRE_MAGIC;
	}
	if (f)
		fclose(f);
	if (release[1] >= 0)
		close(release[1]); /* releases the child */
	close(ready[0]);
	close(outfd);
	int st = 0;
	pid_t w = pid;
	if (pid > 0)
		while ((w = waitpid(pid, &st, 0)) < 0 && errno == EINTR)
			;
	if (ok && pid > 0)
		ok = w == pid && WIFEXITED(st) && WEXITSTATUS(st) == 0;
	char why[300] = "";
	if (!ok && errfd >= 0)
		last_error_line(errfd, why, sizeof(why));
	if (errfd >= 0)
		close(errfd);
	if (!ok) {
		rtf_recset_free(&tmp);
		if (pid > 0 && w == pid && WIFSIGNALED(st) && WTERMSIG(st) == SIGALRM)
			return rtf_diag_set(diag, RTF_E_TRACE, dir, 0,
					    "invalid or corrupted trace: libbabeltrace2 did not finish "
					    "decoding it within %u s", limit);
		if (pid > 0 && w == pid && WIFSIGNALED(st))
			return rtf_diag_set(diag, RTF_E_TRACE, dir, 0,
					    "invalid or corrupted trace: libbabeltrace2 crashed decoding "
					    "it (%s)%s%s", strsignal(WTERMSIG(st)), why[0] ? ": " : "", why);
		return rtf_diag_set(diag, RTF_E_TRACE, dir, 0,
				    "the trace reader process failed (exit status %d)",
				    pid > 0 && w == pid && WIFEXITED(st) ? WEXITSTATUS(st) : -1);
	}
	if (rc32 < 0) {
		rtf_recset_free(&tmp);
		rtf_diag_set(diag, rc32, NULL, 0, "%s", cd.msg);
		return rc32;
	}
	if (rs) {
		rtf_recset_free(rs);
		*rs = tmp;
	}
	return 0;
}

static int read_how(const char *dir, int how, struct rtf_recset *rs,
		    struct rtf_trace_info *info, bool allow_incomplete,
		    const struct rtf_trace_pick *pick, struct rtf_diag *diag)
{
	struct rtf_recset tmp;
	struct rtf_trace_info local;
	if (!info)
		info = &local;
	rtf_recset_init(&tmp);
	if (pick && pick->pid < 0 && !(pick->name && pick->name[0]))
		pick = NULL; /* picks nothing: the only run */
	int rc = read_dir(dir, NULL, &tmp, pick, info, diag, how);
	if (rc == 0 && info->incomplete && !allow_incomplete)
		rc = rtf_diag_set(diag, RTF_E_TRACE, dir, 0, "incomplete trace: %s (read it anyway "
				  "with --allow-incomplete)", info->incomplete_why);
	if (rc != 0) {
		rtf_recset_free(&tmp);
		return rc;
	}
	tmp.incomplete = info->incomplete;
	rtf_recset_free(rs);
	*rs = tmp;
	return 0;
}

int rtf_trace_read_pick(const char *dir, struct rtf_recset *rs, struct rtf_trace_info *info,
			bool allow_incomplete, const struct rtf_trace_pick *pick,
			struct rtf_diag *diag)
{
	return read_how(dir, RTF__TRACE_AUTO, rs, info, allow_incomplete, pick, diag);
}

int rtf_trace_read_opt(const char *dir, struct rtf_recset *rs, struct rtf_trace_info *info,
		       bool allow_incomplete, struct rtf_diag *diag)
{
	return read_how(dir, RTF__TRACE_AUTO, rs, info, allow_incomplete, NULL, diag);
}

int rtf__trace_read_how(const char *dir, int how, struct rtf_recset *rs,
			struct rtf_trace_info *info, const struct rtf_trace_pick *pick,
			struct rtf_diag *diag)
{
	return read_how(dir, how, rs, info, true, pick, diag);
}

int rtf_trace_read_ex(const char *dir, struct rtf_recset *rs, struct rtf_trace_info *info,
		      struct rtf_diag *diag)
{
	return rtf_trace_read_opt(dir, rs, info, false, diag);
}

int rtf_trace_read(const char *dir, struct rtf_recset *rs, struct rtf_diag *diag)
{
	return rtf_trace_read_ex(dir, rs, NULL, diag);
}

int rtf_trace_count(const char *dir, const char *event_name, struct rtf_trace_info *info,
		    struct rtf_diag *diag)
{
	return read_dir(dir, event_name, NULL, NULL, info, diag, RTF__TRACE_AUTO);
}
