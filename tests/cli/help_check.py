"""Checks `flyer COMMAND --help` against itself: the synopsis names only options of the
table, shows an option outside brackets only when it is required, and shows every required
one; each default is printed once, as "(default: X)". Reads the help texts on stdin as
COMMAND<TAB>FILE lines; prints one line per problem and exits 1 if there is any."""
import re
import sys


def entries(text):
    """The options of a help text: name -> (help text joined, deprecated)."""
    out, name = {}, None
    for line in text.splitlines():
        m = re.match(r"^\s+(?:-\w, )?--([a-z0-9-]+)(?: arg)?\s{2,}(.*)$", line)
        m2 = re.match(r"^\s+(?:-\w, )?--([a-z0-9-]+)(?: arg)?$", line)
        if m or m2:
            name = (m or m2).group(1)
            out[name] = (m.group(2).strip() if m else "")
        elif name and re.match(r"^\s{8,}\S", line):
            out[name] += " " + line.strip()
        else:
            name = None
    return out


def synopsis(text):
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("Usage:"):
            return lines[i + 1].strip()
    return ""


def depth_tokens(syn):
    """(--name, bracket depth, paren depth) for each option token of a synopsis."""
    out, brackets, parens = [], 0, 0
    for m in re.finditer(r"\[|\]|\(|\)|--[a-z0-9-]+", syn):
        t = m.group(0)
        if t == "[":
            brackets += 1
        elif t == "]":
            brackets -= 1
        elif t == "(":
            parens += 1
        elif t == ")":
            parens -= 1
        else:
            out.append((t[2:], brackets, parens))
    return out


problems = []
for row in sys.stdin.read().split("\n"):
    if not row.strip():
        continue
    cmd, path = row.split("\t")
    text = open(path).read()
    opts = entries(text)
    syn = synopsis(text)
    if not syn.startswith("flyer " + cmd):
        problems.append(f"{cmd}: no synopsis 'flyer {cmd} ...' after Usage:")
    shown = set()
    for name, brackets, parens in depth_tokens(syn):
        shown.add(name)
        if name not in opts:
            problems.append(f"{cmd}: the synopsis names --{name}, which the table does not have")
            continue
        h = opts[name]
        if "Deprecated" in h:
            problems.append(f"{cmd}: the synopsis names the deprecated --{name}")
        if brackets == 0 and parens == 0 and "(required)" not in h:
            problems.append(f"{cmd}: the synopsis shows --{name} as required, the table does not")
    for name, h in opts.items():
        if "(required)" in h and name not in shown:
            problems.append(f"{cmd}: --{name} is required but missing from the synopsis")
        n = len(re.findall(r"\bdefault\b", h, re.I))
        if n > 1:
            problems.append(f"{cmd}: --{name} gives its default twice: {h}")
        if re.search(r"\(default [^:]|[;,] default \S", h):
            problems.append(f"{cmd}: --{name} writes its default another way than (default: X): {h}")
    # The examples after the options: each runs this command and names only its options.
    lines = text.splitlines()
    if "Examples:" in lines:
        for line in lines[lines.index("Examples:") + 1:]:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if not line.startswith(f"flyer {cmd} "):
                problems.append(f"{cmd}: an example runs another command: {line}")
            for name in re.findall(r"(?<!\S)--([a-z0-9-]+)", line):
                if name not in opts:
                    problems.append(f"{cmd}: an example names --{name}, which the table does not have")
for p in problems:
    print(p)
sys.exit(1 if problems else 0)
