"""Shared pytest set-up: a non-interactive matplotlib backend and fixtures."""

import os

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

# Property tests draw the same examples on every run (tests are deterministic; a failure reproduces).
from hypothesis import settings

settings.register_profile("rotorkit", derandomize=True, print_blob=True)
settings.load_profile("rotorkit")


@pytest.hookimpl(trylast=True)          # after -k / -m have chosen the items
def pytest_collection_modifyitems(config, items):
    """Each notebook runs once, and the longest work goes first.

    When the browser test of a notebook is selected and can run here (Chromium, chromedriver and
    selenium present), that notebook's nbval cells are deselected: the browser test runs every cell
    as well (and fails on any error, as ``--nbval-lax`` does) and checks more. Without a browser,
    nbval runs the notebooks. Then, for the two xdist workers (``--dist loadscope
    --no-loadscope-reorder`` hands out modules and notebooks in this order): the browser tests
    (two modules, the lessons and the solutions, a few minutes each, one on each worker), the
    notebooks under nbval, then the rest in their usual order."""
    in_browser = _notebooks_run_in_the_browser(items)
    if in_browser:
        dropped = [item for item in items if _file(item) in in_browser]
        config.hook.pytest_deselected(items=dropped)
        items[:] = [item for item in items if _file(item) not in in_browser]

    def rank(item) -> int:
        path = _file(item)
        return 0 if path.startswith("tests/browser/") else 1 if path.endswith(".ipynb") else 2

    items.sort(key=rank)


def _file(item) -> str:
    return item.nodeid.split("::", 1)[0]


def _notebooks_run_in_the_browser(items) -> set[str]:
    """The notebooks (paths from the repository root) whose browser test is selected and can run."""
    params = [getattr(getattr(item, "callspec", None), "params", {}) for item in items
              if _file(item).startswith("tests/browser/")]
    paths = {p["path"] for p in params if "path" in p}
    if not paths:
        return set()
    import lab_processes  # collected with the browser test: tests/browser is on sys.path

    return paths if lab_processes.browser_missing_reason() is None else set()
