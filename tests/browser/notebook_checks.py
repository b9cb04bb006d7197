"""Run a notebook in JupyterLab's page and list what a learner would find wrong with it.

:func:`run_notebook` opens a notebook through JupyterLab's own commands (``docmanager:open``, then
``notebook:run-all-cells``: the Run All of the menu), waits until Run All has finished and the
kernel is idle, and reads every cell back from the notebook model. :func:`notebook_problems` then
lists, as :class:`Problem` s:

* Run All stopping early or timing out, cells that never ran;
* error outputs, tracebacks on stderr (also those inside widget output areas, read from the page);
* widget outputs not rendered as widgets, text that is the repr of a widget (``VBox(children=...``),
  cells that build an explorer (``..._explorer(``) while the page shows none;
* explorers (a top-level widget box with a control and an output area) whose output does not
  change when one of their controls is moved as a user moves it: an arrow key on the first enabled
  slider (its readout must change), else another option of a drop-down, of toggle buttons or a
  click on a check box; then a click on the explorer's button (Run), if it has one. The output
  (text and image sources of its output areas) must change before the kernel has been idle for
  ``idle_grace_s`` with nothing new, and within ``timeout_s``.

The JupyterLab application is reached as ``window.jupyterapp`` (the server runs with
``--LabApp.expose_app_in_browser``).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: Where the screenshots, page text and state of a failing notebook go.
ARTIFACTS = Path(os.environ.get("ROTORKIT_BROWSER_ARTIFACTS", ROOT / "test-artifacts" / "browser"))

# Mime types and class names of JupyterLab 4 and ipywidgets 8 that the checks rely on.
STDERR_SELECTOR = '[data-mime-type="application/vnd.jupyter.stderr"]'
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
CONTROL_SELECTOR = (".widget-slider, .widget-dropdown, .widget-button, .widget-toggle-buttons, "
                    ".widget-checkbox")
KERNEL_GONE = ("dead", "autorestarting", "restarting", "terminating", "none")
WIDGET_REPR_PREFIXES = ("VBox(", "HBox(", "Box(", "interactive(", "Output(", "Tab(", "Accordion(",
                        "GridBox(", "FloatSlider(", "IntSlider(", "FloatLogSlider(", "Dropdown(",
                        "Button(", "Checkbox(", "ToggleButtons(")


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a notebook in the page: the cell (index in the notebook, None for the
    whole notebook) and what is wrong."""

    cell: int | None
    message: str

    def __str__(self) -> str:
        return f"cell {self.cell}: {self.message}" if self.cell is not None else self.message


@dataclass
class NotebookRun:
    """A notebook after Run All: its path, the state read back from the page, timings."""

    path: str
    state: dict = field(default_factory=dict)
    run_time_s: float = 0.0
    timed_out: bool = False
    explorers: list = field(default_factory=list)


# --- scripts run in the page ---------------------------------------------------------------------

_JS_OPEN = """
const [path, done] = arguments;
const app = window.jupyterapp;
(async () => {
  const panel = await app.commands.execute('docmanager:open', {path: path, factory: 'Notebook'});
  await panel.context.ready;
  await panel.sessionContext.ready;
  app.shell.activateById(panel.id);
  window.__rk = {panel: panel, run: null};
  return 'opened';
})().then(r => done({ok: r}), err => done({error: String(err && err.stack || err)}));
"""

_JS_RUN_ALL = """
const rk = window.__rk;
rk.run = 'running';
window.jupyterapp.commands.execute('notebook:run-all-cells').then(
  ok => { rk.run = ok ? 'ok' : 'stopped'; }, err => { rk.run = 'error: ' + err; });
"""

_JS_KERNEL = """
const s = window.__rk && window.__rk.panel.sessionContext.session;
return {run: window.__rk && window.__rk.run, kernel: s && s.kernel ? s.kernel.status : 'none'};
"""

_JS_CELLS = """
const text = t => t == null ? null : (typeof t === 'string' ? t : t.join(''));
const cells = [];
let index = 0;
for (const cell of window.__rk.panel.content.widgets) {
  const m = cell.model, entry = {index: index++, type: m.type, source: m.sharedModel.getSource()};
  if (m.type === 'code') {
    entry.execution_count = m.executionCount;
    entry.outputs = m.outputs.toJSON().map(o => ({
      output_type: o.output_type, name: o.name || null, ename: o.ename || null,
      evalue: o.evalue || '', traceback: (o.traceback || []).join('\\n'), text: text(o.text),
      mimes: Object.keys(o.data || {}),
      plain: text(o.data && o.data['text/plain'])}));
  }
  cells.push(entry);
}
return cells;
"""

_JS_CLOSE = """
const done = arguments[arguments.length - 1];
const rk = window.__rk;
(async () => {
  if (!rk) return 'nothing open';
  await rk.panel.sessionContext.shutdown();
  rk.panel.context.model.dirty = false;
  rk.panel.dispose();
  window.__rk = null;
  return 'closed';
})().then(r => done(r), err => done('error: ' + err));
"""

_JS_QUIET = """
const node = window.__rk.panel.node, text = node.textContent;
return [text.length, node.querySelectorAll('*').length, node.querySelectorAll('img').length,
        text.includes('Loading widget')];
"""

_JS_PAGE = """
const [stderr, controls, wmime] = arguments;
const page = {tracebacks: [], widget_outputs: [], explorers: []};
let index = 0;
for (const cell of window.__rk.panel.content.widgets) {
  const area = cell.node.querySelector('.jp-OutputArea');
  if (area) {
    area.querySelectorAll(stderr).forEach(n => {
      if (n.textContent.includes('Traceback')) page.tracebacks.push({cell: index, text: n.textContent});
    });
    area.querySelectorAll(`.jp-OutputArea-output[data-mime-type="${wmime}"]`).forEach(o => {
      page.widget_outputs.push({cell: index, rendered: !!o.querySelector('.jupyter-widgets'),
                                text: o.textContent.slice(0, 120)});
    });
    area.querySelectorAll('.widget-box').forEach(box => {
      if (box.parentElement.closest('.widget-box')) return;      // top-level boxes only
      if (box.querySelector(controls) && box.querySelector('.widget-output')) {
        box.setAttribute('data-rk-explorer', String(page.explorers.length));
        page.explorers.push({cell: index, n: page.explorers.length});
      }
    });
  }
  index++;
}
return page;
"""

_JS_EXPLORER_OUTPUT = """
const box = document.querySelector(`[data-rk-explorer="${arguments[0]}"]`);
const outs = Array.from(box.querySelectorAll('.widget-output'));
const s = window.__rk.panel.sessionContext.session;
return {output: outs.map(o => [o.textContent,
                               Array.from(o.querySelectorAll('img')).map(i => i.src)]),
        kernel: s && s.kernel ? s.kernel.status : 'none'};
"""


# --- running -------------------------------------------------------------------------------------

def wait_for(predicate, timeout_s: float, poll_s: float = 0.25) -> bool:
    """Poll ``predicate`` until it is true (True) or ``timeout_s`` has passed (False)."""
    deadline = time.monotonic() + timeout_s
    while True:
        if predicate():
            return True
        if time.monotonic() > deadline:
            return False
        time.sleep(poll_s)


def open_lab(driver, url: str, token: str, timeout_s: float = 120.0) -> None:
    """Load JupyterLab's page and wait until its application has started."""
    driver.get(f"{url}/lab?token={token}")
    ready = "return !!(window.jupyterapp && document.querySelector('#jp-main-dock-panel'));"
    if not wait_for(lambda: driver.execute_script(ready), timeout_s):
        raise RuntimeError(f"JupyterLab's page did not start within {timeout_s:.0f} s")
    driver.execute_async_script("const done = arguments[0]; window.jupyterapp.started.then(() => done(1));")
    driver.execute_async_script("const done = arguments[0]; window.jupyterapp.restored.then(() => done(1));")


def settle_page(driver, quiet_s: float = 1.0, timeout_s: float = 30.0) -> None:
    """Wait until the notebook's DOM has not changed for ``quiet_s`` (widgets render after the
    kernel is idle) and no widget says it is still loading."""
    last, since = None, time.monotonic()
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        now = driver.execute_script(_JS_QUIET)
        if now != last:
            last, since = now, time.monotonic()
        elif time.monotonic() - since >= quiet_s and not now[3]:
            return
        time.sleep(0.2)


def run_notebook(driver, path: str, timeout_s: float = 420.0) -> NotebookRun:
    """Open ``path`` (relative to the server's root), Run All, and wait until Run All has finished
    (every cell run, or stopped at an error) and the kernel is idle, at most ``timeout_s``."""
    opened = driver.execute_async_script(_JS_OPEN, path)
    if "error" in opened:
        raise RuntimeError(f"JupyterLab could not open {path}: {opened['error']}")
    if not wait_for(lambda: driver.execute_script(_JS_KERNEL)["kernel"] == "idle", 120.0):
        raise RuntimeError(f"the kernel of {path} did not start: {driver.execute_script(_JS_KERNEL)}")
    run = NotebookRun(path)
    t0 = time.monotonic()
    driver.execute_script(_JS_RUN_ALL)

    def finished() -> bool:
        now = driver.execute_script(_JS_KERNEL)
        return (now["run"] != "running" and now["kernel"] == "idle") or now["kernel"] in KERNEL_GONE

    run.timed_out = not wait_for(finished, timeout_s, poll_s=0.5)
    run.run_time_s = time.monotonic() - t0
    settle_page(driver)
    run.state = {**driver.execute_script(_JS_KERNEL), "cells": driver.execute_script(_JS_CELLS)}
    return run


def close_notebook(driver) -> str:
    """Shut the open notebook's kernel down and close its tab, discarding its outputs."""
    return driver.execute_async_script(_JS_CLOSE)


# --- checks --------------------------------------------------------------------------------------

def _failing_line(traceback: str) -> str:
    """The line IPython marks with an arrow in the last frame of a traceback (colours removed)."""
    lines = [ln.strip() for ln in re.sub(r"\x1b\[[0-9;]*m", "", traceback).splitlines()]
    marked = [ln for ln in lines if ln.startswith("---->") or ln.startswith("->")]
    return re.sub(r"^-*>\s*\d*\s*", "", marked[-1]) if marked else ""


def _first_line(source: str) -> str:
    return source.strip().splitlines()[0][:60] if source.strip() else ""


def output_problems(run: NotebookRun) -> list[Problem]:
    """Problems in the outputs as JupyterLab holds them: Run All not finishing, cells that never
    ran, error outputs, tracebacks on stderr, widgets shown as plain text."""
    problems = []
    if run.timed_out:
        problems.append(Problem(None, f"Run All did not finish in {run.run_time_s:.0f} s "
                                      f"(kernel {run.state.get('kernel')})"))
    elif run.state.get("kernel") in KERNEL_GONE:
        problems.append(Problem(None, f"the kernel died during Run All ({run.state.get('kernel')})"))
    elif run.state.get("run") != "ok":
        problems.append(Problem(None, f"Run All ended with {run.state.get('run')!r}"))
    for cell in run.state.get("cells", []):
        if cell["type"] != "code":
            continue
        i, head = cell["index"], _first_line(cell["source"])
        if cell["execution_count"] is None and cell["source"].strip():
            problems.append(Problem(i, f"did not run ({head!r})"))
        for out in cell["outputs"]:
            if out["output_type"] == "error":
                problems.append(Problem(i, f"raised {out['ename']}: {out['evalue']} "
                                           f"({_failing_line(out['traceback']) or head!r})"))
            elif out["name"] == "stderr" and "Traceback" in (out["text"] or ""):
                problems.append(Problem(i, f"printed a traceback: {out['text'][-300:]}"))
            plain = (out["plain"] or "").lstrip()
            if WIDGET_MIME not in out["mimes"] and plain.startswith(WIDGET_REPR_PREFIXES):
                problems.append(Problem(i, f"shows a widget as text: {plain[:80]!r}"))
    return problems


def page_problems(driver, run: NotebookRun,
                  known: frozenset[int] = frozenset()) -> tuple[list[Problem], list[dict]]:
    """Problems visible in the page (tracebacks, also inside widget output areas, in cells not in
    ``known``; widget outputs not rendered; explorer cells without an explorer) and the explorers."""
    page = driver.execute_script(_JS_PAGE, STDERR_SELECTOR, CONTROL_SELECTOR, WIDGET_MIME)
    problems = [Problem(t["cell"], f"the page shows a traceback: {t['text'][-300:]}")
                for t in page["tracebacks"] if t["cell"] not in known]
    problems += [Problem(w["cell"], f"a widget output is not rendered as a widget ({w['text']!r})")
                 for w in page["widget_outputs"] if not w["rendered"]]
    with_explorer = {e["cell"] for e in page["explorers"]}
    for cell in run.state.get("cells", []):
        ran = cell["type"] == "code" and cell["execution_count"] is not None
        # a cell that displays a widget view of an explorer (assert cells build a second,
        # undisplayed one: they show nothing and are not explorer cells)
        shows_widget = any(WIDGET_MIME in out["mimes"] for out in cell.get("outputs", []))
        if (ran and "_explorer(" in cell["source"] and shows_widget
                and cell["index"] not in with_explorer):
            problems.append(Problem(cell["index"], "builds an explorer but the page shows none"))
    return problems, page["explorers"]


def _explorer_box(driver, n: int):
    from selenium.webdriver.common.by import By

    return driver.find_element(By.CSS_SELECTOR, f'[data-rk-explorer="{n}"]')


def _move_slider(driver, slider) -> str | None:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    target = slider.find_elements(By.CSS_SELECTOR, ".noUi-target")
    handles = slider.find_elements(By.CSS_SELECTOR, ".noUi-handle")
    readout = slider.find_elements(By.CSS_SELECTOR, ".widget-readout")
    if not (target and handles and readout) or target[0].get_attribute("disabled") is not None:
        return None
    handle, before = handles[0], readout[0].text
    at_max = handle.get_attribute("aria-valuenow") == handle.get_attribute("aria-valuemax")
    handle.send_keys(Keys.ARROW_LEFT if at_max else Keys.ARROW_RIGHT)
    after = readout[0].text
    label = slider.find_elements(By.CSS_SELECTOR, ".widget-label")
    name = label[0].text if label else "slider"
    return f"slider {name!r} {before} -> {after}" if after != before else None


def _move_dropdown(driver, dropdown) -> str | None:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    elements = dropdown.find_elements(By.CSS_SELECTOR, "select")
    if not elements or not elements[0].is_enabled() or len(Select(elements[0]).options) < 2:
        return None
    select = Select(elements[0])
    current = select.first_selected_option.text
    other = next(o.text for o in select.options if o.text != current)
    select.select_by_visible_text(other)
    return f"drop-down {current!r} -> {other!r}"


def _move_toggle(driver, toggles) -> str | None:
    from selenium.webdriver.common.by import By

    buttons = [b for b in toggles.find_elements(By.CSS_SELECTOR, "button") if b.is_enabled()]
    other = next((b for b in buttons if "mod-active" not in (b.get_attribute("class") or "")), None)
    if other is None:
        return None
    other.click()
    return f"toggle {other.text!r}"


def _move_checkbox(driver, checkbox) -> str | None:
    from selenium.webdriver.common.by import By

    boxes = [b for b in checkbox.find_elements(By.CSS_SELECTOR, "input") if b.is_enabled()]
    if not boxes:
        return None
    was = boxes[0].is_selected()
    boxes[0].click()
    return f"check box {checkbox.text.strip()!r} {was} -> {boxes[0].is_selected()}"


_MOVES = ((".widget-slider", _move_slider), (".widget-dropdown", _move_dropdown),
          (".widget-toggle-buttons", _move_toggle), (".widget-checkbox", _move_checkbox))


def move_one_control(driver, n: int) -> str | None:
    """Move one control of explorer ``n`` as a user would and click its button (Run) if it has
    one; what was done, or None when no control could be moved."""
    from selenium.webdriver.common.by import By

    box = _explorer_box(driver, n)
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'});", box)
    done = None
    for selector, move in _MOVES:
        for control in box.find_elements(By.CSS_SELECTOR, selector):
            done = move(driver, control)
            if done:
                break
        if done:
            break
    if done is None:
        return None
    for button in box.find_elements(By.CSS_SELECTOR, "button.widget-button"):
        if button.is_enabled():
            button.click()
            return f"{done}, then {button.text!r} clicked"
    return done


def explorer_problems(driver, explorers: list[dict], timeout_s: float = 120.0,
                      idle_grace_s: float = 5.0) -> list[Problem]:
    """Move one control of each explorer (:func:`move_one_control`); a problem for each explorer
    whose output does not change. Adds ``action`` and ``reaction_s`` to each explorer's dict."""
    problems = []
    for e in explorers:
        before = driver.execute_script(_JS_EXPLORER_OUTPUT, e["n"])["output"]
        e["action"] = move_one_control(driver, e["n"])
        if e["action"] is None:
            problems.append(Problem(e["cell"], "the explorer has no control that moves"))
            continue
        t0 = time.monotonic()
        state = {"idle_since": None, "changed": False}

        def reacted(n=e["n"], before=before, state=state) -> bool:
            now = driver.execute_script(_JS_EXPLORER_OUTPUT, n)
            state["changed"] = now["output"] != before
            if now["kernel"] != "idle":
                state["idle_since"] = None
                return False
            state["idle_since"] = state["idle_since"] or time.monotonic()
            return state["changed"] or time.monotonic() - state["idle_since"] > idle_grace_s

        wait_for(reacted, timeout_s, poll_s=0.3)
        e["reaction_s"] = round(time.monotonic() - t0, 2)
        if state["changed"]:
            settle_page(driver, quiet_s=0.5)
        else:
            problems.append(Problem(e["cell"], f"the explorer's output did not change after "
                                               f"{e['action']} ({e['reaction_s']:.0f} s)"))
    return problems


def notebook_problems(driver, run: NotebookRun, explorer_timeout_s: float = 120.0) -> list[Problem]:
    """Everything wrong with the notebook as a learner sees it after Run All (empty: all is well);
    moves one control of each explorer on the way (see :func:`explorer_problems`)."""
    problems = output_problems(run)
    on_page, run.explorers = page_problems(driver, run, frozenset(p.cell for p in problems))
    problems += on_page
    problems += explorer_problems(driver, run.explorers, explorer_timeout_s)
    return problems


def artifact_stem(path: str) -> str:
    """The file-name stem of a notebook's artefacts: its path with ``/`` as ``__``."""
    return path.replace("/", "__").removesuffix(".ipynb")


def save_artifacts(driver, run: NotebookRun, problems: list[Problem], folder: Path) -> list[Path]:
    """Screenshots of the cells with problems (or of the page), the notebook's text as shown, the
    state read back and the browser's console log, saved into ``folder``; the files written."""
    folder.mkdir(parents=True, exist_ok=True)
    stem = artifact_stem(run.path)
    saved = []

    def write(name: str, text: str) -> None:
        (folder / name).write_text(text)
        saved.append(folder / name)

    cells = sorted({p.cell for p in problems if p.cell is not None}) or [None]
    for cell in cells[:6]:
        with contextlib.suppress(Exception):
            if cell is not None:
                driver.execute_script("window.__rk.panel.content.widgets[arguments[0]].node"
                                      ".scrollIntoView({block: 'start'});", cell)
            png = folder / f"{stem}{'' if cell is None else f'__cell{cell}'}.png"
            driver.save_screenshot(str(png))
            saved.append(png)
    with contextlib.suppress(Exception):
        write(f"{stem}.txt", driver.execute_script(
            "const p = window.__rk && window.__rk.panel; return (p ? p.node : document.body).innerText;"))
    with contextlib.suppress(Exception):
        record = {"problems": [str(p) for p in problems], "run_time_s": run.run_time_s,
                  "explorers": run.explorers, **run.state}
        write(f"{stem}.json", json.dumps(record, indent=1, default=str))
    with contextlib.suppress(Exception):
        write(f"{stem}.console.txt", "\n".join(str(e) for e in driver.get_log("browser")))
    return saved


def run_and_check(driver, lab, path: str, artifacts: Path, *, run_all_s: float = 420.0,
                  explorer_s: float = 120.0) -> tuple[NotebookRun, list[Problem], list[Path]]:
    """Run All of ``path``, the checks, the artefacts of any problem (into ``artifacts``), and the
    notebook closed; its kernel must be gone after. Defaults: nb04/nb05 run in about 30-55 s on a
    busy 2-core machine; the slowest explorer (the rig run-up) reacts in about 5 s."""
    run = run_notebook(driver, path, timeout_s=run_all_s)
    try:
        problems = notebook_problems(driver, run, explorer_s)
        saved = save_artifacts(driver, run, problems, artifacts) if problems else []
    finally:
        close_notebook(driver)
    assert not lab.running_kernels(), f"kernels still running after closing {path}"
    return run, problems, saved


def report_or_fail(path: str, run: NotebookRun, problems: list[Problem], saved: list[Path],
                   artifacts: Path) -> None:
    """Print the notebook's timings; fail with its problems and where their artefacts are."""
    import pytest

    summary = json.dumps([{k: e.get(k) for k in ("cell", "action", "reaction_s")} for e in run.explorers])
    print(f"{path}: Run All {run.run_time_s:.1f} s; explorers {summary}")
    if problems:
        listing = "\n  ".join(map(str, problems))
        pytest.fail(f"{path} in JupyterLab (Chromium):\n  {listing}\nscreenshots and page text in "
                    f"{artifacts}: {', '.join(p.name for p in saved)}", pytrace=False)

