"""flyer flight recordings (.rec, docs/FORMATS.md) as numpy arrays; numpy only.

    import flyer_rec
    r = flyer_rec.read("flight.rec")        # or flyer_rec.load_npz("flight.npz")
    print(r["time"][-1], r["com"][-1], r["metadata"]["creature"]["name"])

Arrays (F frames, B bodies, N membranes, D degrees of freedom):
  time (F,) s; com (F, 3) m and com_velocity (F, 3) m/s, the whole creature's centre of mass;
  body_position (F, B, 3) m, body_quaternion (F, B, 4) w x y z; membrane_vertices (F, N, 3, 3)
  m; tail_vertices (F, 3, 3) m (apex, right, left; (F, 0, 3) without a tail); joint_angle (F, D)
  rad from neutral; joint_torque (F, D) N m; aero_force (F, B, 3) N. "metadata" is the parsed
  metadata block (bodies, dofs, tips, genome, options, summary, events).

A file that is truncated, of another version or whose checksum does not match raises
RecordingError naming the file. Run as a script, it prints a summary of each file given.
"""

import json
import struct
import sys

import numpy as np

MAGIC = b"FLYERREC"
VERSION = 1
HEADER = struct.Struct("<8s7I")  # magic, version, M, F, B, N, D, T; then a reserved u32
HEADER_BYTES = 40
FNV_OFFSET = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3


class RecordingError(ValueError):
    """A recording that cannot be read: the message names the file and what is wrong."""


def fnv1a64(data):
    """64-bit FNV-1a of bytes, as flyer computes it (core/hash.h)."""
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def frame_dtype(bodies, membranes, dofs, tail):
    """The numpy dtype of one frame: the table "Each frame, in order" of docs/FORMATS.md."""
    return np.dtype([
        ("time", "<f8"), ("com", "<f8", (3,)), ("com_velocity", "<f8", (3,)),
        ("pose", "<f4", (bodies, 7)), ("membrane_vertices", "<f4", (membranes, 3, 3)),
        ("tail_vertices", "<f4", (tail, 3)), ("joint_angle", "<f4", (dofs,)),
        ("joint_torque", "<f4", (dofs,)), ("aero_force", "<f4", (bodies, 3)),
    ])


def parse(data, name="recording"):
    """The arrays of a recording held in `data` (bytes); `name` is used in errors."""
    if len(data) < HEADER_BYTES + 8:
        raise RecordingError(f"{name}: truncated ({len(data)} bytes, not even a header)")
    magic, version, m, f, b, n, d, t = HEADER.unpack_from(data, 0)
    if magic != MAGIC:
        raise RecordingError(f"{name}: not a flyer recording (no FLYERREC magic)")
    if version != VERSION:
        raise RecordingError(f"{name}: recording version {version}, this reader knows {VERSION}")
    if t not in (0, 3):
        raise RecordingError(f"{name}: {t} tail vertices in the header, expected 0 or 3")
    dtype = frame_dtype(b, n, d, t)
    expected = HEADER_BYTES + m + f * dtype.itemsize + 8
    if len(data) != expected:
        raise RecordingError(
            f"{name}: truncated or padded: {len(data)} bytes, the header says {expected}")
    (stored,) = struct.unpack_from("<Q", data, len(data) - 8)
    if fnv1a64(memoryview(data)[: len(data) - 8]) != stored:
        raise RecordingError(f"{name}: checksum mismatch (the file is damaged)")
    try:
        metadata = json.loads(bytes(data[HEADER_BYTES:HEADER_BYTES + m]).decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise RecordingError(f"{name}: the metadata is not JSON ({e})") from None
    if len(metadata.get("bodies", [])) != b or len(metadata.get("dofs", [])) != d:
        raise RecordingError(f"{name}: the metadata's bodies or dofs disagree with the header")
    frames = np.frombuffer(data, dtype=dtype, count=f, offset=HEADER_BYTES + m)
    pose = frames["pose"]
    return {
        "metadata": metadata,
        "time": frames["time"].copy(),
        "com": frames["com"].copy(),
        "com_velocity": frames["com_velocity"].copy(),
        "body_position": np.ascontiguousarray(pose[:, :, 0:3]),
        "body_quaternion": np.ascontiguousarray(pose[:, :, 3:7]),
        "membrane_vertices": frames["membrane_vertices"].copy(),
        "tail_vertices": frames["tail_vertices"].copy(),
        "joint_angle": frames["joint_angle"].copy(),
        "joint_torque": frames["joint_torque"].copy(),
        "aero_force": frames["aero_force"].copy(),
    }


def read(path):
    """The arrays of the recording at `path` (see the module's text)."""
    with open(path, "rb") as fh:
        data = fh.read()
    return parse(data, str(path))


def load_npz(path):
    """The same arrays from `flyer export FLIGHT.rec --npz OUT.npz`."""
    with np.load(path, allow_pickle=False) as z:
        out = {k: z[k] for k in z.files if k != "metadata_json"}
        out["metadata"] = json.loads(bytes(z["metadata_json"]).decode("utf-8"))
    return out


def rotate(q, v):
    """Rotates vectors v (..., 3) by unit quaternions q (..., 4) w x y z."""
    w, u = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def point(rec, body, local):
    """World positions (F, 3) of a point fixed in body `body` at `local` (its frame, m)."""
    q = rec["body_quaternion"][:, body].astype(np.float64)
    p = rec["body_position"][:, body].astype(np.float64)
    return p + rotate(q, np.broadcast_to(np.asarray(local, dtype=np.float64), p.shape))


def main(paths):
    for p in paths:
        try:
            r = read(p)
        except (OSError, RecordingError) as e:
            print(e, file=sys.stderr)
            return 2
        c = r["metadata"]["creature"]
        print(f"{p}: {c['name']} ({c['species']}), {len(r['time'])} frames, "
              f"{r['time'][-1]:.3f} s, {r['body_position'].shape[1]} bodies, "
              f"{r['joint_angle'].shape[1]} dofs")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
