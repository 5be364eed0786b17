#!/usr/bin/env bash
# mcsda train killed (SIGKILL) and interrupted (Ctrl-C) mid-training, then resumed, ends with the
# same policy and dataset, byte for byte, as an uninterrupted run.
# Usage: trainKillResume.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"
"$MCSDA" collect --matches 1 --duration 300 --out demos.dat --config "$CONFIG" --quiet > /dev/null
# Runs in a subshell of its own (exec), so that signals reach mcsda itself.
train() # WORK-DIR [more options]
{
  local dir="$1"
  shift
  exec "$MCSDA" train --demonstrations demos.dat --work "$dir" --policies "$dir" --save 0 --iterations 40 \
    --simulations 2 --steps 4 --config "$CONFIG" "$@"
}
# The iterations done, as the checkpoint says (u32 at byte 28); 0 while there is none.
iterations() { [ -f "$1/checkpoint.dat" ] && od -An -t u4 -j 28 -N 4 "$1/checkpoint.dat" | tr -d ' ' || echo 0; }
# Starts a training in the background and sends SIGNAL once it has done 3 iterations.
interrupt() # WORK-DIR SIGNAL
{
  (train "$1" --quiet > /dev/null 2>&1) &
  local pid=$!
  while [ "$(iterations "$1")" -lt 3 ]; do
    kill -0 "$pid" 2> /dev/null || fail "the training ended before it was interrupted"
    sleep 0.02
  done
  kill -"$2" "$pid"
  local status=0
  wait "$pid" || status=$?
  local done
  done="$(iterations "$1")"
  [ "$done" -lt 40 ] || fail "the training had finished when it was interrupted"
  echo "$2 after iteration $done: exit status $status"
  RESULT=$status
}

(train whole --quiet > /dev/null)

interrupt killed KILL
[ "$RESULT" -eq 137 ] || fail "SIGKILL should give 137, got $RESULT"
(train killed > resumed.out 2> resumed.err)
grep -q "resuming killed/checkpoint.dat after iteration" resumed.err || fail "the killed training was not resumed: $(cat resumed.err)"
cmp whole/policy.cfg killed/policy.cfg || fail "the resumed policy differs from the uninterrupted one"
cmp whole/dataset.dat killed/dataset.dat || fail "the resumed dataset differs from the uninterrupted one"

interrupt stopped INT
[ "$RESULT" -eq 130 ] || fail "Ctrl-C should give exit code 130, got $RESULT"
(train stopped --quiet > /dev/null)
cmp whole/policy.cfg stopped/policy.cfg || fail "the policy after Ctrl-C and resume differs from the uninterrupted one"
cmp whole/dataset.dat stopped/dataset.dat || fail "the dataset after Ctrl-C and resume differs from the uninterrupted one"
echo "train kill and resume: all checks passed"
