/* rtf_test.c - the test runner (see rtf_test.h).
 *
 * Each case runs in a forked child that is the leader of its own process group.
 * When the case ends (normally, by failure, crash or timeout) the runner kills
 * whatever is left in that group (e.g. a hung grandchild of rtf_test_run's popen),
 * before the child is reaped, so no leftover process can keep the test harness's
 * pipe open and the group id cannot be reused meanwhile. A child that ignores its
 * own alarm is killed by the runner a grace period later.
 *
 * Under AddressSanitizer the child ends with _exit(0), which skips LeakSanitizer's
 * exit-time check, so the runner runs the leak check itself at the end of a passing
 * case: a leak reported there fails the case.
 */
#include "rtf_test.h"

#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTF_TEST_LSAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(RTF_TEST_LSAN)
#define RTF_TEST_LSAN 1
#endif
#ifdef RTF_TEST_LSAN
#include <sanitizer/lsan_interface.h>
#endif

/* seconds the runner waits past a case's own alarm before it kills the case */
#define RUNNER_GRACE_S 10

#define MAX_TESTS 512

static struct {
	const char *name;
	rtf_test_fn fn;
} tests[MAX_TESTS];
static int n_tests;
static bool in_child; /* running a case in its forked child */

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
	if (in_child) {
		/* a failed case ends here: no exit-time leak report for what it left
		 * allocated when it stopped half-way (it failed already) */
		fflush(NULL);
		_exit(1);
	}
	exit(1);
}

static volatile sig_atomic_t runner_alarm;

static void on_runner_alarm(int sig)
{
	(void)sig;
	runner_alarm = 1;
}

/* The end of a passing case in the child: the leak check (under ASan), then exit. */
static __attribute__((noreturn)) void child_exit_ok(void)
{
	fflush(stdout);
#ifdef RTF_TEST_LSAN
	/* non-zero when leaks were found (the report goes to stderr or log_path);
	 * 0 as well when leak detection is off (detect_leaks=0) */
	if (__lsan_do_recoverable_leak_check() != 0) {
		fprintf(stderr, "  LeakSanitizer: this case leaked memory (report above or "
				"in the sanitizer log)\n");
		fflush(stderr);
		_exit(1);
	}
#endif
	_exit(0);
}

static int run_one(int i, int timeout)
{
	fflush(stdout);
	fflush(stderr);
	pid_t pid = fork();
	if (pid < 0) {
		fprintf(stderr, "  fork failed: %s\n", strerror(errno));
		return 1;
	}
	if (pid == 0) {
		in_child = true;
		setpgid(0, 0);
		signal(SIGALRM, SIG_DFL);
		alarm((unsigned)timeout);
		tests[i].fn();
		child_exit_ok();
	}
	setpgid(pid, pid); /* also here: the group exists before either side goes on */

	struct sigaction sa, old_sa;
	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = on_runner_alarm; /* no SA_RESTART: waitid returns EINTR */
	sigemptyset(&sa.sa_mask);
	sigaction(SIGALRM, &sa, &old_sa);
	runner_alarm = 0;
	alarm((unsigned)timeout + RUNNER_GRACE_S);
	bool runner_killed = false;
	siginfo_t si;
	for (;;) {
		/* wait without reaping: the zombie keeps the group id reserved */
		memset(&si, 0, sizeof(si));
		if (waitid(P_PID, (id_t)pid, &si, WEXITED | WNOWAIT) == 0)
			break;
		if (errno != EINTR)
			break;
		if (runner_alarm && !runner_killed) {
			kill(-pid, SIGKILL);
			kill(pid, SIGKILL);
			runner_killed = true;
		}
	}
	alarm(0);
	sigaction(SIGALRM, &old_sa, NULL);
	kill(-pid, SIGKILL); /* whatever the case left behind in its group */

	int st = 0;
	pid_t w;
	while ((w = waitpid(pid, &st, 0)) < 0 && errno == EINTR)
		;
	if (w != pid) {
		fprintf(stderr, "  waitpid failed: %s\n", strerror(errno));
		return 1;
	}
	if (WIFEXITED(st))
		return WEXITSTATUS(st);
	fprintf(stderr, "  killed by signal %d%s\n", WTERMSIG(st),
		WTERMSIG(st) == SIGALRM ? " (timeout)"
		: runner_killed ? " (timeout: the case ignored its alarm; killed by the runner)"
				: "");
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
