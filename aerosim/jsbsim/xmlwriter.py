"""Generate a JSBSim aircraft file whose aerodynamics is the structured model.

Three aerodynamics modes, one layout:

* ``analytic``  — each gain's Eq. 16 written out in JSBSim's function language with whitelisted
  operations only (Eq. 17's tanh as the exactly equal logistic ``1/(1 + exp(2h(M-1)))``); exact.
* ``tabulated`` — each gain as a 1-D Mach table on breakpoints placed so that linear interpolation
  is within ``tol`` of the gain's largest magnitude on Mach [0, 3] (the bound actually reached on a
  dense Mach grid is measured and reported); a gain within that bound of one value on the whole
  range is written as the value; a term whose basis function is bounded is written as one 2-D
  table, gain(M) x basis, exact in the basis (:func:`_term_table`).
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
no output element, an external body-axis force at the CG and moment (``external_reactions/
aerosim_force`` and ``aerosim_moment``: magnitude 0 as loaded; the simulator sets magnitude 1 and
the components), and a flight-control section with one actuator
per surface (first-order lag 1/tau, rate limit, position limits), switched off by
``aerosim/fcs-execute = 0`` when a replay prescribes the positions themselves.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np

from .. import __version__
from ..catalog import COEFFICIENTS, INPUT_BASIS_PREFIX, SPEED_BASIS, catalog_with, monomial_powers
from ..errors import AerosimError
from ..mach import (I_EPS, I_F0, I_FSUP, I_G1, I_G2, I_H, I_H1, I_H2, I_M, I_XI, I_Y1, I_Y2,
                    VALID_MACH_RANGE, GainSet)
from ..params import ParameterSet
from ..vehicle import Vehicle
from .units import FT, IN, LBM, SLUG, SLUG_FT2

MODES = ("analytic", "tabulated", "callback")

MACH = "velocities/mach"
STATE_PROPS = {  # model state field -> JSBSim property written by the pre-functions
    "phat": "aerosim/state/p-hat", "qhat": "aerosim/state/q-hat", "rhat": "aerosim/state/r-hat",
    "adothat": "aerosim/state/alphadot-hat", "bdothat": "aerosim/state/betadot-hat",
}
CONTROL_PROPS = {"de": "aerosim/controls/de-rad", "da": "aerosim/controls/da-rad", "dr": "aerosim/controls/dr-rad"}
COEFF_PROPS = {c: f"aerosim/coeff/{c}" for c in COEFFICIENTS}
L_OVER_V_PROP = "aerosim/state/l-over-v"
PLAIN_PREFIX = "aerosim/plain/"
FCS_EXECUTE_PROP = "aerosim/fcs-execute"
#: One external force at the CG and one moment, body axes. JSBSim does not normalise a direction
#: set through its properties, so with magnitude 1 the direction components are the force [lbf]
#: (external_reactions/aerosim_force/x, y, z) and the moment [lbf ft] (.../aerosim_moment/l, m, n).
EXTERNAL_FORCE = "aerosim_force"
EXTERNAL_MOMENT = "aerosim_moment"


def surface_cmd_prop(surface: str) -> str:
    """Command of a surface [rad], the input of its actuator."""
    return f"aerosim/surfaces/{surface}-cmd-rad"


def surface_pos_prop(surface: str) -> str:
    """Position of a surface [rad] (an aerosim name: JSBSim's own fcs/rudder-pos-rad etc. are taken)."""
    return f"aerosim/surfaces/{surface}-pos-rad"


def dispersion_prop(gain: str, which: str) -> str:
    """Increment of a gain's F0 or Fsup set at run time (``generate(..., dispersion=...)``)."""
    return f"aerosim/dispersion/{gain.replace('.', '_')}/{which}"


#: The states a run-time coefficient increment may be linear in (``generate(..., increments=True)``):
#: name -> the JSBSim property ("one": the constant).
INCREMENT_STATES = {"one": None, "alpha": "aero/alpha-rad", "beta": "aero/beta-rad",
                    "phat": STATE_PROPS["phat"], "qhat": STATE_PROPS["qhat"], "rhat": STATE_PROPS["rhat"],
                    "adothat": STATE_PROPS["adothat"], "bdothat": STATE_PROPS["bdothat"],
                    "de": CONTROL_PROPS["de"], "da": CONTROL_PROPS["da"], "dr": CONTROL_PROPS["dr"]}


#: States an increment may be linear in that are functions the file computes (``DERIVED_STATES``):
#: ``mach_peak`` = alpha exp(-((M - M_c) / w)^2 / 2), a Gaussian of Mach whose centre M_c and width w
#: are run-time properties (:data:`INCREMENT_PARAMETERS`); ``cx, cy, cz``: the body-axis force
#: coefficients of C_D, C_S, C_L, CX = -(cos a cos b C_D - cos a sin b C_S - sin a C_L),
#: CY = -(sin b C_D + cos b C_S), CZ = -(sin a cos b C_D - sin a sin b C_S + cos a C_L) (forces
#: aft-positive drag to body x forward, z down). They read the force coefficients, so only the
#: moments (C_l, C_m, C_n) may be incremented in them. ``alpha_lag``: a_lag - alpha, a_lag a
#: first-order lag of alpha, a_lag <- a_lag + (alpha - a_lag) dt / (tau + dt) each step with
#: tau = n L / V (n vehicle lengths travelled, a run-time property); a_lag is kept in
#: :data:`ALPHA_LAG_PREVIOUS` between steps, which a run sets to the initial alpha (a window's
#: history before its start is unknown: the lag starts settled). ``alpha_above`` = max(0, alpha -
#: alpha_edge) and ``alpha_above2`` its square: how far alpha is above a run-time edge
#: (:data:`ALPHA_EDGE`, the top of the range a parameter set was identified on).
DERIVED_STATES = {"mach_peak": "aerosim/state/mach-peak-alpha", "cx": "aerosim/state/cx", "cy": "aerosim/state/cy",
                  "cz": "aerosim/state/cz", "alpha_lag": "aerosim/state/alpha-lag-minus-alpha",
                  "alpha_above": "aerosim/state/alpha-above-edge", "alpha_above2": "aerosim/state/alpha-above-edge-squared"}
INCREMENT_STATES.update(DERIVED_STATES)
MACH_PEAK_CENTRE = "aerosim/increment/mach-peak/centre"
MACH_PEAK_WIDTH = "aerosim/increment/mach-peak/width"
ALPHA_LAG_LENGTHS = "aerosim/increment/alpha-lag/lengths"
ALPHA_EDGE = "aerosim/increment/alpha-edge/rad"
#: The run-time parameters of the derived states: property -> (its state, the value it is loaded with).
INCREMENT_PARAMETERS = {MACH_PEAK_CENTRE: ("mach_peak", 1.0), MACH_PEAK_WIDTH: ("mach_peak", 0.1),
                        ALPHA_LAG_LENGTHS: ("alpha_lag", 1.0), ALPHA_EDGE: ("alpha_above", 1.0)}
ALPHA_LAG_PREVIOUS = "aerosim/state/alpha-lag-previous"
_FORCE_STATES = ("cx", "cy", "cz")
_FORCES = ("CD", "CS", "CL")


def increment_prop(coefficient: str, state: str) -> str:
    """The run-time gain of ``state`` in an increment of ``coefficient`` (0 as loaded)."""
    return f"aerosim/increment/{coefficient}/{state}"


#: The states a follower drives towards their measured values, per axis: (JSBSim property of the
#: state, the property the run sets to its measured value). ``generate(..., follow=("lateral",))``.
FOLLOWED_STATES = {
    "lateral": {"phi": ("attitude/phi-rad", "aerosim/follow/phi-rad"),
                "p": ("velocities/p-rad_sec", "aerosim/follow/p-rad_sec"),
                "r": ("velocities/r-rad_sec", "aerosim/follow/r-rad_sec"),
                "beta": ("aero/beta-rad", "aerosim/follow/beta-rad")},
    "longitudinal": {"theta": ("attitude/theta-rad", "aerosim/follow/theta-rad"),
                     "q": ("velocities/q-rad_sec", "aerosim/follow/q-rad_sec"),
                     "alpha": ("aero/alpha-rad", "aerosim/follow/alpha-rad"),
                     "vt": ("velocities/vt-fps", "aerosim/follow/vt-fps")},
}
#: The follower's bandwidth [rad/s]: attitude loops critically damped at this natural frequency,
#: the rate and flow-angle loops first order at it. Bounded by Adams-Bashforth 4's stability (real
#: poles within -0.3/dt, -36/s at 120 Hz): the roll-rate pole sits near -(2 w + roll damping), and
#: 16 rad/s made the c172's output error diverge at 120 Hz; 6 leaves a roll damping of 20/s room.
FOLLOW_BANDWIDTH = 6.0


def follow_switch_prop(axis: str) -> str:
    """1 to drive ``axis`` (lateral, longitudinal) by its measured states, 0 (as loaded) to fly it free."""
    return f"aerosim/follow/{axis}"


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


class MachPieces:
    """The Mach-only pieces of Eq. 16-17, each written once and shared by every gain that uses it.

    Gains of one parameter set share their transonic sharpness h and often their exponents, so the
    analytic file computes, once per distinct value:

    * ``aerosim/mach/e<i>``    = exp(min(2h(M - 1), 700)) (Eq. 17's tanh as an exact logistic:
      H_sub = 1/(1 + e), the exponent capped so that it never overflows);
    * ``aerosim/mach/hsub<i>`` = 1/(1 + e), ``aerosim/mach/hsup<i>`` = 1 - hsub (Eq. 17);
    * ``aerosim/mach/pow<k>``  = M^y = exp(y ln M) over one shared ``lnmach`` (M, M^2, M^3 by
      products), ``aerosim/mach/omx<k>`` = 1 - M^xi;

    and a gain is then hsub F0 S + hsup Fsup R (:meth:`gain`), each factor written with the fewest
    operations: F0 S = F0 sqrt(eps/m + 1) / sqrt(eps/m + omx^2) when h1 = h2 = 0, Fsup R = (Fsup/g2)
    / (1/g2 + M^y2) when g1 = 0, F0 + (Fsup - F0) hsup when S = R = 1; a coefficient multiplies
    hsub and hsup once per h, not once per gain (:func:`_analytic_coefficient`). These equal the
    formulas of :mod:`aerosim.mach` up to rounding (the file is validated to 1e-9 relative). A piece
    that one place alone reads is then written into that place (:meth:`inline_single_use`).

    What a step of the analytic file costs is JSBSim's per-operation call (4-6 ns for any operation
    or property read, measured, more than the arithmetic save exp's): the file is shaped to have
    few operations (:func:`_flatten`, :func:`_plain_copies`), and its speed is bounded by the ~20
    operations each Mach-shaped gain needs.
    """

    def __init__(self):
        self.functions: list[ET.Element] = []
        self._index: dict[tuple, str] = {}
        self._bodies: dict[str, ET.Element] = {}

    def _get(self, kind: str, key: tuple, build) -> str:
        full = (kind,) + key
        if full not in self._index:
            name = f"aerosim/mach/{kind}{sum(1 for k in self._index if k[0] == kind)}"
            self._index[full] = name
            self._bodies[name] = build()
            self.functions.append(_function(name, self._bodies[name],
                                            f"{kind} of {dict(zip(_PIECE_KEYS[kind], key))}"))
        return self._index[full]

    def inline_single_use(self, *roots: ET.Element) -> None:
        """Write each piece that one place alone reads into that place, and drop its function: a
        JSBSim function (its property write and read) costs more than the operations it holds."""
        while True:
            trees = list(roots) + [f for f in self.functions]
            refs: dict[str, int] = {}
            for tree in trees:
                for e in tree.iter("property"):
                    if e.text in self._bodies:
                        refs[e.text] = refs.get(e.text, 0) + 1
            single = {n for n in self._bodies if refs.get(n, 0) == 1 and n in self._names()}
            if not single:
                break
            name = next(n for n in self._names() if n in single)  # one at a time: bodies nest
            for tree in trees:
                for parent in tree.iter():
                    for i, child in enumerate(list(parent)):
                        if child.tag == "property" and child.text == name:
                            parent[i] = ET.fromstring(ET.tostring(self._bodies[name]))
            self.functions = [f for f in self.functions if f.get("name") != name]
        unused = {n for n in self._names() if refs.get(n, 0) == 0}
        self.functions = [f for f in self.functions if f.get("name") not in unused]

    def _names(self) -> list[str]:
        return [f.get("name") for f in self.functions]

    def power(self, y: float) -> ET.Element:
        """M**y: M, M*M, M*M*M for y = 1, 2, 3, else exp(y ln M) over one shared ln M (cheaper
        than pow in JSBSim; ln of max(M, 1e-12) keeps M = 0 finite, where M**y is 0 for y > 0)."""
        if y == 0.0:
            return V(1.0)
        if y == 1.0:
            return P(MACH)
        if y in (2.0, 3.0):
            m2 = self._get("m2_", (), lambda: OP("product", P(MACH), P(MACH)))
            if y == 2.0:
                return P(m2)
            return P(self._get("m3_", (), lambda: OP("product", P(m2), P(MACH))))
        ln = self._get("lnmach", (), lambda: OP("ln", OP("max", P(MACH), V(1e-12))))
        return P(self._get("pow", (y,), lambda: OP("exp", OP("product", V(y), P(ln)))))

    def logistic(self, h: float) -> tuple[str, str]:
        e = self._get("e", (h,), lambda: OP("exp", OP("min", OP(
            "product", V(2.0 * h), OP("difference", P(MACH), V(1.0))), V(700.0))))
        hsub = self._get("hsub", (h,), lambda: OP("quotient", V(1.0), OP("sum", V(1.0), P(e))))
        hsup = self._get("hsup", (h,), lambda: OP("difference", V(1.0), P(hsub)))
        return hsub, hsup

    def subsonic(self, F0, m, eps, h1, h2, xi) -> ET.Element:
        """F0 times the subsonic factor, F0 sqrt(N/D) with N and D divided through by m:
        F0 sqrt((eps/m + 1 + h1 M^2 + h2 M^3) / (eps/m + (1 - M^xi)^2)), or, when h1 = h2 = 0 and
        both sides stay positive, F0 sqrt(eps/m + 1) / sqrt(eps/m + (1 - M^xi)^2). F0 alone if m = 0."""
        if m == 0.0:
            return V(F0)
        c = eps / m
        u = self._get("omx", (xi,), lambda: OP("difference", V(1.0), self.power(xi)))
        den = OP("sum", V(c), OP("product", P(u), P(u)))
        if h1 == 0.0 and h2 == 0.0 and c >= 0.0:
            return OP("quotient", V(F0 * np.sqrt(c + 1.0)), OP("sqrt", den))
        poly = [V(c + 1.0)]
        if h1 != 0.0:
            poly.append(OP("product", V(h1), self.power(2.0)))
        if h2 != 0.0:
            poly.append(OP("product", V(h2), self.power(3.0)))
        num = OP("sum", *poly) if len(poly) > 1 else poly[0]
        return OP("product", V(F0), OP("sqrt", OP("quotient", num, den)))

    def supersonic(self, Fsup, g1, y1, g2, y2) -> ET.Element:
        """Fsup times the supersonic factor, Fsup (1 + g1 M^y1) / (1 + g2 M^y2), with a zero g1 or
        g2 dropping its side (Fsup / g2 over 1 / g2 + M^y2 when g1 = 0)."""
        num = V(Fsup) if g1 == 0.0 else OP("sum", V(Fsup), OP("product", V(Fsup * g1), self.power(y1)))
        if g2 == 0.0:
            return num
        if g1 == 0.0:
            return OP("quotient", V(Fsup / g2), OP("sum", V(1.0 / g2), self.power(y2)))
        return OP("quotient", num, OP("sum", V(1.0), OP("product", V(g2), self.power(y2))))

    def gain(self, theta: np.ndarray) -> "GainForm":
        """One gain's Eq. 16 over the shared pieces, H_sub F0 S + H_sup Fsup R.

        A gain whose factors S and R are both 1 is F0 + (Fsup - F0) H_sup (Eq. 17: H_sub + H_sup =
        1), a number when Fsup = F0: :attr:`GainForm.whole`. Otherwise the two addends without
        their sigmoid, F0 S and Fsup R (:attr:`GainForm.sub`, :attr:`GainForm.sup`; None when F0
        or Fsup is 0): a coefficient multiplies the sum of its terms' addends by the sigmoid once
        per transonic sharpness h (:func:`_analytic_coefficient`), not once per gain."""
        F0, Fsup = float(theta[I_F0]), float(theta[I_FSUP])
        h = float(theta[I_H])
        m, g1, g2 = (float(theta[i]) for i in (I_M, I_G1, I_G2))
        if m == 0.0 and g1 == 0.0 and g2 == 0.0:
            d = Fsup - F0
            if abs(d) <= 1e-14 * max(abs(F0), abs(Fsup)):
                return GainForm(h, whole=V(0.5 * (F0 + Fsup)))
            return GainForm(h, whole=OP("sum", V(F0), OP("product", V(d), P(self.logistic(h)[1]))))
        sub = sup = None
        if F0 != 0.0:
            sub = self.subsonic(F0, *(float(theta[i]) for i in (I_M, I_EPS, I_H1, I_H2, I_XI)))
        if Fsup != 0.0:
            sup = self.supersonic(Fsup, *(float(theta[i]) for i in (I_G1, I_Y1, I_G2, I_Y2)))
        return GainForm(h, sub=sub, sup=sup)


@dataclass
class GainForm:
    """One gain of an analytic file: either ``whole`` (the gain itself) or the addends ``sub`` =
    F0 S(M) and ``sup`` = Fsup R(M) of Eq. 16 that the sigmoids H_sub, H_sup of sharpness ``h``
    multiply (Eq. 17)."""

    h: float
    whole: ET.Element | None = None
    sub: ET.Element | None = None
    sup: ET.Element | None = None


def _analytic_coefficient(terms: list[tuple[GainForm, list[ET.Element]]], pieces: MachPieces) -> ET.Element:
    """Eq. 31 over the gains' forms and their basis factors: the whole gains' terms, then per
    sharpness h, H_sub(h) sum(F0 S x basis) + H_sup(h) sum(Fsup R x basis)."""
    out: list[ET.Element] = []
    by_h: dict[float, tuple[list, list]] = {}
    for form, factors in terms:
        if form.whole is not None:
            out.append(OP("product", form.whole, *factors))
            continue
        sub, sup = by_h.setdefault(form.h, ([], []))
        if form.sub is not None:
            sub.append(OP("product", form.sub, *[ET.fromstring(ET.tostring(f)) for f in factors]))
        if form.sup is not None:
            sup.append(OP("product", form.sup, *factors))
    for h, (sub, sup) in by_h.items():
        hsub, hsup = pieces.logistic(h)
        for sigmoid, addends in ((hsub, sub), (hsup, sup)):
            if addends:
                out.append(OP("product", P(sigmoid), addends[0] if len(addends) == 1 else OP("sum", *addends)))
    return V(0.0) if not out else (out[0] if len(out) == 1 else OP("sum", *out))


_PIECE_KEYS = {"omx": ("xi",), "m2_": (), "m3_": (), "lnmach": (), "pow": ("y",), "e": ("h",), "hsub": ("h",),
               "hsup": ("h",)}


def _flatten(e: ET.Element) -> ET.Element:
    """The same expression with each product inside a product, and sum inside a sum, merged into
    its parent, and the numbers of one product or sum folded into one: every JSBSim operation is a
    call per step, whatever it holds. A number times one expression is written as the expression
    over the number's inverse (JSBSim's product loops over copies of its operands' pointers, its
    quotient indexes them: 2 ns less per call, measured), and a sum whose addends but one flip sign
    with a number as a difference. Equal up to rounding (the file is validated to 1e-9)."""
    for i, child in enumerate(list(e)):
        e[i] = _flatten(child)
    if e.tag not in ("product", "sum"):
        return e
    children: list[ET.Element] = []
    for child in e:
        children.extend(list(child) if child.tag == e.tag else [child])
    numbers = [float(c.text) for c in children if c.tag == "value"]
    others = [c for c in children if c.tag != "value"]
    if len(numbers) > 1:
        folded = float(np.prod(numbers)) if e.tag == "product" else float(np.sum(numbers))
        children = [V(folded)] + others
    if e.tag == "product" and len(children) == 2 and children[0].tag == "value":
        k = float(children[0].text)
        if k != 0.0 and np.isfinite(1.0 / k):  # JSBSim's quotient is a cheaper call than its product
            return OP("quotient", children[1], V(1.0 / k))
    if e.tag == "sum" and len(children) > 1:
        fixed = [c for c in children if not _negatable(c)]
        if len(fixed) <= 1:  # a - (-b) - (-c): JSBSim's difference indexes, its sum copies
            first = fixed[0] if fixed else children[0]
            return OP("difference", first, *[_negated(c) for c in children if c is not first])
    out = OP(e.tag, *children)
    return out if len(children) > 1 else children[0]


def _negatable(e: ET.Element) -> bool:
    """A number, or an expression over a number, whose sign flips exactly by the number's."""
    return e.tag == "value" or (e.tag == "quotient" and e[1].tag == "value")


def _negated(e: ET.Element) -> ET.Element:
    if e.tag == "value":
        return V(-float(e.text))
    return OP("quotient", e[0], V(-float(e[1].text)))


def plain_prop(name: str) -> str:
    """The plain property an analytic-file function copies its value to (:func:`_plain_copies`)."""
    return PLAIN_PREFIX + name.removeprefix("aerosim/")


def _alpha_lag_state() -> list[ET.Element]:
    """The lagged alpha (written on to :data:`ALPHA_LAG_PREVIOUS` for the next step) and
    ``alpha_lag`` = lagged alpha - alpha of :data:`DERIVED_STATES`."""
    prev, alpha = P(ALPHA_LAG_PREVIOUS), "aero/alpha-rad"
    tau = OP("max", OP("product", P(ALPHA_LAG_LENGTHS), P(L_OVER_V_PROP)), V(1e-4))
    gain = OP("quotient", P("simulation/dt"), OP("sum", tau, P("simulation/dt")))
    lag = _function("aerosim/state/alpha-lag", OP("sum", prev, OP("product", OP("difference", P(alpha), P(
        ALPHA_LAG_PREVIOUS)), gain)), "first-order lag of alpha, time constant n L / V")
    lag.set("copyto", ALPHA_LAG_PREVIOUS)
    return [lag, _function(DERIVED_STATES["alpha_lag"], OP("difference", P("aerosim/state/alpha-lag"), P(alpha)),
                           "lagged alpha - alpha")]


def _mach_peak_state() -> ET.Element:
    """``mach_peak`` of :data:`DERIVED_STATES`: alpha times a Gaussian of Mach."""
    z = OP("quotient", OP("difference", P("velocities/mach"), P(MACH_PEAK_CENTRE)), P(MACH_PEAK_WIDTH))
    return _function(DERIVED_STATES["mach_peak"], OP("product", P("aero/alpha-rad"), OP(
        "exp", OP("product", V(-0.5), z, z))), "alpha times a Gaussian of Mach (run-time centre, width)")


def _alpha_above_states() -> list[ET.Element]:
    """``alpha_above`` and ``alpha_above2`` of :data:`DERIVED_STATES`."""
    above = _function(DERIVED_STATES["alpha_above"], OP("max", V(0.0), OP("difference", P("aero/alpha-rad"),
                                                                           P(ALPHA_EDGE))),
                      "alpha above the run-time edge, 0 below it")
    square = _function(DERIVED_STATES["alpha_above2"], OP("product", P(DERIVED_STATES["alpha_above"]),
                                                          P(DERIVED_STATES["alpha_above"])), "its square")
    return [above, square]


def _body_force_states() -> list[ET.Element]:
    """CX, CY, CZ of :data:`DERIVED_STATES` from the force coefficients' functions."""
    ca, sa = OP("cos", P("aero/alpha-rad")), OP("sin", P("aero/alpha-rad"))
    cb, sb = OP("cos", P("aero/beta-rad")), OP("sin", P("aero/beta-rad"))
    CD, CS, CL = (P(COEFF_PROPS[c]) for c in _FORCES)

    def c(e: ET.Element) -> ET.Element:
        return ET.fromstring(ET.tostring(e))

    cx = OP("product", V(-1.0), OP("difference", OP("product", c(ca), c(cb), c(CD)), OP("product", c(ca), c(sb), c(CS)),
                                   OP("product", c(sa), c(CL))))
    cy = OP("product", V(-1.0), OP("sum", OP("product", c(sb), c(CD)), OP("product", c(cb), c(CS))))
    cz = OP("product", V(-1.0), OP("sum", OP("difference", OP("product", c(sa), c(cb), c(CD)),
                                               OP("product", c(sa), c(sb), c(CS))), OP("product", c(ca), c(CL))))
    return [_function(DERIVED_STATES[k], e, f"body-axis force coefficient {k.upper()}")
            for k, e in (("cx", cx), ("cy", cy), ("cz", cz))]


def _plain_copies(aero: ET.Element) -> None:
    """Make the functions that other functions read write a plain property, and read that.

    JSBSim ties a named function's property to the function, so reading it goes through the
    property tree's getter; a plain property (declared here, written each step by the function's
    ``copyto``) reads faster, which is worth 8-10 % of an analytic file's step (measured). The names
    themselves stay the functions' (``aerosim/mach/...``, ``aerosim/state/...``) for users; the
    coefficients, which only the axis functions read, keep no copy."""
    funcs = [f for f in aero.findall("function")
             if not f.get("name").startswith("aerosim/coeff/") and f.get("copyto") is None]
    copies = {f.get("name"): plain_prop(f.get("name")) for f in funcs}
    for e in aero.iter():
        if e.tag in ("property", "independentVar") and e.text in copies:
            e.text = copies[e.text]
    first = list(aero).index(aero.find("function"))
    for i, f in enumerate(funcs):
        decl = ET.Element("property", value="0.0")
        decl.text = copies[f.get("name")]
        aero.insert(first + i, decl)
        f.set("copyto", copies[f.get("name")])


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

    A gain that stays within the bound of one value over the whole range is that value (one
    breakpoint; the file writes the number, not a table). Otherwise: greedy farthest reach on a
    dense Mach grid (step ``dense_step``): from each breakpoint the next
    one is the farthest dense-grid point whose chord stays within the bound at every dense point
    between them. JSBSim looks a key up by a linear search from the table's first row, so every
    breakpoint saved below the flight's Mach is a comparison saved per gain per step.
    """
    gs = GainSet(theta[None, :])
    lo, hi = mach_range
    dense = np.linspace(lo, hi, int(round((hi - lo) / dense_step)) + 1)
    fd = gs.values(dense)[:, 0]
    scale = float(np.max(np.abs(fd)))
    bound = tol * scale
    n = dense.size
    mid = 0.5 * (float(np.max(fd)) + float(np.min(fd)))
    if np.max(np.abs(fd - mid)) <= bound:  # constant within the bound: one breakpoint, no lookup
        return Tabulation(dense[:1], np.array([mid]), float(np.max(np.abs(fd - mid))), scale)

    def within(i: int, j: int) -> bool:
        x, y = dense[i:j + 1], fd[i:j + 1]
        chord = y[0] + (y[-1] - y[0]) * (x - x[0]) / (x[-1] - x[0])
        return bool(np.max(np.abs(chord - y)) <= bound)

    idx = [0]
    i = 0
    while i < n - 1:
        step = 1
        while i + 2 * step < n and within(i, i + 2 * step):  # reach out, doubling
            step *= 2
        good, bad = i + step, min(i + 2 * step, n - 1)
        if bad == good or within(i, bad):
            good = bad
        while bad - good > 1:  # then bisect between the last chord within the bound and the first beyond
            mid = (good + bad) // 2
            good, bad = (mid, bad) if within(i, mid) else (good, mid)
        idx.append(good)
        i = good
    mach = dense[idx]
    values = fd[idx]
    err = float(np.max(np.abs(np.interp(dense, mach, values) - fd)))
    return Tabulation(mach, values, err, scale)


def _table(tab: Tabulation) -> ET.Element:
    if tab.mach.size == 1:
        return V(float(tab.values[0]))
    t = ET.Element("table")
    iv = ET.SubElement(t, "independentVar", lookup="row")
    iv.text = MACH
    data = ET.SubElement(t, "tableData")
    data.text = "\n" + "".join(f"          {_num(m)} {_num(v)}\n" for m, v in zip(tab.mach, tab.values)) + "        "
    return t


#: Basis functions bounded for any state, as (control or None, power of the control's bound, times
#: pi for alpha): products of sines and cosines (|.| <= 1), and the controls, their powers and their
#: products with alpha (a pseudo-control is a mix of surface angles, each within +-pi). The
#: rate-based ones are not bounded and stay products of a table and a property.
_BOUNDED_BASES = {"uu": (None, 0, 0), "uw": (None, 0, 0), "ww": (None, 0, 0), "vv": (None, 0, 0),
                  "uv": (None, 0, 0), "vw": (None, 0, 0),
                  "de": ("de", 1, 0), "de_alpha": ("de", 1, 1), "de2": ("de", 2, 0), "de3": ("de", 3, 0),
                  "da": ("da", 1, 0), "da_alpha": ("da", 1, 1), "da2": ("da", 2, 0), "da_absda": ("da", 2, 0),
                  "dr": ("dr", 1, 0), "dr_alpha": ("dr", 1, 1), "dr2": ("dr", 2, 0), "dr_absdr": ("dr", 2, 0)}


def term_table_bound(vehicle: Vehicle, basis: str) -> float:
    """The largest |basis| any state gives: the column breakpoints +-bound of a term table, between
    which bilinear interpolation is exactly linear in the basis (with a 1 % margin)."""
    if basis.startswith(INPUT_BASIS_PREFIX):  # an additional input: its surface's angle, within +-pi
        return 1.01 * np.pi
    if monomial_powers(basis) is not None:    # a product of direction cosines: within +-1
        return 1.01
    ctrl, power, alpha = _BOUNDED_BASES[basis]
    if ctrl is None:
        return 1.01
    reach = np.pi * sum(abs(w) for w in vehicle.mixing.get(ctrl, {}).values())
    return 1.01 * max(reach, 1e-3) ** power * np.pi ** alpha


def _is_term_table(parts: list, basis: str) -> bool:
    """A gain written as one term table: a single Mach-dependent table with no dispersion factor,
    bounded basis."""
    return (len(parts) == 1 and not parts[0][1] and parts[0][0].mach.size > 1
            and (basis in _BOUNDED_BASES or basis.startswith(INPUT_BASIS_PREFIX)
                 or monomial_powers(basis) is not None))


def _term_table(tab: Tabulation, basis: str, bound: float) -> ET.Element:
    """One term of Eq. 31, gain(M) x basis, as a 2-D table (rows Mach, columns the basis at
    +-``bound``, :func:`term_table_bound`): one lookup instead of a product of a table and a
    property, which is what JSBSim spends its step on in tabulated mode."""
    t = ET.Element("table")
    ET.SubElement(t, "independentVar", lookup="row").text = MACH
    ET.SubElement(t, "independentVar", lookup="column").text = basis
    data = ET.SubElement(t, "tableData")
    data.text = (f"\n          {_num(-bound)} {_num(bound)}\n"
                 + "".join(f"          {_num(m)} {_num(-bound * v)} {_num(bound * v)}\n"
                           for m, v in zip(tab.mach, tab.values))
                 + "        ")
    return t


# --------------------------------------------------------------------------- basis functions
#: Products of trigonometric functions shared by several basis functions.
_TRIG_PRODUCTS = {"cacb": ("cos-alpha", "cos-beta"), "sacb": ("sin-alpha", "cos-beta"),
                  "casb": ("cos-alpha", "sin-beta"), "sasb": ("sin-alpha", "sin-beta")}
#: Basis functions that are a control itself: the terms read the control's property directly.
_CONTROL_BASIS = {"de": CONTROL_PROPS["de"], "da": CONTROL_PROPS["da"], "dr": CONTROL_PROPS["dr"]}


def basis_source(key: str) -> str:
    """The property a term multiplies its gain by: the basis function, the control itself, or an
    additional input's surface position."""
    if key.startswith(INPUT_BASIS_PREFIX):
        return surface_pos_prop(key[len(INPUT_BASIS_PREFIX):])
    return _CONTROL_BASIS.get(key, basis_prop(key))


def _further_expressions(keys, v_ref_m_s: float | None) -> dict[str, tuple[ET.Element, tuple[str, ...]]]:
    """The further terms' basis functions (vehicle.toml ``[model.terms]``): a monomial u^a v^b w^c
    as a product of u = cos(alpha) cos(beta), v = sin(beta), w = sin(alpha) cos(beta), and the speed
    term V / V_ref - 1 from JSBSim's true airspeed."""
    out = {}
    for key in keys:
        if key == SPEED_BASIS:
            out[key] = (OP("difference", OP("product", P("velocities/vt-fps"), V(FT / v_ref_m_s)), V(1.0)), ())
            continue
        a, b, c = monomial_powers(key)
        factors = [P(basis_prop(name)) for name, n in (("cacb", a), ("sin-beta", b), ("sacb", c)) for _ in range(n)]
        if len(factors) == 1:
            factors.append(V(1.0))  # a product of two, so that a single-use term can take its factors
        out[key] = (OP("product", *factors), tuple(k for k, n in (("cacb", a), ("sacb", c)) if n))
    return out


def _basis_expressions() -> dict[str, tuple[ET.Element, tuple[str, ...]]]:
    """Each non-control basis function of the catalog in the function language, with the shared
    trigonometric products (:data:`_TRIG_PRODUCTS`) it reads (formulas: aerosim.catalog)."""
    t = lambda k: P(basis_prop(k))  # noqa: E731
    ph, qh, rh = (lambda: P(STATE_PROPS["phat"])), (lambda: P(STATE_PROPS["qhat"])), (lambda: P(STATE_PROPS["rhat"]))
    adh, bdh = (lambda: P(STATE_PROPS["adothat"])), (lambda: P(STATE_PROPS["bdothat"]))
    a = lambda: P("aero/alpha-rad")  # noqa: E731
    de, da, dr = ((lambda k=k: P(CONTROL_PROPS[k])) for k in ("de", "da", "dr"))
    X = lambda *e: OP("product", *e)  # noqa: E731
    return {
        "uu": (X(t("cacb"), t("cacb")), ("cacb",)), "uw": (X(t("cacb"), t("sacb")), ("cacb", "sacb")),
        "ww": (X(t("sacb"), t("sacb")), ("sacb",)), "vv": (X(t("sin-beta"), t("sin-beta")), ()),
        "uq": (X(t("cacb"), qh()), ("cacb",)), "wq": (X(t("sacb"), qh()), ("sacb",)),
        "vr": (X(t("sin-beta"), rh()), ()), "vp": (X(t("sin-beta"), ph()), ()),
        "uv": (X(t("casb"), t("cos-beta")), ("casb",)), "vw": (X(t("sasb"), t("cos-beta")), ("sasb",)),
        "up": (X(t("cacb"), ph()), ("cacb",)), "ur": (X(t("cacb"), rh()), ("cacb",)),
        "vq": (X(t("sin-beta"), qh()), ()), "wp": (X(t("sacb"), ph()), ("sacb",)),
        "wr": (X(t("sacb"), rh()), ("sacb",)),
        "A1": (X(t("sacb"), adh()), ("sacb",)), "A2": (X(t("cacb"), adh()), ("cacb",)),
        "B1": (X(t("casb"), bdh()), ("casb",)), "B2": (X(t("cos-beta"), bdh()), ()),
        "B3": (X(t("sasb"), bdh()), ("sasb",)),
        "de_alpha": (X(de(), a()), ()), "de2": (X(de(), de()), ()), "de3": (X(de(), de(), de()), ()),
        "da_alpha": (X(da(), a()), ()), "da2": (X(da(), da()), ()), "da_absda": (X(da(), OP("abs", da())), ()),
        "dr_alpha": (X(dr(), a()), ()), "dr2": (X(dr(), dr()), ()), "dr_absdr": (X(dr(), OP("abs", dr())), ()),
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
             tol: float = 1e-4, dispersion: tuple[str, ...] = (), increments=(), follow=()) -> GeneratedAircraft:
    """Build the aircraft XML text for a vehicle and a parameter set (None in callback mode).

    ``follow``: axes (``"lateral"``, ``"longitudinal"``) that a one-axis fit drives by their measured
    states instead of flying them free: for each, the switch :func:`follow_switch_prop` (0 as
    loaded) and the measured states' properties of :data:`FOLLOWED_STATES`, which the run sets
    every step. When on, tracking loads of bandwidth :data:`FOLLOW_BANDWIDTH` join the model's own
    (lateral: roll moment on phi and p, yawing moment on r, side force on beta; longitudinal:
    pitching moment on theta and q, normal force on alpha, drag on airspeed), so the fitted axis
    sees the other axis's motion as flown, as the standard tools do with measured states as inputs.

    ``increments``: (coefficient, state) pairs, or True for every coefficient and every state of
    :data:`INCREMENT_STATES`: each coefficient named gets a run-time increment
    ``sum_s k_(C,s) x_s`` with the gains ``k`` the properties :func:`increment_prop` (0 as
    loaded): the diagnosis's linear hypotheses (derivative corrections, alpha-dot terms) evaluated
    by JSBSim in the step, as the model's own terms are. Each pair costs JSBSim work every step
    (all 66: +30 % on FTB1's tabulated file): name only those a run will set.

    ``dispersion`` (tabulated mode): gains whose F0 and Fsup (or, named ``gain.F0`` or
    ``gain.Fsup``, that part alone: a table less per step) may be changed at run time without
    reloading. Eq. 16 is linear in both, F = F0 S(M) + Fsup P(M), so such a gain is written as its
    table plus ``dF0 S(M) + dFsup P(M)`` with S and P tabulated to the same tolerance and dF0,
    dFsup the properties :func:`dispersion_prop` (0 as loaded): one loaded aircraft serves every
    draw of a Monte Carlo dispersion.
    """
    if mode not in MODES:
        raise AerosimError(f"unknown aerodynamics mode {mode!r}; expected one of {', '.join(MODES)}")
    if mode != "callback":
        if params is None:
            raise AerosimError(f"mode {mode!r} needs a parameter set")
        params.validate(params.source or "parameter set")
    if mode == "tabulated" and not (0 < tol < 0.1):
        raise AerosimError(f"tabulation tolerance must be in (0, 0.1), got {tol!r}")
    dispersion = tuple(dispersion)
    if dispersion and mode != "tabulated":
        raise AerosimError(f"dispersion gains need the tabulated mode, not {mode!r}")
    if params is not None and params.inputs != vehicle.inputs:
        have = ", ".join(params.inputs) or "none"
        want = ", ".join(f"{k} ({'/'.join(v)})" for k, v in vehicle.inputs.items()) or "none"
        raise AerosimError(f"{params.source or 'parameter set'}: its additional inputs ({have}) are not those of "
                           f"{vehicle.source or vehicle.name} [inputs] ({want}); identify a parameter set for this "
                           f"vehicle (aerosim identify adds a new input's gains at zero)")
    if params is not None and (params.terms != vehicle.terms or params.v_ref_m_s != vehicle.v_ref_m_s):
        show = lambda t, v: "; ".join(f"{c}: {', '.join(k)}" for c, k in t.items()) + (f"; V_ref {v:g} m/s" if v else "")  # noqa: E731
        raise AerosimError(f"{params.source or 'parameter set'}: its further terms ({show(params.terms, params.v_ref_m_s) or 'none'}) "
                           f"are not those of {vehicle.source or vehicle.name} [model.terms] "
                           f"({show(vehicle.terms, vehicle.v_ref_m_s) or 'none'}); identify a parameter set for this vehicle")
    catalog = catalog_with(vehicle.inputs, vehicle.terms)
    known = {t.name for t in catalog}
    unknown = [g for g in dispersion if g not in known and not (g.rsplit(".", 1)[0] in known
                                                                and g.rsplit(".", 1)[-1] in ("F0", "Fsup"))]
    if unknown:
        raise AerosimError(f"dispersion: unknown gain(s) {', '.join(unknown)}")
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
    if increments is True:
        increments = [(c, st) for c in COEFFICIENTS for st in INCREMENT_STATES
                      if not (st in _FORCE_STATES and c in _FORCES)]
    increments = tuple(dict.fromkeys(tuple(k) for k in (increments or ())))
    bad = [k for k in increments if k[0] not in COEFFICIENTS or k[1] not in INCREMENT_STATES
           or (k[1] in _FORCE_STATES and k[0] in _FORCES)]
    if bad:
        raise AerosimError(f"increments: unknown (coefficient, state) {bad}; coefficients are "
                           f"{', '.join(COEFFICIENTS)}, states {', '.join(INCREMENT_STATES)} (the body-axis "
                           f"force states {', '.join(_FORCE_STATES)} for the moments only)")
    follow = tuple(dict.fromkeys(follow or ()))
    bad = [a for a in follow if a not in FOLLOWED_STATES]
    if bad:
        raise AerosimError(f"follow: unknown axis {bad[0]!r}; expected {', '.join(FOLLOWED_STATES)}")
    active, tabs = _aerodynamics(aero, vehicle, params, mode, tol, dispersion, increments)
    _followers(aero, vehicle, follow)
    ET.indent(root, space="  ")
    text = '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
    return GeneratedAircraft(name, mode, text, active, tabs, tol if mode == "tabulated" else None)


def _followers(aero: ET.Element, v: Vehicle, axes: tuple[str, ...]) -> None:
    """The tracking loads of ``generate(..., follow=axes)``, in JSBSim's units (lbf, lbf ft)."""
    w = FOLLOW_BANDWIDTH
    m_slug = v.mass_kg / SLUG
    inertia = {"ROLL": v.ixx_kg_m2 / SLUG_FT2, "PITCH": v.iyy_kg_m2 / SLUG_FT2, "YAW": v.izz_kg_m2 / SLUG_FT2}
    axis_of = {a.get("name"): a for a in aero.findall("axis")}

    def error(state: str, group: str) -> ET.Element:
        own, measured = FOLLOWED_STATES[group][state]
        return OP("difference", P(measured), P(own))

    for group in axes:
        ET.SubElement(aero, "property", value="0.0").text = follow_switch_prop(group)
        for _, measured in FOLLOWED_STATES[group].values():
            ET.SubElement(aero, "property", value="0.0").text = measured
        on = P(follow_switch_prop(group))
        if group == "lateral":
            loads = {"ROLL": OP("product", on, V(inertia["ROLL"]),
                                OP("sum", OP("product", V(w * w), error("phi", group)),
                                   OP("product", V(2 * w), error("p", group)))),
                     "YAW": OP("product", on, V(inertia["YAW"] * w), error("r", group)),
                     # JSBSim's SIDE is positive right: a force to the right raises beta
                     "SIDE": OP("product", on, V(m_slug * w), P("velocities/vt-fps"), error("beta", group))}
        else:
            loads = {"PITCH": OP("product", on, V(inertia["PITCH"]),
                                 OP("sum", OP("product", V(w * w), error("theta", group)),
                                    OP("product", V(2 * w), error("q", group)))),
                     # lift up lowers alpha; drag lowers the airspeed
                     "LIFT": OP("product", on, V(-m_slug * w), P("velocities/vt-fps"), error("alpha", group)),
                     "DRAG": OP("product", on, V(-m_slug * w), error("vt", group))}
        for axis, body in loads.items():
            axis_of[axis].append(_function(f"aero/{axis.lower()}-follow", body,
                                           f"{group} axis driven by its measured states (aerosim/follow/*)"))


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
    """A force at the CG and a moment, both zero until the simulator sets them (see EXTERNAL_FORCE)."""
    ext = ET.SubElement(root, "external_reactions")
    for tag, name in (("force", EXTERNAL_FORCE), ("moment", EXTERNAL_MOMENT)):
        el = ET.SubElement(ext, tag, name=name, frame="BODY")
        if tag == "force":
            _loc(el, "location", v.cg_m)
        d = ET.SubElement(el, "direction")
        for axis in "xyz":
            ET.SubElement(d, axis).text = "1.0" if axis == "x" else "0.0"


def _flight_control(root: ET.Element, v: Vehicle) -> None:
    """One actuator per surface, command -> position; the channel runs while fcs-execute = 1
    (0 as loaded: the simulator switches it on for command inputs).

    For replays driven by measured positions the simulator sets fcs-execute = 0 and writes the
    positions itself (no actuator between), which also keeps the channel out of the step's cost.
    """
    fcs = ET.SubElement(root, "flight_control", name="aerosim surfaces")
    ET.SubElement(fcs, "property", value="0.0").text = FCS_EXECUTE_PROP  # on for command inputs
    for s in v.surfaces:  # declared, so that they exist however the channel is switched
        ET.SubElement(fcs, "property", value="0.0").text = surface_cmd_prop(s.name)
        ET.SubElement(fcs, "property", value="0.0").text = surface_pos_prop(s.name)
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
        ET.SubElement(act, "output").text = surface_pos_prop(s.name)


def _aerodynamics(aero: ET.Element, v: Vehicle, params: ParameterSet | None, mode: str,
                  tol: float, dispersion: tuple[str, ...] = (),
                  increments: tuple[tuple[str, str], ...] = ()) -> tuple[list[str], dict[str, Tabulation]]:
    catalog = catalog_with(v.inputs, v.terms)
    L_ft = v.length_m / FT
    S_ft2 = v.area_m2 / FT**2
    if mode == "callback":
        for c in COEFFICIENTS:
            ET.SubElement(aero, "property", value="0.0").text = COEFF_PROPS[c]
    parts_of: dict[str, list[str]] = {}   # gain -> the parts of it dispersed
    for g in dispersion:
        gain, which = (g, None) if g in {t.name for t in catalog} else g.rsplit(".", 1)
        parts_of.setdefault(gain, [])
        for w in (("F0", "Fsup") if which is None else (which,)):
            if w not in parts_of[gain]:
                parts_of[gain].append(w)
    for gain, parts in parts_of.items():
        for which in parts:
            ET.SubElement(aero, "property", value="0.0").text = dispersion_prop(gain, which)
    dispersion = tuple(parts_of)
    if increments and mode == "callback":
        raise AerosimError("run-time increments need the analytic or tabulated mode")
    for c, state in increments:
        ET.SubElement(aero, "property", value="0.0").text = increment_prop(c, state)
    incremented = {c: [st for k, st in increments if k == c] for c in COEFFICIENTS}
    derived = {st for _, st in increments if st in DERIVED_STATES}
    if "alpha_above2" in derived:   # (the square reads the linear state)
        derived.add("alpha_above")
    for prop, (state, value) in INCREMENT_PARAMETERS.items():
        if state in derived:
            ET.SubElement(aero, "property", value=_num(value)).text = prop
    if "alpha_lag" in derived:
        ET.SubElement(aero, "property", value="0.0").text = ALPHA_LAG_PREVIOUS
    # Eq. 10, 25: rates made non-dimensional with L / V (air-relative rates, true airspeed)
    aero.append(_function(L_OVER_V_PROP, OP("quotient", V(L_ft), OP("max", P("velocities/vt-fps"), V(1e-6)))))
    for key, src in (("phat", "velocities/p-aero-rad_sec"), ("qhat", "velocities/q-aero-rad_sec"),
                     ("rhat", "velocities/r-aero-rad_sec"), ("adothat", "aero/alphadot-rad_sec"),
                     ("bdothat", "aero/betadot-rad_sec")):
        aero.append(_function(STATE_PROPS[key], OP("product", P(src), P(L_OVER_V_PROP))))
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
        gains: dict[str, object] = {}  # analytic: its Eq. 16 parts; tabulated: its table pieces
        pieces = MachPieces()
        for gi, t in enumerate(catalog):
            theta = params.values[gi]
            if theta[I_F0] == 0.0 and theta[I_FSUP] == 0.0 and t.name not in dispersion:
                continue  # identically zero gain (Eq. 16 with F0 = Fsup = 0)
            if mode == "analytic":
                gains[t.name] = pieces.gain(theta)
            else:  # (table, its extra factors) summed; dispersion adds dF0 S(M) + dFsup P(M)
                parts: list[tuple[Tabulation, list[ET.Element]]] = []
                if theta[I_F0] != 0.0 or theta[I_FSUP] != 0.0:
                    tabs[t.name] = tabulate_gain(theta, tol)
                    parts.append((tabs[t.name], []))
                if t.name in dispersion:
                    for which, k in (("F0", I_F0), ("Fsup", I_FSUP)):
                        if which not in parts_of[t.name]:
                            continue
                        unit = theta.copy()
                        unit[I_F0] = unit[I_FSUP] = 0.0
                        unit[k] = 1.0
                        parts.append((tabulate_gain(unit, tol), [P(dispersion_prop(t.name, which))]))
                gains[t.name] = parts
            active.append(t.name)
        basis = _basis_expressions()
        basis.update(_further_expressions(dict.fromkeys(t.basis for t in catalog if t.basis not in basis
                                                        and not t.basis.startswith(INPUT_BASIS_PREFIX)
                                                        and t.basis not in _CONTROL_BASIS),
                                          params.v_ref_m_s))
        used = [k for k in basis if any(t.basis == k for t in catalog if t.name in gains)]
        trig = [k for k in _TRIG_PRODUCTS if any(k in basis[u][1] for u in used)]
        for key in trig:
            a, b = _TRIG_PRODUCTS[key]
            aero.append(_function(basis_prop(key), OP("product", P(basis_prop(a)), P(basis_prop(b)))))
        uses = {k: sum(1 for t in catalog if t.basis == k and t.name in gains) for k in used}
        in_term_tables = {t.basis for t in catalog if t.name in gains and mode == "tabulated"
                          and _is_term_table(gains[t.name], t.basis)}
        for key in used:
            if uses[key] > 1 or key in in_term_tables:  # else written into its one term
                aero.append(_function(basis_prop(key), basis[key][0]))

        def factors(key: str) -> list[ET.Element]:
            if key in uses and uses[key] == 1:
                return list(ET.fromstring(ET.tostring(basis[key][0])))  # the product's factors
            return [P(basis_source(key))]

        def tabulated_term(t) -> ET.Element:
            parts = gains[t.name]
            if _is_term_table(parts, t.basis):
                return _term_table(parts[0][0], basis_source(t.basis), term_table_bound(v, t.basis))
            g = [OP("product", _table(tab), *extra) if extra else _table(tab) for tab, extra in parts]
            return OP("product", g[0] if len(g) == 1 else OP("sum", *g), *factors(t.basis))

        coefficient_functions = []
        for c in COEFFICIENTS:
            # Eq. 31 with each gain inline (analytic: over the shared Mach pieces; tabulated: its
            # table): one function per coefficient, not one per gain, is what keeps the file fast
            mine = [t for t in catalog if t.coefficient == c and t.name in gains]
            if mode == "analytic":
                body = _analytic_coefficient([(gains[t.name], factors(t.basis)) for t in mine], pieces)
            else:
                terms = [tabulated_term(t) for t in mine]
                body = V(0.0) if not terms else (terms[0] if len(terms) == 1 else OP("sum", *terms))
            if incremented[c]:
                body = OP("sum", body, P(f"aerosim/increment/{c}"))
            coefficient_functions.append(_function(COEFF_PROPS[c], body, f"{c}, Eq. 31"))
        if mode == "analytic":
            pieces.inline_single_use(*coefficient_functions)
        for f in pieces.functions + coefficient_functions:
            body = [c for c in f if c.tag != "description"][0]
            f[list(f).index(body)] = _flatten(body)
        aero.extend(pieces.functions)
        if "alpha_lag" in derived:
            aero.extend(_alpha_lag_state())
        if "mach_peak" in derived:
            aero.append(_mach_peak_state())
        if "alpha_above" in derived:
            aero.extend(_alpha_above_states())
        # each coefficient's increment just before it, the body-axis force states after C_L: the
        # functions are evaluated in the file's order, so nothing reads a value of the last step
        for c, function in zip(COEFFICIENTS, coefficient_functions):
            if incremented[c]:
                terms = [P(increment_prop(c, st)) if INCREMENT_STATES[st] is None
                         else OP("product", P(increment_prop(c, st)), P(INCREMENT_STATES[st])) for st in incremented[c]]
                aero.append(_function(f"aerosim/increment/{c}", terms[0] if len(terms) == 1 else OP("sum", *terms),
                                      f"run-time increment of {c}, linear in the states"))
            aero.append(function)
            if c == "CL" and derived & set(_FORCE_STATES):
                aero.extend(_body_force_states())
        if mode == "analytic":
            _plain_copies(aero)
    scale = {"DRAG": ("CD", S_ft2), "SIDE": ("CS", -S_ft2), "LIFT": ("CL", S_ft2),
             "ROLL": ("Cl", S_ft2 * L_ft), "PITCH": ("Cm", S_ft2 * L_ft), "YAW": ("Cn", S_ft2 * L_ft)}
    for axis, (c, k) in scale.items():
        ax = ET.SubElement(aero, "axis", name=axis)
        note = " (JSBSim SIDE positive right = -C_S of Eq. 9)" if axis == "SIDE" else ""
        ax.append(_function(f"aero/{axis.lower()}-aerosim", OP("product", P("aero/qbar-psf"), V(k), P(COEFF_PROPS[c])),
                            f"{axis} from {c}{note}"))
    return active, tabs
