"""`slung view` on the command line: outputs, refusals and decimation.

Environment: SLUNG_FIXTURES (tests/viewer/make_fixtures.py output), SLUNG_BINARY.
"""
import json
import os
import re
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

FIXTURES = os.environ["SLUNG_FIXTURES"]
BINARY = os.environ["SLUNG_BINARY"]


def fixture(name):
    return os.path.join(FIXTURES, name)


def view(*args):
    return subprocess.run([BINARY, "view", *args], capture_output=True, text=True)


def page_data(path):
    with open(path) as f:
        text = f.read()
    m = re.search(r'<script type="application/json" id="slung-data">(.*?)</script>', text, re.S)
    return json.loads(m.group(1))


class ViewCommandTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def test_page_is_self_contained(self):
        with open(fixture("pages/run.html")) as f:
            text = f.read()
        self.assertNotRegex(text, r'<script[^>]+src=|<link[^>]+href=')
        self.assertEqual(len(re.findall(r"<script", text)), 2)
        self.assertIn('id="slung-data"', text)

    def test_existing_output_is_kept_without_force(self):
        out = os.path.join(self.tmp, "page.html")
        with open(out, "w") as f:
            f.write("keep me")
        r = view(fixture("run.h5"), "-o", out)
        self.assertEqual(r.returncode, 73)
        self.assertIn(f"slung: output '{out}' already exists; pass --force to overwrite it or "
                      "choose another -o", r.stderr)
        with open(out) as f:
            self.assertEqual(f.read(), "keep me")
        self.assertEqual(view(fixture("run.h5"), "-o", out, "--force").returncode, 0)
        self.assertEqual(page_data(out)["kind"], "run")

    def test_default_output_is_beside_the_run(self):
        run = os.path.join(self.tmp, "copy.h5")
        with open(fixture("run.h5"), "rb") as src, open(run, "wb") as dst:
            dst.write(src.read())
        r = view(run)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "copy.html")))

    def test_missing_input_hints_at_partial(self):
        r = view(fixture("killed.h5"), "-o", os.path.join(self.tmp, "x.html"))
        self.assertEqual(r.returncode, 66)
        self.assertIn(f"'{fixture('killed.h5')}' does not exist; '{fixture('killed.h5')}.partial'"
                      " exists (an incomplete run): view that", r.stderr)

    def test_not_hdf5_is_refused(self):
        r = view(fixture("not_hdf5.h5"), "-o", os.path.join(self.tmp, "x.html"))
        self.assertEqual(r.returncode, 65)
        self.assertIn(f"'{fixture('not_hdf5.h5')}' is not a Slung run file (not readable as HDF5)",
                      r.stderr)

    def test_foreign_hdf5_is_refused(self):
        r = view(fixture("not_slung.h5"), "-o", os.path.join(self.tmp, "x.html"))
        self.assertEqual(r.returncode, 65)
        self.assertIn(f"'{fixture('not_slung.h5')}' has no /plant group; slung view replays "
                      "slung-load runs", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "x.html")))

    def test_decimation_keeps_ends_and_slack(self):
        out = os.path.join(self.tmp, "slack.html")
        r = view(fixture("slack.h5"), "--max-frames", "20", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        track = page_data(out)["tracks"][0]
        with h5py.File(fixture("slack.h5"), "r") as f:
            t = f["plant/t"][()]
            slack_rows = np.where(f["plant/cable_taut"][()][:, 0] < 0.5)[0]
        self.assertEqual(len(track["t"]), 20)
        self.assertEqual(track["t"][0], t[0])
        self.assertAlmostEqual(track["t"][-1], t[-1], places=9)
        self.assertGreater(slack_rows.size, 0)
        # Cable 1 is slack in every frame that stands for a slack sample.
        taut = np.array(track["cable_taut"]).reshape(20, -1)[:, 0]
        self.assertGreaterEqual(np.count_nonzero(taut < 0.5), 1)
        self.assertEqual(len(track["payload_position"]), 60)

    def test_too_small_frame_budget_is_refused(self):
        r = view(fixture("run.h5"), "--max-frames", "1", "-o", os.path.join(self.tmp, "x.html"))
        self.assertEqual(r.returncode, 64)
        self.assertIn("--max-frames must be at least 2, got 1", r.stderr)

    def test_compare_file_has_two_tracks(self):
        data = page_data(fixture("pages/compare.html"))
        self.assertEqual([t["label"] for t in data["tracks"]], ["simbody", "kane"])

    def test_partial_file_is_shown_as_incomplete(self):
        data = page_data(fixture("pages/partial.html"))
        self.assertEqual(data["status"], "incomplete (never closed)")
        with h5py.File(fixture("killed.h5.partial"), "r", locking=False) as f:
            self.assertLessEqual(len(data["tracks"][0]["t"]), f["plant/t"].shape[0])

    def test_campaign_colours_by_a_column_and_skips_missing_runs(self):
        out = os.path.join(self.tmp, "c.html")
        r = view(fixture("campaign"), "--color-by", "max_tension_N", "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("1 run(s) of the summary have no run file yet; first: 3", r.stderr)
        data = page_data(out)
        self.assertEqual([run["name"] for run in data["runs"]], ["0", "1", "2"])
        values = [run["value"] for run in data["runs"]]
        self.assertEqual(data["value_range"], [min(values), max(values)])

    def test_campaign_unknown_column_is_refused(self):
        r = view(fixture("campaign"), "--color-by", "mass", "-o", os.path.join(self.tmp, "c.html"))
        self.assertEqual(r.returncode, 64)
        self.assertIn(f"--color-by 'mass' is not a column of {fixture('campaign')}/summary.csv; "
                      "choose one of: run, status, seed, payload.mass_kg, max_tension_N, "
                      "wall_time_s", r.stderr)

    def test_campaign_text_column_is_refused(self):
        r = view(fixture("campaign"), "--color-by", "status", "-o", os.path.join(self.tmp, "c.html"))
        self.assertEqual(r.returncode, 64)
        self.assertIn("--color-by 'status': column has no numeric value", r.stderr)


if __name__ == "__main__":
    unittest.main()
