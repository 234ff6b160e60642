"""The study end to end (reduced), its cache and its report."""

from __future__ import annotations

import json

import pytest

from aerosim.adb import AeroDatabase
from aerosim.cli import main
from aerosim.study.browser import find_browser
from aerosim.study.cache import StageCache
from aerosim.study.pipeline import coarsen

from conftest import FTB1

SECTIONS = {"database", "preflight_fit", "identification", "replay_dtft1", "predict_dtft2", "diagnosis", "stages"}


def test_a_stage_is_recomputed_only_when_its_inputs_change(tmp_path):
    calls = []

    def compute():
        calls.append(1)
        return {"n": len(calls)}

    cache = StageCache(tmp_path)
    a, key_a = cache.run("stage", {"x": 1}, compute)
    b, key_b = cache.run("stage", {"x": 1}, compute)
    c, key_c = cache.run("stage", {"x": 2}, compute)
    assert a == b == {"n": 1} and key_a == key_b
    assert c == {"n": 2} and key_c != key_a
    assert [r.cached for r in cache.records] == [False, True, False]
    assert not list(tmp_path.rglob("*.tmp"))


def test_an_unreadable_cache_entry_is_recomputed(tmp_path):
    cache = StageCache(tmp_path)
    _, key = cache.run("stage", {"x": 1}, lambda: 1)
    (tmp_path / "stage" / f"{key}.pkl").write_bytes(b"not a pickle")
    value, _ = StageCache(tmp_path).run("stage", {"x": 1}, lambda: 2)
    assert value == 2


def test_coarsened_database_keeps_the_grid_ends():
    db = AeroDatabase.load(FTB1 / "adb")
    small = coarsen(db, 3)
    assert 0 < len(small) < len(db)
    for name, grid in db.meta["sweeps"].items():
        g = small.meta["sweeps"][name]
        assert g["mach"][0] == grid["mach"][0] and g["mach"][-1] == grid["mach"][-1]
    small.validate("coarsened")


def test_reduced_study_end_to_end_and_cached_second_run(tmp_path):
    out = tmp_path / "study"
    assert main(["study", "--reduced", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert SECTIONS <= set(s)
    assert s["identification"]["selected"] > 0 and s["identification"]["table1"]
    assert {"preflight", "identified"} <= set(s["replay_dtft1"]["tic"])
    assert s["replay_dtft1"]["tic"]["identified"]["q_rad_s"] < s["replay_dtft1"]["tic"]["preflight"]["q_rad_s"]
    assert s["diagnosis"]["top"] == "unsteady_alphadot"
    assert {"gap_before", "gap_after", "ranking", "regions"} <= set(s["diagnosis"])
    html = (out / "report.html").read_text()
    figures = sorted(p.name for p in out.glob("*.png") if p.name != "report_first_screen.png")
    assert len(figures) == 11 and "preflight_residual_map.png" in figures
    limits = s["preflight_fit"]["limits"]
    for c, lim in limits.items():
        assert lim["basis_limit_pct"]["rms"] <= lim["mach_law_limit_pct"]["rms"] <= lim["achieved_pct"]["rms"] + 1e-9, c
        assert lim["achieved_pct"]["max"] == pytest.approx(s["preflight_fit"]["fit_error_pct"][c]["max"], abs=1e-3)
    assert html.count('src="data:image/png;base64,') == len(figures)   # self-contained
    for section in ("Table 1", "Figs. 5–8", "Fig. 13", "Fig. 14", "Fig. 15", "DTFT2", "Gap diagnosis", "basis limit"):
        assert section in html, section
    if find_browser() is not None:
        check = s["browser_check"]
        assert check["ok"], check
        assert check["images"] == len(figures) and (out / "report_first_screen.png").stat().st_size > 10_000
    else:
        assert s["browser_check"]["ran"] is False
    # the second run takes every stage from the cache
    assert main(["study", "--reduced", "--out", str(out), "--no-browser-check"]) == 0
    s2 = json.loads((out / "summary.json").read_text())
    assert all(st["cached"] for st in s2["stages"])
    first = {st["stage"]: st["seconds"] for st in s["stages"]}
    assert {st["stage"]: st["compute_seconds"] for st in s2["stages"]} == pytest.approx(first, abs=1e-3)
    assert s2["replay_dtft1"]["tic"] == s["replay_dtft1"]["tic"]


def test_study_refuses_an_unknown_effect(tmp_path, capsys):
    assert main(["study", "--reduced", "--effect", "gremlins", "--out", str(tmp_path / "s")]) == 2
    assert "gremlins" in capsys.readouterr().err
    assert not (tmp_path / "s" / "summary.json").exists()


@pytest.mark.slow
def test_full_study(tmp_path):
    out = tmp_path / "study"
    assert main(["study", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert SECTIONS <= set(s) and s["diagnosis"]["top"] == "unsteady_alphadot"
