# mixed-rm.yaml - a closed-loop quadrotor next to background load, rate monotonic.
#
# Four periodic tasks on SCHED_FIFO, priorities ordered by period (rm: the shorter
# the period, the higher the priority; the band is --prio-range, default 10-89):
#   plant       the paper's quadrotor model (Eqs. 50-52, Table 1), one Euler step of
#               10 ms per job, driven by the controller's rotor forces
#   controller  PD altitude/attitude controller (tasks/rtf_controller.h): reads the
#               plant's latest state, writes forces through a lock-free channel;
#               holds a hover at 2 m above the start point
#   filter      synthetic load: 4 ms of CPU time every 25 ms
#   logger      synthetic load: 10 ms of CPU time every 50 ms
# Utilization (wcet / period): 0.02 + 0.02 + 0.2 + 0.24 = 0.48, schedulable under
# rm on one CPU (Liu & Layland bound for 4 tasks: 0.757), so no task should miss.
#
#   rtframe check configs/mixed-rm.yaml
#   rtframe run   configs/mixed-rm.yaml              # 10 s; --duration 2s for less
#   rtframe run   configs/mixed-rm.yaml --scheduler dm
# The same set under SCHED_DEADLINE: configs/mixed-edf.yaml.
name: mixed-rm
duration: 10s
scheduler: rm
tasks:
  - name: plant
    kind: quadrotor
    period: 10ms
    wcet: 200us
    quadrotor:
      dynamics: reduced       # Eq. (50); Table 1 airframe by default
      integrator: euler       # the paper's method
      initial:
        position: [0, 0, 1]
        attitude: [0, 0, 0]
        velocity: [0, 0, 0]
        angular_velocity: [0, 0, 0]
      forces: [3.4335, 3.4335, 3.4335, 3.4335]   # hover (m g / 4) until the first command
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
