"""Scaled amplitude spectra, Welch PSD, STFT spectrograms and run-up waterfalls.

Scaling follows Brandt, *Noise and Vibration Analysis*, 2011, Sec. 9.3 and 10.3: for a record
``x`` of ``n`` samples and window ``w``, the one-sided peak spectrum is ``2 |X_k| / sum(w)`` (the DC
and Nyquist bins are not doubled); the RMS spectrum is the peak spectrum divided by sqrt(2) (DC and
Nyquist bins excepted); the power spectral density is ``2 |X_k|^2 / (fs sum(w^2))``. With
``sum(w)`` in the denominator a sine centred on a bin reads its true amplitude for every window;
off-bin, the hann window under-reads by up to 15 % (scalloping, 1.42 dB), scipy's flat-top window
by up to 0.12 % (0.01 dB) and the HFT95 flat-top (``window="hft95"``) by at most 0.05 % (0.0044 dB)
(Brandt 2011, Table 9.1; Heinzel et al. 2002; Randall, *Vibration-based Condition Monitoring*,
2011, Sec. 3.3).

Everything is SI (s, Hz); speed is in rpm only in fields named ``..._rpm``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.fft
import scipy.signal

from .._validation import check_finite_array, describe
from .checks import check_fs, check_nperseg, check_overlap, check_record, check_same_length
from .tacho import speed_at_samples, speed_from_tacho

__all__ = [
    "PSD",
    "Spectrogram",
    "Spectrum",
    "amplitude_spectrum",
    "integrate_spectrum",
    "psd",
    "runup_waterfall",
    "spectrogram",
]

_SCALINGS = ("peak", "rms")
_SPECTROGRAM_SCALINGS = ("peak", "rms", "psd")


@dataclass(frozen=True)
class Spectrum:
    """One-sided amplitude spectrum.

    Attributes
    ----------
    frequency_hz : ndarray
        Bin frequencies (Hz).
    amplitude : ndarray
        Amplitude per bin, in the signal's unit (peak or RMS as ``scaling`` says).
    scaling : str
        ``"peak"`` or ``"rms"``.
    window : str
        Window used.
    """

    frequency_hz: np.ndarray
    amplitude: np.ndarray
    scaling: str
    window: Any

    def to_dataframe(self) -> pd.DataFrame:
        """Columns ``frequency_hz`` and ``amplitude``."""
        return pd.DataFrame({"frequency_hz": self.frequency_hz, "amplitude": self.amplitude})


@dataclass(frozen=True)
class PSD:
    """One-sided power spectral density (Welch).

    Attributes
    ----------
    frequency_hz : ndarray
        Bin frequencies (Hz).
    density : ndarray
        PSD in (signal unit)^2 / Hz; its integral over frequency is the variance.
    nperseg : int
        Segment length (samples).
    window : str
        Window used.
    """

    frequency_hz: np.ndarray
    density: np.ndarray
    nperseg: int
    window: Any

    def to_dataframe(self) -> pd.DataFrame:
        """Columns ``frequency_hz`` and ``density``."""
        return pd.DataFrame({"frequency_hz": self.frequency_hz, "density": self.density})


@dataclass(frozen=True)
class Spectrogram:
    """Short-time spectra of a record, one row per frame.

    Attributes
    ----------
    time_s : ndarray, shape (n_frames,)
        Frame centre times (s): the mean time of the frame's samples.
    frequency_hz : ndarray, shape (n_freq,)
        Bin frequencies (Hz).
    amplitude : ndarray, shape (n_frames, n_freq)
        Peak or RMS amplitude (signal unit) or PSD ((signal unit)^2/Hz), as ``scaling`` says.
    scaling : str
        ``"peak"``, ``"rms"`` or ``"psd"``.
    window : str
        Window used.
    nperseg : int
        Frame length (samples).
    speed_rpm : ndarray or None, shape (n_frames,)
        Mean shaft speed over each frame (rpm), for a run-up waterfall.
    """

    time_s: np.ndarray
    frequency_hz: np.ndarray
    amplitude: np.ndarray
    scaling: str
    window: Any
    nperseg: int
    speed_rpm: np.ndarray | None = None

    def to_dataframe(self) -> pd.DataFrame:
        """Long format: ``time_s``, (``speed_rpm``), ``frequency_hz``, ``amplitude``."""
        nt, nf = self.amplitude.shape
        data = {"time_s": np.repeat(self.time_s, nf)}
        if self.speed_rpm is not None:
            data["speed_rpm"] = np.repeat(self.speed_rpm, nf)
        data["frequency_hz"] = np.tile(self.frequency_hz, nt)
        data["amplitude"] = self.amplitude.ravel()
        return pd.DataFrame(data)


#: Heinzel, Rudiger & Schilling (2002), "Spectrum and spectral density estimation by the DFT",
#: Max-Planck-Institut Garching, Sec. D.3.3: flat-top HFT95, amplitude flatness 0.0044 dB (0.051 %).
_HFT95 = (1.0, 1.9383379, 1.3045202, 0.4028270, 0.0350665)


def get_window(window: Any, n: int) -> np.ndarray:
    """Periodic (DFT-even) window of ``n`` samples, with a ValueError naming a bad ``window``.

    Any name :func:`scipy.signal.get_window` accepts, plus ``"hft95"`` (Heinzel et al. 2002
    flat-top, scalloping error at most 0.051 %; scipy's ``"flattop"`` stays below 0.12 %, 0.01 dB).
    """
    if isinstance(window, str) and window.lower() == "hft95":
        return scipy.signal.windows.general_cosine(n, _HFT95, sym=False)
    try:
        return scipy.signal.get_window(window, n, fftbins=True)
    except (ValueError, TypeError) as exc:
        raise ValueError(
            f"window = {window!r} is not a window scipy.signal.get_window accepts "
            f"(e.g. 'hann', 'flattop', 'boxcar', ('tukey', 0.25)): {exc}"
        ) from None


def _check_choice(name: str, value: Any, choices: tuple[str, ...]) -> str:
    if value not in choices:
        raise ValueError(f"{name} = {value!r} is not valid; valid values: {', '.join(choices)}")
    return value


def scale_rfft(spec: np.ndarray, w: np.ndarray, n: int, scaling: str, fs: float) -> np.ndarray:
    """Turn rfft values (last axis) of windowed frames of length ``n`` into a one-sided spectrum."""
    if scaling == "psd":
        out = np.abs(spec) ** 2
        out *= 2.0 / (fs * np.sum(w * w))
        out[..., 0] *= 0.5
        if n % 2 == 0:
            out[..., -1] *= 0.5
        return out
    out = np.abs(spec)
    out *= 2.0 / np.sum(w)
    out[..., 0] *= 0.5
    if n % 2 == 0:
        out[..., -1] *= 0.5
    if scaling == "rms":
        out[..., 1 : (n - 1) // 2 + 1] *= 1.0 / np.sqrt(2.0)
    return out


def _detrend(x: np.ndarray, detrend: Any) -> np.ndarray:
    if detrend in (None, False):
        return x
    _check_choice("detrend", detrend, ("constant", "linear"))
    return scipy.signal.detrend(x, type=detrend, axis=-1)


def amplitude_spectrum(
    x: np.ndarray,
    fs: float,
    *,
    window: Any = "hann",
    scaling: str = "peak",
    detrend: str | None = "constant",
) -> Spectrum:
    """One-sided amplitude spectrum of a whole record, window-corrected.

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit, e.g. m/s^2), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    window : str or tuple
        Window name for :func:`scipy.signal.get_window` ("hann"; "flattop" or "hft95" for
        accurate amplitudes off-bin; "boxcar" for transients).
    scaling : {"peak", "rms"}
        Peak amplitude or RMS value of each sinusoidal component.
    detrend : {"constant", "linear", None}
        Removal applied before windowing.

    Returns
    -------
    Spectrum
        ``frequency_hz`` has ``n // 2 + 1`` bins spaced ``fs / n`` Hz.

    Notes
    -----
    Brandt (2011), Sec. 9.3 (window amplitude correction ``sum(w)``); with ``window="boxcar"``
    and ``scaling="rms"`` the squared spectrum sums exactly to the mean square (Parseval).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(1000) / 1000.0
    >>> s = amplitude_spectrum(2.0 * np.sin(2 * np.pi * 50.0 * t), 1000.0)
    >>> round(float(s.amplitude[50]), 6)
    2.0
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit")
    _check_choice("scaling", scaling, _SCALINGS)
    n = x.size
    w = get_window(window, n)
    spec = scipy.fft.rfft(_detrend(x, detrend) * w)
    return Spectrum(scipy.fft.rfftfreq(n, 1.0 / fs), scale_rfft(spec, w, n, scaling, fs), scaling,
                    window)


def integrate_spectrum(spectrum: Spectrum, times: int = 1) -> Spectrum:
    """An acceleration spectrum as a velocity (``times=1``) or displacement (``times=2``) one.

    Each line of amplitude A at f > 0 becomes A / (2 pi f)^times: a sinusoid's velocity and
    displacement amplitudes (Brandt 2011, sec. 2.2; ISO 10816-1:1995, annex A). The mean (f = 0)
    has no velocity and is set to zero; lines below about 2 Hz grow without bound, which is why a
    broadband velocity is band-limited (:func:`rotorkit.signals.levels.band_velocity_rms`).

    Parameters
    ----------
    spectrum : Spectrum
        From :func:`amplitude_spectrum`, in m/s^2.
    times : {1, 2}
        1: velocity (m/s); 2: displacement (m).

    Returns
    -------
    Spectrum
        Same bins, scaling and window.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(1000) / 1000.0
    >>> v = integrate_spectrum(amplitude_spectrum(2.0 * np.sin(2 * np.pi * 50.0 * t), 1000.0))
    >>> round(float(v.amplitude[50] * 2 * np.pi * 50.0), 6)
    2.0
    """
    if not isinstance(spectrum, Spectrum):
        raise ValueError(f"spectrum must be a Spectrum from amplitude_spectrum(); got {describe(spectrum)}")
    if isinstance(times, bool) or times not in (1, 2):
        raise ValueError(f"times = {times!r} is not valid; valid values: 1 (velocity), 2 (displacement)")
    f = spectrum.frequency_hz
    gain = np.zeros_like(f)
    gain[f > 0] = (2.0 * np.pi * f[f > 0]) ** -float(times)
    return Spectrum(f, spectrum.amplitude * gain, spectrum.scaling, spectrum.window)


def psd(
    x: np.ndarray,
    fs: float,
    *,
    nperseg: int | None = None,
    overlap: float = 0.5,
    window: Any = "hann",
    detrend: str | None = "constant",
) -> PSD:
    """Welch power spectral density (one-sided, averaged over overlapping segments).

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    nperseg : int, optional
        Segment length (samples), 2 <= nperseg <= n; default ``min(n, 1024)``.
    overlap : float
        Segment overlap as a fraction in [0, 1); 0.5 default.
    window : str or tuple
        Window for :func:`scipy.signal.get_window`.
    detrend : {"constant", "linear", None}
        Per-segment detrend.

    Returns
    -------
    PSD
        Density in (unit)^2/Hz; ``trapz(density, frequency_hz)`` approximates the variance.

    Notes
    -----
    Welch (1967); Brandt (2011), Sec. 10.3. Computed with :func:`scipy.signal.welch`.
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit")
    seg = check_nperseg(min(x.size, 1024) if nperseg is None else nperseg, x.size)
    overlap = check_overlap(overlap)
    w = get_window(window, seg)
    f, p = scipy.signal.welch(x, fs, window=w, nperseg=seg, noverlap=round(overlap * seg),
                              detrend=detrend if detrend else False, scaling="density")
    return PSD(f, p, seg, window)


def frames(x: np.ndarray, nperseg: int, step: int) -> np.ndarray:
    """Read-only strided view of the full frames of ``x`` (no padding), (n_frames, nperseg)."""
    return np.lib.stride_tricks.sliding_window_view(x, nperseg)[::step]


def spectrogram(
    x: np.ndarray,
    fs: float,
    *,
    nperseg: int = 1024,
    overlap: float = 0.5,
    window: Any = "hann",
    scaling: str = "peak",
    detrend: str | None = None,
) -> Spectrogram:
    """STFT spectrogram with the same amplitude scaling as :func:`amplitude_spectrum` per frame.

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    nperseg : int
        Frame length (samples), 2 <= nperseg <= n; frequency resolution ``fs / nperseg`` Hz.
    overlap : float
        Frame overlap as a fraction in [0, 1).
    window : str or tuple
        Window for :func:`scipy.signal.get_window`.
    scaling : {"peak", "rms", "psd"}
        Amplitude scaling of each frame.
    detrend : {"constant", "linear", None}
        Per-frame detrend.

    Returns
    -------
    Spectrogram
        Only full frames are used (no zero padding at the ends); ``time_s`` is the mean time of
        each frame's samples.

    Notes
    -----
    Allen & Rabiner (1977); Randall (2011), Sec. 3.4; Brandt (2011), Sec. 9.6.
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit")
    _check_choice("scaling", scaling, _SPECTROGRAM_SCALINGS)
    seg = check_nperseg(nperseg, x.size)
    overlap = check_overlap(overlap)
    step = max(1, round(seg * (1.0 - overlap)))
    w = get_window(window, seg)
    fr = frames(x, seg, step)
    if detrend not in (None, False):
        fr = _detrend(fr, detrend)
    spec = scipy.fft.rfft(fr * w, axis=-1)
    amp = scale_rfft(spec, w, seg, scaling, fs)
    t = (np.arange(fr.shape[0]) * step + 0.5 * (seg - 1)) / fs
    return Spectrogram(t, scipy.fft.rfftfreq(seg, 1.0 / fs), amp, scaling, window, seg)


def runup_waterfall(
    x: np.ndarray,
    fs: float,
    *,
    speed_rpm: np.ndarray | None = None,
    tacho: np.ndarray | None = None,
    pulses_per_rev: int = 1,
    nperseg: int = 4096,
    overlap: float = 0.75,
    window: Any = "hann",
    scaling: str = "peak",
) -> Spectrogram:
    """Run-up (or coast-down) waterfall: an STFT spectrogram with the mean shaft speed per frame.

    Plotted as frequency versus speed, it is the measured Campbell diagram: engine orders are
    straight lines ``f = order * speed_rpm / 60`` through the origin, resonances are horizontal
    bands (Randall 2011, Sec. 3.6; Brandt 2011, Sec. 12.5).

    Parameters
    ----------
    x : array_like, shape (n,)
        Vibration signal (any unit), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    speed_rpm : array_like, shape (n,), optional
        Shaft speed at every sample (rpm), >= 0. Give this or ``tacho``.
    tacho : array_like, shape (n,), optional
        Tacho pulse train sampled with ``x`` (see :func:`speed_from_tacho`).
    pulses_per_rev : int
        Tacho pulses per revolution, >= 1.
    nperseg, overlap, window, scaling
        As in :func:`spectrogram`.

    Returns
    -------
    Spectrogram
        With ``speed_rpm`` the mean speed over each frame (rpm).
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit")
    speed = _speed_per_sample(x, fs, speed_rpm, tacho, pulses_per_rev)
    sg = spectrogram(x, fs, nperseg=nperseg, overlap=overlap, window=window, scaling=scaling)
    seg = sg.nperseg
    step = max(1, round(seg * (1.0 - overlap)))
    c = np.concatenate(([0.0], np.cumsum(speed)))
    starts = np.arange(sg.time_s.size) * step
    frame_speed = (c[starts + seg] - c[starts]) / seg
    return Spectrogram(sg.time_s, sg.frequency_hz, sg.amplitude, sg.scaling, sg.window, seg,
                       frame_speed)


def _speed_per_sample(
    x: np.ndarray, fs: float, speed_rpm: Any, tacho: Any, pulses_per_rev: int
) -> np.ndarray:
    """Speed (rpm) at each sample of ``x``, from a speed array or a tacho signal (exactly one)."""
    if (speed_rpm is None) == (tacho is None):
        raise ValueError("give exactly one of speed_rpm (rpm per sample) or tacho (pulse train)")
    if speed_rpm is not None:
        s = check_record("speed_rpm", speed_rpm, "rpm")
        check_same_length("x", x, "speed_rpm", s)
        if np.any(s < 0.0):
            raise ValueError(
                f"speed_rpm contains {float(s.min()):g} rpm; valid range: >= 0 rpm"
            )
        return s
    tk = check_finite_array("tacho", tacho, "V")
    check_same_length("x", x, "tacho", tk)
    return speed_at_samples(speed_from_tacho(tk, fs, pulses_per_rev=pulses_per_rev), x.size, fs)
