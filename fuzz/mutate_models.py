#!/usr/bin/env python3
"""Mutates model files and runs each mutation through the import worker, keeping the ones that
abort, crash, run out of memory or time: the inputs that the import sandbox must turn into
errors (tests/data/fuzz/sandbox/, after fuzz/minimise_input.py).

  fuzz/mutate_models.py --worker build/dev/app/isoskin-import --out /tmp/mutants \
      --count 600 --seed 1 MODEL...

Mutations: 1-3 flipped bytes, a truncation, an inserted or zeroed block, and for .gltf a JSON
number (count, byteOffset, byteLength, index) set to a large, negative or neighbouring value.
"""

import argparse
import json
import os
import random
import subprocess
import sys

def run_worker(worker, path, memory_mb, seconds):
    """Runs `worker` on `path`; returns (outcome, detail)."""
    answer = os.open(os.devnull, os.O_WRONLY)
    os.dup2(answer, 3)
    try:
        p = subprocess.run([worker, str(memory_mb << 20), str(seconds), path],
                           pass_fds=(3,), capture_output=True, timeout=seconds * 2 + 5)
    except subprocess.TimeoutExpired:
        return "time", "wall"
    finally:
        os.close(answer)
    rc = p.returncode
    err = p.stderr.decode(errors="replace").strip().splitlines()
    last = err[-1] if err else ""
    if rc == -6:
        return "abort", last
    if rc in (-24, -9):
        return "time", "signal %d" % -rc
    if rc < 0:
        return "crash", "signal %d %s" % (-rc, last)
    if rc == 3:
        return "memory", ""
    if rc == 0:
        return "loaded or refused", ""
    return "other", "exit %d %s" % (rc, last)


def mutate(data, ext, rng):
    kind = rng.choice(["flip", "flip", "truncate", "insert", "zero", "json"] if ext == ".gltf"
                      else ["flip", "flip", "truncate", "insert", "zero"])
    b = bytearray(data)
    if kind == "flip":
        for _ in range(rng.randint(1, 3)):
            i = rng.randrange(len(b))
            b[i] = rng.randrange(256)
    elif kind == "truncate":
        b = b[:rng.randrange(1, len(b))]
    elif kind == "insert":
        i = rng.randrange(len(b))
        b[i:i] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 64)))
    elif kind == "zero":
        i = rng.randrange(len(b))
        n = rng.randint(1, 256)
        b[i:i + n] = bytes(min(n, len(b) - i))
    else:
        try:
            doc = json.loads(data)
        except ValueError:
            return mutate(data, ".bin", rng)
        targets = []
        for section in ("accessors", "bufferViews", "buffers", "skins", "nodes", "meshes"):
            for item in doc.get(section, []):
                if isinstance(item, dict):
                    for k, v in item.items():
                        if isinstance(v, int):
                            targets.append((item, k))
        if not targets:
            return mutate(data, ".bin", rng)
        item, k = rng.choice(targets)
        item[k] = rng.choice([item[k] + 1, item[k] - 1, -1, 2**31 - 1, 2**32 + 7, 10**12,
                              item[k] * 1000])
        b = bytearray(json.dumps(doc).encode())
    return bytes(b), kind


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--worker", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--count", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--memory-mb", type=int, default=1024)
    ap.add_argument("--seconds", type=int, default=20)
    ap.add_argument("models", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rng = random.Random(a.seed)
    sources = [(m, open(m, "rb").read()) for m in a.models]
    counts = {}
    for n in range(a.count):
        src, data = rng.choice(sources)
        ext = os.path.splitext(src)[1].lower()
        mutant, kind = mutate(data, ext, rng)
        path = os.path.join(a.out, "m%05d_%s%s" % (n, os.path.basename(src).replace(".", "_"), ext))
        with open(path, "wb") as f:
            f.write(mutant)
        outcome, detail = run_worker(a.worker, path, a.memory_mb, a.seconds)
        if outcome == "loaded or refused":
            os.remove(path)
        else:
            print("%s %s (%s) %s" % (outcome, path, kind, detail), flush=True)
        counts[outcome] = counts.get(outcome, 0) + 1
    print("summary:", ", ".join("%s %d" % kv for kv in sorted(counts.items())))


if __name__ == "__main__":
    sys.exit(main())
