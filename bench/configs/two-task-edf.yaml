# two-task-edf.yaml - the set of two-task-fifo.yaml under SCHED_DEADLINE (the `edf`
# policy: runtime = wcet, deadline = D, period = T), for bench/run.sh step 2 against
# rt-app's SCHED_DEADLINE ("dl-runtime", "dl-deadline", "dl-period" in us).
# SCHED_DEADLINE threads cannot be pinned to one CPU (their mask must span the root
# domain, see schedulers/edf.c), so here both tasks, in rtframe and in rt-app, run
# unpinned under the kernel's global EDF.
#
#   rtframe run bench/configs/two-task-edf.yaml --duration 2s
name: two-task-edf
duration: 10s
scheduler: edf
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    wcet: 500us
    quadrotor:
      dynamics: reduced
      integrator: euler
      initial:
        position: [0, 0, 1]
      forces: [3.4335, 3.4335, 3.4335, 3.4335]   # hover: m g / 4
  - name: load
    kind: load
    period: 10ms
    wcet: 2500us
    load: {exec: 2ms}
