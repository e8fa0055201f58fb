source "$(dirname "$0")/lib.sh"
export LP_NUM_THREADS=2
# A small real run, then every figure from it.
expect_status 0 "$FLYER" evolve --species medium --population 25 --generations 2 --eval-seconds 5 \
  --seed 3 --threads 2 --out run
# At the bare step (--substeps 1: the flights cost about a third); the second call below draws
# at the converged default.
expect_status 0 "$FLYER" figures --runs run --out figs --substeps 1
# Progress off a terminal: a line per piece on stderr (Slurm logs).
contains err.txt "figures: M1 flown for Figs. 11 and 23"
contains err.txt "figures: drawing the charts"
names="fig08_coefficients fig10_power_curve fig11_vobs_vmp fig14_fitness fig15_errors fig16_lineup
fig17_controllers fig18_pitch_trajectories fig19_pitch_profiles fig20_pitch_paths fig21_roll_sequence
fig22_roll_paths fig23_strouhal fig24_heavy_sequence fig25_medium_sequence fig26_small_sequence"
for n in $names; do
  [ -s "figs/$n.png" ] || fail "figs/$n.png missing"
  [ -s "figs/$n.pdf" ] || fail "figs/$n.pdf missing"
  head -c 4 "figs/$n.pdf" | grep -q '%PDF' || fail "figs/$n.pdf is not a PDF"
done
# Valid, non-blank PNGs of the expected size (charts: at least 500 x 250 pixels).
/usr/bin/env python3 - figs $names <<'PY' || fail "figure images"
import struct, sys, zlib
folder, names = sys.argv[1], sys.argv[2:]
expected = {"fig16_lineup": (1600, 400), "fig21_roll_sequence": None,
            "fig24_heavy_sequence": (8 * 260 + 7 * 4, 260), "fig25_medium_sequence": (8 * 260 + 7 * 4, 260),
            "fig26_small_sequence": (8 * 260 + 7 * 4, 260)}
def png(path):
    b = open(path, "rb").read()
    assert b[:8] == b"\x89PNG\r\n\x1a\n", path
    w, h, depth, color = struct.unpack(">IIBB", b[16:26])
    at, idat = 8, b""
    while at < len(b):
        n, kind = struct.unpack(">I4s", b[at:at + 8])
        if kind == b"IDAT":
            idat += b[at + 8:at + 8 + n]
        at += 12 + n
    raw = zlib.decompress(idat)
    return w, h, raw
for n in names:
    w, h, raw = png(f"{folder}/{n}.png")
    want = expected.get(n, "chart")
    if want == "chart":
        assert w >= 500 and h >= 250, (n, w, h)
    elif want is not None:
        assert (w, h) == want, (n, w, h, want)
    # Non-blank: the bytes vary (a blank image compresses to a handful of distinct values).
    assert len(set(raw[::97])) > 20, (n, "looks blank")
PY
# The flight sequences show the wingbeat at eight phases, not one pose eight times: with the
# even split of 1.5 s they had before, the first runs' S1's panels (20 Hz, 42 steps of 5 ms)
# were five poses, the small qualifier 22029's (14.3 Hz) one pose, and H1's (1.6 Hz, 10 steps
# of 20 ms) near pairs. Their spacing is in each PNG's
# provenance; the run is medium, so the heavy and small subjects are the shipped H1 and S1.
$PY - figs "$ROOT/assets" <<'PY' || fail "the sequences do not show the wingbeat"
import json, re, struct, sys
folder, assets = sys.argv[1], sys.argv[2]
def render_tag(path):
    b = open(path, "rb").read()
    at = 8
    while at < len(b):
        n, kind = struct.unpack(">I4s", b[at:at + 8])
        if kind == b"tEXt" and b[at + 8:at + 8 + n].startswith(b"flyer_render\0"):
            return b[at + 8:at + 8 + n].decode()
        at += 12 + n
for fig, species, genome in (("fig24_heavy_sequence", "heavy", "H1"),
                             ("fig26_small_sequence", "small", "S1")):
    every = int(re.search(r"every (\d+) steps", render_tag(f"{folder}/{fig}.png")).group(1))
    period = json.load(open(f"{assets}/creatures/{species}/{genome}.json"))["cycle_period"]
    dt = json.load(open(f"{assets}/species/{species}.json"))["time_step_s"]
    phases = sorted((j * every * dt / period) % 1.0 for j in range(8))
    gap = min([b - a for a, b in zip(phases, phases[1:])] + [phases[0] + 1 - phases[-1]])
    assert gap >= 0.07, (fig, every, period, gap)
PY
[ -s figs/data/creatures.csv ] || fail "no data CSVs beside the figures"
# Every chart holds data: tools/figures.py counts the points each of its axes draws (lines,
# markers, bars, areas) into data/drawn.json; a chart of axes alone counts 0.
$PY - figs/data/drawn.json <<'PY' || fail "a chart draws no data: $(cat figs/data/drawn.json)"
import json, sys
drawn = json.load(open(sys.argv[1]))
charts = ["fig08_coefficients", "fig10_power_curve", "fig11_vobs_vmp", "fig14_fitness",
          "fig15_errors", "fig17_controllers", "fig18_pitch_trajectories", "fig19_pitch_profiles",
          "fig20_pitch_paths", "fig22_roll_paths", "fig23_strouhal"]
assert sorted(drawn) == sorted(charts), sorted(drawn)
empty = [(c, i) for c in charts for i, n in enumerate(drawn[c]) if n == 0]
assert drawn and not empty, empty
PY
ls -a figs | grep -q '\.tmp\.' && fail "temporary files left in figs"
# Figs. 14 and 15 draw each run in its own colour, a species' seeds in shades of its colour.
real_python=python3
[ -x /usr/bin/python3 ] && real_python=/usr/bin/python3  # the one flyer takes, with matplotlib
$real_python - "$ROOT/tools" <<'PY' || fail "two runs of one species share a colour"
import sys
sys.path.insert(0, sys.argv[1])
import figures
paths = ["d/stats_1_medium.csv", "d/stats_2_medium.csv", "d/stats_3_heavy.csv", "d/stats_4_heavy.csv"]
colors = figures.run_colors(paths)
assert len(set(colors.values())) == 4, colors
assert colors[paths[0]] == figures.COLORS["medium"] and colors[paths[2]] == figures.COLORS["heavy"], colors
PY

# A given genome stands in for its species in every figure (and is the disturbances' subject);
# the run's medium creatures are picked by the shipping rule (here over 1 s and 2 s flights).
# The given one is the first runs' H2, without its name, so that it goes by its file's (as the
# run's qualifier files do). This call draws the figures at the converged default, which
# leaves the pick alone (qualify's rule, its own steps).
# Its tools/figures.py fails after drawing (a Python that runs everything, then says figures.py
# broke): an internal failure, exit 1, naming where the data it drew from is kept; the
# renderer's images and the data stay, and everything checked below is theirs.
$PY -c 'import json, sys; g = json.load(open(sys.argv[1])); del g["name"]; json.dump(g, open("H2.json", "w"))' \
  "$GENOMES/first_runs_H2.json"
cat >python_failing_figures <<SH
#!/bin/bash
$real_python "\$@" || exit
for a in "\$@"; do case "\$a" in *figures.py) echo "Traceback: figures.py broke" >&2; exit 1 ;; esac; done
SH
chmod +x python_failing_figures
FLYER_PYTHON="$PWD/python_failing_figures" expect_status 1 "$FLYER" figures --runs run \
  --out figs2 --creatures H2.json --top 2 --qualified --candidates 8 --seconds 1 \
  --cruise-seconds 2 --threads 2 --quiet
contains err.txt "flyer figures: internal error: tools/figures.py failed (exit 1); the data is in figs2/data"
ls -a figs2 figs2/data | grep -q '\.tmp' && fail "temporary files left in figs2"
$PY - <<'PY' || fail "figures with --creatures and --qualified: $(cat figs2/data/creatures.csv)"
import csv, json
rows = list(csv.DictReader(open("figs2/data/creatures.csv")))
names = [(r["name"], r["species"]) for r in rows]
assert names[-1] == ("H2", "heavy") and all(s == "medium" for n, s in names[:-1]), names
assert 1 <= len(names) - 1 <= 2, names
assert json.load(open("figs2/data/figures.json"))["subject"] == "H2"
PY
# The images name it too (the line-up's labels and the strips' tags), not "creature".
for f in fig21_roll_sequence fig24_heavy_sequence; do
  $PY - "figs2/$f.png" <<'PY' || fail "figs2/$f.png does not name H2"
import struct, sys
b = open(sys.argv[1], "rb").read()
at, tags = 8, {}
while at < len(b):
    n, kind = struct.unpack(">I4s", b[at:at + 8])
    if kind == b"tEXt":
        key, _, value = b[at + 8:at + 8 + n].partition(b"\0")
        tags[key] = value
    at += 12 + n
assert tags[b"flyer_creature"] == b"H2", tags
PY
done
/usr/bin/env python3 -c "
import struct; b = open('figs2/fig16_lineup.png', 'rb').read(); w, h = struct.unpack('>II', b[16:24])
assert w == 1600 and 800 < h < 1200, (w, h)  # two rows of 400 and a gap" ||
  fail "the line-up does not hold a heavy and a medium row"
# Each medium creature of figs2 qualifies on its own under the same rule.
expect_status 0 "$FLYER" best run --top 2 --qualified --candidates 8 --seconds 1 \
  --cruise-seconds 2 --threads 2 --json
[ "$(json_get out.txt 'len(j)')" = "$(($(wc -l <figs2/data/creatures.csv) - 2))" ] ||
  fail "figures picked other creatures than best --qualified"

# Bad input: not a run directory, no matplotlib.
mkdir notarun
expect_one_line_error "$FLYER" figures --runs notarun --out figs2
FLYER_PYTHON=false expect_one_line_error "$FLYER" figures --runs run --out figs3
contains err.txt "matplotlib"
[ -e figs3 ] && fail "figures without matplotlib left a folder"
echo ok
