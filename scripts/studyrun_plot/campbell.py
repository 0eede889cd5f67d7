"""campbell: whirl frequencies of the modal analysis against running speed,
per whirl direction, with the 1x line and the critical speeds where a branch
crosses it (linear interpolation between the computed speeds)."""
from .common import MissingData, case_label, case_row, default_output, pyplot, save, study_name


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


def plot(con, args):
    if not args.case:
        raise MissingData("campbell needs --case N")
    c = args.case[0]
    try:
        rows = con.execute("SELECT speed_rpm, whirl, k, frequency_hz FROM modes WHERE case_id = ? "
                           "ORDER BY whirl, k, speed_rpm", (c,)).fetchall()
    except Exception as e:  # a database written before the modal analysis existed
        raise MissingData(f"the database has no modes view ({e}): run a study with analyses.modal") from e
    if not rows:
        raise MissingData(f"case {c} has no modal analysis: add analyses.modal to the study")
    case = case_row(con, c)
    branches = {}
    for speed, whirl, k, f in rows:
        branches.setdefault((whirl, k), ([], []))
        branches[(whirl, k)][0].append(speed)
        branches[(whirl, k)][1].append(f)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 6))
    top_speed = max(r[0] for r in rows)
    top_f = max(r[3] for r in rows)
    criticals = []
    for (whirl, k), (speeds, freqs) in sorted(branches.items()):
        forward = whirl == "forward"
        ax.plot(speeds, freqs, color="#d73027" if forward else "#4575b4", ls="-" if forward else "--", lw=1.2,
                label=f"{whirl} whirl" if k == 1 else None)
        for s in critical_speeds(speeds, freqs):
            criticals.append((s, whirl, k))
            ax.plot([s], [s / 60], "o", color="k", ms=5, zorder=5)
    ax.plot([0, top_speed], [0, top_speed / 60], color="k", lw=0.8, label="1x (synchronous)")
    criticals.sort()
    listing = "\n".join(f"{s:.0f} rpm ({w} {k})" for s, w, k in criticals) or "none in range"
    ax.text(0.02, 0.98, "critical speeds:\n" + listing, transform=ax.transAxes, va="top", fontsize=7,
            bbox=dict(facecolor="white", alpha=0.8, lw=0.5))
    for s, w, k in criticals:
        print(f"critical speed {s:.1f} rpm: {w} mode {k}")
    ax.set_xlim(0, top_speed)
    ax.set_ylim(0, top_f * 1.05)
    ax.set_xlabel("running speed [rpm]")
    ax.set_ylabel("whirl frequency [Hz]")
    ax.set_title(f"{study_name(con)}: Campbell diagram, {case_label(con, case)}")
    ax.legend(fontsize=8, loc="lower right")
    save(fig, args.output or default_output(con, "campbell", [c]))
