"""Model commands: ``aerosim model`` (characteristic functions), ``aerosim xml`` (a validated JSBSim
aircraft file) and ``aerosim simulate`` (an open-loop JSBSim run from surface histories)."""

from __future__ import annotations

from pathlib import Path

from .common import AerosimError, add_aircraft, add_out, count, finite, positive, resolve


def cmd_model(args) -> dict:
    """Characteristic functions of a parameter set against Mach, with 1-sigma bands."""
    import numpy as np
    import pandas as pd

    from ..aero import StructuredAeroModel
    from ..fileio import atomic_write_text
    from ..params import ParameterSet
    from ..report import MAIN_GAINS, plot_characteristic_functions, save_figure
    from ..vehicle import Vehicle

    aircraft, params_path = resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    model = StructuredAeroModel(params)
    GAIN_NAMES = params.gain_names  # noqa: N806
    GAIN_INDEX = {n: i for i, n in enumerate(GAIN_NAMES)}  # noqa: N806
    from ..mach import VALID_MACH_RANGE

    lo, hi = VALID_MACH_RANGE
    if not lo <= args.mach_min < args.mach_max <= hi:
        raise AerosimError(f"--mach-min {args.mach_min:g} --mach-max {args.mach_max:g}: need "
                           f"{lo:g} <= min < max <= {hi:g} (Eq. 16's range of validity)")
    mach = np.linspace(args.mach_min, args.mach_max, args.points)
    gains = model.gains(mach)
    sigma = model.gain_uncertainty(mach)
    out = args.out
    frame = pd.DataFrame(gains, columns=list(GAIN_NAMES))
    frame.insert(0, "mach", mach)
    atomic_write_text(out / "gains.csv", frame.to_csv(index=False, float_format="%.10g"))
    fig = plot_characteristic_functions(mach, [(params.name or params_path.name, gains, sigma)],
                                        MAIN_GAINS, GAIN_INDEX)
    save_figure(fig, out / "characteristic_functions.png")
    cla = gains[:, GAIN_INDEX["CL.F_uw"]]
    cma = gains[:, GAIN_INDEX["Cm.F_uw"]]
    return {
        "command": "model", "vehicle": vehicle.name, "params": str(params_path),
        "n_gains": len(GAIN_NAMES), "n_parameters": int(params.values.size),
        "n_free": int(params.free.sum()),
        "CL_alpha_per_rad_at_mach_0.3": float(np.interp(0.3, mach, cla)),
        "mach_of_max_CL_alpha": float(mach[np.argmax(cla)]),
        "Cm_alpha_per_rad_at_mach_0.6": float(np.interp(0.6, mach, cma)),
        "Cm_alpha_per_rad_at_mach_1.2": float(np.interp(1.2, mach, cma)),
        "outputs": ["gains.csv", "characteristic_functions.png", "summary.json"],
    }


def cmd_xml(args) -> dict:
    """Generate a validated JSBSim aircraft file of the structured model (analytic, tabulated or callback)."""
    from ..jsbsim.build import write_aircraft
    from ..params import ParameterSet
    from ..vehicle import Vehicle

    aircraft, params_path = resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    built = write_aircraft(vehicle, params, args.mode, args.out, tol=args.tol)
    summary = {"command": "xml", "vehicle": vehicle.name, "params": str(params_path)}
    summary.update(built.summary())
    summary["outputs"] = [built.path.name, "summary.json"]
    return summary


def cmd_simulate(args) -> dict:
    """Open-loop JSBSim run driven by prescribed surface (and optional external-force) histories."""
    import numpy as np

    from ..aero import StructuredAeroModel
    from ..flightdata import CHANNELS, IC_ORDER, FlightData, read_initial_conditions
    from ..jsbsim.build import write_aircraft
    from ..jsbsim.simulator import EXTERNAL_INPUTS, Simulator
    from ..params import ParameterSet
    from ..report import plot_time_histories, save_figure
    from ..vehicle import Vehicle

    aircraft, params_path = resolve(args)
    vehicle = Vehicle.load(aircraft)
    params = ParameterSet.load(params_path)
    inputs = FlightData.read_csv(args.inputs)
    frame = inputs.frame
    surf_cols = [s.channel for s in vehicle.surfaces]
    known = set(CHANNELS) | set(surf_cols) | set(EXTERNAL_INPUTS)
    unknown = [c for c in frame.columns if c not in known]
    if unknown:
        raise AerosimError(f"{args.inputs}: unknown column(s) {', '.join(unknown)}; surfaces are "
                           f"{', '.join(surf_cols)}, external inputs {', '.join(EXTERNAL_INPUTS)}, "
                           f"other columns must be canonical channels")
    if not any(c in frame.columns for c in surf_cols):
        raise AerosimError(f"{args.inputs}: no surface column; expected any of {', '.join(surf_cols)}")
    if args.ic is not None:
        initial = read_initial_conditions(args.ic)
    else:
        initial = {k: float(frame[k].iloc[0]) for k in IC_ORDER if k in frame.columns}
        missing = [k for k in ("h_m", "alpha_rad", "theta_rad") if k not in initial]
        if missing or not ({"mach", "tas_m_s"} & set(initial)):
            raise AerosimError(f"{args.inputs}: no --ic file and the first row lacks "
                               f"{', '.join(missing or ['mach or tas_m_s'])}; give --ic FILE")
    t0 = float(frame["time_s"].iloc[0])
    t_end = args.t_end if args.t_end is not None else float(frame["time_s"].iloc[-1]) - t0
    surfaces = frame[["time_s"] + [c for c in surf_cols if c in frame.columns]].copy()
    surfaces["time_s"] -= t0
    ext_cols = [c for c in EXTERNAL_INPUTS if c in frame.columns]
    external = None
    if ext_cols:
        external = frame[["time_s"] + ext_cols].copy()
        external["time_s"] -= t0
    built = write_aircraft(vehicle, params, args.mode, args.out / "jsbsim", tol=args.tol)
    model = StructuredAeroModel(params) if args.mode == "callback" else None
    sim = Simulator(built.path, vehicle, model=model, dt=args.dt, check_load=False)
    import time as _time

    start = _time.perf_counter()
    result = sim.run(initial, t_end, surfaces, surface_input=args.surface_input, external=external)
    run_s = _time.perf_counter() - start
    data = result.data.frame.copy()
    data["time_s"] += t0
    FlightData(data, result.data.meta).to_csv(args.out / "simulation.csv")
    series = [("simulated", data)]
    measured = [c for c in ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad",
                            "theta_rad", "mach", "h_m") if c in frame.columns]
    rms = {}
    if measured:
        series.append(("input file", frame))
        for c in measured:
            ref = np.interp(data["time_s"], frame["time_s"], frame[c])
            rms[f"rms_{c}"] = float(np.sqrt(np.mean((data[c].to_numpy() - ref) ** 2)))
    title = (f"{vehicle.name}: open-loop JSBSim run ({args.mode}), inputs {Path(args.inputs).name}")
    save_figure(plot_time_histories(series, title), args.out / "time_histories.png")
    last = data.iloc[-1]
    summary = {
        "command": "simulate", "vehicle": vehicle.name, "params": str(params_path),
        "inputs": str(args.inputs), "mode": args.mode, "coupling": result.coupling,
        "surface_input": args.surface_input, "dt_s": result.dt_s, "steps": result.steps,
        "stop_reason": result.stop_reason, "duration_s": float(last["time_s"] - t0),
        "steps_per_s": result.steps / run_s if run_s > 0 else None,
        "final_h_m": float(last["h_m"]), "final_mach": float(last["mach"]),
        "final_alpha_deg": float(np.degrees(last["alpha_rad"])),
        "max_abs_alpha_deg": float(np.degrees(np.max(np.abs(data["alpha_rad"])))),
        "max_abs_beta_deg": float(np.degrees(np.max(np.abs(data["beta_rad"])))),
        "aircraft_file": str(built.path),
        "max_rel_coeff_error": built.report.max_rel_coeff_error if built.report else None,
        **rms,
        "outputs": ["simulation.csv", "time_histories.png", "jsbsim/", "summary.json"],
    }
    return summary


def _add_mode(p) -> None:
    p.add_argument("--mode", choices=("analytic", "tabulated", "callback"), default="analytic",
                   help="aerodynamics in JSBSim: Eq. 16 written out, Mach tables, or fed from Python")
    p.add_argument("--tol", type=positive, default=1e-4,
                   help="tabulated mode: table error bound relative to each gain's max (default 1e-4)")


def register(sub) -> None:
    p = sub.add_parser("model", help="characteristic functions of a parameter set vs Mach",
                       description=cmd_model.__doc__)
    add_aircraft(p)
    p.add_argument("--mach-min", type=finite, default=0.0, help="lowest Mach (default 0)")
    p.add_argument("--mach-max", type=finite, default=2.0, help="highest Mach (default 2, at most 3)")
    p.add_argument("--points", type=count(2), default=401, help="Mach points (default 401)")
    add_out(p)
    p.set_defaults(func=cmd_model, command="model")

    p = sub.add_parser("xml", help="generate a validated JSBSim aircraft file", description=cmd_xml.__doc__)
    add_aircraft(p)
    _add_mode(p)
    add_out(p, "output folder (gets <name>.xml)")
    p.set_defaults(func=cmd_xml, command="xml")

    p = sub.add_parser("simulate", help="open-loop JSBSim run from surface time histories",
                       description=cmd_simulate.__doc__)
    add_aircraft(p)
    _add_mode(p)
    p.add_argument("--inputs", type=Path, required=True,
                   help="CSV with time_s and <surface>_rad columns (optional fx_n..mz_nm external inputs)")
    p.add_argument("--ic", type=Path, default=None,
                   help="initial conditions (TOML/JSON of canonical channels); default: the "
                        "first row of --inputs")
    p.add_argument("--surface-input", choices=("position", "command"), default="position",
                   help="the surface columns are positions (actuators switched off) or commands")
    p.add_argument("--dt", type=positive, default=0.005, help="integration step [s] (default 0.005)")
    p.add_argument("--t-end", type=positive, default=None, help="duration [s] (default: the inputs' span)")
    add_out(p)
    p.set_defaults(func=cmd_simulate, command="simulate")
