#!/bin/sh
# Writers under failure, for every output kind of `deform` (a PC2 cache, OBJ frames): a
# read-only folder, a full disk and a Ctrl-C during the export each give a message naming the
# output and the reason, exit 1 (130 for Ctrl-C), and leave nothing in the folder: no output,
# no frame, no temporary file. A full disk is a 64 KiB tmpfs when this runs as root and can
# mount one, and always also a file-size limit (ulimit -f, the same failed write for the
# writer); a read-only folder is a read-only tmpfs as root, else a folder without write
# permission.
#   writer_failures.sh CLI SCRATCH
set -u
cli=$1
scratch=$2
# Mounts left by a run that was killed go first.
for m in "$scratch"/*; do
  if mountpoint -q "$m" 2>/dev/null; then umount "$m"; fi
done
rm -rf "$scratch"
mkdir -p "$scratch"
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect NAME CODE REGEX DIR -- COMMAND...: runs COMMAND, checks its exit code, that stderr
# matches REGEX and that DIR is empty afterwards.
expect() {
  name=$1 code=$2 regex=$3 dir=$4
  shift 5
  "$@" >"$scratch/out" 2>"$scratch/err"
  rc=$?
  check "$name" "$code" "$rc" "$regex" "$dir"
}

check() {
  name=$1 code=$2 rc=$3 regex=$4 dir=$5
  [ "$rc" -eq "$code" ] || fail "$name: exit $rc, expected $code"
  grep -Eq "$regex" "$scratch/err" || fail "$name: stderr does not match '$regex'"
  left=$(ls -A "$dir" 2>/dev/null)
  [ -z "$left" ] || fail "$name: left behind in $dir: $left"
  echo "--- $name: exit $rc"
  cat "$scratch/err"
}

can_mount=no
if [ "$(id -u)" -eq 0 ]; then
  mkdir -p "$scratch/probe"
  if mount -t tmpfs -o size=64k tmpfs "$scratch/probe" 2>/dev/null; then
    can_mount=yes
    umount "$scratch/probe"
  fi
  rmdir "$scratch/probe"
fi

for kind in pc2 obj; do
  if [ "$kind" = pc2 ]; then out=bend.pc2; else out='bend_{frame}.obj'; fi
  deform="$cli deform default --clip bend --method lbs -o"

  # A read-only folder.
  ro="$scratch/readonly_$kind"
  mkdir -p "$ro"
  if [ "$can_mount" = yes ]; then
    mount -t tmpfs -o ro,size=64k tmpfs "$ro"
    expect "read-only folder ($kind)" 1 "cannot create the output file: Read-only file system" \
      "$ro" -- $deform "$ro/$out"
    umount "$ro"
  elif [ "$(id -u)" -ne 0 ]; then
    chmod 555 "$ro"
    expect "read-only folder ($kind)" 1 "cannot create the output file: Permission denied" \
      "$ro" -- $deform "$ro/$out"
    chmod 755 "$ro"
  else
    echo "--- read-only folder ($kind): skipped (root without mount)"
  fi

  # A full disk.
  if [ "$can_mount" = yes ]; then
    full="$scratch/full_$kind"
    mkdir -p "$full"
    mount -t tmpfs -o size=64k tmpfs "$full"
    expect "full disk ($kind)" 1 "cannot write the output: No space left on device" \
      "$full" -- $deform "$full/$out"
    umount "$full"
  fi
  # A file-size limit: SIGXFSZ ignored, so the write fails with EFBIG as on a full disk.
  limited="$scratch/limited_$kind"
  mkdir -p "$limited"
  expect "file-size limit ($kind)" 1 "cannot write the output: File too large" "$limited" -- \
    sh -c 'trap "" XFSZ; ulimit -f 64; exec "$@"' sh $deform "$limited/$out"

  # Ctrl-C halfway: implicit skinning is slow enough to be stopped during the frames.
  int="$scratch/interrupted_$kind"
  mkdir -p "$int"
  $cli deform default --clip bend --method implicit -o "$int/$out" >"$scratch/out" \
    2>"$scratch/err" &
  pid=$!
  waited=0
  until grep -q "deform implicit" "$scratch/err" || [ "$waited" -ge 1200 ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  kill -INT "$pid"
  wait "$pid"
  rc=$?
  check "Ctrl-C during the export ($kind)" 130 "$rc" "interrupted, no output written" "$int"
done

# A device is not replaced by the finished output (as root a rename onto /dev/full would).
expect "output onto a device" 1 "/dev/full: exists and is not a regular file" "$scratch/none" \
  -- $cli bake default --resolution 8 -o /dev/full
[ -c /dev/full ] || fail "/dev/full is no longer a device"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all writer failures handled"
