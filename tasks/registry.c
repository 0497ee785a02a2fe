/* registry.c - the task-kind registry: built-in kinds, then plugins.
 * Adding a kind: one file with its table, one line in builtins[] below. */
#include "rtf_task.h"

#include <errno.h>
#include <string.h>

#define RTF_BUILTIN(sym) extern const struct rtf_task_kind sym;
RTF_BUILTIN(rtf_kind_quadrotor)
RTF_BUILTIN(rtf_kind_controller)
RTF_BUILTIN(rtf_kind_load)
#undef RTF_BUILTIN

#define RTF_KIND_MAX 64

static const struct rtf_task_kind *table[RTF_KIND_MAX];
static unsigned n_table;
static int builtins_done;

static void add_builtins(void)
{
	if (builtins_done)
		return;
	builtins_done = 1;
	const struct rtf_task_kind *b[] = {
		&rtf_kind_quadrotor, &rtf_kind_controller, &rtf_kind_load,
	};
	for (unsigned i = 0; i < sizeof(b) / sizeof(b[0]); i++)
		table[n_table++] = b[i];
}

const struct rtf_task_kind *rtf_kind_find(const char *name)
{
	add_builtins();
	for (unsigned i = 0; name && i < n_table; i++)
		if (strcmp(table[i]->name, name) == 0)
			return table[i];
	return NULL;
}

const struct rtf_task_kind *rtf_kind_at(unsigned i)
{
	add_builtins();
	return i < n_table ? table[i] : NULL;
}

int rtf_kind_register(const struct rtf_task_kind *kind)
{
	add_builtins();
	if (!kind || kind->version < 1 || !kind->name || !kind->name[0] || !kind->init ||
	    !kind->job)
		return -EINVAL;
	if (rtf_kind_find(kind->name))
		return -EEXIST;
	if (n_table >= RTF_KIND_MAX)
		return -ENOSPC;
	table[n_table++] = kind;
	return 0;
}
