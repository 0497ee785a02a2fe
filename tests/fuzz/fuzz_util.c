/* fuzz_util.c - temporary files and the diagnostics check of the fuzz harnesses
 * (see fuzz_util.h). Not part of rtframe; only the harnesses link it. */
#include "fuzz_util.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

void rtf_fuzz_fail(const char *file, int line, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "fuzz invariant violated: %s:%d: ", file, line);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	fflush(stderr);
	abort();
}

static char tmpdir[PATH_MAX];
static pid_t tmpdir_owner;

static int remove_entry(const char *p, const struct stat *st, int flag, struct FTW *ftw)
{
	(void)st;
	(void)ftw;
	return (flag == FTW_DP ? rmdir(p) : unlink(p)) < 0 && errno != ENOENT ? -1 : 0;
}

/* dir and everything below it (a harness may make folders: fuzz_ctf's trace/) */
static void remove_tree(const char *dir)
{
	nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

static const char *tmp_base(void)
{
	struct stat st;
	const char *base = "/dev/shm";
	if (stat(base, &st) != 0 || !S_ISDIR(st.st_mode) || access(base, W_OK) != 0) {
		base = getenv("TMPDIR");
		if (!base || !*base)
			base = "/tmp";
	}
	return base;
}

void rtf_fuzz_tmpdir_of(long pid, char *path, size_t len)
{
	snprintf(path, len, "%s/rtf-fuzz-%ld", tmp_base(), pid);
}

static void tmpdir_remove(void)
{
	/* forked children (none today) must not remove their parent's directory */
	if (!tmpdir[0] || getpid() != tmpdir_owner)
		return;
	remove_tree(tmpdir);
	tmpdir[0] = '\0';
}

/* libFuzzer ends fork-mode jobs and crashing runs without atexit handlers, so
 * directories of processes that no longer exist are removed here. */
static void sweep_stale(const char *base)
{
	DIR *d = opendir(base);
	if (!d)
		return;
	struct dirent *e;
	while ((e = readdir(d)) != NULL) {
		char *end;
		if (strncmp(e->d_name, "rtf-fuzz-", 9) != 0)
			continue;
		long pid = strtol(e->d_name + 9, &end, 10);
		if (*end || pid <= 0 || kill((pid_t)pid, 0) == 0 || errno != ESRCH)
			continue; /* not ours, or its process is alive */
		char p[PATH_MAX];
		snprintf(p, sizeof(p), "%s/%s", base, e->d_name);
		remove_tree(p);
	}
	closedir(d);
}

const char *rtf_fuzz_tmpdir(void)
{
	if (tmpdir[0])
		return tmpdir;
	sweep_stale(tmp_base());
	rtf_fuzz_tmpdir_of((long)getpid(), tmpdir, sizeof(tmpdir));
	remove_tree(tmpdir); /* left by an earlier process with this pid */
	if (mkdir(tmpdir, 0700) != 0) {
		fprintf(stderr, "fuzz: cannot create %s: %s\n", tmpdir, strerror(errno));
		abort();
	}
	tmpdir_owner = getpid();
	atexit(tmpdir_remove);
	return tmpdir;
}

void rtf_fuzz_write_file(const char *name, const void *data, size_t size, char *path,
			 size_t len)
{
	snprintf(path, len, "%s/%s", rtf_fuzz_tmpdir(), name);
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
	if (fd < 0) {
		fprintf(stderr, "fuzz: cannot write %s: %s\n", path, strerror(errno));
		abort();
	}
	const char *p = data;
	while (size > 0) {
		ssize_t n = write(fd, p, size);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			fprintf(stderr, "fuzz: cannot write %s: %s\n", path, strerror(errno));
			abort();
		}
		p += n;
		size -= (size_t)n;
	}
	close(fd);
}

char *rtf_fuzz_strdup(const uint8_t *data, size_t size)
{
	char *s = malloc(size + 1);
	if (!s)
		abort();
	if (size)
		memcpy(s, data, size);
	s[size] = '\0';
	return s;
}

size_t rtf_fuzz_lines(const uint8_t *data, size_t size)
{
	size_t n = 0;
	for (size_t i = 0; i < size; i++)
		n += data[i] == '\n';
	return n + (size > 0 && data[size - 1] != '\n');
}

size_t rtf_fuzz_yaml_lines(const uint8_t *data, size_t size)
{
	size_t n = 0, i = 0;
	int open = 0; /* characters since the last break */
	while (i < size) {
		size_t br = 0;
		if (data[i] == '\r')
			br = i + 1 < size && data[i + 1] == '\n' ? 2 : 1;
		else if (data[i] == '\n')
			br = 1;
		else if (data[i] == 0xC2 && i + 1 < size && data[i + 1] == 0x85)
			br = 2;
		else if (data[i] == 0xE2 && i + 2 < size && data[i + 1] == 0x80 &&
			 (data[i + 2] == 0xA8 || data[i + 2] == 0xA9))
			br = 3;
		if (br) {
			n++;
			open = 0;
			i += br;
		} else {
			open = 1;
			i++;
		}
	}
	return n + (size_t)open;
}

void rtf_fuzz_check_diag(const struct rtf_diag *diag, const char *path, size_t n_lines,
			 const char *what)
{
	const char *m = diag->msg;
	size_t len = strnlen(m, sizeof(diag->msg));
	RTF_FUZZ_ASSERT(len < sizeof(diag->msg), "%s: diag.msg not terminated", what);
	RTF_FUZZ_ASSERT(len > 0, "%s failed with an empty diag.msg", what);
	RTF_FUZZ_ASSERT(!strchr(m, '\n') && !strchr(m, '\r'),
			"%s: diag.msg is more than one line: \"%s\"", what, m);
	if (!path)
		return;
	size_t pl = strlen(path);
	RTF_FUZZ_ASSERT(strncmp(m, path, pl) == 0 && m[pl] == ':',
			"%s: diag.msg does not start with \"%s:\": \"%s\"", what, path, m);
	const char *p = m + pl + 1;
	if (*p >= '0' && *p <= '9') {
		char *end;
		errno = 0;
		unsigned long long line = strtoull(p, &end, 10);
		RTF_FUZZ_ASSERT(*end == ':' && errno == 0,
				"%s: diag.msg line number is not followed by ':': \"%s\"", what,
				m);
		RTF_FUZZ_ASSERT(line >= 1 && line <= n_lines + 1,
				"%s: diag.msg names line %llu of a %zu-line file: \"%s\"", what,
				line, n_lines, m);
	}
}
