#!/usr/bin/env python3
"""bench/driver.py - the engine of bench/run.sh: rtframe measured against its peers.

Seven steps (bench/README.md says what each number means):
  1 release  release latency of a periodic SCHED_FIFO 80 task vs cyclictest
  2 rtapp    the same two-task set in rtframe and rt-app, SCHED_FIFO and
             SCHED_DEADLINE: wake-up latency, misses, set-up time, bad input
  3 trace    the same set traced and --no-trace; raw cost of one trace event
  4 plant    bench_plant: ns per model step, fleet jobs on 1 and 2 OpenMP threads
  5 read     events/s reading traces: rtframe vs babeltrace2 -c sink.utils.dummy
  6 sim      bench_sim (simulated jobs/s), bench_analysis (task sets/s, RTA + QPA)
  7 memory   peak RSS of `rtframe run` for the paper set and a 100-task set

Rules it keeps: both sides of a comparison run in this invocation, back to back,
interleaved (A B A B ...), with the same settings; every figure is the median of
the per-run figures; the ratio is rtframe / peer. A step that cannot run here
prints "skipped: <reason>" and the others go on. Targets are printed, never
asserted. Output: a markdown table on stdout, OUT/latest.json and OUT/latest.md.
Exit status: 0 every row has a number or a stated reason, 1 otherwise, 2 usage.

Only the Python standard library is used (python3 comes with meson).
"""
import argparse
import csv
import datetime
import glob
import json
import math
import os
import random
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

STEPS = ["release", "rtapp", "trace", "plant", "read", "sim", "memory"]
# Steps whose figures are real-time measurements: one during which another
# process ran real-time threads is repeated, up to DISTURBED_REPEATS more times in
# a full run (none in --quick), and the report says which stayed disturbed.
REALTIME_STEPS = {"release", "rtapp", "trace", "plant", "memory"}
DISTURBED_REPEATS = 2

# The two-task set of step 2, as rt-app needs it (us). bench/configs/two-task-*.yaml
# holds the same set for rtframe; check_two_task() compares them before running.
# Work per job in rt-app: the plant's 5 us as "run" (calibrated loops; rt-app's
# "runtime" spins in chunks of 32 us, far above 5 us), the load's 2 ms as "runtime"
# (a wall-clock spin: rtframe's `exec: 2ms` spins on the thread CPU clock; "run"
# loops would take longer than the SCHED_DEADLINE budget whenever the calibration is
# off, and then measure rt-app's calibration instead of its scheduling).
TWO_TASK = [
    # name, period, rt-app work event and its us, FIFO priority, DL runtime (= wcet)
    {"name": "plant", "period_us": 25000, "work": "run", "work_us": 5, "prio": 79,
     "wcet_us": 500},
    {"name": "load", "period_us": 10000, "work": "runtime", "work_us": 2000, "prio": 80,
     "wcet_us": 2500},
]


# ---------------------------------------------------------------- statistics

def pct(values, p):
    """Nearest-rank percentile (the same rule for rtframe and every peer)."""
    if not values:
        return None
    v = sorted(values)
    k = max(1, math.ceil(p / 100.0 * len(v)))
    return v[k - 1]


def lat_stats(v):
    """A run's latencies v (ns): sample count, p50, p99 and maximum."""
    return {"n": len(v), "p50": pct(v, 50), "p99": pct(v, 99), "max": max(v)}


def med(values):
    v = [x for x in values if x is not None]
    return statistics.median(v) if v else None


def ratio(a, b):
    if a is None or b is None or b == 0:
        return None
    return a / b


def median_ci(values, conf=0.90):
    """A distribution-free confidence interval for the median of values: the order
    statistics (x_(k), x_(n+1-k)) with the largest k whose coverage
    1 - 2 P(Bin(n, 1/2) < k) is at least conf (the sign test's interval; it assumes
    only independent draws). Returns (lo, hi, coverage), or None when n is too small
    for any interval to reach conf (n < 5 at 90 %)."""
    v = sorted(x for x in values if x is not None)
    n = len(v)
    best = None
    for k in range(1, n // 2 + 1):
        below = sum(math.comb(n, j) for j in range(k)) / 2.0 ** n  # P(Bin(n, 1/2) < k)
        cover = 1.0 - 2.0 * below
        if cover < conf:
            break
        best = (v[k - 1], v[n - k], cover)
    return best


def paired_verdict(pairs, conf=0.90):
    """Per-pair ratios a_i / b_i of runs measured back to back (the host's state drifts
    between minutes, not within a pair): ratio_verdict of them against 1.0."""
    return ratio_verdict([a / b for a, b in pairs if a is not None and b], 1.0, conf)


def ratio_verdict(r, ref, conf=0.90, what="ratio"):
    """A text for the report on per-pair ratios r: their median, its confidence
    interval (median_ci) and whether the interval settles the comparison with ref;
    and the median itself. (None, None) without ratios."""
    r = [x for x in r if x is not None]
    if not r:
        return None, None
    m = statistics.median(r)
    ci = median_ci(r, conf)
    if ci is None:
        return "per-pair %s median %.2f over %d pair(s), too few for an interval" % (
            what, m, len(r)), m
    lo, hi, cover = ci
    verdict = ("below %.1f" % ref if hi < ref else "above %.1f" % ref if lo > ref
               else "spans %.1f: within run-to-run noise" % ref)
    return "per-pair %s median %.2f, %.0f %% CI %.2f..%.2f over %d pairs: %s" % (
        what, m, 100 * cover, lo, hi, len(r), verdict), m


# ---------------------------------------------------------------- processes

CHILD = {"pid": None}   # the child run() waits for: its threads are ours, not foreign


class RtMonitor(threading.Thread):
    """Samples every 0.2 s the user-space threads of other processes that run under
    SCHED_FIFO, SCHED_RR or SCHED_DEADLINE (kernel threads, which have no command
    line, are left out). On a shared machine they preempt or delay what is measured;
    each step reports what was seen while it ran, so disturbed figures are marked."""
    POLICIES = {1: "SCHED_FIFO", 2: "SCHED_RR", 6: "SCHED_DEADLINE"}

    def __init__(self):
        super().__init__(daemon=True)
        self.seen = {}          # (command, policy, priority) -> samples
        self.samples = 0
        self.busy = 0           # samples in which any such thread was seen
        self.lock = threading.Lock()
        self.stop = threading.Event()

    def sample(self):
        # the driver's own children are not foreign: the one run() waits for, and any
        # started while this scan ran (a CHILD read once, before the scan, misses a
        # short run started mid-scan, which made its own threads look foreign)
        me = os.getpid()
        found = set()
        for pid in os.listdir("/proc"):
            if not pid.isdigit() or int(pid) in (me, CHILD["pid"]):
                continue
            try:
                with open("/proc/%s/stat" % pid) as f:
                    pst = f.read()
                if int(pst[pst.rindex(")") + 2:].split()[1]) == me:
                    continue
                with open("/proc/%s/cmdline" % pid, "rb") as f:
                    cmd = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
                if not cmd:
                    continue
                for tid in os.listdir("/proc/%s/task" % pid):
                    with open("/proc/%s/task/%s/stat" % (pid, tid)) as f:
                        st = f.read()
                    fields = st[st.rindex(")") + 2:].split()
                    policy, prio = int(fields[38]), int(fields[37])
                    if policy in self.POLICIES:
                        found.add((" ".join(cmd.split()[:3])[:80], self.POLICIES[policy], prio))
            except (OSError, ValueError, IndexError):
                continue
        with self.lock:
            self.samples += 1
            self.busy += 1 if found else 0
            for k in found:
                self.seen[k] = self.seen.get(k, 0) + 1

    def run(self):
        while not self.stop.wait(0.2):
            self.sample()

    def snapshot(self):
        with self.lock:
            return self.samples, self.busy, dict(self.seen)

class Result:
    def __init__(self):
        self.rc = None
        self.start_ns = 0
        self.wall_s = 0.0
        self.maxrss_kib = 0
        self.ru_maxrss_kib = 0
        self.cpu_s = 0.0
        self.stdout = ""
        self.stderr = ""
        self.timed_out = False

    def last_err(self):
        lines = [x for x in (self.stderr + "\n" + self.stdout).splitlines() if x.strip()]
        return lines[-1].strip() if lines else "no output"


def run(cmd, work, tag, timeout=None, cwd=None, probe=None, discard_stdout=False):
    """Run cmd to completion with stdout/stderr in files under work; wall time,
    start time (CLOCK_MONOTONIC ns, the clock rtframe and rt-app log in) and the
    child's rusage (peak RSS, CPU time) from wait4. A timeout ends the child by its
    pid (SIGTERM, then SIGKILL). probe = (seconds, fn): fn(pid) is called that long
    after the start, while the child runs. discard_stdout: the child's stdout is the
    null device (opened, never named on a command line: a tool that writes FILE
    atomically would rename its temporary file over /dev/null)."""
    r = Result()
    out_p = os.path.join(work, tag + ".out")
    err_p = os.path.join(work, tag + ".err")
    with open(os.devnull if discard_stdout else out_p, "wb") as so, open(err_p, "wb") as se:
        r.start_ns = time.monotonic_ns()
        try:
            p = subprocess.Popen(cmd, stdout=so, stderr=se, stdin=subprocess.DEVNULL,
                                 cwd=cwd)
        except OSError as e:
            r.rc = 127
            r.stderr = "%s: %s" % (cmd[0], e)
            return r
        CHILD["pid"] = p.pid
        timer = None
        if timeout:
            def stop():
                r.timed_out = True
                try:
                    os.kill(p.pid, signal.SIGTERM)
                    time.sleep(5)
                    os.kill(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            timer = threading.Timer(timeout, stop)
            timer.daemon = True
            timer.start()
        ptimer = None
        if probe:
            ptimer = threading.Timer(probe[0], probe[1], args=(p.pid,))
            ptimer.daemon = True
            ptimer.start()
        hwm = {"kib": 0}
        done = threading.Event()
        hwm_thread = threading.Thread(target=poll_hwm, args=(p.pid, hwm, done), daemon=True)
        hwm_thread.start()
        _, status, ru = os.wait4(p.pid, 0)
        done.set()
        hwm_thread.join()
        CHILD["pid"] = None
        if ptimer:
            ptimer.cancel()
        end = time.monotonic_ns()
        p.returncode = os.waitstatus_to_exitcode(status)
        if timer:
            timer.cancel()
    r.rc = p.returncode
    r.wall_s = (end - r.start_ns) / 1e9
    # The peak RSS is the child's own VmHWM. wait4's ru_maxrss is not: at exec the
    # kernel keeps the hiwater mark of the address space the child had until then,
    # this Python process's (vfork'ed or forked from it), so every small child read
    # as large as the driver (about 30 MiB; a sleep(1) child of a Python that had
    # touched 200 MiB read 217 MiB).
    r.ru_maxrss_kib = ru.ru_maxrss
    r.maxrss_kib = hwm["kib"] or ru.ru_maxrss
    r.cpu_s = ru.ru_utime + ru.ru_stime
    if not discard_stdout:
        with open(out_p, "r", errors="replace") as f:
            r.stdout = f.read()
    with open(err_p, "r", errors="replace") as f:
        r.stderr = f.read()
    return r


def poll_hwm(pid, hwm, done, every_s=0.02):
    """Reads the running process's peak resident size (VmHWM, which only grows)
    every 20 ms into hwm["kib"] until done is set or the process is gone; only a
    rise in its last 20 ms can be missed."""
    path = "/proc/%d/status" % pid
    while True:
        try:
            with open(path) as f:
                for line in f:
                    if line.startswith("VmHWM:"):
                        hwm["kib"] = max(hwm["kib"], int(line.split()[1]))
                        break
        except (OSError, ValueError):
            return
        if done.wait(every_s):
            return


def top_mappings(pid, n=4):
    """The n largest mappings of a running process by resident size (KiB)."""
    sizes, name = {}, None
    try:
        with open("/proc/%d/smaps" % pid) as f:
            for line in f:
                m = re.match(r"^[0-9a-f]+-[0-9a-f]+\s+\S+\s+\S+\s+\S+\s+\d+\s*(.*)$", line)
                if m:
                    name = os.path.basename(m.group(1).strip()) or "[anonymous]"
                    name = re.sub(r"(-\d+)?( \(deleted\))?$", "", name)  # shm-ust-consumer-PID
                elif line.startswith("Rss:") and name:
                    sizes[name] = sizes.get(name, 0) + int(line.split()[1])
    except (OSError, ValueError):
        return []
    return sorted(sizes.items(), key=lambda kv: -kv[1])[:n]


def sh(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def json_lines(text):
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("{"):
            try:
                out.append(json.loads(line))
            except ValueError:
                pass
    return out


# ---------------------------------------------------------------- report model

class Step:
    def __init__(self, sid, number, title):
        self.id = sid
        self.number = number
        self.title = title
        self.rows = []
        self.settings = {}
        self.notes = []
        self.raw = {}

    def row(self, case, metric, value, unit="", peer=None, peer_value=None, target=None,
            met=None, show_ratio=True, note=None):
        rt = ratio(value, peer_value) if (show_ratio and isinstance(value, (int, float))
                                          and isinstance(peer_value, (int, float))) else None
        self.rows.append({"case": case, "metric": metric, "unit": unit, "rtframe": value,
                          "peer": peer, "peer_value": peer_value, "ratio": rt,
                          "target": target, "met": met, "skipped": None, "note": note})
        return rt

    def skip(self, case, metric, reason):
        self.rows.append({"case": case, "metric": metric, "unit": "", "rtframe": None,
                          "peer": None, "peer_value": None, "ratio": None, "target": None,
                          "met": None, "skipped": reason, "note": None})

    def as_json(self):
        return {"id": self.id, "number": self.number, "title": self.title,
                "settings": self.settings, "notes": self.notes, "rows": self.rows,
                "raw": self.raw}


def fmt(v, unit=""):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, str):
        return v
    if isinstance(v, int) and abs(v) < 100000:
        s = str(v)
    elif abs(v) >= 1e6:
        s = "%.3g M" % (v / 1e6) if unit.endswith("/s") else "%.4g" % v
    elif abs(v) >= 1e4 and unit.endswith("/s"):
        s = "%.3g k" % (v / 1e3)
    elif abs(v) >= 100:
        s = "%.0f" % v
    elif abs(v) >= 10:
        s = "%.1f" % v
    else:
        s = "%.3g" % v
    if unit:
        s = s + (unit if s.endswith(" ") else " " + unit)
    return s.replace("  ", " ")


# ---------------------------------------------------------------- the benchmark

# the seed of step 1's per-round order of sides (recorded in its settings)
RELEASE_ORDER_SEED = 1


class Bench:
    def __init__(self, a):
        self.a = a
        self.src = a.source
        self.build = a.build
        self.quick = a.quick
        self.rtframe = os.path.join(self.build, "rtframe")
        self.out = a.out or os.path.join(self.src, "bench", "results")
        self.work = tempfile.mkdtemp(prefix="rtf-bench-")
        self.steps = []
        self.root = os.geteuid() == 0
        cpus = sorted(os.sched_getaffinity(0))
        self.cpu = cpus[-1]                     # measured CPU: the last one
        self.other_cpu = cpus[0] if len(cpus) > 1 else None
        self.t_start = time.monotonic()
        self.n = 0
        self.monitor = RtMonitor()

    # -- helpers
    def cfg(self, name):
        return os.path.join(self.src, "bench", "configs", name)

    def exe(self, name):
        p = os.path.join(self.build, "bench", name)
        return p if os.access(p, os.X_OK) else None

    def tag(self, name):
        self.n += 1
        return "%03d-%s" % (self.n, name)

    def log(self, msg):
        print("bench: [%5.1fs] %s" % (time.monotonic() - self.t_start, msg), file=sys.stderr,
              flush=True)

    def rtframe_run(self, config, name, extra=(), timeout=None, probe=None):
        """rtframe run CONFIG --out WORK/name --quiet EXTRA; returns (Result, run dir)."""
        d = os.path.join(self.work, self.tag(name))
        cmd = [self.rtframe, "run", config, "--out", d, "--quiet"] + list(extra)
        r = run(cmd, self.work, os.path.basename(d), timeout=timeout, probe=probe)
        return r, d

    def cyclictest(self, ct, period, dur, errs):
        """cyclictest on the measured CPU, every sample in ns; None (and errs) if it failed."""
        cmd = [ct, "-m", "-p", "80", "-i", str(period), "-D", str(dur), "-q",
               "-a", str(self.cpu), "-v", "-N"]
        if self.other_cpu is not None:
            cmd += ["--mainaffinity=%d" % self.other_cpu]
        r = run(cmd, self.work, self.tag("cyclictest-%d" % period))
        v = [int(m.group(3)) for m in
             (re.match(r"^\s*(\d+):\s*(\d+):\s*(-?\d+)\s*$", x)
              for x in r.stdout.splitlines()) if m]
        if r.rc != 0 or not v:
            errs.append("cyclictest exit %d: %s" % (r.rc, r.last_err()))
            return None
        return v

    def release_loop(self, exe, period, dur, waker, errs):
        """bench_release_loop with release.yaml's job (exec 10 us), with or without a
        waker every 10 ms on the other CPU; latencies in ns, None (and errs) if it failed."""
        cmd = [exe, "--period", str(period), "--duration", str(dur), "--cpu", str(self.cpu),
               "--priority", "80", "--exec", "10"]
        if waker and self.other_cpu is not None:
            cmd += ["--waker-cpu", str(self.other_cpu), "--waker-period", "10"]
        r = run(cmd, self.work, self.tag("release-loop-%d%s" % (period, "-waker" if waker else "")))
        v = [int(x) for x in r.stdout.split()] if r.rc == 0 else []
        if not v:
            errs.append("bench_release_loop exit %d: %s" % (r.rc, r.last_err()))
            return None
        return v

    @staticmethod
    def instances(d):
        with open(os.path.join(d, "instances.csv"), newline="") as f:
            return [{k: (v if k == "task" else int(v)) for k, v in row.items()}
                    for row in csv.DictReader(f)]

    @staticmethod
    def summary(d):
        with open(os.path.join(d, "summary.json")) as f:
            return json.load(f)

    def new_step(self, sid, number, title):
        s = Step(sid, number, title)
        self.steps.append(s)
        self.log("step %d: %s" % (number, title))
        return s

    def wanted(self, sid):
        return not self.a.only or sid in self.a.only

    # ------------------------------------------------------------ machine
    def machine(self):
        # The CPU's name, wherever this architecture's kernel puts it: x86 (and some
        # arm64 kernels) "model name"; Raspberry Pi kernels "Model" (the board) or
        # the device tree's model; other ARM boards only "Hardware" or the
        # implementer/part numbers.
        fields = {}
        try:
            with open("/proc/cpuinfo") as f:
                cpuinfo = f.read()
            for line in cpuinfo.splitlines():
                k, sep, v = line.partition(":")
                if sep and k.strip() not in fields:
                    fields[k.strip()] = v.strip()
        except OSError:
            cpuinfo = None
        model = fields.get("model name") or fields.get("Model") or ""
        if not model:
            try:
                with open("/proc/device-tree/model", "rb") as f:
                    model = f.read().rstrip(b"\0").decode(errors="replace").strip()
            except OSError:
                pass
        if not model and "CPU part" in fields:
            model = "ARM implementer %s part %s" % (fields.get("CPU implementer", "?"),
                                                    fields["CPU part"])
        model = model or fields.get("Hardware", "")
        un = os.uname()
        virt = sh(["systemd-detect-virt"]) if shutil.which("systemd-detect-virt") else ""
        if not virt:
            if cpuinfo is None or not un.machine.startswith(("x86", "i686", "i386")):
                virt = "unknown"  # only x86 CPUs flag a hypervisor in /proc/cpuinfo
            else:
                virt = "hypervisor (cpuinfo flag)" if " hypervisor" in cpuinfo else "none"

        def read(p):
            try:
                with open(p) as f:
                    return f.read().strip()
            except OSError:
                return None
        commit = sh(["git", "-C", self.src, "rev-parse", "HEAD"])
        dirty = None
        if commit:
            dirty = subprocess.run(["git", "-C", self.src, "diff", "--quiet", "HEAD", "--"],
                                   capture_output=True).returncode != 0
        return {
            "cpu_model": model,
            "cores": os.cpu_count(),
            "cpus_usable": sorted(os.sched_getaffinity(0)),
            "kernel": "%s %s" % (un.release, un.version),
            "machine": un.machine,
            "virtualization": virt,
            "preempt_rt": read("/sys/kernel/realtime") == "1",
            "sched_rt_runtime_us": read("/proc/sys/kernel/sched_rt_runtime_us"),
            "clocksource": read("/sys/devices/system/clocksource/clocksource0/current_clocksource"),
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "commit": commit or None,
            "tree_dirty": dirty,
            "loadavg_start": read("/proc/loadavg"),
            "root": self.root,
        }

    def tools(self):
        def pkg(name):
            v = sh(["dpkg-query", "-W", "-f=${Version}", name]) if shutil.which("dpkg-query") else ""
            return v or None
        def version(text):
            m = re.search(r"(\d+\.\d+(\.\d+)?)", text or "")
            return m.group(1) if m else None
        t = {"rtframe": version(sh([self.rtframe, "--version"])),
             "cyclictest": None, "rt-app": None, "babeltrace2": None, "lttng": None}
        if shutil.which("cyclictest"):
            p = subprocess.run(["cyclictest", "--help"], capture_output=True, text=True)
            m = re.search(r"V\s*([\d.]+)", p.stdout + p.stderr)
            t["cyclictest"] = m.group(1) if m else pkg("rt-tests")
        if shutil.which("rt-app"):
            t["rt-app"] = pkg("rt-app") or "present"
        if shutil.which("babeltrace2"):
            t["babeltrace2"] = version(sh(["babeltrace2", "--version"])) or "present"
        if shutil.which("lttng"):
            t["lttng"] = version(sh(["lttng", "--version"])) or "present"
        return t

    # ------------------------------------------------------------ 1. release precision
    def step_release(self):
        s = self.new_step("release", 1, "Release precision vs cyclictest")
        # many short runs rather than a few long ones: the host's wake-up latency
        # drifts from minute to minute, and each run of a side is paired with the
        # cyclictest run measured right after it (per-pair ratios, paired_verdict)
        reps = 1 if self.quick else 8
        durs = {1000: 2, 25000: 2} if self.quick else {1000: 5, 25000: 10}
        s.settings = {"periods_us": [1000, 25000], "duration_s": durs, "reps_per_side": reps,
                      "priority": 80, "policy": "SCHED_FIFO", "cpu": self.cpu,
                      "rtframe": "bench/configs/release.yaml (load, exec 10us, fifo 80), "
                                 "traced (the default: LTTng and the kernel trace), "
                                 "untraced (--no-trace --kernel-trace off), and traced "
                                 "with release_lead: auto (wakes early, spins to l)",
                      "cyclictest": "-m -p 80 -i PERIOD -D DUR -q -a CPU --mainaffinity "
                                    "OTHER -v -N (every sample, in ns)",
                      "loop": "bench_release_loop --period PERIOD --duration DUR --cpu CPU "
                              "--priority 80 --exec 10 (the same 10 us job), without "
                              "and with --waker-cpu OTHER --waker-period 10 (a thread "
                              "waking every 10 ms on the other CPU, as cyclictest's "
                              "main thread and rtframe's do)",
                      "order": "every round runs each side once (rtframe traced, "
                               "untraced, traced with release_lead: auto, the loop "
                               "without and with its waker, cyclictest) in an order "
                               "shuffled per round (random.Random(%d)), so no side "
                               "always follows another; run i of each side is paired "
                               "with cyclictest's run i" % RELEASE_ORDER_SEED}
        target = "p99 ratio <= 1.0"
        if not self.root:
            s.skip("1 ms, 25 ms", "release latency", "needs root (SCHED_FIFO 80, mlockall)")
            return
        ct = shutil.which("cyclictest")
        if not ct:
            s.notes.append("cyclictest not installed (Debian package rt-tests)")
        loop = self.exe("bench_release_loop")
        if not loop:
            s.notes.append("bench_release_loop not built: no loop peer")
        order_rng = random.Random(RELEASE_ORDER_SEED)
        for period in (1000, 25000):
            case = "%g ms" % (period / 1000)
            dur = durs[period]
            A, B, C, L, R0, RW, errs = [], [], [], [], [], [], []
            for i in range(reps):
                # A: as a user runs it (LTTng and the kernel trace on); C: neither;
                # L: as A, with the task's release_lead: auto; R0 / RW: the loop
                # without / with its waker; B: cyclictest
                sides = [(A, []), (C, ["--no-trace", "--kernel-trace", "off"]),
                         (L, ["--set", "tasks.tick.release_lead=auto"])]
                if loop:
                    sides += [(R0, None), (RW, None)]
                if ct:
                    sides += [(B, None)]
                order_rng.shuffle(sides)
                failed = False
                for side, extra in sides:
                    if side is B:
                        v = self.cyclictest(ct, period, dur, errs)
                        if v is None:
                            ct = None
                        else:
                            B.append(lat_stats(v))
                        continue
                    if side is R0 or side is RW:
                        v = self.release_loop(loop, period, dur, side is RW, errs)
                        if v is None:
                            loop = None
                        else:
                            side.append(lat_stats(v))
                        continue
                    r, d = self.rtframe_run(self.cfg("release.yaml"), "release-%d" % period, [
                        "--duration", "%ds" % dur, "--set", "tasks.tick.period=%dus" % period,
                        "--set", "tasks.tick.cpu=%d" % self.cpu] + extra)
                    if r.rc != 0:
                        errs.append("rtframe run exit %d: %s" % (r.rc, r.last_err()))
                        failed = True
                        break
                    lat = [x["start_ns"] - x["arrival_ns"] for x in self.instances(d)]
                    sm = self.summary(d)
                    lead = (sm.get("tasks") or [{}])[0].get("release_lead") or {}
                    side.append({**lat_stats(lat),
                                 "cpu_dma_latency_zero": sm.get("cpu_dma_latency_zero"),
                                 "memory_locked": sm.get("memory_locked"),
                                 "lead_ns": lead.get("lead_ns"),
                                 "spin_ns_per_job": lead["spin_ns"] / len(lat)
                                 if lead.get("spin_ns") is not None and lat else None,
                                 "lead_late": lead.get("late")})
                if failed:
                    break
            s.raw[case] = {"rtframe": A, "cyclictest": B, "rtframe_untraced": C,
                           "rtframe_release_lead_auto": L, "loop": R0, "loop_waker": RW}
            if not A:
                s.skip(case, "release latency", errs[0] if errs else "no run")
                continue
            def paired(side):  # the p99 of run i of side against cyclictest's run i
                return paired_verdict([(x["p99"], y["p99"]) for x, y in zip(side, B)])[0]
            for q in ("p50", "p99", "max"):
                a = med([x[q] for x in A]) / 1e3
                b = med([x[q] for x in B]) / 1e3 if B else None
                rt = ratio(a, b)
                s.row(case, "release latency %s" % q, a, "us", "cyclictest", b,
                      target if q == "p99" else None,
                      (rt <= 1.0) if (q == "p99" and rt is not None) else None,
                      note=paired(A) if q == "p99" else None)
            for q in ("p50", "p99"):
                if C:
                    s.row(case, "release latency %s, untraced (--no-trace --kernel-trace off)"
                          % q, med([x[q] for x in C]) / 1e3, "us", "cyclictest",
                          med([x[q] for x in B]) / 1e3 if B else None,
                          note=paired(C) if q == "p99" else None)
            for side, what in ((R0, "bench_release_loop, the same job, no waker"),
                               (RW, "bench_release_loop, the same job, a waker every "
                                    "10 ms on the other CPU")):
                if side:
                    for q in ("p50", "p99"):
                        s.row(case, "release latency %s, %s" % (q, what),
                              med([x[q] for x in side]) / 1e3, "us", "cyclictest",
                              med([x[q] for x in B]) / 1e3 if B else None,
                              note=paired(side) if q == "p99" else None)
            if L:
                spin = med([x["spin_ns_per_job"] or 0 for x in L]) / 1e3
                for q in ("p50", "p99"):
                    a = med([x[q] for x in L]) / 1e3
                    b = med([x[q] for x in B]) / 1e3 if B else None
                    rt = ratio(a, b)
                    s.row(case, "release latency %s, release_lead: auto (spins %.1f us "
                          "per job)" % (q, spin), a, "us", "cyclictest", b,
                          target if q == "p99" else None,
                          (rt <= 1.0) if (q == "p99" and rt is not None) else None,
                          note=paired(L) if q == "p99" else None)
                s.row(case, "release_lead: auto, wake-ups after l all the same",
                      "%.1f %%" % (100.0 * med([(x["lead_late"] or 0) / x["n"] for x in L])),
                      "", None, None, show_ratio=False)
            if len(A) > 1:
                def rng(runs):
                    v = [x["p99"] / 1e3 for x in runs]
                    return "%.0f..%.0f us" % (min(v), max(v)) if v else None
                s.row(case, "p99 of each run (min..max)", rng(A), "", "cyclictest", rng(B),
                      show_ratio=False)
            if not B:
                s.skip(case, "cyclictest side",
                       errs[-1] if errs else "cyclictest not installed (rt-tests)")
            s.row(case, "samples per run", med([x["n"] for x in A]), "", "cyclictest",
                  med([x["n"] for x in B]) if B else None, show_ratio=False)
        s.notes.append("Latency = start_ns - arrival_ns of every job (rtframe) and "
                       "wake-up minus programmed expiry of every loop (cyclictest), same "
                       "nearest-rank percentiles; each figure is the median of the "
                       "per-run percentiles, and its ratio the ratio of those medians. "
                       "The p99 rows add the per-pair ratios: run i of the side over "
                       "cyclictest's run i, measured seconds apart, their median and a "
                       "distribution-free interval for it (the sign test's order "
                       "statistics); an interval that spans 1.0 means this run cannot "
                       "tell the two apart, whatever the verdict of the ratio of medians. "
                       "Both hold /dev/cpu_dma_latency at 0 and "
                       "mlockall; both sleep with clock_nanosleep(TIMER_ABSTIME). "
                       "release_lead: auto (a task option, off by default) sleeps to l "
                       "minus the largest of the last 64 wake-up delays and spins to l: "
                       "it trades that spin (CPU time at the task's priority, the figure "
                       "in its row) for release precision; cyclictest has no such mode. "
                       "bench_release_loop is the smallest loop with the same job, run "
                       "without and with a thread waking every 10 ms on the other CPU "
                       "(what cyclictest's main thread does, and rtframe's): the two "
                       "rows show what that waker alone is worth on this machine. The "
                       "sides of a round run in a shuffled order.")

    # ------------------------------------------------------------ 2. rt-app
    def check_two_task(self):
        """The YAML files and TWO_TASK must describe the same set."""
        for f, fifo in (("two-task-fifo.yaml", True), ("two-task-edf.yaml", False)):
            p = subprocess.run([self.rtframe, "check", self.cfg(f), "--json"],
                               capture_output=True, text=True)
            if p.returncode != 0:
                return "rtframe check %s: %s" % (f, (p.stderr or p.stdout).strip())
            tasks = {t["task"]: t for t in json.loads(p.stdout)["tasks"]}
            for t in TWO_TASK:
                y = tasks.get(t["name"])
                if (not y or y["period_ns"] != t["period_us"] * 1000 or
                        y["wcet_ns"] != t["wcet_us"] * 1000 or
                        (fifo and y["priority"] != t["prio"])):
                    return "%s and bench/driver.py TWO_TASK differ on task %s" % (f, t["name"])
        return None

    def rtapp_json(self, path, policy, dur, logdir, calib=None, mutate=None):
        g = {"duration": dur, "default_policy": "SCHED_OTHER", "lock_pages": True,
             "logdir": logdir, "log_basename": "rtapp"}
        if calib is not None:
            g["calibration"] = calib
        tasks = {}
        for t in TWO_TASK:
            o = {"policy": policy}
            if policy == "SCHED_FIFO":
                o["priority"] = t["prio"]
                o["cpus"] = [self.cpu]
            else:
                o["dl-runtime"] = t["wcet_us"]
                o["dl-period"] = t["period_us"]
                o["dl-deadline"] = t["period_us"]
            o[t["work"]] = t["work_us"]
            o["timer"] = {"ref": "unique", "period": t["period_us"], "mode": "absolute"}
            tasks[t["name"]] = o
        doc = {"global": g, "tasks": tasks}
        if mutate:
            mutate(doc)
        with open(path, "w") as f:
            json.dump(doc, f, indent=1)

    def rtapp_run(self, policy, dur, calib=None, mutate=None, name="rtapp", timeout=None):
        logdir = os.path.join(self.work, self.tag(name))
        os.makedirs(logdir)
        js = os.path.join(logdir, "taskset.json")
        self.rtapp_json(js, policy, dur, logdir, calib, mutate)
        r = run(["rt-app", js], self.work, os.path.basename(logdir),
                timeout=timeout or dur + 90)
        tasks = {}
        for f in glob.glob(os.path.join(logdir, "rtapp-*.log")):
            name_m = re.match(r"rtapp-(.+)-\d+\.log$", os.path.basename(f))
            if not name_m:
                continue
            cols, rows, prio = None, [], None
            with open(f) as fh:
                for line in fh:
                    if line.startswith("#"):
                        m = re.search(r"priority\s*:\s*(\d+)", line)
                        if m:
                            prio = int(m.group(1))
                        if "idx" in line:
                            cols = line.lstrip("#").split()
                        continue
                    parts = line.split()
                    if cols and len(parts) == len(cols):
                        rows.append(dict(zip(cols, (int(x) for x in parts))))
            tasks[name_m.group(1)] = {"rows": rows, "priority_logged": prio}
        m = re.search(r"pLoad\s*=\s*(\d+)\s*ns", r.stdout + r.stderr)
        r.pload = int(m.group(1)) if m else None
        r.tasks = tasks
        starts = [t["rows"][0]["start"] for t in tasks.values() if t["rows"]]
        r.first_job_ns = min(starts) * 1000 if starts else None
        return r

    @staticmethod
    def sessiond_pids():
        """The live lttng-sessiond processes of the machine (any user), from /proc."""
        pids = []
        for e in os.listdir("/proc"):
            if not e.isdigit():
                continue
            try:
                with open("/proc/%s/stat" % e) as f:
                    st = f.read()
            except OSError:
                continue
            name = st[st.find("(") + 1:st.rfind(")")]
            if name == "lttng-sessiond" and st[st.rfind(")") + 2:][:1] != "Z":
                pids.append(int(e))
        return pids

    @staticmethod
    def stop_pid(pid, timeout=10.0):
        """SIGTERM to one process the driver started (by pid), SIGKILL after timeout."""
        try:
            os.kill(pid, signal.SIGTERM)
        except ProcessLookupError:
            return
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                with open("/proc/%d/stat" % pid) as f:
                    st = f.read()
                if st[st.rfind(")") + 2:][:1] == "Z":
                    return
            except OSError:
                return
            time.sleep(0.01)
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    def sessiond_start(self):
        """Start an lttng-sessiond of the driver's own (--no-kernel, as rtframe starts
        one); its pid, or None (with the reason in self.sessiond_err)."""
        prog = shutil.which("lttng-sessiond")
        self.sessiond_err = None
        if not prog:
            self.sessiond_err = "lttng-sessiond not installed"
            return None
        pidfile = os.path.join(self.work, self.tag("sessiond") + ".pid")
        r = run([prog, "--daemonize", "--no-kernel", "--pidfile=" + pidfile], self.work,
                os.path.basename(pidfile)[:-4], timeout=30)
        try:
            with open(pidfile) as f:
                return int(f.read().split()[0])
        except (OSError, ValueError, IndexError):
            self.sessiond_err = "lttng-sessiond --daemonize: exit %d: %s" % (r.rc, r.last_err())
            return None

    def first_traced_runs(self, s, reps, extra):
        """Traced runs on a machine where no session daemon runs (rtframe starts its own
        and stops it at the end): (set-up times, wall times, daemons left running)."""
        setup, wall, left = [], [], []
        for i in range(reps):
            r, d = self.rtframe_run(self.cfg("two-task-fifo.yaml"), "two-first", extra)
            if r.rc != 0:
                s.notes.append("first traced run: rtframe run exit %d: %s" % (r.rc, r.last_err()))
                break
            first = min(x["start_ns"] for x in self.instances(d))
            setup.append((self.summary(d)["t0_monotonic_ns"] + first - r.start_ns) / 1e9)
            wall.append(r.wall_s)
            mine = "--pidfile=%s/" % os.path.realpath(d)
            for pid in self.sessiond_pids():
                try:
                    with open("/proc/%d/cmdline" % pid, "rb") as f:
                        args = f.read().decode(errors="replace").split("\0")
                except OSError:
                    continue
                if not any(a.startswith(mine) for a in args):
                    continue  # not the daemon of this run: never touched
                # the daemon this run started and left: stopped (by its pid) so that
                # the next run starts from none again, and reported
                left.append(pid)
                self.stop_pid(pid)
        return setup, wall, left

    def step_rtapp(self):
        s = self.new_step("rtapp", 2, "Two-task set vs rt-app")
        reps = 1 if self.quick else 3
        dur = 2 if self.quick else 10
        s.settings = {"duration_s": dur, "reps_per_side": reps, "cpu_fifo": self.cpu,
                      "set": TWO_TASK,
                      "rtframe": "bench/configs/two-task-fifo.yaml, two-task-edf.yaml "
                                 "(traced, the default)",
                      "rt-app": "JSON written by bench/driver.py: run + absolute timer per "
                                "task, lock_pages, FIFO pinned like rtframe, DEADLINE "
                                "unpinned like rtframe",
                      "order": "A B A B ... per policy"}
        if not self.root:
            s.skip("SCHED_FIFO, SCHED_DEADLINE", "all", "needs root (real-time policies)")
            return
        err = self.check_two_task()
        if err:
            s.skip("set", "all", err)
            return
        have_rtapp = shutil.which("rt-app") is not None
        if not have_rtapp:
            s.notes.append("rt-app not installed (Debian package rt-app): rtframe side only")

        # set-up time with rt-app's default calibration (what a first-time user gets);
        # its measured ns-per-loop is what a fair user then writes into "calibration"
        calib = None
        setup_default = []
        if have_rtapp:
            for i in range(1 if self.quick else 3):
                r = self.rtapp_run("SCHED_FIFO", 1, None, name="rtapp-calibrate",
                                   timeout=120)
                s.raw.setdefault("rtapp_default_calibration", []).append(
                    {"rc": r.rc, "pload_ns": r.pload, "wall_s": r.wall_s,
                     "setup_s": (r.first_job_ns - r.start_ns) / 1e9 if r.first_job_ns else None})
                if r.rc == 0 and r.first_job_ns:
                    setup_default.append((r.first_job_ns - r.start_ns) / 1e9)
                    calib = calib or r.pload
            if calib is None:
                calib = 10
                s.notes.append("rt-app printed no pLoad; calibration fixed at 10 ns/loop")
        s.settings["rtapp_calibration_ns_per_loop"] = calib

        setup = {"rtframe": [], "rtframe_notrace": [], "rtapp": []}
        rss = {"rtframe": [], "rtapp": []}

        # the first traced run on a machine without a session daemon, then a daemon
        # of the driver's own for every other traced run ("daemon alive"); a daemon
        # the driver did not start is never stopped: then the first-run case is skipped
        first_extra = ["--duration", "1s", "--set", "tasks.plant.cpu=%d" % self.cpu,
                       "--set", "tasks.load.cpu=%d" % self.cpu]
        foreign = self.sessiond_pids()
        first_run = None
        if foreign:
            first_run = "an lttng-sessiond the driver did not start is running (pid %s); the " \
                    "case needs a machine where none runs" % ", ".join(map(str, foreign))
        else:
            first_run = self.first_traced_runs(s, 1 if self.quick else 3, first_extra)
        own_sessiond = None if foreign else self.sessiond_start()
        if own_sessiond:
            # one untimed traced run: the daemon's first channel spawns its consumer
            # daemon (about 0.1 s), which then stays, as on a machine whose daemon
            # has served a session before
            self.rtframe_run(self.cfg("two-task-fifo.yaml"), "two-warm", first_extra)
        if not foreign and own_sessiond is None:
            s.notes.append("no session daemon of the driver's own (%s): each traced run "
                           "starts its own" % self.sessiond_err)
        s.settings["session_daemon"] = (
            "foreign, already running (pid %s)" % ", ".join(map(str, foreign)) if foreign else
            "started by the driver for this step (pid %s; one untimed traced run first, "
            "which spawns its consumer daemon), stopped at its end" % own_sessiond
            if own_sessiond else "none: each traced run started its own")
        try:
            self.step_rtapp_runs(s, reps, dur, have_rtapp, calib, setup, setup_default, rss,
                                 first_run)
        finally:
            if own_sessiond:
                self.stop_pid(own_sessiond)

    def step_rtapp_runs(self, s, reps, dur, have_rtapp, calib, setup, setup_default, rss,
                        first_run):
        for policy, conf in (("SCHED_FIFO", "two-task-fifo.yaml"),
                             ("SCHED_DEADLINE", "two-task-edf.yaml")):
            extra = ["--duration", "%ds" % dur]
            if policy == "SCHED_FIFO":
                extra += ["--set", "tasks.plant.cpu=%d" % self.cpu,
                          "--set", "tasks.load.cpu=%d" % self.cpu]
            A = {t["name"]: [] for t in TWO_TASK}
            B = {t["name"]: [] for t in TWO_TASK}
            errs = []
            for i in range(reps):
                r, d = self.rtframe_run(self.cfg(conf), "two-%s" % policy[6:].lower(), extra)
                if r.rc != 0:
                    errs.append("rtframe run exit %d: %s" % (r.rc, r.last_err()))
                    break
                sm = self.summary(d)
                recs = self.instances(d)
                first = min(x["start_ns"] for x in recs)
                setup["rtframe"].append((sm["t0_monotonic_ns"] + first - r.start_ns) / 1e9)
                rss["rtframe"].append(r.maxrss_kib / 1024)
                for t in TWO_TASK:
                    lat = [x["start_ns"] - x["arrival_ns"] for x in recs if x["task"] == t["name"]]
                    ts = next(x for x in sm["tasks"] if x["task"] == t["name"])
                    A[t["name"]].append({"jobs": ts["jobs"], "misses": ts["misses"],
                                         "p50": pct(lat, 50), "p99": pct(lat, 99),
                                         "kernel": ts.get("kernel")})
                if have_rtapp:
                    r = self.rtapp_run(policy, dur, calib, name="rtapp-%s" % policy[6:].lower())
                    if r.rc != 0 or not r.tasks:
                        errs.append("rt-app exit %d: %s" % (r.rc, r.last_err()))
                        have_rtapp_now = False
                    else:
                        have_rtapp_now = True
                    if have_rtapp_now:
                        setup["rtapp"].append((r.first_job_ns - r.start_ns) / 1e9)
                        rss["rtapp"].append(r.maxrss_kib / 1024)
                        for t in TWO_TASK:
                            rows = r.tasks.get(t["name"], {}).get("rows", [])
                            wl = [x["wu_lat"] * 1000 for x in rows if "wu_lat" in x]
                            B[t["name"]].append({
                                "jobs": len(rows),
                                "misses": sum(1 for x in rows if x.get("slack", 0) < 0),
                                "p50": pct(wl, 50), "p99": pct(wl, 99)})
            s.raw[policy] = {"rtframe": A, "rt-app": B, "errors": errs}
            if not A[TWO_TASK[0]["name"]]:
                s.skip(policy, "all", errs[0] if errs else "no run")
                continue
            for t in TWO_TASK:
                a, b = A[t["name"]], B[t["name"]]
                case = "%s %s" % (policy, t["name"])
                for q in ("p50", "p99"):
                    s.row(case, "wake-up latency %s" % q, med([x[q] for x in a]) / 1e3, "us",
                          "rt-app", med([x[q] for x in b]) / 1e3 if b else None)
                s.row(case, "deadline misses / jobs (all runs)",
                      "%d / %d" % (sum(x["misses"] for x in a), sum(x["jobs"] for x in a)),
                      "", "rt-app",
                      "%d / %d" % (sum(x["misses"] for x in b), sum(x["jobs"] for x in b))
                      if b else None)
            if have_rtapp and not B[TWO_TASK[0]["name"]]:
                s.skip(policy, "rt-app side", errs[-1] if errs else "rt-app did not run")

        # set-up time: command start to the first job
        r, d = None, None
        for i in range(1 if self.quick else 3):
            r, d = self.rtframe_run(self.cfg("two-task-fifo.yaml"), "two-notrace",
                                    ["--duration", "1s", "--no-trace",
                                     "--set", "tasks.plant.cpu=%d" % self.cpu,
                                     "--set", "tasks.load.cpu=%d" % self.cpu])
            if r.rc == 0:
                first = min(x["start_ns"] for x in self.instances(d))
                setup["rtframe_notrace"].append(
                    (self.summary(d)["t0_monotonic_ns"] + first - r.start_ns) / 1e9)
        s.raw["setup_s"] = dict(setup, rtapp_default_calibration=setup_default)
        v = med(setup["rtframe"])
        s.row("set-up", "start of command to first job (rtframe traced; rt-app "
              "fixed calibration)", v, "s", "rt-app", med(setup["rtapp"]),
              target="<= 0.1 s", met=(v <= 0.1) if v is not None else None)
        s.row("set-up", "rtframe --no-trace; rt-app default calibration",
              med(setup["rtframe_notrace"]), "s", "rt-app", med(setup_default))
        case = "first traced run, no session daemon running"
        if isinstance(first_run, str):
            s.skip("set-up", case, first_run)
        elif not first_run[0]:
            s.skip("set-up", case, "no run succeeded")
        else:
            fs, fw, left = first_run
            s.raw["first_traced_run"] = {"setup_s": fs, "wall_s": fw, "left_running": left}
            fv = med(fs)
            extra = fv - v if v is not None else None
            s.row("set-up", case + ": start of command to first job", fv, "s",
                  "daemon alive", v, show_ratio=False,
                  target="<= 1.5 s extra, no daemon left running",
                  met=(extra is not None and extra <= 1.5 and not left),
                  note="%s extra; whole command %.2f s; daemons left running: %s" % (
                      "%.3f s" % extra if extra is not None else "?", med(fw),
                      ", ".join(map(str, left)) if left else "none"))
        s.row("memory", "peak RSS of the run", med(rss["rtframe"]), "MiB", "rt-app",
              med(rss["rtapp"]))
        self.rtapp_rss_mib = med(rss["rtapp"])  # the peer of step 7's rows

        # bad input: caught before running?
        self.misconfig(s, have_rtapp, calib)

    def misconfig(self, s, have_rtapp, calib):
        def rtframe_bad(text, name):
            p = os.path.join(self.work, self.tag(name) + ".yaml")
            with open(p, "w") as f:
                f.write(text)
            r, d = self.rtframe_run(p, name, ["--duration", "1s"])
            ran = os.path.exists(os.path.join(d, "instances.csv"))
            msg = r.last_err().replace(self.work + "/", "")
            verdict = ("rejected before running (exit %d, %.2f s): %s" % (r.rc, r.wall_s, msg)
                       if r.rc == 2 and not ran else
                       "NOT rejected (exit %d, ran: %s): %s" % (r.rc, ran, msg))
            return r.rc == 2 and not ran, verdict

        def rtapp_bad(policy, mutate, name):
            r = self.rtapp_run(policy, 1, calib, mutate, name=name, timeout=60)
            jobs = {k: len(v["rows"]) for k, v in r.tasks.items()}
            prios = {k: v["priority_logged"] for k, v in r.tasks.items()}
            err = [x.strip() for x in (r.stdout + r.stderr).splitlines()
                   if "error" in x.lower() or "critical" in x.lower() or "invalid" in x.lower()]
            err = [x for x in err if "missing calibration" not in x]
            ran = sum(jobs.values())
            what = ("ran %s jobs (%s)" % (ran, ", ".join("%s %d at priority %s" % (
                k, jobs[k], prios[k]) for k in sorted(jobs))) if ran else "no job ran")
            return "exit %d after %.2f s, %s; %s" % (
                r.rc, r.wall_s, what, ("says: " + err[0]) if err else "no error printed")

        with open(self.cfg("two-task-fifo.yaml")) as f:
            fifo = f.read()
        with open(self.cfg("two-task-edf.yaml")) as f:
            edf = f.read()
        # 1. a misspelt key: priorty
        bad = fifo.replace("    priority: 80\n", "    priorty: 80\n", 1)
        caught, v = rtframe_bad(bad, "bad-key")

        def misspell(doc):
            t = doc["tasks"]["load"]
            t["priorty"] = t.pop("priority")
        pv = rtapp_bad("SCHED_FIFO", misspell, "rtapp-bad-key") if have_rtapp else None
        s.row("bad input", "misspelt key 'priorty' (load task)", v, "", "rt-app", pv,
              "rejected with exit 2", caught, show_ratio=False)
        # 2. runtime (wcet) > deadline under SCHED_DEADLINE
        bad = edf.replace("    wcet: 2500us\n", "    wcet: 12ms\n", 1)
        caught, v = rtframe_bad(bad, "bad-runtime")

        def overrun(doc):
            doc["tasks"]["load"]["dl-runtime"] = 12000

        pv = rtapp_bad("SCHED_DEADLINE", overrun, "rtapp-bad-runtime") if have_rtapp else None
        s.row("bad input", "runtime 12 ms > deadline 10 ms (SCHED_DEADLINE)", v, "", "rt-app",
              pv, "rejected with exit 2", caught, show_ratio=False)

    # ------------------------------------------------------------ 3. tracing cost
    def bench_trace(self, args, timeout):
        exe = self.exe("bench_trace")
        if not exe:
            return None, "bench_trace not built (needs LTTng and babeltrace2)"
        env_args = ["--rtframe", self.rtframe] + args + (["--quick"] if self.quick else [])
        r = run([exe] + env_args, self.work, self.tag("bench_trace"), timeout=timeout)
        lines = json_lines(r.stdout)
        if r.rc != 0 or not lines:
            return None, "bench_trace %s: exit %s%s: %s" % (
                " ".join(args), r.rc, " (timed out)" if r.timed_out else "", r.last_err())
        return lines, None

    def step_trace(self):
        s = self.new_step("trace", 3, "Tracing cost (LTTng traced vs --no-trace; kernel trace)")
        pairs = 1 if self.quick else 6
        dur = 2 if self.quick else 5
        s.settings = {"config": "bench/configs/trace-cost.yaml", "duration_s": dur,
                      "pairs": pairs, "order": "traced, untraced; then untraced, traced; ...",
                      "added": "median over pairs of (traced - untraced) per-run p50"}
        target = "<= 1000 ns"
        if not self.root:
            s.skip("trace-cost", "added time per job", "needs root (real-time policies)")
        else:
            runs = {True: [], False: []}
            err = None
            for p in range(pairs):
                order = (True, False) if p % 2 == 0 else (False, True)
                for traced in order:
                    r, d = self.rtframe_run(self.cfg("trace-cost.yaml"),
                                            "trace-%s" % ("on" if traced else "off"),
                                            ["--duration", "%ds" % dur] +
                                            ([] if traced else ["--no-trace"]))
                    if r.rc != 0:
                        err = "rtframe run exit %d: %s" % (r.rc, r.last_err())
                        break
                    recs = self.instances(d)
                    sm = self.summary(d)
                    ex = [x["exec_ns"] for x in recs]
                    rp = [x["end_ns"] - x["arrival_ns"] for x in recs]
                    runs[traced].append({"jobs": len(recs), "exec_p50": pct(ex, 50),
                                         "response_p50": pct(rp, 50),
                                         "response_p99": pct(rp, 99),
                                         "trace": sm.get("trace")})
                if err:
                    break
            s.raw["runs"] = {"traced": runs[True], "untraced": runs[False]}
            n = min(len(runs[True]), len(runs[False]))
            if err or n == 0:
                s.skip("trace-cost", "added time per job", err or "no run")
            else:
                for key, label in (("exec_p50", "execution time p50"),
                                   ("response_p50", "response time p50"),
                                   ("response_p99", "response time p99")):
                    a = med([x[key] for x in runs[True]])
                    b = med([x[key] for x in runs[False]])
                    s.row("traced vs untraced", label, a / 1e3, "us", "--no-trace", b / 1e3)
                for key, label in (("exec_p50", "added execution time per job (p50)"),
                                   ("response_p50", "added response time per job (p50)")):
                    diffs = [runs[True][i][key] - runs[False][i][key] for i in range(n)]
                    un = [x[key] for x in runs[False]]
                    d = med(diffs)
                    note = "%d pair%s" % (n, "s" if n > 1 else "")
                    if n > 1:
                        note += ", differences %d..%d ns, untraced runs alone spread %d ns" % (
                            min(diffs), max(diffs), max(un) - min(un))
                        if min(diffs) < 0 < max(diffs):
                            note += ": within run-to-run noise"
                    # the response of whole runs spreads by tens of us from run to
                    # run: its target is judged on the interleaved loop (lttng_added)
                    exe = key == "exec_p50"
                    s.row("traced - untraced", label, d, "ns", target=target if exe else None,
                          met=(d <= 1000) if exe else None, note=note)
        d_resp = self.lttng_added(s, target)
        lines, err = self.bench_trace(["--only", "event"], timeout=120)
        if err:
            s.skip("one event", "raw cost of rtf_trace_job()", err)
        else:
            e = lines[0]
            s.raw["bench_trace_event"] = e
            s.row("one event", "raw cost of rtf_trace_job() (CPU time, recording - disabled)",
                  e.get("added_ns_per_event"), "ns", target=target,
                  met=(e.get("added_ns_per_event") or 1e9) <= 1000,
                  note="discarded %s" % e.get("discarded"))
            if d_resp is not None and e.get("added_ns_per_event") is not None:
                tot = max(d_resp, 0) + e["added_ns_per_event"]
                s.row("per job", "total: added response p50 (interleaved loop, if > 0) + "
                      "one job event", tot, "ns", target=target, met=tot <= 1000)
        s.notes.append("The job event is emitted after a job's end time f is taken, so "
                       "exec and response show only tracing's indirect cost; the raw "
                       "per-event figure (bench/bench_trace.c) is the direct one. Whole "
                       "runs (traced against --no-trace) include the session's daemons "
                       "but differ from run to run by tens of us; the interleaved loop "
                       "(bench_trace --only lttng-added: one 1 ms SCHED_FIFO 80 loop, "
                       "the session recording throughout, a job event after f in every "
                       "other block of 25 jobs) resolves what the event adds to a job, "
                       "and carries the target.")
        self.kernel_trace_cost(s, target)

    def interleaved(self, what, reps):
        """bench_trace --only WHAT, reps times: its JSON lines, or (None, error)."""
        got = []
        for i in range(reps):
            lines, err = self.bench_trace(["--only", what], timeout=180)
            if err:
                return None, err
            got.append(lines[0])
        return got, None

    def lttng_added(self, s, target):
        """What the LTTng job event adds to a job's f - l, measured in one periodic
        loop whose modes (no event, the event after f) rotate every 25 jobs with the
        session recording (bench_trace --only lttng-added, run `reps` times, median of
        the per-loop differences). Returns that median (ns), or None."""
        case = "LTTng job event (after f)"
        if not self.root:
            s.skip(case, "added response time per job", "needs root (SCHED_FIFO)")
            return None
        reps = 1 if self.quick else 3
        added, err = self.interleaved("lttng-added", reps)
        if err:
            s.skip(case, "added response time per job", err)
            return None
        s.raw["bench_trace_lttng_added"] = added
        v = [x["on"]["response_p50_ns"] - x["off"]["response_p50_ns"] for x in added]
        d_rel = med([x["on"]["release_p50_ns"] - x["off"]["release_p50_ns"] for x in added])
        d = med(v)
        note = "release latency p50 %+d ns; %d loop%s of %d jobs per mode, 1 ms, " \
               "SCHED_FIFO 80, discarded %d" % (d_rel, reps, "s" if reps > 1 else "",
                                               added[0]["on"]["jobs"],
                                               sum(x.get("discarded") or 0 for x in added))
        if reps > 1:
            note += ", per loop %d..%d ns" % (min(v), max(v))
        s.row(case, "added response time per job (p50, interleaved loop, vs no event)", d,
              "ns", target=target, met=d <= 1000, note=note)
        return d

    def kernel_trace_cost(self, s, target):
        """The kernel trace (ftrace instance, one marker per job after f) and the
        schedstat fallback: what each adds to a job's f - l, measured in one periodic
        loop whose modes rotate every 25 jobs (bench_trace --only kernel-added, run
        `reps` times, median of each figure), and their CPU cost per job."""
        if not self.root:
            s.skip("kernel trace", "added response time per job", "needs root (tracefs)")
            return
        reps = 1 if self.quick else 3
        added, err = self.interleaved("kernel-added", reps)
        if err:
            s.skip("kernel trace", "added response time per job", err)
            return
        s.raw["bench_trace_kernel_added"] = added

        def mode_med(mode, key):
            return med([x[mode][key] for x in added])
        for mode, case, tgt in (("on", "kernel trace (ftrace instance, marker after f)", target),
                                ("prev", "kernel trace, the previous markers (one before s)",
                                 None),
                                ("schedstat", "schedstat counters (--kernel-trace off)", target)):
            d_resp = med([x[mode]["response_p50_ns"] - x["off"]["response_p50_ns"]
                          for x in added])
            d_rel = med([x[mode]["release_p50_ns"] - x["off"]["release_p50_ns"]
                         for x in added])
            note = "release latency p50 %+d ns; %d loop%s of %d jobs per mode, 1 ms, " \
                   "SCHED_FIFO 80" % (d_rel, reps, "s" if reps > 1 else "", added[0][mode]["jobs"])
            if reps > 1:
                v = [x[mode]["response_p50_ns"] - x["off"]["response_p50_ns"] for x in added]
                note += ", per loop %d..%d ns" % (min(v), max(v))
            s.row(case, "added response time per job (p50, vs not recording)", d_resp, "ns",
                  target=tgt, met=(d_resp <= 1000) if tgt else None, note=note)
        s.row("kernel trace on vs not recording", "response time p50 (1 ms loop, 10 us of work)",
              mode_med("on", "response_p50_ns") / 1e3, "us", "not recording",
              mode_med("off", "response_p50_ns") / 1e3)
        lines, err = self.bench_trace(["--only", "kernel"], timeout=180)
        if err:
            s.skip("kernel trace", "CPU time per job", err)
            return
        k = next((x for x in lines if x.get("bench") == "ktrace_job"), None)
        forms = next((x for x in lines if x.get("bench") == "ktrace_marker_forms"), None)
        s.raw["bench_trace_kernel"] = lines
        if k:
            s.row("kernel trace", "CPU time of the job's thread per job (the marker)",
                  k.get("markers_ns_per_job_p50"), "ns",
                  note="after f; lost %s" % k.get("lost"))
            s.row("schedstat counters", "CPU time of the job's thread per job",
                  k.get("schedstat_ns_per_job_p50"), "ns",
                  note="after f: pread of schedstat %.0f ns + getrusage %.0f ns" % (
                      k.get("schedstat_pread_ns_p50") or 0, k.get("getrusage_ns_p50") or 0))
            s.row("kernel trace", "start-up (instance created, configured, started)",
                  k.get("start_ms_p50"), "ms")
            s.row("kernel trace", "finish (trace.dat written, instance removed)",
                  k.get("finish_ms_p50"), "ms")
        if forms:
            s.row("marker forms", "CPU time per job: one line after f (now) / two (before) / "
                  "three (earlier) / write(2) to /dev/null",
                  "%.0f / %.0f / %.0f / %.0f ns" % (
                      forms.get("one_text_ns_per_job_p50", 0),
                      forms.get("two_text_ns_per_job_p50", 0),
                      forms.get("three_text_ns_per_job_p50", 0),
                      forms.get("devnull_write_ns_per_job_p50", 0)), "")
        s.notes.append("Kernel trace: the loop rotates four modes every 25 jobs (not "
                       "recording; recording with the one marker after f, as runs do; "
                       "recording with the two markers of the previous form; not recording "
                       "with the schedstat reads after f); added = p50(f - l) of a mode "
                       "minus that of not recording. Recording adds the kernel's own "
                       "events on the wake-up path (sched_waking, sched_switch) to s - l.")

    # ------------------------------------------------------------ 4. plant
    def step_plant(self):
        s = self.new_step("plant", 4, "Plant model and fleet (bench_plant)")
        exe = self.exe("bench_plant")
        if not exe:
            s.skip("plant", "all", "bench_plant not built")
            return
        args = ["--config", self.cfg("fleet.yaml"), "--threads", "2"]
        args += ["--reps", "3", "--steps", "200000", "--jobs", "30"] if self.quick else \
            ["--reps", "7", "--steps", "1000000", "--jobs", "100"]
        s.settings = {"args": " ".join(args).replace(self.src + "/", ""),
                      "note": "step: rtf_quad_step() alone; fleet: the quadrotor kind's job"}
        if (os.cpu_count() or 1) < 2:
            s.notes.append("one CPU only: the 2-thread fleet cannot speed up")
        policies = [["--fifo", "50"]] if self.root else [[]]
        if not self.root:
            s.notes.append("not root: the fleet runs under SCHED_OTHER only")
        elif not self.quick:
            policies.append([])   # also without a real-time policy, to show the difference
        lines = []
        for i, pol in enumerate(policies):
            a = args + pol + (["--only", "fleet"] if i else [])
            r = run([exe] + a, self.work, self.tag("bench_plant"), timeout=900)
            got = json_lines(r.stdout)
            lines += got
            if r.rc != 0 or not got:
                s.skip("plant", "all" if not i else "fleet, SCHED_OTHER",
                       "bench_plant exit %s%s: %s" % (r.rc, " (timed out)" if r.timed_out
                                                      else "", r.last_err()))
        s.raw["lines"] = lines
        for x in lines:
            if x.get("work") == "step":
                s.row("%s / %s, %s" % (x["dynamics"], x["integrator"],
                                       x.get("policy", "SCHED_OTHER")), "time per model step",
                      x["ns_per_step"], "ns", note="CPU time %.1f ns" % x["ns_per_step_cpu"])
        for x in lines:
            if x.get("work") == "fleet":
                pol = x.get("policy", "SCHED_OTHER")
                case = "fleet %d, %d thread%s, %s" % (x["fleet"], x["threads"],
                                                       "s" if x["threads"] > 1 else "", pol)
                s.row(case, "time per job", x["us_per_job"] / 1e3, "ms",
                      note="%.1f ns per drone step" % x["ns_per_drone_step"])
                if x["threads"] > 1:
                    rt = pol != "SCHED_OTHER" or not self.root
                    s.row("fleet %d, %s" % (x["fleet"], pol),
                          "speedup %d threads vs 1" % x["threads"], x["speedup"], "x",
                          target=">= 1.7" if rt else None,
                          met=(x["speedup"] >= 1.7) if rt else None,
                          note=ratio_verdict(x.get("speedup_pairs") or [], 1.7,
                                             what="speedup")[0])
        if len(policies) > 1:
            s.notes.append("Fleet under SCHED_FIFO 50: the task thread is raised after "
                           "thread_init and its OpenMP helpers adopt the priority on the "
                           "first job, as in `rtframe run`. The SCHED_OTHER rows show the "
                           "same job when nothing is real-time: on a shared machine the "
                           "helper waits for a CPU behind other processes.")

    # ------------------------------------------------------------ 5. trace reading
    def step_read(self):
        s = self.new_step("read", 5, "Trace reading vs babeltrace2")
        n = 100000 if self.quick else 1000000
        reps = 1 if self.quick else 3
        s.settings = {"jobs": n, "reps_per_side": reps,
                      "peer": "babeltrace2 TRACE -c sink.utils.dummy (decoding only)",
                      "rtframe": "rtframe export RUN --csv - > /dev/null (decode, build "
                                 "records, sort, write CSV)"}
        target = "ratio >= 0.9"
        bt2 = shutil.which("babeltrace2")
        # (a) the tracing engineer's reader bench: synthetic trace of n job events
        lines, err = self.bench_trace(["--only", "reader", "--events", str(n)], timeout=600)
        if err:
            s.skip("bench_trace reader", "events/s", err)
        else:
            e = lines[0]
            s.raw["bench_trace_reader"] = e
            rt = s.row("%d events (bench_trace)" % e.get("events", n),
                       "events/s, rtf_trace_read() vs dummy sink",
                       e.get("rtframe_events_per_s_p50"), "events/s", "babeltrace2",
                       e.get("babeltrace2_dummy_events_per_s_p50"), "ratio >= 1.0")
            s.rows[-1]["met"] = rt >= 1.0 if rt is not None else None
        # (b) a real traced run of fast tasks, read by the CLI
        if not self.root:
            s.skip("traced run", "events/s", "needs root (real-time policies)")
            return
        if not bt2:
            s.skip("traced run", "events/s", "babeltrace2 not installed")
            return
        dur = n / 40000.0
        r, d = self.rtframe_run(self.cfg("trace-read.yaml"), "trace-read",
                                ["--duration", "%gs" % dur], timeout=dur + 120)
        if r.rc != 0:
            s.skip("traced run", "events/s", "rtframe run exit %d: %s" % (r.rc, r.last_err()))
            return
        sm = self.summary(d)
        trace = os.path.join(d, "trace")
        c = run([bt2, trace, "-c", "sink.utils.counter"], self.work, self.tag("bt2-count"))
        m = re.findall(r"^\s*(\d+)\s+Event messages", c.stdout, re.M)
        if c.rc != 0 or not m:
            s.skip("traced run", "events/s", "babeltrace2 counter: %s" % c.last_err())
            return
        events = int(m[-1])
        ours, theirs = [], []
        # warm the page cache for both; stdout is opened on the null device (never
        # `--csv /dev/null`: export renames its temporary file over FILE)
        run([self.rtframe, "export", d, "--csv", "-"], self.work, self.tag("warm"),
            discard_stdout=True)
        for i in range(reps):
            a = run([self.rtframe, "export", d, "--csv", "-"], self.work, self.tag("export"),
                    discard_stdout=True)
            b = run([bt2, trace, "-c", "sink.utils.dummy"], self.work, self.tag("bt2-dummy"),
                    discard_stdout=True)
            if a.rc != 0:
                s.skip("traced run", "events/s", "rtframe export exit %d: %s" % (a.rc, a.last_err()))
                return
            ours.append(events / a.wall_s)
            if b.rc == 0:
                theirs.append(events / b.wall_s)
        s.raw["traced_run"] = {"jobs": sm["jobs"], "events": events, "trace": sm.get("trace"),
                               "rtframe_export_events_per_s": ours,
                               "babeltrace2_dummy_events_per_s": theirs}
        rt = s.row("%d jobs, %d events (traced run)" % (sm["jobs"], events),
                   "events/s, rtframe export (whole command) vs dummy sink",
                   med(ours), "events/s", "babeltrace2", med(theirs), target)
        s.rows[-1]["met"] = rt >= 0.9 if rt is not None else None
        if not sm.get("trace", {}).get("complete", False):
            s.notes.append("the traced run's trace is incomplete: %s" % sm.get("trace"))

    # ------------------------------------------------------------ 6. sim + analysis
    def step_sim(self):
        s = self.new_step("sim", 6, "Simulator and schedulability analysis")
        sim, ana = self.exe("bench_sim"), self.exe("bench_analysis")
        sa = ["--reps", "3", "--jobs", "1000000"] if self.quick else ["--reps", "5"]
        aa = ["--reps", "3", "--sets", "2000"] if self.quick else ["--reps", "5"]
        s.settings = {"bench_sim": " ".join(sa), "bench_analysis": " ".join(aa),
                      "peers": "SimSo ~5-6 k jobs/s on this machine (issue 6, not rerun: "
                               "not packaged for Debian)"}
        if not sim:
            s.skip("bench_sim", "jobs/s", "bench_sim not built")
        else:
            r = run([sim] + sa, self.work, self.tag("bench_sim"), timeout=120 if self.quick else 600)
            lines = json_lines(r.stdout)
            s.raw["bench_sim"] = lines
            if r.rc != 0 or not lines:
                s.skip("bench_sim", "jobs/s", "bench_sim exit %s%s: %s" % (
                    r.rc, " (timed out)" if r.timed_out else "", r.last_err()))
            for x in lines:
                tgt = ">= 5 M/s" if x.get("scheduler") in ("rm", "edf") else None
                s.row("%s, %d tasks, 1 thread" % (x["scheduler"], x["tasks"]),
                      "simulated jobs/s", x["jobs_per_s"], "jobs/s", target=tgt,
                      met=(x["jobs_per_s"] >= 5e6) if tgt else None,
                      note="per CPU-second %.3g" % x.get("jobs_per_cpu_s", 0))
        self.sim_output(s)
        if not ana:
            s.skip("bench_analysis", "sets/s", "bench_analysis not built")
        else:
            to = 60 if self.quick else 600
            r = run([ana] + aa, self.work, self.tag("bench_analysis"), timeout=to)
            lines = json_lines(r.stdout)
            s.raw["bench_analysis"] = lines
            for x in lines:
                if x.get("work") != "rta+qpa":
                    continue
                tgt = ">= 100 k/s" if x["threads"] >= 2 else None
                s.row("RTA + QPA, %d tasks, %d thread%s" % (x["tasks"], x["threads"],
                                                           "s" if x["threads"] > 1 else ""),
                      "analysed task sets/s", x["sets_per_s"], "sets/s", target=tgt,
                      met=(x["sets_per_s"] >= 1e5) if tgt else None)
            if r.rc != 0 or not any(x.get("work") == "rta+qpa" for x in lines):
                s.skip("bench_analysis", "sets/s", "bench_analysis %s%s: %s" % (
                    "exit %s" % r.rc, " (timed out after %d s)" % to if r.timed_out else "",
                    r.last_err()))

    def sim_output(self, s):
        """`rtframe simulate` as a user runs it: instances.csv written, and --no-records."""
        conf = self.cfg("sim20.yaml")
        args = []  # 100 s simulated, about 0.8 M jobs: start-up is not what is measured
        # the default copies the schedule's repeating hyperperiods (simulate --help);
        # --no-repeat simulates every instant: the engine's own speed, no target
        for no_rec, every, tgt in ((False, False, 5e6), (True, False, 20e6),
                                   (False, True, None), (True, True, None)):
            rates = []
            jobs, rep = 0, None
            for i in range(1 if self.quick else 3):
                out = os.path.join(self.work, "sim20-%s%s-%d" % (
                    "nr" if no_rec else "csv", "-every" if every else "", i))
                r = run([self.rtframe, "simulate", conf, "--out", out, "--force", "--quiet"] +
                        args + (["--no-records"] if no_rec else []) +
                        (["--no-repeat"] if every else []), self.work,
                        self.tag("simulate"), discard_stdout=True)
                if r.rc != 0:
                    s.skip("rtframe simulate", "jobs/s", "exit %d: %s" % (r.rc, r.last_err()))
                    return
                sm = self.summary(out)
                jobs = sm["jobs"]
                rep = (sm.get("simulation") or {}).get("repeated")
                rates.append(jobs / r.wall_s)
            case = "rtframe simulate, 20 tasks (%d jobs), %s%s" % (
                jobs, "--no-records (summary only)" if no_rec else "instances.csv written",
                ", --no-repeat (every instant simulated)" if every else "")
            note = ("the schedule of the first %g ms repeats: copied %d times" % (
                rep["period_ns"] / 1e6, rep["copies"]) if rep else "no hyperperiod copied")
            v = med(rates)
            s.row(case, "jobs/s, whole command", v, "jobs/s",
                  target=">= %g M/s" % (tgt / 1e6) if tgt else None,
                  met=(v >= tgt if v is not None else None) if tgt else None, note=note)

    # ------------------------------------------------------------ 7. memory
    def step_memory(self):
        s = self.new_step("memory", 7, "Peak memory of rtframe run")
        dur = 2 if self.quick else 5
        s.settings = {"duration_s": dur, "measure": "peak resident size (VmHWM) of the "
                      "rtframe process, read every 20 ms while it runs (wait4's ru_maxrss "
                      "counts the driver's own address space, which the child has "
                      "until its exec)"}
        if not self.root:
            s.skip("paper, 100 tasks", "peak RSS", "needs root (real-time policies)")
            return
        for name, conf in (("paper (1 task)", os.path.join(self.src, "configs", "paper.yaml")),
                           ("100 tasks", self.cfg("tasks100.yaml"))):
            for traced in (True, False):
                seen = {}

                def look(pid):
                    seen["top"] = top_mappings(pid)
                r, d = self.rtframe_run(conf, "mem", ["--duration", "%ds" % dur] +
                                        ([] if traced else ["--no-trace"]),
                                        probe=(1.0 + dur / 2.0, look))
                case = "%s, %s" % (name, "traced" if traced else "--no-trace")
                if r.rc != 0:
                    s.skip(case, "peak RSS", "rtframe run exit %d: %s" % (r.rc, r.last_err()))
                    continue
                sm = self.summary(d)
                limit = {("paper (1 task)", True): 24, ("paper (1 task)", False): 12,
                         ("100 tasks", True): 48}.get((name, traced))
                peer = getattr(self, "rtapp_rss_mib", None) if name.startswith("paper") else None
                mib = r.maxrss_kib / 1024
                s.row(case, "peak RSS", mib, "MiB",
                      peer="rt-app (step 2's set)" if peer is not None else None,
                      peer_value=peer, target="<= %d MiB" % limit if limit else None,
                      met=(mib <= limit) if limit else None,
                      note="%d jobs, memory locked: %s" % (sm["jobs"], sm.get("memory_locked")))
                s.raw[case] = {"maxrss_kib": r.maxrss_kib, "jobs": sm["jobs"],
                               "largest_mappings_kib": seen.get("top")}
                if seen.get("top"):
                    s.notes.append("%s: largest resident mappings mid-run: %s" % (
                        case, ", ".join("%s %.1f MiB" % (k, v / 1024) for k, v in seen["top"])))

    def foreign(self, st, snap0):
        """Record the other processes' real-time threads seen while step st ran;
        True when there were any (the step is disturbed)."""
        n0, b0, seen0 = snap0
        n1, b1, seen1 = self.monitor.snapshot()
        during = {k: v - seen0.get(k, 0) for k, v in seen1.items() if v > seen0.get(k, 0)}
        samples, busy = n1 - n0, b1 - b0
        st.raw["foreign_rt"] = {"samples": samples, "busy_samples": busy, "threads": [
            {"command": k[0], "policy": k[1], "priority": k[2], "samples": v}
            for k, v in sorted(during.items(), key=lambda kv: -kv[1])]}
        if not during:
            return False
        top = sorted(during.items(), key=lambda kv: (-kv[0][2], -kv[1]))[:2]
        st.notes.append(
            "other processes ran real-time threads during this step (seen in %d of %d "
            "samples, e.g. %s): figures of real-time runs may be disturbed" % (
                busy, samples, "; ".join("'%s' %s %d" % (k[0], k[1], k[2]) for k, _ in top)))
        return True

    # ------------------------------------------------------------ output
    def markdown(self, meta):
        m = meta["machine"]
        L = ["# rtframe benchmarks (%s run)" % meta["mode"], ""]
        L.append("Machine: %s, %s cores (%s), Linux %s, virtualization: %s%s; %s; "
                 "commit %s%s; load average at start %s, at end %s; took %.0f s." % (
                     m["cpu_model"] or "unknown CPU", m["cores"],
                     ",".join(str(c) for c in m["cpus_usable"]), m["kernel"].split()[0],
                     m["virtualization"], ", PREEMPT_RT" if m["preempt_rt"] else "",
                     m["date_utc"], (m["commit"] or "unknown")[:12],
                     " (tree modified)" if m["tree_dirty"] else "",
                     " ".join((m["loadavg_start"] or "").split()[:3]),
                     " ".join((meta["loadavg_end"] or "").split()[:3]), meta["elapsed_s"]))
        L.append("Tools: " + ", ".join("%s %s" % (k, v) for k, v in meta["tools"].items()
                                       if v) + ".")
        L.append("")
        L.append("Medians of the per-run figures; ratio = rtframe / peer; both sides run "
                 "back to back in one invocation. Targets are informative (never asserted).")
        L.append("")
        L.append("| # | Case | Metric | rtframe | Peer | Ratio | Target |")
        L.append("|---|---|---|---|---|---|---|")

        def cell(x):
            return str(x).replace("|", "\\|").replace("\n", " ")
        for st in self.steps:
            for r in st.rows:
                if r["skipped"]:
                    L.append("| %d | %s | %s | skipped: %s | | | |" % (
                        st.number, cell(r["case"]), cell(r["metric"]), cell(r["skipped"])))
                    continue
                val = fmt(r["rtframe"], r["unit"])
                if r.get("note"):
                    val += " (%s)" % r["note"]
                peer = ""
                if r["peer"]:
                    peer = "%s: %s" % (r["peer"], fmt(r["peer_value"], r["unit"]))
                rt = "%.2f" % r["ratio"] if r["ratio"] is not None else ""
                tg = r["target"] or ""
                if tg and r["met"] is not None:
                    tg += " (%s)" % ("met" if r["met"] else "not met")
                L.append("| %d | %s | %s | %s | %s | %s | %s |" % (
                    st.number, cell(r["case"]), cell(r["metric"]), cell(val), cell(peer), rt,
                    cell(tg)))
        notes = [(st, n) for st in self.steps for n in st.notes]
        if notes:
            L.append("")
            L.append("Notes:")
            for st, n in notes:
                L.append("- %d. %s" % (st.number, n))
        L.append("")
        L.append("Settings of every step and the per-run figures: latest.json. "
                 "How to run and what each number means: bench/README.md.")
        return "\n".join(L) + "\n"

    def main(self):
        meta = {"file_version": 1, "mode": "quick" if self.quick else "full"}
        meta["machine"] = self.machine()
        meta["tools"] = self.tools()
        if not os.access(self.rtframe, os.X_OK):
            print("bench: %s is missing; build first" % self.rtframe, file=sys.stderr)
            return 2
        self.log("mode %s, work dir %s, measured CPU %d" % (meta["mode"], self.work, self.cpu))
        self.monitor.start()
        for sid in STEPS:
            if not self.wanted(sid):
                continue
            fn = getattr(self, "step_" + sid)
            repeats = 0 if self.quick or sid not in REALTIME_STEPS else DISTURBED_REPEATS
            for attempt in range(repeats + 1):
                first = len(self.steps)
                snap0 = self.monitor.snapshot()
                try:
                    fn()
                except Exception as e:  # a broken step is reported, the others still run
                    st = self.steps[-1] if self.steps and self.steps[-1].id == sid else \
                        self.new_step(sid, STEPS.index(sid) + 1, sid)
                    st.skip("-", "step failed", "%s: %s" % (type(e).__name__, e))
                st = self.steps[-1]
                disturbed = self.foreign(st, snap0)
                st.raw["attempts"] = attempt + 1
                if not disturbed:
                    if attempt:
                        st.notes.append("quiet on attempt %d of %d (the earlier attempts "
                                        "were disturbed and discarded)" % (
                                            attempt + 1, repeats + 1))
                    break
                if attempt == repeats:
                    if repeats:
                        st.notes.append("stayed disturbed in all %d attempts: its "
                                        "real-time figures are not results" % (repeats + 1))
                    break
                self.log("step %s disturbed by other real-time threads: repeating "
                         "(attempt %d of %d)" % (sid, attempt + 2, repeats + 1))
                del self.steps[first:]  # the disturbed attempt is discarded
        self.monitor.stop.set()
        meta["loadavg_end"] = open("/proc/loadavg").read().strip()
        meta["elapsed_s"] = round(time.monotonic() - self.t_start, 1)
        md = self.markdown(meta)
        doc = dict(meta, steps=[st.as_json() for st in self.steps])
        os.makedirs(self.out, exist_ok=True)
        for name, text in (("latest.json", json.dumps(doc, indent=1) + "\n"),
                           ("latest.md", md)):
            tmp = os.path.join(self.out, name + ".tmp")
            with open(tmp, "w") as f:
                f.write(text)
            os.chmod(tmp, 0o644)
            os.replace(tmp, os.path.join(self.out, name))
        sys.stdout.write(md)
        print("bench: wrote %s and %s" % (os.path.join(self.out, "latest.json"),
                                          os.path.join(self.out, "latest.md")), file=sys.stderr)
        if self.a.keep:
            print("bench: kept %s" % self.work, file=sys.stderr)
        else:
            shutil.rmtree(self.work, ignore_errors=True)
        empty = [(st.number, r["metric"]) for st in self.steps for r in st.rows
                 if r["skipped"] is None and r["rtframe"] is None]
        silent = [st.number for st in self.steps if not st.rows]
        if empty or silent:
            print("bench: rows without a number or a reason: %s %s" % (empty, silent),
                  file=sys.stderr)
            return 1
        return 0


def main():
    ap = argparse.ArgumentParser(description="rtframe benchmarks against peers "
                                 "(use bench/run.sh)")
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out")
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--only", type=lambda v: v.split(","))
    a = ap.parse_args()
    if a.only:
        bad = [x for x in a.only if x not in STEPS]
        if bad:
            ap.error("--only: unknown step %s (steps: %s)" % (",".join(bad), ",".join(STEPS)))
    return Bench(a).main()


if __name__ == "__main__":
    sys.exit(main())
