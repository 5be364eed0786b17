#!/usr/bin/env bash
# A rendered replay plays in a real browser's video element: headless Chromium (Debian's
# chromium-headless-shell, driven by browserPlayback.js) says it can play H.264 in MP4, plays the
# replay to its end with its duration, size and frame count, and shows the same frames as FFmpeg
# decodes (mean colour of three frames within 8 of 255 per channel); a truncated copy is refused.
# Usage: browserPlayback.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"
CHROMIUM="$(command -v chromium-headless-shell || command -v chromium || true)"
[ -n "$CHROMIUM" ] || fail "no chromium-headless-shell (Make/setup installs it)"
command -v node > /dev/null || fail "no node (Make/setup installs nodejs)"

"$MCSDA" match --duration 10 --learner MCSDA --opponent DirectAttack --log match.log --config "$CONFIG" --quiet > /dev/null
# 3 s at 30 fps: 91 frames.
"$MCSDA" render match.log --from 4 --to 7 --size 640x360 --out replay.mp4 --quiet > /dev/null
printf '<!DOCTYPE html>\n<html><body><video id="v" muted playsinline preload="auto" src="replay.mp4"></video></body></html>\n' > page.html

times="0.55 1.55 2.85"
result="$(node "$HERE/browserPlayback.js" "$CHROMIUM" page.html $times)" || fail "the browser could not play the replay: $result"
echo "browser: $result"
duration="$(ffprobe -v error -select_streams v:0 -show_entries stream=duration -of default=nw=1:nk=1 replay.mp4)"
frames="$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of default=nw=1:nk=1 replay.mp4)"
means=""
for t in $times; do
  means="$means $(ffmpeg -v error -ss "$t" -i replay.mp4 -frames:v 1 -f rawvideo -pix_fmt rgb24 - | od -An -v -tu1 |
    awk '{ for(i = 1; i <= NF; ++i) { s[n % 3] += $i; ++n } } END { printf "%.2f,%.2f,%.2f", 3 * s[0] / n, 3 * s[1] / n, 3 * s[2] / n }')"
done
node -e '
const [json, duration, frames, means] = process.argv.slice(1);
const r = JSON.parse(json);
const problems = [];
if(r.canPlayType !== "probably") problems.push("canPlayType " + r.canPlayType);
if(Math.abs(r.duration - Number(duration)) > 0.04) problems.push("duration " + r.duration + " s, ffprobe " + duration);
if(r.width !== 640 || r.height !== 360) problems.push("size " + r.width + "x" + r.height);
if(r.played < r.duration - 0.05) problems.push("played to " + r.played + " of " + r.duration + " s");
if(r.frames < 0.9 * Number(frames)) problems.push(r.frames + " frames shown of " + frames);
means.trim().split(" ").forEach((mean, i) => {
  const expected = mean.split(",").map(Number);
  if(expected.some((e, c) => Math.abs(e - r.means[i][c]) > 8)) problems.push("frame " + i + ": mean " + r.means[i].map((m) => m.toFixed(1)) + ", FFmpeg " + expected);
});
if(problems.length) { console.error("FAILED: " + problems.join("; ")); process.exit(1); }
' "$result" "$duration" "$frames" "$means"
head -c 30000 replay.mp4 > cut.mp4
sed 's/replay.mp4/cut.mp4/' page.html > cut.html
if broken="$(node "$HERE/browserPlayback.js" "$CHROMIUM" cut.html 0.5)"; then fail "a truncated video played: $broken"; fi
echo "$broken" | grep -q "media error" || fail "a truncated video gave '$broken', not a media error"
echo "browser playback: all checks passed"
