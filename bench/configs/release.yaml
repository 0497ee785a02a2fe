# release.yaml - release precision (bench/run.sh step 1, against cyclictest).
#
# One periodic task with almost no work (10 us of CPU time per job), SCHED_FIFO
# priority 80 (the `fifo` policy takes `priority:` as written), pinned to one CPU.
# bench/run.sh overrides the period (1 ms, 25 ms), the CPU and the duration with
# --set / --duration so that cyclictest runs with exactly the same settings:
#   cyclictest -m -p 80 -i <period us> -D <duration> -a <cpu>
# Release latency is start_ns - arrival_ns of every job (instances.csv), the same
# quantity cyclictest reports (wake-up time minus the programmed expiry).
# on_overrun: skip, because cyclictest skips the periods it missed (after a wake-up
# more than a period late it sleeps to the next expiry still ahead, one sample for
# the stall); under `continue` rtframe would run every missed release back to back,
# each a sample with a latency of up to the stall, and a single stall would weigh
# hundreds of times in the percentiles.
#
#   rtframe run bench/configs/release.yaml --duration 2s
name: release
duration: 10s
scheduler: fifo
tasks:
  - name: tick
    kind: load
    period: 1ms
    priority: 80
    cpu: 1
    on_overrun: skip
    load: {exec: 10us}
