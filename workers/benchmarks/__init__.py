"""Simulator-side benchmarks (libsumo vs a TraCI loop), called by `ars-dist bench`."""
