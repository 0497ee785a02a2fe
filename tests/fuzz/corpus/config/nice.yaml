# fuzz seed: nice policy with priorities
name: mixed
duration: 2s
scheduler: nice:19
cpus: [0, 1]
partition: first-fit
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    wcet: 2ms
    priority: 10
    quadrotor:
      dynamics: full
      integrator: rk4
      dt: 5ms
      forces: [3.4335, 3.4335, 3.4335, 3.4335]
      schedule:
        - {at: 1s, forces: [3.5, 3.5, 3.5, 3.5]}
      fleet: 4
  - name: ctl
    kind: controller
    period: 10ms
    deadline: 5ms
    wcet: 1ms
    offset: 1ms
    controller:
      plant: plant
      setpoint: {position: [0, 0, 1], yaw: 0}
      kp_z: 4
      kd_z: 2.5
  - name: load1
    kind: load
    period: 10ms
    wcet: 3ms
    cpu: 1
    on_overrun: skip
    load: {exec: 2ms}
  - name: load2
    kind: load
    period: 100ms
    wcet: 20ms
    load:
      loops: 100000
      memory: 1MiB
