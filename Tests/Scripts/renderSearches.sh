#!/usr/bin/env bash
# mcsda train --log records roll-ins with the Monte Carlo searches of their decisions (every
# --log-every-th iteration), mcsda log info counts them, and mcsda render --searches renders the
# span around them (slowed down with --speed) with the expected frame count; --searches on a log
# without searches and an unwritable log folder are clear errors. mcsda match --search records the
# searches of a match's MCSDA decisions.
# Usage: renderSearches.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"

"$MCSDA" collect --matches 1 --duration 300 --out demos.dat --config "$CONFIG" --quiet > /dev/null
"$MCSDA" train --demonstrations demos.dat --work training --policies training --save 0 --iterations 3 \
  --simulations 4 --steps 6 --log logs --log-every 2 --config "$CONFIG" --quiet > train.txt
grep -q "2 roll-in logs in logs" train.txt || fail "train did not report its logs: $(cat train.txt)"
[ -f logs/iteration1.log ] && [ -f logs/iteration3.log ] || fail "iterations 1 and 3 were not recorded: $(ls logs)"
[ ! -e logs/iteration2.log ] || fail "iteration 2 was recorded despite --log-every 2"
ls -a logs | grep -q part && fail "a temporary log is left"

"$MCSDA" log info logs/iteration3.log > info.txt
line="$(grep "MCSDA searches:" info.txt)" || fail "log info shows no searches: $(cat info.txt)"
echo "$line" | grep -q "MCSDA searches: 6 decisions at " || fail "$line (6 states)"
rollouts="$(echo "$line" | sed 's/.*, \([0-9]*\) rollouts/\1/')"
[ $((rollouts % 4)) = 0 ] && [ "$rollouts" -ge 48 ] && [ "$rollouts" -le 120 ] || fail "$rollouts rollouts: 4 per action, 2 to 5 actions in each of 6 states"
first="$(echo "$line" | sed 's/.* at \([0-9.]*\) s to \([0-9.]*\) s.*/\1/')"
last="$(echo "$line" | sed 's/.* at \([0-9.]*\) s to \([0-9.]*\) s.*/\2/')"

# From 2 s before the first search to 1 s after the last, at half speed and 10 frames/s: one frame per 50 ms.
to="$(awk -v l="$last" 'BEGIN { printf "%.2f", l + 1 }')"
"$MCSDA" render logs/iteration3.log --searches --to "$to" --speed 0.5 --fps 10 --size 320x240 --out searches.mp4 --quiet > render.txt
expected="$(awk -v f="$first" -v t="$to" 'BEGIN { s = f - 2; if(s < 0) s = 0; printf "%d", int((t - s) * 1000 / 50 + 1e-6) + 1 }')"
grep -q "wrote searches.mp4: $expected frames" render.txt || fail "expected $expected frames: $(cat render.txt)"
frames="$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of default=nw=1:nk=1 searches.mp4)"
[ "$frames" = "$expected" ] || fail "$frames frames decoded, not $expected"
"$MCSDA" render logs/iteration3.log --png "$first" --camera top --size 640x360 --out search.png > /dev/null || fail "a still of a search"

# A match of the MCSDA defender with its decisions searched: the log holds them, the table counts them.
"$MCSDA" match --duration 20 --learner MCSDA --opponent DirectAttack --log searched.log --search --config "$CONFIG" --quiet > match.txt
grep -q "MCSDA searches: [1-9][0-9]* decisions; the policy chose the search's best action in" match.txt || fail "match --search: $(cat match.txt)"
"$MCSDA" log info searched.log | grep -q "the policy chose the best action: " || fail "log info shows no agreement: $("$MCSDA" log info searched.log)"
"$MCSDA" render searched.log --searches --fps 2 --size 320x240 --out searched.mp4 --quiet > /dev/null || fail "rendering a searched match"

"$MCSDA" match --duration 5 --log plain.log --config "$CONFIG" --quiet > /dev/null
expect 2 "plain.log: --searches, but the log holds no MCSDA searches" "$MCSDA" render plain.log --searches --out none.mp4
expect 1 "cannot create the folder /proc/logs" "$MCSDA" train --demonstrations demos.dat --work training2 --policies training2 --iterations 1 \
  --log /proc/logs --config "$CONFIG" --quiet
expect 2 "^mcsda train: --log-every: 0 is not in \[1, 1000000\] (see mcsda train --help)$" "$MCSDA" train --demonstrations demos.dat --log-every 0
expect 2 "--search needs --log or --video" "$MCSDA" match --duration 5 --search --config "$CONFIG" --quiet
[ ! -e none.mp4 ] || fail "a video was written for bad input"
echo "render searches: all checks passed"
