# Issue 35: mania_swimmer.yaml at the α that mania_swimmer_alpha.yaml chose on the validation seeds (0.005:
# 325 at 240 episodes on training seed 100, 0.04 at 400 then down to 149, 0.01 at 1560, 0.02 never), the same 10
# training seeds, budget and settings otherwise; the final policy on 10 test seeds. Against results/mania/swimmer
# in docs/gymnasium.md's implementations table.
name: mania_swimmer_tuned_alpha
base: ../mujoco/swimmer.yaml
set: {ars.step_size: 0.005}
grid:
  seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
controllers: [ars]
parallel: 1
