"""The inputs hash of a model: what its generated code depends on, in the banner of every
generated file (``derivation inputs sha256``) and in the keys of the cached run-time
expressions and Chebyshev tables.

It hashes the SymPy version, the configuration, the derivation's modules as code and,
for the printed model, the transcribed coefficients.  "As code": each module's text
without its docstrings, comments and blank lines (:func:`code_text`), so that editing a
comment or a docstring changes no banner, while any change to what the code does
changes them all (the modules a model reaches are most of the package: hashing them
all is the safe side).
"""

from __future__ import annotations

import ast
import functools
import hashlib
import io
import tokenize
from pathlib import Path

import sympy as sp

from .config import ModelConfig
from .printed import transcription_text

_SOURCE_DIR = Path(__file__).resolve().parent


def code_text(source: str) -> str:
    """``source`` without what does not change what it does: the docstring of every
    module, class and function (located by :mod:`ast`), comments (by :mod:`tokenize`),
    trailing blanks and blank lines.  Text, not a syntax tree's dump, so that it is the
    same under every Python version."""
    rows = source.splitlines()

    def column(line: int, byte: int) -> int:  # ast counts UTF-8 bytes, tokenize characters
        return len(rows[line - 1].encode()[:byte].decode())

    spans = []  # (first line, first column, last line, end column): lines from 1, columns in characters
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) \
                    and isinstance(first.value.value, str):
                spans.append((first.lineno, column(first.lineno, first.col_offset),
                              first.end_lineno, column(first.end_lineno, first.end_col_offset)))
    spans += [(*t.start, *t.end) for t in tokenize.generate_tokens(io.StringIO(source).readline)
              if t.type == tokenize.COMMENT]
    for l0, c0, l1, c1 in sorted(spans, reverse=True):  # (from the end: earlier columns stay put)
        rows[l0 - 1:l1] = [rows[l0 - 1][:c0] + rows[l1 - 1][c1:]]
    return "\n".join(row.rstrip() for row in rows if row.strip())


def code_hash(folder: Path | None = None) -> str:
    """sha256 over the SymPy version and every ``*.py`` file of the derivation (or of
    ``folder``) as code: its name and its :func:`code_text`.  The derivation's is read
    once per process."""
    return _package_hash() if folder is None else _folder_hash(Path(folder))


def _folder_hash(folder: Path) -> str:
    h = hashlib.sha256(f"sympy={sp.__version__}\n".encode())
    for path in sorted(folder.glob("*.py")):
        h.update(path.name.encode() + b"\0" + code_text(path.read_text(encoding="utf-8")).encode() + b"\0")
    return h.hexdigest()


@functools.lru_cache(maxsize=1)
def _package_hash() -> str:
    return _folder_hash(_SOURCE_DIR)


def inputs_hash(config: ModelConfig) -> str:
    """Hash of everything a derivation of ``config`` depends on (:func:`code_hash`, the
    configuration; for the printed model, also the transcribed coefficients)."""
    text = f"{code_hash()}\n{config.key()}"
    if config.averages == "printed":
        text += "\n" + transcription_text()
    return hashlib.sha256(text.encode()).hexdigest()
