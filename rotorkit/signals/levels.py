"""Overall vibration levels of an acceleration record: what a vibration meter shows first.

* acceleration RMS and peak (about the mean), crest factor (peak / RMS) and kurtosis (Pearson's:
  3 for Gaussian noise, 1.5 for a sinusoid; impacts from a bearing defect raise both: Randall,
  *Vibration-based Condition Monitoring*, 2011, ch. 5 on rolling-element bearings);
* RMS vibration velocity in a band, the broadband quantity of machine-vibration evaluation. An
  instrument for it "shall at least measure r.m.s. vibration velocity over the frequency range of
  10 to 1000 Hz", band-limited by a high-pass and a low-pass third-order Butterworth filter (ISO
  2954:2012, sec. 4-5; the ISO 10816 / 20816 parts use the same quantity, some with a lower cut-off
  of 2 Hz). Here the velocity comes from the acceleration in the frequency domain, as ISO 10816-1
  (annex A) allows for broadband signals: the Welch PSD of the acceleration, divided by
  (2 pi f)^2 and weighted by the two Butterworth magnitudes squared,

      v_rms^2 = sum_f  G_a(f) / (2 pi f)^2 * |H_hp(f)|^2 |H_lp(f)|^2 * df,
      |H_hp|^2 = 1 / (1 + (f_1 / f)^6),   |H_lp|^2 = 1 / (1 + (f / f_2)^6)

  (Brandt, *Noise and Vibration Analysis*, 2011, sec. 10.3 for the PSD, whose integral is the
  mean square). A sinusoid of acceleration amplitude A at f well inside the band gives
  A / (2 pi f sqrt 2); at a band edge its velocity is 3 dB down, as the meter's is.

SI inside: acceleration in m/s^2, velocity in m/s. :func:`acceleration_in_si` converts records
stored in g (9.80665 m/s^2, the standard acceleration of gravity of the 3rd CGPM, 1901) or mm/s^2.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
import scipy.signal

from .._validation import check_finite_array, check_positive
from .checks import check_band, check_fs, check_not_flat, check_record
from .envelope import kurtosis

__all__ = [
    "ACCELERATION_UNITS",
    "ISO_2954_BAND_HZ",
    "STANDARD_GRAVITY",
    "LevelsReport",
    "OverallLevels",
    "acceleration_in_si",
    "band_velocity_rms",
    "check_acceleration_unit",
    "levels_report",
    "overall_levels",
]

#: Standard acceleration of gravity, m/s^2 (3rd CGPM, 1901): the "g" of accelerometer records.
STANDARD_GRAVITY = 9.80665

#: Acceleration units a record may be stored in, and their size in m/s^2.
ACCELERATION_UNITS: dict[str, float] = {"m/s^2": 1.0, "mm/s^2": 1e-3, "g": STANDARD_GRAVITY}

#: The broadband velocity range of ISO 2954 vibration meters (and of most ISO 10816 parts), Hz.
ISO_2954_BAND_HZ = (10.0, 1000.0)

#: Default frequency resolution of the velocity PSD, as a fraction of the band's lower edge: fine
#: enough that the 1/f^2 of the integration and the high-pass edge vary little across a line.
_RESOLUTION_OF_LOW_EDGE = 1.0 / 8.0


@dataclass(frozen=True)
class OverallLevels:
    """Overall levels of one acceleration record.

    Attributes
    ----------
    acceleration_rms : float
        RMS about the mean, m/s^2.
    acceleration_peak : float
        Largest absolute deviation from the mean, m/s^2.
    crest_factor : float
        ``acceleration_peak / acceleration_rms`` (sqrt 2 for a sinusoid, about 3-4 for Gaussian
        noise, higher with impacts).
    kurtosis : float
        Pearson's kurtosis of the record (3 for Gaussian noise).
    velocity_rms : float
        RMS vibration velocity in ``velocity_band_hz``, m/s (ISO 2954 band limiting).
    velocity_band_hz : tuple of float
        (f_1, f_2), the -3 dB edges of the velocity band, Hz.
    resolution_hz : float
        Frequency resolution of the PSD the velocity was integrated from, Hz.
    """

    acceleration_rms: float
    acceleration_peak: float
    crest_factor: float
    kurtosis: float
    velocity_rms: float
    velocity_band_hz: tuple[float, float]
    resolution_hz: float

    def to_dict(self) -> dict[str, Any]:
        """The levels as a flat dictionary (the band as two entries, Hz)."""
        d = asdict(self)
        d["velocity_band_low_hz"], d["velocity_band_high_hz"] = d.pop("velocity_band_hz")
        return d


def check_acceleration_unit(unit: Any) -> str:
    """``unit`` if it is one of :data:`ACCELERATION_UNITS`, else a ValueError listing them."""
    if not isinstance(unit, str) or unit not in ACCELERATION_UNITS:
        raise ValueError(f"unit = {unit!r} is not an acceleration unit rotorkit knows; valid: "
                         f"{', '.join(repr(u) for u in ACCELERATION_UNITS)}")
    return unit


def acceleration_in_si(x: Any, unit: str) -> np.ndarray:
    """A record of acceleration in ``unit`` (``"g"``, ``"m/s^2"`` or ``"mm/s^2"``), in m/s^2.

    >>> acceleration_in_si([1.0, -0.5], "g")
    array([ 9.80665 , -4.903325])
    """
    return check_finite_array("x", x, check_acceleration_unit(unit)) * ACCELERATION_UNITS[unit]


def _segment_length(n: int, fs: float, f_low: float, resolution_hz: float | None) -> int:
    """Samples per Welch segment for the requested resolution; an error when the record is
    shorter than one segment."""
    res = f_low * _RESOLUTION_OF_LOW_EDGE if resolution_hz is None else check_positive(
        "resolution_hz", resolution_hz, "Hz")
    nperseg = max(round(fs / res), 2)
    if nperseg > n:
        default = " (f_low / 8)" if resolution_hz is None else ""
        raise ValueError(
            f"the record is {n / fs:.3g} s long, shorter than the {nperseg / fs:.3g} s a frequency "
            f"resolution of {res:g} Hz{default} needs for a velocity band from {f_low:g} Hz; give a "
            f"longer record, a coarser resolution_hz (at least {fs / n:.3g} Hz) or a higher band")
    return nperseg


def band_velocity_rms(acceleration: Any, fs: float, band_hz: tuple[float, float] = ISO_2954_BAND_HZ,
                      *, resolution_hz: float | None = None) -> float:
    """RMS vibration velocity of an acceleration record in a band (module docstring).

    Parameters
    ----------
    acceleration : array_like, shape (n,)
        Acceleration, m/s^2 (:func:`acceleration_in_si` converts g or mm/s^2).
    fs : float
        Sampling rate, Hz (> 0).
    band_hz : (float, float)
        (f_1, f_2), the -3 dB edges of the third-order Butterworth high- and low-pass, Hz, with
        0 < f_1 < f_2 < fs/2. Default (10, 1000) Hz, ISO 2954's range.
    resolution_hz : float, optional
        Resolution of the Welch PSD, Hz (> 0); default f_1 / 8. The record must be at least
        1 / resolution_hz long.

    Returns
    -------
    float
        RMS velocity, m/s.

    Examples
    --------
    A 1 m/s^2 sinusoid at 100 Hz has a velocity amplitude of 1 / (2 pi 100) m/s:

    >>> import numpy as np
    >>> t = np.arange(20000) / 10000.0
    >>> v = band_velocity_rms(np.sin(2 * np.pi * 100.0 * t), 10000.0)
    >>> round(float(v * 2 * np.pi * 100.0 * np.sqrt(2)), 3)
    1.0
    """
    fs = check_fs(fs)
    a = check_record("acceleration", acceleration, "m/s^2")
    f1, f2 = check_band(band_hz, fs, "band_hz")
    return _velocity_rms(a, fs, f1, f2, _segment_length(a.size, fs, f1, resolution_hz))


def _velocity_rms(a: np.ndarray, fs: float, f1: float, f2: float, nperseg: int) -> float:
    """:func:`band_velocity_rms` of a checked record, band and segment length."""
    f, g = scipy.signal.welch(a, fs, window="hann", nperseg=nperseg, noverlap=nperseg // 2,
                              detrend="constant", scaling="density")
    f, g = f[1:], g[1:]                                   # the mean (f = 0) has no velocity
    weight = 1.0 / ((1.0 + (f1 / f) ** 6) * (1.0 + (f / f2) ** 6) * (2.0 * np.pi * f) ** 2)
    return float(np.sqrt(np.sum(g * weight) * fs / nperseg))


def overall_levels(acceleration: Any, fs: float, *,
                   velocity_band_hz: tuple[float, float] = ISO_2954_BAND_HZ,
                   resolution_hz: float | None = None) -> OverallLevels:
    """Overall levels of an acceleration record: RMS, peak, crest factor, kurtosis and the RMS
    velocity in a band (module docstring).

    Parameters
    ----------
    acceleration : array_like, shape (n,)
        Acceleration, m/s^2 (:func:`acceleration_in_si` converts g or mm/s^2); not constant.
    fs : float
        Sampling rate, Hz (> 0).
    velocity_band_hz : (float, float)
        Band of the RMS velocity, Hz (see :func:`band_velocity_rms`); default (10, 1000) Hz.
    resolution_hz : float, optional
        Resolution of the velocity's PSD, Hz; default the band's lower edge / 8.

    Returns
    -------
    OverallLevels

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(20000) / 10000.0
    >>> lv = overall_levels(2.0 * np.sin(2 * np.pi * 100.0 * t), 10000.0)
    >>> round(lv.acceleration_rms, 4), round(lv.crest_factor, 3), round(lv.kurtosis, 3)
    (1.4142, 1.414, 1.5)
    """
    fs = check_fs(fs)
    a = check_record("acceleration", acceleration, "m/s^2")
    check_not_flat("acceleration", a, "a constant record has no vibration level")
    d = a - a.mean()
    rms = float(np.sqrt(np.mean(d * d)))
    peak = float(np.max(np.abs(d)))
    band = check_band(velocity_band_hz, fs, "velocity_band_hz")
    nperseg = _segment_length(a.size, fs, band[0], resolution_hz)
    velocity = _velocity_rms(a, fs, *band, nperseg)
    return OverallLevels(acceleration_rms=rms, acceleration_peak=peak, crest_factor=peak / rms,
                         kurtosis=kurtosis(a), velocity_rms=velocity, velocity_band_hz=band,
                         resolution_hz=fs / nperseg)


@dataclass(frozen=True)
class LevelsReport:
    """The overall levels of a record, in SI where its unit is known, and the line that shows
    them (:func:`levels_report`).

    Attributes
    ----------
    levels : OverallLevels or None
        The levels, None when they cannot be computed (``text`` says why). In SI units when the
        record's unit is one of :data:`ACCELERATION_UNITS`, else in the record's own unit.
    unit : str
        ``"m/s^2"``, or the record's own unit label (then the velocity is not shown).
    text : str
        One line: ``levels: ... RMS, ... peak, crest factor ..., kurtosis ...; velocity ...``.
    """

    levels: OverallLevels | None
    unit: str
    text: str

    @property
    def in_si(self) -> bool:
        """True when the levels are in m/s^2 (and the velocity in m/s)."""
        return self.levels is not None and self.unit == "m/s^2"


def levels_report(x: Any, fs: float, unit: str, *, unit_hint: str) -> LevelsReport:
    """The overall levels of a record whose samples are in ``unit``, with a line to show.

    A record in an acceleration unit (``"g"``, ``"m/s^2"``, ``"mm/s^2"``) gets its levels in SI
    and its velocity in mm/s; one in any other unit (a table's ``"(as recorded)"``) gets RMS,
    peak, crest factor and kurtosis in that unit, and ``unit_hint`` where the velocity would be.
    A record the levels cannot be computed for (constant, too short for the velocity band, a
    rate too low for it) gets a line that says why, not an exception: the levels are shown
    beside a diagnosis that may still be made.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(20000) / 10000.0
    >>> report = levels_report(0.1 * np.sin(2 * np.pi * 100.0 * t), 10000.0, "g", unit_hint="-")
    >>> for part in report.text.split("; "):
    ...     print(part)
    levels: 0.693 m/s^2 RMS, 0.981 m/s^2 peak, crest factor 1.41, kurtosis 1.50
    velocity 1.1 mm/s RMS (10-1000 Hz, ISO 2954)
    """
    si = isinstance(unit, str) and unit in ACCELERATION_UNITS
    try:
        lv = overall_levels(acceleration_in_si(x, unit) if si else x, fs)
    except ValueError as exc:
        return LevelsReport(None, "m/s^2" if si else str(unit), f"levels: not computed ({exc})")
    a_unit = " m/s^2" if si else ""
    text = (f"levels{'' if si else ' ' + str(unit)}: {lv.acceleration_rms:.3g}{a_unit} RMS, "
            f"{lv.acceleration_peak:.3g}{a_unit} peak, crest factor {lv.crest_factor:.2f}, "
            f"kurtosis {lv.kurtosis:.2f}; ")
    lo, hi = lv.velocity_band_hz
    text += (f"velocity {1e3 * lv.velocity_rms:.3g} mm/s RMS ({lo:g}-{hi:g} Hz, ISO 2954)" if si
             else f"velocity: {unit_hint}")
    return LevelsReport(lv, "m/s^2" if si else str(unit), text)
