# CLI test fixture: real kinds (load) and schedulers (rm), checked with rtframe check
name: cli
duration: 1s
scheduler: rm
tasks:
  - name: burn
    kind: load
    period: 10ms
    priority: 5x
    load:
      exec: 2ms
