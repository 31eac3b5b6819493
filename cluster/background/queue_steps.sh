# The steps every cluster/background/issue*_queue.sh is made of; sourced from the clone after `cd "$clone"`,
# with $runs and $log set (the queue script itself may run from a copy in the logs folder).
#
# step NAME CMD…   run CMD once (nice 19), its output in $log/NAME.log; $log/done.NAME marks it finished
# prefill NAME [SWEEP]   the cells published in results/NAME, or banked from an unfinished run in
#                        cluster/background/banked/SWEEP (python -m tools.publish --bank), with their policy,
#                        count as finished in $runs/SWEEP (default NAME), so a sweep resumed on a fresh
#                        machine skips them; a cell banked cut (banked/SWEEP/cut/ID) becomes that cell's run
#                        folder, which the sweep resumes from its checkpoint (unless this machine has its own)
# The queue is its own session (setsid), and with the kernel's autogroup scheduling a session's nice value,
# not its processes', sets its share against other sessions: nice -n 19 alone leaves a queue an equal share
# beside a test run. Lower the whole session (Ray's workers included) so foreground work keeps the cores:
# only when this shell leads its own session (setsid), never the session of whoever sourced it (a test).
# The step's own nice 19 matters too: a test run's Ray workers sit at Ray's worker niceness 15, and a queue
# at nice 5 took their cores (seen where the autogroup's share did not hold them back).
[ "$(ps -o sid= -p $$ | tr -d ' ')" = "$$" ] && [ -w /proc/self/autogroup ] && { echo 19 > /proc/self/autogroup; } 2>/dev/null
step() { local name=$1; shift; [ -e "$log/done.$name" ] && return 0
  echo "$(date -u +%FT%TZ) start $name" >> "$log/queue.log"
  nice -n 19 "$@" >> "$log/$name.log" 2>&1; local rc=$?
  echo "$(date -u +%FT%TZ) end $name rc=$rc" >> "$log/queue.log"; [ "$rc" = 0 ] && touch "$log/done.$name"; }
prefill() {
  local name=$1 sweep=${2:-$1}
  for cell in results/"$name"/cells/*/ cluster/background/banked/"$sweep"/cells/*/; do
    [ -d "$cell" ] || continue
    local dst="$runs/$sweep/cells/$(basename "$cell")"
    [ -e "$dst/result.json" ] || [ ! -e "$cell/result.json" ] || [ ! -e "$cell/policy.npz" ] && continue
    mkdir -p "$dst/run" && cp -p "$cell/config.yaml" "$cell/policy.npz" "$dst/run/" && cp -p "$cell/result.json" "$dst/"
    for extra in policy_best.npz inputs.json; do [ -e "$cell/$extra" ] && cp -p "$cell/$extra" "$dst/run/"; done
  done
  for cut in cluster/background/banked/"$sweep"/cut/*/; do
    [ -d "$cut" ] || continue
    local dst="$runs/$sweep/cells/$(basename "$cut")"
    [ -e "$dst/result.json" ] || [ -d "$dst/run/checkpoints" ] && continue
    rm -rf "$dst/run" && mkdir -p "$dst" && cp -rp "${cut%/}" "$dst/run"
  done; return 0; }
