#!/usr/bin/env python3
"""Each wing segment's share of a flight's lift and thrust, from a recording's aerodynamic
forces (the article's claim that most creatures make their primary lift and thrust with the
segment nearest the wing root, the root's dihedral joint driving it).

    /usr/bin/python3 tools/segment_forces.py [--skip S] FLIGHT.rec...

Per flight, after --skip seconds (default 3: the launch transient): for segment k (R_k and
L_k together, k = 1 at the root) the mean of its aerodynamic force's vertical component
(lift) and of its component along the horizontal flight direction (thrust, negative where it
drags), each as a share of the sum over the wing's segments (and the body's, for thrust).
Prints one Markdown row per flight."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402

import flyer_rec  # noqa: E402


def shares(path, skip):
    r = flyer_rec.read(path)
    names = [b["name"] for b in r["metadata"]["bodies"]]
    keep = r["time"] >= skip
    f = r["aero_force"][keep]  # (F, B, 3)
    v = r["com_velocity"][keep].copy()
    v[:, 2] = 0.0
    v /= np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-9)
    lift = f[:, :, 2].mean(axis=0)  # (B,)
    thrust = np.einsum("fbk,fk->fb", f, v).mean(axis=0)
    segments = sorted({int(n[1:]) for n in names if n[0] in "RL" and n[1:].isdigit()})
    seg_lift = np.array([sum(lift[i] for i, n in enumerate(names) if n in (f"R{k}", f"L{k}"))
                         for k in segments])
    seg_thrust = np.array([sum(thrust[i] for i, n in enumerate(names) if n in (f"R{k}", f"L{k}"))
                           for k in segments])
    name = r["metadata"].get("creature", {}).get("name") or os.path.basename(path)
    return name, segments, seg_lift / seg_lift.sum(), seg_thrust, thrust[names.index("body")]


def main(argv):
    skip = 3.0
    if argv[:1] == ["--skip"]:
        skip, argv = float(argv[1]), argv[2:]
    print("| creature | segments | lift share by segment, root first | most lift | thrust by segment (N), root first | most thrust |")
    print("|---|---|---|---|---|---|")
    for path in argv:
        name, segs, lift, thrust, _ = shares(path, skip)
        print(f"| {name} | {len(segs)} | " + ", ".join(f"{x:.2f}" for x in lift) +
              f" | {segs[int(np.argmax(lift))]} | " + ", ".join(f"{x:+.2f}" for x in thrust) +
              f" | {segs[int(np.argmax(thrust))]} |")


if __name__ == "__main__":
    main(sys.argv[1:])
