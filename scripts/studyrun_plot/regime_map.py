"""map: the observed regime of every transient run against the analytic prediction, or an analytic quantity over two swept parameters."""
import math

from .common import MissingData, axis_label, output_path, pyplot, regime_colour, regimes, save, study_name, swept_columns, tick

# The analytic quantities a map can show, with their axis labels.
VALUES = {"whip_hz": "whip frequency [Hz]", "onset_rpm": "whip onset speed [rpm]",
          "friction_threshold": "first-band friction threshold (mu above which the first band, and whip, exist) [-]",
          "any_band_friction_threshold": "any-band friction threshold (mu above which some whirl band exists in the sweep) [-]",
          "whip_mode_k": "rotor mode the whip belongs to (whip_mode_k) [-]"}


def overlapping(con, rows, args):
    """Refuses cells that would overdraw: several runs on one (y, speed) cell."""
    seen = {}
    for y, x, _, case_id in rows:
        seen.setdefault((y, x), set()).add(case_id)
    if max(len(v) for v in seen.values()) <= 1:
        return
    others = [c for c in swept_columns(con) if c not in (args.y,)]
    example = others[0] if others else "case_id"
    value = con.execute(f'SELECT "{example}" FROM cases LIMIT 1').fetchone()[0] if others else 1
    raise MissingData(f"several runs fall on each cell: {', '.join(others) or 'other parameters'} also vary; choose one "
                      f"with --where, e.g. --where \"{example} = {value!r}\"")


def speed_axis(speeds, choice):
    """linear, log or category; auto: log where the speeds span a decade or more (40-3000 rpm), else linear."""
    if choice == "auto":
        return "log" if min(speeds) > 0 and max(speeds) / min(speeds) >= 10 else "linear"
    if choice == "log" and min(speeds) <= 0:
        raise MissingData("--speed-axis log needs speeds above 0 rpm")
    return choice


def cell_edges(row, scale):
    """(left, right) of each run's cell on its row: halfway to a neighbour, but never wider than half the row's
    median spacing each side (in log10 on a log axis), so a cell stays where its run is: a lone 3000 rpm run after
    1000 rpm does not fill 1000-3000 rpm."""
    u = [math.log10(x) for x in row] if scale == "log" else list(row)
    gaps = [b - a for a, b in zip(u, u[1:])]
    if gaps:
        cap = sorted(gaps)[len(gaps) // 2] / 2
    else:
        cap = 0.05 if scale == "log" else max(abs(u[0]) * 0.05, 1.0)
    out = []
    for i, x in enumerate(u):
        left = min(gaps[i - 1] / 2, cap) if i > 0 else cap
        right = min(gaps[i] / 2, cap) if i < len(gaps) else cap
        out.append((x - left, x + right))
    if scale == "log":
        out = [(10 ** a, 10 ** b) for a, b in out]
    return out


def where_note(args):
    return f" (where {args.where})" if args.where else ""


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
                overlapping(con, part, args)
        else:
            overlapping(con, rows, args)
        ys = sorted({r[0] for r in rows})
        xs = sorted({r[1] for r in rows})
        scale = speed_axis(xs, args.speed_axis)
        # On a category axis each speed is a column of equal width; band edges are placed between them by interpolation.
        place = (lambda v: float(np.interp(v, xs, range(len(xs))))) if scale == "category" else (lambda v: v)
        fig, ax = plt.subplots(figsize=(9, 2.2 + 0.5 * len(ys)))
        for j, y in enumerate(ys):
            row = sorted((x, regime, cid) for yy, x, regime, cid in rows if yy == y)
            row_x = [x for x, _, _ in row]
            # One strip per start (the whole cell without a swept start); each
            # strip's cells tile that start's own runs.
            n_starts = len(starts) if start_of else 1
            for start in (starts if start_of else [None]):
                part = [(x, regime, cid) for x, regime, cid in row if not start_of or start_of.get(cid) == start]
                part_x = [x for x, _, _ in part]
                if not part:
                    continue
                edges = ([(i - 0.4, i + 0.4) for i in (xs.index(x) for x in part_x)] if scale == "category"
                         else cell_edges(part_x, scale))
                slot = starts[::-1].index(start) if start_of else 0
                bottom = j - 0.4 + 0.8 * slot / n_starts
                for (x, regime, cid), (left, right) in zip(part, edges):
                    hatched = (cid, x) in bouncing
                    ax.add_patch(plt.Rectangle((left, bottom), right - left, 0.8 / n_starts, facecolor=regime_colour(regime),
                                               edgecolor="white" if hatched else "none", hatch="//" if hatched else None,
                                               lw=0, gid=f"cell-{cid}-{x:g}"))
            ax.plot([place(x) for x in row_x], [j] * len(row_x), "|", color="0.25", ms=6, label="run" if j == 0 else None)
        refined = con.execute("SELECT count(*) FROM sqlite_master WHERE name = 'regime_boundaries'").fetchone()[0]
        if refined:
            for j, y in enumerate(ys):
                found = con.execute(
                    f'SELECT b.below_value, b.above_value FROM regime_boundaries b JOIN cases c USING (case_id) '
                    f'WHERE c."{args.y}" = ?{where}', (y,)).fetchall()
                for k, (lo, hi) in enumerate(found):
                    mid, left, right = place((lo + hi) / 2), place(lo), place(hi)
                    ax.errorbar([mid], [j + 0.45], xerr=[[mid - left], [right - mid]], fmt="v", color="crimson",
                                ms=6, capsize=3, label="observed boundary (bracket)" if j == 0 and k == 0 else None)
            # Boundaries found along the --y parameter (sweep.refine on a model axis): between its rows, at their speed.
            column = [c for c in con.execute("PRAGMA table_info(regime_boundaries)")]
            if any(c[1] == "speed_rpm" for c in column):
                for n, (lo, hi, speed) in enumerate(con.execute(
                        "SELECT b.below_value, b.above_value, b.speed_rpm FROM regime_boundaries b "
                        "JOIN parameters p ON p.path = b.axis WHERE p.column_name = ? AND b.speed_rpm IS NOT NULL",
                        (args.y,)).fetchall()):
                    if lo in ys and hi in ys:
                        ax.plot([place(speed)], [(ys.index(lo) + ys.index(hi)) / 2], marker="D", color="crimson", ms=6,
                                label="observed boundary along the y axis" if n == 0 else None)
        # Every analytic whirl band of the row's case (not only the first), and its whip onset.
        first_band = True
        for j, y in enumerate(ys):
            case = con.execute(f'SELECT c.case_id FROM cases c WHERE c."{args.y}" = ?{where} LIMIT 1',
                               (y,)).fetchone()
            if case is None:
                continue
            for k, low, high in con.execute("SELECT k, low_rpm, high_rpm FROM whirl_ranges WHERE case_id = ? ORDER BY k",
                                            (case[0],)):
                ax.plot([place(low), place(high)], [j, j], color="k", lw=2.5, solid_capstyle="butt", gid=f"analytic-band-{case[0]}-{k}",
                        label="analytic whirl band" if first_band else None)
                first_band = False
            onset = con.execute("SELECT onset_rpm FROM whip WHERE case_id = ?", (case[0],)).fetchone()
            if onset and onset[0] is not None:
                ax.plot([place(onset[0])], [j], marker=">", color="k", ms=9, label="analytic whip onset" if j == 0 else None)
        if scale == "category":
            ax.set_xlim(-0.6, len(xs) - 0.4)
            ax.set_xticks(range(len(xs)))
            ax.set_xticklabels([tick(x) for x in xs], rotation=45 if len(xs) > 12 else 0)
        else:
            lows, highs = zip(*[e for y in ys for e in cell_edges(sorted(x for yy, x, _, _ in rows if yy == y), scale)])
            if scale == "log":
                ax.set_xscale("log")
                ax.set_xlim(min(lows) / 1.1, max(highs) * 1.1)
            else:
                pad = 0.02 * (max(highs) - min(lows))
                ax.set_xlim(min(lows) - pad, max(highs) + pad)
        ax.set_ylim(-0.6, len(ys) - 0.2)
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([tick(y) for y in ys])
        ax.set_xlabel("running speed [rpm]" + {"log": " (log scale)", "category": " (one column per speed run)"}.get(scale, ""))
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
        ax.set_title(f"{study_name(con)}: observed regime (cells) and analytic prediction (lines){where_note(args)}"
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
        # Several cases on a cell: other swept parameters vary. A mean over them is asked for, never silent.
        others = []
        if cases.max() > 1:
            for c in swept_columns(con):
                if c in (args.x, args.y):
                    continue
                n = con.execute(f'SELECT count(DISTINCT c."{c}") FROM cases c JOIN analytic a USING (case_id) '
                                f"WHERE c.status = 'done'{where}").fetchone()[0]
                if n > 1:
                    others.append((c, n))
            if not args.average:
                names = ", ".join(c for c, _ in others) or "other parameters"
                example = others[0][0] if others else "case_id"
                value = con.execute(f'SELECT "{example}" FROM cases LIMIT 1').fetchone()[0]
                raise MissingData(f"each cell holds {int(cases.max())} cases: {names} also vary; pick one with --where "
                                  f"\"{example} = {value!r}\", or ask for their mean with --average")
        # A cell is the mean only where every case of it has the value; where some lack it (no whip), the mean
        # would hide them: the cell stays blank and says how many have it.
        complete = (counts == cases) & (counts > 0)
        grid = np.where(complete, sums / np.maximum(counts, 1), np.nan)
        fig, ax = plt.subplots(figsize=(2.4 + 1.1 * len(xs), 2.0 + 0.6 * len(ys)))
        import matplotlib.colors

        finite = grid[np.isfinite(grid)]
        norm, extend, scale_note = None, "neither", ""
        if args.scale == "log":
            if finite.size and finite.min() <= 0:
                raise MissingData(f"--scale log needs values above 0; {value} has {finite.min():.4g}")
            norm, scale_note = matplotlib.colors.LogNorm(), " (log scale)"
        elif args.scale == "clip" and finite.size:
            lo, hi = np.percentile(finite, [5, 95])
            norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi)
            extend, scale_note = "both", f" (colours clipped to {tick(float(lo))}-{tick(float(hi))})"
        # Equal cells per swept value (sweeps are rarely evenly spaced), labelled.
        mesh = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(ys) + 1) - 0.5, grid, shading="flat",
                             cmap="viridis", norm=norm)
        for j in range(len(ys)):
            for i in range(len(xs)):
                if complete[j, i]:
                    ax.text(i, j, tick(float(grid[j, i])), ha="center", va="center", fontsize=8, color="w")
                elif counts[j, i]:
                    ax.text(i, j, f"{int(counts[j, i])} of {int(cases[j, i])}", ha="center", va="center", fontsize=7)
        fig.colorbar(mesh, ax=ax, label=VALUES[value] + scale_note, extend=extend)
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([tick(x) for x in xs])
        ax.set_yticks(range(len(ys)))
        ax.set_yticklabels([tick(y) for y in ys])
        ax.set_xlabel(axis_label(con, args.x))
        ax.set_ylabel(axis_label(con, args.y))
        averaged = ""
        if cases.max() > 1:
            averaged = "\nmean over " + ", ".join(f"{c} ({n} values)" for c, n in others)
            if (counts < cases).any():
                averaged += "; 'k of n': only k of the cell's n cases have one"
        ax.set_title(f"{study_name(con)}: {VALUES[value].split(' [')[0]}{where_note(args)}; blank: none predicted{averaged}",
                     fontsize=9)
    save(fig, output_path(con, args, "map", []), extra=extra if args.x == "speed_rpm" else [])


