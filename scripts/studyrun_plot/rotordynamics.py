"""bode, polar and mode-shape: the unbalance response and the mode shapes of
issue 21's analyses (the `unbalance_response`, `critical_speeds` and
`mode_shapes` views). Amplitudes are 0-peak, as stored."""
from .common import MissingData, case_label, case_row, output_path, pyplot, save, study_name


def _response(con, c):
    try:
        rows = con.execute("SELECT probe, speed_rpm, amplitude_m, phase_deg FROM unbalance_response "
                           "WHERE case_id = ? ORDER BY probe, speed_rpm", (c,)).fetchall()
    except Exception as e:  # a database written before the unbalance response existed
        raise MissingData(f"the database has no unbalance_response view ({e}): run a study with analyses.unbalance") from e
    if not rows:
        raise MissingData(f"case {c} has no unbalance response: add analyses.unbalance to the study")
    probes = {}
    for probe, speed, amplitude, phase in rows:
        probes.setdefault(probe, ([], [], []))
        for column, value in zip(probes[probe], (speed, amplitude, phase)):
            column.append(value)
    return probes


def _criticals(con, c):
    try:
        return [r[0] for r in con.execute("SELECT speed_rpm FROM critical_speeds WHERE case_id = ? ORDER BY speed_rpm", (c,))]
    except Exception:
        return []


def _case(args, kind):
    if not args.case:
        raise MissingData(f"{kind} needs --case N")
    return args.case[0]


def bode(con, args):
    """Amplitude (log) and phase of every probe against running speed, the critical speeds marked."""
    c = _case(args, "bode")
    probes = _response(con, c)
    case = case_row(con, c)
    plt = pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    for probe, (speeds, amplitudes, phases) in sorted(probes.items()):
        top.semilogy(speeds, [a * 1e6 for a in amplitudes], lw=1.2, label=f"probe {probe}")
        bottom.plot(speeds, phases, ".", ms=2)
    for s in _criticals(con, c):
        for ax in (top, bottom):
            ax.axvline(s, color="k", lw=0.6, ls=":")
        top.annotate(f"{s:.0f} rpm", (s, 1), xycoords=("data", "axes fraction"), fontsize=7, ha="left", va="top",
                     rotation=90)
    top.set_ylabel("amplitude, 0-peak [µm]")
    bottom.set_ylabel("phase [deg]")
    bottom.set_ylim(-180, 180)
    bottom.set_yticks(range(-180, 181, 90))
    bottom.set_xlabel("running speed [rpm]")
    top.legend(fontsize=8)
    top.set_title(f"{study_name(con)}: unbalance response (Bode), {case_label(con, case)}")
    save(fig, output_path(con, args, "bode", [c]))


def polar(con, args):
    """The response phasor of every probe as the speed rises (a Nyquist plot of the response)."""
    import math

    c = _case(args, "polar")
    probes = _response(con, c)
    case = case_row(con, c)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 7))
    for probe, (speeds, amplitudes, phases) in sorted(probes.items()):
        x = [a * 1e6 * math.cos(math.radians(p)) for a, p in zip(amplitudes, phases)]
        y = [a * 1e6 * math.sin(math.radians(p)) for a, p in zip(amplitudes, phases)]
        line, = ax.plot(x, y, lw=1.0, label=f"probe {probe}")
        ax.plot(x[:1], y[:1], "o", color=line.get_color(), ms=4)
        ax.annotate(f"{speeds[0]:.0f} rpm", (x[0], y[0]), fontsize=7)
        top = max(range(len(amplitudes)), key=lambda i: amplitudes[i])
        ax.annotate(f"{speeds[top]:.0f} rpm", (x[top], y[top]), fontsize=7)
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("in phase with the unbalance, 0-peak [µm]")
    ax.set_ylabel("leading by 90°, 0-peak [µm]")
    ax.legend(fontsize=8)
    ax.set_title(f"{study_name(con)}: unbalance response (polar), {case_label(con, case)}")
    save(fig, output_path(con, args, "polar", [c]))


def mode_shape(con, args):
    """The x amplitude of the lowest modes along the rotor at one speed (default: the lowest stored)."""
    c = _case(args, "mode-shape")
    try:
        speeds = [r[0] for r in con.execute("SELECT DISTINCT speed_rpm FROM mode_shapes WHERE case_id = ? ORDER BY 1", (c,))]
    except Exception as e:
        raise MissingData(f"the database has no mode_shapes view ({e}): run a study with analyses.modal.shapes: true") from e
    if not speeds:
        raise MissingData(f"case {c} has no mode shapes: set analyses.modal.shapes: true")
    speed = args.speed if args.speed is not None else speeds[0]
    if not any(abs(s - speed) < 1e-9 for s in speeds):
        raise MissingData(f"case {c} has no mode shapes at {speed:g} rpm; they are at {', '.join(f'{s:g}' for s in speeds)} rpm")
    rows = con.execute("SELECT s.whirl, s.k, s.z, s.x_amplitude, s.x_phase_deg, m.frequency_hz, m.log_decrement "
                       "FROM mode_shapes s JOIN modes m USING (case_id, speed_rpm, whirl, k) "
                       "WHERE s.case_id = ? AND abs(s.speed_rpm - ?) < 1e-9 ORDER BY s.whirl, s.k, s.z", (c, speed)).fetchall()
    import math

    modes = {}
    for whirl, k, z, amplitude, phase, f, delta in rows:
        modes.setdefault((whirl, k, f, delta), ([], []))
        modes[(whirl, k, f, delta)][0].append(z)
        # A signed deflection: the amplitude along the phase of the largest station (0 there).
        modes[(whirl, k, f, delta)][1].append(amplitude * math.cos(math.radians(phase)))
    case = case_row(con, c)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    for (whirl, k, f, delta), (z, v) in sorted(modes.items()):
        ax.plot(z, v, "-" if whirl == "forward" else "--", lw=1.2,
                label=f"{whirl} {k}: {f:.1f} Hz, δ = {delta:.3f}" if delta is not None else f"{whirl} {k}: {f:.1f} Hz")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("z along the rotor [m]")
    ax.set_ylabel("x deflection, normalised [-]")
    ax.legend(fontsize=7)
    ax.set_title(f"{study_name(con)}: mode shapes at {speed:g} rpm, {case_label(con, case)}")
    save(fig, output_path(con, args, "mode-shape", [c]))
