"""Command line: python -m rotorkit bearing / catalog."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from rotorkit.bearings.geometry import BallBearing
from rotorkit.bearings.hertz import contact_stiffness
from rotorkit.bearings.kinematics import defect_frequencies
from rotorkit.bearings.load_distribution import average_radial_stiffness, static_load_distribution
from rotorkit.cli import build_parser, main


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def value(text: str, label: str) -> float:
    m = re.search(re.escape(label) + r"\s+([-+0-9.eE]+)", text)
    assert m, f"{label!r} not in output"
    return float(m.group(1))


def test_bearing_report_matches_the_library(capsys):
    code, out, err = run(capsys, "bearing", "6205-2RS", "JEM", "--rpm", "1797", "--load", "1000")
    assert code == 0 and err == ""
    b = BallBearing.from_catalog("6205-2RS JEM")
    assert "Bearing 6205-2RS JEM" in out and "published" in out and "CWRU" in out
    f = defect_frequencies(b, 1797.0)
    assert value(out, "BPFO (outer race)") == pytest.approx(f.bpfo, abs=1e-4)
    assert value(out, "BPFI (inner race)") == pytest.approx(f.bpfi, abs=1e-4)
    # the order column: CWRU's published factor 3.5848 (outer), 4.7135 (ball, = 2 x BSF)
    assert re.search(r"BPFO \(outer race\)\s+\S+\s+3\.5847", out)
    assert re.search(r"2 x BSF \(ball defect\)\s+\S+\s+4\.7134", out)
    cs = contact_stiffness(b)
    assert value(out, "K total (in series)") == pytest.approx(cs.total, rel=1e-4)
    res = static_load_distribution(b, 1000.0)
    kavg = average_radial_stiffness(b, 1000.0)
    assert value(out, "deflection") == pytest.approx(res.deflection * 1e6, abs=1e-3)
    assert value(out, "loaded balls") == res.n_loaded
    assert value(out, "kyy averaged over cage positions") == pytest.approx(kavg[1, 1], rel=1e-4)


def test_estimated_bearing_clearance_and_method(capsys):
    code, out, _ = run(capsys, "bearing", "6308", "--clearance-um", "10", "--method",
                       "brewe-hamrock", "--rpm", "1500", "--outer-rpm", "100")
    assert code == 0
    assert "ESTIMATED" in out and "0.587" in out and "ISO 15" in out
    assert value(out, "diametral clearance P_d") == 10.0
    b = BallBearing.from_catalog("6308", diametral_clearance=10e-6)
    cs = contact_stiffness(b, method="brewe-hamrock")
    assert value(out, "K inner") == pytest.approx(cs.inner, rel=1e-4)
    assert value(out, "relative shaft speed |f_i - f_o|") == pytest.approx(1400.0 / 60.0, abs=1e-4)
    assert "--load" in out                # no load given: the report says how to get stiffness


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["bearing", "6299", "--rpm", "1000"], r"designation = '6299'.*close matches"),
        (["bearing", "6205", "--rpm", "nan"], r"--rpm = nan rpm is not finite"),
        (["bearing", "6205", "--rpm", "1000", "--outer-rpm", "inf"], r"--outer-rpm = inf rpm"),
        (["bearing", "6205", "--load", "-5"], r"--load = -5 N is out of range"),
        (["bearing", "6205", "--load", "0"], r"--load = 0 N is out of range"),
        (["bearing", "6205", "--clearance-um", "-1"], r"--clearance-um = -1 um is out of range"),
        (["catalog", "--series", "64xx"], r"--series = '64xx'"),
    ],
)
def test_bad_input_exits_2_with_a_message(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert err.startswith("error: ") and re.search(message, err)


def test_argparse_errors_exit_2(capsys):
    assert run(capsys, "bearing", "6205", "--method", "bogus")[0] == 2
    assert run(capsys, "bearing", "6205", "--rpm", "fast")[0] == 2
    assert run(capsys)[0] == 2                         # no sub-command
    assert run(capsys, "--help")[0] == 0
    assert {"bearing", "catalog"} <= set(build_parser()._subparsers._group_actions[0].choices)


def test_catalog_lists_every_designation(capsys):
    from rotorkit.bearings.catalog import bearing_catalog

    code, out, _ = run(capsys, "catalog")
    assert code == 0
    lines = out.strip().splitlines()
    assert len(lines) == 1 + len(bearing_catalog())
    assert re.search(r"6310\s+63xx\s+50 x 110 x 27\s+8", out)
    code, out, _ = run(capsys, "catalog", "--series", "cwru")
    assert code == 0 and len(out.strip().splitlines()) == 3 and "6203-2RS JEM" in out


def test_module_entry_point_runs():
    proc = subprocess.run([sys.executable, "-m", "rotorkit", "catalog", "--series", "CWRU"],
                          capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 0 and "6205-2RS JEM" in proc.stdout
    proc = subprocess.run([sys.executable, "-m", "rotorkit", "bearing", "nope"],
                          capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 2 and "not in the bearing catalogue" in proc.stderr


def test_a_load_past_c0_warns_and_still_reports(capsys):
    code, out, err = run(capsys, "bearing", "6205", "--load", "1e4")
    assert code == 0
    assert err.startswith("warning: --load = 10000 N: radial_load = 1e+04 N") and "C0 = 7648 N" in err
    assert err.count("warning:") == 1
    assert value(out, "static load rating C0 (ISO 76)") == pytest.approx(7.648, abs=1e-3)
    assert value(out, "max contact stress (inner race)") > 4.2


def test_a_meaningless_load_is_an_error(capsys):
    code, out, err = run(capsys, "bearing", "6205", "--load", "1e7")
    assert code == 2 and out == ""
    assert "Hertz theory does not apply" in err and "radial_load = 1e+07 N" in err


def test_zero_speed_prints_orders_not_nan(capsys):
    code, out, _ = run(capsys, "bearing", "6205", "--rpm", "0")
    assert code == 0 and "nan" not in out.lower()
    assert value(out, "BPFO (outer race)") == 0.0
    assert re.search(r"BPFO \(outer race\)\s+0\.0000\s+3\.58478", out)


def test_ctrl_c_exits_130_without_a_traceback(capsys, monkeypatch):
    import rotorkit.cli as cli

    def interrupted(args):
        raise KeyboardInterrupt

    parser = cli.build_parser()
    monkeypatch.setattr(cli, "build_parser", lambda: parser)
    for action in parser._subparsers._group_actions[0].choices.values():
        action.set_defaults(func=interrupted)
    code, _, err = run(capsys, "catalog")
    assert code == cli.EXIT_INTERRUPTED == 130
    assert err.strip() == "interrupted" and "Traceback" not in err


def test_a_closed_pipe_ends_quietly():
    """``python -m rotorkit bearing 6205 ... | head -3``: no BrokenPipeError traceback. The reader
    closes its end before the command writes, so the write meets a closed pipe (EPIPE)."""
    proc = subprocess.Popen([sys.executable, "-m", "rotorkit", "bearing", "6205", "--rpm", "1797",
                             "--load", "1000"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    code = proc.wait(timeout=120)
    assert "Traceback" not in err and "BrokenPipeError" not in err, err
    assert code == 141


def test_diagnose_names_the_shipped_outer_race_fault_and_writes_its_table(capsys, tmp_path):
    """Record 130 (outer race, 0.007 in; Smith & Randall 2015 grade it clearly diagnosable) and the
    healthy record 97, read from their files: the command says what rk.diagnose says."""
    import numpy as np
    import pandas as pd

    import rotorkit as rk
    from rotorkit.paths import data_dir

    out_csv = tmp_path / "verdict.csv"
    code, out, err = run(capsys, "diagnose", str(data_dir() / "cwru" / "130_DE_12k_10s.npz"),
                         "--out", str(out_csv))
    assert code == 0 and err == ""
    assert "verdict: outer" in out and "1796 rpm (stored in the file)" in out
    assert "bearing 6205-2RS JEM" in out
    table = pd.read_csv(out_csv)
    rec = rk.load_cwru(130)
    direct = rk.diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm)
    assert list(table["fault"]) == list(direct["fault"])
    np.testing.assert_allclose(table["score"], direct["score"], rtol=1e-5)
    assert set(table["verdict"]) == {"outer"}
    code, out, _ = run(capsys, "diagnose", str(data_dir() / "cwru" / "097_DE_48k_3s.npz"))
    assert code == 0 and "verdict: none" in out


def test_diagnose_reads_a_table_with_the_speed_and_bearing_given(capsys, tmp_path):
    import numpy as np

    import rotorkit as rk

    rec = rk.load_cwru(130)
    x = rec.signal[:36000]
    path = tmp_path / "collector.csv"
    path.write_text("time,accel\n" + "\n".join(f"{i / rec.fs:.9f},{v:.9g}" for i, v in enumerate(x)))
    code, out, err = run(capsys, "diagnose", str(path), "--rpm", "1796", "--bearing", "6205-2RS", "JEM")
    assert code == 0, err
    assert "verdict: outer" in out and "12000 Hz" in out and "(given)" in out
    code, _, err = run(capsys, "diagnose", str(path), "--bearing", "6205")
    assert code == 2 and "give --rpm" in err
    code, _, err = run(capsys, "diagnose", str(path), "--rpm", "1796", "--bearing", "6205",
                       "--fs", "48000")
    assert code == 2 and "--fs = 48000 Hz contradicts the time column" in err and "leave --fs out" in err
    code, out, err = run(capsys, "diagnose", str(path), "--rpm", "1796", "--bearing", "6205",
                         "--fs", "12000")
    assert code == 0 and "verdict: outer" in out, err
    rounded = tmp_path / "rounded.csv"  # times to 1 ms at 12 kHz: only a given rate can read them
    rounded.write_text("time,accel\n" + "\n".join(f"{i / rec.fs:.3f},{v:.9g}" for i, v in enumerate(x)))
    code, _, err = run(capsys, "diagnose", str(rounded), "--rpm", "1796", "--bearing", "6205")
    assert code == 2 and "the time column does not increase; give --fs" in err
    code, out, err = run(capsys, "diagnose", str(rounded), "--rpm", "1796", "--bearing", "6205",
                         "--fs", "12000")
    assert code == 0 and "verdict: outer" in out, err
    assert np.isfinite(rec.fs)


def test_diagnose_of_a_dead_sensor_warns_and_makes_no_diagnosis(capsys, tmp_path):
    path = tmp_path / "dead.txt"
    path.write_text("0\n" * 40000)
    code, out, err = run(capsys, "diagnose", str(path), "--fs", "12000", "--rpm", "1796",
                         "--bearing", "6205")
    assert code == 0
    assert err.startswith("warning: ") and "no usable signal" in err
    assert "verdict: no usable signal" in out and out.count("dead or disconnected sensor") == 1


def test_diagnose_of_several_records_gives_a_line_each_and_goes_on_past_a_bad_file(capsys, tmp_path):
    """The shipped excerpts (97 healthy, 105 inner race, 130 outer race, 222 ball) and a file that
    cannot be diagnosed: each good record gets the verdict rk.diagnose gives it, the bad one its
    error on its line, the CSV keeps the diagnosed records, and the exit code says one failed."""
    import pandas as pd

    import rotorkit as rk
    from rotorkit.paths import data_dir

    names = ["097_DE_48k_3s.npz", "105_DE_12k_4s.npz", "130_DE_12k_10s.npz", "222_DE_12k_4s.npz"]
    bad = tmp_path / "short.csv"
    bad.write_text("time,accel\n" + "".join(f"{i / 12000:.9f},{(-1) ** i * 0.1}\n" for i in range(100)))
    out_csv = tmp_path / "all.csv"
    code, out, err = run(capsys, "diagnose", *[str(data_dir() / "cwru" / n) for n in names], str(bad),
                         "--rpm", "1796", "--bearing", "6205-2RS", "JEM",
                         "--out", str(out_csv))
    assert code == 2, err
    assert "1 could not be diagnosed" in err and "short.csv: signal is" in err
    assert "5 records:" in err and "table written to" in err and "(4 records)" in err
    expected = {}
    for n in names:
        rec = rk.datasets.records.read_record(data_dir() / "cwru" / n, speed_rpm=1796.0,
                                              bearing="6205-2RS JEM")
        expected[n] = rk.diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm).attrs["verdict"]
    assert list(expected.values()) == ["none", "inner", "outer", "ball"]
    for n, verdict in expected.items():
        assert re.search(rf"^  {re.escape(n)}\s+{verdict}\s", out, re.M), out
    assert re.search(r"^  short.csv\s+error\s", out, re.M)
    table = pd.read_csv(out_csv)
    assert table.groupby("file")["verdict"].first().rename(lambda f: f.rsplit("/", 1)[-1]).to_dict() \
        == expected


def test_diagnose_of_a_folder_reads_its_record_files(capsys, tmp_path):
    import numpy as np

    import rotorkit as rk

    rec = rk.load_cwru(130)
    np.savez(tmp_path / "a.npz", x=rec.signal[:36000], fs=rec.fs, rpm=rec.speed_rpm)
    np.savez(tmp_path / "b.npz", x=rec.signal[36000:72000], fs=rec.fs, rpm=rec.speed_rpm)
    (tmp_path / "notes.md").write_text("not a record")
    code, out, err = run(capsys, "diagnose", str(tmp_path), "--bearing", "6205-2RS", "JEM")
    assert code == 0, err
    assert "Diagnosis of 2 records" in out and "2 records: 2 outer" in out
    empty = tmp_path / "empty"
    empty.mkdir()
    code, _, err = run(capsys, "diagnose", str(empty))
    assert code == 2 and "is a folder without a record file" in err


def test_ctrl_c_in_a_batch_keeps_the_records_diagnosed(capsys, tmp_path, monkeypatch):
    import pandas as pd

    import rotorkit.diagnosis.envelope_diagnosis as ed
    from rotorkit.paths import data_dir

    real, calls = ed.diagnose, []

    def stop_at_the_second(*a, **k):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*a, **k)

    monkeypatch.setattr(ed, "diagnose", stop_at_the_second)
    out_csv = tmp_path / "partial.csv"
    code, _, err = run(capsys, "diagnose", str(data_dir() / "cwru" / "130_DE_12k_10s.npz"),
                       str(data_dir() / "cwru" / "105_DE_12k_4s.npz"), "--out", str(out_csv))
    assert code == 130 and "interrupted" in err
    kept = pd.read_csv(out_csv)
    assert set(kept["file"].map(lambda f: f.rsplit("/", 1)[-1])) == {"130_DE_12k_10s.npz"}
    assert set(kept["verdict"]) == {"outer"}


def test_diagnose_takes_a_demodulation_band(capsys, tmp_path):
    import numpy as np
    import pandas as pd

    import rotorkit as rk
    from rotorkit.paths import data_dir

    out_csv = tmp_path / "band.csv"
    code, out, err = run(capsys, "diagnose", str(data_dir() / "cwru" / "130_DE_12k_10s.npz"),
                         "--band", "2000", "5000", "--out", str(out_csv))
    assert code == 0 and "verdict: outer" in out, err
    rec = rk.load_cwru(130)
    direct = rk.diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm, band_hz=(2000.0, 5000.0))
    table = pd.read_csv(out_csv)
    np.testing.assert_allclose(table["score"], direct["score"], rtol=1e-5)
    band_rows = table[table["view"] == "band"]
    assert len(band_rows) and set(band_rows["band_low_hz"]) == {2000.0}


def test_diagnose_reports_the_record_s_overall_levels(capsys, tmp_path):
    """The levels line and the CSV columns are rotorkit.signals.levels' of the record in SI; a
    table holds no unit, so its velocity waits for --unit, and a unit contradicting a CWRU file's
    (g) is an error naming --unit."""
    import numpy as np
    import pandas as pd

    import rotorkit as rk
    from rotorkit.paths import data_dir

    rec = rk.load_cwru(130)
    lv = rec.overall_levels()
    out_csv = tmp_path / "levels.csv"
    code, out, err = run(capsys, "diagnose", str(data_dir() / "cwru" / "130_DE_12k_10s.npz"),
                         "--out", str(out_csv))
    assert code == 0, err
    line = next(t for t in out.splitlines() if t.strip().startswith("levels:"))
    assert value(line, "levels:") == pytest.approx(lv.acceleration_rms, rel=2e-3)
    assert value(line, "kurtosis") == pytest.approx(lv.kurtosis, abs=0.006)
    assert value(line, "velocity") == pytest.approx(1e3 * lv.velocity_rms, rel=2e-3)
    assert "mm/s RMS (10-1000 Hz, ISO 2954)" in line
    table = pd.read_csv(out_csv)
    assert set(table["level_unit"]) == {"m/s^2"}
    np.testing.assert_allclose(table["velocity_rms_mm_s"], 1e3 * lv.velocity_rms, rtol=1e-5)
    np.testing.assert_allclose(table["kurtosis"], lv.kurtosis, rtol=1e-5)

    path = tmp_path / "collector.csv"
    x = rec.signal[:36000]
    path.write_text("time,accel\n" + "\n".join(f"{i / rec.fs:.9f},{v:.9g}" for i, v in enumerate(x)))
    given = ("--rpm", "1796", "--bearing", "6205")
    code, out, err = run(capsys, "diagnose", str(path), *given)
    assert code == 0 and "levels (as recorded):" in out and "velocity: give --unit" in out, err
    code, out, err = run(capsys, "diagnose", str(path), *given, "--unit", "g")
    assert code == 0, err
    line = next(t for t in out.splitlines() if t.strip().startswith("levels:"))
    short = rk.signals.overall_levels(rk.signals.acceleration_in_si(x, "g"), rec.fs)
    assert value(line, "velocity") == pytest.approx(1e3 * short.velocity_rms, rel=2e-3)
    code, _, err = run(capsys, "diagnose", str(data_dir() / "cwru" / "130_DE_12k_10s.npz"),
                       "--unit", "m/s^2")
    assert code == 2 and "--unit = 'm/s^2' contradicts 130_DE_12k_10s.npz" in err
    assert "leave --unit out" in err


def test_the_unit_option_offers_the_units_the_levels_know():
    from rotorkit.signals.levels import ACCELERATION_UNITS

    diagnose = build_parser()._subparsers._group_actions[0].choices["diagnose"]
    unit = next(a for a in diagnose._actions if a.dest == "unit")
    assert set(unit.choices) == set(ACCELERATION_UNITS)
