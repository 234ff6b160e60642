"""An independent test database: JSBSim's Space Shuttle aerodynamics, tabulated as an aerosim ``adb/``.

    python scripts/shuttle_adb.py --out out/shuttle-adb [--check] [--fit]

JSBSim ships ``aircraft/Shuttle/Shuttle.xml`` (a re-entry glider whose coefficients are tables in
Mach, some also in altitude). This script reads its ``<aerodynamics>`` with its own evaluator of the
function elements the file uses (product, sum, difference, quotient, value, property, 1-D and 2-D
tables, linear and clamped as JSBSim's) and writes the coefficients over the FTB1 database's sweep
structure on Mach 0.3-3 and alpha -2...16 deg, in aerosim's axes and signs:

* C_D = DRAG / (qbar S), C_L = LIFT / (qbar S), C_S = -SIDE / (qbar S) (aerosim's C_S is positive
  to the left, JSBSim's SIDE to the right);
* C_l, C_m, C_n = ROLL, PITCH, YAW / (qbar S L) with the reference length L = the mean chord
  ``cbarw`` (the structured model normalises all three moments and the hat rates by one length);
* the hat rates p L / V ...: JSBSim's ``aero/bi2vel`` p = (b / 2V) p = p_hat b / (2 L);
* the Mach x altitude tables at one altitude, ``--altitude-ft`` (default 60000 ft, where the
  Shuttle's tables carry their transonic pitching-moment break).

``--check`` compares the evaluator with JSBSim's own ``aero/coefficient/...`` property values at a
few states (the aircraft loaded in jsbsim, initial conditions set, ``run_ic``). ``--fit`` fits the
structured model to the database with the paper's catalog and with ``--select``'s structure and
prints both fit tables (aerosim.ident.preflight, MAP fit).
"""

from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

FT = 0.3048
#: The database grid: Mach 0.3-3 with the transonic range dense, alpha -2...16 deg.
MACH = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0, 2.4, 3.0]
ALPHA_DEG = list(range(-2, 17, 2))
AXES = ("DRAG", "SIDE", "LIFT", "ROLL", "PITCH", "YAW")


def shuttle_file() -> Path:
    import jsbsim

    return Path(jsbsim.get_default_root_dir()) / "aircraft" / "Shuttle" / "Shuttle.xml"


class Table:
    """A JSBSim ``<table>``: 1-D or 2-D, linear between breakpoints, clamped outside (JSBSim's rule)."""

    def __init__(self, el: ET.Element):
        self.vars = [(v.get("lookup", "row"), v.text.strip()) for v in el.findall("independentVar")]
        rows = [[float(x) for x in line.split()] for line in el.find("tableData").text.strip().splitlines() if line.strip()]
        if len(self.vars) == 1:
            data = np.array(rows)
            self.x, self.y = data[:, 0], data[:, 1]
        elif len(self.vars) == 2:
            self.cols = np.array(rows[0])
            body = np.array(rows[1:])
            self.x, self.z = body[:, 0], body[:, 1:]
        else:
            raise ValueError(f"{len(self.vars)}-D tables are not used by the Shuttle and not read here")

    def __call__(self, props: dict) -> float:
        if len(self.vars) == 1:
            return float(np.interp(props[self.vars[0][1]], self.x, self.y))
        row = next(v for lk, v in self.vars if lk == "row")
        col = next(v for lk, v in self.vars if lk == "column")
        along = np.array([np.interp(props[row], self.x, self.z[:, j]) for j in range(self.z.shape[1])])
        return float(np.interp(props[col], self.cols, along))


def evaluate(el: ET.Element, props: dict) -> float:
    """The value of one JSBSim function element at the property values ``props``."""
    tag = el.tag
    kids = [k for k in el if k.tag != "description"]
    if tag == "value":
        return float(el.text)
    if tag == "property":
        return float(props[el.text.strip()])
    if tag == "table":
        return Table(el)(props)
    if tag in ("function", "product"):
        out = 1.0
        for k in kids:
            out *= evaluate(k, props)
        return out
    if tag == "sum":
        return float(sum(evaluate(k, props) for k in kids))
    if tag == "difference":
        return evaluate(kids[0], props) - sum(evaluate(k, props) for k in kids[1:])
    if tag == "quotient":
        return evaluate(kids[0], props) / evaluate(kids[1], props)
    raise ValueError(f"function element <{tag}> is not used by the Shuttle and not evaluated here")


class Shuttle:
    """The Shuttle's aerodynamic functions per axis and its reference metrics (ft)."""

    def __init__(self, path: Path | None = None):
        root = ET.parse(path or shuttle_file()).getroot()
        m = root.find("metrics")
        self.S = float(m.find("wingarea").text)
        self.b = float(m.find("wingspan").text)
        self.c = float(m.find("chord").text)
        self.functions = {ax: [(f.get("name"), f) for f in root.find(f"aerodynamics/axis[@name='{ax}']")]
                          for ax in AXES}

    def props(self, mach, alpha, beta, p_hat, q_hat, r_hat, de, da, dr, altitude_ft) -> dict:
        """The property values the functions read, at qbar = 1 psf and V = 1 ft/s (they cancel)."""
        L = self.c
        return {"aero/qbar-psf": 1.0, "metrics/Sw-sqft": self.S, "metrics/bw-ft": self.b, "metrics/cbarw-ft": self.c,
                "aero/alpha-rad": alpha, "aero/beta-rad": beta, "velocities/mach": mach,
                "position/h-sl-ft": altitude_ft, "fcs/elevator-pos-rad": de, "fcs/left-aileron-pos-rad": da,
                "fcs/rudder-pos-rad": dr, "aero/bi2vel": self.b / 2.0, "aero/ci2vel": self.c / 2.0,
                "velocities/p-rad_sec": p_hat / L, "velocities/q-rad_sec": q_hat / L,
                "velocities/r-rad_sec": r_hat / L, "aero/alphadot-rad_sec": 0.0, "aero/cl-squared": 0.0}

    def contributions(self, props: dict) -> dict[str, float]:
        """Every function's value (lbf or lbf ft at qbar = 1 psf); the lift first, as the induced drag
        reads its square."""
        out = {name: evaluate(f, props) for name, f in self.functions["LIFT"]}
        props = dict(props, **{"aero/cl-squared": (sum(out.values()) / self.S) ** 2})
        for ax in AXES:
            if ax != "LIFT":
                out.update({name: evaluate(f, props) for name, f in self.functions[ax]})
        return out

    def coefficients(self, **state) -> np.ndarray:
        """aerosim's C_D, C_S, C_L, C_l, C_m, C_n at one state (module docstring for axes and signs)."""
        props = self.props(**state)
        c = self.contributions(props)
        total = {ax: sum(c[name] for name, _ in self.functions[ax]) for ax in AXES}
        S, L = self.S, self.c
        return np.array([total["DRAG"] / S, -total["SIDE"] / S, total["LIFT"] / S,
                         total["ROLL"] / (S * L), total["PITCH"] / (S * L), total["YAW"] / (S * L)])


def sweeps() -> dict[str, dict[str, list[float]]]:
    """The FTB1 database's sweep structure on the Shuttle's Mach and alpha grid."""
    base = {"mach": MACH, "alpha_rad": [float(np.radians(a)) for a in ALPHA_DEG]}
    rad = lambda *deg: [float(np.radians(d)) for d in deg]  # noqa: E731
    return {"static": dict(base), "beta": dict(base, beta_rad=rad(2, 4, 6)),
            "pitch_rate": dict(base, q_hat=[0.01, 0.02]), "roll_rate": dict(base, p_hat=[0.01, 0.02]),
            "yaw_rate": dict(base, r_hat=[0.01, 0.02]), "elevator": dict(base, de_rad=rad(-15, -10, -5, 5, 10)),
            "aileron": dict(base, da_rad=rad(-10, -5, 5, 10)), "rudder": dict(base, dr_rad=rad(-10, -5, 5, 10))}


def build(altitude_ft: float = 60000.0):
    """The database (aerosim.adb.AeroDatabase) of the Shuttle's aerodynamics."""
    import pandas as pd

    from aerosim.adb import STATE_COLUMNS, AeroDatabase, grid_rows
    from aerosim.catalog import COEFFICIENTS

    sh = Shuttle()
    frames = []
    for name, grid in sweeps().items():
        rows = pd.DataFrame(grid_rows(grid), columns=list(STATE_COLUMNS))
        rows.insert(0, "sweep", name)
        frames.append(rows)
    f = pd.concat(frames, ignore_index=True)
    C = np.array([sh.coefficients(mach=r.mach, alpha=r.alpha_rad, beta=r.beta_rad, p_hat=r.p_hat, q_hat=r.q_hat,
                                  r_hat=r.r_hat, de=r.de_rad, da=r.da_rad, dr=r.dr_rad, altitude_ft=altitude_ft)
                  for r in f.itertuples()])
    for i, c in enumerate(COEFFICIENTS):
        f[c] = C[:, i]
    for c in COEFFICIENTS:
        f[f"sigma_{c}"] = 0.0
    ftb1 = AeroDatabase.load(Path(__file__).resolve().parents[1] / "aircraft" / "ftb1" / "adb")
    meta = {"format": ftb1.meta["format"], "version": ftb1.meta["version"], "vehicle": "shuttle",
            "description": f"JSBSim's Space Shuttle aerodynamics (aircraft/Shuttle/Shuttle.xml) at {altitude_ft:g} ft, "
                           "tabulated by scripts/shuttle_adb.py",
            "synthetic": False,
            "reference": {"area_m2": sh.S * FT ** 2, "length_m": sh.c * FT, "mrp_m": [0.0, 0.0, 0.0]},
            "columns": ftb1.meta["columns"], "sweeps": sweeps(),
            "made_by": "scripts/shuttle_adb.py: an evaluator of the Shuttle's JSBSim function tables, checked "
                       "against JSBSim's own property values (--check)"}
    db = AeroDatabase(f, meta, "shuttle")
    db.validate("Shuttle database")
    return db


def check(states: int = 6, altitude_ft: float = 60000.0, seed: int = 0) -> float:
    """The largest relative difference between this evaluator's function values and JSBSim's own
    ``aero/coefficient/...`` properties, at ``states`` random states (printed per state)."""
    import jsbsim

    sh = Shuttle()
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("Shuttle")
    fdm.set_dt(1e-6)   # one step of the FCS; the rates the step integrates move by nothing measurable
    rng = np.random.default_rng(seed)
    worst = 0.0
    for k in range(states):
        mach, alpha, beta = rng.uniform(0.3, 3.0), rng.uniform(-0.03, 0.28), rng.uniform(-0.1, 0.1)
        fdm["ic/h-sl-ft"] = altitude_ft
        fdm["ic/mach"] = mach
        fdm["ic/alpha-rad"] = alpha
        fdm["ic/beta-rad"] = beta
        fdm["ic/p-rad_sec"], fdm["ic/q-rad_sec"], fdm["ic/r-rad_sec"] = rng.uniform(-0.05, 0.05, 3)
        fdm.run_ic()
        # the surfaces through the Shuttle's own flight control system: one step with stick inputs
        for cmd in ("fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm"):
            fdm[cmd] = rng.uniform(-0.5, 0.5)
        names = ("aero/qbar-psf", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft",
                 "aero/alpha-rad", "aero/beta-rad", "velocities/mach", "position/h-sl-ft",
                 "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad", "fcs/rudder-pos-rad",
                 "aero/bi2vel", "aero/ci2vel", "velocities/p-rad_sec", "velocities/q-rad_sec",
                 "velocities/r-rad_sec", "aero/alphadot-rad_sec", "aero/cl-squared")
        fdm.run()
        first = {n: fdm[n] for n in names}
        lift_first = sum(evaluate(f, first) for _, f in sh.functions["LIFT"]) / (first["aero/qbar-psf"] * sh.S)
        fdm.run()   # JSBSim's aero/cl-squared is the step before's lift
        props = {n: fdm[n] for n in ("aero/qbar-psf", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft",
                                     "aero/alpha-rad", "aero/beta-rad", "velocities/mach", "position/h-sl-ft",
                                     "fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad", "fcs/rudder-pos-rad",
                                     "aero/bi2vel", "aero/ci2vel", "velocities/p-rad_sec", "velocities/q-rad_sec",
                                     "velocities/r-rad_sec", "aero/alphadot-rad_sec", "aero/cl-squared")}
        ours = {name: evaluate(f, props) for ax in AXES for name, f in sh.functions[ax]}
        ours["aero/cl-squared"] = lift_first ** 2    # the induced drag's input, as this evaluator makes it
        diffs = [abs(ours[n] - fdm[n]) / max(abs(fdm[n]), 1e-6 * props["aero/qbar-psf"] * sh.S) for n in ours]
        worst = max(worst, max(diffs))
        names = list(ours)
        print(f"state {k}: Mach {mach:.2f} alpha {np.degrees(alpha):5.1f} deg beta {np.degrees(beta):5.1f} deg: "
              f"de {np.degrees(props['fcs/elevator-pos-rad']):5.1f} da {np.degrees(props['fcs/left-aileron-pos-rad']):5.1f} "
              f"dr {np.degrees(props['fcs/rudder-pos-rad']):5.1f} deg: {len(ours)} values, largest relative "
              f"difference {max(diffs):.2e} ({names[int(np.argmax(diffs))]})")
    return worst


def fit(db):
    """Fit tables with the paper's catalog and with the selected structure (MAP fit)."""
    from aerosim.ident.limits import PAPER_BOUNDS_PCT
    from aerosim.ident.preflight import fit_preflight
    from aerosim.ident.selection import select_terms
    from aerosim.params import ParameterSet

    prior = ParameterSet.load(Path(__file__).resolve().parents[1] / "aircraft" / "ftb1" / "params" / "prior.json")
    _, paper = fit_preflight(db, prior, regularise=True)
    rep = select_terms(db, prior)
    _, chosen = fit_preflight(db, rep.apply(prior), drop=rep.dropped_gains)
    print("| coefficient | bound [%] | paper's catalog max / RMS [%] | selected terms | selected max / RMS [%] |")
    print("|---|---:|---:|---|---:|")
    for c in PAPER_BOUNDS_PCT:
        print(f"| {c} | {PAPER_BOUNDS_PCT[c]:g} | {paper.max_error_pct[c]:.2f} / {paper.rms_error_pct[c]:.2f} | "
              f"{', '.join(rep.terms.get(c, ())) or '—'} | {chosen.max_error_pct[c]:.2f} / {chosen.rms_error_pct[c]:.2f} |")
    print(f"fit seconds: paper {paper.seconds:.1f}, selected {chosen.seconds:.1f}")
    return paper, rep, chosen


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, help="database folder to write (adb.csv, adb.json)")
    ap.add_argument("--altitude-ft", type=float, default=60000.0, help="altitude of the Mach x altitude tables")
    ap.add_argument("--check", action="store_true", help="compare the evaluator with JSBSim's property values")
    ap.add_argument("--fit", action="store_true", help="fit the paper's catalog and the selected structure")
    args = ap.parse_args(argv)
    if args.check:
        print(f"largest relative difference from JSBSim: {check(altitude_ft=args.altitude_ft):.2e}")
    if args.out or args.fit:
        db = build(args.altitude_ft)
        if args.out:
            db.save(args.out, readme="# JSBSim Space Shuttle aerodynamics as an aerosim database\n\n"
                    "Written by scripts/shuttle_adb.py; see its docstring.\n")
            print(f"wrote {args.out} ({len(db)} rows)")
        if args.fit:
            fit(db)
    return 0


if __name__ == "__main__":
    sys.exit(main())
