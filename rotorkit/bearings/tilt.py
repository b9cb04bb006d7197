"""Tilt (moment) stiffness of a radially loaded deep-groove ball bearing, from its groove geometry.

A deep-groove bearing resists a tilt of its inner ring because its grooves are curved: tilting
the inner ring by a small angle moves the inner groove's curvature centre of ball j axially by
``u_j = R_ic (sin(psi_j) theta_x - cos(psi_j) theta_y)`` (ball j at azimuth psi_j from +x, shaft
along +z), so the line joining the two groove centres of a loaded ball leans by ``u_j / A_j`` and
its load ``Q_j`` gains an axial component that acts back on the ring (Jones 1960, ASME J. Basic
Eng. 82, 309; Harris & Kotzalas, *Rolling Bearing Analysis*, 5th ed., 2007, vol. 1, sec. 7.5,
bearings under combined radial, axial and moment loading). Here

* ``R_ic = (d_m - D)/2 + r_i`` and ``R_oc = (d_m + D)/2 - r_o`` are the radii of the inner and
  outer grooves' curvature centres (for ``f_i + f_o > 1`` the centres cross, ``R_ic > R_oc``);
* ``A = r_i + r_o - D = (f_i + f_o - 1) D`` is their distance in the unloaded, centred bearing, and
  ``A_j = A + delta_j`` with the ball's Hertz deflection delta_j (series constant, Q = K delta^1.5)
  under load (the diametral clearance only decides which balls are loaded).

The force on the inner ring acts along the line through both centres, which passes through the
fixed outer centre at radius R_oc; to first order in the tilt (the ball loads themselves change
only at second order, since ``A_j(theta) - A_j(0) ~ u_j^2``) the moment is ``M = -K_theta theta``
with::

    K_theta = R_ic R_oc sum_j (Q_j / A_j) [[ sin^2 psi_j, -sin psi_j cos psi_j],
                                          [-sin psi_j cos psi_j,  cos^2 psi_j]]   (N m/rad)

for rotations about x and y. It is proportional to the load and anisotropic: under a vertical
load (balls loaded near psi = -90 deg) the tilt about the horizontal axis x is stiff and the tilt
about the vertical axis y is soft. For a 6205 (A = 0.40 mm, R_ic R_oc = 380 mm^2) it is about
1 N m/rad per newton of radial load on the stiff axis. tests/test_tilt.py checks the closed form
against the exact three-dimensional groove-centre geometry, differentiated numerically.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import check_positive_int
from .geometry import BallBearing, check_bearing
from .load_distribution import (
    GRAVITY_LOAD_ANGLE,
    _ball_angles,
    _check_load,
    _contact_total,
    _load_vector,
    _solve,
)

__all__ = ["groove_centres", "tilt_moment", "tilt_stiffness"]


def groove_centres(bearing: BallBearing) -> tuple[float, float, float]:
    """``(R_ic, R_oc, A)``: radii of the inner and outer groove curvature centres and their
    distance in the unloaded bearing, m (module docstring)."""
    d, dm = bearing.ball_diameter, bearing.pitch_diameter
    r_ic = 0.5 * (dm - d) + bearing.inner_groove_radius
    r_oc = 0.5 * (dm + d) - bearing.outer_groove_radius
    # > 0: BallBearing requires both groove radii above D/2 (conformities f > 0.5)
    a = bearing.inner_groove_radius + bearing.outer_groove_radius - d
    return r_ic, r_oc, a


def tilt_stiffness(bearing: BallBearing, radial_load, load_angle: float = GRAVITY_LOAD_ANGLE,
                   n_positions: int = 16, method: str = "exact") -> np.ndarray:
    """Tilt stiffness of a radially loaded deep-groove ball bearing, 2 x 2, N m/rad.

    Parameters
    ----------
    bearing : BallBearing
        Its groove radii (conformities), pitch and ball diameters set the geometry; its
        diametral clearance sets the load zone.
    radial_load : float or array_like
        Load of the shaft on the inner ring: a magnitude in N (> 0) along ``load_angle``, or a
        2-vector (Fx, Fy) in N.
    load_angle : float, optional
        Direction of a scalar load, rad from +x towards +y. Default -pi/2 (downward).
    n_positions : int, optional
        Cage positions over one ball pitch to average over (>= 1). Default 16.
    method : {"exact", "brewe-hamrock"}, optional
        Hertz constant (:func:`rotorkit.bearings.hertz.contact_stiffness`).

    Returns
    -------
    ndarray, shape (2, 2)
        ``[[k_xx, k_xy], [k_yx, k_yy]]`` for rotations of the inner ring about x and y (module
        docstring), averaged over cage positions.

    Examples
    --------
    >>> b = BallBearing.from_catalog("6205")
    >>> k = tilt_stiffness(b, 135.0)      # the seed rig's bearing A
    >>> bool(k[0, 0] > 5 * k[1, 1])        # stiff about the horizontal axis under a vertical load
    True
    """
    check_bearing(bearing)
    fx, fy = _load_vector(radial_load, load_angle)
    if math.hypot(fx, fy) <= 0.0:
        raise ValueError(
            "radial_load = 0 N is out of range for the tilt stiffness; valid range: > 0 N (an "
            "unloaded bearing has no loaded ball to lean: its tilt stiffness is zero)")
    n = check_positive_int("n_positions", n_positions, minimum=1)
    r_ic, r_oc, a = groove_centres(bearing)
    kt = _contact_total(bearing, method)  # once: the load zone moves with the cage, K does not
    _check_load(bearing, kt, fx, fy, method)
    q = np.empty(bearing.n_balls)
    out = np.zeros((2, 2))
    for cage in np.arange(n) * (2.0 * math.pi / bearing.n_balls / n):
        _solve(bearing, kt, float(cage), fx, fy, q)
        delta = np.where(q > 0.0, (q / kt) ** (2.0 / 3.0), 0.0)
        w = q / (a + delta)
        psi = _ball_angles(bearing, float(cage))
        s, c = np.sin(psi), np.cos(psi)
        out += r_ic * r_oc * np.array([[np.sum(w * s * s), -np.sum(w * s * c)],
                                       [-np.sum(w * s * c), np.sum(w * c * c)]])
    return out / n


def tilt_moment(bearing: BallBearing, displacement, tilt, cage_angle: float = 0.0,
                method: str = "exact") -> tuple[np.ndarray, np.ndarray]:
    """Force and moment of the balls on the inner ring, exact groove-centre geometry (no axial
    force, a rigid inner ring): the reference the closed form of :func:`tilt_stiffness` is
    checked against.

    Parameters
    ----------
    bearing : BallBearing
    displacement : array_like, shape (2,)
        Radial displacement (x, y) of the inner ring, m.
    tilt : array_like, shape (2,)
        Rotations (theta_x, theta_y) of the inner ring, rad.
    cage_angle : float, optional
        Angle of ball 0 from +x, rad.
    method : {"exact", "brewe-hamrock"}

    Returns
    -------
    (force, moment) : ndarray, ndarray
        ``(Fx, Fy)`` in N and ``(Mx, My)`` in N m on the inner ring.
    """
    from .hertz import contact_stiffness

    r_ic, r_oc, a = groove_centres(bearing)
    k = contact_stiffness(bearing, method).total
    ux, uy = (float(v) for v in displacement)
    tx, ty = (float(v) for v in tilt)
    psi = _ball_angles(bearing, cage_angle)
    s, c = np.sin(psi), np.cos(psi)
    # inner centre relative to the outer centre: radial a - P_d/2 + (ux c + uy s), axial u_j
    radial = a - bearing.radial_clearance + ux * c + uy * s
    axial = r_ic * (s * tx - c * ty)
    dist = np.hypot(radial, axial)
    q = k * np.clip(dist - a, 0.0, None) ** 1.5
    f_rad = -q * radial / dist  # on the inner ring, towards the outer centre
    f_ax = -q * axial / dist
    force = np.array([np.sum(f_rad * c), np.sum(f_rad * s)])
    # the line of action passes through the outer centre (r_oc c, r_oc s, 0): M = r x F
    moment = np.array([np.sum(r_oc * s * f_ax), -np.sum(r_oc * c * f_ax)])
    return force, moment
