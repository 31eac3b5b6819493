# Mania et al. (2018) Table 1, ARS V2-t on ant (issue 35 item 2): 5 training seeds, the final policy on 10 test seeds.
name: mania_ant
base: ../mujoco/ant.yaml
grid:
  seed: [0, 1, 2, 3, 4]
controllers: [ars]
parallel: 1
