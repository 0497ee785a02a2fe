# fuzz seed adapted from tests/data/config (kind probe -> quadrotor)
name: base
duration: 2s
scheduler: rm
tasks:
  - name: a
    kind: quadrotor
    period: 10ms
    jitter: 99999999999s
    quadrotor:
      mass: 1.5
