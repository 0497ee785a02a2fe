/* tracecmd_lazy.h - libtracecmd and libtraceevent, loaded when first called
 * (tracecmd_lazy.c).
 *
 * rtframe links neither: tracecmd_lazy.c defines every function of <trace-cmd.h>
 * and <event-parse.h> that why.c calls, each resolving the real one on its first
 * call (rtf_lazylib.h). Only reading a run's kernel/trace.dat (rtframe why) maps
 * them. When one cannot be loaded, each of its functions returns its failure value
 * (NULL for a pointer, -1 for an int, 0 for a count; a void one does nothing) and
 * why.c refuses the file in one line naming the library.
 */
#ifndef RTF_TRACECMD_LAZY_H
#define RTF_TRACECMD_LAZY_H

/* NULL when libtraceevent and libtracecmd are (now) loaded and have every function
 * rtframe calls, else one line naming the first that could not be used and why.
 * Loads them when not yet tried. */
const char *rtf__tracecmd_error(void);
/* Tests only (tests/test_lazylib.c): load soname instead of libtracecmd's, to
 * exercise the failure path; -EBUSY once the library was tried. */
int rtf__tracecmd_lazy_soname_for_test(const char *soname);

#endif
