# fuzz seed adapted from tests/data/config (kind probe -> quadrotor)
name: base
duration: 2s
scheduler: rm
tasks:
  - name: a
    kind: quadrotr
    period: 10ms
