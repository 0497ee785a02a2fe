/* rtf_core.h - ground helpers shared by the rooms: internal, not installed.
 *
 * Not part of the plugin API (framework/include/rtframe/ is). Every name here starts
 * with `rtf__` (two underscores, libuv's `uv__` convention): a function called across
 * files of rtframe that no plugin may rely on. Nothing here uses threads or YAML.
 *
 *   num.c      strict number parsing (whole string, range checked)
 *   os.c       file tests, process spawning, Linux policy names, huge-page advice
 *   outfile.c  output files written whole or not at all (temp file + rename)
 *   registry.c one name-to-table registry (scheduler policies, task kinds)
 *   body.c     task bodies (phases, critical sections) and sporadic arrivals
 */
#ifndef RTF_CORE_H
#define RTF_CORE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/types.h>

#include "rtf_taskset.h"

/* ---- strict numbers (num.c) ---------------------------------------------------- */

/* Decimal integer that is the whole of s (strtol/strtoull syntax), in [lo, hi].
 * A first character listed in refuse (e.g. "+-", or "" for none) is not a number.
 * Returns 0 (*out set), -EINVAL (empty, NULL, not a number, trailing text) or -ERANGE
 * (a number outside lo..hi or outside the type); *out untouched on error. */
int rtf__num_long(const char *s, const char *refuse, long lo, long hi, long *out);
int rtf__num_ullong(const char *s, const char *refuse, unsigned long long lo,
		    unsigned long long hi, unsigned long long *out);
/* Any finite strtod number that is the whole of s. 0 or -EINVAL. */
int rtf__num_double(const char *s, double *out);

/* Greatest common divisor (Euclid); gcd(a, 0) = a. */
static inline int64_t rtf__gcd64(int64_t a, int64_t b)
{
	while (b) {
		int64_t r = a % b;
		a = b;
		b = r;
	}
	return a;
}

/* ---- files, processes, policies (os.c) ----------------------------------------- */

/* Levenshtein distance of a[0..la) and b[0..lb), both at most 64 characters;
 * UINT_MAX when either is longer (the "did you mean" hints of keys and options). */
unsigned rtf__edit_distance(const char *a, size_t la, const char *b, size_t lb);
/* stat(2) follows links: true for a directory / regular file at p. */
bool rtf__is_dir(const char *p);
bool rtf__is_file(const char *p);

/* ---- output files (outfile.c) -------------------------------------------------- */

/* One output file of a command, written whole or not at all. rtf__outfile_open(o,
 * path) opens o->f for writing:
 *   "-"                      standard output (flushed, never closed);
 *   an existing character device or FIFO (/dev/null, a pipe; links followed):
 *                            written in place, since a rename would replace the node;
 *   a new path or a regular file: a temporary PATH.tmp.XXXXXX in the same directory
 *                            (created exclusively, mode 0644 whatever the umask,
 *                            opened "w+" so a writer may seek back), renamed onto
 *                            path by rtf__outfile_close, so path holds either the
 *                            whole new file or what it held before.
 * Returns 0, or -errno with nothing left behind: -EISDIR for a directory, -EINVAL
 * for another kind of node (a block device, a socket), -ENAMETOOLONG. */
struct rtf__outfile {
	FILE *f;
	const char *path;
	char tmp[4096 + 16]; /* the temporary file, "" when written in place */
	bool std;            /* standard output */
};
int rtf__outfile_open(struct rtf__outfile *o, const char *path);
/* Finish o. err == 0: flush and check the stream, then for a temporary file fsync,
 * close and rename it onto path. err < 0 (the caller's writing failed): close and
 * remove the temporary file. Returns 0, err, or the -errno of the first step that
 * failed (the temporary file then removed, path untouched); o->f is NULL after. */
int rtf__outfile_close(struct rtf__outfile *o, int err);

/* How rtf__spawn starts a program (both fds are set explicitly, -1 for none). */
struct rtf__spawn_opts {
	int dir_fd;       /* >= 0: the child starts in this directory; -1: ours */
	bool null_stdio;  /* stdin from and stdout to /dev/null */
	int stderr_fd;    /* >= 0: dup2'd onto the child's stderr; -1: inherited */
	bool detach;      /* empty signal mask, default dispositions for the signals a
	                   * caller may catch, its own process group (not hit by ^C) */
};
/* posix_spawnp(argv[0]) with the environment. Returns 0 (*pid set) or the positive
 * errno of posix_spawnp (ENOENT: not on PATH). */
int rtf__spawn(const struct rtf__spawn_opts *o, char *const argv[], pid_t *pid);
/* waitpid(pid) retried on EINTR; *status as waitpid's. Returns 0 or -errno. */
int rtf__spawn_wait(pid_t pid, int *status);

/* "SCHED_OTHER", "SCHED_FIFO", ..., "SCHED_DEADLINE"; NULL for another number. */
const char *rtf__policy_name(int policy);

/* Advice only, for a large array about to be filled once (records, sort buffers):
 * asks for transparent huge pages on the 2 MiB-aligned part of [p, p + bytes), so
 * the first touch takes one page fault per 2 MiB instead of one per 4 KiB. Does
 * nothing for small ranges or where the kernel says no; never changes contents. */
void rtf__advise_huge(void *p, size_t bytes);

/* ---- name-to-table registry (registry.c) --------------------------------------- */

#define RTF__REG_MAX 64

/* A registry of tables that each hold a `const char *` name at name_off. The
 * built-ins are added on first use, in their order; then what rtf__reg_add adds.
 * Not thread-safe: registration happens before any run starts. */
struct rtf__reg {
	const void *const *builtins;
	unsigned n_builtins;
	size_t name_off;  /* offsetof(struct table, name) */
	const void *item[RTF__REG_MAX];
	unsigned n;
	bool ready;
};
#define RTF__REG_INIT(b, type) \
	{ .builtins = (b), .n_builtins = sizeof(b) / sizeof((b)[0]), \
	  .name_off = offsetof(type, name) }

/* The table named exactly name[0..len), or NULL. */
const void *rtf__reg_find(struct rtf__reg *r, const char *name, size_t len);
/* The i-th table (built-ins first, in order), NULL past the end. */
const void *rtf__reg_at(struct rtf__reg *r, unsigned i);
/* Append item (valid, checked by the caller). 0, -EEXIST (name taken), -ENOSPC. */
int rtf__reg_add(struct rtf__reg *r, const void *item);

/* ---- task bodies and arrivals (body.c) ----------------------------------------- */

#define RTF__MAX_SECTIONS 64  /* critical sections per body (the loader's limit) */
#define RTF__MAX_NEST 8       /* nesting depth of critical sections (the loader's limit) */

/* One critical section of a body: LOCK at lock_op, its UNLOCK at unlock_op. */
struct rtf__section {
	unsigned res;
	int64_t len_ns;       /* compute, step and suspend between LOCK and UNLOCK, nested
	                       * included */
	unsigned lock_op, unlock_op;
	unsigned depth;       /* resources already held when it is requested */
};

/* Sums of the CPU phases (compute, and step with its share of wcet: RTF_OP_STEP) and
 * of the suspend phases of t's body (0 without a body). */
int64_t rtf__body_compute_ns(const struct rtf_task *t);
int64_t rtf__body_suspend_ns(const struct rtf_task *t);
/* The critical sections of t's body in order of request; returns how many there are
 * (only the first cap are written). */
unsigned rtf__body_sections(const struct rtf_task *t, struct rtf__section *out, unsigned cap);
/* The longest critical section of t on resource res, -1 when t never takes it. */
int64_t rtf__body_longest(const struct rtf_task *t, unsigned res);
bool rtf__body_uses(const struct rtf_task *t, unsigned res);

/* The state of t's arrival stream for a run's (or simulation's) seed. */
uint64_t rtf__arrival_seed(uint64_t seed, const char *task_name);
/* The next inter-arrival time of t: its period when periodic, else uniform in
 * [period, sporadic_max] from the stream. */
int64_t rtf__arrival_gap(const struct rtf_task *t, uint64_t *state);

#endif
