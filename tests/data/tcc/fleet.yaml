# fleet.yaml - one quadrotor task stepping a fleet of drones per job (tests/test_compare.c:
# `rtframe sweep --set tasks.plant.quadrotor.fleet=1,50,100,200` must come out linear).
# The full Euler-Lagrange model with RK4 makes each drone's step cost about a microsecond,
# well above the run-to-run noise of a mostly idle CPU.
name: fleet
duration: 500ms
scheduler: rm
tasks:
  - name: plant
    kind: quadrotor
    period: 2ms
    quadrotor:
      dynamics: full
      integrator: rk4
      fleet: 1
