"""What an output-error fit estimated besides the parameters, carried to the commands that replay.

Output error estimates, with the parameters, a constant output bias per sensor channel and
manoeuvre and the initial state of every replay window (:mod:`aerosim.ident.output_error`).
Without them the parameters do not replay the segment they were fitted on as well as the fit's
residual says: the replay would start from the noisy measured state and compare with biased
sensors. ``aerosim identify flight --method output-error`` writes them to ``corrections.json``
beside ``params.json``; ``aerosim replay``, ``aerosim montecarlo`` and ``aerosim diagnose`` apply
them when given that parameter file (or ``--corrections FILE``):

* the output biases are removed from the flight's channels (what the sensors would have read
  without them), over the manoeuvre they were estimated on (the whole flight if one);
* the initial-state corrections are added at the replay windows that start where the fit's did
  (expressed against the bias-free flight, so that the state is the fit's exactly).

File format (``format: aerosim.corrections``, ``version: 1``)::

    {"format": "aerosim.corrections", "version": 1, "params": "params.json",
     "manoeuvres": [{"label": "...", "start_s": 1.0, "end_s": 13.0,
                     "output_biases": {"alpha_rad": 0.0011, ...},
                     "initial_state": [{"window_start_s": 1.0, "alpha_rad": -0.0004, "mach": 0.0002, ...}]}]}
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import AerosimError, check_keys
from .fileio import atomic_write_json
from .flightdata import CHANNELS, FlightData

FORMAT = "aerosim.corrections"
VERSION = 1
FILENAME = "corrections.json"
#: Channels that are also initial-state channels of a replay (a bias on them shifted the fit's start).
STATE_CHANNELS = ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad")


@dataclass
class ManoeuvreCorrections:
    label: str
    start_s: float
    end_s: float
    output_biases: dict[str, float] = field(default_factory=dict)
    initial_state: list[dict[str, float]] = field(default_factory=list)


@dataclass
class Corrections:
    """The output biases and initial-state corrections of one output-error fit."""

    manoeuvres: list[ManoeuvreCorrections]
    params: str = ""
    source: str = ""

    # ------------------------------------------------------------------ files
    def to_dict(self) -> dict:
        return {"format": FORMAT, "version": VERSION, "params": self.params,
                "manoeuvres": [{"label": m.label, "start_s": m.start_s, "end_s": m.end_s,
                                "output_biases": m.output_biases, "initial_state": m.initial_state}
                               for m in self.manoeuvres]}

    def save(self, path: str | os.PathLike) -> Path:
        return atomic_write_json(path, self.to_dict())

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Corrections":
        path = Path(path)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except OSError as exc:
            raise AerosimError(f"{path}: cannot read corrections ({exc.strerror})") from None
        except ValueError as exc:
            raise AerosimError(f"{path}: not valid JSON ({exc})") from None
        if not isinstance(data, dict):
            raise AerosimError(f"{path}: top level must be a JSON object")
        check_keys(data, ("format", "version", "params", "manoeuvres"), f"{path}: top level")
        if data.get("format") != FORMAT or data.get("version") != VERSION:
            raise AerosimError(f"{path}: expected format {FORMAT!r} version {VERSION}")
        out = []
        for i, m in enumerate(data.get("manoeuvres") or []):
            where = f"{path}: manoeuvres[{i}]"
            if not isinstance(m, dict):
                raise AerosimError(f"{where} must be an object")
            check_keys(m, ("label", "start_s", "end_s", "output_biases", "initial_state"), where)
            biases = m.get("output_biases", {})
            check_keys(biases, [c for c in CHANNELS if c != "time_s"], f"{where}.output_biases")
            for key, value in [("start_s", m.get("start_s")), ("end_s", m.get("end_s"))] + list(biases.items()):
                if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
                    raise AerosimError(f"{where}.{key} must be a finite number, got {value!r}")
            for k, w in enumerate(m.get("initial_state", [])):
                check_keys(w, ("window_start_s",) + tuple(c for c in CHANNELS if c != "time_s"),
                           f"{where}.initial_state[{k}]")
                for key, value in w.items():
                    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
                        raise AerosimError(f"{where}.initial_state[{k}].{key} must be a finite number, got {value!r}")
            out.append(ManoeuvreCorrections(str(m.get("label", "")), float(m["start_s"]), float(m["end_s"]),
                                            {k: float(v) for k, v in biases.items()},
                                            [{k: float(v) for k, v in w.items()} for w in m.get("initial_state", [])]))
        return cls(out, str(data.get("params", "")), str(path))

    @classmethod
    def beside(cls, params_path: str | os.PathLike) -> "Corrections | None":
        """The corrections written with ``params_path`` by the same fit, if any."""
        path = Path(params_path).parent / FILENAME
        if not path.is_file():
            return None
        corr = cls.load(path)
        return corr if Path(corr.params).name == Path(params_path).name else None

    # ------------------------------------------------------------------ application
    def manoeuvre_at(self, t: float) -> ManoeuvreCorrections | None:
        """The manoeuvre whose span holds ``t`` (the only one, if there is one)."""
        if len(self.manoeuvres) == 1:
            return self.manoeuvres[0]
        for m in self.manoeuvres:
            if m.start_s - 1e-6 <= t <= m.end_s + 1e-6:
                return m
        return None

    def unbiased(self, flight: FlightData, start: float) -> FlightData:
        """``flight`` with the output biases of the manoeuvre at ``start`` removed from its channels."""
        m = self.manoeuvre_at(start)
        if m is None or not m.output_biases:
            return flight
        frame = flight.frame.copy()
        for c, b in m.output_biases.items():
            if c in frame.columns:
                frame[c] = frame[c] - b
        return FlightData(frame, {**flight.meta, "corrections": self.source})

    def initial_correction(self, window_start: float) -> dict[str, float]:
        """The correction to add to the initial state that a replay reads off the bias-free flight
        (:meth:`unbiased`) at ``window_start``: the fit started from the biased measurement, plus its
        estimated correction where one of its windows started there."""
        m = self.manoeuvre_at(window_start)
        if m is None:
            return {}
        d = {c: b for c, b in m.output_biases.items() if c in STATE_CHANNELS}
        for w in m.initial_state:
            if abs(w["window_start_s"] - window_start) < 1e-6:
                for c, v in w.items():
                    if c != "window_start_s":
                        d[c] = d.get(c, 0.0) + v
        return d

    def windows_matched(self, starts) -> int:
        """How many of the replay windows ``starts`` begin where a window of the fit began."""
        fit = [w["window_start_s"] for m in self.manoeuvres for w in m.initial_state]
        return sum(any(abs(a - b) < 1e-6 for b in fit) for a in starts)


def from_output_error(result, manoeuvres, params_name: str = "params.json") -> Corrections:
    """The corrections of an :class:`~aerosim.ident.output_error.OutputErrorResult`."""
    out = []
    for m in manoeuvres:
        label = m.label
        biases = {c: v for (lab, c), v in result.biases.items() if lab == label and v != 0.0}
        windows = [w for w in result.initial if m.start - 1e-9 <= w["window_start_s"] <= m.end + 1e-9]
        out.append(ManoeuvreCorrections(label, float(m.start), float(m.end), biases,
                                        windows if result.initial_channels else []))
    return Corrections(out, params_name)
