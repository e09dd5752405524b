#!/bin/sh
# The window's keys and mouse, driven under Xvfb with xdotool (real X events through GLFW):
#   - K hides the key list, 4 switches to the exact mode, S saves a screenshot: it must match
#     the headless --mode exact frame; 1 (point mode) likewise against --mode point;
#   - 2 and ] (supersampling, N 4 -> 5) against --mode ss --ss 5; 3 and - (areal, delta
#     0.05 -> 0.025) against --delta 0.025; C (cover only) against --cover-only; H (heat-map)
#     against the headless --heatmap of that mode (looser: the heat-map is normalised by its
#     own maximum, so a rounding-level change of the camera shows larger), and it must differ
#     from the frame it maps; H, C and = undo them (the title shows each state);
#   - a left-button drag orbits the camera: the screenshot must differ from the exact frame;
#   - R resets the camera: the screenshot matches the exact frame again; the wheel (zoom) and
#     a right-button drag (pan) each change the frame, and R restores it;
#   - Q closes the window and the program exits 0.
# Every wait polls the window title (mode name; "(coarse)" until the full frame is shown) or
# the screenshot file, with a deadline (generous: a loaded 2-core CI machine once took over
# 20 s to map the window), so the test is deterministic and takes seconds.
# Bounds (linear): after a key the window's camera is the orbit's rebuilt from the scene's,
# equal to rounding, which can flip a silhouette or pole sample: "same frame" is RMSE <= 0.002
# and every pixel within 0.05 (measured: RMSE 0.0005, one pixel 0.027). Point sampling is
# RMSE 0.05 from the areal and exact frames here, so the point check tells the modes apart;
# a drag of 24 pixels turns the sphere by several pixels: "differs" is RMSE > 0.01.
# Usage: window_input_test.sh AREAL_VIEW SCENE OUT_DIR
set -eu

SAME="--max-diff 0.05 --max-rmse 0.002"
if [ "${1:-}" = --drive ]; then
    view=$2 scene=$3
    "$view" "$scene" --size 64x48 --window > window.log 2>&1 &
    pid=$!
    win=$(timeout 90 xdotool search --sync --onlyvisible --name '^areal-view')
    win=$(echo "$win" | head -n 1)

    # wait_title WORD: until the title names WORD and shows a full frame.
    wait_title() {
        n=0
        while :; do
            t=$(xdotool getwindowname "$win" 2>/dev/null || true)
            case "$t" in
                *"(coarse)"*) ;;
                *" $1"*) return 0 ;;
            esac
            n=$((n + 1))
            [ $n -lt 1200 ] || { echo "timed out waiting for '$1' (title '$t')" >&2; return 1; }
            sleep 0.05
        done
    }
    # shoot N: S, then wait for areal-view-N.png to be written.
    shoot() {
        xdotool key --window "$win" s
        n=0
        until grep -q "wrote areal-view-$1.png" window.log; do
            n=$((n + 1))
            [ $n -lt 1200 ] || { echo "timed out waiting for screenshot $1" >&2; return 1; }
            sleep 0.05
        done
    }
    # shot_is N REF NAME: screenshot N must be REF's frame ($SAME; the difference heat-map
    # NAME_diff.png on failure).
    shot_is() {
        shoot "$1"
        "$view" --compare "areal-view-$1.png" "$2" $SAME --diff-out "$3_diff.png"
    }
    # shots_until N COUNT REF ok|differs BOUNDS...: screenshots from N on, at most COUNT of
    # them, until one compares as asked with REF (the frame after an orbit or reset may not
    # be shown yet); prints the last N used, or fails quietly.
    shots_until() {
        k=$1 stop=$(($1 + $2)) ref=$3 want=$4
        shift 4
        while [ "$k" -lt "$stop" ]; do
            shoot "$k"
            if "$view" --compare "areal-view-$k.png" "$ref" "$@" > /dev/null 2>&1; then
                [ "$want" = ok ] && { echo "$k"; return 0; }
            else
                [ "$want" = differs ] && { echo "$k"; return 0; }
            fi
            k=$((k + 1))
            sleep 0.1
        done
        return 1
    }
    # until_shot N REF ok|differs BOUNDS...: shots_until with 50 screenshots, saying so when
    # none compared as asked.
    until_shot() {
        first=$1 reference=$2 wanted=$3
        shift
        shots_until "$first" 50 "$@" && return 0
        echo "50 screenshots from $first never $wanted against $reference" >&2
        return 1
    }
    # gesture_until_differs N XDOTOOL_ARGS...: the mouse gesture, then up to ten screenshots
    # from N on until one differs from the exact frame; prints the last N used. A gesture
    # whose events GLFW did not see (on a loaded machine a drag was missed: once the pan,
    # once the orbit, which failed a CI run) is repeated, up to three times.
    gesture_until_differs() {
        g=$1
        shift
        for attempt in 1 2 3; do
            xdotool "$@"
            shots_until "$g" 10 exact.png differs --max-rmse 0.01 && return 0
            g=$((g + 10))
            echo "gesture attempt $attempt: no change in ten screenshots" >&2
        done
        return 1
    }

    wait_title areal
    xdotool key --window "$win" k
    xdotool key --window "$win" 4
    wait_title exact
    shot_is 1 exact.png key_exact
    xdotool key --window "$win" 1
    wait_title point
    shot_is 2 point.png key_point
    xdotool key --window "$win" 2
    wait_title "supersample 4x4"
    xdotool key --window "$win" bracketright
    wait_title "supersample 5x5"
    shot_is 3 ss5.png key_ss5
    xdotool key --window "$win" 3
    wait_title "areal  delta 0.05"
    xdotool key --window "$win" minus
    wait_title "delta 0.025"
    shot_is 4 areal_d025.png key_delta
    xdotool key --window "$win" c
    wait_title "delta 0.025 cover-only"
    shot_is 5 cover_d025.png key_cover
    xdotool key --window "$win" h
    wait_title "heat-map"
    shoot 6
    "$view" --compare areal-view-6.png heat.png --max-diff 0.5 --max-rmse 0.02 \
        --diff-out key_heat_diff.png
    if "$view" --compare areal-view-6.png cover_d025.png --max-rmse 0.05 > /dev/null 2>&1; then
        echo "H: the heat-map looks like the frame it maps" >&2
        exit 1
    fi
    xdotool key --window "$win" h
    xdotool key --window "$win" c
    xdotool key --window "$win" equal
    wait_title "areal  delta 0.05  "
    xdotool key --window "$win" 4
    wait_title exact
    # Drags in steps, each given time to arrive.
    last=$(gesture_until_differs 7 mousemove --window "$win" 20 24 sleep 0.1 mousedown 1 \
        sleep 0.1 mousemove --window "$win" 32 24 sleep 0.1 mousemove --window "$win" 44 24 \
        sleep 0.1 mouseup 1)
    echo "orbit: screenshot $last differs from the exact frame"
    xdotool key --window "$win" r
    last=$(until_shot $((last + 1)) exact.png ok $SAME)
    echo "reset: screenshot $last matches the exact frame"
    last=$(gesture_until_differs $((last + 1)) mousemove --window "$win" 32 24 sleep 0.1 \
        click 4 sleep 0.1 click 4 sleep 0.1 click 4)
    echo "zoom: screenshot $last differs from the exact frame"
    xdotool key --window "$win" r
    last=$(until_shot $((last + 1)) exact.png ok $SAME)
    last=$(gesture_until_differs $((last + 1)) mousemove --window "$win" 20 24 sleep 0.1 \
        mousedown 3 sleep 0.1 mousemove --window "$win" 30 27 sleep 0.1 \
        mousemove --window "$win" 40 30 sleep 0.1 mouseup 3)
    echo "pan: screenshot $last differs from the exact frame"
    xdotool key --window "$win" r
    last=$(until_shot $((last + 1)) exact.png ok $SAME)
    echo "reset: screenshot $last matches the exact frame"
    xdotool key --window "$win" q 2>/dev/null || true  # the window may be gone before xdotool returns
    n=0
    while kill -0 "$pid" 2>/dev/null; do
        n=$((n + 1))
        [ $n -lt 200 ] || { echo "the window did not close on Q"; kill "$pid"; exit 1; }
        sleep 0.05
    done
    wait "$pid"
    exit $?
fi

view=$1 scene=$2 out=$3
self=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")
mkdir -p "$out"
cd "$out"
rm -f areal-view-*.png window.log
"$view" "$scene" --size 64x48 --mode exact -o exact.png --quiet
"$view" "$scene" --size 64x48 --mode point -o point.png --quiet
"$view" "$scene" --size 64x48 --mode ss --ss 5 -o ss5.png --quiet
"$view" "$scene" --size 64x48 --delta 0.025 -o areal_d025.png --quiet
"$view" "$scene" --size 64x48 --delta 0.025 --cover-only -o cover_d025.png --quiet
"$view" "$scene" --size 64x48 --delta 0.025 --cover-only --heatmap -o heat.png --quiet
xvfb-run -a -s "-screen 0 320x240x24" sh "$self" --drive "$view" "$scene"
