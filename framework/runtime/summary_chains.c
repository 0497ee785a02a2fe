/* summary_chains.c - the cause-effect chains of a run or a simulation: chains.csv in
 * the run directory, "chains" in summary.json and the chain lines of the console
 * summary (definitions in tcc/rtf_chains.h).
 *
 * Guarantees: nothing is written for a set without chains (files and outputs stay
 * as they were); every chain of the set appears, in file order, also one without any
 * complete instance (its distributions are then null / "-").
 */
#include "rtf_summary.h"

#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_chains.h"
#include "rtf_json.h"
#include "rtf_time.h"

int rtf_summary_chains_json(FILE *out, const struct rtf_taskset *set,
			    const struct rtf_recset *rs)
{
	if (!set->n_chains)
		return 0;
	struct rtf_chain_result *r;
	int rc = rtf_chains_compute(set, rs, &r);
	if (rc < 0)
		return rc;
	fputs(",\"chains\":{", out);
	for (unsigned c = 0; c < set->n_chains; c++) {
		const struct rtf_chain *ch = &set->chains[c];
		if (c)
			fputc(',', out);
		rtf_json_str(out, ch->name);
		fputs(":{\"tasks\":[", out);
		for (unsigned i = 0; i < ch->n_tasks; i++) {
			if (i)
				fputc(',', out);
			rtf_json_str(out, set->tasks[ch->tasks[i]].name);
		}
		fputs("],\"deadline_ns\":", out);
		if (ch->deadline_ns)
			fprintf(out, "%" PRId64, ch->deadline_ns);
		else
			fputs("null", out);
		fprintf(out, ",\"instances\":%zu,\"reactions\":%zu", r[c].n, r[c].n_reaction);
		if (ch->deadline_ns)
			fprintf(out, ",\"misses\":%zu", r[c].misses);
		else
			fputs(",\"misses\":null", out);
		rtf_summary_dist_json(out, "age", &r[c].age, r[c].n > 0);
		rtf_summary_dist_json(out, "reaction", &r[c].reaction, r[c].n_reaction > 0);
		fputc('}', out);
	}
	fputc('}', out);
	rtf_chains_free(r, set->n_chains);
	return ferror(out) ? -EIO : 0;
}

void rtf_summary_chains_print(FILE *out, const struct rtf_taskset *set,
			      const struct rtf_recset *rs)
{
	if (!set->n_chains)
		return;
	struct rtf_chain_result *r;
	if (rtf_chains_compute(set, rs, &r) < 0) {
		fprintf(out, "rtframe: out of memory printing the chains\n");
		return;
	}
	int w = 5;
	for (unsigned c = 0; c < set->n_chains; c++) {
		int l = (int)strlen(set->chains[c].name);
		if (l > w)
			w = l > 24 ? 24 : l;
	}
	fprintf(out, "%-*s %9s %6s  %-22s %-22s %s\n", w, "chain", "instances", "miss",
		"data age p50/p99/max", "reaction p50/p99/max", "tasks");
	for (unsigned c = 0; c < set->n_chains; c++) {
		const struct rtf_chain *ch = &set->chains[c];
		char a[64], re[64], miss[24] = "-", tasks[256];
		rtf_summary_dist_triple(a, sizeof(a), &r[c].age, r[c].n > 0);
		rtf_summary_dist_triple(re, sizeof(re), &r[c].reaction, r[c].n_reaction > 0);
		if (ch->deadline_ns)
			snprintf(miss, sizeof(miss), "%zu", r[c].misses);
		size_t o = 0;
		tasks[0] = '\0';
		for (unsigned i = 0; i < ch->n_tasks && o < sizeof(tasks); i++)
			o += (size_t)snprintf(tasks + o, sizeof(tasks) - o, "%s%s", i ? " -> " : "",
					      set->tasks[ch->tasks[i]].name);
		fprintf(out, "%-*.*s %9zu %6s  %-22s %-22s %s\n", w, w, ch->name, r[c].n, miss, a,
			re, tasks);
	}
	fputs("data age: end of a last-task job minus the start of the first-task job whose "
	      "data it used; reaction: Duerr et al. 2019, implicit communication.\n", out);
	rtf_chains_free(r, set->n_chains);
}

int rtf_chains_write_rundir(struct rtf_rundir *rd, const struct rtf_taskset *set,
			    const struct rtf_recset *rs, struct rtf_diag *diag)
{
	if (!set->n_chains)
		return 0;
	struct rtf_chain_result *r;
	int rc = rtf_chains_compute(set, rs, &r);
	if (rc < 0)
		return rtf_diag_set(diag, rc, rd->path, 0, "chains.csv: %s", rtf_strerror(rc));
	FILE *f = rtf_rundir_fopen(rd, "chains.csv", diag);
	if (!f) {
		rtf_chains_free(r, set->n_chains);
		return -EIO;
	}
	rc = rtf_chains_write_csv(r, set->n_chains, f);
	rtf_chains_free(r, set->n_chains);
	if (rc < 0) {
		rtf_rundir_abort(rd, f, "chains.csv");
		return rtf_diag_set(diag, rc, rd->path, 0, "chains.csv: cannot write: %s",
				    rtf_strerror(rc));
	}
	return rtf_rundir_commit(rd, f, "chains.csv", diag);
}
