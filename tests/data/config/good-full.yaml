# loader test fixture (tests/test_config.c registers kind 'probe' and scheduler 'tsched')
name: full-set.v2
duration: 1.5s
scheduler: tsched:7
cpus: [0, 1]
partition: worst-fit
tasks:
  - name: plant
    kind: probe
    period: 25ms
    deadline: 20ms
    wcet: 5ms
    bcet: 1500us
    offset: 1ms
    jitter: 100us
    blocking: 200ns
    priority: -19
    cpu: 1
    on_overrun: skip
    probe:
      gain: 0.0116
      count: -300
      flag: yes
      mode: fast
      vec: [1.25, -2.5, 3e-3]
      list:
        - 4
        - 0x10
        - -7
      inner:
        a: 2147483647
      opts: [red, blue]
      label: "quoted, with: punctuation # and a hash"
      steps:
        - at: 5s
          v: 1.0
        - at: 7.5s
          v: -1.0
  - name: ctl_2
    kind: other
    period: 10ms
    wcet: 2ms
    other:
      n: 3
  - name: idle
    kind: bare
    period: 1s
