#!/bin/sh
# Runs the command as it is when there is a display, else on an Xvfb server of its own, and exits
# with the command's own status.
#
# The server is started here rather than through `xvfb-run -a`: Xvfb picks a free display
# itself (-displayfd), so servers started in parallel by ctest -j never race for a number, and
# -noreset keeps it from resetting when a client disconnects (a reset drops the next client
# that connects at that moment with "bad X server connection").
if [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
if ! command -v Xvfb >/dev/null 2>&1; then
  echo "no DISPLAY and no Xvfb: install xvfb (packaging/install-deps.sh)" >&2
  exit 1
fi
dir=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1600x1200x24 -noreset -nolisten tcp 3>"$dir/display" \
  2>"$dir/log" &
server=$!
tries=0
while [ ! -s "$dir/display" ]; do
  if ! kill -0 "$server" 2>/dev/null || [ "$tries" -ge 300 ]; then
    echo "Xvfb did not start:" >&2
    cat "$dir/log" >&2
    kill "$server" 2>/dev/null
    rm -rf "$dir"
    exit 1
  fi
  tries=$((tries + 1))
  sleep 0.1
done
DISPLAY=":$(head -n1 "$dir/display")" "$@"
rc=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
rm -rf "$dir"
exit "$rc"
