"""All-or-nothing output: single files and whole folders.

Every file the project writes (generated code, scene results, the report,
the errata) goes through here:

* :func:`write_file` -- one file, through a temporary file in the same folder
  and a rename, so the file is old or new, never half-written;
* :func:`check_folder` -- before any computing, that a folder can be created
  and swapped in (a file standing there, a read-only or foreign file system);
* :class:`OutputFolder` -- a whole folder built in a staging folder beside the
  target, then swapped in: files of the old folder that the new one does not
  write are carried across first as hard links (the very files: same inode,
  owner and links; listed in ``kept``), so a failure at any point leaves the
  old folder exactly as it was.

Only the project's own folders are ever replaced: each output folder holds a
marker file, :data:`MARKER` (a JSON envelope, ``{"written_by": "roughdisks",
...}``), and an existing folder without one (unless empty) is refused, as are
``.``, ``..``, ``/`` and a symlink in the folder's place.  A single file is
written through a symlink to a regular file; a FIFO, device node, socket or a
symlink to anything else is refused, never replaced.

Files get the permissions the umask gives (``mkstemp`` alone would give 0600).
Faults are raised as :class:`OutputError` (an OSError) whose message names
the path and the reason in one line.

:func:`json_text` writes strict JSON (NaN and infinities as null).

An interrupt publishes nothing: within :func:`interrupts_remembered` (the
command line's) a Ctrl-C or SIGTERM is remembered as well as raised, and every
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
import re
import shutil
import signal
import stat
import sys
import tempfile
import threading
import time
from pathlib import Path

_INTERRUPTED = threading.Event()


def json_text(doc, **kwargs) -> str:
    """``doc`` as strict JSON (RFC 8259): a NaN or infinite float, which json.dumps would
    write as a bare NaN or Infinity, becomes null."""
    return json.dumps(_finite_or_null(doc), allow_nan=False, **kwargs)


def json_input(x):
    """An input value (a friction coefficient, ...) for JSON: infinity as the string "inf"
    (strict JSON has no infinity; Python's float() reads "inf" back), finite numbers as
    they are.  Outputs that are NaN or infinite are null (:func:`json_text`)."""
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def _finite_or_null(x):
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite_or_null(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite_or_null(v) for v in x]
    return x


#: handled alike: Ctrl-C, and the polite kill (``kill``, a job scheduler, a closing terminal)
_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def _on_interrupt(signum, frame):
    """The SIGINT and SIGTERM handler: KeyboardInterrupt, as Python's own for SIGINT, and
    remembered for :func:`check_interrupt` in case the place it is raised in swallows it
    (so a SIGTERM too removes the staging files and publishes nothing)."""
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
    handlers = {sig: signal.signal(sig, _on_interrupt) for sig in _SIGNALS}
    hook, sys.unraisablehook = sys.unraisablehook, _unraisable
    try:
        yield
    finally:
        for sig, handler in handlers.items():
            signal.signal(sig, handler)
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


def read_small_file(path: Path, limit: int, own: bool = True) -> bytes | None:
    """The bytes of ``path`` if it is a regular file (of this user's, with ``own``) of at
    most ``limit`` bytes, else None: a symlink, FIFO, device or folder is never followed,
    waited on or read (O_NOFOLLOW | O_NONBLOCK, fstat before reading)."""
    flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except OSError:
        return None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_size > limit or (
                own and hasattr(os, "getuid") and st.st_uid != os.getuid()):
            return None
        with os.fdopen(os.dup(fd), "rb") as fh:
            data = fh.read(limit + 1)
        return data if len(data) <= limit else None
    except OSError:
        return None
    finally:
        os.close(fd)


def _file_target(path: Path) -> Path:
    """Where writing ``path`` goes: itself, or through a symlink to a regular file;
    OutputError for a folder, a FIFO, a device, a socket or a symlink to any of them."""
    if path.is_symlink():
        target = Path(os.path.realpath(path))
        if not target.is_file():
            raise OutputError(f"{path}: a symlink to {target}, which is not a regular file; not replaced")
        return target
    if path.is_dir():
        raise OutputError(f"{path}: is a folder, expected a file name")
    if path.exists() and not path.is_file():
        raise OutputError(f"{path}: not a regular file (a device, FIFO or socket); not replaced")
    return path


def write_file(path: Path, data: str | bytes | None = None, *, render=None) -> Path:
    """Write ``data`` (or call ``render(tmp_path)``) to ``path`` atomically, umask honoured
    (through a symlink to a regular file; never replacing anything but a regular file)."""
    path = _file_target(Path(path))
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


MARKER = ".roughdisks-output"
_ENVELOPE = {"written_by": "roughdisks", "format": 1,
             "about": "an output folder of roughdisks: a later run into it replaces the whole folder"}


def mark(folder: Path) -> Path:
    """Write :data:`MARKER` into ``folder``: one of the project's output folders from now on."""
    return write_file(Path(folder) / MARKER, json.dumps(_ENVELOPE) + "\n")


def is_output_folder(folder: Path) -> bool:
    """Whether ``folder`` holds :data:`MARKER`, a small regular file with the project's envelope."""
    data = read_small_file(Path(folder) / MARKER, 4096, own=False)
    try:
        return data is not None and json.loads(data).get("written_by") == "roughdisks"
    except (ValueError, AttributeError):
        return False


def check_folder(out: Path) -> None:
    """Raise OutputError now if ``out`` could not be built and swapped in later, or is not
    a folder roughdisks may replace (a new or empty one, or one of its own output folders)."""
    out = Path(out)
    if out.name in ("", ".", ".."):
        raise OutputError(f"{out}: name a new folder or one of roughdisks' own output folders, not . .. or /")
    if out.is_symlink():
        raise OutputError(f"{out}: a symlink; name the folder itself (the link is not replaced)")
    if out.exists() and not out.is_dir():
        raise OutputError(f"{out}: a file stands there, expected a folder")
    if out.is_dir() and not is_output_folder(out) and any(out.iterdir()):
        raise OutputError(f"{out}: an existing folder that is not a roughdisks output folder (those hold "
                          f"{MARKER}); name a new or empty folder")
    parent = out.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        probe = tempfile.mkdtemp(prefix=f".{out.name}.probe-", dir=parent)
        os.rmdir(probe)
    except OSError as exc:
        raise OutputError(f"{out}: cannot create the output folder in {parent} ({exc.strerror or exc})") from None
    if out.is_dir() and os.stat(out).st_dev != os.stat(parent).st_dev:
        raise OutputError(f"{out}: a mount point; write into a folder inside it")


def _carry(old, new) -> None:
    """Carry a file of the old folder into the new one: a hard link (the very file), or,
    where the file system has none, a copy."""
    try:
        os.link(old, new, follow_symlinks=False)
    except OSError:
        shutil.copy2(old, new, follow_symlinks=False)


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
        self._prune_stale_stages()
        try:
            self.stage = Path(tempfile.mkdtemp(prefix=f".{self.out.name}.new-", dir=self.out.parent))
        except OSError as exc:
            raise _fault(self.out.parent, exc) from None
        return self.stage

    def _prune_stale_stages(self, age: float = 3600.0) -> None:
        """Remove staging folders of this target that a killed run (SIGKILL, power loss) left
        beside it: only ``.<name>.new-XXXXXXXX`` folders of this user's untouched for
        ``age`` seconds (never ``.old-`` ones, which may hold the previous folder)."""
        pattern = re.compile(rf"\.{re.escape(self.out.name)}\.new-[a-z0-9_]{{8}}")
        try:
            siblings = list(self.out.parent.iterdir())
        except OSError:
            return
        for path in siblings:
            try:
                st = path.lstat()
                if pattern.fullmatch(path.name) and stat.S_ISDIR(st.st_mode) and st.st_uid == os.getuid() \
                        and time.time() - st.st_mtime > age:
                    shutil.rmtree(path, ignore_errors=True)
            except OSError:
                pass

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
        check_folder(out)  # (still: nothing else took its place while computing)
        mark(stage)
        for new in sorted(stage.iterdir()):
            if (out / new.name).is_dir() and not new.is_dir():
                raise OutputError(f"{out / new.name}: a folder stands where this file would go; "
                                  f"{out} left as it was")
        try:
            if out.is_dir():
                for old in sorted(out.iterdir()):
                    if not (stage / old.name).exists():
                        if old.is_dir() and not old.is_symlink():
                            shutil.copytree(old, stage / old.name, symlinks=True, copy_function=_carry)
                        else:
                            _carry(old, stage / old.name)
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
