#!/usr/bin/env python3
"""Rebuilds a regression input from a shared model by a recipe, so the repository keeps only the
recipe, not a copy of the model (tests/data/fuzz/README.md).

usage: derive_input.py RECIPE.json MODELS_DIR OUT

The recipe names the source ("source", relative to MODELS_DIR) and its SHA-256, and lists the
output's "pieces" in order: [start, end] is the source's bytes start..end-1, [b] one byte of
value b (a mutated byte). Exits 0 with "SKIPPED: ..." when the source is absent, 1 when it is
not the file the recipe was made from. The output is written to a temporary file and renamed.
"""
import hashlib
import json
import os
import sys


def main():
    recipe_path, models, out = sys.argv[1:4]
    recipe = json.load(open(recipe_path))
    source = os.path.join(models, recipe["source"])
    if not os.path.exists(source):
        print(f"SKIPPED: {source} absent")
        return 0
    data = open(source, "rb").read()
    if hashlib.sha256(data).hexdigest() != recipe["sha256"]:
        print(f"{source}: not the file {recipe_path} was made from (SHA-256 differs)")
        return 1
    derived = b"".join(bytes(p) if len(p) == 1 else data[p[0]:p[1]] for p in recipe["pieces"])
    tmp = out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(derived)
    os.replace(tmp, out)
    print(f"wrote {out} ({len(derived)} bytes) from {recipe['source']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
