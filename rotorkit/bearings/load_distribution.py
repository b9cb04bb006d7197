"""Static load distribution of a radially loaded ball bearing and its tangent radial stiffness.

Rigid rings, balls equally spaced at the cage angle, Hertz contacts (Q = K delta^1.5) with a
diametral clearance, outer ring fixed, the inner ring pushed by the shaft with the radial load F.
Ball j sits at psi_j = cage_angle + 2 pi j / Z, measured from +x towards +y; y is vertical, so a
load straight down (gravity) has load_angle = -pi/2 and loads the balls near psi = -pi/2.

Equilibrium sum_j Q_j cos(alpha) e_j = F with delta_j = (u . e_j - P_d/2) cos(alpha) (compression
only) is solved by Newton's method on the convex potential (Harris & Kotzalas, *Rolling Bearing
Analysis*, 5th ed. 2007, vol. 1, ch. 7; the rigid-ring model of Sopanen & Mikkola 2003). The
tangent stiffness dF/du = sum_j 1.5 K delta_j^0.5 cos^2(alpha) e_j e_j^T varies with the cage
angle (varying compliance); :func:`average_radial_stiffness` averages it over one ball pitch.

Reference results checked in ``tests/test_load_distribution.py``: Stribeck's
Q_max = 4.37 F_r / (Z cos alpha) for zero clearance, and the Sjovall load integral J_r(epsilon)
of Harris & Kotzalas Table 7.1 for clearance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .._kernels import hertz as _k
from .._validation import check_finite, check_finite_array, check_positive_int, warn_plausibility
from .capacity import check_ball_load, contact_limits
from .geometry import BallBearing, check_bearing

__all__ = [
    "LoadDistribution",
    "average_radial_stiffness",
    "radial_load_sweep",
    "static_load_distribution",
]

GRAVITY_LOAD_ANGLE = -0.5 * math.pi


def _load_vector(radial_load, load_angle: float) -> tuple[float, float]:
    """(Fx, Fy) in N from a scalar load along load_angle or a 2-vector."""
    if np.ndim(radial_load) == 0:
        f = check_finite("radial_load", radial_load, "N")
        if f < 0.0:
            raise ValueError(
                f"radial_load = {f:g} N is out of range; valid range: >= 0 N "
                "(give the direction with load_angle, rad)"
            )
        a = check_finite("load_angle", load_angle, "rad")
        return f * math.cos(a), f * math.sin(a)
    vec = check_finite_array("radial_load", radial_load, "N")
    if vec.shape != (2,):
        raise ValueError(
            f"radial_load must be a scalar (N) or a 2-vector (Fx, Fy) in N; got shape {vec.shape}"
        )
    return float(vec[0]), float(vec[1])


@dataclass(frozen=True)
class LoadDistribution:
    """Static equilibrium of a ball bearing under a radial load.

    Attributes
    ----------
    load : numpy.ndarray
        (Fx, Fy), N: the load the shaft puts on the inner ring.
    displacement : numpy.ndarray
        (ux, uy), m: the inner ring's displacement relative to the outer ring.
    deflection : float
        Displacement along the load direction, m (includes the radial play taken up).
    ball_angles : numpy.ndarray
        (Z,) rad, ball positions from +x towards +y.
    ball_loads : numpy.ndarray
        (Z,) N, contact load of each ball (0 when it does not touch).
    stiffness : numpy.ndarray
        (2, 2) N/m, tangent stiffness d(restoring force)/d(displacement) in x, y.
    n_loaded : int
        Number of balls carrying load.
    contact_constant : float
        The total K used, N/m^1.5.
    """

    load: np.ndarray
    displacement: np.ndarray
    deflection: float
    ball_angles: np.ndarray
    ball_loads: np.ndarray
    stiffness: np.ndarray
    n_loaded: int
    contact_constant: float
    diametral_clearance: float

    @property
    def max_ball_load(self) -> float:
        """The largest ball load, N."""
        return float(self.ball_loads.max())

    @property
    def radial_clearance(self) -> float:
        """Radial play P_d / 2, m (as :attr:`rotorkit.BallBearing.radial_clearance`)."""
        return 0.5 * self.diametral_clearance

    @property
    def load_zone_half_angle(self) -> float:
        """psi_l = arccos(P_d / (2 delta_r)), rad: the continuous model's load-zone half angle.

        (Harris & Kotzalas 2007, eq. 7.28.) pi/2 for zero clearance.
        """
        if self.deflection <= 0.0:
            return 0.0
        return math.acos(min(1.0, self.radial_clearance / self.deflection))

    @property
    def load_factor(self) -> float:
        """epsilon = (1 - P_d / (2 delta_r)) / 2: the share of the pitch diameter under load."""
        if self.deflection <= 0.0:
            return 0.0
        return 0.5 * (1.0 - self.radial_clearance / self.deflection)

    def to_dataframe(self) -> pd.DataFrame:
        """One row per ball: angle (rad and deg), load (N), loaded (bool)."""
        return pd.DataFrame(
            {
                "ball": np.arange(self.ball_loads.size),
                "angle_rad": self.ball_angles,
                "angle_deg": np.degrees(self.ball_angles),
                "load_n": self.ball_loads,
                "loaded": self.ball_loads > 0.0,
            }
        )


def _contact_total(bearing: BallBearing, method: str) -> float:
    from .hertz import contact_stiffness

    return contact_stiffness(bearing, method).total


def _describe_load(fx: float, fy: float) -> str:
    """``radial_load = 1000 N at -90 deg`` (for messages)."""
    return (f"radial_load = {math.hypot(fx, fy):.4g} N at "
            f"{round(math.degrees(math.atan2(fy, fx))) + 0:d} deg from +x")


def _check_load(bearing: BallBearing, kt: float, fx: float, fy: float, method: str) -> None:
    """:func:`~rotorkit.bearings.capacity.check_ball_load` on the most loaded ball, with a ball
    centred on the load line (the worst cage position)."""
    loads = np.empty(bearing.n_balls)
    _k.load_distribution_jit(kt, bearing.radial_clearance, bearing.n_balls,
                             math.cos(bearing.contact_angle), math.atan2(fy, fx), fx, fy, loads)
    check_ball_load(bearing, float(loads.max()), _describe_load(fx, fy), method,
                    stacklevel=4)


def _ball_angles(bearing: BallBearing, cage_angle: float) -> np.ndarray:
    """Angles of the balls from +x, rad: ball 0 at ``cage_angle``, the others equally spaced."""
    return cage_angle + 2.0 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls


def _solve(bearing: BallBearing, kt: float, cage: float, fx: float, fy: float, loads: np.ndarray):
    """The load distribution kernel at one cage angle: ``loads`` filled with the ball loads (N),
    returns (ux, uy, kxx, kxy, kyy, n_loaded); a RuntimeError if it did not converge."""
    *solution, it = _k.load_distribution_jit(kt, bearing.radial_clearance, bearing.n_balls,
                                             math.cos(bearing.contact_angle), cage, fx, fy, loads)
    if it < 0:
        raise RuntimeError(
            f"static_load_distribution did not converge for radial_load = ({fx:g}, {fy:g}) N, "
            f"cage_angle = {cage:g} rad"
        )
    return solution


def static_load_distribution(
    bearing: BallBearing,
    radial_load,
    cage_angle: float = 0.0,
    load_angle: float = GRAVITY_LOAD_ANGLE,
    method: str = "exact",
) -> LoadDistribution:
    """Static load distribution of a ball bearing under a radial load.

    Parameters
    ----------
    bearing : BallBearing
    radial_load : float or array_like
        Load the shaft applies to the inner ring: a magnitude in N (>= 0) along ``load_angle``,
        or a 2-vector (Fx, Fy) in N.
    cage_angle : float, optional
        Angle of ball 0 from +x, rad.
    load_angle : float, optional
        Direction of a scalar load from +x towards +y, rad. Default -pi/2 (downward, gravity).
    method : {"exact", "brewe-hamrock"}
        How the Hertz constant is computed (see :func:`rotorkit.bearings.hertz.contact_stiffness`).

    Returns
    -------
    LoadDistribution

    Examples
    --------
    >>> from rotorkit import BallBearing
    >>> b = BallBearing(7.94e-3, 39.04e-3, 9, 0.52 * 7.94e-3, 0.53 * 7.94e-3)
    >>> res = static_load_distribution(b, 1000.0, cage_angle=-math.pi / 2)
    >>> round(res.max_ball_load * 9 / 1000.0, 3)   # Z / sum cos^2.5(psi_j); 4.37 as Z -> inf
    4.385
    """
    bearing = check_bearing(bearing)
    fx, fy = _load_vector(radial_load, load_angle)
    cage = check_finite("cage_angle", cage_angle, "rad")
    kt = _contact_total(bearing, method)
    loads = np.empty(bearing.n_balls)
    ux, uy, kxx, kxy, kyy, n_loaded = _solve(bearing, kt, cage, fx, fy, loads)
    check_ball_load(bearing, float(loads.max()), _describe_load(fx, fy), method)
    f = math.hypot(fx, fy)
    defl = (ux * fx + uy * fy) / f if f > 0 else 0.0
    angles = _ball_angles(bearing, cage)
    return LoadDistribution(
        load=np.array([fx, fy]),
        displacement=np.array([ux, uy]),
        deflection=float(defl),
        ball_angles=angles,
        ball_loads=loads,
        stiffness=np.array([[kxx, kxy], [kxy, kyy]]),
        n_loaded=int(n_loaded),
        contact_constant=kt,
        diametral_clearance=bearing.diametral_clearance,
    )


def average_radial_stiffness(
    bearing: BallBearing,
    radial_load,
    load_angle: float = GRAVITY_LOAD_ANGLE,
    n_positions: int = 16,
    method: str = "exact",
) -> np.ndarray:
    """Tangent radial stiffness (2x2, N/m) averaged over cage positions across one ball pitch.

    This is the linear bearing stiffness that modal analysis uses. A ball bearing with no load has
    zero tangent stiffness under Hertz's law (dQ/ddelta = 1.5 K delta^0.5 = 0 at delta = 0), so
    the load must be positive.

    Parameters
    ----------
    bearing : BallBearing
    radial_load : float or array_like
        N (> 0), along ``load_angle``, or a 2-vector (Fx, Fy) in N.
    load_angle : float, optional
        rad, default -pi/2 (downward).
    n_positions : int, optional
        Cage positions, equally spaced over 2 pi / Z (>= 1).
    method : {"exact", "brewe-hamrock"}

    Examples
    --------
    >>> from rotorkit import BallBearing
    >>> b = BallBearing(7.94e-3, 39.04e-3, 9, 0.52 * 7.94e-3, 0.53 * 7.94e-3)
    >>> k = average_radial_stiffness(b, 500.0)
    >>> bool(k[1, 1] > k[0, 0] > 0)    # stiffer along the load
    True
    """
    bearing = check_bearing(bearing)
    fx, fy = _load_vector(radial_load, load_angle)
    if math.hypot(fx, fy) <= 0.0:
        raise ValueError(
            "radial_load = 0 N is out of range for a linearised ball bearing; valid range: > 0 N "
            "(an unloaded Hertz contact has zero tangent stiffness)"
        )
    n = check_positive_int("n_positions", n_positions, minimum=1)
    kt = _contact_total(bearing, method)
    _check_load(bearing, kt, fx, fy, method)
    kxx, kxy, kyy, failed = _k.average_stiffness_jit(
        kt, bearing.radial_clearance, bearing.n_balls, math.cos(bearing.contact_angle),
        fx, fy, n,
    )
    if failed:
        raise RuntimeError(f"load distribution failed to converge at {failed} of {n} cage positions")
    return np.array([[kxx, kxy], [kxy, kyy]])


def radial_load_sweep(bearings, radial_loads, method: str = "exact") -> pd.DataFrame:
    """Contact constant, deflection, maximum ball load and stiffness of many bearings at many loads.

    One numba kernel evaluates every (bearing, load) pair: the exact (or Brewe-Hamrock) Hertz
    constants of both contacts, their series total, and the static load distribution under a
    downward radial load with ball 0 at the cage angle 0 (the x axis).

    Parameters
    ----------
    bearings : sequence of BallBearing
        At least one (a single bearing goes in a list).
    radial_loads : array_like
        Downward radial loads, N (each > 0).
    method : {"exact", "brewe-hamrock"}

    Returns
    -------
    pandas.DataFrame
        One row per bearing and load: ``bearing``, ``radial_load_n``, ``contact_constant``
        (N/m^1.5), ``deflection_m``, ``max_ball_load_n``, ``kyy_n_per_m``,
        ``static_load_rating_n`` (C0, N; :func:`rotorkit.bearings.capacity.static_load_rating`).

    Warns
    -----
    PlausibilityWarning
        Once, if some pairs load a bearing past its static capacity C0.
    """
    from .hertz import _check_method, effective_modulus

    exact = _check_method(method)
    if isinstance(bearings, (BallBearing, str)) or not hasattr(bearings, "__iter__"):
        raise ValueError(f"bearings must be a sequence of BallBearing (put a single one in a "
                         f"list: [bearing]); got {bearings!r}")
    bearings = [check_bearing(b, f"bearings[{i}]") for i, b in enumerate(bearings)]
    if not bearings:
        raise ValueError("bearings is empty; give at least one BallBearing")
    loads = check_finite_array("radial_loads", radial_loads, "N").ravel()
    if loads.size == 0 or np.any(loads <= 0):
        raise ValueError("radial_loads must be a non-empty array of loads > 0 N")

    def col(f):
        return np.array([f(b) for b in bearings], dtype=float)

    k_tot, defl, qmax, kyy = _k.bearing_set_sweep_jit(
        col(lambda b: b.ball_diameter), col(lambda b: b.pitch_diameter),
        np.array([b.n_balls for b in bearings], dtype=np.int64),
        col(lambda b: b.inner_groove_radius), col(lambda b: b.outer_groove_radius),
        col(lambda b: math.cos(b.contact_angle)), col(lambda b: b.radial_clearance),
        col(lambda b: effective_modulus(b.material)), loads, exact,
    )
    nb, nl = defl.shape
    rating = _check_sweep(bearings, loads, qmax, method)
    return pd.DataFrame(
        {
            "bearing": np.repeat([b.name or f"bearing {i}" for i, b in enumerate(bearings)], nl),
            "radial_load_n": np.tile(loads, nb),
            "contact_constant": np.repeat(k_tot, nl),
            "deflection_m": defl.ravel(),
            "max_ball_load_n": qmax.ravel(),
            "kyy_n_per_m": kyy.ravel(),
            "static_load_rating_n": np.repeat(rating, nl),
        }
    )


def _check_sweep(bearings, loads: np.ndarray, qmax: np.ndarray, method: str) -> np.ndarray:
    """C0 of each bearing (N); one ValueError or one warning for every (bearing, load) pair of
    :func:`radial_load_sweep` outside the model's range (:mod:`rotorkit.bearings.capacity`)."""
    lims = [contact_limits(b, method) for b in bearings]
    iso = np.array([lim.ball_load_at_iso_stress for lim in lims])[:, None]
    hertz = np.array([lim.ball_load_at_hertz_limit for lim in lims])[:, None]
    if np.any(qmax > hertz):
        i, j = np.argwhere(qmax > hertz)[0]
        check_ball_load(bearings[i], float(qmax[i, j]), f"radial_load = {loads[j]:.4g} N", method)
    over = qmax > iso
    if np.any(over):
        names = sorted({bearings[i].name or f"bearing {i}" for i in np.where(over.any(axis=1))[0]})
        warn_plausibility(
            f"{int(over.sum())} of {over.size} (bearing, load) pairs exceed the bearing's static "
            f"load rating C0 (ISO 76, 4.2 GPa contact stress): {', '.join(names[:6])}"
            f"{' ...' if len(names) > 6 else ''}; see the static_load_rating_n column",
            stacklevel=3)
    return np.array([lim.static_load_rating for lim in lims])
