"""A screenshot of a report page, as headless Chromium draws it from its file:
    python3 -m studyrun_report.screenshot PAGE.html OUT.png [--width 1200 --height 900] [--scroll-to SECTION_ID]
(scripts/gallery uses it for the README's picture). Exit 3 where Chromium cannot start."""
import argparse
import os
import sys

from .browser import Browser, BrowserUnavailable


def main(argv):
    p = argparse.ArgumentParser(prog="studyrun_report.screenshot")
    p.add_argument("page")
    p.add_argument("out")
    p.add_argument("--width", type=int, default=1200)
    p.add_argument("--height", type=int, default=900)
    p.add_argument("--scroll-to", help="id of the section to show at the top")
    args = p.parse_args(argv)
    try:
        with Browser(width=args.width, height=args.height) as b:
            b.open("file://" + os.path.abspath(args.page))
            if not b.wait_for("window.studyrunReport && window.studyrunReport.ready", timeout=60):
                print(f"error: {args.page} did not finish drawing", file=sys.stderr)
                return 3
            if args.scroll_to:
                b.evaluate(f"document.getElementById({args.scroll_to!r}).scrollIntoView(); 1")
            png = b.screenshot()
    except BrowserUnavailable as e:
        print(f"error: {e}", file=sys.stderr)
        return 3
    with open(args.out, "wb") as f:
        f.write(png)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
