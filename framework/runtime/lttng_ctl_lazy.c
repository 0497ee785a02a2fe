/* lttng_ctl_lazy.c - the liblttng-ctl functions rtframe calls, as trampolines
 * (lttng_ctl_lazy.h).
 *
 * One list (RTF_LTTNG_CTL_FUNCS) names each function with its prototype, the
 * arguments it forwards and the value it returns when liblttng-ctl cannot be used;
 * each entry becomes a definition of that function, so the compiler checks it
 * against <lttng/lttng.h>. A trampoline (RTF__LAZYLIB_FN) resolves the real
 * function once (dlopen of RTF_LTTNG_CTL_SONAME once per process, dlsym cached:
 * rtf_lazylib.h) and then only calls through the cached address. The trampolines
 * are hidden: they satisfy rtframe's own references and are not exported, so the
 * library's internal calls and any plugin never bind to them. A function
 * trace_lttng.c starts to call goes into the list (the link fails until it does).
 */
#include <errno.h>
#include <lttng/lttng.h>
#include <string.h>

#include "lttng_ctl_lazy.h"
#include "rtf_build.h"
#include "rtf_lazylib.h"

static struct rtf__lazylib g_ctl = RTF__LAZYLIB_INIT(RTF_LTTNG_CTL_SONAME);

#define FAIL_INT (-LTTNG_ERR_UNK)
#define FAIL_EC LTTNG_ERR_UNK
#define FAIL_DH LTTNG_DESTRUCTION_HANDLE_STATUS_ERROR
#define FAIL_TH LTTNG_PROCESS_ATTR_TRACKER_HANDLE_STATUS_ERROR

/* X(return type, name, (parameters), (arguments), failure value); V(...) for the
 * void ones, which do nothing when the library is missing. lttng_strerror is
 * written out below. */
#define RTF_LTTNG_CTL_FUNCS(X, V)                                                       \
	X(int, lttng_add_context,                                                       \
	  (struct lttng_handle *h, struct lttng_event_context *ctx, const char *ev,     \
	   const char *ch), (h, ctx, ev, ch), FAIL_INT)                                 \
	X(struct lttng_channel *, lttng_channel_create, (struct lttng_domain *d), (d), NULL) \
	V(lttng_channel_destroy, (struct lttng_channel *c), (c))                        \
	X(int, lttng_channel_get_discarded_event_count,                                 \
	  (struct lttng_channel *c, uint64_t *n), (c, n), FAIL_INT)                     \
	X(int, lttng_channel_get_lost_packet_count,                                     \
	  (struct lttng_channel *c, uint64_t *n), (c, n), FAIL_INT)                     \
	X(int, lttng_channel_set_blocking_timeout,                                      \
	  (struct lttng_channel *c, int64_t t), (c, t), FAIL_INT)                       \
	X(struct lttng_handle *, lttng_create_handle,                                   \
	  (const char *s, struct lttng_domain *d), (s, d), NULL)                        \
	X(enum lttng_error_code, lttng_create_session_ext,                              \
	  (struct lttng_session_descriptor *d), (d), FAIL_EC)                           \
	X(int, lttng_data_pending, (const char *s), (s), FAIL_INT)                      \
	V(lttng_destroy_handle, (struct lttng_handle *h), (h))                          \
	X(enum lttng_error_code, lttng_destroy_session_ext,                             \
	  (const char *s, struct lttng_destruction_handle **h), (s, h), FAIL_EC)        \
	V(lttng_destruction_handle_destroy, (struct lttng_destruction_handle *h), (h))  \
	X(enum lttng_destruction_handle_status, lttng_destruction_handle_get_result,    \
	  (const struct lttng_destruction_handle *h, enum lttng_error_code *r), (h, r), \
	  FAIL_DH)                                                                      \
	X(enum lttng_destruction_handle_status,                                         \
	  lttng_destruction_handle_wait_for_completion,                                 \
	  (struct lttng_destruction_handle *h, int ms), (h, ms), FAIL_DH)               \
	X(int, lttng_enable_channel, (struct lttng_handle *h, struct lttng_channel *c), \
	  (h, c), FAIL_INT)                                                             \
	X(int, lttng_enable_event_with_exclusions,                                      \
	  (struct lttng_handle *h, struct lttng_event *e, const char *ch,               \
	   const char *filter, int n, char **names), (h, e, ch, filter, n, names), FAIL_INT) \
	X(struct lttng_event *, lttng_event_create, (void), (), NULL)                   \
	V(lttng_event_destroy, (struct lttng_event *e), (e))                            \
	X(int, lttng_list_channels, (struct lttng_handle *h, struct lttng_channel **c), \
	  (h, c), FAIL_INT)                                                             \
	X(int, lttng_list_sessions, (struct lttng_session **s), (s), FAIL_INT)          \
	X(int, lttng_list_tracepoints, (struct lttng_handle *h, struct lttng_event **e), \
	  (h, e), FAIL_INT)                                                             \
	V(lttng_process_attr_tracker_handle_destroy,                                    \
	  (struct lttng_process_attr_tracker_handle *h), (h))                           \
	X(enum lttng_process_attr_tracker_handle_status,                                \
	  lttng_process_attr_tracker_handle_set_tracking_policy,                        \
	  (const struct lttng_process_attr_tracker_handle *h, enum lttng_tracking_policy p), \
	  (h, p), FAIL_TH)                                                              \
	X(enum lttng_process_attr_tracker_handle_status,                                \
	  lttng_process_attr_virtual_process_id_tracker_handle_add_pid,                 \
	  (const struct lttng_process_attr_tracker_handle *h, pid_t pid), (h, pid), FAIL_TH) \
	X(int, lttng_session_daemon_alive, (void), (), FAIL_INT)                        \
	V(lttng_session_descriptor_destroy, (struct lttng_session_descriptor *d), (d))  \
	X(struct lttng_session_descriptor *, lttng_session_descriptor_local_create,     \
	  (const char *name, const char *path), (name, path), NULL)                     \
	X(enum lttng_error_code, lttng_session_get_creation_time,                       \
	  (const struct lttng_session *s, uint64_t *t), (s, t), FAIL_EC)                \
	X(enum lttng_error_code, lttng_session_get_tracker_handle,                      \
	  (const char *s, enum lttng_domain_type d, enum lttng_process_attr a,          \
	   struct lttng_process_attr_tracker_handle **h), (s, d, a, h), FAIL_EC)        \
	X(int, lttng_start_tracing, (const char *s), (s), FAIL_INT)                     \
	X(int, lttng_stop_tracing_no_wait, (const char *s), (s), FAIL_INT)

#define RTF__LAZYLIB_THIS g_ctl
RTF__LAZYLIB_DEFINE_ALL(RTF_LTTNG_CTL_FUNCS)

/* The library's own message for its codes; while it cannot be used (not loaded,
 * or a function missing), that reason instead, whatever the code, so the caller's
 * "...: %s" names the library. */
static void *rtf__slot_lttng_strerror;
__attribute__((visibility("hidden"))) const char *lttng_strerror(int code)
{
	const char *why = rtf__lazylib_error(&g_ctl);
	if (why)
		return why;
	void *p = rtf__lazylib_sym(&g_ctl, "lttng_strerror", &rtf__slot_lttng_strerror);
	if (!p)
		return rtf__lazylib_error(&g_ctl);
	const char *(*fn)(int);
	memcpy(&fn, &p, sizeof(fn));
	return fn(code);
}

static void resolve_all(void)
{
	RTF__LAZYLIB_RESOLVE_ALL(RTF_LTTNG_CTL_FUNCS)
	RTF__LAZYLIB_RESOLVE(g_ctl, lttng_strerror);
}

/* checked before a session is half made */
const char *rtf__lttng_ctl_error(void)
{
	return rtf__lazylib_check(&g_ctl, resolve_all);
}

int rtf__lttng_ctl_lazy_soname_for_test(const char *soname)
{
	return rtf__lazylib_set_soname(&g_ctl, soname);
}
