"""scripts/calibrate-bartha solves to the values studies/bartha2000-rig-calibrated.yaml
ships (d to 0.01 mm, M to 1 g), and the other pair of unknowns (supports, disk)
is reported as having no solution rather than a false fit."""
import os
import re
import subprocess
import sys
import unittest

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "calibrate-bartha")
BINARY = os.environ.get("STUDYRUN_BINARY", os.path.join(ROOT, "build", "bin", "studyrun"))


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, "--studyrun", BINARY, *args],
                          capture_output=True, text=True, timeout=600)


class CalibrateBartha(unittest.TestCase):
    def test_the_solve_gives_the_shipped_study(self):
        r = run()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        fitted = re.search(r"fitted: d = ([0-9.e-]+) m, M = ([0-9.e-]+) kg", r.stdout)
        self.assertIsNotNone(fitted, r.stdout)
        with open(os.path.join(ROOT, "studies", "bartha2000-rig-calibrated.yaml")) as f:
            study = yaml.safe_load(f)
        rotor = study["model"]["rotor"]
        for section in rotor["sections"]:
            self.assertEqual(section["diameter"], float(fitted.group(1)))
        self.assertEqual(rotor["disks"][0]["mass"], float(fitted.group(2)))
        figures = re.search(r"band start ([0-9.]+) Hz \(paper 50\), whip n=1 ([0-9.]+) Hz", r.stdout)
        self.assertAlmostEqual(float(figures.group(1)), 50.0, delta=0.1)
        self.assertAlmostEqual(float(figures.group(2)), 1600.0, delta=1.0)

    def test_fitting_the_supports_instead_has_no_solution(self):
        r = run("--fit", "support")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("no solution with k_b and M", r.stdout)


if __name__ == "__main__":
    unittest.main()
