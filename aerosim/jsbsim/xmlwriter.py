"""Generate a JSBSim aircraft file whose aerodynamics is the structured model.

Three aerodynamics modes, one layout:

* ``analytic``  — each gain's Eq. 16 written out in JSBSim's function language with whitelisted
  operations only (Eq. 17's tanh as the exactly equal logistic ``1/(1 + exp(2h(M-1)))``); exact.
* ``tabulated`` — each gain as a 1-D Mach table on breakpoints refined until linear interpolation
  is within ``tol`` of the gain's largest magnitude on Mach [0, 3] (the bound actually reached on a
  dense Mach grid is measured and reported).
* ``callback``  — the six coefficients are properties ``aerosim/coeff/<C>`` that Python sets each
  step (:mod:`aerosim.jsbsim.callback`).

In every mode the pre-functions of ``<aerodynamics>`` compute, in dependency order, the
non-dimensional rates (Eq. 10, 25), the pseudo-controls from the surface positions (the vehicle's
mixing table), the basis functions and gains of :data:`aerosim.catalog.CATALOG`, and the
coefficients (Eq. 31); the six ``<axis>`` functions only scale ``aerosim/coeff/<C>`` to forces and
moments. Signs: DRAG = qbar S C_D, **SIDE = -qbar S C_S** (JSBSim's SIDE is positive right, Eq. 9's
C_S positive left), LIFT = qbar S C_L, ROLL/PITCH/YAW = qbar S L (C_l, C_m, C_n) about AERORP = the
vehicle's moment reference point (JSBSim moves them to the CG).

Around the aerodynamics: metrics and mass balance converted to ft, in, lbm, slug ft^2 in Python
(exact factors of :mod:`aerosim.jsbsim.units`), an empty ground-reactions section, no propulsion,
no output element, external body-axis forces and moments at the CG (``external_reactions/aerosim_f*``
and ``aerosim_m*``, magnitudes in lbf and lbf ft), and a flight-control section with one actuator
per surface (first-order lag 1/tau, rate limit, position limits) whose output a switch can bypass
(``aerosim/surface-bypass = 1``: position = command, for replays driven by measured positions).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np

from .. import __version__
from ..catalog import CATALOG, COEFFICIENTS
from ..errors import AerosimError
from ..mach import (I_EPS, I_F0, I_FSUP, I_G1, I_G2, I_H, I_H1, I_H2, I_M, I_XI, I_Y1, I_Y2,
                    VALID_MACH_RANGE, GainSet)
from ..params import ParameterSet
from ..vehicle import Vehicle
from .units import FT, IN, LBM, SLUG_FT2

MODES = ("analytic", "tabulated", "callback")

MACH = "velocities/mach"
STATE_PROPS = {  # model state field -> JSBSim property written by the pre-functions
    "phat": "aerosim/state/p-hat", "qhat": "aerosim/state/q-hat", "rhat": "aerosim/state/r-hat",
    "adothat": "aerosim/state/alphadot-hat", "bdothat": "aerosim/state/betadot-hat",
}
CONTROL_PROPS = {"de": "aerosim/controls/de-rad", "da": "aerosim/controls/da-rad", "dr": "aerosim/controls/dr-rad"}
COEFF_PROPS = {c: f"aerosim/coeff/{c}" for c in COEFFICIENTS}
BYPASS_PROP = "aerosim/surface-bypass"
FCS_EXECUTE_PROP = "aerosim/fcs-execute"
EXTERNAL_FORCES = ("aerosim_fx", "aerosim_fy", "aerosim_fz")
EXTERNAL_MOMENTS = ("aerosim_mx", "aerosim_my", "aerosim_mz")


def surface_cmd_prop(surface: str) -> str:
    """Command (or, with the bypass on, prescribed position) of a surface [rad]."""
    return f"aerosim/surfaces/{surface}-cmd-rad"


def surface_pos_prop(surface: str) -> str:
    """Position of a surface [rad] (an aerosim name: JSBSim's own fcs/rudder-pos-rad etc. are taken)."""
    return f"aerosim/surfaces/{surface}-pos-rad"


def gain_prop(name: str) -> str:
    return "aerosim/gain/" + name.replace(".", "_")


def basis_prop(key: str) -> str:
    return f"aerosim/basis/{key}"


def model_name(vehicle: Vehicle, mode: str) -> str:
    """JSBSim model (and file) name of a mode: ``ftb1``, ``ftb1_tabulated``, ``ftb1_callback``."""
    return vehicle.name if mode == "analytic" else f"{vehicle.name}_{mode}"


# --------------------------------------------------------------------------- function language
def _num(x: float) -> str:
    """Shortest round-trip decimal of a float: reproducible byte for byte, exact on reading."""
    x = float(x)
    if not np.isfinite(x):
        raise AerosimError(f"cannot write non-finite number {x!r} into JSBSim XML")
    return repr(x) if x != 0 else "0.0"


def P(name: str) -> ET.Element:
    e = ET.Element("property")
    e.text = name
    return e


def V(x: float) -> ET.Element:
    e = ET.Element("value")
    e.text = _num(x)
    return e


def OP(op: str, *children: ET.Element) -> ET.Element:
    e = ET.Element(op)
    e.extend(children)
    return e


def _function(name: str, body: ET.Element, description: str | None = None) -> ET.Element:
    f = ET.Element("function", name=name)
    if description:
        d = ET.SubElement(f, "description")
        d.text = description
    f.append(body)
    return f


def _mach_power(y: float) -> ET.Element:
    if y == 1.0:
        return P(MACH)
    if y == 2.0:
        return OP("product", P(MACH), P(MACH))
    if y == 3.0:
        return OP("product", P(MACH), P(MACH), P(MACH))
    return OP("pow", P(MACH), V(y))


def analytic_gain(theta: np.ndarray) -> ET.Element | None:
    """Eq. 16-17 of one gain in JSBSim's function language (whitelisted operations only).

    Exact rewrites, each also used by :mod:`aerosim.mach`: H_sub = 1/(1 + exp(2h(M-1))),
    H_sup = 1/(1 + exp(2h(1-M))) with the exponent capped at 700 (no inf/inf); a zero F0 or Fsup
    drops its addend, m = 0 drops the root (it is 1), g1 = 0 or g2 = 0 drops that power.
    Returns None for an identically zero gain.
    """
    F0, Fsup = theta[I_F0], theta[I_FSUP]
    two_h = 2.0 * theta[I_H]
    parts = []
    if F0 != 0.0:
        h_sub = OP("quotient", V(1.0), OP("sum", V(1.0), OP("exp", OP("min", OP(
            "product", V(two_h), OP("difference", P(MACH), V(1.0))), V(700.0)))))
        factors = [V(F0), h_sub]
        m = theta[I_M]
        if m != 0.0:
            eps, h1, h2, xi = theta[I_EPS], theta[I_H1], theta[I_H2], theta[I_XI]
            num = [V(eps + m)]
            if h1 != 0.0:
                num.append(OP("product", V(m * h1), _mach_power(2.0)))
            if h2 != 0.0:
                num.append(OP("product", V(m * h2), _mach_power(3.0)))
            one_minus = OP("difference", V(1.0), _mach_power(xi))
            den = OP("sum", V(eps), OP("product", V(m), OP("pow", one_minus, V(2.0))))
            factors.append(OP("sqrt", OP("quotient", OP("sum", *num) if len(num) > 1 else num[0], den)))
        parts.append(OP("product", *factors))
    if Fsup != 0.0:
        h_sup = OP("quotient", V(1.0), OP("sum", V(1.0), OP("exp", OP("min", OP(
            "product", V(two_h), OP("difference", V(1.0), P(MACH))), V(700.0)))))
        factors = [V(Fsup), h_sup]
        g1, y1, g2, y2 = theta[I_G1], theta[I_Y1], theta[I_G2], theta[I_Y2]
        if g1 != 0.0:
            factors.append(OP("sum", V(1.0), OP("product", V(g1), _mach_power(y1))))
        if g2 != 0.0:
            factors.append(OP("quotient", V(1.0), OP("sum", V(1.0), OP("product", V(g2), _mach_power(y2)))))
        parts.append(OP("product", *factors))
    if not parts:
        return None
    return parts[0] if len(parts) == 1 else OP("sum", *parts)


# --------------------------------------------------------------------------- tabulation
@dataclass
class Tabulation:
    """Breakpoints of one gain's Mach table and the interpolation error reached.

    Attributes
    ----------
    mach : (K,) breakpoints [-]
    values : (K,) gain at the breakpoints
    max_abs_error : float — max |table - Eq. 16| on a dense Mach grid (step 1e-4)
    scale : float — max |Eq. 16| on Mach [0, 3]
    """

    mach: np.ndarray
    values: np.ndarray
    max_abs_error: float
    scale: float


def tabulate_gain(theta: np.ndarray, tol: float, mach_range=VALID_MACH_RANGE,
                  dense_step: float = 1e-4) -> Tabulation:
    """Breakpoints for a linear Mach table of one gain with error <= tol * max|F| (Eq. 16).

    Starts from a 0.1-spaced grid and bisects every interval whose interpolation error at 16
    interior points exceeds the bound; then measures the error reached on a dense grid.
    """
    gs = GainSet(theta[None, :])
    f = lambda m: gs.values(np.asarray(m, float))[:, 0]  # noqa: E731
    lo, hi = mach_range
    dense = np.linspace(lo, hi, int(round((hi - lo) / dense_step)) + 1)
    fd = f(dense)
    scale = float(np.max(np.abs(fd)))
    bound = 0.9 * tol * scale  # a margin: the refinement test sees 16 points per interval, not all
    edges = list(np.linspace(lo, hi, int(round((hi - lo) / 0.1)) + 1))
    out = [edges[0]]
    stack = [(edges[i], edges[i + 1]) for i in range(len(edges) - 1)][::-1]
    frac = np.linspace(0, 1, 18)[1:-1]
    while stack:
        a, b = stack.pop()
        x = a + frac * (b - a)
        fa, fb = f([a, b])
        err = np.max(np.abs(f(x) - (fa + (fb - fa) * frac)))
        if err > bound and b - a > 2e-4:
            mid = 0.5 * (a + b)
            stack.append((mid, b))
            stack.append((a, mid))
        else:
            out.append(b)
    mach = np.array(out)
    values = f(mach)
    err = float(np.max(np.abs(np.interp(dense, mach, values) - fd)))
    return Tabulation(mach, values, err, scale)


def _table(tab: Tabulation) -> ET.Element:
    t = ET.Element("table")
    iv = ET.SubElement(t, "independentVar", lookup="row")
    iv.text = MACH
    data = ET.SubElement(t, "tableData")
    data.text = "\n" + "".join(f"          {_num(m)} {_num(v)}\n" for m, v in zip(tab.mach, tab.values)) + "        "
    return t


# --------------------------------------------------------------------------- basis functions
def _basis_expressions() -> dict[str, ET.Element]:
    """Each basis function of the catalog in the function language (see aerosim.catalog)."""
    ca, sa, cb, sb = (P("aerosim/basis/cos-alpha"), P("aerosim/basis/sin-alpha"),
                      P("aerosim/basis/cos-beta"), P("aerosim/basis/sin-beta"))
    c = lambda e: ET.fromstring(ET.tostring(e))  # noqa: E731  fresh copy of a leaf
    a = lambda: P("aero/alpha-rad")  # noqa: E731
    ph, qh, rh = P(STATE_PROPS["phat"]), P(STATE_PROPS["qhat"]), P(STATE_PROPS["rhat"])
    adh, bdh = P(STATE_PROPS["adothat"]), P(STATE_PROPS["bdothat"])
    de, da, dr = (P(CONTROL_PROPS[k]) for k in ("de", "da", "dr"))
    X = lambda *e: OP("product", *(c(x) for x in e))  # noqa: E731
    return {
        "uu": X(ca, ca, cb, cb), "uw": X(ca, sa, cb, cb), "ww": X(sa, sa, cb, cb), "vv": X(sb, sb),
        "uq": X(ca, cb, qh), "wq": X(sa, cb, qh), "vr": X(sb, rh), "vp": X(sb, ph),
        "uv": X(ca, sb, cb), "vw": X(sa, sb, cb),
        "up": X(ca, cb, ph), "ur": X(ca, cb, rh), "vq": X(sb, qh), "wp": X(sa, cb, ph), "wr": X(sa, cb, rh),
        "A1": X(sa, cb, adh), "A2": X(ca, cb, adh),
        "B1": X(ca, sb, bdh), "B2": X(cb, bdh), "B3": X(sa, sb, bdh),
        "de": c(de), "de_alpha": X(de, a()), "de2": X(de, de), "de3": X(de, de, de),
        "da": c(da), "da_alpha": X(da, a()), "da2": X(da, da), "da_absda": OP("product", c(da), OP("abs", c(da))),
        "dr": c(dr), "dr_alpha": X(dr, a()), "dr2": X(dr, dr), "dr_absdr": OP("product", c(dr), OP("abs", c(dr))),
    }


# --------------------------------------------------------------------------- the document
@dataclass
class GeneratedAircraft:
    """An aircraft file's text and what went into it.

    Attributes
    ----------
    name : str — JSBSim model name (file stem)
    mode : str — one of :data:`MODES`
    xml : str — the file's content
    active_gains : list of str — gains written (the others are identically zero)
    tabulation : dict — gain name -> :class:`Tabulation` (tabulated mode)
    tol : float — tabulation tolerance relative to each gain's max |F| (tabulated mode)
    """

    name: str
    mode: str
    xml: str
    active_gains: list[str]
    tabulation: dict[str, Tabulation] = field(default_factory=dict)
    tol: float | None = None


def generate(vehicle: Vehicle, params: ParameterSet | None, mode: str = "analytic",
             tol: float = 1e-4) -> GeneratedAircraft:
    """Build the aircraft XML text for a vehicle and a parameter set (None in callback mode)."""
    if mode not in MODES:
        raise AerosimError(f"unknown aerodynamics mode {mode!r}; expected one of {', '.join(MODES)}")
    if mode != "callback":
        if params is None:
            raise AerosimError(f"mode {mode!r} needs a parameter set")
        params.validate(params.source or "parameter set")
    if mode == "tabulated" and not (0 < tol < 0.1):
        raise AerosimError(f"tabulation tolerance must be in (0, 0.1), got {tol!r}")
    name = model_name(vehicle, mode)
    root = ET.Element("fdm_config", name=name, version="2.0", release="ALPHA")
    header = ET.SubElement(root, "fileheader")
    ET.SubElement(header, "author").text = "aerosim (generated; do not edit)"
    ET.SubElement(header, "version").text = f"aerosim {__version__}"
    ET.SubElement(header, "description").text = (
        f"{vehicle.description or vehicle.name}: structured aerodynamic model, {mode} mode"
        + (f", parameter set '{params.name}'" if params is not None and mode != "callback" else ""))
    _metrics(root, vehicle)
    _mass_balance(root, vehicle)
    ET.SubElement(root, "ground_reactions")
    _external_reactions(root, vehicle)
    _flight_control(root, vehicle)
    aero = ET.SubElement(root, "aerodynamics")
    active, tabs = _aerodynamics(aero, vehicle, params, mode, tol)
    ET.indent(root, space="  ")
    text = '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
    return GeneratedAircraft(name, mode, text, active, tabs, tol if mode == "tabulated" else None)


def _loc(parent: ET.Element, tag: str, pos_m, **attrib) -> None:
    loc = ET.SubElement(parent, tag, unit="IN", **attrib)
    for axis, v in zip("xyz", pos_m):
        ET.SubElement(loc, axis).text = _num(v / IN)


def _metrics(root: ET.Element, v: Vehicle) -> None:
    m = ET.SubElement(root, "metrics")
    ET.SubElement(m, "wingarea", unit="FT2").text = _num(v.area_m2 / FT**2)
    ET.SubElement(m, "wingspan", unit="FT").text = _num(v.span_m / FT)
    ET.SubElement(m, "chord", unit="FT").text = _num(v.length_m / FT)
    for tag in ("htailarea", "vtailarea"):
        ET.SubElement(m, tag, unit="FT2").text = "0.0"
    for tag in ("htailarm", "vtailarm"):
        ET.SubElement(m, tag, unit="FT").text = "0.0"
    _loc(m, "location", v.mrp_m, name="AERORP")
    _loc(m, "location", v.cg_m, name="VRP")


def _mass_balance(root: ET.Element, v: Vehicle) -> None:
    mb = ET.SubElement(root, "mass_balance", negated_crossproduct_inertia="true")
    ET.SubElement(mb, "ixx", unit="SLUG*FT2").text = _num(v.ixx_kg_m2 / SLUG_FT2)
    ET.SubElement(mb, "iyy", unit="SLUG*FT2").text = _num(v.iyy_kg_m2 / SLUG_FT2)
    ET.SubElement(mb, "izz", unit="SLUG*FT2").text = _num(v.izz_kg_m2 / SLUG_FT2)
    # With negated_crossproduct_inertia="true" JSBSim's tensor gets +ixz off the diagonal, where
    # the inertia tensor has -Ixz (Ixz = integral of x z dm, the same in body and structural axes):
    # enter -Ixz. Pinned by a test: a roll moment alone gives r-dot = Ixz L / (Ixx Izz - Ixz^2) > 0.
    ET.SubElement(mb, "ixz", unit="SLUG*FT2").text = _num(-v.ixz_kg_m2 / SLUG_FT2)
    ET.SubElement(mb, "emptywt", unit="LBS").text = _num(v.mass_kg / LBM)
    _loc(mb, "location", v.cg_m, name="CG")


def _external_reactions(root: ET.Element, v: Vehicle) -> None:
    ext = ET.SubElement(root, "external_reactions")
    for tag, names in (("force", EXTERNAL_FORCES), ("moment", EXTERNAL_MOMENTS)):
        for i, name in enumerate(names):
            el = ET.SubElement(ext, tag, name=name, frame="BODY")
            if tag == "force":
                _loc(el, "location", v.cg_m)
            d = ET.SubElement(el, "direction")
            for j, axis in enumerate("xyz"):
                ET.SubElement(d, axis).text = "1.0" if i == j else "0.0"


def _flight_control(root: ET.Element, v: Vehicle) -> None:
    fcs = ET.SubElement(root, "flight_control", name="aerosim surfaces")
    for prop, value in ((BYPASS_PROP, 0.0), (FCS_EXECUTE_PROP, 1.0)):
        ET.SubElement(fcs, "property", value=_num(value)).text = prop
    for s in v.surfaces:
        ET.SubElement(fcs, "property", value="0.0").text = surface_cmd_prop(s.name)
    ch = ET.SubElement(fcs, "channel", name="surfaces", execute=FCS_EXECUTE_PROP)
    for s in v.surfaces:
        act = ET.SubElement(ch, "actuator", name=f"{s.name}-actuator")
        ET.SubElement(act, "input").text = surface_cmd_prop(s.name)
        if s.tau_s > 0:
            ET.SubElement(act, "lag").text = _num(1.0 / s.tau_s)
        if np.isfinite(s.rate_limit_rad_s):
            ET.SubElement(act, "rate_limit").text = _num(s.rate_limit_rad_s)
        clip = ET.SubElement(act, "clipto")
        ET.SubElement(clip, "min").text = _num(s.min_rad)
        ET.SubElement(clip, "max").text = _num(s.max_rad)
        ET.SubElement(act, "output").text = f"aerosim/actuator/{s.name}-rad"
        sw = ET.SubElement(ch, "switch", name=f"{s.name}-position")
        ET.SubElement(sw, "default", value=f"aerosim/actuator/{s.name}-rad")
        test = ET.SubElement(sw, "test", logic="AND", value=surface_cmd_prop(s.name))
        test.text = f"{BYPASS_PROP} == 1"
        ET.SubElement(sw, "output").text = surface_pos_prop(s.name)


def _aerodynamics(aero: ET.Element, v: Vehicle, params: ParameterSet | None, mode: str,
                  tol: float) -> tuple[list[str], dict[str, Tabulation]]:
    L_ft = v.length_m / FT
    S_ft2 = v.area_m2 / FT**2
    if mode == "callback":
        for c in COEFFICIENTS:
            ET.SubElement(aero, "property", value="0.0").text = COEFF_PROPS[c]
    # Eq. 10, 25: rates made non-dimensional with L / V (air-relative rates, true airspeed)
    inv_v = OP("quotient", V(L_ft), OP("max", P("velocities/vt-fps"), V(1e-6)))
    for key, src in (("phat", "velocities/p-aero-rad_sec"), ("qhat", "velocities/q-aero-rad_sec"),
                     ("rhat", "velocities/r-aero-rad_sec"), ("adothat", "aero/alphadot-rad_sec"),
                     ("bdothat", "aero/betadot-rad_sec")):
        aero.append(_function(STATE_PROPS[key], OP("product", P(src), ET.fromstring(ET.tostring(inv_v)))))
    for ctrl, prop in CONTROL_PROPS.items():
        weights = v.mixing.get(ctrl, {})
        terms = [OP("product", V(w), P(surface_pos_prop(s))) for s, w in weights.items()]
        body = V(0.0) if not terms else (terms[0] if len(terms) == 1 else OP("sum", *terms))
        aero.append(_function(prop, body, f"mixing of {ctrl} (vehicle.toml [controls.{ctrl}])"))
    active: list[str] = []
    tabs: dict[str, Tabulation] = {}
    if mode != "callback":
        for trig, src in (("cos-alpha", ("cos", "aero/alpha-rad")), ("sin-alpha", ("sin", "aero/alpha-rad")),
                          ("cos-beta", ("cos", "aero/beta-rad")), ("sin-beta", ("sin", "aero/beta-rad"))):
            aero.append(_function(f"aerosim/basis/{trig}", OP(src[0], P(src[1]))))
        gains: dict[str, ET.Element] = {}
        for gi, t in enumerate(CATALOG):
            theta = params.values[gi]
            if theta[I_F0] == 0.0 and theta[I_FSUP] == 0.0:
                continue  # identically zero gain (Eq. 16 with F0 = Fsup = 0)
            if mode == "analytic":
                gains[t.name] = analytic_gain(theta)
            else:
                tabs[t.name] = tabulate_gain(theta, tol)
                gains[t.name] = _table(tabs[t.name])
            active.append(t.name)
        basis = _basis_expressions()
        used = [k for k in basis if any(t.basis == k for t in CATALOG if t.name in gains)]
        for key in used:
            aero.append(_function(basis_prop(key), basis[key]))
        for name, body in gains.items():
            aero.append(_function(gain_prop(name), body, f"Eq. 16 gain {name}"))
        for c in COEFFICIENTS:
            terms = [OP("product", P(gain_prop(t.name)), P(basis_prop(t.basis)))
                     for t in CATALOG if t.coefficient == c and t.name in gains]
            body = V(0.0) if not terms else (terms[0] if len(terms) == 1 else OP("sum", *terms))
            aero.append(_function(COEFF_PROPS[c], body, f"{c}, Eq. 31"))
    scale = {"DRAG": ("CD", S_ft2), "SIDE": ("CS", -S_ft2), "LIFT": ("CL", S_ft2),
             "ROLL": ("Cl", S_ft2 * L_ft), "PITCH": ("Cm", S_ft2 * L_ft), "YAW": ("Cn", S_ft2 * L_ft)}
    for axis, (c, k) in scale.items():
        ax = ET.SubElement(aero, "axis", name=axis)
        note = " (JSBSim SIDE positive right = -C_S of Eq. 9)" if axis == "SIDE" else ""
        ax.append(_function(f"aero/{axis.lower()}-aerosim", OP("product", P("aero/qbar-psf"), V(k), P(COEFF_PROPS[c])),
                            f"{axis} from {c}{note}"))
    return active, tabs
