/* lazylib.c - dlopen once, dlsym cached (rtf_lazylib.h).
 *
 * The fast path of a trampoline's call is one acquire load of its slot; the first
 * call of each function takes the library's mutex only when the library has not
 * been opened yet (double-checked on lib->state), then dlsym's without a lock
 * (dlsym is thread-safe) and publishes the address with a release store. Two
 * threads resolving the same symbol at once store the same address. */
#include "rtf_lazylib.h"

#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>

int rtf__lazylib_open(struct rtf__lazylib *lib)
{
	int st = __atomic_load_n(&lib->state, __ATOMIC_ACQUIRE);
	if (st == 0) {
		pthread_mutex_lock(&lib->lock);
		st = __atomic_load_n(&lib->state, __ATOMIC_RELAXED);
		if (st == 0) {
			void *h = dlopen(lib->soname, RTLD_NOW | RTLD_LOCAL);
			if (h) {
				lib->handle = h;
				st = 1;
			} else {
				const char *why = dlerror();
				snprintf(lib->open_err, sizeof(lib->open_err),
					 "%s could not be loaded: %s", lib->soname,
					 why ? why : "unknown reason");
				__atomic_store_n(&lib->error, lib->open_err, __ATOMIC_RELEASE);
				st = -1;
			}
			__atomic_store_n(&lib->state, st, __ATOMIC_RELEASE);
		}
		pthread_mutex_unlock(&lib->lock);
	}
	return st == 1 ? 0 : -ENOENT;
}

void *rtf__lazylib_sym(struct rtf__lazylib *lib, const char *name, void **slot)
{
	void *p = __atomic_load_n(slot, __ATOMIC_ACQUIRE);
	if (p)
		return p;
	if (rtf__lazylib_open(lib) < 0)
		return NULL;
	p = dlsym(lib->handle, name);
	if (!p) {
		pthread_mutex_lock(&lib->lock);
		if (!__atomic_load_n(&lib->error, __ATOMIC_RELAXED)) {
			snprintf(lib->sym_err, sizeof(lib->sym_err), "%s has no function %s "
				 "(another version than rtframe was built with?)", lib->soname, name);
			__atomic_store_n(&lib->error, lib->sym_err, __ATOMIC_RELEASE);
		}
		pthread_mutex_unlock(&lib->lock);
		return NULL;
	}
	__atomic_store_n(slot, p, __ATOMIC_RELEASE);
	return p;
}

const char *rtf__lazylib_error(struct rtf__lazylib *lib)
{
	return __atomic_load_n(&lib->error, __ATOMIC_ACQUIRE);
}

int rtf__lazylib_set_soname(struct rtf__lazylib *lib, const char *soname)
{
	pthread_mutex_lock(&lib->lock);
	int rc = -EBUSY;
	if (__atomic_load_n(&lib->state, __ATOMIC_RELAXED) == 0) {
		lib->soname = soname;
		rc = 0;
	}
	pthread_mutex_unlock(&lib->lock);
	return rc;
}

const char *rtf__lazylib_check(struct rtf__lazylib *lib, void (*resolve_all)(void))
{
	if (rtf__lazylib_open(lib) == 0)
		resolve_all();
	return rtf__lazylib_error(lib);
}
