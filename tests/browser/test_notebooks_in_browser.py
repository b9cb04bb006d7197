"""Every lesson notebook, run in JupyterLab in a real (headless) Chromium, as a learner runs it.

The module's JupyterLab server and Chromium (``lab_session.serve``) serve its notebooks one after
another, each closed and its kernel shut down after; the worked solutions have a module of their
own (``test_solutions_in_browser``), which runs on the other xdist worker at the same time. For
each notebook: Run All finishes, no output is an error or a traceback, every widget renders as a
widget, and each explorer's output changes when one of its controls is moved (see
``notebook_checks``). On failure, screenshots, the page's text and the state read back go to
``test-artifacts/browser/`` (or ``$ROTORKIT_BROWSER_ARTIFACTS``).

Where this test runs, the notebooks' nbval cells are deselected (tests/conftest.py): every notebook
runs once per session. Needs Debian's ``chromium`` and ``chromium-driver`` (``apt-get install
chromium chromium-driver``) and selenium. Without them the module is skipped (and nbval runs the
notebooks), unless ``ROTORKIT_REQUIRE_BROWSER`` is set (CI sets it), in which case it fails.
"""

from __future__ import annotations

from pathlib import Path

import lab_session
import pytest
from notebook_checks import ARTIFACTS, ROOT, report_or_fail, run_and_check

NOTEBOOKS = sorted(p.relative_to(ROOT).as_posix() for p in ROOT.glob("notebooks/*.ipynb"))


@pytest.fixture(scope="module")
def lab_page(tmp_path_factory):
    """(driver, server, served folder): this module's JupyterLab server and Chromium."""
    yield from lab_session.serve(NOTEBOOKS, tmp_path_factory)


_CHECKS_NOTEBOOK = [
    "import ipywidgets as w\nfrom IPython.display import display",
    # a live explorer: its output follows its slider
    "live_slider = w.IntSlider(value=1, min=0, max=10, description='n')\nlive_out = w.Output()\n"
    "def show(*_):\n    with live_out:\n        live_out.clear_output(wait=True)\n"
    "        print('n squared is', live_slider.value ** 2)\n"
    "live_slider.observe(show, names='value')\nshow()\nw.VBox([live_slider, live_out])",
    # a dead explorer: its slider moves, its output never changes
    "dead_slider = w.FloatSlider(value=1.0, min=0.0, max=10.0, description='dead')\n"
    "dead_out = w.Output()\nwith dead_out:\n    print('this never changes')\n"
    "dead_slider.observe(lambda change: None, names='value')\nw.VBox([dead_slider, dead_out])",
    # what the page shows when widgets are not rendered: the text repr of a widget
    "display({'text/plain': repr(w.VBox([w.IntSlider()]))}, raw=True)",
    "1 / 0",
    "print('never reached: Run All stops at the error')",
]


def test_the_checks_catch_a_dead_explorer_an_error_and_a_widget_as_text(lab_page, tmp_path):
    """The checks below cannot pass vacuously: a throw-away notebook with one live explorer, one
    dead one, a widget shown as text and an error cell gets exactly those reported."""
    import nbformat

    driver, lab, root = lab_page
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(src) for src in _CHECKS_NOTEBOOK])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    (root / "checks").mkdir(exist_ok=True)
    nbformat.write(nb, root / "checks" / "broken.ipynb")
    run, problems, saved = run_and_check(driver, lab, "checks/broken.ipynb", tmp_path, explorer_s=30.0)
    report = "\n".join(map(str, problems))
    by_cell = {p.cell for p in problems}
    assert [e["cell"] for e in run.explorers] == [1, 2], report
    assert by_cell == {None, 2, 3, 4, 5}, report
    assert any(p.cell == 2 and "output did not change after slider 'dead'" in p.message for p in problems)
    assert any(p.cell == 3 and "widget as text" in p.message for p in problems), report
    assert any(p.cell == 4 and "ZeroDivisionError" in p.message for p in problems), report
    assert any(p.cell == 5 and "did not run" in p.message for p in problems), report
    assert run.explorers[0]["action"].startswith("slider 'n' 1 -> 2"), run.explorers
    assert any(p.suffix == ".png" for p in saved) and any(p.suffix == ".json" for p in saved), saved


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[Path(p).stem for p in NOTEBOOKS])
def test_notebook_in_the_browser(lab_page, path):
    driver, lab, _ = lab_page
    report_or_fail(path, *run_and_check(driver, lab, path, ARTIFACTS), ARTIFACTS)
