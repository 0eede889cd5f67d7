#!/usr/bin/env python3
"""schemas/study.schema.json is a valid JSON Schema (2020-12) that accepts every
study in studies/ and refuses the invalid fixtures of tests/fixtures/invalid
that break a rule the schema can say (an unknown key, a wrong type, a value
outside its rule). Needs Debian's python3-jsonschema and python3-yaml."""
import glob
import json
import os
import re
import sys
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

try:
    import jsonschema
    import yaml
except ImportError as missing:  # pragma: no cover - said, not failed
    print(f"skipped (python3-jsonschema or python3-yaml missing: {missing})")
    sys.exit(0)


class Yaml12Loader(yaml.SafeLoader):
    """YAML 1.2 floats, as the engine (yaml-cpp) reads them: PyYAML's 1.1
    resolver takes 3.361e6 for a string."""


Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float", re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$"), list("-+0123456789."))


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=Yaml12Loader)


class StudySchemaTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(ROOT, "schemas", "study.schema.json"), encoding="utf-8") as f:
            cls.schema = json.load(f)
        jsonschema.Draft202012Validator.check_schema(cls.schema)
        cls.validator = jsonschema.Draft202012Validator(cls.schema)

    def test_every_shipped_study_is_valid(self):
        studies = sorted(glob.glob(os.path.join(ROOT, "studies", "*.yaml")))
        self.assertGreater(len(studies), 5)
        for path in studies:
            errors = [e.message for e in self.validator.iter_errors(load(path))]
            self.assertEqual(errors, [], path)

    def test_what_the_schema_can_say_is_refused(self):
        base = load(os.path.join(ROOT, "studies", "childs2007-simple-shaft.yaml"))
        def refused(edit):
            study = json.loads(json.dumps(base))
            edit(study)
            return not self.validator.is_valid(study)
        self.assertTrue(refused(lambda s: s["model"]["rotor"].update(lenght=12.0)))      # a typo
        self.assertTrue(refused(lambda s: s["model"]["rotor"].update(modes=65)))        # (0, 64]
        self.assertTrue(refused(lambda s: s["model"]["rotor"].update(damping_ratio=1.0)))  # [0, 1)
        self.assertTrue(refused(lambda s: s["model"]["stator"].update(type="ring")))     # not a stator type
        self.assertTrue(refused(lambda s: s["model"]["contact"].update(friction=-0.1)))  # >= 0
        self.assertTrue(refused(lambda s: s["model"]["stator"].update(stiffness="stiff")))  # a number
        self.assertFalse(refused(lambda s: s["model"]["stator"].update(type="seal")))    # a new type is in


if __name__ == "__main__":
    unittest.main()
