/* bt2_lazy.h - libbabeltrace2, loaded when first called (bt2_lazy.c).
 *
 * rtframe does not link libbabeltrace2: bt2_lazy.c defines every function of
 * <babeltrace2/babeltrace.h> that trace_reader.c calls, each resolving the real one
 * on its first call (rtf_lazylib.h). A command that never reads a trace with it
 * (everything but reading a trace the direct CTF reader does not take in full)
 * therefore never maps libbabeltrace2, nor GLib behind it. trace_reader.c asks
 * rtf__bt2_error() before it forks the child that decodes, so the library is
 * loaded in the parent (the child does not run the dynamic loader) and a missing
 * one is one line naming it.
 */
#ifndef RTF_BT2_LAZY_H
#define RTF_BT2_LAZY_H

/* NULL when libbabeltrace2 is (now) loaded and has every function rtframe calls,
 * else one line naming it and why it could not be used. Loads it when not yet
 * tried. */
const char *rtf__bt2_error(void);
/* Tests only (tests/test_lazylib.c): load soname instead of the one rtframe was
 * built with, to exercise the failure path; -EBUSY once the library was tried. */
int rtf__bt2_lazy_soname_for_test(const char *soname);

#endif
