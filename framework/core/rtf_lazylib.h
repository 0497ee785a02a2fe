/* rtf_lazylib.h - a shared library opened when first used (internal, not API).
 *
 * A library that rtframe calls on some paths only (LTTng session control for a
 * traced run) is not linked into the program: a file of trampolines defines its
 * functions and resolves each one here on its first call, so a command that never
 * calls the library does not map it, nor the libraries it pulls in, at start-up.
 *
 * Guarantees:
 *   - rtf__lazylib_open() dlopens lib->soname once per process, RTLD_NOW |
 *     RTLD_LOCAL (its symbols bind at once and are seen only through this handle);
 *     concurrent first callers wait for the one that opens it. A library that
 *     cannot be opened is not tried again: every later call fails the same way.
 *   - rtf__lazylib_sym() resolves one symbol of it and caches the address in the
 *     caller's slot (atomic: a trampoline may be called from any thread); NULL when
 *     the library cannot be opened or lacks the symbol.
 *   - rtf__lazylib_error() is NULL while nothing failed, else one line naming the
 *     library and what the loader said ("liblttng-ctl.so.0 could not be loaded:
 *     ..."); it stays valid for the life of the process.
 *   - the soname may be replaced before the first use (rtf__lazylib_set_soname),
 *     for tests of the failure path only; it is never read from the environment.
 */
#ifndef RTF_LAZYLIB_H
#define RTF_LAZYLIB_H

#include <pthread.h>
#include <string.h> /* memcpy, for RTF__LAZYLIB_FN */

struct rtf__lazylib {
	const char *soname;     /* the name dlopen is given, e.g. "liblttng-ctl.so.0" */
	pthread_mutex_t lock;   /* held while opening, and while noting a missing symbol */
	int state;              /* 0 not tried, 1 open, -1 failed (atomic) */
	void *handle;
	const char *error;      /* NULL or one of the buffers below (atomic) */
	char open_err[320];
	char sym_err[320];
};

#define RTF__LAZYLIB_INIT(so) { .soname = (so), .lock = PTHREAD_MUTEX_INITIALIZER }

/* 0 when the library is open (opening it on the first call), -ENOENT when it
 * cannot be (rtf__lazylib_error says why). */
int rtf__lazylib_open(struct rtf__lazylib *lib);
/* The address of symbol name in lib, cached in *slot; NULL on failure. */
void *rtf__lazylib_sym(struct rtf__lazylib *lib, const char *name, void **slot);
/* NULL, or the first failure of this library (open, else a missing symbol). */
const char *rtf__lazylib_error(struct rtf__lazylib *lib);
/* Tests only: open soname instead; -EBUSY once the library was tried. */
int rtf__lazylib_set_soname(struct rtf__lazylib *lib, const char *soname);
/* The eager check: lib opened and resolve_all() run (it resolves every function of
 * the library's list, RTF__LAZYLIB_RESOLVE_ALL), so a library that lacks one is named
 * before its first use; NULL, or rtf__lazylib_error's reason. */
const char *rtf__lazylib_check(struct rtf__lazylib *lib, void (*resolve_all)(void));

/* The definition of one function of lib as a trampoline: the prototype of the
 * library's header (ret name params), forwarding args, returning fail when the
 * function cannot be resolved. Hidden, so it satisfies the program's own references
 * and is not exported: neither the library's internal calls nor a plugin bind to it.
 * Meant for an X-macro list of the library's functions (framework/runtime/
 * lttng_ctl_lazy.c); each entry also gets its slot, rtf__slot_NAME. Locals end in
 * '_' so that no parameter name of the list collides with them. */
#define RTF__LAZYLIB_FN(lib, ret, name, params, args, fail)                               \
	static void *rtf__slot_##name;                                                    \
	__attribute__((visibility("hidden"))) ret name params                            \
	{                                                                                 \
		void *sym_ = rtf__lazylib_sym(&(lib), #name, &rtf__slot_##name);          \
		if (!sym_)                                                                \
			return fail;                                                      \
		ret(*fn_) params;                                                         \
		memcpy(&fn_, &sym_, sizeof(fn_));                                         \
		return fn_ args;                                                          \
	}
/* The same for a function returning void: it does nothing when unresolved. */
#define RTF__LAZYLIB_VOID_FN(lib, name, params, args)                                     \
	static void *rtf__slot_##name;                                                    \
	__attribute__((visibility("hidden"))) void name params                           \
	{                                                                                 \
		void *sym_ = rtf__lazylib_sym(&(lib), #name, &rtf__slot_##name);          \
		if (!sym_)                                                                \
			return;                                                           \
		void(*fn_) params;                                                        \
		memcpy(&fn_, &sym_, sizeof(fn_));                                         \
		fn_ args;                                                                 \
	}
/* Resolve an entry now (an eager check that the library has all of the list). */
#define RTF__LAZYLIB_RESOLVE(lib, name) (void)rtf__lazylib_sym(&(lib), #name, &rtf__slot_##name)

/* A file of trampolines says once which library its list belongs to,
 * `#define RTF__LAZYLIB_THIS g_lib` (redefined before the list of a second library),
 * then RTF__LAZYLIB_DEFINE_ALL(LIST) defines every entry of the X-macro list
 * LIST(X, V) (X for functions with a value, V for void ones) as a trampoline, and
 * RTF__LAZYLIB_RESOLVE_ALL(LIST) resolves them all (statements). */
#define RTF__LAZYLIB_THIS_FN(ret, name, params, args, fail)                               \
	RTF__LAZYLIB_FN(RTF__LAZYLIB_THIS, ret, name, params, args, fail)
#define RTF__LAZYLIB_THIS_VOID_FN(name, params, args)                                     \
	RTF__LAZYLIB_VOID_FN(RTF__LAZYLIB_THIS, name, params, args)
#define RTF__LAZYLIB_THIS_RESOLVE(ret, name, params, args, fail)                          \
	RTF__LAZYLIB_RESOLVE(RTF__LAZYLIB_THIS, name);
#define RTF__LAZYLIB_THIS_RESOLVE_VOID(name, params, args)                                \
	RTF__LAZYLIB_RESOLVE(RTF__LAZYLIB_THIS, name);
#define RTF__LAZYLIB_DEFINE_ALL(LIST) LIST(RTF__LAZYLIB_THIS_FN, RTF__LAZYLIB_THIS_VOID_FN)
#define RTF__LAZYLIB_RESOLVE_ALL(LIST) LIST(RTF__LAZYLIB_THIS_RESOLVE, RTF__LAZYLIB_THIS_RESOLVE_VOID)

#endif
