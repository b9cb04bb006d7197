"""Spall size from the signal: the time between a ball's entry into a race spall and its exit,
turned into a length through the ball's path (SI units).

A ball rolling over a spall produces two events (Sawalhi & Randall, "Vibration response of
spalled rolling element bearings: observations, simulations and signal processing techniques to
track the spall size", MSSP 25 (2011) 846-870): the *entry*, where it loses the contact with the
race, and the *exit*, where it strikes the far edge and is loaded again. Their separation grows
with the spall's length, but it is not the length divided by the ball's speed: a ball loaded
with the contact approach delta_0 keeps rolling on the leading edge until its centre has dropped
by delta_0, and touches the trailing edge again as far before its end (Moazen-Ahmadi & Howard,
"A defect size estimation method based on operational speed and path of rolling elements in
defective bearings", JSV 385 (2016) 138-148: the estimate must follow the ball's path). With the
exact edge geometry of :mod:`rotorkit.bearings.spall`,
``L = R (separation angle + 2 contact_loss_angle(delta_0))``
(:func:`~rotorkit.bearings.spall.spall_length_from_separation`).

:func:`estimate_spall_length` measures the separation:

1. cepstral pre-whitening (the amplitude spectrum set to one, the phase kept; Randall & Sawalhi,
   "A new method for separating discrete components from a signal", Sound and Vibration 45
   (2011) 6-9; Sawalhi & Randall 2011, sec. 4): the periodic and resonant parts are flattened,
   the impulsive events stand out; then the squared envelope;
2. one window per ball pass, centred on the envelope's largest peak within each period of the
   defect frequency (BPFO or BPFI), as wide as the crossing time of a spall of ``max_length``;
   in each, the two largest peaks at least ``min_gap`` samples apart: the earlier is the entry,
   the later the exit (a pass whose weaker peak is below :data:`EVENT_FRACTION` of the stronger
   holds one event only and is left out, as are passes below :data:`PASS_FRACTION` of the 90th
   percentile of all: an inner-race spall outside the load zone);
3. the event rate from the exit times (slip included: the measured rate, not the kinematic one)
   gives the ball's angular speed relative to the race, ``2 pi f / Z``, so the median separation
   becomes an angle, and the ball path turns it into a length.

delta_0 is the contact approach of the ball where the spall sits: give it, or the ball load
there (``(Q / K)^(2/3)``, K the series Hertz constant), or the bearing's radial load (the load of
a ball at the load direction, :func:`rotorkit.bearings.load_distribution.static_load_distribution`).

What the record must allow: the separation has to span several samples (a 0.5 mm outer-race spall
of a 6205 at 1800 rpm under 150 N: 60 us, 12 samples at 200 kHz, under one at 12 kHz), and the
spall has to be long enough for the ball to lose contact (``L > 2 R contact_loss_angle``, 0.4-0.6
mm for a 6205 under 150-500 N); a shorter one gives a single event and no estimate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.signal import find_peaks, hilbert

from .._validation import check_in_range, check_positive, check_positive_int
from ..bearings.geometry import BallBearing, check_bearing
from ..bearings.hertz import contact_stiffness
from ..bearings.kinematics import defect_frequencies
from ..bearings.load_distribution import static_load_distribution
from ..bearings.spall import spall_length_from_separation
from ..signals.checks import check_fs, check_record

__all__ = ["SpallSizeEstimate", "contact_approach", "estimate_spall_length", "prewhitened_envelope"]

_RACES = ("outer", "inner")

#: A pass counts if its largest envelope peak reaches this fraction of the 90th percentile of
#: all passes (an inner-race spall outside the load zone produces weak passes, or none).
PASS_FRACTION = 0.25
#: The weaker of a pass's two events must reach this fraction of the stronger: entry and exit
#: are of one size (the ball leaves and regains a contact of the same load, mirror images in
#: the ball's path), whereas the ringing after a single event decays by an order of magnitude
#: within its first cycles.
EVENT_FRACTION = 0.2
#: The window searched either side of a pass spans at most this fraction of the ball pitch, so
#: that the windows of two passes never overlap.
MAX_WINDOW = 0.4


@dataclass(frozen=True)
class SpallSizeEstimate:
    """The spall length estimated from a signal (SI units).

    Attributes
    ----------
    length : float
        Estimated spall length along the race, m.
    separation : float
        Median time from entry to exit, s.
    separation_angle : float
        The same as the angle the ball travels relative to the race, rad.
    event_rate : float
        Measured rate of the exit events, Hz (the defect frequency with slip).
    contact_approach : float
        The ball's contact approach delta_0 used, m.
    entry_times, exit_times : ndarray
        The events of every pass used, s.
    exit_to_entry : float
        Median ratio of the exit's to the entry's peak in the pre-whitened squared envelope.
    race : str
    """

    length: float
    separation: float
    separation_angle: float
    event_rate: float
    contact_approach: float
    entry_times: np.ndarray = field(repr=False)
    exit_times: np.ndarray = field(repr=False)
    exit_to_entry: float
    race: str

    @property
    def n_passes(self) -> int:
        """Number of ball passes used."""
        return len(self.exit_times)


def contact_approach(bearing: BallBearing, *, ball_load: float | None = None,
                     radial_load: float | None = None) -> float:
    """The contact approach delta_0 (m) of a ball carrying ``ball_load`` (N), or of the ball at the
    load direction of a bearing under ``radial_load`` (N): ``(Q / K)^(2/3)``, K the series Hertz
    constant (:func:`rotorkit.bearings.hertz.contact_stiffness`; Harris & Kotzalas 2007, ch. 7)."""
    if (ball_load is None) == (radial_load is None):
        raise ValueError("give exactly one of ball_load (N, the load of the ball where the spall "
                         "sits) and radial_load (N, the bearing's radial load)")
    if ball_load is not None:
        q = check_positive("ball_load", ball_load, "N")
    else:
        load = check_positive("radial_load", radial_load, "N")
        dist = static_load_distribution(bearing, load, cage_angle=-0.5 * math.pi)
        q = float(np.max(dist.ball_loads))
    return (q / contact_stiffness(bearing).total) ** (2.0 / 3.0)


def prewhitened_envelope(signal: Any, fs: float) -> np.ndarray:
    """Squared envelope of the cepstrally pre-whitened ``signal`` (its amplitude spectrum set to
    one, the phase kept; Randall & Sawalhi 2011), normalised to a unit mean."""
    x = check_record("signal", signal, "(any unit)", min_len=16)
    check_fs(fs)
    spec = np.fft.rfft(x - x.mean())
    mag = np.abs(spec)
    white = np.fft.irfft(spec / np.maximum(mag, 1e-12 * max(mag.max(), 1e-300)), len(x))
    env = np.abs(hilbert(white)) ** 2
    return env / max(env.mean(), 1e-300)


def _events(env: np.ndarray, fs: float, period: float, window: int, min_gap: int):
    """(entry, exit) sample indices and the exit/entry peak ratios of every usable pass."""
    passes, _ = find_peaks(env, distance=max(1, int(0.7 * period * fs)))
    if len(passes) < 3:
        raise ValueError(f"the signal holds {len(passes)} ball passes; valid: at least 3 (give a "
                         "longer record)")
    passes = passes[env[passes] >= PASS_FRACTION * np.percentile(env[passes], 90)]
    entries, exits, ratios = [], [], []
    for p in passes:
        lo, hi = max(p - window, 0), min(p + window + 1, len(env))
        seg = env[lo:hi]
        peaks, _ = find_peaks(seg, distance=min_gap)
        if len(peaks) < 2:
            continue
        two = peaks[np.argsort(seg[peaks])[-2:]]
        if seg[two].min() < EVENT_FRACTION * seg[two].max():
            continue  # one event only: the ball stays loaded over the spall
        first, second = sorted(two)
        entries.append(lo + first)
        exits.append(lo + second)
        ratios.append(seg[second] / seg[first])
    if len(exits) < 3:
        raise ValueError("fewer than 3 ball passes show two events (entry and exit): the spall "
                         "is too short for the ball to lose contact, or the record's sampling "
                         "rate too low to separate them")
    return np.array(entries), np.array(exits), np.array(ratios)


def estimate_spall_length(signal: Any, fs: float, bearing: BallBearing, speed_rpm: float,
                          race: str = "outer", *, approach: float | None = None,
                          ball_load: float | None = None, radial_load: float | None = None,
                          max_length: float | None = None, min_gap: int = 4
                          ) -> SpallSizeEstimate:
    """Estimate a race spall's length from the entry and exit events of a vibration record.

    Parameters
    ----------
    signal : array_like
        Vibration record (acceleration, any unit), at constant speed.
    fs : float
        Sampling rate, Hz (> 0).
    bearing : BallBearing
    speed_rpm : float
        Shaft speed, rpm (> 0): sets the expected defect period.
    race : {"outer", "inner"}, optional
        Where the spall is. Default "outer".
    approach, ball_load, radial_load : float, optional
        Give one: the ball's contact approach delta_0 where the spall sits (m), the load of that
        ball (N) or the bearing's radial load (N) (:func:`contact_approach`).
    max_length : float, optional
        The longest spall considered, m (> 0): sets the window searched around each pass (its
        crossing time, either side of the pass's largest peak). Default: the ball radius (4 mm
        for a 6205; early to developed spalls are 0.1-3 mm, Sawalhi & Randall 2011).
    min_gap : int, optional
        Fewest samples between the two events (>= 1). Default 4 (closer peaks are one event's
        ringing).

    Returns
    -------
    SpallSizeEstimate
    """
    check_bearing(bearing)
    if race not in _RACES:
        raise ValueError(f"race = {race!r} is not one of {_RACES}")
    fs = check_fs(fs)
    speed = check_positive("speed_rpm", speed_rpm, "rpm")
    min_gap = check_positive_int("min_gap", min_gap, minimum=1)
    d0 = (check_positive("approach", approach, "m") if approach is not None
          else contact_approach(bearing, ball_load=ball_load, radial_load=radial_load))
    freqs = defect_frequencies(bearing, speed)
    f_defect = freqs.bpfo if race == "outer" else freqs.bpfi
    radius = 0.5 * (bearing.outer_raceway_diameter if race == "outer"
                    else bearing.inner_raceway_diameter)
    pitch = 2.0 * math.pi * radius / bearing.n_balls  # race length between two balls, m
    lmax = (min(0.5 * bearing.ball_diameter, MAX_WINDOW * pitch) if max_length is None
            else check_in_range("max_length", max_length, "m", 0.0, MAX_WINDOW * pitch,
                                low_inclusive=False))
    omega_rel = 2.0 * math.pi * f_defect / bearing.n_balls
    window = math.ceil(lmax / radius / omega_rel * fs)
    env = prewhitened_envelope(signal, fs)
    entries, exits, ratios = _events(env, fs, 1.0 / f_defect, window, min_gap)
    gaps = np.diff(exits) / fs
    counts = np.maximum(np.round(gaps * f_defect), 1.0)
    rate = float(counts.sum() / gaps.sum())
    omega_meas = 2.0 * math.pi * rate / bearing.n_balls
    sep = float(np.median(exits - entries)) / fs
    length = spall_length_from_separation(race, bearing, sep * omega_meas, d0)
    return SpallSizeEstimate(length=length, separation=sep, separation_angle=sep * omega_meas,
                             event_rate=rate, contact_approach=d0, entry_times=entries / fs,
                             exit_times=exits / fs, exit_to_entry=float(np.median(ratios)),
                             race=race)
