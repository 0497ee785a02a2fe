/* tracecmd_lazy.c - the libtraceevent and libtracecmd functions rtframe calls, as
 * trampolines (tracecmd_lazy.h).
 *
 * Two lists, one per library (RTF_TRACEEVENT_FUNCS, RTF_TRACECMD_FUNCS), name each
 * function with its prototype from <event-parse.h> / <trace-cmd.h>, the arguments
 * it forwards and the value it returns when its library cannot be used; each entry
 * becomes a hidden definition of that function (RTF__LAZYLIB_FN, rtf_lazylib.h)
 * that resolves the real one on its first call: dlopen of RTF_TRACEEVENT_SONAME /
 * RTF_TRACECMD_SONAME once per process, dlsym cached. libtracecmd needs
 * libtraceevent itself, so both handles name the same libtraceevent: the
 * struct tep_handle tracecmd_get_tep returns is the one the tep_ functions take. A
 * function why.c starts to call goes into its list (the link fails until it does).
 */
#include <string.h>
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic" /* libtraceevent: enumerator beyond int */
#include <event-parse.h>
#include <trace-cmd.h>
#pragma GCC diagnostic pop

#include "rtf_build.h"
#include "rtf_lazylib.h"
#include "tracecmd_lazy.h"

static struct rtf__lazylib g_tep = RTF__LAZYLIB_INIT(RTF_TRACEEVENT_SONAME);
static struct rtf__lazylib g_cmd = RTF__LAZYLIB_INIT(RTF_TRACECMD_SONAME);

/* X(return type, name, (parameters), (arguments), failure value); V(name,
 * (parameters), (arguments)) for the void ones. */
#define RTF_TRACEEVENT_FUNCS(X, V)                                                      \
	X(int, tep_data_pid, (struct tep_handle *tep, struct tep_record *rec),          \
	  (tep, rec), -1)                                                               \
	X(int, tep_data_type, (struct tep_handle *tep, struct tep_record *rec),         \
	  (tep, rec), -1)                                                               \
	X(struct tep_event *, tep_find_event_by_name,                                   \
	  (struct tep_handle *tep, const char *sys, const char *name), (tep, sys, name), \
	  NULL)                                                                         \
	X(struct tep_format_field *, tep_find_field,                                    \
	  (struct tep_event *event, const char *name), (event, name), NULL)             \
	X(int, tep_get_cpus, (struct tep_handle *tep), (tep), 0)                        \
	X(void *, tep_get_field_raw,                                                    \
	  (struct trace_seq *s, struct tep_event *event, const char *name,              \
	   struct tep_record *record, int *len, int err),                               \
	  (s, event, name, record, len, err), NULL)                                     \
	X(int, tep_get_field_val,                                                       \
	  (struct trace_seq *s, struct tep_event *event, const char *name,              \
	   struct tep_record *record, unsigned long long *val, int err),                \
	  (s, event, name, record, val, err), -1)

#define RTF_TRACECMD_FUNCS(X, V)                                                        \
	V(tracecmd_close, (struct tracecmd_input *handle), (handle))                   \
	X(struct tep_handle *, tracecmd_get_tep, (struct tracecmd_input *handle),       \
	  (handle), NULL)                                                               \
	X(int, tracecmd_iterate_events,                                                 \
	  (struct tracecmd_input *handle, cpu_set_t *cpus, int cpu_size,                \
	   int (*callback)(struct tracecmd_input *, struct tep_record *, int, void *),  \
	   void *callback_data),                                                        \
	  (handle, cpus, cpu_size, callback, callback_data), -1)                        \
	X(struct tracecmd_input *, tracecmd_open, (const char *file, int flags),        \
	  (file, flags), NULL)                                                          \
	V(tracecmd_set_loglevel, (enum tep_loglevel level), (level))

#define RTF__LAZYLIB_THIS g_tep
RTF__LAZYLIB_DEFINE_ALL(RTF_TRACEEVENT_FUNCS)

static void resolve_tep(void)
{
	RTF__LAZYLIB_RESOLVE_ALL(RTF_TRACEEVENT_FUNCS)
}

#undef RTF__LAZYLIB_THIS
#define RTF__LAZYLIB_THIS g_cmd
RTF__LAZYLIB_DEFINE_ALL(RTF_TRACECMD_FUNCS)

static void resolve_cmd(void)
{
	RTF__LAZYLIB_RESOLVE_ALL(RTF_TRACECMD_FUNCS)
}

/* both checked before a file is half read */
const char *rtf__tracecmd_error(void)
{
	const char *why = rtf__lazylib_check(&g_tep, resolve_tep);
	return why ? why : rtf__lazylib_check(&g_cmd, resolve_cmd);
}

int rtf__tracecmd_lazy_soname_for_test(const char *soname)
{
	return rtf__lazylib_set_soname(&g_cmd, soname);
}
