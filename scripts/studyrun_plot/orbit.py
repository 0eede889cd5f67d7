"""orbit: rotor and stator orbits at the contact and their relative motion inside the clearance."""
import textwrap

from .common import MissingData, case_label, case_row, output_path, pyplot, save, series, settle_fraction, study_name


def plot(con, args):
    import numpy as np

    if not args.case:
        raise MissingData("orbit needs --case N (and --speed RPM)")
    c = args.case[0]
    case = case_row(con, c)
    speed, s = series(con, c, args.speed)
    run = con.execute("SELECT regime, precession_hz FROM transient WHERE case_id = ? AND abs(speed_rpm - ?) < 1e-9",
                      (c, speed)).fetchone()
    clearance = case["contact_clearance"]
    t = s[:, 0]
    fraction = settle_fraction(con)  # the window the run's averages use, as the study set it
    keep = t >= fraction * t[-1]
    zr = s[keep, 1] + 1j * s[keep, 2]
    zs = s[keep, 3] + 1j * s[keep, 4]
    e = zr - zs
    plt = pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 5.6))
    fig.subplots_adjust(wspace=0.3, top=0.8)
    a1.plot(zr.real * 1e3, zr.imag * 1e3, lw=0.7, label="rotor $Z_r(b)$")
    a1.plot(zs.real * 1e3, zs.imag * 1e3, lw=0.7, label="stator $Z_s$")
    a1.set_aspect("equal")
    a1.set_xlabel("x [mm]")
    a1.set_ylabel("y [mm]")
    a1.set_title(f"orbits at the contact\n(last {100 * (1 - fraction):.3g} % of the run, settle_fraction {fraction:g})",
                 fontsize=10)
    a1.legend(fontsize=8)
    phi = np.linspace(0, 2 * np.pi, 400)
    # The relative orbit rides on the clearance in contact: draw the circle on
    # top, in a colour of its own, so that it stays visible.
    a2.plot(e.real * 1e3, e.imag * 1e3, lw=0.7, color="C3", label="relative $Z_r - Z_s$", zorder=2)
    a2.plot(clearance * 1e3 * np.cos(phi), clearance * 1e3 * np.sin(phi), color="k", ls=(0, (4, 3)), lw=1.3, zorder=5,
            label=f"clearance $C_r$ = {clearance*1e3:g} mm")
    # Precession direction: an arrow along an eighth of a turn of the relative orbit.
    turned = np.abs(np.unwrap(np.angle(e)) - np.angle(e[0]))
    k = int(np.argmax(turned > np.pi / 10)) or 1
    a2.annotate("", xy=(e[k].real * 1e3, e[k].imag * 1e3), xytext=(e[0].real * 1e3, e[0].imag * 1e3),
                arrowprops=dict(arrowstyle="-|>", color="C3", lw=1.5))
    a2.set_aspect("equal")
    a2.set_xlabel("x [mm]")
    a2.set_ylabel("y [mm]")
    if run and run[1] is not None:
        direction = "backward" if run[1] < 0 else "forward"
        a2.set_title(f"relative motion: {run[0]}\n{direction} precession {run[1]:+.3f} Hz", fontsize=10)
    else:  # no contact in the window: no precession is defined
        a2.set_title(f"relative motion: {run[0] if run else '?'}", fontsize=10)
    a2.legend(fontsize=8, loc="lower right")
    # Wrapped, and kept in the saved box (save() adds the suptitle): it was cropped off before.
    fig.suptitle("\n".join(textwrap.wrap(f"{study_name(con)}: {case_label(con, case)}, {speed:g} rpm "
                                         "(spin counter-clockwise)", 90)), fontsize=12)
    save(fig, output_path(con, args, "orbit", [c], speed))


