/* test_rundir.c - the run-directory writer (framework/runtime/rundir.c): modes, symlinks,
 * tmp + rename, refusal of an existing directory, --force semantics, the lock, and
 * write errors leaving nothing that looks complete. */
#include <errno.h>
#include <math.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rtf_config.h"
#include "rtf_multirun.h"
#include "run_priv.h"
#include "rtf_rundir.h"
#include "rtf_simrun.h"
#include "rtf_test.h"

static char *path_in(const char *name)
{
	static char buf[8][PATH_MAX];
	static int i;
	char *p = buf[i++ % 8];
	snprintf(p, PATH_MAX, "%s/%s", rtf_test_tmpdir(), name);
	return p;
}

static void write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	RTF_ASSERT(f != NULL);
	fputs(text, f);
	fclose(f);
}

static char *read_file(const char *path)
{
	static char buf[4096];
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	size_t n = fread(buf, 1, sizeof(buf) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

static int mode_of(const char *path)
{
	struct stat st;
	if (lstat(path, &st) < 0)
		return -1;
	return (int)(st.st_mode & 07777);
}

static bool exists(const char *path)
{
	struct stat st;
	return lstat(path, &st) == 0;
}

RTF_TEST(default_path_has_name_and_utc_stamp)
{
	char p[PATH_MAX];
	RTF_EQ_INT(rtf_rundir_default_path(p, sizeof(p), "mixed rm/1"), 0);
	RTF_ASSERT(strncmp(p, "runs/mixed_rm_1-", 16) == 0);
	/* runs/<name>-YYYYmmddTHHMMSSZ */
	const char *stamp = p + 16;
	RTF_EQ_INT(strlen(stamp), 16);
	RTF_EQ_INT(stamp[8], 'T');
	RTF_EQ_INT(stamp[15], 'Z');
	RTF_EQ_INT(rtf_rundir_default_path(p, sizeof(p), "..") , 0);
	RTF_ASSERT(strncmp(p, "runs/_.", 7) == 0); /* never "runs/..-" */
}

RTF_TEST(modes_are_0644_and_0755_whatever_the_umask)
{
	umask(077);
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("modes/a/b");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	RTF_ASSERT(rd.created);
	RTF_EQ_INT(mode_of(dir), 0755);
	RTF_EQ_INT(mode_of(path_in("modes/a")), 0755);
	FILE *f = rtf_rundir_fopen(&rd, "instances.csv", &d);
	RTF_ASSERT(f != NULL);
	fputs("x\n", f);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "instances.csv", &d), 0);
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	RTF_EQ_INT(mode_of(p), 0644);
	char sub[PATH_MAX];
	RTF_EQ_INT(rtf_rundir_subdir(&rd, "plots", sub, sizeof(sub), &d), 0);
	RTF_EQ_INT(mode_of(sub), 0755);
	f = rtf_rundir_fopen(&rd, "plots/t.svg", &d);
	RTF_ASSERT(f != NULL);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "plots/t.svg", &d), 0);
	snprintf(p, sizeof(p), "%s/plots/t.svg", dir);
	RTF_EQ_INT(mode_of(p), 0644);
	rtf_rundir_close(&rd);
}

RTF_TEST(written_as_tmp_then_renamed)
{
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("tmp");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	FILE *f = rtf_rundir_fopen(&rd, "summary.json", &d);
	RTF_ASSERT(f != NULL);
	fputs("{}\n", f);
	char fin[PATH_MAX], tmp[PATH_MAX];
	snprintf(fin, sizeof(fin), "%s/summary.json", dir);
	snprintf(tmp, sizeof(tmp), "%s/summary.json.tmp", dir);
	RTF_ASSERT(!exists(fin)); /* not under its final name while being written */
	RTF_ASSERT(exists(tmp));
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "summary.json", &d), 0);
	RTF_ASSERT(exists(fin));
	RTF_ASSERT(!exists(tmp));
	RTF_EQ_STR(read_file(fin), "{}\n");
	/* abort leaves nothing */
	f = rtf_rundir_fopen(&rd, "instances.csv", &d);
	RTF_ASSERT(f != NULL);
	rtf_rundir_abort(&rd, f, "instances.csv");
	snprintf(fin, sizeof(fin), "%s/instances.csv", dir);
	snprintf(tmp, sizeof(tmp), "%s/instances.csv.tmp", dir);
	RTF_ASSERT(!exists(fin));
	RTF_ASSERT(!exists(tmp));
	rtf_rundir_close(&rd);
}

RTF_TEST(symlinks_inside_are_never_followed)
{
	char *victim = path_in("victim.txt");
	write_file(victim, "precious\n");
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("sym");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	char l1[PATH_MAX], l2[PATH_MAX], l3[PATH_MAX];
	snprintf(l1, sizeof(l1), "%s/instances.csv.tmp", dir); /* planted tmp name */
	snprintf(l2, sizeof(l2), "%s/summary.json", dir);      /* planted final name */
	snprintf(l3, sizeof(l3), "%s/plots", dir);             /* planted subdirectory */
	RTF_EQ_INT(symlink(victim, l1), 0);
	RTF_EQ_INT(symlink(victim, l2), 0);
	RTF_EQ_INT(symlink(rtf_test_tmpdir(), l3), 0);

	FILE *f = rtf_rundir_fopen(&rd, "instances.csv", &d);
	RTF_ASSERT(f != NULL);
	fputs("mine\n", f);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "instances.csv", &d), 0);
	f = rtf_rundir_fopen(&rd, "summary.json", &d);
	RTF_ASSERT(f != NULL);
	fputs("{}\n", f);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "summary.json", &d), 0);
	RTF_EQ_STR(read_file(victim), "precious\n");
	struct stat st;
	RTF_EQ_INT(lstat(l2, &st), 0);
	RTF_ASSERT(S_ISREG(st.st_mode)); /* the link was replaced, its target untouched */
	/* a symlinked subdirectory is refused, nothing written through it */
	d.msg[0] = '\0';
	f = rtf_rundir_fopen(&rd, "plots/x.svg", &d);
	RTF_ASSERT(f == NULL);
	RTF_HAS_STR(d.msg, "symbolic link");
	RTF_ASSERT(!exists(path_in("x.svg.tmp")));
	rtf_rundir_close(&rd);
}

RTF_TEST(symlinked_output_dir_is_refused_even_with_force)
{
	char *real = path_in("realdir");
	RTF_EQ_INT(mkdir(real, 0755), 0);
	char *link = path_in("linkdir");
	RTF_EQ_INT(symlink(real, link), 0);
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	RTF_ASSERT(rtf_rundir_create(&rd, link, true, &d) < 0);
	RTF_HAS_STR(d.msg, "symbolic link");
}

RTF_TEST(existing_dir_refused_without_force)
{
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("exists");
	RTF_EQ_INT(mkdir(dir, 0755), 0);
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), RTF_E_EXISTS);
	RTF_HAS_STR(d.msg, "exists");
	RTF_HAS_STR(d.msg, "--force");
	RTF_EQ_INT(rd.fd, -1);
}

RTF_TEST(force_replaces_only_rtframes_own_files)
{
	char *dir = path_in("force");
	RTF_EQ_INT(mkdir(dir, 0755), 0);
	char p[PATH_MAX];
	const char *own[] = { "summary.json", "instances.csv", "config.yaml", "instances.csv.tmp" };
	for (size_t i = 0; i < 4; i++) {
		snprintf(p, sizeof(p), "%s/%s", dir, own[i]);
		write_file(p, i == 0 ? "{\"file_version\":1}\n" : "old\n"); /* rtframe's summary */
	}
	snprintf(p, sizeof(p), "%s/trace", dir);
	RTF_EQ_INT(mkdir(p, 0755), 0);
	snprintf(p, sizeof(p), "%s/trace/old-channel", dir);
	write_file(p, "old\n");
	snprintf(p, sizeof(p), "%s/notes.txt", dir);
	write_file(p, "the user's\n");
	/* a symlink named like rtframe's subdirectory: only the link goes */
	char *keep = path_in("keepme");
	RTF_EQ_INT(mkdir(keep, 0755), 0);
	char kf[PATH_MAX];
	snprintf(kf, sizeof(kf), "%s/file", keep);
	write_file(kf, "keep\n");
	snprintf(p, sizeof(p), "%s/plots", dir);
	RTF_EQ_INT(symlink(keep, p), 0);

	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, true, &d), 0);
	RTF_ASSERT(!rd.created);
	for (size_t i = 0; i < 4; i++) {
		snprintf(p, sizeof(p), "%s/%s", dir, own[i]);
		RTF_ASSERT(!exists(p));
	}
	snprintf(p, sizeof(p), "%s/trace", dir);
	RTF_ASSERT(!exists(p));
	snprintf(p, sizeof(p), "%s/plots", dir);
	RTF_ASSERT(!exists(p));
	RTF_EQ_STR(read_file(kf), "keep\n");
	snprintf(p, sizeof(p), "%s/notes.txt", dir);
	RTF_EQ_STR(read_file(p), "the user's\n");
	rtf_rundir_close(&rd);
}

RTF_TEST(second_writer_is_locked_out)
{
	struct rtf_rundir a, b;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("locked");
	RTF_EQ_INT(rtf_rundir_create(&a, dir, false, &d), 0);
	RTF_ASSERT(rtf_rundir_create(&b, dir, true, &d) < 0);
	RTF_HAS_STR(d.msg, "in use by another rtframe");
	rtf_rundir_close(&a);
	d.msg[0] = '\0';
	RTF_EQ_INT(rtf_rundir_create(&b, dir, true, &d), 0);
	rtf_rundir_close(&b);
}

RTF_TEST(write_error_leaves_nothing_complete)
{
	/* a file-size limit makes the writes fail like a full disk would */
	signal(SIGXFSZ, SIG_IGN);
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("full");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	struct rlimit rl = { 4096, 4096 };
	RTF_EQ_INT(setrlimit(RLIMIT_FSIZE, &rl), 0);
	FILE *f = rtf_rundir_fopen(&rd, "instances.csv", &d);
	RTF_ASSERT(f != NULL);
	for (int i = 0; i < 2000; i++)
		fputs("a line of records that will not fit\n", f);
	int rc = rtf_rundir_commit(&rd, f, "instances.csv", &d);
	RTF_ASSERT(rc < 0);
	RTF_HAS_STR(d.msg, "instances.csv");
	RTF_HAS_STR(d.msg, "cannot write");
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	RTF_ASSERT(!exists(p));
	snprintf(p, sizeof(p), "%s/instances.csv.tmp", dir);
	RTF_ASSERT(!exists(p));
	rtf_rundir_close(&rd);
}

RTF_TEST(bad_names_are_refused)
{
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_rundir_create(&rd, path_in("names"), false, &d), 0);
	const char *bad[] = { "", "/etc/passwd", "../x", "a/../../x", "a//b", "." };
	for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		d.msg[0] = '\0';
		FILE *f = rtf_rundir_fopen(&rd, bad[i], &d);
		if (f)
			rtf_test_fail(__FILE__, __LINE__, "name '%s' was accepted", bad[i]);
		RTF_ASSERT(d.msg[0] != '\0');
	}
	rtf_rundir_close(&rd);
}

RTF_TEST(discard_removes_what_it_created)
{
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("discard");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	FILE *f = rtf_rundir_fopen(&rd, "config.yaml", &d);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "config.yaml", &d), 0);
	RTF_EQ_INT(rtf_rundir_discard(&rd), 0);
	RTF_ASSERT(!exists(dir));
	/* a reused (--force) directory stays, with the user's files */
	RTF_EQ_INT(mkdir(dir, 0755), 0);
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/" RTF_RUNDIR_MARKER, dir);
	write_file(p, "x");
	snprintf(p, sizeof(p), "%s/mine", dir);
	write_file(p, "x");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, true, &d), 0);
	f = rtf_rundir_fopen(&rd, "config.yaml", &d);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "config.yaml", &d), 0);
	RTF_EQ_INT(rtf_rundir_discard(&rd), 0);
	RTF_ASSERT(exists(p));
	snprintf(p, sizeof(p), "%s/config.yaml", dir);
	RTF_ASSERT(!exists(p));
}

RTF_TEST(force_refuses_a_directory_that_is_not_a_run)
{
	/* a directory with a trace/, plots/ and config.yaml of someone else's: --force
	 * must not delete them */
	char *dir = path_in("notarun");
	char p[PATH_MAX];
	RTF_EQ_INT(mkdir(dir, 0755), 0);
	snprintf(p, sizeof(p), "%s/trace", dir);
	RTF_EQ_INT(mkdir(p, 0755), 0);
	snprintf(p, sizeof(p), "%s/trace/data", dir);
	write_file(p, "precious\n");
	snprintf(p, sizeof(p), "%s/config.yaml", dir);
	write_file(p, "mine: 1\n");
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	write_file(p, "{\"not\": \"rtframe\"}\n");
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, true, &d), RTF_E_EXISTS);
	RTF_HAS_STR(d.msg, "not an rtframe run directory");
	RTF_HAS_STR(d.msg, dir);
	RTF_EQ_INT(rd.fd, -1);
	snprintf(p, sizeof(p), "%s/trace/data", dir);
	RTF_EQ_STR(read_file(p), "precious\n");
	snprintf(p, sizeof(p), "%s/config.yaml", dir);
	RTF_EQ_STR(read_file(p), "mine: 1\n");
	/* an empty directory, or one rtframe created (its marker), is fine */
	char *empty = path_in("emptydir");
	RTF_EQ_INT(mkdir(empty, 0755), 0);
	RTF_EQ_INT(rtf_rundir_create(&rd, empty, true, &d), 0);
	rtf_rundir_close(&rd);
	snprintf(p, sizeof(p), "%s/" RTF_RUNDIR_MARKER, empty);
	RTF_ASSERT(exists(p));
}

static void make_run(const char *dir, const char *tag)
{
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, true, &d), 0);
	const char *names[] = { "instances.csv", "config.yaml", "summary.json" };
	for (int i = 0; i < 3; i++) {
		FILE *f = rtf_rundir_fopen(&rd, names[i], &d);
		RTF_ASSERT(f != NULL);
		fprintf(f, i == 2 ? "{\"file_version\":1,\"tag\":\"%s\"}\n" : "%s\n", tag);
		RTF_EQ_INT(rtf_rundir_commit(&rd, f, names[i], &d), 0);
	}
	char sub[PATH_MAX];
	RTF_EQ_INT(rtf_rundir_subdir(&rd, "trace", sub, sizeof(sub), &d), 0);
	rtf_rundir_close(&rd);
}

RTF_TEST(a_refused_or_failed_start_leaves_the_old_run_as_it_was)
{
	char *dir = path_in("prev");
	char p[PATH_MAX];
	make_run(dir, "old");
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	char want[4096];
	snprintf(want, sizeof(want), "%s", read_file(p));
	/* refused after the directory was opened: discard puts the old run back */
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, true, &d), 0);
	FILE *f = rtf_rundir_fopen(&rd, "config.yaml", &d);
	RTF_EQ_INT(rtf_rundir_commit(&rd, f, "config.yaml", &d), 0);
	rtf_rundir_discard(&rd);
	RTF_EQ_STR(read_file(p), want);
	snprintf(p, sizeof(p), "%s/config.yaml", dir);
	RTF_EQ_STR(read_file(p), "old\n");
	snprintf(p, sizeof(p), "%s/trace", dir);
	RTF_ASSERT(exists(p));
	snprintf(p, sizeof(p), "%s/" RTF_RUNDIR_OLD, dir);
	RTF_ASSERT(!exists(p));
	/* closed with nothing written: the same */
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, true, &d), 0);
	rtf_rundir_close(&rd);
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	RTF_EQ_STR(read_file(p), want);
	/* a new run that wrote its files replaces the old one */
	make_run(dir, "new");
	RTF_HAS_STR(read_file(p), "\"new\"");
	snprintf(p, sizeof(p), "%s/" RTF_RUNDIR_OLD, dir);
	RTF_ASSERT(!exists(p));
}

RTF_TEST(cli_force_with_a_rejected_input_keeps_the_previous_run)
{
	char *dir = path_in("prevcli");
	char cmd[8192], out[8192], p[PATH_MAX];
	snprintf(cmd, sizeof(cmd), "cd '%s' && '%s' simulate configs/paper.yaml --out '%s' --quiet",
		 getenv("RTF_SOURCE_ROOT"), rtf_test_rtframe(), dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	char *before = strdup(read_file(p));
	snprintf(cmd, sizeof(cmd), "cd '%s' && '%s' run configs/overload.yaml --out '%s' --force "
		 "--duration 100ms --set tasks.hog.load.memory=100GiB", getenv("RTF_SOURCE_ROOT"),
		 rtf_test_rtframe(), dir);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_EQ_STR(read_file(p), before);
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	RTF_ASSERT(exists(p));
	free(before);
}

/* simulate makes its run directory while it simulates; bad input the simulator
 * finds (here --etm uniform on tasks without bcet) still leaves no directory, and
 * with --force the previous run as it was. */
RTF_TEST(cli_simulate_bad_input_leaves_no_directory_and_the_previous_run)
{
	char *fresh = path_in("simbad-new"), *prev = path_in("simbad-prev");
	char cmd[8192], out[8192], p[PATH_MAX];
	snprintf(cmd, sizeof(cmd), "cd '%s' && '%s' simulate configs/mixed-rm.yaml --out '%s' "
		 "--etm uniform --quiet", getenv("RTF_SOURCE_ROOT"), rtf_test_rtframe(), fresh);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_HAS_STR(out, "needs bcet");
	RTF_ASSERT(!exists(fresh));
	snprintf(cmd, sizeof(cmd), "cd '%s' && '%s' simulate configs/mixed-rm.yaml --out '%s' --quiet",
		 getenv("RTF_SOURCE_ROOT"), rtf_test_rtframe(), prev);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 0);
	snprintf(p, sizeof(p), "%s/summary.json", prev);
	char *before = strdup(read_file(p));
	snprintf(cmd, sizeof(cmd), "cd '%s' && '%s' simulate configs/mixed-rm.yaml --out '%s' "
		 "--force --etm uniform --quiet", getenv("RTF_SOURCE_ROOT"), rtf_test_rtframe(),
		 prev);
	RTF_EQ_INT(rtf_test_run(cmd, out, sizeof(out)), 2);
	RTF_EQ_STR(read_file(p), before);
	const char *kept[] = { "instances.csv", "config.yaml" };
	for (size_t i = 0; i < 2; i++) {
		snprintf(p, sizeof(p), "%s/%s", prev, kept[i]);
		RTF_ASSERT(exists(p));
	}
	snprintf(p, sizeof(p), "%s/" RTF_RUNDIR_OLD, prev);
	RTF_ASSERT(!exists(p));
	free(before);
}

/* The tables' times (compare, sweep): beyond int64 ns (a pWCET of an unbounded tail,
 * 1e25 ns) in seconds, not the wrapped -9223372037s; no value "-". */
RTF_TEST(multirun_times_beyond_int64_ns)
{
	char b[32];
	RTF_EQ_STR(rtf_mr_human(1e25, b, sizeof(b)), "1e+16s");
	RTF_EQ_STR(rtf_mr_human(1500.0, b, sizeof(b)), "1.50us");
	RTF_EQ_STR(rtf_mr_human(NAN, b, sizeof(b)), "-");
}

/* A simulation large enough (80000 jobs) that rtf_simrun_write writes its
 * instances.csv on a thread, flushed by a second one, while it computes the
 * summary: the result in dir. */
static void sim_large(struct rtf_simrun *sr, struct rtf_taskset **set)
{
	char *yaml = path_in("large.yaml");
	write_file(yaml, "name: large\nduration: 40s\nscheduler: rm\ntasks:\n"
		   "  - {name: fast, kind: load, period: 1ms, wcet: 100us, load: {exec: 1us}}\n"
		   "  - {name: slow, kind: load, period: 1ms, wcet: 300us, load: {exec: 1us}}\n");
	struct rtf_diag d = { .msg = "" };
	RTF_EQ_INT(rtf_config_load(yaml, NULL, 0, set, &d), 0);
	const struct rtf_sched_ops *ops = NULL;
	RTF_EQ_INT(rtf_simrun_assign(*set, 10, 89, &ops, &d), 0);
	rtf_simrun_init(sr);
	struct rtf_sim_opts so = { .seed = 1 };
	RTF_EQ_INT(rtf_simrun_exec(sr, *set, ops, &so, &d), 0);
	RTF_EQ_INT(sr->rs.n, 80000);
}

/* Its instances.csv is byte for byte the one-piece writer's, and complete. */
RTF_TEST(large_simulation_csv_is_the_writers_bytes)
{
	struct rtf_simrun sr;
	struct rtf_taskset *set = NULL;
	sim_large(&sr, &set);
	char *want = NULL;
	size_t want_len = 0;
	FILE *m = open_memstream(&want, &want_len);
	RTF_ASSERT(m != NULL);
	RTF_EQ_INT(rtf_recset_write_csv(&sr.rs, m), 0);
	RTF_EQ_INT(fclose(m), 0);
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("large");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	RTF_EQ_INT(rtf_simrun_write(&sr, &rd, set, &d), 0);
	rtf_rundir_close(&rd);
	char p[PATH_MAX];
	snprintf(p, sizeof(p), "%s/instances.csv", dir);
	FILE *f = fopen(p, "r");
	RTF_ASSERT(f != NULL);
	char *got = malloc(want_len + 1);
	RTF_ASSERT(got != NULL);
	size_t got_len = fread(got, 1, want_len + 1, f);
	fclose(f);
	RTF_EQ_INT(got_len, want_len);
	RTF_ASSERT(memcmp(got, want, want_len) == 0);
	snprintf(p, sizeof(p), "%s/summary.json", dir);
	RTF_HAS_STR(read_file(p), "\"mode\":\"simulate\"");
	free(got);
	free(want);
	rtf_simrun_fini(&sr);
	rtf_taskset_free(set);
}

/* A write error on that thread (a file-size limit, like a full disk) fails the
 * write with its message and leaves neither instances.csv nor summary.json. */
RTF_TEST(large_simulation_write_error_leaves_nothing_complete)
{
	struct rtf_simrun sr;
	struct rtf_taskset *set = NULL;
	sim_large(&sr, &set);
	signal(SIGXFSZ, SIG_IGN);
	struct rtf_rundir rd;
	struct rtf_diag d = { .msg = "" };
	char *dir = path_in("large-full");
	RTF_EQ_INT(rtf_rundir_create(&rd, dir, false, &d), 0);
	struct rlimit rl = { 1 << 20, 1 << 20 };
	RTF_EQ_INT(setrlimit(RLIMIT_FSIZE, &rl), 0);
	RTF_ASSERT(rtf_simrun_write(&sr, &rd, set, &d) < 0);
	RTF_HAS_STR(d.msg, "instances.csv: cannot write");
	rtf_rundir_close(&rd);
	const char *gone[] = { "instances.csv", "instances.csv.tmp", "summary.json",
			       "summary.json.tmp" };
	char p[PATH_MAX];
	for (size_t i = 0; i < sizeof(gone) / sizeof(gone[0]); i++) {
		snprintf(p, sizeof(p), "%s/%s", dir, gone[i]);
		if (exists(p))
			rtf_test_fail(__FILE__, __LINE__, "%s exists after the failed write",
				      gone[i]);
	}
	snprintf(p, sizeof(p), "%s/config.yaml", dir);
	RTF_ASSERT(exists(p));
	rtf_simrun_fini(&sr);
	rtf_taskset_free(set);
}

int main(int argc, char **argv)
{
	return rtf_test_main(argc, argv);
}

/* The record stream's writer (framework/runtime/stream.c) on a run made by hand: one
 * task publishing records as its thread does (record first, then the count with
 * release ordering). The flush policy: no sync before RTF_RUN_STREAM_SYNC_NS after
 * the last one, one after it once something was appended, none without new bytes;
 * the writer's first periodic fdatasync comes no earlier than that interval after
 * the file was created; every published record, with its origin stamps, is in the
 * file, each once, after stop. */
RTF_TEST(stream_writer_syncs_at_its_interval_and_keeps_every_record)
{
	const int64_t S = RTF_RUN_STREAM_SYNC_NS;
	RTF_ASSERT(!rtf__run_stream_sync_due(1000, 1000, true));
	RTF_ASSERT(!rtf__run_stream_sync_due(1000 + S - 1, 1000, true));
	RTF_ASSERT(rtf__run_stream_sync_due(1000 + S, 1000, true));
	RTF_ASSERT(!rtf__run_stream_sync_due(1000 + 10 * S, 1000, false));
	RTF_CMP_INT(S, >=, RTF_RUN_STREAM_PERIOD_NS);

	char dir[PATH_MAX];
	snprintf(dir, sizeof(dir), "%s/stream", rtf_test_tmpdir());
	RTF_EQ_INT(mkdir(dir, 0755), 0);
	int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	RTF_CMP_INT(dfd, >=, 0);
	struct rtf_task task = { .name = (char *)"t" };
	struct rtf_record rec[8];
	memset(rec, 0, sizeof(rec));
	struct run_task rt = { .task = &task, .rec = rec, .cap = 8 };
	atomic_init(&rt.n, 0);
	struct run r = { .t = &rt, .n = 1, .n_origin = 2 };
	RTF_EQ_INT(rtf_run_stream_open(&r, dfd), 0);
	RTF_EQ_INT(rtf_run_stream_start(&r), 0);
	for (int k = 0; k < 3; k++) {
		rec[k] = (struct rtf_record){ .job = k, .arrival_ns = 10 * k, .start_ns = 10 * k + 1,
					      .end_ns = 10 * k + 2, .exec_ns = 1,
					      .deadline_ns = 10 * k + 9, .wait_ns = -1,
					      .preemptions = 0, .origin_ns = { -1, k ? 10 * k - 9 : -1 } };
		atomic_store_explicit(&rt.n, (size_t)k + 1, memory_order_release);
	}
	/* structural wait: the writer's first periodic sync (the test's timeout bounds it) */
	int64_t first = -1;
	while (rtf__run_stream_syncs(&r, &first) == 0)
		usleep(20 * 1000);
	RTF_CMP_INT(first, >=, S);
	rec[3] = (struct rtf_record){ .job = 3, .arrival_ns = 30, .start_ns = 31, .end_ns = 32,
				      .exec_ns = 1, .deadline_ns = 39, .wait_ns = -1,
				      .preemptions = 0, .origin_ns = { -1, 21 } };
	atomic_store_explicit(&rt.n, 4, memory_order_release);
	RTF_EQ_INT(rtf_run_stream_stop(&r), 0); /* the last pass, synced at close */
	RTF_ASSERT(r.stream == NULL);
	close(dfd);
	char p[PATH_MAX + 32];
	snprintf(p, sizeof(p), "%s/%s", dir, RTF_RUNDIR_STREAM);
	FILE *f = fopen(p, "r");
	RTF_ASSERT(f != NULL);
	char text[1024];
	size_t n = fread(text, 1, sizeof(text) - 1, f);
	text[n] = '\0';
	fclose(f);
	RTF_EQ_STR(text, RTF_CSV_HEADER "," RTF_CSV_SCHED_COLS "," RTF_CSV_ORIGIN_COL "\n"
		   "t,0,0,1,2,1,9,0,-1,0,-1;-1\n"
		   "t,1,10,11,12,1,19,0,-1,0,-1;1\n"
		   "t,2,20,21,22,1,29,0,-1,0,-1;11\n"
		   "t,3,30,31,32,1,39,0,-1,0,-1;21\n");
}
