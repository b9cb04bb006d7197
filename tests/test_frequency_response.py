"""Frequency response functions of the linear rotor against closed-form solutions.

References:
- a rigid symmetric rotor forced at its centre moves in translation only (the Jeffcott / Laval
  rotor): X / F = 1 / (2 k - m w^2 + 2 i w c) (Friswell et al., *Dynamics of Rotating Machines*,
  2010, ch. 3);
- a Timoshenko beam on two supports under a central load deflects
  F L^3 / (48 E I) + F L / (4 kappa G A) (bending and shear, Timoshenko & Gere, *Mechanics of
  Materials*, 1972, sec. 10.10), plus the supports' F / (2 k);
- Maxwell-Betti reciprocity H_ab = H_ba for symmetric M, C, K (Ewins, *Modal Testing*, 2000,
  sec. 2.7); with gyroscopic coupling (G skew) H_ab(Omega) = H_ba(-Omega) (Friswell et al. 2010,
  sec. 5.2);
- mobility = i w receptance, accelerance = -w^2 receptance (Ewins 2000, sec. 2.5).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import rotorkit as rk
from rotorkit.materials import STEEL
from rotorkit.rig.model import default_rig
from rotorkit.rotor.assembly import Rotor
from rotorkit.rotor.elements import Disc, LinearBearing
from rotorkit.rotor.examples import overhung_rotor
from rotorkit.rotor.response import frequency_response
from rotorkit.rotor.shaft import Shaft, ShaftSection, shear_coefficient


def _complex(df):
    return df["real"].to_numpy() + 1j * df["imag"].to_numpy()


def test_rigid_symmetric_rotor_matches_jeffcott_receptance():
    kx, ky, c = 1e6, 6e5, 150.0
    shaft = Shaft([ShaftSection(0.6, 0.04, n_elements=6)])
    disc = Disc.from_geometry(0.3, 0.2, 0.03)
    rotor = Rotor(shaft, [disc], [LinearBearing(0.1, kx, ky, c, c), LinearBearing(0.5, kx, ky, c, c)])
    m = shaft.mass + disc.mass
    centre = f"n{rotor.node_at(0.3)}"
    f = np.linspace(0.0, 200.0, 41)
    w = 2 * math.pi * f
    for speed in (0.0, 3000.0):  # gyroscopics couple only rotations: translation unchanged
        hx = _complex(frequency_response(rotor.rigid(), f, f"{centre}.ux", f"{centre}.ux",
                                         speed_rpm=speed, quantity="receptance"))
        hy = _complex(frequency_response(rotor.rigid(), f, f"{centre}.uy", f"{centre}.uy",
                                         speed_rpm=speed, quantity="receptance"))
        assert hx == pytest.approx(1 / (2 * kx - m * w**2 + 2j * w * c), rel=1e-9)
        assert hy == pytest.approx(1 / (2 * ky - m * w**2 + 2j * w * c), rel=1e-9)
    cross = frequency_response(rotor.rigid(), f, f"{centre}.ux", f"{centre}.uy", speed_rpm=3000.0)
    assert cross["magnitude"].max() < 1e-12 * np.abs(hy * w**2).max()


def test_modal_damping_gives_the_sdof_peak():
    """A translation mode of the rigid symmetric rotor is one degree of freedom: with damping
    ratio zeta its receptance at resonance is 1 / (2 i zeta k_total) (Ewins 2000, sec. 2.2)."""
    kx, ky, zeta = 1e6, 6e5, 0.02
    shaft = Shaft([ShaftSection(0.6, 0.04, n_elements=6)])
    disc = Disc.from_geometry(0.3, 0.2, 0.03)
    rotor = Rotor(shaft, [disc], [LinearBearing(0.1, kx, ky), LinearBearing(0.5, kx, ky)]).rigid()
    m = shaft.mass + disc.mass
    centre = f"n{rotor.node_at(0.3)}.ux"
    fn = math.sqrt(2 * kx / m) / (2 * math.pi)
    h = _complex(frequency_response(rotor, [fn], centre, centre, quantity="receptance",
                                    modal_damping=zeta))[0]
    assert h == pytest.approx(1 / (2j * zeta * 2 * kx), rel=1e-8)
    # every mode gets the ratio: the half-power bandwidth of the peak is 2 zeta fn
    f = np.linspace(0.9 * fn, 1.1 * fn, 4001)
    mag = frequency_response(rotor, f, centre, centre, quantity="receptance",
                             modal_damping=zeta)["magnitude"].to_numpy()
    band = f[mag >= mag.max() / math.sqrt(2)]
    assert (band[-1] - band[0]) / fn == pytest.approx(2 * zeta, rel=0.01)


def test_static_receptance_of_a_beam_on_two_supports():
    length, d, k = 1.0, 0.02, 1e9
    shaft = Shaft([ShaftSection(length, d, n_elements=10)])
    rotor = Rotor(shaft, [], [LinearBearing(0.0, k, k), LinearBearing(length, k, k)])
    mid = f"n{rotor.node_at(0.5)}.uy"
    h = frequency_response(rotor, [0.0], mid, mid, quantity="receptance")["real"].iloc[0]
    area, inertia = math.pi * d**2 / 4, math.pi * d**4 / 64
    kappa = shear_coefficient(STEEL.poissons_ratio, 0.0, d)
    exact = (length**3 / (48 * STEEL.youngs_modulus * inertia)
             + length / (4 * kappa * STEEL.shear_modulus * area) + 1 / (2 * k))
    assert h == pytest.approx(exact, rel=1e-6)


def test_quantities_differ_by_powers_of_i_omega():
    rotor = overhung_rotor()
    f = np.array([5.0, 40.0, 170.0])
    w = 2 * math.pi * f
    args = (rotor, f, "n16.ux", "n4.ux")
    r = _complex(frequency_response(*args, quantity="receptance"))
    assert _complex(frequency_response(*args, quantity="mobility")) == pytest.approx(1j * w * r)
    assert _complex(frequency_response(*args, quantity="accelerance")) == pytest.approx(-w**2 * r)


def test_reciprocity_at_rest_and_with_gyroscopic_coupling():
    rig = default_rig().build({})
    f = np.array([20.0, 70.5, 211.5])
    a, b = "h1.y", "n3.ux"
    ab = _complex(rig.frequency_response(f, a, b))
    ba = _complex(rig.frequency_response(f, b, a))
    assert ab == pytest.approx(ba, rel=1e-8)
    rotor = overhung_rotor()
    fwd = _complex(frequency_response(rotor, f, "n16.ux", "n16.uy", speed_rpm=3000.0))
    back = _complex(frequency_response(rotor, f, "n16.uy", "n16.ux", speed_rpm=-3000.0))
    same = _complex(frequency_response(rotor, f, "n16.uy", "n16.ux", speed_rpm=3000.0))
    assert fwd == pytest.approx(back, rel=1e-8)
    assert np.abs(fwd - same).max() > 0.1 * np.abs(fwd).max()  # the spin breaks plain reciprocity


def test_columns_match_an_estimated_frf():
    from rotorkit.signals.frf import FRF
    h = frequency_response(overhung_rotor(), [10.0, 200.0], "n16.ux", "n16.ux")
    est = FRF(np.array([1.0]), np.array([1j]), np.array([1.0]), "H1", 1).to_dataframe()
    assert list(h.columns) == [c for c in est.columns if c != "coherence"]
    z = _complex(h)
    assert h["phase_deg"].to_numpy() == pytest.approx(np.degrees(np.angle(z)))


def test_force_pair_is_the_difference_of_point_forces():
    rig = default_rig().build({})
    shaft_b = f"n{rig.node_at(rig.bearings[1].position)}.uy"
    f = [70.5, 141.0, 211.5]
    pair = _complex(rig.frequency_response(f, {"h1.y": 1.0, shaft_b: -1.0}, "h1.y"))
    single = _complex(rig.frequency_response(f, "h1.y", "h1.y")) - _complex(
        rig.frequency_response(f, shaft_b, "h1.y"))
    assert pair == pytest.approx(single, rel=1e-10)


def test_resonance_of_the_frf_is_the_modal_frequency():
    rotor = overhung_rotor()
    fn = float(rotor.modal(0.0, 2)["frequency_hz"].iloc[0])
    h = frequency_response(rotor, [0.999 * fn, 1.001 * fn], "n16.ux", "n16.ux", quantity="receptance")
    # undamped: the receptance changes sign through the first natural frequency
    assert h["real"].iloc[0] * h["real"].iloc[1] < 0
    assert h["magnitude"].min() > 100 * frequency_response(
        rotor, [0.5 * fn], "n16.ux", "n16.ux", quantity="receptance")["magnitude"].iloc[0]


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"frequencies_hz": [-1.0]}, r"frequencies_hz contains -1 Hz; valid range: >= 0 Hz"),
    ({"frequencies_hz": [np.nan]}, r"frequencies_hz contains nan Hz"),
    ({"response": "n99.ux"}, r"response = 'n99.ux' is not one of the rotor's freedoms"),
    ({"excitation": "h7.y"}, r"excitation freedom 'h7.y' is not one of"),
    ({"excitation": {}}, r"excitation must be a freedom's label"),
    ({"excitation": {"n1.ux": 0.0}}, r"only zero weights"),
    ({"excitation": {"n1.ux": math.inf}}, r"excitation weight of 'n1.ux'"),
    ({"quantity": "compliance"}, r"quantity = 'compliance' is not one of"),
    ({"speed_rpm": math.nan}, r"speed_rpm"),
    ({"modal_damping": 1.0}, r"modal_damping = 1.0 is out of range; valid range: 0 <= modal_damping < 1"),
    ({"modal_damping": -0.01}, r"modal_damping = -0.01 is out of range"),
])
def test_bad_input_names_the_parameter(kwargs, match):
    args = {"frequencies_hz": [10.0], "excitation": "n1.ux", "response": "n1.ux"} | kwargs
    with pytest.raises(ValueError, match=match):
        frequency_response(overhung_rotor(), args.pop("frequencies_hz"), args.pop("excitation"),
                           args.pop("response"), **args)


def test_free_torsion_at_rest_is_refused_not_returned():
    rotor = overhung_rotor()
    with pytest.raises(ValueError, match="singular for this excitation"):
        frequency_response(rotor, [0.0], "n16.rz", "n16.rz")
    # a lateral response of the same rotor at rest is unaffected by its free torsion
    assert frequency_response(rotor, [0.0], "n16.ux", "n16.ux", quantity="receptance")[
        "real"].iloc[0] > 0
    assert rk.frequency_response is frequency_response


def test_plot_frf_lays_a_model_over_a_test():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotorkit.plotting.signals import plot_frf

    f = np.linspace(1.0, 300.0, 300)
    model = frequency_response(overhung_rotor(), f, "n16.ux", "n16.ux", modal_damping=0.02)
    fig, (ax, ax_phase) = plt.subplots(2, 1)
    plot_frf(model, ax)
    line = ax.get_lines()[0]
    assert line.get_label() == "model"
    np.testing.assert_allclose(line.get_ydata(), model["magnitude"])
    plot_frf(model, ax_phase, quantity="phase", label="model, phase")
    np.testing.assert_allclose(ax_phase.get_lines()[0].get_ydata(), model["phase_deg"])
    with pytest.raises(ValueError, match="a model's frequency response has none"):
        plot_frf(model, ax, quantity="coherence")
    with pytest.raises(ValueError, match=r"result has no column\(s\) \['imag', 'real'\]"):
        plot_frf(model[["frequency_hz", "magnitude"]], ax)
    plt.close(fig)
