/* test_run.c - the runtime (framework/run*.c) and `rtframe run`, as root.
 *
 * Structural assertions only (counts, order, the timeline's arithmetic, the policy
 * the kernel reports), never wall-clock thresholds. Most cases run a task set
 * in-process through rtf_run_execute, with the real load kind and rm/edf plugins plus
 * test-only kinds registered here:
 *   probe    spins ~100us; records the policy at thread_init and in a job, the thread
 *            name and the main thread's policy, and reports them in summary.json
 *   hang     job 2 never ends (a runaway job for the watchdog)
 *   failing  job 3 returns -EIO
 *   selfint  job 10 sends SIGINT to the process (a deterministic "Ctrl-C mid-run")
 *   initint  its init sends SIGINT (a "Ctrl-C during start-up", in the kinds' init)
 *   thrint   its thread_init sends SIGINT (one while the threads are set up)
 * (every kind counts its init and thread_init calls in n_init, n_thread_init)
 * The CLI cases run $RTFRAME on the shipped configs.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <linux/capability.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include "json_mini.h"
#include "rtf_chains.h"
#include "rtf_config.h"
#include "rtf_cpuset.h"
#include "rtf_env.h"
#include "rtf_json.h"
#include "rtf_record.h"
#include "rtf_run.h"
#include "rtf_sched_os.h"
#include "rtf_task.h"
#include "rtf_build.h"
#include "rtf_test.h"
#include "rtf_time.h"
#include "rtf_trace.h"

/* ------------------------------------------------------------ test-only kinds */

struct probe_state {
	int init_policy, job_policy, main_policy;
	char name[32];
	int64_t spin_ns;
	int64_t fail_at, hang_at, int_at;
	bool int_thread_init;
};

static pid_t main_tid;
static _Atomic int n_init, n_thread_init;

static int probe_init(const struct rtf_task *t, const struct rtf_task_env *env, void **state,
		      struct rtf_diag *d)
{
	struct probe_state *s = calloc(1, sizeof(*s));
	if (!s)
		return -ENOMEM;
	s->init_policy = s->job_policy = s->main_policy = -1;
	s->spin_ns = 100 * RTF_NS_PER_US;
	s->fail_at = s->hang_at = s->int_at = -1;
	const char *k = t->kind->name;
	if (!strcmp(k, "failing"))
		s->fail_at = 3;
	if (!strcmp(k, "hang"))
		s->hang_at = 2;
	if (!strcmp(k, "selfint"))
		s->int_at = 10;
	s->int_thread_init = !strcmp(k, "thrint");
	n_init++;
	if (!strcmp(k, "initint"))
		kill(getpid(), SIGINT);
	*state = s;
	return 0;
}

static int probe_thread_init(void *state)
{
	struct probe_state *s = state;
	s->init_policy = sched_getscheduler(0);
	n_thread_init++;
	if (s->int_thread_init)
		kill(getpid(), SIGINT); /* blocked here: the main thread takes it */
	return 0;
}

static int probe_job(void *state, const struct rtf_job_info *job)
{
	struct probe_state *s = state;
	if (job->k == 0) {
		struct rtf_sched_attr a = { .size = sizeof(a) };
		s->job_policy = rtf_sched_getattr(0, &a) == 0 ? (int)a.sched_policy : -1;
		s->main_policy = rtf_sched_getattr(main_tid, &a) == 0 ? (int)a.sched_policy : -1;
		pthread_getname_np(pthread_self(), s->name, sizeof(s->name));
	}
	if (job->k == s->int_at)
		kill(getpid(), SIGINT);
	if (job->k == s->hang_at)
		for (volatile int spin = 1; spin;)
			;
	int64_t until = rtf_thread_cpu_ns() + s->spin_ns;
	while (rtf_thread_cpu_ns() < until)
		;
	return job->k == s->fail_at ? -EIO : 0;
}

static void probe_report(void *state, FILE *json)
{
	struct probe_state *s = state;
	fprintf(json, ",\"probe\":{\"init_policy\":%d,\"job_policy\":%d,\"main_policy\":%d,",
		s->init_policy, s->job_policy, s->main_policy);
	fputs("\"name\":", json);
	rtf_json_str(json, s->name);
	fputc('}', json);
}

static void probe_fini(void *state)
{
	free(state);
}

#define PROBE_KIND(sym, nm)                                                                \
	static const struct rtf_task_kind sym = {                                          \
		.version = RTF_TASK_KIND_VERSION, .name = nm, .summary = "test-only kind", \
		.init = probe_init, .thread_init = probe_thread_init, .job = probe_job,    \
		.report = probe_report, .fini = probe_fini,                                \
	}
PROBE_KIND(kind_probe, "probe");
PROBE_KIND(kind_hang, "hang");
PROBE_KIND(kind_failing, "failing");
PROBE_KIND(kind_selfint, "selfint");
PROBE_KIND(kind_initint, "initint");
PROBE_KIND(kind_thrint, "thrint");

__attribute__((constructor)) static void register_kinds(void)
{
	rtf_kind_register(&kind_probe);
	rtf_kind_register(&kind_hang);
	rtf_kind_register(&kind_failing);
	rtf_kind_register(&kind_selfint);
	rtf_kind_register(&kind_initint);
	rtf_kind_register(&kind_thrint);
}

/* ------------------------------------------------------------ helpers */

static const char *tmp_path(const char *name)
{
	static char buf[8][PATH_MAX];
	static int i;
	char *p = buf[i++ % 8];
	snprintf(p, PATH_MAX, "%s/%s", rtf_test_tmpdir(), name);
	return p;
}

static struct rtf_taskset *load_yaml(const char *name, const char *text)
{
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_config_load(rtf_test_write_tmp(name, text), NULL, 0, &set, &d);
	if (rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "config did not load: %s", d.msg);
	return set;
}

struct outcome {
	int rc;
	struct rtf_run_result res;
	struct rtf_diag diag;
	char dir[PATH_MAX];
};

/* Run a YAML text in-process into tmp/<name>.out. */
static struct outcome run_yaml(const char *name, const char *text, bool best_effort)
{
	struct outcome o;
	memset(&o, 0, sizeof(o));
	main_tid = rtf_gettid();
	struct rtf_taskset *set = load_yaml(name, text);
	snprintf(o.dir, sizeof(o.dir), "%s.out", tmp_path(name));
	struct rtf_run_opts opts = { .out_dir = o.dir, .no_trace = true, .quiet = true,
				     .best_effort = best_effort, .seed = 1 };
	o.rc = rtf_run_execute(set, &opts, &o.res, &o.diag);
	rtf_taskset_free(set);
	return o;
}

static struct rtf_recset read_csv(const char *dir)
{
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	if (rtf_recset_read_csv(p, &rs, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "instances.csv unreadable: %s", d.msg);
	return rs;
}

static struct jm *read_summary(const char *dir)
{
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	char *text = rtf_test_slurp(p, NULL);
	if (!text)
		rtf_test_fail(__FILE__, __LINE__, "%s missing", p);
	struct jm *v = calloc(1, sizeof(*v));
	if (!v || !jm_parse(text, v))
		rtf_test_fail(__FILE__, __LINE__, "%s is not valid JSON", p);
	free(text);
	return v;
}

/* Free what read_summary returned. */
static void summary_free(struct jm *v)
{
	jm_free(v);
	free(v);
}

static struct jm *task_json(struct jm *sum, const char *task)
{
	struct jm *tasks = jm_get(sum, "tasks");
	RTF_ASSERT(tasks && tasks->t == JM_ARR);
	for (size_t i = 0; i < tasks->n; i++) {
		struct jm *n = jm_get(&tasks->items[i], "task");
		if (n && n->t == JM_STR && !strcmp(n->str, task))
			return &tasks->items[i];
	}
	rtf_test_fail(__FILE__, __LINE__, "task %s not in summary.json", task);
}

static double num(struct jm *obj, const char *key)
{
	struct jm *v = jm_get(obj, key);
	if (!v || v->t != JM_NUM)
		rtf_test_fail(__FILE__, __LINE__, "key %s missing or not a number", key);
	return v->num;
}

static const char *str(struct jm *obj, const char *key)
{
	struct jm *v = jm_get(obj, key);
	if (!v || v->t != JM_STR)
		rtf_test_fail(__FILE__, __LINE__, "key %s missing or not a string", key);
	return v->str;
}

static int boolean(struct jm *obj, const char *key)
{
	struct jm *v = jm_get(obj, key);
	if (!v || v->t != JM_BOOL)
		rtf_test_fail(__FILE__, __LINE__, "key %s missing or not a boolean", key);
	return v->b;
}

static int task_index(const struct rtf_recset *rs, const char *name)
{
	for (unsigned i = 0; i < rs->n_tasks; i++)
		if (!strcmp(rs->tasks[i], name))
			return (int)i;
	return -1;
}

static size_t rows_of(const struct rtf_recset *rs, const char *name)
{
	int ti = task_index(rs, name);
	size_t n = 0;
	for (size_t i = 0; ti >= 0 && i < rs->n; i++)
		n += rs->rec[i].task == (uint32_t)ti;
	return n;
}

static size_t misses_of(const struct rtf_recset *rs, const char *name)
{
	int ti = task_index(rs, name);
	size_t n = 0;
	for (size_t i = 0; ti >= 0 && i < rs->n; i++)
		n += rs->rec[i].task == (uint32_t)ti && rtf_record_missed(&rs->rec[i]);
	return n;
}

static bool exists(const char *dir, const char *name)
{
	char p[PATH_MAX + 64];
	snprintf(p, sizeof(p), "%s/%s", dir, name);
	struct stat st;
	return stat(p, &st) == 0;
}

/* ------------------------------------------------------------ the timeline */

static const char two_loads[] = "name: timeline\n"
				"duration: 1s\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: fast\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    wcet: 2ms\n"
				"    load: {exec: 1ms}\n"
				"  - name: slow\n"
				"    kind: load\n"
				"    period: 25ms\n"
				"    deadline: 20ms\n"
				"    offset: 5ms\n"
				"    load: {exec: 2ms}\n";

RTF_TEST(jobs_follow_the_absolute_timeline)
{
	struct outcome o = run_yaml("timeline", two_loads, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	RTF_ASSERT(!o.res.interrupted);
	RTF_ASSERT(!o.res.failed);
	struct rtf_recset rs = read_csv(o.dir);
	const struct {
		const char *name;
		int64_t T, D, off;
		size_t n;
	} want[] = { { "fast", 10 * RTF_NS_PER_MS, 10 * RTF_NS_PER_MS, 0, 100 },
		     { "slow", 25 * RTF_NS_PER_MS, 20 * RTF_NS_PER_MS, 5 * RTF_NS_PER_MS, 40 } };
	struct jm *sum = read_summary(o.dir);
	for (int w = 0; w < 2; w++) {
		int ti = task_index(&rs, want[w].name);
		RTF_ASSERT(ti >= 0);
		size_t n = rows_of(&rs, want[w].name);
		/* job count = duration / period (+-1); rows + skipped = releases exactly */
		RTF_CMP_INT(n + 1, >=, want[w].n);
		RTF_CMP_INT(n, <=, want[w].n + 1);
		struct jm *tj = task_json(sum, want[w].name);
		RTF_EQ_INT(n + (size_t)num(tj, "skipped"), want[w].n);
		RTF_EQ_INT(num(tj, "jobs"), n);
		int64_t k = 0;
		for (size_t i = 0; i < rs.n; i++) {
			const struct rtf_record *r = &rs.rec[i];
			if (r->task != (uint32_t)ti)
				continue;
			if (num(tj, "skipped") == 0)
				RTF_EQ_INT(r->job, k); /* consecutive */
			k = r->job + 1;
			/* arrivals exactly on l_k = offset + k T (ns since t0) */
			RTF_EQ_INT(r->arrival_ns, want[w].off + r->job * want[w].T);
			RTF_EQ_INT(r->deadline_ns, r->arrival_ns + want[w].D);
			RTF_CMP_INT(r->start_ns, >=, r->arrival_ns);
			RTF_CMP_INT(r->end_ns, >=, r->start_ns);
			RTF_CMP_INT(r->exec_ns, <=, r->end_ns - r->start_ns + 20 * RTF_NS_PER_US);
			RTF_CMP_INT(r->exec_ns, >, 0);
			RTF_CMP_INT(r->cpu, >=, 0);
		}
	}
	/* records ordered by task (as declared), then job */
	for (size_t i = 1; i < rs.n; i++) {
		RTF_CMP_INT(rs.rec[i].task, >=, rs.rec[i - 1].task);
		if (rs.rec[i].task == rs.rec[i - 1].task)
			RTF_CMP_INT(rs.rec[i].job, >, rs.rec[i - 1].job);
	}
	RTF_EQ_STR(str(sum, "status"), "complete");
	RTF_EQ_INT(num(sum, "file_version"), 1);
	RTF_EQ_INT(num(sum, "jobs"), rs.n);
	RTF_EQ_INT(num(sum, "duration_ns"), RTF_NS_PER_S);
	RTF_ASSERT(exists(o.dir, "config.yaml"));
	RTF_ASSERT(!exists(o.dir, "summary.json.tmp"));
	/* config.yaml is the resolved set and loads again */
	struct rtf_taskset *again = NULL;
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/config.yaml", o.dir);
	RTF_EQ_INT(rtf_config_load(p, NULL, 0, &again, &o.diag), 0);
	RTF_EQ_INT(again->n_tasks, 2);
	RTF_EQ_INT(again->tasks[1].offset_ns, 5 * RTF_NS_PER_MS);
	rtf_taskset_free(again);
	summary_free(sum);
	rtf_recset_free(&rs);
}

RTF_TEST(rm_kernel_policy_matches_assignment)
{
	struct outcome o = run_yaml("rmprio", two_loads, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	RTF_ASSERT(o.res.real_time);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_INT(boolean(sum, "real_time"), 1);
	int prio[2];
	const char *names[2] = { "fast", "slow" };
	for (int i = 0; i < 2; i++) {
		struct jm *t = task_json(sum, names[i]);
		struct jm *k = jm_get(t, "kernel"), *a = jm_get(t, "assigned");
		RTF_ASSERT(k && k->t == JM_OBJ && a && a->t == JM_OBJ);
		RTF_EQ_STR(str(k, "policy"), "SCHED_FIFO");
		RTF_EQ_STR(str(a, "policy"), "SCHED_FIFO");
		RTF_EQ_INT(num(k, "priority"), num(a, "priority"));
		prio[i] = (int)num(k, "priority");
		RTF_CMP_INT(prio[i], >=, 10); /* the default band 10..89 */
		RTF_CMP_INT(prio[i], <=, 89);
	}
	/* rate monotonic: the shorter period has the higher priority */
	RTF_CMP_INT(prio[0], >, prio[1]);
	summary_free(sum);
}

RTF_TEST(prio_range_is_passed_to_the_plugin)
{
	struct rtf_taskset *set = load_yaml("band", two_loads);
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s", tmp_path("band.out"));
	struct rtf_run_opts opts = { .out_dir = dir, .no_trace = true, .quiet = true,
				     .duration_ns = 100 * RTF_NS_PER_MS };
	opts.sched.prio_min = 40;
	opts.sched.prio_max = 41;
	struct rtf_run_result res;
	struct rtf_diag d = { .msg = "" };
	if (rtf_run_execute(set, &opts, &res, &d) < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", d.msg);
	rtf_taskset_free(set);
	struct jm *sum = read_summary(dir);
	RTF_EQ_INT(num(jm_get(task_json(sum, "fast"), "kernel"), "priority"), 41);
	RTF_EQ_INT(num(jm_get(task_json(sum, "slow"), "kernel"), "priority"), 40);
	RTF_EQ_INT(num(sum, "duration_ns"), 100 * RTF_NS_PER_MS); /* --duration */
	summary_free(sum);
}

RTF_TEST(edf_kernel_reservation_matches_assignment)
{
	static const char y[] = "name: edfset\n"
				"duration: 500ms\n"
				"scheduler: edf\n"
				"tasks:\n"
				"  - name: a\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    deadline: 8ms\n"
				"    wcet: 2ms\n"
				"    load: {exec: 500us}\n"
				"  - name: b\n"
				"    kind: load\n"
				"    period: 20ms\n"
				"    wcet: 3ms\n"
				"    load: {exec: 1ms}\n";
	struct outcome o = run_yaml("edf", y, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	struct jm *sum = read_summary(o.dir);
	const struct {
		const char *n;
		int64_t C, D, T;
	} w[] = { { "a", 2 * RTF_NS_PER_MS, 8 * RTF_NS_PER_MS, 10 * RTF_NS_PER_MS },
		  { "b", 3 * RTF_NS_PER_MS, 20 * RTF_NS_PER_MS, 20 * RTF_NS_PER_MS } };
	for (int i = 0; i < 2; i++) {
		struct jm *k = jm_get(task_json(sum, w[i].n), "kernel");
		RTF_ASSERT(k && k->t == JM_OBJ);
		RTF_EQ_STR(str(k, "policy"), "SCHED_DEADLINE");
		RTF_EQ_INT(num(k, "runtime_ns"), w[i].C);
		RTF_EQ_INT(num(k, "deadline_ns"), w[i].D);
		RTF_EQ_INT(num(k, "period_ns"), w[i].T);
	}
	struct rtf_recset rs = read_csv(o.dir);
	RTF_CMP_INT(rows_of(&rs, "a"), >=, 49);
	RTF_CMP_INT(rows_of(&rs, "b"), >=, 24);
	rtf_recset_free(&rs);
	summary_free(sum);
}

/* ------------------------------------------------------------ threads */

RTF_TEST(threads_named_raised_after_thread_init_helpers_stay_other)
{
	static const char y[] = "name: probe\n"
				"duration: 200ms\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: a-very-long-task-name\n"
				"    kind: probe\n"
				"    period: 10ms\n";
	struct outcome o = run_yaml("probe", y, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	struct jm *sum = read_summary(o.dir);
	struct jm *p = jm_get(task_json(sum, "a-very-long-task-name"), "probe");
	RTF_ASSERT(p && p->t == JM_OBJ);
	RTF_EQ_STR(str(p, "name"), "a-very-long-tas"); /* 15 characters */
	RTF_EQ_INT(num(p, "init_policy"), SCHED_OTHER); /* thread_init before the raise */
	RTF_EQ_INT(num(p, "job_policy"), SCHED_FIFO);
	RTF_EQ_INT(num(p, "main_policy"), SCHED_OTHER); /* other threads stay SCHED_OTHER */
	RTF_EQ_INT(sched_getscheduler(0), SCHED_OTHER);
	summary_free(sum);
}

RTF_TEST(best_effort_runs_sched_other_and_says_so)
{
	static const char y[] = "name: be\n"
				"duration: 200ms\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: p\n"
				"    kind: probe\n"
				"    period: 10ms\n";
	struct outcome o = run_yaml("be", y, true);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	RTF_ASSERT(!o.res.real_time);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_INT(boolean(sum, "real_time"), 0);
	struct jm *t = task_json(sum, "p");
	RTF_EQ_STR(str(jm_get(t, "kernel"), "policy"), "SCHED_OTHER");
	RTF_EQ_INT(num(jm_get(t, "probe"), "job_policy"), SCHED_OTHER);
	RTF_CMP_INT(num(t, "jobs"), >=, 19);
	summary_free(sum);
}

/* Keep only the capabilities in keep (a mask of CAP_* bits) across setuid(nobody). */
static void become_nobody(uint64_t keep)
{
	RTF_EQ_INT(prctl(PR_SET_KEEPCAPS, 1, 0, 0, 0), 0);
	RTF_EQ_INT(setgid(65534), 0);
	RTF_EQ_INT(setuid(65534), 0);
	struct __user_cap_header_struct h = { .version = _LINUX_CAPABILITY_VERSION_3 };
	struct __user_cap_data_struct c[2];
	memset(c, 0, sizeof(c));
	c[0].effective = c[0].permitted = (uint32_t)keep;
	c[1].effective = c[1].permitted = (uint32_t)(keep >> 32);
	RTF_EQ_INT(syscall(SYS_capset, &h, c), 0);
}

static const char nopriv_yaml[] = "name: nopriv\n"
				  "duration: 200ms\n"
				  "scheduler: rm\n"
				  "tasks:\n"
				  "  - name: p\n"
				  "    kind: probe\n"
				  "    period: 10ms\n";

/* Without privilege for the policy: a clear error naming it, nothing released,
 * nothing left; --best-effort still runs. Runs as nobody (in this forked test
 * process), keeping CAP_IPC_LOCK so that the policy, not mlockall, is what fails. */
RTF_TEST(no_privilege_for_the_policy_is_a_clear_error)
{
	chmod(rtf_test_tmpdir(), 0777);
	struct rlimit zero = { 0, 0 };
	RTF_EQ_INT(setrlimit(RLIMIT_RTPRIO, &zero), 0);
	become_nobody(UINT64_C(1) << CAP_IPC_LOCK);
	struct outcome o = run_yaml("nopriv", nopriv_yaml, false);
	RTF_ASSERT(o.rc < 0);
	RTF_ASSERT(o.res.failed); /* exit 1, not 2 */
	RTF_EQ_INT(rtf_diag_exit(&o.diag), RTF_EXIT_FAIL);
	RTF_HAS_STR(o.diag.msg, "--best-effort");
	RTF_HAS_STR(o.diag.msg, "CAP_SYS_NICE");
	RTF_EQ_INT(o.res.jobs, 0);
	struct stat st;
	RTF_ASSERT(stat(o.dir, &st) < 0); /* nothing ran, nothing is left behind */

	o = run_yaml("nopriv-be", nopriv_yaml, true);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "best-effort run failed: %s", o.diag.msg);
	RTF_ASSERT(!o.res.real_time);
	RTF_CMP_INT(o.res.jobs, >=, 19);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_INT(boolean(sum, "real_time"), 0);
	summary_free(sum);
}

/* No capabilities at all: memory locking is refused first, with its own message;
 * --best-effort turns that into a warning and runs. */
RTF_TEST(no_privilege_at_all_best_effort_still_runs)
{
	chmod(rtf_test_tmpdir(), 0777);
	struct rlimit small = { 64 * 1024, 64 * 1024 }; /* mlockall cannot fit */
	RTF_EQ_INT(setrlimit(RLIMIT_MEMLOCK, &small), 0);
	become_nobody(0);
	struct outcome o = run_yaml("nocap", nopriv_yaml, false);
	RTF_ASSERT(o.rc < 0);
	RTF_ASSERT(o.res.failed);
	RTF_EQ_INT(rtf_diag_exit(&o.diag), RTF_EXIT_FAIL);
	RTF_HAS_STR(o.diag.msg, "--best-effort");
	/* AddressSanitizer replaces mlockall with a no-op; then the policy fails first */
	bool mlock_failed = strstr(o.diag.msg, "mlockall") != NULL;
	RTF_HAS_STR(o.diag.msg, mlock_failed ? "CAP_IPC_LOCK" : "CAP_SYS_NICE");
	o = run_yaml("nocap-be", nopriv_yaml, true);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "best-effort run failed: %s", o.diag.msg);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_INT(boolean(sum, "real_time"), 0);
	if (mlock_failed)
		RTF_HAS_STR(str(sum, "warning"), "memory not locked");
	RTF_EQ_STR(str(jm_get(task_json(sum, "p"), "kernel"), "policy"), "SCHED_OTHER");
	summary_free(sum);
}

/* ------------------------------------------------------------ overruns */

RTF_TEST(skip_mode_drops_whole_periods_and_counts_them)
{
	static const char y[] = "name: skip\n"
				"duration: 500ms\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: hog\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    on_overrun: skip\n"
				"    load: {exec: 25ms}\n";
	struct outcome o = run_yaml("skip", y, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	struct rtf_recset rs = read_csv(o.dir);
	struct jm *sum = read_summary(o.dir);
	struct jm *t = task_json(sum, "hog");
	size_t rows = rows_of(&rs, "hog");
	size_t skipped = (size_t)num(t, "skipped");
	RTF_CMP_INT(skipped, >, 0);
	/* every release is either a row or a skip */
	RTF_EQ_INT(rows + skipped, 50);
	/* the skipped ones are exactly the job indices missing from instances.csv */
	size_t gaps = 0;
	int64_t next = 0;
	for (size_t i = 0; i < rs.n; i++) {
		gaps += (size_t)(rs.rec[i].job - next);
		next = rs.rec[i].job + 1;
	}
	gaps += (size_t)(50 - next);
	RTF_EQ_INT(gaps, skipped);
	/* misses = late + skipped, and nothing is hidden */
	RTF_EQ_INT(num(t, "late"), misses_of(&rs, "hog"));
	RTF_EQ_INT(num(t, "misses"), misses_of(&rs, "hog") + skipped);
	RTF_EQ_INT(boolean(t, "hrts"), 0);
	summary_free(sum);
	rtf_recset_free(&rs);
}

RTF_TEST(continue_mode_runs_late_jobs_and_the_run_still_ends)
{
	static const char y[] = "name: cont\n"
				"duration: 300ms\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: hog\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    load: {exec: 15ms}\n";
	struct outcome o = run_yaml("cont", y, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	struct rtf_recset rs = read_csv(o.dir);
	struct jm *sum = read_summary(o.dir);
	struct jm *t = task_json(sum, "hog");
	size_t rows = rows_of(&rs, "hog");
	/* continue: the jobs that ran are consecutive, each started right after the last */
	for (size_t i = 0; i < rs.n; i++)
		RTF_EQ_INT(rs.rec[i].job, (int64_t)i);
	for (size_t i = 1; i < rs.n; i++)
		RTF_CMP_INT(rs.rec[i].start_ns, >=, rs.rec[i - 1].end_ns);
	RTF_CMP_INT(misses_of(&rs, "hog"), >, 0);
	/* the backlog pending at the end is dropped, counted, and a miss */
	RTF_EQ_INT(rows + (size_t)num(t, "skipped"), 30);
	RTF_EQ_INT(num(t, "skipped"), num(t, "dropped_at_end"));
	RTF_EQ_INT(boolean(sum, "overloaded"), 1);
	RTF_EQ_STR(str(sum, "status"), "complete");
	summary_free(sum);
	rtf_recset_free(&rs);
}

/* `rtframe CMD CONFIG ARGS --no-trace --out DIR`, DIR named `name` in the temp
 * directory, for a command that must refuse before it creates anything: its exit
 * status (its output in out), and DIR must not exist afterwards. */
static int cli_refused(char *out, size_t cap, const char *cmd, const char *cfg,
		       const char *args, const char *name)
{
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/%s", rtf_test_tmpdir(), name);
	int rc = rtf_test_cli(out, cap, "%s %s %s --no-trace --out %s", cmd, cfg, args, dir);
	struct stat st;
	RTF_ASSERT(stat(dir, &st) < 0);
	return rc;
}

/* release_lead: each thread sleeps to l - lead and spins to l, so no job starts before
 * its arrival; summary.json says what the spin cost and how often it was late; a task
 * without it has release_lead null. auto adapts the lead, at most T / 4. */
RTF_TEST(release_lead_never_starts_a_job_before_its_arrival_and_reports_the_spin)
{
	static const char y[] = "name: lead\n"
				"duration: 300ms\n"
				"scheduler: fifo\n"
				"tasks:\n"
				"  - {name: fixed, kind: load, period: 5ms, priority: 80, wcet: 1ms,\n"
				"     release_lead: 500us, load: {exec: 50us}}\n"
				"  - {name: adapt, kind: load, period: 4ms, priority: 70, wcet: 1ms,\n"
				"     release_lead: auto, load: {exec: 50us}}\n"
				"  - {name: plain, kind: load, period: 10ms, priority: 60, wcet: 1ms,\n"
				"     load: {exec: 50us}}\n";
	struct outcome o = run_yaml("lead", y, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	struct rtf_recset rs = read_csv(o.dir);
	struct jm *sum = read_summary(o.dir);
	int fi = task_index(&rs, "fixed"), ai = task_index(&rs, "adapt");
	for (size_t i = 0; i < rs.n; i++)
		if ((int)rs.rec[i].task == fi || (int)rs.rec[i].task == ai)
			RTF_CMP_INT(rs.rec[i].start_ns, >=, rs.rec[i].arrival_ns);
	static const struct {
		const char *task;
		int is_auto;
		int64_t lead_max, period;
	} w[] = { { "fixed", 0, 500000, 5000000 }, { "adapt", 1, 1000000, 4000000 } };
	for (size_t k = 0; k < 2; k++) {
		struct jm *t = task_json(sum, w[k].task);
		struct jm *lj = jm_get(t, "release_lead");
		RTF_ASSERT(lj && lj->t == JM_OBJ);
		RTF_EQ_INT(boolean(lj, "auto"), w[k].is_auto);
		int64_t lead = (int64_t)num(lj, "lead_ns"), spin = (int64_t)num(lj, "spin_ns");
		size_t rows = rows_of(&rs, w[k].task), late = (size_t)num(lj, "late");
		RTF_EQ_INT(rows, (size_t)(300000000 / w[k].period));
		if (w[k].is_auto)
			RTF_CMP_INT(lead, <=, w[k].lead_max); /* T / 4 */
		else
			RTF_EQ_INT(lead, w[k].lead_max);
		RTF_CMP_INT(late, <=, rows);
		/* every job that slept either spun to l or woke after it */
		RTF_CMP_INT(spin, >=, 0);
		if (spin == 0)
			RTF_EQ_INT(late, rows);
	}
	struct jm *pl = jm_get(task_json(sum, "plain"), "release_lead");
	RTF_ASSERT(pl && pl->t == JM_NULL);
	summary_free(sum);
	rtf_recset_free(&rs);
}

/* under SCHED_DEADLINE the spin would run on the job's runtime: refused as bad input,
 * naming the file, the line and the key, before anything is created, by run and by
 * compare before its first variant; check warns */
RTF_TEST(cli_release_lead_under_edf_is_refused_naming_the_line)
{
	static const char y[] = "name: leadedf\n"
				"duration: 1s\n"
				"scheduler: edf\n"
				"tasks:\n"
				"  - name: a\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    wcet: 1ms\n"
				"    release_lead: 100us\n"
				"    load: {exec: 100us}\n";
	const char *cfg = rtf_test_write_tmp("leadedf.yaml", y);
	char out[16384];
	RTF_EQ_INT(cli_refused(out, sizeof(out), "run", cfg, "", "leadedf.out"), 2);
	RTF_HAS_STR(out, "leadedf.yaml:9: tasks.a.release_lead: cannot run under scheduler 'edf'");
	/* check says so too (the set itself is valid: exit 0, and the warning) */
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "check %s", cfg), 0);
	RTF_HAS_STR(out, "warning: run would refuse this set on this machine: ");
	RTF_HAS_STR(out, "tasks.a.release_lead: cannot run under scheduler 'edf'");
	/* and compare refuses the edf variant before any variant runs */
	RTF_EQ_INT(cli_refused(out, sizeof(out), "compare", cfg, "--schedulers rm,edf",
			       "leadedf.cmp"),
		   2);
	RTF_HAS_STR(out, "tasks.a.release_lead: cannot run under scheduler 'edf'");
}

/* ------------------------------------------------------------ faults */

RTF_TEST(sigint_mid_run_leaves_a_valid_partial_run_dir)
{
	static const char y[] = "name: intr\n"
				"duration: 5s\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: stopper\n"
				"    kind: selfint\n"
				"    period: 10ms\n"
				"  - name: other\n"
				"    kind: load\n"
				"    period: 20ms\n"
				"    load: {exec: 100us}\n";
	struct outcome o = run_yaml("intr", y, false);
	RTF_EQ_INT(o.rc, 0); /* an interrupted run is not a failed one */
	RTF_ASSERT(o.res.interrupted);
	struct rtf_recset rs = read_csv(o.dir);
	size_t n = rows_of(&rs, "stopper");
	RTF_CMP_INT(n, >=, 11); /* jobs 0..10 ran, job 10 sent the signal */
	RTF_CMP_INT(n, <, 500);
	RTF_CMP_INT(rows_of(&rs, "other"), <, 250);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_STR(str(sum, "status"), "interrupted");
	RTF_EQ_INT(num(sum, "jobs"), rs.n);
	/* the signal disposition is restored afterwards */
	struct sigaction sa;
	sigaction(SIGINT, NULL, &sa);
	RTF_ASSERT(sa.sa_handler == SIG_DFL);
	summary_free(sum);
	rtf_recset_free(&rs);
}

/* A stop signal during start-up ends it at the next unit of work: nothing more is
 * set up, nothing is released, and the run directory is consistent (summary.json
 * "interrupted", "released": false, the step it ended in; instances.csv without
 * rows). */
static void startup_interrupted(const char *kind, const char *step, int inits, int thread_inits)
{
	char y[1024];
	snprintf(y, sizeof(y),
		 "name: startint\n"
		 "duration: 5s\n"
		 "scheduler: rm\n"
		 "tasks:\n"
		 "  - {name: a, kind: %s, period: 10ms}\n"
		 "  - {name: b, kind: probe, period: 10ms}\n"
		 "  - {name: c, kind: probe, period: 10ms}\n", kind);
	struct outcome o = run_yaml("startint", y, false);
	if (o.rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "rc %d: %s", o.rc, o.diag.msg);
	RTF_ASSERT(o.res.interrupted);
	RTF_EQ_INT(o.res.jobs, 0);
	RTF_EQ_INT(n_init, inits);
	if (thread_inits >= 0)
		RTF_EQ_INT(n_thread_init, thread_inits);
	else
		RTF_CMP_INT(n_thread_init, <, 3 + 1);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_STR(str(sum, "status"), "interrupted");
	RTF_EQ_INT(boolean(sum, "released"), 0);
	RTF_EQ_STR(str(sum, "interrupted_in"), step);
	RTF_EQ_INT(num(sum, "jobs"), 0);
	RTF_EQ_INT(num(sum, "elapsed_ns"), 0);
	summary_free(sum);
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/instances.csv", o.dir);
	char *csv = rtf_test_slurp(p, NULL);
	RTF_ASSERT(csv != NULL);
	RTF_ASSERT(strncmp(csv, RTF_CSV_HEADER, strlen(RTF_CSV_HEADER)) == 0);
	RTF_ASSERT(strchr(csv, '\n') == csv + strlen(csv) - 1); /* the header alone */
	free(csv);
	RTF_ASSERT(!exists(o.dir, "instances.stream.csv"));
	struct sigaction sa;
	sigaction(SIGINT, NULL, &sa);
	RTF_ASSERT(sa.sa_handler == SIG_DFL);
}

RTF_TEST(sigint_during_the_kinds_init_ends_the_start_up_there)
{
	/* the first task's init takes the signal: no other init, no thread */
	startup_interrupted("initint", "kinds", 1, 0);
}

RTF_TEST(sigint_while_the_threads_are_set_up_releases_nothing)
{
	/* the first thread's thread_init takes it: the gate opens with "abort" */
	startup_interrupted("thrint", "threads", 3, -1);
}

RTF_TEST(a_set_above_the_task_limit_is_refused_naming_file_and_count)
{
	static const char y[] = "name: many\n"
				"duration: 1s\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - {name: a, kind: probe, period: 10ms}\n"
				"  - {name: b, kind: probe, period: 10ms}\n"
				"  - {name: c, kind: probe, period: 10ms}\n";
	struct rtf_taskset *set = load_yaml("many", y);
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s.out", tmp_path("many"));
	struct rtf_run_opts opts = { .out_dir = dir, .no_trace = true, .quiet = true,
				     .seed = 1, .max_tasks = 2 };
	struct rtf_run_result res;
	struct rtf_diag d = { .msg = "" };
	int rc = rtf_run_execute(set, &opts, &res, &d);
	RTF_CMP_INT(rc, <, 0);
	RTF_EQ_INT(rtf_diag_exit(&d), RTF_EXIT_USAGE);
	RTF_HAS_STR(d.msg, "many:4: tasks: 3 tasks, more than the limit of 2");
	RTF_EQ_INT(n_init, 0); /* refused before anything */
	RTF_ASSERT(!exists(dir, "."));
	rtf_taskset_free(set);
	/* the default limit */
	RTF_EQ_INT(RTF_RUN_MAX_TASKS, 1024);
	struct rtf_taskset big = { .n_tasks = RTF_RUN_MAX_TASKS + 1, .path = "x.yaml" };
	d.msg[0] = '\0';
	RTF_EQ_INT(rtf_run_check_tasks(&big, 0, &d), -E2BIG);
	RTF_HAS_STR(d.msg, "1025 tasks, more than the limit of 1024");
	big.n_tasks = RTF_RUN_MAX_TASKS;
	RTF_EQ_INT(rtf_run_check_tasks(&big, 0, &d), 0);
}

RTF_TEST(a_run_that_would_lock_more_than_the_machine_holds_is_refused)
{
	/* records of 1 ms jobs over a duration whose estimate is twice what may be
	 * locked here: refused before the run directory exists */
	const char *what = "";
	uint64_t lim = rtf_run_memory_limit(false, &what);
	RTF_ASSERT(lim != UINT64_MAX);
	uint64_t per_s = 2 * 1000 * sizeof(struct rtf_record);
	uint64_t secs = 2 * lim / per_s + 1;
	char y[512];
	snprintf(y, sizeof(y),
		 "name: huge\nduration: %" PRIu64 "s\nscheduler: rm\ntasks:\n"
		 "  - {name: a, kind: probe, period: 1ms}\n", secs);
	struct rtf_taskset *set = load_yaml("huge", y);
	struct rtf_run_memory m;
	rtf_run_memory_estimate(set, 0, false, &m);
	RTF_CMP_INT(m.total, >, lim);
	RTF_EQ_INT(m.records, 2 * (secs * 1000 + 2) * sizeof(struct rtf_record));
	RTF_EQ_INT(m.trace_per_cpu, 0); /* untraced */
	/* traced: LTTng's ring buffers, which a build without LTTng has none of (check
	 * prints them; the golden cases normalise this one build-dependent number) */
	struct rtf_run_memory mt;
	rtf_run_memory_estimate(set, 0, true, &mt);
	if (RTF_HAVE_LTTNG)
		RTF_CMP_INT(mt.trace_per_cpu, >=, 1 << 20);
	else
		RTF_EQ_INT(mt.trace_per_cpu, 0);
	RTF_EQ_INT(mt.total, mt.records + mt.stacks + mt.trace_per_cpu * mt.trace_cpus);
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s.out", tmp_path("huge"));
	struct rtf_run_opts opts = { .out_dir = dir, .no_trace = true, .quiet = true, .seed = 1 };
	struct rtf_run_result res;
	struct rtf_diag d = { .msg = "" };
	RTF_CMP_INT(rtf_run_execute(set, &opts, &res, &d), <, 0);
	RTF_EQ_INT(res.failed, 1);
	RTF_HAS_STR(d.msg, "huge:4: tasks: a run of this set locks about");
	RTF_HAS_STR(d.msg, what);
	RTF_EQ_INT(n_init, 0);
	RTF_ASSERT(!exists(dir, "."));
	rtf_taskset_free(set);
}

RTF_TEST(runaway_job_is_caught_by_the_watchdog)
{
	static const char y[] = "name: runaway\n"
				"duration: 300ms\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: stuck\n"
				"    kind: hang\n"
				"    period: 50ms\n"
				"  - name: fine\n"
				"    kind: load\n"
				"    period: 20ms\n"
				"    load: {exec: 100us}\n";
	struct outcome o = run_yaml("runaway", y, false);
	RTF_ASSERT(o.rc < 0);
	RTF_ASSERT(o.res.failed);
	RTF_EQ_INT(rtf_diag_exit(&o.diag), RTF_EXIT_FAIL);
	RTF_HAS_STR(o.diag.msg, "task 'stuck' job 2 did not finish");
	RTF_HAS_STR(o.diag.msg, "SCHED_IDLE");
	/* everything recorded is written, and says failed */
	struct rtf_recset rs = read_csv(o.dir);
	RTF_EQ_INT(rows_of(&rs, "stuck"), 2);
	RTF_EQ_INT(rows_of(&rs, "fine"), 15);
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_STR(str(sum, "status"), "failed");
	RTF_HAS_STR(str(sum, "error"), "did not finish");
	RTF_EQ_INT(boolean(task_json(sum, "stuck"), "runaway"), 1);
	/* the runaway job is a job that missed: 2 recorded + 1, never "2 jobs" */
	RTF_EQ_INT(num(task_json(sum, "stuck"), "jobs"), 3);
	RTF_CMP_INT(num(task_json(sum, "stuck"), "misses"), >=, 1);
	RTF_EQ_INT(boolean(task_json(sum, "stuck"), "hrts"), 0);
	summary_free(sum);
	rtf_recset_free(&rs);
}

RTF_TEST(a_jobs_error_fails_the_run_with_its_name)
{
	static const char y[] = "name: fails\n"
				"duration: 2s\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: bad\n"
				"    kind: failing\n"
				"    period: 10ms\n";
	struct outcome o = run_yaml("fails", y, false);
	RTF_ASSERT(o.rc < 0);
	RTF_ASSERT(o.res.failed);
	RTF_EQ_INT(rtf_diag_exit(&o.diag), RTF_EXIT_FAIL);
	RTF_HAS_STR(o.diag.msg, "task 'bad' job 3 failed");
	struct rtf_recset rs = read_csv(o.dir);
	RTF_EQ_INT(rows_of(&rs, "bad"), 4); /* jobs 0..3: the failing one is recorded */
	struct jm *sum = read_summary(o.dir);
	RTF_EQ_STR(str(sum, "status"), "failed");
	summary_free(sum);
	rtf_recset_free(&rs);
}

RTF_TEST(simulation_only_and_unknown_schedulers_are_bad_input)
{
	static const char y[] = "name: x\n"
				"duration: 100ms\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: p\n"
				"    kind: probe\n"
				"    period: 10ms\n";
	struct rtf_taskset *set = load_yaml("sched", y);
	free(set->scheduler);
	set->scheduler = strdup("no-such-policy");
	struct rtf_run_opts opts = { .out_dir = tmp_path("sched.out"), .no_trace = true,
				     .quiet = true };
	struct rtf_run_result res;
	struct rtf_diag d = { .msg = "" };
	RTF_ASSERT(rtf_run_execute(set, &opts, &res, &d) < 0);
	rtf_taskset_free(set);
	RTF_ASSERT(!res.failed); /* bad input: exit 2 */
	RTF_EQ_INT(rtf_diag_exit(&d), RTF_EXIT_USAGE);
	RTF_HAS_STR(d.msg, "no-such-policy");
	struct stat st;
	RTF_ASSERT(stat(opts.out_dir, &st) < 0);
}

/* ------------------------------------------------------------ pedf: root domains */

#define CPUSET_ROOT "/sys/fs/cgroup/cpuset"

/* The cpusets named rtframe-* under the cgroup v1 cpuset root. */
static int rtframe_cpusets(void)
{
	DIR *d = opendir(CPUSET_ROOT);
	RTF_ASSERT(d != NULL);
	int n = 0;
	for (struct dirent *e; (e = readdir(d));)
		n += strncmp(e->d_name, "rtframe-", 8) == 0;
	closedir(d);
	return n;
}

static int root_load_balance(void)
{
	FILE *f = fopen(CPUSET_ROOT "/cpuset.sched_load_balance", "r");
	RTF_ASSERT(f != NULL);
	int v = -1;
	RTF_EQ_INT(fscanf(f, "%d", &v), 1);
	fclose(f);
	return v;
}

/* a (0.6) and b (0.6) do not fit on one CPU (0.95, 0.9 with the fair server) nor
 * together under either limit, c (0.2) fits next to one of them: first-fit by
 * decreasing utilization gives a, c -> CPU 0 and b -> CPU 1 */
static const char pedf_yaml[] = "name: pedfset\n"
				"duration: 500ms\n"
				"scheduler: pedf\n"
				"cpus: [0, 1]\n"
				"tasks:\n"
				"  - {name: a, kind: load, period: 10ms, wcet: 6ms, load: {exec: 1ms}}\n"
				"  - {name: b, kind: load, period: 10ms, wcet: 6ms, load: {exec: 1ms}}\n"
				"  - {name: c, kind: load, period: 20ms, wcet: 4ms, load: {exec: 1ms}}\n";

RTF_TEST(pedf_runs_in_two_root_domains_with_the_kernels_affinities)
{
	int lb = root_load_balance();
	RTF_EQ_INT(rtframe_cpusets(), 0);
	struct outcome o = run_yaml("pedf", pedf_yaml, false);
	if (o.rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "run failed: %s", o.diag.msg);
	struct jm *sum = read_summary(o.dir);
	struct jm *doms = jm_get(sum, "domains");
	RTF_ASSERT(doms && doms->t == JM_ARR);
	RTF_EQ_INT(doms->n, 2);
	const char *want_tasks[2] = { "a,c,", "b," };
	for (size_t i = 0; i < 2; i++) {
		struct jm *dm = &doms->items[i];
		RTF_EQ_INT(num(dm, "cpu"), (double)i);
		char c[8];
		snprintf(c, sizeof(c), "%zu", i);
		RTF_EQ_STR(str(dm, "cpus"), c); /* read back from cpuset.cpus */
		RTF_EQ_STR(str(dm, "effective_cpus"), c);
		struct jm *ts = jm_get(dm, "tasks");
		RTF_ASSERT(ts && ts->t == JM_ARR);
		char names[64] = "";
		for (size_t k = 0; k < ts->n; k++) {
			const char *tn = str(&ts->items[k], "task");
			strncat(names, tn, sizeof(names) - strlen(names) - 2);
			strcat(names, ",");
			/* the thread's own sched_getaffinity: exactly its domain's CPU */
			struct jm *af = jm_get(&ts->items[k], "affinity");
			RTF_ASSERT(af && af->t == JM_ARR);
			RTF_EQ_INT(af->n, 1);
			RTF_EQ_INT(af->items[0].num, (double)i);
			struct jm *kern = jm_get(task_json(sum, tn), "kernel");
			RTF_ASSERT(kern && kern->t == JM_OBJ);
			RTF_EQ_STR(str(kern, "policy"), "SCHED_DEADLINE");
			struct jm *kc = jm_get(kern, "cpus");
			RTF_ASSERT(kc && kc->t == JM_ARR && kc->n == 1);
			RTF_EQ_INT(kc->items[0].num, (double)i);
		}
		RTF_EQ_STR(names, want_tasks[i]);
	}
	/* the set asks 1.4 in all: more than one CPU admits, and the run was admitted */
	struct rtf_recset rs = read_csv(o.dir);
	RTF_CMP_INT(rows_of(&rs, "a"), >=, 49);
	RTF_CMP_INT(rows_of(&rs, "b"), >=, 49);
	RTF_CMP_INT(rows_of(&rs, "c"), >=, 24);
	rtf_recset_free(&rs);
	summary_free(sum);
	RTF_EQ_INT(rtframe_cpusets(), 0);
	RTF_EQ_INT(root_load_balance(), lb);
}

/* two tasks pinned to CPU 0 asking 0.96 there: within EDF's bound, above what the
 * kernel admits on one CPU (0.95, or 0.9 with the fair server) */
RTF_TEST(pedf_per_cpu_admission_refuses_an_overfull_cpu_before_anything_runs)
{
	static const char y[] = "name: pedffull\n"
				"duration: 500ms\n"
				"scheduler: pedf\n"
				"cpus: [0, 1]\n"
				"tasks:\n"
				"  - {name: a, kind: load, period: 10ms, wcet: 5ms, cpu: 0, load: {exec: 1ms}}\n"
				"  - {name: b, kind: load, period: 10ms, wcet: 4600us, cpu: 0, load: {exec: 1ms}}\n";
	struct outcome o = run_yaml("pedffull", y, false);
	RTF_ASSERT(o.rc < 0);
	RTF_ASSERT(o.res.failed);
	RTF_HAS_STR(o.diag.msg, "CPU 0");
	RTF_HAS_STR(o.diag.msg, "0.960"); /* fits EDF's bound 1, not the kernel's per-CPU share */
	RTF_EQ_INT(rtframe_cpusets(), 0);
	struct stat st;
	RTF_ASSERT(stat(o.dir, &st) < 0);
}

/* ------------------------------------------------------------ the command line */

static const char *const shipped[] = { "configs/mixed-rm.yaml", "configs/mixed-edf.yaml",
				       "configs/overload.yaml", "configs/priorities.yaml" };

RTF_TEST(cli_shipped_configs_check_and_run)
{
	char out[16384];
	for (size_t i = 0; i < sizeof(shipped) / sizeof(shipped[0]); i++) {
		int rc = rtf_test_cli(out, sizeof(out), "check %s", shipped[i]);
		if (rc != 0)
			rtf_test_fail(__FILE__, __LINE__, "check %s: exit %d: %s", shipped[i], rc,
				      out);
		char dir[PATH_MAX];
		snprintf(dir, sizeof(dir), "%s/shipped-%zu", rtf_test_tmpdir(), i);
		rc = rtf_test_cli(out, sizeof(out), "run %s --duration 500ms --no-trace --out %s",
				  shipped[i], dir);
		if (rc != 0)
			rtf_test_fail(__FILE__, __LINE__, "run %s: exit %d: %s", shipped[i], rc, out);
		RTF_HAS_STR(out, "HRTS");
		struct jm *sum = read_summary(dir);
		RTF_EQ_STR(str(sum, "status"), "complete");
		struct rtf_recset rs = read_csv(dir);
		RTF_EQ_INT(num(sum, "jobs"), rs.n);
		summary_free(sum);
		rtf_recset_free(&rs);
	}
}

RTF_TEST(cli_overload_misses_under_rm_and_edf_and_ends)
{
	char out[16384];
	const char *sched[] = { "rm", "edf" };
	for (int i = 0; i < 2; i++) {
		char dir[PATH_MAX];
		snprintf(dir, sizeof(dir), "%s/overload-%s", rtf_test_tmpdir(), sched[i]);
		int rc = rtf_test_cli(out, sizeof(out),
				      "run configs/overload.yaml --scheduler %s --duration 1s --no-trace "
				      "--quiet --out %s",
				      sched[i], dir);
		if (rc != 0)
			rtf_test_fail(__FILE__, __LINE__, "%s: exit %d: %s", sched[i], rc, out);
		struct rtf_recset rs = read_csv(dir);
		size_t miss = 0;
		for (size_t j = 0; j < rs.n; j++)
			miss += (size_t)rtf_record_missed(&rs.rec[j]);
		if (miss == 0)
			rtf_test_fail(__FILE__, __LINE__, "%s: no late row among %zu", sched[i], rs.n);
		struct jm *sum = read_summary(dir);
		RTF_EQ_STR(str(sum, "status"), "complete");
		RTF_EQ_INT(boolean(sum, "overloaded"), 1);
		/* every release is accounted for: rows + skipped = duration / period */
		struct jm *tasks = jm_get(sum, "tasks");
		for (size_t t = 0; t < tasks->n; t++) {
			struct jm *tj = &tasks->items[t];
			int64_t T = (int64_t)num(tj, "period_ns"), off = (int64_t)num(tj, "offset_ns");
			int64_t releases = (RTF_NS_PER_S - off + T - 1) / T;
			RTF_EQ_INT(num(tj, "jobs") + num(tj, "skipped"), releases);
			RTF_EQ_INT(num(tj, "misses"), num(tj, "late") + num(tj, "skipped"));
		}
		summary_free(sum);
		rtf_recset_free(&rs);
	}
}

RTF_TEST(cli_existing_out_dir_is_refused_without_force)
{
	char out[16384], dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/again", rtf_test_tmpdir());
	const char *cfg = "configs/priorities.yaml";
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run %s --duration 100ms --no-trace --quiet --out %s",
				cfg, dir),
		   0);
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run %s --duration 100ms --no-trace --quiet --out %s",
				cfg, dir),
		   2);
	RTF_HAS_STR(out, "exists");
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out),
				"run %s --duration 100ms --no-trace --quiet --force --out %s", cfg, dir),
		   0);
	RTF_ASSERT(exists(dir, "summary.json"));
}

/* summary.json says where the run ran (rtframe report's header): kernel and machine
 * as uname reports them */
RTF_TEST(cli_summary_names_kernel_and_machine)
{
	char dir[PATH_MAX], out[4096];
	snprintf(dir, sizeof(dir), "%s/env", rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run configs/paper.yaml --duration 100ms --no-trace --quiet "
				    "--out %s", dir),
		   0);
	struct jm *sum = read_summary(dir), *env = jm_get(sum, "environment");
	RTF_ASSERT(env != NULL);
	struct jm *kernel = jm_get(env, "kernel"), *machine = jm_get(env, "machine");
	struct utsname u;
	RTF_ASSERT(uname(&u) == 0 && kernel && kernel->str && machine && machine->str);
	RTF_HAS_STR(kernel->str, u.release);
	RTF_EQ_STR(machine->str, u.machine);
	/* the preemption model, one of the names, and where it was read whenever known */
	struct jm *pm = jm_get(env, "preempt_mode"), *pf = jm_get(env, "preempt_mode_from");
	RTF_ASSERT(pm && pm->str && pf && pf->str);
	static const char *const modes[] = { "none", "voluntary", "full", "lazy", "rt" };
	bool known = false;
	for (size_t i = 0; i < sizeof(modes) / sizeof(modes[0]); i++)
		known |= strcmp(pm->str, modes[i]) == 0;
	if (known)
		RTF_ASSERT(strcmp(pf->str, "unknown") != 0);
	else
		RTF_EQ_STR(pm->str, "unknown");
	summary_free(sum);
}

/* the preemption model's three sources, each from its own text form */
RTF_TEST(env_preempt_mode_is_read_from_debugfs_the_command_line_or_the_config)
{
	char m[16];
	/* debugfs sched/preempt: the current model in parentheses */
	RTF_ASSERT(rtf_env_preempt_from_debugfs("none voluntary (full) lazy", m, sizeof(m)));
	RTF_EQ_STR(m, "full");
	RTF_ASSERT(rtf_env_preempt_from_debugfs("(none) voluntary full", m, sizeof(m)));
	RTF_EQ_STR(m, "none");
	RTF_ASSERT(!rtf_env_preempt_from_debugfs("none voluntary full", m, sizeof(m)));
	RTF_ASSERT(!rtf_env_preempt_from_debugfs("none (bogus) full", m, sizeof(m)));
	RTF_ASSERT(!rtf_env_preempt_from_debugfs("none () full", m, sizeof(m)));
	/* the command line: a whole preempt=MODE token, the last one, before "--" */
	RTF_ASSERT(rtf_env_preempt_from_cmdline("BOOT_IMAGE=/vmlinuz ro preempt=full quiet\n", m,
						sizeof(m)));
	RTF_EQ_STR(m, "full");
	RTF_ASSERT(rtf_env_preempt_from_cmdline("preempt=none quiet preempt=voluntary", m,
						sizeof(m)));
	RTF_EQ_STR(m, "voluntary");
	RTF_ASSERT(!rtf_env_preempt_from_cmdline("quiet -- preempt=full", m, sizeof(m)));
	RTF_ASSERT(!rtf_env_preempt_from_cmdline("quiet preempt=fullx", m, sizeof(m)));
	RTF_ASSERT(!rtf_env_preempt_from_cmdline("quiet xpreempt=full", m, sizeof(m)));
	RTF_ASSERT(!rtf_env_preempt_from_cmdline("console=ttyS0 quiet", m, sizeof(m)));
	/* a config line: only the model options, exactly */
	static const char *const yes[][2] = {
		{ "CONFIG_PREEMPT_NONE=y\n", "none" },   { "CONFIG_PREEMPT_VOLUNTARY=y", "voluntary" },
		{ "CONFIG_PREEMPT=y\n", "full" },	   { "CONFIG_PREEMPT_LAZY=y", "lazy" },
		{ "CONFIG_PREEMPT_RT=y\r\n", "rt" },
	};
	for (size_t i = 0; i < sizeof(yes) / sizeof(yes[0]); i++) {
		RTF_ASSERT(rtf_env_preempt_from_config(yes[i][0], m, sizeof(m)));
		RTF_EQ_STR(m, yes[i][1]);
	}
	static const char *const no[] = { "CONFIG_PREEMPT_DYNAMIC=y", "CONFIG_PREEMPTION=y",
					  "CONFIG_PREEMPT_COUNT=y", "# CONFIG_PREEMPT is not set",
					  "CONFIG_PREEMPT_NONE=n", "CONFIG_PREEMPT_NONE_BUILD=y" };
	for (size_t i = 0; i < sizeof(no) / sizeof(no[0]); i++)
		RTF_ASSERT(!rtf_env_preempt_from_config(no[i], m, sizeof(m)));
}

/* The CPUs a thread may run on, from /proc/PID/task/TID/status; false if gone. */
static bool thread_cpus(pid_t pid, const char *tid, cpu_set_t *set, char *comm, size_t len)
{
	char p[512], line[256];
	snprintf(p, sizeof(p), "/proc/%d/task/%s/comm", (int)pid, tid);
	FILE *f = fopen(p, "r");
	if (!f || !fgets(comm, (int)len, f)) {
		if (f)
			fclose(f);
		return false;
	}
	fclose(f);
	comm[strcspn(comm, "\n")] = '\0';
	snprintf(p, sizeof(p), "/proc/%d/task/%s/status", (int)pid, tid);
	if (!(f = fopen(p, "r")))
		return false;
	bool ok = false;
	CPU_ZERO(set);
	while (!ok && fgets(line, sizeof(line), f)) {
		if (strncmp(line, "Cpus_allowed_list:", 18) != 0)
			continue;
		ok = true;
		for (char *c = line + 18; *c && *c != '\n';) {
			while (*c == ' ' || *c == '\t' || *c == ',')
				c++;
			char *e;
			long a = strtol(c, &e, 10), b = a;
			if (e == c)
				break;
			if (*e == '-')
				b = strtol(e + 1, &e, 10);
			for (long k = a; k <= b && k < CPU_SETSIZE; k++)
				CPU_SET((int)k, set);
			c = e;
		}
	}
	fclose(f);
	return ok;
}

/* With every task pinned and a CPU left over, rtframe's own threads (the main
 * thread, the record stream's writer) run on the others, as cyclictest's
 * --mainaffinity; the task thread keeps its CPU; summary.json names them. An
 * unpinned task leaves every thread alone (null). */
RTF_TEST(cli_own_threads_keep_off_the_pinned_tasks_cpus)
{
	cpu_set_t own;
	RTF_ASSERT(sched_getaffinity(0, sizeof(own), &own) == 0);
	if (geteuid() != 0 || CPU_COUNT(&own) < 2) {
		printf("skipped: needs root (SCHED_FIFO) and two CPUs\n");
		return;
	}
	int last = -1;
	for (int c = 0; c < CPU_SETSIZE; c++)
		if (CPU_ISSET(c, &own))
			last = c;
	char y[512], dir[PATH_MAX];
	snprintf(y, sizeof(y),
		 "name: hk\nduration: 2s\nscheduler: fifo\ntasks:\n"
		 "  - {name: tick, kind: load, period: 10ms, wcet: 1ms, priority: 50, cpu: %d,\n"
		 "     load: {exec: 100us}}\n", last);
	const char *cfg = rtf_test_write_tmp("hk.yaml", y);
	snprintf(dir, sizeof(dir), "%s/hk", rtf_test_tmpdir());
	pid_t pid = fork();
	RTF_ASSERT(pid >= 0);
	if (pid == 0) {
		int devnull = open("/dev/null", O_WRONLY);
		dup2(devnull, 1);
		dup2(devnull, 2);
		execl(rtf_test_rtframe(), "rtframe", "run", cfg, "--no-trace", "--kernel-trace",
		      "off", "--quiet", "--out", dir, (char *)NULL);
		_exit(127);
	}
	/* mid-run (the writer exists from the start, the release comes after the
	 * threads' set-up): look at every thread of the process */
	for (int i = 0; i < 200 && !exists(dir, "config.yaml"); i++)
		usleep(50 * 1000);
	usleep(1000 * 1000);
	char tp[64];
	snprintf(tp, sizeof(tp), "/proc/%d/task", (int)pid);
	DIR *d = opendir(tp);
	RTF_ASSERT(d != NULL);
	bool seen_main = false, seen_stream = false, seen_task = false;
	struct dirent *e;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.')
			continue;
		cpu_set_t cs;
		char comm[32];
		if (!thread_cpus(pid, e->d_name, &cs, comm, sizeof(comm)))
			continue;
		if (strcmp(comm, "tick") == 0) {
			seen_task = true;
			RTF_EQ_INT(CPU_COUNT(&cs), 1);
			RTF_ASSERT(CPU_ISSET(last, &cs));
		} else if (atoi(e->d_name) == pid || strcmp(comm, "rtf-stream") == 0) {
			seen_main |= atoi(e->d_name) == pid;
			seen_stream |= strcmp(comm, "rtf-stream") == 0;
			if (CPU_ISSET(last, &cs))
				rtf_test_fail(__FILE__, __LINE__,
					      "thread %s (%s) may run on the task's CPU %d", e->d_name,
					      comm, last);
		}
	}
	closedir(d);
	int st;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	RTF_ASSERT(WIFEXITED(st) && WEXITSTATUS(st) == 0);
	RTF_ASSERT(seen_main && seen_stream && seen_task);
	struct jm *sum = read_summary(dir), *hk = jm_get(sum, "housekeeping_cpus");
	RTF_ASSERT(hk && hk->t == JM_ARR);
	RTF_EQ_INT(hk->n, CPU_COUNT(&own) - 1);
	for (size_t i = 0; i < hk->n; i++) {
		int c = (int)hk->items[i].num;
		RTF_ASSERT(c != last && CPU_ISSET(c, &own));
	}
	summary_free(sum);
	/* a task that may run anywhere: nothing moves */
	char out[4096];
	cfg = rtf_test_write_tmp("hk-global.yaml",
				 "name: hk\nduration: 100ms\nscheduler: fifo\ntasks:\n"
				 "  - {name: tick, kind: load, period: 10ms, wcet: 1ms, priority: 50,\n"
				 "     load: {exec: 100us}}\n");
	snprintf(dir, sizeof(dir), "%s/hk-global", rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run %s --no-trace --quiet --out %s", cfg, dir),
		   0);
	sum = read_summary(dir);
	hk = jm_get(sum, "housekeeping_cpus");
	RTF_ASSERT(hk && hk->t == JM_NULL);
	summary_free(sum);
}

/* Run mixed-rm for 20 s into tmp/NAME, send sig once it has started, and check the
 * run ended like a ^C: exit 1, summary.json "interrupted", instances.csv complete. */
static void signal_mid_run(int sig, const char *name)
{
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/%s", rtf_test_tmpdir(), name);
	char cfg[PATH_MAX];
	snprintf(cfg, sizeof(cfg), "%s/configs/mixed-rm.yaml", rtf_test_srcdir());
	pid_t pid = fork();
	RTF_ASSERT(pid >= 0);
	if (pid == 0) {
		int devnull = open("/dev/null", O_WRONLY);
		dup2(devnull, 1);
		dup2(devnull, 2);
		/* a test started from a background job inherits SIGINT/SIGQUIT ignored, and
		 * rtframe rightly keeps an ignored signal ignored: give it the defaults */
		signal(sig, SIG_DFL);
		/* under qemu-user (tests/cross/run.sh) a task thread can stall for hundreds
		 * of ms after the stop (seen once: plant, at 210 ms, abandoned by the
		 * watchdog and the run "failed"); the watchdog's grace is the longest
		 * period when that exceeds 200 ms, so there the logger's period is 1 s */
		char *argv[12] = { "rtframe", "run", cfg, "--duration", "20s", "--no-trace" };
		int n = 6;
		if (getenv("RTF_TEST_EMULATED")) {
			argv[n++] = "--set";
			argv[n++] = "tasks.logger.period=1s";
		}
		argv[n++] = "--out";
		argv[n++] = dir;
		argv[n] = NULL;
		execv(rtf_test_rtframe(), argv);
		_exit(127);
	}
	/* wait until the run directory holds config.yaml (written before the start),
	 * then a little, then interrupt */
	for (int i = 0; i < 200 && !exists(dir, "config.yaml"); i++)
		usleep(50 * 1000);
	usleep(500 * 1000);
	kill(pid, sig);
	int st;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	if (!WIFEXITED(st))
		rtf_test_fail(__FILE__, __LINE__, "%s killed the run (signal %d)", name,
			      WIFSIGNALED(st) ? WTERMSIG(st) : 0);
	RTF_EQ_INT(WEXITSTATUS(st), 1);
	struct jm *sum = read_summary(dir);
	RTF_EQ_STR(str(sum, "status"), "interrupted");
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	char *csv = rtf_test_slurp(p, NULL);
	RTF_ASSERT(csv != NULL);
	/* the header, with the schedstat columns runs append (rtf_record.h) */
	RTF_ASSERT(strncmp(csv, RTF_CSV_HEADER "," RTF_CSV_SCHED_COLS "\n",
			   strlen(RTF_CSV_HEADER "," RTF_CSV_SCHED_COLS) + 1) == 0);
	size_t lines = 0;
	for (char *c = csv; *c; c++)
		lines += *c == '\n';
	RTF_EQ_INT(num(sum, "jobs"), lines - 1);
	RTF_CMP_INT(num(sum, "elapsed_ns"), <, num(sum, "duration_ns"));
	free(csv);
	summary_free(sum);
}

RTF_TEST(cli_sigint_leaves_partial_run_marked_interrupted)
{
	signal_mid_run(SIGINT, "sigint");
}

RTF_TEST(cli_sighup_and_sigquit_end_a_run_like_sigint)
{
	/* a closed terminal or an ssh drop must not lose the run */
	signal_mid_run(SIGHUP, "sighup");
	signal_mid_run(SIGQUIT, "sigquit");
}

/* Lines of a file (0 when it does not exist). */
static size_t count_lines(const char *path)
{
	char *t = rtf_test_slurp(path, NULL);
	size_t n = 0;
	for (char *c = t; c && *c; c++)
		n += *c == '\n';
	free(t);
	return n;
}

/* Start `rtframe run CONFIG --duration 30s ARGS --out dir` in the background. */
static pid_t run_background(const char *cfg, const char *dir, const char *extra)
{
	pid_t pid = fork();
	RTF_ASSERT(pid >= 0);
	if (pid == 0) {
		int devnull = open("/dev/null", O_WRONLY);
		dup2(devnull, 1);
		dup2(devnull, 2);
		char path[PATH_MAX];
		if (cfg[0] == '/')
			snprintf(path, sizeof(path), "%s", cfg);
		else
			snprintf(path, sizeof(path), "%s/%s", rtf_test_srcdir(), cfg);
		execl(rtf_test_rtframe(), "rtframe", "run", path, "--duration", "30s", "--out", dir,
		      extra, (char *)NULL);
		_exit(127);
	}
	return pid;
}

/* SIGKILL a run once its stream holds at least `rows` records, then rtframe recover:
 * every record streamed before the kill is in instances.csv, the summary says
 * killed/recovered, and a second recover (complete) is refused. Returns the rows
 * the stream held just before the kill. */
static size_t kill_and_recover_ex(const char *dir, pid_t pid, size_t rows,
				  const char *expect_from, bool traced, bool drop_stream);
static size_t kill_and_recover(const char *dir, pid_t pid, size_t rows, const char *expect_from,
			       bool traced)
{
	return kill_and_recover_ex(dir, pid, rows, expect_from, traced, false);
}

/* The lttng-sessiond a run into run directory dir started (its command line names
 * the pidfile dir/trace/.lttng-sessiond.pid), 0 when none runs. */
static int sessiond_of(const char *dir)
{
	char want[PATH_MAX + 64], real[PATH_MAX];
	snprintf(want, sizeof(want), "%s/trace", dir);
	if (!realpath(want, real))
		return 0;
	snprintf(want, sizeof(want), "--pidfile=%s/.lttng-sessiond.pid", real);
	pid_t d[16];
	int n = rtf_test_sessiond_pids(d, 16);
	for (int k = 0; k < n; k++) {
		char p[64], cmd[8192];
		snprintf(p, sizeof(p), "/proc/%d/cmdline", (int)d[k]);
		FILE *f = fopen(p, "r");
		if (!f)
			continue;
		size_t len = fread(cmd, 1, sizeof(cmd) - 1, f);
		fclose(f);
		cmd[len] = '\0';
		for (size_t i = 0; i < len; i += strlen(cmd + i) + 1)
			if (strcmp(cmd + i, want) == 0)
				return d[k];
	}
	return 0;
}

/* The same; drop_stream: the stream is removed after the kill, so that recover
 * rebuilds everything from the trace (the records it holds may be fewer). */
static size_t kill_and_recover_ex(const char *dir, pid_t pid, size_t rows,
				  const char *expect_from, bool traced, bool drop_stream)
{
	char stream[PATH_MAX + 32];
	snprintf(stream, sizeof(stream), "%s/instances.stream.csv", dir);
	/* the stream grows while the run runs: wait for rows (structural, no deadline
	 * but the test's own timeout) */
	while (count_lines(stream) < rows + 1) {
		int st0;
		if (waitpid(pid, &st0, WNOHANG) == pid)
			rtf_test_fail(__FILE__, __LINE__, "the run ended (status %d) before its stream "
				      "held %zu rows", st0, rows);
		usleep(20 * 1000);
	}
	size_t before = count_lines(stream) - 1; /* minus the header */
	RTF_EQ_INT(kill(pid, SIGKILL), 0);
	int st;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	RTF_ASSERT(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL);
	RTF_ASSERT(!exists(dir, "summary.json")); /* the kill left no results */
	if (drop_stream) {
		RTF_EQ_INT(unlinkat(AT_FDCWD, stream, 0), 0);
		before = 0;
	}
	char out[8192], session[64];
	snprintf(session, sizeof(session), "rtframe-%d-", (int)pid);
	int daemon = 0; /* the lttng-sessiond the killed run started, if it started one */
	if (traced) { /* the dead run's session is left in the daemon, still active */
		RTF_EQ_INT(rtf_test_run("lttng list", out, sizeof(out)), 0);
		RTF_HAS_STR(out, session);
		daemon = sessiond_of(dir);
	}
	int rc = rtf_test_cli(out, sizeof(out), "recover %s", dir);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "recover exited %d: %s", rc, out);
	RTF_HAS_STR(out, "recovered: ");
	if (traced) {
		RTF_HAS_STR(out, "destroyed 1 stale LTTng session");
		char lst[8192];
		rtf_test_run("lttng list", lst, sizeof(lst));
		if (strstr(lst, session))
			rtf_test_fail(__FILE__, __LINE__, "session %s still listed: %s", session, lst);
		/* and the daemon it started is stopped, as the run would have at its end
		 * (no other session runs on it here: the real-time suites run alone) */
		if (daemon > 0 && sessiond_of(dir) == daemon)
			rtf_test_fail(__FILE__, __LINE__, "the lttng-sessiond the killed run "
				      "started (pid %d) is still running", daemon);
	}
	struct rtf_recset rs = read_csv(dir);
	RTF_CMP_INT(rs.n, >=, before);
	/* per task, jobs 0..n-1 with no hole (the set is far from overload) */
	for (unsigned t = 0; t < rs.n_tasks; t++) {
		int64_t next = 0;
		for (size_t i = 0; i < rs.n; i++)
			if (rs.rec[i].task == t)
				RTF_EQ_INT(rs.rec[i].job, next++);
	}
	struct jm *sum = read_summary(dir);
	RTF_EQ_STR(str(sum, "status"), "killed");
	RTF_EQ_INT(boolean(sum, "recovered"), 1);
	RTF_HAS_STR(str(sum, "recovered_reason"), "killed");
	if (expect_from)
		RTF_EQ_STR(str(sum, "recovered_from"), expect_from);
	RTF_EQ_INT(num(sum, "jobs"), rs.n);
	/* what the live file kept from the release, as a run's own summary has it */
	num(sum, "seed");
	num(sum, "t0_monotonic_ns");
	RTF_EQ_INT(boolean(sum, "released"), 1);
	struct jm *env = jm_get(sum, "environment"), *kt = jm_get(sum, "kernel_trace");
	RTF_ASSERT(env && env->t == JM_OBJ && kt && kt->t == JM_OBJ);
	RTF_EQ_STR(str(env, "rtframe"), RTF_VERSION);
	RTF_EQ_INT(boolean(kt, "recorded"), 0);
	struct jm *t0 = task_json(sum, rs.tasks[0]), *as = jm_get(t0, "assigned");
	RTF_ASSERT(as && as->t == JM_OBJ);
	str(as, "policy");
	RTF_ASSERT(jm_get(t0, "kernel") && jm_get(t0, "runaway"));
	summary_free(sum);
	RTF_ASSERT(!exists(dir, "instances.stream.csv"));
	RTF_ASSERT(!exists(dir, ".rtframe-live"));
	/* complete now: a second recover is refused with one line, exit 2 */
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "recover %s", dir), 2);
	RTF_HAS_STR(out, "the run is complete");
	rtf_recset_free(&rs);
	return before;
}

RTF_TEST(cli_sigkill_mid_run_then_recover_keeps_every_streamed_job)
{
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/killed", rtf_test_tmpdir());
	pid_t pid = run_background("configs/mixed-rm.yaml", dir, "--no-trace");
	size_t before = kill_and_recover(dir, pid, 60, "stream", false);
	RTF_CMP_INT(before, >=, 60);
}

/* Whether this build and this machine can record a traced run; says why not
 * (a skip line) when they cannot. */
static bool traced_runs_work(void)
{
	if (!rtf_trace_available()) {
		printf("skip: built without LTTng\n");
		return false;
	}
	if (getenv("RTF_TEST_EMULATED")) { /* tests/cross/run.sh */
		printf("skip: under qemu-user, LTTng-UST's events and session calls do not reach "
		       "this machine's session daemon\n");
		return false;
	}
	return true;
}

RTF_TEST(cli_sigkill_of_a_traced_run_then_recover_destroys_its_stale_session)
{
	if (!traced_runs_work())
		return;
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/killed-traced", rtf_test_tmpdir());
	pid_t pid = run_background("configs/mixed-rm.yaml", dir, "--quiet");
	/* stream or trace, whichever holds more (the trace: what its buffers had) */
	RTF_CMP_INT(kill_and_recover(dir, pid, 60, NULL, true), >=, 60);
}

/* A recovered run of a set with chains keeps its measured chains, as a normal end
 * writes them: instances.csv has the origin_ns column (one stamp per chain on every
 * row, -1 or the start of an earlier job), the plant's jobs carry stamps, chains.csv
 * equals the chains computed from the recovered instances.csv (from the stamps,
 * tcc/rtf_chains.h), and summary.json has "chains" with the same instance counts. */
static void check_recovered_chains(const char *dir)
{
	struct rtf_recset rs = read_csv(dir);
	RTF_EQ_INT(rs.n_origin, 2); /* configs/closed-loop.yaml: loop and sense */
	RTF_ASSERT(rs.sched_cols);  /* wait_ns, preemptions: as a run writes them */
	int plant = task_index(&rs, "plant");
	RTF_CMP_INT(plant, >=, 0);
	size_t stamped[2] = { 0, 0 };
	for (size_t i = 0; i < rs.n; i++)
		for (int c = 0; c < 2; c++) {
			int64_t o = rs.rec[i].origin_ns[c];
			RTF_CMP_INT(o, >=, -1);
			RTF_CMP_INT(o, <=, rs.rec[i].start_ns);
			stamped[c] += (int)rs.rec[i].task == plant && o >= 0;
		}
	RTF_CMP_INT(stamped[0], >, 10);
	RTF_CMP_INT(stamped[1], >, 10);
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/config.yaml", dir);
	struct rtf_taskset *set = NULL;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(p, NULL, 0, &set, &d), 0);
	RTF_EQ_INT(set->n_chains, 2);
	struct rtf_chain_result *r = NULL;
	RTF_EQ_INT(rtf_chains_compute(set, &rs, &r), 0);
	char *want = NULL;
	size_t wlen = 0;
	FILE *m = open_memstream(&want, &wlen);
	RTF_ASSERT(m != NULL);
	RTF_EQ_INT(rtf_chains_write_csv(r, set->n_chains, m), 0);
	fclose(m);
	snprintf(p, sizeof(p), "%s/chains.csv", dir);
	char *got = rtf_test_slurp(p, NULL);
	RTF_ASSERT(got != NULL);
	RTF_EQ_STR(got, want);
	struct jm *sum = read_summary(dir);
	struct jm *ch = jm_get(sum, "chains");
	RTF_ASSERT(ch && ch->t == JM_OBJ);
	for (unsigned c = 0; c < set->n_chains; c++) {
		struct jm *one = jm_get(ch, set->chains[c].name);
		RTF_ASSERT(one && one->t == JM_OBJ);
		RTF_CMP_INT(r[c].n, >, 10);
		RTF_EQ_INT(num(one, "instances"), r[c].n);
	}
	summary_free(sum);
	free(got);
	free(want);
	rtf_chains_free(r, set->n_chains);
	rtf_taskset_free(set);
	rtf_recset_free(&rs);
}

RTF_TEST(cli_sigkill_of_a_run_with_chains_then_recover_keeps_its_origin_stamps)
{
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/killed-chains", rtf_test_tmpdir());
	pid_t pid = run_background("configs/closed-loop.yaml", dir, "--no-trace");
	RTF_CMP_INT(kill_and_recover(dir, pid, 600, "stream", false), >=, 600);
	check_recovered_chains(dir);
}

RTF_TEST(cli_sigkill_of_a_traced_run_with_chains_then_recover_from_its_trace)
{
	if (!traced_runs_work())
		return;
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/killed-chains-traced", rtf_test_tmpdir());
	pid_t pid = run_background("configs/closed-loop.yaml", dir, "--quiet");
	/* the stream removed: the records, their stamps and the chains from the trace */
	kill_and_recover_ex(dir, pid, 600, "trace", true, true);
	check_recovered_chains(dir);
}

/* A killed run's skipped releases are the holes in its job numbers: recover counts
 * them per task (skipped, misses) up to the task's last record, as the run's own
 * summary would have. */
RTF_TEST(cli_sigkill_then_recover_counts_skipped_releases)
{
	static const char y[] = "name: skipkill\n"
				"duration: 30s\n"
				"scheduler: rm\n"
				"tasks:\n"
				"  - name: hog\n"
				"    kind: load\n"
				"    period: 10ms\n"
				"    on_overrun: skip\n"
				"    load: {exec: 25ms}\n";
	char dir[PATH_MAX], stream[PATH_MAX + 32], out[8192];
	const char *cfg = rtf_test_write_tmp("skipkill.yaml", y);
	snprintf(dir, sizeof(dir), "%s/killed-skip", rtf_test_tmpdir());
	snprintf(stream, sizeof(stream), "%s/instances.stream.csv", dir);
	pid_t pid = run_background(cfg, dir, "--no-trace");
	while (count_lines(stream) < 11) { /* structural: the test's timeout bounds it */
		int st0;
		if (waitpid(pid, &st0, WNOHANG) == pid)
			rtf_test_fail(__FILE__, __LINE__, "the run ended before its stream held rows");
		usleep(20 * 1000);
	}
	RTF_EQ_INT(kill(pid, SIGKILL), 0);
	int st;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "recover %s --quiet", dir), 0);
	struct rtf_recset rs = read_csv(dir);
	RTF_CMP_INT(rs.n, >=, 10);
	size_t gaps = 0;
	int64_t next = 0;
	for (size_t i = 0; i < rs.n; i++) {
		gaps += (size_t)(rs.rec[i].job - next);
		next = rs.rec[i].job + 1;
	}
	RTF_CMP_INT(gaps, >, 0); /* 25 ms of work every 10 ms: whole periods dropped */
	struct jm *sum = read_summary(dir);
	struct jm *t = task_json(sum, "hog");
	RTF_EQ_INT(num(t, "skipped"), gaps);
	RTF_EQ_INT(num(t, "misses"), misses_of(&rs, "hog") + gaps);
	RTF_EQ_INT(num(sum, "skipped"), gaps);
	RTF_EQ_INT(boolean(t, "hrts"), 0);
	summary_free(sum);
	rtf_recset_free(&rs);
}

RTF_TEST(cli_recover_refuses_what_is_not_a_killed_run)
{
	char out[4096], dir[PATH_MAX];
	/* not a run directory at all */
	snprintf(dir, sizeof(dir), "%s/plain", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(dir, 0755), 0);
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "recover %s", dir), 2);
	RTF_HAS_STR(out, "not an rtframe run directory");
	RTF_ASSERT(strchr(out, '\n') == strrchr(out, '\n')); /* one line */
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "recover %s/none", dir), 2);
	RTF_HAS_STR(out, "not a run directory");
	/* a complete run */
	snprintf(dir, sizeof(dir), "%s/done", rtf_test_tmpdir());
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run configs/paper.yaml --duration 200ms --no-trace --quiet "
				    "--out %s", dir), 0);
	RTF_ASSERT(!exists(dir, "instances.stream.csv")); /* removed when complete */
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "recover %s", dir), 2);
	RTF_HAS_STR(out, "the run is complete");
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "recover"), 2);
}

RTF_TEST(cli_edf_admission_failure_is_reported_before_anything_runs)
{
	static const char y[] = "name: toobig\n"
				"duration: 1s\n"
				"scheduler: edf\n"
				"tasks:\n"
				"  - {name: a, kind: load, period: 10ms, wcet: 9ms, load: {exec: 1ms}}\n"
				"  - {name: b, kind: load, period: 10ms, wcet: 9ms, load: {exec: 1ms}}\n"
				"  - {name: c, kind: load, period: 10ms, wcet: 9ms, load: {exec: 1ms}}\n";
	const char *cfg = rtf_test_write_tmp("toobig.yaml", y);
	char out[16384];
	RTF_EQ_INT(cli_refused(out, sizeof(out), "run", cfg, "", "toobig.out"), 1);
	RTF_HAS_STR(out, "bandwidth");
}

/* ------------------------------------------- cpusets on a fake cgroup v2 tree */

/* What the code under test writes can be read back from a plain directory: only the
 * kernel's side (files appearing in a new cgroup, the partition's validity) is not
 * there. */
static void put(const char *dir, const char *file, const char *text)
{
	char p[640];
	snprintf(p, sizeof(p), "%s/%s", dir, file);
	FILE *f = fopen(p, "w");
	RTF_ASSERT(f != NULL);
	fputs(text, f);
	fclose(f);
}

static const char *get(const char *dir, const char *file)
{
	static char buf[256];
	char p[640];
	snprintf(p, sizeof(p), "%s/%s", dir, file);
	FILE *f = fopen(p, "r");
	RTF_ASSERT(f != NULL);
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

RTF_TEST(cpuset_v2_without_the_cpuset_controller_is_refused)
{
	char v2[512], nov1[512];
	snprintf(v2, sizeof(v2), "%s/cg2", rtf_test_tmpdir());
	snprintf(nov1, sizeof(nov1), "%s/no-v1", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(v2, 0755), 0);
	put(v2, "cgroup.controllers", "cpu io memory pids\n");
	struct rtf_cpuset_roots roots = { .v1 = nov1, .v2 = v2 };
	struct rtf_cpuset_domains cd;
	struct rtf_diag d = { .msg = "" };
	const int cpus[] = { 0, 1 };
	RTF_EQ_INT(rtf__cpuset_domains_create_at(&cd, &roots, cpus, 2, &d), RTF_E_NOTSUP);
	RTF_HAS_STR(d.msg, "has no cpuset controller (cgroup.controllers: cpu io memory pids)");
	RTF_EQ_INT(cd.n, 0);
	/* neither hierarchy: the message names both places looked at */
	roots.v2 = nov1;
	d.msg[0] = '\0';
	RTF_EQ_INT(rtf__cpuset_domains_create_at(&cd, &roots, cpus, 2, &d), RTF_E_NOTSUP);
	RTF_HAS_STR(d.msg, "no cpuset hierarchy is mounted");
}

/* The controller is there but not enabled for children: create writes "+cpuset" to
 * the root's cgroup.subtree_control, makes rtframe-PID-cpu0, and fails at its first
 * file (a plain directory gets no cgroup files); the failure names the step, the
 * half-made cpuset is removed and the "+cpuset" taken back ("-cpuset" written over
 * it). With cpuset already in subtree_control nothing is written there. */
RTF_TEST(cpuset_v2_failed_create_takes_back_what_it_did)
{
	char v2[512];
	snprintf(v2, sizeof(v2), "%s/cg2", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(v2, 0755), 0);
	put(v2, "cgroup.controllers", "cpuset cpu io memory\n");
	put(v2, "cgroup.subtree_control", "");
	struct rtf_cpuset_roots roots = { .v1 = NULL, .v2 = v2 };
	struct rtf_cpuset_domains cd;
	struct rtf_diag d = { .msg = "" };
	const int cpus[] = { 0, 1 };
	RTF_CMP_INT(rtf__cpuset_domains_create_at(&cd, &roots, cpus, 2, &d), <, 0);
	char want[640];
	snprintf(want, sizeof(want), "%s/rtframe-%ld-cpu0 (cpuset.cpus) failed", v2,
		 (long)getpid());
	RTF_HAS_STR(d.msg, want);
	RTF_EQ_INT(cd.n, 0);
	RTF_ASSERT(!cd.subtree_added);
	snprintf(want, sizeof(want), "%s/rtframe-%ld-cpu0", v2, (long)getpid());
	struct stat st;
	RTF_ASSERT(stat(want, &st) < 0 && errno == ENOENT);
	RTF_EQ_STR(get(v2, "cgroup.subtree_control"), "-cpuset");

	put(v2, "cgroup.subtree_control", "cpu cpuset\n");
	RTF_CMP_INT(rtf__cpuset_domains_create_at(&cd, &roots, cpus, 2, &d), <, 0);
	RTF_EQ_STR(get(v2, "cgroup.subtree_control"), "cpu cpuset\n");
}

/* A domain set as create leaves it on cgroup v2 (filled by hand on a fake tree):
 * join writes the thread id to the cpuset's cgroup.threads, the JSON reports
 * cgroup 2 and the files' CPUs, destroy moves the threads listed there back to the
 * root's cgroup.threads and sets the partition back to member. */
RTF_TEST(cpuset_v2_join_json_and_destroy_use_the_v2_files)
{
	char v2[512], child[600];
	snprintf(v2, sizeof(v2), "%s/cg2", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(v2, 0755), 0);
	put(v2, "cgroup.threads", "");
	struct rtf_cpuset_domains cd = { .v2 = true, .lb_saved = -1, .n = 1, .cpu = { 1 } };
	RTF_ASSERT(strlen(v2) < sizeof(cd.root));
	memcpy(cd.root, v2, strlen(v2) + 1);
	snprintf(cd.name[0], sizeof(cd.name[0]), "rtframe-1-cpu1");
	snprintf(child, sizeof(child), "%s/%s", v2, cd.name[0]);
	RTF_EQ_INT(mkdir(child, 0755), 0);
	put(child, "cgroup.threads", "");
	put(child, "cpuset.cpus", "1\n");
	put(child, "cpuset.cpus.effective", "1\n");
	put(child, "cpuset.effective_cpus", "1\n");
	put(child, "cpuset.cpus.partition", "root\n");
	RTF_EQ_INT(rtf_cpuset_join(&cd, 1, 4242), 0);
	RTF_EQ_STR(get(child, "cgroup.threads"), "4242");
	RTF_EQ_INT(rtf_cpuset_join(&cd, 0, 4242), -ENOENT);
	char *js = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&js, &len);
	RTF_ASSERT(m != NULL);
	rtf_cpuset_domain_json(&cd, 0, m);
	fclose(m);
	RTF_HAS_STR(js, "{\"cpuset\":\"rtframe-1-cpu1\",\"cgroup\":2,\"cpu\":1,\"cpus\":\"1\"");
	free(js);
	rtf_cpuset_domains_destroy(&cd);
	RTF_EQ_INT(cd.n, 0);
	RTF_EQ_STR(get(v2, "cgroup.threads"), "4242");
	RTF_EQ_STR(get(child, "cpuset.cpus.partition"), "member");
}

/* The kernel's cgroup v2 cpuset, where the machine has one with the controller (a
 * hybrid layout's /sys/fs/cgroup/unified, or a pure cgroup v2 /sys/fs/cgroup): two
 * partitions of one CPU each, reported valid, then removed. Elsewhere (cpuset bound
 * to cgroup v1, or no root) it says why it does not run. */
RTF_TEST(cpuset_v2_on_the_kernel_where_available)
{
	static const char *const where[] = { "/sys/fs/cgroup/unified", "/sys/fs/cgroup" };
	const char *v2 = NULL;
	char ctl[256] = "", seen[600] = "";
	for (unsigned k = 0; k < 2 && !v2; k++) {
		char p[128];
		snprintf(p, sizeof(p), "%s/cgroup.controllers", where[k]);
		FILE *f = fopen(p, "r");
		if (!f)
			continue;
		if (!fgets(ctl, sizeof(ctl), f))
			ctl[0] = '\0';
		fclose(f);
		ctl[strcspn(ctl, "\n")] = '\0';
		size_t len = strlen(seen);
		snprintf(seen + len, sizeof(seen) - len, "%s%s: '%s'", len ? ", " : "", where[k],
			 ctl);
		if (strstr(ctl, "cpuset"))
			v2 = where[k];
	}
	if (geteuid() != 0 || !v2 || sysconf(_SC_NPROCESSORS_ONLN) < 2) {
		printf("skipped: needs root, 2 CPUs and the cpuset controller on a cgroup v2 "
		       "hierarchy (cgroup.controllers of %s)\n",
		       seen[0] ? seen : "none mounted");
		return;
	}
	struct rtf_cpuset_roots roots = { .v1 = NULL, .v2 = v2 };
	struct rtf_cpuset_domains cd;
	struct rtf_diag d = { .msg = "" };
	const int cpus[] = { 0, 1 };
	int rc = rtf__cpuset_domains_create_at(&cd, &roots, cpus, 2, &d);
	if (rc < 0)
		rtf_test_fail(__FILE__, __LINE__, "create: %d %s", rc, d.msg);
	RTF_EQ_INT(cd.n, 2);
	char p[600];
	snprintf(p, sizeof(p), "%s/%s", v2, cd.name[1]);
	RTF_EQ_STR(get(p, "cpuset.cpus.effective"), "1\n");
	rtf_cpuset_domains_destroy(&cd);
	struct stat st;
	RTF_ASSERT(stat(p, &st) < 0);
}

RTF_TEST(cli_pedf_sigint_removes_its_cpusets)
{
	int lb = root_load_balance();
	const char *cfg = rtf_test_write_tmp("pedfint.yaml", pedf_yaml);
	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/pedfint.out", rtf_test_tmpdir());
	pid_t pid = fork();
	RTF_ASSERT(pid >= 0);
	if (pid == 0) {
		int devnull = open("/dev/null", O_WRONLY);
		dup2(devnull, 1);
		dup2(devnull, 2);
		/* a test started from a background job inherits SIGINT/SIGQUIT ignored, and
		 * rtframe rightly keeps an ignored signal ignored: give it the defaults */
		signal(SIGINT, SIG_DFL);
		execl(rtf_test_rtframe(), "rtframe", "run", cfg, "--duration", "20s", "--no-trace",
		      "--out", dir, (char *)NULL);
		_exit(127);
	}
	/* the cpusets exist once the run is past its set-up; then interrupt */
	for (int i = 0; i < 200 && rtframe_cpusets() < 2; i++)
		usleep(50 * 1000);
	RTF_EQ_INT(rtframe_cpusets(), 2);
	RTF_EQ_INT(root_load_balance(), 0);
	usleep(300 * 1000);
	kill(pid, SIGINT);
	int st;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	RTF_ASSERT(WIFEXITED(st));
	RTF_EQ_INT(WEXITSTATUS(st), 1);
	struct jm *sum = read_summary(dir);
	RTF_EQ_STR(str(sum, "status"), "interrupted");
	summary_free(sum);
	RTF_EQ_INT(rtframe_cpusets(), 0);
	RTF_EQ_INT(root_load_balance(), lb);
}

RTF_TEST(cli_usage_errors_exit_2)
{
	char out[16384];
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run"), 2);
	RTF_HAS_STR(out, "missing CONFIG");
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run configs/paper.yaml --duration 5"), 2);
	RTF_HAS_STR(out, "--duration");
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run configs/paper.yaml --prio-range 50-20"), 2);
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run configs/paper.yaml --bogus"), 2);
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run configs/paper.yaml --scheduler nosuch"), 2);
	RTF_HAS_STR(out, "nosuch");
	RTF_EQ_INT(rtf_test_cli(out, sizeof(out), "run --help"), 0);
	RTF_HAS_STR(out, "EXIT STATUS");
}

/* A pid that no process holds: a child's, once it exited and was reaped. */
static pid_t dead_pid(void)
{
	pid_t pid = fork();
	RTF_ASSERT(pid >= 0);
	if (pid == 0)
		_exit(0);
	int st;
	RTF_EQ_INT(waitpid(pid, &st, 0), pid);
	return pid;
}

/* The start-up sweep of cpusets on a fake v1 hierarchy: the cpuset of a dead pid goes
 * (one line), that of a live process (this one) and a foreign name stay, and the root's
 * sched_load_balance comes back to 1 only once no rtframe cpuset is left. */
RTF_TEST(cpuset_sweep_removes_only_the_cpusets_of_dead_processes)
{
	char v1[512], p[640];
	snprintf(v1, sizeof(v1), "%s/cg1", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(v1, 0755), 0);
	put(v1, "cpuset.cpus", "0-1\n");
	put(v1, "cpuset.sched_load_balance", "0");
	pid_t dead = dead_pid();
	const char *names[] = { "rtframe-%ld-cpu0", "rtframe-%ld-cpu1x", "other-%ld-cpu0" };
	for (int i = 0; i < 3; i++) {
		char n[64];
		snprintf(n, sizeof(n), names[i], (long)dead);
		snprintf(p, sizeof(p), "%s/%s", v1, n);
		RTF_EQ_INT(mkdir(p, 0755), 0);
	}
	snprintf(p, sizeof(p), "%s/rtframe-%ld-cpu1", v1, (long)getpid());
	RTF_EQ_INT(mkdir(p, 0755), 0);
	struct rtf_cpuset_roots roots = { .v1 = v1, .v2 = NULL };
	char *msg = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&msg, &len);
	RTF_EQ_INT(rtf__cpuset_sweep_dead_at(&roots, m), 1);
	fclose(m);
	char want[700];
	snprintf(want, sizeof(want), "rtframe: removed stale cpuset %s/rtframe-%ld-cpu0 (process "
		 "%ld is gone)\n", v1, (long)dead, (long)dead);
	RTF_EQ_STR(msg, want); /* one line, and no sched_load_balance: a live one is left */
	free(msg);
	RTF_EQ_STR(get(v1, "cpuset.sched_load_balance"), "0");
	struct stat st;
	RTF_ASSERT(stat(p, &st) == 0); /* this process's */
	snprintf(want, sizeof(want), "%s/rtframe-%ld-cpu1x", v1, (long)dead);
	RTF_ASSERT(stat(want, &st) == 0);
	snprintf(want, sizeof(want), "%s/other-%ld-cpu0", v1, (long)dead);
	RTF_ASSERT(stat(want, &st) == 0);
	/* the live one gone, a second dead one: removed, and the balance restored */
	RTF_EQ_INT(rmdir(p), 0);
	snprintf(p, sizeof(p), "%s/rtframe-%ld-cpu1", v1, (long)dead);
	RTF_EQ_INT(mkdir(p, 0755), 0);
	m = open_memstream(&msg, &len);
	RTF_EQ_INT(rtf__cpuset_sweep_dead_at(&roots, m), 1);
	fclose(m);
	RTF_HAS_STR(msg, "cpuset.sched_load_balance back to 1");
	free(msg);
	RTF_EQ_STR(get(v1, "cpuset.sched_load_balance"), "1");
}

/* `rtframe run` removes the LTTng session, ftrace instance and cpuset a dead rtframe
 * process left (a pid taken from an exited child), says so one line each, and leaves
 * a session of another name with the same pid, and the leftovers of a live process
 * (this test's), alone. Root; each part where the machine has it (else it says). */
RTF_TEST(cli_run_sweeps_the_leftovers_of_dead_rtframe_processes)
{
	if (geteuid() != 0) {
		printf("skip: needs root\n");
		return;
	}
	if (getenv("RTF_TEST_EMULATED")) { /* tests/cross/run.sh */
		printf("skip: under qemu-user, the traced run this case starts cannot reach this "
		       "machine's LTTng session daemon\n");
		return;
	}
	pid_t dead = dead_pid();
	char out[16384], want[512], sess[64], keep[64], live[64], cmd[1024];
	const char *tmp = rtf_test_tmpdir();
	bool lt = false, ft = false, cs = false;
	snprintf(sess, sizeof(sess), "rtframe-%d-0", (int)dead);
	snprintf(keep, sizeof(keep), "rtframe-%d-x", (int)dead);
	snprintf(live, sizeof(live), "rtframe-%d-0", (int)getpid());
	/* `lttng create` starts a session daemon when none runs: the daemons alive now,
	 * so that one this case started is stopped at its end */
	pid_t before[16];
	int n_before = rtf_test_sessiond_pids(before, 16);
	if (rtf_trace_available()) {
		snprintf(cmd, sizeof(cmd), "lttng create %s --output '%s/t1' && lttng create %s "
			 "--output '%s/t2' && lttng create %s --output '%s/t3'", sess, tmp, keep, tmp,
			 live, tmp);
		lt = rtf_test_run(cmd, out, sizeof(out)) == 0;
		if (!lt)
			printf("skip (LTTng part): %s\n", out);
	}
	const char *tdir = access("/sys/kernel/tracing/instances", F_OK) == 0
				   ? "/sys/kernel/tracing/instances"
				   : "/sys/kernel/debug/tracing/instances";
	char fdead[256], flive[256], cdead[256], clive[256];
	snprintf(fdead, sizeof(fdead), "%s/rtframe-%d", tdir, (int)dead);
	snprintf(flive, sizeof(flive), "%s/rtframe-%d", tdir, (int)getpid());
#if RTF_HAVE_KTRACE
	ft = mkdir(fdead, 0755) == 0 && mkdir(flive, 0755) == 0;
	if (!ft)
		printf("skip (ftrace part): %s: %s\n", tdir, strerror(errno));
#else
	printf("skip (ftrace part): built without the kernel trace (libtracefs)\n");
#endif
	const char *cg = "/sys/fs/cgroup/cpuset";
	snprintf(cdead, sizeof(cdead), "%s/rtframe-%d-cpu0", cg, (int)dead);
	snprintf(clive, sizeof(clive), "%s/rtframe-%d-cpu0", cg, (int)getpid());
	if (exists(cg, "cpuset.sched_load_balance")) {
		cs = mkdir(cdead, 0755) == 0 && mkdir(clive, 0755) == 0;
		if (!cs)
			printf("skip (cpuset part): %s: %s\n", cg, strerror(errno));
	} else {
		printf("skip (cpuset part): no cgroup v1 cpuset at %s\n", cg);
	}
	int rc = rtf_test_cli(out, sizeof(out), "run configs/mixed-rm.yaml --duration 100ms --quiet "
			      "--out '%s/run'", tmp);
	char lst[16384] = "";
	if (lt)
		rtf_test_run("lttng list", lst, sizeof(lst));
	bool fgone = ft && access(fdead, F_OK) != 0, flive_kept = ft && access(flive, F_OK) == 0;
	bool cgone = cs && access(cdead, F_OK) != 0, clive_kept = cs && access(clive, F_OK) == 0;
	/* clean up before asserting: nothing of this test stays on the machine */
	if (lt) {
		snprintf(cmd, sizeof(cmd), "(lttng destroy %s; lttng destroy %s; lttng destroy %s) "
			 ">/dev/null 2>&1", sess, keep, live);
		rtf_test_run(cmd, NULL, 0);
		pid_t now[16];
		int n_now = rtf_test_sessiond_pids(now, 16);
		for (int i = 0; i < n_now; i++) {
			bool old_one = false;
			for (int j = 0; j < n_before; j++)
				old_one |= now[i] == before[j];
			if (!old_one)
				kill(now[i], SIGTERM); /* started by this case's lttng create */
		}
	}
	rmdir(fdead);
	rmdir(flive);
	rmdir(cdead);
	rmdir(clive);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "run exited %d: %s", rc, out);
	if (lt) {
		snprintf(want, sizeof(want), "rtframe: removed stale LTTng session %s (process %d is "
			 "gone; its trace: %s/t1)", sess, (int)dead, tmp);
		RTF_HAS_STR(out, want);
		if (strstr(lst, sess))
			rtf_test_fail(__FILE__, __LINE__, "%s still listed: %s", sess, lst);
		RTF_HAS_STR(lst, keep);
		RTF_HAS_STR(lst, live);
	}
	if (ft) {
		snprintf(want, sizeof(want), "rtframe: removed stale ftrace instance rtframe-%d "
			 "(process %d is gone)", (int)dead, (int)dead);
		RTF_HAS_STR(out, want);
		RTF_ASSERT(fgone);
		RTF_ASSERT(flive_kept);
	}
	if (cs) {
		snprintf(want, sizeof(want), "rtframe: removed stale cpuset %s (process %d is gone)",
			 cdead, (int)dead);
		RTF_HAS_STR(out, want);
		RTF_ASSERT(cgone);
		RTF_ASSERT(clive_kept);
	}
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
