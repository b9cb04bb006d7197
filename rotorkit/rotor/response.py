"""Steady-state synchronous unbalance response in the frequency domain.

At constant speed Omega an unbalance U = m e (kg m) at angle phi rotating with the shaft exerts
``f_x = U Omega^2 cos(Omega t + phi)``, ``f_y = U Omega^2 sin(Omega t + phi)`` on its node, i.e.
the complex amplitudes ``F_x = U Omega^2 e^{i phi}`` and ``F_y = -i F_x`` with
``f = Re(F e^{i Omega t})``. The steady response ``q = Re(Q e^{i Omega t})`` solves
(Friswell et al. 2010, ch. 3 and ch. 5, unbalance response)::

    (K + Omega K_omega - Omega^2 M + i Omega (C + Omega G)) Q = F

(``K_omega``: the circulatory stiffness of the shaft's internal damping, which cancels its
damping for the synchronous whirl: a rotating damper does not move in whirl at the spin speed.)

A force of fixed direction at frequency omega (an impact test, a bearing defect's pulse train)
gives, at spin speed Omega, the frequency response function :func:`frequency_response`
(Friswell et al. 2010, sec. 5.2; Ewins 2000, sec. 2.5 for receptance, mobility and accelerance)::

    H(omega) = (i omega)^p  r^T (K + Omega K_omega - omega^2 M + i omega (C + Omega G))^-1 f

with ``r`` selecting the response freedom and ``f`` the (possibly distributed) unit excitation;
``p = 0, 1, 2`` for receptance (m/N), mobility ((m/s)/N) and accelerance ((m/s^2)/N).

This is the linear reference for the time integrator of a later issue. A point's orbit is
``x = A_x cos(Omega t + phase_x)``, ``y = A_y cos(Omega t + phase_y)``; it splits into a forward
circle of radius ``|X + i Y| / 2`` and a backward one ``|X - i Y| / 2`` (Friswell et al. 2010 ch. 3),
whose sum is the orbit's semi-major axis.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd
import scipy.linalg

from .._validation import check_finite, check_finite_array, check_on_shaft, describe
from ..units import rpm_to_rad_s

__all__ = ["FRF_QUANTITIES", "frequency_response", "modal_damping_matrix", "unbalance_response"]

#: The power of (i omega) each kind of frequency response function carries, and its unit.
FRF_QUANTITIES: dict[str, tuple[int, str]] = {
    "receptance": (0, "m/N"), "mobility": (1, "(m/s)/N"), "accelerance": (2, "(m/s^2)/N")}


def unbalance_response(rotor, speeds_rpm, position: float) -> pd.DataFrame:
    """Steady unbalance response at ``position`` over ``speeds_rpm``.

    Parameters
    ----------
    rotor : Rotor
        The rotor; its unbalances are the discs' ``unbalance`` and the
        :class:`~rotorkit.rotor.elements.Unbalance` elements.
    speeds_rpm : array_like
        Speeds, rpm (finite).
    position : float
        Axial position of the response point, m, on the shaft (interpolated between nodes with
        the element shape functions).

    Returns
    -------
    DataFrame
        ``speed_rpm``, ``amplitude_x`` and ``amplitude_y`` (m), ``phase_x`` and ``phase_y``
        (rad, of ``cos(Omega t + phase)``), ``forward`` and ``backward`` (whirl-circle radii, m)
        and ``major_axis`` (semi-major axis of the orbit, m).
    """
    if not all(hasattr(rotor, a) for a in ("shaft", "unbalance_forces", "matrices", "interpolate")):
        raise ValueError(f"rotor must be a rotorkit Rotor; got {describe(rotor)}")
    speeds = check_finite_array("speeds_rpm", speeds_rpm, "rpm").ravel()
    z = check_on_shaft("position", position, rotor.shaft.length)
    sources = rotor.unbalance_forces()
    if not sources:
        raise ValueError(
            "the rotor has no unbalance: give a Disc an unbalance (kg m) or add an Unbalance"
        )
    mats = rotor.matrices()
    f_phys = np.zeros(rotor.n_physical, dtype=complex)
    for node, u in sources:
        f_phys[6 * node] += u
        f_phys[6 * node + 1] += -1j * u
    f_gen = mats.T.T @ f_phys
    lat = mats.lateral
    m, c, g, k, kw = (a[np.ix_(lat, lat)] for a in (mats.M, mats.C, mats.G, mats.K, mats.K_omega))
    fl = f_gen[lat]
    tl = mats.T[:, lat]
    x = np.zeros(len(speeds), dtype=complex)
    y = np.zeros(len(speeds), dtype=complex)
    for i, om in enumerate(rpm_to_rad_s(speeds)):
        if om == 0.0:
            continue
        dyn = k + om * kw - om**2 * m + 1j * om * (c + om * g)
        q = tl @ np.linalg.solve(dyn, om**2 * fl)
        ux, uy = rotor.interpolate(q, [z])
        x[i], y[i] = ux[0], uy[0]
    fwd = np.abs(x + 1j * y) / 2
    bwd = np.abs(x - 1j * y) / 2
    return pd.DataFrame(
        {
            "speed_rpm": speeds,
            "amplitude_x": np.abs(x),
            "phase_x": np.angle(x),
            "amplitude_y": np.abs(y),
            "phase_y": np.angle(y),
            "forward": fwd,
            "backward": bwd,
            "major_axis": fwd + bwd,
        }
    )


#: Condition number above which the static stiffness counts as singular (a free rigid-body
#: motion): 1e12 leaves four significant digits in double precision.
_SINGULAR_COND = 1e12


def _freedoms(rotor, mats, touched: np.ndarray) -> np.ndarray:
    """Generalized coordinates to solve for: those of the groups (lateral, axial, torsion) that
    the physical freedoms ``touched`` belong to, when no matrix couples them to the rest (a free
    axial or torsional motion then cannot spoil a lateral response); else all of them."""
    grp = rotor._physical_groups()
    blocks = (grp["x"] | grp["y"], grp["axial"], grp["torsion"])
    keep = np.zeros(mats.T.shape[1], dtype=bool)
    for phys in blocks:
        if touched[phys].any():
            keep |= np.abs(mats.T[phys]).sum(axis=0) > 0
    rest = ~keep
    for a in (mats.M, mats.C, mats.G, mats.K, mats.K_omega):
        if np.abs(a[np.ix_(keep, rest)]).max(initial=0.0) > 0 or \
                np.abs(a[np.ix_(rest, keep)]).max(initial=0.0) > 0:
            return np.ones_like(keep)
    return keep


def _unit_load(rotor, excitation) -> np.ndarray:
    """The physical load vector of ``excitation``: one freedom's label (a unit force or moment)
    or a mapping of labels to weights (e.g. equal and opposite forces on a shaft node and its
    housing: a contact force between ring and pedestal)."""
    labels = rotor.dof_labels()
    items = {excitation: 1.0} if isinstance(excitation, str) else excitation
    if not isinstance(items, Mapping) or not items:
        raise ValueError(f"excitation must be a freedom's label (e.g. 'h1.y') or a non-empty "
                         f"mapping of labels to weights; got {describe(excitation)}")
    f = np.zeros(rotor.n_physical)
    for label, weight in items.items():
        if label not in labels:
            raise ValueError(f"excitation freedom {label!r} is not one of the rotor's freedoms "
                             f"({labels[0]!r} ... {labels[-1]!r}, see Rotor.dof_labels())")
        f[labels.index(label)] += check_finite(f"excitation weight of {label!r}", weight, "(N/N)")
    if not f.any():
        raise ValueError("excitation has only zero weights: it excites nothing")
    return f


def modal_damping_matrix(m: np.ndarray, k: np.ndarray, damping_ratio: float) -> np.ndarray:
    """Damping matrix that gives every undamped mode of (``m``, ``k``) the ratio ``damping_ratio``.

    With the mass-normalised modes ``Phi`` (``Phi^T M Phi = I``, ``Phi^T K Phi = diag(w^2)``),
    ``C = M Phi diag(2 zeta w) Phi^T M`` (Craig & Kurdila, *Fundamentals of Structural Dynamics*,
    2006, sec. 10.3): modal damping, exact for a system without gyroscopic coupling; rigid-body
    modes (w = 0) stay undamped.
    """
    w2, phi = scipy.linalg.eigh(k, m)
    w = np.sqrt(np.clip(w2, 0.0, None))
    mp = m @ phi
    return (mp * (2.0 * damping_ratio * w)) @ mp.T


def frequency_response(rotor, frequencies_hz, excitation, response: str, *,
                       speed_rpm: float = 0.0, quantity: str = "accelerance",
                       modal_damping: float = 0.0) -> pd.DataFrame:
    """Frequency response function of the linear rotor at spin speed ``speed_rpm``.

    Parameters
    ----------
    rotor : Rotor
        The linear rotor (its bearings as built or linearised at their static loads; its
        damping matrix ``C`` as assembled: an undamped rotor is singular at its natural
        frequencies).
    frequencies_hz : array_like
        Excitation frequencies, Hz (finite, >= 0).
    excitation : str or mapping of str to float
        Where the unit force acts: a label of :meth:`Rotor.dof_labels` (``"n3.uy"``: a vertical
        force on shaft node 3, N; ``"n3.rx"``: a moment, N m; ``"h1.y"``: a vertical force on
        housing 1), or a mapping of labels to weights, e.g. ``{"h1.y": 1.0, "n5.uy": -1.0}`` for
        a force between the shaft at a bearing and its housing (a ball-race contact force).
    response : str
        Label of the response freedom.
    speed_rpm : float, optional
        Spin speed, rpm (finite); sets the gyroscopic and circulatory terms. Default 0.
    quantity : {"accelerance", "mobility", "receptance"}, optional
        Default "accelerance", (m/s^2)/N, as an accelerometer measures it.
    modal_damping : float, optional
        Damping ratio added to every undamped mode at rest (:func:`modal_damping_matrix`), on
        top of the rotor's own ``C``; in [0, 1). Default 0. A rotor whose supports carry no
        damping (a model updated on natural frequencies) needs it for finite resonance peaks:
        0.01-0.05 is typical of bolted machine structures (Ewins 2000, sec. 2.3).

    Returns
    -------
    DataFrame
        ``frequency_hz``, ``real``, ``imag``, ``magnitude`` (in the unit of ``quantity``,
        :data:`FRF_QUANTITIES`) and ``phase_deg`` (deg) of the response per unit excitation: the
        columns of :meth:`rotorkit.signals.frf.FRF.to_dataframe` (an FRF estimated from a test)
        without its coherence, so model and measurement compare column by column.

    Examples
    --------
    >>> from rotorkit.rotor.examples import overhung_rotor
    >>> r = overhung_rotor()
    >>> h = frequency_response(r, [10.0], "n14.ux", "n14.ux", quantity="receptance")
    >>> bool(h["magnitude"].iloc[0] > 0)
    True
    """
    if not all(hasattr(rotor, a) for a in ("dof_labels", "matrices", "n_physical")):
        raise ValueError(f"rotor must be a rotorkit Rotor; got {describe(rotor)}")
    freqs = check_finite_array("frequencies_hz", frequencies_hz, "Hz").ravel()
    if (freqs < 0).any():
        raise ValueError(f"frequencies_hz contains {freqs[freqs < 0][0]:g} Hz; valid range: >= 0 Hz")
    if quantity not in FRF_QUANTITIES:
        raise ValueError(f"quantity = {quantity!r} is not one of {tuple(FRF_QUANTITIES)}")
    labels = rotor.dof_labels()
    if not isinstance(response, str) or response not in labels:
        raise ValueError(f"response = {response!r} is not one of the rotor's freedoms "
                         f"({labels[0]!r} ... {labels[-1]!r}, see Rotor.dof_labels())")
    spin = rpm_to_rad_s(check_finite("speed_rpm", speed_rpm, "rpm"))
    zeta = check_finite("modal_damping", modal_damping, "(ratio)")
    if not 0.0 <= zeta < 1.0:
        raise ValueError(f"modal_damping = {zeta!r} is out of range; valid range: 0 <= modal_damping < 1")
    power = FRF_QUANTITIES[quantity][0]
    mats = rotor.matrices()
    load = _unit_load(rotor, excitation)
    out = labels.index(response)
    touched = load != 0
    touched[out] = True
    sel = _freedoms(rotor, mats, touched)
    m, c, g, k, kw = (a[np.ix_(sel, sel)] for a in (mats.M, mats.C, mats.G, mats.K, mats.K_omega))
    f_gen = (mats.T.T @ load)[sel]
    row = mats.T[out, sel]
    stiff = k + spin * kw
    if (freqs == 0.0).any() and np.linalg.cond(stiff) > _SINGULAR_COND:
        raise ValueError(
            "the rotor's static stiffness is singular for this excitation: a free rigid-body "
            "motion at 0 Hz (e.g. torsion with no drive); give frequencies_hz > 0 or a support")
    if zeta > 0.0:
        c = c + modal_damping_matrix(m, k, zeta)
    damp = c + spin * g
    h = np.empty(len(freqs), dtype=complex)
    for i, fr in enumerate(freqs):
        w = 2.0 * np.pi * fr
        dyn = stiff - w**2 * m + 1j * w * damp
        try:
            q = np.linalg.solve(dyn, f_gen)
        except np.linalg.LinAlgError:
            raise ValueError(
                f"the rotor's dynamic stiffness is singular at {fr:g} Hz: an undamped natural "
                "frequency (add damping or move the frequency)") from None
        h[i] = (1j * w) ** power * (row @ q)
    return pd.DataFrame({"frequency_hz": freqs, "real": h.real, "imag": h.imag,
                         "magnitude": np.abs(h), "phase_deg": np.degrees(np.angle(h))})
