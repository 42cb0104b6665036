"""What several test files share: running the command line, and its one-line errors."""

import contextlib
import os
import subprocess
import sys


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
