# loader test fixture (tests/test_config.c registers kind 'probe' and scheduler 'tsched')
name: base
duration: 2s
scheduler: tsched
tasks:
  - name: a
    kind: probe
    period: 10ms
    priority: 1x
    probe:
      gain: 1.5
