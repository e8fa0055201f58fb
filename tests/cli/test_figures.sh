source "$(dirname "$0")/lib.sh"
export LP_NUM_THREADS=2
# A small real run, then every figure from it.
expect_status 0 "$FLYER" evolve --species medium --population 25 --generations 2 --eval-seconds 5 \
  --seed 3 --threads 2 --out run
expect_status 0 "$FLYER" figures --runs run --out figs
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
[ -s figs/data/creatures.csv ] || fail "no data CSVs beside the figures"
ls -a figs | grep -q '\.tmp\.' && fail "temporary files left in figs"

# Bad input: not a run directory, no matplotlib.
mkdir notarun
expect_one_line_error "$FLYER" figures --runs notarun --out figs2
FLYER_PYTHON=false expect_one_line_error "$FLYER" figures --runs run --out figs3
contains err.txt "matplotlib"
[ -e figs3 ] && fail "figures without matplotlib left a folder"
echo ok
