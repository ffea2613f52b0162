#!/usr/bin/python3
"""Runs every runnable fenced block of Markdown pages, in order, as a newcomer would.

usage: run_doc_blocks.py --repo ROOT --build BUILD [--require TEXT]... [--keep] PAGE.md...

Each page gets a scratch directory that links the repository's top-level
entries (scripts/, data/, python/, examples/, ...), links build/ to BUILD and
starts with an empty out/, so a block's `out/...` files are the scratch's and
the next block finds them. Blocks run with SLUNG_SKIP_BUILD=1 (scripts/build
only checks the binary), PYTHONPATH=build/python:python (the package with its
C++ core first, then the loader alone) and HOME inside the scratch.

A block fails when it exits non-zero, prints a Python traceback, or does not
leave behind what it says it writes: the paths after `--out`, `-o` and
`--out-dir` in its commands, and those of a `# writes:` comment. The block
convention is in doc_blocks.py. `--require TEXT`: the page must have a
runnable block containing TEXT (the README's `scripts/demo`).
"""
import argparse
import glob
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from doc_blocks import BlockError, parse  # noqa: E402

OUTPUT_FLAGS = ("--out", "-o", "--out-dir")
TAIL_CHARS = 4000


def make_scratch(repo, build):
    scratch = tempfile.mkdtemp(prefix="slung-docs-")
    for name in os.listdir(repo):
        if name in (".git", "out") or name.startswith("build"):
            continue
        os.symlink(os.path.join(repo, name), os.path.join(scratch, name))
    os.symlink(build, os.path.join(scratch, "build"))
    for name in ("out", "home", ".blocks"):
        os.mkdir(os.path.join(scratch, name))
    return scratch


def flag_outputs(code):
    """Paths given to --out, -o or --out-dir in a shell block (not after `||`)."""
    found = []
    for line in code.replace("\\\n", " ").splitlines():
        line = line.split(" #")[0]
        if "||" in line or "--dry-run" in line:
            continue
        try:
            words = shlex.split(line, comments=True)
        except ValueError:
            continue
        for flag, value in zip(words, words[1:]):
            if flag in OUTPUT_FLAGS and "$" not in value:
                found.append(value)
    return found


def missing_outputs(block, code, scratch):
    wanted = block.declared_outputs() + (flag_outputs(code) if block.language == "sh" else [])
    missing = []
    for path in wanted:
        matches = glob.glob(os.path.join(scratch, os.path.expanduser(path)))
        if not any(os.path.isdir(m) or os.path.getsize(m) > 0 for m in matches):
            missing.append(path)
    return missing


def run_block(block, scratch, timeout_s):
    """(ok, message, seconds) for one runnable block."""
    code = block.runnable_code()
    script = os.path.join(scratch, ".blocks", f"{os.path.basename(block.path)}-{block.line}")
    with open(script, "w") as f:
        f.write(code)
    command = ["bash", "-e", "-o", "pipefail", script] if block.language == "sh" else ["/usr/bin/python3", script]
    env = dict(os.environ, SLUNG_SKIP_BUILD="1", HOME=os.path.join(scratch, "home"),
               PYTHONPATH=os.pathsep.join([os.path.join(scratch, "build", "python"),
                                               os.path.join(scratch, "python")]),
               MPLBACKEND="Agg")
    start = time.monotonic()
    try:
        done = subprocess.run(command, cwd=scratch, env=env, stdin=subprocess.DEVNULL,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout_s)
    except subprocess.TimeoutExpired as e:
        out = (e.output or b"").decode(errors="replace")
        return False, f"timed out after {timeout_s} s\n{out[-TAIL_CHARS:]}", time.monotonic() - start
    seconds = time.monotonic() - start
    out = done.stdout.decode(errors="replace")
    problems = []
    if done.returncode != 0:
        problems.append(f"exit {done.returncode}")
    if "Traceback (most recent call last)" in out:
        problems.append("a Python traceback")
    missing = missing_outputs(block, code, scratch)
    if missing:
        problems.append("did not write " + ", ".join(missing))
    if problems:
        return False, "; ".join(problems) + "\n" + out[-TAIL_CHARS:], seconds
    return True, "", seconds


def check_page(page, repo, build, required, timeout_s, keep):
    """Runs one page's blocks; returns (passed, failed, skipped)."""
    rel = os.path.relpath(page, repo)
    with open(page, encoding="utf-8") as f:
        blocks = parse(rel, f.read())
    for text in required:
        if not any(b.runs and text in b.code for b in blocks):
            raise BlockError(f"{rel}: no runnable block contains '{text}'")
    scratch = make_scratch(repo, build)
    passed = failed = skipped = 0
    for block in blocks:
        if not block.runs:
            if block.no_run:
                skipped += 1
                print(f"skip  {block.where} ({block.language} no-run: {block.no_run})")
            continue
        first = block.code.strip().splitlines()[0] if block.code.strip() else ""
        note = " (shortened: " + "; ".join(f"{o} => {n}" for o, n in block.shorten) + ")" if block.shorten else ""
        ok, message, seconds = run_block(block, scratch, timeout_s)
        print(f"{'ok  ' if ok else 'FAIL'}  {block.where} {block.language} {seconds:.1f} s: {first[:80]}{note}",
              flush=True)
        if ok:
            passed += 1
        else:
            failed += 1
            print("      " + message.replace("\n", "\n      "), flush=True)
    if keep or failed:
        print(f"scratch kept: {scratch}")
    else:
        shutil.rmtree(scratch, ignore_errors=True)
    return passed, failed, skipped


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repo", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--require", action="append", default=[])
    parser.add_argument("--timeout-s", type=float, default=600)
    parser.add_argument("--keep", action="store_true")
    parser.add_argument("pages", nargs="+")
    a = parser.parse_args()
    repo, build = os.path.abspath(a.repo), os.path.abspath(a.build)
    totals = [0, 0, 0]
    try:
        for page in a.pages:
            counts = check_page(os.path.join(repo, page), repo, build, a.require, a.timeout_s, a.keep)
            totals = [t + c for t, c in zip(totals, counts)]
    except (BlockError, OSError) as e:
        print(f"error: {e}")
        return 1
    print(f"blocks: {totals[0]} passed, {totals[1]} failed, {totals[2]} skipped")
    return 1 if totals[1] else 0


if __name__ == "__main__":
    sys.exit(main())
