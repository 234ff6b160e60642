"""The term catalog of the structured model: which gain multiplies which basis function (Eq. 14-31).

This table is the one place that says what the model *is*. The model evaluation, its Jacobian, the
JSBSim XML writer, the callback coupling and the identification all read it. A vehicle with further
control inputs (vehicle.toml ``[inputs]``: a trim stabiliser, flaps, spoilers) extends it with one
linear term per input and coefficient, after the paper's (:func:`catalog_with`); a parameter set
carries the inputs it holds gains for (:attr:`aerosim.params.ParameterSet.inputs`).

Each coefficient is a sum of terms ``gain(M) * basis(state)`` (Eq. 31): the static and rotational
terms of Eq. 20-21, the unsteady terms of Eq. 24/27/28 and the control terms of Eq. 29-30. The
gain numbering follows ../shared/notes/terms.md and the paper's Table 1 (1 = uu static, 2 = uw,
3 = ww, 5 = uq, 9 = delta_e linear, ...), so that ``F2sup^L`` of Table 1 is parameter ``Fsup`` of
gain ``CL.F_uw``.

Choices where the paper is ambiguous or inconsistent (each also noted in the term's ``note``):

* Eq. 21 prints ``F^l_vq`` in C_l; it is the rotational gain ``G^l_vq`` (typo).
* Eq. 30 writes ``delta^2`` for the lateral coefficients, which would break the oddness in the
  lateral controls stated in Sec. III.A and V.A; the lateral terms use ``delta |delta|`` instead.
* The longitudinal coefficients are even in delta_a and delta_r (Sec. V.A); they carry the
  quadratic terms ``F_a3 delta_a^2`` and ``F_r3 delta_r^2`` (an interpretation of Eq. 30).
* Eq. 29's exponent is n = 2 for C_D and n = 3 for C_L and C_m (as stated after Eq. 29).
* The quadratic rate terms H of Eq. 13 are dropped, as the paper does from Eq. 14 on; the
  elevator's effect on the lateral coefficients is left out, as in the paper.
* Control deflections and the ``delta * alpha`` products use radians.
"""

from __future__ import annotations

from dataclasses import dataclass

COEFFICIENTS: tuple[str, ...] = ("CD", "CS", "CL", "Cl", "Cm", "Cn")
LONGITUDINAL: tuple[str, ...] = ("CD", "CL", "Cm")
LATERAL: tuple[str, ...] = ("CS", "Cl", "Cn")

#: Table 1 superscripts of each coefficient.
TABLE1_SUPERSCRIPT = {"CD": "D", "CS": "S", "CL": "L", "Cl": "l", "Cm": "m", "Cn": "n"}


@dataclass(frozen=True)
class Term:
    """One addend of a coefficient: ``gain(Mach) * basis(state)``.

    Attributes
    ----------
    coefficient : str
        One of :data:`COEFFICIENTS`.
    gain : str
        The paper's gain symbol, e.g. ``F_uw`` (static), ``G_uq`` (rotational), ``A_1`` (alpha-dot),
        ``F_e1`` (elevator).
    number : int
        The gain's number within its coefficient (../shared/notes/terms.md, Table 1 numbering).
    basis : str
        Key of the basis function in :data:`BASIS_FORMULAS`.
    equation : str
        Where the term comes from in the paper.
    kind : str
        ``static``, ``rotational``, ``unsteady`` or ``control``.
    note : str
        A typo or interpretation applied to this term, if any.
    """

    coefficient: str
    gain: str
    number: int
    basis: str
    equation: str
    kind: str
    note: str = ""

    @property
    def name(self) -> str:
        """The gain's full name, e.g. ``CL.F_uw``."""
        return f"{self.coefficient}.{self.gain}"

    @property
    def table1_symbol(self) -> str:
        """Table 1 style symbol of the gain, e.g. ``F2^L`` (append ``0`` or ``sup`` for a parameter)."""
        return f"F{self.number}^{TABLE1_SUPERSCRIPT[self.coefficient]}"


#: Basis functions in words (the evaluating code is in :mod:`aerosim.basis`). Angles in rad;
#: p, q, r, alphadot, betadot non-dimensional (hat) with the reference length L (Eq. 10, 25).
BASIS_FORMULAS: dict[str, str] = {
    "uu": "cos(alpha)^2 cos(beta)^2",
    "uw": "cos(alpha) sin(alpha) cos(beta)^2",
    "ww": "sin(alpha)^2 cos(beta)^2",
    "vv": "sin(beta)^2",
    "uq": "cos(alpha) cos(beta) q",
    "wq": "sin(alpha) cos(beta) q",
    "vr": "sin(beta) r",
    "vp": "sin(beta) p",
    "uv": "cos(alpha) sin(beta) cos(beta)",
    "vw": "sin(alpha) sin(beta) cos(beta)",
    "up": "cos(alpha) cos(beta) p",
    "ur": "cos(alpha) cos(beta) r",
    "vq": "sin(beta) q",
    "wp": "sin(alpha) cos(beta) p",
    "wr": "sin(alpha) cos(beta) r",
    "A1": "sin(alpha) cos(beta) alphadot",
    "A2": "cos(alpha) cos(beta) alphadot",
    "B1": "cos(alpha) sin(beta) betadot",
    "B2": "cos(beta) betadot",
    "B3": "sin(alpha) sin(beta) betadot",
    "de": "de",
    "de_alpha": "de alpha",
    "de2": "de^2",
    "de3": "de^3",
    "da": "da",
    "da_alpha": "da alpha",
    "da2": "da^2",
    "da_absda": "da |da|",
    "dr": "dr",
    "dr_alpha": "dr alpha",
    "dr2": "dr^2",
    "dr_absdr": "dr |dr|",
}


def _longitudinal(c: str) -> list[Term]:
    n = 2 if c == "CD" else 3
    return [
        Term(c, "F_uu", 1, "uu", "Eq. 20-21", "static"),
        Term(c, "F_uw", 2, "uw", "Eq. 20-21", "static"),
        Term(c, "F_ww", 3, "ww", "Eq. 20-21", "static"),
        Term(c, "F_vv", 4, "vv", "Eq. 20-21", "static"),
        Term(c, "G_uq", 5, "uq", "Eq. 20-21", "rotational"),
        Term(c, "G_wq", 6, "wq", "Eq. 20-21", "rotational"),
        Term(c, "G_vr", 7, "vr", "Eq. 20-21", "rotational"),
        Term(c, "G_vp", 8, "vp", "Eq. 20-21", "rotational"),
        Term(c, "F_e1", 9, "de", "Eq. 29", "control"),
        Term(c, "F_e2", 10, "de_alpha", "Eq. 29", "control"),
        Term(c, "F_e3", 11, f"de{n}", "Eq. 29", "control", f"exponent n = {n} as stated after Eq. 29"),
        Term(c, "A_1", 12, "A1", "Eq. 24, 27", "unsteady"),
        Term(c, "A_2", 13, "A2", "Eq. 24, 27", "unsteady"),
        Term(c, "B_1", 14, "B1", "Eq. 24, 28", "unsteady"),
        Term(c, "B_3", 15, "B3", "Eq. 24, 28", "unsteady"),
        Term(c, "F_a3", 16, "da2", "Eq. 30", "control",
             "longitudinal coefficients even in delta_a (Sec. V.A): delta_a^2"),
        Term(c, "F_r3", 17, "dr2", "Eq. 30", "control",
             "longitudinal coefficients even in delta_r (Sec. V.A): delta_r^2"),
    ]


def _lateral(c: str) -> list[Term]:
    odd = "Eq. 30 prints delta^2; delta|delta| keeps the oddness of Sec. III.A"
    return [
        Term(c, "F_uv", 1, "uv", "Eq. 20-21", "static"),
        Term(c, "F_vw", 2, "vw", "Eq. 20-21", "static"),
        Term(c, "G_up", 3, "up", "Eq. 20-21", "rotational"),
        Term(c, "G_ur", 4, "ur", "Eq. 20-21", "rotational"),
        Term(c, "G_vq", 5, "vq", "Eq. 20-21", "rotational",
             "Eq. 21 prints F^l_vq for C_l: the rotational gain G^l_vq" if c == "Cl" else ""),
        Term(c, "G_wp", 6, "wp", "Eq. 20-21", "rotational"),
        Term(c, "G_wr", 7, "wr", "Eq. 20-21", "rotational"),
        Term(c, "B_2", 8, "B2", "Eq. 24, 28", "unsteady"),
        Term(c, "F_a1", 9, "da", "Eq. 30", "control"),
        Term(c, "F_a2", 10, "da_alpha", "Eq. 30", "control"),
        Term(c, "F_a3", 11, "da_absda", "Eq. 30", "control", odd),
        Term(c, "F_r1", 12, "dr", "Eq. 30", "control"),
        Term(c, "F_r2", 13, "dr_alpha", "Eq. 30", "control"),
        Term(c, "F_r3", 14, "dr_absdr", "Eq. 30", "control", odd),
    ]


def _build() -> tuple[Term, ...]:
    terms: list[Term] = []
    for c in COEFFICIENTS:
        terms.extend(_longitudinal(c) if c in LONGITUDINAL else _lateral(c))
    return tuple(terms)


#: Every term of the model, grouped by coefficient in the order of :data:`COEFFICIENTS`.
CATALOG: tuple[Term, ...] = _build()
GAIN_NAMES: tuple[str, ...] = tuple(t.name for t in CATALOG)
GAIN_INDEX: dict[str, int] = {name: i for i, name in enumerate(GAIN_NAMES)}


def terms_of(coefficient: str) -> tuple[Term, ...]:
    """The terms of one coefficient, in catalog order."""
    if coefficient not in COEFFICIENTS:
        raise KeyError(f"unknown coefficient {coefficient!r}; expected one of {', '.join(COEFFICIENTS)}")
    return tuple(t for t in CATALOG if t.coefficient == coefficient)


def term(name: str) -> Term:
    """The term of a gain by its full name (``CL.F_uw``); the error lists close names."""
    try:
        return CATALOG[GAIN_INDEX[name]]
    except KeyError:
        import difflib

        close = difflib.get_close_matches(name, GAIN_NAMES, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise KeyError(f"unknown gain {name!r}{hint}") from None


def table1_gain(symbol: str) -> tuple[str, str]:
    """Map a Table 1 parameter symbol such as ``F2sup^L`` or ``F10^D`` to (gain name, parameter).

    ``F<k>0`` is the gain's ``F0`` and ``F<k>sup`` its ``Fsup``; ``k`` is the gain number.
    """
    import re

    match = re.fullmatch(r"F(\d+?)(0|sup)\^([DSLlmn])", symbol)
    if not match:
        raise KeyError(f"not a Table 1 symbol: {symbol!r} (expected e.g. 'F2sup^L' or 'F10^D')")
    number, which, sup = int(match.group(1)), match.group(2), match.group(3)
    coef = {v: k for k, v in TABLE1_SUPERSCRIPT.items()}[sup]
    for t in terms_of(coef):
        if t.number == number:
            return t.name, ("F0" if which == "0" else "Fsup")
    raise KeyError(f"{symbol}: coefficient {coef} has no gain number {number}")


# --------------------------------------------------------------------------- additional inputs
#: Prefix of the basis key of an additional input's term: the input's own position.
INPUT_BASIS_PREFIX = "input:"


def input_gain(coefficient: str, surface: str) -> str:
    """The full gain name of an additional input's term, e.g. ``Cm.F_stabiliser``."""
    return f"{coefficient}.F_{surface}"


def input_terms(inputs: dict[str, tuple[str, ...]], after: tuple[Term, ...] = ()) -> tuple[Term, ...]:
    """The terms of the additional inputs (vehicle.toml ``[inputs.<surface>]``), one per input and
    coefficient it acts on, numbered after the coefficient's paper terms and those in ``after``.

    Each is the linear term ``F_<surface>(M) * delta_<surface>`` of the control family of Eq. 29-30:
    a trim stabiliser, flap, spoiler or speed brake enters the model as its own input with its own
    gain, never folded into delta_e, delta_a, delta_r.
    """
    terms: list[Term] = []
    count = {c: sum(1 for t in CATALOG + after if t.coefficient == c) for c in COEFFICIENTS}
    for surface, coefficients in inputs.items():
        for c in COEFFICIENTS:
            if c not in coefficients:
                continue
            count[c] += 1
            terms.append(Term(c, f"F_{surface}", count[c], INPUT_BASIS_PREFIX + surface,
                              "Eq. 29-30 (additional input)", "input",
                              f"additional input {surface!r} (vehicle.toml [inputs.{surface}])"))
    return tuple(terms)


def catalog_with(inputs: dict[str, tuple[str, ...]] | None = None,
                 terms: dict[str, tuple[str, ...]] | None = None) -> tuple[Term, ...]:
    """The paper's catalog, then a vehicle's further terms (:func:`extended_terms`), then the terms
    of its additional inputs (:func:`input_terms`); with neither, exactly the paper's."""
    more = extended_terms(terms) if terms else ()
    return CATALOG + more + (input_terms(inputs, more) if inputs else ())


def input_of(t: Term) -> str | None:
    """The surface of an additional input's term, None for a term of the paper."""
    return t.basis[len(INPUT_BASIS_PREFIX):] if t.basis.startswith(INPUT_BASIS_PREFIX) else None


# --------------------------------------------------------------------------- further terms
#: Basis key of the speed dependence at constant Mach: V / V_ref - 1 (V_ref of the parameter set).
SPEED_BASIS = "speed"


def monomial_powers(key: str) -> tuple[int, int, int] | None:
    """(a, b, c) of a basis key u^a v^b w^c written as letters (``vww`` = v w^2), with the direction
    cosines u = cos(alpha) cos(beta), v = sin(beta), w = sin(alpha) cos(beta) of Eq. 20; None for
    a key that is not such a monomial."""
    if not key or set(key) - set("uvw"):
        return None
    return key.count("u"), key.count("v"), key.count("w")


def canonical_monomial(key: str) -> str:
    """The spelling of a monomial with its letters in order (``wwv`` -> ``vww``)."""
    a, b, c = monomial_powers(key)
    return "u" * a + "v" * b + "w" * c


#: Highest degree of a further monomial term.
MAX_DEGREE = 5


#: Suffix of a term key that gives a basis a second Eq. 16 gain: ``"uw#2"``.
SECOND_FEATURE = "#2"


def second_feature_of(key: str) -> str | None:
    """The basis a ``<basis>#2`` key doubles, None for any other key."""
    return key[:-len(SECOND_FEATURE)] if isinstance(key, str) and key.endswith(SECOND_FEATURE) else None


def check_term(coefficient: str, key: str) -> str:
    """A further term of ``coefficient`` (vehicle.toml ``[model.terms]``): a monomial in u, v, w of
    degree <= :data:`MAX_DEGREE` that keeps the coefficient's symmetry in beta (even powers of v in
    C_D, C_L, C_m; odd in C_S, C_l, C_n, Sec. III.A) and is not already the paper's, or ``speed``
    (V / V_ref - 1, for C_D, C_L, C_m), or ``<basis>#2``: a second gain with its own Eq. 16 on a
    basis the coefficient has (one of the paper's, or a monomial listed with it), which is Eq. 16
    with a second transonic feature. Returns its canonical key; raises ValueError saying why not."""
    if coefficient not in COEFFICIENTS:
        raise ValueError(f"unknown coefficient {coefficient!r}; expected one of {', '.join(COEFFICIENTS)}")
    doubled = second_feature_of(key)
    if doubled is not None:
        if any(t.basis == doubled for t in CATALOG if t.coefficient == coefficient):
            return key
        try:
            return check_term(coefficient, doubled) + SECOND_FEATURE
        except ValueError as exc:
            raise ValueError(f"{key!r}: a second feature needs a basis of {coefficient}: {exc}") from None
    if key == SPEED_BASIS:
        if coefficient not in LONGITUDINAL:
            raise ValueError(f"{coefficient}: a speed term would break the coefficient's oddness in beta; "
                             f"speed terms are for {', '.join(LONGITUDINAL)}")
        return key
    powers = monomial_powers(key) if isinstance(key, str) else None
    if powers is None:
        raise ValueError(f"{key!r} is neither a monomial in u, v, w (e.g. 'vww' = v w^2) nor 'speed'")
    if not 1 <= sum(powers) <= MAX_DEGREE:
        raise ValueError(f"{key!r}: degree {sum(powers)}, at most {MAX_DEGREE}")
    odd = powers[1] % 2 == 1
    if odd != (coefficient in LATERAL):
        raise ValueError(f"{coefficient}.{key}: {'odd' if odd else 'even'} in v = sin(beta), but {coefficient} is "
                         f"{'odd' if coefficient in LATERAL else 'even'} in beta (Sec. III.A)")
    key = canonical_monomial(key)
    if any(t.basis == key for t in CATALOG if t.coefficient == coefficient):
        raise ValueError(f"{coefficient}.{key}: already a term of the paper's model")
    return key


def check_terms(terms, v_ref, field: str = "terms", v_ref_field: str = "v_ref_m_s"
                ) -> tuple[dict[str, tuple[str, ...]], float | None]:
    """A table of further terms (coefficient -> [terms], :func:`check_term` each) and the reference
    speed a ``speed`` term needs, in coefficient order; raises ValueError naming the field."""
    if not isinstance(terms, dict):
        raise ValueError(f"{field} must be a table of coefficient = [terms]")
    out = {}
    for c, keys in terms.items():
        if not isinstance(keys, (list, tuple)) or not all(isinstance(k, str) for k in keys):
            raise ValueError(f"{field}.{c} must be a list of term names such as 'vww' or 'speed'")
        try:
            checked = tuple(check_term(c, k) for k in keys)
        except ValueError as exc:
            raise ValueError(f"{field}.{c}: {exc}") from None
        if len(set(checked)) < len(checked):
            raise ValueError(f"{field}.{c} lists a term twice ({', '.join(checked)})")
        for k in checked:
            doubled = second_feature_of(k)
            if doubled and doubled not in checked and not any(t.basis == doubled for t in CATALOG if t.coefficient == c):
                raise ValueError(f"{field}.{c}: {k!r} doubles {doubled!r}, which is neither the paper's nor listed")
        out[c] = checked
    out = {c: out[c] for c in COEFFICIENTS if out.get(c)}
    if not any(SPEED_BASIS in v for v in out.values()):
        return out, None
    if isinstance(v_ref, bool) or not isinstance(v_ref, (int, float)) or not v_ref > 0 or v_ref == float("inf"):
        raise ValueError(f"a speed term needs {v_ref_field}, the reference speed > 0 [m/s], got {v_ref!r}")
    return out, float(v_ref)


def extended_terms(terms: dict[str, tuple[str, ...]]) -> tuple[Term, ...]:
    """A vehicle's further static terms, numbered after each coefficient's paper terms: the series
    of Eq. 20 in the direction cosines carried to higher order (``F_vww`` v w^2, ``F_uwww`` u w^3 ...)
    and the speed dependence at constant Mach (``F_speed`` (V / V_ref - 1))."""
    out: list[Term] = []
    for c in COEFFICIENTS:
        n = sum(1 for t in CATALOG if t.coefficient == c)
        for key in terms.get(c, ()):
            n += 1
            doubled = second_feature_of(key)
            if doubled is not None:
                paper = next((t for t in CATALOG if t.coefficient == c and t.basis == doubled), None)
                gain = f"{paper.gain}_2" if paper else f"F_{doubled}_2"
                out.append(Term(c, gain, n, doubled, "Eq. 16 twice (a second transonic feature)",
                                paper.kind if paper else "static",
                                f"a second Eq. 16 gain on the basis {doubled} (vehicle.toml [model.terms] '{key}')"))
                continue
            if key == SPEED_BASIS:
                out.append(Term(c, "F_speed", n, key, "speed at constant Mach (beyond the paper)", "speed",
                                "V / V_ref - 1 (vehicle.toml [model] v_ref_m_s)"))
            else:
                out.append(Term(c, f"F_{key}", n, key, "Eq. 20 continued (higher order)", "static",
                                f"u^{key.count('u')} v^{key.count('v')} w^{key.count('w')} (vehicle.toml [model.terms])"))
    return tuple(out)


_PAPER_TERMS = {c: sum(1 for t in CATALOG if t.coefficient == c) for c in COEFFICIENTS}


def is_extension(t: Term) -> bool:
    """Whether a term is a vehicle's own (further term or additional input), not the paper's."""
    return t.number > _PAPER_TERMS[t.coefficient]
