"""The command line of scripts/report (what `studyrun report` runs).

Exit status as the engine's commands: 0 written; 2 no such database or a bad
option; 3 the environment refused (the file is not a studyrun database, the
output folder cannot be written, python3-plotly or python3-pandas missing)."""
import argparse
import os
import sys

EXIT_INPUT, EXIT_ENVIRONMENT = 2, 3


def main(argv):
    parser = argparse.ArgumentParser(prog="studyrun report",
                                     description="One self-contained HTML page of a study database (no network, no server).")
    parser.add_argument("db", help="results database")
    parser.add_argument("--out", default=".", help="folder of the page <study>-report.html (default: the current folder)")
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else EXIT_INPUT
    if not os.path.isfile(args.db):
        print(f"error: no database {args.db}", file=sys.stderr)
        return EXIT_INPUT
    try:
        import pandas  # noqa: F401
        import plotly  # noqa: F401
    except ImportError as e:
        print(f"error: the report needs Debian's python3-plotly and python3-pandas ({e}); scripts/setup installs them",
              file=sys.stderr)
        return EXIT_ENVIRONMENT
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    import studyrun_data

    from .analytic import db_title
    from .page import render

    try:
        db = studyrun_data.open(args.db)
    except studyrun_data.NotAStudyDatabase as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_ENVIRONMENT
    with db:
        page = render(db)
        path = os.path.join(args.out, f"{db_title(db)}-report.html")
    try:
        os.makedirs(args.out, exist_ok=True)
        tmp = path + ".part"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(page)
        os.replace(tmp, path)  # a reader never sees half a page
    except OSError as e:
        print(f"error: cannot write {path}: {e.strerror}", file=sys.stderr)
        return EXIT_ENVIRONMENT
    print(path)
    return 0
