"""The worker side of ars-dist, installed as `ars_workers`: the Ray actor body (`rollout_worker`), the
rollout loop (`rollouts`), env factories (`env_factory`, `gym_env`); the paper's SUMO scenario and MDP in
`platoon/`; a toy env and the deep-RL baselines in `examples/`; the simulator benchmark in `benchmarks/`."""
