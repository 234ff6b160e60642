"""Which effect: fit each candidate, score it on held-out data, test it against the noise.

Each candidate's parameters are fitted by output error — the windowed replay's scaled residuals,
all channels at once — with scipy's bounded trust-region least squares on finite-difference
sensitivities, updated by Broyden's rank-one formula between accepted steps and carried from one
fold's solution to the next fold's start; the base parameters are held.

Scores are out-of-sample. With one flight and no split time the folds are interleaved time blocks
(``block_s``, alternating A/B across the whole segment): the candidate is fitted on A and predicts
B, then fitted on B and predicts A, so every regime and every event is in both folds. With a split
time the fit uses the data before it and the score the data after; with a second flight, the fit
uses the first and the score the second.

    score = 1 - J_heldout(candidate) / J_heldout(base),   J = sum of squared scaled residuals

and significance is a partial F test on the held-out residuals with the number of independent
samples reduced for their colour (N_eff = sum over runs of n (1 - rho) / (1 + rho), rho the lag-1
autocorrelation of the base residual), at level ``alpha`` divided by the number of candidates
(Bonferroni); a candidate must also be material — remove at least ``min_score`` (7 %) of the whole
held-out gap; or, for a sensor's error (which touches only its own channels: a vane bias one of
twelve), half of that and at least ``min_channel_score`` (50 %) of the gap of one of its channels —
and, whatever the share, it must remove from one channel it can change (a sensor's error: one of
its own) a held-out RMS of at least
:data:`NOISE_FLOOR_SIGMAS` (2) times its sensor noise (the absolute floor: on a clean flight the
whole gap is a few noise sigmas, and a share of it is less than the noise can hide); a hypothesis
of one axis (a gust, α̇ terms) is also material with 7 % of its axis's gap and
:data:`AXIS_FLOOR_SIGMAS` (3) sigma removed;
none of its parameters may sit at a physical bound (a hypothesis that needs a non-physical value is
taken as absorbing something else), unless that bound is zero, where part of the hypothesis is
simply absent (:func:`at_absent_bound`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import f as f_dist

from ..ident.output_error import AXIS_CHANNELS as OE_AXIS_CHANNELS
from .candidates import CANDIDATES, Candidate, Context
from .engine import Augmentation, GapReplay


class Problem:
    """One or more replays (flights) seen as one residual vector."""

    def __init__(self, engines: list[GapReplay]):
        self.engines = engines
        self.vehicle = engines[0].vehicle
        self.time = np.concatenate([e.row_time for e in engines])
        self.channel = np.concatenate([e.row_channel for e in engines])
        self.flight = np.concatenate([np.full(e.row_time.size, i) for i, e in enumerate(engines)])
        names = {c: i for i, c in enumerate(dict.fromkeys(self.channel))}
        self.run_id = np.concatenate([i * 100000 + e.row_window * 100 + np.array([names[c] for c in e.row_channel])
                                      for i, e in enumerate(engines)])
        self.scale = np.concatenate([e.row_scale for e in engines])
        self.measured = np.concatenate([e.meas_vector for e in engines])
        # each row's sensor noise (1 sigma, SI; vehicle.toml), for the materiality floor
        self.noise = np.concatenate([np.array([e.noise[c] for c in e.row_channel], float) for e in engines])
        self.evaluations = 0

    def residual(self, aug: Augmentation | None) -> np.ndarray:
        """Scaled residuals of the base models (each engine's) plus ``aug``."""
        self.evaluations += 1
        return np.concatenate([e.residual(aug) for e in self.engines])

    def set_base(self, aug: Augmentation) -> None:
        for e in self.engines:
            e.set_base(aug)
        self.scale = np.concatenate([e.row_scale for e in self.engines])

    def simulated(self, r: np.ndarray) -> np.ndarray:
        """Simulated channel values (SI) from a scaled residual vector."""
        return r * self.scale + self.measured

    def effective_samples(self, r: np.ndarray, rows: np.ndarray) -> float:
        """Independent samples among ``rows`` of residual ``r``, for its lag-1 colour."""
        n_eff = 0.0
        for rid in np.unique(self.run_id[rows]):
            x = r[rows & (self.run_id == rid)]
            if x.size < 4:
                n_eff += x.size
                continue
            x = x - x.mean()
            den = float(np.dot(x, x))
            rho = float(np.dot(x[1:], x[:-1]) / den) if den > 0 else 0.0
            rho = min(max(rho, 0.0), 0.995)
            n_eff += x.size * (1 - rho) / (1 + rho)
        return max(n_eff, 1.0)


@dataclass
class Folds:
    """Which rows each fit uses and which it predicts."""

    kind: str                       # "blocks", "split" or "flight"
    pairs: list[tuple[np.ndarray, np.ndarray]]
    description: str

    @property
    def heldout(self) -> np.ndarray:
        out = np.zeros_like(self.pairs[0][1])
        for _, test in self.pairs:
            out |= test
        return out


def make_folds(problem: Problem, segment: tuple[float, float], split_s: float | None = None,
               block_s: float = 1.0) -> Folds:
    if len(problem.engines) > 1:
        fit, test = problem.flight == 0, problem.flight == 1
        return Folds("flight", [(fit, test)], "fitted on the first flight, scored on the second")
    if split_s is not None:
        fit, test = problem.time < split_s, problem.time >= split_s
        return Folds("split", [(fit, test)], f"fitted before t = {split_s:g} s, scored after")
    a = np.floor((problem.time - segment[0]) / block_s).astype(int) % 2 == 0
    return Folds("blocks", [(a, ~a), (~a, a)],
                 f"2-fold cross-validation over interleaved {block_s:g}-s blocks")


@dataclass
class Fit:
    theta: np.ndarray
    residual: np.ndarray
    cost: float
    std: np.ndarray
    iterations: int
    converged: bool
    jacobian: np.ndarray | None = None   # d(residual, every row)/d(theta) of the varied parameters at ``theta``
    active: np.ndarray | None = None     # which parameters varied


#: scipy's xtol and ftol of a candidate's fit (relative changes of the step-scaled parameters and
#: of the cost that end it): enough to rank the candidates.
FIT_TOLERANCE = 1e-3
#: The tolerance and the iteration limit of the fit that polishes an accepted effect's parameters
#: (:func:`polish`): along a direction the cost hardly changes on (the alpha-dot gain of C_L on the
#: DTFT1 example), a fit ended at :data:`FIT_TOLERANCE` stops anywhere within about 1.4 sigma.
POLISH_TOLERANCE = 1e-6
POLISH_ITERATIONS = 30
#: How far a Broyden-updated Jacobian may mispredict the residual change of the step it is updated
#: on (|y - J s| / |y|) before the next Jacobian is taken by finite differences again.
BROYDEN_MISPREDICTION = 0.5


class _Scaled:
    """A candidate's residual in a fit's coordinates ``z``: theta = theta0 + z x step on the varied
    parameters (``active``), clipped to the bounds; each residual (one replay) computed once."""

    def __init__(self, problem: Problem, cand: Candidate, x0, lower, upper, active=None):
        self.problem, self.cand, self.lower, self.upper = problem, cand, lower, upper
        self.theta0 = np.clip(np.asarray(x0, float), lower, upper)
        self.act = np.ones(self.theta0.size, bool) if active is None else np.asarray(active, bool)
        self.step = cand.steps[self.act]
        self.lb = (lower[self.act] - self.theta0[self.act]) / self.step
        ub = (upper[self.act] - self.theta0[self.act]) / self.step
        self.ub = np.where(ub <= self.lb, self.lb + 1e-9, ub)
        # a start on a bound (a fold starting from the previous fold's solution there, a hold time
        # of zero) moves half a step inside: scipy's trust region starts as large as |z0|, and a
        # start at z = 0 made strictly feasible, |z0| ~ 1e-10, would never let the fit move
        inside = np.minimum(0.5, 0.5 * (self.ub - self.lb))
        self.z0 = np.clip(np.zeros(self.act.sum()), self.lb + inside, self.ub - inside)
        self._seen: dict[bytes, np.ndarray] = {}

    def theta(self, z) -> np.ndarray:
        th = self.theta0.copy()
        th[self.act] = np.clip(self.theta0[self.act] + z * self.step, self.lower[self.act], self.upper[self.act])
        return th

    def full(self, z) -> np.ndarray:
        key = np.asarray(z, float).tobytes()
        if key not in self._seen:
            self._seen[key] = self.problem.residual(self.cand.augmentation(self.theta(z), self.problem.vehicle))
        return self._seen[key]


class _Sensitivities:
    """The Jacobian of a fit's residual (every row) in the fit's scaled coordinates ``z``.

    By forward differences of one step unit (scipy's ``2-point`` with ``abs_step=1``: the step
    turned back at a bound) where there is no usable earlier Jacobian; after an accepted step, by
    Broyden's rank-one update from the step and the residual change the fit already computed,
    unless that Jacobian mispredicted the step's change by more than
    :data:`BROYDEN_MISPREDICTION`. Each replay costs a whole windowed simulation; a
    finite-difference Jacobian costs one per parameter, an update none.
    """

    def __init__(self, full, lb, ub, broyden: bool, z0=None, J0=None):
        self.full, self.lb, self.ub, self.broyden = full, lb, ub, broyden
        self.z = None if J0 is None else np.array(z0, float)
        self.J = None if J0 is None else np.array(J0, float)
        self.differenced = 0      # finite-difference Jacobians taken

    def _differences(self, z, f0):
        h = np.ones(z.size)          # one step unit forward; backward where that leaves the bounds
        lower, upper = z - self.lb, self.ub - z
        x = z + h
        fits = h <= np.maximum(lower, upper)
        h = np.where(((x < self.lb) | (x > self.ub)) & fits, -h, h)
        h = np.where(fits, h, np.where(upper >= lower, upper, -lower))
        h = (z + h) - z
        J = np.empty((f0.size, z.size))
        for j in range(z.size):
            zj = z.copy()
            zj[j] += h[j]
            J[:, j] = (self.full(zj) - f0) / h[j]
        self.differenced += 1
        return J

    def __call__(self, z):
        z = np.asarray(z, float)
        f = self.full(z)
        if self.J is not None and self.z is not None and np.array_equal(z, self.z):
            return self.J
        J = None
        if self.broyden and self.J is not None:
            s = z - self.z
            y = f - self.full(self.z)
            miss = y - self.J @ s
            ss = float(s @ s)
            if ss > 0 and np.linalg.norm(miss) <= BROYDEN_MISPREDICTION * np.linalg.norm(y):
                J = self.J + np.outer(miss, s) / ss
        if J is None:
            J = self._differences(z, f)
        self.z, self.J = z.copy(), J
        return J


def fit_candidate(problem: Problem, cand: Candidate, x0: np.ndarray,
                  rows: np.ndarray, lower: np.ndarray, upper: np.ndarray, max_iter: int = 5,
                  active: np.ndarray | None = None, broyden: bool = True,
                  start_jacobian: np.ndarray | None = None, scaled: "_Scaled | None" = None,
                  tolerance: float = FIT_TOLERANCE) -> Fit:
    """Output-error fit of the candidate's parameters on the scaled residuals of ``rows``.

    scipy's trust-region reflective least squares (bounded), in units of each parameter's
    finite-difference step (so that the Jacobian's columns are comparable); ``active`` selects the
    parameters that vary, the others stay at ``x0``. Sensitivities: :class:`_Sensitivities`
    (Broyden updates between finite-difference Jacobians; ``broyden=False``: a finite-difference
    Jacobian at every accepted step, scipy's own). ``start_jacobian``: the Jacobian at ``x0`` (all
    rows, per unit of the varied parameters), e.g. the previous fold's at its solution.
    ``scaled``: the :class:`_Scaled` residual of these ``x0`` and ``active`` with the replays it
    already ran (:func:`linear_reduction`'s), so that they are not run again. ``tolerance``: scipy's
    ``xtol`` and ``ftol``.
    """
    sc = scaled if scaled is not None else _Scaled(problem, cand, x0, lower, upper, active)
    step, full = sc.step, sc.full
    J0 = None if start_jacobian is None else np.asarray(start_jacobian, float) * step
    sens = _Sensitivities(full, sc.lb, sc.ub, broyden, sc.z0, J0)
    jac = (lambda z: sens(z)[rows]) if broyden else "2-point"
    sol = least_squares(lambda z: full(z)[rows], sc.z0, jac=jac, bounds=(sc.lb, sc.ub), method="trf", diff_step=1.0,
                        x_scale=1.0, max_nfev=max_iter + 1, xtol=tolerance, ftol=tolerance)
    theta = sc.theta(sol.x)
    r = full(sol.x)
    cost = float(np.sum(r[rows] ** 2))
    A = sol.jac / step
    n = int(rows.sum())
    n_eff = problem.effective_samples(r, rows)
    std_act = np.sqrt(np.clip(np.diag(np.linalg.pinv(A.T @ A)), 0, None) * cost / max(n - sc.act.sum(), 1) * n / n_eff)
    std = np.zeros(theta.size)
    std[sc.act] = std_act
    at_solution = broyden and sens.z is not None and np.array_equal(sens.z, np.asarray(sol.x, float))
    return Fit(theta, r, cost, std, int(sol.nfev), bool(sol.status > 0),
               sens.J / step if at_solution else None, sc.act)


def _best_start(problem, cand, ctx, rows, lower, upper) -> np.ndarray:
    """The candidate's starting point: of its alternatives — and of its fold solutions from the
    round where it fitted best (``ctx.earlier``: a second effect retried against a new base starts
    where it was found, not only from its grid) — the best once its amplitudes are fitted (a
    candidate without amplitudes: its first start, or an earlier solution that fits better)."""
    grid = [np.clip(x, lower, upper) for x in cand.starts(ctx)]
    earlier = [np.clip(np.asarray(x, float), lower, upper) for x in getattr(ctx, "earlier", {}).get(cand.name, ())]
    mask = cand.linear_mask
    if not mask.any():
        if not earlier:
            return grid[0]
        cost = lambda x: float(np.sum(problem.residual(cand.augmentation(x, problem.vehicle))[rows] ** 2))  # noqa: E731
        return min([grid[0], *earlier], key=cost)
    starts = grid + earlier
    if len(starts) == 1:
        return starts[0]
    if mask.sum() == 1:  # one amplitude: its best value at each start by projection (one replay each)
        j = int(np.flatnonzero(mask)[0])
        r0 = problem.residual(None)[rows]
        best, best_gain = starts[0], 0.0
        for x in starts:
            x1 = x.copy()
            x1[j] = cand.steps[j]
            d = (problem.residual(cand.augmentation(x1, problem.vehicle))[rows] - r0) / cand.steps[j]
            dd = float(d @ d)
            if dd <= 0:
                continue
            a = float(np.clip(-(d @ r0) / dd, lower[j], upper[j]))
            gain = -(2 * a * float(d @ r0) + a * a * dd)
            if gain > best_gain:
                best, best_gain = x.copy(), gain
                best[j] = a
        return best
    fits = [fit_candidate(problem, cand, x, rows, lower, upper, max_iter=1, active=mask) for x in starts]
    return min(fits, key=lambda f: f.cost).theta


@dataclass
class Score:
    """One candidate's fitted values, held-out score and significance."""

    name: str
    acts_on: str
    parameters: dict[str, float] = field(default_factory=dict)
    std: dict[str, float] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    score: float = 0.0               # share of the held-out cost removed
    f_statistic: float = 0.0
    p_value: float = 1.0
    significant: bool = False
    heldout_cost: float = float("nan")
    base_cost: float = float("nan")
    n_effective: float = float("nan")
    fold_parameters: list[dict[str, float]] = field(default_factory=list)
    heldout_residual: np.ndarray | None = field(default=None, repr=False)
    heldout_simulated: np.ndarray | None = field(default=None, repr=False)
    evaluations: int = 0
    seconds: float = 0.0
    at_bound: list[str] = field(default_factory=list)   # fitted at a physical bound: not credible
    channel_scores: dict[str, float] = field(default_factory=dict)  # share of each channel's held-out gap removed
    rank_score: float = 0.0      # share removed on the channels the hypothesis can change
    removed_sigmas: dict[str, float] = field(default_factory=dict)  # held-out RMS removed per channel / its sensor noise
    axis_score: float | None = None  # share removed of the held-out gap of its one axis's channels (one-axis hypotheses)
    note: str = ""               # why it was not fitted (the flight cannot show it)

    def as_dict(self) -> dict:
        return {"effect": self.name, "acts_on": self.acts_on, "score": _f(self.score),
                "rank_score": _f(self.rank_score),
                "axis_score": None if self.axis_score is None else _f(self.axis_score),
                "significant": bool(self.significant), "p_value": _f(self.p_value),
                "f_statistic": _f(self.f_statistic), "n_effective": _f(self.n_effective),
                "parameters": {k: _f(v) for k, v in self.parameters.items()},
                "std": {k: _f(v) for k, v in self.std.items()}, "units": dict(self.units),
                "fold_parameters": [{k: _f(v) for k, v in d.items()} for d in self.fold_parameters],
                "at_bound": list(self.at_bound),
                "channel_scores": {k: _f(v) for k, v in self.channel_scores.items()},
                "removed_sigmas": {k: _f(v) for k, v in self.removed_sigmas.items()}, "evaluations": self.evaluations,
                "seconds": round(self.seconds, 3), "note": self.note}


def _f(x) -> float | None:
    x = float(x)
    return x if np.isfinite(x) else None


#: Blocks of held-out time over which two candidates' score difference is resampled [s]: longer
#: than the residuals' correlation (a replay's residual is coloured over a fraction of a second).
SEPARATION_BLOCK_S = 1.0
#: Two candidates are told apart when the better one's held-out score leads by more than this
#: many standard errors of the difference.
SEPARATION_SIGMAS = 2.0


def score_difference(time_s: np.ndarray, held: np.ndarray, r_base: np.ndarray, a: Score, b: Score,
                     block_s: float = SEPARATION_BLOCK_S) -> tuple[float, float]:
    """Held-out score of ``a`` minus that of ``b``, and its standard error.

    The difference is the ratio (J_b - J_a) / J0 of sums over the held-out rows; its error comes
    from the spread of both sums' totals over blocks of ``block_s`` of held-out time (each
    channel's rows of a block together), treated as independent, by the linearised ratio
    estimator (numerator and J0 vary together from block to block)."""
    J0 = float(np.sum(r_base[held] ** 2))
    if J0 <= 0 or a.heldout_residual is None or b.heldout_residual is None:
        return 0.0, float("inf")
    d = b.heldout_residual[held] ** 2 - a.heldout_residual[held] ** 2
    t = time_s[held]
    block = np.floor((t - t.min()) / block_s).astype(int)
    present = np.bincount(block) > 0
    num = np.bincount(block, weights=d)[present]
    den = np.bincount(block, weights=r_base[held] ** 2)[present]
    B = num.size
    D = float(num.sum()) / J0
    if B < 2:
        return D, float("inf")
    return D, float(np.sqrt(B / (B - 1) * np.sum((num - D * den) ** 2))) / J0


def _axes(name: str) -> tuple[str, ...]:
    """The axes a library hypothesis acts on (both for a name outside the library)."""
    c = CANDIDATES.get(name)
    return c.axes if c is not None else ("longitudinal", "lateral")


def inseparable(time_s: np.ndarray, held: np.ndarray, r_base: np.ndarray, ranked: list[Score],
                sigmas: float = SEPARATION_SIGMAS) -> list[dict]:
    """The significant candidates the held-out data cannot tell from the first of ``ranked``
    (its score lead within ``sigmas`` standard errors), the first included: each with its score
    difference to the first and that difference's standard error. Empty when nothing is
    significant. A candidate that acts on none of the first's axes (a lateral model error beside a
    pitch effect) explains another part of the gap, not the same one: it is not an alternative."""
    if not ranked or not ranked[0].significant:
        return []
    best = ranked[0]
    out = [{"effect": best.name, "score": best.score, "lead": 0.0, "lead_se": 0.0}]
    for s in ranked[1:]:
        if not s.significant or not set(_axes(s.name)) & set(_axes(best.name)):
            continue
        D, se = score_difference(time_s, held, r_base, best, s)
        if D <= sigmas * se:
            out.append({"effect": s.name, "score": s.score, "lead": D, "lead_se": se})
    return out


def partial_f(J0: float, J1: float, p: int, n_eff: float) -> tuple[float, float]:
    """Partial F statistic and p-value of ``p`` added parameters lowering the cost from J0 to J1
    over ``n_eff`` independent samples (0, 1 when it does not lower it)."""
    if J1 < J0 and n_eff > p + 1 and J1 > 0:
        F = ((J0 - J1) / p) / (J1 / (n_eff - p))
        return float(F), float(f_dist.sf(F, p, n_eff - p))
    return 0.0, 1.0


#: A candidate whose start (its amplitudes fitted) and the best step of its linearisation there
#: together remove less than this share of the base model's cost on the first fold's rows is not
#: fitted further (its score is taken as 0): a hypothesis must remove 7 % of the held-out gap (a
#: sensor's, 3.5 % and half of one of its channels') to count, and a fit of p parameters to noise
#: alone removes about p / N_eff.
EARLY_EXIT_SHARE = 0.01
#: The absolute materiality floor: a candidate must remove, from at least one channel it can change
#: (a sensor's error: its own), a held-out RMS of this many times that channel's sensor noise
#: (vehicle.toml). The share rule alone (``min_score``) lets a clean flight, whose whole gap is a
#: few noise sigmas, alarm on a fit that removes less than the noise can hide. Measured (seed 0
#: suite, 2026-12-21): the right answers remove 5.6-726 sigma from their best channel; alpha-dot
#: aerodynamics on a 12-s window 2.5 sigma (p 3e-56); the seed-21 DTFT1 null's transonic_break false
#: alarm 3.3 sigma — so no floor tells that false alarm from a real effect, and this one is low
#: enough to keep every effect found.
NOISE_FLOOR_SIGMAS = 2.0
AXIS_FLOOR_SIGMAS = 3.0
#: The channels of each axis: a hypothesis that acts on one axis only (:attr:`Candidate.axes`) is
#: also material when it removes ``min_score`` of the held-out gap of its axis's channels, as a
#: sensor's error is on its own channels — a gust cannot remove the part of the gap the lateral
#: model leaves — and removes :data:`AXIS_FLOOR_SIGMAS` of noise from one of them. On the scaled
#: residuals the two axes share the gap about evenly, so this halves the share a one-axis
#: hypothesis needs, and the floor is raised to keep the nulls quiet: measured on the seed-0
#: suite (2026-12-22), on the DTFT1 nulls in turbulence, in calm air and with no GPS and a late
#: start, the one-axis hypotheses that reach 7 % of their axis's gap remove at most 2.0 sigma (on
#: the null with a trim change, a speed drift and open lateral loops, flow separation reached
#: 12.8 % of the longitudinal gap and 8.0 sigma with parameters at their bounds: not significant);
#: the 1-cosine gust on the ramp gust's flight 4.7 sigma (7.2 % of the longitudinal gap, 3.7 % of
#: the whole), on the 1-cosine one 5.9.
#: (Output error's axis channels, with the air data and heading the replay also compares.)
AXIS_CHANNELS = {"longitudinal": OE_AXIS_CHANNELS["longitudinal"] + ("mach", "h_m"),
                 "lateral": OE_AXIS_CHANNELS["lateral"] + ("psi_rad",)}


def linear_reduction(problem: Problem, cand: Candidate, theta: np.ndarray, rows: np.ndarray,
                     lower: np.ndarray, upper: np.ndarray) -> tuple[float, np.ndarray, _Scaled]:
    """The cost on ``rows`` the candidate's linearisation at ``theta`` predicts at its best (the
    residual at ``theta`` less its part in the span of the sensitivities), those sensitivities
    (every row, per unit of each parameter) and the residual with its replays, for the fit that
    follows."""
    sc = _Scaled(problem, cand, theta, lower, upper)
    J = _Sensitivities(sc.full, sc.lb, sc.ub, broyden=False)(sc.z0)
    r = sc.full(sc.z0)[rows]
    A = J[rows]
    coef, *_ = np.linalg.lstsq(A, -r, rcond=None)
    return float(np.sum((r + A @ coef) ** 2)), J / sc.step, sc


def score_candidate(problem: Problem, cand: Candidate, r_base: np.ndarray,
                    folds: Folds, ctx: Context, segment: tuple[float, float], n_tests: int,
                    alpha: float = 0.01, min_score: float = 0.07, min_channel_score: float = 0.5,
                    max_iter: int = 6, early_exit: bool = True, tolerance: float = FIT_TOLERANCE,
                    fold_starts: list[np.ndarray] | None = None, active: np.ndarray | None = None) -> Score:
    """Fit ``cand`` on each fold, predict the held-out rows, and test the improvement (a candidate
    the flight cannot excite is not fitted: it scores 0, not significant, with the reason; nor, with
    ``early_exit``, one whose start and the best step of its linearisation there remove less than
    :data:`EARLY_EXIT_SHARE` of the first fold's gap). ``fold_starts``: each fold's starting point
    (e.g. an earlier score's fold solutions; else the candidate's best start, then the previous
    fold's solution); ``tolerance``, ``active``: the fits' (:func:`fit_candidate`)."""
    import time

    if cand.excited is not None and (why := cand.excited(cand, ctx)):
        return Score(cand.name, cand.acts_on, heldout_residual=r_base.copy(), note=why)
    t_start = time.perf_counter()
    ev0 = problem.evaluations
    lower, upper = cand.bounds(cand, ctx) if cand.bounds is not None else (cand.lower.copy(), cand.upper.copy())
    held = folds.heldout
    r_held = r_base.copy()
    fold_fits = []
    start = scaled = None
    for k, (fit_rows, test_rows) in enumerate(folds.pairs):
        carried = fold_fits[-1].jacobian if fold_fits and fold_fits[-1].active.all() else None
        if fold_starts is not None:
            start = np.clip(np.asarray(fold_starts[k], float), lower, upper)
            carried = carried if k and np.array_equal(start, fold_fits[-1].theta) else None
        elif start is None:
            start = _best_start(problem, cand, ctx, fit_rows, lower, upper)
            if early_exit:
                predicted, carried, scaled = linear_reduction(problem, cand, start, fit_rows, lower, upper)
                j0 = float(np.sum(r_base[fit_rows] ** 2))
                removed = j0 - predicted   # by the start (its amplitudes fitted) and the linearisation's best step
                if j0 > 0 and removed < EARLY_EXIT_SHARE * j0:
                    return Score(cand.name, cand.acts_on, heldout_residual=r_base.copy(),
                                 evaluations=problem.evaluations - ev0, seconds=time.perf_counter() - t_start,
                                 note=f"not fitted: its start and the best linearised step remove {100 * removed / j0:.2g} % "
                                      f"of the gap (< {100 * EARLY_EXIT_SHARE:g} %)")
        fit = fit_candidate(problem, cand, start, fit_rows, lower, upper, max_iter, start_jacobian=carried,
                            scaled=scaled, tolerance=tolerance, active=active)
        scaled = None
        fold_fits.append(fit)
        r_held[test_rows] = fit.residual[test_rows]
        start = fit.theta
    # the reported values: the folds' mean, their 1 sigma widened to the folds' spread
    thetas = np.array([f.theta for f in fold_fits])
    theta = thetas.mean(axis=0)
    spread = 0.5 * np.ptp(thetas, axis=0) if len(fold_fits) > 1 else np.zeros(theta.size)
    std = np.maximum(np.sqrt(np.mean([f.std ** 2 for f in fold_fits], axis=0) / len(fold_fits)), spread)
    J0 = float(np.sum(r_base[held] ** 2))
    J1 = float(np.sum(r_held[held] ** 2))
    n_eff = problem.effective_samples(r_base, held)
    p = len(cand.names)
    score = 1.0 - J1 / J0 if J0 > 0 else 0.0
    F, pv = partial_f(J0, J1, p, n_eff)
    span = upper - lower
    pinned = [n for n, x, lo, hi, w in zip(cand.names, theta, lower, upper, span)
              if np.isfinite(w) and w < 1e8 and (x - lo < 0.005 * w or hi - x < 0.005 * w)
              and not (lo < 0 < hi and x == 0) and not at_absent_bound(x, lo, hi, w)]
    channel_scores, removed_sigmas = {}, {}
    for c in dict.fromkeys(problem.channel):
        sel = held & (problem.channel == c)
        j0 = float(np.sum(r_base[sel] ** 2))
        channel_scores[c] = 1.0 - float(np.sum(r_held[sel] ** 2)) / j0 if j0 > 0 else 0.0
        removed_sigmas[c] = removed_in_noise(r_base[sel], r_held[sel], problem.scale[sel], problem.noise[sel])
    own = [channel_scores[c] for c in cand.sensor_channels if c in channel_scores]
    audible = [removed_sigmas[c] for c in (cand.sensor_channels or removed_sigmas) if c in removed_sigmas]
    axis_score = None
    if not cand.sensor_channels and len(cand.axes) == 1:
        sel = held & np.isin(problem.channel, AXIS_CHANNELS[cand.axes[0]])
        j0a = float(np.sum(r_base[sel] ** 2))
        axis_score = 1.0 - float(np.sum(r_held[sel] ** 2)) / j0a if j0a > 0 else 0.0
    material = is_material(score, axis_score, max(own, default=None), max(audible, default=0.0),
                           min_score, min_channel_score)
    significant = bool(pv < alpha / max(n_tests, 1) and material and not pinned)
    # the ranking key: the share of the held-out gap removed on the channels the hypothesis can
    # change (all of them, but for a sensor's error: its own)
    if cand.sensor_channels:
        sel = held & np.isin(problem.channel, list(cand.sensor_channels))
        j0c = float(np.sum(r_base[sel] ** 2))
        rank = 1.0 - float(np.sum(r_held[sel] ** 2)) / j0c if j0c > 0 else 0.0
    else:
        rank = score
    return Score(cand.name, cand.acts_on, dict(zip(cand.names, theta.tolist())),
                 dict(zip(cand.names, std.tolist())), {q.name: q.unit for q in cand.parameters},
                 score, float(F), pv, significant, J1, J0, n_eff,
                 [dict(zip(cand.names, f.theta.tolist())) for f in fold_fits], r_held, None,
                 problem.evaluations - ev0, time.perf_counter() - t_start, pinned, channel_scores, rank,
                 removed_sigmas=removed_sigmas, axis_score=axis_score)


def is_material(score: float, axis_score: float | None, own_channel_score: float | None, loudest_sigmas: float,
                min_score: float = 0.07, min_channel_score: float = 0.5) -> bool:
    """The materiality rule (module docstring): ``score`` the share of the whole held-out gap
    removed; ``axis_score`` of its one axis's channels (None for a hypothesis of both axes or a
    sensor's error); ``own_channel_score`` the best share of a sensor's own channel (None for
    any other hypothesis); ``loudest_sigmas`` the most noise sigmas removed from a channel it can
    change."""
    by_share = score >= min_score or (own_channel_score is not None and score >= 0.5 * min_score
                                      and own_channel_score >= min_channel_score)
    by_axis = axis_score is not None and axis_score >= min_score
    return bool((by_share and loudest_sigmas >= NOISE_FLOOR_SIGMAS) or (by_axis and loudest_sigmas >= AXIS_FLOOR_SIGMAS))


def removed_in_noise(r0: np.ndarray, r1: np.ndarray, scale: np.ndarray, noise: np.ndarray) -> float:
    """The RMS a fit removes from one channel's held-out residual (scaled rows ``r0`` before,
    ``r1`` after, ``scale`` back to SI), in units of the channel's sensor noise ``noise``:
    sqrt(mean(e0^2) - mean(e1^2)) / sigma, 0 when it removes nothing (and when the noise is not
    known: inf)."""
    if r0.size == 0:
        return 0.0
    removed = float(np.mean((r0 * scale) ** 2) - np.mean((r1 * scale) ** 2))
    sigma = float(np.sqrt(np.mean(noise ** 2)))
    if removed <= 0:
        return 0.0
    return float(np.sqrt(removed) / sigma) if sigma > 0 else float("inf")


def at_absent_bound(x: float, lo: float, hi: float, width: float) -> bool:
    """Whether ``x`` sits at a bound of zero: that part of the hypothesis is absent (an actuator
    lag with no transport delay, a first-order lag alone), a value the physics allows, not one it
    forbids — unlike a gain or a time constant driven against the end of its plausible range."""
    return (lo == 0.0 and x - lo < 0.005 * width) or (hi == 0.0 and hi - x < 0.005 * width)


def polish(problem: Problem, cand: Candidate, score: Score, *args) -> Score:
    """``score``'s candidate with its amplitudes (:attr:`Candidate.linear`; the shape parameters
    held) refitted on every fold from its fold solutions to :data:`POLISH_TOLERANCE`, and scored
    again (``args``: :func:`score_candidate`'s after ``cand``): the values reported for an accepted
    effect. The effect is linear in its amplitudes, so their fit converges in a few steps; a
    candidate without amplitudes is returned as scored. The ranking is that of the looser fits."""
    active = cand.linear_mask
    if not score.fold_parameters or not active.any():
        return score
    starts = [np.array([d[n] for n in cand.names]) for d in score.fold_parameters]
    out = score_candidate(problem, cand, *args, max_iter=POLISH_ITERATIONS, early_exit=False,
                          tolerance=POLISH_TOLERANCE, fold_starts=starts, active=active)
    for name, held in zip(cand.names, ~active):   # a held parameter keeps the looser fits' sigma
        if held:
            out.std[name] = score.std[name]
    out.evaluations += score.evaluations
    out.seconds += score.seconds
    return out
