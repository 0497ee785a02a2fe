/* tracefs_lazy.h - libtracefs, loaded when first called (tracefs_lazy.c).
 *
 * rtframe does not link libtracefs: tracefs_lazy.c defines every function of
 * <tracefs.h> that ktrace.c calls, each resolving the real one on its first call
 * (rtf_lazylib.h). Only a run (as root, its sweep of dead runs' instances and its
 * kernel trace) maps it. When it cannot be loaded, each function fails as
 * libtracefs does, with errno = ELIBACC (-1 for an int, NULL for a pointer, false
 * for a bool; a void one does nothing), and rtf_ktrace_start says so in one line
 * naming it.
 */
#ifndef RTF_TRACEFS_LAZY_H
#define RTF_TRACEFS_LAZY_H

/* NULL when libtracefs is (now) loaded and has every function rtframe calls, else
 * one line naming it and why it could not be used. Loads it when not yet tried. */
const char *rtf__tracefs_error(void);
/* Tests only (tests/test_lazylib.c): load soname instead of the one rtframe was
 * built with, to exercise the failure path; -EBUSY once the library was tried. */
int rtf__tracefs_lazy_soname_for_test(const char *soname);

#endif
