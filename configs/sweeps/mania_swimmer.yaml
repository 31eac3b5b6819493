# Mania et al. (2018) Table 1, ARS V2-t on swimmer: 10 training seeds (issue 35: enough to tell a 1-in-3 from a 3-in-3 rate), the final policy on 10 test seeds.
name: mania_swimmer
base: ../mujoco/swimmer.yaml
grid:
  seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
controllers: [ars]
parallel: 2
