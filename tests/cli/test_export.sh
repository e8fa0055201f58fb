source "$(dirname "$0")/lib.sh"
# A shipped creature's flight read in Python (tools/flyer_rec.py) and from `flyer export --npz`
# gives the numbers `flyer export --csv` prints; damaged files raise a clear error.
NUMPY_PY=/usr/bin/python3  # Debian's, with python3-numpy (tools/bootstrap.sh)
$NUMPY_PY -c "import numpy" 2>/dev/null || fail "no numpy for $NUMPY_PY (tools/bootstrap.sh installs python3-numpy)"
expect_status 0 "$FLYER" simulate "$GENOMES/first_runs_S1.json" --seconds 2 --out s1.rec
expect_status 0 "$FLYER" export s1.rec --csv s1.csv --npz s1.npz
contains out.txt "s1.npz: "
# The CSV on standard output stays a CSV when other outputs are written beside it.
expect_status 0 "$FLYER" export s1.rec --csv - --npz s1b.npz
cmp -s out.txt s1.csv || fail "export --csv - with --npz: standard output is not the CSV"
contains err.txt "s1b.npz: "
$NUMPY_PY - "$ROOT/tools" <<'PY' || fail "flyer_rec.py, the .npz and the CSV disagree"
import csv, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import flyer_rec
r = flyer_rec.read("s1.rec")
z = flyer_rec.load_npz("s1.npz")
assert set(r) == set(z), (sorted(r), sorted(z))
for k in r:
    if k == "metadata":
        assert r[k] == z[k]
    else:
        assert r[k].dtype == z[k].dtype and r[k].shape == z[k].shape, k
        assert np.array_equal(r[k], z[k]), k
rows = list(csv.DictReader(open("s1.csv")))
F = len(r["time"])
assert len(rows) == F, (len(rows), F)
col = lambda name: np.array([float(row[name]) for row in rows])
def close(a, b, what, tol=1e-6):
    err = np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))
    assert err < tol, (what, err)
close(r["time"], col("time_s"), "time")
for i, axis in enumerate("xyz"):
    close(r["com"][:, i], col(f"com_{axis}_m"), "com")
    close(r["com_velocity"][:, i], col(f"com_v{axis}_m_s"), "velocity")
meta = r["metadata"]
for side, key in (("right", "r"), ("left", "l")):
    tip = meta["tips"][side]
    p = flyer_rec.point(r, tip["body"], tip["point"])
    for i, axis in enumerate("xyz"):
        close(p[:, i], col(f"tip_{key}_{axis}_m"), f"{side} wingtip", 1e-5)
for j, name in enumerate(meta["dofs"]):
    close(np.degrees(r["joint_angle"][:, j].astype(np.float64)), col(f"{name}_deg"), name, 1e-5)
    close(r["joint_torque"][:, j], col(f"{name}_torque_n_m"), name + " torque")
assert r["body_position"].shape[1] == len(meta["bodies"])
assert r["membrane_vertices"].shape[1:] == (len(meta["membrane_owners"]), 3, 3)
print("arrays", F, "frames")
PY
# The report viewer's flight script: its samples decode (12-bit packing) to the recording's
# poses (glTF axes) within their quantisation; 45 s of S1 would stay under 2 MB.
expect_status 0 "$FLYER" export s1.rec --viewer s1.js
$NUMPY_PY - "$ROOT/tools" <<'PY' || fail "the viewer's flight script disagrees with the recording"
import base64, json, re, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import flyer_rec
r = flyer_rec.read("s1.rec")
text = open("s1.js").read()
body = json.loads(re.search(r"\] = (\{.*\});\s*$", text, re.S).group(1))
meta = body["meta"]
B, F = len(meta["bodies"]), meta["frames"]
com = np.frombuffer(base64.b64decode(body["com"]), "<f4").reshape(F, 3)
raw = np.frombuffer(base64.b64decode(body["poses"]), np.uint8).reshape(-1, 3).astype(np.int32)
values = np.empty(2 * len(raw), np.int32)
values[0::2] = raw[:, 0] | ((raw[:, 1] & 15) << 8)
values[1::2] = (raw[:, 1] >> 4) | (raw[:, 2] << 4)
values = (values - 2048).reshape(F, B, 6)
duration = r["time"][-1]
assert F == int(np.floor(duration / meta["dt"] + 1e-9)) + 1, (F, duration, meta["dt"])
gl = lambda v: np.stack([v[..., 0], v[..., 2], -v[..., 1]], -1)  # flyer axes to glTF's
assert np.allclose(com[0], gl(r["com"][0]), atol=1e-5)
offsets = values[0, :, 0:3] * meta["offset_scale"]
want = gl(r["body_position"][0].astype(np.float64) - r["com"][0])
assert np.max(np.abs(offsets - want)) <= meta["offset_scale"], np.max(np.abs(offsets - want))
q = r["body_quaternion"][0].astype(np.float64)
q = q * np.where(q[:, :1] < 0, -1, 1)
assert np.max(np.abs(values[0, :, 3:6] / 2047 - gl(q[:, 1:4]))) <= 1 / 2047
samples = len(body["com"]) + len(body["poses"])  # the part that grows with the flight
for_45_s = len(text) - samples + samples * 45 / duration
assert for_45_s < 2e6, for_45_s
print("viewer script", len(text), "bytes,", round(for_45_s), "for 45 s")
PY
# Damaged recordings: a clear error in Python, and exit 2 from flyer.
head -c 5000 s1.rec >cut.rec
cp s1.rec flipped.rec
printf '\x55' | dd of=flipped.rec bs=1 seek=3000 conv=notrunc status=none
cp s1.rec v2.rec
printf '\x02' | dd of=v2.rec bs=1 seek=8 conv=notrunc status=none  # the version field
$NUMPY_PY - "$ROOT/tools" <<'PY' || fail "flyer_rec.py accepted a damaged recording"
import sys
sys.path.insert(0, sys.argv[1])
import flyer_rec
for name, words in (("cut.rec", "truncated"), ("flipped.rec", "checksum mismatch"),
                    ("v2.rec", "recording version 2"), ("s1.csv", "not a flyer recording")):
    try:
        flyer_rec.read(name)
    except flyer_rec.RecordingError as e:
        assert name in str(e) and words in str(e), str(e)
    else:
        raise SystemExit(name + " was read")
PY
$NUMPY_PY "$ROOT/tools/flyer_rec.py" cut.rec >out.txt 2>err.txt && fail "flyer_rec.py exit 0 on a cut file"
contains err.txt "truncated"
for f in cut.rec flipped.rec v2.rec; do
  expect_one_line_error "$FLYER" export "$f" --npz bad.npz
done
contains err.txt "v2.rec"
expect_one_line_error "$FLYER" export s1.rec
contains err.txt "--csv, --npz, --gltf or --viewer: required"
expect_one_line_error "$FLYER" export s1.rec --npz nowhere/x.npz
ls -a | grep -q '^bad\.\|\.tmp\.' && fail "a refused export left a file: $(ls -a)"
echo ok
