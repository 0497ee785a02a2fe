/* test_lazylib.c - liblttng-ctl, libbabeltrace2, libtracefs, libtraceevent and
 * libtracecmd are loaded only when a command first uses them.
 *
 * rtframe links none of them (framework/runtime/lttng_ctl_lazy.c, tcc/bt2_lazy.c,
 * framework/runtime/tracefs_lazy.c, tcc/tracecmd_lazy.c). These cases prove, from
 * the dynamic loader's own report (LD_DEBUG=files, which names every object it
 * maps, linked or dlopen'ed), that the commands that control no LTTng session,
 * read no trace with libbabeltrace2 and touch no kernel trace never map them, and
 * that a run (which asks for a session daemon and sweeps ftrace instances), the
 * reading of a trace the direct reader does not take and `why` of a run with a
 * kernel trace map each on first use (the positive controls: the same probe sees
 * them there). In-process, a library is not in this test's maps until it is first
 * needed and is there after; with a soname that does not exist (the test-only
 * overrides) every trampoline returns its failure value, the messages name the
 * library, rtf_trace_begin and rtf_ktrace_start refuse before they create
 * anything and the trace readers say they cannot read. Structural assertions
 * only; nothing is timed.
 */
#include <babeltrace2/babeltrace.h>
#include <errno.h>
#include <lttng/lttng.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bt2_lazy.h"
#include "lttng_ctl_lazy.h"
#include "rtf_ctf_direct.h"
#include "rtf_build.h"
#include "rtf_ktrace.h"
#include "rtf_record.h"
#include "rtf_test.h"
#include "rtf_trace.h"
#include "rtf_why.h"
#if RTF_HAVE_KTRACE
#include "tracecmd_lazy.h"
#include "tracefs_lazy.h"
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic" /* libtraceevent: enumerator beyond int */
#include <trace-cmd.h>
#pragma GCC diagnostic pop
#endif

/* the libraries rtframe loads when first used; none is mapped by a command that
 * needs none of them */
static const char *const lazy_libs[] = { "liblttng-ctl", "libbabeltrace2", "libtracefs",
					 "libtraceevent", "libtracecmd" };

#define MISSING "liblttng-ctl-missing-for-test.so.0"
#define MISSING_BT "libbabeltrace2-missing-for-test.so.0"

/* what the loader mapped for `rtframe ARGS`, in a malloc'd string; the command's
 * exit status must be 0 */
static char *loader_report(const char *name, const char *args)
{
	static char log[4200], cmd[9000];
	char out[4096];
	snprintf(log, sizeof(log), "%s/ld-%s.log", rtf_test_tmpdir(), name);
	/* in a subshell: rtf_test_run appends its own 2>&1 */
	snprintf(cmd, sizeof(cmd), "(cd '%s' && LD_DEBUG=files timeout -k 5 120 '%s' %s "
		 ">/dev/null 2>'%s')", rtf_test_srcdir(), rtf_test_rtframe(), args, log);
	int rc = rtf_test_run(cmd, out, sizeof(out));
	char *text = rtf_test_slurp(log, NULL);
	if (rc != 0)
		rtf_test_fail(__FILE__, __LINE__, "rtframe %s: exit %d: %s", args, rc,
			      text ? text : out);
	RTF_ASSERT(text != NULL);
	/* the probe works: a linked library is reported */
	RTF_HAS_STR(text, "file=libcyaml.so");
	return text;
}

static int mapped_here(const char *what)
{
	char *maps = rtf_test_slurp("/proc/self/maps", NULL);
	RTF_ASSERT(maps != NULL);
	int found = strstr(maps, what) != NULL;
	free(maps);
	return found;
}

/* a directory holding a "trace" whose text metadata is no CTF: the direct reader
 * refuses it, so it goes to libbabeltrace2 */
static const char *not_ctf_trace(void)
{
	static char dir[4200];
	snprintf(dir, sizeof(dir), "%s/notctf", rtf_test_tmpdir());
	RTF_ASSERT(mkdir(dir, 0755) == 0 || errno == EEXIST);
	rtf_test_write_tmp("notctf/metadata", "/* CTF 1.8 */\nthis is not TSDL;\n");
	return dir;
}

RTF_TEST(commands_that_trace_nothing_map_none_of_the_libraries)
{
	char args[5000];
	const char *tmp = rtf_test_tmpdir();
	struct {
		const char *name, *fmt;
	} cmds[] = {
		{ "version", "--version" },
		{ "check", "check configs/paper.yaml" },
		{ "simulate", "simulate bench/configs/sim20.yaml --duration 1s --out '%s/sim' "
			      "--force --quiet --no-records" },
		{ "simulate-records", "simulate configs/paper.yaml --duration 1s --out '%s/simrec' "
				      "--force --quiet" },
		{ "tcc", "tcc tests/data/why" },
	};
	for (size_t i = 0; i < sizeof(cmds) / sizeof(cmds[0]); i++) {
		snprintf(args, sizeof(args), cmds[i].fmt, tmp);
		char *text = loader_report(cmds[i].name, args);
		for (size_t l = 0; l < sizeof(lazy_libs) / sizeof(lazy_libs[0]); l++)
			if (strstr(text, lazy_libs[l]))
				rtf_test_fail(__FILE__, __LINE__, "rtframe %s mapped %s", args,
					      lazy_libs[l]);
		free(text);
	}
}

/* the positive control of the case above: a run sweeps stale sessions and ftrace
 * instances first, so even an untraced one (as root) asks liblttng-ctl and
 * libtracefs, and the probe sees them loaded then */
RTF_TEST(a_run_maps_liblttng_ctl_when_it_first_uses_it)
{
	char args[5000];
	snprintf(args, sizeof(args), "run configs/paper.yaml --duration 100ms --no-trace "
		 "--best-effort --quiet --out '%s/run'", rtf_test_tmpdir());
	char *text = loader_report("run", args);
	RTF_HAS_STR(text, "file=liblttng-ctl.so");
	if (RTF_HAVE_KTRACE && geteuid() == 0)
		RTF_HAS_STR(text, "file=libtracefs.so");
	free(text);
}

#if RTF_HAVE_KTRACE
/* and for libtracecmd / libtraceevent: why reads a run's kernel/trace.dat */
RTF_TEST(why_of_a_run_with_a_kernel_trace_maps_libtracecmd)
{
	char *text = loader_report("why", "why tests/data/why");
	RTF_HAS_STR(text, "file=libtracecmd.so");
	RTF_HAS_STR(text, "file=libtraceevent.so");
	free(text);
}
#endif

/* the positive control for libbabeltrace2: a trace the direct reader refuses goes
 * to it (exit 2, the trace is bad), and the probe sees it loaded then */
RTF_TEST(reading_a_trace_the_direct_reader_refuses_maps_libbabeltrace2)
{
	char log[4200], cmd[9000], out[4096];
	snprintf(log, sizeof(log), "%s/ld-export.log", rtf_test_tmpdir());
	snprintf(cmd, sizeof(cmd), "(LD_DEBUG=files timeout -k 5 120 '%s' export '%s' --csv "
		 "'%s/notctf.csv' >/dev/null 2>'%s')", rtf_test_rtframe(), not_ctf_trace(),
		 rtf_test_tmpdir(), log);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	char *text = rtf_test_slurp(log, NULL);
	RTF_ASSERT(text != NULL);
	RTF_HAS_STR(text, "file=libbabeltrace2.so");
	free(text);
}

RTF_TEST(the_library_is_mapped_on_the_first_call_only)
{
	RTF_ASSERT(!mapped_here("liblttng-ctl"));
	RTF_ASSERT(rtf__lttng_ctl_error() == NULL);
	RTF_ASSERT(mapped_here("liblttng-ctl"));
	/* the real library answers through the trampolines */
	RTF_CMP_INT(lttng_session_daemon_alive(), >=, 0);
	RTF_HAS_STR(lttng_strerror(-LTTNG_ERR_NO_SESSION), "ession");
	/* too late to change what was loaded */
	RTF_EQ_INT(rtf__lttng_ctl_lazy_soname_for_test(MISSING), -EBUSY);
}

RTF_TEST(a_missing_library_fails_each_call_and_is_named)
{
	RTF_EQ_INT(rtf__lttng_ctl_lazy_soname_for_test(MISSING), 0);
	/* each function's own failure value */
	RTF_CMP_INT(lttng_session_daemon_alive(), <, 0);
	RTF_CMP_INT(lttng_list_sessions(NULL), <, 0);
	RTF_CMP_INT(lttng_start_tracing("x"), <, 0);
	struct lttng_domain dom = { .type = LTTNG_DOMAIN_UST };
	RTF_ASSERT(lttng_create_handle("x", &dom) == NULL);
	RTF_ASSERT(lttng_session_descriptor_local_create("x", "/") == NULL);
	RTF_ASSERT(lttng_event_create() == NULL);
	RTF_EQ_INT(lttng_create_session_ext(NULL), LTTNG_ERR_UNK);
	RTF_EQ_INT(lttng_destruction_handle_wait_for_completion(NULL, 0),
		   LTTNG_DESTRUCTION_HANDLE_STATUS_ERROR);
	RTF_EQ_INT(lttng_process_attr_virtual_process_id_tracker_handle_add_pid(NULL, 1),
		   LTTNG_PROCESS_ATTR_TRACKER_HANDLE_STATUS_ERROR);
	lttng_event_destroy(NULL); /* a void one does nothing */
	/* the message names the library, whatever the code */
	RTF_HAS_STR(lttng_strerror(-LTTNG_ERR_UNK), MISSING " could not be loaded: ");
	RTF_HAS_STR(rtf__lttng_ctl_error(), MISSING " could not be loaded: ");
	RTF_ASSERT(!mapped_here("liblttng-ctl"));
	/* an untraced run's clean-up finds nothing to do */
	RTF_EQ_INT(rtf_trace_sweep_dead(stderr), 0);
	/* a traced run is refused, in one line naming it, before anything is created */
	char dir[4200];
	snprintf(dir, sizeof(dir), "%s/trace", rtf_test_tmpdir());
	struct rtf_trace_session *s = (struct rtf_trace_session *)1;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_trace_begin(NULL, dir, NULL, &s, &d), RTF_E_TRACING);
	RTF_ASSERT(s == NULL);
	RTF_HAS_STR(d.msg, "cannot control an LTTng session: " MISSING " could not be loaded: ");
	RTF_ASSERT(strchr(d.msg, '\n') == NULL);
	struct stat st;
	RTF_ASSERT(stat(dir, &st) < 0 && errno == ENOENT);
}

RTF_TEST(libbabeltrace2_is_mapped_when_a_trace_first_goes_to_it)
{
	RTF_ASSERT(!mapped_here("libbabeltrace2"));
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	/* libbabeltrace2's own verdict on the bad metadata */
	RTF_EQ_INT(rtf__trace_read_how(not_ctf_trace(), RTF__TRACE_BT2, &rs, NULL, NULL, &d),
		   RTF_E_TRACE);
	RTF_ASSERT(strstr(d.msg, "libbabeltrace2") == NULL);
	RTF_ASSERT(mapped_here("libbabeltrace2"));
	RTF_ASSERT(rtf__bt2_error() == NULL);
	rtf_recset_free(&rs);
	RTF_EQ_INT(rtf__bt2_lazy_soname_for_test(MISSING_BT), -EBUSY);
}

RTF_TEST(a_missing_libbabeltrace2_is_named_by_the_reader)
{
	RTF_EQ_INT(rtf__bt2_lazy_soname_for_test(MISSING_BT), 0);
	RTF_ASSERT(bt_graph_create(0) == NULL);
	RTF_EQ_INT(bt_graph_run(NULL), BT_GRAPH_RUN_STATUS_ERROR);
	RTF_EQ_INT(bt_plugin_find("ctf", BT_FALSE, BT_FALSE, BT_TRUE, BT_TRUE, BT_FALSE, NULL),
		   BT_PLUGIN_FIND_STATUS_ERROR);
	bt_current_thread_clear_error(); /* a void one does nothing */
	RTF_HAS_STR(rtf__bt2_error(), MISSING_BT " could not be loaded: ");
	struct rtf_recset rs;
	rtf_recset_init(&rs);
	struct rtf_diag d = { .msg = "" };
	const char *dir = not_ctf_trace();
	RTF_EQ_INT(rtf__trace_read_how(dir, RTF__TRACE_BT2, &rs, NULL, NULL, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, dir);
	RTF_HAS_STR(d.msg, "cannot read the trace with libbabeltrace2: " MISSING_BT
		    " could not be loaded: ");
	RTF_ASSERT(strchr(d.msg, '\n') == NULL);
	RTF_ASSERT(!mapped_here("libbabeltrace2"));
	rtf_recset_free(&rs);
}

#if RTF_HAVE_KTRACE
RTF_TEST(a_missing_libtracefs_is_named_by_the_kernel_trace)
{
	RTF_EQ_INT(rtf__tracefs_lazy_soname_for_test("libtracefs-missing-for-test.so.1"), 0);
	RTF_HAS_STR(rtf__tracefs_error(), "libtracefs-missing-for-test.so.1 could not be loaded: ");
	/* the sweep of dead runs' instances finds nothing to do */
	RTF_EQ_INT(rtf_ktrace_sweep_dead(stderr), 0);
	if (geteuid() != 0) {
		printf("skipped: rtf_ktrace_start refuses without root before it needs the "
		       "library\n");
		return;
	}
	cpu_set_t cpus;
	CPU_ZERO(&cpus);
	CPU_SET(0, &cpus);
	struct rtf_ktrace *kt = (struct rtf_ktrace *)1;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_ktrace_start(&kt, &cpus, 0, &d), -ELIBACC);
	RTF_ASSERT(kt == NULL);
	RTF_HAS_STR(d.msg, "cannot trace the kernel: libtracefs-missing-for-test.so.1 could not "
		    "be loaded: ");
	RTF_ASSERT(!mapped_here("libtracefs"));
}

RTF_TEST(a_missing_libtracecmd_is_named_by_why)
{
	RTF_EQ_INT(rtf__tracecmd_lazy_soname_for_test("libtracecmd-missing-for-test.so.1"), 0);
	RTF_ASSERT(tracecmd_open("x", 0) == NULL);
	char run[4200];
	snprintf(run, sizeof(run), "%s/tests/data/why", rtf_test_srcdir());
	struct rtf_why_opts o = { .job = -1 };
	struct rtf_why w;
	memset(&w, 0, sizeof(w));
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_why_load(run, &o, &w, &d), RTF_E_TRACE);
	RTF_HAS_STR(d.msg, "kernel/trace.dat");
	RTF_HAS_STR(d.msg, "cannot read the kernel trace: libtracecmd-missing-for-test.so.1 could "
		    "not be loaded: ");
	rtf_why_free(&w);
	RTF_ASSERT(!mapped_here("libtracecmd"));
}
#endif

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
