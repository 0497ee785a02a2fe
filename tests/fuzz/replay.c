/* replay.c - feeds files to a harness's LLVMFuzzerTestOneInput without libFuzzer.
 *
 * Usage: replay_NAME PATH...   (a PATH that is a directory means every regular file
 * in it, in name order; names starting with '.' are skipped)
 *
 * Built with the ordinary compiler in every build, so the seed corpus and every
 * regression input under tests/fuzz/regressions/ are re-checked by `meson test`.
 * Each input runs in its own forked process, so one failure does not hide the
 * others; the driver prints "FAIL PATH" per failing input and ends with
 * "N passed, N failed", exiting 1 when any input failed (or none was found).
 */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fuzz_util.h"

static int passed, failed;

static unsigned char *read_all(const char *path, size_t *size)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 4096, n = 0;
	unsigned char *buf = malloc(cap);
	while (buf) {
		n += fread(buf + n, 1, cap - n, f);
		if (n < cap)
			break;
		unsigned char *b = realloc(buf, cap * 2);
		if (!b) {
			free(buf);
			buf = NULL;
			break;
		}
		buf = b;
		cap *= 2;
	}
	if (ferror(f)) {
		free(buf);
		buf = NULL;
	}
	fclose(f);
	*size = n;
	return buf;
}

static void run_file(const char *path)
{
	fflush(stdout);
	fflush(stderr);
	pid_t pid = fork();
	if (pid < 0) {
		perror("fork");
		exit(1);
	}
	if (pid == 0) {
		size_t size = 0;
		unsigned char *data = read_all(path, &size);
		if (!data) {
			fprintf(stderr, "replay: cannot read %s: %s\n", path, strerror(errno));
			_exit(1);
		}
		/* exact-size copy, as libFuzzer does, so overreads are caught */
		unsigned char *exact = malloc(size ? size : 1);
		if (!exact)
			_exit(1);
		memcpy(exact, data, size);
		free(data);
		LLVMFuzzerTestOneInput(exact, size);
		free(exact);
		exit(0); /* exit, not _exit: LeakSanitizer and atexit cleanup run */
	}
	int st = 0;
	while (waitpid(pid, &st, 0) < 0 && errno == EINTR)
		;
	char left[PATH_MAX];
	rtf_fuzz_tmpdir_of((long)pid, left, sizeof(left));
	if (WIFEXITED(st) && WEXITSTATUS(st) == 0 && access(left, F_OK) == 0) {
		/* a directory left behind makes the harness abort in a later process that
		 * is given the same pid */
		failed++;
		printf("FAIL %s (left %s behind)\n", path, left);
		return;
	}
	if (WIFEXITED(st) && WEXITSTATUS(st) == 0) {
		passed++;
		return;
	}
	failed++;
	if (WIFSIGNALED(st))
		printf("FAIL %s (signal %d)\n", path, WTERMSIG(st));
	else
		printf("FAIL %s (exit %d)\n", path, WEXITSTATUS(st));
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

static void run_path(const char *path)
{
	struct stat st;
	if (stat(path, &st) != 0) {
		printf("FAIL %s (%s)\n", path, strerror(errno));
		failed++;
		return;
	}
	if (!S_ISDIR(st.st_mode)) {
		run_file(path);
		return;
	}
	DIR *d = opendir(path);
	if (!d) {
		printf("FAIL %s (%s)\n", path, strerror(errno));
		failed++;
		return;
	}
	char **names = NULL;
	size_t n = 0;
	struct dirent *e;
	while ((e = readdir(d)) != NULL) {
		if (e->d_name[0] == '.')
			continue;
		char **nn = realloc(names, (n + 1) * sizeof(*nn));
		if (!nn || !(nn[n] = strdup(e->d_name)))
			exit(1);
		names = nn;
		n++;
	}
	closedir(d);
	if (n > 1)
		qsort(names, n, sizeof(*names), cmp_str);
	for (size_t i = 0; i < n; i++) {
		size_t len = strlen(path) + strlen(names[i]) + 2;
		char *p = malloc(len);
		if (!p)
			exit(1);
		snprintf(p, len, "%s/%s", path, names[i]);
		if (stat(p, &st) == 0 && S_ISREG(st.st_mode))
			run_file(p);
		free(p);
		free(names[i]);
	}
	free(names);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: %s FILE_OR_DIR...\n", argv[0]);
		return 2;
	}
	for (int i = 1; i < argc; i++)
		run_path(argv[i]);
	printf("%d passed, %d failed\n", passed, failed);
	return failed || passed == 0 ? 1 : 0;
}
