"""The truth's aerodynamics: the structured model of the truth parameters plus the aero effects.

:class:`TruthAero` has the per-step interface of :meth:`StructuredAeroModel.coefficients_one`, so
the callback coupling of :mod:`aerosim.jsbsim.callback` feeds JSBSim with it. Effects with a state
(the wake lag, the separation point) advance when JSBSim's simulation time advances, so the coupling's repeated
evaluations within one step (initial-condition passes, the zero-lag re-run) do not advance them.
"""

from __future__ import annotations

import math

from ..aero import StructuredAeroModel
from ..params import ParameterSet
from .effects import EffectSet

_CD, _CS, _CL, _Cl, _Cm, _Cn = range(6)


class TruthAero:
    """Truth coefficients (C_D, C_S, C_L, C_l, C_m, C_n) at one state, effects included."""

    def __init__(self, params: ParameterSet, effects: EffectSet, length_m: float):
        self.model = StructuredAeroModel(params)
        self.effects = effects
        self.length_m = float(length_m)
        self._time = self._vt = None
        self._t_last = None
        self._alpha_lag = None
        self.unsteady = effects.get("unsteady")
        self.lagged = effects.get("unsteady_lagged")
        self._rate_lag = None
        self.wake = effects.get("wake_lag")
        self.indicial = effects.get("indicial_lag")
        self._indicial_lags = None
        self.brk = effects.get("transonic_break")
        if "flow_separation" in effects and "flow_separation_erf" in effects:
            from ..errors import AerosimError

            raise AerosimError("flow_separation and flow_separation_erf are two forms of one effect: give one")
        self.sep = effects.get("flow_separation") or effects.get("flow_separation_erf")
        self._sep_erf = "flow_separation_erf" in effects
        self._x_sep = self._t_sep = None
        self.skewed = effects.get("transonic_skewed")
        sat = effects.get("control_nonlinearity")
        self.sat_rad = math.radians(sat["saturation_deg"]) if sat else None
        knee = effects.get("control_knee")
        self.knee = (math.radians(knee["knee_deg"]), knee["slope_beyond"]) if knee else None

    def bind(self, get_node) -> None:
        """Give the model JSBSim's clock and airspeed (for the wake lag's time constant)."""
        self._time = get_node("simulation/sim-time-sec")
        self._vt = get_node("velocities/vt-fps")

    def reset(self) -> None:
        self._indicial_lags = None
        self._rate_lag = None
        self._t_last = None
        self._alpha_lag = None
        self._x_sep = self._t_sep = None

    @property
    def inputs(self) -> tuple[str, ...]:
        """The additional inputs the truth reads (the callback feeds their surface positions)."""
        return self.model.inputs

    @property
    def needs_airspeed(self) -> bool:
        return self.model.needs_airspeed

    def coefficients_one(self, mach, alpha, beta=0.0, p_hat=0.0, q_hat=0.0, r_hat=0.0,
                         alphadot_hat=0.0, betadot_hat=0.0, de=0.0, da=0.0, dr=0.0, inputs=(), tas_m_s=math.nan):
        if self.sat_rad is not None:
            s = self.sat_rad
            de, da, dr = s * math.tanh(de / s), s * math.tanh(da / s), s * math.tanh(dr / s)
        if self.knee is not None:
            de, da, dr = (control_knee(d, *self.knee) for d in (de, da, dr))
        args = (p_hat, q_hat, r_hat, alphadot_hat, betadot_hat, de, da, dr)
        c = list(self.model.coefficients_one(mach, alpha, beta, *args, inputs=inputs, tas_m_s=tas_m_s))
        # a share of C_L's and C_m's alpha-dependence follows an alpha with a history
        for effect, history in ((self.wake, self._lagged_alpha), (self.indicial, self._indicial_alpha)):
            if effect is not None:
                late = self.model.coefficients_one(mach, history(alpha), beta, *args, inputs=inputs, tas_m_s=tas_m_s)
                c[_CL] += effect["fraction"] * (late[_CL] - c[_CL])
                c[_Cm] += effect["fraction"] * (late[_Cm] - c[_Cm])
        if self.unsteady is not None:
            u = self.unsteady
            c[_Cm] += u["cm_alphadot"] * alphadot_hat
            c[_CL] += u["cl_alphadot"] * alphadot_hat
            c[_Cn] += u["cn_betadot"] * betadot_hat
            c[_CS] += u["cs_betadot"] * betadot_hat
        if self.lagged is not None:
            u = self.lagged
            a_lag, b_lag = self._lagged_rates(alphadot_hat, betadot_hat)
            c[_Cm] += u["cm_alphadot"] * a_lag
            c[_CL] += u["cl_alphadot"] * a_lag
            c[_Cn] += u["cn_betadot"] * b_lag
            c[_CS] += u["cs_betadot"] * b_lag
        if self.sep is not None:
            x = self._separation(alpha, alphadot_hat)
            attached_alpha_part = c[_CL] - self.model.coefficients_one(mach, 0.0, beta, *args, inputs=inputs, tas_m_s=tas_m_s)[_CL]
            kirchhoff = ((1.0 + math.sqrt(x)) / 2.0) ** 2
            c[_CL] += (kirchhoff - 1.0) * attached_alpha_part
            c[_Cm] += self.sep["dcm"] * (1.0 - x)
            c[_CD] += self.sep["dcd"] * (1.0 - x)
        if self.brk is not None:
            b = self.brk
            bump = math.exp(-(((mach - b["mach"]) / b["width"]) ** 2))
            c[_Cm] += b["dcm_dalpha"] * bump * alpha
            c[_CL] += b["dcl_dalpha"] * bump * alpha
        if self.skewed is not None:
            b = self.skewed
            bump = skewed_break(mach, b["mach_onset"], b["rise"], b["decay"])
            c[_Cm] += b["dcm_dalpha"] * bump * alpha
            c[_CL] += b["dcl_dalpha"] * bump * alpha
        return tuple(c)

    def _separation(self, alpha: float, alphadot_hat: float) -> float:
        """The separation point x (1 attached, 0 separated): tau1 dx/dt + x = x0(alpha - tau2 alpha-dot),
        with tau1 the rising or the falling time constant (in L/V) as the flow separates or reattaches."""
        s = self.sep
        # alphadot_hat = alpha-dot L/V, so tau2 alpha-dot = delay_lengths * alphadot_hat
        a_eff = alpha - s["delay_lengths"] * alphadot_hat
        if self._sep_erf:   # (flow_separation_erf: an error-function characteristic, one time constant)
            x0 = 0.5 * math.erfc((math.degrees(a_eff) - s["alpha_break_deg"]) / (math.sqrt(2.0) * s["spread_deg"]))
        else:
            x0 = 0.5 * (1.0 - math.tanh(s["steepness_per_deg"] * (math.degrees(a_eff) - s["alpha_break_deg"])))
        t = self._time.get_double_value() if self._time is not None else 0.0
        if self._x_sep is None:
            self._x_sep, self._t_sep = x0, t
            return x0
        if t > self._t_sep:
            v = max(self._vt.get_double_value() * 0.3048, 1.0) if self._vt is not None else 100.0
            lengths = (s["tau_lengths"] if self._sep_erf else
                       s["tau_rise_lengths"] if x0 < self._x_sep else s["tau_fall_lengths"])
            tau = lengths * self.length_m / v
            self._x_sep += (x0 - self._x_sep) * (1.0 - math.exp(-(t - self._t_sep) / tau))
            self._t_sep = t
        return min(max(self._x_sep, 0.0), 1.0)

    def _indicial_alpha(self, alpha: float) -> float:
        """The effective alpha of Wagner's indicial response (Jones' two exponentials):
        (1 - a1 - a2) alpha + a1 lag1(alpha) + a2 lag2(alpha), each lag first order with its time
        constant in vehicle lengths travelled; advanced when the simulation time advances."""
        e = self.indicial
        t = self._time.get_double_value() if self._time is not None else 0.0
        if self._indicial_lags is None:
            self._indicial_lags = [alpha, alpha, t, alpha]       # lag1, lag2, time, previous alpha
        _, _, t_last, prev = self._indicial_lags
        if t > t_last:
            v = max(self._vt.get_double_value() * 0.3048, 1.0) if self._vt is not None else 100.0
            for i, key in ((0, "lengths1"), (1, "lengths2")):
                tau = e[key] * self.length_m / v
                self._indicial_lags[i] += (prev - self._indicial_lags[i]) * (1.0 - math.exp(-(t - t_last) / tau))
            self._indicial_lags[2] = t
        self._indicial_lags[3] = alpha
        lag1, lag2 = self._indicial_lags[0], self._indicial_lags[1]
        return (1.0 - e["a1"] - e["a2"]) * alpha + e["a1"] * lag1 + e["a2"] * lag2

    def _lagged_rates(self, alphadot_hat: float, betadot_hat: float) -> tuple[float, float]:
        """alpha-dot L/V and beta-dot L/V through the second-order lag of ``unsteady_lagged``,
        x'' = omega^2 (u - x) - 2 zeta omega x' (semi-implicit Euler over each advance of the
        simulation time, in substeps of at most 1 ms); starts at rest at the first rates."""
        e = self.lagged
        t = self._time.get_double_value() if self._time is not None else 0.0
        u = (alphadot_hat, betadot_hat)
        if self._rate_lag is None:
            self._rate_lag = [list(u), [0.0, 0.0], t, list(u)]      # x, x', time, previous input
            return u
        x, xd, t_last, prev = self._rate_lag
        if t > t_last:
            w, z = e["omega_rad_s"], e["zeta"]
            n = max(1, int(math.ceil((t - t_last) / 1e-3)))
            h = (t - t_last) / n
            for _ in range(n):
                for i in (0, 1):
                    xd[i] += h * (w * w * (prev[i] - x[i]) - 2.0 * z * w * xd[i])
                    x[i] += h * xd[i]
            self._rate_lag[2] = t
        self._rate_lag[3] = list(u)
        return x[0], x[1]

    def _lagged_alpha(self, alpha: float) -> float:
        t = self._time.get_double_value() if self._time is not None else 0.0
        if self._alpha_lag is None:
            self._alpha_lag, self._t_last = alpha, t
            self._alpha_prev = alpha
            return alpha
        if t > self._t_last:
            v = max(self._vt.get_double_value() * 0.3048, 1.0) if self._vt is not None else 100.0
            tau = self.wake["lag_lengths"] * self.length_m / v
            k = 1.0 - math.exp(-(t - self._t_last) / tau)
            self._alpha_lag += (self._alpha_prev - self._alpha_lag) * k
            self._t_last = t
        self._alpha_prev = alpha
        return self._alpha_lag


def control_knee(d: float, knee: float, slope_beyond: float) -> float:
    """The ``control_knee`` effect's effective pseudo-control [rad]: ``d`` up to ``knee`` in
    magnitude, then ``slope_beyond`` per radian beyond it."""
    m = abs(d)
    return math.copysign(m if m <= knee else knee + slope_beyond * (m - knee), d)


def skewed_break(mach: float, onset: float, rise: float, decay: float) -> float:
    """The ``transonic_skewed`` effect's shape in Mach (0 to 1): nothing below ``onset``, a
    half-cosine rise to 1 at ``onset + rise``, an exponential recovery of e-folding ``decay``."""
    x = mach - onset
    if x <= 0.0:
        return 0.0
    if x < rise:
        return 0.5 * (1.0 - math.cos(math.pi * x / rise))
    return math.exp(-(x - rise) / decay)
