# two quadrotor tasks: `rtframe plant` needs --task to choose.
name: plant-two
duration: 500ms
scheduler: rm
tasks:
  - name: a
    kind: quadrotor
    period: 25ms
    quadrotor:
      forces: [3.4335, 3.4335, 3.4335, 3.4335]
  - name: b
    kind: quadrotor
    period: 50ms
    quadrotor:
      forces: [0, 0, 0, 0]
