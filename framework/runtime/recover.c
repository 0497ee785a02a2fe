/* recover.c - rtf_run_recover: the results of a run whose process died
 * (see rtf_recover.h for the steps and what the rebuilt summary says).
 *
 * Guarantees: nothing is written unless every check passed (an rtframe run
 * directory, not complete, not held by a live process); the files are written
 * through rtf_rundir (0644, tmp + rename, no symlink followed), summary.json last;
 * only the stale LTTng session whose name carries the dead run's pid and whose
 * output is this run's trace/ is destroyed; every record kept passed the same
 * checks as a row of instances.csv (rtf_recset_read_csv), and a last line cut by
 * the kill is dropped, never parsed; a line of the live file is taken into
 * summary.json only when it is whole and its brackets and strings balance, so the
 * summary stays one JSON object.
 */
#include "rtf_recover.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rtf_config.h"
#include "rtf_record.h"
#include "rtf_rundir.h"
#include "rtf_sched.h"
#include "rtf_summary.h"
#include "rtf_trace.h"

struct live {
	int pid;
	char session[64];
	int64_t t0;
	int real_time, best_effort;
	char *summary;          /* summary.json's members known at the release (run.c), NULL */
	char **task;            /* per task of the set: its "assigned", "kernel"; NULL each */
	unsigned n_task;
};

static void live_free(struct live *lv)
{
	free(lv->summary);
	for (unsigned i = 0; lv->task && i < lv->n_task; i++)
		free(lv->task[i]);
	free(lv->task);
}

/* A JSON fragment of the live file: one line of members, each starting ','; a line
 * that does not look like one (brackets unbalanced, a string left open, a control
 * character) is not taken, so summary.json stays one valid object. */
static char *fragment(const char *p)
{
	if (p[0] != ',')
		return NULL;
	int depth = 0;
	bool in_str = false;
	for (const char *c = p; *c; c++) {
		if ((unsigned char)*c < 0x20)
			return NULL;
		if (in_str) {
			if (*c == '\\' && c[1])
				c++;
			else if (*c == '"')
				in_str = false;
		} else if (*c == '"') {
			in_str = true;
		} else if (*c == '{' || *c == '[') {
			depth++;
		} else if (*c == '}' || *c == ']') {
			if (--depth < 0)
				return NULL;
		}
	}
	return depth == 0 && !in_str ? strdup(p) : NULL;
}

static void live_read(int dfd, unsigned n_tasks, struct live *lv)
{
	memset(lv, 0, sizeof(*lv));
	lv->real_time = -1;
	lv->task = calloc(n_tasks ? n_tasks : 1, sizeof(*lv->task));
	lv->n_task = lv->task ? n_tasks : 0;
	int fd = openat(dfd, RTF_RUNDIR_LIVE, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
	FILE *f = fd >= 0 ? fdopen(fd, "r") : NULL;
	if (!f) {
		if (fd >= 0)
			close(fd);
		return;
	}
	char *line = NULL;
	size_t cap = 0;
	ssize_t len;
	while ((len = getline(&line, &cap, f)) > 0) {
		if (line[len - 1] != '\n')
			break; /* cut short: never taken */
		line[len - 1] = '\0';
		long long v;
		unsigned i;
		int at = 0;
		char s[64];
		if (sscanf(line, "pid %lld", &v) == 1 && v > 0 && v < INT32_MAX)
			lv->pid = (int)v;
		else if (sscanf(line, "session %63s", s) == 1)
			snprintf(lv->session, sizeof(lv->session), "%s", s);
		else if (sscanf(line, "t0_monotonic_ns %lld", &v) == 1)
			lv->t0 = v;
		else if (sscanf(line, "real_time %lld", &v) == 1)
			lv->real_time = v != 0;
		else if (sscanf(line, "best_effort %lld", &v) == 1)
			lv->best_effort = v != 0;
		else if (strncmp(line, "summary ", 8) == 0 && !lv->summary)
			lv->summary = fragment(line + 8);
		else if (sscanf(line, "task %u %n", &i, &at) == 1 && at > 0 && i < lv->n_task &&
			 !lv->task[i])
			lv->task[i] = fragment(line + at);
	}
	free(line);
	fclose(f);
}

static bool has_file(int dfd, const char *name)
{
	struct stat st;
	return fstatat(dfd, name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode);
}

/* The stream's complete lines, parsed and checked like instances.csv. 0 (rs may be
 * empty: no row, or no stream at all), or <0 with diag naming the stream's line. */
static int stream_read(int dfd, const char *dir, struct rtf_recset *rs, struct rtf_diag *diag)
{
	int fd = openat(dfd, RTF_RUNDIR_STREAM, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
	if (fd < 0)
		return errno == ENOENT ? 0
				       : rtf_diag_set(diag, -errno, NULL, 0, "%s/%s: %s", dir,
						      RTF_RUNDIR_STREAM, strerror(errno));
	struct stat st;
	char *buf = NULL;
	if (fstat(fd, &st) < 0 || !S_ISREG(st.st_mode) ||
	    !(buf = malloc((size_t)st.st_size + 1))) {
		int e = errno ? -errno : -EINVAL;
		close(fd);
		return rtf_diag_set(diag, e, NULL, 0, "%s/%s: cannot read: %s", dir,
				    RTF_RUNDIR_STREAM, strerror(-e));
	}
	size_t n = 0;
	while (n < (size_t)st.st_size) {
		ssize_t r = read(fd, buf + n, (size_t)st.st_size - n);
		if (r <= 0)
			break;
		n += (size_t)r;
	}
	close(fd);
	while (n > 0 && buf[n - 1] != '\n')
		n--; /* a last line the kill cut short */
	size_t lines = 0;
	for (size_t i = 0; i < n; i++)
		lines += buf[i] == '\n';
	if (lines < 2) { /* the header alone: nothing was streamed yet */
		free(buf);
		return 0;
	}
	int mfd = memfd_create("rtframe-stream", MFD_CLOEXEC);
	bool ok = mfd >= 0;
	for (size_t off = 0; ok && off < n;) {
		ssize_t w = write(mfd, buf + off, n - off);
		ok = w > 0;
		off += ok ? (size_t)w : 0;
	}
	free(buf);
	if (!ok) {
		int e = -errno;
		if (mfd >= 0)
			close(mfd);
		return rtf_diag_set(diag, e, NULL, 0, "%s/%s: cannot read: %s", dir,
				    RTF_RUNDIR_STREAM, strerror(-e));
	}
	char p[64];
	snprintf(p, sizeof(p), "/proc/self/fd/%d", mfd);
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_recset_read_csv(p, rs, &d);
	close(mfd);
	if (rc < 0) {
		/* the reader names /proc/self/fd/N: name the stream instead */
		const char *tail = strncmp(d.msg, p, strlen(p)) == 0 ? d.msg + strlen(p) : d.msg;
		return rtf_diag_set(diag, rc, NULL, 0, "%s/%s%s", dir, RTF_RUNDIR_STREAM, tail);
	}
	return 0;
}

/* rs's records in the set's task order (rtf_summary_write_json wants it); records
 * of a task the set does not have are dropped (counted in *dropped). */
static int in_set_order(const struct rtf_taskset *set, const struct rtf_recset *rs,
			struct rtf_recset *out, uint64_t *dropped)
{
	rtf_recset_init(out);
	out->sched_cols = rs->sched_cols;
	out->n_origin = rs->n_origin;
	*dropped = 0;
	for (unsigned i = 0; i < set->n_tasks; i++)
		if (rtf_recset_task(out, set->tasks[i].name) != (int)i)
			return -ENOMEM;
	if (rtf_recset_reserve(out, rs->n) < 0)
		return -ENOMEM;
	int *map = calloc(rs->n_tasks ? rs->n_tasks : 1, sizeof(*map));
	if (!map)
		return -ENOMEM;
	for (unsigned k = 0; k < rs->n_tasks; k++) {
		map[k] = -1;
		for (unsigned i = 0; i < set->n_tasks; i++)
			if (strcmp(rs->tasks[k], set->tasks[i].name) == 0)
				map[k] = (int)i;
	}
	for (unsigned i = 0; i < set->n_tasks; i++)
		for (size_t j = 0; j < rs->n; j++)
			if (map[rs->rec[j].task] == (int)i) {
				struct rtf_record r = rs->rec[j];
				r.task = i;
				out->rec[out->n++] = r;
			}
	for (size_t j = 0; j < rs->n; j++)
		*dropped += map[rs->rec[j].task] < 0;
	free(map);
	return 0;
}

static int write_results(struct rtf_rundir *rd, const struct rtf_summary_meta *meta,
			 const struct rtf_taskset *set, const struct rtf_recset *rs,
			 struct rtf_diag *diag)
{
	FILE *f = rtf_rundir_fopen(rd, "instances.csv", diag);
	if (!f)
		return rtf_diag_fail(diag, -EIO);
	int rc = rtf_recset_write_csv(rs, f);
	if (rc < 0) {
		rtf_rundir_abort(rd, f, "instances.csv");
		rtf_diag_set(diag, rc, NULL, 0, "%s/instances.csv: cannot write: %s", rd->path,
			     strerror(-rc));
		return rtf_diag_fail(diag, rc);
	}
	if ((rc = rtf_rundir_commit(rd, f, "instances.csv", diag)) < 0 ||
	    (rc = rtf_chains_write_rundir(rd, set, rs, diag)) < 0)
		return rtf_diag_fail(diag, rc);
	f = rtf_rundir_fopen(rd, "summary.json", diag);
	if (!f)
		return rtf_diag_fail(diag, -EIO);
	if ((rc = rtf_summary_write_json(f, meta, set, rs)) < 0) {
		rtf_rundir_abort(rd, f, "summary.json");
		rtf_diag_set(diag, rc, NULL, 0, "%s/summary.json: cannot write: %s", rd->path,
			     rtf_strerror(rc));
		return rtf_diag_fail(diag, rc);
	}
	if ((rc = rtf_rundir_commit(rd, f, "summary.json", diag)) < 0)
		return rtf_diag_fail(diag, rc);
	return 0;
}

int rtf_run_recover(const char *dir, FILE *out, struct rtf_recover_result *res,
		    struct rtf_diag *diag)
{
	memset(res, 0, sizeof(*res));
	res->source = "none";
	struct rtf_rundir rd;
	int rc = rtf_rundir_open(&rd, dir, diag);
	if (rc < 0)
		return rc == -EBUSY ? rtf_diag_set(diag, rc, NULL, 0, "%s: in use by a running rtframe "
						   "process: nothing to recover", rd.path)
				    : rc;
	struct rtf_taskset *set = NULL;
	struct rtf_recset st, tr, fin;
	rtf_recset_init(&st);
	rtf_recset_init(&tr);
	rtf_recset_init(&fin);
	struct live lv;
	memset(&lv, 0, sizeof(lv));
	uint64_t *skipped = NULL;
	char **task_extra = NULL;
	char *extra = NULL;
	if (!has_file(rd.fd, RTF_RUNDIR_MARKER) || !has_file(rd.fd, "config.yaml")) {
		rc = rtf_diag_set(diag, -EINVAL, NULL, 0, "%s: not an rtframe run directory (no %s "
				  "marker or no config.yaml)", rd.path, RTF_RUNDIR_MARKER);
		goto out;
	}
	if (has_file(rd.fd, "summary.json")) {
		rc = rtf_diag_set(diag, -EINVAL, NULL, 0, "%s: the run is complete (it has "
				  "summary.json): nothing to recover", rd.path);
		goto out;
	}
	if (!has_file(rd.fd, RTF_RUNDIR_STREAM) && !has_file(rd.fd, RTF_RUNDIR_LIVE)) {
		rc = rtf_diag_set(diag, -EINVAL, NULL, 0, "%s: not a run that was killed (no %s and no "
				  "%s: a run that never started, or a simulation)", rd.path,
				  RTF_RUNDIR_STREAM, RTF_RUNDIR_LIVE);
		goto out;
	}
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/config.yaml", rd.path);
	if ((rc = rtf_config_load(p, NULL, 0, &set, diag)) < 0)
		goto out;
	live_read(rd.fd, set->n_tasks, &lv);
	res->pid = lv.pid;
	/* the assignment the run made (cpu of each task for the summary); a refusal here
	 * only leaves the tasks unassigned */
	const struct rtf_sched_ops *ops = NULL;
	struct rtf_sched_ctx ctx, base;
	memset(&base, 0, sizeof(base));
	base.best_effort = true;
	struct rtf_diag ign = { .msg = "" };
	if (rtf_sched_prepare(set, &base, NULL, NULL, &ops, &ctx, &ign) < 0)
		ops = NULL;

	/* 2. the stale session: its buffers into trace/, then gone */
	char tdir[PATH_MAX + 16];
	snprintf(tdir, sizeof(tdir), "%s/trace", rd.path);
	struct stat tst;
	bool has_trace = lstat(tdir, &tst) == 0 && S_ISDIR(tst.st_mode);
	if (has_trace) {
		int n = rtf_trace_destroy_stale(tdir, lv.pid, res->note, sizeof(res->note));
		res->sessions = n > 0 ? n : 0;
	}

	/* 3. the records */
	if ((rc = stream_read(rd.fd, rd.path, &st, diag)) < 0)
		goto out;
	res->streamed = st.n;
	if (has_trace) {
		struct rtf_diag td = { .msg = "" };
		if (rtf_recset_load_ex(tdir, RTF_LOAD_INCOMPLETE, &tr, &td) == 0)
			res->traced = tr.n;
	}
	const struct rtf_recset *src = &st;
	res->source = st.n ? "stream" : "none";
	if (tr.n > st.n) {
		src = &tr;
		res->source = "trace";
	}
	uint64_t dropped = 0;
	if ((rc = in_set_order(set, src, &fin, &dropped)) < 0) {
		rtf_diag_set(diag, rc, NULL, 0, "out of memory");
		goto out;
	}
	/* the columns of a run's own instances.csv: wait_ns, preemptions always (-1 from
	 * the trace, which does not carry them, as a run with the kernel trace writes
	 * them), origin_ns for the set's first chains. The stream carries the stamps in
	 * its origin_ns column; a trace's job events carry them (one per chain with
	 * stamps, or the lone -1 of a job without any, which the reader takes back as
	 * none: so a trace of a set with one chain whose stamps are all -1 reads as
	 * carrying none, the same records) */
	fin.sched_cols = true;
	unsigned nc = set->n_chains < RTF_RECORD_ORIGINS ? set->n_chains : RTF_RECORD_ORIGINS;
	if (src == &tr && (tr.n_origin > 0 || nc == 1))
		fin.n_origin = nc;
	res->jobs = fin.n;
	int64_t elapsed = 0;
	for (size_t j = 0; j < fin.n; j++)
		if (fin.rec[j].end_ns > elapsed)
			elapsed = fin.rec[j].end_ns;
	/* skipped releases up to each task's last record: a dropped release keeps its
	 * job number (run_thread.c), so they are the holes in the job numbers; from a
	 * trace that lost events a hole may be a lost event, so none are counted */
	bool holes_known = src == &st || tr.discarded == 0;
	skipped = calloc(set->n_tasks ? set->n_tasks : 1, sizeof(*skipped));
	task_extra = calloc(set->n_tasks ? set->n_tasks : 1, sizeof(*task_extra));
	if (!skipped || !task_extra) {
		rc = rtf_diag_set(diag, -ENOMEM, NULL, 0, "out of memory");
		goto out;
	}
	for (size_t j = 0, k = 0; holes_known && j < fin.n; j = k) {
		int64_t next = 0;
		for (k = j; k < fin.n && fin.rec[k].task == fin.rec[j].task; k++) {
			if (fin.rec[k].job > next)
				skipped[fin.rec[k].task] += (uint64_t)(fin.rec[k].job - next);
			next = fin.rec[k].job + 1;
		}
	}
	/* per task: what the run was given and the kernel's view of its thread, from
	 * the live file; what only the ended process knew is null */
	for (unsigned i = 0; i < set->n_tasks; i++)
		if (asprintf(&task_extra[i], "%s,\"budget_overruns\":null,\"release_lead\":null,"
			     "\"records_truncated\":null,\"unrecorded_jobs\":null,\"runaway\":null",
			     i < lv.n_task && lv.task[i] ? lv.task[i]
							  : ",\"assigned\":null,\"kernel\":null") < 0)
			task_extra[i] = NULL;

	/* 4. the results */
	char pidtxt[32] = "?";
	if (lv.pid > 0)
		snprintf(pidtxt, sizeof(pidtxt), "%d", lv.pid);
	snprintf(res->reason, sizeof(res->reason),
		 "the run's process (pid %s) ended without writing its results (killed or "
		 "crashed); rebuilt by rtframe recover from %s: %" PRIu64 " records streamed, %"
		 PRIu64 " in the trace%s",
		 pidtxt, strcmp(res->source, "trace") == 0 ? "the trace" : "the record stream",
		 res->streamed, res->traced, dropped ? " (records of unknown tasks dropped)" : "");
	char warning[512];
	snprintf(warning, sizeof(warning),
		 "recovered run: jobs that ended after the last record written are missing, "
		 "and so are releases skipped after it%s; the kernel trace (kernel/trace.dat), "
		 "the kinds' reports (control quality), the critical sections and the "
		 "per-task counters only the process held (budget overruns, runaway) are not "
		 "known", holes_known ? "" : " (and, the trace having lost events, any skipped "
		 "release)");
	/* the run's members known from its release (the live file), else its t0 only */
	if (lv.summary ? asprintf(&extra, "%s,\"recovered_from\":\"%s\"", lv.summary,
				  res->source) < 0
		       : asprintf(&extra, ",\"t0_monotonic_ns\":%" PRId64 ",\"recovered_from\":\"%s\"",
				  lv.t0, res->source) < 0)
		extra = NULL;
	struct rtf_summary_meta meta = {
		.mode = "run",
		.scheduler = set->scheduler,
		.duration_ns = set->duration_ns,
		.elapsed_ns = elapsed,
		.interrupted = true,
		.real_time = lv.real_time == 1 && !lv.best_effort,
		.traced = has_trace,
		.trace_complete = false,
		.trace_discarded = tr.discarded,
		.warning = warning,
		.skipped = holes_known ? skipped : NULL,
		.task_extra_json = (const char *const *)task_extra,
		.extra_json = extra,
		.unschedulable = ops ? rtf_summary_unschedulable(set, ops) : false,
		.recovered = res->reason,
	};
	if ((rc = write_results(&rd, &meta, set, &fin, diag)) < 0)
		goto out;
	unlinkat(rd.fd, RTF_RUNDIR_STREAM, 0);
	unlinkat(rd.fd, RTF_RUNDIR_LIVE, 0);
	fsync(rd.fd);
	if (out)
		rtf_summary_print(out, &meta, set, &fin);
out:
	for (unsigned i = 0; task_extra && set && i < set->n_tasks; i++)
		free(task_extra[i]);
	free(task_extra);
	free(skipped);
	free(extra);
	live_free(&lv);
	rtf_recset_free(&st);
	rtf_recset_free(&tr);
	rtf_recset_free(&fin);
	rtf_taskset_free(set);
	rtf_rundir_close(&rd);
	return rc < 0 ? rc : 0;
}
