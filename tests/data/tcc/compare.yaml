# compare.yaml - two tasks with wcet, so both rm and edf accept the set (tests/test_compare.c).
name: cmp
duration: 500ms
scheduler: rm
tasks:
  - name: plant
    kind: quadrotor
    period: 10ms
    wcet: 2ms
    quadrotor:
      fleet: 10
  - name: load
    kind: load
    period: 20ms
    wcet: 3ms
    load:
      exec: 1ms
