"""A real browser works through an interactive lesson in JupyterLab.

Starts JupyterLab on localhost, opens a lesson in headless Chromium (Debian's
``chromium`` package driven by Playwright with ``executable_path``; no browser
download), runs every cell, moves a slider and checks that the plot changed.
The screenshot is kept in ``artifacts/`` as a CI artifact.

Needs ``/usr/bin/chromium`` (``.ci/system-packages`` installs it) and the
``playwright`` Python package (the ``dev`` extra).  Outside CI the test is
skipped when either is missing; in CI (``CI=true``) a missing piece fails.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
LESSON = "course/lessons/00_welcome.ipynb"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARTIFACTS = REPO / "artifacts"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
]


KERNEL_READY = """() => {
  const w = window.jupyterapp.shell.currentWidget;
  const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
  return !!(k && w.sessionContext.isReady && k.connectionStatus === 'connected'
            && k.status === 'idle');
}"""
CELLS_RAN = """() => Array.from(document.querySelectorAll('.jp-InputPrompt'))
  .some(e => /\\[[0-9*]+\\]/.test(e.textContent))"""


def _missing():
    try:
        import playwright  # noqa: F401
    except ImportError:
        return "the playwright package is not installed"
    if not os.path.exists(CHROMIUM):
        return "Debian's chromium is not installed (apt-get install chromium)"
    return None


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def jupyter(tmp_path):
    # serve a copy, so JupyterLab's autosave never writes outputs into the repository
    root = tmp_path / "root"
    (root / Path(LESSON).parent).mkdir(parents=True)
    shutil.copy(REPO / LESSON, root / LESSON)
    port, token = _free_port(), "masstest"
    env = dict(
        os.environ,
        JUPYTER_CONFIG_DIR=str(tmp_path / "cfg"),
        JUPYTER_RUNTIME_DIR=str(tmp_path / "rt"),
    )
    cmd = [
        sys.executable,
        "-m",
        "jupyter",
        "lab",
        "--no-browser",
        "--allow-root",
        "--ServerApp.ip=127.0.0.1",
        f"--ServerApp.port={port}",
        f"--ServerApp.token={token}",
        f"--ServerApp.root_dir={root}",
        "--LabApp.expose_app_in_browser=True",
        "--LabApp.news_url=None",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
    ]
    log = open(tmp_path / "jupyter.log", "w")
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2)
                break
            except OSError:
                if proc.poll() is not None:
                    raise RuntimeError((tmp_path / "jupyter.log").read_text()) from None
                time.sleep(0.5)
        else:
            raise RuntimeError("JupyterLab did not start within 60 s")
        yield base, token
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


def test_lesson_slider_changes_plot_in_real_browser(jupyter):
    why = _missing()
    if why:
        if os.environ.get("CI") == "true":
            pytest.fail(f"browser test cannot run in CI: {why}")
        pytest.skip(why)
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    from playwright.sync_api import sync_playwright

    base, token = jupyter
    ARTIFACTS.mkdir(exist_ok=True)
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(f"{base}/lab/tree/{LESSON}?token={token}", timeout=120_000)
            page.wait_for_selector(".jp-NotebookPanel", timeout=120_000)
            page.wait_for_function("window.jupyterapp !== undefined", timeout=60_000)
            # wait until the notebook's kernel is connected and idle: a "run all"
            # sent before that is silently dropped
            page.wait_for_function(KERNEL_READY, timeout=120_000)
            slider = page.locator(".widget-hslider").first
            for _attempt in range(3):
                page.evaluate("window.jupyterapp.commands.execute('notebook:run-all-cells')")
                try:
                    page.wait_for_function(CELLS_RAN, timeout=30_000)
                    break
                except PlaywrightTimeout:
                    continue
            slider.wait_for(timeout=120_000)
            image = page.locator("img.widget-image").first
            image.wait_for(timeout=60_000)
            image.scroll_into_view_if_needed()
            before_src = image.get_attribute("src")
            before_png = image.screenshot()
            page.screenshot(path=str(ARTIFACTS / "browser-lesson-before.png"))
            handle = slider.locator(".noUi-handle").first
            handle.focus()
            for _ in range(4):
                page.keyboard.press("ArrowLeft")
            page.wait_for_function(
                "([el, old]) => el.getAttribute('src') !== old",
                arg=[image.element_handle(), before_src],
                timeout=60_000,
            )
            time.sleep(0.5)
            after_png = image.screenshot()
            page.screenshot(path=str(ARTIFACTS / "browser-lesson-after.png"))
            assert after_png != before_png, "the plot did not change when the slider moved"
        finally:
            browser.close()
