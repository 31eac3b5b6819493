"""What a run leaves on disk: the run folder and its lock, checkpoints, the MCAP rollout log, provenance."""
