"""The block convention (doc_blocks.py) and the runner (run_doc_blocks.py) on crafted pages."""
import os
import subprocess
import sys
import tempfile
import unittest

from doc_blocks import BlockError, parse

HERE = os.path.dirname(os.path.abspath(__file__))
FENCE = "```"


def page(*blocks):
    return "\n".join(f"Text.\n\n{FENCE}{info}\n{code}\n{FENCE}\n" for info, code in blocks)


class ParseTest(unittest.TestCase):
    def test_languages_and_directives(self):
        blocks = parse("p.md", page(("sh", "echo 1"), ("python", "print(2)"), ("text", "slung list"),
                                    ("sh no-run: needs a Slurm cluster", "sbatch x"),
                                    ("sh shorten: runs = 1000 => runs = 4 ;; 100 => 5", "echo runs = 1000 100")))
        self.assertEqual([b.language for b in blocks], ["sh", "python", "text", "sh", "sh"])
        self.assertEqual([b.runs for b in blocks], [True, True, False, False, True])
        self.assertEqual(blocks[3].no_run, "needs a Slurm cluster")
        self.assertEqual(blocks[4].runnable_code(), "echo runs = 4 5\n")
        self.assertEqual(blocks[0].line, 3)

    def test_indented_fence_is_dedented(self):
        blocks = parse("p.md", "- item:\n  ```sh\n  echo a\n    echo b\n  ```\n")
        self.assertEqual(blocks[0].code, "echo a\n  echo b\n")

    def test_declared_outputs(self):
        blocks = parse("p.md", page(("sh", "scripts/demo   # writes: out/a.h5 out/b/*.png")))
        self.assertEqual(blocks[0].declared_outputs(), ["out/a.h5", "out/b/*.png"])

    def test_each_broken_convention_names_the_line_and_the_fix(self):
        cases = {
            f"{FENCE}\nslung list\n{FENCE}\n": "p.md:1: a fence without an info string",
            f"{FENCE}fortran\nx\n{FENCE}\n": "unknown block language 'fortran'",
            f"{FENCE}sh no-run:\nx\n{FENCE}\n": "'no-run:' needs a reason",
            f"{FENCE}sh later\nx\n{FENCE}\n": "unknown directive 'later'",
            f"{FENCE}sh shorten: 100 => 5\necho 7\n{FENCE}\n": "'shorten:' text '100' is not in the block",
            f"{FENCE}sh shorten: 100 5\necho 100\n{FENCE}\n": "is not 'OLD => NEW'",
            f"{FENCE}toml no-run: x\na = 1\n{FENCE}\n": "a ```toml block is never run",
            f"{FENCE}sh\necho never closed\n": "p.md:1: the fence is never closed",
        }
        for text, message in cases.items():
            with self.subTest(text=text):
                with self.assertRaises(BlockError) as e:
                    parse("p.md", text)
                self.assertIn(message, str(e.exception))


class RunnerTest(unittest.TestCase):
    def run_page(self, text, *extra):
        with tempfile.TemporaryDirectory() as repo:
            with open(os.path.join(repo, "page.md"), "w") as f:
                f.write(text)
            os.mkdir(os.path.join(repo, "build"))
            done = subprocess.run([sys.executable, os.path.join(HERE, "run_doc_blocks.py"), "--repo", repo,
                                   "--build", os.path.join(repo, "build"), *extra, "page.md"],
                                  capture_output=True, text=True)
            return done.returncode, done.stdout

    def test_blocks_share_out_in_order(self):
        code, out = self.run_page(page(("sh", "mkdir -p out/d && echo 1 > out/d/a.txt  # writes: out/d/a.txt"),
                                       ("python", "print(open('out/d/a.txt').read().strip())"),
                                       ("sh no-run: shown only", "exit 1")))
        self.assertEqual(code, 0, out)
        self.assertIn("blocks: 2 passed, 0 failed, 1 skipped", out)

    def test_failures(self):
        cases = {
            "exit 1": ("sh", "true\nfalse\ntrue"),
            "a Python traceback": ("python", "import sys\ntry:\n    1/0\nexcept Exception:\n"
                                   "    import traceback; traceback.print_exc()"),
            "did not write out/x.h5": ("sh", "echo pretend --out out/x.h5"),
            "did not write out/y.png": ("sh", "true  # writes: out/y.png"),
        }
        for message, block in cases.items():
            with self.subTest(message=message):
                code, out = self.run_page(page(block))
                self.assertEqual(code, 1, out)
                self.assertIn(message, out)
                self.assertIn("blocks: 0 passed, 1 failed, 0 skipped", out)

    def test_required_text(self):
        code, out = self.run_page(page(("sh no-run: x", "scripts/demo")), "--require", "scripts/demo")
        self.assertEqual(code, 1, out)
        self.assertIn("no runnable block contains 'scripts/demo'", out)


if __name__ == "__main__":
    unittest.main()
