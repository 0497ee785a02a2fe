# loader test fixture (tests/test_config.c registers kind 'probe' and scheduler 'tsched')
name: anchors
duration: 1s
scheduler: tsched
tasks:
  - name: a
    kind: probe
    period: 10ms
    probe: &shared
      gain: 2.0
      vec: [1, 2, 3]
  - name: b
    kind: probe
    period: 20ms
    probe: *shared
