"""Vibration signal analysis: scaled spectra, STFT and run-up waterfalls (measured Campbell
diagrams), order tracking (computed order tracking and the Vold-Kalman filter), envelope
analysis with the kurtogram, and FRF-based modal identification from an impact test.

Everything is SI (s, Hz, N, m); speed appears in rpm only in names that say so (``speed_rpm``).
Modules: ``spectra`` (amplitude spectrum, PSD, STFT, run-up waterfall), ``tacho`` (speed from
tacho pulses), ``order`` (computed order tracking, order spectra and cuts), ``vold_kalman``
(Vold-Kalman order filter), ``envelope`` (envelope spectra, squared envelope spectrum, kurtogram),
``cepstrum`` (real cepstrum, cepstrum pre-whitening), ``separation`` (discrete/random separation),
``frf`` (FRF estimation, modal identification from an impact test), ``levels`` (overall
levels: RMS, peak, crest factor, kurtosis, RMS velocity in the ISO 2954 band), ``balancing``
(1x phasors, influence-coefficient balancing), ``checks`` (input validation
of records). The package knows no model: it imports no bearing, rotor or dynamics module.

References: Randall, *Vibration-based Condition Monitoring*, Wiley, 2011; Brandt, *Noise and
Vibration Analysis*, Wiley, 2011; Antoni, MSSP 21 (2007) 108-124; Ewins, *Modal Testing*, 2000.

>>> import numpy as np
>>> t = np.arange(2000) / 1000.0
>>> s = amplitude_spectrum(3.0 * np.sin(2 * np.pi * 125.0 * t), 1000.0, scaling="rms")
>>> round(float(s.amplitude[250]), 4)  # 3 / sqrt(2)
2.1213
"""

from __future__ import annotations

from .balancing import BalanceCorrection, balance_correction, influence_coefficients, synchronous_phasor
from .cepstrum import cepstrum_prewhiten, real_cepstrum
from .envelope import (
    EnvelopeSpectrum,
    Kurtogram,
    SquaredEnvelopeSpectrum,
    envelope,
    envelope_spectrum,
    kurtogram,
    kurtosis,
    squared_envelope_spectrum,
)
from .frf import FRF, frf, identify_modes, pick_peaks
from .levels import OverallLevels, acceleration_in_si, band_velocity_rms, overall_levels
from .order import (
    OrderCut,
    OrderMap,
    OrderSpectrum,
    OrderTrack,
    order_cut,
    order_spectrum,
    order_track,
    order_waterfall,
)
from .separation import DiscreteRandomSeparation, discrete_random_separation
from .spectra import (
    PSD,
    Spectrogram,
    Spectrum,
    amplitude_spectrum,
    integrate_spectrum,
    psd,
    runup_waterfall,
    spectrogram,
)
from .tacho import TachoSpeed, speed_from_tacho
from .vold_kalman import VoldKalmanOrder, vold_kalman_order

__all__ = [
    "FRF",
    "PSD",
    "BalanceCorrection",
    "DiscreteRandomSeparation",
    "EnvelopeSpectrum",
    "Kurtogram",
    "OrderCut",
    "OrderMap",
    "OrderSpectrum",
    "OrderTrack",
    "OverallLevels",
    "Spectrogram",
    "Spectrum",
    "SquaredEnvelopeSpectrum",
    "TachoSpeed",
    "VoldKalmanOrder",
    "acceleration_in_si",
    "amplitude_spectrum",
    "balance_correction",
    "band_velocity_rms",
    "cepstrum_prewhiten",
    "discrete_random_separation",
    "envelope",
    "envelope_spectrum",
    "frf",
    "identify_modes",
    "influence_coefficients",
    "integrate_spectrum",
    "kurtogram",
    "kurtosis",
    "order_cut",
    "order_spectrum",
    "order_track",
    "order_waterfall",
    "overall_levels",
    "pick_peaks",
    "psd",
    "real_cepstrum",
    "runup_waterfall",
    "spectrogram",
    "speed_from_tacho",
    "squared_envelope_spectrum",
    "synchronous_phasor",
    "vold_kalman_order",
]
