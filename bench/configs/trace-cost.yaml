# trace-cost.yaml - bench/run.sh step 3: the same set traced (the default) and with
# --no-trace, back to back. Four load tasks with the same 50 us of CPU time per job,
# so the jobs of all tasks can be pooled, at 1, 2, 4 and 5 ms (1950 jobs/s, one
# rtframe:job event each), rate monotonic, utilization by wcet 0.195 (by the 50 us
# actually spent, 0.0975).
#
#   rtframe run bench/configs/trace-cost.yaml --duration 2s
name: trace-cost
duration: 10s
scheduler: rm
tasks:
  - {name: t1, kind: load, period: 1ms, wcet: 100us, load: {exec: 50us}}
  - {name: t2, kind: load, period: 2ms, wcet: 100us, load: {exec: 50us}}
  - {name: t4, kind: load, period: 4ms, wcet: 100us, load: {exec: 50us}}
  - {name: t5, kind: load, period: 5ms, wcet: 100us, load: {exec: 50us}}
