# CLI test fixture: real kinds (load) and schedulers (rm), checked with rtframe check
name: cli
duration: 1s
scheduler: rm
tasks:
  - name: burn
    kind: load
    period: 10ms
    wcet: 12ms
    load:
      exec: 2ms
