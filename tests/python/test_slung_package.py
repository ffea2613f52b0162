"""Tests of python/slung on the fixtures of tests/viewer/make_fixtures.py.

Environment: SLUNG_FIXTURES (the fixture directory), SLUNG_BINARY (slung),
PYTHONPATH including python/.
"""
import json
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np

import slung

FIXTURES = os.environ["SLUNG_FIXTURES"]
BINARY = os.environ["SLUNG_BINARY"]


def fixture(name):
    return os.path.join(FIXTURES, name)


def page_data(html_path):
    with open(html_path) as f:
        text = f.read()
    m = re.search(r'<script type="application/json" id="slung-data">(.*?)</script>', text, re.S)
    return json.loads(m.group(1))


class RunTest(unittest.TestCase):
    def test_status_attrs_and_config(self):
        with slung.load(fixture("run.h5")) as run:
            self.assertEqual(run.status, "ok")
            self.assertTrue(run.complete)
            self.assertEqual(run.attrs["experiment"], "sec6-position")
            self.assertEqual(run.config["plant"], "kane")
            self.assertEqual(run.attrs["plant_formulation"], "kane")
            self.assertEqual(run.config["t_final_s"], 12.0)
            self.assertEqual(len(run.config["quadrotor"]), 3)

    def test_round_trip_against_the_cpp_reader(self):
        # `slung view` reads the file with the C++ Hdf5Reader and embeds the values
        # (6 significant digits, t with 9); with a frame budget above the row
        # count nothing is decimated.
        with tempfile.TemporaryDirectory() as tmp:
            page = os.path.join(tmp, "run.html")
            subprocess.run([BINARY, "view", fixture("run.h5"), "--max-frames", "1000000",
                            "-o", page], check=True, capture_output=True)
            track = page_data(page)["tracks"][0]
        with slung.load(fixture("run.h5")) as run:
            self.assertEqual(track["label"], "plant")
            np.testing.assert_allclose(track["t"], run.time("plant"), rtol=1e-9, atol=1e-9)
            for name in ("payload_position", "payload_quaternion", "quad_position",
                         "quad_quaternion", "cable_vector", "cable_tension", "cable_taut"):
                values = run[f"plant/{name}"]
                self.assertEqual(len(track[name]), values.size, name)
                np.testing.assert_allclose(track[name], values.reshape(-1), rtol=1e-5,
                                           atol=1e-12, err_msg=name)
            e_p = run["controller/position_error"]
            np.testing.assert_allclose(track["path_error_norm"]["v"], np.linalg.norm(e_p, axis=1),
                                       rtol=1e-5, atol=1e-12)

    def test_shapes_and_status_agree_with_slung_inspect(self):
        text = subprocess.run([BINARY, "inspect", fixture("compare.h5")], check=True,
                              capture_output=True, text=True).stdout
        with slung.load(fixture("compare.h5")) as run:
            self.assertIn(run.status, text)
            shape = run["kane/plant/quad_quaternion"].shape
            self.assertIn(f"/kane/plant/quad_quaternion: float64 {shape}", text)

    def test_frame_columns_index_and_units(self):
        with slung.load(fixture("run.h5")) as run:
            df = run.frame("plant")
            t = run.time("plant")
            np.testing.assert_array_equal(df.index.to_numpy(), t)
            self.assertEqual(df.index.name, "t")
            for column in ("payload_position_x", "payload_position_z", "payload_quaternion_w",
                           "quad_position_3_z", "quad_quaternion_1_w", "cable_tip_2_y",
                           "cable_tension_1", "cable_tension_3", "payload_rotation_3_3", "energy"):
                self.assertIn(column, df.columns)
            self.assertNotIn("cable_tension_x", df.columns)
            np.testing.assert_array_equal(df["quad_position_2_y"], run["plant/quad_position"][:, 1, 1])
            np.testing.assert_array_equal(df["cable_tension_3"], run["plant/cable_tension"][:, 2])
            self.assertEqual(df.attrs["units"]["payload_position_x"], "m")
            self.assertEqual(df.attrs["units"]["cable_tension_1"], "N")
            self.assertEqual(df.attrs["group"], "plant")

    def test_partial_file_is_cut_to_complete_rows(self):
        with slung.load(fixture("killed.h5.partial")) as run:
            self.assertEqual(run.status, "incomplete")
            self.assertFalse(run.complete)
            rows = len(run.time("plant"))
            self.assertGreater(rows, 10)
            self.assertEqual(run["plant/payload_position"].shape, (rows, 3))
            self.assertEqual(run["plant/cable_tension"].shape, (rows, 3))
            self.assertEqual(len(run.frame("plant")), rows)
            self.assertEqual(run.attrs["experiment"], "sec5")

    def test_compare_file_has_both_plants(self):
        with slung.load(fixture("compare.h5")) as run:
            self.assertIn("simbody/plant", run.groups)
            self.assertIn("kane/plant", run.groups)
            self.assertIn("deviation", run.groups)
            kane, simbody = run.frame("kane/plant"), run.frame("/simbody/plant")
            # The Kane model also logs its signed constraint tension.
            self.assertEqual(set(kane.columns) - set(simbody.columns),
                             {f"cable_tension_signed_{j}" for j in (1, 2, 3)})
            np.testing.assert_allclose(kane["payload_position_z"], simbody["payload_position_z"],
                                       atol=1e-4)

    def test_missing_group_and_dataset_are_named(self):
        with slung.load(fixture("run.h5")) as run:
            with self.assertRaisesRegex(KeyError, r"has no group /kane/plant; groups with a "
                                                  r"time axis: .*controller.*plant"):
                run.time("kane/plant")
            with self.assertRaisesRegex(KeyError, r"has no dataset /plant/nothing"):
                run["plant/nothing"]

    def test_not_hdf5_is_refused_clearly(self):
        with self.assertRaisesRegex(slung.NotASlungFile,
                                    r"not_hdf5.h5' is not a Slung run file: it cannot be opened "
                                    r"as HDF5"):
            slung.load(fixture("not_hdf5.h5"))

    def test_foreign_hdf5_is_refused_clearly(self):
        with self.assertRaisesRegex(slung.NotASlungFile,
                                    r"not_slung.h5' is not a Slung run file: it has no "
                                    r"slung_version attribute or no /config dataset"):
            slung.load(fixture("not_slung.h5"))


class CampaignTest(unittest.TestCase):
    def test_summary_and_runs(self):
        df = slung.load_campaign(fixture("campaign"))
        self.assertEqual(list(df.columns), ["run", "status", "seed", "payload.mass_kg",
                                            "max_tension_N", "wall_time_s"])
        self.assertEqual(list(df["run"]), [0, 1, 2, 3])
        self.assertIn("payload.mass_kg", df.attrs["spec"])
        with df.slung.run(1) as run:
            self.assertEqual(run.config["payload"]["mass_kg"], 0.4)
            self.assertAlmostEqual(float(np.max(run["plant/cable_tension"])),
                                   float(df.loc[1, "max_tension_N"]), places=9)
        self.assertEqual(df.slung.path(2), os.path.join(fixture("campaign"), "runs", "00002.h5"))

    def test_run_without_file_is_named(self):
        df = slung.load_campaign(fixture("campaign"))
        with self.assertRaisesRegex(FileNotFoundError, r"run 3 of campaign '.*campaign' has no "
                                                       r"file: '.*00003.h5' does not exist"):
            df.slung.run(3)

    def test_directory_without_summary_is_refused(self):
        with self.assertRaisesRegex(FileNotFoundError, r"is not a campaign directory: "
                                                       r"'.*summary.csv' does not exist"):
            slung.load_campaign(FIXTURES)


if __name__ == "__main__":
    unittest.main()
