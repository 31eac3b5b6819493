# Issue 35 item 1: mania_swimmer.yaml as V1-t (ars.normalize: false: θ acts on the raw state, no statistics),
# Mania et al.'s fastest variant on Swimmer (100 episodes in their Table 1); the same budget and settings
# otherwise. 10 training seeds, the final policy on 10 test seeds.
name: mania_swimmer_v1
base: ../mujoco/swimmer.yaml
set: {ars.normalize: false}
grid:
  seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
controllers: [ars]
parallel: 1
