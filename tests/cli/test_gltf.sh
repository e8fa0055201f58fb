source "$(dirname "$0")/lib.sh"
# flyer export --gltf: the Khronos validator finds no error, Blender imports an object per
# body with every keyframe, and the central (root) body's last keyframe is the recording's.
NUMPY_PY=/usr/bin/python3
validator="$ROOT/tools/npm/validate.js"
[ -d "$ROOT/tools/npm/node_modules/gltf-validator" ] || fail "no glTF validator: run tools/bootstrap.sh"
command -v blender >/dev/null || fail "no blender: run tools/bootstrap.sh"
expect_status 0 "$FLYER" simulate "$GENOMES/first_runs_M1.json" --seconds 2 --out m1.rec
expect_status 0 "$FLYER" export m1.rec --gltf m1.glb
contains out.txt "m1.glb: 11 bodies, 201 keyframes"
node "$validator" m1.glb >val.txt 2>&1 || fail "validator: $(cat val.txt)"
grep -q ": 0 errors, 0 warnings" val.txt || fail "validator: $(cat val.txt)"
# The file's own structure and numbers, against the recording (tools/flyer_rec.py).
$NUMPY_PY - "$ROOT/tools" <<'PY' || fail "the glTF's nodes or keyframes disagree with the recording"
import json, struct, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import flyer_rec
r = flyer_rec.read("m1.rec")
b = open("m1.glb", "rb").read()
magic, version, length = struct.unpack_from("<III", b, 0)
assert magic == 0x46546C67 and version == 2 and length == len(b)
n, kind = struct.unpack_from("<II", b, 12)
g = json.loads(b[20:20 + n])
bin_at = 20 + n + 8
def accessor(i):
    a = g["accessors"][i]
    v = g["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[a["type"]]
    return np.frombuffer(b, "<f4", a["count"] * width, bin_at + v["byteOffset"]).reshape(a["count"], width)
bodies = [x["name"] for x in r["metadata"]["bodies"]]
F = len(r["time"])
assert [x["name"] for x in g["nodes"]] == bodies + ["membranes"], g["nodes"]
anim = g["animations"][0]
assert len(anim["channels"]) == 2 * len(bodies)
times = accessor(anim["samplers"][0]["input"])[:, 0]
assert len(times) == F and np.array_equal(times, r["time"].astype(np.float32))
root = g["scenes"][0]["nodes"][0]
for c in anim["channels"]:
    if c["target"]["node"] == root and c["target"]["path"] == "translation":
        last = accessor(anim["samplers"][c["sampler"]]["output"])[-1].astype(np.float64)
x, y, z = r["body_position"][-1, 0].astype(np.float64)
err = np.max(np.abs(last - np.array([x, z, -y])))
assert err <= 1e-6, err
wing = np.concatenate([r["membrane_vertices"][-1].reshape(-1, 3), r["tail_vertices"][-1]])
json.dump({"bodies": bodies, "keyframes": F, "last_time_s": float(r["time"][-1]),
           "last_position_m": [float(x), float(y), float(z)],
           "last_membrane_vertices_m": wing.astype(float).tolist()}, open("expected.json", "w"))
print("root node last keyframe within", err)
PY
blender -b --python "$ROOT/tests/cli/gltf_blender.py" -- m1.glb expected.json >blender.txt 2>&1
grep -q "BLENDER OK" blender.txt || fail "blender: $(grep -E 'BLENDER|Error' blender.txt | head -5)"
# A damaged file fails the validator (it is not a check that cannot fail).
head -c 20000 m1.glb >cut.glb
node "$validator" cut.glb >val.txt 2>&1 && fail "the validator passed a cut file: $(cat val.txt)"

# Bad input: one line, exit 2, nothing left behind.
head -c 3000 m1.rec >cut.rec
expect_one_line_error "$FLYER" export cut.rec --gltf bad.glb
expect_one_line_error "$FLYER" export m1.rec --gltf nowhere/x.glb
ls -a | grep -q '^bad\.\|\.tmp\.' && fail "a refused export left a file: $(ls -a)"
grep "BLENDER OK" blender.txt
echo ok
