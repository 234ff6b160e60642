"""Check that a report renders in a real browser: headless Chromium loads the page, its own
script reports how many figures loaded and whether anything is wider than the window, and a
screenshot of the first screen is taken.

Chromium is found on the PATH (``chromium``, ``chromium-browser``, ``google-chrome``); without it
the check says so (``{"ran": False, ...}``) instead of failing the report.
"""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
#: Flags for a closed network and a root user (background networking would be refused, sandbox unavailable).
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars")
WINDOW = (1280, 900)


def find_browser() -> str | None:
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    return None


def _run(browser: str, args: list[str], timeout: float) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory(prefix="aerosim-chromium-") as profile:
        return subprocess.run([browser, *FLAGS, f"--user-data-dir={profile}",
                               f"--window-size={WINDOW[0]},{WINDOW[1]}", *args],
                              capture_output=True, text=True, timeout=timeout)


def check_rendering(page: Path, screenshot: Path | None = None, timeout: float = 90.0) -> dict:
    """Load ``page`` in headless Chromium; the figures' and the layout's state, and a screenshot."""
    browser = find_browser()
    if browser is None:
        return {"ran": False, "reason": "no Chromium on the PATH (apt-get install chromium)"}
    url = Path(page).resolve().as_uri()
    try:
        dom = _run(browser, ["--virtual-time-budget=15000", "--dump-dom", url], timeout)
    except subprocess.TimeoutExpired:
        return {"ran": False, "reason": f"Chromium did not finish within {timeout:g} s"}
    m = re.search(r'data-render-check="([^"]*)"', dom.stdout)
    if m is None:
        return {"ran": True, "ok": False, "reason": "the page's check script did not report",
                "stderr": dom.stderr[-500:]}
    result = json.loads(html.unescape(m.group(1)))
    result["ran"] = True
    result["window"] = list(WINDOW)
    result["ok"] = bool(result["images"] > 0 and result["broken"] == 0 and result["page_overflow_px"] <= 0
                        and result["overflowing"] == 0)
    if screenshot is not None:
        shot = Path(screenshot).resolve()
        tmp = shot.with_name(f".{shot.name}.tmp.png")
        try:
            _run(browser, [f"--screenshot={tmp}", url], timeout)
            if tmp.is_file() and tmp.stat().st_size > 0:
                tmp.replace(shot)
                result["screenshot"] = shot.name
        except subprocess.TimeoutExpired:
            result["screenshot"] = None
        finally:
            tmp.unlink(missing_ok=True)
    return result
