"""`slung view` under hostile outputs, inputs and signals: the page is whole
under its name or absent, as `slung run` promises for its file.

Environment: SLUNG_FIXTURES (tests/viewer/make_fixtures.py output), SLUNG_BINARY.
A signal reaches `view` at a known point: blocked reading its bundle from a
FIFO (SLUNG_VIEWER_BUNDLE); the seeded sweep then signals at random moments.
"""
import os
import random
import signal
import subprocess
import tempfile
import time
import unittest

from test_view_command import BINARY, fixture, page_data, view


def bundle_path():
    return os.path.join(os.path.dirname(os.path.dirname(BINARY)), "share", "slung", "viewer.js")


class ViewFaultTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp, name)

    def test_link_fifo_and_directory_outputs_are_refused(self):
        target = self.path("target.html")
        with open(target, "w") as f:
            f.write("keep me")
        os.symlink(target, self.path("link.html"))
        os.mkfifo(self.path("fifo.html"))
        os.mkdir(self.path("dir.html"))
        for name, kind in [("link.html", "a symbolic link"), ("fifo.html", "a FIFO"),
                           ("dir.html", "a directory")]:
            r = subprocess.run([BINARY, "view", fixture("run.h5"), "-o", self.path(name), "--force"],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 73, r.stderr)
            self.assertIn(f"output '{self.path(name)}' is {kind}; slung replaces only regular files",
                          r.stderr)
            self.assertNotIn("wrote", r.stderr)
        with open(target) as f:
            self.assertEqual(f.read(), "keep me")
        self.assertFalse(os.path.exists(self.path("link.html.partial")))

    def test_partial_page_is_refused_without_force_and_replaced_with_it(self):
        out = self.path("p.html")
        with open(out + ".partial", "w") as f:
            f.write("cut")
        r = view(fixture("run.h5"), "-o", out)
        self.assertEqual(r.returncode, 73)
        self.assertIn(f"output '{out}.partial' already exists; pass --force", r.stderr)
        r = view(fixture("run.h5"), "-o", out, "--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(page_data(out)["kind"], "run")
        self.assertFalse(os.path.exists(out + ".partial"))

    def test_fifo_input_is_refused_without_blocking(self):
        os.mkfifo(self.path("run.h5"))
        r = subprocess.run([BINARY, "view", self.path("run.h5"), "-o", self.path("x.html")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 66, r.stderr)
        self.assertIn(f"'{self.path('run.h5')}' is a FIFO; give a run file or a campaign directory",
                      r.stderr)

    def test_campaign_run_file_is_named(self):
        with open(self.path("spec.toml"), "w") as f:
            f.write('experiment = "sec5"\nruns = 1\nseed = 1\n[base]\nplant = "kane"\nt_final_s = 1.0\n')
        r = subprocess.run([BINARY, "campaign", "run", self.path("spec.toml"), "--out", self.path("c")],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        run = self.path("c/runs/00000.h5")
        r = view(run, "-o", self.path("x.html"))
        self.assertEqual(r.returncode, 65, r.stderr)
        self.assertIn(f"'{run}' has no /plant/payload_quaternion (and 5 more): it keeps only the "
                      "payload path, as a campaign's runs do (log.keep); view the campaign directory",
                      r.stderr)
        self.assertNotIn("HDF5", r.stderr)
        self.assertFalse(os.path.exists(self.path("x.html")))

    def held_view(self, out):
        """`slung view` blocked reading its bundle from a FIFO: returns (process, FIFO)."""
        fifo = self.path("bundle.js")
        if not os.path.exists(fifo):
            os.mkfifo(fifo)
        env = dict(os.environ, SLUNG_VIEWER_BUNDLE=fifo)
        proc = subprocess.Popen([BINARY, "view", fixture("run.h5"), "-o", out, "--force"], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        return proc, fifo

    def test_stop_signal_leaves_no_page(self):
        with open(bundle_path()) as f:
            bundle = f.read()
        for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            out = self.path(f"s{sig}.html")
            with open(out, "w") as f:
                f.write("the old page")
            proc, fifo = self.held_view(out)
            with open(fifo, "w") as f:  # returns once view opened it: it has its handlers
                proc.send_signal(sig)
                f.write(bundle)
            _, err = proc.communicate(timeout=120)
            self.assertEqual(proc.returncode, 128 + sig, err)
            self.assertIn("stopped by a signal; no page written", err)
            with open(out) as f:
                self.assertEqual(f.read(), "the old page")  # --force replaces only with a whole page
            self.assertFalse(os.path.exists(out + ".partial"))

    def test_seeded_random_signals_leave_a_whole_page_or_none(self):
        rng = random.Random(20261220)
        start = time.monotonic()
        self.assertEqual(view(fixture("run.h5"), "-o", self.path("timed.html")).returncode, 0)
        duration_s = time.monotonic() - start
        outcomes = {"page": 0, "none": 0}
        sigs = [signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGKILL]
        for trial in range(50):
            out = self.path(f"r{trial}.html")
            sig = sigs[trial % 4]
            proc = subprocess.Popen([BINARY, "view", fixture("run.h5"), "-o", out],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            time.sleep(rng.uniform(0.0, 1.2 * duration_s))
            proc.send_signal(sig)
            _, err = proc.communicate(timeout=120)
            with self.subTest(trial=trial, signal=sig, code=proc.returncode):
                if os.path.exists(out):
                    # A handled signal after the rename is too late to stop it: exit 0. SIGKILL
                    # can land between the rename and the exit: the page must still be whole.
                    if sig != signal.SIGKILL:
                        self.assertEqual(proc.returncode, 0, err)
                        self.assertIn("slung: wrote", err)
                    self.assertEqual(page_data(out)["kind"], "run")
                    outcomes["page"] += 1
                else:
                    self.assertNotEqual(proc.returncode, 0, err)
                    self.assertNotIn("slung: wrote", err)
                    outcomes["none"] += 1
                if sig != signal.SIGKILL:
                    self.assertFalse(os.path.exists(out + ".partial"))
                elif os.path.exists(out + ".partial"):
                    os.remove(out + ".partial")  # SIGKILL cannot be handled: the name stays clean
        self.assertEqual(sum(outcomes.values()), 50)


if __name__ == "__main__":
    unittest.main()
