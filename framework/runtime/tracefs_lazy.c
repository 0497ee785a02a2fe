/* tracefs_lazy.c - the libtracefs functions rtframe calls, as trampolines
 * (tracefs_lazy.h).
 *
 * One list (RTF_TRACEFS_FUNCS) names each function with its prototype from
 * <tracefs.h>, the arguments it forwards and the value it returns when libtracefs
 * cannot be used (errno ELIBACC, then the function's own failure value); each entry
 * becomes a hidden definition of that function (RTF__LAZYLIB_FN, rtf_lazylib.h)
 * that resolves the real one on its first call: dlopen of RTF_TRACEFS_SONAME once
 * per process, dlsym cached. A function ktrace.c starts to call goes into the list
 * (the link fails until it does).
 */
#include <errno.h>
#include <stdbool.h>
#include <string.h>
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic" /* libtraceevent: enumerator beyond int */
#include <tracefs.h>
#pragma GCC diagnostic pop

#include "rtf_build.h"
#include "rtf_lazylib.h"
#include "tracefs_lazy.h"

static struct rtf__lazylib g_fs = RTF__LAZYLIB_INIT(RTF_TRACEFS_SONAME);

#define FAIL_INT (errno = ELIBACC, -1)
#define FAIL_PTR (errno = ELIBACC, NULL)

/* X(return type, name, (parameters), (arguments), failure value); V(name,
 * (parameters), (arguments)) for the void ones. */
#define RTF_TRACEFS_FUNCS(X, V)                                                         \
	X(int, tracefs_event_enable,                                                    \
	  (struct tracefs_instance *instance, const char *system, const char *event),   \
	  (instance, system, event), FAIL_INT)                                          \
	X(struct tracefs_instance *, tracefs_instance_create, (const char *name),       \
	  (name), FAIL_PTR)                                                             \
	X(int, tracefs_instance_destroy, (struct tracefs_instance *instance),           \
	  (instance), FAIL_INT)                                                         \
	X(bool, tracefs_instance_exists, (const char *name), (name),                    \
	  (errno = ELIBACC, false))                                                     \
	X(int, tracefs_instance_file_open,                                              \
	  (struct tracefs_instance *instance, const char *file, int mode),              \
	  (instance, file, mode), FAIL_INT)                                             \
	X(char *, tracefs_instance_file_read,                                           \
	  (struct tracefs_instance *instance, const char *file, int *psize),            \
	  (instance, file, psize), FAIL_PTR)                                            \
	X(int, tracefs_instance_file_write,                                             \
	  (struct tracefs_instance *instance, const char *file, const char *str),       \
	  (instance, file, str), FAIL_INT)                                              \
	V(tracefs_instance_free, (struct tracefs_instance *instance), (instance))       \
	X(char *, tracefs_instance_get_dir, (struct tracefs_instance *instance),        \
	  (instance), FAIL_PTR)                                                         \
	X(int, tracefs_instance_set_affinity_set,                                       \
	  (struct tracefs_instance *instance, cpu_set_t *set, size_t set_size),         \
	  (instance, set, set_size), FAIL_INT)                                          \
	V(tracefs_put_tracing_file, (char *name), (name))                               \
	X(int, tracefs_trace_off, (struct tracefs_instance *instance), (instance),      \
	  FAIL_INT)                                                                     \
	X(int, tracefs_trace_on, (struct tracefs_instance *instance), (instance),       \
	  FAIL_INT)                                                                     \
	X(const char *, tracefs_tracing_dir, (void), (), FAIL_PTR)                      \
	X(int, tracefs_tracing_dir_is_mounted, (bool mount, const char **path),         \
	  (mount, path), FAIL_INT)

#define RTF__LAZYLIB_THIS g_fs
RTF__LAZYLIB_DEFINE_ALL(RTF_TRACEFS_FUNCS)

static void resolve_all(void)
{
	RTF__LAZYLIB_RESOLVE_ALL(RTF_TRACEFS_FUNCS)
}

/* checked before an instance is half made */
const char *rtf__tracefs_error(void)
{
	return rtf__lazylib_check(&g_fs, resolve_all);
}

int rtf__tracefs_lazy_soname_for_test(const char *soname)
{
	return rtf__lazylib_set_soname(&g_fs, soname);
}
