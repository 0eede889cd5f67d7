"""friction-curve: required friction mu*(Omega) against the backward precession (the paper's Figs. 4, 5, 8, 10)."""
from .common import MissingData, case_label, case_row, output_path, pyplot, save, study_name

def plot(con, args):
    import numpy as np

    cases = args.case or [r[0] for r in con.execute("SELECT DISTINCT case_id FROM friction_curve ORDER BY case_id LIMIT 6")]
    if not cases:
        raise MissingData("no friction curve stored: set analyses.analytic.curve_points in the study")
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    mus = {}
    for i, c in enumerate(cases):
        case = case_row(con, c)
        pts = con.execute("SELECT frequency_hz, mu_required FROM friction_curve WHERE case_id = ? ORDER BY i", (c,)).fetchall()
        if not pts:
            raise MissingData(f"case {c} has no friction curve: set analyses.analytic.curve_points in the study")
        f = np.array([p[0] for p in pts])
        mu = np.array([np.nan if p[1] is None else p[1] for p in pts])
        colour = f"C{i}"
        # Break the line where mu* jumps through infinity.
        jumps = np.where(np.abs(np.diff(mu)) > 1.0)[0]
        mu_plot = mu.copy()
        mu_plot[jumps] = np.nan
        ax.plot(f, mu_plot, color=colour, lw=1.4, label=case_label(con, case))
        for low, high in con.execute("SELECT low_hz, high_hz FROM whirl_ranges WHERE case_id = ? ORDER BY k", (c,)):
            ax.axvspan(low, high, color=colour, alpha=0.12, lw=0)
        whip = con.execute("SELECT whip_hz FROM whip WHERE case_id = ?", (c,)).fetchone()
        if whip:
            ax.axvline(whip[0], color=colour, ls=":", lw=1.2)
            ax.annotate(f"whip {whip[0]:.3f} Hz", (whip[0], case["contact_friction"]), color=colour,
                        xytext=(4, 6 + 12 * i), textcoords="offset points", fontsize=8)
        # The case's own specified mu, in its colour (cases may differ in mu).
        mu_c = case["contact_friction"]
        ax.axhline(mu_c, color=colour, lw=1.0, ls="--", label=f"case {c}: specified $\\mu$ = {mu_c:g}")
        mus[c] = mu_c
    top = max(mus.values()) if mus else 0.25
    ax.set_ylim(-2 * top, 4 * top)
    ax.set_xlim(0, None)
    ax.set_xlabel("backward precession frequency $\\Omega$ [Hz]")
    ax.set_ylabel("required friction factor $\\mu^*$ [-]")
    ax.set_title(f"{study_name(con)}: required friction $\\mu^*(\\Omega)$, Eq. (12); whirl bands shaded")
    ax.grid(alpha=0.3)
    # Legend in case order: each case's curve, then its mu line.
    handles, labels = ax.get_legend_handles_labels()
    if max((len(label) for label in labels), default=0) > 60:  # many swept columns: under the axes
        legend = ax.legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=1)
    else:
        legend = ax.legend(handles, labels, fontsize=8, loc="upper right")
    save(fig, output_path(con, args, "friction-curve", cases), extra=[legend])


