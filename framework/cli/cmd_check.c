/* cmd_check.c - `rtframe check CONFIG`: validate a task set and show it resolved.
 *
 * Steps, in this order:
 *   1. load plugins (--plugin), then the task set with overrides (--set,
 *      --scheduler); bad input is one line on stderr and exit status 2
 *   1b. every task's kind block as a run would check it: each kind's init with the
 *      task env the runtime builds (rtf_task_env_init, a channel registry, the
 *      run's default seed 1), then each link, then fini - so an error in a block
 *      (a fleet of 0 drones, a load exec that is not a duration, a controller
 *      whose plant does not exist) is the same FILE:LINE line, exit 2, as at run
 *   2. print the resolved set (table, or JSON with --json)
 *   3. schedulability analysis (added by the analysis code, see below)
 * Nothing runs and nothing is written: check is safe on any machine. Kinds' init
 * and link only validate and allocate (rtf_task.h: threads are made in thread_init,
 * which check never calls); the built-in kinds touch no file and start no thread.
 * A load block's `memory:` buffer is allocated and pre-faulted by init, so check
 * briefly uses that much memory, as the run would.
 */
#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtf_analysis.h"
#include "rtf_chain_bound.h"
#include "rtf_run.h"        /* rtf_sched_policy_name */
#include "rtf_sched_os.h"   /* SCHED_DEADLINE */
#include "rtf_chan_registry.h"
#include "rtf_cmd.h"
#include "rtf_config.h"
#include "rtf_json.h"
#include "rtf_task.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverlength-strings" /* man page; gcc and clang take it */
static const char help[] =
	"NAME\n"
	"    rtframe check - validate a task set and print it resolved\n"
	"\n"
	"SYNOPSIS\n"
	"    rtframe check CONFIG [--scheduler NAME[:ARG]] [--set KEY=VALUE]...\n"
	"                  [--plugin FILE.so]... [--json]\n"
	"\n"
	"DESCRIPTION\n"
	"    Loads the YAML task set CONFIG, applies the overrides, checks it, and prints\n"
	"    every task with its kind, C (wcet), T (period), D (deadline, = T when not\n"
	"    given), offset, cpu, priority and utilization C/T, then the total\n"
	"    utilization, the scheduler and the CPUs. Nothing is run.\n"
	"\n"
	"    Then the schedulability analysis of the set under its scheduler, per CPU\n"
	"    after the plugin's assignment (pinned or partitioned tasks: per CPU;\n"
	"    unpinned tasks on several CPUs: global). Fixed priorities (rm, dm, fifo):\n"
	"    the Liu & Layland and hyperbolic bounds (both need D = T and rate-monotonic\n"
	"    priorities) and exact response-time analysis with the set's jitter and\n"
	"    blocking; EDF (edf, and llf on one CPU): U <= 1 (exact for D = T) and the\n"
	"    processor-demand test QPA; global EDF: gfb, bak, bcl, edf-rta-bc; global\n"
	"    fixed priorities: gfb (DM), fp-rta-bc, fp-rta-guan (papers:\n"
	"    schedulers/analysis/rtf_global.h); edzl: the global EDF tests, which hold\n"
	"    for EDZL too (it schedules every set global EDF does), without their\n"
	"    response times, and no EDZL-specific test; pd2: pfair-utilization, exact:\n"
	"    U <= m. Each test says pass, fail or\n"
	"    inconclusive and whether it is sufficient, exact or necessary; the set is\n"
	"    schedulable yes / no / unknown (see schedulers/rtf_analysis.h for the\n"
	"    rules).\n"
	"    Then what run checks first (cpus:, admission): a\n"
	"    refusal is shown as \"run on this machine: refused\".\n"
	"\n"
	"    The file is checked strictly: unknown keys, missing required keys, wrong\n"
	"    types, integers with junk or out of range, lists of the wrong length, an\n"
	"    unknown scheduler or kind, duplicate task names, D > T, wcet > D,\n"
	"    bcet > wcet, a parameter block that does not match the task's kind, and\n"
	"    durations without a unit ('25' instead of '25ms') are errors, reported as\n"
	"    one line FILE:LINE: KEY: message. Then each task's kind checks its block\n"
	"    as it does when the set runs (values and cross-checks: a fleet of at least\n"
	"    one drone, a load exec that is a duration in range, a controller's plant\n"
	"    that names a quadrotor task, ...): the kinds are initialised, connected and\n"
	"    released again, without starting any thread.\n"
	"\n"
	"    Top-level keys: name, duration, scheduler, cpus (optional list of CPU ids;\n"
	"    default: all online CPUs), partition (optional: first-fit | best-fit |\n"
	"    worst-fit), resources (optional), tasks. Task keys: name, kind, period, and\n"
	"    optionally deadline, wcet, bcet, offset, jitter, blocking, release_lead\n"
	"    (a duration below the period, or auto: see rtframe run --help), priority,\n"
	"    cpu, on_overrun (continue | skip), arrival, sporadic, body, and one block\n"
	"    named after the kind holding its parameters (e.g. quadrotor:).\n"
	"    Durations are strings with a unit: ns, us, ms, s (25ms, 1.5s, 200us).\n"
	"\n"
	"    resources: a list of {name, protocol}; protocol is none (no protocol),\n"
	"    inherit (priority inheritance, the default) or ceiling (the immediate\n"
	"    priority ceiling under rm, dm, fifo; refused under edf and with\n"
	"    --best-effort at run, SRP under edf in simulate). A resource used by no\n"
	"    task is a warning (here and at run).\n"
	"    body: the job's phases in order, instead of a load: block: compute: DUR\n"
	"    (CPU time), suspend: DUR (self-suspension, a sleep), critical:\n"
	"    {resource: R, compute: DUR} or {resource: R, body: [...]} (nested; the\n"
	"    order written is the order of acquisition, and a cycle across tasks is\n"
	"    refused as a deadlock). The compute phases must fit in wcet; without wcet\n"
	"    their sum is used, and the table says so. A quadrotor or controller task\n"
	"    may have a body too, with exactly one step: phase where its own job runs\n"
	"    (e.g. [{critical: {resource: R, body: [{step: }]}}]); it needs wcet, and\n"
	"    the step counts as wcet minus the compute phases in simulate and here.\n"
	"    arrival: periodic (the default) | sporadic; sporadic: {max: DUR,\n"
	"    distribution: uniform} draws each inter-arrival in [period, max], seeded\n"
	"    by the run's --seed (a sporadic: block needs arrival: sporadic).\n"
	"    Blocking: each task's blocking term B is computed from the bodies (PIP:\n"
	"    the Sha-Rajkumar-Lehoczky bound; ceiling: the longest lower-priority\n"
	"    critical section on a resource with a ceiling at or above the task; SRP\n"
	"    under edf; none: unbounded) plus the blocking: key; suspension is added\n"
	"    to C (suspension-oblivious). The table prints B; --json gives\n"
	"    \"blocking_ns\" per task (null when unbounded).\n"
	"    Limits of a run (rtframe run --help, LIMITS): the last line is the memory a\n"
	"    run of the set locks (\"memory a run locks: records ..., task stacks ...,\n"
	"    LTTng buffers ... per CPU\"; --json: \"memory\" and \"max_tasks\"). A set\n"
	"    with more tasks than a run takes, whose memory is above what this\n"
	"    machine lets rtframe lock, or that the run refuses once the scheduler\n"
	"    assigned it (a ceiling protocol without SCHED_FIFO/RR threads, a\n"
	"    release_lead under SCHED_DEADLINE), gets \"rtframe check: warning: run\n"
	"    would refuse this set on this machine: ...\" on stderr.\n"
	"\n"
	"    Chains (a set with chains:): per chain three worst-case bounds for\n"
	"    implicit communication, from the response times R above and T, each\n"
	"    task's longest time between releases (sporadic: its max): davare, the\n"
	"    sum over the chain's tasks of T + R (Davare et al., DAC 2007); max age,\n"
	"    Theorem 5.10 of Duerr, von der Brueggen, Chen and Chen, \"End-to-end\n"
	"    timing analysis of sporadic cause-effect chains in distributed\n"
	"    systems\" (ACM TECS 18(5s), 2019): R_n + sum over the links w -> r of\n"
	"    T_w + R_w [P]; max reaction, its Theorem 5.4: T_1 + R_n + sum over the\n"
	"    links of max(R_w, T_r + R_w [P]). [P] is 0 when w and r run on one CPU\n"
	"    under fixed priorities (rm, dm, fifo, gfp) and w is strictly more\n"
	"    urgent, else 1. Where rtframe differs from the paper its value is\n"
	"    larger, still an upper bound: equal priorities (fifo) count as [P] = 1\n"
	"    (the paper: 0), and under [P] = 0 the writer's release jitter J_w takes\n"
	"    the place of the 0 (the paper has no jitter). Without these the numbers\n"
	"    are the paper's.\n"
	"    '-' (--json: null) where a response time of the chain is unknown. The\n"
	"    measures they bound are chains.csv's age and reaction (rtframe export\n"
	"    --help, --chains) for jobs that are never skipped; \"(max age above the\n"
	"    deadline)\" marks a chain whose bound exceeds its deadline.\n"
	"\n"
	"OPTIONS\n"
	"    --scheduler NAME[:ARG]\n"
	"        Use this scheduler instead of the file's (same as --set scheduler=...).\n"
	"    --set KEY=VALUE\n"
	"        Override one value before checking; repeatable, applied in order.\n"
	"        KEY is a dotted path: duration, scheduler, name, partition, cpus\n"
	"        (VALUE \"0,1\"), tasks.NAME.FIELD, tasks.NAME.KIND.FIELD (lists as\n"
	"        \"1,2,3\" or \"[1,2,3]\"). A path that names nothing is an error.\n"
	"    --plugin FILE.so\n"
	"        Load a shared object that registers scheduler policies or task kinds\n"
	"        before the task set is read; repeatable.\n"
	"    --json\n"
	"        Print {\"file_version\": 1, \"name\", \"scheduler\", \"utilization\",\n"
	"        \"tasks\": [{\"task\", \"kind\", \"wcet_ns\", \"period_ns\", \"deadline_ns\",\n"
	"        \"utilization\", ...}], ..., \"tests\": [{\"name\", \"verdict\":\n"
	"        \"pass\"|\"fail\"|\"inconclusive\", \"kind\", \"cpus\", ...}],\n"
	"        \"response_time_ns\": {TASK: ns | null}, \"schedulable\":\n"
	"        \"yes\"|\"no\"|\"unknown\", \"chains\": {CHAIN: {\"davare_ns\",\n"
	"        \"max_age_ns\", \"max_reaction_ns\"}} (only with chains:)} instead of\n"
	"        the tables (tests: liu-layland, hyperbolic, rta, edf-utilization,\n"
	"        qpa, gfb; null: no response time within the deadline).\n"
	"    -h, --help\n"
	"        Show this text.\n"
	"\n"
	"EXIT STATUS\n"
	"    0  the task set is valid (whatever the analysis concludes)\n"
	"    2  bad input (the file, an override, a plugin, a set the scheduler cannot\n"
	"       assign, e.g. edf without wcet) or usage\n"
	"\n"
	"EXAMPLES\n"
	"    rtframe check configs/paper.yaml\n"
	"    rtframe check configs/mixed-rm.yaml --scheduler edf --json\n"
	"    rtframe check configs/paper.yaml --set duration=5s --set tasks.plant.period=10ms\n";
#pragma GCC diagnostic pop

/* The JSON object without its closing brace, so later steps can add members. */
static void json_begin(FILE *out, const struct rtf_taskset *set)
{
	fprintf(out, "{\"file_version\":1,\"file\":");
	rtf_json_str(out, set->path);
	fprintf(out, ",\"name\":");
	rtf_json_str(out, set->name);
	fprintf(out, ",\"scheduler\":");
	rtf_json_str(out, set->scheduler);
	fprintf(out, ",\"duration_ns\":%lld,\"cpus\":[", (long long)set->duration_ns);
	for (unsigned i = 0; i < set->n_cpus; i++)
		fprintf(out, "%s%d", i ? "," : "", set->cpus[i]);
	fprintf(out, "],\"utilization\":%.17g,\"tasks\":[", rtf_taskset_util(set));
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_task *t = &set->tasks[i];
		fprintf(out, "%s{\"task\":", i ? "," : "");
		rtf_json_str(out, t->name);
		fprintf(out, ",\"kind\":");
		rtf_json_str(out, t->kind ? t->kind->name : "");
		fprintf(out,
			",\"wcet_ns\":%lld,\"period_ns\":%lld,\"deadline_ns\":%lld,"
			"\"offset_ns\":%lld,\"utilization\":%.17g,\"cpu\":",
			(long long)t->wcet_ns, (long long)t->period_ns, (long long)t->deadline_ns,
			(long long)t->offset_ns, rtf_task_util(t));
		if (t->cpu >= 0)
			fprintf(out, "%d", t->cpu);
		else
			fputs("null", out);
		fputs(",\"priority\":", out);
		if (t->has_priority)
			fprintf(out, "%d", t->priority);
		else
			fputs("null", out);
		fputc('}', out);
	}
	fputc(']', out);
}

static void json_end(FILE *out)
{
	fputs("}\n", out);
}


/* What the policy's assign op chose for each task: what `run` will ask the kernel for. */
static void print_assignment(FILE *out, const struct rtf_taskset *set)
{
	fprintf(out, "assignment (scheduler %s)\n", set->scheduler);
	for (unsigned i = 0; i < set->n_tasks; i++) {
		const struct rtf_assign *a = &set->tasks[i].as;
		char cpu[16] = "any", extra[96] = "";
		if (a->cpu >= 0)
			snprintf(cpu, sizeof(cpu), "%d", a->cpu);
		if (a->policy == SCHED_DEADLINE)
			snprintf(extra, sizeof(extra), "runtime %.3fms deadline %.3fms period %.3fms",
				 (double)a->dl_runtime_ns / 1e6, (double)a->dl_deadline_ns / 1e6,
				 (double)a->dl_period_ns / 1e6);
		else if (a->policy == SCHED_FIFO || a->policy == SCHED_RR)
			snprintf(extra, sizeof(extra), "priority %d", a->priority);
		else
			snprintf(extra, sizeof(extra), "nice %d", a->nice);
		fprintf(out, "  %-16s %-14s %-40s cpu %s\n", set->tasks[i].name,
			rtf_sched_policy_name(a->policy), extra, cpu);
	}
	fputc('\n', out);
}

static int check_main(int argc, char **argv, struct rtf_cli_taskset *ts)
{
	bool json = false;
	int rc;
	struct rtf_diag diag = { .msg = "" };
	struct rtf_taskset *set = NULL;
	const struct rtf_cli_opt opts[] = {
		{ "--json", false, .flag = &json },
		{ NULL },
	};
	const struct rtf_cli_parser p = { .cmd = "check", .opts = opts, .ts = ts };
	if ((rc = rtf_cli_parse(&p, argc, argv)) != RTF_EXIT_OK)
		goto out;
	if (!ts->config) {
		rc = rtf_cli_usage("check", "missing CONFIG (a YAML task-set file)");
		goto out;
	}

	/* 1. load and validate (plugins, --set, --scheduler) */
	if ((rc = rtf_cli_taskset_load(ts, &set, &diag)) != RTF_EXIT_OK)
		goto out;
	/* 1b. the kinds' blocks, as a run checks them */
	int lrc;
	if ((lrc = rtf_cli_check_kinds(set, &diag)) < 0) {
		rc = rtf_cli_bad_input(&diag, lrc);
		goto out;
	}

	rtf_cli_warn_tasks(set, stderr);
	/* 2. the resolved set */
	if (json)
		json_begin(stdout, set);
	else
		rtf_taskset_print(stdout, set);

	/* 3. schedulability analysis: see schedulers/rtf_analysis.h
	 *    (per-CPU tests after the policy's assign; with --json, members are added
	 *    to the object before json_end closes it) */
	struct rtf_check_report rep;
	int arc = rtf_analysis_check_set(set, rtf_config_line, &rep, &diag);
	if (arc == 0)
		rtf_analysis_check_machine(set, rtf_config_line, &rep);
	if (json) {
		rtf_check_report_write_members(stdout, &rep, set);
		rtf_chain_bounds_json(stdout, set, &rep);
	} else if (arc == 0) {
		fputc('\n', stdout);
		print_assignment(stdout, set);
		rtf_check_report_print(stdout, &rep, set);
		rtf_chain_bounds_print(stdout, set, &rep);
	}
	if (arc == 0 && rep.run_refused[0] && !json) /* JSON: the run_refused member */
		fprintf(stderr, "rtframe check: warning: run would refuse this set on this machine: %s\n",
			rep.run_refused);
	/* 3b. the limits a run applies (rtf_run.h): the task limit, and the memory it
	 * would lock against what this machine lets it lock */
	struct rtf_run_memory mem;
	rtf_run_memory_estimate(set, 0, true, &mem);
	if (json) {
		printf(",\"memory\":{\"records_bytes\":%llu,\"stacks_bytes\":%llu,"
		       "\"trace_bytes_per_cpu\":%llu},\"max_tasks\":%u",
		       (unsigned long long)mem.records, (unsigned long long)mem.stacks,
		       (unsigned long long)mem.trace_per_cpu, RTF_RUN_MAX_TASKS);
	} else if (arc == 0) {
		char line[256];
		rtf_run_memory_describe(&mem, line, sizeof(line));
		printf("\nmemory a run locks: %s\n", line);
	}
	struct rtf_diag ld = { .msg = "" };
	/* (rtf_run_vet needs the assignment, which the analysis made) */
	if ((arc == 0 && rtf_run_vet(set, false, &ld) < 0) ||
	    rtf_run_check_tasks(set, 0, &ld) < 0 || rtf_run_check_memory(set, 0, true, false, &ld) < 0)
		fprintf(stderr, "rtframe check: warning: run would refuse this set on this machine: %s\n",
			ld.msg);
	rtf_check_report_free(&rep);
	if (arc < 0) { /* the plugin refused the set: still valid JSON, then the error */
		if (json)
			json_end(stdout);
		fflush(stdout);
		rc = rtf_cli_bad_input(&diag, arc);
		goto out;
	}

	if (json)
		json_end(stdout);
	rc = fflush(stdout) == 0 ? RTF_EXIT_OK : RTF_EXIT_FAIL;
out:
	rtf_taskset_free(set);
	return rc;
}

const struct rtf_cmd rtf_cmd_check = {
	.name = "check",
	.summary = "validate a task set and print it resolved (C, T, D, utilization)",
	.help = help,
	.taskset = true,
	.main = check_main,
};
