#!/usr/bin/env bash
# The mcsda program as a shell sees it: its exit codes (0 done, 2 bad usage, 130 interrupted), a
# usage error as one line on stderr naming the option, --option=value, --version, --help, --json -
# (JSON alone on stdout, no file named "-") and no progress line into a file.
# Usage: commandLine.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"

# expectOneLine CODE PATTERN COMMAND...: as expect, and stderr is that one line, stdout empty.
expectOneLine()
{
  expect "$@"
  [ "$(wc -l < err.txt)" = 1 ] || fail "'${*:3}' wrote more than one line: $(cat err.txt)"
  [ ! -s out.txt ] || fail "'${*:3}' wrote to stdout: $(cat out.txt)"
}

expectOneLine 2 "^mcsda match: unknown option --bogus (see mcsda match --help)$" "$MCSDA" match --bogus
expectOneLine 2 "^mcsda collect: --threads: 65 is not in \[1, 64\] (see mcsda collect --help)$" "$MCSDA" collect --threads=65
expectOneLine 2 "^mcsda render: --fps: 0 is not in \[1, 240\]" "$MCSDA" render x.log --fps 0
expectOneLine 2 "^mcsda train: --backend: quantum is not a rollout back-end (fullMatch, fullSimulator, simplified)" "$MCSDA" train --backend quantum
expectOneLine 2 "^mcsda: unknown command 'frobnicate'" "$MCSDA" frobnicate
expectOneLine 2 "no scenario 'Nobody' in $CONFIG/Scenarios (there are: DeepDefense, Default, DirectAttack, HighPress, MCSDA, PassingAttack)$" "$MCSDA" match --learner=Nobody --config "$CONFIG"

"$MCSDA" --version | grep -q "^mcsda [0-9]" || fail "--version: $("$MCSDA" --version)"
"$MCSDA" --help > help.txt
grep -q "scenarios" help.txt && grep -q "^Exit codes: 0 done, 1 failed, 2 bad usage" help.txt || fail "--help: $(cat help.txt)"
"$MCSDA" match --help > help.txt
grep -q -- "--seed N:>= 0" help.txt && grep -q -- "--size WxH" help.txt && grep -q "^Exit codes" help.txt || fail "match --help: $(cat help.txt)"
set +e
"$MCSDA" > /dev/null 2>&1
[ $? = 2 ] || fail "mcsda without a command should exit with 2"
set -e

# --json -: the JSON alone on stdout (it parses, node is there for the browser test), no file "-".
"$MCSDA" match --duration=4 --seed=3 --config="$CONFIG" --json - > match.json 2> match.err
node -e 'const m = JSON.parse(require("fs").readFileSync("match.json")); if(m.seed !== 3 || m.players.length !== 10) process.exit(1)' || fail "match --json -: $(head -c 300 match.json)"
[ ! -e ./- ] || fail "a file named - was written"
[ ! -s match.err ] || fail "a progress line into a file: $(od -c match.err | head -3)"

# Ctrl-C: exit code 130 and nothing written.
("$MCSDA" match --duration 86400 --log stopped.log --config "$CONFIG" > /dev/null 2> stopped.err) &
pid=$!
# Once the log is begun the match is being played (its Ctrl-C handler set a moment later).
while [ ! -e stopped.log.part ]; do
  kill -0 "$pid" 2> /dev/null || fail "the match ended before it was interrupted: $(cat stopped.err)"
  sleep 0.05
done
sleep 0.5
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" = 130 ] || fail "Ctrl-C gave exit code $status: $(cat stopped.err)"
grep -q "interrupted at .* s of match time; nothing written" stopped.err || fail "$(cat stopped.err)"
ls | grep -q stopped.log && fail "an interrupted match left its log"
# Only the commands that render load the rendering module (OSMesa, FFmpeg, OpenCV imgcodecs:
# some 250 shared libraries); the others start without them.
LD_DEBUG=files "$MCSDA" match --duration=2 --seed=3 --config="$CONFIG" --log libraries.log > /dev/null 2> libraries.txt
grep -q "libopencv_core" libraries.txt || fail "LD_DEBUG=files lists no libraries: $(head -c 300 libraries.txt)"
! grep -q "libOSMesa\|mcsda-rendering" libraries.txt || fail "mcsda match loaded the rendering libraries"
LD_DEBUG=files "$MCSDA" render libraries.log --png 1 --size 64x48 --out libraries.png --quiet > /dev/null 2> libraries.txt
grep -q "mcsda-rendering.so" libraries.txt && grep -q "libOSMesa" libraries.txt || fail "mcsda render did not load the rendering module"
[ -s libraries.png ] || fail "mcsda render --png wrote no frame"
echo "command line: all checks passed"
