"""A studyrun results database as pandas DataFrames, with units.

    import sys; sys.path.insert(0, "scripts")        # where this package lives
    import studyrun_data
    db = studyrun_data.open("design-space-map.db")   # read-only: writes nothing, leaves no -wal file
    db.views()                                        # {"cases": 12, "whip": 12, ...}: the views with their row counts
    whip = db.frame("whip", with_cases=True)          # one view, each row with its case's swept parameters
    whip.attrs["units"]["onset_rpm"]                  # 'rpm'

Units come from the database itself: the `parameters` table for the model
columns of `cases` (its registry), the column-name suffixes of the contract
(`_hz`, `_rpm`, `_m`, `_n`, `_s`, `_m_per_s`, ...) for the rest. The README
("Data out") has an example per view family; tests/plots/test_data.py runs them.
"""
import os
import sqlite3

import pandas as pd

# Unit suffixes of view columns (the interface's naming rule), longest first.
SUFFIX_UNITS = [("_n_s_per_m", "N s/m"), ("_kg_per_m3", "kg/m^3"), ("_m_per_s", "m/s"), ("_m_per_n", "m/N"),
                ("_n_per_m", "N/m"), ("_kg_m2", "kg m^2"), ("_kg_m", "kg m"), ("_n_m", "N m"), ("_kg", "kg"),
                ("_rad", "rad"), ("_hz", "Hz"), ("_rpm", "rpm"), ("_pa", "Pa"), ("_m", "m"), ("_n", "N"), ("_s", "s")]
# Columns that join a view row to its case, never a parameter.
CASE_KEYS = ("case_id",)
# Views that are the history or the plan's bookkeeping, not results.
HIDDEN_PREFIXES = ("all_", "current_")


class NotAStudyDatabase(Exception):
    """The path is missing or is not a studyrun database."""


def open(path):  # noqa: A001 - the natural name: studyrun_data.open(path)
    return Database(path)


def unit_of_name(column):
    """The unit a column's name says (the contract's suffixes), or None."""
    for suffix, unit in SUFFIX_UNITS:
        if column.endswith(suffix):
            return unit
    return None


class Database:
    """A read-only studyrun database (`mode=ro`: it works on read-only media)."""

    def __init__(self, path):
        if not os.path.isfile(path):
            raise NotAStudyDatabase(f"no database {path}")
        self.path = path
        self.con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        try:
            self.con.execute("SELECT 1 FROM cases LIMIT 1")
            self.con.execute("SELECT 1 FROM runs LIMIT 1")
        except sqlite3.DatabaseError:
            self.con.close()
            raise NotAStudyDatabase(f"{path} is not a studyrun database (no cases view or runs table)")

    def close(self):
        self.con.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # --- what is there -------------------------------------------------
    def view_names(self):
        """The published views (not the all_* history, not the plan's bookkeeping), by name."""
        names = [r[0] for r in self.con.execute("SELECT name FROM sqlite_master WHERE type = 'view' ORDER BY name")]
        return [n for n in names if not n.startswith(HIDDEN_PREFIXES)]

    def has(self, name):
        return self.con.execute("SELECT count(*) FROM sqlite_master WHERE name = ?", (name,)).fetchone()[0] > 0

    def count(self, name):
        """Rows of a view or table; 0 where it does not exist."""
        if not self.has(name):
            return 0
        return self.con.execute(f'SELECT count(*) FROM "{name}"').fetchone()[0]

    def views(self):
        """{view: row count} of every published view."""
        return {n: self.count(n) for n in self.view_names()}

    def columns(self, name):
        if not self.has(name):
            return []
        return [d[0] for d in self.con.execute(f'SELECT * FROM "{name}" LIMIT 0').description]

    # --- units ---------------------------------------------------------
    def parameter_units(self):
        """{cases column: unit} from the `parameters` registry (swept list fields too)."""
        units = {}
        if self.has("parameters"):
            rows = self.con.execute("SELECT column_name, path, unit FROM parameters").fetchall()
            by_path = {path: unit for _, path, unit in rows}
            units = {column: unit for column, _, unit in rows}
            if self.has("record_axes"):  # model.rotor.disks[0].mass reads the unit of model.rotor.disks[].mass
                import re

                for column, path in self.con.execute("SELECT column_name, path FROM record_axes"):
                    units[column] = by_path.get(re.sub(r"\[\d+\]", "[]", path))
        return units

    def units(self, name, columns=None):
        """{column: unit} of a view ('-' = dimensionless or a word, None = not known)."""
        params = self.parameter_units()
        out = {}
        for c in columns if columns is not None else self.columns(name):
            if c in params:  # '' in the registry: dimensionless; None: a list field the registry has no row for
                out[c] = None if params[c] is None else (params[c] or "-")
            elif any(c.startswith(p + "_") and params[p] for p in params):
                # A unit-named alias (rotor_damping_n_s_per_m) carries its parameter's unit.
                out[c] = max(((p, u) for p, u in params.items() if c.startswith(p + "_") and u), key=lambda pu: len(pu[0]))[1]
            else:
                out[c] = unit_of_name(c)
        return out

    # --- frames --------------------------------------------------------
    def swept(self):
        """Model-parameter and start-setting columns of `cases` that vary across the study, in column order."""
        cols = self.columns("cases")
        model = set(self.parameter_units())
        if self.has("setting_axes"):
            model |= {r[0] for r in self.con.execute("SELECT column_name FROM setting_axes")}
        records = set()
        if self.has("parameters"):
            try:
                records = {r[0] for r in self.con.execute("SELECT column_name FROM parameters WHERE kind = 'records'")}
            except sqlite3.OperationalError:
                pass
        out = []
        for c in cols:
            if c in model and c not in records:
                if self.con.execute(f'SELECT count(DISTINCT "{c}") FROM cases').fetchone()[0] > 1:
                    out.append(c)
        return out

    def frame(self, name, where=None, with_cases=False, limit=None):
        """A view as a DataFrame; attrs["units"] holds each column's unit.

        with_cases: join each row to its case's swept parameters (by case_id).
        where: an SQL condition on the view's columns (the database is read-only).
        """
        if name not in self.view_names() and not self.has(name):
            raise KeyError(f"no view {name}; the database has {', '.join(self.view_names())}")
        sql = f'SELECT v.* FROM "{name}" v'
        cols = self.columns(name)
        extra = []
        if with_cases and "case_id" in cols and name != "cases":
            extra = [c for c in self.swept() if c not in cols]
            if extra:
                sql = (f'SELECT v.*, {", ".join(f"c.{chr(34)}{e}{chr(34)}" for e in extra)} FROM "{name}" v '
                       f"JOIN cases c ON c.case_id = v.case_id")
        if where:
            sql += f" WHERE {where}"
        if limit is not None:
            sql += f" LIMIT {int(limit)}"
        df = pd.read_sql_query(sql, self.con)
        df.attrs["units"] = self.units(name, list(df.columns))
        df.attrs["view"] = name
        return df

    def provenance(self):
        """The `runs` table (one row per `studyrun run`): version, git revision, times, jobs, host, counts."""
        df = pd.read_sql_query("SELECT * FROM runs ORDER BY run_id", self.con)
        start = pd.to_datetime(df["started_at"], errors="coerce", utc=True)
        end = pd.to_datetime(df["finished_at"], errors="coerce", utc=True)
        df["duration_s"] = (end - start).dt.total_seconds()
        df.attrs["units"] = {"duration_s": "s"}
        return df

    def study_text(self):
        """The study file as its latest run read it."""
        row = self.con.execute("SELECT study_text FROM runs ORDER BY run_id DESC LIMIT 1").fetchone()
        return row[0] if row else ""


def with_units(df):
    """The frame with each column renamed 'name [unit]' (for a table or a plot's axis)."""
    units = df.attrs.get("units", {})
    return df.rename(columns={c: f"{c} [{units[c]}]" for c in df.columns if units.get(c)})
