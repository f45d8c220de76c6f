#!/usr/bin/python3
"""Draws the figures of a `pushbelt validate` report from the case's CSV tables.

Usage: validation_plots.py KIND CASE_DIR     (KIND: psi, distribution, traction, play, efficiency, wear,
       block_shape, slip_control: the directory of `pushbelt experiment slip-control`)

Reads CASE_DIR/*.csv as `pushbelt validate` writes them (wear: the run's results.h5 that
CASE_DIR/source.txt names, with h5py) and writes CASE_DIR/KIND.png. Run with
/usr/bin/python3, the interpreter Debian's python3-matplotlib belongs to.
Exit status: 0 drawn, 2 bad arguments or tables, 3 no matplotlib.
"""
import csv
import os
import sys

RATIOS = ["low", "med", "od"]
RATIO_LABEL = {"low": "LOW (rg 0.45)", "med": "MED (rg 1)", "od": "OD (rg 2.25)"}


def fail(message, status):
    print("validation_plots.py: " + message, file=sys.stderr)
    sys.exit(status)


def read(path, required=True):
    if not os.path.exists(path):
        if required:
            fail("missing table " + path, 2)
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    """The number in a cell, or None for an empty one (a value a model has not got)."""
    v = row.get(key, "")
    return float(v) if v not in ("", None) else None


def plot_psi(plt, d):
    curves = read(os.path.join(d, "psi_models.csv"))
    points = read(os.path.join(d, "psi_points.csv"))
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
    styles = {"pushbelt": ("-", "k", "pushbelt model"), "pushbelt_slower": (":", "k", "pushbelt, bands slower"),
              "pushbelt_stack": ("-.", "C0", "pushbelt, band friction into the stack"), "continuous": ("--", "0.5", "continuous model")}
    for ax, r in zip(axes, RATIOS):
        for model, (style, colour, label) in styles.items():
            rows = [c for c in curves if c["ratio_name"] == r and c["model"] == model]
            ax.plot([float(c["tau"]) for c in rows], [float(c["psi"]) for c in rows], style, color=colour, label=label)
        pts = [p for p in points if p["ratio_name"] == r]
        ax.errorbar([float(p["tau"]) for p in pts], [float(p["psi"]) for p in pts], yerr=[3 * float(p["psi_error"]) for p in pts],
                    fmt="o", color="C3", capsize=3, label="element level (3 sigma)")
        ax.set_title(RATIO_LABEL[r])
        ax.set_xlabel("tau = Tp / Tmax")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("Psi = Fp / Fs")
    axes[0].legend(fontsize="small")
    return fig


def plot_distribution(plt, d):
    bins = read(os.path.join(d, "distribution_bins.csv"))
    lines = read(os.path.join(d, "distribution_models.csv"))
    regimes = list(dict.fromkeys(b["regime"] for b in bins))
    if not regimes:
        fail("no element-level distributions in " + d, 2)
    fig, axes = plt.subplots(1, len(regimes), figsize=(4.3 * len(regimes), 4.2), squeeze=False)
    for ax, regime in zip(axes[0], regimes):
        # The secondary's wrap follows the primary's along the angle axis, as in thesis fig 2.14.
        offset = max(float(l["theta"]) for l in lines if l["regime"] == regime and l["pulley"] == "primary")
        for pulley, shift in (("primary", 0.0), ("secondary", offset)):
            ml = [l for l in lines if l["regime"] == regime and l["pulley"] == pulley]
            mb = [b for b in bins if b["regime"] == regime and b["pulley"] == pulley]
            first = pulley == "primary"
            ax.plot([float(l["theta"]) + shift for l in ml], [float(l["S_centrifugal"]) for l in ml], "-", color="C0", label="S model (+m'v^2)" if first else None)
            ax.plot([float(l["theta"]) + shift for l in ml], [float(l["Q"]) for l in ml], "-", color="C1", label="Q model" if first else None)
            ax.plot([float(b["theta"]) + shift for b in mb], [float(b["S_dem"]) for b in mb], "o", ms=3, color="C0", label="S element level" if first else None)
            ax.plot([float(b["theta"]) + shift for b in mb], [float(b["Q_dem"]) for b in mb], "s", ms=3, color="C1", label="Q element level" if first else None)
        ax.axvline(offset, color="0.6", lw=0.8)
        ax.set_title(regime.replace("_", " "))
        ax.set_xlabel("wrap angle: primary, then secondary [rad]")
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("force [N]")
    axes[0][0].legend(fontsize="small")
    return fig


def traction_axes(plt, ax, points, label_of):
    """Element-level traction against slip, one series per label, and the play-slip model's band."""
    series = {}
    for p in points:
        series.setdefault(label_of(p), []).append(p)
    for i, (label, pts) in enumerate(series.items()):
        pts.sort(key=lambda p: float(p["slip"]))
        colour = "C%d" % i
        ax.errorbar([100 * float(p["slip"]) for p in pts], [float(p["traction"]) for p in pts],
                    xerr=[300 * float(p["slip_error"]) for p in pts], yerr=[3 * float(p["traction_error"]) for p in pts],
                    fmt="o-", color=colour, capsize=3, label=label)
        for p in pts:
            lo, hi = num(p, "slip_model_low"), num(p, "slip_model_high")
            if lo is not None and hi is not None:
                ax.plot([100 * lo, 100 * hi], [float(p["traction"])] * 2, "-", color=colour, lw=5, alpha=0.3)
    ax.set_xlabel("slip nu [%]")
    ax.set_ylabel("traction mu_eff")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")


def plot_traction(plt, d):
    points = read(os.path.join(d, "traction_points.csv"))
    fig, ax = plt.subplots(figsize=(7, 5))
    traction_axes(plt, ax, points, lambda p: "%s, wp %s rad/s" % (p["ratio_name"].upper(), p["primary_speed"]))
    ax.set_title("traction curves; bars: play-slip model's slip at the same torque")
    return fig


def plot_play(plt, d):
    points = read(os.path.join(d, "play_points.csv"))
    normal = read(os.path.join(d, "normal_play_points.csv"), required=False)
    fig, ax = plt.subplots(figsize=(7, 5))
    traction_axes(plt, ax, points + normal, lambda p: ("one block removed" if p["id"].startswith("play_") else "normal play"))
    ax.set_title("MED: one block removed; bars: play-slip model")
    return fig


def plot_efficiency(plt, d):
    points = read(os.path.join(d, "efficiency_points.csv"))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13, 4.5))
    for i, r in enumerate(RATIOS):
        pts = sorted((p for p in points if p["ratio_name"] == r), key=lambda p: float(p["slip"]))
        if not pts:
            continue
        x = [100 * float(p["slip"]) for p in pts]
        ax.plot(x, [float(p["eta"]) for p in pts], "o-", color="C%d" % i, label=RATIO_LABEL[r] + " element level")
        ax.plot(x, [float(p["eta_44_scenario"]) for p in pts], "--", color="C%d" % i, label="eq 4.4, scenario's torque loss")
        ax.plot(x, [float(p["eta_44_own_loss"]) for p in pts], ":", color="C%d" % i, label="eq 4.4, own mean torque loss")
    ax.set_xlabel("slip nu [%]")
    ax.set_ylabel("efficiency")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="x-small")
    types = [k[len("loss_"):] for k in points[0].keys() if k.startswith("loss_") and k != "loss_power"] if points else []
    labels = ["%s %.2g%%" % (p["ratio_name"].upper(), 100 * float(p["slip"])) for p in points]
    bottom = [0.0] * len(points)
    for j, t in enumerate(types):
        w = [float(p["loss_" + t]) for p in points]
        bx.bar(range(len(points)), w, bottom=bottom, color="C%d" % j, label=t.replace("_", "-"))
        bottom = [b + v for b, v in zip(bottom, w)]
    bx.set_xticks(range(len(points)))
    bx.set_xticklabels(labels, rotation=45, ha="right", fontsize="small")
    bx.set_ylabel("dissipated power [W]")
    bx.set_title("loss split by contact type")
    bx.legend(fontsize="x-small")
    return fig


def plot_wear(plt, d):
    """The F-v diagram of thesis fig 5.4 and each pulley's sheave friction power density."""
    try:
        import h5py
        import numpy as np
    except ImportError as e:
        fail("h5py and numpy are needed for the wear plot (%s); on Debian: apt-get install python3-h5py" % e, 3)
    with open(os.path.join(d, "source.txt")) as s:
        source = s.read().strip()
    with h5py.File(source, "r") as f:
        passes = {k: f["/wear/passes/" + k][:] for k in ("pulley", "peak_normal_force", "slip_at_peak_force", "peak_slip_speed",
                                                         "force_at_peak_slip")}
        power = f["/wear/sheave/friction_power_density"][:]
        r = f["/wear/sheave/radius_edges"][:]
        a = f["/wear/sheave/angle_edges"][:]
    fig = plt.figure(figsize=(14, 4.6))
    ax = fig.add_subplot(1, 3, 1)
    for q, (name, colour) in enumerate((("primary", "C0"), ("secondary", "C3"))):
        m = passes["pulley"] == q
        ax.scatter(1e3 * passes["slip_at_peak_force"][m], passes["peak_normal_force"][m], s=6, color=colour,
                   label=name + ": peak force of a pass")
        ax.scatter(1e3 * passes["peak_slip_speed"][m], passes["force_at_peak_slip"][m], s=6, marker="x", color=colour,
                   label=name + ": peak slip of a pass")
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlabel("absolute slip speed of the element [mm/s]")
    ax.set_ylabel("element normal force, both flanks [N]")
    ax.set_title("F-v diagram (thesis fig 5.4), every block pass")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="x-small")
    for q, name in enumerate(("primary", "secondary")):
        px = fig.add_subplot(1, 3, 2 + q, projection="polar")
        px.grid(False)
        both = power[2 * q] + power[2 * q + 1]
        # The colour range to the 98th percentile of the cells in use: the entry and exit peaks
        # would leave the wrap black.
        used = both[both > 0]
        top = np.percentile(used, 98) if used.size else 1.0
        mesh = px.pcolormesh(a, 1e3 * r, both / 1e3, cmap="inferno", vmin=0, vmax=top / 1e3, shading="flat")
        px.set_title("%s sheaves: friction power density" % name, fontsize="medium")
        px.set_ylim(0, 1e3 * r[-1])
        px.set_yticklabels([])
        fig.colorbar(mesh, ax=px, label="mu p v_s, both faces [kW/m^2]", shrink=0.8)
    return fig


def plot_block_shape(plt, d):
    """The flank pressure over the height, flat against crowned flank (issue 18)."""
    rows = read(os.path.join(d, "flank_pressure.csv"))
    with open(os.path.join(d, "crown.txt")) as f:
        top = float(f.read().strip())
    fig, ax = plt.subplots(figsize=(6.5, 5))
    for name, style in (("flat", "o-"), ("crowned", "s-")):
        pts = sorted((r for r in rows if r["block"] == name), key=lambda r: float(r["height"]))
        h = [1e3 * float(r["height"]) for r in pts]
        f = [float(r["normal_force"]) for r in pts]
        total = sum(f)
        centre = sum(x * y for x, y in zip(h, f)) / total if total > 0 else float("nan")
        line, = ax.plot(f, h, style, label="%s flank (centre of pressure %.2f mm)" % (name, centre))
        ax.axhline(centre, color=line.get_color(), linestyle=":", linewidth=1)
    ax.axhline(1e3 * top, color="k", linestyle="--", linewidth=1, label="crown's top (%.2f mm)" % (1e3 * top))
    ax.set_xlabel("normal force per contact level, mean block in a groove, both pulleys and flanks [N]")
    ax.set_ylabel("height above the rocking edge [mm]")
    ax.set_title("MED: flank pressure over the height")
    ax.set_xlim(left=0)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="lower right")
    return fig


def not_in_part(ax, what):
    """An empty panel of a part of the plan says so, instead of empty axes."""
    ax.text(0.5, 0.5, "%s: not in this part of the plan" % what, ha="center", va="center", transform=ax.transAxes, color="0.4")


def plot_slip_control(plt, d):
    """`pushbelt experiment slip-control`: efficiency against torque (thesis fig 7.7), the torque shock's
    slip and its F-v passes against the wear boundary (figs 5.4, 5.5), and the setpoint step."""
    eff = read(os.path.join(d, "efficiency.csv"))
    series = read(os.path.join(d, "shock_series.csv"))
    passes = read(os.path.join(d, "fv_passes.csv"))
    step = read(os.path.join(d, "step.csv"))
    with open(os.path.join(d, "summary.json")) as f:
        import json
        summary = json.load(f)
    fig, axes = plt.subplots(2, 2, figsize=(13, 9))
    ax = axes[0][0]
    styles = {"safety-factor": ("o-", "safety factor %g" % summary["safety_factor"]), "safety-torque": ("^:", "safety torque"),
              "slip": ("s--", "slip control")}
    for b in summary.get("baselines", []):
        if b["name"] == "safety-torque":
            styles["safety-torque"] = ("^:", "safety torque %g N m" % b["safety_torque"])
    for i, r in enumerate(RATIOS):
        for strategy, (style, label) in styles.items():
            pts = sorted((p for p in eff if p["ratio_name"] == r and p["strategy"] == strategy), key=lambda p: float(p["torque"]))
            if pts:
                extra = " (%.1f %%)" % (100 * float(pts[0]["setpoint"])) if strategy == "slip" else ""
                ax.plot([float(p["torque"]) for p in pts], [float(p["efficiency"]) for p in pts], style, color="C%d" % i,
                        label="%s, %s%s" % (RATIO_LABEL[r], label, extra))
    ax.set_xlabel("primary torque [N m]")
    ax.set_ylabel("variator efficiency (element level)")
    ax.set_title("efficiency against torque, %g rad/s (thesis fig 7.7)" % summary["primary_speed"])
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="x-small")
    ax = axes[0][1]
    for strategy, (style, label) in styles.items():
        pts = [p for p in series if p["strategy"] == strategy]
        if not pts:
            continue
        ax.plot([float(p["time"]) for p in pts], [100 * float(p["slip"]) for p in pts], style[1:], label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("slip [%]")
    ax.set_title("torque shock on the secondary (thesis fig 5.5)")
    ax.grid(True, alpha=0.3)
    if series:
        ax.legend(fontsize="small")
        tx = ax.twinx()
        pts = [p for p in series if p["strategy"] == "slip"]
        tx.plot([float(p["time"]) for p in pts], [float(p["Ts"]) for p in pts], color="0.6", lw=0.8)
        tx.set_ylabel("secondary torque, slip-control run [N m]", color="0.4")
    else:
        not_in_part(ax, "the shock")
    ax = axes[1][0]
    top = 1.0
    for j, strategy in enumerate(styles):
        pts = [p for p in passes if p["strategy"] == strategy]
        if not pts:
            continue
        v = [float(p["slip_at_peak_force"]) for p in pts] + [float(p["peak_slip_speed"]) for p in pts]
        f = [float(p["peak_normal_force"]) for p in pts] + [float(p["force_at_peak_slip"]) for p in pts]
        ax.scatter(v, f, s=5, color="C%d" % j, label=styles[strategy][1] + ": passes during the shock")
        top = max([top] + v)
    boundary = [s for s in summary.get("shock", [])]
    if boundary:
        power = boundary[0]["boundary_power"]
        vs = [0.05 + k * (1.2 * top) / 200 for k in range(201)]
        ax.plot(vs, [power / v for v in vs], "k-", label="boundary F v = %g W (an example, not a material law)" % power)
        ax.set_ylim(0, max([float(p["peak_normal_force"]) for p in passes] + [100.0]) * 1.3)
    ax.set_xlabel("absolute slip speed of the element [m/s]")
    ax.set_ylabel("element normal force, both flanks [N]")
    ax.set_title("F-v diagram of the shock's block passes (thesis fig 5.4)")
    ax.grid(True, alpha=0.3)
    if passes or boundary:
        ax.legend(fontsize="x-small")
    else:
        not_in_part(ax, "the shock")
    ax = axes[1][1]
    if step:
        ax.plot([float(p["time"]) for p in step], [float(p["normalised"]) for p in step], label="element level")
        st = summary["step"]
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_title("setpoint step %+.1f %%: rise %.0f ms (linear loop %.0f ms), overshoot %.0f %% (%.0f %%)"
                     % (100 * st["step"], 1e3 * st["rise_time"], 1e3 * st["predicted_rise_time"], 100 * st["overshoot"],
                        100 * st["predicted_overshoot"]), fontsize="small")
    else:
        not_in_part(ax, "the setpoint step")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("slip change over the step")
    ax.grid(True, alpha=0.3)
    return fig


PLOTS = {"wear": plot_wear, "psi": plot_psi, "distribution": plot_distribution, "traction": plot_traction, "play": plot_play, "efficiency": plot_efficiency,
         "slip_control": plot_slip_control, "block_shape": plot_block_shape}


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in PLOTS:
        fail("usage: validation_plots.py {%s} CASE_DIR" % ",".join(PLOTS), 2)
    kind, d = sys.argv[1], sys.argv[2]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail("matplotlib is not available for %s (%s); on Debian: apt-get install python3-matplotlib" % (sys.executable, e), 3)
    fig = PLOTS[kind](plt, d)
    fig.tight_layout()
    out = os.path.join(d, kind + ".png")
    try:
        fig.savefig(out, dpi=110)
    except OSError as e:
        fail("cannot write %s: %s" % (out, e), 2)


if __name__ == "__main__":
    main()
