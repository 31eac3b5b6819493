#!/usr/bin/env bash
# Issue 34's experiments, one after the other, from a separate clone at a fixed commit, resumable (a sweep
# skips its finished cells; the published ones are prefilled): item 2, how much ARS (and IDM, GLOSA) lose to
# actuated signals against the same grid run fixed-time (configs/sweeps/grid_{fixed,actuated}_1to1{,_residual}
# .yaml, published); item 5, the residual policy on RESCO's real junctions (configs/sweeps/resco_*.yaml; the
# networks come from PyPI with tools.fetch_resco); item 3, one policy over a network set against specialists
# on held-out intersections (configs/sweeps/intersections_*.yaml).
#
#   git clone REPO CLONE && cd CLONE && python3 -m venv .venv && . .venv/bin/activate && pip install -e .
#   setsid nohup cluster/background/issue34_queue.sh CLONE RUNS LOGS > LOGS/queue.out 2>&1 &
#
# SWEEPS="meter_quickstart meter_grid" runs only those, in that order (two queues side by side, one per core).
# GRID='scenario.network_names=[["19"],["18"]]' runs part of a sweep's grid (one lane of a sweep split over
# two queues, each with its own RUNS and LOGS; bank both into the same cluster/background/banked/SWEEP).
#
# Publish from the main checkout: python -m tools.publish RUNS/grid_fixed_1to1 results/grid_fixed_1to1 (and
# the same for the other three).
# A machine that ends with its session: before it does, bank each unfinished sweep's finished cells from the
# main checkout (python -m tools.publish --bank RUNS/SWEEP cluster/background/banked/SWEEP) and commit; the
# next run prefills them.
set -u
clone=${1:?clone} runs=${2:?runs folder} log=${3:?logs folder}
cd "$clone" && . .venv/bin/activate
mkdir -p "$runs" "$log"
. cluster/background/queue_steps.sh  # step, prefill
step fetch-resco python -m tools.fetch_resco
all="grid_fixed_1to1 grid_actuated_1to1 grid_fixed_1to1_residual grid_actuated_1to1_residual
     resco_cologne1 resco_ingolstadt1 intersections_generalist intersections_specialists meter_quickstart meter_grid
     resco_ingolstadt1_at_start resco_cologne1_at_start"
for sweep in ${SWEEPS:-$all}; do
  prefill "$sweep"
  case $sweep in intersections_*) prefill "intersections/${sweep#intersections_}" "$sweep";; esac  # published there
  step "sweep-$sweep" ars-dist sweep "configs/sweeps/$sweep.yaml" --out "$runs/$sweep" ${GRID:+--grid "$GRID"}
done
