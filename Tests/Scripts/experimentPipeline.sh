#!/usr/bin/env bash
# The report pipeline, short (Make/experiment --quick): every stage runs and the report is complete
# (index.html, results.json, the figures, the video); run again, every stage is reused; a changed
# input runs the stages that read it again; interrupted in the training, it exits 130 and the same command goes on
# from where it stopped to the same report.
# Usage: experimentPipeline.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"
EXPERIMENT="$HERE/../../Make/experiment"
export MCSDA_BUILD_DIR="$(dirname "$MCSDA")" MCSDA_SKIP_BUILD=1

"$EXPERIMENT" --quick --out report > first.txt 2>&1 || fail "Make/experiment --quick failed: $(tail -20 first.txt)"
for file in index.html results.json run.json video/headToHead.mp4 data/fig3Reward.csv figures/fig3Reward.png figures/fig3Reward.svg \
  data/table1ScoresGoalSide.csv figures/table1ScoresGoalSide.png figures/defenderHeatMaps.png figures/defenderHeatMapsGoalSide.png; do
  [ -s "report/$file" ] || fail "the report has no $file"
done
grep -q "reused" first.txt && fail "a first run reused a stage: $(grep reused first.txt)"

"$EXPERIMENT" --quick --out report > second.txt 2>&1 || fail "the second run failed: $(tail -20 second.txt)"
[ "$(grep -c ': reused (inputs unchanged)' second.txt)" = 14 ] || fail "the second run did not reuse the 14 stages before the report: $(cat second.txt)"
grep -q "goalSide preset: Table 1" report/figures/table1ScoresGoalSide.gp || fail "the goalSide preset's Table 1 has not its title"
# A changed input: the last policy (a comment added) is read by the head-to-head, the two evaluations and the video, so those four run again.
printf '\n// changed\n' >> report/work/initialised/mcsdaIteration5.cfg
"$EXPERIMENT" --quick --out report > third.txt 2>&1 || fail "the third run failed: $(tail -20 third.txt)"
for stage in headToHead expert otherOpponent video; do
  grep -q "\] $stage: .*mcsda\|\] $stage: video" third.txt || fail "stage $stage, whose input changed, was not run again: $(cat third.txt)"
done
[ "$(grep -c ': reused (inputs unchanged)' third.txt)" = 10 ] || fail "the third run did not reuse the other 10 stages: $(cat third.txt)"

# Interrupted once the training has begun (SIGINT to the pipeline's process group, as Ctrl-C does), then gone on with.
# Job control gives the pipeline a process group of its own and leaves SIGINT to it (without, a
# background job of a script ignores SIGINT).
rm -rf again
set -m
"$EXPERIMENT" --quick --out again > interrupted.txt 2>&1 &
pipeline=$!
set +m
for _ in $(seq 1 600); do
  [ -f again/work/initialised/checkpoint.dat ] && break
  sleep 0.1
done
[ -f again/work/initialised/checkpoint.dat ] || fail "the pipeline never reached the training: $(cat interrupted.txt)"
kill -INT -- "-$pipeline"
set +e
wait "$pipeline"
code=$?
set -e
[ "$code" = 130 ] || fail "the interrupted pipeline exited $code, not 130: $(cat interrupted.txt)"
grep -q "interrupted in stage [a-zA-Z]*; run the same command again" interrupted.txt || fail "the interruption did not name the stage: $(cat interrupted.txt)"
"$EXPERIMENT" --quick --out again > resumed.txt 2>&1 || fail "the resumed pipeline failed: $(tail -20 resumed.txt)"
grep -q '\[1/15\] collect: reused' resumed.txt || fail "the resumed pipeline did not reuse the collection: $(cat resumed.txt)"
cmp report/stages/headToHead.json again/stages/headToHead.json > /dev/null || {
  node -e 'const a = require(process.argv[1]), b = require(process.argv[2]); delete a.wallSeconds; delete b.wallSeconds;
    process.exit(JSON.stringify(a) === JSON.stringify(b) ? 0 : 1)' "$PWD/report/stages/headToHead.json" "$PWD/again/stages/headToHead.json" ||
    fail "the interrupted and resumed pipeline gave another head-to-head than the uninterrupted one"
}
echo "experiment pipeline: all checks passed"
