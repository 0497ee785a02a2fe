/* rtf_load.h - the `load` task kind (tasks/load.c): synthetic CPU or memory load.
 *
 * Block keys (`load:` in a task entry; exactly one of exec / loops):
 *   exec: 2ms       consume exactly this much CPU time per job (per thread)
 *   loops: N        fixed work per job (per thread): N iterations of a small
 *                   arithmetic kernel, or N cache-line updates with `memory`
 *   threads: K      run the work as an OpenMP parallel region of K threads
 *   memory: 8MiB    memory-bound work over a buffer of this size (units B, KiB,
 *                   MiB, GiB), allocated and pre-faulted at init
 * Errors: "FILE:LINE: tasks.NAME.load.KEY: message".
 */
#ifndef RTF_LOAD_H
#define RTF_LOAD_H

#include <stdint.h>

#include "rtf_task.h"

extern const struct rtf_task_kind rtf_kind_load;

#define RTF_LOAD_EXEC_MIN_NS INT64_C(1000)            /* 1us: below, clock reads dominate */
#define RTF_LOAD_EXEC_MAX_NS (INT64_C(60) * 1000000000) /* 60s */
#define RTF_LOAD_LOOPS_MAX UINT64_C(1000000000000)    /* 1e12 */
#define RTF_LOAD_THREADS_MAX 256u
#define RTF_LOAD_MEMORY_MIN UINT64_C(4096)
#define RTF_LOAD_MEMORY_MAX (UINT64_C(16) << 30)      /* 16GiB (and at most half the RAM) */

/* Strict parsers (whole string, no junk, no overflow). Return 0, -EINVAL (syntax)
 * or -ERANGE (overflow). */
int rtf_load_parse_count(const char *s, uint64_t *out);
/* "8MiB", "512KiB", "1GiB", "4096B": a decimal integer and a unit, no spaces. */
int rtf_load_parse_size(const char *s, uint64_t *bytes);

#endif
