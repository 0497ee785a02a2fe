/* fuzz_taskset.h - invariants of a loaded task set, shared by the YAML loader
 * harnesses (fuzz_config.c, fuzz_override.c). */
#ifndef RTF_FUZZ_TASKSET_H
#define RTF_FUZZ_TASKSET_H

#include <stddef.h>

#include "rtf_config.h"

/* What the loader guarantees of a set it accepted (rtf_config.h, issue text):
 * unique non-empty task names, 0 < period, 0 < deadline <= period,
 * 0 <= wcet <= deadline, offsets >= 0, a resolved kind for each task, CPUs listed;
 * rtf_taskset_print and rtf_config_line run on it. Aborts when one fails. */
void rtf_fuzz_check_taskset(const struct rtf_taskset *set);

/* Save set, load the file again, require an equal set, save that one and require
 * the same text apart from comment lines (which also covers the kind blocks,
 * opaque here). Aborts on any
 * difference or failure; frees what it loaded. */
void rtf_fuzz_check_save_load(const struct rtf_taskset *set);

#endif
