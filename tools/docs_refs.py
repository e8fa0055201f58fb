#!/usr/bin/env python3
"""Checks that every reference to a section of the docs names a heading that exists.

    tools/docs_refs.py FILE...

Two forms are references:
  docs/RESULTS.md, "Lateral stability"   a doc's heading, in the docs and in code comments
                                         (RESULTS.md without docs/ too);
  ("Lateral stability")                  in a Markdown file, one of its own headings, also
                                         with "above, " or "below, " before the title or
                                         ", above" or ", below" after it.
A title matches a heading when the heading starts with it, so a reference may shorten a long
heading. Prints FILE: "TITLE" (what it looked for) for each reference that matches none and
exits 1 if there is any.
"""
import os
import re
import sys

from docs_story import run_check

DOCS = "docs"
# A doc named before the title: docs/X.md, X.md or a Markdown link [X.md](X.md).
NAMED = re.compile(r"(?:\[[^\]]*\]\()?(?:docs/)?([A-Z][A-Z_]*\.md)\)?,? \"([^\"]{3,120})\"")
# A title of the same file (capitalised, as headings are), in parentheses, with or without
# above/below.
LOCAL = re.compile(r"\((?:(?:above|below), )?\"([A-Z][^\"]{2,119})\"(?:, (?:above|below))?\)")


def headings(path):
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"```.*?```", "", f.read(), flags=re.S)
    return [re.sub(r"^#+\s*", "", line).strip() for line in text.split("\n") if line.startswith("#")]


def prose(path):
    """The file's text as one line: Markdown without its code blocks, or code with its comment
    markers taken off, so a title broken over two comment lines reads as one."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if path.endswith(".md"):
        text = re.sub(r"```.*?```", "", text, flags=re.S)
    else:
        text = "\n".join(re.sub(r"^\s*(///?<?|#|\*)\s?", "", line) for line in text.split("\n"))
    return " ".join(text.split())


def matches(title, heads):
    return any(h.startswith(title) for h in heads)


def check(path, root):
    found = []
    text = prose(path)
    for m in NAMED.finditer(text):
        doc, title = m.group(1), m.group(2)
        target = os.path.join(root, "README.md" if doc == "README.md" else os.path.join(DOCS, doc))
        if not os.path.exists(target):
            found.append(f"{path}: {doc} (no such doc)")
        elif not matches(title, headings(target)):
            found.append(f'{path}: "{title}" (no such heading in {doc})')
    if path.endswith(".md"):
        own = headings(path)
        for m in LOCAL.finditer(text):
            before = text[max(0, m.start() - 40):m.start()]
            if re.search(r"\.md\)?,? ?$", before):
                continue  # a named reference, checked above
            if not matches(m.group(1), own):
                found.append(f'{path}: "{m.group(1)}" (no such heading in this file)')
    return found


def main(paths):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return run_check(__doc__, paths, lambda p: check(p, root),
                     lambda n: f"docs_refs: {n} references name no heading")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
