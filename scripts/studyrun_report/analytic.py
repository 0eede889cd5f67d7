"""The analytic sections: the whirl/whip map over the swept parameters (one
panel per value of any further swept axis: never averaged across one) and
the friction curves mu*(Omega) of Eq. (12)."""
import numpy as np
import plotly.graph_objects as go

from .cases import fmt
from .html import Section

VALUES = [("whip_hz", "whip frequency", "Hz"), ("onset_rpm", "whip onset speed", "rpm"),
          ("friction_threshold", "friction threshold", "-")]
MAX_PANELS = 24
MAX_CURVES = 8


def layout(**kw):
    base = dict(template="plotly_white", margin=dict(l=70, r=30, t=60, b=60), height=460,
                hoverlabel=dict(align="left"), font=dict(size=12))
    base.update(kw)
    return base


def colour_range(values):
    """A colour range that one outlier cannot swamp: clipped at the 95th percentile where the top is far above it."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return None, None, False
    lo, hi, p95 = v.min(), v.max(), np.percentile(v, 95)
    if v.size >= 5 and hi - lo > 0 and (hi - p95) > 2 * (p95 - lo):
        return lo, p95, True
    return lo, hi, False


def whip_map(db, labels):
    frame = db.frame("analytic", with_cases=True)
    swept = [c for c in labels.swept if c in frame.columns]
    if frame.empty or not swept:
        return None
    units = db.units("cases", swept)

    def unit(c):
        return f" [{units[c]}]" if units.get(c) and units[c] != "-" else ""

    s = Section("analytic-map", "Analytic whirl and whip map",
                "The extended Black model's whip frequency of every case (Eqs. 7, 12, 27); hover a cell for the case, "
                "its onset speed and friction threshold. A blank cell: no whip predicted in the sweep.")
    hover_rows = []
    for r in frame.to_dict("records"):
        # .get: a database of an earlier release lacks some columns (whip_search came with schema step 5).
        hover_rows.append(labels.text(r["case_id"], f"whip = {fmt(r.get('whip_hz'))} Hz",
                                      f"onset = {fmt(r.get('onset_rpm'))} rpm",
                                      f"friction threshold = {fmt(r.get('friction_threshold'))}",
                                      f"bands = {fmt(r.get('band_count'))}"
                                      + (f", search: {r['whip_search']}" if "whip_search" in r else "")))
    frame = frame.assign(_hover=hover_rows)
    zmin, zmax, clipped = colour_range(frame["whip_hz"].tolist())
    if len(swept) == 1:
        x = swept[0]
        f = frame.sort_values(x)
        fig = go.Figure(go.Scatter(x=f[x], y=f["whip_hz"], mode="lines+markers", text=f["_hover"], hoverinfo="text",
                                   name="whip frequency"))
        fig.update_layout(**layout(title=f"{db_title(db)}: whip frequency against {x}",
                                   xaxis_title=x + unit(x), yaxis_title="whip frequency [Hz]"))
        s.figure("fig-analytic-map", fig.to_plotly_json())
        return s
    x, y = swept[0], swept[1]
    others = swept[2:]
    xs = sorted(frame[x].unique())
    ys = sorted(frame[y].unique())
    groups = [((), frame)] if not others else list(frame.groupby(others, sort=True))
    # A grid (every x with every y in each panel) is a heatmap; a space-filling design (sweep.sample: every case
    # its own value of every axis) would be a sparse, enormous grid: its cases are points, coloured by the value.
    if len(xs) * len(ys) > 4 * max(len(g) for _, g in groups) or len(groups) > 4 * MAX_PANELS:
        has = frame[frame["whip_hz"].notna()]
        none = frame[frame["whip_hz"].isna()]
        fig = go.Figure()
        if len(none):
            fig.add_trace(go.Scatter(x=none[x], y=none[y], mode="markers", text=none["_hover"], hoverinfo="text",
                                     marker=dict(color="#bbbbbb", size=6), name="no whip predicted"))
        fig.add_trace(go.Scatter(x=has[x], y=has[y], mode="markers", text=has["_hover"], hoverinfo="text",
                                 marker=dict(color=has["whip_hz"], colorscale="Viridis", cmin=zmin, cmax=zmax, size=7,
                                             colorbar=dict(title="whip [Hz]" + (f"<br>clipped at {fmt(zmax)}"
                                                                                if clipped else ""))),
                                 name="whip frequency"))
        fig.update_layout(**layout(title=f"{db_title(db)}: whip frequency of each case over {x} and {y}",
                                   xaxis_title=x + unit(x), yaxis_title=y + unit(y)))
        s.figure("fig-analytic-map", fig.to_plotly_json(),
                 f"{len(frame)} cases of a design that varies {', '.join(swept)}: each a point (hover for all its values); "
                 "grey: no whip predicted." if others else "")
        return s
    combos = [key if isinstance(key, tuple) else (key,) for key, _ in groups]
    shown = combos[:MAX_PANELS]
    traces, names = [], []
    for combo, (_, sub) in zip(shown, groups):
        z = [[None] * len(xs) for _ in ys]
        text = [[""] * len(xs) for _ in ys]
        for r in sub.to_dict("records"):
            i, j = ys.index(r[y]), xs.index(r[x])
            z[i][j] = r["whip_hz"]
            text[i][j] = r["_hover"]
        name = ", ".join(f"{o} = {fmt(v)}" for o, v in zip(others, combo))
        names.append(name)
        traces.append(go.Heatmap(x=[fmt(v) for v in xs], y=[fmt(v) for v in ys], z=z, text=text, hoverinfo="text",
                                 zmin=zmin, zmax=zmax, colorscale="Viridis", visible=not traces,
                                 colorbar=dict(title="whip [Hz]" + (f"<br>clipped at {fmt(zmax)}" if clipped else "")),
                                 name=name or "whip frequency", hoverongaps=False))
    fig = go.Figure(traces)
    title = f"{db_title(db)}: whip frequency over {x} and {y}"
    menus = []
    if others:
        buttons = [dict(label=n, method="update", args=[{"visible": [k == i for k in range(len(shown))]},
                                                         {"title": f"{title}<br><sub>{n}</sub>"}])
                   for i, n in enumerate(names)]
        menus = [dict(buttons=buttons, direction="down", x=0, xanchor="left", y=1.18, yanchor="top")]
        title = f"{title}<br><sub>{names[0]}</sub>"
    fig.update_layout(**layout(title=dict(text=title, y=0.97), updatemenus=menus, margin=dict(l=80, r=30, t=110, b=60),
                               xaxis=dict(title=x + unit(x), type="category"),
                               yaxis=dict(title=y + unit(y), type="category")))
    note = ""
    if others:
        note = (f"{', '.join(others)} also vary: each of its values is a panel of its own (the menu), never a mean."
                + (f" The first {MAX_PANELS} of {len(combos)} panels are drawn." if len(combos) > MAX_PANELS else ""))
    if clipped:
        note += f" The colour scale is clipped at the 95th percentile ({fmt(zmax)} Hz); hover shows every value."
    s.figure("fig-analytic-map", fig.to_plotly_json(), note.strip())
    return s


def friction_curves(db, labels):
    if db.count("friction_curve") == 0:
        return None
    cases = [r[0] for r in db.con.execute("SELECT DISTINCT case_id FROM friction_curve ORDER BY case_id")]
    shown = cases[:MAX_CURVES]
    fig = go.Figure()
    shapes = []
    mus = []
    palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"]
    for n, c in enumerate(shown):
        colour = palette[n % len(palette)]
        pts = np.array(db.con.execute("SELECT frequency_hz, ifnull(mu_required, 'nan') FROM friction_curve WHERE case_id = ? "
                                      "ORDER BY i", (c,)).fetchall(), dtype=float)
        f, mu = pts[:, 0], pts[:, 1].copy()
        mu[np.where(np.abs(np.diff(mu)) > 1.0)[0]] = np.nan  # mu* jumps through infinity: break the line
        mu_c = db.con.execute("SELECT contact_friction FROM cases WHERE case_id = ?", (c,)).fetchone()[0]
        mus.append(mu_c)
        fig.add_trace(go.Scatter(x=f, y=mu, mode="lines", line=dict(color=colour), name=labels.short[c],
                                 text=[labels.text(c, f"Ω = {fv:.4g} Hz", f"μ* = {m:.4g}") for fv, m in zip(f, mu)],
                                 hoverinfo="text"))
        fig.add_trace(go.Scatter(x=[f[0], f[-1]], y=[mu_c, mu_c], mode="lines", line=dict(color=colour, dash="dash", width=1),
                                 name=f"case {c}: specified μ = {fmt(mu_c)}", hoverinfo="skip"))
        for low, high in db.con.execute("SELECT low_hz, high_hz FROM whirl_ranges WHERE case_id = ?", (c,)):
            shapes.append(dict(type="rect", xref="x", yref="paper", x0=low, x1=high, y0=0, y1=1, fillcolor=colour,
                               opacity=0.1, line=dict(width=0)))
        w = db.con.execute("SELECT whip_hz FROM whip WHERE case_id = ?", (c,)).fetchone()
        if w:
            shapes.append(dict(type="line", xref="x", yref="paper", x0=w[0], x1=w[0], y0=0, y1=1,
                               line=dict(color=colour, dash="dot", width=1.5)))
    top = max(mus) if mus else 0.25
    fig.update_layout(**layout(title=f"{db_title(db)}: required friction μ*(Ω), Eq. (12); whirl bands shaded, whip dotted",
                               xaxis_title="backward precession frequency Ω [Hz]", yaxis_title="required friction μ* [-]",
                               yaxis=dict(range=[-2 * top, 4 * top]), shapes=shapes, height=500))
    s = Section("friction-curves", "Friction curves",
                "Whirl exists where the specified μ (dashed) lies above the required μ*(Ω) in a band where Re S < 0 "
                "(shaded); whip sets in where μ* jumps through infinity (dotted).")
    s.figure("fig-friction-curves", fig.to_plotly_json(),
             f"The first {MAX_CURVES} of {len(cases)} cases." if len(cases) > MAX_CURVES else "")
    return s


def db_title(db):
    row = db.con.execute("SELECT study FROM runs ORDER BY run_id DESC LIMIT 1").fetchone()
    return row[0] if row else "study"
