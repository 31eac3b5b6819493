# Mania et al. (2018) Table 1, ARS V2-t on walker2d: 5 training seeds (issue 35 item 2), the final policy on 10 test seeds.
name: mania_walker2d
base: ../mujoco/walker2d.yaml
grid:
  seed: [0, 1, 2, 3, 4]
controllers: [ars]
parallel: 2
