"""campbell: whirl frequencies of the modal analysis against running speed,
per whirl direction, with the 1x line and the critical speeds where a branch
crosses it: the engine's refined crossings (the critical_speeds view), or,
in a database without that view, linear interpolation between the computed
speeds."""
import math

from .common import MissingData, case_label, case_row, output_path, pyplot, save, study_name


def critical_speeds(speeds, freqs):
    """Running speeds [rpm] where f(rpm) = rpm / 60 between two samples of one branch."""
    out = []
    for (s0, f0), (s1, f1) in zip(zip(speeds, freqs), zip(speeds[1:], freqs[1:])):
        g0, g1 = f0 - s0 / 60, f1 - s1 / 60
        if g0 == 0:
            out.append(s0)
        elif g0 * g1 < 0:
            out.append(s0 + (s1 - s0) * g0 / (g0 - g1))
    return out


def stored_crossings(con, case_id):
    """(speed_rpm, k, whirl) of the critical_speeds view, or None in a database without it."""
    try:
        return con.execute("SELECT speed_rpm, k, whirl FROM critical_speeds WHERE case_id = ? ORDER BY speed_rpm",
                           (case_id,)).fetchall()
    except Exception:
        return None


def log_decrement(zeta):
    """delta = 2 pi zeta / sqrt(1 - zeta^2), the logarithmic decrement of a mode of damping ratio zeta (API 684's measure)."""
    return 2 * math.pi * zeta / math.sqrt(1 - zeta * zeta) if zeta is not None and zeta < 1 else float("nan")


def plot(con, args):
    if not args.case:
        raise MissingData("campbell needs --case N")
    c = args.case[0]
    try:
        cols = [d[0] for d in con.execute("SELECT * FROM modes LIMIT 0").description]
        # A log_decrement column where the database has one; else from the damping ratio.
        delta = "log_decrement" if "log_decrement" in cols else "NULL"
        rows = con.execute(f"SELECT speed_rpm, whirl, k, frequency_hz, damping_ratio, {delta} FROM modes WHERE case_id = ? "
                           "ORDER BY whirl, k, speed_rpm", (c,)).fetchall()
    except Exception as e:  # a database written before the modal analysis existed
        raise MissingData(f"the database has no modes view ({e}): run a study with analyses.modal") from e
    if not rows:
        raise MissingData(f"case {c} has no modal analysis: add analyses.modal to the study")
    case = case_row(con, c)
    branches = {}
    for speed, whirl, k, f, zeta, d in rows:
        branches.setdefault((whirl, k), ([], [], []))
        branches[(whirl, k)][0].append(speed)
        branches[(whirl, k)][1].append(f)
        branches[(whirl, k)][2].append(d if d is not None else log_decrement(zeta))
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 6))
    top_speed = args.max_speed or max(r[0] for r in rows)
    top_f = args.max_frequency or max(r[3] for r in rows) * 1.05
    forward, backward = [], []
    xs, ys, ds = [], [], []
    for (whirl, k), (speeds, freqs, decs) in sorted(branches.items()):
        is_forward = whirl == "forward"
        # Forward wide and solid underneath, backward dashed on top: where the branches coincide (no gyroscopic
        # splitting) both stay visible; before, the forward line of mode 1 hid the backward one.
        # Mixed (the two-plane model: nodes turning both ways) in its own colour.
        color = "#d73027" if is_forward else "#1a9850" if whirl == "mixed" else "#4575b4"
        style = "-" if is_forward else (0, (1, 2)) if whirl == "mixed" else (0, (5, 3))
        ax.plot(speeds, freqs, color=color, ls=style, lw=3.0 if is_forward else 1.3, zorder=2 if is_forward else 3,
                gid=f"branch-{whirl}-{k}", label=f"{whirl} whirl" if k == 1 else None)
        xs += speeds
        ys += freqs
        ds += decs
        for s in critical_speeds(speeds, freqs):
            (forward if is_forward else backward).append((s, k))
    ds = [0.0 if abs(d) < 1e-9 else d for d in ds]  # an undamped model's eigenvalues carry round-off, not damping
    top_d = max(ds) if max(ds) > min(ds) else min(ds) + 0.1
    points = ax.scatter(xs, ys, c=ds, cmap="viridis", s=12, zorder=4, vmin=min(ds), vmax=top_d, label=None)
    fig.colorbar(points, ax=ax, label="log decrement δ = 2πζ/√(1−ζ²) [-]" + (" (all equal)" if max(ds) == min(ds) else ""))
    ax.plot([0, top_speed], [0, top_speed / 60], color="k", lw=0.8, label="1x (synchronous)")
    for s, k in forward:
        ax.plot([s], [s / 60], "o", color="k", ms=6, zorder=5)
    for s, k in backward:
        ax.plot([s], [s / 60], "o", mfc="white", mec="k", ms=6, zorder=5)
    stored_points = stored_crossings(con, c) or []
    for s, k, w in stored_points:  # the refined crossings, over the interpolated ones
        ax.plot([s], [s / 60], "o", color="k", ms=6, zorder=5)
    # The engine's refined crossings where the database has them. The two-plane
    # model (anisotropic supports) stores backward and mixed crossings too:
    # there the unbalance excites them. The one-plane model stores forward ones
    # only; its backward crossings (interpolated) are not excited.
    stored = stored_crossings(con, c)
    excited = []
    if stored is not None:
        forward = [(s, k) for s, k, w in stored if w == "forward"]
        excited = [(s, k, w) for s, k, w in stored if w != "forward"]
        if excited:
            backward = []
    forward.sort()
    backward.sort()
    listing = "\n".join(f"{s:.0f} rpm (forward {k})" for s, k in forward) or "none in range"
    listing += "".join(f"\n{s:.0f} rpm ({w} {k}, anisotropic supports)" for s, k, w in excited)
    note = ("\nbackward crossings (not excited by unbalance\non isotropic supports):\n"
            + "\n".join(f"{s:.0f} rpm (backward {k})" for s, k in backward)) if backward else ""
    ax.text(0.02, 0.98, "critical speeds (unbalance):\n" + listing + note, transform=ax.transAxes, va="top", fontsize=7,
            bbox=dict(facecolor="white", alpha=0.85, lw=0.5), zorder=6)
    for s, k in forward:
        print(f"critical speed {s:.1f} rpm: forward mode {k}")
    for s, k, w in excited:
        print(f"critical speed {s:.1f} rpm: {w} mode {k} (anisotropic supports: excited by unbalance)")
    for s, k in backward:
        print(f"backward crossing {s:.1f} rpm: backward mode {k} (not excited by unbalance on isotropic supports)")
    ax.set_xlim(0, top_speed)
    ax.set_ylim(0, top_f)
    ax.set_xlabel("running speed [rpm]")
    ax.set_ylabel("whirl frequency [Hz]")
    ax.set_title(f"{study_name(con)}: Campbell diagram, {case_label(con, case)}")
    ax.legend(fontsize=8, loc="lower right")
    save(fig, output_path(con, args, "campbell", [c]))
