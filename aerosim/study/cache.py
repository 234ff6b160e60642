"""A stage cache keyed on its inputs: a stage whose inputs are unchanged is not recomputed.

A stage's key is the SHA-256 of its name, its inputs (JSON: settings, upstream stage keys, and the
content digests of the files it reads — :func:`digest`) and a fingerprint of aerosim's own source
(a code change invalidates every stage). Results are pickled to ``<root>/<stage>/<key>.pkl``,
written to a temporary file and renamed, so an interrupted run leaves no half-written entry. The
cache is the study's own working store, not an interchange format: the study's outputs are CSV,
JSON, PNG and HTML.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import tempfile
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable

PACKAGE = Path(__file__).resolve().parents[1]


def digest(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes, or of a folder's files (relative names and bytes, sorted)."""
    path = Path(path)
    h = hashlib.sha256()
    files = sorted(p for p in path.rglob("*") if p.is_file()) if path.is_dir() else [path]
    for p in files:
        if path.is_dir():
            h.update(str(p.relative_to(path)).encode())
        h.update(p.read_bytes())
    return h.hexdigest()


@lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """Digest of aerosim's Python source."""
    h = hashlib.sha256()
    for p in sorted(PACKAGE.rglob("*.py")):
        h.update(str(p.relative_to(PACKAGE)).encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


@dataclass
class StageRecord:
    """How one stage ran: its key, whether it came from the cache, its wall time."""

    name: str
    key: str
    cached: bool
    seconds: float                 # this run's wall time (loading, when cached)
    compute_seconds: float = 0.0   # the wall time of the run that computed it

    def as_dict(self) -> dict:
        return {"stage": self.name, "key": self.key, "cached": self.cached, "seconds": round(self.seconds, 3),
                "compute_seconds": round(self.compute_seconds, 3)}


class StageCache:
    """Run stages through the cache. ``root=None`` disables it (everything is computed)."""

    def __init__(self, root: str | os.PathLike | None, progress: Callable[[str], None] | None = None):
        self.root = Path(root) if root is not None else None
        self.say = progress or (lambda msg: None)
        self.records: list[StageRecord] = []

    @staticmethod
    def key(name: str, inputs: dict[str, Any]) -> str:
        text = json.dumps({"stage": name, "inputs": inputs, "code": code_fingerprint()}, sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:20]

    def run(self, name: str, inputs: dict[str, Any], compute: Callable[[], Any], what: str = "") -> tuple[Any, str]:
        """The stage's result (from the cache, or computed and stored) and its key."""
        key = self.key(name, inputs)
        path = self.root / name / f"{key}.pkl" if self.root is not None else None
        t0 = time.perf_counter()
        if path is not None and path.is_file():
            try:
                with open(path, "rb") as fh:
                    entry = pickle.load(fh)
                result, computed = entry["result"], float(entry["seconds"])
            except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, KeyError, TypeError):
                pass  # an unreadable entry is recomputed
            else:
                rec = StageRecord(name, key, True, time.perf_counter() - t0, computed)
                self.records.append(rec)
                self.say(f"{name:14s} cached ({rec.seconds:.1f} s; computed in {computed:.1f} s)")
                return result, key
        self.say(f"{name:14s} {what or 'running'} ...")
        result = compute()
        seconds = time.perf_counter() - t0
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{key}.", suffix=".tmp")
            try:
                with os.fdopen(fd, "wb") as fh:
                    pickle.dump({"result": result, "seconds": seconds}, fh, protocol=pickle.HIGHEST_PROTOCOL)
                os.replace(tmp, path)
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
        self.records.append(StageRecord(name, key, False, seconds, seconds))
        self.say(f"{name:14s} done in {seconds:.1f} s")
        return result, key
