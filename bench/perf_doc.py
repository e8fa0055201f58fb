#!/usr/bin/env python3
"""Replaces one section of docs/PERFORMANCE.md, between the markers
<!-- NAME begin --> and <!-- NAME end -->, with the text on standard input (adding the section
at the end when it is new). Used by the bench/ scripts."""
import os
import sys


def main():
    name, doc = sys.argv[1], sys.argv[2]
    body = sys.stdin.read().rstrip("\n")
    begin, end = f"<!-- {name} begin -->", f"<!-- {name} end -->"
    text = open(doc).read() if os.path.exists(doc) else "# Performance\n"
    block = f"{begin}\n{body}\n{end}"
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        text = head + block + tail
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    with open(doc + ".tmp", "w") as f:
        f.write(text)
    os.replace(doc + ".tmp", doc)


if __name__ == "__main__":
    main()
