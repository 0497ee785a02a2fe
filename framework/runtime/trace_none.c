/* trace_none.c - the tracing API in a build without LTTng: nothing is traced,
 * and rtf_trace_available() says so, so `rtframe run` reports "not traced". */
#include "rtf_trace.h"

#include <string.h>

bool rtf_trace_available(void)
{
	return false;
}

int rtf_trace_begin(const struct rtf_taskset *set, const char *dir,
		    const struct rtf_trace_opts *opts, struct rtf_trace_session **sess,
		    struct rtf_diag *diag)
{
	*sess = NULL;
	return rtf_diag_set(diag, RTF_E_NOTSUP, NULL, 0,
			    "this rtframe was built without LTTng-UST; use --no-trace");
}

int rtf_trace_end(struct rtf_trace_session *sess, struct rtf_trace_stats *stats)
{
	if (stats)
		memset(stats, 0, sizeof(*stats));
	return 0;
}

const char *rtf_trace_session_name(const struct rtf_trace_session *sess)
{
	(void)sess;
	return "";
}

int rtf_trace_destroy_stale(const char *trace_dir, int pid, char *note, size_t len)
{
	(void)trace_dir;
	(void)pid;
	if (note && len)
		note[0] = '\0';
	return 0;
}

int rtf_trace_sweep_dead(FILE *msg)
{
	(void)msg;
	return 0;
}

void rtf_trace_hold_daemon(const char *dir)
{
	(void)dir;
}

const char *rtf_trace_release_daemon(char *note, size_t len)
{
	(void)note;
	(void)len;
	return NULL;
}

int rtf_trace_env_check(struct rtf_diag *diag)
{
	(void)diag;
	return 0;
}

int rtf_trace_load(struct rtf_diag *diag)
{
	return rtf_diag_set(diag, RTF_E_NOTSUP, NULL, 0,
			    "this rtframe was built without LTTng-UST; use --no-trace");
}

void rtf_trace_ust_plugins_json(FILE *m)
{
	fputs("\"lttng_ust_plugins\":{\"clock\":null,\"getcpu\":null}", m);
}

int rtf_trace_ust_plugins_warning(char *buf, size_t len)
{
	if (len)
		buf[0] = '\0';
	return 0;
}

uint64_t rtf_trace_buffer_bytes(const struct rtf_taskset *set, int64_t duration_ns)
{
	(void)set;
	(void)duration_ns;
	return 0;
}

void rtf_trace_run_begin(const char *n, const char *s, int64_t d, int64_t t0) {}
void rtf_trace_run_end(const char *n, uint64_t j, uint64_t m, int i) {}
void rtf_trace_task(uint32_t id, const struct rtf_task *t) {}
void rtf_trace_job(uint32_t id, int64_t k, int64_t l, int64_t s, int64_t f, int64_t c, int64_t d,
		   int32_t cpu, const int64_t *o, uint32_t n_o) {}
void rtf_trace_overrun(uint32_t id, int64_t k, int64_t late) {}
void rtf_trace_skip(uint32_t id, int64_t k, int64_t n) {}
void rtf_trace_lock(enum rtf_trace_lock_event ev, uint32_t id, int64_t k, const char *res,
		    int64_t t) {}
