/* registry.c - the scheduler-plugin registry: built-in policies, then plugins.
 * Adding a policy: one file with its table, one line in builtins[] below. */
#include "rtf_sched.h"

#include <errno.h>
#include <string.h>

#define RTF_BUILTIN(sym) extern const struct rtf_sched_ops sym;
RTF_BUILTIN(rtf_sched_rm)
RTF_BUILTIN(rtf_sched_dm)
RTF_BUILTIN(rtf_sched_edf)
RTF_BUILTIN(rtf_sched_fifo)
RTF_BUILTIN(rtf_sched_nice)
RTF_BUILTIN(rtf_sched_other)
RTF_BUILTIN(rtf_sched_llf)
#undef RTF_BUILTIN

#define RTF_SCHED_MAX 64

static const struct rtf_sched_ops *table[RTF_SCHED_MAX];
static unsigned n_table;
static int builtins_done;

static void add_builtins(void)
{
	if (builtins_done)
		return;
	builtins_done = 1;
	const struct rtf_sched_ops *b[] = {
		&rtf_sched_rm, &rtf_sched_dm, &rtf_sched_edf, &rtf_sched_fifo,
		&rtf_sched_nice, &rtf_sched_other, &rtf_sched_llf,
	};
	for (unsigned i = 0; i < sizeof(b) / sizeof(b[0]); i++)
		table[n_table++] = b[i];
}

static const struct rtf_sched_ops *find_n(const char *name, size_t len)
{
	add_builtins();
	for (unsigned i = 0; i < n_table; i++)
		if (strlen(table[i]->name) == len && strncmp(table[i]->name, name, len) == 0)
			return table[i];
	return NULL;
}

const struct rtf_sched_ops *rtf_sched_find(const char *spec)
{
	if (!spec)
		return NULL;
	const char *colon = strchr(spec, ':');
	return find_n(spec, colon ? (size_t)(colon - spec) : strlen(spec));
}

const struct rtf_sched_ops *rtf_sched_at(unsigned i)
{
	add_builtins();
	return i < n_table ? table[i] : NULL;
}

int rtf_sched_register(const struct rtf_sched_ops *ops)
{
	add_builtins();
	if (!ops || ops->version < 1 || !ops->name || !ops->name[0] || !ops->assign)
		return -EINVAL;
	if (rtf_sched_find(ops->name))
		return -EEXIST;
	if (n_table >= RTF_SCHED_MAX)
		return -ENOSPC;
	table[n_table++] = ops;
	return 0;
}

const struct rtf_sched_ops *rtf_sched_resolve(const char *spec, const char **arg,
					      struct rtf_diag *diag)
{
	const struct rtf_sched_ops *o = rtf_sched_find(spec);
	if (!o) {
		char names[512] = "";
		for (unsigned i = 0; rtf_sched_at(i); i++) {
			if (i)
				strncat(names, ", ", sizeof(names) - strlen(names) - 1);
			strncat(names, rtf_sched_at(i)->name, sizeof(names) - strlen(names) - 1);
		}
		rtf_diag_set(diag, -EINVAL, NULL, 0, "unknown scheduler '%s' (known: %s)",
			     spec ? spec : "", names);
		return NULL;
	}
	const char *colon = strchr(spec, ':');
	if (arg)
		*arg = colon ? colon + 1 : NULL;
	return o;
}
