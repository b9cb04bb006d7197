"""Influence-coefficient balancing (rotorkit.signals.balancing) against exact answers.

* the 1x phasor of synthetic records of known amplitude and phase, at constant and varying speed;
* the classic single-plane vector solution W = -T r0 / (r1 - r0) (Thearle 1934);
* on a linear rotor the response is linear in the unbalance, so the correction computed from
  one trial run per plane is exactly minus the initial unbalance (one and two planes), and with
  more sensors than planes it is the least-squares solution (Goodman 1964);
* on nonlinear ball bearings (rotorkit.simulate, housing accelerations) the correction lands
  within a few per cent of the true unbalance and removes most of the 1x.
"""

from __future__ import annotations

import numpy as np
import pytest

import rotorkit as rk
from rotorkit.signals import (
    balance_correction,
    influence_coefficients,
    synchronous_phasor,
)

FS = 10_000.0


def test_the_phasor_of_a_record_is_its_1x_amplitude_and_phase():
    t = np.arange(int(2 * FS)) / FS
    theta = 2 * np.pi * 24.7 * t + 0.3                       # not a whole number of revolutions
    x = 2.5 * np.cos(theta - 1.1) + 0.7 * np.cos(2 * theta + 0.4) + 0.2 + 0.01 * np.sin(777 * t)
    X = synchronous_phasor(x, FS, angle=theta)
    assert abs(X) == pytest.approx(2.5, rel=1e-3)
    assert np.angle(X) == pytest.approx(-1.1, abs=1e-3)
    assert abs(synchronous_phasor(x, FS, angle=theta, order=2)) == pytest.approx(0.7, rel=1e-3)


def test_the_phasor_follows_a_run_up_through_the_tacho():
    """Speed from 600 to 1200 rpm; the phase is read against the tacho's rising edges (angle 0 at
    the first one), the amplitude constant: as a field balancer reads it during a coast."""
    t = np.arange(int(4 * FS)) / FS
    rev = 10.0 * t + 1.25 * t**2                               # revolutions: 600 -> 1200 rpm
    tacho = (np.mod(rev, 1.0) < 0.05).astype(float)
    theta = 2 * np.pi * rev
    x = 1.3 * np.cos(theta + 2.0)
    X = synchronous_phasor(x, FS, tacho=tacho)
    assert abs(X) == pytest.approx(1.3, rel=2e-3)
    assert np.angle(X) == pytest.approx(2.0, abs=0.02)         # tacho edges to the nearest sample


def test_single_plane_is_the_classic_vector_solution():
    r0, r1 = 85e-6 * np.exp(0.4j), 120e-6 * np.exp(2.2j)
    trial = 0.012 * np.exp(1j * np.radians(45.0))
    c = balance_correction([r0], [[r1]], [0.012], [np.radians(45.0)])
    assert c.phasor[0] == pytest.approx(-trial * r0 / (r1 - r0), rel=1e-12)
    assert abs(c.residual[0]) < 1e-18
    assert 0.0 <= c.angle[0] < 2 * np.pi


def overhung(stiff_y=1.2e7):
    """An overhung rotor on two linear bearings, discs at the end and mid-span."""
    return rk.Rotor(rk.Shaft([rk.ShaftSection(0.6, 0.03, n_elements=8)]),
                    discs=[rk.Disc.from_geometry(0.55, 0.25, 0.03), rk.Disc.from_geometry(0.2, 0.2, 0.03)],
                    bearings=[rk.LinearBearing(0.0, 1e7, stiff_y, cxx=300.0, cyy=300.0),
                              rk.LinearBearing(0.4, 1e7, stiff_y, cxx=300.0, cyy=300.0)])


def phasors(rotor, speed_rpm, positions):
    """x and y 1x phasors of the shaft at ``positions`` (the linear model's sensors)."""
    out = []
    for z in positions:
        r = rotor.unbalance_response([speed_rpm], z).iloc[0]
        out += [r.amplitude_x * np.exp(1j * r.phase_x), r.amplitude_y * np.exp(1j * r.phase_y)]
    return np.array(out)


@pytest.mark.parametrize("planes", [[0.55], [0.55, 0.2]])
def test_on_a_linear_rotor_the_correction_is_minus_the_unbalance(planes):
    rotor = overhung()
    radius = 0.1
    initial = [rk.Unbalance(0.55, 0.015, radius, angle=1.0), rk.Unbalance(0.2, 0.008, radius, angle=4.0)]
    initial = initial[: len(planes)]
    sensors = [0.4, 0.0][: len(planes)]                      # horizontal, at each bearing
    speed = 2400.0
    r0 = phasors(rotor.with_elements(*initial), speed, sensors)[::2]
    trials = [phasors(rotor.with_elements(*initial, rk.Unbalance(z, 0.01, radius, angle=0.5)), speed,
                      sensors)[::2] for z in planes]
    c = balance_correction(r0, trials, [0.01] * len(planes), [0.5] * len(planes))
    truth = np.array([u.mass * np.exp(1j * u.angle) for u in initial])
    np.testing.assert_allclose(c.phasor, -truth, rtol=1e-8, atol=1e-12)
    corrected = rotor.with_elements(*initial, *(rk.Unbalance(z, m, radius, angle=a)
                                                for z, m, a in zip(planes, c.mass, c.angle, strict=True)))
    after = phasors(corrected, speed, sensors)
    assert np.max(np.abs(after)) < 1e-8 * np.max(np.abs(phasors(rotor.with_elements(*initial), speed,
                                                                   sensors)))


def test_more_sensors_than_planes_is_least_squares():
    rotor = overhung(stiff_y=3e7)                             # anisotropic: x and y differ
    u0 = rk.Unbalance(0.55, 0.015, 0.1, angle=1.0)
    r0 = phasors(rotor.with_elements(u0), 2400.0, [0.0, 0.4])
    r1 = phasors(rotor.with_elements(u0, rk.Unbalance(0.55, 0.01, 0.1)), 2400.0, [0.0, 0.4])
    h = influence_coefficients(r0, [r1], [0.01], [0.0])
    assert h.shape == (4, 1)
    c = balance_correction(r0, influence=h)
    w = -(h[:, 0].conj() @ r0) / (h[:, 0].conj() @ h[:, 0])  # normal equation of one plane
    assert c.phasor[0] == pytest.approx(w, rel=1e-10)
    assert c.phasor[0] == pytest.approx(-0.015 * np.exp(1j), rel=1e-8)   # linear: exact anyway


def test_on_nonlinear_ball_bearings_one_trial_run_removes_most_of_the_1x():
    """Two 6205s with their clearance and Hertz contacts: the housing's 1x is not linear in the
    unbalance, yet one trial run puts the correction within 5 % of the true unbalance (mass and
    angle) and removes over 90 % of the 1x; a trim run with the same coefficients asks for less
    than 5 % of the first correction."""
    bearing = rk.BallBearing.from_catalog("6205-2RS JEM")

    def housing():
        return rk.Housing(2.0, 7.1e8, 7.1e8, 3770.0, 3770.0)

    base = rk.Rotor(rk.Shaft([rk.ShaftSection(0.45, 0.025, n_elements=6)]),
                    discs=[rk.Disc.from_geometry(0.42, 0.2, 0.03)],
                    bearings=[rk.BallBearingSupport(0.0, bearing, damping=200.0, housing=housing()),
                              rk.BallBearingSupport(0.3, bearing, damping=200.0, housing=housing())])
    fs = 5000.0

    def measure(*unbalances):
        res = rk.simulate(rk.RotorBearingSystem(base.with_elements(*unbalances)), rk.ConstantSpeed(1500.0),
                          3.0, fs, progress=False)
        k = int(fs)                                           # after 1 s of settling
        return np.array([synchronous_phasor(res.signal(s)[k:], fs, tacho=res.tacho[k:])
                         for s in ("h1.y", "h1.x")])

    u0 = rk.Unbalance(0.42, 0.020, 0.08, angle=1.2)
    r0 = measure(u0)
    c = balance_correction(r0, [measure(u0, rk.Unbalance(0.42, 0.010, 0.08))], [0.010], [0.0])
    assert c.mass[0] == pytest.approx(0.020, rel=0.05)
    assert abs(np.angle(c.phasor[0] / -(0.020 * np.exp(1.2j)))) < 0.05
    r2 = measure(u0, rk.Unbalance(0.42, float(c.mass[0]), 0.08, angle=float(c.angle[0])))
    assert np.max(np.abs(r2) / np.abs(r0)) < 0.1
    trim = balance_correction(r2, influence=c.influence)
    assert trim.mass[0] < 0.05 * c.mass[0]


@pytest.mark.parametrize("call, match", [
    (lambda: synchronous_phasor(np.ones(100), FS), r"give exactly one of tacho .* and angle"),
    (lambda: synchronous_phasor(np.ones(100), FS, angle=np.linspace(0, 3, 100)),
     r"spans 0.477 shaft revolutions; valid range: at least 1 whole revolution"),
    (lambda: synchronous_phasor(np.ones(100), FS, angle=np.ones(99)), r"angle has shape \(99,\)"),
    (lambda: synchronous_phasor(np.ones(100), FS, angle=np.arange(100.0), order=0), r"order"),
    (lambda: influence_coefficients([1.0], [[1.0]], [0.01], [0.0]), r"singular"),
    (lambda: influence_coefficients([1.0], [[2.0]], [-0.01], [0.0]), r"trial_masses = \[-0.01\] kg"),
    (lambda: influence_coefficients([1.0, 2.0], [[2.0]], [0.01], [0.0]), r"one row of 2 finite phasors"),
    (lambda: influence_coefficients([1.0], [[2.0], [3.0]], [0.01], [0.0]),
     r"one trial mass and one trial angle per trial run \(2\)"),
    (lambda: balance_correction([1.0]), r"give trial_runs, trial_masses and trial_angles, or influence"),
    (lambda: balance_correction([np.nan]), r"initial must be finite complex phasors"),
    (lambda: balance_correction([1.0, 2.0], influence=[[1.0]]), r"influence must be finite, 2 rows"),
])
def test_bad_input_is_named(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_with_elements_keeps_the_machine_and_its_mesh():
    rotor = overhung()
    trial = rotor.with_elements(rk.Unbalance(0.31, 0.01, 0.05, angle=1.0))
    assert (len(rotor.unbalances), len(trial.unbalances)) == (0, 1)
    assert set(rotor.nodes) <= set(trial.nodes) and 0.31 in set(np.round(trial.nodes, 12))
    np.testing.assert_allclose(trial.modal(0.0, 4)["frequency_hz"], rotor.modal(0.0, 4)["frequency_hz"],
                               rtol=1e-6)
    assert rotor.rigid().with_elements(rk.Unbalance(0.2, 0.01, 0.05)).is_rigid
