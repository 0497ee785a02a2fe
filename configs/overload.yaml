# overload.yaml - an overloaded set: what rtframe does when jobs cannot keep up.
#
# `hog` demands 15 ms of CPU time every 10 ms: a utilization of 1.5 on the one CPU a
# thread can use at a time, so it cannot keep up under any policy. Its wcet (the
# budget rm/edf plan with, and edf's SCHED_DEADLINE runtime) is declared as 9 ms, as
# if someone had underestimated it; the declared total utilization is
# 0.9 + 0.24 + 0.24 = 1.38 > 1. The other two declare a budget with some margin
# over what they use (under edf a job that overruns its budget by even a few
# microseconds waits for the next period).
#   rm   hog has the shortest period, so the highest SCHED_FIFO priority: it keeps
#        one CPU busy, every one of its jobs misses, and the late jobs run back to
#        back (on_overrun: continue); the others run beside it on another CPU, or
#        miss as well on a single-CPU machine.
#   edf  the kernel's bandwidth server throttles hog to 9 ms per 10 ms: each hog job
#        takes two periods, its misses grow, and the other tasks are protected.
# `logger` uses on_overrun: skip: a job whose whole period passed before it could
# start is dropped and counted as skipped (a miss), instead of running late.
# Either way the run ends about one period after its duration: after the end, a
# pending job whose deadline has passed is dropped (counted), not started.
#
#   rtframe run configs/overload.yaml --duration 2s
#   rtframe run configs/overload.yaml --duration 2s --scheduler edf
#   rtframe tcc runs/overload-*/            # the misses, job by job
name: overload
duration: 5s
scheduler: rm
tasks:
  - name: hog
    kind: load
    period: 10ms
    wcet: 9ms
    load: {exec: 15ms}
  - name: control
    kind: load
    period: 25ms
    wcet: 6ms               # 1 ms of margin over exec: edf's budget must cover it
    load: {exec: 5ms}
  - name: logger
    kind: load
    period: 50ms
    wcet: 12ms
    on_overrun: skip
    load: {exec: 10ms}
