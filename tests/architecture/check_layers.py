#!/usr/bin/env python3
"""Checks that includes between core's folders run one way (docs/architecture.md, "Folders").

Each folder of core/ has a rank in the order the data flows; a file may include headers of
its own folder or of folders ranked below it, never above. Prints every include that breaks
the order and exits 1 when there is one.
"""
import pathlib
import re
import sys

# The order the data flows: a folder sees only the folders before it.
LAYERS = ["api", "plugin", "model", "linalg", "geometry", "assembly", "scenario", "output", "run", "analysis"]
RANK = {name: i for i, name in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"core/([a-z_]+)/')


def main(root: pathlib.Path) -> int:
    core = root / "core"
    broken = []
    unknown = set()
    for path in sorted(core.rglob("*")):
        if path.suffix not in (".hpp", ".cpp") or path.parent == core:
            continue
        folder = path.relative_to(core).parts[0]
        if folder not in RANK:
            unknown.add(folder)
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if m and m.group(1) in RANK and RANK[m.group(1)] > RANK[folder]:
                broken.append(f"{path.relative_to(root)}:{number}: core/{folder}/ includes core/{m.group(1)}/, "
                              f"which comes after it ({' -> '.join(LAYERS)})")
            elif m and m.group(1) not in RANK:
                unknown.add(m.group(1))
    stray = [p.relative_to(root) for p in core.glob("*.[ch]pp")]
    for p in stray:
        broken.append(f"{p}: a source file at the top of core/ belongs in one of its folders")
    for folder in sorted(unknown):
        broken.append(f"core/{folder}/: a folder without a place in the order (add it to LAYERS)")
    print("\n".join(broken) if broken else f"core's includes run one way: {' -> '.join(LAYERS)}")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()))
