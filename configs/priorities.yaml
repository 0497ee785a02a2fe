# priorities.yaml - the paper's priority experiment: its plant (configs/paper.yaml:
# the quadrotor model as one 25 ms task, Euler, Table 1) under SCHED_OTHER with a
# nice value, as in Delgado-Reyes et al. 2022, Figures 11-19 (priorities 19, 9, 0,
# -9, -19 are nice values: lower is favoured).
#
# The `nice` policy takes the nice value from the scheduler's argument (nice:N sets
# it for every task) or, without one, from each task's `priority:`:
#   rtframe run configs/priorities.yaml                       # nice 0 (as written)
#   rtframe run configs/priorities.yaml --scheduler nice:19   # least favoured
#   rtframe run configs/priorities.yaml --scheduler nice:-19  # most (needs root)
#   rtframe compare configs/priorities.yaml --schedulers nice:19,nice:9,nice:0,nice:-9,nice:-19
# SCHED_OTHER is not a real-time policy: the summary says "real_time": false, and
# the TCC analysis (rtframe tcc) shows how much the mean execution time and its bound
# move with the priority.
name: priorities
duration: 20s
scheduler: nice:0
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    priority: 0
    quadrotor:
      mass: 1.4
      arm_length: 1.0
      inertia: [0.0116, 0.0116, 0.0232]
      gravity: 9.81
      dynamics: reduced
      integrator: euler
      dt: 25ms
      initial:
        position: [0, 0, 0]
        attitude: [0, 0, 0]
        velocity: [0, 0, 0]
        angular_velocity: [0, 0, 0]
      forces: [3.4535, 3.4535, 3.4535, 3.4535]         # 0 s: climb
      schedule:
        - {at: 2s,    forces: [3.43524, 3.43176, 3.43524, 3.43176]}  # yaw +
        - {at: 3s,    forces: [3.43176, 3.43524, 3.43176, 3.43524]}  # yaw -
        - {at: 4s,    forces: [3.43466, 3.4335, 3.43234, 3.4335]}    # pitch +
        - {at: 4.5s,  forces: [3.43234, 3.4335, 3.43466, 3.4335]}    # pitch -
        - {at: 5s,    forces: [3.4335, 3.4335, 3.4335, 3.4335]}      # hover
        - {at: 6s,    forces: [3.4335, 3.43466, 3.4335, 3.43234]}    # roll +
        - {at: 6.5s,  forces: [3.4335, 3.43234, 3.4335, 3.43466]}    # roll -
        - {at: 7s,    forces: [3.4335, 3.4335, 3.4335, 3.4335]}      # hover
        - {at: 10s,   forces: [3.43234, 3.4335, 3.43466, 3.4335]}    # pitch -
        - {at: 10.5s, forces: [3.43466, 3.4335, 3.43234, 3.4335]}    # pitch +
        - {at: 11s,   forces: [3.4335, 3.4335, 3.4335, 3.4335]}      # hover
        - {at: 12s,   forces: [3.4335, 3.43234, 3.4335, 3.43466]}    # roll -
        - {at: 12.5s, forces: [3.4335, 3.43466, 3.4335, 3.43234]}    # roll +
        - {at: 13s,   forces: [3.4335, 3.4335, 3.4335, 3.4335]}      # hover
        - {at: 14s,   forces: [3.4135, 3.4135, 3.4135, 3.4135]}      # descend
        - {at: 15s,   forces: [3.4335, 3.4335, 3.4335, 3.4335]}      # hover
        - {at: 18s,   forces: [3.4535, 3.4535, 3.4535, 3.4535]}      # brake the descent
        - {at: 19s,   forces: [3.4335, 3.4335, 3.4335, 3.4335]}      # hover
