"""The sections around the figures: the study as run with its provenance,
the table of cases with their results, and every other view as a table (a
view the report does not know yet included: it shows up sortable)."""
from .html import TABLE_ROWS, Section, esc

# Views a section already shows whole, and raw point views too long for a table. (`analytic` is tabled in full:
# the case table has a few of its columns, and the columns a later release adds to it show up there.)
DRAWN = {"cases", "whirl_whip_map", "regime_boundaries", "synchronous_rub", "unbalance_response", "mode_shapes"}
RAW = {"series", "friction_curve", "precession_track"}


def study(db):
    s = Section("study", "The study as run",
                "The study file as its latest run read it, and every run into this database (`runs`).")
    runs = db.provenance()
    keep = [c for c in ("run_id", "study", "engine_version", "git_revision", "model_version", "started_at", "finished_at",
                        "duration_s", "jobs", "host", "cases_planned", "cases_run", "cases_failed", "interrupted",
                        "shard_index", "shard_count") if c in runs.columns]
    s.table("table-runs", runs[keep], units={"duration_s": "s"})
    s.html(f'<details open><summary>study file</summary><pre class="study">{esc(db.study_text())}</pre></details>')
    return s


def cases_table(db, labels):
    """Every case with its swept parameters and results: analytic columns, whip onset, the transient regimes by speed."""
    cases = db.frame("cases")
    if cases.empty:
        return None
    keep = ["case_id", "status"] + [c for c in labels.swept if c in cases.columns] + ["error"]
    frame = cases[keep]
    if db.count("analytic"):
        a = db.frame("analytic")
        cols = [c for c in ("case_id", "band_count", "whip_hz", "onset_rpm", "friction_threshold", "whip_search")
                if c in a.columns]
        frame = frame.merge(a[cols], on="case_id", how="left")
    if db.count("transient"):
        t = db.frame("transient").sort_values(["case_id", "speed_rpm"])
        regimes = t.groupby("case_id").apply(lambda g: ", ".join(f"{s:g}: {r}" for s, r in zip(g["speed_rpm"], g["regime"])))
        frame = frame.merge(regimes.rename("transient regimes (rpm: regime)").reset_index(), on="case_id", how="left")
    if frame["error"].isna().all():
        frame = frame.drop(columns=["error"])
    units = db.units("cases", list(frame.columns))
    s = Section("cases", "Cases and their results", "Click a heading to sort, type in the box to filter.")
    s.table("table-cases", frame, units=units)
    return s


def other_views(db, shown):
    """Every published view with rows that no section drew, as a sortable table."""
    s = Section("views", "More results", "The other views of the database with rows (their columns: README, SQL interface).")
    any_view = False
    for name, rows in db.views().items():
        if rows == 0 or name in DRAWN or name in RAW or name in shown:
            continue
        any_view = True
        s.html(f'<h3 id="view-{esc(name)}">{esc(name)} <span class="note">({rows} rows)</span></h3>')
        s.table(f"table-view-{name}", db.frame(name, limit=TABLE_ROWS), total=rows)
    return s if any_view else None
