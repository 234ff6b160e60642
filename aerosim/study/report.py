"""The study's report: figures (PNG), ``report.md``, one self-contained ``report.html`` and
``summary.json``, in the order a flight-test engineer reads them.

The sections are the analogues of the paper's figures and table with this project's numbers:
preflight fit error; characteristic functions against Mach with 1 sigma bands (Figs. 5-8); the
1 sigma of the main derivatives, database against identified (Fig. 13); the Table 1 analogue
(preflight, estimate, conventional and corrected sigma, and the synthetic world's truth); the
coefficients along the flight (Fig. 14); the DTFT1 replays (Fig. 15); the DTFT2 prediction; the
gap diagnosis. The HTML is written from the Markdown (python-markdown) with every figure embedded
as a data URI, so the one file can be mailed to a colleague.
"""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path

import numpy as np
import pandas as pd

from ..aero import StructuredAeroModel
from ..catalog import GAIN_INDEX
from ..fileio import atomic_write_json, atomic_write_text
from ..ident.limits import plot_residual_map as plot_preflight_residual_map
from ..replay import compare, plot_replays
from ..report import (MAIN_GAINS, plot_characteristic_functions, plot_database_fit, plot_gain_uncertainty,
                      plot_reconstruction, save_figure)
from .pipeline import StudyResult

#: Channels of the replay and prediction tables.
TABLE_CHANNELS = ("alpha_rad", "beta_rad", "p_rad_s", "q_rad_s", "r_rad_s", "phi_rad", "theta_rad", "ax_m_s2",
                  "az_m_s2", "mach")
#: The derivatives whose uncertainty Fig. 13 compares.
SIGMA_GAINS = tuple(g for g in MAIN_GAINS if g[0] in ("CL.F_uw", "Cm.F_uw", "Cm.G_uq", "Cm.F_e1", "CL.F_uu",
                                                    "Cm.F_uu", "CD.F_uu", "Cn.F_uv"))
MACH = np.linspace(0.3, 1.6, 131)


def table1(result: StudyResult) -> pd.DataFrame:
    """Preflight value, estimate, both standard deviations, the truth and the error in corrected sigmas."""
    t = result.identification.table(result.truth)
    if len(t):
        t["error_in_sigma"] = (t["estimate"] - t["truth"]) / t["std_corrected"]
        t["preflight_error_in_sigma"] = (t["preflight"] - t["truth"]) / t["std_corrected"]
    return t


def replay_metrics(flight, runs) -> pd.DataFrame:
    """TIC per channel (rows) and parameter set (columns)."""
    m = compare(flight, runs)
    m = m[m["channel"].isin(TABLE_CHANNELS)]
    return m.pivot(index="channel", columns="params", values="tic").reindex(
        [c for c in TABLE_CHANNELS if c in set(m["channel"])])


def _md_table(frame: pd.DataFrame, fmt: dict[str, str] | None = None, index: bool = False) -> str:
    fmt = fmt or {}
    f = frame.reset_index() if index else frame
    cols = list(f.columns)
    lines = ["| " + " | ".join(str(c) for c in cols) + " |", "|" + "---|" * len(cols)]
    for row in f.itertuples(index=False):
        cells = []
        for c, v in zip(cols, row):
            if isinstance(v, (float, np.floating)):
                cells.append(format(v, fmt.get(c, ".4g")) if np.isfinite(v) else "—")
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_report(result: StudyResult, out: Path, browser_check: bool = True) -> dict:
    """Write the figures, ``report.md``, ``report.html`` and ``summary.json``; returns the summary."""
    from ..gap.report import markdown as gap_markdown
    from ..gap.report import plot_before_after, plot_hysteresis, plot_ranking, plot_residual_map

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    r = result
    m_pre, m_id, m_truth = (StructuredAeroModel(p) for p in (r.preflight, r.identification.params, r.truth))
    figs = {
        "database_fit.png": plot_database_fit(r.database, r.preflight),
        "preflight_residual_map.png": plot_preflight_residual_map(r.database, r.preflight),
        "characteristic_functions.png": plot_characteristic_functions(
            MACH, [("preflight (fit to the database)", m_pre.gains(MACH), m_pre.gain_uncertainty(MACH)),
                   ("identified from DTFT1", m_id.gains(MACH), m_id.gain_uncertainty(MACH)),
                   ("truth (synthetic world)", m_truth.gains(MACH), None)], MAIN_GAINS, GAIN_INDEX),
        "derivative_uncertainty.png": plot_gain_uncertainty(
            MACH, [("preflight database", m_pre.gain_uncertainty(MACH), "--"),
                   ("identified from DTFT1", m_id.gain_uncertainty(MACH), "-")], SIGMA_GAINS, GAIN_INDEX),
        "coefficients_dtft1.png": plot_reconstruction(r.identification, r.vehicle, r.dtft1),
        "replay_dtft1.png": plot_replays(r.dtft1, r.replay_dtft1,
                                         f"DTFT1: flight, identified and preflight replays "
                                         f"({r.config.replay_segment_s[0]:g}-{r.config.replay_segment_s[1]:g} s, "
                                         f"restarted every {r.config.replay_window_s:g} s)"),
        "predict_dtft2.png": plot_replays(r.dtft2, r.predict_dtft2,
                                          "DTFT2 predicted with the DTFT1 model (and the preflight one)"),
        "residual_map.png": plot_residual_map(r.diagnosis),
        "ranking.png": plot_ranking(r.diagnosis),
        "before_after.png": plot_before_after(r.diagnosis),
        "hysteresis.png": plot_hysteresis(r.diagnosis, r.vehicle),
    }
    for name, fig in figs.items():
        save_figure(fig, out / name)

    t1 = table1(r)
    fit = r.preflight_report.table()
    rep1 = replay_metrics(r.dtft1, r.replay_dtft1)
    rep2 = replay_metrics(r.dtft2, r.predict_dtft2)
    atomic_write_text(out / "table1.csv", t1.to_csv(index=False, float_format="%.6g"))
    atomic_write_text(out / "preflight_fit.csv", fit.to_csv(float_format="%.4f"))
    atomic_write_text(out / "replay_dtft1_tic.csv", rep1.to_csv(float_format="%.5f"))
    atomic_write_text(out / "predict_dtft2_tic.csv", rep2.to_csv(float_format="%.5f"))

    summary = _summary(r, t1, rep1, rep2)
    md = _markdown(r, t1, fit, rep1, rep2, gap_markdown(r.diagnosis, f"DTFT1 with {r.config.effect} withheld"))
    atomic_write_text(out / "report.md", md)
    atomic_write_text(out / "report.html", to_html(md, out, "aerosim study: FTB1 DTFT1"))
    if browser_check:
        from .browser import check_rendering

        summary["browser_check"] = check_rendering(out / "report.html", out / "report_first_screen.png")
    atomic_write_json(out / "summary.json", json.loads(json.dumps(summary, default=_jsonable)))
    return summary


def _jsonable(x):
    if hasattr(x, "item"):
        return x.item()
    return str(x)


def _tic_dict(frame: pd.DataFrame) -> dict:
    return {col: {ch: (float(v) if np.isfinite(v) else None) for ch, v in frame[col].items()} for col in frame.columns}


def _summary(r: StudyResult, t1, rep1, rep2) -> dict:
    fit = r.preflight_report
    ident = r.identification
    return {
        "command": "study", "config": r.config.as_dict(), "vehicle": r.vehicle.name,
        "seconds": round(r.seconds, 2), "stages": [s.as_dict() for s in r.stages],
        "database": {"rows": len(r.database), "sweeps": r.database.sweep_names},
        "preflight_fit": {"fit_error_pct": {c: {"max": round(fit.max_error_pct[c], 4),
                                                "rms": round(fit.rms_error_pct[c], 4)} for c in fit.max_error_pct},
                          "limits": r.limits.as_dict()},
        "identification": {
            "selected": int(len(t1)),
            "rejected": {w.name: w.rejected for w in ident.windows.values()},
            "table1": t1.to_dict("records"),
            "median_abs_error_in_sigma": float(np.median(np.abs(t1["error_in_sigma"]))) if len(t1) else None,
            "within_2_sigma": float(np.mean(np.abs(t1["error_in_sigma"]) <= 2)) if len(t1) else None,
        },
        "replay_dtft1": {"segment_s": list(r.config.replay_segment_s), "tic": _tic_dict(rep1)},
        "predict_dtft2": {"segment_s": [r.predict_dtft2[0].windows[0][0], r.predict_dtft2[0].windows[-1][1]],
                          "tic": _tic_dict(rep2)},
        "diagnosis": {"withheld_effect": r.config.effect, **r.diagnosis.summary()},
    }


def _markdown(r: StudyResult, t1, fit, rep1, rep2, gap_md: str) -> str:
    c = r.config
    rows = sum(1 for s in r.stages if not s.cached)
    stages = " · ".join(f"{s.name} {s.compute_seconds:.1f} s{' (cached)' if s.cached else ''}" for s in r.stages)
    d = r.diagnosis
    answer = " + ".join(s.name for s in d.accepted) or "none"
    others = [a["effect"] for a in getattr(d, "answer_set", [])[1:]]   # (a diagnosis cached before answer sets: none)
    undecided = f" (the held-out data cannot tell it from {', '.join(others)})" if others else ""
    q1 = rep1.loc["q_rad_s"] if "q_rad_s" in rep1.index else None
    q2 = rep2.loc["q_rad_s"] if "q_rad_s" in rep2.index else None
    lines = [
        f"# aerosim study: {r.vehicle.name}, DTFT1 identification, DTFT2 prediction, gap diagnosis", "",
        "Synthetic data: the preflight database and the flights are the documented stand-in of "
        "`aerosim.world` (the real CIRA database and DTFT1 data are not public); only the *truth* columns "
        "below come from the world. Identification, replay and diagnosis saw the measured channels only.", "",
        f"This run: {r.seconds:.0f} s, {rows} of {len(r.stages)} stages computed, the others from the cache; "
        f"each stage's compute time: {stages}.", "",
        "## At a glance", "",
        f"- preflight fit to {len(r.database)} database rows: worst coefficient error "
        f"{max(r.preflight_report.max_error_pct.values()):.2f} % of its range;",
        f"- DTFT1 identification: {len(t1)} parameters selected; median |estimate − truth| = "
        f"{np.median(np.abs(t1['error_in_sigma'])):.2f} corrected σ;" if len(t1) else "- no parameter identified;",
        (f"- DTFT1 replay, pitch rate TIC: preflight {q1['preflight']:.3f} → identified {q1['identified']:.3f};"
         if q1 is not None else None),
        (f"- DTFT2 predicted with the DTFT1 model, pitch rate TIC: preflight {q2['preflight']:.3f} → "
         f"identified {q2['identified']:.3f};" if q2 is not None else None),
        f"- gap diagnosis of a DTFT1 flight with **{c.effect}** withheld from the model: answer **{answer}**{undecided}.", "",
        "## 1. Preflight fit to the aerodynamic database (Eq. 32)", "",
        "Error of the structured model against the database, per coefficient, in % of the coefficient's range:", "",
        _md_table(fit.rename_axis("coefficient"), {}, index=True), "",
        "![database fit](database_fit.png)", "",
        "Where the model cannot follow the database: per coefficient the basis limit (the model's terms with a "
        "free gain at every Mach number), Eq. 16's limit (every parameter of the coefficient fitted at once) and "
        "the achieved error, in % of range (`aerosim.ident.limits`):", "",
        r.limits.markdown(), "",
        "![preflight residual map](preflight_residual_map.png)", "",
        "## 2. Characteristic functions against Mach (Figs. 5–8)", "",
        "Preflight (fit to the database) and identified from DTFT1, each with its 1σ band; the world's truth dashed "
        "for reference. DTFT1 flew Mach "
        f"{float(r.dtft1.frame['mach'].min()):.2f}–{float(r.dtft1.frame['mach'].max()):.2f}.", "",
        "![characteristic functions](characteristic_functions.png)", "",
        "## 3. Uncertainty of the main derivatives (Fig. 13)", "",
        "![derivative uncertainty](derivative_uncertainty.png)", "",
        "## 4. Identified parameters (Table 1)", "",
        "Conventional σ: Cramér–Rao bound for white residuals; corrected σ: for the coloured residuals "
        "(Morelli & Klein). Errors against the synthetic truth in corrected σ.", "",
        _md_table(t1, {"preflight": ".4g", "estimate": ".4g", "std_conventional": ".2g", "std_corrected": ".2g",
                       "truth": ".4g", "error_in_sigma": "+.2f", "preflight_error_in_sigma": "+.1f"}), "",
        "## 5. Coefficients along DTFT1 (Fig. 14)", "",
        "![coefficients](coefficients_dtft1.png)", "",
        "## 6. DTFT1 replay (Fig. 15)", "",
        "Theil inequality coefficient per channel (0 = perfect):", "",
        _md_table(rep1, {}, index=True), "", "![DTFT1 replay](replay_dtft1.png)", "",
        "## 7. DTFT2 predicted with the DTFT1 model", "",
        "A second, longer flight to higher Mach with an alpha sweep and sideslip turns, never used for fitting:", "",
        _md_table(rep2, {}, index=True), "", "![DTFT2 prediction](predict_dtft2.png)", "",
        "## 8. Gap diagnosis", "",
        "The reference model is the DTFT1 model of section 4.", "",
    ]
    gap = re.sub(r"^(#+) ", lambda m: "#" * min(len(m.group(1)) + 2, 6) + " ", gap_md, flags=re.M)
    lines += [gap, ""]
    return "\n".join(x for x in lines if x is not None) + "\n"


_CSS = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; max-width: 1180px; margin: 1.5em auto;
       padding: 0 1.2em; color: #1d2329; line-height: 1.45; }
h1 { font-size: 1.6em; border-bottom: 2px solid #2c5d8a; padding-bottom: .3em; }
h2 { font-size: 1.3em; margin-top: 2em; color: #2c5d8a; border-bottom: 1px solid #d5dde5; }
h3, h4 { font-size: 1.1em; }
img { max-width: 100%; height: auto; display: block; margin: .6em 0; }
.scroll { overflow-x: auto; max-width: 100%; }
table { border-collapse: collapse; font-size: .84em; margin: .6em 0; }
th, td { border: 1px solid #d5dde5; padding: .22em .55em; text-align: right; white-space: nowrap; }
th { background: #eef3f8; }
td:first-child, th:first-child { text-align: left; }
code { background: #f3f5f7; padding: 0 .25em; }
"""

_CHECK = """
<script>
window.addEventListener('load', function () {
  var root = document.documentElement, width = root.clientWidth;
  var imgs = Array.prototype.slice.call(document.images);
  var blocks = Array.prototype.slice.call(document.querySelectorAll('body > *, .scroll, img'));
  var result = {images: imgs.length,
                broken: imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); }).length,
                page_overflow_px: root.scrollWidth - width,
                overflowing: blocks.filter(function (e) { return e.getBoundingClientRect().right > width + 1; }).length};
  document.body.setAttribute('data-render-check', JSON.stringify(result));
});
</script>
"""


def to_html(md: str, folder: Path, title: str) -> str:
    """The Markdown as one self-contained page: tables wrapped to scroll, figures as data URIs."""
    import markdown

    body = markdown.markdown(md, extensions=["tables"], output_format="html")
    body = re.sub(r"<table>", '<div class="scroll"><table>', body)
    body = re.sub(r"</table>", "</table></div>", body)

    def embed(m):
        src = m.group(1)
        path = Path(folder) / src
        if not path.is_file():
            return m.group(0)
        data = base64.b64encode(path.read_bytes()).decode()
        return f'src="data:image/png;base64,{data}"'

    body = re.sub(r'src="([^"]+\.png)"', embed, body)
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
            f"<title>{title}</title><style>{_CSS}</style></head>\n<body>\n{body}\n{_CHECK}</body></html>\n")
