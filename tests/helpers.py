"""What several test files share: running the command line, its one-line errors, and a copy
of the committed generated files."""

import contextlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def cli(*args, cwd=None, env=None, **kw):
    """``roughdisks ARGS`` in a subprocess of this Python (``env`` added to this one's)."""
    return subprocess.run([sys.executable, "-m", "roughdisks.cli", *args], capture_output=True, text=True,
                          cwd=cwd, env={**os.environ, **(env or {})}, timeout=600, **kw)


def one_line_error(done, needle=""):
    """The run failed with exit status 2 and one line on stderr, no traceback, holding ``needle``."""
    assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
    assert "Traceback" not in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and len(done.stderr) < 1000, done.stderr
    assert needle in done.stderr, done.stderr


@contextlib.contextmanager
def environ(name: str, value: str):
    """The environment variable ``name`` set to ``value`` inside the block, restored after
    (for fixtures wider than a test, where pytest's monkeypatch does not reach)."""
    old = os.environ.get(name)
    os.environ[name] = value
    try:
        yield value
    finally:
        if old is None:
            del os.environ[name]
        else:
            os.environ[name] = old


def copy_of_generated(out: Path) -> Path:
    """``out``, made, holding a copy of the committed generated/ files: what a derive writes there
    (the drift test holds them equal), without paying for one."""
    out.mkdir()
    for f in (REPO / "generated").iterdir():
        if f.is_file():
            shutil.copy(f, out / f.name)
    return out
