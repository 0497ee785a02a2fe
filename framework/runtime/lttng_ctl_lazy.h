/* lttng_ctl_lazy.h - liblttng-ctl, loaded when first called (lttng_ctl_lazy.c).
 *
 * rtframe does not link liblttng-ctl: lttng_ctl_lazy.c defines every function of
 * <lttng/lttng.h> that trace_lttng.c calls, each resolving the real one on its
 * first call (rtf_lazylib.h). A command that never controls a session (check,
 * simulate, tcc, ...) therefore never maps liblttng-ctl, nor libxml2, ICU and
 * libstdc++ that it pulls in. When the library cannot be loaded, each function
 * returns its own failure value (a negative LTTNG_ERR_* for an int, LTTNG_ERR_UNK
 * for an lttng_error_code, NULL for a pointer, the ERROR value of a status enum;
 * a void function does nothing) and lttng_strerror() returns the loader's one-line
 * reason, naming the library.
 */
#ifndef RTF_LTTNG_CTL_LAZY_H
#define RTF_LTTNG_CTL_LAZY_H

/* NULL when liblttng-ctl is (now) loaded and has every function rtframe calls,
 * else one line naming it and why it could not be used. Loads it when not yet
 * tried. */
const char *rtf__lttng_ctl_error(void);
/* Tests only (tests/test_lazylib.c): load soname instead of the one rtframe was
 * built with, to exercise the failure path; -EBUSY once the library was tried. */
int rtf__lttng_ctl_lazy_soname_for_test(const char *soname);

#endif
