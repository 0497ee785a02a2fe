/* fuzz_records.c - see fuzz_records.h. */
#include "fuzz_records.h"

#include "fuzz_util.h"

void rtf_fuzz_check_record(const struct rtf_recset *rs, size_t i)
{
	const struct rtf_record *r = &rs->rec[i];
	RTF_FUZZ_ASSERT(r->task < rs->n_tasks, "record %zu: task index %u of %u", i, r->task,
			rs->n_tasks);
	RTF_FUZZ_ASSERT(r->job >= 0, "record %zu: job %lld", i, (long long)r->job);
	RTF_FUZZ_ASSERT(r->start_ns >= r->arrival_ns, "record %zu: start < arrival", i);
	RTF_FUZZ_ASSERT(r->end_ns >= r->start_ns, "record %zu: end < start", i);
	RTF_FUZZ_ASSERT(r->exec_ns >= 0, "record %zu: exec < 0", i);
	RTF_FUZZ_ASSERT(r->cpu >= -1, "record %zu: cpu %d", i, (int)r->cpu);
}
