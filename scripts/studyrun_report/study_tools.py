"""The sections of the study tools: refinement brackets (regime_boundaries),
Sobol sensitivity indices, and the responses to unbalance (Black's
synchronous rub, and an unbalance_response view where the database has one)."""
import plotly.graph_objects as go

from .analytic import db_title, layout
from .cases import fmt
from .html import Section


def brackets(db, labels):
    if db.count("regime_boundaries") == 0:
        return None
    frame = db.frame("regime_boundaries")
    fig = go.Figure()
    for axis, g in frame.groupby("axis", sort=True):
        ys = [f"{labels.short[int(r.case_id)]}" + (f" @ {fmt(r.speed_rpm)} rpm" if "speed_rpm" in g and r.speed_rpm == r.speed_rpm
                                                      and r.speed_rpm is not None else "") for r in g.itertuples()]
        mid = (g["below_value"] + g["above_value"]) / 2
        half = (g["above_value"] - g["below_value"]) / 2
        fig.add_trace(go.Scatter(
            x=mid, y=ys, mode="markers", error_x=dict(type="data", array=half, visible=True), name=f"observed bracket: {axis}",
            marker=dict(symbol="line-ns-open", size=12),
            text=[labels.text(r.case_id, f"{axis}: {r.regime_below} below {fmt(r.below_value)}, {r.regime_above} above "
                                         f"{fmt(r.above_value)}", f"width {fmt(r.width)}, analytic {fmt(r.analytic_value)}")
                  for r in g.itertuples()], hoverinfo="text"))
        sel = g["analytic_value"].notna()
        if sel.any():
            fig.add_trace(go.Scatter(x=g["analytic_value"][sel], y=[y for y, s in zip(ys, sel) if s], mode="markers",
                                     marker=dict(symbol="diamond", size=9, color="black"), name=f"analytic value: {axis}",
                                     hoverinfo="x+name"))
    fig.update_layout(**layout(title=f"{db_title(db)}: where the observed regime changes (brackets) and the analytic value",
                               xaxis_title="value along the boundary's axis (rpm for speeds)", yaxis=dict(type="category"),
                               height=max(320, 160 + 30 * len(frame)), legend=dict(orientation="h", y=-0.25)))
    s = Section("brackets", "Refinement brackets",
                "Each bar is the bracket of one regime change between neighbouring runs (`regime_boundaries`); the "
                "diamond is the analytic model's value for that boundary.")
    s.figure("fig-brackets", fig.to_plotly_json())
    s.table("table-brackets", frame)
    return s


def sensitivity(db, labels):
    if db.count("sensitivity") == 0:
        return None
    frame = db.frame("sensitivity")
    s = Section("sensitivity", "Sensitivity indices",
                "Sobol indices of each output (`studyrun sensitivity`): first order S_i and total S_Ti with their 95 % "
                "bootstrap intervals.")
    for n, (output, g) in enumerate(frame.groupby("output", sort=True)):
        g = g.sort_values("total", ascending=True)
        names = [p.replace("model.", "") for p in g["parameter"]]
        fig = go.Figure()
        for col, lo, hi, label, colour in (("first_order", "first_low", "first_high", "first order S_i", "#1f77b4"),
                                           ("total", "total_low", "total_high", "total S_Ti", "#ff7f0e")):
            fig.add_trace(go.Bar(x=g[col], y=names, orientation="h", name=label, marker_color=colour,
                                 error_x=dict(type="data", array=(g[hi] - g[col]).clip(lower=0),
                                              arrayminus=(g[col] - g[lo]).clip(lower=0)),
                                 hovertemplate="%{y}: %{x:.3f}<extra>" + label + "</extra>"))
        fig.update_layout(**layout(title=f"{db_title(db)}: what drives {output} ({int(g['rows'].iloc[0])} base rows)",
                                   barmode="group", xaxis_title="Sobol index [-]", height=max(300, 140 + 45 * len(g))))
        s.figure(f"fig-sensitivity-{n}", fig.to_plotly_json())
    return s


def unbalance(db, labels):
    """Black's synchronous full-annular rub (synchronous_rub) and an unbalance_response view, where they have rows."""
    views = [v for v in ("synchronous_rub", "unbalance_response") if db.count(v) > 0]
    if not views:
        return None
    s = Section("unbalance", "Unbalance response",
                "The response to the rotor's imbalance against running speed, per case.")
    for v in views:
        frame = db.frame(v)
        cols = list(frame.columns)
        x = "speed_rpm" if "speed_rpm" in cols else None
        ys = [c for c in cols if c not in ("case_id", "speed_rpm", "i", "k") and frame[c].dtype.kind in "fi"]
        if v == "synchronous_rub":
            ys = ["normal_force_n"]
        group = [c for c in cols if c == "case_id" or (frame[c].dtype.kind == "O" and c not in ("status", "error"))]
        if x is None or not ys:
            s.table(f"table-{v}", frame)
            continue
        units = frame.attrs["units"]
        y = ys[0]
        fig = go.Figure()
        for key, g in frame.groupby(group, sort=True) if group else [((), frame)]:
            key = key if isinstance(key, tuple) else (key,)
            info = dict(zip(group, key))
            cid = info.get("case_id")
            name = ", ".join(f"{k} {fmt(val)}" for k, val in info.items())
            g = g.sort_values(x)
            fig.add_trace(go.Scatter(x=g[x], y=g[y], mode="lines+markers", name=name,
                                     text=[labels.text(cid, name, f"{fmt(a)} rpm: {y} = {fmt(b)}") if cid is not None else name
                                           for a, b in zip(g[x], g[y])], hoverinfo="text"))
        unit = units.get(y)
        fig.update_layout(**layout(title=f"{db_title(db)}: {v}", xaxis_title="running speed [rpm]",
                                   yaxis_title=y + (f" [{unit}]" if unit and unit != "-" else "")))
        s.figure(f"fig-{v.replace('_', '-')}", fig.to_plotly_json())
    return s
