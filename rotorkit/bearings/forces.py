"""Ball-race contact forces and energy of one bearing, and the balls' centrifugal force: the
Python faces of the contact kernels (:mod:`rotorkit._kernels.contact`, whose docstring gives
the model). SI units.
"""

from __future__ import annotations

import math

import numpy as np

from .._kernels.contact import bearing_forces_jit, contact_energy_jit
from .._kernels.layout import N_DEFECT_COLUMNS, pack_defects
from .._validation import (
    check_finite,
    check_finite_array,
    check_in_range,
    check_nonnegative,
    check_positive,
    check_positive_int,
)
from .geometry import check_bearing

__all__ = [
    "ball_centrifugal_force",
    "bearing_forces",
    "contact_energy",
]


def _as_defects(defects) -> np.ndarray:
    if defects is None:
        return pack_defects(())
    arr = check_finite_array("defects", defects, "(defect table)")
    if arr.ndim != 2 or arr.shape[1] != N_DEFECT_COLUMNS:
        raise ValueError(f"defects must be an (n, {N_DEFECT_COLUMNS}) table (the layout of "
                         f"rotorkit._kernels.layout); got shape {arr.shape}")
    return np.ascontiguousarray(arr)


def _pair(name: str, value, unit: str) -> np.ndarray:
    """``value`` as a finite (x, y) pair in ``unit``."""
    arr = check_finite_array(name, value, unit)
    if arr.shape != (2,):
        raise ValueError(f"{name} must be a pair (x, y) in {unit}; got shape {arr.shape}")
    return arr


def _radial_play(diametral_clearance: float) -> float:
    """The radial play P_d / 2 of a diametral clearance P_d, m (what
    :attr:`BallBearing.radial_clearance <rotorkit.bearings.geometry.BallBearing.radial_clearance>`
    gives for a bearing)."""
    return 0.5 * diametral_clearance


def bearing_forces(
    displacement, velocity=(0.0, 0.0), *, n_balls: int, k_contact: float,
    diametral_clearance: float = 0.0, cage_angle: float = 0.0, cage_rate: float = 0.0,
    damping: float = 0.0, contact_angle: float = 0.0, shaft_angle: float = 0.0,
    spin_angle: float = 0.0, defects=None, damping_ramp: float = 1e-7,
    centrifugal_force: float = 0.0, k_inner: float | None = None, k_outer: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Force of the balls on the inner ring (the Python face of :func:`bearing_forces_jit`).

    Parameters
    ----------
    displacement : array_like, shape (2,)
        Inner-ring displacement relative to the outer ring (x, y), m.
    velocity : array_like, shape (2,), optional
        Its rate, m/s. Default 0.
    n_balls : int
        Number of balls Z (>= 3).
    k_contact : float
        Series Hertz constant, N/m^1.5 (``rotorkit.contact_stiffness(b).total``).
    diametral_clearance : float, optional
        m (>= 0).
    cage_angle, cage_rate : float, optional
        Angle of ball 0, rad; cage speed, rad/s.
    damping : float, optional
        Viscous damping of each loaded contact, N s/m (>= 0).
    damping_ramp : float, optional
        Approach over which the damping sets in, m (> 0). Default 1e-7.
    contact_angle : float, optional
        rad. Default 0.
    shaft_angle, spin_angle : float, optional
        Inner-ring rotation and ball spin relative to the cage, rad (move the defects).
    defects : array_like, optional
        Defect table (layout: :mod:`rotorkit._kernels.layout`; build it with
        :func:`rotorkit.bearings.defects.defect_table`).
    centrifugal_force : float, optional
        Centrifugal force of each ball, N (>= 0; :func:`ball_centrifugal_force`). Default 0.
    k_inner, k_outer : float, optional
        Hertz constants of the inner and outer contacts, N/m^1.5
        (``contact_stiffness(b).inner``, ``.outer``); needed with a centrifugal force.

    Returns
    -------
    force : ndarray (2,)
        (Fx, Fy) on the inner ring, N.
    stiffness : ndarray (2, 2)
        ``-dF/dr``, N/m (positive semi-definite).
    damping_matrix : ndarray (2, 2)
        ``-dF/dr_dot``, N s/m.
    ball_loads : ndarray (Z,)
        Q_j, N (the inner contacts; the outer ones carry Q_j + F_c).

    Examples
    --------
    >>> f, k, c, q = bearing_forces([0.0, -1e-5], n_balls=8, k_contact=1e10)
    >>> round(float(f[1]), 1) > 0, int((q > 0).sum())
    (True, 3)
    """

    z = check_positive_int("n_balls", n_balls, minimum=3)
    k = check_positive("k_contact", k_contact, "N/m^1.5")
    pd_ = check_nonnegative("diametral_clearance", diametral_clearance, "m")
    cdamp = check_nonnegative("damping", damping, "N s/m")
    r = _pair("displacement", displacement, "m")
    v = _pair("velocity", velocity, "m/s")
    alpha = check_in_range("contact_angle", contact_angle, "rad", 0.0, 0.5 * math.pi,
                           high_inclusive=False)
    table = _as_defects(defects)
    fcent = check_nonnegative("centrifugal_force", centrifugal_force, "N")
    ki = ko = 0.0
    if fcent > 0.0:
        if k_inner is None or k_outer is None:
            raise ValueError("centrifugal_force > 0 needs k_inner and k_outer (N/m^1.5), the "
                             "inner and outer Hertz constants (contact_stiffness(b).inner/.outer)")
        ki = check_positive("k_inner", k_inner, "N/m^1.5")
        ko = check_positive("k_outer", k_outer, "N/m^1.5")
    out = np.zeros(10)
    loads = np.zeros(z)
    bearing_forces_jit(
        float(r[0]), float(r[1]), float(v[0]), float(v[1]),
        check_finite("cage_angle", cage_angle, "rad"), check_finite("cage_rate", cage_rate, "rad/s"),
        check_finite("shaft_angle", shaft_angle, "rad"), check_finite("spin_angle", spin_angle, "rad"),
        z, k, _radial_play(pd_), math.cos(alpha), cdamp,
        check_positive("damping_ramp", damping_ramp, "m"), ki, ko, fcent, table, 0,
        table.shape[0], out, loads,
    )
    return out[:2].copy(), -out[2:6].reshape(2, 2), -out[6:10].reshape(2, 2), loads

def ball_centrifugal_force(bearing, speed_rpm: float, slip: float = 0.0) -> float:
    """Centrifugal force of one ball, N: ``m_b (d_m / 2) omega_cage^2`` at shaft speed
    ``speed_rpm`` (outer ring fixed, cage at ``(1 - gamma)/2 (1 - slip)`` of the shaft speed).

    Harris & Kotzalas (2007), vol. 2, ch. 3: ``F_c = 2.26e-11 D^3 n_m^2 d_m`` N for steel balls
    (D, d_m in mm, n_m the cage speed in rpm).

    Examples
    --------
    >>> from rotorkit.bearings.geometry import BallBearing
    >>> round(ball_centrifugal_force(BallBearing.from_catalog("6205"), 10000.0), 2)
    6.99
    """

    check_bearing(bearing)
    n = check_finite("speed_rpm", speed_rpm, "rpm")
    slip = check_in_range("slip", slip, "", 0.0, 1.0, high_inclusive=False)
    w_cage = 0.5 * (1.0 - bearing.gamma) * (1.0 - slip) * n * math.pi / 30.0
    return bearing.ball_mass * 0.5 * bearing.pitch_diameter * w_cage * w_cage

def contact_energy(displacement, *, n_balls: int, k_contact: float, diametral_clearance: float = 0.0,
                   cage_angle: float = 0.0, contact_angle: float = 0.0, shaft_angle: float = 0.0,
                   spin_angle: float = 0.0, defects=None) -> float:
    """Elastic energy of the Hertz contacts at ``displacement`` (m), J: sum (2/5) K delta_j^2.5."""
    r = _pair("displacement", displacement, "m")
    table = _as_defects(defects)
    alpha = check_in_range("contact_angle", contact_angle, "rad", 0.0, 0.5 * math.pi,
                           high_inclusive=False)
    return float(contact_energy_jit(
        float(r[0]), float(r[1]), check_finite("cage_angle", cage_angle, "rad"),
        check_finite("shaft_angle", shaft_angle, "rad"),
        check_finite("spin_angle", spin_angle, "rad"),
        check_positive_int("n_balls", n_balls, minimum=3),
        check_positive("k_contact", k_contact, "N/m^1.5"),
        _radial_play(check_nonnegative("diametral_clearance", diametral_clearance, "m")),
        math.cos(alpha), table, 0, table.shape[0],
    ))
