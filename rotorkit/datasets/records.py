"""A measured vibration record from the files an engineer has: :func:`read_record`.

Data collectors and analysers export a record as a text table (CSV: one column per channel, an
optional time column) or as a WAV file; the CWRU data centre's files are MATLAB (``.mat``). All
three end up as one :class:`~rotorkit.datasets.cwru.MeasuredRecord` with its sampling rate, shaft
speed and monitored bearing, each either read from the file or given, and each checked:

* ``.mat`` / ``.npz``: a CWRU record (:func:`rotorkit.datasets.cwru.read_cwru`: its variables
  ``X<record>_DE_time`` ..., or its name, say so), its channel, rate, speed and bearing from the
  file and CWRU's naming, unless given here. Any other MATLAB file or NumPy archive is a set of
  named variables: the signal is the one numeric vector (or the one ``channel`` names), the rate
  and speed are scalar variables ``fs`` and ``rpm`` where the file has them, and the bearing must
  be given (nothing is assumed to be CWRU's).
* ``.csv`` / ``.txt``: numbers in columns, comma, semicolon, tab or space separated, with or
  without a header line; decimal commas where the columns are separated by semicolons, tabs or
  spaces (a comma-separated file whose header and rows disagree is refused, not guessed). A
  column named ``time``, ``time_s`` or ``t`` (s) gives the sampling rate when ``fs`` is not
  given; its steps must be uniform (a record with gaps or jitter cannot be
  analysed as if it were evenly sampled, so it is refused, not resampled). Where ``fs`` is given
  as well (times printed with too few digits), the column's mean rate must agree with it.
* ``.wav``: the rate from the file; integer samples are scaled to full scale (+-1).

Nothing is guessed: a rate, speed or bearing the file does not hold must be given, and the error
says which and how.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .._validation import check_positive, describe
from ..signals.levels import check_acceleration_unit
from .cwru import MeasuredRecord, read_cwru

__all__ = ["RECORD_SUFFIXES", "TIME_COLUMNS", "is_cwru_record", "read_record", "record_files"]

#: File types :func:`read_record` reads.
RECORD_SUFFIXES: tuple[str, ...] = (".mat", ".npz", ".csv", ".txt", ".wav")
#: Header names of a time column (s) in a text table.
TIME_COLUMNS: tuple[str, ...] = ("time", "time_s", "t")
#: How much of a text table is read to find its header, separator and decimal mark.
_HEAD_CHARS = 8192
#: Largest relative spread of a time column's steps accepted as uniform sampling.
_STEP_SPREAD = 1e-3
#: Largest relative difference between a given rate and a time column's (over its whole span).
_RATE_AGREEMENT = 1e-3


def record_files(folder: str | Path) -> list[Path]:
    """The record files of ``folder`` (the types :data:`RECORD_SUFFIXES`, sorted by name, not
    recursive); a ValueError for a folder that is missing or holds none."""
    where = Path(folder).expanduser()
    if not where.is_dir():
        raise ValueError(f"folder = {str(folder)!r} is not a directory; give a folder of records "
                         f"({', '.join(RECORD_SUFFIXES)})")
    files = sorted(f for f in where.iterdir() if f.is_file() and f.suffix.lower() in RECORD_SUFFIXES)
    if not files:
        raise ValueError(f"folder = {str(folder)!r} holds no record file ({', '.join(RECORD_SUFFIXES)})")
    return files


def read_record(path: str | Path, *, fs: float | None = None, speed_rpm: float | None = None,
                bearing: Any = None, channel: str | int | None = None,
                unit: str | None = None) -> MeasuredRecord:
    """Read one vibration record (module docstring for the formats).

    Parameters
    ----------
    path : str or Path
        The file: ``.mat`` or ``.npz`` (a CWRU record or any other), ``.csv``, ``.txt`` or ``.wav``.
    fs : float, optional
        Sampling rate, Hz (> 0). Needed for a text table without a time column and a MATLAB or
        NumPy file without a scalar ``fs``; where the file holds its rate (a WAV file, CWRU's
        naming, a variable ``fs``, a time column), a different value is an error (the file is
        right about itself).
    speed_rpm : float, optional
        Shaft speed, rpm (> 0). Needed where the file holds none (text, WAV, a MATLAB or NumPy
        file without a scalar ``rpm``); otherwise it replaces the stored or nominal speed.
    bearing : BallBearing or str, optional
        The monitored bearing, or its catalogue designation. Needed for every file but a CWRU
        record, whose default is the channel's bearing.
    channel : str or int, optional
        CWRU: ``"DE"``, ``"FE"`` or ``"BA"``. Other MATLAB / NumPy files: a variable's name.
        Text: a column's header name or its 0-based index. WAV: the 0-based channel. Default:
        the only signal there is.
    unit : str, optional
        The acceleration unit of the samples: ``"g"``, ``"m/s^2"`` or ``"mm/s^2"``
        (:data:`rotorkit.signals.levels.ACCELERATION_UNITS`). CWRU records are in g, and another
        value is an error; other files hold no unit, and without one their levels
        (:meth:`MeasuredRecord.overall_levels`) have none either. The diagnosis needs no unit.

    Returns
    -------
    MeasuredRecord
        ``condition`` ``"unknown"`` (CWRU: the seeded fault), ``unit`` the given one, or the
        file's (``g`` for CWRU, ``"(as recorded)"`` for text, MATLAB and NumPy files,
        ``"(full scale)"`` for WAV), ``speed_stored`` True
        when the speed came from the file.

    Raises
    ------
    ValueError
        For a missing or unreadable file, an unknown type, channel or column, a non-numeric,
        empty or non-uniformly sampled record, or a rate, speed or bearing that is missing or
        contradicts the file; the message names the parameter and the valid values.
    """
    if not isinstance(path, (str, Path)):
        raise ValueError(f"path must be a file path (str or Path); got {describe(path)}")
    p = Path(path).expanduser()
    if not p.is_file():
        raise ValueError(f"path = {str(path)!r} is not a file")
    suffix = p.suffix.lower()
    if suffix not in RECORD_SUFFIXES:
        raise ValueError(f"path = {str(path)!r}: unknown file type {p.suffix!r}; valid: "
                         f"{', '.join(RECORD_SUFFIXES)}")
    fs = None if fs is None else check_positive("fs", fs, "Hz")
    speed_rpm = None if speed_rpm is None else check_positive("speed_rpm", speed_rpm, "rpm")
    given = _bearing(bearing)
    unit = None if unit is None else check_acceleration_unit(unit)
    if is_cwru_record(p):
        if channel is not None and not isinstance(channel, str):
            raise ValueError(f"channel = {channel!r}: a CWRU file's channel is 'DE', 'FE' or 'BA'")
        rec = read_cwru(p, channel, fs=fs, speed_rpm=speed_rpm)
        _check_given_rate(fs, rec.fs, f"{p.name}, recorded at {rec.fs:g} Hz")
        if unit is not None and unit != rec.unit:
            raise ValueError(f"unit = {unit!r} contradicts {p.name}: CWRU records are in "
                             f"{rec.unit}; leave unit out")
        if speed_rpm is not None and rec.speed_stored:
            rec = replace(rec, speed_rpm=speed_rpm, speed_stored=False)
        return rec if given is None else replace(rec, bearing=given)
    stored_rpm = None
    if suffix in (".mat", ".npz"):
        x, rate, stored_rpm, name = _variables(p, channel, fs)
        file_unit = "(as recorded)"
    elif suffix == ".wav":
        x, rate, name = _wav(p, channel)
        _check_given_rate(fs, rate, f"{p.name}, recorded at {rate:g} Hz")
        file_unit = "(full scale)"
    else:
        x, rate, name = _table(p, channel, fs)
        file_unit = "(as recorded)"
    from_file = speed_rpm is None and stored_rpm is not None
    if from_file:
        speed_rpm = check_positive(f"{p.name}: stored rpm", stored_rpm, "rpm")
    missing = [(param, what) for param, what, v in (
        ("speed_rpm", "shaft speed (rpm)", speed_rpm),
        ("bearing", "bearing (a BallBearing or a catalogue designation such as '6205')", given))
        if v is None]
    if missing:
        raise ValueError(f"{p.name} does not hold its " + " or its ".join(w for _, w in missing)
                         + "; give " + " and ".join(n for n, _ in missing))
    return MeasuredRecord(signal=x, fs=float(rate), speed_rpm=float(speed_rpm), bearing=given,
                          condition="unknown", record=None, channel=name,
                          unit=file_unit if unit is None else unit,
                          source=str(p), speed_stored=from_file, path=str(p))


def is_cwru_record(p: Path) -> bool:
    """True for a CWRU record: a MATLAB file or NumPy archive whose variables
    (``X<record>_<channel>_time``; an archive's ``<channel>_time`` or ``record``) or name say so."""
    from .cwru_files import _MAT_TIME, parse_cwru_name

    if p.suffix.lower() not in (".mat", ".npz"):
        return False
    if parse_cwru_name(p).record is not None:
        return True
    names = _variable_names(p)
    archive_keys = {f"{ch}_time" for ch in ("DE", "FE", "BA")} | {"record"}
    return any(_MAT_TIME.match(k) for k in names) or (
        p.suffix.lower() == ".npz" and bool(archive_keys & set(names)))


def _variable_names(p: Path) -> list[str]:
    """The variable names of a MATLAB file or NumPy archive ([] if it cannot be read)."""
    try:
        if p.suffix.lower() == ".mat":
            import scipy.io

            return [name for name, *_ in scipy.io.whosmat(str(p))]
        with np.load(p) as z:
            return list(z.files)
    except Exception:  # unreadable: the reader that follows says why, with the file's name
        return []


def _variables(p: Path, channel: str | int | None, fs: float | None):
    """(samples, rate in Hz, stored rpm or None, variable name) of a MATLAB file or NumPy archive
    that is not a CWRU record."""
    try:
        if p.suffix.lower() == ".mat":
            import scipy.io

            data = {k: v for k, v in scipy.io.loadmat(str(p)).items() if not k.startswith("__")}
        else:
            with np.load(p, allow_pickle=False) as z:
                data = {k: z[k] for k in z.files}
    except Exception as exc:  # scipy and numpy raise several types for a file that is not theirs
        kind = "MATLAB file" if p.suffix.lower() == ".mat" else "NumPy archive"
        raise ValueError(f"{p.name}: not a readable {kind} ({exc})") from None
    arrays = {k: np.asarray(v) for k, v in data.items()}
    scalars = {k.lower(): a for k, a in arrays.items() if a.size == 1 and a.dtype.kind in "iuf"}
    vectors = [k for k, a in arrays.items() if a.size > 1 and a.dtype.kind in "iuf"
               and sum(n > 1 for n in a.shape) == 1]
    if channel is None:
        if len(vectors) != 1:
            raise ValueError(f"{p.name} holds {len(vectors)} signal vectors {sorted(vectors)}; give "
                             "channel (the variable's name)")
        name = vectors[0]
    elif str(channel) in vectors:
        name = str(channel)
    else:
        raise ValueError(f"channel = {channel!r} is not a signal vector of {p.name}; valid: "
                         f"{sorted(vectors)}")
    x = arrays[name].astype(float).ravel()
    if not np.all(np.isfinite(x)):
        i = int(np.argmax(~np.isfinite(x)))
        raise ValueError(f"{p.name}: {name}[{i}] = {x[i]:g} is not a finite number; valid input: "
                         "finite samples")
    stored = float(scalars["fs"].ravel()[0]) if "fs" in scalars else None
    if fs is None:
        if stored is None:
            raise ValueError(f"{p.name} holds no sampling rate (a scalar variable fs); give fs "
                             "(the sampling rate, Hz)")
        fs = check_positive(f"{p.name}: stored fs", stored, "Hz")
    elif stored is not None:
        _check_given_rate(fs, stored, f"{p.name}, recorded at {stored:g} Hz")
    rpm = float(scalars["rpm"].ravel()[0]) if "rpm" in scalars else None
    return x, fs, rpm, name


def _bearing(bearing: Any):
    """The bearing given (a BallBearing, or a catalogue designation), or None."""
    from ..bearings.geometry import BallBearing, check_bearing

    if bearing is None:
        return None
    if isinstance(bearing, str):
        return BallBearing.from_catalog(bearing)
    return check_bearing(bearing)


def _wav(p: Path, channel: str | int | None) -> tuple[np.ndarray, float, str]:
    """(samples scaled to +-1 full scale, rate in Hz, channel name) of a WAV file."""
    from scipy.io import wavfile

    try:
        rate, data = wavfile.read(p)
    except (ValueError, OSError, EOFError) as exc:
        raise ValueError(f"{p.name} is not a readable WAV file: {exc}") from None
    data = np.asarray(data)
    if data.ndim == 1:
        data = data[:, None]
    n_ch = data.shape[1]
    if channel is None:
        if n_ch > 1:
            raise ValueError(f"{p.name} holds {n_ch} channels; give channel = 0 .. {n_ch - 1}")
        k = 0
    else:
        k = _index("channel", channel, n_ch, p.name)
    x = data[:, k]
    if np.issubdtype(x.dtype, np.integer):
        info = np.iinfo(x.dtype)
        # unsigned 8-bit WAV is offset binary: 128 is zero
        x = (x.astype(float) - (128.0 if info.min == 0 else 0.0)) / (-float(info.min) if info.min
                                                                     else 128.0)
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        raise ValueError(f"{p.name} holds 0 samples")
    return x, float(rate), str(k)


def _index(name: str, value: str | int, n: int, file: str) -> int:
    """A 0-based index given as int or digits, checked against ``n``."""
    try:
        k = int(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} is not a channel number of {file}; valid: "
                         f"0 .. {n - 1}") from None
    if not 0 <= k < n:
        raise ValueError(f"{name} = {k} is out of range for {file}; valid: 0 .. {n - 1}")
    return k


def _table(p: Path, channel: str | int | None, fs: float | None) -> tuple[np.ndarray, float, str]:
    """(samples, rate in Hz, column name) of a text table."""
    try:
        with open(p, encoding="utf-8", errors="replace") as f:
            head = f.read(_HEAD_CHARS + 1)
    except OSError as exc:
        raise ValueError(f"{p.name} cannot be read: {exc}") from None
    rows = head.splitlines()
    if len(head) > _HEAD_CHARS and len(rows) > 1:
        rows = rows[:-1]  # the last line read may be cut short
    lines = [line.strip() for line in rows if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise ValueError(f"{p.name} is empty; valid input: numbers in columns")
    has_header = any(not _numeric(tok.strip('"')) for tok in re.split(r"[,;\t ]+", lines[0]) if tok)
    data = lines[1] if has_header and len(lines) > 1 else lines[0]
    sep = next((c for c in (";", "\t", ",") if c in data), " ")
    decimal = "," if sep != "," and re.search(r"\d,\d", data) else "."
    n_names = len(re.split(r"[,;\t]", lines[0]))
    if has_header and sep == "," and len(data.split(",")) != n_names:
        raise ValueError(f"{p.name}: the header names {n_names} column(s) but the first row holds "
                         f"{len(data.split(','))} comma-separated fields (decimal commas?); valid "
                         "input: '.' decimals, or ';' between columns")
    try:
        df = pd.read_csv(p, sep=r"\s+" if sep == " " else sep, header=0 if has_header else None,
                         comment="#", skip_blank_lines=True, keep_default_na=False, decimal=decimal)
    except (ValueError, pd.errors.ParserError) as exc:
        raise ValueError(f"{p.name} is not a table of numbers: {exc}") from None
    df.columns = [str(c).strip() for c in df.columns]
    time_col = next((c for c in df.columns if c.lower() in TIME_COLUMNS), None) if has_header else None
    data_cols = [c for c in df.columns if c != time_col]
    if channel is None:
        if len(data_cols) != 1:
            raise ValueError(f"{p.name} holds {len(data_cols)} signal columns {data_cols}; give "
                             "channel (a column name or 0-based index)")
        col = data_cols[0]
    elif isinstance(channel, str) and channel in df.columns and channel != time_col:
        col = channel
    elif isinstance(channel, str) and not channel.isdigit():
        raise ValueError(f"channel = {channel!r} is not a column of {p.name}; valid: {data_cols}")
    else:
        col = data_cols[_index("channel", channel, len(data_cols), p.name)]
    x = _numbers(df[col], col, p.name)
    if x.size == 0:
        raise ValueError(f"{p.name}: column {col!r} holds 0 samples")
    if fs is None:
        if time_col is None:
            raise ValueError(f"{p.name} has no time column ({', '.join(TIME_COLUMNS)}); give fs "
                             "(the sampling rate, Hz)")
        fs = _rate(_numbers(df[time_col], time_col, p.name), p.name)
    elif time_col is not None:  # both: they must agree
        t = _numbers(df[time_col], time_col, p.name)
        if t.size > 1 and t[-1] > t[0]:
            rate = _span_rate(t)
            _check_given_rate(fs, rate, f"the time column of {p.name} ({rate:.6g} Hz over its "
                              f"{float(t[-1] - t[0]):.4g} s)", _RATE_AGREEMENT)
    return x, fs, col


def _numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _numbers(column: pd.Series, name: str, file: str) -> np.ndarray:
    """A column as float64; an error naming the first entry that is not a finite number."""
    x = pd.to_numeric(column, errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(x)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"{file}: column {name!r} row {i + 1} holds {str(column.iloc[i])!r}, not a finite "
                         "number; valid input: numbers only")
    return x


def _rate(t: np.ndarray, file: str) -> float:
    """Sampling rate of a uniform time column (s), Hz."""
    if t.size < 2:
        raise ValueError(f"{file}: a time column of {t.size} sample(s) gives no sampling rate; give fs")
    steps = np.diff(t)
    step = float(np.median(steps))
    if step <= 0.0:
        raise ValueError(f"{file}: the time column does not increase; give fs or fix the column")
    spread = float(np.max(np.abs(steps - step)) / step)
    if spread > _STEP_SPREAD:
        i = int(np.argmax(np.abs(steps - step)))
        raise ValueError(f"{file}: the time column is not evenly sampled (step {steps[i]:.6g} s at "
                         f"row {i + 2} against the median {step:.6g} s, a spread of "
                         f"{100 * spread:.3g} %; valid: below {100 * _STEP_SPREAD:g} %): resample "
                         "the record, or give fs if the times are only rounded")
    return _span_rate(t)


def _span_rate(t: np.ndarray) -> float:
    """Mean sampling rate of an increasing time column (s) over its whole span, Hz: rounded times
    average out."""
    return (t.size - 1) / float(t[-1] - t[0])


def _check_given_rate(fs: float | None, stored: float, says: str, rel_tol: float = 1e-9) -> None:
    """A rate the caller gave (Hz, or None) must agree with ``stored``, the one the file holds
    (``says``: where and how the file says it)."""
    if fs is not None and not math.isclose(fs, stored, rel_tol=rel_tol):
        raise ValueError(f"fs = {fs:g} Hz contradicts {says}; leave fs out")
