#!/usr/bin/env python3
"""Shrinks an input that makes the import worker abort, crash or run out of memory to a small
one that still does the same (delta debugging: drop chunks, halving their size, while the
outcome stays), first by lines for text formats, then by bytes.

  fuzz/minimise_input.py --worker build/dev/app/isoskin-import IN OUT

The outcome kept is the one mutate_models.py reports for IN: an abort with the same assertion,
a crash by the same signal, or running out of memory.
"""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mutate_models import run_worker  # noqa: E402


def ddmin(parts, still_fails):
    """Removes chunks of `parts` while still_fails(parts) holds; returns the smaller list."""
    n = 2
    while len(parts) >= 2:
        size = max(1, len(parts) // n)
        removed = False
        for start in range(0, len(parts), size):
            candidate = parts[:start] + parts[start + size:]
            if candidate and still_fails(candidate):
                parts = candidate
                n = max(n - 1, 2)
                removed = True
                break
        if not removed:
            if size == 1:
                break
            n = min(n * 2, len(parts))
    return parts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--worker", required=True)
    ap.add_argument("--memory-mb", type=int, default=1024)
    ap.add_argument("--seconds", type=int, default=20)
    ap.add_argument("input")
    ap.add_argument("output")
    a = ap.parse_args()
    ext = os.path.splitext(a.input)[1]
    data = open(a.input, "rb").read()
    want, detail = run_worker(a.worker, a.input, a.memory_mb, a.seconds)
    # An abort keeps its assertion, a crash its signal.
    want_detail = detail if want == "abort" else detail.split()[:2] if want == "crash" else None
    if want not in ("abort", "crash", "memory"):
        print("the input does not abort, crash or run out of memory (%s)" % want, file=sys.stderr)
        return 1
    print("keeping outcome: %s %s" % (want, detail))
    tmp = tempfile.mkdtemp()
    probe = os.path.join(tmp, "probe" + ext)
    runs = [0]

    def fails(blob):
        with open(probe, "wb") as f:
            f.write(blob)
        runs[0] += 1
        got, d = run_worker(a.worker, probe, a.memory_mb, a.seconds)
        if got != want:
            return False
        if want == "abort":
            return d == want_detail
        return want_detail is None or d.split()[:2] == want_detail

    text = ext.lower() in (".gltf", ".dae", ".fbx") and b"\0" not in data[:4096]
    if text:
        lines = ddmin(data.splitlines(keepends=True), lambda p: fails(b"".join(p)))
        data = b"".join(lines)
        print("by lines: %d bytes after %d runs" % (len(data), runs[0]))
    for size in (4096, 512, 64):
        if len(data) > 2000 * size:
            continue
        chunks = [data[i:i + size] for i in range(0, len(data), size)]
        data = b"".join(ddmin(chunks, lambda p: fails(b"".join(p))))
        print("by %d-byte chunks: %d bytes after %d runs" % (size, len(data), runs[0]))
    with open(a.output, "wb") as f:
        f.write(data)
    got, d = run_worker(a.worker, a.output, a.memory_mb, a.seconds)
    print("%s: %d bytes, %s %s" % (a.output, len(data), got, d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
