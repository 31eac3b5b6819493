#!/usr/bin/env bash
# Issue 35's experiment queue, run in the background from a separate clone at a fixed commit and resumable
# (a sweep skips finished cells, the reference and the peers finished seeds; what results/ already holds
# counts as finished):
#   1. Swimmer explained: this engine's V2-t at 10 training seeds beside the independent single-process
#      V2-t of tools/reference_ars on the same budget (2000 episodes, N = b = 1, α 0.02, ν 0.01);
#   2. the peers on Swimmer and HalfCheetah, 5 seeds, each run stopping at the threshold (tools/peers: a speed
#      comparison, so alone on the machine: stop (SIGSTOP) other queues while it runs);
#   3. Table 1 at 5 training seeds (Hopper, HalfCheetah, Walker2d) and Ant-v5, each Ant seed stopping at 3580;
#   4. Humanoid-v5 to 6000 at 2 training seeds under tools/cpu_record (CPU time per iteration, resumable):
#      python -m tools.cpu_record --summary RUNS/humanoid/seed=N.cpu.jsonl --metrics RUNS/humanoid/seed=N/metrics.jsonl --target 6000
#
#   git clone REPO CLONE && cd CLONE && python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[mujoco,ppo]'
#   setsid nohup cluster/background/issue35_queue.sh CLONE RUNS LOGS > LOGS/queue.out 2>&1 &
#
# Publish from the main checkout: python -m tools.publish RUNS/mania_TASK results/mania/TASK, and copy
# RUNS/reference_ars/swimmer/seed=*.json to results/reference_ars/swimmer/, RUNS/peers/TASK/* to
# results/peers/TASK/ (TASK: swimmer, halfcheetah, swimmer_evotorch, halfcheetah_evotorch).
# A machine that ends with its session: before it does, bank each unfinished sweep's finished cells, and its
# cells cut mid-training with their newest checkpoint (an Ant seed takes longer than a session), from the
# main checkout (python -m tools.publish --bank RUNS/SWEEP cluster/background/banked/SWEEP) and the finished
# peers runs (cp -p RUNS/peers/TASK/IMPL/seed=N.json cluster/background/banked/peers/TASK/IMPL/), and commit; the
# next run prefills them. Peers runs are a speed comparison and sessions' machines have differed up to 3x per
# step: bank only a whole seed (all four implementations, which tools/peers runs one after another), so each
# run's speed ratio to the engine's run of its seed (the peers table's ÷ column) is measured on one machine.
# A Humanoid run cut short (hours per seed): bank its folder with its newest checkpoint only, and its CPU log
# (a few hundred KB), and the next run resumes it to the same θ:
#   python -m tools.publish --bank-run RUNS/humanoid/seed=N cluster/background/banked/humanoid/seed=N \
#     && cp -p RUNS/humanoid/seed=N.cpu.jsonl cluster/background/banked/humanoid/
set -u
clone=${1:?clone} runs=${2:?runs folder} log=${3:?logs folder}
cd "$clone" && . .venv/bin/activate
mkdir -p "$runs" "$log"
. cluster/background/queue_steps.sh  # step, prefill
# The sweep runs 2 cells at a time (parallel: 2 in its file) and the reference is a third process beside
# them: three share 2 cores, so the wall times of this queue are not a speed comparison (tools/peers is).
copy_seeds() {  # results/NAME/**/seed=N.json, and those banked from a cut run, count as finished in $runs/NAME
  local name=$1 from
  for from in "results/$name" "cluster/background/banked/$name"; do
    [ -d "$from" ] || continue
    (cd "$from" && find . -name 'seed=*.json') | while read -r f; do
      [ -e "$runs/$name/$f" ] || { mkdir -p "$(dirname "$runs/$name/$f")" && cp -p "$from/$f" "$runs/$name/$f"; }
    done
  done; }
prefill mania/swimmer mania_swimmer
copy_seeds reference_ars
step sweep-mania_swimmer ars-dist sweep configs/sweeps/mania_swimmer.yaml --out "$runs/mania_swimmer" &
sweep_pid=$!
step reference-swimmer python -m tools.reference_ars --env Swimmer-v5 --seeds 0:9 --episodes 2000 \
  --out "$runs/reference_ars/swimmer"
wait $sweep_pid
copy_seeds peers
# each run stops at Mania et al.'s threshold (the way there is measured); HalfCheetah's EvoTorch runs apart (below)
step peers-swimmer python -m tools.peers --task swimmer --seeds 0:4 --impl engine,sb3,sb3-async --stop-at threshold \
  --out "$runs/peers/swimmer"  # its EvoTorch at α: results/peers/swimmer_evotorch_at_alpha
step peers-halfcheetah python -m tools.peers --task halfcheetah --seeds 0:4 --impl engine,sb3,sb3-async \
  --stop-at threshold --out "$runs/peers/halfcheetah"
# EvoTorch at its own centre learning rate, chosen on the validation seeds (training seed 100, α/ν × {1, 4, 16,
# 64}; results/peers/tuning/TASK_evotorch), each seed beside an engine rerun of that seed in the same session
# (the peers table joins the folder to the task's: results: peers results/peers/TASK,results/peers/TASK_evotorch)
tune_evotorch() {  # task, iterations, rates…
  local task=$1 iterations=$2 lr; shift 2
  for lr in "$@"; do
    step "tune-evotorch-$task-$lr" python -m tools.peers --task "$task" --seeds 100:100 --impl evotorch \
      --iterations "$iterations" --evotorch-lr "$lr" --out "$runs/peers/tuning/${task}_evotorch/lr=$lr"
  done; }
chosen_rate() {  # task, threshold: the rate its tuning chose (tools/peers.chosen_rate)
  python -c "from tools.peers import chosen_rate; print(chosen_rate('$runs/peers/tuning/${1}_evotorch', $2))"; }
tune_evotorch halfcheetah 60 0.6667 2.667 10.67 42.67
step peers-halfcheetah-evotorch python -m tools.peers --task halfcheetah --seeds 0:4 --impl engine,evotorch \
  --evotorch-lr "$(chosen_rate halfcheetah 3430)" \
  --stop-at threshold --out "$runs/peers/halfcheetah_evotorch"
tune_evotorch swimmer 1000 2 8 32 128
step peers-swimmer-evotorch python -m tools.peers --task swimmer --seeds 0:4 --impl engine,evotorch \
  --evotorch-lr "$(chosen_rate swimmer 325)" \
  --stop-at threshold --out "$runs/peers/swimmer_evotorch"
humanoid() {  # seed: to 6000 (eval.stop_at) under tools/cpu_record, resumed from its checkpoint after a cut
  local s=$1 out=$runs/humanoid/seed=$1 banked=cluster/background/banked/humanoid
  # a run cut with an earlier session's machine, banked in git (below): resumed from its last checkpoint
  if [ ! -d "$out" ] && [ -d "$banked/seed=$s" ]; then
    mkdir -p "$runs/humanoid" && cp -rp "$banked/seed=$s" "$out" && cp -p "$banked/seed=$s.cpu.jsonl" "$runs/humanoid/"
  fi
  # cut before its first checkpoint: nothing to resume, set aside (its CPU stays in the log, not counted)
  compgen -G "$out/checkpoints/ckpt-*" > /dev/null || { [ -d "$out" ] && mv "$out" "$out.cut-$(date +%s)"; }
  if [ -d "$out" ]; then set -- ars-dist train --resume "$out"
  else set -- ars-dist train configs/mujoco/humanoid.yaml --set seed="$s" --out "$out"; fi
  mkdir -p "$runs/humanoid"
  step "humanoid-s$s" python -m tools.cpu_record --metrics "$out/metrics.jsonl" --log "$runs/humanoid/seed=$s.cpu.jsonl" \
    -- "$@"; }
for task in hopper halfcheetah walker2d; do
  prefill "mania/$task" "mania_$task"
  step "sweep-mania_$task" ars-dist sweep "configs/sweeps/mania_$task.yaml" --out "$runs/mania_$task"
done
# the engine's α on Swimmer, tuned on the validation seeds as EvoTorch's rate was, then its 10 seeds at the chosen α
prefill mania_swimmer_alpha
step sweep-mania_swimmer_alpha ars-dist sweep configs/sweeps/mania_swimmer_alpha.yaml --out "$runs/mania_swimmer_alpha"
prefill mania_tuned_alpha/swimmer mania_swimmer_tuned_alpha
step sweep-mania_swimmer_tuned_alpha ars-dist sweep configs/sweeps/mania_swimmer_tuned_alpha.yaml \
  --out "$runs/mania_swimmer_tuned_alpha"
# Table 1's Ant before Humanoid's CPU record: a cut Ant cell resumes from its banked checkpoint
prefill mania/ant mania_ant
step sweep-mania_ant ars-dist sweep configs/sweeps/mania_ant.yaml --out "$runs/mania_ant"
humanoid 0
humanoid 1
