/* fuzz_ctf.c - libFuzzer harness for the direct CTF stream reader (tcc/ctf_direct.c,
 * through rtf__trace_read_how(..., RTF__TRACE_DIRECT, ...)).
 *
 * Input: the bytes of one data stream file. It is written as rtframe_0 next to a
 * fixed metadata file (tests/fuzz/ctf-metadata: the metadata of the trace the seed
 * stream came from, a trace_probe run of 2 tasks x 30 jobs), so the reader always
 * takes the metadata as its own and every input exercises the stream decoding.
 * libbabeltrace2 is never called. Invariants:
 *   no verdict without a reason: the result is 0, RTF__CTF_NOT_MINE (a well-formed
 *            stream the reader leaves to libbabeltrace2) or negative with diag one
 *            non-empty line starting with the directory;
 *   corruption: a refusal that names a packet ("FILE: packet at byte N: ...")
 *            names the stream file, and N is inside the input;
 *   success: every record has a valid task index, job >= 0, start >= arrival,
 *            end >= start, exec >= 0, cpu >= -1; job events counted equal the
 *            records; a second read gives the same records, byte for byte.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_records.h"
#include "fuzz_util.h"
#include "rtf_ctf_direct.h"
#include "rtf_record.h"
#include "rtf_trace_read.h"

static char trace_dir[4096], stream_path[4300];

static void setup(void)
{
	if (trace_dir[0])
		return;
	const char *src = getenv("RTF_SOURCE_ROOT");
	char mpath[4096];
	snprintf(mpath, sizeof(mpath), "%s/tests/fuzz/ctf-metadata", src ? src : ".");
	FILE *f = fopen(mpath, "rb");
	if (!f) {
		fprintf(stderr, "fuzz_ctf: cannot open %s (set RTF_SOURCE_ROOT)\n", mpath);
		abort();
	}
	static unsigned char md[1 << 16];
	size_t n = fread(md, 1, sizeof(md), f);
	fclose(f);
	snprintf(trace_dir, sizeof(trace_dir), "%s/trace", rtf_fuzz_tmpdir());
	if (mkdir(trace_dir, 0700) != 0) {
		perror("fuzz_ctf: mkdir");
		abort();
	}
	char p[4300];
	rtf_fuzz_write_file("trace/metadata", md, n, p, sizeof(p));
}

static void check_records(const struct rtf_recset *rs, const struct rtf_trace_info *info)
{
	RTF_FUZZ_ASSERT(info->job_events == rs->n, "%" PRIu64 " job events, %zu records",
			info->job_events, rs->n);
	for (size_t i = 0; i < rs->n; i++)
		rtf_fuzz_check_record(rs, i);
}

static void check_diag(const struct rtf_diag *d, size_t size)
{
	RTF_FUZZ_ASSERT(d->msg[0], "refused without a message");
	RTF_FUZZ_ASSERT(!strchr(d->msg, '\n'), "message of more than one line: %s", d->msg);
	RTF_FUZZ_ASSERT(strncmp(d->msg, trace_dir, strlen(trace_dir)) == 0,
			"message does not start with the directory: %s", d->msg);
	const char *pk = strstr(d->msg, ": packet at byte ");
	if (pk) {
		RTF_FUZZ_ASSERT(strstr(d->msg, "rtframe_0: packet at byte "),
				"a packet refusal that does not name the stream file: %s", d->msg);
		unsigned long long at = strtoull(pk + strlen(": packet at byte "), NULL, 10);
		RTF_FUZZ_ASSERT(at < size, "packet at byte %llu of a %zu-byte stream: %s", at, size,
				d->msg);
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	setup();
	rtf_fuzz_write_file("trace/rtframe_0", data, size, stream_path, sizeof(stream_path));
	struct rtf_recset rs;
	struct rtf_trace_info info;
	struct rtf_diag d = { .msg = "" };
	rtf_recset_init(&rs);
	int rc = rtf__trace_read_how(trace_dir, RTF__TRACE_DIRECT, &rs, &info, NULL, &d);
	RTF_FUZZ_ASSERT(rc == 0 || rc == RTF__CTF_NOT_MINE || rc < 0, "result %d", rc);
	if (rc < 0)
		check_diag(&d, size);
	if (rc == 0) {
		check_records(&rs, &info);
		struct rtf_recset again;
		struct rtf_trace_info info2;
		struct rtf_diag d2 = { .msg = "" };
		rtf_recset_init(&again);
		int rc2 = rtf__trace_read_how(trace_dir, RTF__TRACE_DIRECT, &again, &info2, NULL, &d2);
		RTF_FUZZ_ASSERT(rc2 == 0, "a second read of the same bytes gave %d: %s", rc2, d2.msg);
		RTF_FUZZ_ASSERT(again.n == rs.n && again.n_tasks == rs.n_tasks,
				"a second read gave %zu records of %u tasks, not %zu of %u", again.n,
				again.n_tasks, rs.n, rs.n_tasks);
		RTF_FUZZ_ASSERT(rs.n == 0 || memcmp(again.rec, rs.rec, rs.n * sizeof(*rs.rec)) == 0,
				"a second read gave different records");
		rtf_recset_free(&again);
	}
	rtf_recset_free(&rs);
	return 0;
}
