# CLI test fixture: real kinds (load) and schedulers (rm), checked with rtframe check
name: cli
duration: 1s
scheduler: rm
tasks:
  - name: burn
    kind: load
    period: 10ms
    wcet: 3ms
    load:
      exec: 2ms
  - name: bg
    kind: load
    period: 40ms
    deadline: 30ms
    wcet: 4ms
    load:
      exec: 1ms
