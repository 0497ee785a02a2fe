# hover: f_i = m g / 4 with Table 1 parameters; the drone stays at the origin.
name: plant-hover
duration: 1s
scheduler: rm
tasks:
  - name: plant
    kind: quadrotor
    period: 25ms
    quadrotor:
      forces: [3.4335, 3.4335, 3.4335, 3.4335]
