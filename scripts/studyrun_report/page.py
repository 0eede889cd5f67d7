"""Assembles the report: the sections whose views have rows, in reading
order, into one HTML file that needs no network and no server. plotly.js
(Debian's python3-plotly ships it) and every figure's data are inline."""
import json
import os

from . import analytic, modal, overview, study_tools, transient
from .analytic import db_title
from .cases import CaseLabels
from .html import esc

STYLE = """
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 1200px; padding: 0 16px 40px; color: #222; }
header { border-bottom: 2px solid #444; margin-bottom: 12px; }
nav a { margin-right: 12px; }
section { margin: 28px 0; }
h2 { border-bottom: 1px solid #ccc; }
.note { color: #555; font-size: 90%; }
div.figure { min-height: 300px; }
pre.study { background: #f6f6f6; padding: 8px; overflow-x: auto; font-size: 85%; }
div.table { max-height: 480px; overflow: auto; margin: 8px 0; }
table.sortable { border-collapse: collapse; font-size: 85%; }
table.sortable th { cursor: pointer; background: #eee; position: sticky; top: 0; text-align: left; }
table.sortable th[data-sort=up]::after { content: " \\25B2"; }
table.sortable th[data-sort=down]::after { content: " \\25BC"; }
table.sortable td, table.sortable th { border: 1px solid #ddd; padding: 2px 6px; white-space: nowrap; }
input[type=search] { margin: 4px 0; width: 260px; }
"""


def plotly_js():
    from plotly.offline import get_plotlyjs

    return get_plotlyjs()


def sections(db):
    """The sections of the page, each only where its view has rows; the orbit runs' figures."""
    labels = CaseLabels(db)
    out = [overview.study(db)]
    drawn = set()
    for build, views in ((analytic.whip_map, ()), (analytic.friction_curves, ()), (modal.campbell, ("modes",)),
                         (modal.mode_shapes, ()), (transient.regime_map, ()), (None, ()), (study_tools.brackets, ()),
                         (study_tools.sensitivity, ()), (study_tools.unbalance, ())):
        if build is None:  # the orbits, after the regime map they belong to
            s, runs = transient.orbits(db, labels)
        else:
            s = build(db, labels)
        if s is not None:
            out.append(s)
            drawn |= set(views)
    out.append(overview.cases_table(db, labels))
    out.append(overview.other_views(db, drawn))
    return [s for s in out if s is not None], runs


def render(db):
    parts, runs = sections(db)
    figures = {}
    for s in parts:
        figures.update(s.figures)
    from plotly.utils import PlotlyJSONEncoder

    def data(name, value):
        text = json.dumps(value, cls=PlotlyJSONEncoder, separators=(",", ":")).replace("</", "<\\/")
        return f'<script type="application/json" id="{name}">{text}</script>'

    nav = "".join(f'<a href="#{esc(s.id)}">{esc(s.title)}</a>' for s in parts)
    glue = open(os.path.join(os.path.dirname(__file__), "glue.js")).read()
    title = f"{db_title(db)}: studyrun report"
    return (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>'
            f"<style>{STYLE}</style><script>{plotly_js()}</script></head><body>"
            f"<header><h1>{esc(title)}</h1><p>{esc(os.path.basename(db.path))}: {len(figures)} figures. "
            f"Hover a point for its case; tables sort and filter.</p><nav>{nav}</nav></header>"
            + "".join(s.render() for s in parts)
            + data("figures-data", figures) + data("runs-data", runs)
            + f"<script>{glue}</script></body></html>")
