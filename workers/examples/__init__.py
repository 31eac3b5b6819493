"""A toy env (a user's env factory in its smallest form) and the deep-RL baselines (SB3)."""
