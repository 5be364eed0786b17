#!/usr/bin/env bash
# mcsda report's page in a real browser: a synthetic pipeline folder (stage outputs from
# reportStages.js, a real 3 s replay from mcsda match and mcsda render), mcsda report, then
# index.html in headless Chromium (reportInBrowser.js): every image loads, the video plays, no
# console error or failed request. A page with an image removed must fail the same check.
# With MCSDA_REPORT_SCREENSHOT=FILE the page's full-length screenshot is written there.
# Usage: reportInBrowser.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"
CHROMIUM="$(command -v chromium-headless-shell || command -v chromium || true)"
[ -n "$CHROMIUM" ] || fail "no chromium-headless-shell (Make/setup installs it)"
command -v node > /dev/null || fail "no node (Make/setup installs nodejs)"

node "$HERE/reportStages.js" report
"$MCSDA" match --duration 10 --learner MCSDA --opponent DirectAttack --log match.log --config "$CONFIG" --quiet > /dev/null
mkdir -p report/video
"$MCSDA" render match.log --from 2 --to 5 --size 640x360 --out report/video/headToHead.mp4 --quiet > /dev/null
"$MCSDA" report report --config "$CONFIG" > report.txt || fail "mcsda report failed: $(cat report.txt)"
grep -q "not run: nothing" report.txt || fail "mcsda report said '$(cat report.txt)'"

screenshot=()
[ -z "${MCSDA_REPORT_SCREENSHOT:-}" ] || screenshot=("$(realpath -m "$MCSDA_REPORT_SCREENSHOT")")
result="$(node "$HERE/reportInBrowser.js" "$CHROMIUM" report/index.html "${screenshot[@]}")" || fail "the report's page: $result"
echo "browser: $result"
node -e 'const r = JSON.parse(process.argv[1]); if(r.images < 6) { console.error("only " + r.images + " images"); process.exit(1); }' "$result" || fail "images missing: $result"

rm report/figures/fig3Reward.png
if broken="$(node "$HERE/reportInBrowser.js" "$CHROMIUM" report/index.html)"; then fail "a page with a missing image passed: $broken"; fi
echo "$broken" | grep -q "image figures/fig3Reward.png not loaded" || fail "a missing image gave '$broken'"
echo "report in browser: all checks passed"
