#!/usr/bin/env python3
"""Runs the examples of the docs and compares what they print, like Python's doctest.

    tools/doc_examples.py [--update] [--flyer PATH] FILE.md...

In a ```sh block, a line "$ COMMAND" is run (bash, from the project root, with
build/apps/flyer/flyer replaced by --flyer) and the lines after it, up to the next "$ " line
or the end of the block, are what it must print (standard output and error together). A line
"..." stands for any number of lines. Lines of a block before its first "$ " and blocks
without one are not run. --update writes what the commands print into the files instead
(the lines around a "..." keep their count). Exit 0 when every example matches, 1 otherwise.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLYER_IN_DOCS = "build/apps/flyer/flyer"


def examples(lines):
    """(index of the $ line, index after its last output line) of every example."""
    out, in_sh, current = [], False, None
    for i, line in enumerate(lines):
        if not in_sh:
            in_sh = line.strip() == "```sh"
            continue
        if line.strip() == "```":
            if current is not None:
                out.append((current, i))
            in_sh, current = False, None
        elif line.startswith("$ "):
            if current is not None:
                out.append((current, i))
            current = i
    return out


def run(command, flyer):
    command = command.replace(FLYER_IN_DOCS, flyer)
    env = dict(os.environ, FLYER_ASSETS=os.path.join(ROOT, "assets"), LP_NUM_THREADS="2")
    p = subprocess.run(["bash", "-c", command], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    return [line.rstrip() for line in p.stdout.splitlines()]


def matches(expected, actual):
    if "..." not in expected:
        return expected == actual
    k = expected.index("...")
    head, tail = expected[:k], expected[k + 1:]
    return (len(actual) >= len(head) + len(tail) and actual[:len(head)] == head and
            (not tail or actual[-len(tail):] == tail))


def main(argv):
    update = "--update" in argv
    argv = [a for a in argv if a != "--update"]
    flyer = os.path.join(ROOT, FLYER_IN_DOCS)
    if "--flyer" in argv:
        k = argv.index("--flyer")
        flyer = os.path.abspath(argv[k + 1])
        del argv[k:k + 2]
    failed, count = 0, 0
    for path in argv:
        lines = open(path).read().split("\n")
        for start, end in reversed(examples(lines)):
            count += 1
            command = lines[start][2:]
            expected = [line.rstrip() for line in lines[start + 1:end]]
            actual = run(command, flyer)
            if matches(expected, actual):
                continue
            if update:
                if "..." in expected:
                    k = expected.index("...")
                    tail = len(expected) - k - 1
                    actual = actual[:k] + ["..."] + (actual[-tail:] if tail else [])
                lines[start + 1:end] = actual
                print(f"{path}:{start + 1}: updated: {command}")
                continue
            failed += 1
            print(f"{path}:{start + 1}: {command}\n--- the docs say\n" + "\n".join(expected) +
                  "\n--- it prints\n" + "\n".join(actual))
        if update:
            open(path, "w").write("\n".join(lines))
    print(f"doc examples: {count - failed} of {count} match")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
