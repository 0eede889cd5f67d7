"""scripts/plot on small databases: every kind writes a non-empty PNG and an
SVG with the expected axis labels, and refuses a database without its data
with a one-line message and exit 2. Run by ctest (tests/CMakeLists.txt)."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STUDYRUN = os.environ.get("STUDYRUN_BINARY", os.path.join(ROOT, "build", "bin", "studyrun"))
PLOT = os.path.join(ROOT, "scripts", "plot")

MODEL = """model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11,
          modes: 3, damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e8}
"""
STUDIES = {
    "analytic": MODEL + "analyses:\n  analytic: {max_frequency_hz: 30, curve_points: 300}\n"
    "sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n    model.rotor.modes: [1, 3]\n",
    # A third swept axis: a map over two of them must not average the third unasked.
    "analytic3": MODEL + "analyses:\n  analytic: {max_frequency_hz: 30}\n"
    "sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n    model.rotor.modes: [1, 3]\n"
    "    model.contact.friction: [0.2, 0.3]\n",
    "plain": MODEL + "analyses:\n  analytic: {max_frequency_hz: 30}\n",
    # Black's Jeffcott rotor from two starts (issue 23): the analytic orbits and the default start.
    "starts": """model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient: {speeds_rpm: [200, 330], duration_s: 5}
sweep:
  grid:
    analyses.transient.initial.from: [analytic, default]
""",
    "transient": MODEL + "analyses:\n  analytic: {max_frequency_hz: 30}\n  transient:\n    speeds_rpm: [50, 180, 360]\n"
    "    duration_s: 2\n    settle_fraction: 0.5\n    store_series: 2000\n    initial: {eccentricity: 1.0005, precession_hz: -5}\n"
    "sweep:\n  grid:\n    model.rotor.contact_location: [6.02, 3.01]\n",
    "modal": """model:
  rotor:
    type: finite_element
    material: {density: 7810, youngs_modulus: 2.11e11, poisson_ratio: 0.3}
    sections: [{length: 0.56, diameter: 0.01, elements: 12}]
    disks: [{location: 0.24, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}]
    bearings: [{location: 0, stiffness: 2.0e6}, {location: 0.56, stiffness: 2.0e6}]
    modes: 3
    gyroscopic: true
    contact_location: 0.366
    radius: 0.005
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.000376, friction: 0.3}
analyses:
  modal: {speeds_rpm: {range: [0, 12000, 1000]}, modes: 3}
""",
    "saltelli": MODEL + "analyses:\n  analytic: {max_frequency_hz: 30}\nsweep:\n  sample:\n    method: saltelli\n"
    "    count: 64\n    axes:\n      model.stator.stiffness: {range: [2.0e6, 5.0e6]}\n"
    "      model.contact.friction: {range: [0.3, 0.5]}\n",
    "refined": """model:
  rotor: {type: jeffcott, mass: 1171, stiffness: 2.832e5, damping: 182, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25, stiffness: 1.0e9}
analyses:
  analytic: {max_frequency_hz: 20}
  transient: {speeds_rpm: [250, 350], duration_s: 10, initial: {from: analytic}}
sweep:
  grid: {model.stator.stiffness: [1.0e6, 2.0e7]}
  refine: {axis: model.stator.stiffness, tolerance: 2.0e6, max_runs: 20}
""",
    "rundown": MODEL + "analyses:\n  analytic: {max_frequency_hz: 30}\n  transient:\n    speed_profile: {from_rpm: 300, to_rpm: 60}\n"
    "    duration_s: 8\n    store_series: 8000\n    initial: {eccentricity: 1.0005, precession_hz: -5}\n",
}


TEXT = re.compile(r'<text style="font: ([\d.]+)px[^"]*?(?:text-anchor: (\w+))?"\s+(?:x="([-\d.]+)" y="([-\d.]+)" '
                  r'transform="rotate\((-?[\d.]+)|transform="translate\(([-\d.]+) ([-\d.]+)\))[^>]*>(.*?)</text>', re.S)

# Mathtext ($\mu^*$) is a group of tspans with a character position list each.
MATH = re.compile(r'<!-- (.*?) -->\s*<g transform="translate\(([-\d.]+) ([-\d.]+)\)(?: rotate\((-?[\d.]+)\))?">\s*<text>(.*?)</text>',
                  re.S)
TSPAN = re.compile(r'<tspan style="font: [^"]*?([\d.]+)px[^"]*" x="([-\d. ]+)" y="([-\d.]+)">')


def text_width(text, size):
    """The width of a text in DejaVu Sans at `size` px, as matplotlib lays it out (its own font metrics)."""
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextToPath

    return TextToPath().get_text_width_height_descent(text, FontProperties(family="DejaVu Sans", size=size), ismath=False)[0]


def svg_texts(path):
    """(text, left, right, top, bottom) of every text of a matplotlib SVG (svg.fonttype none), its extent from the
    font's metrics, and the canvas (width, height)."""
    with open(path, encoding="utf-8") as f:
        svg = f.read()
    width, height = (float(v) for v in re.search(r'viewBox="0 0 ([\d.]+) ([\d.]+)"', svg).groups())
    out = []
    for size, anchor, x, y, rotation, tx, ty, body in TEXT.findall(svg):
        text = re.sub(r"<[^>]+>", "", body).strip()
        size = float(size)
        length = text_width(text, size)
        if x:
            x, y, vertical = float(x), float(y), abs(float(rotation)) == 90
        else:
            x, y, vertical, anchor = float(tx), float(ty), False, "start"
        shift = {"middle": 0.5, "end": 1.0}.get(anchor, 0.0)
        if vertical:  # a y label, rotated -90: its length runs up the page
            out.append((text, x - size, x, y - (1 - shift) * length, y + shift * length))
        else:
            out.append((text, x - shift * length, x + (1 - shift) * length, y - size, y))
    for text, tx, ty, rotation, body in MATH.findall(svg):
        spans = [(float(size), [float(v) for v in xs.split()], float(y)) for size, xs, y in TSPAN.findall(body)]
        if not spans:
            continue
        lo = min(xs[0] for _, xs, _ in spans)
        hi = max(xs[-1] + 0.6 * size for size, xs, _ in spans)
        top = min(y - size for size, _, y in spans)
        bottom = max(y for _, _, y in spans)
        tx, ty = float(tx), float(ty)
        if rotation and abs(float(rotation)) == 90:  # rotate(-90): x runs up the page
            out.append((text, tx + top, tx + bottom, ty - hi, ty - lo))
        else:
            out.append((text, tx + lo, tx + hi, ty + top, ty + bottom))
    return out, (width, height), svg


class PlotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="studyrun-plot-")
        for name, body in STUDIES.items():
            path = os.path.join(cls.dir, name + ".yaml")
            with open(path, "w") as f:
                f.write(f"study: plot-{name}\n" + body)
            subprocess.run([STUDYRUN, "run", path, "--db", os.path.join(cls.dir, name + ".db"), "--quiet"], check=True)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def plot(self, *args):
        return subprocess.run([PLOT, *args], cwd=self.dir, capture_output=True, text=True)

    def db(self, name):
        return os.path.join(self.dir, name + ".db")

    def check_writes(self, kind, db, extra, labels):
        for ext in ("png", "svg"):
            out = os.path.join(self.dir, f"{kind}.{ext}")
            r = self.plot(kind, db, *extra, "--output", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertGreater(os.path.getsize(out), 1000)
            with open(out, "rb") as f:
                head = f.read()
            if ext == "png":
                self.assertTrue(head.startswith(b"\x89PNG\r\n\x1a\n"))
            else:
                text = head.decode("utf-8")
                for label in labels:
                    self.assertIn(label, text, f"{kind}: no '{label}' in the SVG")

    def check_refuses(self, kind, db, extra, words):
        r = self.plot(kind, db, *extra, "--output", os.path.join(self.dir, "refused.png"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        for w in words:
            self.assertIn(w, r.stderr)

    def test_friction_curve(self):
        self.check_writes("friction-curve", self.db("analytic"), ["--case", "1", "--case", "2"],
                          ["backward precession frequency", "[Hz]", "required friction factor", "plot-analytic", "case 1"])
        self.check_refuses("friction-curve", self.db("plain"), ["--case", "1"], ["curve_points"])

    def test_regime_map(self):
        self.check_writes("map", self.db("transient"), ["--x", "speed_rpm", "--y", "rotor_contact_location"],
                          ["running speed [rpm]", "rotor_contact_location [m]", "plot-transient", "backward_whip"])
        self.check_refuses("map", self.db("analytic"), ["--x", "speed_rpm", "--y", "rotor_modes"], ["transient"])

    def test_analytic_whip_map(self):
        self.check_writes("map", self.db("analytic"), ["--x", "rotor_contact_location", "--y", "rotor_modes"],
                          ["whip frequency [Hz]", "rotor_contact_location [m]", "plot-analytic"])

    def test_orbit(self):
        self.check_writes("orbit", self.db("transient"), ["--case", "1", "--speed", "360"],
                          ["x [mm]", "y [mm]", "clearance", "plot-transient", "360 rpm", "backward"])
        self.check_refuses("orbit", self.db("analytic"), ["--case", "1", "--speed", "360"], ["store_series"])

    def test_cascade(self):
        self.check_writes("cascade", self.db("rundown"), ["--case", "1"],
                          ["precession frequency [Hz]", "running speed [rpm]", "plot-rundown", "analytic whip"])
        self.check_refuses("cascade", self.db("transient"), ["--case", "1", "--speed", "180"], ["constant speed"])
        self.check_refuses("cascade", self.db("plain"), ["--case", "1"], ["store_series"])

    def test_campbell(self):
        self.check_writes("campbell", self.db("modal"), ["--case", "1"],
                          ["running speed [rpm]", "whirl frequency [Hz]", "plot-modal", "critical speeds", "forward whirl",
                           "backward whirl", "1x (synchronous)"])
        r = self.plot("campbell", self.db("modal"), "--case", "1", "--output", os.path.join(self.dir, "c.png"))
        self.assertIn("critical speed", r.stdout)  # listed
        self.check_refuses("campbell", self.db("plain"), ["--case", "1"], ["analyses.modal"])

    def test_sensitivity(self):
        self.check_refuses("sensitivity", self.db("saltelli"), [], ["studyrun sensitivity"])
        r = subprocess.run([STUDYRUN, "sensitivity", self.db("saltelli"), "--output", "whip.whip_hz"], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_writes("sensitivity", self.db("saltelli"), ["--value", "whip.whip_hz"],
                          ["stator.stiffness", "contact.friction", "Sobol index"])
        self.check_refuses("sensitivity", self.db("saltelli"), ["--value", "whip.onset_rpm"], ["whip.whip_hz"])

    def test_regime_map_of_a_refined_axis_marks_runs_and_boundaries(self):
        self.check_writes("map", self.db("refined"), ["--x", "speed_rpm", "--y", "stator_stiffness"],
                          ["run", "observed boundary along the y axis"])

    def test_map_of_onset_and_threshold_and_where(self):
        self.check_writes("map", self.db("analytic"), ["--x", "rotor_contact_location", "--y", "rotor_modes", "--value",
                                                       "onset_rpm"], ["whip onset speed [rpm]"])
        self.check_writes("map", self.db("analytic"), ["--x", "rotor_contact_location", "--y", "rotor_modes", "--value",
                                                       "friction_threshold", "--where", "rotor_modes = 3"],
                          ["first-band friction threshold", "the first band, and whip, exist"])
        # One meaning per threshold (issue 23): the any-band one says so, and a map can colour by the whip's mode.
        self.check_writes("map", self.db("analytic"), ["--x", "rotor_contact_location", "--y", "rotor_modes", "--value",
                                                       "any_band_friction_threshold", "--where", "rotor_modes = 3"],
                          ["any-band friction threshold", "some whirl band exists"])
        self.check_writes("map", self.db("analytic"), ["--x", "rotor_contact_location", "--y", "rotor_modes", "--value",
                                                       "whip_mode_k"], ["rotor mode the whip belongs to"])
        self.check_refuses("map", self.db("analytic"), ["--x", "rotor_contact_location", "--y", "rotor_modes", "--value",
                                                        "nonsense"], ["--value"])

    def test_regime_map_of_a_swept_start_draws_a_strip_per_start(self):
        self.check_writes("map", self.db("starts"), ["--x", "speed_rpm", "--y", "contact_friction"],
                          ["initial.from = analytic, default"])

    def test_regime_map_refuses_to_overdraw_and_where_picks(self):
        # The transient study sweeps contact location only; mapping against
        # rotor_modes puts both locations on one cell.
        self.check_refuses("map", self.db("transient"), ["--x", "speed_rpm", "--y", "rotor_modes"],
                           ["several runs fall on each cell", "--where"])
        self.check_writes("map", self.db("transient"), ["--x", "speed_rpm", "--y", "rotor_modes", "--where",
                                                        "rotor_contact_location = 6.02"], ["running speed [rpm]"])

    def test_orbit_defaults_to_a_speed_with_contact_and_lists_the_speeds(self):
        r = self.plot("orbit", self.db("transient"), "--case", "1", "--output", os.path.join(self.dir, "o.png"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_refuses("orbit", self.db("transient"), ["--case", "1", "--speed", "123"],
                           ["no run at 123 rpm", "50, 180, 360"])

    def test_friction_curve_has_a_mu_line_per_case_in_case_order(self):
        self.check_writes("friction-curve", self.db("analytic"), ["--case", "2", "--case", "1"],
                          ["case 2: specified", "case 1: specified"])

    def test_missing_database_and_case(self):
        self.check_refuses("orbit", os.path.join(self.dir, "nothing.db"), ["--case", "1"], ["no database"])
        self.check_refuses("orbit", self.db("transient"), ["--case", "99", "--speed", "360"], ["no case 99"])

    def test_units_and_regimes_come_from_the_databases_registries(self):
        # The plot labels a model column with the unit of the `parameters`
        # table and lists the regimes of the `regimes` table: change them in a
        # copy, and the figure follows.
        import sqlite3
        copy = os.path.join(self.dir, "registry.db")
        shutil.copy(self.db("transient"), copy)
        con = sqlite3.connect(copy)
        con.execute("UPDATE parameters SET unit = 'furlong' WHERE column_name = 'rotor_contact_location'")
        con.execute("UPDATE regimes SET name = 'renamed_regime' WHERE name = 'failed'")
        con.commit()
        con.close()
        self.check_writes("map", copy, ["--x", "speed_rpm", "--y", "rotor_contact_location"],
                          ["rotor_contact_location [furlong]", "renamed_regime"])

    def indices_db(self):
        """A copy of the saltelli database with its indices (test_sensitivity checks the refusal before them)."""
        path = self.db("saltelli-indices")
        if not os.path.exists(path):
            shutil.copy(self.db("saltelli"), path)
            r = subprocess.run([STUDYRUN, "sensitivity", path, "--output", "whip.whip_hz"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
        return path

    def svg(self, kind, db, *extra):
        out = os.path.join(self.dir, f"{kind}-check.svg")
        r = self.plot(kind, db, *extra, "--output", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        return svg_texts(out)

    def test_no_text_is_cropped_in_any_kind(self):
        # The orbit's title (study, case, speed) was cut off on save: every text must lie on the canvas.
        self.indices_db()
        for kind, db, extra in (("orbit", "transient", ["--case", "1", "--speed", "360"]),
                                ("friction-curve", "analytic", ["--case", "1", "--case", "2"]),
                                ("map", "transient", ["--x", "speed_rpm", "--y", "rotor_contact_location"]),
                                ("map", "analytic", ["--x", "rotor_contact_location", "--y", "rotor_modes"]),
                                ("cascade", "rundown", ["--case", "1"]), ("campbell", "modal", ["--case", "1"]),
                                ("sensitivity", "saltelli-indices", ["--value", "whip.whip_hz"])):
            texts, (width, height), _ = self.svg(kind, self.db(db), *extra)
            self.assertTrue(any("plot-" in t[0] for t in texts), f"{kind}: no title naming the study")
            for text, left, right, top, bottom in texts:
                self.assertGreaterEqual(top, -1, f"{kind}: '{text}' is cropped at the top")
                self.assertGreaterEqual(left, -1, f"{kind}: '{text}' is cropped on the left")
                self.assertLessEqual(bottom, height + 1, f"{kind}: '{text}' is cropped at the bottom")
                self.assertLessEqual(right, width + 1, f"{kind}: '{text}' is cropped on the right")

    def test_orbit_titles_apart_window_from_settle_fraction_and_speed_in_its_name(self):
        texts, _, _ = self.svg("orbit", self.db("transient"), "--case", "1", "--speed", "360")
        left = [t for t in texts if t[0].startswith(("orbits at the contact", "(last"))]
        right = [t for t in texts if t[0].startswith(("relative motion", "backward precession", "forward precession"))]
        self.assertTrue(left and right)
        self.assertLess(max(t[2] for t in left), min(t[1] for t in right), "the two subplot titles run into each other")
        # The window is the study's: settle_fraction 0.5 keeps the last 50 %, not a fixed 40 %.
        self.assertTrue(any("last 50 % of the run" in t[0] for t in texts), [t[0] for t in texts])
        # Default names carry the speed: the 180 rpm orbit no longer replaces the 360 rpm one.
        for speed in ("180", "360"):
            r = self.plot("orbit", self.db("transient"), "--case", "2", "--speed", speed)
            self.assertEqual(r.returncode, 0, r.stderr)
        for speed in ("180", "360"):
            self.assertTrue(os.path.exists(os.path.join(self.dir, f"plot-transient-case2-{speed}rpm-orbit.png")))

    def test_every_kind_writes_pdf_and_svg_with_format(self):
        self.indices_db()
        for kind, db, extra in (("orbit", "transient", ["--case", "1", "--speed", "360"]),
                                ("friction-curve", "analytic", ["--case", "1"]),
                                ("map", "transient", ["--x", "speed_rpm", "--y", "rotor_contact_location"]),
                                ("cascade", "rundown", ["--case", "1"]), ("campbell", "modal", ["--case", "1"]),
                                ("sensitivity", "saltelli-indices", ["--value", "whip.whip_hz"])):
            for fmt, magic in (("pdf", b"%PDF"), ("svg", b"<?xml")):
                r = self.plot(kind, self.db(db), *extra, "--format", fmt)
                self.assertEqual(r.returncode, 0, r.stderr)
                path = os.path.join(self.dir, r.stdout.strip().splitlines()[-1])
                self.assertTrue(path.endswith("." + fmt), path)
                with open(path, "rb") as f:
                    self.assertTrue(f.read(8).startswith(magic), f"{kind} --format {fmt}")
        self.check_refuses("orbit", self.db("transient"), ["--case", "1", "--format", "pdf", "--output", "x.png"],
                           ["--format pdf"])

    def test_analytic_map_refuses_to_average_a_swept_axis_unasked(self):
        args = ["--x", "rotor_contact_location", "--y", "rotor_modes"]
        self.check_refuses("map", self.db("analytic3"), args, ["contact_friction also vary", "--where", "--average"])
        texts, _, _ = self.svg("map", self.db("analytic3"), *args, "--average")
        self.assertTrue(any("mean over contact_friction (2 values)" in t[0] for t in texts), [t[0] for t in texts])
        texts, _, svg = self.svg("map", self.db("analytic3"), *args, "--where", "contact_friction = 0.2")
        self.assertTrue(any("where contact_friction = 0.2" in t[0] for t in texts), [t[0] for t in texts])
        self.assertNotIn("mean over", svg)

    def test_analytic_map_log_and_clipped_colour_scales(self):
        args = ["--x", "rotor_contact_location", "--y", "rotor_modes"]
        texts, _, _ = self.svg("map", self.db("analytic"), *args, "--scale", "log")
        self.assertTrue(any("whip frequency [Hz] (log scale)" in t[0] for t in texts))
        texts, _, _ = self.svg("map", self.db("analytic"), *args, "--scale", "clip")
        self.assertTrue(any("colours clipped to" in t[0] for t in texts))

    def test_ticks_have_four_significant_digits(self):
        # The refined study's stiffnesses (2187500 N/m, ...) read 2.188e6, not 2.1875e+06.
        texts, _, _ = self.svg("map", self.db("refined"), "--x", "speed_rpm", "--y", "stator_stiffness")
        labels = [t[0] for t in texts]
        self.assertIn("2.188e6", labels)
        for label in labels:
            self.assertIsNone(re.fullmatch(r"-?\d\.\d{4,}e[+-]?\d+|.*e\+0\d.*", label), label)

    def test_regime_map_speed_axes_cells_where_runs_are_and_every_band(self):
        import sqlite3
        con = sqlite3.connect(self.db("transient"))
        bands = con.execute("SELECT count(*) FROM whirl_ranges").fetchone()[0]
        con.close()
        self.assertGreater(bands, 2)  # some case has more than one band
        base = ["--x", "speed_rpm", "--y", "rotor_contact_location"]
        texts, _, svg = self.svg("map", self.db("transient"), *base, "--speed-axis", "category")
        labels = [t[0] for t in texts]
        for speed in ("50", "180", "360"):
            self.assertIn(speed, labels)
        self.assertIn("running speed [rpm] (one column per speed run)", labels)
        self.assertEqual(len(re.findall(r'<g id="analytic-band-', svg)), bands)  # every band, not only the first
        texts, _, _ = self.svg("map", self.db("transient"), *base, "--speed-axis", "log")
        self.assertIn("running speed [rpm] (log scale)", [t[0] for t in texts])
        # Cells stay where their runs are: 40-3000 rpm with a gap, the last cell does not fill 1000-3000 rpm.
        import sys
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        from studyrun_plot.regime_map import cell_edges, speed_axis
        speeds = [40, 60, 80, 100, 1000, 3000]
        self.assertEqual(speed_axis(speeds, "auto"), "log")
        self.assertEqual(speed_axis([50, 180, 360], "auto"), "linear")
        for scale in ("linear", "log"):
            edges = cell_edges(speeds, scale)
            for (lo, hi), x in zip(edges, speeds):
                self.assertLess(lo, x)
                self.assertGreater(hi, x)
            self.assertGreater(edges[-1][0], 1000 + 0.5 * (3000 - 1000) if scale == "linear" else 2000)
            self.assertLessEqual(edges[3][1], edges[4][0])  # no overlap

    def test_campbell_backward_apart_log_decrement_limits_and_backward_visible(self):
        texts, _, svg = self.svg("campbell", self.db("modal"), "--case", "1")
        joined = " ".join(t[0] for t in texts)
        self.assertIn("not excited by unbalance", joined)
        self.assertIn("log decrement", joined)
        # The backward branch is drawn over the forward one (they coincide at rest): it comes later in the SVG.
        self.assertGreater(svg.index('id="branch-backward-1"'), svg.index('id="branch-forward-1"'))
        r = self.plot("campbell", self.db("modal"), "--case", "1", "--output", os.path.join(self.dir, "c.png"))
        self.assertIn("backward crossing", r.stdout)
        self.assertIn("not excited by unbalance", r.stdout)
        texts, _, _ = self.svg("campbell", self.db("modal"), "--case", "1", "--max-frequency", "100", "--max-speed", "6000")
        numbers = [float(t[0].replace("−", "-")) for t in texts if re.fullmatch(r"−?[\d.]+", t[0])]
        self.assertLessEqual(max(numbers), 6000)
        self.assertIn("100", [t[0] for t in texts])

    def test_default_output_names_study_case_and_kind(self):
        r = self.plot("friction-curve", self.db("analytic"), "--case", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.dir, "plot-analytic-case2-friction-curve.png")))


if __name__ == "__main__":
    unittest.main()
