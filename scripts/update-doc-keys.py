#!/usr/bin/env python3
"""Pastes the schemas' key tables into the docs: each block between
`<!-- keys:NAME -->` and `<!-- /keys -->` in docs/arena.md is replaced by the
block of that name from `robocop arena --keys`, and the one block of
docs/robot.md by `robocop robot --keys`. The tests (ArenaDocs, RobotFile)
fail until the docs match the schema.
    python3 scripts/update-doc-keys.py [path/to/robocop]   (default build/apps/robocop)
"""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
exe = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "apps" / "robocop")
block = re.compile(r"<!-- keys:([^ ]+) -->\n.*?<!-- /keys -->\n", re.S)


def paste(doc, generated):
    path = root / "docs" / doc
    new = {m.group(1): m.group(0) for m in block.finditer(generated)}
    text = path.read_text()
    missing = [m.group(1) for m in block.finditer(text) if m.group(1) not in new]
    if missing:
        sys.exit(f"{doc}: blocks {missing} are not in the generated tables")
    path.write_text(block.sub(lambda m: new[m.group(1)], text))


paste("arena.md", subprocess.run([exe, "arena", "--keys"], check=True, capture_output=True, text=True).stdout)
robot = subprocess.run([exe, "robot", "--keys"], check=True, capture_output=True, text=True).stdout
paste("robot.md", "<!-- keys:robot -->\n" + robot + "<!-- /keys -->\n")
