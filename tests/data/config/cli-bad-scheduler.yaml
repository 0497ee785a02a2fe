# CLI test fixture: real kinds (load) and schedulers (rm), checked with rtframe check
name: cli
duration: 1s
scheduler: rn
tasks:
  - name: burn
    kind: load
    period: 10ms
    load:
      exec: 2ms
