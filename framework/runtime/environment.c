/* environment.c - what the machine was like during a run (rtf_env.h). Reads /proc and
 * /sys only; never writes to them. */
#include "rtf_env.h"

#include <ctype.h>
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "rtf_build.h"
#include "rtf_json.h"

#if RTF_HAVE_ZLIB
#include <zlib.h>
#endif

#ifndef SCHED_DEADLINE
#define SCHED_DEADLINE 6
#endif

static bool read_line(const char *path, char *buf, size_t len)
{
	buf[0] = '\0';
	FILE *f = fopen(path, "r");
	if (!f)
		return false;
	bool ok = fgets(buf, (int)len, f) != NULL;
	fclose(f);
	buf[strcspn(buf, "\n")] = '\0';
	return ok;
}

static int64_t read_i64(const char *path)
{
	char b[64];
	return read_line(path, b, sizeof(b)) ? strtoll(b, NULL, 10) : -1;
}

/* Sum of the steal column of /proc/stat over the CPUs of cpus; -1 when unknown. */
static int64_t steal_ticks(const cpu_set_t *cpus)
{
	FILE *f = fopen("/proc/stat", "r");
	if (!f)
		return -1;
	char line[512];
	int64_t sum = -1;
	while (fgets(line, sizeof(line), f)) {
		int cpu;
		unsigned long long v[8];
		if (sscanf(line, "cpu%d %llu %llu %llu %llu %llu %llu %llu %llu", &cpu, &v[0], &v[1],
			   &v[2], &v[3], &v[4], &v[5], &v[6], &v[7]) != 9)
			continue;
		if (cpu < 0 || cpu >= CPU_SETSIZE || !CPU_ISSET(cpu, cpus))
			continue;
		sum = (sum < 0 ? 0 : sum) + (int64_t)v[7];
	}
	fclose(f);
	return sum;
}

void rtf_env_end(struct rtf_env *e)
{
	int64_t t = steal_ticks(&e->cpus);
	long hz = sysconf(_SC_CLK_TCK);
	e->steal_ns = t >= 0 && e->steal0_ticks >= 0 && hz > 0
			      ? (t - e->steal0_ticks) * (1000000000 / hz)
			      : -1;
}

/* --- the preemption model ------------------------------------------------------ */

static bool mode_name_ok(const char *m)
{
	return !strcmp(m, "none") || !strcmp(m, "voluntary") || !strcmp(m, "full") ||
	       !strcmp(m, "lazy");
}

bool rtf_env_preempt_from_debugfs(const char *line, char *mode, size_t len)
{
	/* "none voluntary (full) lazy": the current model is the one in parentheses */
	const char *a = strchr(line, '('), *b = a ? strchr(a, ')') : NULL;
	if (!a || !b || b - a - 1 <= 0 || (size_t)(b - a - 1) >= len)
		return false;
	memcpy(mode, a + 1, (size_t)(b - a - 1));
	mode[b - a - 1] = '\0';
	return mode_name_ok(mode);
}

bool rtf_env_preempt_from_cmdline(const char *cmdline, char *mode, size_t len)
{
	/* the last preempt=MODE before a lone "--" (what follows it goes to init) wins,
	 * as in the kernel's own parsing */
	bool found = false;
	for (const char *p = cmdline; *p;) {
		while (*p == ' ' || *p == '\t' || *p == '\n')
			p++;
		size_t n = strcspn(p, " \t\n");
		if (n == 2 && !strncmp(p, "--", 2))
			break;
		char m[16];
		if (n > 8 && n - 8 < sizeof(m) && !strncmp(p, "preempt=", 8)) {
			memcpy(m, p + 8, n - 8);
			m[n - 8] = '\0';
			if (mode_name_ok(m)) {
				snprintf(mode, len, "%s", m);
				found = true;
			}
		}
		p += n;
	}
	return found;
}

bool rtf_env_preempt_from_config(const char *line, char *mode, size_t len)
{
	/* the build's model: exactly one of these is =y (CONFIG_PREEMPT_DYNAMIC,
	 * _BUILD, _COUNT, _RCU, CONFIG_PREEMPTION are not models) */
	static const char *const map[][2] = {
		{ "CONFIG_PREEMPT_NONE=y", "none" },	{ "CONFIG_PREEMPT_VOLUNTARY=y", "voluntary" },
		{ "CONFIG_PREEMPT=y", "full" },		{ "CONFIG_PREEMPT_LAZY=y", "lazy" },
		{ "CONFIG_PREEMPT_RT=y", "rt" },
	};
	size_t n = strcspn(line, "\r\n");
	for (size_t i = 0; i < sizeof(map) / sizeof(map[0]); i++)
		if (strlen(map[i][0]) == n && !strncmp(line, map[i][0], n)) {
			snprintf(mode, len, "%s", map[i][1]);
			return true;
		}
	return false;
}

/* The build's model from /boot/config-RELEASE, else /proc/config.gz (with zlib). */
static bool preempt_from_build(const char *release, char *mode, size_t len)
{
	char path[160], line[256];
	snprintf(path, sizeof(path), "/boot/config-%s", release);
	FILE *f = fopen(path, "r");
	bool found = false;
	if (f) {
		while (!found && fgets(line, sizeof(line), f))
			found = rtf_env_preempt_from_config(line, mode, len);
		fclose(f);
		if (found)
			return true;
	}
#if RTF_HAVE_ZLIB
	gzFile z = gzopen("/proc/config.gz", "rb");
	if (z) {
		while (!found && gzgets(z, line, (int)sizeof(line)))
			found = rtf_env_preempt_from_config(line, mode, len);
		gzclose(z);
	}
#endif
	return found;
}

/* The model the kernel runs with now, and where that was read. A PREEMPT_DYNAMIC
 * kernel switches at boot (preempt=) or at run time (debugfs); the others are what
 * they were built as. */
static void preempt_mode(struct rtf_env *e, const struct utsname *u)
{
	char m[16] = "", line[4096]; /* a whole command line (2048 bytes at most on x86) */
	const char *from = "unknown";
	bool dyn = strstr(u->version, "PREEMPT_DYNAMIC") != NULL;
	if (read_i64("/sys/kernel/realtime") == 1 || strstr(u->version, "PREEMPT_RT")) {
		snprintf(m, sizeof(m), "rt");
		from = "kernel version";
	} else if (dyn && read_line("/sys/kernel/debug/sched/preempt", line, sizeof(line)) &&
		   rtf_env_preempt_from_debugfs(line, m, sizeof(m))) {
		from = "debugfs sched/preempt";
	} else if (dyn && read_line("/proc/cmdline", line, sizeof(line)) &&
		   rtf_env_preempt_from_cmdline(line, m, sizeof(m))) {
		from = "kernel command line";
	} else if (preempt_from_build(u->release, m, sizeof(m))) {
		from = "kernel config"; /* for a dynamic kernel: its default, not overridden */
	} else if (!dyn && strstr(u->version, "PREEMPT")) {
		snprintf(m, sizeof(m), "full");
		from = "kernel version";
	} else {
		snprintf(m, sizeof(m), "unknown");
	}
	snprintf(e->preempt_mode, sizeof(e->preempt_mode), "%s", m);
	snprintf(e->preempt_from, sizeof(e->preempt_from), "%s", from);
}

void rtf_env_capture(struct rtf_env *e, const cpu_set_t *run_cpus)
{
	memset(e, 0, sizeof(*e));
	long ncpu = sysconf(_SC_NPROCESSORS_CONF);
	CPU_ZERO(&e->cpus);
	if (run_cpus && CPU_COUNT(run_cpus) > 0)
		e->cpus = *run_cpus;
	else
		for (long c = 0; c < ncpu && c < CPU_SETSIZE; c++)
			CPU_SET(c, &e->cpus);
	struct utsname u;
	if (uname(&u) == 0) {
		snprintf(e->kernel, sizeof(e->kernel), "%s", u.release);
		if (read_i64("/sys/kernel/realtime") == 1 || strstr(u.version, "PREEMPT_RT"))
			snprintf(e->preempt, sizeof(e->preempt), "PREEMPT_RT");
		else if (strstr(u.version, "PREEMPT_DYNAMIC"))
			snprintf(e->preempt, sizeof(e->preempt), "PREEMPT_DYNAMIC");
		else if (strstr(u.version, "PREEMPT"))
			snprintf(e->preempt, sizeof(e->preempt), "PREEMPT");
		else
			snprintf(e->preempt, sizeof(e->preempt), "none");
		preempt_mode(e, &u);
	} else {
		snprintf(e->kernel, sizeof(e->kernel), "unknown");
		snprintf(e->preempt, sizeof(e->preempt), "unknown");
		snprintf(e->preempt_mode, sizeof(e->preempt_mode), "unknown");
		snprintf(e->preempt_from, sizeof(e->preempt_from), "unknown");
	}
	e->rt_runtime_us = read_i64("/proc/sys/kernel/sched_rt_runtime_us");
	e->rt_period_us = read_i64("/proc/sys/kernel/sched_rt_period_us");
	char first[32] = "", other[32] = "";
	for (long c = 0; c < ncpu && c < CPU_SETSIZE; c++) {
		if (!CPU_ISSET(c, &e->cpus))
			continue;
		char p[96], g[32];
		snprintf(p, sizeof(p), "/sys/devices/system/cpu/cpu%ld/cpufreq/scaling_governor", c);
		if (!read_line(p, g, sizeof(g)))
			snprintf(g, sizeof(g), "none");
		if (!first[0])
			snprintf(first, sizeof(first), "%s", g);
		else if (strcmp(first, g) != 0 && !other[0])
			snprintf(other, sizeof(other), "%s", g);
	}
	if (other[0])
		snprintf(e->governor, sizeof(e->governor), "mixed: %s,%s", first, other);
	else
		snprintf(e->governor, sizeof(e->governor), "%s", first[0] ? first : "none");
	e->smt = (int)read_i64("/sys/devices/system/cpu/smt/active");
	if (!read_line("/sys/devices/system/cpu/isolated", e->isolcpus, sizeof(e->isolcpus)))
		snprintf(e->isolcpus, sizeof(e->isolcpus), "unknown");
	if (!read_line("/sys/devices/system/cpu/nohz_full", e->nohz_full, sizeof(e->nohz_full)))
		snprintf(e->nohz_full, sizeof(e->nohz_full), "unknown");
	/* virtualization: the hypervisor CPU flag, then the vendor strings */
	snprintf(e->virt, sizeof(e->virt), "none");
	FILE *f = fopen("/proc/cpuinfo", "r");
	char line[4096];
	bool hyp = false;
	while (f && fgets(line, sizeof(line), f))
		if (strncmp(line, "flags", 5) == 0) {
			hyp = strstr(line, " hypervisor") != NULL;
			break;
		}
	if (f)
		fclose(f);
	if (hyp) {
		char v[64] = "";
		if (!read_line("/sys/hypervisor/type", v, sizeof(v)) || !v[0])
			read_line("/sys/class/dmi/id/sys_vendor", v, sizeof(v));
		for (char *p = v; *p; p++)
			*p = (char)tolower((unsigned char)*p);
		const char *name = strstr(v, "qemu") || strstr(v, "kvm") ? "kvm"
				   : strstr(v, "vmware")                 ? "vmware"
				   : strstr(v, "microsoft")              ? "hyperv"
				   : strstr(v, "xen")                    ? "xen"
				   : strstr(v, "amazon")                 ? "amazon"
				   : strstr(v, "google")                 ? "google"
									 : "hypervisor";
		snprintf(e->virt, sizeof(e->virt), "%s", name);
	}
	e->steal0_ticks = steal_ticks(&e->cpus);
	e->steal_ns = -1;
}

void rtf_env_sample_rt(struct rtf_env *e)
{
	pid_t self = getpid();
	DIR *d = opendir("/proc");
	struct dirent *de;
	while (d && (de = readdir(d))) {
		if (!isdigit((unsigned char)de->d_name[0]))
			continue;
		pid_t pid = (pid_t)atoi(de->d_name);
		if (pid == self)
			continue;
		char p[64];
		snprintf(p, sizeof(p), "/proc/%d/task", (int)pid);
		DIR *td = opendir(p);
		struct dirent *te;
		while (td && (te = readdir(td))) {
			if (!isdigit((unsigned char)te->d_name[0]))
				continue;
			pid_t tid = (pid_t)atoi(te->d_name);
			int pol = sched_getscheduler(tid);
			if (pol != SCHED_FIFO && pol != SCHED_RR && pol != SCHED_DEADLINE)
				continue;
			cpu_set_t aff;
			if (sched_getaffinity(tid, sizeof(aff), &aff) == 0) {
				cpu_set_t both;
				CPU_AND(&both, &aff, &e->cpus);
				if (CPU_COUNT(&both) == 0)
					continue;
			}
			char cp[96], comm[20];
			snprintf(cp, sizeof(cp), "/proc/%d/task/%d/comm", (int)pid, (int)tid);
			if (!read_line(cp, comm, sizeof(comm)))
				continue;
			/* per-CPU kernel threads (migration/N, ...) belong to the kernel */
			char st[128];
			snprintf(cp, sizeof(cp), "/proc/%d/stat", (int)pid);
			if (read_line(cp, st, sizeof(st))) {
				const char *rp = strrchr(st, ')');
				int ppid = -1;
				if (rp && sscanf(rp + 2, "%*c %d", &ppid) == 1 && (ppid == 2 || pid == 2))
					continue;
			}
			bool dup = false;
			for (unsigned i = 0; i < e->n_rt; i++)
				dup |= e->rt[i].tid == tid;
			if (dup)
				continue;
			if (e->n_rt == RTF_ENV_MAX_RT) {
				e->rt_more = true;
				continue;
			}
			struct sched_param sp = { 0 };
			sched_getparam(tid, &sp);
			struct rtf_env_rt *r = &e->rt[e->n_rt++];
			r->pid = pid;
			r->tid = tid;
			r->policy = pol;
			r->priority = sp.sched_priority;
			snprintf(r->comm, sizeof(r->comm), "%s", comm);
		}
		if (td)
			closedir(td);
	}
	if (d)
		closedir(d);
}

static const char *pol_name(int p)
{
	return p == SCHED_FIFO ? "SCHED_FIFO" : p == SCHED_RR ? "SCHED_RR" : "SCHED_DEADLINE";
}

void rtf_env_write_json(const struct rtf_env *e, FILE *out)
{
	fputc('{', out);
	rtf_env_write_members(e, out);
	fputc('}', out);
}

void rtf_env_write_members(const struct rtf_env *e, FILE *out)
{
	fprintf(out, "\"kernel_release\":");
	rtf_json_str(out, e->kernel);
	fprintf(out, ",\"preemption\":");
	rtf_json_str(out, e->preempt);
	fprintf(out, ",\"preempt_mode\":");
	rtf_json_str(out, e->preempt_mode);
	fprintf(out, ",\"preempt_mode_from\":");
	rtf_json_str(out, e->preempt_from);
	fprintf(out, ",\"sched_rt_runtime_us\":%lld,\"sched_rt_period_us\":%lld,\"governor\":",
		(long long)e->rt_runtime_us, (long long)e->rt_period_us);
	rtf_json_str(out, e->governor);
	fprintf(out, ",\"smt\":%s,\"isolcpus\":", e->smt < 0 ? "null" : e->smt ? "true" : "false");
	rtf_json_str(out, e->isolcpus);
	fprintf(out, ",\"nohz_full\":");
	rtf_json_str(out, e->nohz_full);
	fprintf(out, ",\"virtualization\":");
	rtf_json_str(out, e->virt);
	fprintf(out, ",\"steal_ns\":");
	if (e->steal_ns >= 0)
		fprintf(out, "%lld", (long long)e->steal_ns);
	else
		fputs("null", out);
	fprintf(out, ",\"foreign_rt_threads\":[");
	for (unsigned i = 0; i < e->n_rt; i++) {
		fprintf(out, "%s{\"comm\":", i ? "," : "");
		rtf_json_str(out, e->rt[i].comm);
		fprintf(out, ",\"pid\":%d,\"tid\":%d,\"policy\":\"%s\",\"priority\":%d}",
			(int)e->rt[i].pid, (int)e->rt[i].tid, pol_name(e->rt[i].policy),
			e->rt[i].priority);
	}
	fprintf(out, "],\"foreign_rt_threads_truncated\":%s", e->rt_more ? "true" : "false");
}

void rtf_env_warnings(const struct rtf_env *e, double util, char *buf, size_t len)
{
	size_t n = 0;
	buf[0] = '\0';
	if (e->n_rt > 0 && n < len) {
		const struct rtf_env_rt *r = &e->rt[0];
		n += (size_t)snprintf(buf + n, len - n,
				      "%u real-time thread%s of other processes on the run's CPUs "
				      "(e.g. %s %d %s %d)",
				      e->n_rt, e->n_rt == 1 ? "" : "s", r->comm, (int)r->pid,
				      pol_name(r->policy), r->priority);
	}
	if (e->rt_runtime_us >= 0 && e->rt_period_us > 0 && n < len) {
		double cap = (double)e->rt_runtime_us / (double)e->rt_period_us;
		if (util > cap)
			n += (size_t)snprintf(buf + n, len - n,
					      "%sreal-time utilization %.2f per CPU exceeds the "
					      "kernel's throttling limit %.2f (sched_rt_runtime_us %lld "
					      "/ sched_rt_period_us %lld)",
					      n ? "; " : "", util, cap, (long long)e->rt_runtime_us,
					      (long long)e->rt_period_us);
	}
	if (strcmp(e->governor, "performance") != 0 && strcmp(e->governor, "none") != 0 &&
	    n < len)
		snprintf(buf + n, len - n, "%sCPU frequency governor '%s' (not performance)",
			 n ? "; " : "", e->governor);
}
