/* rtf_test.h - a small test runner in the style of libuv's: each case runs in its
 * own forked process with a timeout, asserts print the values that differed, and
 * the runner ends with "N passed, N failed" on a line of its own.
 *
 *   RTF_TEST(duration_parses_ms) { int64_t v; RTF_EQ_INT(rtf_duration_parse("25ms", &v), 0); ... }
 *   int main(int argc, char **argv) { return rtf_test_main(argc, argv); }
 *
 * `./test_x CASE` runs one case in-process (for gdb); RTF_TEST_TIMEOUT sets the
 * per-case timeout in seconds (default 60). Each forked case is its own process
 * group, killed whole when the case ends. Under AddressSanitizer a passing case is
 * also checked by LeakSanitizer, and a leak fails it: free what a case allocates.
 * Below the runner, the few helpers more than one suite needs (commands, files in
 * the temporary directory, the session daemons running).
 */
#ifndef RTF_TEST_H
#define RTF_TEST_H

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

typedef void (*rtf_test_fn)(void);
void rtf_test_register(const char *name, rtf_test_fn fn);
int rtf_test_main(int argc, char **argv);
void rtf_test_fail(const char *file, int line, const char *fmt, ...)
	__attribute__((format(printf, 3, 4), noreturn));

#define RTF_TEST(name)                                                          \
	static void test_##name(void);                                          \
	__attribute__((constructor)) static void reg_##name(void)               \
	{                                                                       \
		rtf_test_register(#name, test_##name);                          \
	}                                                                       \
	static void test_##name(void)

#define RTF_ASSERT(cond)                                                        \
	do {                                                                    \
		if (!(cond))                                                    \
			rtf_test_fail(__FILE__, __LINE__, "assertion failed: %s", #cond); \
	} while (0)

#define RTF_EQ_INT(a, b)                                                        \
	do {                                                                    \
		long long a_ = (long long)(a), b_ = (long long)(b);             \
		if (a_ != b_)                                                   \
			rtf_test_fail(__FILE__, __LINE__, "%s == %s: %lld != %lld", #a, #b, a_, b_); \
	} while (0)

#define RTF_CMP_INT(a, op, b)                                                   \
	do {                                                                    \
		long long a_ = (long long)(a), b_ = (long long)(b);             \
		if (!(a_ op b_))                                                \
			rtf_test_fail(__FILE__, __LINE__, "%s %s %s: %lld vs %lld", #a, #op, #b, a_, b_); \
	} while (0)

#define RTF_NEAR(a, b, tol)                                                     \
	do {                                                                    \
		double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);  \
		if (!(fabs(a_ - b_) <= t_))                                     \
			rtf_test_fail(__FILE__, __LINE__, "%s ~ %s: %.17g vs %.17g (|diff| %.3g > %.3g)", \
				      #a, #b, a_, b_, fabs(a_ - b_), t_);       \
	} while (0)

#define RTF_EQ_STR(a, b)                                                        \
	do {                                                                    \
		const char *a_ = (a), *b_ = (b);                                \
		if (!a_ || !b_ || strcmp(a_, b_) != 0)                          \
			rtf_test_fail(__FILE__, __LINE__, "%s == %s: \"%s\" != \"%s\"", #a, #b, \
				      a_ ? a_ : "(null)", b_ ? b_ : "(null)");  \
	} while (0)

#define RTF_HAS_STR(hay, needle)                                                \
	do {                                                                    \
		const char *h_ = (hay), *n_ = (needle);                         \
		if (!h_ || !strstr(h_, n_))                                     \
			rtf_test_fail(__FILE__, __LINE__, "%s does not contain \"%s\": \"%s\"", #hay, \
				      n_, h_ ? h_ : "(null)");                  \
	} while (0)

/* Run a shell command line, capture stdout+stderr (up to cap bytes) into out,
 * return the exit status (or 128+signal). */
int rtf_test_run(const char *cmdline, char *out, size_t cap);
/* $RTFRAME (path of the built binary), $RTF_SOURCE_ROOT, a fresh temp dir. */
const char *rtf_test_rtframe(void);
const char *rtf_test_srcdir(void);
const char *rtf_test_tmpdir(void);

/* rtf_test_run of a printf-formatted command line. */
int rtf_test_runf(char *out, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* `rtframe ARGS` (ARGS printf-formatted) run from the source root, as rtf_test_run. */
int rtf_test_cli(char *out, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The whole file at path, NUL-terminated, in malloc'd memory (free it), its size in
 * *len (when len is not NULL); NULL when it cannot be opened. */
char *rtf_test_slurp(const char *path, size_t *len);
/* Write text to a file named name in rtf_test_tmpdir() (the case fails when it
 * cannot); returns its path, valid until eight later calls. */
const char *rtf_test_write_tmp(const char *name, const char *text);
/* The first line of /proc/PID/comm (the process's name and a newline) into comm, ""
 * when it cannot be read. */
void rtf_test_proc_comm(pid_t pid, char *comm, size_t len);
/* The pids of the running main lttng-sessiond processes (not zombies, not the
 * run-as helpers a daemon forks), up to max; returns how many. */
int rtf_test_sessiond_pids(pid_t *pids, int max);

#endif
