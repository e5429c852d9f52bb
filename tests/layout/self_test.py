#!/usr/bin/env python3
"""Shows that check_layout.py can fail: on a copy of core/, an upward include (rig -> implicit)
and an io <-> skinning cycle must each be reported, with the file and the include named.

usage: self_test.py SOURCE_DIR"""
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = sys.argv[1]


def run(tree):
    r = subprocess.run([sys.executable, os.path.join(here, "check_layout.py"), tree],
                       capture_output=True, text=True)
    return r.returncode, r.stdout


def append(path, line):
    with open(path, "a", encoding="utf-8") as fh:
        fh.write(line + "\n")


cases = [
    ("core/include/isoskin/rig/rig.h", '#include "isoskin/implicit/global_field.h"',
     "core/include/isoskin/rig/rig.h:", "module 'rig' may not include 'implicit'"),
    ("core/include/isoskin/io/frame_sink.h", '#include "isoskin/skinning/deform_sequence.h"',
     "module include cycle:", "io"),
    ("core/rig/pose.cpp", '#include <QWidget>', "core/rig/pose.cpp:", "must not use Qt"),
]
failures = 0
with tempfile.TemporaryDirectory() as tmp:
    clean = os.path.join(tmp, "clean")
    shutil.copytree(os.path.join(root, "core"), os.path.join(clean, "core"))
    code, out = run(clean)
    if code != 0:
        print("the unchanged copy of core/ fails:\n" + out)
        failures += 1
    for i, (rel, line, where, what) in enumerate(cases):
        tree = os.path.join(tmp, f"case{i}")
        shutil.copytree(clean, tree)
        append(os.path.join(tree, rel), line)
        code, out = run(tree)
        ok = code == 1 and any(where in l and what in l for l in out.splitlines())
        print(f"{'ok' if ok else 'MISSED'}: {line} in {rel} -> exit {code}: {out.strip()}")
        failures += not ok
print(f"{len(cases) + 1 - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
