/* simrun.c - one simulation written as a run directory (see rtf_simrun.h).
 *
 * Moved out of cmd_simulate.c so that `rtframe compare --simulate` writes exactly
 * what `rtframe simulate` writes. Guarantees: the records are in the order of a
 * real run's instances.csv (by task as declared, then job); each output file goes
 * through rtf_rundir (written to .tmp, fsync'd, renamed when complete), and they
 * are committed in the same order as when written one after the other, the
 * summary last, although a large instances.csv is written on a thread while the
 * summary is computed; nothing is written by rtf_simrun_exec, so bad input found
 * by the simulator leaves no files.
 */
#include "rtf_simrun.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "rtf_config.h"
#include "rtf_core.h"

int rtf_simrun_assign(struct rtf_taskset *set, int prio_lo, int prio_hi,
		      const struct rtf_sched_ops **ops, struct rtf_diag *diag)
{
	const struct rtf_sched_ops *o = NULL;
	const struct rtf_sched_ctx base = { .prio_min = prio_lo, .prio_max = prio_hi,
					    .line_of = rtf_config_line };
	struct rtf_sched_ctx ctx;
	int rc = rtf_sched_prepare(set, &base, NULL, NULL, &o, &ctx, diag);
	if (rc < 0) {
		if (o && rc == RTF_E_NOTSUP && !diag->msg[0])
			rtf_diag_set(diag, rc, set->path, 0, "scheduler '%s' has no assign op",
				     o->name);
		return rc;
	}
	*ops = o;
	return 0;
}

void rtf_simrun_init(struct rtf_simrun *sr)
{
	memset(sr, 0, sizeof(*sr));
	rtf_recset_init(&sr->rs);
}

void rtf_simrun_fini(struct rtf_simrun *sr)
{
	for (unsigned i = 0; sr->extra && i < sr->n; i++)
		free(sr->extra[i]);
	free(sr->extra);
	free(sr->skipped);
	free(sr->dropped);
	free(sr->jobs);
	free(sr->late);
	rtf_sim_destroy(sr->sim);
	rtf_recset_free(&sr->rs);
	free(sr->crit.rec);
	rtf_simrun_init(sr);
}

static int cmp_rec(const void *a, const void *b)
{
	const struct rtf_record *x = a, *y = b;
	if (x->task != y->task)
		return x->task < y->task ? -1 : 1;
	return (x->job > y->job) - (x->job < y->job);
}


static bool in_order(const struct rtf_recset *rs)
{
	for (size_t i = 1; i < rs->n; i++) {
		const struct rtf_record *a = &rs->rec[i - 1], *b = &rs->rec[i];
		if (a->task > b->task || (a->task == b->task && a->job >= b->job))
			return false;
	}
	return true;
}

/* Records -> by task (set order), then job. The event engine already gives them so
 * (records_by_task) and says so in its result (by_task), else one pass checks the
 * order; the other engines give completion
 * order: a counting sort by task keeps each task's completion order, which is its
 * job order (a task's jobs run one after another); qsort only if that ever does
 * not hold. */
static int sort_records(struct rtf_recset *rs, bool by_task)
{
	if (by_task || in_order(rs))
		return 0;
	unsigned nt = rs->n_tasks;
	size_t *start = calloc((size_t)nt + 1, sizeof(*start));
	struct rtf_record *out = rs->n ? malloc(rs->n * sizeof(*out)) : NULL;
	if (!start || (rs->n && !out)) {
		free(start);
		free(out);
		return -ENOMEM;
	}
	rtf__advise_huge(out, rs->n * sizeof(*out));
	bool ok = true;
	for (size_t i = 0; i < rs->n && ok; i++)
		if (rs->rec[i].task < nt)
			start[rs->rec[i].task + 1]++;
		else
			ok = false;
	if (ok) {
		for (unsigned t = 0; t < nt; t++)
			start[t + 1] += start[t];
		for (size_t i = 0; i < rs->n; i++)
			out[start[rs->rec[i].task]++] = rs->rec[i];
		for (size_t i = 1; i < rs->n && ok; i++)
			ok = out[i - 1].task != out[i].task || out[i - 1].job < out[i].job;
	}
	if (ok) {
		free(rs->rec);
		rs->rec = out;
		rs->cap = rs->n;
	} else {
		free(out);
		qsort(rs->rec, rs->n, sizeof(*rs->rec), cmp_rec);
	}
	free(start);
	return 0;
}
int rtf_simrun_exec(struct rtf_simrun *sr, const struct rtf_taskset *set,
		    const struct rtf_sched_ops *ops, const struct rtf_sim_opts *so,
		    struct rtf_diag *diag)
{
	if (!sr->sim && !(sr->sim = rtf_sim_create()))
		return -ENOMEM;
	struct timespec w0, w1;
	clock_gettime(CLOCK_MONOTONIC, &w0);
	struct rtf_sim_opts o = *so;
	o.records_by_task = true; /* as instances.csv: no sort afterwards */
	/* compact records (20 bytes a job instead of 104: less memory to fault in and
	 * to read again) when only instances.csv and the summary's statistics read
	 * them; the chains' computation needs full records */
	o.compact = set->n_chains == 0;
	if (set->n_resources)
		o.crit = &sr->crit;
	int rc = rtf_sim_exec(sr->sim, set, ops, &o, sr->no_records ? NULL : &sr->rs, &sr->res,
			      diag);
	if (rc < 0)
		return rc;
	clock_gettime(CLOCK_MONOTONIC, &w1);
	if ((rc = sort_records(&sr->rs, sr->res.records_by_task)) < 0) /* as a run's instances.csv */
		return rc;
	sr->wall_s = (double)(w1.tv_sec - w0.tv_sec) + (double)(w1.tv_nsec - w0.tv_nsec) * 1e-9;

	const unsigned n = set->n_tasks;
	sr->n = n;
	sr->skipped = calloc(n ? n : 1, sizeof(*sr->skipped));
	sr->dropped = calloc(n ? n : 1, sizeof(*sr->dropped));
	sr->extra = calloc(n ? n : 1, sizeof(*sr->extra));
	sr->jobs = calloc(n ? n : 1, sizeof(*sr->jobs));
	sr->late = calloc(n ? n : 1, sizeof(*sr->late));
	if (!sr->skipped || !sr->dropped || !sr->extra || !sr->jobs || !sr->late)
		return -ENOMEM;
	for (unsigned i = 0; i < n; i++) {
		sr->skipped[i] = sr->res.task[i].skipped;
		sr->dropped[i] = sr->res.task[i].dropped;
		sr->jobs[i] = sr->res.task[i].jobs;
		sr->late[i] = sr->res.task[i].misses;
		if (asprintf(&sr->extra[i], ",\"preemptions\":%" PRIu64 ",\"migrations\":%" PRIu64,
			     sr->res.task[i].preemptions, sr->res.task[i].migrations) < 0) {
			sr->extra[i] = NULL;
			return -ENOMEM;
		}
	}
	char rep[96] = "null";
	if (sr->res.repeat_copies)
		snprintf(rep, sizeof(rep), "{\"period_ns\":%" PRId64 ",\"copies\":%" PRIu64 "}",
			 sr->res.repeat_ns, sr->res.repeat_copies);
	snprintf(sr->top, sizeof(sr->top),
		 ",\"simulation\":{\"etm\":\"%s\",\"seed\":%" PRIu64 ",\"events\":%" PRIu64
		 ",\"preemptions\":%" PRIu64 ",\"migrations\":%" PRIu64
		 ",\"repeated\":%s,\"wall_s\":%.6f},\"seed\":%" PRIu64,
		 rtf_etm_name(so->etm), so->seed, sr->res.events, sr->res.preemptions,
		 sr->res.migrations, rep, sr->wall_s, so->seed);
	sr->meta = (struct rtf_summary_meta){
		.mode = "simulate",
		.scheduler = set->scheduler,
		.duration_ns = set->duration_ns,
		.elapsed_ns = sr->res.end_ns,
		.real_time = false,
		.skipped = sr->skipped,
		.dropped = sr->dropped,
		.extra_json = sr->top,
		.task_extra_json = (const char *const *)sr->extra,
		.jobs_counted = sr->no_records ? sr->jobs : NULL,
		.late_counted = sr->no_records ? sr->late : NULL,
		.unschedulable = rtf_summary_unschedulable(set, ops),
	};
	return 0;
}

/* config.yaml through the run directory: the saver writes by path, so it gets the
 * open .tmp file's /proc path (as run.c does). */
static int write_config(struct rtf_rundir *rd, const struct rtf_taskset *set,
			struct rtf_diag *diag)
{
	FILE *f = rtf_rundir_fopen(rd, "config.yaml", diag);
	if (!f)
		return -EIO;
	char p[64], alt[PATH_MAX + 16];
	snprintf(p, sizeof(p), "/proc/self/fd/%d", fileno(f));
	if (access(p, W_OK) != 0) {
		snprintf(alt, sizeof(alt), "%s/config.yaml.tmp", rd->path);
		p[0] = 0;
	}
	int rc = rtf_config_save(set, p[0] ? p : alt, diag);
	if (rc < 0) {
		rtf_rundir_abort(rd, f, "config.yaml");
		return rc;
	}
	if (fseek(f, 0, SEEK_END) != 0)
		clearerr(f);
	return rtf_rundir_commit(rd, f, "config.yaml", diag);
}

int rtf_simrun_write_config(struct rtf_rundir *rd, const struct rtf_taskset *set,
			    struct rtf_diag *diag)
{
	return write_config(rd, set, diag);
}

/* instances.csv is formatted and written on a thread of its own while this
 * thread computes summary.json.tmp from the same records (both only read them);
 * a second helper (the syncer) flushes the file to the disk as it grows. The
 * files appear as they did one after the other: the summary's commit, and
 * everything after instances.csv in the sequence, waits for instances.csv, and a
 * failed instances.csv stops there with its own error. A small file is written
 * here, before the summary, as before. */
#define CSV_THREAD_MIN 65536    /* records; fewer are written without helpers */

/* The syncer: fdatasync of the file again and again while it is being written, so
 * that what is written reaches stable storage as it goes and the commit's fsync
 * finds almost nothing left (on a virtual disk the host writes its cache out when
 * asked: a 50 MB file's one fsync at the end took 45-50 ms, with the syncer 1-5
 * ms). The durability is the commit's fsync as before; an error seen here (which
 * that fsync may then not report again) fails the file too. */
#define CSV_SYNC_PAUSE_NS 2000000

struct csv_job {
	const struct rtf_recset *rs;
	struct rtf_rundir *rd;
	FILE *f;
	pthread_t th, sync_th;
	bool running, syncing;
	atomic_bool stop_sync;
	int rc;
	int sync_err;           /* the first error the syncer saw (errno), 0 none */
};

static void *csv_main(void *arg)
{
	struct csv_job *j = arg;
	j->rc = rtf_recset_write_csv(j->rs, j->f);
	return NULL;
}

static void *csv_syncer(void *arg)
{
	struct csv_job *j = arg;
	const int fd = fileno(j->f);
	while (!atomic_load(&j->stop_sync)) {
		if (fdatasync(fd) != 0 && errno != EINTR) {
			if (errno != EINVAL && errno != EROFS) /* as rtf_rundir_commit */
				j->sync_err = errno;
			break;
		}
		struct timespec pause = { 0, CSV_SYNC_PAUSE_NS };
		nanosleep(&pause, NULL);
	}
	return NULL;
}

/* Open instances.csv and start writing it (on a thread for a large file). */
static int csv_start(struct csv_job *j, struct rtf_diag *diag)
{
	if (!(j->f = rtf_rundir_fopen(j->rd, "instances.csv", diag)))
		return -EIO;
	if (j->rs->n >= CSV_THREAD_MIN) {
		atomic_init(&j->stop_sync, false);
		j->syncing = pthread_create(&j->sync_th, NULL, csv_syncer, j) == 0;
		j->running = pthread_create(&j->th, NULL, csv_main, j) == 0;
	}
	if (!j->running)
		csv_main(j);
	return 0;
}

/* Wait for instances.csv, then commit it: 0, or <0 with diag (the .tmp removed). */
static int csv_finish(struct csv_job *j, struct rtf_diag *diag)
{
	if (j->running) {
		pthread_join(j->th, NULL);
		j->running = false;
	}
	int rc = j->rc;
	if (j->syncing) {
		atomic_store(&j->stop_sync, true);
		pthread_join(j->sync_th, NULL);
		j->syncing = false;
		if (rc == 0 && j->sync_err)
			rc = -j->sync_err;
	}
	if (rc < 0) {
		rtf_rundir_abort(j->rd, j->f, "instances.csv");
		return rtf_diag_set(diag, rc, NULL, 0, "%s/instances.csv: cannot write: %s",
				    j->rd->path, strerror(-rc));
	}
	return rtf_rundir_commit(j->rd, j->f, "instances.csv", diag);
}

static int write_critical(const struct rtf_simrun *sr, struct rtf_rundir *rd,
			  const struct rtf_taskset *set, struct rtf_diag *diag)
{
	FILE *f = rtf_rundir_fopen(rd, "critical.csv", diag);
	if (!f)
		return -EIO;
	fprintf(f, "task,job,resource,request_ns,acquire_ns,release_ns\n");
	for (unsigned i = 0; i < set->n_tasks; i++) /* by task, then order */
		for (size_t k = 0; k < sr->crit.n; k++) {
			const struct rtf_sim_crit_rec *c = &sr->crit.rec[k];
			if (c->task != i || c->release_ns < 0)
				continue;
			fprintf(f, "%s,%" PRId64 ",%s,%" PRId64 ",%" PRId64 ",%" PRId64 "\n",
				set->tasks[i].name, c->job, set->resources[c->res].name,
				c->request_ns, c->acquire_ns, c->release_ns);
		}
	if (ferror(f)) {
		rtf_rundir_abort(rd, f, "critical.csv");
		return rtf_diag_set(diag, -EIO, NULL, 0, "%s/critical.csv: cannot write", rd->path);
	}
	return rtf_rundir_commit(rd, f, "critical.csv", diag);
}

int rtf_simrun_write(const struct rtf_simrun *sr, struct rtf_rundir *rd,
		     const struct rtf_taskset *set, struct rtf_diag *diag)
{
	int wrc = sr->config_written ? 0 : write_config(rd, set, diag);
	struct csv_job csv = { .rs = &sr->rs, .rd = rd };
	bool csv_open = false;
	if (wrc == 0 && !sr->no_records)
		csv_open = (wrc = csv_start(&csv, diag)) == 0;
	/* summary.json.tmp meanwhile */
	FILE *sf = NULL;
	int src = 0;
	struct rtf_diag sdiag = { .msg = "" };
	if (wrc == 0) {
		if (!(sf = rtf_rundir_fopen(rd, "summary.json", &sdiag)))
			src = -EIO;
		else if ((src = rtf_summary_write_json(sf, &sr->meta, set, &sr->rs)) < 0)
			rtf_diag_set(&sdiag, src, NULL, 0, "%s/summary.json: cannot write: %s",
				     rd->path, rtf_strerror(src));
	}
	if (csv_open)
		wrc = csv_finish(&csv, diag);
	if (wrc == 0 && set->n_resources)
		wrc = write_critical(sr, rd, set, diag);
	if (wrc == 0)
		wrc = rtf_chains_write_rundir(rd, set, &sr->rs, diag);
	if (wrc == 0 && src < 0) {
		*diag = sdiag;
		wrc = src;
	}
	if (sf && (wrc < 0 || src < 0))
		rtf_rundir_abort(rd, sf, "summary.json");
	else if (sf)
		wrc = rtf_rundir_commit(rd, sf, "summary.json", diag);
	return wrc;
}
