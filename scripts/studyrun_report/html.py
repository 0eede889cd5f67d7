"""HTML pieces of the report: escaped text, sortable tables, sections."""
import html

from .cases import fmt

TABLE_ROWS = 2000  # a table beyond this says so and points at `studyrun query`


def esc(text):
    return html.escape(str(text), quote=True)


class Section:
    """One part of the page: a heading, a sentence on how to read it, figures, tables."""

    def __init__(self, sid, title, intro=""):
        self.id, self.title, self.intro = sid, title, intro
        self.figures = {}  # figure div id -> plotly figure dict
        self.body = []     # html, in order

    def figure(self, fid, fig, note=""):
        self.figures[fid] = fig
        self.body.append(f'<div class="figure" id="{esc(fid)}"></div>')
        if note:
            self.body.append(f'<p class="note">{note}</p>')

    def html(self, text):
        self.body.append(text)

    def table(self, tid, frame, caption="", units=None, total=None):
        self.body.append(table(tid, frame, caption, units, total))

    def render(self):
        intro = f"<p>{self.intro}</p>" if self.intro else ""
        return f'<section id="{esc(self.id)}"><h2>{esc(self.title)}</h2>{intro}{"".join(self.body)}</section>'


def table(tid, frame, caption="", units=None, total=None):
    """A sortable, filterable table of a DataFrame (at most TABLE_ROWS rows; `total`: the view's rows when read cut)."""
    units = units if units is not None else frame.attrs.get("units", {})
    total = len(frame) if total is None else total
    shown = frame.head(TABLE_ROWS)
    head = "".join(f"<th>{esc(c)}" + (f" [{esc(units[c])}]" if units.get(c) and units[c] != "-" else "") + "</th>"
                   for c in shown.columns)
    rows = []
    for values in shown.itertuples(index=False, name=None):
        rows.append("<tr>" + "".join(f"<td>{esc(fmt(v))}</td>" for v in values) + "</tr>")
    more = (f'<p class="note">The first {TABLE_ROWS} of {total} rows; all of them: '
            f"<code>studyrun query DB \"SELECT * FROM ...\"</code>.</p>" if total > TABLE_ROWS else "")
    cap = f"<caption>{esc(caption)}</caption>" if caption else ""
    return (f'<div class="table"><input type="search" placeholder="filter rows (words)" data-filter="{esc(tid)}">'
            f'<table class="sortable" id="{esc(tid)}">{cap}<thead><tr>{head}</tr></thead><tbody>{"".join(rows)}'
            f"</tbody></table>{more}</div>")
