/* multirun.c - several variants of one task set, one run directory each (see
 * rtf_multirun.h): loading and checking every variant before anything runs,
 * running or simulating them into one output directory, analysing each run.
 *
 * Guarantees: bad input found before the output directory exists comes back as
 * RTF_EXIT_USAGE with its one-line message in the diagnostic (nothing is printed
 * and nothing is created); once the loop runs, each variant's start, progress (a
 * live line on a terminal, else its final line), per-task min/avg/max and failure
 * go to standard error, and the others still run.
 */
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rtf_fixed_prio.h"
#include "rtf_multirun.h"
#include "rtf_locks.h"
#include "rtf_why.h"
#include "rtf_plugin.h"
#include "rtf_sched.h"
#include "rtf_time.h"
#include "rtf_trace.h"

/* Keep the first message, or name the code when there is none. */
static int fail(struct rtf_diag *d, int rc)
{
	if (!d->msg[0])
		rtf_diag_set(d, rc, NULL, 0, "%s", rtf_strerror(rc));
	return RTF_EXIT_USAGE;
}

/* "MSG (in CMD variant LABEL)" */
static int variant_fail(const struct rtf_mr_opts *o, const struct rtf_mr_variant *v,
			const struct rtf_diag *in, int rc, struct rtf_diag *d)
{
	rtf_diag_set(d, rc, NULL, 0, "%s (in %s variant %s)", in->msg[0] ? in->msg : rtf_strerror(rc),
		     o->cmd, v->label);
	return RTF_EXIT_USAGE;
}

const char *rtf_mr_human(double ns, char *buf, size_t len)
{
	if (!isfinite(ns)) { /* e.g. e_GCS,G without an upper bound */
		snprintf(buf, len, "-");
		return buf;
	}
	if (fabs(ns) >= 9e18) { /* beyond int64 ns (a pWCET of an unbounded tail) */
		snprintf(buf, len, "%.3gs", ns / 1e9);
		return buf;
	}
	rtf_duration_human((int64_t)llround(ns), buf, len);
	return buf;
}

/* rtf_sched_prepare's vet for a real run. */
static int refuse_sim_only(const struct rtf_sched_ops *ops, void *arg, struct rtf_diag *d)
{
	const struct rtf_taskset *set = arg;
	if (!RTF_SCHED_HAS(ops, apply, 1u))
		return rtf_diag_set(d, RTF_E_NOTSUP, set->path, rtf_config_line(set, "scheduler"),
				    "scheduler '%s' is simulation-only; use rtframe simulate",
				    ops->name);
	return 0;
}

/* What the runtime will do first (resolve, configure, assign, and unless best
 * effort the policy's admission on this machine), on a scratch copy of the set, so
 * a variant the scheduler plugin rejects (edf without wcet, a bad partition, edf
 * on part of the CPUs, a bandwidth the kernel would not admit) is bad input before
 * any variant runs, not a failure half-way. */
static int check_assign(const struct rtf_mr_opts *o, struct rtf_taskset *set,
			const struct rtf_sched_ops **ops_out, struct rtf_diag *d)
{
	const struct rtf_sched_ctx base = { .best_effort = o->best_effort,
					    .line_of = rtf_config_line };
	struct rtf_sched_ctx ctx;
	int rc = rtf_sched_prepare(set, &base, refuse_sim_only, set, ops_out, &ctx, d);
	if (rc == 0)
		rc = rtf_sched_cpus_present(set, &ctx, d);
	if (rc == 0 && !ctx.best_effort)
		rc = rtf_sched_admit(*ops_out, set, &ctx, d);
	/* what the run would refuse (a ceiling under edf or --best-effort, a
	 * release_lead under SCHED_DEADLINE) */
	return rc < 0 ? rc : rtf_run_vet(set, ctx.best_effort, d);
}

/* compare --simulate: what rtframe simulate does first, and a simulator model
 * (sim_key) is required, so nice/other are refused before anything is simulated. */
static int check_simulate(struct rtf_taskset *set, const struct rtf_sched_ops **ops,
			  struct rtf_diag *d)
{
	int rc = rtf_simrun_assign(set, RTF_PRIO_MIN_DEFAULT, RTF_PRIO_MAX_DEFAULT, ops, d);
	if (rc < 0)
		return rc;
	if (!RTF_SCHED_HAS(*ops, sim_key, 1u))
		return rtf_diag_set(d, RTF_E_NOTSUP, NULL, 0,
				    "scheduler '%s' has no simulator model (no sim_key hook), so "
				    "compare --simulate cannot simulate it; leave it out of "
				    "--schedulers or compare real runs (without --simulate)",
				    (*ops)->name);
	return 0;
}

int rtf_mr_load(struct rtf_mr_opts *o, struct rtf_mr_variant *v, size_t n, struct rtf_diag *diag)
{
	struct rtf_diag d = { .msg = "" };
	for (size_t i = 0; i < o->n_plugins; i++) {
		int prc = rtf_plugin_load(o->plugins[i], diag);
		if (prc < 0)
			return fail(diag, prc);
	}
	for (size_t k = 0; k < n; k++) {
		/* the set's own overrides, then the variant's, then --duration/--scheduler */
		size_t m = o->n_ov + v[k].n_ov + 2, j = 0;
		struct rtf_override *all = calloc(m, sizeof(*all));
		if (!all)
			return fail(diag, -ENOMEM);
		for (size_t i = 0; i < o->n_ov; i++)
			all[j++] = o->ov[i];
		for (size_t i = 0; i < v[k].n_ov; i++)
			all[j++] = v[k].ov[i];
		if (o->duration)
			all[j++] = (struct rtf_override){ .key = "duration", .value = o->duration,
						     .origin = "--duration" };
		if (o->scheduler)
			all[j++] = (struct rtf_override){ .key = "scheduler", .value = o->scheduler,
						     .origin = "--scheduler" };
		d.msg[0] = '\0';
		struct rtf_taskset *scratch = NULL;
		int rc = rtf_config_load(o->config, all, j, &v[k].set, &d);
		if (rc == 0)
			rc = rtf_config_load(o->config, all, j, &scratch, &d);
		free(all);
		if (rc == 0)
			rc = o->simulate ? check_simulate(scratch, &v[k].ops, &d)
					 : check_assign(o, scratch, &v[k].ops, &d);
		v[k].assigned = scratch; /* freed by rtf_mr_free */
		if (rc < 0)
			return variant_fail(o, &v[k], &d, rc, diag);
		v[k].rc = 1;
	}
	return RTF_EXIT_OK;
}

/* Load one run's records and analyse every task. */
static int analyse_run(const struct rtf_mr_opts *o, struct rtf_mr_variant *v)
{
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_recset_load(v->res.out_dir, &rs, &d);
	if (rc < 0) {
		snprintf(v->error, sizeof(v->error), "%s", d.msg[0] ? d.msg : rtf_strerror(rc));
		return rc;
	}
	v->tasks = calloc(rs.n_tasks ? rs.n_tasks : 1, sizeof(*v->tasks));
	v->miss_causes = calloc(rs.n_tasks ? rs.n_tasks : 1, sizeof(*v->miss_causes));
	if (!v->tasks || !v->miss_causes) {
		rtf_recset_free(&rs);
		return -ENOMEM;
	}
	/* the declared wcets of the set the run ran (its config.yaml), as `rtframe why`
	 * takes them, so a job that ran longer than its wcet is an overrun here too */
	int64_t *wc = o->simulate ? NULL : rtf_config_run_wcets(v->res.out_dir, &rs);
	for (unsigned i = 0; i < rs.n_tasks; i++) {
		struct rtf_tcc_task *t = &v->tasks[v->n_tasks];
		rc = rtf_tcc_task_analyze(&rs, i, &o->tcc, v->res.out_dir, t, &d);
		if (rc < 0) {
			snprintf(v->error, sizeof(v->error), "%s", d.msg[0] ? d.msg : rtf_strerror(rc));
			break;
		}
		uint64_t skipped; /* dropped releases are misses too (summary.json) */
		if (rtf_tcc_summary_skipped(v->res.out_dir, t->name, &skipped) == 0)
			rtf_tcc_task_add_skipped(t, skipped);
		v->n_tasks++;
		/* the pWCET of a measured run, for compare's budgets table (no interval) */
		static const double budget_p[] = { RTF_MR_BUDGET_P };
		const struct rtf_pwcet_opts po = { .block = RTF_PWCET_BLOCK_DEFAULT,
						   .pot_q = RTF_PWCET_POT_DEFAULT, .p = budget_p,
						   .n_p = 1, .boot = 0 };
		if (!o->simulate && (rc = rtf_tcc_task_pwcet(t, &po)) == -ENOMEM)
			break;
		rc = 0;
	}
	rtf_recset_free(&rs);
	if (rc == 0 && !o->simulate) { /* the kernel's view: interference from outside */
		struct rtf_why w;
		struct rtf_why_opts wo = { .job = -1, .wcet_ns = wc };
		if (rtf_why_load(v->res.out_dir, &wo, &w, &d) == 0) {
			v->interference_known = w.have_trace;
			v->causes_known = true;
			for (unsigned i = 0; i < v->n_tasks; i++)
				for (unsigned ti = 0; ti < w.rs.n_tasks; ti++)
					if (strcmp(w.rs.tasks[ti], v->tasks[i].name) == 0)
						rtf_why_task_causes(&w, ti, v->miss_causes[i]);
			struct rtf_why_outside out;
			rtf_why_outside(&w, &out);
			v->foreign_ns = out.foreign_ns;
			v->kernel_ns = out.kernel_ns;
			v->foreign_jobs = out.foreign_jobs;
			v->kernel_jobs = out.kernel_jobs;
			rtf_why_verdict(&w, v->misses_why, sizeof(v->misses_why));
			rtf_why_free(&w);
		}
	}
	free(wc);
	return rc;
}

int rtf_mr_simulate_all(const struct rtf_mr_opts *o, struct rtf_mr_variant *v, size_t n,
			struct rtf_diag *diag)
{
	for (size_t k = 0; k < n; k++) {
		struct rtf_diag d = { .msg = "" };
		if (!(v[k].sim = malloc(sizeof(*v[k].sim))))
			return fail(diag, -ENOMEM);
		rtf_simrun_init(v[k].sim);
		struct rtf_sim_opts so = { .duration_ns = v[k].assigned->duration_ns,
					   .seed = o->seed, .etm = RTF_ETM_WCET };
		int rc = rtf_simrun_exec(v[k].sim, v[k].assigned, v[k].ops, &so, &d);
		if (rc < 0)
			return variant_fail(o, &v[k], &d, rc, diag);
	}
	return RTF_EXIT_OK;
}

/* opts.simulate: one variant's run directory, as rtframe simulate writes it. */
static int write_simulation(const struct rtf_mr_opts *o, struct rtf_mr_variant *v,
			    const char *dir, struct rtf_diag *d)
{
	struct rtf_rundir srd = { .fd = -1 };
	int rc = rtf_rundir_create(&srd, dir, o->force, d);
	if (rc < 0)
		return rc;
	rc = rtf_simrun_write(v->sim, &srd, v->assigned, d);
	snprintf(v->res.out_dir, sizeof(v->res.out_dir), "%s", srd.path);
	rtf_rundir_close(&srd);
	v->res.real_time = false;
	v->res.jobs = v->sim->res.jobs;
	v->res.misses = v->sim->res.misses;
	v->res.skipped = v->sim->res.skipped;
	return rc;
}

/* After a variant: per task, min/avg/max of the response time (f - l), or of T(n)
 * of the chosen --metric, like cyclictest's per-thread line. */
static void print_spans(const struct rtf_mr_opts *o, const struct rtf_mr_variant *v)
{
	int w = 4;
	for (unsigned i = 0; i < v->n_tasks; i++)
		if ((int)strlen(v->tasks[i].name) > w)
			w = (int)strlen(v->tasks[i].name);
	for (unsigned i = 0; i < v->n_tasks; i++) {
		const struct rtf_tcc_task *t = &v->tasks[i];
		size_t n = t->st.jobs;
		double lo = (double)t->st.response.min, hi = (double)t->st.response.max;
		double avg = t->st.response.mean;
		if (o->metric_set) {
			lo = hi = avg = 0;
			for (size_t j = 0; j < n; j++) {
				double x = (double)t->exec[j];
				lo = j == 0 || x < lo ? x : lo;
				hi = j == 0 || x > hi ? x : hi;
				avg += x / (double)n;
			}
		}
		char a[32], b[32], c[32];
		if (n == 0)
			fprintf(stderr, "rtframe %s:   %-*s no jobs\n", o->cmd, w, t->name);
		else
			fprintf(stderr, "rtframe %s:   %-*s %s min %s avg %s max %s (%zu job%s)\n",
				o->cmd, w, t->name,
				o->metric_set ? rtf_tcc_metric_name(o->tcc.metric) : "response",
				rtf_mr_human(lo, a, sizeof(a)), rtf_mr_human(avg, b, sizeof(b)),
				rtf_mr_human(hi, c, sizeof(c)), n, n == 1 ? "" : "s");
	}
}

int rtf_mr_run_all(struct rtf_mr_opts *o, struct rtf_mr_variant *v, size_t n, const char *path,
		   struct rtf_rundir *rd, struct rtf_diag *diag)
{
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_rundir_create(rd, path, o->force, diag);
	if (rc < 0)
		return fail(diag, rc);
	int status = RTF_EXIT_OK;
	/* one session daemon for all the runs, when the first has to start one */
	const bool hold = !o->simulate && !o->no_trace;
	if (hold)
		rtf_trace_hold_daemon(rd->path);
	for (size_t k = 0; k < n; k++) {
		char sub[PATH_MAX + 300];
		snprintf(sub, sizeof(sub), "%s/%s", rd->path, v[k].dirname);
		fprintf(stderr, "rtframe %s: [%zu/%zu] %s -> %s\n", o->cmd, k + 1, n, v[k].label, sub);
		d.msg[0] = '\0';
		if (o->simulate) {
			v[k].rc = write_simulation(o, &v[k], sub, &d);
			if (v[k].rc < 0) { /* could not write: a failure, the others may work */
				snprintf(v[k].error, sizeof(v[k].error), "%s",
					 d.msg[0] ? d.msg : rtf_strerror(v[k].rc));
				fprintf(stderr, "rtframe %s: %s: %s\n", o->cmd, v[k].label,
					v[k].error);
				v[k].res.failed = 1;
				status = RTF_EXIT_FAIL;
				continue;
			}
			if (analyse_run(o, &v[k]) < 0) {
				fprintf(stderr, "rtframe %s: %s: %s\n", o->cmd, v[k].label,
					v[k].error);
				status = RTF_EXIT_FAIL;
			} else {
				print_spans(o, &v[k]);
			}
			continue;
		}
		char label[300];
		snprintf(label, sizeof(label), "rtframe %s: [%zu/%zu] %s", o->cmd, k + 1, n,
			 v[k].label);
		struct rtf_run_opts ro = { .out_dir = sub, .force = o->force,
					   .best_effort = o->best_effort, .no_trace = o->no_trace,
					   .quiet = true, .seed = o->seed, .progress = true,
					   .progress_label = label };
		v[k].rc = rtf_run_execute(v[k].set, &ro, &v[k].res, &d);
		if (v[k].rc < 0) {
			snprintf(v[k].error, sizeof(v[k].error), "%s",
				 d.msg[0] ? d.msg : rtf_strerror(v[k].rc));
			fprintf(stderr, "rtframe %s: %s: %s\n", o->cmd, v[k].label, v[k].error);
			if (rtf_diag_exit(&d) == RTF_EXIT_FAIL) { /* the others may still work */
				status = RTF_EXIT_FAIL;
				continue;
			}
			/* bad input only a task kind's init can see (e.g. a block value): the
			 * same typo would stop every later variant, so stop here */
			fprintf(stderr, "rtframe %s: bad input in variant %s; the remaining "
					"variants were not run\n", o->cmd, v[k].label);
			status = RTF_EXIT_USAGE;
			break;
		}
		if (analyse_run(o, &v[k]) < 0) {
			fprintf(stderr, "rtframe %s: %s: %s\n", o->cmd, v[k].label, v[k].error);
			status = RTF_EXIT_FAIL;
		} else {
			print_spans(o, &v[k]);
		}
		if (v[k].res.interrupted) {
			fprintf(stderr, "rtframe %s: interrupted during %s; the remaining variants "
					"were not run\n", o->cmd, v[k].label);
			status = RTF_EXIT_FAIL;
			break;
		}
	}
	if (hold) {
		char note[256];
		const char *msg = rtf_trace_release_daemon(note, sizeof(note));
		if (msg)
			fprintf(stderr, "rtframe %s: WARNING: %s\n", o->cmd, msg);
	}
	return status;
}

void rtf_mr_free(struct rtf_mr_variant *v, size_t n)
{
	for (size_t k = 0; k < n; k++) {
		for (unsigned i = 0; i < v[k].n_tasks; i++)
			rtf_tcc_task_free(&v[k].tasks[i]);
		free(v[k].tasks);
		free(v[k].miss_causes);
		free(v[k].ov);
		rtf_taskset_free(v[k].set);
		rtf_taskset_free(v[k].assigned);
		if (v[k].sim) {
			rtf_simrun_fini(v[k].sim);
			free(v[k].sim);
		}
	}
	free(v);
}

