"""What every plot needs: the read-only database, the engine's registries
(units of the model columns, the regimes), labels and saving."""
import os
import sqlite3

# Presentation only: the regime names and their order come from the
# database's `regimes` table (the engine's registry).
REGIME_COLOURS = {
    "no_contact": "#d9d9d9",
    "partial_rub": "#fdd49e",
    "forward_rub": "#74add1",
    "backward_whirl": "#66bd63",
    "backward_whip": "#d73027",
    "failed": "#000000",
}
UNKNOWN_COLOUR = "#888888"

# Columns of the views carry their unit in the name (the contract): these
# suffixes, for what is not a model parameter.
VIEW_UNITS = {"_hz": "Hz", "_rpm": "rpm", "_m": "m", "_n": "N", "_s": "s"}


def regimes(con):
    """(name, meaning) of every regime, in the engine's order."""
    try:
        rows = con.execute("SELECT name, meaning FROM regimes ORDER BY i").fetchall()
    except sqlite3.OperationalError:
        rows = []
    if not rows:  # a database written before the registries were stored
        rows = [(name, name) for name in REGIME_COLOURS]
    return rows


def regime_colour(name):
    return REGIME_COLOURS.get(name, UNKNOWN_COLOUR)


def parameter_units(con):
    """Unit of every model-parameter column of `cases`, from the `parameters` table."""
    try:
        return {column: unit for column, unit in con.execute("SELECT column_name, unit FROM parameters")}
    except sqlite3.OperationalError:
        return {}


def axis_label(con, column):
    units = parameter_units(con)
    if column in units:
        return f"{column} [{units[column] or '-'}]"
    for suffix, unit in VIEW_UNITS.items():
        if column.endswith(suffix):
            return f"{column} [{unit}]"
    return f"{column} [-]"


class MissingData(Exception):
    """The database lacks what the plot needs (exit 2, one line)."""


def connect(path):
    if not os.path.exists(path):
        raise MissingData(f"no database {path}")
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        con.execute("SELECT 1 FROM cases LIMIT 1")
    except sqlite3.DatabaseError:
        raise MissingData(f"{path} is not a studyrun database")
    return con


def study_name(con):
    row = con.execute("SELECT study FROM cases LIMIT 1").fetchone()
    if row is None:
        raise MissingData("the database holds no cases")
    return row[0]


def case_row(con, case_id):
    cur = con.execute("SELECT * FROM cases WHERE case_id = ?", (case_id,))
    row = cur.fetchone()
    if row is None:
        raise MissingData(f"no case {case_id} in the database")
    return dict(zip([d[0] for d in cur.description], row))


def swept_columns(con):
    """Model-parameter columns of `cases` that vary across the study."""
    cur = con.execute("SELECT * FROM cases LIMIT 0")
    names = [d[0] for d in cur.description]
    skip = {"case_id", "study", "status", "error", "hash", "plan_index", "run_id", "elapsed_s"}
    # A list of records (rotor_disks) varies through its swept fields, which
    # have columns of their own (rotor_disks_0_mass): label by those.
    try:
        skip |= {r[0] for r in con.execute("SELECT column_name FROM parameters WHERE kind = 'records'")}
    except sqlite3.OperationalError:
        pass
    # Model columns only: the unit-named aliases (contact_clearance_m) repeat them.
    try:
        model = {r[0] for r in con.execute("SELECT column_name FROM parameters")}
        try:
            model |= {r[0] for r in con.execute("SELECT column_name FROM record_axes")}
        except sqlite3.OperationalError:
            pass
    except sqlite3.OperationalError:
        model = set(names)
    out = []
    for n in names:
        if n in skip or n not in model:
            continue
        if con.execute(f'SELECT count(DISTINCT "{n}") FROM cases').fetchone()[0] > 1:
            out.append(n)
    return out


def case_label(con, case):
    parts = [f"case {case['case_id']}"]
    for col in swept_columns(con):
        parts.append(f"{col}={tick(case[col])}")
    return ", ".join(parts)


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text in SVG
    import matplotlib.pyplot as plt

    return plt


FORMATS = ("png", "svg", "pdf")


def save(fig, path, extra=()):
    """Writes the figure; `extra`: artists outside the axes (a suptitle, legends below) to keep in the tight box."""
    if not path.endswith(tuple("." + f for f in FORMATS)):
        raise MissingData(f"--output must end in .png, .svg or .pdf, got {path}")
    extra = list(extra) + [t for t in (fig._suptitle,) if t is not None]
    fig.savefig(path, dpi=130, bbox_inches="tight", bbox_extra_artists=extra, pad_inches=0.15)
    print(path)


def output_path(con, args, kind, cases, speed=None):
    """--output, or <study>-case<N>[-<speed>rpm]-<kind>.<format> (a speed in the name: one file per run)."""
    fmt = getattr(args, "format", None)
    if args.output:
        if fmt and not args.output.endswith("." + fmt):
            raise MissingData(f"--output {args.output} does not end in .{fmt} (--format {fmt})")
        return args.output
    tag = "-case" + "-".join(str(c) for c in cases) if cases else ""
    if speed is not None:
        tag += f"-{speed:g}rpm"
    return f"{study_name(con)}{tag}-{kind}.{fmt or 'png'}"


def tick(value):
    """A tick or cell label with 4 significant digits and a short exponent: 2.812e8, 0.3, 1200 (not 2.81171e+08)."""
    if not isinstance(value, float):
        return str(value)
    text = f"{value:.4g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    return text


def settle_fraction(con):
    """analyses.transient.settle_fraction of the study as its latest run read it (0.6, the default, when not given)."""
    row = con.execute("SELECT study_text FROM runs ORDER BY run_id DESC LIMIT 1").fetchone()
    try:
        import yaml

        study = yaml.safe_load(row[0]) if row else {}
        return float(((study.get("analyses") or {}).get("transient") or {}).get("settle_fraction", 0.6))
    except Exception:  # an unreadable text: the engine's default
        return 0.6


def series(con, case_id, speed):
    stored = [r[0] for r in con.execute("SELECT DISTINCT speed_rpm FROM series WHERE case_id = ? ORDER BY speed_rpm",
                                        (case_id,))]
    if not stored:
        raise MissingData(f"case {case_id} has no stored time series: set analyses.transient.store_series in the study")
    if speed is None:
        # The first speed whose run touched the stator (an orbit without contact shows little).
        row = con.execute("SELECT speed_rpm FROM transient WHERE case_id = ? AND regime NOT IN ('no_contact', 'failed') "
                          "ORDER BY speed_rpm LIMIT 1", (case_id,)).fetchone()
        speed = row[0] if row and row[0] in stored else stored[0]
    rows = con.execute("SELECT t_s, rotor_x_m, rotor_y_m, stator_x_m, stator_y_m, normal_force_n, running_speed_rpm "
                       "FROM series WHERE case_id = ? AND abs(speed_rpm - ?) < 1e-9 ORDER BY i", (case_id, speed)).fetchall()
    if not rows:
        listed = ", ".join(f"{x:g}" for x in stored)
        raise MissingData(f"case {case_id} has no run at {speed:g} rpm; its stored runs are at {listed} rpm")
    import numpy as np

    return speed, np.array(rows)


