"""cascade: full-spectrum cascade of a run whose speed varies, with the time-resolved precession."""
from .common import MissingData, case_label, case_row, output_path, pyplot, save, series, study_name

def plot(con, args):
    import numpy as np

    if not args.case:
        raise MissingData("cascade needs --case N")
    c = args.case[0]
    case = case_row(con, c)
    speed, s = series(con, c, args.speed)
    t, rpm = s[:, 0], s[:, 6]
    if np.ptp(rpm) < 1e-9:
        raise MissingData(f"case {c} ran at a constant speed: a cascade needs a run-up or run-down (speed_profile)")
    e = (s[:, 1] - s[:, 3]) + 1j * (s[:, 2] - s[:, 4])
    dt = np.median(np.diff(t))
    window = 1 << int(np.log2(max(64, len(t) // 40)))
    step = window // 2
    slices, speeds = [], []
    hann = np.hanning(window)
    for start in range(0, len(t) - window, step):
        z = e[start:start + window]
        spec = np.fft.fftshift(np.abs(np.fft.fft((z - z.mean()) * hann))) / window
        slices.append(spec)
        speeds.append(rpm[start:start + window].mean())
    freqs = np.fft.fftshift(np.fft.fftfreq(window, dt))
    order = np.argsort(speeds)
    amp = np.array(slices)[order] * 1e3
    speeds = np.array(speeds)[order]
    fmax = min(freqs.max(), 4 * max(1.0, np.percentile(np.abs(freqs[np.argmax(amp, axis=1)]), 95)))
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 6))
    band = (np.abs(freqs) <= fmax)
    mesh = ax.pcolormesh(freqs[band], speeds, np.log10(amp[:, band] + 1e-6), shading="nearest", cmap="magma")
    fig.colorbar(mesh, ax=ax, label="log10 amplitude of $Z_r - Z_s$ [mm]")
    track = con.execute("SELECT running_speed_rpm, precession_hz FROM precession_track WHERE case_id = ? "
                        "AND abs(speed_rpm - ?) < 1e-9 ORDER BY i", (c, speed)).fetchall()
    if track:
        tr = np.array(track)
        ax.plot(tr[:, 1], tr[:, 0], color="cyan", lw=1, label="mean precession rate")
    whip = con.execute("SELECT whip_hz, onset_rpm FROM whip WHERE case_id = ?", (c,)).fetchone()
    if whip:
        ax.axvline(-whip[0], color="w", ls=":", lw=1.2, label=f"analytic whip -{whip[0]:.3f} Hz")
        ax.axhline(whip[1], color="w", ls="--", lw=0.8, label=f"analytic whip onset {whip[1]:.0f} rpm")
    rolling = speeds / 60 * case["rotor_radius"] / case["contact_clearance"]
    ax.plot(-rolling, speeds, color="lime", lw=0.8, ls="-.", label="rolling $\\omega r / C_r$")
    ax.plot(speeds / 60, speeds, color="w", lw=0.6, label="1x (synchronous)")
    ax.set_xlim(-fmax, fmax)
    ax.set_xlabel("precession frequency [Hz] (negative = backward)")
    ax.set_ylabel("running speed [rpm]")
    ax.set_title(f"{study_name(con)}: full-spectrum cascade, {case_label(con, case)}")
    # Below the axes: inside, it covered the whip trace.
    legend = ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3)
    save(fig, output_path(con, args, "cascade", [c], speed), extra=[legend])  # the legend below was cropped off


