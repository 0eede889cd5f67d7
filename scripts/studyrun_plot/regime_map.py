"""map: the observed regime of every transient run against the analytic prediction, or the analytic whip frequency over two swept parameters."""
from .common import MissingData, axis_label, default_output, pyplot, regime_colour, regimes, save, study_name

def plot(con, args):
    import numpy as np

    if not args.x or not args.y:
        raise MissingData("map needs --x and --y (for instance --x speed_rpm --y rotor_contact_location)")
    cols = [d[0] for d in con.execute("SELECT * FROM cases LIMIT 0").description]
    plt = pyplot()
    if args.x == "speed_rpm":
        if args.y not in cols:
            raise MissingData(f"--y {args.y} is not a column of cases")
        rows = con.execute(f'SELECT m."{args.y}", m.speed_rpm, m.regime, m.case_id FROM whirl_whip_map m').fetchall()
        if not rows:
            raise MissingData("no transient runs stored: the map needs analyses.transient in the study")
        ys = sorted({r[0] for r in rows})
        xs = sorted({r[1] for r in rows})
        fig, ax = plt.subplots(figsize=(9, 1.2 + 0.5 * len(ys)))
        dx = np.diff(xs).min() if len(xs) > 1 else 1.0
        for y, x, regime, _ in rows:
            j = ys.index(y)
            ax.add_patch(plt.Rectangle((x - dx / 2, j - 0.4), dx, 0.8, color=regime_colour(regime)))
        for j, y in enumerate(ys):
            band = con.execute(
                f'SELECT r.low_rpm, r.high_rpm, w.onset_rpm FROM cases c LEFT JOIN whirl_ranges r ON r.case_id = c.case_id '
                f'AND r.k = 1 LEFT JOIN whip w ON w.case_id = c.case_id WHERE c."{args.y}" = ? LIMIT 1', (y,)).fetchone()
            if band and band[0] is not None:
                ax.plot([band[0], band[1]], [j, j], color="k", lw=2.5, solid_capstyle="butt",
                        label="analytic whirl band" if j == 0 else None)
            if band and band[2] is not None:
                ax.plot([band[2]], [j], marker=">", color="k", ms=9, label="analytic whip onset" if j == 0 else None)
        ax.set_xlim(min(xs) - dx, max(xs) + dx)
        ax.set_ylim(-0.6, len(ys) - 0.4)
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([f"{y:g}" if isinstance(y, float) else str(y) for y in ys])
        ax.set_xlabel("running speed [rpm]")
        ax.set_ylabel(axis_label(con, args.y))
        names = [name for name, _ in regimes(con)]
        handles = [plt.Rectangle((0, 0), 1, 1, color=regime_colour(name)) for name in names]
        leg1 = ax.legend(handles, names, fontsize=7, ncol=6, loc="upper center",
                         bbox_to_anchor=(0.5, -0.25 if len(ys) > 2 else -0.45))
        ax.add_artist(leg1)
        ax.legend(fontsize=7, loc="upper right")
        ax.set_title(f"{study_name(con)}: observed regime (cells) and analytic prediction (lines)")
    else:
        for c in (args.x, args.y):
            if c not in cols:
                raise MissingData(f"{c} is not a column of cases")
        rows = con.execute(f'SELECT c."{args.x}", c."{args.y}", w.whip_hz FROM cases c LEFT JOIN whip w USING (case_id) '
                           "WHERE c.status = 'done'").fetchall()
        if not con.execute("SELECT count(*) FROM analytic").fetchone()[0]:
            raise MissingData("no analytic results stored: the map needs analyses.analytic in the study")
        xs = sorted({r[0] for r in rows})
        ys = sorted({r[1] for r in rows})
        sums = np.zeros((len(ys), len(xs)))
        counts = np.zeros((len(ys), len(xs)))
        for x, y, w in rows:
            if w is not None:
                sums[ys.index(y), xs.index(x)] += w
                counts[ys.index(y), xs.index(x)] += 1
        grid = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
        fig, ax = plt.subplots(figsize=(1.6 + 1.1 * len(xs), 1.6 + 0.6 * len(ys)))
        # Equal cells per swept value (sweeps are rarely evenly spaced), labelled.
        mesh = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(ys) + 1) - 0.5, grid, shading="flat",
                             cmap="viridis")
        for j in range(len(ys)):
            for i in range(len(xs)):
                if counts[j, i]:
                    ax.text(i, j, f"{grid[j, i]:.3f}", ha="center", va="center", fontsize=8, color="w")
        fig.colorbar(mesh, ax=ax, label="whip frequency [Hz]")
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([f"{x:g}" if isinstance(x, float) else str(x) for x in xs])
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([f"{y:g}" if isinstance(y, float) else str(y) for y in ys])
        ax.set_xlabel(axis_label(con, args.x))
        ax.set_ylabel(axis_label(con, args.y))
        averaged = " (mean over the other swept parameters)" if counts.max() > 1 else ""
        ax.set_title(f"{study_name(con)}: analytic whip frequency{averaged}; blank: none predicted", fontsize=10)
    save(fig, args.output or default_output(con, "map", []))


