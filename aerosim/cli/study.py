"""The main job and the benchmark: ``aerosim study`` and ``aerosim bench``."""

from __future__ import annotations

from pathlib import Path

from .common import add_aircraft, add_out, count, resolve


def cmd_study(args) -> dict:
    """The paper's whole chain on the shipped data: preflight database and fit, synthetic DTFT1 and
    DTFT2, Cramér-Rao selection and two-step update on DTFT1, replays, DTFT2 prediction, and the
    gap diagnosis of a DTFT1 flight with a withheld effect; one HTML report. Stages whose inputs
    are unchanged come from the cache (<out>.cache beside the output folder, or --cache DIR), so
    that an interrupted run resumes where it stopped."""
    import json

    from ..study import StudyConfig, run_study
    from ..study.report import write_report

    aircraft, _ = resolve(args)
    config = StudyConfig.reduced(aircraft) if args.reduced else StudyConfig(aircraft)
    config.effect = args.effect
    out = args.out
    final = getattr(args, "final_out", out)
    cache = args.cache or final.with_name(final.name + ".cache")
    result = run_study(config, None if args.no_cache else cache,
                       progress=lambda m: print(f"  {m}", flush=True))
    print("  report         writing figures, report.html ...", flush=True)
    summary = write_report(result, out, browser_check=not args.no_browser_check)
    check = summary.get("browser_check", {})
    if check.get("ran"):
        print(f"  browser check  {'ok' if check.get('ok') else 'PROBLEM'}: {check.get('images')} figures, "
              f"{check.get('broken')} broken, overflow {check.get('page_overflow_px')} px")
    summary = json.loads(json.dumps(summary, default=lambda x: x.item() if hasattr(x, "item") else str(x)))
    summary["outputs"] = ["report.html", "report.md", "summary.json", "table1.csv", "preflight_fit.csv",
                          "replay_dtft1_tic.csv", "predict_dtft2_tic.csv", "*.png"]
    return summary


def cmd_bench(args) -> dict:
    """The speed benchmark: JSBSim steps/s of the FTB1 files against x24b and ball, model
    evaluation, replay against a bare JSBSim loop, the step-1 UKF against a plain filterpy loop,
    the preflight fit, one diagnosis, and a Monte Carlo on one and two workers — side by side in
    one run, as ratios; and how often the Cramér-Rao bounds cover the truth (c172 output error,
    FTB1 two-step) over synthetic flights."""
    import json

    from ..bench import run_bench, table
    from ..fileio import atomic_write_text

    res = run_bench(args.out, quick=args.quick, progress=lambda m: print(f"  {m}", flush=True),
                    coverage_seeds=args.coverage_seeds)
    md = table(res)
    atomic_write_text(args.out / "bench.md", "# aerosim bench\n\n" + md)
    print(md)
    res = json.loads(json.dumps(res, default=lambda x: x.item() if hasattr(x, "item") else str(x)))
    return {"command": "bench", **res, "outputs": ["bench.md", "summary.json"]}


def register(sub) -> None:
    p = sub.add_parser("study", help="the whole chain on the shipped data, with an HTML report (the main job)",
                       description=cmd_study.__doc__)
    add_aircraft(p, params=False)
    add_out(p, "output folder (default out/study)", default=Path("out/study"))
    p.add_argument("--cache", type=Path, default=None,
                   help="folder of the stages' cache (default: <out>.cache beside --out)")
    p.add_argument("--effect", default="unsteady",
                   help="the effect withheld from the model in the diagnosed flight (default unsteady; "
                        "see aerosim world effects)")
    p.add_argument("--reduced", action="store_true",
                   help="short DTFT2, coarse database grids, two candidate effects (a quick check)")
    p.add_argument("--no-cache", action="store_true", help="recompute every stage")
    p.add_argument("--no-browser-check", action="store_true", help="skip the headless-Chromium rendering check")
    p.set_defaults(func=cmd_study, command="study")

    p = sub.add_parser("bench", help="the speed benchmark, side by side as ratios", description=cmd_bench.__doc__)
    p.add_argument("--quick", action="store_true", help="coarse preflight fit, 100 Monte Carlo draws, 3 coverage seeds")
    p.add_argument("--coverage-seeds", type=count(0), default=None, metavar="N",
                   help="synthetic flights per estimator for the Cramér-Rao coverage (default 20, 3 with "
                        "--quick; 0 leaves it out)")
    add_out(p)
    p.set_defaults(func=cmd_bench, command="bench")
