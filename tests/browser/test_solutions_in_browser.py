"""Every worked-solutions notebook, run in JupyterLab in a real (headless) Chromium, as a learner
opens it after the exercises: the same checks as the lessons (``test_notebooks_in_browser``), with
a JupyterLab server and a Chromium of this module's own (``lab_session.serve``), so that it runs on
the other xdist worker while the lessons run."""

from __future__ import annotations

from pathlib import Path

import lab_session
import pytest
from notebook_checks import ARTIFACTS, ROOT, report_or_fail, run_and_check

NOTEBOOKS = sorted(p.relative_to(ROOT).as_posix() for p in ROOT.glob("notebooks/solutions/*.ipynb"))


@pytest.fixture(scope="module")
def lab_page(tmp_path_factory):
    """(driver, server, served folder): this module's JupyterLab server and Chromium."""
    yield from lab_session.serve(NOTEBOOKS, tmp_path_factory)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[Path(p).stem for p in NOTEBOOKS])
def test_solution_in_the_browser(lab_page, path):
    driver, lab, _ = lab_page
    report_or_fail(path, *run_and_check(driver, lab, path, ARTIFACTS), ARTIFACTS)
