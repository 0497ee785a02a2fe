# fuzz seed adapted from tests/data/config (kind probe -> quadrotor)
name: anchors
duration: 1s
scheduler: rm
tasks:
  - name: a
    kind: quadrotor
    period: 10ms
    quadrotor: &shared
      mass: 2.0
      inertia: [1, 2, 3]
  - name: b
    kind: quadrotor
    period: 20ms
    quadrotor: *shared
