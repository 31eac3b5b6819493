"""Ray plumbing: the session (local or a cluster), the pool of rollout actors with its fault handling,
and the typed messages between the driver and the workers."""
