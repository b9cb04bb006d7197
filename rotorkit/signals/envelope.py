"""Envelope analysis and the kurtogram, for bearing-defect diagnosis.

Envelope analysis (Randall, *Vibration-based Condition Monitoring*, 2011, Sec. 5.5; Randall &
Antoni, MSSP 25, 2011, 485-520): band-pass the signal around a structural resonance excited by
the defect impacts, take the modulus of its analytic signal (Hilbert transform), and read the
impact rate (BPFO, BPFI, ...) and its harmonics in the spectrum of that envelope.

The kurtogram chooses the band (Antoni, "Fast computation of the kurtogram for the detection of
transient faults", MSSP 21, 2007, 108-124). The frequency axis [0, fs/2] is split on the paper's
1/3-binary tree: level ``k`` has ``2**k`` bands of width ``fs / 2**(k+1)`` and the intermediate
level ``k + log2(3) - 1`` (printed as k + 0.6) has ``3 * 2**(k-1)`` bands. For each band the
spectral kurtosis is the kurtosis of the complex envelope ``c`` of the band,
``K = <|c|^4> / <|c|^2>^2 - 2`` (zero for stationary Gaussian noise), and the band with the largest
K is chosen. Difference from the paper, stated plainly: the paper obtains the complex envelopes by
a tree of quasi-analytic FIR filters and decimation; here each band is cut directly from the FFT
of the whole record with raised-cosine edges (width a quarter of the band) and brought to base
band by an inverse FFT of its bins. The record is mirror-extended before the FFT (no step at the
wrap-around, which would ring like an impulse in every band holding a strong tone) and the band
filter's transient (about 4 / bandwidth seconds) is left out at both ends of each envelope. The
partition and the kurtosis estimator are the paper's; the filter shapes differ, so values are
close to but not identical with Antoni's MATLAB code.

Everything is SI (s, Hz).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.fft
import scipy.signal

from .._validation import check_bool, check_positive_int
from .checks import check_band, check_fs, check_not_flat, check_record
from .spectra import amplitude_spectrum

__all__ = [
    "EnvelopeSpectrum",
    "Kurtogram",
    "SquaredEnvelopeSpectrum",
    "envelope",
    "envelope_spectrum",
    "kurtogram",
    "kurtosis",
    "squared_envelope_spectrum",
]


@dataclass(frozen=True)
class EnvelopeSpectrum:
    """Amplitude spectrum of the envelope of a band-passed signal.

    Attributes
    ----------
    frequency_hz : ndarray
        Bin frequencies (Hz).
    amplitude : ndarray
        Peak amplitude of the envelope's components (signal unit).
    band_hz : tuple of float
        Demodulation band (f_low, f_high) in Hz.
    kurtogram : Kurtogram or None
        The kurtogram that chose the band, when the band was chosen automatically.
    """

    frequency_hz: np.ndarray
    amplitude: np.ndarray
    band_hz: tuple[float, float]
    kurtogram: Kurtogram | None = None

    def to_dataframe(self) -> pd.DataFrame:
        """Columns ``frequency_hz`` and ``amplitude``."""
        return pd.DataFrame({"frequency_hz": self.frequency_hz, "amplitude": self.amplitude})


@dataclass(frozen=True)
class Kurtogram:
    """Spectral kurtosis on Antoni's 1/3-binary tree of bands.

    Attributes
    ----------
    levels : ndarray, shape (n_levels,)
        Level of each row (0, 1, 1.585, 2, 2.585, ...); bandwidth ``fs / 2**(level + 1)`` Hz.
    bands : list of ndarray
        For each level, the band edges (n_bands_at_level + 1 values, Hz).
    kurtosis : list of ndarray
        For each level, the spectral kurtosis of each band (dimensionless).
    best_band_hz : tuple of float
        (f_low, f_high) of the band with the largest kurtosis (Hz).
    best_level : float
        Its level.
    best_kurtosis : float
        Its kurtosis.
    fs : float
        Sampling frequency (Hz).
    """

    levels: np.ndarray
    bands: list
    kurtosis: list
    best_band_hz: tuple[float, float]
    best_level: float
    best_kurtosis: float
    fs: float

    def to_dataframe(self) -> pd.DataFrame:
        """One row per band: ``level``, ``f_low_hz``, ``f_high_hz``, ``center_hz``, ``kurtosis``."""
        rows = []
        for lev, edges, kur in zip(self.levels, self.bands, self.kurtosis, strict=True):
            for i in range(kur.size):
                rows.append((lev, edges[i], edges[i + 1], 0.5 * (edges[i] + edges[i + 1]), kur[i]))
        return pd.DataFrame(rows, columns=["level", "f_low_hz", "f_high_hz", "center_hz",
                                           "kurtosis"])


def envelope(
    x: np.ndarray, fs: float, band_hz: tuple[float, float], *, order: int = 4
) -> np.ndarray:
    """Envelope of ``x`` in a frequency band: modulus of the analytic signal of the band-passed
    record (zero-phase Butterworth band-pass, :func:`scipy.signal.sosfiltfilt`).

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    band_hz : (float, float)
        Band (f_low, f_high), 0 < f_low < f_high < fs/2 (Hz).
    order : int
        Butterworth order (per pass; the forward-backward filter doubles it), >= 1.

    Returns
    -------
    ndarray, shape (n,)
        Envelope (signal unit).

    Notes
    -----
    Randall (2011), Sec. 5.5.2; Brandt (2011), Sec. 12.6.
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit", min_len=64)
    lo, hi = check_band(band_hz, fs)
    order = check_positive_int("order", order)
    sos = scipy.signal.butter(order, [lo, hi], btype="bandpass", fs=fs, output="sos")
    return np.abs(scipy.signal.hilbert(scipy.signal.sosfiltfilt(sos, x - x.mean())))


def envelope_spectrum(
    x: np.ndarray,
    fs: float,
    band_hz: tuple[float, float] | None = None,
    *,
    max_level: int = 6,
    window: Any = "hann",
    squared: bool = False,
) -> EnvelopeSpectrum:
    """Peak-scaled amplitude spectrum of the (optionally squared) envelope, mean removed.

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    band_hz : (float, float), optional
        Demodulation band (Hz), inside (0, fs/2). None: the band of the kurtogram's maximum
        (:func:`kurtogram` with ``max_level``).
    max_level : int
        Deepest kurtogram level when ``band_hz`` is None.
    window : str or tuple
        Window of the envelope spectrum.
    squared : bool
        Use the squared envelope (Randall & Antoni 2011 recommend it: no extra harmonics from
        the modulus), in (signal unit)^2.

    Returns
    -------
    EnvelopeSpectrum
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit", min_len=64)
    squared = check_bool("squared", squared)
    kg = None
    if band_hz is None:
        kg = kurtogram(x, fs, max_level=max_level)
        lo, hi = kg.best_band_hz
        # keep the band strictly inside (0, fs/2) for the Butterworth design
        band_hz = (max(lo, 1e-3 * fs), min(hi, 0.499 * fs))
    band = check_band(band_hz, fs)
    env = envelope(x, fs, band)
    if squared:
        env = env**2
    spec = amplitude_spectrum(env, fs, window=window, scaling="peak", detrend="constant")
    return EnvelopeSpectrum(spec.frequency_hz, spec.amplitude, band, kg)


@dataclass(frozen=True)
class SquaredEnvelopeSpectrum:
    """Welch-averaged power spectrum of the squared envelope of a band.

    Attributes
    ----------
    frequency_hz : ndarray
        Bin frequencies, Hz (resolution ``fs / nperseg``).
    power : ndarray
        Power spectral density of the squared envelope, (signal unit)^4 / Hz.
    band_hz : tuple of float
        Demodulation band (f_low, f_high), Hz.
    dof : float
        Equivalent degrees of freedom of each bin (chi-square), Welch averaging with a Hann window
        and 50 % overlap: ``2 K / (1 + 2 c^2)``, K segments, c = 0.167 the overlap correlation
        (Welch, IEEE Trans. Audio Electroacoust. 15 (1967) 70-73; Percival & Walden, *Spectral
        Analysis for Physical Applications*, 1993, sec. 6.17).
    nperseg : int
        Segment length, samples.
    """

    frequency_hz: np.ndarray
    power: np.ndarray
    band_hz: tuple[float, float]
    dof: float
    nperseg: int


def squared_envelope_spectrum(
    x: np.ndarray, fs: float, band_hz: tuple[float, float] | None = None, *, nperseg: int
) -> SquaredEnvelopeSpectrum:
    """Squared envelope spectrum (SES) of a band, averaged over segments (Randall & Antoni,
    MSSP 25 (2011) 485-520, sec. 3.2: the squared envelope, not its modulus, gives no spurious
    harmonics; Welch averaging fixes the resolution at ``fs / nperseg`` whatever the length).

    The analytic signal of the band is cut from the FFT of the whole record (one-sided bins in the
    band, doubled), so the band edges are exact; its squared modulus, mean removed, is averaged
    with Hann windows of ``nperseg`` samples and 50 % overlap.

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit), at least ``nperseg`` samples.
    fs : float
        Sampling frequency, Hz (> 0).
    band_hz : (float, float), optional
        Demodulation band, Hz, inside [0, fs/2]; None: the whole band (0, fs/2).
    nperseg : int
        Segment length, samples (>= 16).

    Returns
    -------
    SquaredEnvelopeSpectrum
    """
    fs = check_fs(fs)
    seg = check_positive_int("nperseg", nperseg, minimum=16)
    x = check_record("x", x, "signal unit", min_len=seg)
    lo, hi = (0.0, 0.5 * fs) if band_hz is None else _closed_band(band_hz, fs)
    n = x.size
    spec = scipy.fft.fft(x - x.mean())
    f = scipy.fft.fftfreq(n, 1.0 / fs)
    keep = (f >= lo) & (f <= hi) & (f >= 0.0)
    analytic = scipy.fft.ifft(np.where(keep, 2.0 * spec, 0.0))
    sq = np.abs(analytic) ** 2
    freq, power = scipy.signal.welch(sq - sq.mean(), fs, window="hann", nperseg=seg,
                                     noverlap=seg // 2, detrend="constant")
    n_avg = 1 + (n - seg) // (seg - seg // 2)
    dof = 2.0 * n_avg / (1.0 + 2.0 * 0.167**2)
    return SquaredEnvelopeSpectrum(freq, power, (float(lo), float(hi)), float(dof), seg)


def _closed_band(band_hz: Any, fs: float) -> tuple[float, float]:
    """A band (f_low, f_high) with 0 <= f_low < f_high <= fs/2 (Hz): the kurtogram's bands touch
    0 and fs/2, and the FFT-cut analytic signal takes them as they are."""
    try:
        lo, hi = (float(v) for v in band_hz)
    except (TypeError, ValueError):
        raise ValueError(f"band_hz must be a pair (f_low, f_high) in Hz; got {band_hz!r}") from None
    if not (0.0 <= lo < hi <= 0.5 * fs):
        raise ValueError(
            f"band_hz = ({lo:g}, {hi:g}) Hz is out of range; valid range: 0 <= f_low < f_high <= "
            f"fs/2 = {0.5 * fs:g} Hz"
        )
    return lo, hi


def _raised_cosine_band(f: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Band gain: 1 inside [lo, hi], raised-cosine edges of width (hi - lo) / 4 centred on them."""
    edge = 0.25 * (hi - lo)
    g = np.zeros_like(f)
    g[(f >= lo + 0.5 * edge) & (f <= hi - 0.5 * edge)] = 1.0
    for a in (lo, hi):
        m = np.abs(f - a) < 0.5 * edge
        u = (f[m] - a) / edge  # in (-1/2, 1/2)
        g[m] = 0.5 * (1.0 + np.sin(np.pi * u)) if a == lo else 0.5 * (1.0 - np.sin(np.pi * u))
    return g


def kurtogram(x: np.ndarray, fs: float, *, max_level: int = 6) -> Kurtogram:
    """Spectral kurtosis on the 1/3-binary band tree of Antoni (2007) (see module notes).

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal (any unit), sampled at ``fs``.
    fs : float
        Sampling frequency (Hz), > 0.
    max_level : int
        Deepest level (the narrowest bands are ``fs / 2**(max_level + 1)`` Hz wide), >= 1, and
        each band must hold at least 16 FFT bins.

    Raises
    ------
    ValueError
        For a flat record (zero variance): it has no spectral kurtosis, and no band to choose.

    Returns
    -------
    Kurtogram

    Notes
    -----
    Antoni (2007), MSSP 21, 108-124, Sec. 3-4 and Fig. 3 (the tree); Antoni & Randall, MSSP 20,
    2006, 308-331 (spectral kurtosis of the complex envelope, zero for Gaussian noise).
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit", min_len=64)
    max_level = check_positive_int("max_level", max_level, minimum=1)
    check_not_flat("x", x, "it has no spectral kurtosis, and no band could be chosen (a dead "
                   "or disconnected sensor?)")
    n = x.size
    if n / 2 ** (max_level + 1) < 16:
        raise ValueError(
            f"max_level = {max_level} is out of range for {n} samples; valid range: "
            f"1 <= max_level <= {int(math.log2(n / 16)) - 1} (>= 16 bins per band)"
        )
    # Even (mirror) extension: no step at the wrap-around of the FFT, whose ringing would
    # otherwise look like an impulse in every band holding a strong tone.
    xe = x - x.mean()
    spec = scipy.fft.fft(np.concatenate((xe, xe[::-1])))
    f = scipy.fft.fftfreq(2 * n, 1.0 / fs)
    pos = f >= 0.0
    duration = n / fs
    levels, bands, kurts = [], [], []
    for k in range(max_level + 1):
        plan = [(float(k), 2**k)]
        if 1 <= k < max_level:
            plan.append((k + math.log2(3.0) - 1.0, 3 * 2 ** (k - 1)))
        for lev, nb in plan:
            edges = np.linspace(0.0, 0.5 * fs, nb + 1)
            kur = np.empty(nb)
            bw = edges[1] - edges[0]
            for i in range(nb):
                lo, hi = edges[i], edges[i + 1]
                g = _raised_cosine_band(f, lo, hi) * pos
                sel = np.flatnonzero(g > 0.0)
                c = scipy.fft.ifft(spec[sel] * g[sel])  # complex envelope, decimated, 2 records
                half = c.size // 2
                # keep the original record, less the band filter's transient at its ends
                # (about 4 / bandwidth seconds, the edge-taper response)
                margin = min(half // 4, math.ceil(half * (4.0 / bw) / duration))
                p = np.abs(c[margin : half - margin]) ** 2
                m2 = p.mean()
                kur[i] = (np.mean(p * p) / m2**2 - 2.0) if m2 > 0.0 else 0.0
            levels.append(lev)
            bands.append(edges)
            kurts.append(kur)
    best = max(range(len(levels)), key=lambda j: float(np.max(kurts[j])))
    i = int(np.argmax(kurts[best]))
    band = (float(bands[best][i]), float(bands[best][i + 1]))
    return Kurtogram(np.asarray(levels), bands, kurts, band, float(levels[best]),
                     float(kurts[best][i]), fs)


def kurtosis(x: np.ndarray) -> float:
    """Kurtosis ``E[(x - mean)^4] / var^2`` of a record (Pearson's: 3 for Gaussian noise, 1.5 for
    a sinusoid; impacts raise it), NaN for a constant record."""
    d = np.asarray(x, dtype=float) - np.mean(x)
    var = float(np.mean(d * d))
    return float(np.mean(d**4) / var**2) if var > 0 else float("nan")
