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
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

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

static int writeback_fd(FILE *out)
{
	int fd = fileno(out);
	struct stat st;
	return fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) ? fd : -1;
}

static void writeback_hint(FILE *out, int fd)
{
	if (fd >= 0 && fflush(out) == 0)
		(void)sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
}

static int flush_buf(FILE *out, const char *buf, size_t n)
{
	if (n && fwrite(buf, 1, n, out) != n)
		return -(errno ? errno : EIO);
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

int rtf_recset_write_csv(const struct rtf_recset *rs, FILE *out)
{
	size_t *len = calloc(rs->n_tasks ? rs->n_tasks : 1, sizeof(*len));
	size_t longest = 0;
	for (unsigned t = 0; len && t < rs->n_tasks; t++) {
		len[t] = strlen(rs->tasks[t]);
		if (len[t] > longest)
			longest = len[t];
	}
	/* one line at most: name, 9 integers (7, and wait_ns,preemptions when the set
	 * has them) and their separators */
	unsigned n_origin = rs->n_origin < RTF_RECORD_ORIGINS ? rs->n_origin : RTF_RECORD_ORIGINS;
	size_t line = longest + (9 + n_origin) * (INT_MAX_CHARS + 1) + 12 + 1;
	size_t cap = line > BUF_SIZE / 2 ? 2 * line : BUF_SIZE;
	char *buf = len ? malloc(cap) : NULL;
	if (!buf) {
		free(len);
		return -ENOMEM;
	}
	int rc = 0;
	const int wb_fd = writeback_fd(out);
	size_t unhinted = 0; /* bytes written since the last writeback hint */
	char *p = buf;
	if (rs->sched_cols) {
		static const char hdr[] = RTF_CSV_HEADER "," RTF_CSV_SCHED_COLS;
		memcpy(p, hdr, sizeof(hdr) - 1);
		p += sizeof(hdr) - 1;
	} else {
		memcpy(p, RTF_CSV_HEADER, sizeof(RTF_CSV_HEADER) - 1);
		p += sizeof(RTF_CSV_HEADER) - 1;
	}
	if (n_origin) {
		static const char col[] = "," RTF_CSV_ORIGIN_COL;
		memcpy(p, col, sizeof(col) - 1);
		p += sizeof(col) - 1;
	}
	*p++ = '\n';
	for (size_t i = 0; i < rs->n && rc == 0; i++) {
		if ((size_t)(buf + cap - p) < line) {
			rc = flush_buf(out, buf, (size_t)(p - buf));
			unhinted += (size_t)(p - buf);
			p = buf;
			if (rc == 0 && unhinted >= WRITEBACK_BYTES) {
				writeback_hint(out, wb_fd);
				unhinted = 0;
			}
		}
		if (rs->jrec) {
			struct rtf_jobhead head;
			rtf_jobrec_unpack(&rs->jrec[i], rs->jtask, &head);
			p = put_head(p, rs->tasks, len, &head);
			*p++ = '\n';
			continue;
		}
		const struct rtf_record *r = &rs->rec[i];
		struct rtf_jobhead head;
		memcpy(&head, r, sizeof(head)); /* its first fields, the same layout */
		p = put_head(p, rs->tasks, len, &head);
		if (rs->sched_cols) {
			*p++ = ',';
			p = put_i64(p, r->wait_ns);
			*p++ = ',';
			p = put_i64(p, r->preemptions);
		}
		for (unsigned c = 0; c < n_origin; c++) {
			*p++ = c ? ';' : ',';
			p = put_i64(p, r->origin_ns[c]);
		}
		*p++ = '\n';
	}
	if (rc == 0)
		rc = flush_buf(out, buf, (size_t)(p - buf));
	free(buf);
	free(len);
	if (rc == 0 && (fflush(out) != 0 || ferror(out)))
		rc = -(errno ? errno : EIO);
	return rc;
}
