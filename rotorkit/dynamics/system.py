"""The nonlinear rotor-bearing system built from an FE :class:`~rotorkit.rotor.assembly.Rotor` (SI units).

:class:`RotorBearingSystem` takes a rotor (flexible, or its ``rotor.rigid()`` variant), keeps its
lateral freedoms (bending ux, uy, rx, ry of every node and the housings' x, y; the spin is
prescribed or driven by a torque, :mod:`rotorkit.dynamics.drive`; the torsional freedoms with
``torsion=True``; axial motion is left out) and replaces every
:class:`~rotorkit.rotor.elements.BallBearingSupport` by the nonlinear ball-race contact model of
:mod:`rotorkit._kernels.contact` acting between the shaft node (inner ring) and the housing mass
(outer ring) or ground. :class:`~rotorkit.rotor.elements.LinearBearing` s, bushings, belts and
housing springs stay linear, so any mix of linear and nonlinear supports works; ``linear=`` keeps
chosen ball bearings linearised. Gravity acts along -y; unbalances rotate with the shaft.

The parts, each in a module of its own:

* the nonlinear bearings (:class:`~rotorkit.dynamics.bearing_table.NonlinearBearing`, the
  resolution of the per-bearing options and the packed tables of the kernels):
  :mod:`rotorkit.dynamics.bearing_table`;
* the matrices of the equations of motion: :mod:`rotorkit.dynamics.matrices`;
* the Craig-Bampton reduction (:meth:`RotorBearingSystem.reduce`):
  :mod:`rotorkit.dynamics.craig_bampton`;
* the static equilibrium with the nonlinear contacts: :mod:`rotorkit.dynamics.equilibrium`.

A system is immutable: its attributes cannot be set, its arrays are read-only, and
:meth:`~RotorBearingSystem.reduce`, :meth:`~RotorBearingSystem.with_defects` and
:meth:`~RotorBearingSystem.with_static_load` return new systems.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, replace
from typing import TYPE_CHECKING

import numpy as np

from .._kernels.contact import contact_energy_jit
from .._kernels.layout import unpack_bearing_tables, unpack_unbalances
from .._kernels.newmark import contact_all_centrifugal_jit, geometry_all_jit
from .._validation import (
    check_bool,
    check_finite,
    check_finite_array,
    check_positive,
    check_positive_int,
)
from .bearing_table import (
    NonlinearBearing,
    max_balls,
    pack_bearings,
    resolve_bearings,
    with_defect_tables,
)
from .checks import check_state_vector
from .craig_bampton import craig_bampton_basis
from .equilibrium import static_equilibrium
from .matrices import SystemMatrices, assemble_matrices
from .slip import CageSlip

if TYPE_CHECKING:
    from ..rotor.assembly import Rotor

__all__ = ["NonlinearBearing", "RotorBearingSystem", "SystemParts"]


@dataclass(frozen=True, eq=False)
class SystemParts:
    """Everything a :class:`RotorBearingSystem` is made of (see its attributes)."""

    rotor: Rotor
    bearings: tuple[NonlinearBearing, ...]
    matrices: SystemMatrices
    labels_physical: tuple[str, ...]
    unbalance: np.ndarray
    reduction: str = "none"
    reduction_info: Mapping = field(default_factory=dict)

    def __post_init__(self) -> None:
        unbalance = np.array(self.unbalance, dtype=float)
        unbalance.setflags(write=False)
        object.__setattr__(self, "unbalance", unbalance)
        object.__setattr__(self, "reduction_info", dict(self.reduction_info))

    def __reduce__(self):
        return (SystemParts, tuple(getattr(self, f.name) for f in fields(self)))


class RotorBearingSystem:
    """A rotor on nonlinear ball bearings, ready for :func:`rotorkit.dynamics.simulation.simulate`.

    Parameters
    ----------
    rotor : Rotor
        The FE rotor (flexible) or ``rotor.rigid()``.
    defects : mapping of int to list, or list, optional
        Defects (:class:`~rotorkit.bearings.defects.Defect`,
        :class:`~rotorkit.bearings.defects.Waviness`, :class:`~rotorkit.bearings.spall.Spall`: a
        race spall whose ball path the contact kernel follows exactly) per bearing index in
        ``rotor.bearings``; a plain list (or one defect) goes to the first ball bearing.
    contact_damping : float or mapping, optional
        Viscous damping of each loaded contact, N s/m (>= 0). Default: each support's
        ``damping``.
    slip : float or CageSlip, optional
        Cage slip: a mean slip fraction in [0, 1) (the cage turns at (1 - slip) x its no-slip
        speed), or a :class:`~rotorkit.dynamics.slip.CageSlip` with a seeded random fluctuation
        as well (measured: 1-2 %, Randall & Antoni 2011). Default 0 (no-slip kinematics).
    cage_angle : float, optional
        Angle of ball 0 at t = 0, rad. Default 0.
    linear : iterable of int, optional
        Indices of ball-bearing supports to keep linearised (as in the FE rotor).
    fidelity : {"massless", "ball-set"} or mapping of int to str, optional
        Per bearing. "massless" (default): the quasi-static massless-ball model (Sopanen &
        Mikkola 2003; Harsha 2005). "ball-set": the ball set is a body of its own, as in the
        seed's multibody model (balls joined by a rigid cage, planar motion): two freedoms
        ``s{j}.x``, ``s{j}.y`` with the mass of the balls (+ ``cage_mass``), an inner contact set
        (shaft - ball set, ``contact_stiffness(b).inner``) and an outer one (ball set - housing,
        ``.outer``), each with half the radial play. Outer-race defects act on the outer
        contacts, inner-race defects on the inner ones, a ball defect on both. The ball set's
        own frequency on its contacts is high (kHz to tens of kHz): the step check asks for a
        correspondingly finer step. The rigid set cannot carry the balls' centrifugal force to
        the outer race (it cancels inside the set): use ``centrifugal`` with the massless model.
    centrifugal : bool, optional
        Massless-ball bearings: include each ball's centrifugal force
        ``m_b (d_m/2) omega_cage^2``, which presses the balls on the outer race (outer contact
        load Q_i + F_c, widened effective play; :mod:`rotorkit._kernels.contact`). It matters at
        high speed (a 6205 ball: 0.07 N at 1000 rpm, 7 N at 10 000 rpm). Default False. The
        static equilibrium that starts a simulation is the one at rest.
    cage_mass : float, optional
        Cage mass added to a ball set, kg (>= 0). Default 0.
    torsion : bool, optional
        Keep the rotor's torsional freedoms (rz), held by the belt's torsional stiffness and
        loaded by the spin-up (:mod:`rotorkit.dynamics.matrices`): a run-up then twists the
        shaft and passes its torsional resonances (outputs "n3.rz", ...). Default False (the
        lateral freedoms only). Needs a :class:`~rotorkit.rotor.elements.Belt` (or another
        torsional spring).

    Attributes
    ----------
    rotor : Rotor
    bearings : tuple of NonlinearBearing
        One per contact set (two for a ball set: its inner, then its outer contacts).
    M, C, G, K, K_acc, B, phys, f_gravity, E_unbalance : ndarray
        The matrices of :class:`~rotorkit.dynamics.matrices.SystemMatrices` (read-only).
    labels_physical : tuple of str
        Labels of the rows of ``phys``.
    unbalance : ndarray
        The unbalance table (:mod:`rotorkit._kernels.layout`).
    reduction : str
        "none" or "craig-bampton"; ``reduction_info`` describes the latter.

    Examples
    --------
    >>> from rotorkit.rotor.shaft import Shaft, ShaftSection
    >>> from rotorkit.rotor.elements import BallBearingSupport, Disc
    >>> from rotorkit.bearings.geometry import BallBearing
    >>> from rotorkit.rotor.assembly import Rotor
    >>> b = BallBearing.from_catalog("6205")
    >>> rotor = Rotor(Shaft([ShaftSection(0.4, 0.025, n_elements=4)]),
    ...               discs=[Disc.from_geometry(0.2, 0.1, 0.02)],
    ...               bearings=[BallBearingSupport(0.0, b), BallBearingSupport(0.4, b)])
    >>> sys = RotorBearingSystem(rotor.rigid())
    >>> sys.n_dof, len(sys.bearings)
    (4, 2)
    """

    __slots__ = ("_parts",)

    def __init__(self, rotor, defects=None, *, contact_damping=None, slip: float | CageSlip = 0.0,
                 cage_angle: float = 0.0, linear: Iterable[int] = (), fidelity="massless",
                 cage_mass: float = 0.0, centrifugal: bool = False, torsion: bool = False):
        bearings = resolve_bearings(
            rotor, defects, contact_damping=contact_damping, slip=slip, cage_angle=cage_angle,
            linear=linear, fidelity=fidelity, cage_mass=cage_mass, centrifugal=centrifugal)
        matrices, labels, unbalance = assemble_matrices(rotor, bearings, float(cage_mass),
                                                        check_bool("torsion", torsion))
        object.__setattr__(self, "_parts", SystemParts(rotor, bearings, matrices, labels,
                                                       unbalance))

    @classmethod
    def from_parts(cls, parts: SystemParts) -> RotorBearingSystem:
        """The system made of ``parts`` (the constructor of derived systems)."""
        if not isinstance(parts, SystemParts):
            raise ValueError(f"parts must be a SystemParts; got {parts!r}")
        system = cls.__new__(cls)
        object.__setattr__(system, "_parts", parts)
        return system

    def _derived(self, **changes) -> RotorBearingSystem:
        return type(self).from_parts(replace(self._parts, **changes))

    def __setattr__(self, name, value):
        raise AttributeError(
            f"RotorBearingSystem is immutable: cannot set {name!r}; derive a changed system with "
            "reduce(), with_defects() or with_static_load()")

    def __delattr__(self, name):
        raise AttributeError(f"RotorBearingSystem is immutable: cannot delete {name!r}")

    def __reduce__(self):
        return (type(self).from_parts, (self._parts,))

    # ------------------------------------------------------------------ attributes
    @property
    def parts(self) -> SystemParts:
        """Everything the system is made of."""
        return self._parts

    @property
    def rotor(self):
        """The FE rotor."""
        return self._parts.rotor

    @property
    def bearings(self) -> tuple[NonlinearBearing, ...]:
        """The nonlinear contact sets."""
        return self._parts.bearings

    @property
    def matrices(self) -> SystemMatrices:
        """The matrices of the equations of motion."""
        return self._parts.matrices

    @property
    def M(self) -> np.ndarray:
        """Mass matrix."""
        return self._parts.matrices.M

    @property
    def C(self) -> np.ndarray:
        """Damping matrix."""
        return self._parts.matrices.C

    @property
    def G(self) -> np.ndarray:
        """Gyroscopic matrix (force ``Omega G q'``)."""
        return self._parts.matrices.G

    @property
    def K(self) -> np.ndarray:
        """Stiffness matrix."""
        return self._parts.matrices.K

    @property
    def K_acc(self) -> np.ndarray:
        """Angular-acceleration matrix (force ``Omega_dot K_acc q``)."""
        return self._parts.matrices.K_acc

    @property
    def B(self) -> np.ndarray:
        """Relative ring displacements of the contact sets: ``B @ q``."""
        return self._parts.matrices.B

    @property
    def phys(self) -> np.ndarray:
        """Physical lateral response: ``phys @ q``."""
        return self._parts.matrices.phys

    @property
    def f_gravity(self) -> np.ndarray:
        """Constant load (gravity and any static load), N."""
        return self._parts.matrices.f_gravity

    @property
    def E_unbalance(self) -> np.ndarray:
        """Where the unbalance forces act."""
        return self._parts.matrices.E_unbalance

    @property
    def labels_physical(self) -> tuple[str, ...]:
        """Labels of the physical freedoms (rows of ``phys``)."""
        return self._parts.labels_physical

    @property
    def unbalance(self) -> np.ndarray:
        """The unbalance table (m e in kg m, phase in rad; :mod:`rotorkit._kernels.layout`)."""
        return self._parts.unbalance

    @property
    def reduction(self) -> str:
        """"none" or "craig-bampton"."""
        return self._parts.reduction

    @property
    def reduction_info(self) -> dict:
        """A description of the reduction (a copy)."""
        return dict(self._parts.reduction_info)

    @property
    def n_dof(self) -> int:
        """Number of generalized coordinates."""
        return self._parts.matrices.n_dof

    @property
    def is_reduced(self) -> bool:
        """True for a Craig-Bampton reduced system."""
        return self.reduction != "none"

    # ------------------------------------------------------------------ outputs
    def output_labels(self) -> tuple[str, ...]:
        """Physical lateral freedoms available as outputs ("n3.ux", "h0.y", ...)."""
        lab = np.array(self.labels_physical)
        keep = np.abs(self.phys).sum(axis=1) > 0
        return tuple(lab[keep])

    def default_outputs(self) -> tuple[str, ...]:
        """Housing x, y of every housing, else the bearing nodes' ux, uy."""
        labels = [x for x in self.labels_physical if x.startswith("h")]
        if not labels:
            for b in self.rotor.bearings:
                i = self.rotor.node_at(b.position)
                labels += [f"n{i}.ux", f"n{i}.uy"]
        return tuple(labels)

    def output_matrix(self, labels, name: str = "outputs") -> np.ndarray:
        """Rows mapping the generalized coordinates to the physical freedoms ``labels`` (the
        argument ``name`` of the caller, for the messages)."""
        idx = []
        allowed = set(self.output_labels())
        for lab in labels:
            if not isinstance(lab, str) or lab not in allowed:
                raise ValueError(
                    f"{name}: output {lab!r} is not a lateral freedom of the model; valid: e.g. "
                    f"{', '.join(sorted(allowed)[:6])} ..."
                )
            idx.append(self.labels_physical.index(lab))
        return np.ascontiguousarray(self.phys[idx])

    def bearing_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The integer bearing table, the float bearing table and the defect table of the
        kernels (layout: :mod:`rotorkit._kernels.layout`)."""
        return pack_bearings(self.bearings)

    # ------------------------------------------------------------------ forces and energy
    def contact_forces(self, q: np.ndarray, v: np.ndarray | None = None, theta: float = 0.0,
                       omega: float = 0.0):
        """Bearing forces on the inner rings (2 n_b, N), their Jacobians dF/dr (N/m) and
        dF/dr_dot (N s/m) (2 n_b x 2 n_b) and ball loads (n_b, Z_max) at state (q, v) and rotor
        angle ``theta`` (rad), speed ``omega`` (rad/s)."""
        m = self.B.shape[0]
        q = check_state_vector("q", q, self.n_dof, "m or rad")
        r = self.B @ q
        rd = np.zeros(m) if v is None else self.B @ check_state_vector("v", v, self.n_dof,
                                                                          "m/s or rad/s")
        theta = check_finite("theta", theta, "rad")
        omega = check_finite("omega", omega, "rad/s")
        bi, bf, table = self.bearing_arrays()
        zmax = max_balls(self.bearings)
        f = np.zeros(m)
        jk = np.zeros((m, m))
        jc = np.zeros((m, m))
        loads = np.zeros((max(len(bi), 1), zmax))
        if m:
            cphi = np.zeros_like(loads)
            sphi = np.zeros_like(loads)
            hdef = np.zeros_like(loads)
            geometry_all_jit(float(theta), np.zeros(len(bi)), bi, bf, table, cphi, sphi, hdef)
            contact_all_centrifugal_jit(np.ascontiguousarray(r), np.ascontiguousarray(rd),
                                        float(omega), bi, bf, cphi, sphi, hdef, f, jk, jc, loads,
                                        np.empty(10))
        return f, jk, jc, loads

    def energy(self, q: np.ndarray, v: np.ndarray, theta: float = 0.0) -> float:
        """Kinetic + linear elastic + Hertz contact energy, J (for energy-balance checks)."""
        q = check_state_vector("q", q, self.n_dof, "m or rad")
        v = check_state_vector("v", v, self.n_dof, "m/s or rad/s")
        theta = check_finite("theta", theta, "rad")
        e = 0.5 * v @ self.M @ v + 0.5 * q @ (0.5 * (self.K + self.K.T)) @ q
        r = self.B @ q
        bi, bf, table = self.bearing_arrays()
        for j, c in enumerate(unpack_bearing_tables(bi, bf)):
            e += contact_energy_jit(
                float(r[2 * j]), float(r[2 * j + 1]), c["cage_ratio"] * theta + c["cage_angle"],
                float(theta), c["spin_ratio"] * theta, c["n_balls"], c["k_contact"],
                c["radial_play"], c["cos_alpha"], table, c["first_defect"], c["last_defect"],
            )
        return float(e)

    def static_equilibrium(self, theta: float = 0.0, max_iter: int = 200) -> np.ndarray:
        """Generalized displacement under gravity with the nonlinear contacts (Newton, m/rad);
        see :func:`rotorkit.dynamics.equilibrium.static_equilibrium`."""
        return static_equilibrium(self, check_finite("theta", theta, "rad"),
                                  check_positive_int("max_iter", max_iter, minimum=1))

    # ------------------------------------------------------------------ derived systems
    def boundary_dofs(self) -> np.ndarray:
        """Generalized coordinates the bearings act on (kept physical by :meth:`reduce`)."""
        return np.where(np.abs(self.B).sum(axis=0) > 0)[0]

    def reduce(self, max_frequency: float = 10e3, n_modes: int | None = None,
               static_correction: bool = True) -> RotorBearingSystem:
        """A Craig-Bampton reduced copy (bearing and housing freedoms physical;
        :mod:`rotorkit.dynamics.craig_bampton`).

        Parameters
        ----------
        max_frequency : float, optional
            Keep the fixed-interface modes up to this frequency, Hz (> 0). Default 10 kHz.
        n_modes : int, optional
            Keep exactly this many fixed-interface modes instead.
        static_correction : bool, optional
            Add residual-flexibility vectors for gravity and the unbalance loads (the static
            part of the discarded modes). Default True. The constraint modes are always kept.
        """
        if self.is_reduced:
            raise ValueError("the system is already reduced")
        if self.rotor.is_rigid:
            raise ValueError("a rigid rotor has nothing to reduce; use it as it is")
        fmax = check_positive("max_frequency", max_frequency, "Hz")
        if n_modes is not None:
            n_modes = check_positive_int("n_modes", n_modes, minimum=0)
        static_correction = check_bool("static_correction", static_correction)
        basis, info = craig_bampton_basis(self.matrices, self.boundary_dofs(), fmax, n_modes,
                                          static_correction)
        return self._derived(matrices=self.matrices.projected(basis), reduction="craig-bampton",
                             reduction_info=info)

    def with_defects(self, defects) -> RotorBearingSystem:
        """A copy with other defects (the mapping rules of the constructor)."""
        return self._derived(bearings=with_defect_tables(self.bearings, defects))

    def with_static_load(self, dofs, force) -> RotorBearingSystem:
        """A copy with a constant force added to the gravity load.

        Parameters
        ----------
        dofs : sequence of str
            Physical freedoms the force acts on (:meth:`output_labels`, e.g. ``["n5.ux", "n5.uy"]``).
        force : array_like
            The force on each of them, N (or N m on a rotation), finite.
        """
        if isinstance(dofs, str):
            dofs = [dofs]
        rows = self.output_matrix(list(dofs), "dofs")
        f = check_finite_array("force", force, "N")
        if f.shape != (rows.shape[0],):
            raise ValueError(f"force has shape {f.shape}; valid: ({rows.shape[0]},), one per freedom")
        return self._derived(matrices=replace(self.matrices, f_gravity=self.f_gravity + rows.T @ f))

    # ------------------------------------------------------------------ description
    def describe(self) -> dict:
        """A JSON-friendly description of the model (stored with results)."""
        return {
            "rotor": repr(self.rotor),
            "n_dof": self.n_dof,
            "reduction": self.reduction,
            "reduction_info": self.reduction_info,
            "gravity": self.rotor.gravity,
            "unbalance_kg_m": unpack_unbalances(self.unbalance)[0].tolist(),
            "bearings": [
                {
                    "index": b.index, "contact": b.contact, "name": b.bearing.name,
                    "position_m": b.support.position,
                    "n_balls": b.bearing.n_balls,
                    "diametral_clearance_m": b.bearing.diametral_clearance,
                    "k_contact_N_m1.5": b.k_contact, "contact_damping_N_s_m": b.damping,
                    "slip": b.slip, "slip_std": b.cage_slip.std,
                    "slip_correlation_pitches": b.cage_slip.correlation,
                    "slip_seed": b.cage_slip.seed,
                    "centrifugal": b.centrifugal, "defects": b.defects.tolist(),
                }
                for b in self.bearings
            ],
        }

    def __repr__(self) -> str:
        return (f"RotorBearingSystem({self.rotor!r}, n_dof={self.n_dof}, "
                f"nonlinear bearings={len(self.bearings)}, reduction={self.reduction!r})")
