"""What a hover says about a case: its number and the parameters the study
sweeps, each with its unit (from the database's `parameters` registry)."""


def fmt(value):
    """A number as a designer reads it: 4 significant digits, no float noise (2.812e+08, 0.3, 1200)."""
    if isinstance(value, float):
        if value != value:  # NaN
            return "-"
        return f"{value:.4g}"
    if value is None:
        return "-"
    return str(value)


class CaseLabels:
    """Hover text and short labels of every case, read once."""

    def __init__(self, db):
        self.swept = db.swept()
        units = db.units("cases", self.swept)
        cases = db.frame("cases")
        self.hover = {}
        self.short = {}
        for row in cases.to_dict("records"):
            cid = int(row["case_id"])
            lines = [f"<b>case {cid}</b> ({row['status']})"]
            short = []
            for c in self.swept:
                unit = units.get(c)
                lines.append(f"{c} = {fmt(row[c])}" + (f" {unit}" if unit and unit != "-" else ""))
                short.append(f"{c.split('_', 1)[-1] if len(self.swept) > 2 else c}={fmt(row[c])}")
            if not self.swept:
                lines.append("(the study's only case)" if len(cases) == 1 else "")
            self.hover[cid] = "<br>".join(line for line in lines if line)
            self.short[cid] = f"case {cid}" + (": " + ", ".join(short) if short else "")

    def text(self, case_id, *extra):
        """The case's hover text, then `extra` lines (the point's own values)."""
        return "<br>".join([self.hover.get(int(case_id), f"case {case_id}"), *[e for e in extra if e]])
