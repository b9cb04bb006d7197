"""No stray repr under a figure: a notebook cell whose last line is a matplotlib call that returns
an artist (``ax.set_xlabel(...)`` shows ``Text(0.5, 0, 'frequency [Hz]')``) must end with ``;``
or not end with such a call. Checked statically on the committed notebooks (no kernel needed).
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

import nbformat
import pytest

NOTEBOOKS = sorted((Path(__file__).parent.parent / "notebooks").rglob("*.ipynb"))

#: Axes / Figure / pyplot methods that return an artist, a list of artists or a tuple, whose repr
#: Jupyter prints when the call ends a cell.
_REPR_CALLS = {
    "annotate", "axhline", "axhspan", "axvline", "axvspan", "bar", "barh", "colorbar", "fill",
    "fill_between", "hist", "legend", "loglog", "pcolormesh", "plot", "scatter", "semilogx",
    "semilogy", "set_title", "set_xlabel", "set_xlim", "set_ylabel", "set_ylim", "suptitle",
    "text", "vlines", "hlines", "imshow", "subplots", "figure", "add_subplot",
}


def stray_repr_cells(path: Path) -> list[int]:
    """Indices of the code cells that end with such a call and no ``;``."""
    bad = []
    for i, cell in enumerate(nbformat.read(path, as_version=4).cells):
        if cell.cell_type != "code":
            continue
        src = "\n".join(ln for ln in cell.source.splitlines() if not ln.lstrip().startswith(("%", "!")))
        tree = ast.parse(src)
        if not tree.body or src.rstrip().endswith(";"):
            continue
        last = tree.body[-1]
        if isinstance(last, ast.Expr) and isinstance(last.value, ast.Call):
            func = last.value.func
            name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            if name in _REPR_CALLS:
                bad.append(i)
    return bad


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_cell_ends_with_a_matplotlib_repr(path):
    assert stray_repr_cells(path) == []


def test_the_check_sees_a_stray_label(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("ax.plot([1, 2])\nax.set_xlabel('frequency [Hz]')"),
                nbformat.v4.new_code_cell("ax.set_xlabel('frequency [Hz]');"),
                nbformat.v4.new_code_cell("fig = plt.figure()\nax = fig.add_subplot()")]
    path = tmp_path / "probe.ipynb"
    nbformat.write(nb, path)
    assert stray_repr_cells(path) == [0]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_every_cell_has_an_id_and_the_notebook_validates(path):
    """nbformat 4.5 cells carry an ``id`` (a missing one is a warning now, an error in future
    nbformat versions)."""
    raw = json.loads(path.read_text(encoding="utf-8"))
    assert (raw["nbformat"], raw["nbformat_minor"]) >= (4, 5)
    missing = [i for i, c in enumerate(raw["cells"]) if not c.get("id")]
    assert not missing, f"{path.name}: cells {missing} have no id"
    ids = [c["id"] for c in raw["cells"]]
    assert len(set(ids)) == len(ids), f"{path.name}: duplicate cell ids"
    nbformat.validate(nbformat.reads(path.read_text(encoding="utf-8"), as_version=4))
