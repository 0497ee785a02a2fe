# loader test fixture (tests/test_config.c registers kind 'probe' and scheduler 'tsched')
name: base
duration: 2s
scheduler: tsched
tasks:
  - name: a
    kind: probe
    period: 10ms
    cpu: -2
    probe:
      gain: 1.5
