"""The driver of the study: the plan of its steps, :func:`reproduce` (steps, report, manifest),
interrupts and resuming.

Nothing lost. After every step ``manifest.json`` is rewritten (a temporary file renamed over it)
with the steps finished so far, each with its files' SHA-256 checksums. Ctrl-C stops the step in
progress at its next safe point, after the simulation that is running (:mod:`.interrupts`: a Ctrl-C
can then never be swallowed; a second Ctrl-C stops that simulation too, which hands back its
partial record, which the step refuses), writes the manifest with ``interrupted: true`` and
re-raises :class:`KeyboardInterrupt` (the command line exits with 130). A rerun into the same
directory with the same settings, rotorkit version and source code, and rig files takes every
finished step whose
files are all there with their checksums, and runs the rest; a step whose files are missing or
changed is run again, and with it every later step if the Table 1 step's updated parameters come
out different.
"""

from __future__ import annotations

import hashlib
import json
import math
import platform
import sys
import time
from dataclasses import asdict
from functools import cache
from pathlib import Path

import numpy as np

from ..._threads import single_threaded_blas
from ..._version import __version__
from ...paths import data_dir
from ...studies.files import atomic_write, file_sha256
from ..model import default_rig
from .antialias import step_antialias
from .campbell import step_campbell_flexible, step_campbell_rigid
from .context import Context
from .report import report_markdown
from .settings import ReproduceReport, ReproduceSettings, StepResult
from .spectrum import step_spectrum
from .studies import study_steps
from .table1 import step_table1

__all__ = ["code_sha256", "plan", "reproduce"]

_MANIFEST = "manifest.json"
#: Inputs whose checksums a resumed run must share with the run it resumes.
_INPUTS = ("test_rig.toml", "seed_table1.csv", "bearings.csv")


def plan(settings: ReproduceSettings) -> list:
    """The study's steps in order: (name, function of a :class:`~.context.Context`)."""
    return [
        ("table1", step_table1),
        ("campbell_rigid", step_campbell_rigid),
        ("campbell_flexible", step_campbell_flexible),
        ("spectrum_1180", step_spectrum),
        *study_steps(settings),
        ("antialias", step_antialias),
    ]


@cache
def code_sha256() -> str:
    """SHA-256 over the source of the installed rotorkit package (every ``.py`` file, by its path
    inside the package): a step computed by other code is not taken over, even where the version
    number is the same (a working copy between releases)."""
    root = Path(__file__).resolve().parents[2]
    h = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        if "__pycache__" not in path.parts:
            h.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def _fingerprint(s: ReproduceSettings) -> dict:
    """What a resumed run must share with the run it resumes."""
    return {"rotorkit_version": __version__, "code_sha256": code_sha256(),
            "settings": _jsonable(asdict(s)),
            "inputs": {name: file_sha256(data_dir() / name) for name in _INPUTS}}


def _reusable(out: Path, s: ReproduceSettings, log) -> tuple[dict, dict | None]:
    """The finished steps of an earlier run in ``out`` that can be trusted, {name: record}, and
    the updated parameters that run found (None if none)."""
    path = out / _MANIFEST
    if not path.is_file():
        return {}, None
    try:
        old = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        log("manifest.json of an earlier run is unreadable: running every step")
        return {}, None
    if old.get("fingerprint") != _fingerprint(s):
        log("manifest.json is from another version or source of rotorkit, other settings or rig "
            "files: running every step")
        return {}, None
    params = next((r["summary"].get("parameters") for r in old.get("steps", []) if r.get("name") == "table1"),
                  None)
    good = {}
    for rec in old.get("steps", []):
        sums = rec.get("checksums", {})
        ok = set(sums) == set(rec.get("files", [])) and all(
            (out / f).is_file() and file_sha256(out / f) == h for f, h in sums.items())
        if ok:
            good[rec["name"]] = rec
        else:
            log(f"step {rec.get('name')}: files missing or changed since the earlier run: running it again")
    return good, params


def _restore(ctx: Context, rec: dict) -> StepResult:
    """A finished step of an earlier run, and what later steps need from it."""
    res = StepResult(rec["name"], rec["title"], list(rec["files"]), float(rec["seconds"]),
                     rec["summary"], reused=True)
    if res.name == "table1":
        ctx.params = dict(res.summary["parameters"])
    ctx.loads += rec["summary"].get("loads", [])
    return res


def reproduce(out_dir, *, quick: bool = False, progress: bool = True,
              settings: ReproduceSettings | None = None, resume: bool = True) -> ReproduceReport:
    """Run the seed's whole study and write figures, tables, ``report.md`` and ``manifest.json``.

    Parameters
    ----------
    out_dir : str or Path
        Output directory (created if needed; existing files of the same names are overwritten).
    quick : bool, optional
        The quick variant (:meth:`ReproduceSettings.quick_variant`: same steps, physics and
        settling, shorter run-ups and measured records). Default False: the full study.
    progress : bool, optional
        Print one line per step and per simulation to stdout. Default True.
    settings : ReproduceSettings, optional
        Explicit settings (overrides ``quick``).
    resume : bool, optional
        Take the finished steps of an earlier (interrupted) run in ``out_dir`` when their files
        check out (module docstring). Default True.

    Returns
    -------
    ReproduceReport

    Raises
    ------
    KeyboardInterrupt
        On Ctrl-C, after writing the manifest of the finished steps (``interrupted: true``).
    """
    s = settings or (ReproduceSettings.quick_variant() if quick else ReproduceSettings.full())
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)

    def log(msg: str) -> None:
        if progress:
            print(msg, flush=True)

    ctx = Context(out, s, log)
    t_all = time.perf_counter()
    steps: list[StepResult] = []
    todo = plan(s)
    done, old_params = _reusable(out, s, log) if resume else ({}, None)
    log(f"rotorkit reproduce: {'quick' if s.quick else 'full'} study -> {out}")
    name = ""
    try:
        with ctx.interrupt:  # Ctrl-C is recorded and raised at the study's safe points
            for i, (name, fn) in enumerate(todo, start=1):
                if name in done:
                    steps.append(_restore(ctx, done[name]))
                    log(f"[{i}/{len(todo)}] {name}: taken from the earlier run (checksums verified)")
                    continue
                ctx.interrupt.check(f"step {name}")
                log(f"[{i}/{len(todo)}] {name} ...")
                t0 = time.perf_counter()
                n_loads = len(ctx.loads)
                with single_threaded_blas():  # small dense problems throughout (see rotorkit._threads)
                    res = fn(ctx)
                res.seconds = time.perf_counter() - t0
                res.summary["loads"] = ctx.loads[n_loads:]
                if name == "table1" and old_params is not None and old_params != _jsonable(
                        res.summary["parameters"]):
                    log("the updated parameters changed: running every later step again")
                    done = {}
                steps.append(res)
                _write_manifest(ctx, steps, time.perf_counter() - t_all, complete=False)
                log(f"[{i}/{len(todo)}] {name} done in {res.seconds:.1f} s ({len(res.files)} files)")
    except KeyboardInterrupt:
        _write_manifest(ctx, steps, time.perf_counter() - t_all, complete=False, interrupted=name)
        log(f"interrupted during step {name!r}: {len(steps)} finished steps are in "
            f"{out / _MANIFEST}; run the same command again to resume")
        raise
    total = time.perf_counter() - t_all
    report_path = out / "report.md"
    report_path.write_text(report_markdown(ctx, steps, total), encoding="utf-8")
    manifest_path = _write_manifest(ctx, steps, total, complete=True)
    log(f"done in {total:.1f} s: {report_path}")
    return ReproduceReport(out, s, steps, total, report_path, manifest_path)


def _write_manifest(ctx: Context, steps: list[StepResult], total: float, *, complete: bool,
                    interrupted: str | None = None) -> Path:
    """Write ``manifest.json`` atomically (temporary file, then rename)."""
    s = ctx.s
    doc = {
        "rotorkit_version": __version__,
        "variant": "quick" if s.quick else "full",
        "complete": complete,
        "interrupted": interrupted is not None,
        "interrupted_step": interrupted,
        "fingerprint": _fingerprint(s),
        "settings": asdict(s),
        "model_defaults": default_rig().dynamics_values(),
        "model_values": ctx.model,
        "updated_parameters": ctx.params,
        "steps": [{"name": x.name, "title": x.title, "seconds": round(x.seconds, 3),
                   "reused": x.reused, "files": x.files,
                   "checksums": {f: file_sha256(ctx.out / f) for f in x.files},
                   "summary": _jsonable(x.summary)} for x in steps],
        "min_bearing_loads": [{"step": x.name, **rec} for x in steps for rec in x.summary.get("loads", [])],
        "wall_time_s": round(total, 3),
        "simulation_wall_time_s": round(ctx.sim_seconds, 3),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
        "model": "data/test_rig.toml (rotorkit's documented rig) + nonlinear 6205 contacts",
    }
    path = ctx.out / _MANIFEST
    atomic_write(path, json.dumps(_jsonable(doc), indent=2).encode("utf-8"))
    return path


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, (bool, np.bool_)):
        return bool(o)
    if isinstance(o, (np.floating, float)):
        return float(o) if math.isfinite(float(o)) else None
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    return o
