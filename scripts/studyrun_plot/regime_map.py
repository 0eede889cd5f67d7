"""map: the observed regime of every transient run against the analytic prediction, or the analytic whip frequency over two swept parameters."""
from .common import MissingData, axis_label, default_output, pyplot, regime_colour, regimes, save, study_name

# The analytic quantities a map can show, with their axis labels.
VALUES = {"whip_hz": "whip frequency [Hz]", "onset_rpm": "whip onset speed [rpm]",
          "friction_threshold": "first-band friction threshold (mu above which the first band, and whip, exist) [-]",
          "any_band_friction_threshold": "any-band friction threshold (mu above which some whirl band exists in the sweep) [-]",
          "whip_mode_k": "rotor mode the whip belongs to (whip_mode_k) [-]"}


def overlapping(con, rows, args, source):
    """Refuses cells that would overdraw: several runs on one (y, speed) cell."""
    seen = {}
    for y, x, _, case_id in rows:
        seen.setdefault((y, x), set()).add(case_id)
    if max(len(v) for v in seen.values()) <= 1:
        return
    from .common import swept_columns
    others = [c for c in swept_columns(con) if c not in (args.y,)]
    example = others[0] if others else "case_id"
    value = con.execute(f'SELECT "{example}" FROM cases LIMIT 1').fetchone()[0] if others else 1
    raise MissingData(f"several runs fall on each cell: {', '.join(others) or 'other parameters'} also vary; choose one "
                      f"with --where, e.g. --where \"{example} = {value!r}\"")


def plot(con, args):
    import numpy as np

    if not args.x or not args.y:
        raise MissingData("map needs --x and --y (for instance --x speed_rpm --y rotor_contact_location)")
    cols = [d[0] for d in con.execute("SELECT * FROM cases LIMIT 0").description]
    where = f" AND ({args.where})" if args.where else ""
    plt = pyplot()
    if args.x == "speed_rpm":
        if args.y not in cols:
            raise MissingData(f"--y {args.y} is not a column of cases")
        # The observed regime in the analytic model's words (a bouncing whip is
        # backward_whip, drawn hatched); a database before it has regime only.
        map_columns = {c[1] for c in con.execute("PRAGMA table_info(whirl_whip_map)")}
        observed = "m.observed_regime" if "observed_regime" in map_columns else "m.regime"
        # A swept start (analyses.transient.initial.from) keeps one run per
        # start on each cell: drawn as stacked strips, analytic above default.
        starts = []
        if "transient_initial_from" in map_columns:
            starts = [r[0] for r in con.execute(f"SELECT DISTINCT m.transient_initial_from FROM whirl_whip_map m WHERE "
                                                f"m.transient_initial_from IS NOT NULL{where} ORDER BY 1").fetchall()]
        start_of = {}
        if len(starts) > 1:
            start_of = dict(con.execute(f"SELECT m.case_id, m.transient_initial_from FROM whirl_whip_map m WHERE 1{where}").fetchall())
        rows = con.execute(f'SELECT m."{args.y}", m.speed_rpm, {observed}, m.case_id FROM whirl_whip_map m WHERE 1{where}').fetchall()
        bouncing = set(con.execute(f"SELECT m.case_id, m.speed_rpm FROM whirl_whip_map m WHERE {observed} = 'backward_whip' "
                                   f"AND m.contact_fraction < 0.99{where}").fetchall())
        if not rows:
            raise MissingData("no transient runs stored: the map needs analyses.transient in the study"
                              + (f" (or --where {args.where} selects none)" if args.where else ""))
        if start_of:
            by_start = {}
            for r in rows:
                by_start.setdefault(start_of.get(r[3]), []).append(r)
            for part in by_start.values():
                overlapping(con, part, args, "whirl_whip_map m")
        else:
            overlapping(con, rows, args, "whirl_whip_map m")
        ys = sorted({r[0] for r in rows})
        xs = sorted({r[1] for r in rows})
        fig, ax = plt.subplots(figsize=(9, 2.2 + 0.5 * len(ys)))
        dx = np.diff(xs).min() if len(xs) > 1 else 1.0
        # Each run's cell reaches halfway to its neighbours on its row, so the
        # uneven speeds of a refined study (sweep.refine) tile the row.
        for j, y in enumerate(ys):
            row = sorted((x, regime, case_id) for yy, x, regime, case_id in rows if yy == y)
            row_x = [x for x, _, _ in row]
            for i, (x, regime, case_id) in enumerate(row):
                others = [xx for xx, _, c in row if start_of.get(c) == start_of.get(case_id)] if start_of else row_x
                k = others.index(x)
                left = (others[k - 1] + x) / 2 if k > 0 else x - dx / 2
                right = (x + others[k + 1]) / 2 if k + 1 < len(others) else x + dx / 2
                # Strip of this run's start (the whole cell without a swept start).
                n_starts = len(starts) if start_of else 1
                slot = starts[::-1].index(start_of[case_id]) if start_of else 0
                bottom = j - 0.4 + 0.8 * slot / n_starts
                ax.add_patch(plt.Rectangle((left, bottom), right - left, 0.8 / n_starts, facecolor=regime_colour(regime),
                                           edgecolor="white" if (case_id, x) in bouncing else "none",
                                           hatch="//" if (case_id, x) in bouncing else None, lw=0))
            ax.plot(row_x, [j] * len(row_x), "|", color="0.25", ms=6, label="run" if j == 0 else None)
        refined = con.execute("SELECT count(*) FROM sqlite_master WHERE name = 'regime_boundaries'").fetchone()[0]
        if refined:
            for j, y in enumerate(ys):
                found = con.execute(
                    f'SELECT b.below_value, b.above_value FROM regime_boundaries b JOIN cases c USING (case_id) '
                    f'WHERE c."{args.y}" = ?{where}', (y,)).fetchall()
                for k, (lo, hi) in enumerate(found):
                    ax.errorbar([(lo + hi) / 2], [j + 0.45], xerr=[[(hi - lo) / 2], [(hi - lo) / 2]], fmt="v", color="crimson",
                                ms=6, capsize=3, label="observed boundary (bracket)" if j == 0 and k == 0 else None)
            # Boundaries found along the --y parameter (sweep.refine on a model axis): between its rows, at their speed.
            column = [c for c in con.execute("PRAGMA table_info(regime_boundaries)")]
            if any(c[1] == "speed_rpm" for c in column):
                for n, (lo, hi, speed) in enumerate(con.execute(
                        "SELECT b.below_value, b.above_value, b.speed_rpm FROM regime_boundaries b "
                        "JOIN parameters p ON p.path = b.axis WHERE p.column_name = ? AND b.speed_rpm IS NOT NULL",
                        (args.y,)).fetchall()):
                    if lo in ys and hi in ys:
                        ax.plot([speed], [(ys.index(lo) + ys.index(hi)) / 2], marker="D", color="crimson", ms=6,
                                label="observed boundary along the y axis" if n == 0 else None)
        for j, y in enumerate(ys):
            band = con.execute(
                f'SELECT r.low_rpm, r.high_rpm, w.onset_rpm FROM cases c LEFT JOIN whirl_ranges r ON r.case_id = c.case_id '
                f'AND r.k = 1 LEFT JOIN whip w ON w.case_id = c.case_id WHERE c."{args.y}" = ?{where} LIMIT 1',
                (y,)).fetchone()
            if band and band[0] is not None:
                ax.plot([band[0], band[1]], [j, j], color="k", lw=2.5, solid_capstyle="butt",
                        label="analytic whirl band" if j == 0 else None)
            if band and band[2] is not None:
                ax.plot([band[2]], [j], marker=">", color="k", ms=9, label="analytic whip onset" if j == 0 else None)
        ax.set_xlim(min(xs) - dx, max(xs) + dx)
        ax.set_ylim(-0.6, len(ys) - 0.2)
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([f"{y:g}" if isinstance(y, float) else str(y) for y in ys])
        ax.set_xlabel("running speed [rpm]")
        ax.set_ylabel(axis_label(con, args.y))
        names = [name for name, _ in regimes(con)]
        handles = [plt.Rectangle((0, 0), 1, 1, color=regime_colour(name)) for name in names]
        if bouncing:
            handles.append(plt.Rectangle((0, 0), 1, 1, facecolor=regime_colour("backward_whip"), edgecolor="white", hatch="//"))
            names = names + ["backward_whip, bouncing"]
        # The regimes' legend under the axes, the analytic lines' inside.
        leg1 = ax.legend(handles, names, fontsize=7, ncol=6, loc="upper center", bbox_to_anchor=(0.5, -0.18),
                         title="observed regime", title_fontsize=7)
        ax.add_artist(leg1)
        leg2 = ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside: boundaries sit at the top
        extra = [leg1, leg2]
        ax.set_title(f"{study_name(con)}: observed regime (cells) and analytic prediction (lines)"
                     + (f"\neach cell from top to bottom: initial.from = {', '.join(starts)}" if start_of else ""))
    else:
        for c in (args.x, args.y):
            if c not in cols:
                raise MissingData(f"{c} is not a column of cases")
        value = args.value or "whip_hz"
        if value not in VALUES:
            raise MissingData(f"--value {value}: one of {', '.join(VALUES)}")
        rows = con.execute(f'SELECT c."{args.x}", c."{args.y}", a.{value} FROM cases c JOIN analytic a USING (case_id) '
                           f"WHERE c.status = 'done'{where}").fetchall()
        if not con.execute("SELECT count(*) FROM analytic").fetchone()[0]:
            raise MissingData("no analytic results stored: the map needs analyses.analytic in the study")
        if not rows:
            raise MissingData(f"--where {args.where} selects no case")
        xs = sorted({r[0] for r in rows})
        ys = sorted({r[1] for r in rows})
        sums = np.zeros((len(ys), len(xs)))
        counts = np.zeros((len(ys), len(xs)))
        cases = np.zeros((len(ys), len(xs)))
        for x, y, w in rows:
            cases[ys.index(y), xs.index(x)] += 1
            if w is not None:
                sums[ys.index(y), xs.index(x)] += w
                counts[ys.index(y), xs.index(x)] += 1
        # A cell is the mean over the other swept parameters only where every
        # case of it has the value; where some lack it (no whip), the mean
        # would hide them: the cell stays blank and says how many have it.
        complete = (counts == cases) & (counts > 0)
        grid = np.where(complete, sums / np.maximum(counts, 1), np.nan)
        fig, ax = plt.subplots(figsize=(1.6 + 1.1 * len(xs), 1.6 + 0.6 * len(ys)))
        # Equal cells per swept value (sweeps are rarely evenly spaced), labelled.
        mesh = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(ys) + 1) - 0.5, grid, shading="flat",
                             cmap="viridis")
        for j in range(len(ys)):
            for i in range(len(xs)):
                if complete[j, i]:
                    ax.text(i, j, f"{grid[j, i]:.4g}", ha="center", va="center", fontsize=8, color="w")
                elif counts[j, i]:
                    ax.text(i, j, f"{int(counts[j, i])} of {int(cases[j, i])}", ha="center", va="center", fontsize=7)
        fig.colorbar(mesh, ax=ax, label=VALUES[value])
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([f"{x:g}" if isinstance(x, float) else str(x) for x in xs])
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([f"{y:g}" if isinstance(y, float) else str(y) for y in ys])
        ax.set_xlabel(axis_label(con, args.x))
        ax.set_ylabel(axis_label(con, args.y))
        averaged = " (mean over the other swept parameters)" if cases.max() > 1 else ""
        ax.set_title(f"{study_name(con)}: {VALUES[value].split(' [')[0]}{averaged}; blank: none predicted"
                     + ("; 'k of n': only k of the cell's n cases have one" if (counts < cases).any() and cases.max() > 1 else ""),
                     fontsize=9)
    save(fig, args.output or default_output(con, "map", []), extra=extra if args.x == "speed_rpm" else [])


