# two-task-fifo.yaml - the set bench/run.sh step 2 runs in rtframe and in rt-app
# (Debian's rt-app), under SCHED_FIFO. Its twin for SCHED_DEADLINE is
# two-task-edf.yaml; bench/driver.py writes the equivalent rt-app JSON from the
# same numbers (and checks them against `rtframe check --json` of this file).
#
#   plant  the paper's quadrotor model (Eq. 50, explicit Euler, Table 1), one 25 ms
#          step per job; about 5 us of CPU time here. rt-app: "run": 5 (us of
#          calibrated loops), timer period 25000 us, absolute mode
#   load   synthetic load, 2 ms of CPU time every 10 ms. rt-app: "runtime": 2000
#          (a 2 ms spin on the clock; rtframe's exec spins on the thread CPU clock)
# Priorities in rate-monotonic order (shorter period, higher priority), both tasks
# pinned to the same CPU so that they interfere (bench/run.sh sets `cpu` to the last
# online CPU): utilization by wcet 0.02 + 0.25, by the time actually spent about
# 0.0002 + 0.2.
#
#   rtframe run bench/configs/two-task-fifo.yaml --duration 2s
name: two-task-fifo
duration: 10s
scheduler: fifo
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    wcet: 500us
    priority: 79
    cpu: 1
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
    priority: 80
    cpu: 1
    load: {exec: 2ms}
