#!/usr/bin/env bash
# Issue 35's experiment queue (Swimmer explained): this engine's V2-t at 10 training seeds beside the
# independent single-process V2-t of tools/reference_ars on the same budget (2000 episodes, N = b = 1,
# α 0.02, ν 0.01, the same validation/test seeds), run in the background from a separate clone at a fixed
# commit, resumable (the sweep skips finished cells, the reference finished seeds).
#
#   git clone REPO CLONE && cd CLONE && python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[mujoco]'
#   setsid nohup cluster/background/issue35_queue.sh CLONE RUNS LOGS > LOGS/queue.out 2>&1 &
#
# Publish from the main checkout: python -m tools.publish RUNS/mania_swimmer results/mania/swimmer, and
# copy RUNS/reference_ars/swimmer/seed=*.json to results/reference_ars/swimmer/.
set -u
clone=${1:?clone} runs=${2:?runs folder} log=${3:?logs folder}
cd "$clone" && . .venv/bin/activate
mkdir -p "$runs" "$log"
step() { local name=$1; shift; [ -e "$log/done.$name" ] && return 0
  echo "$(date -u +%FT%TZ) start $name" >> "$log/queue.log"
  nice -n 5 "$@" >> "$log/$name.log" 2>&1; local rc=$?
  echo "$(date -u +%FT%TZ) end $name rc=$rc" >> "$log/queue.log"; [ "$rc" = 0 ] && touch "$log/done.$name"; }
prefill() {  # the cells published in results/NAME (with their policy) count as finished in $runs/SWEEP
  local name=$1 sweep=$2; [ -d "results/$name/cells" ] || return 0
  for cell in results/"$name"/cells/*/; do
    local dst="$runs/$sweep/cells/$(basename "$cell")"
    [ -e "$dst/result.json" ] || [ ! -e "$cell/result.json" ] || [ ! -e "$cell/policy.npz" ] && continue
    mkdir -p "$dst/run" && cp -p "$cell/config.yaml" "$cell/policy.npz" "$dst/run/" && cp -p "$cell/result.json" "$dst/"
  done; }
# The sweep runs 2 cells at a time (parallel: 2 in its file) and the reference is a third process beside
# them: three share 2 cores, so the wall times of this queue are not a speed comparison (tools/peers is).
prefill mania/swimmer mania_swimmer
step sweep-mania_swimmer ars-dist sweep configs/sweeps/mania_swimmer.yaml --out "$runs/mania_swimmer" &
sweep_pid=$!
step reference-swimmer python -m tools.reference_ars --env Swimmer-v5 --seeds 0:9 --episodes 2000 \
  --out "$runs/reference_ars/swimmer"
wait $sweep_pid
