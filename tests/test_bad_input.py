"""All or nothing: the bad-input corpus and the interrupted commands.

Every case of the corpus runs one command on one bad input (made here from a short open-loop
simulation and the shipped files) and asserts the README's promise: exit code 2, one line on
stderr naming what is wrong, and ``--out`` exactly as it was — an earlier output byte for byte,
or no folder at all, with nothing left beside it (no staging folder, no lock). The SIGINT tests
interrupt long commands in a child process and assert the same, with exit code 130.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import pytest

from aerosim.cli import main
from aerosim.cli.staging import StagedOutput

from conftest import FTB1, ROOT

SCENARIO = FTB1 / "scenarios"


# --------------------------------------------------------------------------- the material
@pytest.fixture(scope="module")
def material(tmp_path_factory) -> dict[str, Path]:
    """A 3-s open-loop FTB1 run as a flight, the shipped files, and copies to break."""
    base = tmp_path_factory.mktemp("material")
    sim = base / "sim"
    assert main(["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic", str(SCENARIO / "doublets_ic.toml"),
                 "--t-end", "3", "--out", str(sim)]) == 0
    flight = base / "flight.csv"
    shutil.copy(sim / "simulation.csv", flight)
    return {"base": base, "flight": flight, "params": FTB1 / "params" / "preflight.json"}


def _text(path: Path) -> str:
    return path.read_text(encoding="utf-8")


def _lines(path: Path) -> list[str]:
    return _text(path).splitlines(keepends=True)


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


# each maker gets (material, tmp) and returns the path of the bad thing it made
def flight_header_only(m, tmp):
    return _write(tmp / "empty.csv", _lines(m["flight"])[0])


def flight_truncated_row(m, tmp):
    lines = _lines(m["flight"])[:200]
    last = lines[-1].rstrip("\n").split(",")
    return _write(tmp / "cut.csv", "".join(lines[:-1]) + ",".join(last[: len(last) // 2]))


def flight_truncated_number(m, tmp):
    lines = _lines(m["flight"])[:200]
    return _write(tmp / "cut_number.csv", "".join(lines[:-1]) + lines[-1].rstrip("\n").rsplit(",", 1)[0] + ",0.")


def _edit_cell(m, tmp, name, column, row, value):
    lines = _lines(m["flight"])
    header = lines[0].rstrip("\n").split(",")
    cells = lines[row].rstrip("\n").split(",")
    cells[header.index(column)] = value
    lines[row] = ",".join(cells) + "\n"
    return _write(tmp / name, "".join(lines))


def flight_inf_q(m, tmp):
    return _edit_cell(m, tmp, "inf.csv", "q_rad_s", 57, "inf")


def flight_nan_alpha(m, tmp):
    return _edit_cell(m, tmp, "nan.csv", "alpha_rad", 80, "")


def flight_text_cell(m, tmp):
    return _edit_cell(m, tmp, "text.csv", "mach", 12, "fast")


def flight_time_back(m, tmp):
    return _edit_cell(m, tmp, "back.csv", "time_s", 30, "0.01")


def flight_no_time(m, tmp):
    lines = _lines(m["flight"])
    return _write(tmp / "notime.csv", lines[0].replace("time_s", "t", 1) + "".join(lines[1:]))


def flight_no_mach(m, tmp):
    import pandas as pd

    frame = pd.read_csv(m["flight"]).drop(columns=["mach"])
    path = tmp / "nomach.csv"
    frame.to_csv(path, index=False)
    return path


def _scaled(m, tmp, name, column, factor):
    import pandas as pd

    frame = pd.read_csv(m["flight"])
    frame[column] = frame[column] * factor
    path = tmp / name
    frame.to_csv(path, index=False, float_format="%.12g")
    return path


def flight_theta_degrees(m, tmp):
    """theta in degrees under a _rad name: a 3-s doublet keeps it inside +-pi rad, only physics sees it."""
    return _scaled(m, tmp, "theta_deg.csv", "theta_rad", 57.29577951308232)


def flight_q_degrees(m, tmp):
    return _scaled(m, tmp, "q_deg.csv", "q_rad_s", 57.29577951308232)


def _params(m, tmp, name, edit: Callable[[dict], None]):
    data = json.loads(_text(m["params"]))
    edit(data)
    return _write(tmp / name, json.dumps(data))


def params_absurd(m, tmp):
    return _params(m, tmp, "absurd.json", lambda d: d["gains"]["CL.F_uw"]["F0"].update(value=1e300))


def _pitch_unstable(d):
    for k in ("F0", "Fsup"):
        d["gains"]["Cm.F_uw"][k]["value"] = 300.0     # a strongly unstable pitch break: diverges in 0.02 s


def params_typo_key(m, tmp):
    def edit(d):
        d["nmae"] = d.pop("name")
    return _params(m, tmp, "typo.json", edit)


def params_bad_field(m, tmp):
    return _params(m, tmp, "field.json", lambda d: d["gains"]["Cm.F_uw"]["F0"].update(valeu=1.0))


def params_negative_std(m, tmp):
    return _params(m, tmp, "std.json", lambda d: d["gains"]["CD.F_uu"]["F0"].update(std=-0.1))


def params_bad_shape(m, tmp):
    return _params(m, tmp, "shape.json", lambda d: d["gains"]["CL.F_uw"]["h"].update(value=-2.0))


def params_nan(m, tmp):
    import re

    return _write(tmp / "nan.json", re.sub(r'"value": [-0-9.e]+', '"value": NaN', _text(m["params"]), count=1))


def params_not_json(m, tmp):
    return _write(tmp / "broken.json", _text(m["params"])[:5000])


def params_unknown_gain(m, tmp):
    return _write(tmp / "gain.json", '{"format": "aerosim.parameters", "version": 1, "gains": {"CL.F_zz": {}}}')


def _aircraft(m, tmp, name, edit: Callable[[str], str]):
    folder = tmp / name
    shutil.copytree(FTB1, folder, ignore=shutil.ignore_patterns("adb", "jsbsim", "scenarios"))
    (folder / "vehicle.toml").write_text(edit(_text(FTB1 / "vehicle.toml")), encoding="utf-8")
    return folder


def vehicle_mass_lb(m, tmp):
    return _aircraft(m, tmp, "mass_lb", lambda t: t.replace("mass_kg = 1250.0", "mass_lb = 2756.0"))


def vehicle_wingspan_ft(m, tmp):
    return _aircraft(m, tmp, "span_ft", lambda t: t.replace("span_m = 3.6", "span_m = 3.6\nwingspan_ft = 12.0"))


def vehicle_noise_typo(m, tmp):
    return _aircraft(m, tmp, "noise", lambda t: t.replace("q_rad_s = 0.0012", "q_rads = 0.0012"))


def vehicle_bad_toml(m, tmp):
    return _aircraft(m, tmp, "toml", lambda t: t.replace("[mass]", "[mass"))


def vehicle_negative_mass(m, tmp):
    return _aircraft(m, tmp, "negmass", lambda t: t.replace("mass_kg = 1250.0", "mass_kg = -1250.0"))


def not_a_vehicle(m, tmp):
    (tmp / "empty_folder").mkdir()
    return tmp / "empty_folder"


def _adb(m, tmp, name, edit_csv=None, edit_json=None):
    folder = tmp / name
    shutil.copytree(FTB1 / "adb", folder)
    if edit_csv is not None:
        (folder / "adb.csv").write_text(edit_csv(_text(folder / "adb.csv")), encoding="utf-8")
    if edit_json is not None:
        meta = json.loads(_text(folder / "adb.json"))
        edit_json(meta)
        (folder / "adb.json").write_text(json.dumps(meta), encoding="utf-8")
    return folder


def adb_grid_unsorted(m, tmp):
    def edit(meta):
        grid = meta["sweeps"]["static"]["mach"]
        grid[2], grid[3] = grid[3], grid[2]
    return _adb(m, tmp, "grid", edit_json=edit)


def adb_rows_swapped(m, tmp):
    def edit(text):
        lines = text.splitlines(keepends=True)
        lines[5], lines[6] = lines[6], lines[5]
        return "".join(lines)
    return _adb(m, tmp, "rows", edit_csv=edit)


def adb_unknown_key(m, tmp):
    return _adb(m, tmp, "key", edit_json=lambda meta: meta.update(sweps={}))


def adb_inf(m, tmp):
    def edit(text):
        lines = text.splitlines(keepends=True)
        cells = lines[9].split(",")
        cells[12] = "inf"
        lines[9] = ",".join(cells)
        return "".join(lines)
    return _adb(m, tmp, "inf", edit_csv=edit)


def channel_map_typo(m, tmp):
    return _write(tmp / "map.toml", '[time]\ncolumn = "time_s"\n[channels]\nq_rad_s = { column = "q_rad_s", '
                  'unit = "rad/s", sacle = 1.0 }\n')


def channel_map_absent_column(m, tmp):
    return _write(tmp / "map_absent.toml", '[time]\ncolumn = "time_s"\n[channels]\nq_rad_s = { column = "Q", '
                  'unit = "rad/s" }\n')


def channel_map_bad_unit(m, tmp):
    return _write(tmp / "map_unit.toml", '[time]\ncolumn = "time_s"\n[channels]\nq_rad_s = { column = "q_rad_s", '
                  'unit = "furlong" }\n')


def channel_map_degrees(m, tmp):
    lines = _lines(m["flight"])
    header = lines[0].rstrip("\n").split(",")
    k = header.index("theta_rad")
    out = [lines[0]]
    for line in lines[1:]:
        cells = line.rstrip("\n").split(",")
        cells[k] = repr(float(cells[k]) * 57.29577951308232)
        out.append(",".join(cells) + "\n")
    _write(tmp / "degrees.csv", "".join(out))
    return _write(tmp / "map_deg.toml", '[time]\ncolumn = "time_s"\n[channels]\ntheta_rad = { column = "theta_rad", '
                  'unit = "rad" }\n')


def map_time_typo(m, tmp):
    return _write(tmp / "map_time.toml", '[time]\ncolum = "time_s"\n[channels]\nq_rad_s = "q_rad_s"\n')


def log_truncated(m, tmp):
    flight_truncated_row(m, tmp)
    return _write(tmp / "map_ok.toml", '[time]\ncolumn = "time_s"\n[channels]\nq_rad_s = { column = "q_rad_s", '
                  'unit = "rad/s" }\n')


def ic_typo(m, tmp):
    return _write(tmp / "ic.toml", "h_m = 15000.0\nmach = 0.8\nalfa_rad = 0.1\ntheta_rad = 0.0\n")


def ic_not_finite(m, tmp):
    return _write(tmp / "ic_inf.json", '{"h_m": 15000.0, "mach": Infinity, "alpha_rad": 0.1, "theta_rad": 0.0}')


def inputs_unknown_column(m, tmp):
    return _write(tmp / "inputs.csv", "time_s,elevon_lft_rad\n0,0\n1,0\n")


def a_plain_file(m, tmp):
    return _write(tmp / "a_file", "not a folder\n")


# --------------------------------------------------------------------------- the corpus
@dataclass
class Case:
    """``argv`` with ``{flight}``, ``{params}``, ``{bad}`` (what ``make`` built), ``{out}``, ``{tmp}``."""

    id: str
    argv: list[str]
    expect: tuple[str, ...]
    make: Callable | None = None
    out: str = "previous"     # previous: an earlier output in --out; none: no --out folder yet
    code: int = 2
    extra: dict = field(default_factory=dict)


FLIGHT_COMMANDS = {
    "replay": ["replay", "{bad}", "--out", "{out}"],
    "identify": ["identify", "flight", "{bad}", "--out", "{out}"],
    "check": ["check", "{bad}", "--out", "{out}"],
    "diagnose": ["diagnose", "{bad}", "--out", "{out}"],
    "montecarlo": ["montecarlo", "{bad}", "-n", "4", "--workers", "1", "--out", "{out}"],
    "oe": ["identify", "flight", "{bad}", "--method", "output-error", "--out", "{out}"],
}

CASES: list[Case] = []
for cmd, argv in FLIGHT_COMMANDS.items():
    CASES.append(Case(f"{cmd}-header-only", argv, ("empty.csv", "no data rows"), flight_header_only))
for cmd in ("replay", "check", "montecarlo"):
    CASES.append(Case(f"{cmd}-truncated-row", FLIGHT_COMMANDS[cmd], ("cut.csv", "row 200", "truncated"),
                      flight_truncated_row))
for cmd in ("replay", "identify"):
    CASES.append(Case(f"{cmd}-truncated-number", FLIGHT_COMMANDS[cmd], ("cut_number.csv", "row 200", "truncated"),
                      flight_truncated_number))
for cmd in ("identify", "replay", "montecarlo", "oe", "diagnose"):
    CASES.append(Case(f"{cmd}-inf", FLIGHT_COMMANDS[cmd], ("inf.csv", "'q_rad_s'", "row 58"), flight_inf_q))
for cmd in FLIGHT_COMMANDS:
    CASES.append(Case(f"{cmd}-theta-in-degrees", FLIGHT_COMMANDS[cmd], ("theta_deg.csv", "'theta_rad' holds degrees"),
                      flight_theta_degrees))
for cmd in ("replay", "check", "oe"):
    CASES.append(Case(f"{cmd}-q-in-deg-s", FLIGHT_COMMANDS[cmd], ("q_deg.csv", "'q_rad_s'", "hold deg/s"),
                      flight_q_degrees))
for cmd in ("check", "replay"):
    CASES.append(Case(f"{cmd}-nan", FLIGHT_COMMANDS[cmd], ("nan.csv", "'alpha_rad'", "row 81"), flight_nan_alpha))
CASES += [
    Case("replay-text-cell", FLIGHT_COMMANDS["replay"], ("text.csv", "'mach'", "not numeric"), flight_text_cell),
    Case("identify-time-back", FLIGHT_COMMANDS["identify"], ("back.csv", "time_s", "not strictly increasing"),
         flight_time_back),
    Case("check-no-time", FLIGHT_COMMANDS["check"], ("notime.csv", "no 'time_s' column"), flight_no_time),
    Case("replay-no-mach", FLIGHT_COMMANDS["replay"], ("nomach.csv", "mach"), flight_no_mach),
    Case("replay-no-file", ["replay", "{tmp}/nowhere.csv", "--out", "{out}"], ("nowhere.csv", "not found")),
    Case("montecarlo-no-file", ["montecarlo", "{tmp}/nowhere", "--out", "{out}"], ("nowhere", "not found")),
    Case("replay-window-outside", ["replay", "{flight}", "--start", "10", "--end", "20", "--out", "{out}"],
         ("replay window", "not inside")),
    # parameter files
    Case("model-absurd", ["model", "--params", "{bad}", "--out", "{out}"], ("absurd.json", "CL.F_uw.F0", "absurd"),
         params_absurd),
    Case("replay-absurd", ["replay", "{flight}", "--params", "{bad}", "--out", "{out}"], ("absurd.json", "absurd"),
         params_absurd),
    Case("montecarlo-absurd", ["montecarlo", "{flight}", "--params", "{bad}", "-n", "4", "--out", "{out}"],
         ("absurd.json", "absurd"), params_absurd),
    Case("xml-absurd", ["xml", "--params", "{bad}", "--out", "{out}"], ("absurd.json", "absurd"), params_absurd),
    Case("model-typo-key", ["model", "--params", "{bad}", "--out", "{out}"], ("typo.json", "'nmae'", "'name'"),
         params_typo_key),
    Case("model-bad-field", ["model", "--params", "{bad}", "--out", "{out}"], ("field.json", "valeu", "'value'"),
         params_bad_field),
    Case("model-negative-std", ["model", "--params", "{bad}", "--out", "{out}"], ("std.json", "CD.F_uu.F0.std"),
         params_negative_std),
    Case("model-bad-shape", ["model", "--params", "{bad}", "--out", "{out}"], ("shape.json", "CL.F_uw", "h = -2"),
         params_bad_shape),
    Case("model-nan", ["model", "--params", "{bad}", "--out", "{out}"], ("nan.json", "finite"), params_nan),
    Case("model-not-json", ["model", "--params", "{bad}", "--out", "{out}"], ("broken.json", "not valid JSON"),
         params_not_json),
    Case("model-unknown-gain", ["model", "--params", "{bad}", "--out", "{out}"], ("gain.json", "CL.F_zz"),
         params_unknown_gain),
    Case("replay-params-missing", ["replay", "{flight}", "--params", "{tmp}/none.json", "--out", "{out}"],
         ("none.json", "cannot read")),
    # vehicle descriptions
    Case("model-mass-lb", ["model", "--aircraft", "{bad}", "--out", "{out}"], ("vehicle.toml", "'mass_lb'", "'mass_kg'"),
         vehicle_mass_lb),
    Case("xml-mass-lb", ["xml", "--aircraft", "{bad}", "--out", "{out}"], ("'mass_lb'",), vehicle_mass_lb),
    Case("replay-wingspan-ft", ["replay", "{flight}", "--aircraft", "{bad}", "--params", "{params}", "--out", "{out}"],
         ("'wingspan_ft'", "'span_m'"), vehicle_wingspan_ft),
    Case("model-noise-typo", ["model", "--aircraft", "{bad}", "--out", "{out}"], ("sensors[0].noise", "'q_rads'"),
         vehicle_noise_typo),
    Case("model-bad-toml", ["model", "--aircraft", "{bad}", "--out", "{out}"], ("vehicle.toml", "not valid TOML"),
         vehicle_bad_toml),
    Case("model-negative-mass", ["model", "--aircraft", "{bad}", "--out", "{out}"], ("mass.mass_kg", "> 0"),
         vehicle_negative_mass),
    Case("model-not-a-vehicle", ["model", "--aircraft", "{bad}", "--out", "{out}"], ("empty_folder", "vehicle.toml"),
         not_a_vehicle),
    # databases
    Case("preflight-grid-unsorted", ["identify", "preflight", "--adb", "{bad}", "--out", "{out}"],
         ("static.mach", "not strictly increasing"), adb_grid_unsorted),
    Case("preflight-rows-swapped", ["identify", "preflight", "--adb", "{bad}", "--out", "{out}"],
         ("adb.csv", "out of order", "row 6"), adb_rows_swapped),
    Case("preflight-unknown-key", ["identify", "preflight", "--adb", "{bad}", "--out", "{out}"],
         ("adb.json", "'sweps'", "'sweeps'"), adb_unknown_key),
    Case("preflight-inf", ["identify", "preflight", "--adb", "{bad}", "--out", "{out}"],
         ("adb.csv", "not a finite number", "row 10"), adb_inf),
    Case("preflight-no-adb", ["identify", "preflight", "--adb", "{tmp}/nodb", "--out", "{out}"],
         ("nodb", "not found")),
    # channel maps and logs
    Case("import-map-typo", ["import", "{flight}", "--map", "{bad}", "--out", "{out}"], ("map.toml", "sacle", "'scale'"),
         channel_map_typo),
    Case("import-map-time-typo", ["import", "{flight}", "--map", "{bad}", "--out", "{out}"],
         ("map_time.toml", "'colum'", "'column'"), map_time_typo),
    Case("import-absent-column", ["import", "{flight}", "--map", "{bad}", "--out", "{out}"], ("'Q'", "flight.csv"),
         channel_map_absent_column),
    Case("import-bad-unit", ["import", "{flight}", "--map", "{bad}", "--out", "{out}"], ("furlong",),
         channel_map_bad_unit),
    Case("import-degrees-as-rad", ["import", "{tmp}/degrees.csv", "--map", "{bad}", "--out", "{out}"],
         ("degrees.csv", "'theta_rad'", "deg"), channel_map_degrees),
    Case("import-truncated", ["import", "{tmp}/cut.csv", "--map", "{bad}", "--out", "{out}"],
         ("cut.csv", "row 200", "truncated"), log_truncated),
    # initial conditions and inputs
    Case("simulate-ic-typo", ["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic", "{bad}", "--out", "{out}"],
         ("ic.toml", "'alfa_rad'", "'alpha_rad'"), ic_typo),
    Case("simulate-ic-inf", ["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic", "{bad}", "--out", "{out}"],
         ("ic_inf.json", "mach", "finite"), ic_not_finite),
    Case("simulate-unknown-column", ["simulate", "--inputs", "{bad}", "--ic", str(SCENARIO / "doublets_ic.toml"),
                                     "--out", "{out}"], ("inputs.csv", "elevon_lft_rad"), inputs_unknown_column),
    Case("simulate-diverges", ["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--ic",
                               str(SCENARIO / "doublets_ic.toml"), "--params", "{bad}", "--out", "{out}"],
         ("diverged", "q_rad_s"), lambda m, tmp: _params(m, tmp, "unstable.json", _pitch_unstable)),
    # argument values
    Case("model-points-0", ["model", "--points", "0", "--out", "{out}"], ("--points", "at least 2")),
    Case("model-points-text", ["model", "--points", "many", "--out", "{out}"], ("--points", "'many'")),
    Case("model-mach-max", ["model", "--mach-max", "5", "--out", "{out}"], ("--mach-max", "<= 3")),
    Case("model-mach-nan", ["model", "--mach-min", "nan", "--out", "{out}"], ("--mach-min", "finite")),
    Case("montecarlo-workers-0", ["montecarlo", "{flight}", "--workers", "0", "--out", "{out}"], ("--workers", "at least 1")),
    Case("montecarlo-n-0", ["montecarlo", "{flight}", "-n", "0", "--out", "{out}"], ("-n", "at least 1")),
    Case("replay-window-negative", ["replay", "{flight}", "--window", "-1", "--out", "{out}"], ("--window", "> 0")),
    Case("replay-start-inf", ["replay", "{flight}", "--start", "inf", "--out", "{out}"], ("--start", "finite")),
    Case("simulate-dt-0", ["simulate", "--inputs", str(SCENARIO / "doublets.csv"), "--dt", "0", "--out", "{out}"],
         ("--dt", "> 0")),
    Case("world-seed-negative", ["world", "fly", "--seed", "-3", "--out", "{out}"], ("--seed", "at least 0")),
    Case("identify-bad-segment", ["identify", "flight", "{flight}", "--method", "output-error", "--segment", "5",
                                  "--out", "{out}"], ("--segment", "START:END")),
    Case("diagnose-no-flight", ["diagnose", "--out", "{out}"], ("give a FLIGHT",)),
    Case("diagnose-bench-scenario", ["diagnose", "--bench", "--scenario", "gremlins", "--out", "{out}"], ("gremlins",)),
    Case("diagnose-bench-scenarios", ["diagnose", "--bench", "--scenario", "null", "gremlins", "--out", "{out}"],
         ("gremlins",)),
    Case("diagnose-bench-flight", ["diagnose", "{flight}", "--bench", "--out", "{out}"], ("takes no FLIGHT",)),
    Case("world-unknown-effect", ["world", "fly", "--effect", "gremlins", "--out", "{out}"], ("gremlins",)),
    Case("unknown-command", ["fly", "--out", "{out}"], ("invalid choice", "'fly'")),
    Case("missing-out", ["model"], ("--out",)),
    # --out itself
    Case("out-is-a-file", ["model", "--out", "{bad}"], ("a_file", "is a file"), a_plain_file, out="none"),
    Case("out-under-a-file", ["world", "fly", "--out", "{bad}/sub"], ("a_file", "which is a file"), a_plain_file,
         out="none"),
    Case("out-foreign-folder", ["model", "--out", "{out}"], ("did not write", "mine.txt", "--force"), out="foreign"),
    Case("out-holds-input", ["check", "{out}/flight.csv", "--out", "{out}"], ("holds the input",), out="with-flight"),
    Case("out-locked", ["world", "fly", "--out", "{out}"], ("another aerosim command",), out="locked"),
    Case("out-new-parents", ["model", "--params", "{tmp}/none.json", "--out", "{tmp}/deep/er/out"], ("none.json",),
         out="none"),
]


def _snapshot(folder: Path) -> dict[str, bytes | None]:
    """Every path under ``folder`` and its bytes (None for a folder)."""
    if not folder.exists():
        return {}
    return {str(p.relative_to(folder)): (None if p.is_dir() else p.read_bytes()) for p in sorted(folder.rglob("*"))}


def test_the_corpus_is_large_and_named_uniquely():
    assert len(CASES) >= 60
    assert len({c.id for c in CASES}) == len(CASES)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_is_refused_in_one_line_and_out_is_unchanged(case, material, tmp_path, capsys):
    tmp = tmp_path / "inputs"
    tmp.mkdir()
    bad = case.make(material, tmp) if case.make else None
    work = tmp_path / "work"
    work.mkdir()
    out = work / "out"
    holder = None
    if case.out in ("previous", "locked"):
        _write(out / "summary.json", json.dumps({"command": "model", "note": "an earlier output"}))
        _write(out / "gains.csv", "mach,CL\n0,1\n")
    elif case.out == "foreign":
        _write(out / "mine.txt", "the user's own notes\n")
    elif case.out == "with-flight":
        _write(out / "summary.json", json.dumps({"command": "simulate"}))
        shutil.copy(material["flight"], out / "flight.csv")
    if case.out == "locked":
        holder = StagedOutput(out).__enter__()     # another command holds --out
    before = _snapshot(work)
    fields = {"flight": material["flight"], "params": material["params"], "bad": bad, "out": out, "tmp": tmp}
    argv = [a.format(**{k: str(v) for k, v in fields.items()}) for a in case.argv]
    try:
        code = main(argv)
    finally:
        if holder is not None:
            holder.__exit__(None, None, None)
            holder = None
            before = {k: v for k, v in before.items() if ".staging-" not in k and not k.endswith(".lock")}
    err = capsys.readouterr().err.strip()
    assert code == case.code, err
    assert len(err.splitlines()) == 1, err
    for text in case.expect:
        assert text in err, f"{text!r} not in: {err}"
    after = _snapshot(work)
    assert after == before, f"--out changed: {sorted(set(after) ^ set(before))}"
    if case.out == "none":
        assert not (tmp / "deep").exists(), "parent folders created for a refused --out were left behind"


# --------------------------------------------------------------------------- what a good run does to --out
def test_a_finished_run_replaces_an_earlier_output_and_force_replaces_a_foreign_folder(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["model", "--points", "11", "--out", str(out)]) == 0
    _write(out / "stale.txt", "from before\n")
    assert main(["model", "--points", "21", "--out", str(out)]) == 0
    assert not (out / "stale.txt").exists(), "the earlier output should be replaced, not merged"
    assert len(_lines(out / "gains.csv")) == 22
    foreign = tmp_path / "mine"
    _write(foreign / "notes.txt", "mine\n")
    assert main(["model", "--points", "11", "--out", str(foreign)]) == 2
    assert (foreign / "notes.txt").exists()
    assert main(["model", "--points", "11", "--force", "--out", str(foreign)]) == 0
    assert not (foreign / "notes.txt").exists() and (foreign / "summary.json").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "out"]   # no staging or lock left


def test_an_unwritable_out_is_refused_before_any_work(tmp_path, monkeypatch, capsys):
    parent = tmp_path / "locked_up"
    parent.mkdir()
    if os.geteuid() == 0:   # root writes anywhere: make the folder refuse as a read-only one would
        def refuse(*args, **kwargs):
            raise PermissionError(13, "Permission denied", str(parent))
        monkeypatch.setattr("aerosim.cli.staging.tempfile.mkdtemp", refuse)
    else:
        parent.chmod(0o555)
    try:
        code = main(["world", "fly", "--out", str(parent / "flight")])
    finally:
        parent.chmod(0o755)
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert "permission denied" in err and str(parent) in err
    assert list(parent.iterdir()) == []


def test_a_bug_is_one_line_and_exit_code_1_and_out_is_unchanged(tmp_path, monkeypatch, capsys):
    from aerosim.cli import model

    def broken(args):
        (args.out / "gains.csv").write_text("half\n")
        raise TypeError("unsupported operand")
    monkeypatch.setattr(model, "cmd_model", broken)
    out = tmp_path / "out"
    _write(out / "summary.json", json.dumps({"command": "model"}))
    before = _snapshot(tmp_path)
    assert main(["model", "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "internal error: TypeError: unsupported operand" in err and "--debug" in err
    assert _snapshot(tmp_path) == before


def test_debug_shows_the_traceback(tmp_path):
    from aerosim.errors import ParameterError

    bad = _write(tmp_path / "p.json", '{"format": "aerosim.parameters", "version": 1, "gains": {}}')
    with pytest.raises(ParameterError, match="gains: missing"):
        main(["model", "--params", str(bad), "--debug", "--out", str(tmp_path / "o")])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.json"]


# --------------------------------------------------------------------------- interrupted commands
def _interrupt(argv: list[str], out: Path, after_s: float, sig=signal.SIGINT, wait_for: str | None = None):
    """Start the command, wait until its staging folder exists (and holds ``wait_for``), then signal it.

    The child gets SIGINT at its default disposition, as a terminal's foreground command does: a
    test runner started in the background of a non-interactive shell (a CI job) ignores SIGINT, the
    child would inherit that, and Python then installs no KeyboardInterrupt handler at all.
    """
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "aerosim.cli", *argv], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    staged = None
    while time.monotonic() < deadline and proc.poll() is None:
        staged = next(out.parent.glob(f".{out.name}.staging-*"), None)
        if staged is not None and (wait_for is None or any(staged.rglob(wait_for))):
            break
        time.sleep(0.05)
    assert proc.poll() is None, f"the command ended before it could be interrupted: {proc.communicate()}"
    assert staged is not None
    time.sleep(after_s)
    os.killpg(proc.pid, sig)          # as a terminal's Ctrl-C: the whole process group
    stdout, stderr = proc.communicate(timeout=60)
    return proc.returncode, stdout, stderr


def test_ctrl_c_during_world_fly_leaves_nothing(tmp_path):
    out = tmp_path / "flight"
    code, _, err = _interrupt(["world", "fly", "--out", str(out)], out, after_s=1.0)
    assert code == 130, err
    assert err.strip().splitlines() == [f"aerosim world fly: interrupted; {out} left as it was"]
    assert list(tmp_path.iterdir()) == []


def test_ctrl_c_during_a_pooled_monte_carlo_keeps_the_earlier_output(tmp_path, material):
    out = tmp_path / "mc"
    _write(out / "summary.json", json.dumps({"command": "montecarlo", "note": "earlier"}))
    before = _snapshot(tmp_path)
    code, _, err = _interrupt(["montecarlo", str(material["flight"]), "-n", "4000", "--workers", "2",
                               "--out", str(out)], out, after_s=0.5, wait_for=".draws.npy.tmp")
    assert code == 130, err
    assert "Traceback" not in err and err.strip().endswith("left as it was"), err
    assert _snapshot(tmp_path) == before


def test_sigterm_is_handled_like_ctrl_c(tmp_path):
    out = tmp_path / "flight"
    code, _, err = _interrupt(["world", "fly", "--out", str(out)], out, after_s=0.5, sig=signal.SIGTERM)
    assert code == 143, err
    assert "terminated" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("sig, code, word", [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated")])
def test_a_signal_that_surfaces_as_another_error_is_still_an_interruption(monkeypatch, tmp_path, capsys, sig, code,
                                                                           word):
    """A Ctrl-C landing inside an extension module's import comes out as "ImportError:
    initialization failed" (seen under load in test_ctrl_c_during_world_fly_leaves_nothing): once
    a signal was received, the run ends as interrupted (or terminated), not as a bug."""
    import aerosim.cli as cli

    def run(args):
        cli._SIGNALLED.append(sig)
        raise ImportError("initialization failed")

    monkeypatch.setattr(cli, "_run", run)
    out = tmp_path / "flight"
    assert cli.main(["world", "fly", "--out", str(out)]) == code
    assert capsys.readouterr().err.strip() == f"aerosim world fly: {word}; {out} left as it was"
    monkeypatch.setattr(cli, "_run", lambda args: (_ for _ in ()).throw(ImportError("initialization failed")))
    assert cli.main(["world", "fly", "--out", str(out)]) == 1   # with no signal it is a bug
    assert "internal error: ImportError" in capsys.readouterr().err
