# Issue 35 item 1: mania_swimmer.yaml with the raw action passed to the env (workers.clip_actions: false), as
# Mania et al.'s code and tools/reference_ars do — MuJoCo clamps the controls itself, the control cost counts
# the raw action. 10 training seeds, the final policy on 10 test seeds.
name: mania_swimmer_noclip
base: ../mujoco/swimmer.yaml
set: {workers.clip_actions: false}
grid:
  seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
controllers: [ars]
parallel: 2
