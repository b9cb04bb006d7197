"""Measured vibration records of the Case Western Reserve University bearing data centre: the
excerpts shipped in ``data/cwru/`` (:func:`load_cwru`) and any CWRU file a user has
(:func:`read_cwru`; formats in :mod:`rotorkit.datasets.cwru_files`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .._validation import check_positive, describe
from ..paths import data_dir
from ..signals.levels import (
    ACCELERATION_UNITS,
    ISO_2954_BAND_HZ,
    OverallLevels,
    acceleration_in_si,
    overall_levels,
)
from .cwru_files import (
    CHANNEL_BEARINGS,
    CWRU_NOMINAL_RPM,
    CWRULabel,
    cwru_files,
    parse_cwru_name,
    read_cwru_arrays,
)

__all__ = [
    "CWRU_RECORDS",
    "MeasuredRecord",
    "load_cwru",
    "read_cwru",
    "read_cwru_folder",
]

#: The shipped CWRU excerpts: record number -> (condition, file). See data/README.md.
CWRU_RECORDS: dict[int, tuple[str, str]] = {
    97: ("normal", "cwru/097_DE_48k_3s.npz"),
    105: ("inner", "cwru/105_DE_12k_4s.npz"),
    118: ("ball", "cwru/118_DE_12k_4s.npz"),
    130: ("outer", "cwru/130_DE_12k_10s.npz"),
    222: ("ball", "cwru/222_DE_12k_4s.npz"),
}


@dataclass(frozen=True)
class MeasuredRecord:
    """A measured vibration record with what is known about it.

    Attributes
    ----------
    signal : numpy.ndarray
        Acceleration, in ``unit`` (CWRU: g), float64.
    fs : float
        Sampling rate, Hz.
    speed_rpm : float
        Shaft speed, rpm (recorded, or CWRU's nominal speed for the load: ``speed_stored``).
    bearing : BallBearing
        The bearing the channel monitors.
    condition : str
        ``"normal"``, ``"inner"``, ``"ball"``, ``"outer"`` (the seeded fault) or ``"unknown"``.
    record : int or None
        CWRU record number.
    channel : str
        ``"DE"``, ``"FE"`` or ``"BA"`` (drive-end, fan-end, base accelerometer).
    unit, source : str
    fault_end : str or None
        End of the seeded fault (``"DE"``/``"FE"``).
    load_hp : int or None
        Motor load, hp.
    size_in : float or None
        Fault diameter, inches.
    position_oclock : int or None
        Outer-race fault position.
    grade : str or None
        Smith & Randall (2015) diagnosability grade, where known.
    speed_stored : bool
        False when the file held no speed and the nominal one is used.
    path : str
        The file read ("" for the shipped excerpts).
    """

    signal: np.ndarray = field(repr=False)
    fs: float
    speed_rpm: float
    bearing: Any = field(repr=False)
    condition: str
    record: int | None
    channel: str = "DE"
    unit: str = "g"
    source: str = "Case Western Reserve University Bearing Data Center (K.A. Loparo)"
    fault_end: str | None = None
    load_hp: int | None = None
    size_in: float | None = None
    position_oclock: int | None = None
    grade: str | None = None
    speed_stored: bool = True
    path: str = ""

    @property
    def time(self) -> np.ndarray:
        """Sample times, s."""
        return np.arange(self.signal.size) / self.fs

    @property
    def duration(self) -> float:
        """Record length, s."""
        return self.signal.size / self.fs

    @property
    def name(self) -> str:
        """Short name: record, condition, channel."""
        return f"{self.record} {self.condition} {self.channel}"

    def overall_levels(self, velocity_band_hz: tuple[float, float] = ISO_2954_BAND_HZ) -> OverallLevels:
        """RMS, peak, crest factor, kurtosis and RMS velocity (default 10-1000 Hz, ISO 2954) of
        the record, in SI units (:func:`rotorkit.signals.levels.overall_levels`).

        Raises
        ------
        ValueError
            When the record's unit is not an acceleration unit (a text or WAV file read without
            ``unit``): its levels would have no unit.

        Examples
        --------
        >>> lv = load_cwru("outer").overall_levels()
        >>> round(lv.kurtosis, 1), round(lv.velocity_rms * 1e3, 2)   # -, mm/s
        (7.7, 0.18)
        """
        if self.unit not in ACCELERATION_UNITS:
            raise ValueError(
                f"the record's unit is {self.unit!r}, not an acceleration unit; read it with unit = "
                f"{' or '.join(repr(u) for u in ACCELERATION_UNITS)} to have its levels in SI units")
        return overall_levels(acceleration_in_si(self.signal, self.unit), self.fs,
                              velocity_band_hz=velocity_band_hz)


def load_cwru(record: int | str) -> MeasuredRecord:
    """One of the shipped CWRU drive-end excerpts (data/README.md), signal in g.

    Parameters
    ----------
    record : int or str
        A record number (97, 105, 118, 130, 222) or a condition (``"normal"``, ``"inner"``,
        ``"ball"`` (record 118), ``"outer"``).

    Examples
    --------
    >>> r = load_cwru("outer")
    >>> r.record, r.fs, r.speed_rpm, r.bearing.name, r.duration
    (130, 12000.0, 1796.0, '6205-2RS JEM', 10.0)
    """
    by_condition = {"normal": 97, "inner": 105, "ball": 118, "outer": 130}
    key: int | None
    if isinstance(record, str) and record.strip().lower() in by_condition:
        key = by_condition[record.strip().lower()]
    else:
        try:
            key = int(record)
        except (TypeError, ValueError):
            key = None
    if key not in CWRU_RECORDS:
        raise ValueError(
            f"record = {record!r} is not a shipped CWRU record; valid values: "
            f"{sorted(CWRU_RECORDS)} or {sorted(by_condition)}"
        )
    rec = read_cwru(data_dir() / CWRU_RECORDS[key][1])
    return MeasuredRecord(**{**rec.__dict__, "path": ""})


def _bearing(channel: str, label: CWRULabel) -> Any:
    from ..bearings.geometry import BallBearing

    end = channel if channel in CHANNEL_BEARINGS else (label.fault_end or "DE")
    return BallBearing.from_catalog(CHANNEL_BEARINGS[end])


def read_cwru(path: str | Path, channel: str | None = None, *, fs: float | None = None,
              speed_rpm: float | None = None) -> MeasuredRecord:
    """Read one CWRU record: an official MATLAB file or a NumPy archive of the same content.

    Parameters
    ----------
    path : str or Path
        The file (``.mat`` or ``.npz``).
    channel : {"DE", "FE", "BA"}, optional
        Accelerometer. Default: the end of the seeded fault when the name tells it, else ``"DE"``.
    fs : float, optional
        Sampling rate, Hz (> 0), for a file whose contents, name and number do not tell it.
    speed_rpm : float, optional
        Shaft speed, rpm (> 0), for a file without a stored speed whose load is unknown
        (otherwise CWRU's nominal speed for the load is used).

    Returns
    -------
    MeasuredRecord
        Signal (g), fs, speed, channel, the channel's bearing (drive end 6205-2RS JEM, fan end
        6203-2RS JEM) and the label parsed from CWRU's naming.

    Raises
    ------
    ValueError
        For a missing or unreadable file, a missing, empty or non-numeric channel (the message
        lists the variables the file holds), a stored sampling rate that is not positive, or an
        unknown sampling rate or speed.
    """
    if not isinstance(path, (str, Path)):
        raise ValueError(f"path must be a file path (str or Path); got {describe(path)}")
    fs = None if fs is None else check_positive("fs", fs, "Hz")
    speed_rpm = None if speed_rpm is None else check_positive("speed_rpm", speed_rpm, "rpm")
    p = Path(path).expanduser()
    if not p.is_file():
        raise ValueError(f"path = {str(path)!r} is not a file")
    label = parse_cwru_name(p)
    ch = (channel or label.fault_end or "DE").upper()
    if ch not in ("DE", "FE", "BA"):
        raise ValueError(f"channel = {channel!r} is not a CWRU channel; valid values: 'DE', 'FE', 'BA'")
    x, rpm, rec, fs_stored = read_cwru_arrays(p, ch)
    if rec is not None and label.record is None:
        label = parse_cwru_name(str(rec))
    if x.size == 0:
        raise ValueError(f"{p.name}: the {ch} signal holds 0 samples; valid input: a record of "
                         "samples in g")
    rate = fs_stored if fs_stored is not None else (label.fs_hz or fs)
    if rate is None:
        raise ValueError(f"{p.name}: the sampling rate is not stored and not in the name or CWRU's table "
                         "of records; pass fs= (12000 or 48000 Hz for CWRU)")
    rate = check_positive(f"{p.name}: stored fs" if fs_stored is not None else "fs", rate, "Hz")
    stored = rpm is not None and rpm > 0
    if not stored:
        rpm = speed_rpm if speed_rpm is not None else CWRU_NOMINAL_RPM.get(label.load_hp)
        if rpm is None:
            raise ValueError(f"{p.name}: no stored speed (X<record>RPM) and the motor load is unknown; "
                             "pass speed_rpm=")
    return MeasuredRecord(
        signal=x, fs=float(rate), speed_rpm=float(rpm), bearing=_bearing(ch, label),
        condition=label.condition, record=rec if rec is not None else label.record, channel=ch,
        fault_end=label.fault_end, load_hp=label.load_hp, size_in=label.size_in,
        position_oclock=label.position_oclock, grade=label.grade, speed_stored=stored, path=str(p),
    )


def read_cwru_folder(folder: str | Path, channel: str | None = None) -> list[MeasuredRecord]:
    """Every record of a folder (:func:`cwru_files`), each read with :func:`read_cwru`."""
    return [read_cwru(p, channel) for p in cwru_files(folder)]
