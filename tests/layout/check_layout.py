#!/usr/bin/env python3
"""Checks the layout rules of core/README.md on a source tree; exits 1 naming each breach.

- core/ is split into module folders in data-flow order: base, rig, skinning, fields,
  implicit. A module includes only itself and modules before it; quality and io may be
  included by every module, and include only modules before them. No include cycle between
  modules or between files.
- core/ includes no Qt, VTK or ui header.
- Every "isoskin/..." include names a header that exists.
- No C++ source or header in core/, ui/, app/ or tests/ is longer than 500 lines.

usage: check_layout.py SOURCE_DIR
"""
import os
import re
import sys

FLOW = ["base", "rig", "skinning", "fields", "implicit"]
SHARED = ["quality", "io"]  # usable by every module
MODULES = FLOW + SHARED
MAX_LINES = 500
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def module_of(rel):
    """The core module of a path relative to the tree, or None outside core/."""
    parts = rel.split("/")
    if parts[0] != "core":
        return None
    if parts[1] == "include" and len(parts) > 3 and parts[2] == "isoskin":
        return parts[3]
    return parts[1] if len(parts) > 2 else None


def allowed(src, dst):
    """May a file of module `src` include one of module `dst`? (Cycles are checked apart.)"""
    if src == dst or dst in SHARED:
        return True
    return src in SHARED or FLOW.index(dst) < FLOW.index(src)


def find_cycle(graph):
    """One cycle of a {node: set(nodes)} graph as a list, or None."""
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def main(root):
    errors = []
    files = []
    for top in ("core", "ui", "app", "tests"):
        for dirpath, dirnames, names in os.walk(os.path.join(root, top)):
            dirnames[:] = [d for d in dirnames if d not in ("baselines", "data")]
            for name in names:
                if name.endswith((".h", ".cpp", ".hpp", ".cc")):
                    files.append(os.path.relpath(os.path.join(dirpath, name), root))
    files.sort()
    headers = {f for f in files}
    core_dirs = {d for d in os.listdir(os.path.join(root, "core"))
                 if os.path.isdir(os.path.join(root, "core", d)) and d != "include"}
    for d in sorted(core_dirs - set(MODULES)):
        errors.append(f"core/{d}/: not a module of the flow ({', '.join(MODULES)})")
    inc_dirs = set(os.listdir(os.path.join(root, "core", "include", "isoskin")))
    for d in sorted(inc_dirs - set(MODULES)):
        errors.append(f"core/include/isoskin/{d}: not a module of the flow ({', '.join(MODULES)})")

    module_graph, file_graph = {}, {}
    for rel in files:
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as fh:
            text = fh.read()
        lines = text.count("\n")
        if lines > MAX_LINES:
            errors.append(f"{rel}: {lines} lines (at most {MAX_LINES}: split it by concept)")
        src = module_of(rel)
        if rel.startswith("core/") and rel.endswith((".h", ".cpp")) and src is None:
            errors.append(f"{rel}: core sources belong in a module folder")
        for lineno, (kind, target) in ((text.count("\n", 0, m.start()) + 1, m.groups())
                                       for m in INCLUDE.finditer(text)):
            where = f"{rel}:{lineno}: #include {kind}{target}{'>' if kind == '<' else kind}"
            if src is not None and (target.startswith(("Q", "vtk", "isoskin/ui/")) or
                                    target.startswith("Qt")):
                errors.append(f"{where}: core/ must not use Qt, VTK or ui/")
                continue
            if not target.startswith("isoskin/"):
                if kind == '"':
                    local = os.path.normpath(os.path.join(os.path.dirname(rel), target))
                    if local in headers:
                        file_graph.setdefault(rel, set()).add(local)
                continue
            if target.startswith("isoskin/ui/"):
                continue
            header = "core/include/" + target
            if header not in headers:
                errors.append(f"{where}: no such header ({header})")
                continue
            file_graph.setdefault(rel, set()).add(header)
            dst = module_of(header)
            if src is None or dst is None:
                continue
            if not allowed(src, dst):
                errors.append(f"{where}: module '{src}' may not include '{dst}' "
                              f"(the flow is {' -> '.join(FLOW)}; {' and '.join(SHARED)} "
                              f"may be used by all)")
            elif src != dst:
                module_graph.setdefault(src, set()).add(dst)

    cycle = find_cycle(module_graph)
    if cycle:
        errors.append("module include cycle: " + " -> ".join(cycle))
    cycle = find_cycle(file_graph)
    if cycle:
        errors.append("file include cycle: " + " -> ".join(cycle))

    for e in errors:
        print(e)
    if errors:
        print(f"layout: {len(errors)} problem(s)")
        return 1
    print(f"layout: {len(files)} files checked, modules {' -> '.join(FLOW)} (+ {', '.join(SHARED)}), "
          f"no upward include, no cycle, none over {MAX_LINES} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
