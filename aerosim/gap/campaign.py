"""A campaign: the same model diagnosed on many flights, and the effects ranked across them.

Each flight is diagnosed on its own (:func:`aerosim.gap.diagnose`, its candidates on the local pool
or the Dask cluster); the campaign then counts, per hypothesis, the flights where it was the
answer and where it was significant, with its median held-out score. An effect that is the answer
on most flights is a defect of the model; one that appears on a single flight belongs to that
flight (a gust, a sensor fault).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..flightdata import FlightData
from ..params import ParameterSet
from ..vehicle import Vehicle
from .diagnose import Diagnosis, diagnose


@dataclass
class Campaign:
    """Per flight its diagnosis; ``table`` the effects across them."""

    names: list[str]
    diagnoses: list[Diagnosis]

    @property
    def table(self) -> pd.DataFrame:
        """One row per hypothesis: flights where it was the answer, where significant, its median
        and best held-out score; sorted by answers, then significance, then median score."""
        rows: dict[str, dict] = {}
        for d in self.diagnoses:
            for s in d.ranking:
                r = rows.setdefault(s.name, {"effect": s.name, "answer": 0, "significant": 0, "scores": []})
                r["significant"] += bool(s.significant)
                r["scores"].append(float(s.score))
            if d.top == "unexplained":   # nothing of the library: a row of its own, with no score
                rows.setdefault("unexplained", {"effect": "unexplained", "answer": 0, "significant": 0, "scores": []})
            if d.top in rows:
                rows[d.top]["answer"] += 1
        out = pd.DataFrame([{"effect": r["effect"], "answer": r["answer"], "significant": r["significant"],
                             "flights": len(r["scores"]),
                             "median_score": float(np.median(r["scores"])) if r["scores"] else float("nan"),
                             "best_score": float(np.max(r["scores"])) if r["scores"] else float("nan")}
                            for r in rows.values()])
        return out.sort_values(["answer", "significant", "median_score"], ascending=False, ignore_index=True)

    def summary(self) -> dict:
        return {"flights": [{"flight": n, "segment_s": list(d.segment), "top": d.top,
                             "accepted": [s.name for s in d.accepted], "seconds": round(d.seconds, 2)}
                            for n, d in zip(self.names, self.diagnoses)],
                "ranking": self.table.to_dict(orient="records")}

    def markdown(self) -> str:
        t = self.table
        lines = ["# Gap diagnosis of a campaign", "",
                 f"{len(self.names)} flights, each diagnosed on its own; the effects ranked across them "
                 "(answer: the flight's first-round answer; significant: passed the flight's test).", "",
                 "| flight | segment [s] | answer | accepted |", "|---|---|---|---|"]
        for n, d in zip(self.names, self.diagnoses):
            lines.append(f"| {n} | {d.segment[0]:g}-{d.segment[1]:g} | {d.top} | {', '.join(s.name for s in d.accepted) or '—'} |")
        lines += ["", "| effect | answer on | significant on | median score | best score |", "|---|---:|---:|---:|---:|"]
        for r in t.itertuples():
            lines.append(f"| {r.effect} | {r.answer}/{len(self.names)} | {r.significant}/{r.flights} | "
                         f"{r.median_score:.3f} | {r.best_score:.3f} |")
        return "\n".join(lines) + "\n"


def _diagnose_flight(flight: FlightData, vehicle: Vehicle, params: ParameterSet, kw: dict) -> Diagnosis:
    """One flight of a campaign on a Dask worker: its candidates one after the other there."""
    return diagnose(flight, vehicle, params, workers=1, **kw)


def diagnose_campaign(flights: list[tuple[str, FlightData]], vehicle: Vehicle, params: ParameterSet,
                      progress=None, scheduler=None, **kw) -> Campaign:
    """Diagnose each ``(name, flight)`` with the same model; ``kw`` as :func:`diagnose` (a
    ``start``/``end`` applies to every flight).

    On the local pool the flights are diagnosed one after the other, each flight's candidates side
    by side (``workers``); on a Dask cluster (``scheduler``: an address or a ``distributed.Client``)
    the flights side by side, one per worker, each flight's candidates one after the other there —
    the same answers either way (a diagnosis is a pure function of its flight, model and options)."""
    say = progress or (lambda m: None)
    names = [n for n, _ in flights]
    if scheduler is None or len(flights) < 2:
        out = []
        for i, (name, flight) in enumerate(flights):
            say(f"flight {i + 1}/{len(flights)}: {name}")
            out.append(diagnose(flight, vehicle, params, progress=lambda m, n=name: say(f"{n}: {m}"),
                                scheduler=scheduler, **kw))
        return Campaign(names, out)
    import time

    from distributed import as_completed

    from ..workers import dask_client

    kw = {k: v for k, v in kw.items() if k != "workers"}
    t0 = time.perf_counter()
    done: dict[int, Diagnosis] = {}
    with dask_client(scheduler) as client:
        futures = {client.submit(_diagnose_flight, flight, vehicle, params, kw, pure=False): i
                   for i, (_, flight) in enumerate(flights)}
        say(f"{len(flights)} flights on the Dask cluster")
        for fut in as_completed(list(futures)):
            i = futures[fut]
            done[i] = fut.result()
            elapsed = time.perf_counter() - t0
            left = elapsed / len(done) * (len(flights) - len(done))
            say(f"flight {names[i]} done ({len(done)}/{len(flights)}): {done[i].top}; "
                f"{elapsed:.0f} s, about {left:.0f} s left")
    return Campaign(names, [done[i] for i in range(len(flights))])
