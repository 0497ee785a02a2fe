/* test_lazylib.c - liblttng-ctl is loaded only when a command first uses it.
 *
 * rtframe does not link liblttng-ctl (framework/runtime/lttng_ctl_lazy.c): these
 * cases prove, from the dynamic loader's own report (LD_DEBUG=files, which names
 * every object it maps, linked or dlopen'ed), that the commands that control no
 * LTTng session never map it, and that a run, which does, maps it on first use
 * (the positive control: the same probe sees it there). In-process, the library is
 * not in this test's maps until a trampoline is called and is there after; with a
 * soname that does not exist (the test-only override) every trampoline returns its
 * failure value, lttng_strerror names the library, and rtf_trace_begin refuses
 * with a one-line message naming it before it creates anything. Structural
 * assertions only; nothing here is timed.
 */
#include <errno.h>
#include <lttng/lttng.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lttng_ctl_lazy.h"
#include "rtf_test.h"
#include "rtf_trace.h"

#define MISSING "liblttng-ctl-missing-for-test.so.0"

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

RTF_TEST(commands_that_trace_nothing_do_not_map_liblttng_ctl)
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
		{ "simulate-records", "simulate configs/paper.yaml --duration 1s --out '%s/simrec' --force "
			 "--quiet" },
	};
	for (size_t i = 0; i < sizeof(cmds) / sizeof(cmds[0]); i++) {
		snprintf(args, sizeof(args), cmds[i].fmt, tmp);
		char *text = loader_report(cmds[i].name, args);
		if (strstr(text, "liblttng-ctl"))
			rtf_test_fail(__FILE__, __LINE__, "rtframe %s mapped liblttng-ctl", args);
		free(text);
	}
}

/* the positive control of the case above: a run sweeps stale sessions first, so
 * even an untraced one asks liblttng-ctl, and the probe sees it loaded then */
RTF_TEST(a_run_maps_liblttng_ctl_when_it_first_uses_it)
{
	char args[5000];
	snprintf(args, sizeof(args), "run configs/paper.yaml --duration 100ms --no-trace "
		 "--best-effort --quiet --out '%s/run'", rtf_test_tmpdir());
	char *text = loader_report("run", args);
	RTF_HAS_STR(text, "file=liblttng-ctl.so");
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

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}
