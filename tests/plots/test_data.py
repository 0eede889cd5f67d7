"""scripts/studyrun_data: the views as pandas DataFrames with units, and the
README's "Data out" examples, run as they are written in the folder of the
databases they name. Run by ctest (tests/CMakeLists.txt)."""
import os
import re
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STUDYRUN = os.path.abspath(os.environ.get("STUDYRUN_BINARY", os.path.join(ROOT, "build", "bin", "studyrun")))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import studyrun_data  # noqa: E402

# design-space-map's axes on fewer points, analytic only (the shipped study's transient runs take minutes).
DESIGN_SPACE = """study: design-space-map
model:
  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11,
          modes: 7, damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}
  stator: {mass: 139, stiffness: 3.361e6, damping: 216}
  contact: {clearance: 0.04445, friction: 0.25}
analyses:
  analytic: {max_frequency_hz: 50}
sweep:
  grid:
    model.rotor.contact_location: [1.505, 3.01, 6.02]
    model.rotor.modes: [1, 3, 7]
    model.rotor.damping_ratio: [0.005, 0.02]
"""


def readme_examples():
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        text = f.read()
    section = text[text.index("### Data out"):]
    section = section[:section.index("\n## ")]
    return re.findall(r"```python\n(.*?)```", section, re.S)


class DataTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="studyrun-data-")
        os.symlink(os.path.join(ROOT, "scripts"), os.path.join(cls.dir, "scripts"))
        with open(os.path.join(cls.dir, "design-space-map.yaml"), "w") as f:
            f.write(DESIGN_SPACE)
        for study, source in (("design-space-map", os.path.join(cls.dir, "design-space-map.yaml")),
                              ("two-disk-rotor", os.path.join(ROOT, "studies", "two-disk-rotor.yaml")),
                              ("childs2007-simple-shaft-transient",
                               os.path.join(ROOT, "studies", "childs2007-simple-shaft-transient.yaml"))):
            subprocess.run([STUDYRUN, "run", source, "--db", study + ".db", "--quiet"], cwd=cls.dir, check=True)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def test_readme_examples_run_as_written(self):
        examples = readme_examples()
        self.assertEqual(len(examples), 3)
        expected = [["rpm m", "rotor_modes"], ["backward_whip", "8000 m", "low_rpm"], ["frequency_hz [Hz]", "engine_version"]]
        for code, words in zip(examples, expected):
            r = subprocess.run(["/usr/bin/python3", "-c", code], cwd=self.dir, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, f"{code}\n{r.stderr}")
            for w in words:
                self.assertIn(w, r.stdout, code)

    def test_units_come_from_the_registry_and_the_names(self):
        with studyrun_data.open(os.path.join(self.dir, "two-disk-rotor.db")) as db:
            cases = db.frame("cases")
            units = cases.attrs["units"]
            self.assertEqual(units["rotor_radius"], "m")
            # A swept list field: the registry has a row for the list only, so its unit is unknown (None), not "-".
            self.assertIsNone(units["rotor_disks_0_mass"])
            self.assertEqual(units["stator_damping_n_s_per_m"], "N s/m")  # an alias carries its parameter's unit
            modes = db.frame("modes")
            self.assertEqual(modes.attrs["units"]["frequency_hz"], "Hz")
            self.assertEqual(modes.attrs["units"]["speed_rpm"], "rpm")
            self.assertEqual(db.swept(), ["rotor_disks_0_mass"])
            # The frame is the view: the same rows as SQL gives.
            con = sqlite3.connect(f"file:{os.path.join(self.dir, 'two-disk-rotor.db')}?mode=ro", uri=True)
            self.assertEqual(len(modes), con.execute("SELECT count(*) FROM modes").fetchone()[0])
            con.close()

    def test_a_unit_in_the_registry_changes_the_frame(self):
        copy = os.path.join(self.dir, "copy.db")
        shutil.copy(os.path.join(self.dir, "design-space-map.db"), copy)
        con = sqlite3.connect(copy)
        con.execute("UPDATE parameters SET unit = 'furlong' WHERE column_name = 'rotor_contact_location'")
        con.commit()
        con.close()
        with studyrun_data.open(copy) as db:
            self.assertEqual(db.frame("cases").attrs["units"]["rotor_contact_location"], "furlong")

    def test_refuses_what_is_not_a_study_database(self):
        with self.assertRaises(studyrun_data.NotAStudyDatabase):
            studyrun_data.open(os.path.join(self.dir, "missing.db"))
        other = os.path.join(self.dir, "other.db")
        con = sqlite3.connect(other)
        con.execute("CREATE TABLE t (x)")
        con.close()
        with self.assertRaises(studyrun_data.NotAStudyDatabase):
            studyrun_data.open(other)
        with studyrun_data.open(os.path.join(self.dir, "design-space-map.db")) as db, self.assertRaises(KeyError):
            db.frame("no_such_view")


if __name__ == "__main__":
    unittest.main()
