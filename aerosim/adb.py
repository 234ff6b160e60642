"""Aerodynamic databases: the tabular format a preflight database comes in, read and written.

A database is a folder with

* ``adb.csv`` — one long-format table, one row per flow condition: ``sweep`` (the name of the set
  the row belongs to), the state columns ``mach, alpha_rad, beta_rad, p_hat, q_hat, r_hat, de_rad,
  da_rad, dr_rad`` (non-dimensional rates as in Eq. 10), the six coefficients ``CD, CS, CL, Cl, Cm,
  Cn`` (signs and axes of Eq. 9 and 21, moments about the moment reference point) and their 1-sigma
  uncertainties ``sigma_CD`` ... ``sigma_Cn``;
* ``adb.json`` — metadata: ``format = "aerosim.adb"``, ``version = 1``, the vehicle and its
  reference geometry, each sweep's grid (the values each state column takes; the sweep's rows are
  their full product), the uncertainty model of the coefficients and of the main derivatives, and
  how the database was made.

Any database in this format loads the same way, whoever made it: :meth:`AeroDatabase.load` checks
the columns, the finiteness of every value (naming the row), and that each sweep's rows are the
grid its metadata declares.
"""

from __future__ import annotations

import itertools
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .aero import AeroState
from .catalog import COEFFICIENTS
from .errors import AerosimError, check_keys
from .fileio import atomic_write_json, atomic_write_text

FORMAT = "aerosim.adb"
VERSION = 1
STATE_COLUMNS = ("mach", "alpha_rad", "beta_rad", "p_hat", "q_hat", "r_hat", "de_rad", "da_rad", "dr_rad")
SIGMA_COLUMNS = tuple(f"sigma_{c}" for c in COEFFICIENTS)
COLUMNS = ("sweep",) + STATE_COLUMNS + COEFFICIENTS + SIGMA_COLUMNS
#: The keys adb.json may hold (anything else is refused, naming the nearest).
META_KEYS = ("format", "version", "vehicle", "description", "synthetic", "reference", "columns", "sweeps",
             "uncertainty", "made_by", "source", "notes")
_STATE_FIELD = {"mach": "mach", "alpha_rad": "alpha", "beta_rad": "beta", "p_hat": "p_hat", "q_hat": "q_hat",
                "r_hat": "r_hat", "de_rad": "de", "da_rad": "da", "dr_rad": "dr"}


@dataclass
class AeroDatabase:
    """A tabular aerodynamic database (see the module docstring for the format).

    Attributes
    ----------
    frame : DataFrame with :data:`COLUMNS`
    meta : dict — the ``adb.json`` content
    source : str — where it was read from
    """

    frame: pd.DataFrame
    meta: dict[str, Any] = field(default_factory=dict)
    source: str = ""

    # ------------------------------------------------------------------ access
    def sweep(self, name: str) -> "AeroDatabase":
        sweeps = self.sweep_names
        if name not in sweeps:
            raise AerosimError(f"{self.source or 'database'}: no sweep {name!r}; sweeps are {', '.join(sweeps)}")
        return AeroDatabase(self.frame[self.frame["sweep"] == name].reset_index(drop=True), self.meta, self.source)

    @property
    def sweep_names(self) -> list[str]:
        return list(dict.fromkeys(self.frame["sweep"]))

    def states(self) -> AeroState:
        """The rows' flow conditions as an AeroState (alpha-dot and beta-dot zero: static data)."""
        f = self.frame
        return AeroState(**{_STATE_FIELD[c]: f[c].to_numpy(float) for c in STATE_COLUMNS},
                         alphadot_hat=np.zeros(len(f)), betadot_hat=np.zeros(len(f)))

    def coefficients(self) -> np.ndarray:
        """(N, 6) coefficients in the order of :data:`aerosim.catalog.COEFFICIENTS`."""
        return self.frame[list(COEFFICIENTS)].to_numpy(float)

    def sigmas(self) -> np.ndarray:
        return self.frame[list(SIGMA_COLUMNS)].to_numpy(float)

    def __len__(self) -> int:
        return len(self.frame)

    # ------------------------------------------------------------------ files
    @classmethod
    def load(cls, path: str | os.PathLike) -> "AeroDatabase":
        """Read a database folder (or its ``adb.csv``); errors name the file, column and row."""
        path = Path(path)
        if not path.exists():
            raise AerosimError(f"{path}: database folder not found (a database is a folder with adb.csv and adb.json)")
        folder = path if path.is_dir() else path.parent
        csv, meta_path = folder / "adb.csv", folder / "adb.json"
        for p in (csv, meta_path):
            if not p.is_file():
                raise AerosimError(f"{p}: file not found (a database is a folder with adb.csv and adb.json)")
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as exc:
            raise AerosimError(f"{meta_path}: not valid JSON ({exc})") from None
        if not isinstance(meta, dict):
            raise AerosimError(f"{meta_path}: top level must be a JSON object")
        check_keys(meta, META_KEYS, f"{meta_path}: top level")
        if meta.get("format") != FORMAT or meta.get("version") != VERSION:
            raise AerosimError(f"{meta_path}: expected format {FORMAT!r} version {VERSION}, got "
                               f"{meta.get('format')!r} version {meta.get('version')!r}")
        try:
            frame = pd.read_csv(csv)
        except (pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            raise AerosimError(f"{csv}: not a readable CSV file ({exc})") from None
        db = cls(frame, meta, str(folder))
        db.validate(str(csv))
        return db

    def validate(self, where: str | None = None) -> None:
        where = where or self.source or "database"
        f = self.frame
        missing = [c for c in COLUMNS if c not in f.columns]
        if missing:
            raise AerosimError(f"{where}: missing column(s) {', '.join(missing)}")
        for c in COLUMNS[1:]:
            x = pd.to_numeric(f[c], errors="coerce").to_numpy(float)
            bad = np.flatnonzero(~np.isfinite(x))
            if bad.size:
                raise AerosimError(f"{where}: column {c!r} not a finite number at row {bad[0] + 2} "
                                   f"(sweep {f['sweep'].iloc[bad[0]]!r})")
        neg = np.flatnonzero((f[list(SIGMA_COLUMNS)].to_numpy(float) < 0).any(axis=1))
        if neg.size:
            raise AerosimError(f"{where}: negative uncertainty at row {neg[0] + 2}")
        sweeps = self.meta.get("sweeps", {})
        for name in self.sweep_names:
            if name not in sweeps:
                raise AerosimError(f"{where}: sweep {name!r} is not described in adb.json 'sweeps'")
        for name, grid in sweeps.items():
            if not isinstance(grid, dict):
                raise AerosimError(f"{where}: adb.json sweeps.{name} must be an object of column: [values]")
            check_keys(grid, STATE_COLUMNS, f"{where}: adb.json sweeps.{name}")
            for col, values in grid.items():
                v = np.asarray(values, float) if isinstance(values, list) and values else np.array([np.nan])
                if not np.all(np.isfinite(v)):
                    raise AerosimError(f"{where}: adb.json sweeps.{name}.{col} must be a non-empty list of "
                                       "finite numbers")
                if (k := np.flatnonzero(np.diff(v) <= 0)).size:
                    raise AerosimError(f"{where}: adb.json sweeps.{name}.{col} is not strictly increasing "
                                       f"({v[k[0]]:g} then {v[k[0] + 1]:g} at places {k[0] + 1}-{k[0] + 2})")
            rows = f[f["sweep"] == name]
            expected = grid_rows(grid)
            if len(rows) != len(expected):
                raise AerosimError(f"{where}: sweep {name!r} has {len(rows)} rows, its grid in adb.json "
                                   f"has {len(expected)}")
            got = np.round(rows[list(STATE_COLUMNS)].to_numpy(float), 8)
            exp = np.round(expected, 8)
            if not np.array_equal(np.unique(got, axis=0), np.unique(exp, axis=0)):
                raise AerosimError(f"{where}: sweep {name!r} rows are not the grid adb.json declares")
            if not np.array_equal(got, exp):
                k = int(np.flatnonzero(np.any(got != exp, axis=1))[0])
                row = int(rows.index[k]) + 2
                col = STATE_COLUMNS[int(np.flatnonzero(got[k] != exp[k])[0])]
                raise AerosimError(f"{where}: sweep {name!r} is out of order at row {row} ({col} = "
                                   f"{got[k][STATE_COLUMNS.index(col)]:g} where the grid's order has "
                                   f"{exp[k][STATE_COLUMNS.index(col)]:g}); rows run through the grid of "
                                   "adb.json with the last column fastest")

    def save(self, folder: str | os.PathLike, readme: str | None = None) -> Path:
        """Write ``adb.csv``, ``adb.json`` (and ``README.md``) into ``folder``, each atomically."""
        folder = Path(folder)
        self.validate(str(folder))
        atomic_write_text(folder / "adb.csv", self.frame[list(COLUMNS)].to_csv(
            index=False, float_format="%.10g", lineterminator="\n"))
        atomic_write_json(folder / "adb.json", self.meta)
        if readme is not None:
            atomic_write_text(folder / "README.md", readme)
        return folder


def grid_rows(grid: dict[str, list[float]]) -> np.ndarray:
    """The full product of a sweep's grid as (rows, STATE_COLUMNS); absent columns are 0."""
    axes = [np.asarray(grid.get(c, [0.0]), float) for c in STATE_COLUMNS]
    return np.array(list(itertools.product(*axes)), float)


__all__ = ["AeroDatabase", "grid_rows", "COLUMNS", "STATE_COLUMNS", "SIGMA_COLUMNS", "FORMAT", "VERSION"]
