"""Physical effects the truth vehicle can have and a model may lack, by name, with parameters.

Each effect has a primary parameter (what ``--effect NAME=VALUE`` sets) and others with defaults;
``aerosim world effects`` lists them. Where the physics allows, the truth is richer than the
simplest formula a model would use (a second-order actuator with rate limit and delay rather
than a pure delay; a wake lag as a first-order filter of alpha with a speed-dependent time
constant; a transonic break localised in Mach and growing with alpha).

Categories and where they act:

* ``aero``        — added to the truth's coefficients in :class:`aerosim.world.aero.TruthAero`;
* ``actuator``    — the surface actuators (:mod:`aerosim.world.actuators`) and the linkage
  between what the position sensors measure and what the flow sees;
* ``air_data``    — the alpha/beta vanes (:mod:`aerosim.world.sensors`);
* ``vehicle``     — the truth's mass properties (the model keeps vehicle.toml's);
* ``environment`` — wind, gusts, turbulence (JSBSim's winds model);
* ``event``       — an external force localised in time (:mod:`aerosim.jsbsim` external load);

Effects whose description begins "another form of an in-library effect" are a physically different
form of an effect the candidate library has a hypothesis for (the benchmark's misspecified group);
* ``structure``, ``sensor`` — what the IMU reads (:mod:`aerosim.world.sensors`): a structural mode,
  a gyro range. These two and ``surface_float`` (elevons floating under their hinge moments) have no
  hypothesis in :mod:`aerosim.gap.candidates` on purpose: the diagnosis's right answer for them is
  "unexplained".
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import AerosimError


@dataclass(frozen=True)
class Parameter:
    default: float
    unit: str
    description: str


@dataclass(frozen=True)
class Effect:
    """A named effect: category, primary parameter, parameters with defaults, description."""

    name: str
    category: str
    primary: str
    parameters: dict[str, Parameter]
    description: str

    def resolve(self, overrides: dict[str, float] | None = None) -> dict[str, float]:
        values = {k: p.default for k, p in self.parameters.items()}
        for k, v in (overrides or {}).items():
            if k not in values:
                raise AerosimError(f"{'hardship' if self.category == 'hardship' else 'effect'} {self.name!r} "
                                   f"has no parameter {k!r}; parameters are {', '.join(values) or 'none'}")
            values[k] = float(v)
        return values


def _p(default, unit, description):
    return Parameter(float(default), unit, description)


EFFECTS: dict[str, Effect] = {e.name: e for e in (
    Effect("unsteady", "aero", "cm_alphadot", {
        "cm_alphadot": _p(-6.0, "1", "added dCm/d(alphadot L/V)"),
        "cl_alphadot": _p(3.0, "1", "added dCL/d(alphadot L/V)"),
        "cn_betadot": _p(0.3, "1", "added dCn/d(betadot L/V)"),
        "cs_betadot": _p(-0.5, "1", "added dCS/d(betadot L/V)")},
        "unsteady alpha-dot and beta-dot aerodynamics beyond the model's (Eq. 25 terms)"),
    Effect("wake_lag", "aero", "lag_lengths", {
        "lag_lengths": _p(4.0, "L/V", "time constant of the lagged alpha, in vehicle lengths travelled"),
        "fraction": _p(0.5, "1", "share of the static alpha-dependence of CL and Cm that lags")},
        "history of motion: part of C_L and C_m follows a first-order lag of alpha (wake, vortices)"),
    Effect("indicial_lag", "aero", "fraction", {
        "fraction": _p(0.6, "1", "share of the static alpha-dependence of CL and Cm that builds up indicially"),
        "a1": _p(0.165, "1", "weight of the slow exponential (Jones' approximation of Wagner's function)"),
        "lengths1": _p(11.0, "L/V", "its time constant, in vehicle lengths travelled"),
        "a2": _p(0.335, "1", "weight of the fast exponential"),
        "lengths2": _p(1.7, "L/V", "its time constant")},
        "another form of an in-library effect: the lift and pitching moment build up after an alpha change "
        "as Wagner's indicial function (two exponentials, Jones), not as one lag or alpha-dot terms"),
    Effect("unsteady_lagged", "aero", "cm_alphadot", {
        "cm_alphadot": _p(-6.0, "1", "dCm/d(alphadot L/V) once built up"),
        "cl_alphadot": _p(3.0, "1", "dCL/d(alphadot L/V) once built up"),
        "cn_betadot": _p(0.3, "1", "dCn/d(betadot L/V) once built up"),
        "cs_betadot": _p(-0.5, "1", "dCS/d(betadot L/V) once built up"),
        "omega_rad_s": _p(6.0, "rad/s", "natural frequency of the second-order lag the rates pass through"),
        "zeta": _p(0.7, "1", "its damping ratio")},
        "another form of an in-library effect: the alpha-dot and beta-dot aerodynamics build up through a "
        "second-order lag of the rates, not at once"),
    Effect("transonic_break", "aero", "dcm_dalpha", {
        "dcm_dalpha": _p(-0.4, "1/rad", "peak change of the pitching-moment slope"),
        "dcl_dalpha": _p(-1.0, "1/rad", "peak change of the lift slope"),
        "mach": _p(0.97, "-", "Mach of the break"),
        "width": _p(0.04, "-", "half-width in Mach (Gaussian)")},
        "a local transonic break in C_m and C_L, narrower than Eq. 16's shapes can follow"),
    Effect("transonic_skewed", "aero", "dcm_dalpha", {
        "dcm_dalpha": _p(-0.25, "1/rad", "peak change of the pitching-moment slope"),
        "dcl_dalpha": _p(-0.6, "1/rad", "peak change of the lift slope"),
        "mach_onset": _p(0.93, "-", "Mach where the break begins (drag divergence)"),
        "rise": _p(0.04, "-", "Mach from the onset to the peak (a half-cosine rise)"),
        "decay": _p(0.06, "-", "Mach e-folding of the recovery after the peak (exponential)")},
        "another form of an in-library effect: a transonic break that rises from its onset to a peak and "
        "recovers slowly beyond it (skewed in Mach), not a symmetric Gaussian bump"),
    Effect("flow_separation", "aero", "alpha_break_deg", {
        "alpha_break_deg": _p(11.0, "deg", "alpha of half-separated flow (break point of the static characteristic)"),
        "steepness_per_deg": _p(0.35, "1/deg", "steepness a1 of x0 = (1 - tanh(a1 (alpha - alpha*))) / 2"),
        "tau_rise_lengths": _p(12.0, "L/V", "separation time constant while the flow separates (alpha rising)"),
        "tau_fall_lengths": _p(30.0, "L/V", "time constant while it reattaches (alpha falling): slower"),
        "delay_lengths": _p(6.0, "L/V", "quasi-steady delay tau2: x0 is evaluated at alpha - tau2 alpha-dot"),
        "dcm": _p(-0.025, "1", "pitching-moment change of fully separated flow (pitch break)"),
        "dcd": _p(0.06, "1", "drag increase of fully separated flow")},
        "flow separation with stall hysteresis: Kirchhoff lift with a separation point x following its "
        "static characteristic through first-order dynamics (Goman-Khrabrov / Fischenberg), rise and "
        "fall at different rates"),
    Effect("flow_separation_erf", "aero", "alpha_break_deg", {
        "alpha_break_deg": _p(11.0, "deg", "alpha of half-separated flow"),
        "spread_deg": _p(2.5, "deg", "spread of the local stall angles: x0 = erfc((alpha - alpha*) / (sqrt(2) spread)) / 2"),
        "tau_lengths": _p(18.0, "L/V", "one time constant, separating and reattaching alike"),
        "delay_lengths": _p(6.0, "L/V", "quasi-steady delay tau2: x0 is evaluated at alpha - tau2 alpha-dot"),
        "dcm": _p(-0.025, "1", "pitching-moment change of fully separated flow"),
        "dcd": _p(0.06, "1", "drag increase of fully separated flow")},
        "another form of an in-library effect: Kirchhoff lift with a separation point whose static "
        "characteristic is an error function (a Gaussian spread of local stall angles), not a tanh, "
        "following it with one time constant (no faster separation than reattachment)"),
    Effect("control_nonlinearity", "aero", "saturation_deg", {
        "saturation_deg": _p(10.0, "deg", "deflection scale of the effectiveness loss, s tanh(d/s)")},
        "control effectiveness saturating with deflection (separation on the surfaces)"),
    Effect("control_knee", "aero", "knee_deg", {
        "knee_deg": _p(0.3, "deg", "pseudo-control deflection beyond which the effectiveness falls"),
        "slope_beyond": _p(0.85, "1", "effectiveness beyond the knee, per unit of the linear one")},
        "another form of an in-library effect: full control effectiveness up to a knee deflection and less "
        "beyond it (piecewise linear, flow separating on the surface), not a smooth s tanh(d/s)"),
    Effect("actuator", "actuator", "delay_s", {
        "delay_s": _p(0.04, "s", "transport delay of the surface commands"),
        "omega_rad_s": _p(22.0, "rad/s", "natural frequency (nominal: 2/tau = 40)"),
        "zeta": _p(0.55, "1", "damping ratio (nominal: 1)"),
        "rate_limit_deg_s": _p(60.0, "deg/s", "rate limit (nominal: vehicle.toml)")},
        "slower, underdamped, delayed and more rate-limited surfaces than vehicle.toml says "
        "(behind the position sensors: invisible to a replay driven by the measured positions)"),
    Effect("surface_lag", "actuator", "delay_s", {
        "delay_s": _p(0.05, "s", "transport delay from the measured (ram) position to the effective deflection"),
        "tau_s": _p(0.03, "s", "first-order lag after the delay (linkage compliance, flow over the surface)")},
        "the aerodynamically effective deflection lags the position the sensors on the actuator rams "
        "measure"),
    Effect("surface_backlash", "actuator", "free_play_deg", {
        "free_play_deg": _p(0.3, "deg", "free play of the linkage (its full width)"),
        "omega_rad_s": _p(35.0, "rad/s", "natural frequency of the compliant linkage after the free play"),
        "zeta": _p(0.5, "1", "its damping ratio")},
        "another form of an in-library effect: the effective deflection follows the measured (ram) position "
        "through free play and a second-order linkage, not a delay and a first-order lag"),
    Effect("air_data", "air_data", "alpha_bias_deg", {
        "alpha_bias_deg": _p(0.6, "deg", "alpha vane bias"),
        "alpha_scale": _p(1.06, "1", "alpha vane scale factor (upwash)"),
        "beta_bias_deg": _p(0.3, "deg", "beta vane bias"),
        "beta_scale": _p(1.03, "1", "beta vane scale factor (sidewash)"),
        "delay_s": _p(0.06, "s", "pneumatic/processing delay of the air data")},
        "air-data errors: alpha/beta bias, upwash scale factor, time delay"),
    Effect("vane_dynamics", "air_data", "omega_rad_s", {
        "omega_rad_s": _p(15.0, "rad/s", "natural frequency of the vanes (inertia against the flow's spring)"),
        "zeta": _p(0.45, "1", "their damping ratio"),
        "upwash_deg_per_cl": _p(1.5, "deg", "upwash at the alpha vane per unit of the lift coefficient"),
        "beta_scale": _p(1.03, "1", "beta vane scale factor (sidewash)")},
        "another form of an in-library effect: alpha and beta vanes with second-order dynamics and an upwash "
        "that follows the lift, not a bias, a scale factor and a pure delay"),
    Effect("cg_offset", "vehicle", "dx_m", {
        "dx_m": _p(0.10, "m", "true CG aft of vehicle.toml's (structural x)"),
        "dz_m": _p(0.0, "m", "true CG above vehicle.toml's (structural z)")},
        "the true CG is not where the mass properties say"),
    Effect("cg_slosh", "vehicle", "slosh_fraction", {
        "slosh_fraction": _p(0.08, "1", "share of the mass that is liquid ballast free to slosh fore and aft"),
        "freq_hz": _p(0.5, "Hz", "slosh frequency (the liquid's pendulum mode)"),
        "zeta": _p(0.15, "1", "its damping ratio (baffles)"),
        "dx_m": _p(0.10, "m", "true CG aft of vehicle.toml's with the liquid at rest")},
        "another form of an in-library effect: a CG that moves in flight, the liquid ballast sloshing forward "
        "as the drag decelerates the vehicle, on top of a static offset, not one fixed offset"),
    Effect("mass_error", "vehicle", "ratio", {
        "ratio": _p(1.04, "1", "true mass / nominal (the inertias scale with it)")},
        "the true mass and inertias differ from the nominal ones"),
    Effect("wind", "environment", "speed_m_s", {
        "speed_m_s": _p(25.0, "m/s", "horizontal wind speed at 20 km"),
        "from_deg": _p(270.0, "deg", "direction the wind blows from (0 = north)"),
        "speed_8km_m_s": _p(8.0, "m/s", "wind speed at 8 km (linear in altitude between)")},
        "a horizontal wind, steady in time, sheared with altitude"),
    Effect("wind_jet", "environment", "speed_m_s", {
        "speed_m_s": _p(25.0, "m/s", "peak wind speed of the jet layer"),
        "altitude_m": _p(17000.0, "m", "altitude of the jet's core"),
        "width_m": _p(2000.0, "m", "half-width of the layer (Gaussian in altitude)"),
        "from_deg": _p(270.0, "deg", "direction the wind blows from (0 = north)"),
        "background_m_s": _p(5.0, "m/s", "wind speed far from the layer")},
        "another form of an in-library effect: a wind layer peaked at one altitude (a jet), not a wind "
        "changing linearly with altitude"),
    Effect("gust", "environment", "amplitude_m_s", {
        "amplitude_m_s": _p(6.0, "m/s", "peak vertical gust (positive down)"),
        "start_s": _p(25.0, "s", "start time"),
        "length_s": _p(1.5, "s", "duration of the 1-cosine gust")},
        "a discrete 1-cosine vertical gust"),
    Effect("gust_ramp", "environment", "amplitude_m_s", {
        "amplitude_m_s": _p(6.0, "m/s", "vertical gust held between the ramps (positive down)"),
        "start_s": _p(25.0, "s", "start of the rise"),
        "rise_s": _p(0.3, "s", "duration of the linear rise and of the fall"),
        "hold_s": _p(1.2, "s", "duration at the full amplitude")},
        "another form of an in-library effect: a ramp-and-hold (trapezoidal) vertical gust, not a 1-cosine"),
    Effect("turbulence", "environment", "severity", {
        "severity": _p(3.0, "-", "JSBSim MIL-F-8785C severity index (1 light ... 7 extreme)"),
        "wind20ft_m_s": _p(8.0, "m/s", "wind speed at 20 ft for the low-altitude model")},
        "continuous turbulence from JSBSim's winds model"),
    Effect("structural_mode", "structure", "slope_per_rad", {
        "slope_per_rad": _p(0.15, "rad/rad", "static slope of the fuselage at the IMU per radian of symmetric "
                            "elevon, at the reference dynamic pressure (the mode's forcing)"),
        "freq_hz": _p(6.0, "Hz", "natural frequency of the first bending mode"),
        "zeta": _p(0.03, "1", "its damping ratio"),
        "dz_per_slope_m": _p(0.3, "m", "vertical displacement at the IMU per unit slope (the mode shape)"),
        "qbar_ref_pa": _p(20000.0, "Pa", "dynamic pressure the slope is given at (the load scales with it)")},
        "out of the candidate library: a lightly damped fuselage bending mode excited by the elevons, "
        "seen by the IMU as pitch rate and vertical acceleration (the flight path does not feel it)"),
    Effect("gyro_saturation", "sensor", "limit_deg_s", {
        "limit_deg_s": _p(2.5, "deg/s", "range of the rate gyros: readings beyond it are clipped")},
        "out of the candidate library: rate gyros whose range the manoeuvre exceeds"),
    Effect("surface_float", "actuator", "per_deflection", {
        "per_deflection": _p(0.15, "1", "effectiveness the compliant elevon linkages lose at the reference "
                             "dynamic pressure (hinge moment from the deflection)"),
        "per_alpha_rad": _p(0.05, "rad/rad", "float of the elevons per radian of alpha at the reference dynamic "
                            "pressure (hinge moment from the angle of attack)"),
        "qbar_ref_pa": _p(20000.0, "Pa", "dynamic pressure the two are given at (they scale with it)")},
        "out of the candidate library: elevons floating on compliant linkages under their hinge moments, "
        "delta_eff = delta - (qbar / qbar_ref) (k_d delta + k_a alpha), behind the position sensors"),
    Effect("parachute", "event", "force_n", {
        "force_n": _p(6000.0, "N", "peak pull along -x body (aft)"),
        "start_s": _p(41.0, "s", "start of the pull"),
        "duration_s": _p(1.2, "s", "duration at peak"),
        "ramp_s": _p(0.15, "s", "rise and fall time")},
        "an event-localised external pull, like a parachute deploying early"),
    Effect("drogue_snatch", "event", "force_n", {
        "force_n": _p(5000.0, "N", "steady drag of the inflated drogue"),
        "start_s": _p(41.0, "s", "line stretch: the canopy begins to inflate"),
        "inflation_s": _p(0.25, "s", "inflation time (the force grows with the square of time)"),
        "snatch": _p(1.8, "1", "opening-shock peak over the steady drag"),
        "decay_s": _p(0.2, "s", "time constant of the shock's decay to the steady drag"),
        "duration_s": _p(1.2, "s", "time from line stretch to the cut"),
        "arm_m": _p(3.0, "m", "attachment point aft of the CG")},
        "another form of an in-library effect: a drogue opening (inflation, opening shock, steady drag, cut) "
        "pulling against the airflow from a point aft of the CG, not a body-axis force pulse"),
)}


def parse_effect(text: str, registry: dict[str, Effect] | None = None, what: str = "effect") -> tuple[str, dict[str, float]]:
    """``NAME`` or ``NAME=VALUE`` (the primary parameter) or ``NAME:param=value,param=value``
    (``registry``: :data:`EFFECTS`, or another table of the same kind, e.g. the hardships)."""
    registry = EFFECTS if registry is None else registry
    text = text.strip()
    name, sep, rest = text.partition(":")
    overrides: dict[str, float] = {}
    if not sep:
        name, eq, value = text.partition("=")
        if eq:
            rest = f"{registry[name].primary}={value}" if name in registry else ""
    if name not in registry:
        raise AerosimError(f"unknown {what} {name!r}; {what}s are {', '.join(registry)}")
    for item in filter(None, (s.strip() for s in rest.split(","))):
        key, eq, value = item.partition("=")
        if not eq:
            raise AerosimError(f"{what} {text!r}: expected param=value, got {item!r}")
        try:
            overrides[key.strip()] = float(value)
        except ValueError:
            raise AerosimError(f"{what} {text!r}: {key.strip()} = {value!r} is not a number") from None
    registry[name].resolve(overrides)  # checks the parameter names
    return name, overrides


@dataclass
class EffectSet:
    """Effects active in one flight, with resolved parameters (a subclass names another table of
    the same kind: ``registry``, ``what``)."""

    active: dict[str, dict[str, float]] = field(default_factory=dict)
    registry = EFFECTS
    what = "effect"

    @classmethod
    def from_specs(cls, specs) -> "EffectSet":
        out = cls()
        for spec in specs or ():
            name, overrides = parse_effect(spec, cls.registry, cls.what) if isinstance(spec, str) else spec
            if name in out.active:
                raise AerosimError(f"{cls.what} {name!r} given twice")
            out.active[name] = cls.registry[name].resolve(overrides)
        return out

    def get(self, name: str) -> dict[str, float] | None:
        return self.active.get(name)

    def __contains__(self, name: str) -> bool:
        return name in self.active

    def as_dict(self) -> dict:
        return {k: dict(v) for k, v in self.active.items()}
