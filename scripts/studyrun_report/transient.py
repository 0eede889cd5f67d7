"""The transient sections: the observed regime of every run against the
analytic prediction, and the orbit and full spectrum of the run chosen."""
import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from .analytic import db_title, layout
from .cases import fmt
from .html import Section, esc

REGIME_COLOURS = {"no_contact": "#bdbdbd", "partial_rub": "#fdae61", "forward_rub": "#74add1",
                  "backward_whirl": "#66bd63", "backward_whip": "#d73027", "failed": "#000000"}
MAX_RUNS = 40          # runs whose series the page carries
POINTS = 900           # points per orbit trace
SPECTRUM_POINTS = 700  # points of a spectrum


def settle_fraction(db):
    """analyses.transient.settle_fraction of the study as its latest run read it (0.6 when not given)."""
    import yaml

    try:
        study = yaml.safe_load(db.study_text()) or {}
        value = ((study.get("analyses") or {}).get("transient") or {}).get("settle_fraction", 0.6)
        return float(value)
    except (yaml.YAMLError, TypeError, ValueError, AttributeError):
        return 0.6


def regimes(db):
    try:
        return [r[0] for r in db.con.execute("SELECT name FROM regimes ORDER BY i")]
    except Exception:
        return list(REGIME_COLOURS)


def regime_map(db, labels):
    if db.count("whirl_whip_map") == 0:
        return None
    runs = db.con.execute("SELECT case_id, speed_rpm, regime, predicted_regime, precession_hz, slip_ratio, contact_fraction "
                          "FROM whirl_whip_map ORDER BY case_id, speed_rpm").fetchall()
    cases = sorted({r[0] for r in runs})
    rows = [labels.short[c] for c in cases]
    row_of = dict(zip(cases, rows))
    speeds = [r[1] for r in runs]
    # Speeds spanning a decade or more (40-3000 rpm) on a log axis: the physics is not in the left 5 %.
    log = min(speeds) > 0 and max(speeds) / min(speeds) >= 10
    fig = go.Figure()
    for name in regimes(db):
        sel = [r for r in runs if r[2] == name]
        if not sel:
            continue
        fig.add_trace(go.Scatter(
            x=[r[1] for r in sel], y=[row_of[r[0]] for r in sel], mode="markers", name=name,
            marker=dict(symbol="square", size=16, color=REGIME_COLOURS.get(name, "#888888"), line=dict(color="#333", width=0.5)),
            customdata=[f"{r[0]}:{r[1]:.9g}" for r in sel],
            text=[labels.text(r[0], f"{fmt(r[1])} rpm: <b>{r[2]}</b>", f"predicted: {r[3]}",
                              f"precession = {fmt(r[4])} Hz, slip = {fmt(r[5])}, contact = {fmt(r[6])}") for r in sel],
            hoverinfo="text"))
    # Every analytic whirl band of each case (not only the first), and its whip onset.
    first_band, first_onset = True, True
    for c in cases:
        for k, low, high in db.con.execute("SELECT k, low_rpm, high_rpm FROM whirl_ranges WHERE case_id = ? ORDER BY k", (c,)):
            fig.add_trace(go.Scatter(x=[low, high], y=[row_of[c], row_of[c]], mode="lines", line=dict(color="black", width=3),
                                     name="analytic whirl band", legendgroup="band", showlegend=first_band,
                                     text=[f"case {c}: band {k}, {fmt(low)}-{fmt(high)} rpm"] * 2, hoverinfo="text"))
            first_band = False
        w = db.con.execute("SELECT onset_rpm FROM whip WHERE case_id = ?", (c,)).fetchone()
        if w and w[0] is not None:
            fig.add_trace(go.Scatter(x=[w[0]], y=[row_of[c]], mode="markers", marker=dict(symbol="triangle-right", size=12,
                                     color="black"), name="analytic whip onset", legendgroup="onset", showlegend=first_onset,
                                     text=[f"case {c}: whip onset {fmt(w[0])} rpm"], hoverinfo="text"))
            first_onset = False
    fig.update_layout(**layout(
        title=f"{db_title(db)}: observed regime of each run (squares) and the analytic prediction (lines)",
        xaxis=dict(title="running speed [rpm]" + (" (log scale)" if log else ""), type="log" if log else "linear"),
        yaxis=dict(title="case", type="category", categoryorder="array", categoryarray=rows),
        height=max(320, 160 + 38 * len(rows)), legend=dict(orientation="h", y=-0.25)))
    s = Section("regime-map", "Transient regime map",
                "Each square is one transient run, coloured by the regime it showed; the black lines are the analytic "
                "whirl bands, the triangle the whip onset. Hover a run for its case and values; click one to see its orbit "
                "(where its series is stored).")
    s.figure("fig-regime-map", fig.to_plotly_json())
    return s


def decimate(a, n):
    if len(a) <= n:
        return a
    return a[np.linspace(0, len(a) - 1, n).round().astype(int)]


def round5(a):
    return [float(f"{v:.5g}") for v in a]


def full_spectrum(t, z):
    """Signed frequencies [Hz] and amplitudes of the complex motion z(t) (forward > 0, backward < 0), Hann-windowed.
    A whirl A e^{j w t} peaks at A times the window's sum (no one-sided doubling: the full spectrum keeps forward
    and backward apart), so the peak reads the orbit's radius."""
    dt = np.median(np.diff(t)) if len(t) > 1 else 1.0
    z = z - z.mean()
    w = np.hanning(len(z))
    spec = np.fft.fftshift(np.abs(np.fft.fft(z * w))) / max(w.sum(), 1e-300)
    return np.fft.fftshift(np.fft.fftfreq(len(z), dt)), spec


def run_figures(db, labels, case_id, speed, fraction):
    s = np.array(db.con.execute("SELECT t_s, rotor_x_m, rotor_y_m, stator_x_m, stator_y_m FROM series WHERE case_id = ? "
                                "AND abs(speed_rpm - ?) < 1e-9 ORDER BY i", (case_id, speed)).fetchall(), dtype=float)
    case = db.con.execute("SELECT contact_clearance, rotor_radius FROM cases WHERE case_id = ?", (case_id,)).fetchone()
    run = db.con.execute("SELECT regime, precession_hz FROM transient WHERE case_id = ? AND abs(speed_rpm - ?) < 1e-9",
                         (case_id, speed)).fetchone() or ("?", None)
    t = s[:, 0]
    keep = t >= fraction * t[-1]
    zr = s[keep, 1] + 1j * s[keep, 2]
    zs = s[keep, 3] + 1j * s[keep, 4]
    e = zr - zs
    clearance = case[0]
    window = f"last {100 * (1 - fraction):.3g} % of the run (settle_fraction {fraction:g})"
    orbit = make_subplots(rows=1, cols=2, subplot_titles=("rotor and stator at the contact", "relative motion in the clearance"),
                          horizontal_spacing=0.12)
    for z, name, colour, col in ((zr, "rotor Z_r(b)", "#1f77b4", 1), (zs, "stator Z_s", "#ff7f0e", 1),
                                 (e, "relative Z_r − Z_s", "#d62728", 2)):
        d = decimate(z, POINTS)
        orbit.add_trace(go.Scatter(x=round5(d.real * 1e3), y=round5(d.imag * 1e3), mode="lines", name=name,
                                   line=dict(color=colour, width=1), hoverinfo="skip"), row=1, col=col)
    phi = np.linspace(0, 2 * np.pi, 200)
    orbit.add_trace(go.Scatter(x=round5(clearance * 1e3 * np.cos(phi)), y=round5(clearance * 1e3 * np.sin(phi)), mode="lines",
                               name=f"clearance C_r = {clearance * 1e3:.4g} mm", line=dict(color="black", dash="dash"),
                               hoverinfo="skip"), row=1, col=2)
    prec = f", precession {run[1]:+.4g} Hz" if run[1] is not None else ""
    orbit.update_layout(**layout(title=dict(text=f"{db_title(db)}: {labels.short[case_id]}, {speed:g} rpm: {run[0]}{prec}"
                                            f"<br><sub>{window}; spin counter-clockwise</sub>"),
                                 height=500, margin=dict(l=70, r=30, t=120, b=60)))
    orbit.update_xaxes(title_text="x [mm]")
    orbit.update_yaxes(title_text="y [mm]", scaleanchor="x", row=1, col=1)
    orbit.update_yaxes(title_text="y [mm]", scaleanchor="x2", row=1, col=2)
    # Full spectrum of the relative motion (forward > 0, backward < 0) over the same window, Hann-windowed.
    freqs, spec = full_spectrum(t[keep], e)
    peak = abs(freqs[np.argmax(spec)]) if len(spec) else 1.0
    rolling = speed / 60 * case[1] / clearance
    fmax = min(freqs.max() if len(freqs) else 1.0, 3 * max(peak, rolling, speed / 60, 1.0))
    band = np.abs(freqs) <= fmax
    f_b, a_b = freqs[band], spec[band] * 1e3
    if len(f_b) > SPECTRUM_POINTS:  # keep the peaks: the maximum of each of SPECTRUM_POINTS bins
        edges = np.linspace(0, len(f_b), SPECTRUM_POINTS + 1).astype(int)
        idx = [lo + int(np.argmax(a_b[lo:hi])) for lo, hi in zip(edges[:-1], edges[1:]) if hi > lo]
        f_b, a_b = f_b[idx], a_b[idx]
    spectrum = go.Figure(go.Scatter(x=round5(f_b), y=round5(a_b), mode="lines", name="|Z_r − Z_s| spectrum",
                                    line=dict(color="#d62728"), hovertemplate="%{x:.4g} Hz: %{y:.4g} mm<extra></extra>"))
    shapes = [dict(type="line", xref="x", yref="paper", x0=-rolling, x1=-rolling, y0=0, y1=1,
                   line=dict(color="green", dash="dashdot"))]
    names = [f"rolling −ωr/C_r = {-rolling:.4g} Hz (green)"]
    w = db.con.execute("SELECT whip_hz FROM whip WHERE case_id = ?", (case_id,)).fetchone()
    if w:
        shapes.append(dict(type="line", xref="x", yref="paper", x0=-w[0], x1=-w[0], y0=0, y1=1,
                           line=dict(color="black", dash="dot")))
        names.append(f"analytic whip −{w[0]:.4g} Hz (dotted)")
    spectrum.update_layout(**layout(title=dict(text=f"full spectrum of the relative motion, {speed:g} rpm<br><sub>"
                                               + "; ".join(names) + f"; {window}</sub>"),
                                    xaxis_title="precession frequency [Hz] (negative = backward)",
                                    yaxis_title="amplitude [mm]", shapes=shapes, height=380,
                                    margin=dict(l=70, r=30, t=90, b=60)))
    label = f"{labels.short[case_id]}, {speed:g} rpm: {run[0]}"
    return label, orbit.to_plotly_json(), spectrum.to_plotly_json()


def orbits(db, labels):
    if db.count("series") == 0:
        return None, []
    stored = db.con.execute("SELECT DISTINCT s.case_id, s.speed_rpm, t.regime FROM series s LEFT JOIN transient t ON "
                            "t.case_id = s.case_id AND abs(t.speed_rpm - s.speed_rpm) < 1e-9 ORDER BY 1, 2").fetchall()
    fraction = settle_fraction(db)
    runs = []
    for case_id, speed, _ in stored[:MAX_RUNS]:
        label, orbit, spectrum = run_figures(db, labels, case_id, speed, fraction)
        runs.append(dict(key=f"{case_id}:{speed:.9g}", label=label, orbit=orbit, spectrum=spectrum))
    # The first run that touched the stator is shown first.
    first = next((i for i, r in enumerate(stored[:MAX_RUNS]) if r[2] not in (None, "no_contact", "failed")), 0)
    s = Section("orbits", "Orbits and spectra of the runs",
                "Choose a run (or click it on the regime map): its orbits at the contact and the full spectrum of the "
                "relative motion, over the window the averages use.")
    options = "".join(f'<option value="{i}"{" selected" if i == first else ""}>{esc(r["label"])}</option>'
                      for i, r in enumerate(runs))
    s.html(f'<label>run: <select id="run-select">{options}</select></label>')
    s.figure("fig-orbit", runs[first]["orbit"])
    s.figure("fig-spectrum", runs[first]["spectrum"],
             f"The page carries the first {MAX_RUNS} of {len(stored)} stored runs." if len(stored) > MAX_RUNS else "")
    return s, runs
