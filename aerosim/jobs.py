"""What each job reads from a flight: required channels, the lateral ones, and the optional ones.

A job asks only for what it uses. ``replay``, ``output-error`` and ``check`` run on a longitudinal
record (one with none of β, p, r, φ): it is taken as symmetric, wings-level flight, its
lateral channels as zero, and the job says so. Channels that are optional have a stated meaning
when absent (ψ: north, which in still air changes nothing). When a required channel is missing,
the error names it and the channel-map option that supplies it (:data:`SUPPLIED_BY`).
``identify`` (the two-step method: a six-degree-of-freedom reconstruction) needs every channel.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import AerosimError
from .flightdata import FlightData

LATERAL = ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad", "ay_m_s2")
#: A record with none of these is longitudinal (an accelerometer triad gives a_y anyway).
LATERAL_STATES = ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad")
GPS = ("lat_rad", "lon_rad", "h_gps_m", "vn_m_s", "ve_m_s", "vd_m_s")


@dataclass(frozen=True)
class Job:
    """The channels one job reads.

    required : needed on every record
    lateral : needed unless the record is longitudinal (none of :data:`LATERAL` present)
    optional : channel -> what the job does without it
    """

    name: str
    required: tuple[str, ...]
    lateral: tuple[str, ...] = ()
    optional: dict[str, str] = field(default_factory=dict)

    def channels(self, longitudinal: bool = False) -> tuple[str, ...]:
        return self.required + (() if longitudinal else self.lateral)


_HEADING = "heading taken as north (in still air it changes nothing)"
_GPS = "without GPS velocities the wind cannot be seen: it is held at zero (or --wind) and reported"
JOBS: dict[str, Job] = {
    "replay": Job("replay", ("alpha_rad", "q_rad_s", "theta_rad", "h_m", "mach"),
                  ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad"),
                  {"psi_rad": _HEADING, "tas_m_s": "the boom's lever-arm correction of the vanes is left out"}),
    "output-error": Job("output-error", ("alpha_rad", "q_rad_s", "theta_rad", "h_m", "mach", "tas_m_s", "ax_m_s2",
                                         "az_m_s2"),
                        ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad", "ay_m_s2"), {"psi_rad": _HEADING}),
    "check": Job("check", ("q_rad_s", "ax_m_s2", "az_m_s2", "theta_rad", "alpha_rad", "tas_m_s", "h_m"),
                 ("beta_rad", "p_rad_s", "r_rad_s", "phi_rad", "ay_m_s2"),
                 {"psi_rad": _HEADING + "; needed to estimate a wind", **{c: _GPS for c in GPS},
                  "mach": "the corrected flight has no Mach"}),
    "identify": Job("identify", ("p_rad_s", "q_rad_s", "r_rad_s", "ax_m_s2", "ay_m_s2", "az_m_s2", "phi_rad",
                                 "theta_rad", "psi_rad", "alpha_rad", "beta_rad", "tas_m_s", "h_m", "mach")),
}

#: How a channel map supplies a channel the record lacks.
SUPPLIED_BY: dict[str, str] = {
    "mach": '[derived] mach = "tas" (from tas_m_s and ISA at h_m, or a static temperature)',
    "tas_m_s": '[derived] tas_m_s = "mach"',
    "h_m": '[derived] h_m = "static_pressure" (pressure altitude of p_static_pa) or '
           'h_m = { from = "density", density_kg_m3 = ... }',
    "p_static_pa": '[derived] p_static_pa = "altitude"',
    "psi_rad": "optional for this job; map it to estimate a wind",
}


def is_longitudinal(columns) -> bool:
    """A record with none of the lateral states (β, p, r, φ)."""
    return not any(c in columns for c in LATERAL_STATES)


def missing(job: str, columns, longitudinal: bool | None = None) -> list[str]:
    """The channels ``job`` needs that ``columns`` lack."""
    j = JOBS[job]
    lon = is_longitudinal(columns) if longitudinal is None else longitudinal
    return [c for c in j.channels(lon) if c not in columns]


def explain_missing(channels, job: str) -> str:
    """``a, b (map: how)``: the channels and, where one exists, the map option that supplies each."""
    parts = []
    for c in channels:
        hint = SUPPLIED_BY.get(c)
        parts.append(f"{c} ({hint})" if hint else c)
    return f"{job} needs " + ", ".join(parts)


def _refuse_smeared_wraps(flight: FlightData) -> None:
    """A heading or bank angle whose wrap a recorder smeared over a few samples reads as an
    impossibly fast turn (a compatibility check explains it with a 150 m/s wind): refuse it,
    naming the rows, and point at the import that repairs it. Clean wraps are harmless."""
    from .angles import repair_wraps

    for c in ("psi_rad", "phi_rad"):
        if c in flight.frame.columns:
            theta = flight["theta_rad"] if "theta_rad" in flight.frame.columns else None
            try:
                _, found = repair_wraps(flight.time_s, flight[c], c, flight.meta.get("source", "flight data"),
                                        theta=theta)
            except AerosimError:
                continue        # a jump that is no wrap: not this check's business (the units and the fit see it)
            smeared = [r for r in found if r.samples]
            if smeared:
                r = smeared[0]
                raise AerosimError(f"{flight.meta.get('source', 'flight data')}: {c} wraps through a turn smeared "
                                   f"over {r.samples} sample(s) at row {r.first_row} (t = {r.time_s:.3f} s)"
                                   f"{f' and {len(smeared) - 1} more place(s)' if len(smeared) > 1 else ''}: an "
                                   "impossibly fast turn; aerosim import repairs it (options.unwrap)")


def lateral_surfaces(vehicle) -> tuple[str, ...]:
    """The surface channels that drive only the lateral pseudo-controls (ailerons, rudder), and
    the additional inputs that act only on the lateral coefficients."""
    from .catalog import LATERAL

    lon = set(vehicle.mixing.get("de", {}))
    lateral = set(vehicle.mixing.get("da", {})) | set(vehicle.mixing.get("dr", {}))
    lateral |= {name for name, coefs in vehicle.inputs.items() if set(coefs) <= set(LATERAL)}
    return tuple(s.channel for s in vehicle.surfaces if s.name in lateral and s.name not in lon)


def prepare(flight: FlightData, job: str, vehicle=None) -> tuple[FlightData, list[str]]:
    """``flight`` with what ``job`` takes as given filled in, and one line per assumption.

    A longitudinal record gets its lateral channels as zero (with ``vehicle``, also the positions
    of the surfaces that act only laterally); an absent heading is north. Missing required
    channels raise, naming the map option that would supply them.
    """
    cols = set(flight.frame.columns)
    lon = is_longitudinal(cols)
    absent = missing(job, cols, lon)
    if absent:
        some = [c for c in LATERAL_STATES if c in cols]
        why = ""
        if some and any(c in LATERAL for c in absent):
            why = (f"; the record has {', '.join(some)} but not the other lateral channels (a longitudinal record "
                   "has none of them)")
        raise AerosimError(f"{flight.meta.get('source', 'flight data')}: {explain_missing(absent, job)}{why}")
    _refuse_smeared_wraps(flight)
    notes = []
    frame = flight.frame
    fill = [c for c in JOBS[job].lateral if lon and c not in cols]
    if lon and vehicle is not None and job != "check":
        fill += [c for c in lateral_surfaces(vehicle) if c not in cols]
    if "psi_rad" not in cols and job != "identify":
        fill.append("psi_rad")
    if fill:
        frame = frame.copy()
        for c in fill:
            frame[c] = np.zeros(len(frame))
        if lon:
            notes.append(f"longitudinal record: {', '.join(c for c in fill if c != 'psi_rad')} taken as zero "
                         "(symmetric, wings-level flight, lateral surfaces neutral)")
        if "psi_rad" in fill:
            notes.append("no psi_rad: " + _HEADING)
    meta = dict(flight.meta)
    meta["assumed"] = notes
    meta["assumed_channels"] = fill
    return (FlightData(frame, meta) if fill else flight), notes
