"""scripts/plot bode, polar and mode-shape (issue 21's analyses) on a small
finite-element study: each writes a PNG and an SVG with its axis labels, and
refuses a database without its data with one line and exit 2. Run by ctest
(tests/CMakeLists.txt, plots_rotordynamics)."""
import os
import shutil
import subprocess
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STUDYRUN = os.environ.get("STUDYRUN_BINARY", os.path.join(ROOT, "build", "bin", "studyrun"))
PLOT = os.path.join(ROOT, "scripts", "plot")

MODEL = """model:
  rotor:
    type: finite_element
    material: {density: 7810, youngs_modulus: 2.11e11, poisson_ratio: 0.3}
    sections: [{length: 0.56, diameter: 0.01, elements: 12}]
    disks: [{location: 0.24, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}]
    bearings: [{location: 0, stiffness: 2.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6, damping: 40}]
    modes: 3
    damping_ratio: 0.01
    gyroscopic: true
    contact_location: 0.366
    radius: 0.005
  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}
  contact: {clearance: 0.000376, friction: 0.3}
"""
STUDIES = {
    "rotor": MODEL + """analyses:
  modal: {speeds_rpm: {range: [0, 12000, 1000]}, modes: 3, shapes: true}
  unbalance:
    speeds_rpm: {range: [200, 12000, 200]}
    unbalances: [{location: 0.24, magnitude: 1.6e-5}]
    probes: [{location: 0.24, angle_deg: 0}, {location: 0.366, angle_deg: 90}]
""",
    "plain": MODEL + "analyses:\n  modal: {speeds_rpm: [0, 1000], modes: 2}\n",
}


class RotordynamicsPlotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="studyrun-plot-rd-")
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

    def test_bode(self):
        self.check_writes("bode", self.db("rotor"), ["--case", "1"],
                          ["amplitude, 0-peak [µm]", "phase [deg]", "running speed [rpm]", "probe 1", "probe 2", "plot-rotor"])
        self.check_refuses("bode", self.db("plain"), ["--case", "1"], ["analyses.unbalance"])
        self.check_refuses("bode", self.db("rotor"), [], ["--case"])

    def test_polar(self):
        self.check_writes("polar", self.db("rotor"), ["--case", "1"], ["0-peak [µm]", "probe 2", "rpm"])
        self.check_refuses("polar", self.db("plain"), ["--case", "1"], ["analyses.unbalance"])

    def test_mode_shape(self):
        self.check_writes("mode-shape", self.db("rotor"), ["--case", "1", "--speed", "3000"],
                          ["z along the rotor [m]", "normalised", "forward 1", "backward 1", "3000 rpm"])
        self.check_refuses("mode-shape", self.db("plain"), ["--case", "1"], ["shapes: true"])
        self.check_refuses("mode-shape", self.db("rotor"), ["--case", "1", "--speed", "3500"], ["3000"])


if __name__ == "__main__":
    unittest.main()
