# Issue 35: the engine's α on Swimmer, tuned as EvoTorch's centre learning rate was (results/peers/tuning/
# swimmer_evotorch): four candidates around Mania et al.'s 0.02, one training seed (100, not one of the reported
# 0–4), the config's 2000 episodes, judged on the validation seeds only (the in-training evaluations and the
# final policy's). The rule, as for EvoTorch: the fewest episodes to 325, else the highest last validation return.
name: mania_swimmer_alpha
base: ../mujoco/swimmer.yaml
split: validation
grid:
  ars.step_size: [0.005, 0.01, 0.02, 0.04]
  seed: [100]
controllers: [ars]
parallel: 1
