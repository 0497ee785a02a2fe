# invalid: mass must be > 0 (line 10).
name: plant-bad
duration: 1s
scheduler: rm
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    quadrotor:
      mass: -1
