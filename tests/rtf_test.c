/* rtf_test.c - the test runner (see rtf_test.h). */
#include "rtf_test.h"

#include <signal.h>
#include <stdarg.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAX_TESTS 512

static struct {
	const char *name;
	rtf_test_fn fn;
} tests[MAX_TESTS];
static int n_tests;

void rtf_test_register(const char *name, rtf_test_fn fn)
{
	if (n_tests < MAX_TESTS) {
		tests[n_tests].name = name;
		tests[n_tests].fn = fn;
		n_tests++;
	}
}

void rtf_test_fail(const char *file, int line, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s:%d: ", file, line);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	fflush(stderr);
	exit(1);
}

static int run_one(int i, int timeout)
{
	fflush(stdout);
	pid_t pid = fork();
	if (pid == 0) {
		alarm((unsigned)timeout);
		tests[i].fn();
		fflush(stdout);
		_exit(0);
	}
	int st = 0;
	waitpid(pid, &st, 0);
	if (WIFEXITED(st))
		return WEXITSTATUS(st);
	fprintf(stderr, "  killed by signal %d%s\n", WTERMSIG(st),
		WTERMSIG(st) == SIGALRM ? " (timeout)" : "");
	return 128 + WTERMSIG(st);
}

int rtf_test_main(int argc, char **argv)
{
	const char *t = getenv("RTF_TEST_TIMEOUT");
	int timeout = t ? atoi(t) : 60;
	if (argc > 1) {
		for (int i = 0; i < n_tests; i++)
			if (strcmp(tests[i].name, argv[1]) == 0) {
				tests[i].fn();
				printf("ok %s\n", tests[i].name);
				return 0;
			}
		fprintf(stderr, "no test named %s\n", argv[1]);
		return 2;
	}
	int passed = 0, failed = 0;
	for (int i = 0; i < n_tests; i++) {
		int rc = run_one(i, timeout);
		printf("%s %s\n", rc == 0 ? "ok  " : "FAIL", tests[i].name);
		if (rc == 0)
			passed++;
		else
			failed++;
	}
	printf("%d passed, %d failed\n", passed, failed);
	return failed ? 1 : 0;
}

int rtf_test_run(const char *cmdline, char *out, size_t cap)
{
	char *full = NULL;
	if (asprintf(&full, "%s 2>&1", cmdline) < 0)
		return -1;
	FILE *p = popen(full, "r");
	free(full);
	if (!p)
		return -1;
	size_t n = 0;
	if (out && cap) {
		n = fread(out, 1, cap - 1, p);
		out[n] = '\0';
	}
	char sink[4096];
	while (fread(sink, 1, sizeof(sink), p) > 0)
		;
	int st = pclose(p);
	if (WIFEXITED(st))
		return WEXITSTATUS(st);
	return 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
}

const char *rtf_test_rtframe(void)
{
	const char *r = getenv("RTFRAME");
	return r ? r : "rtframe";
}

const char *rtf_test_srcdir(void)
{
	const char *r = getenv("RTF_SOURCE_ROOT");
	return r ? r : ".";
}

const char *rtf_test_tmpdir(void)
{
	static char dir[256];
	if (!dir[0]) {
		const char *base = getenv("TMPDIR");
		snprintf(dir, sizeof(dir), "%s/rtf-test-XXXXXX", base ? base : "/tmp");
		if (!mkdtemp(dir))
			rtf_test_fail(__FILE__, __LINE__, "mkdtemp failed");
	}
	return dir;
}
