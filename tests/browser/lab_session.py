"""The browser tests' JupyterLab page (:func:`serve`, behind each browser test module's ``lab_page``
fixture): one JupyterLab server (127.0.0.1, a free port, a random token, serving a scratch copy of
``notebooks/``) and one headless Chromium per test module, so that the two modules (the lessons,
the worked solutions) run on the two xdist workers at once. (Not a ``conftest.py``: a second
module of that name would clash with ``tests/conftest.py`` under ``--doctest-modules``.)

Without Debian's ``chromium`` and ``chromium-driver`` (or selenium) the modules are skipped and
nbval runs the notebooks, unless ``ROTORKIT_REQUIRE_BROWSER`` is set (CI sets it): then they fail.
"""

from __future__ import annotations

import os
import shutil

import pytest
from lab_processes import Browser, Lab, browser_missing_reason, find_browser
from notebook_checks import ARTIFACTS, ROOT, artifact_stem, open_lab


def serve(notebooks, tmp_path_factory):
    """Yield (driver, server, served folder) for a module's ``notebooks`` and stop both after;
    what an earlier run left of those notebooks' artefacts is removed first (not the other
    module's)."""
    reason = browser_missing_reason()
    if reason is not None:
        if os.environ.get("ROTORKIT_REQUIRE_BROWSER", "").strip().lower() not in {"", "0", "false", "no"}:
            pytest.fail(f"ROTORKIT_REQUIRE_BROWSER is set but {reason}", pytrace=False)
        pytest.skip(f"browser test skipped: {reason}; set ROTORKIT_REQUIRE_BROWSER=1 to make this a failure")
    for path in notebooks:
        for stale in ARTIFACTS.glob(artifact_stem(path) + "[._]*"):
            stale.unlink()
    scratch = tmp_path_factory.mktemp("jupyterlab")
    root = scratch / "root"
    shutil.copytree(ROOT / "notebooks", root / "notebooks",
                    ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
    lab, browser = Lab(root, scratch), Browser(*find_browser(), scratch)
    try:
        lab.start()
        browser.start()
        open_lab(browser.driver, lab.url, lab.token)
        yield browser.driver, lab, root
    finally:
        browser.stop()
        lab.stop()
