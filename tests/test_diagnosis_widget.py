"""The diagnosis explorer and its plot, without a browser."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

from rotorkit.datasets.cwru import load_cwru
from rotorkit.diagnosis.envelope_diagnosis import diagnose
from rotorkit.paths import data_dir
from rotorkit.plotting.diagnosis import plot_diagnosis, plot_ses_comparison
from rotorkit.signals.envelope import squared_envelope_spectrum
from rotorkit.widgets.diagnosis import diagnosis_explorer


def test_plot_diagnosis_draws_band_and_family_lines():
    rec = load_cwru("outer")
    res = diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm)
    fig = plot_diagnosis(res, signal=rec.signal, fs=rec.fs)
    ax_band, _ax_cpw, ax_band_view = fig.axes[:3]
    assert [t.get_text() for t in ax_band_view.get_legend().get_texts()] == ["outer", "inner", "ball"]
    lo, hi = res.attrs["lines"].view("band").band_hz
    assert f"{lo:.0f}-{hi:.0f}" in ax_band.get_legend().get_texts()[0].get_text()
    assert "outer" in fig._suptitle.get_text()
    assert ax_band_view.get_xlabel() == "frequency [Hz]"
    plt.close(fig)
    fig = plot_diagnosis(diagnose(np.zeros(rec.signal.size), rec.fs, rec.bearing, rec.speed_rpm))
    assert "no usable signal" in fig.axes[0].texts[0].get_text()
    plt.close(fig)


def test_ses_comparison_normalizes_each_spectrum():
    rec = load_cwru(130)
    ses = squared_envelope_spectrum(rec.signal, rec.fs, (2000.0, 4000.0), nperseg=6400)
    ax = plot_ses_comparison({"a": ses, "b": ses}, marks_hz=(107.0,))
    assert max(line.get_ydata().max() for line in ax.get_lines()[:2]) == 1.0
    plt.close("all")


def test_explorer_follows_its_controls():
    box = diagnosis_explorer(record=130)
    assert box.result.attrs["verdict"] == "outer" and box.record.record == 130
    auto_band = box.result.attrs["lines"].view("band").band_hz
    box.controls["auto_band"].value = False
    box.controls["f_low"].value = 500.0
    box.controls["f_high"].value = 2000.0
    hand_band = box.result.attrs["lines"].view("band").band_hz
    assert hand_band == (500.0, 2000.0) != auto_band  # the check box changes the band
    assert box.controls["f_low"].disabled is False
    box.controls["auto_band"].value = True
    assert box.result.attrs["lines"].view("band").band_hz == auto_band
    box.controls["record"].value = str(data_dir() / "cwru" / "105_DE_12k_4s.npz")
    assert box.result.attrs["verdict"] == "inner"
    plt.close("all")


def test_explorer_lists_any_folder(tmp_path):
    rec = load_cwru(105)
    np.savez_compressed(tmp_path / "12k_Drive_End_IR007_0_105.npz", DE_time=rec.signal.astype(np.float32),
                        rpm=rec.speed_rpm, fs=rec.fs, record=105)
    box = diagnosis_explorer(tmp_path)
    assert box.record.condition == "inner" and box.result.attrs["verdict"] == "inner"
    plt.close("all")


def test_explorer_reads_a_data_collectors_folder(tmp_path, capsys):
    """A CSV export without a speed or bearing: the explorer says what is missing, and diagnoses
    the record once the speed is given and a bearing picked."""
    import pytest

    rec = load_cwru(130)
    x = rec.signal[:36000]
    lines = "\n".join(f"{i / rec.fs:.9f},{v:.9g}" for i, v in enumerate(x))
    (tmp_path / "pump3.csv").write_text("time,accel\n" + lines)
    (tmp_path / "notes.md").write_text("not a record")
    box = diagnosis_explorer(tmp_path, speed_rpm=rec.speed_rpm)
    assert [label for label, _ in box.controls["record"].options] == ["pump3.csv"]
    assert box.result is None  # no bearing yet: nothing diagnosed, the output says why
    assert "does not hold its bearing" in capsys.readouterr().out  # (an Output widget prints there
    # outside a kernel)
    box.controls["bearing"].value = "6205-2RS JEM"
    assert box.result.attrs["verdict"] == "outer" and box.record.fs == pytest.approx(rec.fs)
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match=r"holds no record file"):
        diagnosis_explorer(tmp_path / "empty")
    with pytest.raises(ValueError, match=r"speed_rpm = -1 rpm is out of range"):
        diagnosis_explorer(tmp_path, speed_rpm=-1.0)
    plt.close("all")


def test_explorer_shows_the_record_s_levels(tmp_path, capsys):
    """Beside the verdict, the record's overall levels: in SI for a CWRU record (in g), for a
    table only with the explorer's unit=, and a CWRU record in the same folder keeps its g."""
    import pytest

    from rotorkit.signals.levels import acceleration_in_si, overall_levels

    rec = load_cwru(130)
    x = rec.signal[:36000]
    (tmp_path / "pump3.csv").write_text("time,accel\n" + "\n".join(
        f"{i / rec.fs:.9f},{v:.9g}" for i, v in enumerate(x)))
    np.savez_compressed(tmp_path / "12k_Drive_End_IR007_0_105.npz", DE_time=load_cwru(105).signal,
                        rpm=1797.0, fs=12000.0, record=105)
    box = diagnosis_explorer(tmp_path, "pump3.csv", speed_rpm=rec.speed_rpm)
    box.controls["bearing"].value = "6205-2RS JEM"
    out = capsys.readouterr().out
    assert "levels (as recorded):" in out and "give the explorer unit=" in out
    box = diagnosis_explorer(tmp_path, "pump3.csv", speed_rpm=rec.speed_rpm, unit="g")
    box.controls["bearing"].value = "6205-2RS JEM"
    expected = overall_levels(acceleration_in_si(x, "g"), rec.fs)
    line = next(t for t in capsys.readouterr().out.splitlines() if t.startswith("levels:"))
    assert f"kurtosis {expected.kurtosis:.2f}" in line
    assert f"velocity {1e3 * expected.velocity_rms:.3g} mm/s" in line
    box.controls["record"].value = str(tmp_path / "12k_Drive_End_IR007_0_105.npz")
    assert box.result.attrs["verdict"] == "inner" and box.record.unit == "g"
    with pytest.raises(ValueError, match=r"unit = 'G' is not an acceleration unit"):
        diagnosis_explorer(tmp_path, unit="G")
    plt.close("all")
