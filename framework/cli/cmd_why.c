/* cmd_why.c - `rtframe why`: why each job of a run took as long as it did.
 *
 * Parses options, reads the run's config.yaml for the tasks' wcet (the overrun cause),
 * calls tcc/rtf_why.h and prints. Bad input: one line naming the file, exit 2.
 */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_cmd.h"
#include "rtf_core.h"
#include "rtf_config.h"
#include "rtf_record.h"
#include "rtf_taskset.h"
#include "rtf_why.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverlength-strings"
static const char why_help[] =
	"NAME\n"
	"    rtframe why - attribute every job's response time to its causes\n"
	"\n"
	"SYNOPSIS\n"
	"    rtframe why RUN [--task NAME] [--job K] [--misses] [--json] [--csv FILE]\n"
	"\n"
	"DESCRIPTION\n"
	"    Reads the run directory RUN (instances.csv, and kernel/trace.dat: the kernel's\n"
	"    scheduling events that rtframe run records with --kernel-trace on or auto)\n"
	"    and decomposes each job's response f - l into parts that add up to f - l\n"
	"    exactly (integer nanoseconds):\n"
	"      release     l to the job's start s: the wake-up delay (l to the thread's\n"
	"                  sched_waking), the run-queue wait (waking to switched in, with\n"
	"                  who held the CPU) and the thread's own code before s\n"
	"      exec        the job's own running time in [s, f]\n"
	"      preempted   in [s, f], runnable while another thread, an IRQ or a softirq\n"
	"                  ran on its CPU, attributed to that holder: a task of this run\n"
	"                  (its name, kind task, for its own thread and its OpenMP\n"
	"                  team's), another process (comm, pid, policy, priority),\n"
	"                  rtframe's own threads that run no task (kind runtime: the\n"
	"                  main thread, the watchdog, the record stream, the tracer's),\n"
	"                  a kernel thread, irq:NAME, softirq:NAME, or\n"
	"                  \"idle (swapper/N)\" (kind kthread, pid 0, no policy): CPU N\n"
	"                  idled while the thread was runnable, which for a real-time\n"
	"                  thread means the kernel refused it the CPU (rt-throttling)\n"
	"      blocked     in [s, f], not runnable (sleeping, page faults, locks)\n"
	"      untraced    in [s, f], not covered by kernel events (0 in a complete trace)\n"
	"    and counts its migrations. Each missed job gets the cause that contributed\n"
	"    most to it:\n"
	"      interference-own      higher-priority tasks of the set, as the analysis\n"
	"                            expects\n"
	"      interference-foreign  another process's threads\n"
	"      interference-runtime  rtframe's own threads that run no task (kind\n"
	"                            runtime)\n"
	"      kernel                kernel threads, IRQs, softirqs\n"
	"      rt-throttling         the kernel's sched_rt_runtime_us limit starved the\n"
	"                            task set: a real-time task was runnable while a\n"
	"                            non-real-time thread or the idle task ran\n"
	"      budget                SCHED_DEADLINE: runnable while throttled after its\n"
	"                            budget was exhausted (the run also counts every\n"
	"                            overrun the kernel signals with\n"
	"                            SCHED_FLAG_DL_OVERRUN, a lower bound, in\n"
	"                            summary.json tasks[].budget_overruns)\n"
	"      overrun               the job's own execution exceeded its wcet\n"
	"      release-late          the wake-up itself was late\n"
	"      unknown               none of these (or no kernel trace)\n"
	"    Without kernel/trace.dat (run with --kernel-trace off, or where tracefs\n"
	"    cannot be used), the records' wait_ns and preemptions columns (from\n"
	"    schedstat) give the run-queue wait and the involuntary switches; who held the\n"
	"    CPU, and preempted versus blocked, cannot be attributed, and the output says\n"
	"    so.\n"
	"    The task threads are known from the trace's markers (\"rtframe task IDX\n"
	"    NAME\"); per job it holds one \"rtframe job IDX K L S F\" (release, start\n"
	"    and end, ns since t0), written just after the end (\"rtframe skip IDX K L\"\n"
	"    for a dropped job). Runs recorded before hold \"rtframe job IDX K L\" at the\n"
	"    start and \"rtframe end IDX K\" at the end, or, earlier, \"rtframe release\n"
	"    IDX K L\", \"rtframe start IDX K\" and \"rtframe end IDX K\": every form is\n"
	"    read.\n"
	"\n"
	"OPTIONS\n"
	"    --task NAME   only this task\n"
	"    --job K       only job K (0-based, as in instances.csv)\n"
	"    --misses      only jobs that missed their deadline\n"
	"    --json        print {\"file_version\":1, \"run\", \"kernel_trace\": {\"complete\",\n"
	"                  \"lost\"}, \"tasks\": [{\"task\", \"jobs\", \"misses\", \"parts_ns\":\n"
	"                  {\"release\"|\"exec\"|\"preempted\"|\"blocked\": {\"p50\", \"p99\",\n"
	"                  \"max\", \"sum\"}}, \"interferers\": [{\"who\", \"kind\"\n"
	"                  (task|process|kthread|irq|softirq), \"pid\", \"policy\",\n"
	"                  \"priority\", \"ns\", \"jobs\"}], \"miss_causes\": {CAUSE: count}}]};\n"
	"                  policy and priority are null for IRQs, softirqs and the idle\n"
	"                  task\n"
	"    --csv FILE    write one row per interval: task,job,part,who,kind,pid,policy,\n"
	"                  priority,cpu,start_ns,end_ns (times since t0, as in\n"
	"                  instances.csv; part is release-wakeup, release-wait,\n"
	"                  release-run, exec, preempted, blocked or untraced); - writes\n"
	"                  them to stdout instead of the table\n"
	"\n"
	"EXIT STATUS\n"
	"    0  analysed\n"
	"    1  FILE could not be written\n"
	"    2  bad input: RUN is not a run directory, an invalid instances.csv or\n"
	"       trace.dat (the message names the file), an unknown --task, a bad --job\n"
	"\n"
	"EXAMPLES\n"
	"    rtframe run configs/two-task-rm.yaml --out runs/rm && rtframe why runs/rm\n"
	"    rtframe why runs/rm --task low --misses --csv low.csv\n"
	"    rtframe why runs/rm --json | jq '.tasks[].miss_causes'\n";
#pragma GCC diagnostic pop

struct why_cli {
	const char *run;
	struct rtf_why_opts o;
};

static int opt_job(void *ctx, const char *v)
{
	long k;
	if (rtf_cli_parse_long(v, 0, LONG_MAX, &k) < 0)
		return rtf_cli_usage("why", "--job: '%s' is not a job index >= 0", v);
	((struct why_cli *)ctx)->o.job = k;
	return RTF_EXIT_OK;
}

static int why_operand(void *ctx, int argc, char **argv, int *i)
{
	struct why_cli *c = ctx;
	const char *a = argv[*i];
	if (strcmp(a, "--") == 0 && *i + 1 < argc && !c->run)
		c->run = argv[++*i];
	else if (a[0] == '-' && a[1] != '\0')
		return rtf_cli_usage("why", "unknown option '%s'", a);
	else if (c->run)
		return rtf_cli_usage("why", "one RUN only (got '%s' and '%s')", c->run, a);
	else
		c->run = a;
	return RTF_EXIT_OK;
}

static int why_main(int argc, char **argv, struct rtf_cli_taskset *ts)
{
	const char *csv = NULL;
	bool json = false;
	struct why_cli c = { .o = { .job = -1 } };
	const struct rtf_cli_opt opts[] = {
		{ "--task", true, .str = &c.o.task },
		{ "--job", true, .fn = opt_job },
		{ "--misses", false, .flag = &c.o.misses_only },
		{ "--json", false, .flag = &json },
		{ "--csv", true, .str = &csv },
		{ NULL },
	};
	const struct rtf_cli_parser p = { .cmd = "why", .opts = opts, .ctx = &c,
					  .operand = why_operand };
	int prc = rtf_cli_parse(&p, argc, argv);
	if (prc != RTF_EXIT_OK)
		return prc;
	const char *run = c.run;
	struct rtf_why_opts o = c.o;
	if (csv && !*csv)
		return rtf_cli_usage("why", "--csv needs a file name (or -)");
	if (!run)
		return rtf_cli_usage("why", "missing RUN (a run directory)");

	struct rtf_diag diag = { .msg = "" };
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	int rc = rtf_recset_load(run, &rs, &diag);
	if (rc < 0)
		return rtf_cli_bad_input(&diag, rc);
	if (o.task) {
		bool found = false;
		for (unsigned i = 0; i < rs.n_tasks; i++)
			found |= strcmp(rs.tasks[i], o.task) == 0;
		if (!found) {
			rtf_diag_set(&diag, -ENOENT, run, 0, "--task: no task named '%s'", o.task);
			rtf_recset_free(&rs);
			return rtf_cli_bad_input(&diag, -ENOENT);
		}
	}
	int64_t *wc = rtf_config_run_wcets(run, &rs);
	o.wcet_ns = wc;
	rtf_recset_free(&rs);
	struct rtf_why w;
	rc = rtf_why_load(run, &o, &w, &diag);
	free(wc);
	if (rc < 0) {
		if (rc == -ENOMEM) {
			fprintf(stderr, "rtframe why: %s\n", rtf_strerror(rc));
			return RTF_EXIT_FAIL;
		}
		return rtf_cli_bad_input(&diag, rc);
	}
	if (o.job >= 0 && w.n_jobs == 0) {
		rtf_diag_set(&diag, -ENOENT, run, 0, "--job: no job %ld%s%s%s", (long)o.job,
			     o.task ? " of task '" : "", o.task ? o.task : "", o.task ? "'" : "");
		rtf_why_free(&w);
		return rtf_cli_bad_input(&diag, -ENOENT);
	}
	int status = RTF_EXIT_OK;
	bool csv_stdout = csv && strcmp(csv, "-") == 0;
	if (csv_stdout && json) {
		rtf_why_free(&w);
		return rtf_cli_usage("why", "--json and --csv - both write to stdout; pick one");
	}
	if (csv_stdout) {
		/* the intervals only */
	} else if (json) {
		rtf_why_print_json(&w, run, stdout);
	} else {
		printf("rtframe why: %s: %zu job%s\n", run, w.n_jobs, w.n_jobs == 1 ? "" : "s");
		rtf_why_print_table(&w, stdout);
		char v[512];
		rtf_why_verdict(&w, v, sizeof(v));
		printf("\n%s\n", v);
	}
	if (csv) {
		FILE *f = strcmp(csv, "-") == 0 ? stdout : fopen(csv, "w");
		if (!f || rtf_why_write_csv(&w, f) < 0 || (f != stdout && fclose(f) != 0)) {
			fprintf(stderr, "rtframe why: %s: cannot write: %s\n", csv, strerror(errno));
			status = RTF_EXIT_FAIL;
		}
	}
	rtf_why_free(&w);
	if (fflush(stdout) != 0)
		return RTF_EXIT_FAIL;
	return status;
}

const struct rtf_cmd rtf_cmd_why = {
	.name = "why",
	.summary = "why each job took as long as it did (kernel trace: per-job attribution)",
	.help = why_help,
	.main = why_main,
};
