# CLI test fixture: real kinds (load) and schedulers (rm), checked with rtframe check
name: cli
duration: 1s
scheduler: rm
tasks:
  - name: burn
    kind: lod
    period: 10ms
