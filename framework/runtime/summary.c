/* summary.c - summary.json and the console summary of a run or a simulation
 * (see rtf_summary.h for the JSON schema and the meaning of every counter).
 *
 * Guarantees: the JSON is one valid object (numbers as plain JSON numbers, ns as
 * integers, strings escaped); every task of the set appears, in the set's order, even
 * one without any record; nothing is hidden: late jobs, skipped releases and
 * dropped-at-end releases are all counted, and each of them is a miss; a runaway
 * job (one that never ended) is a job and a miss. OVERLOADED (and "overloaded") means
 * more declared or measured utilization than CPUs (in total, or of one task above
 * 1), or an analysis that says
 * unschedulable, never merely that a job missed.
 * HRTS is the paper's Definition 1 (every job ends by its deadline, no release
 * skipped), SRTS its Definition 2 (mean execution time below the relative deadline).
 */
#include "rtf_summary.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_analysis.h"
#include "rtf_json.h"
#include "rtf_task.h"
#include "rtf_time.h"

/* Per-task numbers both outputs need. */
struct task_sum {
	struct rtf_task_stats st;
	bool has;           /* st is valid (the task has records) */
	bool counted;       /* no records, but st.jobs and late from meta's counts */
	size_t jobs;        /* recorded jobs plus a runaway one */
	bool runaway;       /* its last job never ended: counted as a job and a miss */
	uint64_t late;      /* ran and ended after the deadline */
	uint64_t skipped;   /* releases that never ran */
	uint64_t dropped;   /* of which: pending at the end of the run */
	uint64_t misses;    /* late + skipped */
	double util;        /* declared (wcet) or, without wcet, measured */
	double mutil;       /* measured: mean exec / period (0 without jobs) */
};

static int rec_index(const struct rtf_recset *rs, const char *name)
{
	for (unsigned i = 0; rs && i < rs->n_tasks; i++)
		if (strcmp(rs->tasks[i], name) == 0)
			return (int)i;
	return -1;
}

static int task_sums(const struct rtf_summary_meta *meta, const struct rtf_taskset *set,
		     const struct rtf_recset *rs, struct task_sum *ts)
{
	/* every task's statistics in one pass over the records */
	unsigned nr = rs ? rs->n_tasks : 0;
	struct rtf_task_stats *all = calloc(nr ? nr : 1, sizeof(*all));
	int *has = calloc(nr ? nr : 1, sizeof(*has));
	if (!all || !has || (nr && rtf_recset_stats_all(rs, all, has) < 0)) {
		free(all);
		free(has);
		return -ENOMEM;
	}
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		struct task_sum *s = &ts[i];
		memset(s, 0, sizeof(*s));
		int ri = rec_index(rs, t->name);
		if (ri >= 0 && has[ri]) {
			s->st = all[ri];
			s->has = true;
		}
		s->late = s->has ? s->st.misses : 0;
		if (!s->has && meta->jobs_counted) {
			s->counted = true;
			s->st.jobs = (size_t)meta->jobs_counted[i];
			s->late = meta->late_counted ? meta->late_counted[i] : 0;
		}
		s->skipped = meta->skipped ? meta->skipped[i] : 0;
		s->dropped = meta->dropped ? meta->dropped[i] : 0;
		s->runaway = meta->runaway && meta->runaway[i];
		s->jobs = (s->has || s->counted ? s->st.jobs : 0) + (s->runaway ? 1 : 0);
		s->misses = s->late + s->skipped + (s->runaway ? 1 : 0);
		if (s->has && t->period_ns > 0)
			s->mutil = s->st.exec.mean / (double)t->period_ns;
		s->util = t->wcet_ns > 0 ? rtf_task_util(t) : s->mutil;
	}
	free(all);
	free(has);
	return 0;
}

/* The set's totals both outputs print. */
struct totals {
	uint64_t jobs, misses, skipped;
	double util, mutil;
	unsigned no_wcet;   /* tasks whose share of util is their measured one */
};

static struct totals totals_of(const struct rtf_taskset *set, const struct task_sum *ts)
{
	struct totals t = { 0 };
	for (unsigned i = 0; i < set->n_tasks; i++) {
		t.jobs += ts[i].jobs;
		t.misses += ts[i].misses;
		t.skipped += ts[i].skipped;
		t.util += ts[i].util;
		t.mutil += ts[i].mutil;
		t.no_wcet += set->tasks[i].wcet_ns <= 0;
	}
	return t;
}

/* HRTS (Definition 1) of a task: 1 yes, 0 no, -1 without any release (null, "-"). */
static int hrts_of(const struct task_sum *s)
{
	if (!s->has && !(s->counted && s->st.jobs) && s->skipped == 0 && !s->runaway)
		return -1;
	return s->misses == 0;
}

/* SRTS (Definition 2) of task t: 1 yes, 0 no, -1 without jobs (null, "-"). */
static int srts_of(const struct task_sum *s, const struct rtf_task *t)
{
	if (!s->has)
		return -1;
	return s->st.exec.mean < (double)t->deadline_ns;
}

/* CPUs the set uses: every pinned CPU, plus the set's cpus when a task is unpinned. */
static unsigned cpus_used(const struct rtf_taskset *set)
{
	bool unpinned = false;
	unsigned n = 0;
	int seen[256];
	for (unsigned i = 0; i < set->n_tasks; i++) {
		int c = set->tasks[i].as.cpu >= 0 ? set->tasks[i].as.cpu : set->tasks[i].cpu;
		if (c < 0) {
			unpinned = true;
			continue;
		}
		bool dup = false;
		for (unsigned j = 0; j < n; j++)
			dup |= seen[j] == c;
		if (!dup && n < 256)
			seen[n++] = c;
	}
	for (unsigned k = 0; unpinned && k < set->n_cpus; k++) {
		bool dup = false;
		for (unsigned j = 0; j < n; j++)
			dup |= seen[j] == set->cpus[k];
		if (!dup && n < 256)
			seen[n++] = set->cpus[k];
	}
	if (n == 0)
		n = set->n_cpus ? set->n_cpus : 1;
	return n;
}

bool rtf_summary_unschedulable(const struct rtf_taskset *assigned,
			       const struct rtf_sched_ops *ops)
{
	if (!assigned || !ops)
		return false;
	struct rtf_check_report rep;
	memset(&rep, 0, sizeof(rep));
	bool no = rtf_analysis_run(assigned, ops, &rep) == 0 &&
		  rep.schedulable == RTF_SCHEDULABLE_NO;
	rtf_check_report_free(&rep);
	return no;
}

/* OVERLOADED: more work than CPUs, declared or measured, or an analysis that says
 * unschedulable; a miss alone (a late job under a schedulable load) is not it */
static bool is_overloaded(const struct rtf_summary_meta *meta, const struct task_sum *ts,
			  unsigned n_tasks, double util, double mutil, unsigned ncpu)
{
	/* a task runs on one CPU at a time: more than 1 of its own is an overload, too */
	for (unsigned i = 0; i < n_tasks; i++)
		if (ts[i].util > 1.0 || ts[i].mutil > 1.0)
			return true;
	return util > (double)ncpu || mutil > (double)ncpu || meta->unschedulable;
}

void rtf_summary_dist_json(FILE *out, const char *key, const struct rtf_dist *d, bool has)
{
	fprintf(out, ",\"%s\":", key);
	if (!has) {
		fputs("null", out);
		return;
	}
	fprintf(out,
		"{\"min\":%" PRId64 ",\"p50\":%" PRId64 ",\"p90\":%" PRId64 ",\"p99\":%" PRId64
		",\"max\":%" PRId64 ",\"mean\":%.17g}",
		d->min, d->p50, d->p90, d->p99, d->max, isfinite(d->mean) ? d->mean : 0.0);
}

static const char *status_of(const struct rtf_summary_meta *m)
{
	return m->recovered ? "killed" : m->failed ? "failed" : m->interrupted ? "interrupted" : "complete";
}

int rtf_summary_write_json(FILE *out, const struct rtf_summary_meta *meta,
			   const struct rtf_taskset *set, const struct rtf_recset *rs)
{
	struct task_sum *ts = calloc(set->n_tasks ? set->n_tasks : 1, sizeof(*ts));
	if (!ts)
		return -ENOMEM;
	int rc = task_sums(meta, set, rs, ts);
	if (rc < 0) {
		free(ts);
		return rc;
	}
	struct totals tot = totals_of(set, ts);
	uint64_t jobs = tot.jobs, misses = tot.misses, skipped = tot.skipped;
	double util = tot.util, mutil = tot.mutil;
	unsigned ncpu = cpus_used(set);
	bool overloaded = is_overloaded(meta, ts, set->n_tasks, util, mutil, ncpu);

	fprintf(out, "{\"file_version\":%d,\"mode\":", RTF_SUMMARY_FILE_VERSION);
	rtf_json_str(out, meta->mode ? meta->mode : "run");
	fputs(",\"name\":", out);
	rtf_json_str(out, set->name);
	fputs(",\"scheduler\":", out);
	rtf_json_str(out, meta->scheduler ? meta->scheduler : set->scheduler);
	fprintf(out, ",\"status\":\"%s\"", status_of(meta));
	if (meta->failed) {
		fputs(",\"error\":", out);
		rtf_json_str(out, meta->error ? meta->error : "");
	}
	if (meta->recovered) {
		fputs(",\"recovered\":true,\"recovered_reason\":", out);
		rtf_json_str(out, meta->recovered);
	}
	fprintf(out,
		",\"real_time\":%s,\"overloaded\":%s,\"utilization\":%.17g,"
		"\"utilization_measured\":%.17g,\"n_cpus\":%u"
		",\"duration_ns\":%" PRId64 ",\"elapsed_ns\":%" PRId64 ",\"jobs\":%" PRIu64
		",\"misses\":%" PRIu64 ",\"skipped\":%" PRIu64,
		meta->real_time ? "true" : "false", overloaded ? "true" : "false", util, mutil, ncpu,
		meta->duration_ns, meta->elapsed_ns, jobs, misses, skipped);
	fputs(",\"warning\":", out);
	rtf_json_str_or_null(out, meta->warning);
	fprintf(out, ",\"trace\":{\"traced\":%s,\"complete\":%s,\"discarded\":%" PRIu64 "}",
		meta->traced ? "true" : "false",
		meta->traced && meta->trace_complete ? "true" : "false", meta->trace_discarded);
	if (meta->extra_json)
		fputs(meta->extra_json, out);
	if ((rc = rtf_summary_chains_json(out, set, rs)) < 0) {
		free(ts);
		return rc;
	}
	fputs(",\"tasks\":[", out);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		const struct task_sum *s = &ts[i];
		fputs(i ? ",{\"task\":" : "{\"task\":", out);
		rtf_json_str(out, t->name);
		fputs(",\"kind\":", out);
		rtf_json_str(out, t->kind ? t->kind->name : "");
		fprintf(out,
			",\"period_ns\":%" PRId64 ",\"deadline_ns\":%" PRId64 ",\"wcet_ns\":%" PRId64
			",\"offset_ns\":%" PRId64 ",\"cpu\":%d,\"utilization\":%.17g,"
			"\"utilization_measured\":%.17g,\"jobs\":%zu"
			",\"misses\":%" PRIu64 ",\"late\":%" PRIu64 ",\"skipped\":%" PRIu64
			",\"dropped_at_end\":%" PRIu64,
			t->period_ns, t->deadline_ns, t->wcet_ns, t->offset_ns, t->as.cpu, s->util,
			s->mutil, s->jobs, s->misses, s->late, s->skipped, s->dropped);
		rtf_summary_dist_json(out, "exec", &s->st.exec, s->has);
		rtf_summary_dist_json(out, "response", &s->st.response, s->has);
		rtf_summary_dist_json(out, "latency", &s->st.latency, s->has);
		static const char *const verdict[] = { "null", "false", "true" };
		fprintf(out, ",\"hrts\":%s,\"srts\":%s", verdict[hrts_of(s) + 1],
			verdict[srts_of(s, t) + 1]);
		if (meta->task_extra_json && meta->task_extra_json[i])
			fputs(meta->task_extra_json[i], out);
		fputc('}', out);
	}
	fputs("]}\n", out);
	free(ts);
	return ferror(out) ? -EIO : 0;
}

void rtf_summary_dist_triple(char *buf, size_t len, const struct rtf_dist *d, bool has)
{
	if (!has) {
		snprintf(buf, len, "-");
		return;
	}
	char a[16], b[16], c[16];
	rtf_duration_human(d->p50, a, sizeof(a));
	rtf_duration_human(d->p99, b, sizeof(b));
	rtf_duration_human(d->max, c, sizeof(c));
	snprintf(buf, len, "%s/%s/%s", a, b, c);
}

void rtf_summary_print(FILE *out, const struct rtf_summary_meta *meta,
		       const struct rtf_taskset *set, const struct rtf_recset *rs)
{
	struct task_sum *ts = calloc(set->n_tasks ? set->n_tasks : 1, sizeof(*ts));
	if (!ts || task_sums(meta, set, rs, ts) < 0) {
		fprintf(out, "rtframe: out of memory printing the summary\n");
		free(ts);
		return;
	}
	char dur[16], el[16];
	rtf_duration_human(meta->duration_ns, dur, sizeof(dur));
	rtf_duration_human(meta->elapsed_ns, el, sizeof(el));
	struct totals tot = totals_of(set, ts);
	uint64_t jobs = tot.jobs, misses = tot.misses, skipped = tot.skipped;
	double util = tot.util, mutil = tot.mutil;
	unsigned no_wcet = tot.no_wcet;
	unsigned ncpu = cpus_used(set);
	/* a simulation has no threads at all: say so, not "SCHED_OTHER" as for a
	 * --best-effort run */
	bool simulated = meta->mode && strcmp(meta->mode, "simulate") == 0;
	fprintf(out, "%s %s under %s: %s of %s, %s%s\n", meta->mode ? meta->mode : "run",
		set->name, meta->scheduler ? meta->scheduler : set->scheduler, el, dur,
		status_of(meta),
		simulated        ? ", simulated, not measured"
		: meta->real_time ? ""
				  : ", NOT real-time (SCHED_OTHER)");
	/* the declared utilization is the sum of wcet/T; a task without wcet declares
	 * none, and counts there with its measured share: say so instead of printing
	 * the measured figure twice as if one were declared */
	char ubuf[160];
	if (no_wcet == 0)
		snprintf(ubuf, sizeof(ubuf), "utilization %.3g (measured %.3g)", util, mutil);
	else if (no_wcet == set->n_tasks)
		snprintf(ubuf, sizeof(ubuf), "utilization measured %.3g (no task declares a wcet)",
			 mutil);
	else
		snprintf(ubuf, sizeof(ubuf), "utilization %.3g (measured %.3g; %u task%s without "
			 "wcet counted as measured)", util, mutil, no_wcet, no_wcet == 1 ? "" : "s");
	fprintf(out, "%" PRIu64 " job%s, %" PRIu64 " miss%s, %" PRIu64 " skipped; %s on %u CPU%s%s\n",
		jobs, jobs == 1 ? "" : "s", misses, misses == 1 ? "" : "es", skipped, ubuf, ncpu,
		ncpu == 1 ? "" : "s",
		is_overloaded(meta, ts, set->n_tasks, util, mutil, ncpu) ? ", OVERLOADED" : "");
	int w = 4;
	for (unsigned i = 0; i < set->n_tasks; i++) {
		int l = (int)strlen(set->tasks[i].name);
		if (l > w)
			w = l > 24 ? 24 : l;
	}
	fprintf(out, "%-*s %7s %6s %6s  %-22s %-22s %-22s %-4s %s\n", w, "task", "jobs", "miss",
		"skip", "exec p50/p99/max", "response p50/p99/max", "latency p50/p99/max", "HRTS",
		"SRTS");
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct task_sum *s = &ts[i];
		char e[64], r[64], l[64];
		rtf_summary_dist_triple(e, sizeof(e), &s->st.exec, s->has);
		rtf_summary_dist_triple(r, sizeof(r), &s->st.response, s->has);
		rtf_summary_dist_triple(l, sizeof(l), &s->st.latency, s->has);
		static const char *const verdict[] = { "-", "no", "yes" };
		const char *h = verdict[hrts_of(s) + 1], *so = verdict[srts_of(s, &set->tasks[i]) + 1];
		fprintf(out, "%-*.*s %7zu %6" PRIu64 " %6" PRIu64 "  %-22s %-22s %-22s %-4s %s\n", w,
			w, set->tasks[i].name, s->jobs, s->misses,
			s->skipped, e, r, l, h, so);
	}
	fputs("HRTS: Definition 1, every job ends by its deadline; SRTS: Definition 2, mean "
	      "execution time below the deadline.\n",
	      out);
	rtf_summary_chains_print(out, set, rs);
	if (meta->traced)
		fprintf(out, "trace: %s, %" PRIu64 " events discarded\n",
			meta->trace_complete ? "complete" : "INCOMPLETE", meta->trace_discarded);
	if (meta->warning && meta->warning[0])
		fprintf(out, "WARNING: %s\n", meta->warning);
	if (meta->failed && meta->error)
		fprintf(out, "FAILED: %s\n", meta->error);
	if (meta->recovered)
		fprintf(out, "RECOVERED: %s\n", meta->recovered);
	free(ts);
}
