"""The nonlinear bearings of a rotor-bearing system: their resolved parameters and the packed
tables the kernels read (SI units).

:func:`resolve_bearings` turns the per-bearing options of
:class:`~rotorkit.dynamics.system.RotorBearingSystem` (defects, contact damping, slip, cage angle,
linearised bearings, fidelity, cage mass, centrifugal force) into one :class:`NonlinearBearing`
per contact set: one for a massless-ball bearing, two (the inner and the outer contacts) for a
ball set with mass. :func:`pack_bearings` packs them into the bearing and defect tables of
:mod:`rotorkit._kernels.layout`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, replace

import numpy as np

from .._kernels.layout import (
    DEFECT_RACE,
    N_DEFECT_COLUMNS,
    RACE_BALL,
    RACE_INNER,
    RACE_OUTER,
    bearing_row,
    pack_bearing_tables,
)
from .._validation import check_bool, check_finite, check_in_range, check_nonnegative
from ..bearings.defects import defect_table
from ..bearings.hertz import contact_stiffness
from ..rotor.assembly import Rotor
from ..rotor.elements import BallBearingSupport
from .checks import check_index
from .slip import CageSlip

__all__ = [
    "FIDELITIES",
    "NonlinearBearing",
    "contact_defects",
    "defects_by_bearing",
    "max_balls",
    "nonlinear_ball_bearings",
    "pack_bearings",
    "resolve_bearings",
    "with_defect_tables",
]

#: The bearing models of a system.
FIDELITIES = ("massless", "ball-set")

#: Races whose defects each contact set of a ball set with mass feels.
_CONTACT_RACES = {"inner": (RACE_INNER, RACE_BALL), "outer": (RACE_OUTER, RACE_BALL)}


@dataclass(frozen=True)
class NonlinearBearing:
    """One nonlinear ball bearing of a system (resolved parameters, SI).

    Attributes
    ----------
    index : int
        Index in ``rotor.bearings``.
    support : BallBearingSupport
    k_contact : float
        Series Hertz constant, N/m^1.5.
    damping : float
        Viscous damping of each loaded contact, N s/m.
    slip : float
        Cage slip fraction (0: no slip), the cage turns at (1 - slip) x the no-slip speed.
    cage_angle : float
        Angle of ball 0 at t = 0, rad.
    defects : ndarray
        The defect table (:mod:`rotorkit._kernels.layout`), read-only.
    damping_ramp : float
        Approach over which the contact damping sets in, m (see :mod:`rotorkit._kernels.contact`).
    contact : {"total", "inner", "outer"}
        "total": the massless-ball model (inner and outer Hertz contacts in series, between the
        rings); "inner" / "outer": the inner-ring / outer-ring contacts of a ball set with mass.
    centrifugal : bool
        Massless model only: the balls' centrifugal force ``m_b (d_m/2) omega_cage^2`` loads
        the outer contacts (:mod:`rotorkit._kernels.contact`).
    cage_slip : CageSlip
        The slip: its mean is ``slip``; a random fluctuation, if any, moves the cage angle
        (:mod:`rotorkit.dynamics.slip`; both contact sets of a ball set share one cage).
    """

    index: int
    support: BallBearingSupport
    k_contact: float
    damping: float
    slip: float
    cage_angle: float
    defects: np.ndarray = field(repr=False)
    damping_ramp: float = 1e-7
    contact: str = "total"
    centrifugal: bool = False
    cage_slip: CageSlip = field(default_factory=CageSlip)

    def __post_init__(self) -> None:
        table = np.array(self.defects, dtype=float).reshape(-1, N_DEFECT_COLUMNS)
        table.setflags(write=False)
        object.__setattr__(self, "defects", table)

    def __reduce__(self):
        return (NonlinearBearing, tuple(getattr(self, f.name) for f in fields(self)))

    @property
    def centrifugal_coefficient(self) -> float:
        """``m_b d_m / 2`` in kg m (the ball centrifugal force per cage speed squared), 0 without
        the option."""
        if not self.centrifugal:
            return 0.0
        return self.bearing.ball_mass * 0.5 * self.bearing.pitch_diameter

    @property
    def radial_play(self) -> float:
        """Radial play of this contact set, m: the bearing's radial clearance P_d/2 for the
        massless model, half of it (P_d/4) for each of the inner and outer contacts of a ball
        set with mass."""
        play = self.bearing.radial_clearance
        return play if self.contact == "total" else 0.5 * play

    @property
    def bearing(self):
        """The :class:`~rotorkit.bearings.geometry.BallBearing`."""
        return self.support.bearing

    @property
    def cage_ratio(self) -> float:
        """Cage angle per shaft angle (outer ring fixed): (1 - gamma)/2 (1 - slip)."""
        return 0.5 * (1.0 - self.bearing.gamma) * (1.0 - self.slip)

    @property
    def spin_ratio(self) -> float:
        """Ball spin angle (relative to the cage) per shaft angle: d_m/(2D) (1 - gamma^2)."""
        b = self.bearing
        return b.pitch_diameter / (2.0 * b.ball_diameter) * (1.0 - b.gamma**2)

    @property
    def stiffness_factor(self) -> float:
        """Factor on the support's linearised stiffness for this contact set: 1 for the
        massless model, 2 for each of the two contact sets of a ball set (in series they make
        the bearing's stiffness)."""
        return 1.0 if self.contact == "total" else 2.0


def nonlinear_ball_bearings(rotor, linear: Iterable[int] = ()) -> list[int]:
    """Indices in ``rotor.bearings`` of the ball-bearing supports not kept linear (``linear``:
    indices of ball-bearing supports, checked)."""
    ball = [i for i, b in enumerate(rotor.bearings) if isinstance(b, BallBearingSupport)]
    if isinstance(linear, (str, bytes)) or not isinstance(linear, Iterable):
        raise ValueError(f"linear must be an iterable of bearing indices; got {linear!r}")
    keep = {check_index("linear", i, ball) for i in linear}
    return [i for i in ball if i not in keep]


def defects_by_bearing(defects, ball_idx: list[int]) -> dict[int, list]:
    """Defects per bearing index: a mapping is checked against ``ball_idx`` (the nonlinear ball
    bearings), a plain list (or a single defect) goes to the first of them; None is no defect."""
    if defects is None:
        return {}
    if not isinstance(defects, (Mapping, list, tuple)):
        defects = [defects]  # a single defect; defect_table checks its type
    if isinstance(defects, (list, tuple)):
        if not ball_idx:
            raise ValueError("defects were given but the rotor has no nonlinear ball bearing")
        defects = {ball_idx[0]: list(defects)}
    out = {}
    for key, value in defects.items():
        if key not in ball_idx or isinstance(key, bool):
            raise ValueError(
                f"defects given for bearing {key!r}, which is not a nonlinear ball bearing; "
                f"valid indices: {ball_idx}"
            )
        out[key] = list(value) if isinstance(value, (list, tuple)) else [value]
    return out


def _per_bearing(name: str, value, rotor) -> list:
    """``value`` for every support of ``rotor``: a mapping (its keys checked against the
    ball-bearing supports) or one value for all."""
    nb = len(rotor.bearings)
    if isinstance(value, Mapping):
        ball = [i for i, b in enumerate(rotor.bearings) if isinstance(b, BallBearingSupport)]
        for key in value:
            check_index(f"{name} key", key, ball)
        return [value.get(i) for i in range(nb)]
    return [value] * nb


def contact_defects(table: np.ndarray, contact: str) -> np.ndarray:
    """The rows of a bearing's defect table that the contact set ``contact`` feels: all of them
    for the massless model; for a ball set the inner (outer) contacts feel the inner-race
    (outer-race) defects and both feel a ball defect."""
    if contact == "total":
        return table
    if not len(table):
        return table
    race = table[:, DEFECT_RACE]
    return np.ascontiguousarray(table[np.isin(race, _CONTACT_RACES[contact])])


def resolve_bearings(rotor, defects=None, *, contact_damping=None, slip: float = 0.0,
                     cage_angle: float = 0.0, linear: Iterable[int] = (), fidelity="massless",
                     cage_mass: float = 0.0, centrifugal: bool = False
                     ) -> tuple[NonlinearBearing, ...]:
    """The contact sets of ``rotor``'s nonlinear ball bearings, in the order of
    ``rotor.bearings`` (a ball set's inner contacts before its outer ones); the options as in
    :class:`~rotorkit.dynamics.system.RotorBearingSystem`, each checked (ValueError)."""
    if not isinstance(rotor, Rotor):
        raise ValueError(
            f"rotor must be a rotorkit Rotor (or rotor.rigid()); got {rotor!r} of type "
            f"{type(rotor).__name__}")
    ball_idx = nonlinear_ball_bearings(rotor, linear)
    defects = defects_by_bearing(defects, ball_idx)
    if not isinstance(slip, CageSlip):
        slip = CageSlip(mean=check_in_range("slip", slip, "(slip fraction)", 0.0, 1.0,
                                            high_inclusive=False))
    cage_slip, slip = slip, slip.mean
    cage = check_finite("cage_angle", cage_angle, "rad")
    centrifugal = check_bool("centrifugal", centrifugal)
    cd = _per_bearing("contact_damping", contact_damping, rotor)
    fid = _per_bearing("fidelity", fidelity, rotor)
    check_nonnegative("cage_mass", cage_mass, "kg")
    out = []
    for i in ball_idx:
        sup = rotor.bearings[i]
        damp = sup.damping if cd[i] is None else check_nonnegative(
            "contact_damping", cd[i], "N s/m")
        table = defect_table(defects.get(i, ()), sup.bearing)
        kind = fid[i] if fid[i] is not None else "massless"
        if kind not in FIDELITIES:
            raise ValueError(f"fidelity = {kind!r} is not one of {FIDELITIES}")
        if kind == "massless":
            out.append(NonlinearBearing(
                i, sup, float(contact_stiffness(sup.bearing).total), float(damp), slip, cage,
                table, centrifugal=bool(centrifugal), cage_slip=cage_slip))
            continue
        if centrifugal:
            raise ValueError(
                f"centrifugal = True needs the massless-ball model; bearing {i} has fidelity "
                "'ball-set', whose rigid set cancels the balls' centrifugal forces inside it")
        # ball set with mass: inner contacts shaft - set, outer contacts set - housing
        ks = contact_stiffness(sup.bearing)
        for contact, k in (("inner", ks.inner), ("outer", ks.outer)):
            out.append(NonlinearBearing(i, sup, float(k), float(damp), slip, cage,
                                        contact_defects(table, contact), contact=contact,
                                        cage_slip=cage_slip))
    return tuple(out)


def with_defect_tables(bearings: tuple[NonlinearBearing, ...], defects
                       ) -> tuple[NonlinearBearing, ...]:
    """The contact sets ``bearings`` with other defects (the mapping rules of
    :func:`defects_by_bearing`; each contact set keeps the rows it feels)."""
    ball_idx = list(dict.fromkeys(b.index for b in bearings))
    defects = defects_by_bearing(defects, ball_idx)
    return tuple(
        replace(b, defects=contact_defects(defect_table(defects.get(b.index, ()), b.bearing),
                                           b.contact))
        for b in bearings
    )


def max_balls(bearings: tuple[NonlinearBearing, ...]) -> int:
    """The largest number of balls of ``bearings`` (1 without any): the width of the kernels'
    per-ball arrays."""
    return max((b.bearing.n_balls for b in bearings), default=1)


def pack_bearings(bearings: tuple[NonlinearBearing, ...]
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The integer bearing table, float bearing table and defect table of ``bearings`` (the
    layout of :mod:`rotorkit._kernels.layout`)."""
    rows = []
    for b in bearings:
        g = b.bearing
        k_in, k_out = 0.0, 0.0
        if b.centrifugal:
            ks = contact_stiffness(g)
            k_in, k_out = ks.inner, ks.outer
        rows.append(bearing_row(
            n_balls=g.n_balls, k_contact=b.k_contact, radial_play=b.radial_play,
            cos_alpha=math.cos(g.contact_angle), damping=b.damping, cage_ratio=b.cage_ratio,
            cage_angle=b.cage_angle, spin_ratio=b.spin_ratio, damping_ramp=b.damping_ramp,
            k_inner=k_in, k_outer=k_out, centrifugal_coefficient=b.centrifugal_coefficient))
    return pack_bearing_tables(rows, [b.defects for b in bearings])
