"""Where the structured model cannot follow a database: the preflight analogue of the gap diagnosis.

Beside the fit error of Eq. 32 (:func:`aerosim.ident.preflight.fit_errors`), three errors per
coefficient, each in % of that coefficient's range over the database:

* **basis limit** — the coefficient's basis functions (the terms of Eqs. 14-30 read off the
  parameter set's catalog, with the vehicle's further terms and inputs) with a free gain at every
  Mach number of the database, fitted by linear least squares over all the rows at that Mach
  number. No Mach law can do better with these terms.
* **Mach-law limit** — every parameter of the coefficient's gains (F0, Fsup and the shape
  parameters of Eq. 16, within the preflight fit's bounds) fitted jointly to every row at once,
  starting from the fitted set: what Eq. 16 can do with these terms. The joint fit runs to a
  budget, so the figure is an upper bound of the true limit; it is never above the achieved error.
* **achieved** — the fitted set's own error.

The RMS errors are ordered basis <= Mach law <= achieved, and their differences say where the
error lies (:meth:`LimitReport.verdicts`): a basis limit above the paper's bound needs further
terms (``[model.terms]`` in vehicle.toml); a Mach-law limit well above the basis limit, a Mach
dependence Eq. 16 cannot follow; an achieved error well above the Mach-law limit, a staged fit
short of the joint optimum. :func:`plot_residual_map` shows the worst residual over a Mach x alpha
grid, per coefficient.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import threadpool_limits

from ..adb import AeroDatabase
from ..aero import StructuredAeroModel
from ..catalog import COEFFICIENTS
from ..params import ParameterSet
from .preflight import SHAPES, _fit_stage

#: The paper's preflight bounds (Sec. V.A), % of range: longitudinal 4, lateral 3.
PAPER_BOUNDS_PCT = {"CD": 4.0, "CL": 4.0, "Cm": 4.0, "CS": 3.0, "Cl": 3.0, "Cn": 3.0}
#: A step between two of the errors counts as the cause when it is at least this share of the bound.
SIGNIFICANT_SHARE = 0.25
#: Mach numbers closer than this are one breakpoint of the per-Mach fit.
MACH_TOLERANCE = 1e-6


@dataclass
class LimitReport:
    """Per coefficient: max and RMS error [% of range] of the basis, the Mach law and the fit."""

    basis_max_pct: dict[str, float]
    basis_rms_pct: dict[str, float]
    mach_law_max_pct: dict[str, float]
    mach_law_rms_pct: dict[str, float]
    achieved_max_pct: dict[str, float]
    achieved_rms_pct: dict[str, float]
    worst: dict[str, list[dict]] = field(default_factory=dict)
    mach_law_params: ParameterSet | None = None
    seconds: float = 0.0

    def verdicts(self, bounds: dict[str, float] = PAPER_BOUNDS_PCT) -> dict[str, str]:
        """Per coefficient, in words: within the bound, or which step takes the error past it."""
        out = {}
        for c in COEFFICIENTS:
            b, basis, law, got = bounds[c], self.basis_max_pct[c], self.mach_law_max_pct[c], self.achieved_max_pct[c]
            if got <= b:
                out[c] = f"within the {b:g} % bound"
            elif basis > b:
                out[c] = (f"the terms cannot follow the database (basis limit {basis:.2f} % > {b:g} %): "
                          f"add terms ([model.terms])")
            elif law - basis >= SIGNIFICANT_SHARE * b:
                out[c] = (f"Eq. 16 cannot follow the Mach dependence (Mach-law limit {law:.2f} % against a "
                          f"basis limit of {basis:.2f} %)")
            elif got - law >= SIGNIFICANT_SHARE * b:
                out[c] = (f"the staged fit stops short of the joint optimum ({got:.2f} % against "
                          f"{law:.2f} % with every parameter fitted at once)")
            else:
                out[c] = f"above the bound by a margin no single step explains ({basis:.2f} / {law:.2f} / {got:.2f} %)"
        return out

    def markdown(self, bounds: dict[str, float] = PAPER_BOUNDS_PCT) -> str:
        lines = ["| coefficient | bound [%] | basis limit max / RMS [%] | Mach-law limit max / RMS [%] | "
                 "achieved max / RMS [%] | where the error lies |", "|---|---:|---:|---:|---:|---|"]
        why = self.verdicts(bounds)
        for c in COEFFICIENTS:
            lines.append(f"| {c} | {bounds[c]:g} | {self.basis_max_pct[c]:.2f} / {self.basis_rms_pct[c]:.2f} | "
                         f"{self.mach_law_max_pct[c]:.2f} / {self.mach_law_rms_pct[c]:.2f} | "
                         f"{self.achieved_max_pct[c]:.2f} / {self.achieved_rms_pct[c]:.2f} | {why[c]} |")
        lines += ["", "Worst residuals of the fitted set (model - database, % of range):", ""]
        lines += ["| coefficient | sweep | Mach | alpha [deg] | beta [deg] | error [%] |", "|---|---|---:|---:|---:|---:|"]
        for c in COEFFICIENTS:
            for w in self.worst.get(c, []):
                lines.append(f"| {c} | {w['sweep']} | {w['mach']:.3f} | {w['alpha_deg']:.2f} | {w['beta_deg']:.2f} | "
                             f"{w['error_pct']:+.2f} |")
        return "\n".join(lines)

    def as_dict(self) -> dict:
        return {c: {"bound_pct": PAPER_BOUNDS_PCT[c],
                    "basis_limit_pct": {"max": round(self.basis_max_pct[c], 4), "rms": round(self.basis_rms_pct[c], 4)},
                    "mach_law_limit_pct": {"max": round(self.mach_law_max_pct[c], 4),
                                           "rms": round(self.mach_law_rms_pct[c], 4)},
                    "achieved_pct": {"max": round(self.achieved_max_pct[c], 4), "rms": round(self.achieved_rms_pct[c], 4)},
                    "verdict": self.verdicts()[c]}
                for c in COEFFICIENTS}


def _errors(pred: np.ndarray, C: np.ndarray, span: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    err = 100 * (pred - C) / span
    return np.max(np.abs(err), axis=0), np.sqrt(np.mean(err ** 2, axis=0))


def basis_limit_prediction(db: AeroDatabase, params: ParameterSet) -> np.ndarray:
    """The database's coefficients (rows x 6) as the free per-Mach fit of each coefficient's basis."""
    model = StructuredAeroModel(params)
    states = db.states()
    B = model.basis(states)
    C = db.coefficients()
    pred = np.empty_like(C)
    coef_of = np.array([COEFFICIENTS.index(t.coefficient) for t in params.catalog])
    mach = states.mach
    order = np.argsort(mach, kind="stable")
    breaks = np.flatnonzero(np.diff(mach[order]) > MACH_TOLERANCE) + 1
    for rows in np.split(order, breaks):
        for ci in range(len(COEFFICIENTS)):
            cols = np.flatnonzero(coef_of == ci)
            A = B[np.ix_(rows, cols)]
            used = np.any(A != 0.0, axis=0)
            if not used.any():
                pred[rows, ci] = 0.0
                continue
            a, *_ = np.linalg.lstsq(A[:, used], C[rows, ci], rcond=None)
            pred[rows, ci] = A[:, used] @ a
    return pred


def _mach_law_fit(db: AeroDatabase, params: ParameterSet, max_nfev: int) -> ParameterSet:
    """Every parameter of each coefficient's excited gains fitted jointly to all rows (from ``params``)."""
    B = StructuredAeroModel(params).basis(db.states())
    excited = np.any(B != 0.0, axis=0)
    states, C = db.states(), db.coefficients()
    rows = np.arange(len(db))
    out = params.copy()
    rng = np.random.default_rng(0)
    for c in COEFFICIENTS:
        names = []
        for gi, t in enumerate(params.catalog):
            if t.coefficient == c and excited[gi]:
                names += [f"{t.name}.F0", f"{t.name}.Fsup"] + [f"{t.name}.{p}" for p in SHAPES]
        if names:
            out = _fit_stage(out, states, C, rows, None, (c,), names, 1, rng, max_nfev=max_nfev)[0]
    return out


def model_limits(db: AeroDatabase, params: ParameterSet, max_nfev: int = 60, worst: int = 3) -> LimitReport:
    """The basis limit, the Mach-law limit and the achieved error of ``params`` on ``db``."""
    t0 = time.perf_counter()
    C = db.coefficients()
    span = np.maximum(np.ptp(C, axis=0), 1e-12)
    with threadpool_limits(limits=1, user_api="blas"):   # as the preflight fit: the same bits on any core count
        basis = _errors(basis_limit_prediction(db, params), C, span)
        law_params = _mach_law_fit(db, params, max_nfev)
    states = db.states()
    achieved_pred = StructuredAeroModel(params).coefficients(states).as_array()
    achieved = _errors(achieved_pred, C, span)
    law = _errors(StructuredAeroModel(law_params).coefficients(states).as_array(), C, span)
    # the joint fit starts from the fitted set: where its budget ends above it, the fitted set stands
    law = tuple(np.where(law[1] <= achieved[1], x, y) for x, y in zip(law, achieved))
    err = 100 * (achieved_pred - C) / span
    f = db.frame
    worst_rows = {}
    for ci, c in enumerate(COEFFICIENTS):
        idx = np.argsort(-np.abs(err[:, ci]), kind="stable")[:worst]
        worst_rows[c] = [{"sweep": str(f["sweep"].iloc[i]), "mach": float(f["mach"].iloc[i]),
                          "alpha_deg": float(np.degrees(f["alpha_rad"].iloc[i])),
                          "beta_deg": float(np.degrees(f["beta_rad"].iloc[i])), "error_pct": float(err[i, ci])}
                         for i in idx]

    def per(x):
        return dict(zip(COEFFICIENTS, map(float, x)))

    return LimitReport(per(basis[0]), per(basis[1]), per(law[0]), per(law[1]), per(achieved[0]), per(achieved[1]),
                       worst_rows, law_params, time.perf_counter() - t0)


def plot_residual_map(db: AeroDatabase, params: ParameterSet, bounds: dict[str, float] = PAPER_BOUNDS_PCT):
    """Per coefficient, the worst |model - database| over each (Mach, alpha) cell of the database
    (every sweep at that cell), in % of range; the colour scale ends at twice the paper's bound."""
    import matplotlib.pyplot as plt

    C = db.coefficients()
    span = np.maximum(np.ptp(C, axis=0), 1e-12)
    err = np.abs(100 * (StructuredAeroModel(params).coefficients(db.states()).as_array() - C) / span)
    mach = np.round(db.frame["mach"].to_numpy(), 6)
    alpha = np.round(np.degrees(db.frame["alpha_rad"].to_numpy()), 6)
    mu, au = np.unique(mach), np.unique(alpha)
    im, ia = np.searchsorted(mu, mach), np.searchsorted(au, alpha)
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True, sharey=True, constrained_layout=True)
    for ax, (ci, c) in zip(axes.ravel(), enumerate(COEFFICIENTS)):
        grid = np.full((au.size, mu.size), np.nan)
        np.fmax.at(grid, (ia, im), err[:, ci])
        mesh = ax.pcolormesh(mu, au, grid, shading="nearest", cmap="magma_r", vmin=0.0, vmax=2 * bounds[c])
        ax.set_title(f"{c}: worst {np.nanmax(grid):.2f} % (bound {bounds[c]:g} %)")
        fig.colorbar(mesh, ax=ax, label="|model - database| [% of range]")
    for ax in axes[-1]:
        ax.set_xlabel("Mach [-]")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"$\alpha$ [deg]")
    fig.suptitle("Where the fitted model misses the database (worst over the sweeps at each Mach, alpha)")
    return fig
