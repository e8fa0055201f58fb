#!/usr/bin/env python3
"""Flags passages in the docs that tell how the work went instead of what the tool does.

    tools/docs_story.py README.md docs/*.md

Prints FILE:LINE: PHRASE (what it is) for each hit and exits 1 if there is any. The
history belongs in commit messages; a number that depends on how it was taken says how in
one clause ("on a shared machine", "with the machine to itself").
"""
import re
import sys

# (pattern, what it is). Case-insensitive unless the pattern says otherwise.
PATTERNS = [
    (r"\bstops? \d+\b", "a stop of the work"),
    (r"\b(this|next|last|previous|that) (session|stop)\b", "a session of the work"),
    (r"\bpaused\b", "what was paused"),
    (r"\bby hand\b", "what was done by hand"),
    (r"\bowners?\b", "who is left to decide"),
    (r"\bbeside (the|a|its|an) (\S+ )?(run|runs|bootstrap|build|builds|suite)\b",
     "what ran beside what"),
    (r"(?-i:\bI\b)(?! *[=:)])", "first person"),
    (r"\bwe\b", "first person"),
]
COMPILED = [(re.compile(p, re.IGNORECASE), what) for p, what in PATTERNS]
# Spans that are names, not prose: inline code and link targets.
NOT_PROSE = re.compile(r"`[^`]*`|\]\([^)]*\)")


def hits(path):
    found = []
    in_code = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if line.lstrip().startswith("```"):
                in_code = not in_code
                continue
            if in_code:
                continue
            prose = NOT_PROSE.sub(" ", line)
            for pattern, what in COMPILED:
                for m in pattern.finditer(prose):
                    found.append(f"{path}:{number}: '{m.group(0)}' ({what})")
    return found


def run_check(doc, paths, check, what):
    """The docs checks' command line: check(path) lists each path's hits; prints them and
    exits 1 if there is any, 2 without paths (with the usage, doc)."""
    if not paths:
        print(doc.strip(), file=sys.stderr)
        return 2
    found = [h for p in paths for h in check(p)]
    for h in found:
        print(h)
    if found:
        print(f"{what(len(found))}", file=sys.stderr)
    return 1 if found else 0


def main(paths):
    return run_check(__doc__, paths, hits, lambda n: f"docs_story: {n} passages tell how the work went")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
