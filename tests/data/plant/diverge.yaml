# diverges at the first step: psi' theta' overflows in Eq. (50).
name: plant-diverge
duration: 1s
scheduler: rm
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    quadrotor:
      initial: {angular_velocity: [1e200, 1e200, 0]}
