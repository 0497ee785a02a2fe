/* fuzz_util.h - helpers shared by the libFuzzer harnesses in tests/fuzz/.
 *
 * Each harness defines LLVMFuzzerTestOneInput(). Built with clang and
 * -fsanitize=fuzzer (meson -Dfuzz=true) it is a libFuzzer binary; built with any
 * compiler and replay.c it is a replay driver that feeds files to the same
 * function, so every regression input is re-checked by the ordinary test suite.
 *
 * Guarantees: a harness never writes outside its per-process temporary directory
 * (on tmpfs when /dev/shm exists), which is removed at exit; an invariant that does
 * not hold ends the process with abort() after one line on stderr naming it, which
 * libFuzzer records as a crash and the replay driver reports as a failed input.
 */
#ifndef RTF_FUZZ_UTIL_H
#define RTF_FUZZ_UTIL_H

#include <stddef.h>
#include <stdint.h>

#include "rtf_error.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Print "fuzz invariant violated: FILE:LINE: what" and abort(). */
void rtf_fuzz_fail(const char *file, int line, const char *fmt, ...)
	__attribute__((format(printf, 3, 4), noreturn));

#define RTF_FUZZ_ASSERT(cond, ...)                                             \
	do {                                                                   \
		if (!(cond))                                                   \
			rtf_fuzz_fail(__FILE__, __LINE__, __VA_ARGS__);        \
	} while (0)

/* The per-process temporary directory BASE/rtf-fuzz-PID, BASE = /dev/shm when
 * writable, else $TMPDIR or /tmp (created on first use, removed at exit; those of
 * processes that died without exiting are removed by the next harness). */
const char *rtf_fuzz_tmpdir(void);
/* The path that directory has for process pid (the replay checks that a harness
 * that exited left none). */
void rtf_fuzz_tmpdir_of(long pid, char *path, size_t len);

/* Write data to NAME in the temporary directory; its path into path[len].
 * Aborts when the file cannot be written (that is the harness's failure, not the
 * code under test's). */
void rtf_fuzz_write_file(const char *name, const void *data, size_t size, char *path,
			 size_t len);

/* A NUL-terminated heap copy of data[0..size) with no slack, so ASan catches a
 * read past the terminator. Caller frees. */
char *rtf_fuzz_strdup(const uint8_t *data, size_t size);

/* Number of lines of data[0..size) (a last line without '\n' counts). */
size_t rtf_fuzz_lines(const uint8_t *data, size_t size);
/* The same as libyaml counts them: breaks are LF, CR LF, a lone CR, and the UTF-8
 * NEL (C2 85), LS (E2 80 A8) and PS (E2 80 A9). */
size_t rtf_fuzz_yaml_lines(const uint8_t *data, size_t size);

/* The diagnostics contract (rtf_error.h) for a failed call on file `path` whose
 * content has n_lines lines: diag->msg is one non-empty line, terminated inside the
 * buffer, that starts with "PATH:" and, when it carries a line number
 * ("PATH:LINE: "), that number is in 1..n_lines+1. `what` names the call. */
void rtf_fuzz_check_diag(const struct rtf_diag *diag, const char *path, size_t n_lines,
			 const char *what);

#endif
