/* record_csv.c - writing instance records as CSV, fast (rtf_recset_write_csv).
 *
 * Every line is formatted by hand into one large buffer (integers in groups of
 * eight digits, each group two digits at a time from a table; task names copied
 * with their precomputed lengths; no printf per field), and each full buffer is
 * handed to stdio in one fwrite, which for a buffer this large is one write(2) of
 * it; a regular file is handed to writeback every 2 MiB on the way. The bytes are exactly those of
 * rtf_record_csv_write() ("%s,%" PRId64 ... ",%d\n") for every record, header first,
 * with ",wait_ns,preemptions" appended to the header and every line when the set
 * has those columns (rs->sched_cols). Compact records (rs->jrec) give the same
 * lines as the full records with the same eight fields.
 * Guarantee: 0 when every byte reached out (flushed), else -errno (short writes
 * included); on error the output may hold a prefix of the CSV.
 */
#include "rtf_record.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define BUF_SIZE ((size_t)1 << 20)
#define INT_MAX_CHARS 20 /* "-9223372036854775808" */

static const char digits2[201] =
	"00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	"40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	"8081828384858687888990919293949596979899";

/* Exactly four digits of v < 10000 at p (leading zeros kept). */
static inline char *put4(char *p, unsigned v)
{
	unsigned a = v / 100, b = v % 100;
	memcpy(p, &digits2[2 * a], 2);
	memcpy(p + 2, &digits2[2 * b], 2);
	return p + 4;
}

/* Exactly eight digits of v < 100000000: two independent halves. */
static inline char *put8(char *p, uint32_t v)
{
	put4(p, v / 10000);
	return put4(p + 4, v % 10000);
}

/* v < 10000 without leading zeros. */
static inline char *put_var4(char *p, unsigned v)
{
	if (v < 10) {
		*p = (char)('0' + v);
		return p + 1;
	}
	if (v < 100) {
		memcpy(p, &digits2[2 * v], 2);
		return p + 2;
	}
	if (v < 1000) {
		*p = (char)('0' + v / 100);
		memcpy(p + 1, &digits2[2 * (v % 100)], 2);
		return p + 3;
	}
	return put4(p, v);
}

/* v < 100000000 without leading zeros. */
static inline char *put_var8(char *p, uint32_t v)
{
	if (v < 10000)
		return put_var4(p, v);
	p = put_var4(p, v / 10000);
	return put4(p, v % 10000);
}

/* Decimal of v at p (as printf's PRId64); returns the end. The value is cut into
 * groups of eight digits, each formatted with 32-bit arithmetic. */
static inline char *put_i64(char *p, int64_t v)
{
	uint64_t u = (uint64_t)v;
	if (v < 0) {
		*p++ = '-';
		u = 0 - u;
	}
	if (u < 100000000)
		return put_var8(p, (uint32_t)u);
	if (u < UINT64_C(10000000000000000)) {
		p = put_var8(p, (uint32_t)(u / 100000000));
		return put8(p, (uint32_t)(u % 100000000));
	}
	uint64_t hi = u / 100000000; /* >= 10^8, < 1.9 * 10^11 */
	p = put_var4(p, (unsigned)(hi / 100000000)); /* < 1845 */
	p = put8(p, (uint32_t)(hi % 100000000));
	return put8(p, (uint32_t)(u % 100000000));
}

/* Writing a regular file, the part written so far is handed to the kernel's
 * writeback every WRITEBACK_BYTES (sync_file_range without waiting), so the disk
 * writes while the rest is formatted and the caller's fsync finds little left. A
 * hint only: the bytes written and the errors reported are the same without it. */
#define WRITEBACK_BYTES ((size_t)2 << 20)

/* A regular file open for writing without O_APPEND: its descriptor, else -1. */
static int regular_fd(FILE *out)
{
	int fd = fileno(out);
	struct stat st;
	if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
		return -1;
	int fl = fcntl(fd, F_GETFL);
	return fl >= 0 && !(fl & O_APPEND) ? fd : -1;
}

/* Where formatted bytes go: through stdio (f), or by pwrite at `at` (f NULL). */
struct sink {
	FILE *f;
	int fd;                 /* pwrite's descriptor, or (with f) for writeback, -1 none */
	off_t at;
	size_t unhinted;        /* bytes written since the last writeback hint */
};

static int sink_put(struct sink *k, const char *buf, size_t n)
{
	if (!n)
		return 0;
	if (k->f) {
		if (fwrite(buf, 1, n, k->f) != n)
			return -(errno ? errno : EIO);
	} else {
		for (size_t done = 0; done < n;) {
			ssize_t w = pwrite(k->fd, buf + done, n - done, k->at);
			if (w < 0 && errno == EINTR)
				continue;
			if (w <= 0)
				return -(w < 0 && errno ? errno : EIO);
			done += (size_t)w;
			k->at += w;
		}
	}
	if ((k->unhinted += n) >= WRITEBACK_BYTES && k->fd >= 0) {
		k->unhinted = 0;
		if (!k->f || fflush(k->f) == 0)
			(void)sync_file_range(k->fd, 0, 0, SYNC_FILE_RANGE_WRITE);
	}
	return 0;
}

/* The eight fixed columns of a line (name,job,l,s,f,c,d,cpu), no newline. */
static inline char *put_head(char *p, char *const *tasks, const size_t *len,
			     const struct rtf_jobhead *r)
{
	size_t n = len[r->task];
	memcpy(p, tasks[r->task], n);
	p += n;
	*p++ = ',';
	p = put_i64(p, r->job);
	*p++ = ',';
	p = put_i64(p, r->arrival_ns);
	*p++ = ',';
	p = put_i64(p, r->start_ns);
	*p++ = ',';
	p = put_i64(p, r->end_ns);
	*p++ = ',';
	p = put_i64(p, r->exec_ns);
	*p++ = ',';
	p = put_i64(p, r->deadline_ns);
	*p++ = ',';
	return put_i64(p, r->cpu);
}

/* What one write of the CSV needs: the task names' lengths, the longest line. */
struct csv_shape {
	const struct rtf_recset *rs;
	size_t *len;
	size_t line, cap;
	unsigned n_origin;
};

/* The header line at p; returns its end. */
static char *put_header(char *p, const struct csv_shape *c)
{
	if (c->rs->sched_cols) {
		static const char hdr[] = RTF_CSV_HEADER "," RTF_CSV_SCHED_COLS;
		memcpy(p, hdr, sizeof(hdr) - 1);
		p += sizeof(hdr) - 1;
	} else {
		memcpy(p, RTF_CSV_HEADER, sizeof(RTF_CSV_HEADER) - 1);
		p += sizeof(RTF_CSV_HEADER) - 1;
	}
	if (c->n_origin) {
		static const char col[] = "," RTF_CSV_ORIGIN_COL;
		memcpy(p, col, sizeof(col) - 1);
		p += sizeof(col) - 1;
	}
	*p++ = '\n';
	return p;
}

/* The lines of records [a, b) into k (the header first when asked), through one
 * buffer of c->cap bytes. */
static int put_rows(const struct csv_shape *c, bool header, size_t a, size_t b, struct sink *k)
{
	const struct rtf_recset *rs = c->rs;
	char *buf = malloc(c->cap);
	if (!buf)
		return -ENOMEM;
	int rc = 0;
	char *p = header ? put_header(buf, c) : buf;
	for (size_t i = a; i < b && rc == 0; i++) {
		if ((size_t)(buf + c->cap - p) < c->line) {
			rc = sink_put(k, buf, (size_t)(p - buf));
			p = buf;
		}
		struct rtf_jobhead head;
		rtf_recset_head(rs, i, &head);
		p = put_head(p, rs->tasks, c->len, &head);
		const struct rtf_record *r = rs->jrec ? NULL : &rs->rec[i]; /* compact: 8 only */
		if (r && rs->sched_cols) {
			*p++ = ',';
			p = put_i64(p, r->wait_ns);
			*p++ = ',';
			p = put_i64(p, r->preemptions);
		}
		for (unsigned o = 0; r && o < c->n_origin; o++) {
			*p++ = o ? ';' : ',';
			p = put_i64(p, r->origin_ns[o]);
		}
		*p++ = '\n';
	}
	if (rc == 0)
		rc = sink_put(k, buf, (size_t)(p - buf));
	free(buf);
	return rc;
}

/* ---- two parts at once -------------------------------------------------------- *
 * A large set of eight-column lines going to a regular file is cut in two at a
 * record: the second part is formatted on a thread of its own and written by pwrite
 * at its place in the file, the byte offset that the header and the first part's
 * lines add up to (counted digit by digit, as put_i64 writes them); the first part
 * is formatted here at the same time. The file ends up with exactly the bytes of
 * one pass, and the stream's position at its end. */
#define PARALLEL_MIN ((size_t)1 << 18) /* records; fewer go in one pass */

/* Decimal digits of u (put_i64's count). */
static inline size_t ndig_u64(uint64_t u)
{
	static const uint64_t pow10[20] = {
		1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL, 10000000ULL,
		100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL,
		1000000000000ULL, 10000000000000ULL, 100000000000000ULL,
		1000000000000000ULL, 10000000000000000ULL, 100000000000000000ULL,
		1000000000000000000ULL, 10000000000000000000ULL
	};
	unsigned bits = 64 - (unsigned)__builtin_clzll(u | 1);
	unsigned d = (bits * 1233) >> 12; /* floor(bits log10 2): u >= 10^d or d is one less */
	return d + (u >= pow10[d]) + (u == 0);
}

static inline size_t ndig_i64(int64_t v)
{
	return v < 0 ? 1 + ndig_u64(0 - (uint64_t)v) : ndig_u64((uint64_t)v);
}

/* Bytes of the lines of records [a, b) (eight columns each). */
static off_t rows_bytes(const struct csv_shape *c, size_t a, size_t b)
{
	const struct rtf_recset *rs = c->rs;
	off_t sum = 0;
	for (size_t i = a; i < b; i++) {
		struct rtf_jobhead h;
		rtf_recset_head(rs, i, &h);
		sum += (off_t)(c->len[h.task] + 8 + ndig_i64(h.job) + ndig_i64(h.arrival_ns) +
			       ndig_i64(h.start_ns) + ndig_i64(h.end_ns) + ndig_i64(h.exec_ns) +
			       ndig_i64(h.deadline_ns) + ndig_i64(h.cpu));
	}
	return sum;
}

struct part {
	const struct csv_shape *c;
	size_t a, b, mid;       /* this part's records; the first part's end */
	struct sink k;          /* k.at: where the first part starts */
	off_t header;           /* the header's bytes */
	int rc;
	pthread_t th;
};

static void *second_part(void *arg)
{
	struct part *p = arg;
	p->k.at += p->header + rows_bytes(p->c, 0, p->mid);
	p->rc = put_rows(p->c, false, p->a, p->b, &p->k);
	return NULL;
}

static int put_two_parts(const struct csv_shape *c, FILE *out, int fd)
{
	const off_t base = ftello(out); /* flushed: the stream's position is the fd's */
	if (base < 0)
		return -(errno ? errno : EIO);
	char hbuf[256];
	const size_t mid = c->rs->n / 2;
	struct part two = { .c = c, .a = mid, .b = c->rs->n, .mid = mid,
			    .k = { .fd = fd, .at = base },
			    .header = (off_t)(put_header(hbuf, c) - hbuf) };
	const bool threaded = pthread_create(&two.th, NULL, second_part, &two) == 0;
	struct sink one = { .fd = fd, .at = base };
	int rc = put_rows(c, true, 0, mid, &one);
	if (threaded)
		pthread_join(two.th, NULL);
	else
		second_part(&two);
	if (rc == 0)
		rc = two.rc;
	if (rc == 0 && fseeko(out, two.k.at, SEEK_SET) != 0)
		rc = -(errno ? errno : EIO);
	return rc;
}

int rtf_recset_write_csv(const struct rtf_recset *rs, FILE *out)
{
	struct csv_shape c = { .rs = rs, .len = calloc(rs->n_tasks ? rs->n_tasks : 1, sizeof(size_t)) };
	if (!c.len)
		return -ENOMEM;
	size_t longest = 0;
	for (unsigned t = 0; t < rs->n_tasks; t++) {
		c.len[t] = strlen(rs->tasks[t]);
		if (c.len[t] > longest)
			longest = c.len[t];
	}
	/* one line at most: name, 9 integers (7, and wait_ns,preemptions when the set
	 * has them) and their separators */
	c.n_origin = rs->n_origin < RTF_RECORD_ORIGINS ? rs->n_origin : RTF_RECORD_ORIGINS;
	c.line = longest + (9 + c.n_origin) * (INT_MAX_CHARS + 1) + 12 + 1;
	c.cap = c.line > BUF_SIZE / 2 ? 2 * c.line : BUF_SIZE;
	const int fd = regular_fd(out);
	int rc;
	if (fd >= 0 && rs->n >= PARALLEL_MIN && !rs->sched_cols && !c.n_origin &&
	    fflush(out) == 0)
		rc = put_two_parts(&c, out, fd);
	else
		rc = put_rows(&c, true, 0, rs->n, &(struct sink){ .f = out, .fd = fd });
	free(c.len);
	if (rc == 0 && (fflush(out) != 0 || ferror(out)))
		rc = -(errno ? errno : EIO);
	return rc;
}
