# fuzz seed adapted from tests/data/config (kind probe -> quadrotor)
name: base
duration: 2s
scheduler: rm
tasks:
  - name: a
    kind: quadrotor
    period: 10ms
    quadrotor:
      mass: 1.5
      inertia: [1, 2]
