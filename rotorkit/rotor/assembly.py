"""The finite-element rotor: shaft + discs + supports, assembled into M, C, G, K and K_acc.

Equations of motion (SI units, generalized coordinates q)::

    M q'' + (C + Omega G) q' + (K + Omega K_omega + Omega_dot K_acc) q = f(t)

with the spin speed Omega (rad/s) about +z and its rate Omega_dot (rad/s^2). ``G`` is
skew-symmetric (shaft elements: Nelson 1980; discs: Friswell et al. 2010 ch. 5) and ``K_acc``
is the constant matrix A of the gyroscopic kinetic energy ``Omega q'^T A q`` (``G = A - A^T``),
see :mod:`rotorkit.rotor.shaft`. ``C`` holds the shaft's internal (material) damping with the
supports' damping and ``K_omega`` the circulatory stiffness that rotating damping adds (zero
without it; :class:`~rotorkit.rotor.shaft.Shaft`). The torque that spins the rotor up
(``I_p Omega_dot`` on rz) is a force term of the integrator, not part of these matrices.

Note on ``K_acc``: it follows from the small-angle kinetic energy ``I_p Omega rx' ry`` (the
rotation sequence rx, then ry, then the spin angle whose rate is Omega; Lalanne & Ferraris,
*Rotordynamics Prediction in Engineering*, 1998, ch. 2; Nelson 1980), so for a disc it has the
single entry ``K_acc[rx, ry] = +I_p``. The other sequence (ry first) puts ``-I_p`` at
``[ry, rx]`` instead (ROSS's ``Kdt`` has its single entry there); the two differ by the lateral
components of the driving torque along the tilted spin axis, a term of order
``I_p Omega_dot * tilt`` that is small in run-ups. ``G`` is the same in both.

For the flexible rotor q holds the six freedoms (ux, uy, uz, rx, ry, rz) of every shaft node
followed by (x, y) of every housing. :meth:`Rotor.rigid` gives the same machine with a rigid
shaft: q = T q_r with q_r = (X, Y, Z, RX, RY, RZ) of the shaft's rigid-body motion about z = 0,
followed by the housing freedoms (a constraint transformation, one code path for both models).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .._validation import check_finite_array, check_nonnegative, check_on_shaft, check_positive_int
from .elements import BallBearingSupport, Belt, Bushing, Disc, LinearBearing, PointMass, Unbalance
from .shaft import DOF_NAMES, Shaft, plane_shape_functions

__all__ = ["GRAVITY", "Rotor", "RotorMatrices", "StaticDeflection"]

#: Standard gravity, m/s^2.
GRAVITY: float = 9.80665

_ELEMENT_TYPES = (Disc, Unbalance, PointMass, LinearBearing, BallBearingSupport, Bushing, Belt)


@dataclass(frozen=True)
class RotorMatrices:
    """The assembled rotor, in generalized coordinates q (SI units).

    Attributes
    ----------
    M : ndarray
        Mass matrix, symmetric positive definite.
    C : ndarray
        Damping matrix of the supports (not symmetric if cross-coupled) and of the shaft's
        material (internal damping, :class:`~rotorkit.rotor.shaft.ShaftSection`).
    G : ndarray
        Gyroscopic matrix, skew-symmetric; force term ``Omega * G @ q'`` (Omega in rad/s).
    K : ndarray
        Stiffness matrix (not symmetric if a support is cross-coupled).
    K_acc : ndarray
        Angular-acceleration matrix; force term ``Omega_dot * K_acc @ q`` (rad/s^2).
    K_shaft : ndarray
        The shaft elements' share of K (for strain-energy fractions).
    T : ndarray
        Expansion to the physical freedoms: ``q_phys = T @ q`` (identity for a flexible rotor).
    dof_labels : tuple of str
        Label of each physical freedom: ``"n{i}.ux"`` ... ``"n{i}.rz"`` for shaft node i,
        ``"h{j}.x"``, ``"h{j}.y"`` for housing j.
    nodes : ndarray
        Shaft node positions z, m.
    lateral : ndarray of bool
        Which generalized coordinates are lateral (bending / housing) freedoms.
    mass_groups : dict of str to ndarray
        Generalized mass matrix of each group of physical freedoms ("x": ux, ry and housing x;
        "y": uy, rx and housing y; "axial": uz; "torsion": rz); they add up to M.
    rigid_basis : ndarray
        Columns spanning the rigid-body motions of the shaft (with the housings free) in
        generalized coordinates; the zero-stiffness modes of K lie in this space.
    K_omega : ndarray
        The circulatory stiffness of the shaft's internal damping per unit spin speed: the
        stiffness is ``K + Omega K_omega`` (skew in each (x, y) pair; zero without internal
        damping; :class:`~rotorkit.rotor.shaft.Shaft`).
    """

    M: np.ndarray
    C: np.ndarray
    G: np.ndarray
    K: np.ndarray
    K_acc: np.ndarray
    K_shaft: np.ndarray
    T: np.ndarray
    dof_labels: tuple[str, ...]
    nodes: np.ndarray
    lateral: np.ndarray
    mass_groups: dict = field(repr=False)
    rigid_basis: np.ndarray = field(repr=False, default=None)
    K_omega: np.ndarray = field(repr=False, default=None)

    def __post_init__(self) -> None:
        if self.K_omega is None:
            object.__setattr__(self, "K_omega", np.zeros_like(self.K))

    @property
    def n_dof(self) -> int:
        """Number of generalized coordinates."""
        return self.M.shape[0]

    def rows(self, dof: str) -> np.ndarray:
        """Physical row indices of freedom ``dof`` (one of ux ... rz) at every shaft node."""
        k = DOF_NAMES.index(dof)
        return 6 * np.arange(len(self.nodes)) + k


@dataclass(frozen=True)
class StaticDeflection:
    """Static deflection of a rotor under gravity.

    Attributes
    ----------
    nodes : ndarray
        Shaft node positions, m.
    ux, uy, rx, ry : ndarray
        Node displacements (m) and rotations (rad).
    q : ndarray
        Physical displacement vector (all freedoms), SI.
    bearing_forces : ndarray
        (n_bearings, 2) force (Fx, Fy) each bearing carries from the shaft, N.
    rotor : Rotor
        The rotor that was solved (for plots that interpolate between nodes).
    """

    nodes: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    rx: np.ndarray
    ry: np.ndarray
    q: np.ndarray
    bearing_forces: np.ndarray
    rotor: Rotor = field(repr=False)

    def curve(self, n_points: int = 200) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(z, ux(z), uy(z)) on ``n_points`` stations, interpolated with the element shapes (m)."""
        z = np.linspace(0.0, self.nodes[-1], n_points)
        ux, uy = self.rotor.interpolate(self.q, z)
        return z, ux.real, uy.real


class Rotor:
    """A rotor: a shaft with discs, masses, unbalances and supports.

    Parameters
    ----------
    shaft : Shaft
        The shaft (its left end is z = 0).
    discs : iterable, optional
        :class:`~rotorkit.rotor.elements.Disc` s (any element type is accepted in any of the three
        lists; they are sorted by type).
    bearings : iterable, optional
        Supports: :class:`~rotorkit.rotor.elements.LinearBearing`,
        :class:`~rotorkit.rotor.elements.BallBearingSupport`.
    elements : iterable, optional
        Further elements: :class:`~rotorkit.rotor.elements.Unbalance`,
        :class:`~rotorkit.rotor.elements.PointMass`, :class:`~rotorkit.rotor.elements.Bushing`,
        :class:`~rotorkit.rotor.elements.Belt`.
    extra_nodes : sequence of float, optional
        Positions (m) where a node is wanted (e.g. a probe). Every element position gets a node.
    gravity : float, optional
        Gravitational acceleration along -y, m/s^2 (>= 0), used by :meth:`static_deflection` and
        to load ball bearings. Default 9.80665.

    Examples
    --------
    >>> from rotorkit.rotor.shaft import Shaft, ShaftSection
    >>> from rotorkit.rotor.elements import Disc, LinearBearing
    >>> rotor = Rotor(Shaft([ShaftSection(0.5, 0.02, n_elements=10)]),
    ...               discs=[Disc.from_geometry(0.5, 0.2, 0.02)],
    ...               bearings=[LinearBearing(0.0, 1e7, 1e7), LinearBearing(0.3, 1e7, 1e7)])
    >>> rotor.n_nodes, rotor.matrices().n_dof
    (11, 66)
    """

    def __init__(
        self,
        shaft: Shaft,
        discs: Iterable = (),
        bearings: Iterable = (),
        elements: Iterable = (),
        *,
        extra_nodes: Sequence[float] = (),
        gravity: float = GRAVITY,
    ):
        if not isinstance(shaft, Shaft):
            raise ValueError(f"shaft must be a rotorkit Shaft; got {shaft!r}")
        self.shaft = shaft
        self.gravity = check_nonnegative("gravity", gravity, "m/s^2")
        items = [*_elements("discs", discs), *_elements("bearings", bearings),
                 *_elements("elements", elements)]
        length = shaft.length
        for e in items:
            if not isinstance(e, _ELEMENT_TYPES):
                raise ValueError(
                    f"unknown rotor element {e!r}; valid types: "
                    + ", ".join(t.__name__ for t in _ELEMENT_TYPES)
                )
            check_on_shaft(type(e).__name__, e.position, length)
        extra = check_finite_array("extra_nodes", list(extra_nodes), "m")
        for z in extra:
            check_on_shaft("extra_nodes", float(z), length)
        self.discs = tuple(e for e in items if isinstance(e, Disc))
        self.unbalances = tuple(e for e in items if isinstance(e, Unbalance))
        self.point_masses = tuple(e for e in items if isinstance(e, PointMass))
        self.bearings = tuple(e for e in items if isinstance(e, (LinearBearing, BallBearingSupport)))
        self.bushings = tuple(e for e in items if isinstance(e, Bushing))
        self.belts = tuple(e for e in items if isinstance(e, Belt))
        attach = [e.position for e in items] + [float(z) for z in extra]
        self._shaft_mats = shaft.matrices(attach)
        self.nodes: np.ndarray = self._shaft_mats.nodes
        self.housings = tuple(b.housing for b in self.bearings if b.housing is not None)
        hidx, j = [], 0
        for b in self.bearings:
            hidx.append(j if b.housing is not None else -1)
            j += b.housing is not None
        self._housing_of = tuple(hidx)
        self._transform: np.ndarray | None = None
        self._bearing_coeffs = self._linearise_supports()
        self._mats_cache: RotorMatrices | None = None

    # ------------------------------------------------------------------ mesh and DOF map
    @property
    def n_nodes(self) -> int:
        """Number of shaft nodes."""
        return len(self.nodes)

    @property
    def is_rigid(self) -> bool:
        """True for the rigid-shaft variant from :meth:`rigid`."""
        return self._transform is not None

    @property
    def n_physical(self) -> int:
        """Number of physical freedoms (6 per shaft node + 2 per housing)."""
        return 6 * self.n_nodes + 2 * len(self.housings)

    def node_at(self, position: float) -> int:
        """Index of the shaft node at ``position`` (m), within 1e-6 m; ValueError otherwise."""
        z = check_on_shaft("position", position, self.shaft.length)
        i = int(np.argmin(np.abs(self.nodes - z)))
        if abs(self.nodes[i] - z) > 1e-6:
            raise ValueError(
                f"position = {z:g} m is not a node; nearest node at {self.nodes[i]:g} m "
                "(pass extra_nodes to Rotor to add one)"
            )
        return i

    def dof_index(self, node: int, dof: str) -> int:
        """Physical index of freedom ``dof`` ("ux", "uy", "uz", "rx", "ry", "rz") of shaft node
        ``node`` (an int; use :meth:`node_at` for a position in m)."""
        if dof not in DOF_NAMES:
            raise ValueError(f"dof = {dof!r} is not one of {DOF_NAMES}")
        node = check_positive_int("node", node, minimum=0)
        if node >= self.n_nodes:
            raise ValueError(f"node = {node} is out of range; valid range: 0 .. {self.n_nodes - 1}")
        return 6 * node + DOF_NAMES.index(dof)

    def housing_dof_index(self, bearing: int, dof: str) -> int:
        """Physical index of freedom ``dof`` ("x" or "y") of the housing of ``bearings[bearing]``."""
        if dof not in ("x", "y"):
            raise ValueError(f"dof = {dof!r} is not one of ('x', 'y')")
        bearing = check_positive_int("bearing", bearing, minimum=0)
        if bearing >= len(self.bearings):
            raise ValueError(
                f"bearing = {bearing} is out of range; valid range: 0 .. {len(self.bearings) - 1}"
            )
        h = self._housing_of[bearing]
        if h < 0:
            raise ValueError(f"bearings[{bearing}] has no housing")
        return 6 * self.n_nodes + 2 * h + (dof == "y")

    def dof_labels(self) -> tuple[str, ...]:
        """Label of every physical freedom (see :class:`RotorMatrices`)."""
        lab = [f"n{i}.{d}" for i in range(self.n_nodes) for d in DOF_NAMES]
        lab += [f"h{j}.{d}" for j in range(len(self.housings)) for d in ("x", "y")]
        return tuple(lab)

    # ------------------------------------------------------------------ assembly
    def _assemble_physical(self, bearing_coeffs) -> tuple[np.ndarray, ...]:
        sm = self._shaft_mats
        n = self.n_physical
        ns = 6 * self.n_nodes
        mm = np.zeros((n, n))
        kk = np.zeros((n, n))
        cc = np.zeros((n, n))
        aa = np.zeros((n, n))
        kw = np.zeros((n, n))
        mm[:ns, :ns] = sm.M
        kk[:ns, :ns] = sm.K
        aa[:ns, :ns] = sm.K_acc
        cc[:ns, :ns] = sm.C_internal
        kw[:ns, :ns] = sm.K_omega
        k_shaft = kk.copy()
        for d in self.discs:
            i = 6 * self._node(d.position)
            for k, v in enumerate((d.mass, d.mass, d.mass, d.diametral_inertia,
                                   d.diametral_inertia, d.polar_inertia)):
                mm[i + k, i + k] += v
            aa[i + 3, i + 4] += d.polar_inertia
        for p in self.point_masses:
            i = 6 * self._node(p.position)
            for k, v in enumerate((p.mass, p.mass, p.mass, p.diametral_inertia,
                                   p.diametral_inertia, p.polar_inertia)):
                mm[i + k, i + k] += v
        for b, (kb, cb), h in zip(self.bearings, bearing_coeffs, self._housing_of, strict=True):
            i = 6 * self._node(b.position)
            s = np.array([i, i + 1])
            kk[i + 2, i + 2] += b.kzz
            if h < 0:
                kk[np.ix_(s, s)] += kb
                cc[np.ix_(s, s)] += cb
                continue
            hh = np.array([ns + 2 * h, ns + 2 * h + 1])
            for mat, v in ((kk, kb), (cc, cb)):
                mat[np.ix_(s, s)] += v
                mat[np.ix_(s, hh)] -= v
                mat[np.ix_(hh, s)] -= v
                mat[np.ix_(hh, hh)] += v
            ho = b.housing
            mm[hh, hh] += ho.mass
            kk[hh, hh] += (ho.kxx, ho.kyy)
            cc[hh, hh] += (ho.cxx, ho.cyy)
        for bu in self.bushings:
            i = 6 * self._node(bu.position)
            kk[i + 3, i + 3] += bu.tilt_stiffness
            kk[i + 4, i + 4] += bu.tilt_stiffness
            cc[i + 3, i + 3] += bu.tilt_damping
            cc[i + 4, i + 4] += bu.tilt_damping
        for be in self.belts:
            i = 6 * self._node(be.position)
            kk[i, i] += be.kxx
            kk[i + 1, i + 1] += be.kyy
            kk[i + 5, i + 5] += be.torsional_stiffness
            cc[i, i] += be.cxx
            cc[i + 1, i + 1] += be.cyy
            cc[i + 5, i + 5] += be.torsional_damping
        return mm, cc, aa - aa.T, kk, aa, k_shaft, kw

    def _node(self, position: float) -> int:
        return int(np.argmin(np.abs(self.nodes - position)))

    def _physical_groups(self) -> dict[str, np.ndarray]:
        n, ns = self.n_physical, 6 * self.n_nodes
        kind = np.empty(n, dtype=object)
        names = {"ux": "x", "ry": "x", "uy": "y", "rx": "y", "uz": "axial", "rz": "torsion"}
        for i in range(ns):
            kind[i] = names[DOF_NAMES[i % 6]]
        kind[ns::2] = "x"
        kind[ns + 1::2] = "y"
        return {g: kind == g for g in ("x", "y", "axial", "torsion")}

    def _rigid_transform(self) -> np.ndarray:
        n, ns = self.n_physical, 6 * self.n_nodes
        nh = n - ns
        t = np.zeros((n, 6 + nh))
        for i, z in enumerate(self.nodes):
            r = 6 * i
            t[r + 0, 0] = 1.0
            t[r + 0, 4] = z  # ux = X + z RY
            t[r + 1, 1] = 1.0
            t[r + 1, 3] = -z  # uy = Y - z RX
            t[r + 2, 2] = 1.0
            t[r + 3, 3] = 1.0
            t[r + 4, 4] = 1.0
            t[r + 5, 5] = 1.0
        t[ns:, 6:] = np.eye(nh)
        return t

    def _linearise_supports(self, max_iter: int = 100, rtol: float = 1e-10):
        """Support coefficients; ball bearings without a given load are iterated to the gravity
        reaction (reactions -> Hertz stiffness -> reactions)."""
        unknown = [
            isinstance(b, BallBearingSupport) and b.radial_load is None for b in self.bearings
        ]
        coeffs = []
        for b, u in zip(self.bearings, unknown, strict=True):
            if u:
                coeffs.append((1e8 * np.eye(2), b.damping * np.eye(2)))
            else:
                coeffs.append(b.coefficients())
        if not any(unknown):
            return tuple(coeffs)
        forces_old = None
        for _ in range(max_iter):
            forces = self._static_solution(coeffs)[1]
            for j, b in enumerate(self.bearings):
                if unknown[j]:
                    coeffs[j] = b.coefficients(forces[j])
            if forces_old is not None:
                change = np.max(np.abs(forces - forces_old))
                if change <= rtol * max(np.max(np.abs(forces)), 1e-300):
                    return tuple(coeffs)
            forces_old = forces
        raise ValueError(
            f"the static ball-bearing loads did not converge in {max_iter} iterations; give "
            "radial_load explicitly for the BallBearingSupports"
        )

    def _static_solution(self, coeffs) -> tuple[np.ndarray, np.ndarray]:
        mm, _, _, kk, _, _, _ = self._assemble_physical(coeffs)
        t = self._transform if self._transform is not None else np.eye(self.n_physical)
        k_r = t.T @ kk @ t
        f = t.T @ (mm @ self._gravity_field())
        lat = self._lateral_mask(t)
        q_r = np.zeros(t.shape[1])
        kl = k_r[np.ix_(lat, lat)]
        if np.linalg.cond(kl) > 1e13:
            raise ValueError(
                "the rotor is not supported laterally (singular lateral stiffness): add bearings "
                "that hold it in x and y"
            )
        q_r[lat] = np.linalg.solve(kl, f[lat])
        q = t @ q_r
        forces = np.zeros((len(self.bearings), 2))
        for j, (b, (kb, _), h) in enumerate(zip(self.bearings, coeffs, self._housing_of,
                                                strict=True)):
            i = 6 * self._node(b.position)
            rel = q[i:i + 2].copy()
            if h >= 0:
                rel -= q[6 * self.n_nodes + 2 * h: 6 * self.n_nodes + 2 * h + 2]
            forces[j] = kb @ rel
        return q, forces

    def _gravity_field(self) -> np.ndarray:
        g = np.zeros(self.n_physical)
        g[6 * np.arange(self.n_nodes) + 1] = -self.gravity
        g[6 * self.n_nodes + 1::2] = -self.gravity
        return g

    def gravity_load(self) -> np.ndarray:
        """Consistent gravity load vector in generalized coordinates, N (and N m).

        ``f_g = T^T M_phys a_g`` with the uniform acceleration field a_g = -g on every vertical
        displacement (shaft nodes and housings); the rotations pick up the consistent moments.
        """
        mats = self.matrices()
        mm = self._assemble_physical(self._bearing_coeffs)[0]
        return mats.T.T @ (mm @ self._gravity_field())

    def _lateral_mask(self, t: np.ndarray) -> np.ndarray:
        grp = self._physical_groups()
        phys_lat = grp["x"] | grp["y"]
        return np.abs(t[phys_lat]).sum(axis=0) > 0

    def matrices(self) -> RotorMatrices:
        """The assembled matrices (cached; the rotor is immutable). See :class:`RotorMatrices`."""
        if self._mats_cache is not None:
            return self._mats_cache
        mm, cc, gg, kk, aa, ks, kw = self._assemble_physical(self._bearing_coeffs)
        t = self._transform if self._transform is not None else np.eye(self.n_physical)
        groups = self._physical_groups()

        def red(a):
            return a if self._transform is None else t.T @ a @ t

        mass_groups = {g: red(mm * np.outer(msk, msk)) for g, msk in groups.items()}
        self._mats_cache = RotorMatrices(
            M=red(mm), C=red(cc), G=red(gg), K=red(kk), K_acc=red(aa), K_shaft=red(ks), T=t,
            K_omega=red(kw),
            dof_labels=self.dof_labels(), nodes=self.nodes.copy(),
            lateral=self._lateral_mask(t), mass_groups=mass_groups,
            rigid_basis=(np.eye(t.shape[1]) if self._transform is not None
                         else self._rigid_transform()),
        )
        return self._mats_cache

    def bearing_coefficients(self) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
        """(K, C) 2 x 2 of each bearing as used in the model (ball bearings linearised), SI."""
        return tuple((k.copy(), c.copy()) for k, c in self._bearing_coeffs)

    # ------------------------------------------------------------------ variants
    def rigid(self) -> Rotor:
        """The same machine with a rigid shaft (same discs, supports and housings).

        Implemented as the constraint q_phys = T q_r (rigid-body motion of the shaft about z = 0
        plus the housing freedoms), so every analysis works unchanged. The supports keep the
        coefficients linearised on the flexible model.
        """
        other = object.__new__(Rotor)
        other.__dict__.update(self.__dict__)
        other._transform = self._rigid_transform()
        other._mats_cache = None
        return other

    def with_elements(self, *elements) -> Rotor:
        """The same machine plus ``elements`` (a balancing run's trial :class:`Unbalance` ...): every
        node kept (one added at a new position), rigid if this rotor is; this one unchanged."""
        other = Rotor(self.shaft, discs=self.discs, bearings=self.bearings, gravity=self.gravity,
                      elements=[*self.unbalances, *self.point_masses, *self.bushings, *self.belts,
                                *elements], extra_nodes=self.nodes)
        return other.rigid() if self.is_rigid else other

    # ------------------------------------------------------------------ analyses
    def static_deflection(self) -> StaticDeflection:
        """Static deflection under gravity (along -y, ``self.gravity``), lateral freedoms only."""
        q, forces = self._static_solution(self._bearing_coeffs)
        r = 6 * np.arange(self.n_nodes)
        return StaticDeflection(self.nodes.copy(), q[r], q[r + 1], q[r + 3], q[r + 4], q,
                                forces, self)

    def interpolate(self, q_phys: np.ndarray, z) -> tuple[np.ndarray, np.ndarray]:
        """Lateral displacements (ux(z), uy(z)) between nodes from the element shape functions.

        Parameters
        ----------
        q_phys : ndarray
            Physical displacement vector (real or complex), SI.
        z : array_like
            Positions, m, in [0, shaft length].
        """
        z = np.atleast_1d(np.asarray(z, dtype=float))
        q = np.asarray(q_phys)
        e = np.clip(np.searchsorted(self.nodes, z, side="right") - 1, 0, self.n_nodes - 2)
        ux = np.zeros(len(z), dtype=q.dtype)
        uy = np.zeros(len(z), dtype=q.dtype)
        phis = self._shaft_mats.phi
        for k in np.unique(e):
            sel = e == k
            le = self.nodes[k + 1] - self.nodes[k]
            nw, _ = plane_shape_functions((z[sel] - self.nodes[k]) / le, le, phis[k])
            i, j = 6 * k, 6 * (k + 1)
            ux[sel] = nw @ q[[i, i + 4, j, j + 4]]
            uy[sel] = nw @ (q[[i + 1, i + 3, j + 1, j + 3]] * np.array([1, -1, 1, -1]))
        return ux, uy

    def unbalance_forces(self) -> list[tuple[int, complex]]:
        """(node, m e e^{i angle}) of every unbalance (discs and Unbalance elements), kg m."""
        out = []
        for d in self.discs:
            if d.unbalance > 0:
                out.append((self._node(d.position), d.unbalance * np.exp(1j * d.unbalance_angle)))
        for u in self.unbalances:
            if u.unbalance > 0:
                out.append((self._node(u.position), u.unbalance * np.exp(1j * u.angle)))
        return out

    def modes(self, speed_rpm: float, n_modes: int = 6, **kwargs):
        """Eigenvalues and mode shapes at one speed: see :func:`rotorkit.rotor.modal.modes`."""
        from .modal import modes

        return modes(self, speed_rpm, n_modes, **kwargs)

    def modal(self, speed_rpm: float, n_modes: int = 6, **kwargs) -> pd.DataFrame:
        """Modal table at one speed: see :func:`rotorkit.rotor.modal.modal`."""
        from .modal import modal

        return modal(self, speed_rpm, n_modes, **kwargs)

    def campbell(self, speeds_rpm, n_modes: int = 6, **kwargs) -> pd.DataFrame:
        """Campbell diagram data: see :func:`rotorkit.rotor.modal.campbell`."""
        from .modal import campbell

        return campbell(self, speeds_rpm, n_modes, **kwargs)

    def unbalance_response(self, speeds_rpm, position: float, **kwargs) -> pd.DataFrame:
        """Steady unbalance response: see :func:`rotorkit.rotor.response.unbalance_response`."""
        from .response import unbalance_response

        return unbalance_response(self, speeds_rpm, position, **kwargs)

    def frequency_response(self, frequencies_hz, excitation, response: str,
                           **kwargs) -> pd.DataFrame:
        """Frequency response function: see :func:`rotorkit.rotor.response.frequency_response`."""
        from .response import frequency_response

        return frequency_response(self, frequencies_hz, excitation, response, **kwargs)

    def __repr__(self) -> str:
        kind = "rigid" if self.is_rigid else "flexible"
        return (
            f"Rotor({kind}, length={self.shaft.length:g} m, nodes={self.n_nodes}, "
            f"discs={len(self.discs)}, bearings={len(self.bearings)}, housings={len(self.housings)})"
        )


def _elements(name: str, values) -> list:
    """``values`` as a list of rotor elements; a single element or a non-sequence is refused."""
    if isinstance(values, _ELEMENT_TYPES) or isinstance(values, (str, bytes)):
        raise ValueError(f"{name} must be a sequence of rotor elements (e.g. [Disc(...)]); got a "
                         f"single {type(values).__name__}: put it in a list")
    try:
        return list(values)
    except TypeError:
        raise ValueError(f"{name} must be a sequence of rotor elements (e.g. [Disc(...)]); got "
                         f"{values!r} of type {type(values).__name__}") from None
