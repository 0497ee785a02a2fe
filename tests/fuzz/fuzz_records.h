/* fuzz_records.h - the record invariants that the harnesses of the record readers
 * (fuzz_csv.c: the instance CSV; fuzz_ctf.c: the direct CTF reader) share.
 */
#ifndef RTF_FUZZ_RECORDS_H
#define RTF_FUZZ_RECORDS_H

#include <stddef.h>

#include "rtf_record.h"

/* Record i of rs, as any reader may return it: a valid task index, job >= 0,
 * start >= arrival, end >= start, exec >= 0, cpu >= -1 (aborts naming the first
 * that does not hold). */
void rtf_fuzz_check_record(const struct rtf_recset *rs, size_t i);

#endif
