#!/bin/sh
# Runs a windowed program under xvfb-run and copies the X screen while the program still runs:
#   xvfb-run -s "-screen 0 WxHx24 -fbdir DIR" sh osgviewer_capture.sh DIR/Xvfb_screen0 <copy> <program> [args...]
# Xvfb -fbdir keeps the screen in DIR/Xvfb_screen0 (XWD format). The copy is taken half a second
# after the screen first changes (the program's first frame), so the program should run for a
# few seconds (OSG_RUN_FRAME_COUNT with OSG_RUN_MAX_FRAME_RATE). Exit status: the program's, or
# 3 when it drew nothing within 60 s or ended before the copy was taken.
framebuffer=$1
copy=$2
shift 2

blank=$copy.blank
cp "$framebuffer" "$blank"

"$@" &
program=$!

tries=0
while cmp -s "$framebuffer" "$blank"; do
	tries=$((tries + 1))
	if [ "$tries" -gt 600 ] || ! kill -0 "$program" 2>/dev/null; then
		echo "osgviewer_capture: the program drew nothing" >&2
		wait "$program"
		exit 3
	fi
	sleep 0.1
done

sleep 0.5
cp "$framebuffer" "$copy"
rm -f "$blank"

if ! kill -0 "$program" 2>/dev/null; then
	echo "osgviewer_capture: the program ended before the copy was taken" >&2
	wait "$program"
	exit 3
fi

wait "$program"
