/* rtf_record.h - instance records: the one format run, simulate and traces share.
 *
 * One record per job instance, with the paper's five time constraints (Section 3):
 * arrival l, start s, end f, execution c, deadline d. CSV form (DESIGN.md):
 *
 *     task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns,cpu
 *
 * times in ns since the run's start (t0). A job misses when end_ns > deadline_ns.
 * Runs append two columns (RTF_CSV_SCHED_COLS), measured by the job's own thread from
 * /proc/thread-self/schedstat and its context-switch counters, from the end of the
 * previous job (or the thread's start) to the end of this one:
 *
 *     wait_ns       time the thread was runnable but waited for a CPU (run_delay)
 *     preemptions   involuntary context switches
 *
 * -1 where unknown. A run of a set with chains appends one more column
 * (RTF_CSV_ORIGIN_COL), the origin stamps the job consumed:
 *
 *     origin_ns     per chain of the set, in file order and joined by ';': the start
 *                   s of the chain's first-task job whose data reached this job's
 *                   input in that chain (passed link by link at job start and end,
 *                   framework/runtime/run_thread.c); -1 when the task has no input in
 *                   the chain (it is only its first task, or not in it) or no sample
 *                   had reached it yet
 *
 * Readers find columns by the header: the first eight never
 * change, further columns may follow (unknown ones are ignored).
 * tcc owns this format; it never links the runtime.
 */
#ifndef RTF_RECORD_H
#define RTF_RECORD_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "rtf_error.h"

#define RTF_CSV_HEADER "task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns,cpu"
#define RTF_CSV_SCHED_COLS "wait_ns,preemptions"
#define RTF_CSV_ORIGIN_COL "origin_ns"
/* Chains whose origin stamps a record carries (the first ones of the set; further
 * chains are computed by the register-semantics rule alone, tcc/rtf_chains.h). */
#define RTF_RECORD_ORIGINS 4

struct rtf_record {
	uint32_t task;          /* index into rtf_recset.tasks */
	int32_t cpu;            /* CPU where the job ended; -1 unknown */
	int64_t job;            /* job index k, 0-based, per task */
	int64_t arrival_ns;     /* l */
	int64_t start_ns;       /* s */
	int64_t end_ns;         /* f */
	int64_t exec_ns;        /* c (thread CPU time) */
	int64_t deadline_ns;    /* d (absolute) */
	int64_t wait_ns;        /* run-queue wait since the previous job's end; -1 unknown */
	int64_t preemptions;    /* involuntary switches since then; -1 unknown */
	int64_t origin_ns[RTF_RECORD_ORIGINS]; /* origin stamp consumed per chain (above);
						* read only below rtf_recset.n_origin */
};

/* The eight fixed fields of a record (the CSV's eight fixed columns), laid out as
 * the head of struct rtf_record (checked below): what a compact record unpacks to. */
struct rtf_jobhead {
	uint32_t task;
	int32_t cpu;
	int64_t job, arrival_ns, start_ns, end_ns, exec_ns, deadline_ns;
};

_Static_assert(offsetof(struct rtf_record, deadline_ns) == offsetof(struct rtf_jobhead, deadline_ns) &&
		       offsetof(struct rtf_record, job) == offsetof(struct rtf_jobhead, job) &&
		       offsetof(struct rtf_record, arrival_ns) == offsetof(struct rtf_jobhead, arrival_ns) &&
		       offsetof(struct rtf_record, start_ns) == offsetof(struct rtf_jobhead, start_ns) &&
		       offsetof(struct rtf_record, end_ns) == offsetof(struct rtf_jobhead, end_ns) &&
		       offsetof(struct rtf_record, exec_ns) == offsetof(struct rtf_jobhead, exec_ns) &&
		       offsetof(struct rtf_record, cpu) == offsetof(struct rtf_jobhead, cpu) &&
		       sizeof(struct rtf_jobhead) == offsetof(struct rtf_record, wait_ns),
	       "struct rtf_jobhead is the head of struct rtf_record");

/* A strictly periodic task of a compact set: job k arrives at l = off + k T and its
 * absolute deadline is d = l + D. */
struct rtf_jobrec_task {
	int64_t off_ns, period_ns, rel_deadline_ns;
};

/* A compact record, 20 bytes instead of 104: what the simulator keeps when asked
 * (rtf_sim_opts.compact) for jobs of strictly periodic tasks, which it measures
 * neither wait_ns/preemptions nor origin stamps for. Arrival and deadline come from
 * the task (rtf_recset.jtask), the times as offsets: s = l + lat_ns, f = s + run_ns.
 * Only values that fit are packed (rtf_jobrec_pack); a simulator that meets one that
 * does not keeps full records instead. */
struct rtf_jobrec {
	uint32_t job;           /* k */
	uint32_t lat_ns;        /* s - l */
	uint32_t run_ns;        /* f - s */
	uint32_t exec_ns;       /* c */
	uint16_t task;          /* index into rtf_recset.tasks and .jtask */
	int16_t cpu;            /* -1 unknown */
};

/* Pack job k of task (arrival l, start s, end f, execution c, cpu): false when a
 * value does not fit (k or a time offset of 2^32 or more, a negative one, a task
 * index of 2^16 or more). */
static inline bool rtf_jobrec_pack(struct rtf_jobrec *o, uint32_t task, int32_t cpu,
				   int64_t k, int64_t l, int64_t s, int64_t f, int64_t c)
{
	const uint64_t lim = UINT32_MAX;
	if ((uint64_t)k > lim || (uint64_t)(s - l) > lim || s < l || (uint64_t)(f - s) > lim ||
	    f < s || (uint64_t)c > lim || c < 0 || task > UINT16_MAX || cpu < INT16_MIN ||
	    cpu > INT16_MAX)
		return false;
	*o = (struct rtf_jobrec){ .job = (uint32_t)k, .lat_ns = (uint32_t)(s - l),
				  .run_ns = (uint32_t)(f - s), .exec_ns = (uint32_t)c,
				  .task = (uint16_t)task, .cpu = (int16_t)cpu };
	return true;
}

static inline void rtf_jobrec_unpack(const struct rtf_jobrec *r, const struct rtf_jobrec_task *jt,
				     struct rtf_jobhead *h)
{
	const struct rtf_jobrec_task *t = &jt[r->task];
	const int64_t l = t->off_ns + (int64_t)r->job * t->period_ns;
	*h = (struct rtf_jobhead){ .task = r->task, .cpu = r->cpu, .job = r->job,
				   .arrival_ns = l, .start_ns = l + r->lat_ns,
				   .end_ns = l + r->lat_ns + r->run_ns, .exec_ns = r->exec_ns,
				   .deadline_ns = l + t->rel_deadline_ns };
}

static inline int rtf_record_missed(const struct rtf_record *r)
{
	return r->end_ns > r->deadline_ns;
}

/* Highest CPU number a record may name (Linux's largest NR_CPUS is 8192). */
#define RTF_RECORD_MAX_CPU 8191
/* Slack allowed between exec_ns (thread CPU clock) and end_ns - start_ns
 * (CLOCK_MONOTONIC): the two clocks are read at different instants. */
#define RTF_RECORD_EXEC_SLACK_NS 1000000

/* The consistency checks every record passes, whatever its source (a CSV row, a
 * trace event): NULL when r is consistent, else a short phrase saying what is not.
 * prev is the same task's previous record in job order, or NULL for its first: job
 * numbers and arrivals (offset + k T) strictly increase. */
const char *rtf_record_check(const struct rtf_record *r, const struct rtf_record *prev);

/* A set of records with its task-name table. Records appear in the order added. */
struct rtf_recset {
	char **tasks;
	unsigned n_tasks;
	struct rtf_record *rec;
	size_t n, cap;
	uint64_t discarded;     /* events a trace reader reported lost; 0 otherwise */
	bool incomplete;        /* read from an incomplete trace (RTF_LOAD_INCOMPLETE) */
	bool sched_cols;        /* records carry wait_ns/preemptions: the CSV has them */
	unsigned n_origin;      /* records carry origin_ns[0..n_origin) (the first chains
				 * of the set, measured by a run); 0: none, the CSV has no
				 * origin_ns column */
	struct rtf_jobrec *jrec; /* non-NULL: the n records are here, compact, and rec is
				  * unused (only the simulator makes such a set, when asked:
				  * rtf_sim_opts.compact). Read by rtf_recset_write_csv and
				  * rtf_recset_stats_all; everything else needs rec */
	struct rtf_jobrec_task *jtask; /* with jrec: per task, its arrivals and deadlines */
};

/* Record i's eight fixed fields, whether rs holds full records or compact ones. */
static inline void rtf_recset_head(const struct rtf_recset *rs, size_t i, struct rtf_jobhead *h)
{
	if (rs->jrec)
		rtf_jobrec_unpack(&rs->jrec[i], rs->jtask, h);
	else
		memcpy(h, &rs->rec[i], sizeof(*h)); /* its first fields, the same layout */
}

void rtf_recset_init(struct rtf_recset *rs);
void rtf_recset_free(struct rtf_recset *rs);
/* Index of task name, added when new; <0 on allocation failure. */
int rtf_recset_task(struct rtf_recset *rs, const char *name);
int rtf_recset_add(struct rtf_recset *rs, const struct rtf_record *r);
/* Reserve room for n more records (so adding cannot fail later). */
int rtf_recset_reserve(struct rtf_recset *rs, size_t n);
/* Stable sort by (task name, job). */
void rtf_recset_sort(struct rtf_recset *rs);

/* CSV. write_header prints RTF_CSV_HEADER and a newline. */
void rtf_record_csv_header(FILE *out);
void rtf_record_csv_write(FILE *out, const char *task, const struct rtf_record *r);
/* Write all records of rs, header first (with RTF_CSV_SCHED_COLS when rs->sched_cols).
 * Returns 0 or -errno (incl. short writes). */
int rtf_recset_write_csv(const struct rtf_recset *rs, FILE *out);
/* Read an instance CSV. Bad input: diag "FILE:LINE: ..." and RTF_E_CSV. Checks the
 * header (RTF_CSV_HEADER, optionally followed by more columns), field count, integer
 * syntax, per-task job order (strictly
 * increasing), s >= l, f >= s, and rejects an empty file. */
int rtf_recset_read_csv(const char *path, struct rtf_recset *rs, struct rtf_diag *diag);

/* Load any analysis input: an instance CSV, a run directory (its instances.csv),
 * or a trace directory (LTTng CTF, when built with babeltrace2). */
int rtf_recset_load(const char *path, struct rtf_recset *rs, struct rtf_diag *diag);
/* Same; flags RTF_LOAD_INCOMPLETE: accept an incomplete trace (rs->incomplete). */
#define RTF_LOAD_INCOMPLETE 1u
int rtf_recset_load_ex(const char *path, unsigned flags, struct rtf_recset *rs,
		       struct rtf_diag *diag);

/* Per-task statistics over the records of one task (in job order). */
struct rtf_dist {
	int64_t min, p50, p90, p99, max;
	double mean;
};

struct rtf_task_stats {
	const char *task;
	size_t jobs, misses;
	int64_t rel_deadline_ns;        /* d - l of the first job */
	struct rtf_dist exec;           /* c */
	struct rtf_dist response;       /* f - l */
	struct rtf_dist latency;        /* s - l (release latency) */
	int hrts;                       /* Definition 1: every job ends by its deadline */
	int srts;                       /* Definition 2: mean c below the relative deadline */
};

/* Nearest-rank percentile of v[0..n) (v is sorted in place). */
struct rtf_dist rtf_dist_of(int64_t *v, size_t n);
/* Stats of task index ti. Returns 0, -ENOENT when the task has no records. */
int rtf_task_stats(const struct rtf_recset *rs, unsigned ti, struct rtf_task_stats *st);
/* The same for every task at once (one pass): st[0..n_tasks) and has[i] = 1 when
 * task i has records (st[i] as rtf_task_stats gives it), 0 when not. 0 or -ENOMEM. */
int rtf_recset_stats_all(const struct rtf_recset *rs, struct rtf_task_stats *st, int *has);
/* Sort int64 values ascending (radix sort for large n; stats_all.c). */
void rtf__sort_i64(int64_t *v, size_t n);

#endif
