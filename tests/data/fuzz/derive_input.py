#!/usr/bin/env python3
"""Rebuilds a regression input from a shared model by a recipe, so the repository keeps only the
recipe, not a copy of the model (tests/data/fuzz/README.md).

usage: derive_input.py RECIPE.json MODELS_DIR OUT

The recipe names the source ("source", relative to MODELS_DIR) and its SHA-256, the source lines
to keep ("keep": [first, last] ranges, 0-based, inclusive, in order, lines split at b"\\n") and
the bytes to change after that ("edits": [line of the output, column, new byte value]). Exits
with "SKIPPED: ..." and 0 when the source is absent; 1 when it is not the file the recipe was
made from.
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
    lines = data.split(b"\n")
    kept = [bytearray(lines[i]) for first, last in recipe["keep"] for i in range(first, last + 1)]
    for line, column, value in recipe["edits"]:
        kept[line][column] = value
    tmp = out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(b"\n".join(bytes(k) for k in kept))
    os.replace(tmp, out)
    print(f"wrote {out} ({os.path.getsize(out)} bytes) from {recipe['source']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
