/* cmd_run.c - `rtframe run CONFIG`: run a task set for real and write a run directory.
 *
 * Parses the command line, loads plugins and the task set (with --set, --scheduler,
 * --duration overrides), and hands it to rtf_run_execute (run.c). Bad input or usage
 * is one line on stderr and exit 2; a run that could not start or failed is one
 * line and exit 1; a completed run exits 0 whatever its misses (they are results).
 */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rtf_cmd.h"
#include "rtf_ktrace.h"
#include "rtf_config.h"
#include "rtf_run.h"
#include "rtf_time.h"

/* man-page text longer than C99's 4095-character minimum; gcc and clang take it */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverlength-strings"
static const char help[] =
	"NAME\n"
	"    rtframe run - run a task set as real periodic threads and record every job\n"
	"\n"
	"SYNOPSIS\n"
	"    rtframe run CONFIG [--out DIR] [--force] [--duration D] [--scheduler NAME[:ARG]]\n"
	"                [--prio-range LO-HI] [--best-effort] [--no-trace] [--trace-external]\n"
	"                [--kernel-trace on|off|auto] [--max-tasks N]\n"
	"                [--set KEY=VALUE]... [--plugin FILE.so]... [--seed N] [--quiet]\n"
	"\n"
	"DESCRIPTION\n"
	"    Runs every task of the YAML task set CONFIG as its own thread (named after\n"
	"    the task) under the scheduler plugin the set names (rm, dm, edf, fifo, gfp,\n"
	"    pedf, nice, other, or one from --plugin; the simulation-only llf, edzl and\n"
	"    pd2 are refused naming the scheduler). Job k of a task is released at\n"
	"        l_k = t0 + offset + k * period\n"
	"    on an absolute CLOCK_MONOTONIC timeline (clock_nanosleep TIMER_ABSTIME), so\n"
	"    lateness never accumulates. For every job the five time constraints of the\n"
	"    paper are recorded: arrival l, start s, end f, execution time c (the\n"
	"    thread's CPU clock, so preemption is not counted) and absolute deadline\n"
	"    d = l + D, plus the CPU the job ended on. A job misses when f > d.\n"
	"\n"
	"    Before the first release: memory is locked (mlockall), record buffers and\n"
	"    thread stacks are prepared, each thread runs its kind's thread_init and\n"
	"    only then raises itself to its policy (threads are created SCHED_OTHER with\n"
	"    explicit attributes, so helper threads never inherit a real-time policy),\n"
	"    and the kernel's view of every thread's policy and parameters is read\n"
	"    back (sched_getattr) for the summary. Only when every thread got its\n"
	"    policy is a common start t0 chosen; if any could not (no privilege,\n"
	"    SCHED_DEADLINE admission refused), no task is released at all and the run\n"
	"    fails with one line saying why. The job path allocates, prints and locks\n"
	"    nothing. Like cyclictest, a real-time run holds /dev/cpu_dma_latency at 0\n"
	"    (no deep CPU idle states) while it lasts, and task threads use a timer\n"
	"    slack of 1 ns, so SCHED_OTHER runs (nice, --best-effort) wake on time too.\n"
	"\n"
	"    Release lead (per task, release_lead in the YAML file; off by default):\n"
	"    the thread sleeps to l - lead instead of l and spins on the clock to l, so\n"
	"    that the wake-up's own delay (timer interrupt, leaving idle, the context\n"
	"    switch) is spent before the arrival (as Xenomai's timer gravity and KVM's\n"
	"    lapic_timer_advance_ns do). No job starts before l. release_lead: auto\n"
	"    uses the largest of the thread's last 64 measured wake-up delays (at most\n"
	"    T/4). The spin is CPU time at the task's priority, up to lead per job,\n"
	"    that check and simulate do not count; summary.json reports it per task\n"
	"    as release_lead {auto, lead_ns, spin_ns, late} (late: wake-ups after l all\n"
	"    the same). Refused under SCHED_DEADLINE (edf, pedf), where the spin would\n"
	"    consume the job's runtime.\n"
	"\n"
	"    Overruns (per task, on_overrun in the YAML file):\n"
	"      continue  (default) a late job still runs; the next release follows at\n"
	"                once if it is already due.\n"
	"      skip      a job whose whole period has elapsed before it could start\n"
	"                (l_{k+1} <= now) is dropped: it is counted in 'skipped', traced\n"
	"                (rtframe:skip) and is a miss (its deadline has passed).\n"
	"    Only releases before the end of the run (t0 + duration, or the moment of\n"
	"    SIGINT/SIGTERM) belong to it. After the end, a pending job whose deadline\n"
	"    has already passed is dropped instead of started (counted in 'skipped' and\n"
	"    in 'dropped_at_end'), so even an overloaded set ends about one period after\n"
	"    its duration. instances.csv holds one row per job that ran, and only those:\n"
	"    a skipped job has no row (its job index is simply absent); the summary\n"
	"    counts it per task. misses = late jobs + skipped releases.\n"
	"\n"
	"    SIGINT, SIGTERM, SIGHUP or SIGQUIT stops releasing, lets running jobs\n"
	"    finish, writes everything and marks the run 'interrupted'. During start-up\n"
	"    (the kinds' init, the record buffers, LTTng, the prefault, the threads'\n"
	"    set-up) the signal ends it at the next task or wait step: nothing is\n"
	"    released, the steps begun are undone, and the run directory gets its\n"
	"    results all the same (no job, \"released\": false and \"interrupted_in\"\n"
	"    naming the step in summary.json). A watchdog thread, above every\n"
	"    task (SCHED_FIFO, one above the highest task priority), watches the end:\n"
	"    a task still inside a job one period plus a grace (200 ms, or the longest\n"
	"    period) after the end of the run is a runaway job; its thread is demoted to\n"
	"    SCHED_IDLE, the run is marked failed with a message naming the task and\n"
	"    job, and everything recorded is written. The kernel's RT throttling is left\n"
	"    as it is (a warning is printed when it is disabled).\n"
	"\n"
	"    When every task is pinned to a CPU and the process may use others,\n"
	"    rtframe's own threads (main, the record writer, the watchdog) run on those\n"
	"    for the run, as cyclictest --mainaffinity does (summary.json\n"
	"    \"housekeeping_cpus\"; null when none were).\n"
	"\n"
	"    While running on a terminal, a progress line on stderr shows the elapsed\n"
	"    time, jobs and misses so far. At the end a summary is printed per task:\n"
	"    jobs, misses, skipped, execution time, response time (f - l) and release\n"
	"    latency (s - l) as p50/p99/max, and whether the task behaved as a hard\n"
	"    real-time system (HRTS, the paper's Definition 1: every job ends by its\n"
	"    deadline) and a soft one (SRTS, Definition 2: the mean execution time is\n"
	"    below the deadline).\n"
	"\n"
	"    While the run runs, a writer thread (SCHED_OTHER, off the job path: the\n"
	"    task threads only store into their preallocated record buffers) appends\n"
	"    every job's record to instances.stream.csv in the run directory every\n"
	"    200 ms, and .rtframe-live names the process and its LTTng session. A run\n"
	"    killed by SIGKILL (or a crash) thus leaves its records on disk; rtframe\n"
	"    recover RUN turns them into instances.csv, chains.csv and summary.json\n"
	"    and destroys the run's stale LTTng session. Both files are removed when\n"
	"    the run ends. What survives: a SIGKILL or a crash of rtframe keeps\n"
	"    everything the writer thread got, so at most the jobs of the last 200 ms\n"
	"    are missing; the writer thread (never a task's thread) calls fdatasync\n"
	"    every 1 s when it has appended, and once when the run ends, so a power\n"
	"    loss or a kernel crash loses at most the jobs of the last 1.2 s (what\n"
	"    the file system keeps of the rest is its own).\n"
	"\n"
	"    Before it starts, a run removes what dead rtframe processes left: LTTng\n"
	"    sessions rtframe-PID-N (stopped first, which flushes their buffers into\n"
	"    their run's trace, so recover still works), ftrace instances rtframe-PID\n"
	"    and cpusets rtframe-PID-cpuN whose process PID is gone (or whose PID now\n"
	"    belongs to a process started later), one line on stderr for each; the\n"
	"    leftovers of live processes and other names are never touched.\n"
	"\n"
	"    liblttng-ust, which loads the files LTTNG_UST_CLOCK_PLUGIN and\n"
	"    LTTNG_UST_GETCPU_PLUGIN name, comes with rtframe's LTTng-UST provider\n"
	"    module (rtframe-lttng-ust.so, by its built or installed absolute path),\n"
	"    which is loaded only when a traced run starts: --no-trace (and every other\n"
	"    command) loads neither. As root a traced run is refused (exit 2, before\n"
	"    anything is loaded) while either variable is set, unless rtframe\n"
	"    --trust-env run ... is given. summary.json's environment.lttng_ust_plugins\n"
	"    records which plugin was named, loaded and in effect.\n"
	"\n"
	"LIMITS\n"
	"    A run takes at most 1024 tasks (--max-tasks raises it); more is bad input\n"
	"    naming the file, the line and the count. Before anything starts, the\n"
	"    memory the run will lock is estimated (record buffers, the touched part of\n"
	"    each thread's stack, LTTng's ring buffers per CPU; rtframe check prints it)\n"
	"    and compared with what rtframe may lock here: the memory available\n"
	"    (MemAvailable) with CAP_IPC_LOCK or under --best-effort, RLIMIT_MEMLOCK\n"
	"    (ulimit -l) otherwise. Above it the run is refused with both numbers. The\n"
	"    kinds' own buffers (a load's memory:) come on top; the kinds bound them.\n"
	"\n"
	"OUTPUT\n"
	"    The run directory (--out, default runs/<name>-<UTC time>) holds:\n"
	"      config.yaml    the resolved task set (after overrides), loadable again\n"
	"      instances.csv  task,job,arrival_ns,start_ns,end_ns,exec_ns,deadline_ns,cpu\n"
	"                     (ns since t0), ordered by task (as declared), then job\n"
	"      summary.json   written last, so its presence means the directory is\n"
	"                     complete: status (complete | interrupted | failed),\n"
	"                     real_time, overloaded (declared or measured utilization\n"
	"                     above the CPUs used or one task's above 1, or the\n"
	"                     analysis says unschedulable; a miss alone is not an\n"
	"                     overload), per task the counts (a runaway job is one\n"
	"                     job and one miss) and distributions\n"
	"                     above, the assigned scheduling attributes and the\n"
	"                     kernel's (\"kernel\": policy, priority, nice, runtime_ns,\n"
	"                     deadline_ns, period_ns, cpus), and the kind's report\n"
	"      trace/         the LTTng trace (when built with LTTng, unless --no-trace)\n"
	"      kernel/        trace.dat: the kernel's scheduling events on the run's CPUs\n"
	"                     and two markers per job: at its start (with its\n"
	"                     release) and at its end\n"
	"                     (trace-cmd format: trace-cmd report, KernelShark; read by\n"
	"                     rtframe why), unless --kernel-trace off\n"
	"    Files are created 0644 and directories 0755, written as NAME.tmp and\n"
	"    renamed when complete, never through a symlink.\n"
	"\n"
	"OPTIONS\n"
	"    --out DIR\n"
	"        Write the run directory here. An existing DIR is refused unless --force.\n"
	"    --force\n"
	"        Reuse an existing DIR: rtframe's own files in it (config.yaml,\n"
	"        instances.csv, summary.json, trace/, plots/, kernel/) are replaced,\n"
	"        nothing else is touched.\n"
	"    --duration D\n"
	"        Run for D (e.g. 500ms, 2s) instead of the file's duration.\n"
	"    --scheduler NAME[:ARG]\n"
	"        Use this scheduler instead of the file's, e.g. rm, edf, nice:19.\n"
	"    --prio-range LO-HI\n"
	"        SCHED_FIFO priority band for rm/dm (default 10-89; 1 <= LO <= HI <= 99).\n"
	"    --best-effort\n"
	"        Run every task under SCHED_OTHER (no privilege needed); results are\n"
	"        flagged \"real_time\": false. Memory locking failures become warnings.\n"
	"    --no-trace\n"
	"        Do not trace with LTTng.\n"
	"    --trace-external\n"
	"        Emit LTTng events but leave session control to your own lttng session.\n"
	"    --kernel-trace on|off|auto\n"
	"        Record the kernel's scheduling events (sched_switch, sched_waking or,\n"
	"        without it, sched_wakeup, sched_migrate_task, IRQs, softirqs) and one\n"
	"        marker per job (written after its end) into a private ftrace\n"
	"        instance instances/rtframe-PID limited to the run's CPUs, removed at the\n"
	"        end (also after SIGINT/SIGTERM or a failure), as kernel/trace.dat. auto\n"
	"        (the default) records when tracefs is usable (mounting it when needed,\n"
	"        and unmounting it after) and says in summary.json \"kernel_trace\" why\n"
	"        not when it is not; on fails the run instead; off never records. Without\n"
	"        it, each job's wait_ns and preemptions in instances.csv come from\n"
	"        schedstat. The line \"why: ...\" under the summary is the verdict of\n"
	"        rtframe why on the run's misses.\n"
	"    --set KEY=VALUE\n"
	"        Override one value of the task set before it is checked; repeatable\n"
	"        (see rtframe check --help for the key paths).\n"
	"    --plugin FILE.so\n"
	"        Load a scheduler policy or task kind from a shared object; repeatable.\n"
	"    --seed N\n"
	"        Seed for the task kinds' random choices (default 1).\n"
	"    --max-tasks N\n"
	"        Take up to N tasks instead of 1024 (see LIMITS).\n"
	"    --quiet\n"
	"        No progress line and no console summary (errors are still printed).\n"
	"    -h, --help\n"
	"        Show this text.\n"
	"\n"
	"EXIT STATUS\n"
	"    0  the run completed (deadline misses are results, not failures)\n"
	"    1  the run failed or did not complete: it could not start (no privilege for\n"
	"       the policy, SCHED_DEADLINE admission refused with EBUSY, tracing could\n"
	"       not start, not enough disk space, more memory to lock than allowed),\n"
	"       a job returned an error, the watchdog caught a runaway job, the output\n"
	"       could not be written, or a stop signal interrupted it (its directory is\n"
	"       still valid, marked interrupted)\n"
	"    2  bad input or usage: the file, an override, a plugin, an existing --out\n"
	"       without --force, more tasks than the task limit\n"
	"\n"
	"EXAMPLES\n"
	"    rtframe run configs/paper.yaml\n"
	"    rtframe run configs/mixed-rm.yaml --duration 5s --out runs/rm1\n"
	"    rtframe run configs/mixed-rm.yaml --scheduler edf --no-trace\n"
	"    rtframe run configs/priorities.yaml --set tasks.plant.priority=-19\n"
	"    rtframe run configs/paper.yaml --best-effort --set tasks.plant.period=10ms\n";
#pragma GCC diagnostic pop

/* The options of run_main with a value to check (ctx: the struct rtf_run_opts). */
static int opt_out(void *ctx, const char *v)
{
	if (!*v)
		return rtf_cli_usage("run", "--out needs a directory name");
	((struct rtf_run_opts *)ctx)->out_dir = v;
	return RTF_EXIT_OK;
}

static int opt_prio_range(void *ctx, const char *v)
{
	struct rtf_run_opts *o = ctx;
	if (rtf_cli_parse_prio_range(v, &o->sched.prio_min, &o->sched.prio_max) < 0)
		return rtf_cli_usage("run",
				     "--prio-range '%s': expected LO-HI with 1 <= LO <= HI <= 99 (e.g. "
				     "10-89)",
				     v);
	return RTF_EXIT_OK;
}

static int opt_seed(void *ctx, const char *v)
{
	if (rtf_cli_parse_seed(v, &((struct rtf_run_opts *)ctx)->seed) < 0)
		return rtf_cli_usage("run", "--seed '%s': expected a non-negative integer", v);
	return RTF_EXIT_OK;
}

static int opt_kernel_trace(void *ctx, const char *v)
{
	enum rtf_ktrace_mode m;
	if (rtf_ktrace_mode_parse(v, &m) < 0)
		return rtf_cli_usage("run", "--kernel-trace '%s': expected on, off or auto", v);
	((struct rtf_run_opts *)ctx)->kernel_trace = (int)m;
	return RTF_EXIT_OK;
}

static int opt_max_tasks(void *ctx, const char *v)
{
	unsigned long n;
	if (rtf_cli_parse_ulong(v, 1, 1000000, &n) < 0)
		return rtf_cli_usage("run", "--max-tasks '%s': expected a whole number of tasks, 1 to "
				     "1000000", v);
	((struct rtf_run_opts *)ctx)->max_tasks = (unsigned)n;
	return RTF_EXIT_OK;
}

static int run_main(int argc, char **argv, struct rtf_cli_taskset *ts)
{
	const char *duration = NULL;
	int rc;
	struct rtf_run_opts opts = { .seed = 1, .progress = true };
	struct rtf_diag diag = { .msg = "" };
	struct rtf_taskset *set = NULL;
	const struct rtf_cli_opt table[] = {
		{ "--force", false, .flag = &opts.force },
		{ "--best-effort", false, .flag = &opts.best_effort },
		{ "--no-trace", false, .flag = &opts.no_trace },
		{ "--trace-external", false, .flag = &opts.trace_external },
		{ "--quiet", false, .flag = &opts.quiet },
		{ "--out", true, .fn = opt_out },
		{ "--duration", true, .str = &duration },
		{ "--prio-range", true, .fn = opt_prio_range },
		{ "--seed", true, .fn = opt_seed },
		{ "--kernel-trace", true, .fn = opt_kernel_trace },
		{ "--max-tasks", true, .fn = opt_max_tasks },
		{ NULL },
	};
	const struct rtf_cli_parser p = { .cmd = "run", .opts = table, .ctx = &opts, .ts = ts };
	if ((rc = rtf_cli_parse(&p, argc, argv)) != RTF_EXIT_OK)
		goto out;
	if (!ts->config) {
		rc = rtf_cli_usage("run", "missing CONFIG (a YAML task-set file)");
		goto out;
	}
	if (duration) {
		int64_t ns;
		if (rtf_duration_parse(duration, &ns) < 0 || ns <= 0) {
			rc = rtf_cli_usage("run",
					   "--duration '%s': expected a positive duration with a "
					   "unit (ns, us, ms, s), e.g. 2s",
					   duration);
			goto out;
		}
		ts->ov[ts->n_ov++] = (struct rtf_override){ .key = "duration", .value = duration,
							       .origin = "--duration" };
	}
	if ((rc = rtf_cli_taskset_load(ts, &set, &diag)) != RTF_EXIT_OK)
		goto out;
	rtf_cli_warn_tasks(set, stderr);
	opts.progress = !opts.quiet && isatty(STDERR_FILENO);
	struct rtf_run_result res;
	int xrc = rtf_run_execute(set, &opts, &res, &diag);
	fflush(stdout);
	if (xrc < 0) {
		if (rtf_diag_exit(&diag) == RTF_EXIT_USAGE) {
			rc = rtf_cli_bad_input(&diag, xrc);
		} else {
			fprintf(stderr, "rtframe run: %s\n", diag.msg[0] ? diag.msg : rtf_strerror(xrc));
			rc = RTF_EXIT_FAIL;
		}
		goto out;
	}
	if (res.interrupted) {
		fprintf(stderr, "rtframe run: interrupted; partial results in %s\n", res.out_dir);
		rc = RTF_EXIT_FAIL;
		goto out;
	}
	if (!opts.quiet)
		printf("results: %s\n", res.out_dir);
	rc = fflush(stdout) == 0 ? RTF_EXIT_OK : RTF_EXIT_FAIL;
out:
	rtf_taskset_free(set);
	return rc;
}

const struct rtf_cmd rtf_cmd_run = {
	.name = "run",
	.summary = "run a task set as real periodic threads, record and summarise every job",
	.help = help,
	.taskset = true,
	.main = run_main,
};
