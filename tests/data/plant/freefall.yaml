# free fall with a step of 10 ms (not the period): 100 steps in 1 s, explicit Euler,
# z_k = -g dt^2 k (k - 1) / 2.
name: plant-freefall
duration: 1s
scheduler: rm
tasks:
  - name: drop
    kind: quadrotor
    period: 25ms
    quadrotor:
      dt: 10ms
      integrator: euler
      initial: {position: [1, 2, 3]}
