/* rtf_test.c - the test runner (see rtf_test.h).
 *
 * Each case runs in a forked child that is the leader of its own process group.
 * When the case ends (normally, by failure, crash or timeout) the runner kills
 * whatever is left in that group (e.g. a hung grandchild of rtf_test_run's popen),
 * before the child is reaped, so no leftover process can keep the test harness's
 * pipe open and the group id cannot be reused meanwhile. A child that ignores its
 * own alarm is killed by the runner a grace period later. A SIGINT, SIGTERM or
 * SIGHUP to the runner (Ctrl-C, or meson's timeout, which signals only the runner's
 * group) kills the running case's group too; then the runner dies of that signal.
 *
 * Under AddressSanitizer the child ends with _exit(0), which skips LeakSanitizer's
 * exit-time check, so the runner runs the leak check itself at the end of a passing
 * case: a leak reported there fails the case. The child is forked from a process
 * that may have threads of its own (LTTng-UST starts two listener threads in its
 * constructor); ASan's thread registry still lists them in the child, where they do
 * not exist, and the check would say "Running thread N was not suspended" for each.
 * That line, and only for a thread that is not in this process, is dropped; every
 * other word of the report goes where the sanitizer options say (log_path or stderr).
 * LeakSanitizer scans stacks conservatively: before the check, the stack the case
 * used is overwritten, so a pointer left in one of its dead frames cannot hide a leak.
 */
#include "rtf_test.h"

#include <errno.h>
#include <fcntl.h>
#include <dirent.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <sys/mman.h>
#include <sys/stat.h>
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
#include <sanitizer/common_interface_defs.h>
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

static volatile sig_atomic_t runner_alarm, runner_stop;

static void on_runner_signal(int sig)
{
	if (sig == SIGALRM)
		runner_alarm = 1;
	else
		runner_stop = sig;
}

/* Signals the runner handles while it waits for a case (not those it inherited as
 * ignored); restored after each case. */
static const int runner_sigs[] = { SIGALRM, SIGINT, SIGTERM, SIGHUP };
#define N_RUNNER_SIGS (sizeof(runner_sigs) / sizeof(runner_sigs[0]))

#ifdef RTF_TEST_LSAN
/* Bytes of stack below the caller that scrub_stack overwrites (a case's frames,
 * with ASan's redzones, rarely reach 100 KiB). */
#define SCRUB_BYTES (1024 * 1024)

/* Zero the stack below the caller, where the finished case's frames were. Not
 * instrumented, so the bytes ASan kept as redzones are cleared as well. */
__attribute__((noinline, no_sanitize_address)) static void scrub_stack(void)
{
	volatile char buf[SCRUB_BYTES];
	for (size_t i = 0; i < sizeof(buf); i++)
		buf[i] = 0;
}

static void write_all(int fd, const char *p, size_t n)
{
	while (n > 0) {
		ssize_t w = write(fd, p, n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return;
		p += w;
		n -= (size_t)w;
	}
}

/* True for "==...==Running thread N was not suspended..." naming a thread that is
 * not in this process (one the parent had when it forked this case). */
static bool stale_thread_line(const char *line)
{
	const char *p = strstr(line, "Running thread ");
	unsigned long long tid;
	if (!p || !strstr(p, " was not suspended") ||
	    sscanf(p, "Running thread %llu was not suspended", &tid) != 1)
		return false;
	char task[64];
	snprintf(task, sizeof(task), "/proc/self/task/%llu", tid);
	struct stat st;
	return stat(task, &st) < 0 && errno == ENOENT;
}

/* LeakSanitizer's check of this case; non-zero when it found leaks (0 as well when
 * leak detection is off, detect_leaks=0). The report is captured, stale-thread
 * lines dropped (see the file header), and the rest written to the report file the
 * sanitizer options name, or to stderr. */
static int child_leak_check(void)
{
	/* the configured report file of this process (opened, so created, now), or
	 * none for stderr; removed again below if nothing is written to it */
	const char *path = __sanitizer_get_report_path();
	char logfile[4096] = "";
	if (path && *path)
		snprintf(logfile, sizeof(logfile), "%s", path);
	int cap = memfd_create("rtf-test-lsan", 0);
	if (cap < 0)
		return __lsan_do_recoverable_leak_check(); /* uncaptured, unfiltered */
	__sanitizer_set_report_fd((void *)(uintptr_t)cap);
	int leaked = __lsan_do_recoverable_leak_check();
	off_t len = lseek(cap, 0, SEEK_END);
	char *text = len > 0 ? malloc((size_t)len + 1) : NULL;
	size_t got = 0;
	if (text && lseek(cap, 0, SEEK_SET) == 0) {
		ssize_t r;
		while (got < (size_t)len && (r = read(cap, text + got, (size_t)len - got)) > 0)
			got += (size_t)r;
	}
	int out = STDERR_FILENO;
	if (logfile[0]) {
		int lf = open(logfile, O_WRONLY | O_APPEND | O_CLOEXEC);
		if (lf >= 0)
			out = lf;
	}
	size_t kept = 0;
	if (text) {
		text[got] = '\0';
		for (char *line = text; *line;) {
			char *nl = strchr(line, '\n');
			size_t n = nl ? (size_t)(nl - line) + 1 : strlen(line);
			char save = line[n];
			line[n] = '\0';
			if (!stale_thread_line(line)) {
				write_all(out, line, n);
				kept += n;
			}
			line[n] = save;
			line += n;
		}
	}
	free(text);
	close(cap);
	struct stat st;
	if (logfile[0] && kept == 0 && stat(logfile, &st) == 0 && st.st_size == 0)
		unlink(logfile); /* nothing to report: leave no empty report file */
	if (out != STDERR_FILENO)
		close(out);
	return leaked;
}
#endif

/* The end of a passing case in the child: the leak check (under ASan), then exit. */
static __attribute__((noreturn)) void child_exit_ok(void)
{
	fflush(stdout);
#ifdef RTF_TEST_LSAN
	if (child_leak_check() != 0) {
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
#ifdef RTF_TEST_LSAN
		scrub_stack();
#endif
		child_exit_ok();
	}
	setpgid(pid, pid); /* also here: the group exists before either side goes on */

	struct sigaction sa, old_sa[N_RUNNER_SIGS];
	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = on_runner_signal; /* no SA_RESTART: waitid returns EINTR */
	sigemptyset(&sa.sa_mask);
	runner_alarm = 0;
	runner_stop = 0;
	for (size_t k = 0; k < N_RUNNER_SIGS; k++) {
		sigaction(runner_sigs[k], NULL, &old_sa[k]);
		if (runner_sigs[k] == SIGALRM || old_sa[k].sa_handler != SIG_IGN)
			sigaction(runner_sigs[k], &sa, NULL);
	}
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
		if ((runner_alarm || runner_stop) && !runner_killed) {
			kill(-pid, SIGKILL);
			kill(pid, SIGKILL);
			runner_killed = true;
		}
	}
	alarm(0);
	for (size_t k = 0; k < N_RUNNER_SIGS; k++)
		sigaction(runner_sigs[k], &old_sa[k], NULL);
	kill(-pid, SIGKILL); /* whatever the case left behind in its group */

	int st = 0;
	pid_t w;
	while ((w = waitpid(pid, &st, 0)) < 0 && errno == EINTR)
		;
	if (w != pid) {
		fprintf(stderr, "  waitpid failed: %s\n", strerror(errno));
		return 1;
	}
	if (runner_stop) {
		/* the runner itself was told to stop: the case is gone, now go too */
		int sig = runner_stop;
		fprintf(stderr, "  %s: the runner got signal %d; the case was killed\n",
			tests[i].name, sig);
		fflush(NULL);
		signal(sig, SIG_DFL);
		raise(sig);
		_exit(128 + sig);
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
#ifdef RTF_TEST_LSAN
				scrub_stack(); /* before the exit-time leak check */
#endif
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

/* fmt formatted into a new string; fails the case when out of memory */
static char *vformat(const char *fmt, va_list ap)
{
	char *str = NULL;
	if (vasprintf(&str, fmt, ap) < 0)
		rtf_test_fail(__FILE__, __LINE__, "out of memory formatting a command");
	return str;
}

int rtf_test_runf(char *out, size_t cap, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	char *cmd = vformat(fmt, ap);
	va_end(ap);
	int rc = rtf_test_run(cmd, out, cap);
	free(cmd);
	return rc;
}

int rtf_test_cli(char *out, size_t cap, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	char *args = vformat(fmt, ap);
	va_end(ap);
	int rc = rtf_test_runf(out, cap, "cd '%s' && '%s' %s", rtf_test_srcdir(), rtf_test_rtframe(),
			       args);
	free(args);
	return rc;
}

char *rtf_test_slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 1 << 16, n = 0, r;
	char *b = malloc(cap + 1);
	while (b && (r = fread(b + n, 1, cap - n, f)) > 0) {
		n += r;
		if (n == cap) {
			char *nb = realloc(b, (cap *= 2) + 1);
			if (!nb)
				free(b);
			b = nb;
		}
	}
	fclose(f);
	if (!b)
		rtf_test_fail(__FILE__, __LINE__, "out of memory reading %s", path);
	b[n] = '\0';
	if (len)
		*len = n;
	return b;
}

const char *rtf_test_write_tmp(const char *name, const char *text)
{
	static char paths[8][4096];
	static int i;
	char *p = paths[i++ % 8];
	snprintf(p, sizeof(paths[0]), "%s/%s", rtf_test_tmpdir(), name);
	FILE *f = fopen(p, "w");
	if (!f)
		rtf_test_fail(__FILE__, __LINE__, "cannot write %s: %s", p, strerror(errno));
	fputs(text, f);
	if (fclose(f) != 0)
		rtf_test_fail(__FILE__, __LINE__, "cannot write %s: %s", p, strerror(errno));
	return p;
}

void rtf_test_proc_comm(pid_t pid, char *comm, size_t len)
{
	char p[64];
	snprintf(p, sizeof(p), "/proc/%d/comm", (int)pid);
	FILE *f = fopen(p, "r");
	comm[0] = '\0';
	if (f) {
		if (!fgets(comm, (int)len, f))
			comm[0] = '\0';
		fclose(f);
	}
}

int rtf_test_sessiond_pids(pid_t *pids, int max)
{
	DIR *d = opendir("/proc");
	int n = 0;
	struct dirent *e;
	while (d && (e = readdir(d)) && n < max) {
		char p[300], buf[512];
		if (e->d_name[0] < '0' || e->d_name[0] > '9')
			continue;
		snprintf(p, sizeof(p), "/proc/%s/stat", e->d_name);
		FILE *f = fopen(p, "r");
		if (!f)
			continue;
		size_t k = fread(buf, 1, sizeof(buf) - 1, f);
		fclose(f);
		buf[k] = '\0';
		char *o = strchr(buf, '('), *c = strrchr(buf, ')');
		if (!o || !c || strncmp(o + 1, "lttng-sessiond)", 15) != 0 || c[2] == 'Z')
			continue;
		char comm[64];
		rtf_test_proc_comm(atoi(c + 4), comm, sizeof(comm));
		if (strncmp(comm, "lttng-sessiond", 14) == 0)
			continue; /* its run-as helper */
		pids[n++] = atoi(e->d_name);
	}
	if (d)
		closedir(d);
	return n;
}
