"""Beyond the paper's one intersection: the platoon on a route through k fixed-time signals, on a
generated corridor or on the user's own SUMO network."""
