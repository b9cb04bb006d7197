"""Field balancing with influence coefficients: the 1x phasor of a record, and the correction
masses that cancel it.

A balancing run measures, at each sensor, the synchronous (1x) phasor of the vibration: the
complex amplitude X with x(t) ~ Re(X e^{i theta(t)}), theta the shaft angle from the once-per-
revolution mark (a keyphasor or tacho), so that |X| is the 1x amplitude and arg X its phase,
both in the direction of rotation. :func:`synchronous_phasor` fits it by least squares over
whole revolutions, at any speed profile.

With the initial phasors r0 (one per sensor) and, for each balancing plane j, the phasors r_j of
a run with a trial mass m_j at angle a_j (radians from the mark, in the direction of rotation, at
the plane's correction radius), the influence coefficients are

    H[:, j] = (r_j - r0) / (m_j e^{i a_j})                       (Thearle 1934)

and the correction masses W (complex: mass and angle in each plane) are the least-squares
solution of r0 + H W = 0, W = -H^+ r0 (Goodman 1964; exact with as many sensors as planes).
For one plane and one sensor this is the classic W = -T r0 / (r1 - r0), T the trial phasor.
The method assumes the response is linear in the unbalance; on nonlinear supports (ball
bearings with clearance) a trim run with the correction in place refines it.

References: E.L. Thearle, "Dynamic balancing of rotating machinery in the field", Trans. ASME 56
(1934) 745-753; T.P. Goodman, "A least-squares method for computing balance corrections",
ASME J. Eng. Ind. 86 (1964) 273-279.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validation import check_finite_array, check_positive_int
from .checks import check_fs, check_record, check_same_length
from .tacho import speed_from_tacho

__all__ = ["BalanceCorrection", "balance_correction", "influence_coefficients", "synchronous_phasor"]


def _angle_from_tacho(tacho: np.ndarray, fs: float, pulses_per_rev: int) -> tuple[np.ndarray, slice]:
    """Shaft angle (rad) at the samples between the first and last pulse, 0 at the first pulse
    (linear in time between pulses), and the slice of those samples."""
    pulses = speed_from_tacho(tacho, fs, pulses_per_rev=pulses_per_rev).pulse_times_s
    first, last = int(np.ceil(pulses[0] * fs)), int(np.floor(pulses[-1] * fs)) + 1
    t = np.arange(first, last) / fs
    return np.interp(t, pulses, 2.0 * np.pi * np.arange(pulses.size) / pulses_per_rev), slice(first, last)


def synchronous_phasor(x: Any, fs: float, *, tacho: Any = None, angle: Any = None,
                       pulses_per_rev: int = 1, order: int = 1) -> complex:
    """The complex amplitude X of order ``order`` in a record: x(t) ~ Re(X e^{i order theta(t)}).

    Parameters
    ----------
    x : array_like, shape (n,)
        Vibration (any unit), sampled at ``fs``.
    fs : float
        Sampling rate, Hz (> 0).
    tacho : array_like, shape (n,), optional
        Once-per-revolution (or ``pulses_per_rev``) pulse train sampled with ``x``: the angle is 0
        at its first rising edge and grows by 2 pi / pulses_per_rev at each, linearly between
        them. Only the samples between the first and the last pulse are used.
    angle : array_like, shape (n,), optional
        The shaft angle at every sample, rad (e.g. a simulation's ``result.angle``). Give this or
        ``tacho``.
    pulses_per_rev : int
        Tacho pulses per revolution (>= 1).
    order : int
        The order (>= 1): 1 for the unbalance's 1x.

    Returns
    -------
    complex
        X, in the unit of ``x``: ``abs(X)`` the amplitude (0-peak), ``np.angle(X)`` the phase,
        rad, in the direction of rotation from the mark.

    Notes
    -----
    A least-squares fit of ``x`` to cos, sin of ``order * theta`` and a constant over whole
    revolutions (the record is cut to the largest whole number of them), so a speed that varies
    is followed exactly and no window is needed; other orders average out over whole
    revolutions.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(12000) / 12000.0
    >>> theta = 2 * np.pi * 25.0 * t
    >>> X = synchronous_phasor(3.0 * np.cos(theta + 0.5) + np.cos(4 * theta), 12000.0, angle=theta)
    >>> round(abs(X), 6), round(float(np.angle(X)), 6)
    (3.0, 0.5)
    """
    fs = check_fs(fs)
    x = check_record("x", x, "signal unit", min_len=8)
    k = check_positive_int("order", order)
    if (tacho is None) == (angle is None):
        raise ValueError("give exactly one of tacho (a pulse train) and angle (rad per sample)")
    if angle is not None:
        theta = check_record("angle", angle, "rad", min_len=8)
        check_same_length("x", x, "angle", theta)
        span = slice(0, x.size)
    else:
        pulses = check_record("tacho", tacho, "V", min_len=8)
        check_same_length("x", x, "tacho", pulses)
        theta, span = _angle_from_tacho(pulses, fs, check_positive_int("pulses_per_rev", pulses_per_rev))
    y = x[span]
    revolutions = (theta - theta[0]) / (2.0 * np.pi)
    whole = np.floor(revolutions[-1])
    if whole < 1:
        raise ValueError(f"the record spans {revolutions[-1]:.3g} shaft revolutions; valid range: at "
                         "least 1 whole revolution")
    keep = revolutions < whole
    basis = np.column_stack([np.cos(k * theta[keep]), np.sin(k * theta[keep]), np.ones(keep.sum())])
    (a, b, _), *_ = np.linalg.lstsq(basis, y[keep], rcond=None)
    return complex(a, -b)           # a cos + b sin = Re((a - i b) e^{i k theta})


def _phasors(name: str, values: Any) -> np.ndarray:
    """A 1-D array of complex phasors (one per sensor), finite."""
    arr = np.atleast_1d(np.asarray(values, dtype=complex))
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite complex phasors, one per sensor; got {values!r}")
    return arr


def influence_coefficients(initial: Any, trial_runs: Any, trial_masses: Any, trial_angles: Any) -> np.ndarray:
    """Influence coefficients H (sensors x planes) from an initial run and one trial run per
    plane (module docstring).

    Parameters
    ----------
    initial : array_like of complex, shape (n_sensors,)
        1x phasors of the initial run (any unit: m, m/s, m/s^2), one per sensor.
    trial_runs : array_like of complex, shape (n_planes, n_sensors)
        1x phasors of each trial run (the trial mass of plane j alone added).
    trial_masses : array_like, shape (n_planes,)
        Trial masses, kg (> 0), at each plane's correction radius.
    trial_angles : array_like, shape (n_planes,)
        Their angles, rad from the mark in the direction of rotation.

    Returns
    -------
    ndarray of complex, shape (n_sensors, n_planes)
        Response per kg of unbalance at angle 0, (unit of the phasors) / kg.
    """
    r0 = _phasors("initial", initial)
    runs = np.atleast_2d(np.asarray(trial_runs, dtype=complex))
    if runs.ndim != 2 or runs.shape[1] != r0.size or not np.all(np.isfinite(runs)):
        raise ValueError(f"trial_runs must hold one row of {r0.size} finite phasors (one per sensor) per "
                         f"plane; got shape {np.shape(trial_runs)}")
    n_planes = runs.shape[0]
    masses = check_finite_array("trial_masses", trial_masses, "kg").ravel()
    angles = check_finite_array("trial_angles", trial_angles, "rad").ravel()
    if masses.size != n_planes or angles.size != n_planes:
        raise ValueError(f"give one trial mass and one trial angle per trial run ({n_planes}); got "
                         f"{masses.size} masses and {angles.size} angles")
    if np.any(masses <= 0):
        raise ValueError(f"trial_masses = {masses.tolist()} kg: every trial mass must be > 0 kg")
    h = (runs - r0[None, :]).T / (masses * np.exp(1j * angles))[None, :]
    if np.linalg.matrix_rank(h) < n_planes:
        raise ValueError("the trial runs changed the response too little, or two planes alike: the "
                         "influence coefficients are singular; use larger trial masses or planes "
                         "farther apart")
    return h


@dataclass(frozen=True)
class BalanceCorrection:
    """Correction masses from :func:`balance_correction`.

    Attributes
    ----------
    mass : ndarray, shape (n_planes,)
        Correction mass in each plane, kg, at the trial masses' radius.
    angle : ndarray, shape (n_planes,)
        Its angle, rad in [0, 2 pi), from the mark in the direction of rotation.
    influence : ndarray of complex, shape (n_sensors, n_planes)
        The influence coefficients used, (phasor unit) / kg.
    residual : ndarray of complex, shape (n_sensors,)
        The 1x phasors the influence coefficients predict with the corrections in place (0 with
        as many sensors as planes, on a linear machine).
    """

    mass: np.ndarray
    angle: np.ndarray
    influence: np.ndarray
    residual: np.ndarray

    @property
    def phasor(self) -> np.ndarray:
        """The corrections as complex unbalances ``mass e^{i angle}``, kg."""
        return self.mass * np.exp(1j * self.angle)


def balance_correction(initial: Any, trial_runs: Any = None, trial_masses: Any = None,
                       trial_angles: Any = None, *, influence: Any = None) -> BalanceCorrection:
    """The correction masses that cancel the initial 1x response, least squares over the sensors
    (module docstring).

    Give the trial runs (``trial_runs``, ``trial_masses``, ``trial_angles``, as for
    :func:`influence_coefficients`) or influence coefficients already known (``influence``, from
    an earlier balancing of the same machine).

    Examples
    --------
    One plane, one sensor: 60 µm at 30 deg; a 10 g trial at 0 deg gives 40 µm at 80 deg.

    >>> import numpy as np
    >>> r0, r1 = 60e-6 * np.exp(1j * np.radians(30)), 40e-6 * np.exp(1j * np.radians(80))
    >>> c = balance_correction([r0], [[r1]], [0.010], [0.0])
    >>> round(float(c.mass[0]) * 1e3, 2), round(float(np.degrees(c.angle[0])), 1)   # g, deg
    (13.05, 41.8)
    """
    r0 = _phasors("initial", initial)
    if influence is None:
        if trial_runs is None or trial_masses is None or trial_angles is None:
            raise ValueError("give trial_runs, trial_masses and trial_angles, or influence")
        h = influence_coefficients(r0, trial_runs, trial_masses, trial_angles)
    else:
        h = np.atleast_2d(np.asarray(influence, dtype=complex))
        if h.shape[0] != r0.size or not np.all(np.isfinite(h)):
            raise ValueError(f"influence must be finite, {r0.size} rows (one per sensor); got shape "
                             f"{h.shape}")
    w, *_ = np.linalg.lstsq(h, -r0, rcond=None)
    return BalanceCorrection(np.abs(w), np.mod(np.angle(w), 2.0 * np.pi), h, r0 + h @ w)
