"""studyrun report in a real browser: headless Chromium (Debian's) loads the
page from its file with the network off, and the test checks that every
figure rendered, that nothing went to the console as an error, that only
file: and data: URLs were requested, that a real mouse hover shows a case's
values, that choosing a run redraws its orbit, that tables sort and filter,
and that the screenshot is not blank. Where Chromium cannot start, those
checks say "skipped (why)" (exit 77, ctest's SKIP_RETURN_CODE); the checks of
the page's content run everywhere. Run by ctest (tests/CMakeLists.txt)."""
import io
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STUDYRUN = os.path.abspath(os.environ.get("STUDYRUN_BINARY", os.path.join(ROOT, "build", "bin", "studyrun")))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from studyrun_report.browser import Browser, BrowserUnavailable  # noqa: E402

# One small study with every analysis: analytic (with its friction curve),
# modal (Campbell), transient (with series); two cases. About 1 s to run.
STUDY = """study: report-check
model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11,
          modes: 3, damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e8}
analyses:
  analytic: {max_frequency_hz: 30, curve_points: 300}
  modal: {speeds_rpm: {range: [0, 600, 100]}}
  transient:
    speeds_rpm: [50, 180, 360]
    duration_s: 2
    settle_fraction: 0.5
    store_series: 2000
    initial: {eccentricity: 1.0005, precession_hz: -5}
sweep:
  grid:
    model.rotor.contact_location: [6.02, 3.01]
"""
FIGURES = {"fig-analytic-map", "fig-friction-curves", "fig-campbell-1", "fig-campbell-2", "fig-regime-map", "fig-orbit",
           "fig-spectrum", "fig-brackets"}
BROWSER_SKIPPED = []


# A finite-element rotor with every analysis of issue 21: modes with shapes, unbalance response, static deflection.
MODAL_STUDY = """study: report-modal
model:
  rotor:
    type: finite_element
    material: {density: 7810, youngs_modulus: 2.11e11, shear_modulus: 8.12e10}
    sections: [{length: 0.56, diameter: 0.01, elements: 8}]
    disks: [{location: 0.24, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}]
    bearings: [{location: 0.0, stiffness: 2.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6, damping: 40}]
    modes: 4
    gyroscopic: true
    contact_location: 0.366
    radius: 0.005
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.000376, friction: 0.3}
analyses:
  modal: {speeds_rpm: [0, 1000, 2000, 3000], modes: 4, shapes: true}
  unbalance:
    speeds_rpm: {range: [200, 3000, 200]}
    unbalances: [{location: 0.24, magnitude: 1.0e-5}]
    probes: [{location: 0.24}, {location: 0.24, angle_deg: 90}]
  static: {gravity: true}
"""


def run(*args, cwd):
    return subprocess.run([STUDYRUN, *args], cwd=cwd, capture_output=True, text=True)


DIR = None
PAGE_PATH = None


def setUpModule():
    """The study run once and its page written once by `studyrun report` (the command, as a user runs it)."""
    global DIR, PAGE_PATH
    DIR = tempfile.mkdtemp(prefix="studyrun-report-")
    with open(os.path.join(DIR, "s.yaml"), "w") as f:
        f.write(STUDY)
    r = run("run", "s.yaml", "--db", "s.db", "--quiet", cwd=DIR)
    assert r.returncode == 0, r.stderr
    r = run("report", "s.db", "--out", "pages", cwd=DIR)
    assert r.returncode == 0, r.stderr
    PAGE_PATH = os.path.join(DIR, "pages", "report-check-report.html")


def tearDownModule():
    shutil.rmtree(DIR)


def render(path):
    """The page of a database, drawn in this process (what scripts/report writes, without a second interpreter)."""
    import studyrun_data
    from studyrun_report.page import render as render_page

    with studyrun_data.open(path) as db:
        return render_page(db)


class Page(unittest.TestCase):
    """The page as a file: sections, tables, unknown views (no browser needed)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = DIR
        with open(PAGE_PATH, encoding="utf-8") as f:
            cls.page = f.read()

    def test_every_section_whose_view_has_rows_and_none_other(self):
        for sid in ("study", "analytic-map", "friction-curves", "campbell", "regime-map", "orbits", "brackets", "cases"):
            self.assertIn(f'<section id="{sid}">', self.page)
        for sid in ("sensitivity", "unbalance", "mode-shapes"):
            self.assertNotIn(f'<section id="{sid}">', self.page)
        for fid in FIGURES:
            self.assertIn(f'<div class="figure" id="{fid}">', self.page)
        # The study as run and its provenance.
        self.assertIn("settle_fraction: 0.5", self.page)
        self.assertIn("engine_version", self.page)
        # The orbit says which window it shows, from the study's settle_fraction.
        self.assertIn("last 50 % of the run (settle_fraction 0.5)", self.page)

    def test_a_view_the_report_does_not_know_is_a_sortable_table(self):
        copy = os.path.join(self.dir, "unknown.db")
        shutil.copy(os.path.join(self.dir, "s.db"), copy)
        con = sqlite3.connect(copy)
        con.execute("CREATE VIEW future_diagnostics AS SELECT case_id, 2.5 * case_id AS margin_hz FROM study_cases")
        con.execute("CREATE VIEW empty_future AS SELECT case_id FROM study_cases WHERE 0")
        con.commit()
        con.close()
        page = render(copy)
        self.assertIn('<table class="sortable" id="table-view-future_diagnostics">', page)
        self.assertIn("<th>margin_hz [Hz]</th>", page)
        self.assertNotIn("table-view-empty_future", page)  # a view without rows: no section, no table

    def test_views_other_engineers_add_get_their_sections_where_they_exist(self):
        # The views later releases add (mode shapes, unbalance response, critical speeds, a log decrement column):
        # made here from the stored ones, with the columns they are expected to have.
        copy = os.path.join(self.dir, "future.db")
        shutil.copy(os.path.join(self.dir, "s.db"), copy)
        con = sqlite3.connect(copy)
        con.executescript("""
          DROP VIEW IF EXISTS mode_shapes;
          DROP VIEW IF EXISTS unbalance_response;
          DROP VIEW IF EXISTS critical_speeds;
          CREATE VIEW mode_shapes AS SELECT m.case_id, m.speed_rpm, m.whirl, m.k, z.z_m, z.z_m * m.k AS displacement
            FROM modes m, (SELECT 0.0 AS z_m UNION ALL SELECT 3.01 UNION ALL SELECT 6.02) z WHERE m.speed_rpm = 0;
          CREATE VIEW unbalance_response AS SELECT case_id, speed_rpm, 1e-4 * speed_rpm AS amplitude_m FROM transient;
          CREATE VIEW critical_speeds AS SELECT case_id, 1 AS k, 1656.0 AS speed_rpm FROM study_cases;
          DROP VIEW whip;
          CREATE VIEW whip AS SELECT v.*, 0.5 AS whip_margin FROM all_whip v;
          DROP VIEW modes;
          CREATE VIEW modes AS SELECT v.*, 2 * 3.14159265 * v.damping_ratio AS log_decrement FROM all_modes v;
        """)
        con.commit()
        con.close()
        page = render(copy)
        for sid in ("mode-shapes", "unbalance", "campbell"):
            self.assertIn(f'<section id="{sid}">', page)
        self.assertIn('<div class="figure" id="fig-mode-shapes">', page)
        self.assertIn('<div class="figure" id="fig-unbalance-response">', page)
        self.assertIn('id="table-view-critical_speeds"', page)
        self.assertIn("<th>whip_margin</th>", page)  # a column a later release adds to a known view is shown

    def test_a_modal_unbalance_and_static_study_gets_its_figures(self):
        # The real views of issue 21 (mode_shapes with z and x/y amplitudes, unbalance_response, critical_speeds).
        path = os.path.join(self.dir, "modal.yaml")
        with open(path, "w") as f:
            f.write(MODAL_STUDY)
        run("run", path, "--db", os.path.join(self.dir, "modal.db"), "--quiet", cwd=self.dir)
        page = render(os.path.join(self.dir, "modal.db"))
        for fid in ("fig-campbell-1", "fig-mode-shapes", "fig-unbalance-response"):
            self.assertIn(f'<div class="figure" id="{fid}">', page)
        self.assertIn("x_amplitude", page)
        self.assertIn("Critical speeds (forward crossings of 1×): 1656 rpm (mode 1)", page)

    def test_databases_of_every_earlier_release(self):
        releases = os.path.join(ROOT, "tests", "fixtures", "releases")
        steps = sorted(d for d in os.listdir(releases) if d.startswith("step"))
        self.assertGreaterEqual(len(steps), 6)
        for step in steps:
            self.assertIn("<section id=\"cases\">", render(os.path.join(releases, step, "schema-fixture.db")), step)

    def test_the_full_spectrum_reads_a_whirl_at_its_signed_frequency_and_radius(self):
        import numpy as np
        from studyrun_report.transient import full_spectrum

        t = np.arange(4096) / 512.0  # 8 s at 512 Hz: 7.25 Hz is on a bin (58 periods)
        z = 0.03 * np.exp(-2j * np.pi * 7.25 * t) + 0.004 * np.exp(2j * np.pi * 20.0 * t)  # backward whirl, forward 1x
        f, a = full_spectrum(t, z)
        self.assertAlmostEqual(f[np.argmax(a)], -7.25)
        self.assertAlmostEqual(a.max(), 0.03, delta=1e-3)
        forward = a[f > 0]
        self.assertAlmostEqual(f[f > 0][np.argmax(forward)], 20.0)
        self.assertAlmostEqual(forward.max(), 0.004, delta=2e-4)

    def test_sensitivity_section_where_the_table_has_rows(self):
        d = os.path.join(self.dir, "salt")
        os.makedirs(d)
        with open(os.path.join(d, "s.yaml"), "w") as f:
            f.write("study: report-salt\n" + STUDY.split("\n", 1)[1].split("analyses:")[0]
                    + "analyses:\n  analytic: {max_frequency_hz: 30}\nsweep:\n  sample:\n    method: saltelli\n    count: 32\n"
                      "    axes:\n      model.stator.stiffness: {range: [2.0e6, 5.0e6]}\n"
                      "      model.contact.friction: {range: [0.3, 0.5]}\n")
        self.assertEqual(run("run", "s.yaml", "--db", "s.db", "--quiet", cwd=d).returncode, 0)
        self.assertEqual(run("sensitivity", "s.db", "--output", "whip.whip_hz", cwd=d).returncode, 0)
        page = render(os.path.join(d, "s.db"))
        self.assertIn('<section id="sensitivity">', page)
        self.assertIn("what drives whip.whip_hz", page)
        # A space-filling design: each case a point over its axes (a heatmap of 64 x 64 sparse cells, or one over
        # the product of every axis's values, is what took 22 GB on the 8192-case gallery study).
        self.assertIn('<section id="analytic-map">', page)
        self.assertIn("whip frequency of each case over stator_stiffness and contact_friction", page)


class InBrowser(unittest.TestCase):
    """The page in headless Chromium, loaded from its file with the network off."""

    @classmethod
    def setUpClass(cls):
        cls.dir, cls.path = DIR, PAGE_PATH
        try:
            cls.browser = Browser(width=1280, height=1400)
        except BrowserUnavailable as e:
            BROWSER_SKIPPED.append(str(e))
            raise unittest.SkipTest(f"skipped ({e})")
        started = time.monotonic()
        cls.browser.open("file://" + cls.path)
        cls.ready = cls.browser.wait_for("window.studyrunReport && window.studyrunReport.ready", timeout=40)
        cls.load_s = time.monotonic() - started

    @classmethod
    def tearDownClass(cls):
        if hasattr(cls, "browser"):
            cls.browser.close()

    def js(self, expression):
        return self.browser.evaluate(expression)

    def test_1_every_figure_rendered_without_console_errors(self):
        self.assertTrue(self.ready, f"the page was not ready after {self.load_s:.1f} s")
        state = json.loads(self.js("JSON.stringify(window.studyrunReport)"))
        self.assertEqual(state["failed"], [])
        self.assertEqual(state["rendered"], state["figures"])
        drawn = json.loads(self.js(
            "JSON.stringify(Array.from(document.querySelectorAll('div.figure')).filter(d => "
            "d.querySelector('.main-svg') && d._fullData && d._fullData.length > 0 && "
            "d.querySelectorAll('.scatterlayer .trace, .heatmaplayer .hm, .barlayer .trace').length > 0).map(d => d.id))"))
        self.assertEqual(set(drawn), FIGURES)
        self.assertEqual(self.browser.console_errors(), [])

    def test_2_only_file_and_data_urls_were_requested(self):
        requests = self.browser.requests()
        self.assertTrue(any(u.startswith("file:") for u in requests), requests)
        self.assertEqual([u for u in requests if not u.startswith(("file:", "data:"))], [])

    def hover(self, fid, trace, index):
        point = json.loads(self.js(f"(document.getElementById('{fid}').scrollIntoView({{block: 'center'}}), "
                                   f"JSON.stringify(studyrunReport.pointAt('{fid}', {trace}, {index})))"))
        self.browser.mouse_move(point["x"] - 4, point["y"] - 4)  # a real pointer: move onto the point
        self.browser.mouse_move(point["x"], point["y"])
        deadline = time.monotonic() + 5
        text = ""
        while time.monotonic() < deadline and not text:
            time.sleep(0.1)
            text = self.js(f"(document.querySelector('#{fid} .hoverlayer') || {{}}).textContent || ''")
        return text

    def test_3_a_hover_shows_the_case_and_its_values(self):
        # The regime map's first trace is the first regime shown; its first point a run of the first case.
        con = sqlite3.connect(f"file:{os.path.join(self.dir, 's.db')}?mode=ro", uri=True)
        first_regime = con.execute("SELECT m.regime FROM whirl_whip_map m JOIN regimes r ON r.name = m.regime "
                                   "ORDER BY r.i, m.case_id, m.speed_rpm LIMIT 1").fetchone()[0]
        case_id, speed, location = con.execute(
            "SELECT case_id, speed_rpm, rotor_contact_location FROM whirl_whip_map WHERE regime = ? "
            "ORDER BY case_id, speed_rpm LIMIT 1", (first_regime,)).fetchone()
        con.close()
        text = self.hover("fig-regime-map", 0, 0)
        self.assertIn(f"case {case_id}", text)
        self.assertIn(f"rotor_contact_location = {location:.4g} m", text)
        self.assertIn(f"{speed:.4g} rpm: {first_regime}", text)
        # The Campbell diagram's markers carry the damping: each point's log decrement.
        marker_trace = self.js("document.getElementById('fig-campbell-1')._fullData.findIndex(t => t.mode === 'markers')")
        text = self.hover("fig-campbell-1", marker_trace, 3)
        self.assertIn("δ = ", text)
        self.assertIn("case 1", text)

    def test_4_choosing_a_run_draws_its_orbit(self):
        options = json.loads(self.js("JSON.stringify(Array.from(document.querySelectorAll('#run-select option'))"
                                     ".map(o => o.textContent))"))
        self.assertEqual(len(options), 6)  # 2 cases x 3 speeds, every one stored
        last = len(options) - 1
        self.js(f"(() => {{ const s = document.getElementById('run-select'); s.value = '{last}'; "
                "s.dispatchEvent(new Event('change')); return true; })()")
        self.assertTrue(self.browser.wait_for(
            "document.querySelector('#fig-orbit .gtitle').textContent.indexOf('360 rpm') >= 0", timeout=10))
        self.assertIn("case 2", self.js("document.querySelector('#fig-orbit .gtitle').textContent"))
        self.assertIn("360 rpm", self.js("document.querySelector('#fig-spectrum .gtitle').textContent"))

    def test_5_tables_sort_and_filter(self):
        ids = "Array.from(document.querySelectorAll('#table-cases tbody tr')).filter(r => r.style.display !== 'none')" \
              ".map(r => r.cells[0].textContent)"
        self.assertEqual(json.loads(self.js(f"JSON.stringify({ids})")), ["1", "2"])
        self.js("document.querySelector('#table-cases th').click(); document.querySelector('#table-cases th').click(); 1")
        self.assertEqual(json.loads(self.js(f"JSON.stringify({ids})")), ["2", "1"])  # descending on the second click
        self.js("(() => { const f = document.querySelector('input[data-filter=\"table-cases\"]'); f.value = '3.01'; "
                "f.dispatchEvent(new Event('input')); return 1; })()")
        self.assertEqual(json.loads(self.js(f"JSON.stringify({ids})")), ["2"])

    def test_6_the_screenshot_is_not_blank(self):
        self.js("window.scrollTo(0, 0); 1")
        png = self.browser.screenshot()
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.image
        import numpy as np

        image = matplotlib.image.imread(io.BytesIO(png))[:, :, :3]
        self.assertGreater(image.shape[0] * image.shape[1], 500_000)
        not_white = (image < 0.94).any(axis=2).mean()
        colours = len(np.unique((image * 15).round().reshape(-1, 3), axis=0))
        self.assertGreater(not_white, 0.03, "the screenshot is (nearly) blank")
        self.assertGreater(colours, 20, "the screenshot has hardly any colours: the figures did not draw")


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    if not result.wasSuccessful():
        sys.exit(1)
    if BROWSER_SKIPPED:
        print(f"report: browser checks skipped ({BROWSER_SKIPPED[0]})")
        sys.exit(77)
    sys.exit(0)
