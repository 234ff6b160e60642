"""Python-callback coupling: the numpy model feeds JSBSim's coefficients each step, with zero lag.

JSBSim has no callback hook; Python acts only between ``run()`` calls. A callback-mode aircraft
reads its six coefficients from the properties ``aerosim/coeff/<C>``. Fed naively (read the state
after ``run()``, set, run again) they act one step late. The zero-lag scheme
(../shared/notes/jsbsim.md) is used instead:

1. ``run()`` integrates to t_{k+1} (with the derivatives evaluated at x_k, as in the XML path) and
   evaluates forces with stale coefficients;
2. Python computes C(x_{k+1}) from the state JSBSim just computed (Mach, alpha, beta, the
   non-dimensional rates and the pseudo-controls of the pre-functions) and sets it;
3. ``suspend_integration(); run(); resume_integration()`` re-evaluates the forces at x_{k+1}
   without integrating, so the accelerations that the next step integrates are the right ones.
   The flight-control channel is switched off for that re-run (``aerosim/fcs-execute = 0``) so the
   actuators do not advance twice in one step.

Property nodes are resolved once and written with ``set_double_value`` (no name lookups per step).
Before the first step, :meth:`CallbackCoupling.seed` alternates "set coefficients" and
``run_ic()`` a few times, since alpha-dot and the integrator history depend on them.
"""

from __future__ import annotations

from ..aero import StructuredAeroModel
from ..catalog import COEFFICIENTS
from ..errors import JSBSimError
from .units import FT
from .xmlwriter import COEFF_PROPS, CONTROL_PROPS, FCS_EXECUTE_PROP, STATE_PROPS, surface_pos_prop


class CallbackCoupling:
    """Feeds a callback-mode aircraft from a :class:`StructuredAeroModel` with the zero-lag scheme."""

    seed_passes = 6

    def __init__(self, fdm, node, model: StructuredAeroModel):
        self.fdm = fdm
        self.model = model
        self._coeff = [node(COEFF_PROPS[c]) for c in COEFFICIENTS]
        self._inputs = [node("velocities/mach"), node("aero/alpha-rad"), node("aero/beta-rad"),
                        node(STATE_PROPS["phat"]), node(STATE_PROPS["qhat"]), node(STATE_PROPS["rhat"]),
                        node(STATE_PROPS["adothat"]), node(STATE_PROPS["bdothat"]),
                        node(CONTROL_PROPS["de"]), node(CONTROL_PROPS["da"]), node(CONTROL_PROPS["dr"])]
        #: the additional inputs' surface positions (vehicle.toml [inputs]), in the model's order
        self._extra = [node(surface_pos_prop(k)) for k in getattr(model, "inputs", ())]
        #: the true airspeed, for a model with a speed term (V / V_ref - 1)
        self._vt = node("velocities/vt-fps") if getattr(model, "needs_airspeed", False) else None
        self._fcs = node(FCS_EXECUTE_PROP)
        self._rates = (node("aero/alphadot-rad_sec"), node("aero/betadot-rad_sec"))
        #: alpha-dot and beta-dot [rad/s] the coefficients of the last step used. The re-run
        #: recomputes JSBSim's from the stale accelerations, so the recorder takes these instead.
        self.alphadot_betadot = (0.0, 0.0)

    def _feed(self) -> None:
        self.alphadot_betadot = (self._rates[0].get_double_value(), self._rates[1].get_double_value())
        if self._extra or self._vt is not None:
            kw = {"inputs": tuple(n.get_double_value() for n in self._extra)}
            if self._vt is not None:
                kw["tas_m_s"] = self._vt.get_double_value() * FT
            values = self.model.coefficients_one(*(n.get_double_value() for n in self._inputs), **kw)
        else:
            values = self.model.coefficients_one(*(n.get_double_value() for n in self._inputs))
        for n, v in zip(self._coeff, values):
            n.set_double_value(v)

    def seed(self, passes: int | None = None) -> None:
        """Initial-condition passes: ``run_ic`` then coefficients, repeated, then a re-evaluation.

        Each ``run_ic`` computes alpha-dot from the accelerations of the pass before and fills the
        integrator history; repeating it converges both to the fixed point the XML path reaches
        with the same number of plain ``run_ic`` passes.
        """
        for _ in range(passes or self.seed_passes):
            if not self.fdm.run_ic():
                raise JSBSimError("JSBSim run_ic failed")
            self._feed()
        self._rerun()

    def _rerun(self) -> None:
        fcs_on = self._fcs.get_double_value()
        self._fcs.set_double_value(0.0)
        self.fdm.suspend_integration()
        self.fdm.run()
        self.fdm.resume_integration()
        self._fcs.set_double_value(fcs_on)

    def step(self) -> bool:
        """One zero-lag step: integrate, compute C at the new state, re-evaluate the forces."""
        ok = self.fdm.run()
        self._feed()
        self._rerun()
        return ok
