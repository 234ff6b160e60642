"""Validate a generated aircraft file against the numpy model, in a child process.

:func:`probe` loads the file in a separate Python process (a JSBSim crash there cannot take the
caller down), puts the vehicle at sample states (altitude, Mach, alpha, beta, body rates, surface
positions, with the actuators switched off) and reads back, per state, what JSBSim computed: the
inputs of the model (Mach, alpha, beta, the non-dimensional rates and alpha-dot of Eq. 10 and 25,
the pseudo-controls), the six coefficients, and the aerodynamic forces and moments at the CG.

:func:`validate_aircraft` then checks, per state:

* the pre-functions: p-hat = p L / V etc. and the mixing of the pseudo-controls, to 1e-12;
* the coefficients against :meth:`StructuredAeroModel.coefficients` at the same inputs —
  analytic: within ``1e-9`` of each coefficient's scale (its largest magnitude over the samples);
  tabulated: within the stated bound ``sum_g e_g |phi_g|`` (e_g the gain's measured table error,
  phi_g its basis function), with a 10 % margin for Mach values between the dense-grid points;
* the forces and moments against Eq. 9 and 21 by hand: F_body = qbar S L_BW (-C_D, -C_S, -C_L),
  M_CG = qbar S L (C_l, C_m, C_n) + r_MRP x F_body — which pins the SIDE sign and the moment
  transfer from the reference point to the CG. In callback mode the probe feeds the numpy
  coefficients itself, so this is the part that checks the file.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import dataclass

import numpy as np

from ..aero import AeroState, StructuredAeroModel, wind_to_body
from ..catalog import COEFFICIENTS
from ..errors import JSBSimError
from ..params import ParameterSet
from ..vehicle import Vehicle
from .loader import _tail
from .units import FT
from .xmlwriter import GeneratedAircraft

#: Inputs the probe reads back, in AeroState order, with their JSBSim properties.
PROBE_INPUTS = {
    "mach": "velocities/mach", "alpha": "aero/alpha-rad", "beta": "aero/beta-rad",
    "p_hat": "aerosim/state/p-hat", "q_hat": "aerosim/state/q-hat", "r_hat": "aerosim/state/r-hat",
    "alphadot_hat": "aerosim/state/alphadot-hat", "betadot_hat": "aerosim/state/betadot-hat",
    "de": "aerosim/controls/de-rad", "da": "aerosim/controls/da-rad", "dr": "aerosim/controls/dr-rad",
}
PROBE_RAW = ("velocities/vt-fps", "velocities/p-aero-rad_sec", "velocities/q-aero-rad_sec",
             "velocities/r-aero-rad_sec", "aero/alphadot-rad_sec", "aero/betadot-rad_sec", "aero/qbar-psf",
             "forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs",
             "moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft")
ANALYTIC_REL_TOL = 1e-9
FORCE_REL_TOL = 1e-9


def sample_states(n: int = 64, seed: int = 20261212, surfaces: tuple[str, ...] = ()) -> list[dict]:
    """Seeded random flight states covering Mach [0.05, 2.9], alpha -10..25 deg, beta +-8 deg."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        state = {
            "h_m": float(rng.uniform(2000.0, 25000.0)), "mach": float(rng.uniform(0.05, 2.9)),
            "alpha_rad": float(np.radians(rng.uniform(-10, 25))), "beta_rad": float(np.radians(rng.uniform(-8, 8))),
            "theta_rad": float(np.radians(rng.uniform(-30, 10))), "phi_rad": float(np.radians(rng.uniform(-30, 30))),
            "p_rad_s": float(rng.uniform(-1, 1)), "q_rad_s": float(rng.uniform(-0.5, 0.5)),
            "r_rad_s": float(rng.uniform(-0.5, 0.5)),
            "surfaces": {s: float(np.radians(rng.uniform(-20, 20))) for s in surfaces},
        }
        if i < 4:  # the transonic sigmoid's centre and the ends of the range
            state["mach"] = (0.999, 1.0, 1.001, 2.9)[i]
        out.append(state)
    return out


# --------------------------------------------------------------------------- child process
def _probe_child(xml_path: str, states: list[dict], coupling: str, params_path: str | None) -> list[dict]:
    from .loader import load_fdm
    from .xmlwriter import COEFF_PROPS, FCS_EXECUTE_PROP, surface_pos_prop

    fdm = load_fdm(xml_path, 0.005)
    pm = fdm.get_property_manager()

    def node(name):
        n = pm.get_node(name, False)
        if n is None:
            raise JSBSimError(f"{xml_path}: property {name!r} missing from the model")
        return n

    model = StructuredAeroModel(ParameterSet.load(params_path)) if coupling == "callback" else None
    inputs = {k: node(p) for k, p in PROBE_INPUTS.items()}
    raw = {p: node(p) for p in PROBE_RAW}
    coeff = {c: node(COEFF_PROPS[c]) for c in COEFFICIENTS}
    node(FCS_EXECUTE_PROP).set_double_value(0.0)  # positions are set directly
    rows = []
    for s in states:
        for name, pos in s["surfaces"].items():
            node(surface_pos_prop(name)).set_double_value(pos)
        fdm["ic/h-sl-ft"] = s["h_m"] / FT
        fdm["ic/mach"] = s["mach"]
        for k in ("alpha", "beta", "phi", "theta"):
            fdm[f"ic/{k}-rad"] = s[f"{k}_rad"]
        fdm["ic/psi-true-rad"] = 0.0
        for k in "pqr":
            fdm[f"ic/{k}-rad_sec"] = s[f"{k}_rad_s"]
        for _ in range(4):  # alpha-dot converges over run_ic passes (see Simulator.ic_passes)
            fdm.run_ic()
            if model is not None:
                extra = tuple(node(surface_pos_prop(k)).get_double_value() for k in model.inputs)
                c = model.coefficients_one(*(inputs[k].get_double_value() for k in PROBE_INPUTS), inputs=extra,
                                           tas_m_s=raw["velocities/vt-fps"].get_double_value() * FT)
                for name, v in zip(COEFFICIENTS, c):
                    coeff[name].set_double_value(v)
        if model is not None:
            fdm.suspend_integration()
            fdm.run()
            fdm.resume_integration()
        rows.append({"inputs": {k: n.get_double_value() for k, n in inputs.items()},
                     "surfaces": {k: node(surface_pos_prop(k)).get_double_value() for k in s["surfaces"]},
                     "raw": {p: n.get_double_value() for p, n in raw.items()},
                     "coeff": {c: n.get_double_value() for c, n in coeff.items()}})
    return rows


def _child_main() -> None:
    job = json.loads(sys.stdin.read())
    rows = _probe_child(job["xml"], job["states"], job["coupling"], job.get("params"))
    sys.stdout.write("AEROSIM-PROBE " + json.dumps(rows) + "\n")


def probe(xml_path, states: list[dict], coupling: str = "xml", params_path=None,
          timeout: float = 120.0) -> list[dict]:
    """Run the probe in a child process; a JSBSim failure or crash becomes a :class:`JSBSimError`."""
    job = json.dumps({"xml": str(xml_path), "states": states, "coupling": coupling,
                      "params": None if params_path is None else str(params_path)})
    proc = subprocess.run([sys.executable, "-m", "aerosim.jsbsim.validate"], input=job,
                          capture_output=True, text=True, timeout=timeout)
    for line in proc.stdout.splitlines():
        if line.startswith("AEROSIM-PROBE "):
            return json.loads(line[len("AEROSIM-PROBE "):])
    said = _tail(proc.stdout + "\n" + proc.stderr, 6)
    how = f"crashed (signal {-proc.returncode})" if proc.returncode < 0 else "failed"
    raise JSBSimError(f"{xml_path}: JSBSim probe {how}: {said or 'no message'}")


# --------------------------------------------------------------------------- comparison
@dataclass
class ValidationReport:
    """What the validation measured.

    Attributes
    ----------
    n_states : int
    max_rel_coeff_error : float — max over coefficients of max|C_JSBSim - C_numpy| / scale_C
    max_error_over_bound : float — tabulated mode: max |C_JSBSim - C_numpy| / stated bound (<= 1.1 passes)
    max_rel_force_error : float — forces and moments at the CG against Eq. 9 and 21 by hand
    max_rel_input_error : float — pre-functions (non-dimensional rates, pseudo-controls)
    passed : bool
    failures : list of str
    """

    n_states: int
    max_rel_coeff_error: float
    max_error_over_bound: float | None
    max_rel_force_error: float
    max_rel_input_error: float
    passed: bool
    failures: list[str]

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def _expected_loads(v: Vehicle, coeff: dict[str, np.ndarray], alpha, beta, qbar_psf) -> np.ndarray:
    """Body forces [lbf] and moments about the CG [lbf ft] from the coefficients (Eq. 9, 21)."""
    S = v.area_m2 / FT**2
    L = v.length_m / FT
    CX, CY, CZ = wind_to_body(coeff["CD"], coeff["CS"], coeff["CL"], alpha, beta)
    F = qbar_psf[:, None] * S * np.column_stack([CX, CY, CZ])
    M = qbar_psf[:, None] * S * L * np.column_stack([coeff["Cl"], coeff["Cm"], coeff["Cn"]])
    r = v.to_body(v.mrp_m) / FT
    M = M + np.cross(np.broadcast_to(r, F.shape), F)
    return np.column_stack([F, M])


def compare(rows: list[dict], vehicle: Vehicle, params: ParameterSet, mode: str,
            gen: GeneratedAircraft | None = None, states: list[dict] | None = None) -> ValidationReport:
    """Check probe rows against the numpy model and Eq. 9/21 (see the module docstring)."""
    failures: list[str] = []
    inp = {k: np.array([r["inputs"][k] for r in rows]) for k in PROBE_INPUTS}
    raw = {p: np.array([r["raw"][p] for r in rows]) for p in PROBE_RAW}
    got = {c: np.array([r["coeff"][c] for r in rows]) for c in COEFFICIENTS}
    # pre-functions
    L_ft = vehicle.length_m / FT
    v = raw["velocities/vt-fps"]
    expect_in = {"p_hat": raw["velocities/p-aero-rad_sec"] * L_ft / v,
                 "q_hat": raw["velocities/q-aero-rad_sec"] * L_ft / v,
                 "r_hat": raw["velocities/r-aero-rad_sec"] * L_ft / v,
                 "alphadot_hat": raw["aero/alphadot-rad_sec"] * L_ft / v,
                 "betadot_hat": raw["aero/betadot-rad_sec"] * L_ft / v}
    if states is not None:
        surf = {s.name: np.array([st["surfaces"].get(s.name, 0.0) for st in states]) for s in vehicle.surfaces}
        expect_in.update(vehicle.pseudo_controls(surf))
    input_err = 0.0
    for k, e in expect_in.items():
        err = float(np.max(np.abs(inp[k] - e) / np.maximum(np.abs(e), 1e-3)))
        input_err = max(input_err, err)
        if err > 1e-12:
            failures.append(f"pre-function {k}: relative error {err:.2e} > 1e-12")
    # coefficients against numpy at JSBSim's own inputs
    state = AeroState(**inp, inputs={k: np.array([r["surfaces"].get(k, 0.0) for r in rows]) for k in vehicle.inputs},
                      tas_m_s=raw["velocities/vt-fps"] * FT)
    model = StructuredAeroModel(params)
    ref = model.coefficients(state)
    rel = 0.0
    over = None
    if mode == "tabulated":
        if gen is None:
            raise JSBSimError("tabulated validation needs the GeneratedAircraft (its table errors)")
        basis = model.basis(state)
        e_g = np.array([gen.tabulation[t.name].max_abs_error if t.name in gen.tabulation else 0.0
                        for t in params.catalog])
        over = 0.0
    for c in COEFFICIENTS:
        diff = np.abs(got[c] - ref[c])
        scale = max(float(np.max(np.abs(ref[c]))), 1e-12)
        rel = max(rel, float(np.max(diff)) / scale)
        if mode == "tabulated":
            idx = [i for i, t in enumerate(params.catalog) if t.coefficient == c]
            bound = np.abs(basis[:, idx]) @ e_g[idx] + 1e-12 * scale
            ratio = float(np.max(diff / bound))
            over = max(over, ratio)
            if ratio > 1.1:
                failures.append(f"{c}: table error {ratio:.2f} x its stated bound")
        elif float(np.max(diff)) > ANALYTIC_REL_TOL * scale:
            failures.append(f"{c}: relative error {float(np.max(diff)) / scale:.2e} > {ANALYTIC_REL_TOL:g}")
    # loads against Eq. 9 and 21, from JSBSim's own coefficients
    loads = np.column_stack([raw[p] for p in PROBE_RAW[7:]])
    expect = _expected_loads(vehicle, got, inp["alpha"], inp["beta"], raw["aero/qbar-psf"])
    names = ("Fx", "Fy", "Fz", "L", "M", "N")
    force_err = 0.0
    for j, name in enumerate(names):
        scale = max(float(np.max(np.abs(expect[:, j]))), 1e-9)
        err = float(np.max(np.abs(loads[:, j] - expect[:, j]))) / scale
        force_err = max(force_err, err)
        if err > FORCE_REL_TOL:
            failures.append(f"aerodynamic {name} at the CG: relative error {err:.2e} > {FORCE_REL_TOL:g}")
    return ValidationReport(len(rows), rel, over, force_err, input_err, not failures, failures)


def validate_aircraft(xml_path, vehicle: Vehicle, params: ParameterSet, gen: GeneratedAircraft,
                      n_states: int = 64, params_path=None) -> ValidationReport:
    """Probe ``xml_path`` and compare; ``params_path`` (a saved copy of ``params``) for callback files."""
    coupling = "callback" if gen.mode == "callback" else "xml"
    if coupling == "callback" and params_path is None:
        raise JSBSimError("validating a callback-mode file needs params_path")
    states = sample_states(n_states, surfaces=tuple(s.name for s in vehicle.surfaces))
    rows = probe(xml_path, states, coupling, params_path)
    return compare(rows, vehicle, params, gen.mode, gen, states)


if __name__ == "__main__":
    _child_main()
