# fleet.yaml - the plant benchmark's task (bench/bench_plant, fleet part; bench/run.sh
# step 4). One quadrotor task with the paper's model (Eq. 50, explicit Euler,
# Table 1 airframe) hovering (f_i = m g / 4); bench_plant overrides `fleet` (10^4,
# 10^5 drones per job) and `threads` (1, 2 OpenMP threads) and calls the kind's job
# back to back. Each drone but the first starts with the kind's seeded +-1 cm /
# +-1 mrad perturbation, so the fleet does not collapse into identical states.
#
#   rtframe run bench/configs/fleet.yaml --set tasks.fleet.quadrotor.fleet=10000
name: fleet
duration: 2s
scheduler: rm
tasks:
  - name: fleet
    kind: quadrotor
    period: 25ms
    quadrotor:
      dynamics: reduced
      integrator: euler
      dt: 1ms
      initial:
        position: [0, 0, 10]
      forces: [3.4335, 3.4335, 3.4335, 3.4335]   # hover: m g / 4 (Table 1)
      fleet: 1
      threads: 1
