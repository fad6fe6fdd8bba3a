#!/usr/bin/env python3
"""The layering rule (docs/DESIGN.md): core < models < sim < planners < bench, with data and viz
beside planners (they use sim and below; bench uses all): each layer includes only its own
headers and those of the layers it may use. Prints every back edge (FILE:LINE: the include) and
exits 1 if there is one.
    scripts/check_layers.py [SOURCE_DIR]"""
import os, re, sys

USES = {
    "core": [],
    "models": ["core"],
    "sim": ["core", "models"],
    "planners": ["core", "models", "sim"],
    "data": ["core", "models", "sim"],
    "viz": ["core", "models", "sim"],
    "bench": ["core", "models", "sim", "planners", "data", "viz"],
}
ORDER = list(USES)
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
include = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')
bad = []
checked = 0
for layer in ORDER:
    allowed = set(USES[layer] + [layer])
    for dirpath, _, files in os.walk(os.path.join(root, "src", layer)):
        for name in sorted(files):
            if not name.endswith((".h", ".cpp")):
                continue
            path = os.path.join(dirpath, name)
            with open(path) as f:
                for n, line in enumerate(f, 1):
                    m = include.match(line)
                    if m and m.group(1) in ORDER and m.group(1) not in allowed:
                        bad.append(f"{os.path.relpath(path, root)}:{n}: {line.strip()} ({layer} may not include {m.group(1)})")
            checked += 1
for b in bad:
    print(b)
print(f"check_layers: {checked} files, {len(bad)} back edges")
sys.exit(1 if bad else 0)
