"""The diagnosis explorer: any record of a folder (CWRU's, or a data collector's MATLAB, CSV or WAV
export: :func:`rotorkit.datasets.records.read_record`), the demodulation band (the kurtogram's or
one set by hand) and the bearing, over :func:`rotorkit.diagnose`."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import ipywidgets as w
import matplotlib.pyplot as plt

from .._validation import check_positive
from ..bearings.catalog import bearing_catalog
from ..bearings.geometry import BallBearing
from ..datasets.cwru import CWRU_RECORDS
from ..datasets.records import is_cwru_record, read_record, record_files
from ..diagnosis.envelope_diagnosis import diagnose
from ..paths import data_dir
from ..plotting.diagnosis import plot_diagnosis
from ..signals.levels import check_acceleration_unit, levels_report

__all__ = ["diagnosis_explorer"]

_CHANNEL_BEARING = "the channel's bearing"


def _record_options(folder: str | Path | None) -> list[tuple[str, str]]:
    if folder is None:
        paths = [data_dir() / name for _, name in sorted(CWRU_RECORDS.values(), key=lambda v: v[1])]
    else:
        paths = record_files(folder)
    return [(p.name, str(p)) for p in paths]


def _matches(label: str, record: str | int) -> bool:
    text = str(record)
    if not text.isdigit():
        return label == text
    stem = Path(label).stem
    return stem == text or stem.startswith(f"{int(text):03d}_") or stem.endswith(f"_{int(text)}")


def diagnosis_explorer(folder: str | Path | None = None, record: str | int | None = None, *,
                       speed_rpm: float | None = None, fs: float | None = None,
                       unit: str | None = None) -> w.VBox:
    """Record drop-down (the files of ``folder``; default: the shipped excerpts), the
    "band from kurtogram" check box, band sliders (Hz) and bearing drop-down over
    :func:`diagnose`; shows the verdict, the ranked table and :func:`plot_diagnosis` with the band
    in the record's spectrum, with the record's overall levels (RMS, crest factor, kurtosis, RMS
    velocity: :func:`rotorkit.signals.levels.levels_report`).

    Parameters
    ----------
    folder : str or Path, optional
        A folder of records: CWRU ``.mat`` / ``.npz`` files, or any MATLAB, NumPy, CSV, text or
        WAV record (:func:`rotorkit.datasets.records.read_record`; for those, pick the bearing in
        the drop-down: only a CWRU record brings its own).
    record : str or int, optional
        The file name, or a CWRU record number found in a file name, shown first (one that no
        file matches is a ValueError listing the files).
    speed_rpm : float, optional
        Shaft speed, rpm (> 0), for records that do not hold it (replaces a CWRU record's).
    fs : float, optional
        Sampling rate, Hz (> 0), for tables without a time column.
    unit : str, optional
        Acceleration unit of records that do not state one (``"g"``, ``"m/s^2"``, ``"mm/s^2"``),
        for their levels in SI units and their velocity in mm/s; CWRU records are in g.

    Returns
    -------
    ipywidgets.VBox
        With ``.controls`` (dict of the controls), ``.result`` (the last diagnosis table) and
        ``.record`` (the last record read).
    """
    speed_rpm = None if speed_rpm is None else check_positive("speed_rpm", speed_rpm, "rpm")
    fs = None if fs is None else check_positive("fs", fs, "Hz")
    unit = None if unit is None else check_acceleration_unit(unit)
    options = _record_options(folder)
    chosen = [path for label, path in options if record is not None and _matches(label, record)]
    if record is not None and not chosen:
        where = "the shipped excerpts" if folder is None else f"folder {str(folder)!r}"
        raise ValueError(f"record = {record!r} is not among the records of {where}; valid: "
                         f"{', '.join(label for label, _ in options)}")
    first = chosen[0] if chosen else options[0][1]
    pick = w.Dropdown(options=options, value=first, description="record")
    auto = w.Checkbox(value=True, description="band from kurtogram")
    low = w.FloatSlider(value=2000.0, min=0.0, max=5000.0, step=50.0, description="f_low, Hz",
                        continuous_update=False)
    high = w.FloatSlider(value=4000.0, min=500.0, max=6000.0, step=50.0, description="f_high, Hz",
                         continuous_update=False)
    names = [_CHANNEL_BEARING, *bearing_catalog()["designation"]]
    bearing = w.Dropdown(options=names, value=_CHANNEL_BEARING, description="bearing")
    out = w.Output()
    loaded: dict = {}  # the record on show, read once: the band and bearing controls reuse it

    def record_at(path, designation):
        """The record at ``path`` with the bearing ``designation`` (None: the file's own)."""
        key = (path, designation is None)  # the file's own bearing, or any chosen one
        if key not in loaded:
            if any(k[0] != path for k in loaded):
                loaded.clear()
            loaded[key] = read_record(path, fs=fs, speed_rpm=speed_rpm, bearing=designation,
                                      unit=None if unit is None or is_cwru_record(Path(path)) else unit)
        rec = loaded[key]
        return rec if designation is None else replace(rec, bearing=BallBearing.from_catalog(designation))

    def update(*_):
        low.disabled = high.disabled = bool(auto.value)
        try:
            rec = record_at(pick.value, None if bearing.value == _CHANNEL_BEARING else bearing.value)
            low.max = high.max = 0.5 * rec.fs
            lo_hz = float(low.value)
            band = None if auto.value else (lo_hz, max(float(high.value), lo_hz + 100.0))
            result = diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm, band_hz=band)
        except ValueError as err:
            with out:
                out.clear_output(wait=True)
                print(err)
            return
        box.result, box.record = result, rec
        with out:
            from IPython.display import display

            out.clear_output(wait=True)
            name = rec.record if rec.record is not None else Path(rec.path).name
            print(f"record {name} ({rec.condition}, {rec.channel}, {rec.fs:g} Hz, "
                  f"{rec.speed_rpm:g} rpm, grade {rec.grade or '-'}): verdict {result.attrs['verdict']}, "
                  f"confidence {result.attrs['confidence']:.3f}")
            print(levels_report(rec.signal, rec.fs, rec.unit,
                                unit_hint="give the explorer unit= ('g', 'm/s^2' or 'mm/s^2') to "
                                "have it in mm/s").text)
            display(result.drop(columns=["evidence", "verdict", "confidence"]).round(3))
            fig = plot_diagnosis(result, signal=rec.signal, fs=rec.fs)
            display(fig)
            plt.close(fig)

    for control in (pick, auto, low, high, bearing):
        control.observe(update, names="value")
    box = w.VBox([w.HBox([pick, bearing, auto]), w.HBox([low, high]), out])
    box.controls = {"record": pick, "auto_band": auto, "f_low": low, "f_high": high, "bearing": bearing}
    box.result = box.record = None
    update()
    return box
