/* trace_probe.c - test helper for tests/test_trace.c: drives the tracing API
 * (rtf_trace.h) the way the runtime does, without threads or a real task set.
 *
 *   trace_probe TRACE_DIR [--tasks K] [--jobs N] [--csv FILE] [--contexts LIST]
 *               [--external] [--hold-ms MS] [--gap-us US] [--rate R] [--lose L]
 *               [--name SET] [--gate PATH]
 *
 * Begins a session on TRACE_DIR for a synthetic set of K tasks ("t0".."tK-1"),
 * emits run_begin, K task events and N jobs per task (deterministic l, s, f, c, d,
 * cpu; interleaved across tasks), run_end, then ends the session. --csv writes the
 * records it emitted as an instance CSV (what the trace must read back to).
 * --name gives the task set's name in run_begin (default "probe"); --hold-ms
 * sleeps after begin and before the first job (a window to kill the session
 * daemon in); --gap-us sleeps between jobs; --rate gives the tracer a
 * (false) event rate to size its channel from; --lose L leaves the last L job
 * events out of the trace while run_end still counts them (a trace cut short);
 * --gate PATH creates PATH.ready once the session has begun and waits (at most
 * 60 s) until PATH.go exists before the first event (the test changes the
 * session in between, with no timing involved). Prints one JSON line with the
 * trace stats on stdout. Exit: 0 done, 1 rtf_trace_begin failed (diag on stderr),
 * 2 usage. It is a separate program because LTTng-UST registers a process once,
 * when rtf_trace_begin first loads the provider module, which a forked test case
 * (no exec) would not redo.
 */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "rtf_json.h"
#include "rtf_record.h"
#include "rtf_time.h"
#include "rtf_trace.h"

static void sleep_us(long us)
{
	struct timespec ts = { .tv_sec = us / 1000000, .tv_nsec = (us % 1000000) * 1000 };
	while (nanosleep(&ts, &ts) < 0 && errno == EINTR)
		;
}

int main(int argc, char **argv)
{
	long lose = 0;
	const char *dir = NULL, *csv = NULL, *contexts = NULL, *name = "probe", *gate = NULL;
	unsigned n_tasks = 2;
	long jobs = 100, hold_ms = 0, gap_us = 0;
	double rate = -1;
	bool external = false;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		if (strcmp(a, "--tasks") == 0 && v)
			n_tasks = (unsigned)atoi(v), i++;
		else if (strcmp(a, "--jobs") == 0 && v)
			jobs = atol(v), i++;
		else if (strcmp(a, "--csv") == 0 && v)
			csv = v, i++;
		else if (strcmp(a, "--name") == 0 && v)
			name = v, i++;
		else if (strcmp(a, "--contexts") == 0 && v)
			contexts = v, i++;
		else if (strcmp(a, "--hold-ms") == 0 && v)
			hold_ms = atol(v), i++;
		else if (strcmp(a, "--gap-us") == 0 && v)
			gap_us = atol(v), i++;
		else if (strcmp(a, "--rate") == 0 && v)
			rate = atof(v), i++;
		else if (strcmp(a, "--lose") == 0 && v)
			lose = atol(argv[++i]);
		else if (strcmp(a, "--gate") == 0 && v)
			gate = v, i++;
		else if (strcmp(a, "--external") == 0)
			external = true;
		else if (a[0] != '-' && !dir)
			dir = a;
		else {
			fprintf(stderr, "trace_probe: bad argument '%s'\n", a);
			return 2;
		}
	}
	if (!dir || n_tasks == 0 || n_tasks > 64 || jobs < 0) {
		fprintf(stderr, "usage: trace_probe TRACE_DIR [--tasks K] [--jobs N] [--csv FILE] "
				"[--contexts LIST] [--external] [--hold-ms MS] [--gap-us US] [--rate R]\n");
		return 2;
	}

	struct rtf_task tasks[64];
	char names[64][16];
	memset(tasks, 0, sizeof(tasks));
	for (unsigned i = 0; i < n_tasks; i++) {
		snprintf(names[i], sizeof(names[i]), "t%u", i);
		tasks[i].name = names[i];
		tasks[i].period_ns = (int64_t)(i + 1) * RTF_NS_PER_MS;
		tasks[i].deadline_ns = tasks[i].period_ns;
		tasks[i].cpu = -1;
		tasks[i].as.cpu = -1;
		tasks[i].as.policy = 1;
		tasks[i].as.priority = 80 - (int)i;
	}
	struct rtf_taskset set = { .name = (char *)name, .duration_ns = RTF_NS_PER_S,
				   .scheduler = "rm", .tasks = tasks, .n_tasks = n_tasks };
	struct rtf_trace_opts opts = { .external = external,
				       .events_per_sec = rate >= 0 ? rate : (double)jobs * n_tasks,
				       .duration_ns = RTF_NS_PER_S, .extra_contexts = contexts };
	struct rtf_trace_session *sess = NULL;
	struct rtf_diag diag = { .msg = "" };
	if (rtf_trace_begin(&set, dir, &opts, &sess, &diag) < 0) {
		fprintf(stderr, "trace_probe: %s\n", diag.msg);
		return 1;
	}
	if (hold_ms > 0)
		sleep_us(hold_ms * 1000);
	if (gate) {
		char ready[4200], go[4200];
		snprintf(ready, sizeof(ready), "%s.ready", gate);
		snprintf(go, sizeof(go), "%s.go", gate);
		FILE *f = fopen(ready, "w");
		if (!f || fclose(f) != 0) {
			fprintf(stderr, "trace_probe: cannot create %s\n", ready);
			return 1;
		}
		for (int i = 0; i < 6000 && access(go, F_OK) != 0; i++)
			sleep_us(10000);
	}

	struct rtf_recset rs;
	rtf_recset_init(&rs);
	for (unsigned i = 0; i < n_tasks; i++)
		rtf_recset_task(&rs, names[i]);
	if (rtf_recset_reserve(&rs, (size_t)jobs * n_tasks) < 0)
		return 1;
	rtf_trace_run_begin(set.name, set.scheduler, set.duration_ns, rtf_now_ns());
	for (unsigned i = 0; i < n_tasks; i++)
		rtf_trace_task(i, &tasks[i]);
	for (long k = 0; k < jobs; k++) {
		for (unsigned i = 0; i < n_tasks; i++) {
			int64_t T = tasks[i].period_ns;
			struct rtf_record r = { .task = i, .job = k, .arrival_ns = k * T,
						.cpu = (int32_t)((k + i) % 2) };
			r.start_ns = r.arrival_ns + 1000 + (k * 7919 + i) % 5000;
			r.exec_ns = 200000 + (k * 104729 + i * 31) % 300000;
			r.end_ns = r.start_ns + r.exec_ns + (k % 3) * 1000;
			r.deadline_ns = r.arrival_ns + tasks[i].deadline_ns;
			if (k * (long)n_tasks + (long)i < jobs * (long)n_tasks - lose)
				rtf_trace_job(i, r.job, r.arrival_ns, r.start_ns, r.end_ns,
					      r.exec_ns, r.deadline_ns, r.cpu, NULL, 0);
			if (r.end_ns > r.deadline_ns)
				rtf_trace_overrun(i, k, r.end_ns - r.deadline_ns);
			rtf_recset_add(&rs, &r);
		}
		if (gap_us > 0)
			sleep_us(gap_us);
	}
	rtf_trace_run_end(set.name, (uint64_t)jobs * n_tasks, 0, 0);
	struct rtf_trace_stats st;
	rtf_trace_end(sess, &st);
	printf("{\"jobs\":%" PRIu64 ",\"discarded\":%" PRIu64 ",\"lost_packets\":%" PRIu64
	       ",\"complete\":%s,\"warning\":",
	       (uint64_t)jobs * n_tasks, st.discarded, st.lost_packets,
	       st.complete ? "true" : "false");
	rtf_json_str(stdout, st.warning);
	printf("}\n");
	if (csv) {
		FILE *f = fopen(csv, "w");
		if (!f || rtf_recset_write_csv(&rs, f) < 0 || fclose(f) != 0) {
			fprintf(stderr, "trace_probe: cannot write %s\n", csv);
			return 1;
		}
	}
	rtf_recset_free(&rs);
	return 0;
}
