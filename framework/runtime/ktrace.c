/* ktrace.c - a run's kernel scheduling events: a private ftrace instance, job markers,
 * and the trace written in trace-cmd's trace.dat format (version 6, trace-cmd.dat.v6(5)).
 *
 * Guarantees (see rtf_ktrace.h): only the instance "rtframe-PID" is touched, never the
 * global buffer (one global option, record-cmd, is off while the instance is made and
 * back on right after, create_instance); it is removed by rtf_ktrace_destroy() or, from a signal handler or
 * atexit, by rtf_ktrace_emergency_cleanup(); tracefs is unmounted again when this file
 * mounted it (and nobody else uses it). The file is written to a temporary file next
 * to PATH and renamed only when complete (rtf__outfile). Markers are one write(2) of a line formatted on the stack.
 *
 * libtracecmd 3.1 exports only the reading half of trace-cmd's file API, so the file
 * is assembled here from the same pieces trace-cmd record stores (header_page,
 * header_event, the event formats, saved_cmdlines, and the raw ring-buffer pages read
 * from per_cpu/cpuN/trace_pipe_raw); tests open it with libtracecmd and trace-cmd.
 */
#include "rtf_ktrace.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rtf_build.h"
#include "rtf_core.h"
#include "rtf_stale.h"

int rtf_ktrace_mode_parse(const char *s, enum rtf_ktrace_mode *mode)
{
	if (!s)
		return -EINVAL;
	if (strcmp(s, "auto") == 0)
		*mode = RTF_KTRACE_AUTO;
	else if (strcmp(s, "on") == 0)
		*mode = RTF_KTRACE_ON;
	else if (strcmp(s, "off") == 0)
		*mode = RTF_KTRACE_OFF;
	else
		return -EINVAL;
	return 0;
}

const char *rtf_ktrace_mode_name(enum rtf_ktrace_mode mode)
{
	return mode == RTF_KTRACE_ON ? "on" : mode == RTF_KTRACE_OFF ? "off" : "auto";
}

/* --- markers: async-signal-safe formatting ------------------------------------ */

struct mbuf {
	char b[160];
	size_t n;
};

static inline void m_str(struct mbuf *m, const char *s)
{
	while (*s && m->n < sizeof(m->b) - 1)
		m->b[m->n++] = *s++;
}

static inline void m_i64(struct mbuf *m, int64_t v)
{
	char t[24];
	int i = 0;
	uint64_t u = v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v;
	do {
		t[i++] = (char)('0' + u % 10);
		u /= 10;
	} while (u);
	if (v < 0 && m->n < sizeof(m->b) - 1)
		m->b[m->n++] = '-';
	while (i > 0 && m->n < sizeof(m->b) - 1)
		m->b[m->n++] = t[--i];
}

#if RTF_HAVE_KTRACE
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic" /* libtraceevent: enumerator beyond int */
#include <tracefs.h>
#pragma GCC diagnostic pop
#include "tracefs_lazy.h"

struct rtf_ktrace {
	struct tracefs_instance *inst;
	char name[32];
	char dir[PATH_MAX];        /* the instance's directory */
	char mounted[PATH_MAX];    /* where start mounted tracefs, "" when it did not */
	int marker_fd;
	int ncpus;
	cpu_set_t cpus;
	struct { /* rtf_ktrace_note_own */
		pid_t tid;
		char comm[16];
	} own[RTF_KTRACE_OWN_NOTES];
	unsigned n_own;
};

/* For rtf_ktrace_emergency_cleanup(): the live instance's directory. */
static char live_dir[PATH_MAX];
static volatile sig_atomic_t live;
static volatile int live_marker_fd = -1;
/* options/record-cmd while create_instance() has it off (cmd_restore set) */
static char record_cmd_path[PATH_MAX];
static volatile sig_atomic_t cmd_restore;

static void write_flag(const char *path, const char *v) /* async-signal-safe */
{
	int fd = open(path, O_WRONLY | O_CLOEXEC);
	if (fd >= 0) {
		ssize_t w = write(fd, v, 1);
		(void)w;
		close(fd);
	}
}

static void mark(struct rtf_ktrace *kt, struct mbuf *m)
{
	if (!kt || kt->marker_fd < 0)
		return;
	ssize_t rc = write(kt->marker_fd, m->b, m->n);
	(void)rc; /* a marker lost is seen by the reader as a job without markers */
}

void rtf_ktrace_mark_t0(struct rtf_ktrace *kt, int64_t t0)
{
	struct mbuf m = { .n = 0 };
	m_str(&m, "rtframe t0 ");
	m_i64(&m, t0);
	mark(kt, &m);
}

void rtf_ktrace_mark_task(struct rtf_ktrace *kt, unsigned idx, const char *name)
{
	struct mbuf m = { .n = 0 };
	m_str(&m, "rtframe task ");
	m_i64(&m, idx);
	m_str(&m, " ");
	m_str(&m, name);
	mark(kt, &m);
}

/* "rtframe job IDX K L S F": a job's one marker, written just after f (so it adds
 * nothing to c, f - s or f - l), carrying its release l, start s and end f (ns since
 * t0). Runs recorded before wrote "job IDX K L" just before s and "end IDX K" after f
 * (and, before that, "release", "start", "end"): rtframe why reads every form. */
void rtf_ktrace_mark_job(struct rtf_ktrace *kt, unsigned idx, int64_t k, int64_t l, int64_t s,
			 int64_t f)
{
	struct mbuf m = { .n = 0 };
	m_str(&m, "rtframe job ");
	m_i64(&m, idx);
	m_str(&m, " ");
	m_i64(&m, k);
	m_str(&m, " ");
	m_i64(&m, l);
	m_str(&m, " ");
	m_i64(&m, s);
	m_str(&m, " ");
	m_i64(&m, f);
	mark(kt, &m);
}

void rtf_ktrace_mark_skip(struct rtf_ktrace *kt, unsigned idx, int64_t k, int64_t l)
{
	struct mbuf m = { .n = 0 };
	m_str(&m, "rtframe skip ");
	m_i64(&m, idx);
	m_str(&m, " ");
	m_i64(&m, k);
	m_str(&m, " ");
	m_i64(&m, l);
	mark(kt, &m);
}

const char *rtf_ktrace_name(const struct rtf_ktrace *kt)
{
	return kt ? kt->name : "";
}

const char *rtf_ktrace_dir(const struct rtf_ktrace *kt)
{
	return kt ? kt->dir : "";
}

void rtf_ktrace_emergency_cleanup(void)
{
	if (cmd_restore) { /* a signal inside create_instance() */
		cmd_restore = 0;
		write_flag(record_cmd_path, "1");
	}
	if (!live)
		return;
	live = 0;
	if (live_marker_fd >= 0)
		close(live_marker_fd); /* an open file of the instance keeps it alive */
	live_marker_fd = -1;
	/* tracing must be off and no file of the instance open for rmdir to succeed;
	 * a busy instance is retried by the next rtframe start (stale-instance sweep) */
	char p[PATH_MAX + 16];
	size_t n = strlen(live_dir);
	if (n + 12 < sizeof(p)) {
		memcpy(p, live_dir, n);
		memcpy(p + n, "/tracing_on", 12);
		write_flag(p, "0");
	}
	rmdir(live_dir);
}

static int inst_write(struct rtf_ktrace *kt, const char *file, const char *val)
{
	int rc = tracefs_instance_file_write(kt->inst, file, val);
	return rc < 0 ? -(errno ? errno : EIO) : 0;
}

/* Instances named exactly rtframe-PID whose process is gone (killed with SIGKILL):
 * tracing off, removed, one line each to msg (NULL: silent). Returns how many. */
static int sweep_stale(const char *tdir, FILE *msg)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/instances", tdir);
	DIR *d = opendir(p);
	if (!d)
		return 0;
	int removed = 0;
	struct dirent *e;
	while ((e = readdir(d))) {
		int pid;
		char tail;
		if (sscanf(e->d_name, "rtframe-%d%c", &pid, &tail) != 1 || pid <= 0)
			continue;
		char q[PATH_MAX + 300], on[PATH_MAX + 320];
		snprintf(q, sizeof(q), "%s/%s", p, e->d_name);
		struct stat st;
		if (stat(q, &st) != 0 || !rtf_stale_pid_gone(pid, (int64_t)st.st_ctime))
			continue; /* a live run's instance, or ours */
		snprintf(on, sizeof(on), "%s/tracing_on", q);
		int fd = open(on, O_WRONLY | O_CLOEXEC);
		if (fd >= 0) {
			ssize_t w = write(fd, "0", 1);
			(void)w;
			close(fd);
		}
		if (rmdir(q) != 0) {
			if (msg)
				fprintf(msg, "rtframe: WARNING: cannot remove the stale ftrace instance "
					     "%s (process %d is gone): %s\n",
					e->d_name, pid, strerror(errno));
			continue;
		}
		removed++;
		if (msg)
			fprintf(msg, "rtframe: removed stale ftrace instance %s (process %d is gone)\n",
				e->d_name, pid);
	}
	closedir(d);
	return removed;
}

int rtf_ktrace_sweep_dead(FILE *msg)
{
	const char *tdir = NULL;
	/* only a mounted tracefs: a sweep never mounts one */
	if (geteuid() != 0 || !tracefs_tracing_dir_is_mounted(false, &tdir) || !tdir)
		return 0;
	return sweep_stale(tdir, msg);
}

/* The instance, made while the global option record-cmd is off; the option is put
 * back as soon as it exists. An instance takes its options from the global ones when
 * it is made, and record-cmd is a top-level option that an instance cannot set itself.
 * Made with it on, every event the instance records would have the kernel copy the
 * command names of the tasks on the next sched_switch and wake-up into the global
 * saved_cmdlines table: cold cache lines on the release path of every job, about half
 * of what the kernel trace adds to a job's release on this kind of VM (bench step 3).
 * The names are in sched_switch's and sched_waking's own fields anyway (trace-cmd
 * report learns them from there as it goes; a thread's own events before its first
 * sched_switch show as <...> or under its process's name). The option is
 * touched only when it is on, and put back only by the one who turned it off: another
 * tracer or another run that starts meanwhile finds it off and leaves it alone. Nor
 * is it touched while another rtframe run records: the kernel applies the option to
 * the enabled events of every instance when it is put back, which would give that
 * run's instance the names (and their cost) again; this run then pays it instead. */
static bool other_run_recording(const char *tdir)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/instances", tdir);
	DIR *d = opendir(p);
	if (!d)
		return false;
	bool other = false;
	struct dirent *e;
	while (!other && (e = readdir(d))) {
		int pid;
		char tail;
		other = sscanf(e->d_name, "rtframe-%d%c", &pid, &tail) == 1 && pid > 0 &&
			pid != (int)getpid() && (kill(pid, 0) == 0 || errno == EPERM);
	}
	closedir(d);
	return other;
}

static struct tracefs_instance *create_instance(const char *tdir, const char *name)
{
	char v[4] = "";
	snprintf(record_cmd_path, sizeof(record_cmd_path), "%s/options/record-cmd", tdir);
	int fd = open(record_cmd_path, O_RDONLY | O_CLOEXEC);
	if (fd >= 0) {
		ssize_t r = read(fd, v, sizeof(v) - 1);
		v[r > 0 ? r : 0] = '\0';
		close(fd);
	}
	if (v[0] == '1' && !other_run_recording(tdir)) {
		cmd_restore = 1;
		write_flag(record_cmd_path, "0");
	}
	struct tracefs_instance *inst = tracefs_instance_create(name);
	int e = errno;
	if (cmd_restore) {
		write_flag(record_cmd_path, "1");
		cmd_restore = 0;
	}
	errno = e;
	return inst;
}

static const char *const events[][2] = {
	{ "sched", "sched_switch" },      { "sched", "sched_waking" },
	{ "sched", "sched_wakeup" },      { "sched", "sched_migrate_task" },
	{ "irq", "irq_handler_entry" },   { "irq", "irq_handler_exit" },
	{ "irq", "softirq_entry" },       { "irq", "softirq_exit" },
};
#define N_EVENTS (sizeof(events) / sizeof(events[0]))

void rtf_ktrace_load(void)
{
	if (geteuid() == 0) /* as rtf_ktrace_start, which needs root first */
		(void)rtf__tracefs_error();
}

int rtf_ktrace_start(struct rtf_ktrace **out, const cpu_set_t *cpus, size_t buf_kb,
		     struct rtf_diag *diag)
{
	*out = NULL;
	if (geteuid() != 0)
		return rtf_diag_set(diag, -EPERM, NULL, 0,
				    "kernel tracing needs root (tracefs instances)");
	/* libtracefs is loaded here, on first use (tracefs_lazy.h): one that cannot be
	 * is named before anything is made */
	const char *fs_err = rtf__tracefs_error();
	if (fs_err)
		return rtf_diag_set(diag, -ELIBACC, NULL, 0, "cannot trace the kernel: %s", fs_err);
	struct rtf_ktrace *kt = calloc(1, sizeof(*kt));
	if (!kt)
		return -ENOMEM;
	kt->marker_fd = -1;
	const char *tdir = NULL;
	if (!tracefs_tracing_dir_is_mounted(false, &tdir) || !tdir) {
		/* not mounted: mount it where libtracefs looks, and unmount it at the end */
		if (tracefs_tracing_dir_is_mounted(true, &tdir) < 0 || !tdir) {
			int e = errno ? errno : ENOENT;
			free(kt);
			return rtf_diag_set(diag, -e, NULL, 0,
					    "tracefs is not mounted and cannot be mounted: %s",
					    strerror(e));
		}
		snprintf(kt->mounted, sizeof(kt->mounted), "%s", tdir);
	}
	int rc;
	char evdir[PATH_MAX];
	snprintf(evdir, sizeof(evdir), "%s/events/sched/sched_switch", tdir);
	if (access(evdir, F_OK) != 0) {
		rc = rtf_diag_set(diag, -ENOENT, NULL, 0,
				  "tracefs at %s has no sched_switch event", tdir);
		goto fail;
	}
	sweep_stale(tdir, stderr);
	snprintf(kt->name, sizeof(kt->name), "rtframe-%d", (int)getpid());
	if (tracefs_instance_exists(kt->name)) {
		struct tracefs_instance *old = tracefs_instance_create(kt->name);
		if (old) {
			tracefs_instance_destroy(old);
			tracefs_instance_free(old);
		}
	}
	kt->inst = create_instance(tdir, kt->name);
	if (!kt->inst) {
		int e = errno ? errno : EIO;
		rc = rtf_diag_set(diag, -e, NULL, 0, "cannot create ftrace instance %s: %s",
				  kt->name, strerror(e));
		goto fail;
	}
	char *d = tracefs_instance_get_dir(kt->inst);
	snprintf(kt->dir, sizeof(kt->dir), "%s", d ? d : "");
	tracefs_put_tracing_file(d);
	snprintf(live_dir, sizeof(live_dir), "%s", kt->dir);
	live = 1;

	kt->ncpus = (int)sysconf(_SC_NPROCESSORS_CONF);
	CPU_ZERO(&kt->cpus);
	if (cpus && CPU_COUNT(cpus) > 0)
		kt->cpus = *cpus;
	else
		for (int c = 0; c < kt->ncpus && c < CPU_SETSIZE; c++)
			CPU_SET(c, &kt->cpus);
	char num[32];
	/* default: 4 MiB a CPU, about 60000 sched events, several shipped runs' worth */
	snprintf(num, sizeof(num), "%zu", buf_kb ? buf_kb : (size_t)4096);
	if ((rc = inst_write(kt, "tracing_on", "0")) < 0 ||
	    (rc = inst_write(kt, "buffer_size_kb", num)) < 0 ||
	    (rc = inst_write(kt, "trace_clock", "mono")) < 0 ||
	    (rc = inst_write(kt, "options/overwrite", "0")) < 0) {
		rc = rtf_diag_set(diag, rc, NULL, 0, "cannot configure ftrace instance %s: %s",
				  kt->name, strerror(-rc));
		goto fail;
	}
	if (tracefs_instance_set_affinity_set(kt->inst, &kt->cpus, sizeof(kt->cpus)) < 0) {
		rc = rtf_diag_set(diag, -(errno ? errno : EIO), NULL, 0,
				  "cannot limit ftrace instance %s to the run's CPUs", kt->name);
		goto fail;
	}
	bool waking = false;
	for (size_t i = 0; i < N_EVENTS; i++) {
		/* sched_wakeup only where the kernel has no sched_waking: rtframe why reads
		 * either as the wake-up, and one event fewer on every wake-up path is about
		 * a third of what recording adds to a job's release (bench_trace) */
		if (strcmp(events[i][1], "sched_wakeup") == 0 && waking)
			continue;
		int en = tracefs_event_enable(kt->inst, events[i][0], events[i][1]);
		if (strcmp(events[i][1], "sched_waking") == 0)
			waking = en == 0;
		if (en < 0 && i == 0) {
			rc = rtf_diag_set(diag, -(errno ? errno : EIO), NULL, 0,
					  "cannot enable sched:sched_switch in %s", kt->name);
			goto fail;
		}
	}
	kt->marker_fd = tracefs_instance_file_open(kt->inst, "trace_marker", O_WRONLY | O_CLOEXEC);
	if (kt->marker_fd < 0) {
		rc = rtf_diag_set(diag, -(errno ? errno : EIO), NULL, 0,
				  "cannot open %s/trace_marker", kt->name);
		goto fail;
	}
	live_marker_fd = kt->marker_fd;
	if (tracefs_trace_on(kt->inst) < 0) {
		rc = rtf_diag_set(diag, -(errno ? errno : EIO), NULL, 0,
				  "cannot start ftrace instance %s", kt->name);
		goto fail;
	}
	*out = kt;
	return 0;
fail:
	rtf_ktrace_destroy(kt);
	return rc;
}

static void remove_instance(struct rtf_ktrace *kt, bool keep_fd)
{
	live = 0;
	live_marker_fd = -1;
	if (kt->marker_fd >= 0) {
		/* keep_fd: a thread that may still write markers writes to /dev/null, and
		 * the descriptor's number is never reused for another file */
		int nul = keep_fd ? open("/dev/null", O_WRONLY | O_CLOEXEC) : -1;
		if (nul >= 0) {
			dup2(nul, kt->marker_fd);
			close(nul);
		} else {
			close(kt->marker_fd);
			kt->marker_fd = -1;
		}
	}
	if (kt->inst) {
		tracefs_trace_off(kt->inst);
		tracefs_instance_destroy(kt->inst);
		tracefs_instance_free(kt->inst);
		kt->inst = NULL;
	}
	if (kt->mounted[0])
		umount2(kt->mounted, 0); /* EBUSY: another run uses it; it stays */
	kt->mounted[0] = '\0';
}

void rtf_ktrace_destroy(struct rtf_ktrace *kt)
{
	if (!kt)
		return;
	remove_instance(kt, false);
	free(kt);
}

/* Detached states stay allocated on purpose (an abandoned task thread may still
 * write its markers through them); kept reachable here so that a leak checker does not
 * report the deliberate keep as a leak. More than the slots: still kept, unlisted. */
static struct rtf_ktrace *detached_kept[16];

void rtf_ktrace_detach(struct rtf_ktrace *kt)
{
	if (!kt)
		return;
	remove_instance(kt, true); /* kt itself stays: abandoned threads read it */
	for (size_t i = 0; i < sizeof(detached_kept) / sizeof(detached_kept[0]); i++)
		if (!__atomic_load_n(&detached_kept[i], __ATOMIC_RELAXED)) {
			__atomic_store_n(&detached_kept[i], kt, __ATOMIC_RELEASE);
			break;
		}
}

/* --- trace.dat writer ----------------------------------------------------------- */

static char *slurp(const char *path, size_t *len)
{
	int fd = open(path, O_RDONLY | O_CLOEXEC);
	if (fd < 0)
		return NULL;
	size_t cap = 8192, n = 0;
	char *b = malloc(cap);
	for (;;) {
		if (!b)
			break;
		if (n == cap) {
			char *nb = realloc(b, cap *= 2);
			if (!nb) {
				free(b);
				b = NULL;
				break;
			}
			b = nb;
		}
		ssize_t r = read(fd, b + n, cap - n);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			free(b);
			b = NULL;
			break;
		}
		if (r == 0)
			break;
		n += (size_t)r;
	}
	close(fd);
	if (b)
		*len = n;
	return b;
}

struct out {
	FILE *f;
	int err;
};

static void put(struct out *o, const void *p, size_t n)
{
	if (!o->err && n && fwrite(p, 1, n, o->f) != n)
		o->err = errno ? errno : EIO;
}

static void put_u32(struct out *o, uint32_t v) { put(o, &v, 4); }
static void put_u64(struct out *o, uint64_t v) { put(o, &v, 8); }

/* "NAME\0", 8-byte size, contents of FILE */
static void put_file(struct out *o, const char *tag, const char *path, int sz4)
{
	size_t n = 0;
	char *b = slurp(path, &n);
	if (!b) {
		n = 0;
		if (tag) /* a header the reader needs: fail rather than write a broken file */
			o->err = errno ? errno : ENOENT;
	}
	if (tag)
		put(o, tag, strlen(tag) + 1);
	if (sz4)
		put_u32(o, (uint32_t)n);
	else
		put_u64(o, n);
	put(o, b, n);
	free(b);
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* every events/SYSTEM/EVENT/format of a system (sorted), or only the named events */
static void put_system_formats(struct out *o, const char *tdir, const char *sys)
{
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/events/%s", tdir, sys);
	char **names = NULL;
	size_t n = 0;
	if (strcmp(sys, "ftrace") == 0) {
		DIR *d = opendir(p);
		struct dirent *e;
		while (d && (e = readdir(d))) {
			char f[PATH_MAX + 300];
			snprintf(f, sizeof(f), "%s/%s/format", p, e->d_name);
			if (e->d_name[0] == '.' || access(f, R_OK) != 0)
				continue;
			char **nn = realloc(names, (n + 1) * sizeof(*nn));
			if (!nn)
				break;
			names = nn;
			names[n++] = strdup(e->d_name);
		}
		if (d)
			closedir(d);
	} else {
		for (size_t i = 0; i < N_EVENTS; i++) {
			char f[PATH_MAX + 64];
			snprintf(f, sizeof(f), "%s/%s/format", p, events[i][1]);
			if (strcmp(events[i][0], sys) != 0 || access(f, R_OK) != 0)
				continue;
			char **nn = realloc(names, (n + 1) * sizeof(*nn));
			if (!nn)
				break;
			names = nn;
			names[n++] = strdup(events[i][1]);
		}
	}
	size_t ok = 0;
	for (size_t i = 0; i < n; i++)
		ok += names[i] != NULL;
	if (ok < n)
		o->err = ENOMEM;
	if (names)
		qsort(names, n, sizeof(*names), cmp_str);
	put_u32(o, (uint32_t)n);
	for (size_t i = 0; i < n; i++) {
		char f[PATH_MAX + 300];
		snprintf(f, sizeof(f), "%s/%s/format", p, names[i] ? names[i] : "");
		put_file(o, NULL, f, 0);
		free(names[i]);
	}
	free(names);
}

static uint64_t stat_field(const char *stats, const char *key)
{
	const char *p = stats ? strstr(stats, key) : NULL;
	return p ? strtoull(p + strlen(key), NULL, 10) : 0;
}

void rtf_ktrace_note_own(struct rtf_ktrace *kt, pid_t tid, const char *comm)
{
	if (!kt || tid <= 0 || kt->n_own >= RTF_KTRACE_OWN_NOTES)
		return;
	kt->own[kt->n_own].tid = tid;
	snprintf(kt->own[kt->n_own].comm, sizeof(kt->own[kt->n_own].comm), "%s", comm);
	kt->n_own++;
}

static void mark_own(struct rtf_ktrace *kt, long tid, const char *comm)
{
	struct mbuf m = { .n = 0 };
	m_str(&m, "rtframe own ");
	m_i64(&m, tid);
	m_str(&m, " ");
	m_str(&m, comm[0] ? comm : "?");
	mark(kt, &m);
}

/* Real-time threads of the machine, and every thread of this process, as markers (the
 * reader names their policy, and this process's threads as rtframe's own). */
static void mark_threads(struct rtf_ktrace *kt)
{
	/* markers are recorded only from the instance's CPUs: write them from there */
	cpu_set_t saved;
	bool moved = sched_getaffinity(0, sizeof(saved), &saved) == 0 &&
		     sched_setaffinity(0, sizeof(kt->cpus), &kt->cpus) == 0;
	const int self = (int)getpid();
	bool noted_seen[RTF_KTRACE_OWN_NOTES] = { false };
	DIR *d = opendir("/proc");
	struct dirent *e;
	while (d && (e = readdir(d))) {
		if (e->d_name[0] < '0' || e->d_name[0] > '9')
			continue;
		const bool own = atoi(e->d_name) == self;
		char p[300];
		snprintf(p, sizeof(p), "/proc/%s/task", e->d_name);
		DIR *td = opendir(p);
		struct dirent *te;
		while (td && (te = readdir(td))) {
			if (te->d_name[0] < '0' || te->d_name[0] > '9')
				continue;
			int tid = atoi(te->d_name);
			int pol = sched_getscheduler(tid);
			bool rt = pol == SCHED_FIFO || pol == SCHED_RR || pol == 6 /* SCHED_DEADLINE */;
			if (!rt && !own)
				continue;
			char cp[600], comm[32] = "";
			snprintf(cp, sizeof(cp), "/proc/%s/task/%s/comm", e->d_name, te->d_name);
			FILE *f = fopen(cp, "r");
			if (f) {
				if (fgets(comm, sizeof(comm), f))
					comm[strcspn(comm, "\n")] = '\0';
				fclose(f);
			}
			for (char *c = comm; *c; c++)
				if (*c == ' ')
					*c = '_';
			if (own) {
				mark_own(kt, tid, comm);
				for (unsigned i = 0; i < kt->n_own; i++)
					noted_seen[i] |= kt->own[i].tid == tid;
			}
			if (!rt)
				continue;
			struct sched_param sp = { 0 };
			sched_getparam(tid, &sp);
			struct mbuf m = { .n = 0 };
			m_str(&m, "rtframe rt ");
			m_i64(&m, tid);
			m_str(&m, pol == SCHED_FIFO ? " SCHED_FIFO " : pol == SCHED_RR ? " SCHED_RR "
										 : " SCHED_DEADLINE ");
			m_i64(&m, sp.sched_priority);
			m_str(&m, " ");
			m_str(&m, comm[0] ? comm : "?");
			mark(kt, &m);
		}
		if (td)
			closedir(td);
	}
	if (d)
		closedir(d);
	for (unsigned i = 0; i < kt->n_own; i++) /* the noted ones that have ended */
		if (!noted_seen[i])
			mark_own(kt, kt->own[i].tid, kt->own[i].comm);
	if (moved)
		sched_setaffinity(0, sizeof(saved), &saved);
}

int rtf_ktrace_finish(struct rtf_ktrace *kt, const char *path, struct rtf_ktrace_stats *st,
		      struct rtf_diag *diag)
{
	memset(st, 0, sizeof(*st));
	mark_threads(kt);
	tracefs_trace_off(kt->inst);
	const char *tdir = tracefs_tracing_dir();
	long psz = sysconf(_SC_PAGESIZE);
	struct rtf__outfile of;
	int oe = rtf__outfile_open(&of, path);
	if (oe < 0)
		return rtf_diag_set(diag, oe, path, 0, "cannot create: %s", strerror(-oe));
	struct out o = { .f = of.f };
	char p[PATH_MAX];
	const char magic[] = { 0x17, 0x08, 0x44, 't', 'r', 'a', 'c', 'i', 'n', 'g' };
	put(&o, magic, sizeof(magic));
	put(&o, "6", 2);
	uint8_t endian = 0, lsize = (uint8_t)sizeof(long);
	put(&o, &endian, 1);
	put(&o, &lsize, 1);
	put_u32(&o, (uint32_t)psz);
	snprintf(p, sizeof(p), "%s/events/header_page", tdir);
	put_file(&o, "header_page", p, 0);
	snprintf(p, sizeof(p), "%s/events/header_event", tdir);
	put_file(&o, "header_event", p, 0);
	put_system_formats(&o, tdir, "ftrace");
	put_u32(&o, 2); /* event systems */
	put(&o, "sched", 6);
	put_system_formats(&o, tdir, "sched");
	put(&o, "irq", 4);
	put_system_formats(&o, tdir, "irq");
	put_u32(&o, 0); /* kallsyms: none (no function tracing) */
	put_u32(&o, 0); /* printk formats: none */
	snprintf(p, sizeof(p), "%s/saved_cmdlines", tdir);
	put_file(&o, NULL, p, 0);
	put_u32(&o, (uint32_t)kt->ncpus);
	put(&o, "flyrecord", 10);
	long table = ftell(o.f);
	for (int c = 0; c < kt->ncpus; c++) {
		put_u64(&o, 0);
		put_u64(&o, 0);
	}
	uint64_t *off = calloc((size_t)kt->ncpus * 2, sizeof(*off));
	char *page = malloc((size_t)psz);
	if (!off || !page)
		o.err = ENOMEM;
	int cpus_failed = 0;
	for (int c = 0; c < kt->ncpus && !o.err; c++) {
		long pos = ftell(o.f);
		long pad = (psz - pos % psz) % psz;
		for (long i = 0; i < pad; i++)
			put(&o, "", 1);
		off[2 * c] = (uint64_t)(pos + pad);
		if (c >= CPU_SETSIZE || !CPU_ISSET(c, &kt->cpus))
			continue;
		snprintf(p, sizeof(p), "per_cpu/cpu%d/stats", c);
		char *stats = tracefs_instance_file_read(kt->inst, p, NULL);
		st->lost += stat_field(stats, "overrun:") + stat_field(stats, "dropped events:");
		st->events += stat_field(stats, "entries:");
		free(stats);
		snprintf(p, sizeof(p), "per_cpu/cpu%d/trace_pipe_raw", c);
		int rfd = tracefs_instance_file_open(kt->inst, p, O_RDONLY | O_NONBLOCK);
		if (rfd < 0) {
			cpus_failed++;
			continue;
		}
		for (;;) {
			ssize_t r = read(rfd, page, (size_t)psz);
			if (r < 0 && errno == EINTR)
				continue;
			if (r <= 0)
				break;
			/* a partial page is zero-padded: the page header's commit says how much
			 * of it holds events, and the reader maps whole pages */
			if (r < psz)
				memset(page + r, 0, (size_t)(psz - r));
			put(&o, page, (size_t)psz);
			off[2 * c + 1] += (uint64_t)psz;
		}
		close(rfd);
	}
	free(page);
	if (!o.err && fseek(o.f, table, SEEK_SET) == 0) {
		for (int c = 0; c < kt->ncpus; c++) {
			put_u64(&o, off[2 * c]);
			put_u64(&o, off[2 * c + 1]);
			st->bytes += off[2 * c + 1];
		}
	}
	free(off);
	if ((oe = rtf__outfile_close(&of, -o.err)) < 0)
		return rtf_diag_set(diag, oe, path, 0, "cannot write the kernel trace: %s",
				    strerror(-oe));
	st->complete = st->lost == 0 && cpus_failed == 0;
	return 0;
}

#else /* built without libtracefs */

struct rtf_ktrace {
	int unused;
};

int rtf_ktrace_start(struct rtf_ktrace **out, const cpu_set_t *cpus, size_t buf_kb,
		     struct rtf_diag *diag)
{
	*out = NULL;
	return rtf_diag_set(diag, -ENOTSUP, NULL, 0,
			    "this rtframe was built without libtracefs (-Dkernel_trace)");
}
void rtf_ktrace_load(void) { }
const char *rtf_ktrace_name(const struct rtf_ktrace *kt) { return ""; }
const char *rtf_ktrace_dir(const struct rtf_ktrace *kt) { return ""; }
int rtf_ktrace_sweep_dead(FILE *msg) { return 0; }
void rtf_ktrace_mark_t0(struct rtf_ktrace *kt, int64_t t0) { }
void rtf_ktrace_mark_task(struct rtf_ktrace *kt, unsigned idx, const char *name) { }
void rtf_ktrace_mark_job(struct rtf_ktrace *kt, unsigned idx, int64_t k, int64_t l, int64_t s,
			 int64_t f) { }
void rtf_ktrace_mark_skip(struct rtf_ktrace *kt, unsigned idx, int64_t k, int64_t l) { }
void rtf_ktrace_note_own(struct rtf_ktrace *kt, pid_t tid, const char *comm) { }
int rtf_ktrace_finish(struct rtf_ktrace *kt, const char *path, struct rtf_ktrace_stats *st,
		      struct rtf_diag *diag)
{
	memset(st, 0, sizeof(*st));
	return -ENOTSUP;
}
void rtf_ktrace_destroy(struct rtf_ktrace *kt) { }
void rtf_ktrace_detach(struct rtf_ktrace *kt) { }
void rtf_ktrace_emergency_cleanup(void) { }
#endif
