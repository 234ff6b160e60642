"""The diagnosis report: figures (residual map, ranking chart, before/after replay) and a page
a flight-test engineer reads top to bottom — where, which, how far."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..catalog import COEFFICIENTS
from .candidates import BEYOND_ENVELOPE, MODEL_ERRORS
from .engine import GAP_CHANNELS
from .where import LABEL


#: The residual map's colour scale reaches at least this many explained sigma, the same on every
#: panel: a flight whose residuals are within their 1 sigma looks pale, not as saturated as one
#: whose residuals are ten sigma off.
MAP_SIGMAS = 3.0


def map_colour_limit(m: pd.DataFrame) -> float:
    """The residual map's shared colour limit [explained sigma]: :data:`MAP_SIGMAS`, or the largest
    |mean residual| of any panel beyond it."""
    values = [np.abs(m[c].to_numpy(float)) for c in COEFFICIENTS if c in m and len(m)]
    peak = max((float(np.nanmax(v)) for v in values if np.isfinite(v).any()), default=0.0)
    return max(MAP_SIGMAS, peak)


def plot_residual_map(diag):
    """Mean coefficient residual over Mach x alpha, in explained 1 sigma (one panel per coefficient,
    one colour scale for all: :func:`map_colour_limit`)."""
    from ..report import _pyplot

    plt = _pyplot()
    m = diag.residual_map
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), sharex=True, sharey=True)
    lim = map_colour_limit(m) if not m.empty else MAP_SIGMAS
    sc = None
    for ax, c in zip(axes.ravel(), COEFFICIENTS):
        if m.empty:
            continue
        sc = ax.scatter(m["mach"], m["alpha_deg"], c=m[c], cmap="RdBu_r", vmin=-lim, vmax=lim, s=60, marker="s")
        ax.set_title(f"{LABEL[c]} residual / explained σ", fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("Mach")
    for ax in axes[:, 0]:
        ax.set_ylabel("α [deg]")
    fig.suptitle("Where: reconstructed minus modelled coefficients over Mach × α "
                 f"(one scale, ±{lim:.1f} σ)", fontsize=11)
    fig.tight_layout()
    if sc is not None:
        fig.colorbar(sc, ax=axes.ravel().tolist(), fraction=0.025, pad=0.02, label="mean residual / explained σ")
    return fig


def plot_spectra(diag, vehicle):
    """The base replay's residual spectra over their sensors' white-noise level, one line per
    channel, with the band and the threshold of the ``unexplained`` check (:mod:`.unexplained`): a
    right model leaves about 1 above the rigid-body band; a flagged channel is drawn bold."""
    from ..report import _pyplot
    from .unexplained import HIGH_FREQUENCY_HZ, SPECTRAL_RATIO, residual_spectra

    plt = _pyplot()
    flagged = {u["channel"] for u in getattr(diag, "unexplained", []) if u["check"] == "spectrum"}
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for c, (freq, level) in residual_spectra(diag.replay_residuals, vehicle).items():
        bold = c in flagged
        ax.semilogy(freq, level, lw=2.0 if bold else 0.8, alpha=1.0 if bold else 0.6,
                    label=LABEL.get(c, c) + (" (beyond the noise)" if bold else ""))
    ax.axvspan(HIGH_FREQUENCY_HZ, ax.get_xlim()[1], color="0.9", zorder=0)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.axhline(SPECTRAL_RATIO, color="C3", lw=0.8, ls="--", label=f"threshold (×{SPECTRAL_RATIO:g}, band mean)")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("residual PSD / sensor white noise")
    ax.set_title(f"Unexplained? Replay residual spectra (shaded: above {HIGH_FREQUENCY_HZ:g} Hz, beyond "
                 "the rigid-body modes)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    return fig


def plot_ranking(diag):
    """Held-out score of every candidate, significant ones filled."""
    from ..report import _pyplot

    plt = _pyplot()
    ranking = [s for s in diag.ranking if s.name != "none"]
    fig, ax = plt.subplots(figsize=(8, 0.35 * len(ranking) + 1.2))
    y = np.arange(len(ranking))[::-1]
    scores = [s.score for s in ranking]
    colors = ["C3" if s.significant else "0.75" for s in ranking]
    ax.barh(y, scores, color=colors)
    ax.set_yticks(y, [s.name for s in ranking], fontsize=8)
    ax.axvline(0, color="k", lw=0.6)
    ax.set_xlabel("held-out score: share of the held-out gap removed")
    ax.set_title("Which: candidate effects, fitted and scored on held-out data (red: significant)", fontsize=10)
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    return fig


def plot_before_after(diag, channels=("alpha_rad", "q_rad_s", "theta_rad", "az_m_s2", "ax_m_s2", "p_rad_s")):
    """Measured, base model and base model + accepted effects on the held-out rows."""
    from ..report import _pyplot

    plt = _pyplot()
    h = diag.heldout
    chans = [c for c in channels if c in set(h["channel"])]
    fig, axes = plt.subplots(len(chans), 1, figsize=(11, 1.8 * len(chans) + 0.6), sharex=True, squeeze=False)
    effect = " + ".join(s.name for s in diag.accepted) or "no effect"
    for ax, c in zip(axes[:, 0], chans):
        g = h[h["channel"] == c].sort_values("time_s")
        k, unit = GAP_CHANNELS[c]
        held = g["heldout"].to_numpy()
        ax.plot(g["time_s"], g["measured"] * k, ".", ms=1.5, color="k", label="flight")
        ax.plot(g["time_s"], np.where(held, g["before"], np.nan) * k, lw=0.9, color="C0", label="model (held-out)")
        if any(s.significant for s in diag.reidentified):
            ax.plot(g["time_s"], np.where(held, g["effect"], np.nan) * k, lw=0.7, color="C2", ls="--",
                    label=f"model + {effect}, base held")
        ax.plot(g["time_s"], np.where(held, g["after"], np.nan) * k, lw=0.9, color="C3",
                label=f"model + {effect}" + (", re-identified" if any(s.significant for s in diag.reidentified) else "") + " (held-out)")
        ax.set_ylabel(f"{LABEL.get(c, c)} [{unit}]", fontsize=8)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=8)
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=7, ncol=4)
    fig.suptitle("How far: held-out replay before and after adding the effect", fontsize=11)
    fig.tight_layout()
    return fig


def plot_hysteresis(diag, vehicle, coefficients=("CL", "Cm")):
    """Coefficients against alpha while alpha rises and while it falls — the step-1 reconstruction,
    the base model and, when the library fitted it, the model with the flow-separation candidate —
    and below them the reconstruction's residual from the base model against alpha, split by the sign
    of alpha-dot: a hysteresis loop shows as two branches."""
    from ..report import _pyplot
    from .candidates import separation_increments

    plt = _pyplot()
    f = diag.coefficient_residuals.sort_values("time_s")
    a = np.degrees(f["alpha_rad"].to_numpy())
    adot = f["alphadot_hat"].to_numpy()
    # the sign of alpha-dot from a smoothed alpha (the reconstruction's derivative is noisy)
    k = max(int(round(1.0 / max(np.median(np.diff(f["time_s"])), 1e-3))), 1)
    smooth = np.convolve(f["alpha_rad"].to_numpy(), np.ones(k) / k, mode="same")
    rising = np.gradient(smooth) > 0
    sep = next((s for s in diag.ranking if s.name == "flow_separation"), None)
    extra = None
    if sep is not None and sep.parameters:
        extra = separation_increments(list(sep.parameters.values()), f["alpha_rad"].to_numpy(), adot,
                                      f["tas_m_s"].to_numpy(), f["time_s"].to_numpy(), vehicle.length_m)
    col = {"CD": 0, "CL": 1, "Cm": 2}
    fig, axes = plt.subplots(2, len(coefficients), figsize=(6.2 * len(coefficients), 7.2), squeeze=False)
    for j, c in enumerate(coefficients):
        y = f[c].to_numpy() + f[f"model_{c}"].to_numpy()
        ax = axes[0, j]
        for mask, label, color in ((rising, "α rising", "C3"), (~rising, "α falling", "C0")):
            ax.plot(a[mask], y[mask], ".", ms=1.5, color=color, alpha=0.5, label=f"flight (step 1), {label}")
        ax.plot(a, f[f"model_{c}"], ".", ms=1.0, color="0.4", label="base model")
        if extra is not None and c in col:
            m = f[f"model_{c}"].to_numpy() + extra[:, col[c]]
            for mask, color in ((rising, "C1"), (~rising, "C2")):
                ax.plot(a[mask], m[mask], ".", ms=1.0, color=color,
                        label=f"+ flow_separation, {'rising' if color == 'C1' else 'falling'}"
                        + ("" if sep.significant else " (not significant)"))
        ax.set_ylabel(c)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, markerscale=6)
        r = f[c].to_numpy()
        ax = axes[1, j]
        ax.plot(a[rising], r[rising], ".", ms=1.5, color="C3", alpha=0.5, label="α̇ > 0")
        ax.plot(a[~rising], r[~rising], ".", ms=1.5, color="C0", alpha=0.5, label="α̇ < 0")
        ax.axhline(0.0, color="0.5", lw=0.6)
        ax.set_ylabel(f"{c} residual (step 1 − base model)")
        ax.set_xlabel("α [deg]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, markerscale=6)
    fig.suptitle("Coefficients against α, rising and falling", fontsize=11)
    fig.tight_layout()
    return fig


def markdown(diag, flight_label: str) -> str:
    """The report text: where, which, how far."""
    lines = [f"# Gap diagnosis of {flight_label}", "",
             f"Segment {diag.segment[0]:g}-{diag.segment[1]:g} s; held-out data: {diag.folds}; "
             f"{diag.seconds:.0f} s, {diag.replays} replay windows.", ""]
    found = getattr(diag, "unexplained", [])
    gone = {c["effect"]: c for c in getattr(diag, "collapsed", [])}
    answer = " + ".join(f"**{gone[s.name]['answer']}** ({s.name} collapsed)" if s.name in gone else f"**{s.name}**"
                        for s in diag.accepted) or "**none** (nothing significant)"
    if diag.top == "unexplained":
        answer = "**unexplained** (nothing in the library explains what the data show)" + (
            " + " + " + ".join(f"**{s.name}**" for s in diag.accepted) if diag.accepted else "")
    lines += [f"**Answer:** {answer}.", ""]
    if found:
        removal = diag.best_removal()
        best = next((s.name for s in diag.ranking if s.name != "none" and s.channel_scores), None)
        lines += ["**Beyond the sensor noise** (against vehicle.toml's 1 sigma; "
                  + ("no effect of the library explains it" if diag.top == "unexplained" else "besides the answer")
                  + "):", ""]
        for u in found[:6]:
            share = removal.get(u["channel"])
            lines.append(f"- {u['what']}" + (f"; the best candidate ({best}) removes {100 * share:.0f} % of "
                                             f"its held-out gap" if share is not None and best else ""))
        lines.append("")
    for c in gone.values():
        axes = " and ".join(c["axes"])
        amps = ", ".join(f"{n} = {v:+.3g} ± {sd:.2g}" for n, (v, sd) in c["amplitudes"].items())
        top = ", ".join(f"{n} = {v:+.3g} ± {sd:.2g}" for n, (v, sd) in list(c["corrections"].items())[:4])
        lines += [f"**Your model is wrong here ({axes}), not {c['effect']}:** refitted together with the "
                  f"{axes} derivatives, {c['effect']} keeps none of its amplitude ({amps}: within "
                  f"{c['sigmas']:g} σ of zero) and the improvement comes from the derivative corrections "
                  f"({top}). Re-identify those derivatives on this flight (output error) before looking for "
                  "an effect.", ""]
    for i, s in enumerate(diag.accepted):
        if s.name not in MODEL_ERRORS:
            continue
        axis = MODEL_ERRORS[s.name].axes[0]
        than = ("better than any unmodelled effect" if i == 0 else
                f"left after {' + '.join(a.name for a in diag.accepted[:i])} better than any other candidate")
        if s.name == BEYOND_ENVELOPE.name:
            flown = next((o for o in diag.outside_envelope if o["quantity"] == "alpha_deg"), None)
            where = (f" (flown to {flown['flown'][1]:.1f}°, identified to {flown['identified'][1]:.1f}°)"
                     if flown else "")
            lines += [f"**Your model is wrong here, outside its identified envelope:** the flight flies α above "
                      f"the range the parameter set was identified on{where}, and increments of C_L, C_m and "
                      f"C_D growing with α − α_max explain the held-out data {than}: "
                      + ", ".join(f"{k} = {v:+.4g}" for k, v in s.parameters.items())
                      + ". Re-identify C_L, C_m and C_D on this flight (output error) before looking for an effect.",
                      ""]
            continue
        lines += [f"**Your model is wrong here ({axis}):** constant corrections of the {axis} derivatives "
                  f"explain the held-out data {than}: "
                  + ", ".join(f"{k} = {v:+.4g}" for k, v in s.parameters.items())
                  + f". Re-identify the {axis} derivatives on this flight (output error) before looking for "
                    "an effect.", ""]
    answer_set = getattr(diag, "answer_set", [])
    if len(answer_set) > 1:
        first, others = answer_set[0], answer_set[1:]
        lines += [f"**Not separable:** the held-out data cannot tell {first['effect']} from "
                  + ", ".join(f"{a['effect']} (its lead {a['lead']:+.3f} ± {a['lead_se']:.3f} in held-out score)"
                              for a in others)
                  + f". The answer is one of {', '.join(a['effect'] for a in answer_set)}; {first['effect']} "
                    "was carried forward"
                  + (" (the flight leaves the envelope the parameters were identified on: the base model's "
                     "error there comes before any effect)" if first["effect"] in MODEL_ERRORS
                     and getattr(diag, "outside_envelope", None) else "") + ".", ""]
        nxt = getattr(diag, "next_input", None)
        if nxt and nxt.get("input"):
            a, b = nxt["pair"]
            lines += [f"**What to fly next:** {nxt['input']['description']}. Flown on this record with each "
                      f"hypothesis as fitted here, it is predicted to separate them by {nxt['predicted_lead']:.3f} "
                      f"in held-out score ({a} true, {b} refitted to it, the least separated pair), their responses "
                      f"by {nxt['separation_sigma']:.2f} σ of sensor noise RMS — against {nxt['flown_lead']:.4f} and "
                      f"{nxt['flown_separation_sigma']:.2f} σ for the record as flown. The prediction holds the "
                      "hypotheses' shapes at their fitted values and flies them without turbulence or noise (what "
                      "they left unexplained of this record is kept in the gap); of "
                      f"{len(nxt['trials'])} trial inputs (doublets and multisines on each pseudo-control, within "
                      "the surfaces' limits) this one separates best.", ""]
    outside = getattr(diag, "outside_envelope", [])
    if outside:
        unit = {"mach": "", "alpha_deg": "°", "beta_deg": "°", "q_hat": "", "de_deg": "°"}
        name = {"mach": "Mach", "alpha_deg": "α", "beta_deg": "β", "q_hat": "q̂", "de_deg": "δe"}
        lines += ["**Outside the identified envelope:** this flight goes where the parameter set was not "
                  "identified — " + "; ".join(
                      f"{name[o['quantity']]} {o['flown'][0]:.3g}–{o['flown'][1]:.3g}{unit[o['quantity']]} flown "
                      f"against {o['identified'][0]:.3g}–{o['identified'][1]:.3g}{unit[o['quantity']]} identified"
                      for o in outside)
                  + ". The model's derivatives are extrapolated there: a gap in that region is first a reason to "
                    "re-identify on this flight, before it is an effect.", ""]
    if getattr(diag, "excluded", None):
        lines += ["Not offered, as they contradict what the vehicle description declares known: "
                  + "; ".join(f"{n} ({why})" for n, why in diag.excluded.items()) + ".", ""]
    if diag.corrections is not None:
        lines += ["The parameter set left some axes unidentified; their derivatives were refitted into the base "
                  "model first (a parameter error is not an unmodelled effect): "
                  + ", ".join(f"{k} = {v:+.4g}" for k, v in diag.corrections.parameters.items()) + ".", ""]
    lines += ["## Where", "", "| signal | region | concentration | RMS / explained | runs p | whiteness p |",
              "|---|---|---|---|---|---|"]
    for r in diag.regions:
        lines.append(f"| {LABEL.get(r['signal'], r['signal'])} ({r['kind']}) | {r['description']} | "
                     f"{r['concentration']:.2f} | {r['ratio_to_explained']:.2f} | {r['p_runs']:.1e} | "
                     f"{r['p_whiteness']:.1e} |")
    if not diag.regions:
        lines.append("| — | no region stands out | | | | |")
    lines += ["", "![residual map](residual_map.png)", "", "![hysteresis](hysteresis.png)", "", "## Which", "",
              "| rank | effect | acts on | held-out score | p (F test) | significant | fitted parameters (1σ) |",
              "|---|---|---|---|---|---|---|"]
    for i, s in enumerate(diag.ranking, 1):
        pars = s.note or ", ".join(f"{k} = {v:.4g} ± {diag_std(s, k):.2g} {s.units.get(k, '')}".rstrip()
                                   for k, v in s.parameters.items())
        lines.append(f"| {i} | {s.name} | {s.acts_on} | {s.score:.3f} | {s.p_value:.1e} | "
                     f"{'yes' if s.significant else 'no'} | {pars} |")
    lines += ["", "![ranking](ranking.png)", "", "## How far", ""]
    for s in diag.reidentified:
        pars = ", ".join(f"{k} = {v:.4g} ± {diag_std(s, k):.2g} {s.units.get(k, '')}".rstrip()
                         for k, v in s.parameters.items())
        verdict = ("kept: it predicts the held-out data significantly better than the effect alone"
                   if s.significant else "not kept: no significant held-out improvement over the effect "
                   "alone, so the base parameters stand")
        lines += [f"Re-identified with {s.name.split('+')[0]} in the model (its parameters and the main "
                  f"derivatives of the axes it acts on refitted together, same folds): held-out score "
                  f"{s.score:.3f}, p = {s.p_value:.1e} against the effect alone — {verdict}. {pars}.", ""]
    lines += ["| channel | held-out TIC before | effect added, base held | final model | RMS before | final |",
              "|---|---|---|---|---|---|"]
    for c, b in diag.gap_before.items():
        a, e = diag.gap_after[c], diag.gap_after_effect[c]
        k, unit = GAP_CHANNELS[c]
        lines.append(f"| {LABEL.get(c, c)} | {b['tic']:.4f} | {e['tic']:.4f} | {a['tic']:.4f} | "
                     f"{b['rms'] * k:.4g} {unit} | {a['rms'] * k:.4g} {unit} |")
    lines += ["", "![before and after](before_after.png)", ""]
    return "\n".join(lines)


def diag_std(score, name: str) -> float:
    v = score.std.get(name)
    return float(v) if v is not None and np.isfinite(v) else float("nan")
