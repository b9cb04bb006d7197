"""A race spall of finite size and the path a ball of finite size takes over it (SI: m, rad).

:class:`Spall` is a localized defect given by what one measures on a damaged race: its length
along the race, its axial width and its depth. :func:`ball_path_drop` returns how far the centre
of a ball falls below its undisturbed path at given angular positions over the spall: the ball
cannot follow the pit's profile, it pivots over the leading edge (a gradual entry: the contact
unloads smoothly), touches the bottom only when the pit is long enough, and strikes the far edge
where its path turns upwards (the exit impact). The geometry and its limits are in
:mod:`rotorkit._kernels.spall` (Moazen Ahmadi, Petersen & Howard, MSSP 52-53 (2015) 309-326;
Sawalhi & Randall, MSSP 22 (2008) 1924-1951).

Example
-------
>>> b = BallBearing.from_catalog("6205")
>>> s = Spall("outer", length=0.5e-3, width=5e-3, depth=50e-6, angle=0.0)
>>> round(float(ball_path_drop(s, b, [0.0])[0]) * 1e6, 2)   # flat race: 7.9 um; concave: less
6.55
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._kernels.layout import RACE_INNER, RACE_OUTER, SHAPE_SPALL, defect_row
from .._kernels.spall import edge_drop_jit, spall_drop_jit
from .._validation import check_finite, check_finite_array, check_nonnegative, check_positive
from .geometry import BallBearing, check_bearing

__all__ = ["Spall", "ball_path_drop", "contact_loss_angle", "spall_length_from_separation"]

_RACES = ("outer", "inner")
_RACE_CODES = {"outer": RACE_OUTER, "inner": RACE_INNER}


@dataclass(frozen=True)
class Spall:
    """A spall (pit) on a raceway.

    Parameters
    ----------
    race : {"outer", "inner"}
        The race it is on (the outer race is fixed; the inner race turns with the shaft).
    length : float
        Length along the race, m (> 0): a spall of 0.1-3 mm is typical of early to developed
        fatigue damage (Sawalhi & Randall 2011, MSSP 25, 846).
    width : float
        Axial width across the race, m (> 0).
    depth : float
        Depth, m (> 0).
    angle : float, optional
        Angular position of its centre in the race's frame, rad (from +x towards +y; -pi/2 is
        the bottom of a fixed outer race). Default -pi/2.
    """

    race: str
    length: float
    width: float
    depth: float
    angle: float = -0.5 * math.pi

    def __post_init__(self) -> None:
        if self.race not in _RACES:
            raise ValueError(f"race = {self.race!r} is not one of {_RACES} (a spall sits on a race)")
        for name, unit in (("length", "m"), ("width", "m"), ("depth", "m")):
            object.__setattr__(self, name, check_positive(name, getattr(self, name), unit))
        object.__setattr__(self, "angle", check_finite("angle", self.angle, "rad"))

    def race_radius(self, bearing: BallBearing) -> float:
        """Radius of the raceway's groove bottom, m: (d_m + D)/2 outer, (d_m - D)/2 inner."""
        d = bearing.outer_raceway_diameter if self.race == "outer" else bearing.inner_raceway_diameter
        return 0.5 * d

    def half_angle(self, bearing: BallBearing) -> float:
        """Half the spall's angular length about the bearing axis, L / (2 R), rad."""
        r = self.race_radius(bearing)
        if self.length >= math.pi * r:
            raise ValueError(
                f"length = {self.length:g} m is longer than half the {self.race} raceway "
                f"({math.pi * r:g} m); valid range: (0, {math.pi * r:g}) m")
        return 0.5 * self.length / r

    def axial_drop(self, bearing: BallBearing) -> float:
        """The drop the spall's axial edges allow, m (``math.inf`` if the ball cannot reach them).

        In the groove's cross-section the race is a concave circle of the groove radius r_g
        (``inner_groove_radius`` / ``outer_groove_radius``) around the ball; the edges sit
        ``w / (2 r_g)`` rad either side of the groove bottom.
        """
        rg = bearing.outer_groove_radius if self.race == "outer" else bearing.inner_groove_radius
        return float(edge_drop_jit(0.5 * self.width / rg, rg, 0.5 * bearing.ball_diameter, False))

    def row(self, bearing: BallBearing) -> list[float]:
        """This spall as a row of the contact kernel's defect table
        (:mod:`rotorkit._kernels.layout`, shape ``SHAPE_SPALL``): its angular length, the
        deepest drop (the bottom, or the axial edges if the ball cannot reach it), the raceway
        and ball radii; the kernel then follows :func:`ball_path_drop` exactly."""
        return defect_row(race=_RACE_CODES[self.race], angle=self.angle,
                          width=2.0 * self.half_angle(bearing),
                          depth=min(self.depth, self.axial_drop(bearing)), shape=SHAPE_SPALL,
                          param=0.0, race_radius=self.race_radius(bearing),
                          ball_radius=0.5 * bearing.ball_diameter)

    def max_drop(self, bearing: BallBearing) -> float:
        """The largest drop of the ball centre over the spall, m (at its centre)."""
        return float(ball_path_drop(self, bearing, [self.angle])[0])


def ball_path_drop(defect: Spall, bearing: BallBearing, angles) -> np.ndarray:
    """Radial drop of a ball centre below its undisturbed path over a spall, m.

    Parameters
    ----------
    defect : Spall
    bearing : BallBearing
        Its raceway radii, groove radii and ball diameter set the geometry.
    angles : array_like
        Angular positions of the ball centre in the race's frame, rad (the same frame as
        ``defect.angle``).

    Returns
    -------
    ndarray
        The drop (>= 0, m) at each angle, the shape of ``angles``.
    """
    if not isinstance(defect, Spall):
        raise ValueError(f"defect must be a rotorkit Spall; got {type(defect).__name__}")
    check_bearing(bearing)
    phi = check_finite_array("angles", angles, "rad")
    half = defect.half_angle(bearing)
    radius = defect.race_radius(bearing)
    ball = 0.5 * bearing.ball_diameter
    axial = defect.axial_drop(bearing)
    convex = defect.race == "inner"
    rel = np.mod(phi - defect.angle + math.pi, 2.0 * math.pi) - math.pi
    out = np.empty(rel.size)
    for i, x in enumerate(rel.ravel()):
        out[i] = spall_drop_jit(float(x), half, defect.depth, radius, ball, axial, convex)
    return out.reshape(rel.shape)


def _race_geometry(race: str, bearing: BallBearing) -> tuple[float, float, bool]:
    """(raceway radius R, ball radius r, convex) of ``race`` on ``bearing``, m."""
    if race not in _RACES:
        raise ValueError(f"race = {race!r} is not one of {_RACES} (a spall sits on a race)")
    check_bearing(bearing)
    d = bearing.outer_raceway_diameter if race == "outer" else bearing.inner_raceway_diameter
    return 0.5 * d, 0.5 * bearing.ball_diameter, race == "inner"


def contact_loss_angle(race: str, bearing: BallBearing, approach: float) -> float:
    """Angular distance over a spall from its edge at which a ball centre has dropped by
    ``approach``, rad (about the bearing axis).

    A ball pressed onto the race with the contact approach delta_0 (m: its Hertz deflection under
    the static load, ``(Q / K)^(2/3)``) keeps touching the race over a spall until its centre has
    dropped by delta_0: past that point on the entry side it carries nothing (the end of the
    de-stressing, the *entry* event), and on the exit side it is loaded again from that point on
    (the strike on the far edge, the *exit* event). The edge geometry is that of
    :mod:`rotorkit._kernels.spall` (exact for the race's curvature); the pit is taken deeper than
    ``approach`` (a ball carried by a shallower bottom stays loaded).

    Parameters
    ----------
    race : {"outer", "inner"}
    bearing : BallBearing
    approach : float
        Contact approach delta_0, m (> 0, below the ball radius).
    """
    radius, ball, convex = _race_geometry(race, bearing)
    d0 = check_positive("approach", approach, "m")
    if d0 >= ball:
        raise ValueError(f"approach = {d0:g} m is out of range; valid range: (0, {ball:g}) m "
                         "(below the ball radius)")
    lo, hi = 0.0, math.asin(min(ball / radius, 1.0))  # the drop grows from 0 at the edge
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        drop = edge_drop_jit(mid, radius, ball, convex)
        if drop >= d0:
            hi = mid
        else:
            lo = mid
        if hi - lo <= 1e-15:
            break
    return 0.5 * (lo + hi)


def spall_length_from_separation(race: str, bearing: BallBearing, separation: float,
                                 approach: float) -> float:
    """The length of a spall (m) whose entry and exit events are ``separation`` rad apart.

    The ball's centre travels ``separation`` (rad about the bearing axis, relative to the race:
    the cage angle for the outer race, the shaft minus cage angle for the inner race) from the
    point where it leaves the contact (``contact_loss_angle`` past the leading edge) to the
    point where it strikes the far edge (as far before the trailing edge), so that
    ``L = R (separation + 2 contact_loss_angle)``. Setting L equal to the distance the ball
    travels between the events (``R separation``) misses the two stretches over which the ball
    still rolls on, or already rolls on, the edges: the size estimate has to account for the
    ball's path (Moazen-Ahmadi & Howard, JSV 385 (2016) 138-148; Sawalhi & Randall, MSSP 25
    (2011) 846-870, who relate the separation to the size).

    Parameters
    ----------
    race : {"outer", "inner"}
    bearing : BallBearing
    separation : float
        Angle between the entry and the exit event, rad (>= 0).
    approach : float
        The ball's contact approach delta_0 where the spall sits, m (> 0).
    """
    radius, _, _ = _race_geometry(race, bearing)
    sep = check_nonnegative("separation", separation, "rad")
    return radius * (sep + 2.0 * contact_loss_angle(race, bearing, approach))
