# mixed-edf.yaml - the set of mixed-rm.yaml under earliest deadline first.
#
# Every task is a SCHED_DEADLINE reservation (edf: runtime = wcet, deadline = D,
# period = T), so each one declares its wcet; the kernel's constant bandwidth server
# throttles a job that runs past its wcet, so an overrun only ever delays the task
# that overran. Affinity: SCHED_DEADLINE threads must be allowed on every CPU of
# their root domain, so this set is global EDF over all CPUs (no `cpu:` pins, no
# `partition:`; see schedulers/edf.c). Admission is checked before anything runs:
# bandwidth asked 0.48, available (sched_rt_runtime_us / sched_rt_period_us minus
# the fair server's share) x CPUs.
#   plant       the paper's quadrotor model, one 10 ms Euler step per job
#   controller  PD hover controller closing the loop through a lock-free channel
#   filter      4 ms of CPU time every 25 ms (budget 5 ms)
#   logger      10 ms of CPU time every 50 ms (budget 12 ms)
#
#   rtframe check configs/mixed-edf.yaml
#   rtframe run   configs/mixed-edf.yaml --duration 2s
name: mixed-edf
duration: 10s
scheduler: edf
tasks:
  - name: plant
    kind: quadrotor
    period: 10ms
    wcet: 200us
    quadrotor:
      dynamics: reduced
      integrator: euler
      initial:
        position: [0, 0, 1]
        attitude: [0, 0, 0]
        velocity: [0, 0, 0]
        angular_velocity: [0, 0, 0]
      forces: [3.4335, 3.4335, 3.4335, 3.4335]
  - name: controller
    kind: controller
    period: 10ms
    wcet: 200us
    controller:
      plant: plant
      setpoint: {position: [0, 0, 2], yaw: 0}
  - name: filter
    kind: load
    period: 25ms
    wcet: 5ms
    load: {exec: 4ms}
  - name: logger
    kind: load
    period: 50ms
    wcet: 12ms
    load: {exec: 10ms}
