#!/usr/bin/env bash
# Issue 35's experiment queue, run in the background from a separate clone at a fixed commit and resumable
# (a sweep skips finished cells, the reference and the peers finished seeds; what results/ already holds
# counts as finished):
#   1. Swimmer explained: this engine's V2-t at 10 training seeds beside the independent single-process
#      V2-t of tools/reference_ars on the same budget (2000 episodes, N = b = 1, α 0.02, ν 0.01);
#   2. the peers on Swimmer, 5 seeds (tools/peers: a speed comparison, so alone on the machine);
#   3. Table 1 at 5 training seeds (Hopper, HalfCheetah, Walker2d) and Ant-v5.
#
#   git clone REPO CLONE && cd CLONE && python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[mujoco,ppo]'
#   setsid nohup cluster/background/issue35_queue.sh CLONE RUNS LOGS > LOGS/queue.out 2>&1 &
#
# Publish from the main checkout: python -m tools.publish RUNS/mania_TASK results/mania/TASK, and copy
# RUNS/reference_ars/swimmer/seed=*.json to results/reference_ars/swimmer/, RUNS/peers/swimmer/* to
# results/peers/swimmer/.
# A machine that ends with its session: before it does, bank each unfinished sweep's finished cells from the
# main checkout (python -m tools.publish --bank RUNS/SWEEP cluster/background/banked/SWEEP) and commit; the
# next run prefills them.
set -u
clone=${1:?clone} runs=${2:?runs folder} log=${3:?logs folder}
cd "$clone" && . .venv/bin/activate
mkdir -p "$runs" "$log"
. cluster/background/queue_steps.sh  # step, prefill
# The sweep runs 2 cells at a time (parallel: 2 in its file) and the reference is a third process beside
# them: three share 2 cores, so the wall times of this queue are not a speed comparison (tools/peers is).
copy_seeds() {  # results/NAME/**/seed=N.json count as finished in $runs/NAME
  local name=$1; [ -d "results/$name" ] || return 0
  (cd "results/$name" && find . -name 'seed=*.json') | while read -r f; do
    [ -e "$runs/$name/$f" ] || { mkdir -p "$(dirname "$runs/$name/$f")" && cp -p "results/$name/$f" "$runs/$name/$f"; }
  done; }
prefill mania/swimmer mania_swimmer
copy_seeds reference_ars
step sweep-mania_swimmer ars-dist sweep configs/sweeps/mania_swimmer.yaml --out "$runs/mania_swimmer" &
sweep_pid=$!
step reference-swimmer python -m tools.reference_ars --env Swimmer-v5 --seeds 0:9 --episodes 2000 \
  --out "$runs/reference_ars/swimmer"
wait $sweep_pid
copy_seeds peers
step peers-swimmer python -m tools.peers --task swimmer --seeds 0:4 --out "$runs/peers/swimmer"
for task in hopper halfcheetah walker2d ant; do
  prefill "mania/$task" "mania_$task"
  step "sweep-mania_$task" ars-dist sweep "configs/sweeps/mania_$task.yaml" --out "$runs/mania_$task"
done
