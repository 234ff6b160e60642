"""The synthetic world's commands: ``aerosim world adb``, ``aerosim world fly``, ``aerosim world effects``."""

from __future__ import annotations


from .common import add_aircraft, add_out, count, resolve


def cmd_world_adb(args) -> dict:
    """Write the synthetic stand-in of the preflight aerodynamic database (aerosim.world)."""
    from ..vehicle import Vehicle
    from ..world.adb_standin import README, build_database

    aircraft, _ = resolve(args)
    vehicle = Vehicle.load(aircraft)
    db = build_database(vehicle)
    db.save(args.out, README)
    return {"command": "world adb", "vehicle": vehicle.name, "rows": len(db),
            "sweeps": {k: int((db.frame["sweep"] == k).sum()) for k in db.sweep_names},
            "outputs": ["adb.csv", "adb.json", "README.md", "summary.json"]}


def cmd_world_fly(args) -> dict:
    """Fly a synthetic DTFT flight: measured channels, public metadata, and the truth apart."""
    import numpy as np

    from ..report import plot_time_histories, save_figure
    from ..world import fly

    aircraft, _ = resolve(args)
    flight = fly(args.scenario, effects=args.effect or (), seed=args.seed, aircraft_dir=aircraft,
                 noise=not args.no_noise, hardships=args.hardship or ())
    flight.write(args.out)
    m = flight.measured.frame
    t = m["time_s"].to_numpy()
    panels = (("alpha_rad", r"$\alpha$ [deg]", 180 / np.pi), ("mach", "Mach [-]", 1.0),
              ("h_m", "h [km]", 1e-3), ("q_rad_s", "q [deg/s]", 180 / np.pi),
              ("theta_rad", r"$\theta$ [deg]", 180 / np.pi), ("az_m_s2", "$a_z$ [m/s$^2$]", 1.0),
              ("beta_rad", r"$\beta$ [deg]", 180 / np.pi), ("phi_rad", r"$\phi$ [deg]", 180 / np.pi),
              ("elevon_left_rad", "left elevon [deg]", 180 / np.pi))
    effects = ", ".join(args.effect) if args.effect else "none"
    hard = f"; hardships: {', '.join(args.hardship)}" if args.hardship else ""
    save_figure(plot_time_histories([("measured", m)], f"synthetic {args.scenario.upper()} flight "
                                    f"(seed {args.seed}, effects: {effects}{hard})", panels), args.out / "flight.png")
    window = (t >= 20) & (t <= 38)
    return {
        "command": "world fly", "scenario": args.scenario, "seed": args.seed, "effects": flight.truth["effects"],
        "hardships": flight.meta["hardships"], "rows": len(m), "duration_s": float(t[-1]), "rate_hz": flight.meta["rate_hz"],
        "mach_at_17s": float(np.interp(17.0, t, m["mach"])),
        "peak_mach_before_40s": float(m["mach"][t < 40].max()),
        "alpha_deg_20_38s": [float(np.degrees(m["alpha_rad"][window].min())),
                             float(np.degrees(m["alpha_rad"][window].max()))] if window.any() else None,
        "outputs": ["flight.csv", "flight.json", "flight.png", "truth/truth.json", "truth/clean.csv", "summary.json"],
    }


def cmd_world_effects(args) -> dict:
    """List the effects a synthetic flight can include, and the flight-test hardships, with their
    parameters and defaults."""
    from ..world.effects import EFFECTS
    from ..world.hardships import HARDSHIPS

    lines = []
    for e in (*EFFECTS.values(), *HARDSHIPS.values()):
        lines.append(f"{e.name}  [{e.category}]  {e.description}")
        for k, p in e.parameters.items():
            star = " (=VALUE)" if k == e.primary else ""
            lines.append(f"    {k}{star} = {p.default:g} {p.unit}  {p.description}")
    print("\n".join(lines))
    print("\nuse: --effect NAME, --effect NAME=VALUE (sets the marked parameter), "
          "--effect NAME:param=value,param=value; --hardship likewise")
    return {"command": "world effects",
            "effects": {e.name: {"category": e.category, "primary": e.primary,
                                 "parameters": {k: p.default for k, p in e.parameters.items()}}
                        for e in EFFECTS.values()},
            "hardships": {h.name: {"primary": h.primary, "parameters": {k: p.default for k, p in h.parameters.items()}}
                          for h in HARDSHIPS.values()}}


def register(sub) -> None:
    world = sub.add_parser("world", help="the synthetic world: preflight database stand-in, DTFT flights",
                           description="The documented stand-in for CIRA's preflight database and the "
                                       "DTFT flight data (aerosim.world).")
    wsub = world.add_subparsers(dest="world_command", required=True, metavar="WORLD_COMMAND")
    p = wsub.add_parser("adb", help="write the preflight-database stand-in", description=cmd_world_adb.__doc__)
    add_aircraft(p, params=False)
    add_out(p)
    p.set_defaults(func=cmd_world_adb, command="world adb")
    p = wsub.add_parser("fly", help="fly a synthetic DTFT1/DTFT2 flight", description=cmd_world_fly.__doc__)
    add_aircraft(p, params=False)
    p.add_argument("--scenario", choices=("dtft1", "dtft2", "stall", "multistep", "longitudinal"), default="dtft1",
                   help="DTFT1, the DTFT2-like flight, the quasi-steady stall manoeuvre, or (a powered vehicle) "
                        "the multistep manoeuvre, or its longitudinal part alone")
    p.add_argument("--effect", action="append", metavar="NAME[=VALUE]",
                   help="include an effect (repeatable); 'aerosim world effects' lists them")
    p.add_argument("--hardship", action="append", metavar="NAME[=VALUE]",
                   help="a flight-test hardship (repeatable): no_gps, heading_wrap, late_start, trim_change, "
                        "speed_drift, lateral_free; 'aerosim world effects' lists their parameters")
    p.add_argument("--seed", type=count(0), default=0, help="sensor-noise seed (default 0)")
    p.add_argument("--no-noise", action="store_true", help="perfect sensors")
    add_out(p)
    p.set_defaults(func=cmd_world_fly, command="world fly")
    p = wsub.add_parser("effects", help="list the effects and the hardships, and their parameters", description=cmd_world_effects.__doc__)
    add_out(p, "also write summary.json here", required=False)
    p.set_defaults(func=cmd_world_effects, command="world effects")
