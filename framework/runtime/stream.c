/* stream.c - job records reach the run directory while the run runs.
 *
 * A non-real-time writer thread (created SCHED_OTHER with explicit attributes, the
 * stop signals blocked) wakes every RTF_RUN_STREAM_PERIOD_NS and, for every task,
 * appends the records its thread published since the last pass to RTF_RUN_STREAM
 * in the run directory: instances.csv's header and columns (the origin_ns column
 * too when the set has chains, so a recovered run keeps its measured chains), the
 * tasks' rows interleaved, each task's rows in job order.
 *
 * The per-task record buffer is the ring between the two: a single-producer log
 * sized before the run and never wrapped or overwritten, whose count n the task's
 * thread stores with release ordering after writing record n - 1 (run_thread.c).
 * The writer loads n with acquire ordering and reads only records below it, so it
 * never sees a half-written record, and the producer never waits for the writer:
 * the job path is exactly what it was, no allocation, lock or syscall is added to
 * it. All formatting, allocation and write(2) happen on the writer thread.
 *
 * Durability: after a pass that appended, the writer thread calls fdatasync when
 * RTF_RUN_STREAM_SYNC_NS have passed since the last one (rtf__run_stream_sync_due),
 * and once more when the stream is closed; the directory is synced once after the
 * file is created, so the file itself survives. fdatasync runs on the writer
 * thread only (or on the main thread at close), never on a task's thread, and the
 * task threads never wait for the writer.
 *
 * Guarantees: every record is written at most once, in its task's job order; a
 * process killed with SIGKILL leaves in the file every record of the passes that
 * completed (the kernel keeps a dead process's writes), so at most the last
 * period's records are missing; a power loss (or a kernel crash) loses at most
 * the records appended in the last RTF_RUN_STREAM_SYNC_NS + RTF_RUN_STREAM_PERIOD_NS
 * (the file system's own journalling decides the rest); a kill during a write can
 * leave a last line without its newline, which readers drop (rtframe recover keeps
 * complete lines only). A write or sync error stops streaming for the run and is
 * reported by rtf_run_stream_stop; the run's own instances.csv does not depend on
 * the stream. A completed run removes the file after summary.json is committed.
 */
#include "run_priv.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "rtf_core.h"

struct run_stream {
	int fd;
	pthread_t th;
	bool created;
	/* quit and its wake-up: between the writer and the main thread only */
	pthread_mutex_t mu;
	pthread_cond_t cv;
	bool quit;
	size_t *done;           /* per task: records already written */
	char *buf;
	size_t cap;
	int err;                /* first write or sync error (-errno), 0 none */
	unsigned n_origin;      /* origin stamps per row (the run's chains with stamps) */
	bool dirty;             /* bytes appended since the last fdatasync */
	int64_t synced_ns;      /* the last fdatasync (or the file's creation) */
	int64_t opened_ns;      /* the file's creation */
	/* the writer thread's periodic syncs and the first one's instant (for
	 * rtf__run_stream_syncs; stores release, loads acquire) */
	_Atomic uint64_t syncs;
	_Atomic int64_t first_sync_ns;
};

bool rtf__run_stream_sync_due(int64_t now_ns, int64_t synced_ns, bool dirty)
{
	return dirty && now_ns - synced_ns >= RTF_RUN_STREAM_SYNC_NS;
}

/* Make what was appended durable (writer thread, or main thread at close). */
static void stream_sync(struct run_stream *s, int64_t now_ns)
{
	if (!s->dirty || s->err)
		return;
	while (fdatasync(s->fd) < 0) {
		if (errno == EINTR)
			continue;
		/* a file system without sync (EINVAL) keeps what it keeps: not an error */
		if (errno != EINVAL && errno != EROFS)
			s->err = -errno;
		break;
	}
	s->dirty = false;
	s->synced_ns = now_ns;
}

static int write_all(int fd, const char *p, size_t n)
{
	while (n > 0) {
		ssize_t w = write(fd, p, n);
		if (w < 0) {
			if (errno == EINTR)
				continue;
			return -errno;
		}
		p += w;
		n -= (size_t)w;
	}
	return 0;
}

/* One pass: format every task's new records into the buffer, one write. */
static void stream_pass(struct run *r, struct run_stream *s)
{
	if (s->err)
		return;
	size_t used = 0;
	for (unsigned i = 0; i < r->n; i++) {
		struct run_task *rt = &r->t[i];
		if (!rt->rec)
			continue;
		size_t n = atomic_load_explicit(&rt->n, memory_order_acquire);
		size_t name = strlen(rt->task->name);
		for (size_t j = s->done[i]; j < n; j++) {
			size_t need = used + name + (10 + RTF_RECORD_ORIGINS) * 22 + 2;
			if (need > s->cap) {
				size_t cap = s->cap ? s->cap : 65536;
				while (cap < need)
					cap *= 2;
				char *b = realloc(s->buf, cap);
				if (!b) {
					s->err = -ENOMEM;
					return;
				}
				s->buf = b;
				s->cap = cap;
			}
			const struct rtf_record *x = &rt->rec[j];
			int w = snprintf(s->buf + used, s->cap - used,
					 "%s,%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64
					 ",%" PRId64 ",%d,%" PRId64 ",%" PRId64,
					 rt->task->name, x->job, x->arrival_ns, x->start_ns, x->end_ns,
					 x->exec_ns, x->deadline_ns, (int)x->cpu, x->wait_ns,
					 x->preemptions);
			/* origin_ns: the stamps joined by ';', as instances.csv has them */
			for (unsigned c = 0; w >= 0 && c < s->n_origin; c++) {
				size_t at = used + (size_t)w;
				int k = at < s->cap ? snprintf(s->buf + at, s->cap - at, "%c%" PRId64,
							       c ? ';' : ',', x->origin_ns[c])
						    : -1;
				w = k < 0 ? -1 : w + k;
			}
			if (w >= 0 && used + (size_t)w + 1 < s->cap) {
				s->buf[used + (size_t)w] = '\n';
				w++;
			} else {
				w = -1;
			}
			if (w < 0 || (size_t)w >= s->cap - used) {
				s->err = -EOVERFLOW;
				return;
			}
			used += (size_t)w;
		}
		s->done[i] = n;
	}
	if (used) {
		s->err = write_all(s->fd, s->buf, used);
		s->dirty = true;
	}
}

static void *stream_main(void *arg)
{
	struct run *r = arg;
	struct run_stream *s = r->stream;
	pthread_setname_np(pthread_self(), "rtf-stream");
	atomic_store(&r->stream_tid, rtf_gettid());
	int64_t next = rtf_now_ns();
	pthread_mutex_lock(&s->mu);
	while (!s->quit) {
		next += RTF_RUN_STREAM_PERIOD_NS;
		struct timespec ts = rtf_ns_to_ts(next);
		while (!s->quit && pthread_cond_timedwait(&s->cv, &s->mu, &ts) == 0)
			;
		if (s->quit)
			break;
		pthread_mutex_unlock(&s->mu);
		stream_pass(r, s);
		int64_t now = rtf_now_ns();
		if (rtf__run_stream_sync_due(now, s->synced_ns, s->dirty)) {
			stream_sync(s, now);
			if (atomic_load_explicit(&s->syncs, memory_order_relaxed) == 0)
				atomic_store_explicit(&s->first_sync_ns, now, memory_order_relaxed);
			atomic_fetch_add_explicit(&s->syncs, 1, memory_order_release);
		}
		pthread_mutex_lock(&s->mu);
	}
	pthread_mutex_unlock(&s->mu);
	return NULL;
}

int rtf_run_stream_open(struct run *r, int dir_fd)
{
	struct run_stream *s = calloc(1, sizeof(*s));
	size_t *done = calloc(r->n ? r->n : 1, sizeof(*done));
	if (!s || !done) {
		free(s);
		free(done);
		return -ENOMEM;
	}
	/* a stale stream (a planted symlink too) is replaced, never followed */
	if (unlinkat(dir_fd, RTF_RUN_STREAM, 0) < 0 && errno != ENOENT) {
		int e = -errno;
		free(s);
		free(done);
		return e;
	}
	s->fd = openat(dir_fd, RTF_RUN_STREAM,
		       O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC | O_APPEND, 0644);
	if (s->fd < 0) {
		int e = -errno;
		free(s);
		free(done);
		return e;
	}
	fchmod(s->fd, 0644);
	s->done = done;
	s->n_origin = r->n_origin < RTF_RECORD_ORIGINS ? r->n_origin : RTF_RECORD_ORIGINS;
	static const char hdr[] = RTF_CSV_HEADER "," RTF_CSV_SCHED_COLS;
	static const char ocol[] = "," RTF_CSV_ORIGIN_COL;
	int rc = write_all(s->fd, hdr, sizeof(hdr) - 1);
	if (rc == 0 && s->n_origin)
		rc = write_all(s->fd, ocol, sizeof(ocol) - 1);
	if (rc == 0)
		rc = write_all(s->fd, "\n", 1);
	/* the file and its header durable before the run: a power loss keeps the file */
	if (rc == 0 && fdatasync(s->fd) == 0)
		fsync(dir_fd);
	s->synced_ns = s->opened_ns = rtf_now_ns();
	atomic_init(&s->syncs, 0);
	atomic_init(&s->first_sync_ns, -1);
	if (rc < 0) {
		close(s->fd);
		unlinkat(dir_fd, RTF_RUN_STREAM, 0);
		free(s);
		free(done);
		return rc;
	}
	pthread_mutex_init(&s->mu, NULL);
	pthread_condattr_t ca;
	pthread_condattr_init(&ca);
	pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
	pthread_cond_init(&s->cv, &ca);
	pthread_condattr_destroy(&ca);
	r->stream = s;
	return 0;
}

int rtf_run_stream_start(struct run *r)
{
	struct run_stream *s = r->stream;
	if (!s || s->created)
		return 0;
	sigset_t block, old;
	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGTERM);
	sigaddset(&block, SIGHUP);
	sigaddset(&block, SIGQUIT);
	pthread_sigmask(SIG_BLOCK, &block, &old);
	pthread_attr_t at;
	pthread_attr_init(&at);
	pthread_attr_setinheritsched(&at, PTHREAD_EXPLICIT_SCHED);
	pthread_attr_setschedpolicy(&at, SCHED_OTHER);
	struct sched_param sp = { .sched_priority = 0 };
	pthread_attr_setschedparam(&at, &sp);
	pthread_attr_setstacksize(&at, 256 * 1024);
	int rc = -pthread_create(&s->th, &at, stream_main, r);
	pthread_attr_destroy(&at);
	pthread_sigmask(SIG_SETMASK, &old, NULL);
	s->created = rc == 0;
	return rc;
}

int rtf_run_stream_affinity(struct run *r, const cpu_set_t *cpus)
{
	struct run_stream *s = r->stream;
	if (!s || !s->created)
		return 0;
	return -pthread_setaffinity_np(s->th, sizeof(*cpus), cpus);
}

uint64_t rtf__run_stream_syncs(struct run *r, int64_t *first_after_open_ns)
{
	struct run_stream *s = r->stream;
	if (!s) {
		if (first_after_open_ns)
			*first_after_open_ns = -1;
		return 0;
	}
	uint64_t n = atomic_load_explicit(&s->syncs, memory_order_acquire);
	if (first_after_open_ns)
		*first_after_open_ns =
			n ? atomic_load_explicit(&s->first_sync_ns, memory_order_relaxed) -
				    s->opened_ns
			  : -1;
	return n;
}

int rtf_run_stream_stop(struct run *r)
{
	struct run_stream *s = r->stream;
	if (!s)
		return 0;
	if (s->created) {
		pthread_mutex_lock(&s->mu);
		s->quit = true;
		pthread_cond_signal(&s->cv);
		pthread_mutex_unlock(&s->mu);
		pthread_join(s->th, NULL);
		s->created = false;
	}
	stream_pass(r, s); /* whatever the last pass of the thread missed */
	stream_sync(s, rtf_now_ns()); /* and all of it durable */
	int rc = s->err;
	close(s->fd);
	pthread_mutex_destroy(&s->mu);
	pthread_cond_destroy(&s->cv);
	free(s->buf);
	free(s->done);
	free(s);
	r->stream = NULL;
	return rc;
}
