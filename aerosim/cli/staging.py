"""Staged output: a command's ``--out`` appears whole when the command has finished, or not at all.

:class:`StagedOutput` checks ``--out`` before any work (not a file, not under a file, not holding
one of the command's inputs, writable), takes a lock beside it so that a second command writing
the same folder is refused, and hands the command a staging folder next to ``--out``. On success
the staging folder is renamed into place, replacing an earlier aerosim output there; on any error
or signal it is removed, with any parent folders it had to create, and ``--out`` is as it was.

An existing ``--out`` is replaced only if it is empty or an earlier aerosim output (it holds the
``summary.json`` every command writes); a folder holding anything else is refused unless the user
gives ``--force``, so that a mistyped ``--out`` never deletes the user's own files.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Iterable

from ..errors import AerosimError
from ..fileio import current_umask

#: The file every command writes last; its presence marks a folder as an aerosim output.
SUMMARY = "summary.json"


class OutputError(AerosimError):
    """``--out`` cannot be written: a file is in the way, no permission, a lock held, inputs inside it."""


def _lock_path(out: Path) -> Path:
    return out.parent / f".{out.name}.lock"


def _is_aerosim_output(folder: Path) -> bool:
    try:
        data = json.loads((folder / SUMMARY).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(data, dict) and "command" in data


def _within(path: Path, folder: Path) -> bool:
    try:
        path.resolve().relative_to(folder.resolve())
    except ValueError:
        return False
    return True


class StagedOutput:
    """Context manager: ``with StagedOutput(out) as stage: ...; stage.commit()``.

    ``stage.path`` is the staging folder the command writes into. Leaving the block without
    :meth:`commit` (an exception, KeyboardInterrupt) removes it and leaves ``out`` untouched.

    Parameters
    ----------
    out : the user's ``--out`` folder
    force : replace an existing folder even if aerosim did not write it
    inputs : paths the command reads; ``out`` must not contain any of them (replacing ``out``
        would delete them)
    """

    def __init__(self, out: str | os.PathLike, force: bool = False, inputs: Iterable[Path] = ()):
        self.out = Path(out)
        self.force = force
        self.inputs = [Path(p) for p in inputs]
        self.path: Path | None = None
        self._lock_fd: int | None = None
        self._created: list[Path] = []
        self._committed = False

    # ------------------------------------------------------------------ checks
    def check(self) -> None:
        """Refuse an ``--out`` that cannot be (or must not be) written, before any work."""
        out = self.out
        if out.name in ("", ".", ".."):
            raise OutputError(f"--out {out}: name a folder of its own (not '.' or '..')")
        for parent in [out, *out.parents]:
            if parent.exists() and not parent.is_dir():
                where = "is a file" if parent == out else f"lies under {parent}, which is a file"
                raise OutputError(f"--out {out}: {where}, not a folder")
            if parent.is_dir():
                break
        for p in self.inputs:
            if p.exists() and _within(p, out):
                raise OutputError(f"--out {out}: holds the input {p}, which replacing the folder would delete; "
                                  "write the output elsewhere")
        if out.is_dir() and not self.force and any(out.iterdir()) and not _is_aerosim_output(out):
            names = sorted(p.name for p in out.iterdir())
            shown = ", ".join(names[:4]) + (f" and {len(names) - 4} more" if len(names) > 4 else "")
            raise OutputError(f"--out {out}: exists and holds files aerosim did not write ({shown}); "
                              "choose another folder, or give --force to replace it")

    # ------------------------------------------------------------------ context
    def __enter__(self) -> "StagedOutput":
        self.check()
        out = self.out
        try:
            missing = [p for p in [out.parent, *out.parent.parents] if not p.exists()]
            for p in reversed(missing):
                p.mkdir()
                self._created.append(p)
            self._lock()
            self.path = Path(tempfile.mkdtemp(prefix=f".{out.name}.staging-", dir=out.parent))
            os.chmod(self.path, 0o777 & ~current_umask())
        except PermissionError as exc:
            self._cleanup()
            raise OutputError(f"--out {out}: cannot write in {exc.filename or out.parent} (permission denied)") from None
        except OSError as exc:
            self._cleanup()
            raise OutputError(f"--out {out}: cannot create it ({exc.strerror or exc})") from None
        except BaseException:
            self._cleanup()
            raise
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self._cleanup()

    # ------------------------------------------------------------------ the lock
    def _lock(self) -> None:
        path = _lock_path(self.out)
        while True:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                holder = ""
                try:
                    holder = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
                except OSError:
                    pass
                os.close(fd)
                if exc.errno in (errno.EAGAIN, errno.EACCES):
                    raise OutputError(f"--out {self.out}: another aerosim command is writing it"
                                      f"{f' (process {holder})' if holder else ''}; wait for it to finish "
                                      "or choose another folder") from None
                raise
            # the holder before us may have removed the file after we opened it: lock the file on disk
            try:
                same = os.fstat(fd).st_ino == os.stat(path).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self._lock_fd = fd

    def _unlock(self) -> None:
        if self._lock_fd is None:
            return
        try:
            os.unlink(_lock_path(self.out))
        except FileNotFoundError:
            pass
        os.close(self._lock_fd)
        self._lock_fd = None

    # ------------------------------------------------------------------ commit and clean-up
    def commit(self) -> Path:
        """Move the staging folder into place as ``out`` (replacing an earlier output)."""
        assert self.path is not None, "commit() outside the with-block"
        out = self.out
        old = None
        if out.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
            os.rmdir(old)
            os.rename(out, old)
        try:
            os.rename(self.path, out)
        except BaseException:
            if old is not None:
                os.rename(old, out)
            raise
        self._committed = True
        self.path = None
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        return out

    def _cleanup(self) -> None:
        if self.path is not None:
            shutil.rmtree(self.path, ignore_errors=True)
            self.path = None
        self._unlock()
        if not self._committed:
            for p in reversed(self._created):
                try:
                    p.rmdir()
                except OSError:
                    break
        self._created = []
