#!/usr/bin/env bash
# mcsda render on a real match log: the replay is an H.264 MP4 (yuv420p, as browsers play it) with
# the expected frame count, size and duration (ffprobe), a PNG still has the asked size, and bad
# input (a missing or corrupted log, an unknown camera, an odd size for a video or a still, a --png
# time after the log's end, an unwritable output path)
# gives a clear message, a non-zero exit code and no video left behind.
# Usage: renderReplay.sh MCSDA CONFIG_DIR WORK_DIR
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/scriptSupport.sh"

"$MCSDA" match --duration 20 --learner MCSDA --opponent DirectAttack --log match.log --config "$CONFIG" --quiet > /dev/null

# 2 s at 30 fps from 5 s: 61 frames.
"$MCSDA" render match.log --from 5 --to 7 --size 320x240 --fps 30 --out replay.mp4 --quiet > render.txt
probe() { ffprobe -v error -select_streams v:0 -show_entries "stream=$1" -of default=nw=1:nk=1 replay.mp4; }
[ "$(probe codec_name)" = h264 ] || fail "codec $(probe codec_name)"
[ "$(probe pix_fmt)" = yuv420p ] || fail "pixel format $(probe pix_fmt)"
[ "$(probe width)x$(probe height)" = 320x240 ] || fail "size $(probe width)x$(probe height)"
frames="$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of default=nw=1:nk=1 replay.mp4)"
[ "$frames" = 61 ] || fail "$frames frames decoded, not 61"
duration="$(probe duration)"
awk -v d="$duration" 'BEGIN { exit !(d > 2.0 && d < 2.07) }' || fail "duration $duration s"
ffprobe -v error -show_entries format=format_name -of default=nw=1:nk=1 replay.mp4 | grep -q mp4 || fail "not an MP4 container"
ls -a | grep -q partial && fail "a temporary file is left"
# The encoding's options reach x264 (its settings are written into the stream) and the muxer.
"$MCSDA" render match.log --from 5 --to 6 --size 320x240 --preset ultrafast --tune animation --crf 30 --no-faststart --out options.mp4 --quiet > /dev/null
grep -aq "crf=30.0 " options.mp4 && grep -aq "subme=0 " options.mp4 || fail "--crf 30 --preset ultrafast are not x264's settings"
[ "$(ffprobe -v trace options.mp4 2>&1 | grep -o "type:'\(moov\|mdat\)'" | head -1)" = "type:'mdat'" ] || fail "--no-faststart: the index comes first"
[ "$(ffprobe -v trace replay.mp4 2>&1 | grep -o "type:'\(moov\|mdat\)'" | head -1)" = "type:'moov'" ] || fail "by default the index comes first"

"$MCSDA" render match.log --png 6 --camera top --size 400x300 --out still.png > /dev/null
[ "$(ffprobe -v error -show_entries stream=width,height -of csv=p=0 still.png)" = "400,300" ] || fail "still size"
"$MCSDA" render match.log --png 6 --camera robot2 --size 320x240 --out robot.png > /dev/null || fail "robot camera"

expect 2 "mcsda render: missing.log: cannot read the file (No such file or directory)" "$MCSDA" render missing.log --out a.mp4
head -c 2000 match.log > cut.log
expect 2 "cut.log: byte" "$MCSDA" render cut.log --out a.mp4
expect 2 "unknown camera 'sky'" "$MCSDA" render match.log --camera sky --out a.mp4
expect 2 "321x240 is not WxH with each side even" "$MCSDA" render match.log --size 321x240 --out a.mp4
expect 2 "321x240 is not WxH with each side even" "$MCSDA" render match.log --size 321x240 --png 6 --out odd.png
expect 2 "^mcsda render: --png 99999: must be within the log's [0-9]* frames, " "$MCSDA" render match.log --png 99999 --out late.png
[ ! -e odd.png ] && [ ! -e late.png ] || fail "a still was written for bad input"
expect 1 "cannot write" "$MCSDA" render match.log --from 5 --to 6 --out /proc/replay.mp4
"$MCSDA" match --duration 2 --seed 2 --config "$CONFIG" --video live.mp4 --size 320x240 --preset ultrafast --crf 33 --quiet > /dev/null
grep -aq "crf=33.0 " live.mp4 || fail "match --video --crf 33 is not x264's setting"
expect 2 "--crf requires --video" "$MCSDA" match --duration 2 --crf 30 --config "$CONFIG"
expect 2 "--preset: quick not in {ultrafast" "$MCSDA" render match.log --preset quick --out a.mp4
expect 2 "--crf: 52 is not in \[0, 51\]" "$MCSDA" render match.log --crf 52 --out a.mp4
expect 2 "^mcsda render: unknown option --colour (see mcsda render --help)$" "$MCSDA" render match.log --colour red
[ ! -e a.mp4 ] || fail "a video was written for bad input"
echo "render replay: all checks passed"
