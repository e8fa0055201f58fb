#!/usr/bin/env python3
"""Draws the charts of `flyer figures` from the CSV files it wrote in FIG_DIR/data, and a PDF
beside every PNG (the renderer's images included). Each file is written under a temporary
name and renamed, so a failure leaves no partial figure.

usage: tools/figures.py FIG_DIR [--only fig14,fig15]   (--only: those charts, PNG only)"""
import csv
import glob
import json
import math
import os
import signal
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = {"small": "tab:green", "medium": "tab:orange", "heavy": "tab:purple"}
# A species' second and later runs (a second seed) in darker shades of its colour.
SHADES = {"small": ("tab:green", "#0b5e0b", "#7fd67f"), "medium": ("tab:orange", "#8c4a00", "#ffc27f"),
          "heavy": ("tab:purple", "#4b2566", "#c9a3e0")}


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def col(data, name):
    return [float(r[name]) for r in data if r[name] != ""]


EXTENSIONS = ("png", "pdf")


def drawn_points(fig):
    """The data points each axes of `fig` draws: line vertices, scatter offsets, bars and
    filled areas (what a chart of axes alone would not have)."""
    counts = []
    for ax in fig.axes:
        n = sum(len(line.get_xdata()) for line in ax.get_lines())
        n += sum(len(c.get_offsets()) for c in ax.collections if hasattr(c, "get_offsets"))
        n += len(ax.patches)
        counts.append(int(n))
    return counts


def record_drawn(out, name, fig):
    """Adds the chart's drawn_points to FIG_DIR/data/drawn.json (read by the tests)."""
    path = os.path.join(out, "data", "drawn.json")
    drawn = json.load(open(path)) if os.path.exists(path) else {}
    drawn[name] = drawn_points(fig)
    tmp = os.path.join(out, "data", ".drawn.json.tmp")
    try:
        with open(tmp, "w") as f:
            json.dump(drawn, f, indent=1, sort_keys=True)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def save(fig, out, name):
    record_drawn(out, name, fig)
    for ext in EXTENSIONS:
        final = os.path.join(out, f"{name}.{ext}")
        tmp = os.path.join(out, f".{name}.tmp.{ext}")
        try:
            fig.savefig(tmp, dpi=150, bbox_inches="tight")
            os.replace(tmp, final)
        finally:  # interrupted (SIGINT, SIGTERM) or failed: no partial file stays
            if os.path.exists(tmp):
                os.remove(tmp)
    plt.close(fig)


def image_pdf(out, name):
    """A PDF holding the renderer's PNG at its own size."""
    img = plt.imread(os.path.join(out, f"{name}.png"))
    h, w = img.shape[:2]
    fig = plt.figure(figsize=(w / 150, h / 150), dpi=150)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.imshow(img)
    ax.axis("off")
    tmp = os.path.join(out, f".{name}.tmp.pdf")
    try:
        fig.savefig(tmp, dpi=150)
        os.replace(tmp, os.path.join(out, f"{name}.pdf"))
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    plt.close(fig)


def fig08(out, data):
    d = rows(f"{data}/coefficients.csv")
    a = col(d, "alpha_deg")
    fig, (l, r) = plt.subplots(1, 2, figsize=(10, 4))
    for key in [k for k in d[0] if k.startswith("cl_ar")]:
        ar = key[5:]
        l.plot(a, col(d, key), label=f"AR {ar}")
        r.plot(a, col(d, "cd_ar" + ar), label=f"AR {ar}")
    l.set(xlabel="angle of attack α (deg)", ylabel="lift coefficient $C_L$", title="Lift")
    r.set(xlabel="angle of attack α (deg)", ylabel="drag coefficient $C_D$", title="Drag")
    for ax in (l, r):
        ax.grid(alpha=0.3)
        ax.legend()
        ax.set_xlim(-180, 180)
    save(fig, out, "fig08_coefficients")


def fig10(out, data):
    d = rows(f"{data}/power_curve.csv")
    meta = json.load(open(f"{data}/power_curve.json"))
    fig, (l, r) = plt.subplots(1, 2, figsize=(10, 4))
    v = [0.15 + 0.01 * i for i in range(200)]
    p = [1 / (2 * x) + x ** 3 / 2 for x in v]
    vmp, vmc = 3 ** -0.25, 1.0
    l.plot(v, p, label="P = 1/(2V) + V³/2")
    l.plot([0, 2.0], [0, 2.0 * (1 / 2 + 1 / 2)], "--", label="tangent from the origin")
    l.axvline(vmp, color="tab:green", ls=":", label=f"$V_{{mp}}$ = {vmp:.3f}")
    l.axvline(vmc, color="tab:red", ls=":", label="$V_{mc}$ = 1")
    l.set(xlabel="speed V (nondimensional)", ylabel="power P (nondimensional)", ylim=(0, 4),
          title="Nondimensional power curve")
    s = col(d, "speed_m_s")
    for name, label in (("induced_w", "induced"), ("parasite_w", "parasite"), ("total_w", "total")):
        r.plot(s, col(d, name), label=label)
    r.axvline(meta["v_mp_m_s"], color="tab:green", ls=":", label=f"$V_{{mp}}$ {meta['v_mp_m_s']:.1f} m/s")
    r.axvline(meta["v_mc_m_s"], color="tab:red", ls=":", label=f"$V_{{mc}}$ {meta['v_mc_m_s']:.1f} m/s")
    total = col(d, "total_w")
    r.set(xlabel="speed (m/s)", ylabel="mechanical power (W)", ylim=(0, 4 * min(total)),
          title=f"Power curve of {meta['name']}")
    for ax in (l, r):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, "fig10_power_curve")


def fig11(out, data):
    birds = rows(f"{data}/birds.csv")
    ours = rows(f"{data}/creatures.csv")
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.scatter([math.log10(float(b["mass_kg"])) for b in birds], col(birds, "v_obs_over_v_mp"),
               s=14, color="grey", label="birds (Pennycuick)")
    xs = [-2.0, 2.0]
    ax.plot(xs, [0.9868 - 0.2706 * x for x in xs], "k--", label="$V_{obs}/V_{mp}$ = 0.9868 − 0.2706 log m")
    for species in ("small", "medium", "heavy"):
        c = [r for r in ours if r["species"] == species]
        if c:
            ax.scatter([math.log10(float(r["mass_kg"])) for r in c],
                       [float(r["average_speed_m_s"]) / float(r["v_mp_m_s"]) for r in c],
                       s=40, marker="^", color=COLORS[species], label=f"our {species} creatures")
    ax.set(xlabel="log$_{10}$ mass (kg)", ylabel="$V_{obs}$ / $V_{mp}$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out, "fig11_vobs_vmp")


def stats_files(data):
    return sorted(glob.glob(f"{data}/stats_*.csv"))


def label_of(path):
    return os.path.basename(path)[6:-4].split("_", 1)[1] + " run " + os.path.basename(path)[6:-4].split("_", 1)[0]


def run_colors(paths):
    """One colour per run: the species' colour, a shade of it for each further run."""
    seen, colors = {}, {}
    for path in paths:
        species = label_of(path).split(" ")[0]
        shades = SHADES.get(species, ("k",))
        colors[path] = shades[seen.get(species, 0) % len(shades)]
        seen[species] = seen.get(species, 0) + 1
    return colors


def fig14(out, data):
    fig, (l, r) = plt.subplots(1, 2, figsize=(11, 4))
    paths = stats_files(data)
    colors = run_colors(paths)
    for path in paths:
        d = rows(path)
        g = col(d, "generation")
        name = label_of(path)
        color = colors[path]  # one colour per run, one line style per series
        l.plot(g, col(d, "best_fitness"), color=color, label=f"{name}: best")
        l.plot(g, col(d, "mean_fitness"), "--", color=color, alpha=0.7, label=f"{name}: mean")
        for key, style in (("mean_speed_ratio", "-"), ("mean_equilibrium", "--"), ("mean_moment", ":"),
                           ("mean_torque", "-.")):
            r.plot(g, col(d, key), style, color=color, label=f"{name}: {key[5:]}")
    l.set(xlabel="generation", ylabel="fitness $f_{tot}$", title="Fitness by generation")
    r.set(xlabel="generation", ylabel="population mean (dimensionless)", title="Sub-scores")
    for ax in (l, r):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    save(fig, out, "fig14_fitness")


def fig15(out, data):
    fig, ax = plt.subplots(figsize=(7, 4))
    paths = stats_files(data)
    colors = run_colors(paths)
    for path in paths:
        d = rows(path)
        g = col(d, "generation")
        name = label_of(path)
        ax.plot(g, col(d, "morph_errors"), color=colors[path], label=f"{name}: morphological errors")
        ax.plot(g, col(d, "clapping"), "--", color=colors[path], label=f"{name}: clapping")
    ax.set(xlabel="generation", ylabel="creatures per generation (count)",
           title="Morphological errors and clapping")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out, "fig15_errors")


def fig17(out, data):
    d = rows(f"{data}/controllers.csv")
    t = col(d, "time_s")
    fig, ax = plt.subplots(figsize=(7, 4))
    for key in [k for k in d[0] if k != "time_s"]:
        ax.plot(t, col(d, key), label=key[:-4])
    ax.set(xlabel="time (s)", ylabel="target joint angle from neutral (deg)",
           title="Controller outputs over four cycles (right wing)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    save(fig, out, "fig17_controllers")


def pitch_data(data):
    return {name: rows(f"{data}/{name}.csv") for name in ("pitch_up", "pitch_down")}


def fig18(out, data):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, (name, d) in zip(axes, pitch_data(data).items()):
        d = d[:400]
        x0, z0 = float(d[0]["disturbed_com_x_m"]), float(d[0]["disturbed_com_z_m"])
        ax.plot([x - x0 for x in col(d, "disturbed_tip_r_x_m")], [z - z0 for z in col(d, "disturbed_tip_r_z_m")],
                lw=0.8, label="wingtip")
        ax.plot([x - x0 for x in col(d, "disturbed_com_x_m")], [z - z0 for z in col(d, "disturbed_com_z_m")],
                lw=2, label="centre of mass")
        ax.plot([x - x0 for x in col(d, "undisturbed_com_x_m")], [z - z0 for z in col(d, "undisturbed_com_z_m")],
                "k--", lw=1, label="centre of mass, undisturbed")
        ax.set(xlabel="forward distance from the impulse (m)", ylabel="height from the impulse (m)",
               title=f"{name.replace('_', ' ')}, gravity off, 400 steps")
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, "fig18_pitch_trajectories")


def fig19(out, data):
    fig, (l, r) = plt.subplots(1, 2, figsize=(11, 4))
    for name, d in pitch_data(data).items():
        steps = col(d, "step")
        l.plot(steps, col(d, "deviation_deg"), label=name.replace("_", " "))
        alt0 = float(d[0]["disturbed_altitude_m"])
        r.plot(steps, [100 * (a - alt0) for a in col(d, "disturbed_altitude_m")], label=name.replace("_", " "))
    d = pitch_data(data)["pitch_up"]
    alt0 = float(d[0]["undisturbed_altitude_m"])
    r.plot(col(d, "step"), [100 * (a - alt0) for a in col(d, "undisturbed_altitude_m")], "k--", label="undisturbed")
    l.set(xlabel="steps after the impulse", ylabel="pitch away from the undisturbed flight (deg)",
          title="Pitch response (gravity off)")
    r.set(xlabel="steps after the impulse", ylabel="altitude change (cm)", title="Altitude profile")
    for ax in (l, r):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, "fig19_pitch_profiles")


def fig20(out, data):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    pd = pitch_data(data)
    for name, d in pd.items():
        x0, z0 = float(d[0]["disturbed_com_x_m"]), float(d[0]["disturbed_com_z_m"])
        ax.plot([100 * (x - x0) for x in col(d, "disturbed_com_x_m")],
                [100 * (z - z0) for z in col(d, "disturbed_com_z_m")], label=name.replace("_", " "))
    d = pd["pitch_up"]
    x0, z0 = float(d[0]["undisturbed_com_x_m"]), float(d[0]["undisturbed_com_z_m"])
    ax.plot([100 * (x - x0) for x in col(d, "undisturbed_com_x_m")],
            [100 * (z - z0) for z in col(d, "undisturbed_com_z_m")], "k--", label="undisturbed")
    ax.set(xlabel="forward distance (cm)", ylabel="height (cm)",
           title="Paths of the centre of mass over 2000 steps (gravity off)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out, "fig20_pitch_paths")


def fig22(out, data):
    fig, (l, r) = plt.subplots(1, 2, figsize=(11, 4.5))
    experiments = {e["torque_n_m"]: e for e in json.load(open(f"{data}/experiments.json")) if e["axis"] == "roll"}
    files = sorted(glob.glob(f"{data}/roll_*.csv"), key=lambda p: float(os.path.basename(p)[5:-4]))
    for path in files:
        torque = float(os.path.basename(path)[5:-4])
        d = rows(path)
        path_kind = experiments.get(torque, {}).get("path", "?")
        label = f"{torque:g} N·m: {path_kind.replace('_', ' ')}"
        l.plot(col(d, "disturbed_com_x_m"), col(d, "disturbed_com_y_m"), label=label)
        r.plot([float(s) for s in col(d, "time_s")], col(d, "disturbed_altitude_m"), label=label)
    if files:
        d = rows(files[0])
        l.plot(col(d, "undisturbed_com_x_m"), col(d, "undisturbed_com_y_m"), "k--", label="undisturbed")
        r.plot(col(d, "time_s"), col(d, "undisturbed_altitude_m"), "k--", label="undisturbed")
    l.set(xlabel="x (m)", ylabel="y (m)", title="Paths after a roll impulse (top view)")
    l.set_aspect("equal", adjustable="datalim")
    r.set(xlabel="time after the impulse (s)", ylabel="altitude (m)", title="Altitude")
    for ax in (l, r):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, out, "fig22_roll_paths")


def fig23(out, data):
    ours = [r for r in rows(f"{data}/creatures.csv") if r["strouhal_number"] != ""]
    article = rows(f"{data}/article_creatures.csv")
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.axhspan(0.2, 0.4, color="tab:blue", alpha=0.12, label="cruising animals, 0.2 < St < 0.4")
    ax.scatter(range(len(article)), col(article, "strouhal_number"), marker="s", color="grey",
               label="the article's creatures")
    for i, r in enumerate(article):
        ax.annotate(r["name"], (i, float(r["strouhal_number"])), fontsize=7, xytext=(2, 3),
                    textcoords="offset points")
    base = len(article) + 1
    for i, r in enumerate(ours):
        ax.scatter(base + i, float(r["strouhal_number"]), marker="^", color=COLORS.get(r["species"], "k"),
                   label=f"our {r['species']} creatures" if r is next(o for o in ours if o["species"] == r["species"]) else None)
        ax.annotate(r["name"], (base + i, float(r["strouhal_number"])), fontsize=7, xytext=(2, 3),
                    textcoords="offset points")
    ax.set(xlabel="creature", ylabel="Strouhal number St = f A / U", ylim=(0, max(0.5, ax.get_ylim()[1])))
    ax.set_xticks([])
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8)
    save(fig, out, "fig23_strouhal")


def main():
    # SIGTERM as SIGINT: the exception unwinds through save()'s clean-up.
    signal.signal(signal.SIGTERM, lambda sig, frame: sys.exit(128 + sig))
    out = sys.argv[1]
    data = os.path.join(out, "data")
    charts = (fig08, fig10, fig11, fig14, fig15, fig17, fig18, fig19, fig20, fig22, fig23)
    if len(sys.argv) == 4 and sys.argv[2] == "--only":
        global EXTENSIONS
        EXTENSIONS = ("png",)
        wanted = sys.argv[3].split(",")
        for draw in charts:
            if draw.__name__ in wanted:
                draw(out, data)
        return
    for draw in charts:
        draw(out, data)
    for name in ("fig16_lineup", "fig21_roll_sequence", "fig24_heavy_sequence", "fig25_medium_sequence",
                 "fig26_small_sequence"):
        image_pdf(out, name)


if __name__ == "__main__":
    main()
