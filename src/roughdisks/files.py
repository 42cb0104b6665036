"""All-or-nothing output: single files and whole folders.

Every file the project writes (generated code, scene results, the report,
the errata) goes through here:

* :func:`write_file` -- one file, through a temporary file in the same folder
  and a rename, so the file is old or new, never half-written;
* :func:`check_folder` -- before any computing, that a folder can be created
  and swapped in (a file standing there, a read-only or foreign file system);
* :class:`OutputFolder` -- a whole folder built in a staging folder beside the
  target, then swapped in: files of the old folder that the new one does not
  write are copied across first (and listed in ``kept``), so a failure at any
  point leaves the old folder exactly as it was.

Files get the permissions the umask gives (``mkstemp`` alone would give 0600).
Faults are raised as :class:`OutputError` (an OSError) whose message names
the path and the reason in one line.

:func:`json_text` writes strict JSON (NaN and infinities as null).

An interrupt publishes nothing: within :func:`interrupts_remembered` (the
command line's) a Ctrl-C is remembered as well as raised, and every
rename into place first checks for it (:func:`check_interrupt`).  Python
swallows an exception raised inside a ctypes callback (it prints "Exception
ignored"), and numba's compiler runs Python in LLVM's callbacks: a Ctrl-C that
lands there let ``report --quick`` finish and write its output in 17 of at most
40 interrupted runs under load.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import signal
import sys
import tempfile
import threading
from pathlib import Path

_INTERRUPTED = threading.Event()


def json_text(doc, **kwargs) -> str:
    """``doc`` as strict JSON (RFC 8259): a NaN or infinite float, which json.dumps would
    write as a bare NaN or Infinity, becomes null."""
    return json.dumps(_finite_or_null(doc), allow_nan=False, **kwargs)


def _finite_or_null(x):
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite_or_null(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite_or_null(v) for v in x]
    return x


def _on_interrupt(signum, frame):
    """The SIGINT handler: KeyboardInterrupt, as Python's own, and remembered for
    :func:`check_interrupt` in case the place it is raised in swallows it."""
    _INTERRUPTED.set()
    raise KeyboardInterrupt


def _unraisable(info) -> None:
    """sys.unraisablehook: a Ctrl-C that Python could not raise (in a ctypes callback)
    is not printed as "Exception ignored" with its traceback, since
    :func:`check_interrupt` acts on it; anything else as Python would."""
    if not isinstance(info.exc_value, KeyboardInterrupt):
        sys.__unraisablehook__(info)


@contextlib.contextmanager
def interrupts_remembered():
    """Within: a Ctrl-C is remembered as well as raised (:func:`interrupted`,
    :func:`check_interrupt`), none from before counts, and one Python swallows is not
    printed; the previous handler and hook are put back after.  (Only the main thread
    can install a signal handler: elsewhere this does nothing.)"""
    _INTERRUPTED.clear()
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    handler, hook = signal.signal(signal.SIGINT, _on_interrupt), sys.unraisablehook
    sys.unraisablehook = _unraisable
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, handler)
        sys.unraisablehook = hook


def interrupted() -> bool:
    """Whether a Ctrl-C has come within :func:`interrupts_remembered`, raised or swallowed."""
    return _INTERRUPTED.is_set()


def check_interrupt() -> None:
    """Raise KeyboardInterrupt if :func:`interrupted`."""
    if interrupted():
        raise KeyboardInterrupt


class OutputError(OSError):
    """A file or folder that cannot be written; the message names it and why."""

    def __str__(self):
        return self.args[0]


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fault(path: Path, exc: OSError, doing: str = "cannot write") -> OutputError:
    return OutputError(f"{path}: {doing} ({exc.strerror or exc})")


def write_file(path: Path, data: str | bytes | None = None, *, render=None) -> Path:
    """Write ``data`` (or call ``render(tmp_path)``) to ``path`` atomically, umask honoured."""
    path = Path(path)
    if path.is_dir():
        raise OutputError(f"{path}: is a folder, expected a file name")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix or ".tmp")
    except OSError as exc:
        raise _fault(path, exc) from None
    try:
        with os.fdopen(fd, "wb") as fh:
            if data is not None:
                fh.write(data.encode("utf-8") if isinstance(data, str) else data)
        if render is not None:
            render(Path(tmp))
        os.chmod(tmp, 0o666 & ~_umask())
        check_interrupt()
        os.replace(tmp, path)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise _fault(path, exc) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def check_folder(out: Path) -> None:
    """Raise OutputError now if ``out`` could not be built and swapped in later."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out}: a file stands there, expected a folder")
    parent = out.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        probe = tempfile.mkdtemp(prefix=f".{out.name}.probe-", dir=parent)
        os.rmdir(probe)
    except OSError as exc:
        raise OutputError(f"{out}: cannot create the output folder in {parent} ({exc.strerror or exc})") from None
    if out.is_dir() and os.stat(out).st_dev != os.stat(parent).st_dev:
        raise OutputError(f"{out}: a mount point; write into a folder inside it")


class OutputFolder:
    """Build ``out`` anew in a staging folder, then swap it in on success::

        with OutputFolder(out) as stage:
            write_file(stage / "results.csv", text)
        folder.kept  # names of old files carried over unchanged
    """

    def __init__(self, out: Path):
        self.out = Path(out)
        self.kept: list[str] = []
        self.stage: Path | None = None

    def __enter__(self) -> Path:
        check_folder(self.out)
        try:
            self.stage = Path(tempfile.mkdtemp(prefix=f".{self.out.name}.new-", dir=self.out.parent))
        except OSError as exc:
            raise _fault(self.out.parent, exc) from None
        return self.stage

    def __exit__(self, exc_type, exc, tb):
        try:
            if exc_type is None:
                self._swap()
            elif issubclass(exc_type, OSError) and not isinstance(exc, BrokenPipeError):
                message = str(exc).replace(str(self.stage), str(self.out))
                raise OutputError(f"{message}; {self.out} left as it was") from None
        finally:
            if self.stage is not None and self.stage.exists():
                shutil.rmtree(self.stage, ignore_errors=True)
        return False

    def _swap(self) -> None:
        check_interrupt()
        out, stage = self.out, self.stage
        for new in sorted(stage.iterdir()):
            if (out / new.name).is_dir() and not new.is_dir():
                raise OutputError(f"{out / new.name}: a folder stands where this file would go; "
                                  f"{out} left as it was")
        try:
            if out.is_dir():
                for old in sorted(out.iterdir()):
                    if not (stage / old.name).exists():
                        if old.is_dir() and not old.is_symlink():
                            shutil.copytree(old, stage / old.name, symlinks=True)
                        else:
                            shutil.copy2(old, stage / old.name, follow_symlinks=False)
                        self.kept.append(old.name)
                os.chmod(stage, os.stat(out).st_mode & 0o7777)
                backup = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
                os.rename(out, backup / out.name)
                try:
                    os.rename(stage, out)
                except OSError:
                    os.rename(backup / out.name, out)  # put the old folder back
                    raise
                shutil.rmtree(backup, ignore_errors=True)
            else:
                os.chmod(stage, 0o777 & ~_umask())
                os.rename(stage, out)
        except OSError as exc:
            raise _fault(out, exc) from None
