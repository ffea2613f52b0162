"""Fenced code blocks of a Markdown page, and the convention that says which ones run.

A fence's info string is a language, optionally followed by one directive:

    ```sh                       run with bash -e -o pipefail
    ```python                   run with /usr/bin/python3
    ```sh no-run: REASON        shown, not run (the reason is required)
    ```sh shorten: OLD => NEW   run with OLD replaced by NEW; more pairs after ` ;; `
    ```text / toml / cmake ...  not code to run (synopses, outputs, file contents)

A fence without an info string, an unknown language or directive, an empty
reason, or a `shorten:` whose OLD text is not in the block is an error: the
page must say what each block is. A comment `# writes: PATH...` in a block
names files the block must leave behind (globs allowed).
"""
import re
from dataclasses import dataclass, field

RUN_LANGUAGES = {"sh": "sh", "bash": "sh", "shell": "sh", "python": "python", "py": "python"}
TEXT_LANGUAGES = {"text", "toml", "cmake", "json", "csv", "cpp", "c++", "html", "ini", "yaml", "diff"}
_FENCE = re.compile(r"^(\s*)(`{3,})(.*)$")
_WRITES = re.compile(r"#\s*writes:\s*(.+)$")


class BlockError(ValueError):
    """A block that breaks the convention, with its file and line."""


@dataclass
class Block:
    path: str          # the Markdown file
    line: int          # 1-based line of the opening fence
    language: str      # "sh", "python" or a text language
    code: str          # the block's text, dedented to its fence
    no_run: str = ""   # the reason, for a block that is shown but not run
    shorten: list = field(default_factory=list)  # (old, new) replacements

    @property
    def runs(self):
        return self.language in ("sh", "python") and not self.no_run

    @property
    def where(self):
        return f"{self.path}:{self.line}"

    def runnable_code(self):
        code = self.code
        for old, new in self.shorten:
            code = code.replace(old, new)
        return code

    def declared_outputs(self):
        return [p for line in self.code.splitlines() for m in [_WRITES.search(line)] if m
                for p in m.group(1).split()]


def _directive(block, rest):
    if not rest:
        return
    name, sep, value = rest.partition(":")
    value = value.strip()
    if not sep or name.strip() not in ("no-run", "shorten"):
        raise BlockError(f"{block.where}: unknown directive '{rest}' after ```{block.language}; "
                         "use 'no-run: REASON' or 'shorten: OLD => NEW'")
    if name.strip() == "no-run":
        if not value:
            raise BlockError(f"{block.where}: 'no-run:' needs a reason (e.g. 'no-run: needs a Slurm cluster')")
        block.no_run = value
        return
    for pair in value.split(" ;; "):
        old, arrow, new = pair.partition(" => ")
        if not arrow or not old:
            raise BlockError(f"{block.where}: 'shorten: {pair}' is not 'OLD => NEW'")
        if old not in block.code:
            raise BlockError(f"{block.where}: 'shorten:' text '{old}' is not in the block")
        block.shorten.append((old, new))


def _make_block(path, line, indent, info, lines):
    code = "\n".join(l[len(indent):] if l.startswith(indent) else l.lstrip() for l in lines) + "\n"
    language, _, rest = info.strip().partition(" ")
    if not language:
        raise BlockError(f"{path}:{line}: a fence without an info string; give it one "
                         "(sh, python, text, toml, ...), see tests/readme/doc_blocks.py")
    language = language.lower()
    if language in RUN_LANGUAGES:
        language = RUN_LANGUAGES[language]
    elif language not in TEXT_LANGUAGES:
        raise BlockError(f"{path}:{line}: unknown block language '{language}'; use sh, python, or one "
                         f"of {', '.join(sorted(TEXT_LANGUAGES))}")
    block = Block(path, line, language, code)
    if language not in ("sh", "python") and rest.strip():
        raise BlockError(f"{path}:{line}: a ```{language} block is never run; drop '{rest.strip()}'")
    _directive(block, rest.strip())
    return block


def parse(path, text):
    """Every fenced block of `text` (the contents of `path`), in order."""
    blocks, lines = [], text.splitlines()
    i = 0
    while i < len(lines):
        m = _FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, ticks, info = m.groups()
        end = i + 1
        while end < len(lines) and not re.match(rf"^\s*{ticks}`*\s*$", lines[end]):
            end += 1
        if end == len(lines):
            raise BlockError(f"{path}:{i + 1}: the fence is never closed")
        blocks.append(_make_block(path, i + 1, indent, info, lines[i + 1:end]))
        i = end + 1
    return blocks
