"""What users run on top of the pool: training (Algorithm 1), evaluation, sweeps, reports, benchmarks,
and the README's results tables."""
