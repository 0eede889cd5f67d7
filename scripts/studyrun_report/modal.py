"""The modal sections: the Campbell diagram with each whirl mode's log
decrement, and the mode shapes where the database has them."""
import math

import plotly.graph_objects as go

from .analytic import db_title, layout
from .cases import fmt
from .html import Section
from studyrun_plot.campbell import critical_speeds as crossings  # 1x crossings, linear between samples

MAX_CASES = 6


def log_decrement(zeta):
    """delta = 2 pi zeta / sqrt(1 - zeta^2): the logarithmic decrement of a mode of damping ratio zeta."""
    if zeta is None or zeta >= 1:
        return None
    return 2 * math.pi * zeta / math.sqrt(1 - zeta * zeta)


def campbell(db, labels):
    if db.count("modes") == 0:
        return None
    cols = db.columns("modes")
    has_delta = "log_decrement" in cols
    cases = [r[0] for r in db.con.execute("SELECT DISTINCT case_id FROM modes ORDER BY case_id")]
    s = Section("campbell", "Campbell diagram",
                "Whirl frequencies of the full model against running speed; forward (solid) and backward (dashed) "
                "branches, each point coloured by its log decrement δ (hover for the values). A forward branch "
                "crossing 1× is a critical speed an unbalance excites; a backward crossing is listed apart: "
                "unbalance does not excite backward modes on isotropic supports.")
    for c in cases[:MAX_CASES]:
        delta_sql = "log_decrement" if has_delta else "NULL"
        rows = db.con.execute(f"SELECT speed_rpm, whirl, k, frequency_hz, damping_ratio, {delta_sql} FROM modes "
                              "WHERE case_id = ? ORDER BY whirl, k, speed_rpm", (c,)).fetchall()
        branches = {}
        for speed, whirl, k, f, zeta, delta in rows:
            d = delta if delta is not None else log_decrement(zeta)
            branches.setdefault((whirl, k), []).append((speed, f, zeta, d))
        fig = go.Figure()
        px, py, pc, pt = [], [], [], []
        # Forward first, backward on top: with dashes over a wider solid line both stay visible where they coincide.
        for (whirl, k), pts in sorted(branches.items(), key=lambda kv: (kv[0][0] != "forward", kv[0][1])):
            forward = whirl == "forward"
            fig.add_trace(go.Scatter(x=[p[0] for p in pts], y=[p[1] for p in pts], mode="lines",
                                     line=dict(color="#d73027" if forward else "#4575b4", width=3 if forward else 1.5,
                                               dash="solid" if forward else "dash"),
                                     name=f"{whirl} {k}", legendgroup=whirl, hoverinfo="skip"))
            for speed, f, zeta, d in pts:
                px.append(speed)
                py.append(f)
                pc.append(d)
                pt.append(labels.text(c, f"{whirl} mode {k}", f"{fmt(speed)} rpm: {fmt(f)} Hz", f"ζ = {fmt(zeta)}, δ = {fmt(d)}"))
        fig.add_trace(go.Scatter(x=px, y=py, mode="markers", text=pt, hoverinfo="text", name="log decrement δ",
                                 marker=dict(size=6, color=pc, colorscale="Viridis", showscale=True,
                                             colorbar=dict(title="log<br>decrement δ"))))
        top = max(r[0] for r in rows)
        fig.add_trace(go.Scatter(x=[0, top], y=[0, top / 60], mode="lines", line=dict(color="black", width=1),
                                 name="1× (synchronous)", hoverinfo="skip"))
        fwd, bwd = [], []
        for (whirl, k), pts in branches.items():
            for x in crossings([p[0] for p in pts], [p[1] for p in pts]):
                (fwd if whirl == "forward" else bwd).append((x, k))
        if fwd:
            fig.add_trace(go.Scatter(x=[x for x, _ in fwd], y=[x / 60 for x, _ in fwd], mode="markers",
                                     marker=dict(color="black", size=10, symbol="circle"), name="critical speed (forward)",
                                     text=[f"forward mode {k} crosses 1× at {x:.0f} rpm" for x, k in fwd], hoverinfo="text"))
        if bwd:
            fig.add_trace(go.Scatter(x=[x for x, _ in bwd], y=[x / 60 for x, _ in bwd], mode="markers",
                                     marker=dict(color="black", size=10, symbol="circle-open"),
                                     name="backward crossing (not excited by unbalance)",
                                     text=[f"backward mode {k} crosses 1× at {x:.0f} rpm" for x, k in bwd], hoverinfo="text"))
        fig.update_layout(**layout(title=f"{db_title(db)}: Campbell diagram, {labels.short[c]}", height=600,
                                   xaxis_title="running speed [rpm]", yaxis_title="whirl frequency [Hz]",
                                   legend=dict(orientation="h", y=-0.18)))
        listing = ", ".join(f"{x:.0f} rpm (mode {k})" for x, k in sorted(fwd)) or "none in range"
        blisting = ", ".join(f"{x:.0f} rpm (mode {k})" for x, k in sorted(bwd)) or "none"
        s.figure(f"fig-campbell-{c}", fig.to_plotly_json(),
                 f"Critical speeds (forward crossings of 1×): {listing}. Backward crossings: {blisting}.")
    if len(cases) > MAX_CASES:
        s.html(f'<p class="note">The first {MAX_CASES} of {len(cases)} cases are drawn.</p>')
    return s


POSITION = ("z", "z_m", "location_m", "position_m", "axial_position_m", "node_z_m")


def mode_shapes(db, labels):
    """mode_shapes, where the database has it: each shape along the rotor (its axial column and its numeric shape columns)."""
    if db.count("mode_shapes") == 0:
        return None
    frame = db.frame("mode_shapes")
    cols = list(frame.columns)
    position = next((c for c in POSITION if c in cols), next((c for c in cols if c.endswith("_m")), None))
    keys = [c for c in ("case_id", "speed_rpm", "whirl", "k", "mode") if c in cols]
    values = [c for c in cols if c not in keys and c != position and c not in ("i", "node")
              and frame[c].dtype.kind in "fi"]
    # The amplitudes where the view has them (mode_shapes: x and y amplitude, and their phases).
    values = [c for c in values if c.endswith("_amplitude")] or values
    s = Section("mode-shapes", "Mode shapes", "Each mode's shape along the rotor (the `mode_shapes` view).")
    if position is None or not values:
        s.table("table-mode-shapes", frame)
        return s
    fig = go.Figure()
    groups = list(frame.groupby(keys, sort=True)) if keys else [((), frame)]
    for n, (key, g) in enumerate(groups[:40]):
        key = key if isinstance(key, tuple) else (key,)
        name = ", ".join(f"{k} {fmt(v)}" for k, v in zip(keys, key))
        g = g.sort_values(position)
        cid = dict(zip(keys, key)).get("case_id")
        for v in values[:2]:
            fig.add_trace(go.Scatter(x=g[position], y=g[v], mode="lines+markers", name=f"{name}: {v}",
                                     text=[labels.text(cid, name, f"{position} = {fmt(a)}", f"{v} = {fmt(b)}") if cid is not None
                                           else f"{name}<br>{v} = {fmt(b)}" for a, b in zip(g[position], g[v])],
                                     hoverinfo="text", visible=True if n < 6 else "legendonly"))
    fig.update_layout(**layout(title=f"{db_title(db)}: mode shapes", xaxis_title=f"{position} [m]",
                               yaxis_title=", ".join(values[:2]) + " [-]"))
    s.figure("fig-mode-shapes", fig.to_plotly_json(), "Click a legend entry to show or hide a mode." if len(groups) > 6 else "")
    return s
