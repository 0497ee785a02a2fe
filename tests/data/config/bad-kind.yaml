# loader test fixture (tests/test_config.c registers kind 'probe' and scheduler 'tsched')
name: base
duration: 2s
scheduler: tsched
tasks:
  - name: a
    kind: quadrotr
    period: 10ms
