"""Nothing silent (issue 13): a table of bad inputs across the public API and the command line.

Every case is one call with one bad argument (or a legal but suspect one) and what it must give:
an exception of exactly the stated type, or a warning of the stated category, whose message
names the parameter (the ``param`` column, checked literally) and matches a pattern (the value,
and where it makes sense the unit and the valid range). A call that returns without either, or
that raises a raw numpy / scipy / pandas / Python error, fails its case. Holes in modules other
engineers own are ``xfail(strict=True)`` with the owner in the reason: each passes (and so
fails the strict mark) once its owner fixes it.

The dynamics API has its own table (tests/test_simulate_bad_input.py); the cases here only
touch it. The study API and stores: tests/test_studies_inputs.py, test_studies_faults.py.

Physical limits: ISO 76:2006 (4.2 GPa contact stress at the static load rating C0) and the Hertz
solution (:mod:`rotorkit.bearings.capacity`).
"""

from __future__ import annotations

import functools
import math
import re
import subprocess
import sys
import warnings
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

import rotorkit as rk
from rotorkit import signals as sig
from rotorkit.cli import main
from rotorkit.paths import data_dir
from rotorkit.widgets import (
    bearing_dynamics_explorer,
    bearing_explorer,
    diagnosis_explorer,
    rig_run_up_explorer,
    rotor_explorer,
)

NAN, INF = math.nan, math.inf
PW = rk.PlausibilityWarning


# ----------------------------------------------------------------------------- the table's cells
class Lazy:
    """An argument built (once) when the first case that needs it runs: a rotor, an FRF, ..."""

    def __init__(self, make):
        self.make, self.__name__ = make, make.__name__

    @functools.cached_property
    def value(self):
        return self.make()

    def resolve(self, tmp_path: Path):
        return self.value

    def __repr__(self) -> str:
        return self.__name__


class TmpFile(Lazy):
    """A path in the case's ``tmp_path``, written by ``make(path)`` (or left missing)."""

    def __init__(self, name: str, make=None):
        self.name, self.make, self.__name__ = name, make, name

    def resolve(self, tmp_path: Path):
        path = tmp_path / self.name
        if self.make is not None:
            self.make(path)
        return path


_counts: Counter = Counter()


def case(func, param: str, expected: type, match: str, /, *args, **kwargs):
    """One row: ``func(*args, **kwargs)`` must raise ``expected`` (or warn, for a Warning) with a
    message that contains ``param`` and matches ``match``."""
    name = getattr(func, "__qualname__", getattr(func, "__name__", repr(func)))
    _counts[name, param] += 1
    return pytest.param(func, args, kwargs, param, expected, match,
                        id=f"{name}-{param}-{_counts[name, param]}")


def hole(row, reason: str):
    """A case that shows a hole in a module someone else is editing: strict xfail naming the owner."""
    return pytest.param(*row.values, id=row.id,
                        marks=pytest.mark.xfail(strict=True, reason=reason))


def _call(func, args, kwargs, tmp_path):
    args = [a.resolve(tmp_path) if isinstance(a, Lazy) else a for a in args]
    kwargs = {k: v.resolve(tmp_path) if isinstance(v, Lazy) else v for k, v in kwargs.items()}
    return func(*args, **kwargs)


# ----------------------------------------------------------------------------- shared inputs
B = rk.BallBearing.from_catalog("6205")
D = B.ball_diameter
GEOMETRY = {"ball_diameter": D, "pitch_diameter": B.pitch_diameter, "n_balls": 9,
            "inner_groove_radius": B.inner_groove_radius,
            "outer_groove_radius": B.outer_groove_radius}
SECTION = rk.ShaftSection(0.5, 0.02, n_elements=4)
SHAFT = rk.Shaft([SECTION])
SUPPORTS = [rk.LinearBearing(0.0, 1e7, 1e7), rk.LinearBearing(0.5, 1e7, 1e7)]
SPALL = rk.Spall("outer", 0.5e-3, 2e-3, 20e-6)
#: What every check of a bearing argument says when it is given a designation instead.
BB_STR = (r"must be a rotorkit.BallBearing \(e.g. BallBearing.from_catalog\('6205'\)\); "
          r"got '6205' of type str")

FS = 2000.0
T = np.arange(4096) / FS
X = np.sin(2 * np.pi * 50.0 * T) + 0.1 * np.random.default_rng(13).standard_normal(T.size)
SPEED = np.full(T.size, 600.0)                                   # rpm, 10 Hz
TACHO = (np.mod(10.0 * T, 1.0) < 0.1).astype(float)              # one pulse per revolution
FLAT = np.zeros(T.size)
FLAT_MSG = r"is flat \(zero variance: every sample is 0\); it has no spectral kurtosis"


def bearing(**changes):
    return rk.BallBearing(**{**GEOMETRY, **changes})


@Lazy
def ROTOR():
    return rk.Rotor(SHAFT, discs=[rk.Disc.from_geometry(0.25, 0.1, 0.02, unbalance=1e-4)],
                    bearings=SUPPORTS)


@Lazy
def BALANCED_ROTOR():
    return rk.Rotor(SHAFT, discs=[rk.Disc.from_geometry(0.25, 0.1, 0.02)], bearings=SUPPORTS)


@Lazy
def CAMPBELL():
    return ROTOR.value.campbell([0.0, 3000.0, 6000.0], 2)


@Lazy
def SYSTEM():
    bearings = [rk.BallBearingSupport(0.0, B, damping=100.0),
                rk.BallBearingSupport(0.3, B, damping=100.0)]
    rotor = rk.Rotor(rk.Shaft([rk.ShaftSection(0.3, 0.025, n_elements=2)]),
                     discs=[rk.Disc.from_geometry(0.15, 0.12, 0.03, unbalance=1e-4)],
                     bearings=bearings)
    return rk.RotorBearingSystem(rotor.rigid())


def _impact_test() -> tuple[np.ndarray, np.ndarray]:
    """An impulse and the acceleration of a 100 Hz, 2 % damped oscillator (fs = 2 kHz)."""
    n = 2048
    t = np.arange(n) / FS
    force = np.zeros(n)
    force[0] = 1.0
    wn, zeta = 2 * np.pi * 100.0, 0.02
    wd = wn * math.sqrt(1 - zeta**2)
    response = np.exp(-zeta * wn * t) * np.sin(wd * t)
    return force, response


FORCE, RESPONSE = _impact_test()


@Lazy
def FRF():
    return sig.frf(FORCE, RESPONSE, FS)


@Lazy
def TRACK():
    return sig.order_track(X, FS, speed_rpm=SPEED)


@Lazy
def RECORD():
    return rk.load_cwru("outer")


def _cwru_excerpt(seconds: float = 4.0) -> np.ndarray:
    rec = RECORD.value
    return rec.signal[: round(seconds * rec.fs)]


CWRU_FS = 12000.0


# ----------------------------------------------------------------------------- bearings
BEARING_CASES = [
    case(bearing, "ball_diameter", ValueError, r"must be a real number in m; got '7.94e-3'",
         ball_diameter="7.94e-3"),
    case(bearing, "ball_diameter", ValueError, r"= nan m is not finite", ball_diameter=NAN),
    case(bearing, "ball_diameter", ValueError, r"= -0.001 m is out of range; valid range: > 0 m",
         ball_diameter=-1e-3),
    case(bearing, "pitch_diameter", ValueError, r"is out of range; valid range: > ball_diameter",
         pitch_diameter=D),
    case(bearing, "n_balls", ValueError, r"must be an integer >= 3; got True", n_balls=True),
    case(bearing, "n_balls", ValueError, r"must be an integer >= 3; got '9'", n_balls="9"),
    case(bearing, "n_balls", ValueError, r"= 40 do not fit.*valid range: 3 to 15 balls", n_balls=40),
    case(bearing, "inner_groove_radius", ValueError,
         r"= 0.00397 m is out of range; valid range: \(0.00397, 0.00794\] m", inner_groove_radius=D / 2),
    case(bearing, "outer_groove_radius", ValueError, r"= 0.01588 m is out of range",
         outer_groove_radius=2 * D),
    case(bearing, "contact_angle", ValueError,
         r"= -0.1 rad is out of range; valid range: \[0, 1.5708\) rad", contact_angle=-0.1),
    case(bearing, "diametral_clearance", ValueError, r"= nan m is not finite",
         diametral_clearance=NAN),
    case(bearing, "diametral_clearance", ValueError, r"valid range: \[0, 0.00794\) m",
         diametral_clearance=D),
    case(bearing, "material", ValueError, r"must be a rotorkit.Material; got None", material=None),
    case(bearing, "bore", ValueError, r"= inf m is not finite", bore=INF),
    case(bearing, "outside_diameter", ValueError, r"valid range: > outer raceway diameter",
         outside_diameter=0.03),
    case(bearing, "width", ValueError, r"= -0.015 m is out of range", width=-0.015),
    case(bearing, "name", ValueError, r"must be a string.*got 6205", name=6205),
    case(rk.BallBearing.from_catalog, "designation", ValueError,
         r"'9999' is not in the bearing catalogue.*Available series", "9999"),
    case(rk.BallBearing.from_catalog, "designation", ValueError, r"must be a non-empty string", 6205),
    case(rk.BallBearing.from_catalog, "designation", ValueError, r"must be a non-empty string", "  "),
    case(rk.BallBearing.from_catalog, "diametral_clearance", ValueError, r"= -1e-06 m is out of range",
         "6205", diametral_clearance=-1e-6),
    case(rk.BallBearing.from_catalog, "diametral_clearance", ValueError, r"must be a real number in m",
         "6205", diametral_clearance="10e-6"),
    case(rk.BallBearing.from_catalog, "material", ValueError, r"must be a rotorkit.Material",
         "6205", material="steel"),
    case(rk.BallBearing.with_clearance, "diametral_clearance", ValueError, r"= nan m is not finite",
         B, NAN),
    case(rk.BallBearing.replace, "n_balls", ValueError, r"= 2 is out of range", B, n_balls=2),
    case(rk.BallBearing.replace, "colour", ValueError, r"is not a BallBearing field; valid:.*n_balls",
         B, colour="red"),
    case(rk.catalog_row, "designation", ValueError, r"close matches: 6205", "62O5"),
    case(rk.catalog_row, "designation", ValueError, r"must be a non-empty string.*got None", None),
    case(rk.Material, "youngs_modulus", ValueError, r"= -1 Pa is out of range; valid range: > 0 Pa",
         -1.0, 0.3, 7850.0),
    case(rk.Material, "poissons_ratio", ValueError, r"= 0.5 \(dimensionless\) is out of range; "
         r"valid range: \(-1, 0.5\)", 210e9, 0.5, 7850.0),
    case(rk.Material, "poissons_ratio", ValueError, r"= nan .* is not finite", 210e9, NAN, 7850.0),
    case(rk.Material, "density", ValueError, r"must be a real number in kg/m\^3; got '7850'",
         210e9, 0.3, "7850"),
    case(rk.Material, "name", ValueError, r"must be a string", 210e9, 0.3, 7850.0, name=None),
    case(rk.contact_stiffness, "method", ValueError, r"'hertz' is not known; valid values: exact, "
         "brewe-hamrock", B, method="hertz"),
    case(rk.contact_stiffness, "bearing", ValueError, BB_STR, "6205"),
    case(rk.contact_ellipse, "ball_load", ValueError, r"= -1 N is out of range; valid range: >= 0 N",
         B, -1.0),
    case(rk.contact_ellipse, "race", ValueError, r"'cage' is not known; valid values: 'inner', 'outer'",
         B, 100.0, race="cage"),
    case(rk.contact_ellipse, "bearing", ValueError, BB_STR,
         "6205", 100.0),
    case(rk.contact_ellipse, "ball_load", ValueError, r"= 1e\+07 N on the inner race of the 6205: .*"
         r"more than the ball's radius, where Hertz theory does not apply; valid range: ball_load up "
         r"to [\d.]+e\+04 N", B, 1e7),
    case(rk.contact_ellipse, "ball_load", PW, r"= 1e\+04 N.*beyond ISO 76's 4.2 GPa", B, 1e4),
    case(rk.contact_geometry, "bearing", ValueError, BB_STR, "6205"),
    case(rk.ellipticity, "rx", ValueError, r"= -1 m is out of range; valid range: > 0 m", -1.0, 1.0),
    case(rk.ellipticity, "ry", ValueError, r"must be a real number in m", 1.0, "1"),
    case(rk.ellipticity, "method", ValueError, r"'brewe' is not known", 1.0, 2.0, method="brewe"),
    case(rk.effective_modulus, "material_1", ValueError, r"must be a rotorkit.Material; got 'steel'",
         "steel"),
    case(rk.effective_modulus, "material_2", ValueError, r"must be a rotorkit.Material or None; "
         r"got 210000000000.0 of type float", rk.STEEL, 210e9),
    case(rk.static_load_distribution, "radial_load", ValueError, r"= nan N is not finite", B, NAN),
    case(rk.static_load_distribution, "radial_load", ValueError,
         r"= -5 N is out of range; valid range: >= 0 N \(give the direction with load_angle", B, -5.0),
    case(rk.static_load_distribution, "radial_load", ValueError, r"must be a real number in N; got "
         "'1000'", B, "1000"),
    case(rk.static_load_distribution, "radial_load", ValueError, r"a 2-vector \(Fx, Fy\) in N; got "
         r"shape \(3,\)", B, [1.0, 2.0, 3.0]),
    case(rk.static_load_distribution, "cage_angle", ValueError, r"= inf rad is not finite", B, 1000.0,
         cage_angle=INF),
    case(rk.static_load_distribution, "load_angle", ValueError, r"must be a real number in rad",
         B, 1000.0, load_angle="down"),
    case(rk.static_load_distribution, "radial_load", ValueError, r"= 1e\+12 N .* Hertz theory does "
         r"not apply; valid range: ball loads up to", B, 1e12),
    case(rk.static_load_distribution, "radial_load", PW, r"= 2e\+04 N .*static load rating C0 = "
         "7648 N", B, 2e4),
    case(rk.static_load_distribution, "method", ValueError, r"'fast' is not known", B, 1000.0,
         method="fast"),
    case(rk.static_load_distribution, "bearing", ValueError, r"must be a rotorkit.BallBearing",
         "6205", 1000.0),
    case(rk.average_radial_stiffness, "radial_load", ValueError, r"= 0 N is out of range for a "
         r"linearised ball bearing; valid range: > 0 N", B, 0.0),
    case(rk.average_radial_stiffness, "n_positions", ValueError, r"= 0 is out of range; valid range: "
         "integer >= 1", B, 1000.0, n_positions=0),
    case(rk.average_radial_stiffness, "n_positions", ValueError, r"must be an integer", B, 1000.0,
         n_positions=2.5),
    case(rk.average_radial_stiffness, "radial_load", PW, r"static load rating C0", B, 2e4),
    case(rk.radial_load_sweep, "radial_loads", ValueError, r"must be a non-empty array of loads > 0 N",
         [B], []),
    case(rk.radial_load_sweep, "radial_loads", ValueError, r"> 0 N", [B], [100.0, -1.0]),
    case(rk.radial_load_sweep, "bearings", ValueError, r"is empty; give at least one", [], [100.0]),
    case(rk.radial_load_sweep, "bearings", ValueError, r"must be a sequence of BallBearing.*in a list",
         B, [100.0]),
    case(rk.radial_load_sweep, "bearings[1]", ValueError, BB_STR,
         [B, "6205"], [100.0]),
    case(rk.radial_load_sweep, "method", ValueError, r"'x' is not known", [B], [100.0], method="x"),
    case(rk.radial_load_sweep, "radial_load", ValueError, r"= 1e\+07 N .*Hertz theory", [B], [1e7]),
    case(rk.radial_load_sweep, "static_load_rating_n", PW, r"exceed the bearing's static load rating "
         "C0", [B], [2e4]),
    case(rk.static_load_rating, "bearing", ValueError, r"must be a rotorkit.BallBearing", "6205"),
    case(rk.static_load_rating, "method", ValueError, r"'x' is not known", B, "x"),
    case(rk.tilt_stiffness, "radial_load", ValueError, r"= 0 N is out of range.*valid range: > 0 N",
         B, 0.0),
    case(rk.tilt_stiffness, "radial_load", ValueError, r"= nan N is not finite", B, NAN),
    case(rk.tilt_stiffness, "n_positions", ValueError, r"= 0 is out of range", B, 100.0,
         n_positions=0),
    case(rk.tilt_stiffness, "bearing", ValueError, BB_STR,
         "6205", 100.0),
    case(rk.tilt_stiffness, "radial_load", PW, r"static load rating C0", B, 2e4, n_positions=1),
    case(rk.defect_frequencies, "inner_rpm", ValueError, r"must be a real number in rpm; got '1797'",
         B, "1797"),
    case(rk.defect_frequencies, "inner_rpm", ValueError, r"= nan rpm is not finite", B, NAN),
    case(rk.defect_frequencies, "outer_rpm", ValueError, r"contains inf rpm; every entry must be "
         "finite", B, 1797.0, [0.0, INF]),
    case(rk.defect_frequencies, "bearing", ValueError, r"must be a rotorkit.BallBearing", "6205",
         1797.0),
    case(rk.defect_harmonics, "fmax", ValueError, r"= 0 Hz is out of range; valid range: > 0 Hz",
         B, 1797.0, 0.0),
    case(rk.defect_harmonics, "n_sidebands", ValueError, r"= -1 is out of range; valid range: integer "
         ">= 0", B, 1797.0, 500.0, n_sidebands=-1),
    case(rk.defect_harmonics, "faults", ValueError, r"\('race',\) is invalid; valid: a non-empty "
         "subset", B, 1797.0, 500.0, faults=("race",)),
    case(rk.defect_harmonics, "faults", ValueError, r"is invalid", B, 1797.0, 500.0, faults=()),
    case(rk.defect_harmonics, "inner_rpm", ValueError, r"must be scalars \(rpm\)", B,
         [1797.0, 1000.0], 500.0),
    case(rk.defect_harmonics, "inner_rpm", ValueError, r"must be a real number in rpm", B, "1797",
         500.0),
    case(rk.bearing_report, "radial_load", ValueError, r"= 0 N is out of range; valid range: > 0 N",
         "6205", 0.0, 1797.0),
    case(rk.bearing_report, "speed_rpm", ValueError, r"= nan rpm is not finite", "6205", 1000.0, NAN),
    case(rk.bearing_report, "diametral_clearance", ValueError, r"= -1 m is out of range",
         "6205", 1000.0, 1797.0, diametral_clearance=-1.0),
    case(rk.bearing_report, "designation", ValueError, r"'9999' is not in the bearing catalogue",
         "9999", 1000.0, 1797.0),
    case(rk.bearing_report, "bearing", ValueError, r"must be a rotorkit.BallBearing or a catalogue "
         r"designation \(e.g. '6205'\); got None", None, 1000.0, 1797.0),
    case(rk.bearing_report, "radial_load", PW, r"static load rating C0", "6205", 2e4, 1797.0),
    case(rk.bearing_report, "method", ValueError, r"'x' is not known", "6205", 1000.0, 1797.0,
         method="x"),
    case(rk.Defect, "race", ValueError, r"'cage' is not one of \('outer', 'inner', 'ball'\)",
         "cage", 0.1, 1e-5),
    case(rk.Defect, "width", ValueError, r"= 0 rad is out of range; valid range: > 0 rad",
         "outer", 0.0, 1e-5),
    case(rk.Defect, "width", ValueError, r"= 7 rad is wider than the outer circumference; valid "
         r"range: \(0, 2 pi\] rad", "outer", 7.0, 1e-5),
    case(rk.Defect, "width", ValueError, r"must be a real number in rad", "outer", "0.1", 1e-5),
    case(rk.Defect, "depth", ValueError, r"= -1 m is out of range", "outer", 0.1, -1.0),
    case(rk.Defect, "kind", ValueError, r"'crack' is not one of", "outer", 0.1, 1e-5, kind="crack"),
    case(rk.Defect, "shape", ValueError, r"'square' is not one of", "outer", 0.1, 1e-5,
         shape="square"),
    case(rk.Defect, "ball", ValueError, r"= -1 is out of range", "ball", 0.1, 1e-5, ball=-1),
    case(rk.Defect.from_length, "length", ValueError, r"= 1 m is wider than the outer circumference",
         "outer", 1.0, 1e-5, B),
    case(rk.Defect.from_length, "bearing", ValueError, r"must be a rotorkit.BallBearing",
         "outer", 1e-3, 1e-5, "6205"),
    case(rk.Waviness, "race", ValueError, r"'ball' is not one of \('outer', 'inner'\)", "ball", 3,
         1e-6),
    case(rk.Waviness, "order", ValueError, r"= 0 is out of range; valid range: integer >= 1",
         "outer", 0, 1e-6),
    case(rk.Waviness, "amplitude", ValueError, r"= 0 m is out of range", "outer", 3, 0.0),
    case(rk.Spall, "race", ValueError, r"'ball' is not one of \('outer', 'inner'\)", "ball", 1e-3,
         1e-3, 1e-5),
    case(rk.Spall, "length", ValueError, r"= -0.001 m is out of range", "outer", -1e-3, 1e-3, 1e-5),
    case(rk.Spall, "width", ValueError, r"= nan m is not finite", "outer", 1e-3, NAN, 1e-5),
    case(rk.ball_path_drop, "angles", ValueError, r"contains nan rad", SPALL, B, [0.0, NAN]),
    case(rk.ball_path_drop, "length", ValueError, r"is longer than half the outer raceway",
         rk.Spall("outer", 0.1, 2e-3, 20e-6), B, [0.0]),
    case(rk.ball_path_drop, "defect", ValueError, r"must be a rotorkit Spall; got str", "spall", B,
         [0.0]),
    case(rk.ball_centrifugal_force, "speed_rpm", ValueError, r"= nan rpm is not finite", B, NAN),
    case(rk.ball_centrifugal_force, "slip", ValueError, r"= 1 .*is out of range; valid range: \[0, 1\)",
         B, 1000.0, slip=1.0),
    case(rk.ball_centrifugal_force, "bearing", ValueError, r"must be a rotorkit.BallBearing", "6205",
         1000.0),
]


# ----------------------------------------------------------------------------- rotor
def section(**changes):
    return rk.ShaftSection(**{"length": 0.5, "outer_diameter": 0.02, **changes})


def rotor_with(**changes):
    return rk.Rotor(**{"shaft": SHAFT, "bearings": SUPPORTS, **changes})


ROTOR_CASES = [
    case(section, "length", ValueError, r"= 0 m is out of range; valid range: > 0 m", length=0.0),
    case(section, "length", ValueError, r"must be a real number in m", length="0.5"),
    case(section, "outer_diameter", ValueError, r"= -0.02 m is out of range", outer_diameter=-0.02),
    case(section, "inner_diameter", ValueError, r"= 0.03 m is out of range", inner_diameter=0.03),
    case(section, "n_elements", ValueError, r"= 0 is out of range; valid range: integer >= 1",
         n_elements=0),
    case(section, "material", ValueError, r"must be a rotorkit Material; got 'steel'",
         material="steel"),
    case(section, "start", ValueError, r"= -1 m is out of range", start=-1.0),
    case(rk.Shaft, "sections", ValueError, r"must hold at least one ShaftSection", []),
    case(rk.Shaft, "sections[0]", ValueError, r"must be a ShaftSection; got 1.0", [1.0]),
    case(rk.Shaft, "theory", ValueError, r"'euler' is not one of", [SECTION], theory="euler"),
    case(rk.Disc, "mass", ValueError, r"= -1 kg is out of range; valid range: >= 0 kg",
         0.1, -1.0, 0.01, 0.01),
    case(rk.Disc, "unbalance", ValueError, r"= nan kg m is not finite", 0.1, 1.0, 0.01, 0.01,
         unbalance=NAN),
    case(rk.Disc, "position", ValueError, r"= nan m is not finite", NAN, 1.0, 0.01, 0.01),
    case(rk.Disc.from_geometry, "inner_diameter", ValueError, r"= 0.2 m is out of range",
         0.1, 0.1, 0.02, inner_diameter=0.2),
    case(rk.Disc.from_geometry, "width", ValueError, r"= -0.02 m is out of range", 0.1, 0.1, -0.02),
    case(rk.Unbalance, "mass", ValueError, r"= -0.001 kg is out of range", 0.1, -1e-3, 0.01),
    case(rk.Unbalance, "eccentricity", ValueError, r"must be a real number in m", 0.1, 1e-3, "0.01"),
    case(rk.PointMass, "mass", ValueError, r"= -1 kg is out of range", 0.1, -1.0),
    case(rk.Housing, "mass", ValueError, r"= 0 kg is out of range; valid range: > 0 kg", 0.0, 1e6, 1e6),
    case(rk.Housing, "kxx", ValueError, r"= -1e\+06 N/m is out of range", 1.0, -1e6, 1e6),
    case(rk.LinearBearing, "kxx", ValueError, r"= nan N/m is not finite", 0.0, NAN, 1e6),
    case(rk.LinearBearing, "kxy", ValueError, r"must be a real number in N/m", 0.0, 1e6, 1e6, kxy="1"),
    case(rk.LinearBearing, "housing", ValueError, r"must be a Housing or None; got 'h'", 0.0, 1e6,
         1e6, housing="h"),
    case(rk.BallBearingSupport, "bearing", ValueError, r"must be a rotorkit BallBearing; got '6205'",
         0.0, "6205"),
    case(rk.BallBearingSupport, "radial_load", ValueError, r"= -1 N is out of range", 0.0, B,
         radial_load=-1.0),
    case(rk.BallBearingSupport, "n_positions", ValueError, r"= 0 is out of range", 0.0, B,
         radial_load=1000.0, n_positions=0),
    case(rk.BallBearingSupport, "damping", ValueError, r"= -1 N s/m is out of range", 0.0, B,
         damping=-1.0),
    case(rk.Bushing, "tilt_stiffness", ValueError, r"= -1 N m/rad is out of range", 0.0, -1.0),
    case(rk.Belt, "torsional_stiffness", ValueError, r"= -1 N m/rad is out of range",
         0.0, 1e5, 1e5, -1.0),
    case(rk.Rotor, "shaft", ValueError, r"must be a rotorkit Shaft; got 'shaft'", "shaft"),
    case(rotor_with, "Disc position", ValueError, r"= 0.6 m is off the shaft; valid range: "
         r"\[0, 0.5\] m", discs=[rk.Disc(0.6, 1.0, 0.01, 0.01)]),
    case(rotor_with, "gravity", ValueError, r"= -9.81 m/s\^2 is out of range", gravity=-9.81),
    case(rotor_with, "extra_nodes", ValueError, r"contains nan m", extra_nodes=[NAN]),
    case(rotor_with, "rotor element", ValueError, r"unknown rotor element 'x'; valid types: Disc",
         elements=["x"]),
    case(rotor_with, "discs", ValueError, r"must be a sequence",
         discs=rk.Disc(0.1, 1.0, 0.01, 0.01)),
    case(rotor_with, "radial_load", ValueError, r"= 1e\+07 N .*Hertz theory does not apply",
         bearings=[rk.BallBearingSupport(0.0, B, radial_load=1e7),
                   rk.BallBearingSupport(0.5, B, radial_load=1e3)]),
    case(rk.Rotor.static_deflection, "bearings", ValueError, r"not supported laterally.*add bearings",
         rk.Rotor(SHAFT)),
    case(rk.Rotor.modal, "speed_rpm", ValueError, r"= nan rpm is not finite", ROTOR, NAN),
    case(rk.Rotor.modal, "speed_rpm", ValueError, r"must be a real number in rpm", ROTOR, "1000"),
    case(rk.Rotor.modal, "n_modes", ValueError, r"= 0 is out of range; valid range: integer >= 1",
         ROTOR, 1000.0, n_modes=0),
    case(rk.Rotor.modal, "method", ValueError, r"'fast' is not one of \('full', 'reduced'\)",
         ROTOR, 1000.0, method="fast"),
    case(rk.Rotor.modal, "rigid_threshold", ValueError, r"= 2 \(fraction\) is out of range; valid "
         r"range: \[0, 1\]", ROTOR, 1000.0, rigid_threshold=2.0),
    case(rk.Rotor.modal, "n_basis", ValueError, r"= 0 is out of range", ROTOR, 1000.0,
         method="reduced", n_basis=0),
    case(rk.Rotor.modal, "colour", TypeError, r"unexpected keyword argument 'colour'", ROTOR, 0.0,
         colour="red"),
    case(rk.Rotor.campbell, "speeds_rpm", ValueError, r"is empty; give at least one speed in rpm",
         ROTOR, []),
    case(rk.Rotor.campbell, "speeds_rpm", ValueError, r"contains nan rpm", ROTOR, [0.0, NAN]),
    case(rk.Rotor.campbell, "speeds_rpm", ValueError, r"must be an array of real numbers in rpm",
         ROTOR, "fast"),
    case(rk.Rotor.campbell, "n_extra", ValueError, r"= -1 is out of range", ROTOR, [0.0, 1000.0],
         n_extra=-1),
    case(rk.Rotor.campbell, "track", ValueError, r"must be True or False; got 'no'", ROTOR,
         [0.0, 1000.0], 2, track="no"),
    case(rk.Rotor.campbell, "n_modes", ValueError, r"= 500 is out of range \(lower it or use a finer "
         r"model\)", ROTOR, [0.0, 1000.0], n_modes=500),
    case(rk.shear_coefficient, "inner_diameter", ValueError, r"= 0.03 m is out of range",
         0.3, 0.03, 0.02),
    case(rk.shear_coefficient, "poissons_ratio", ValueError, r"= 0.7 .*is out of range",
         0.7, 0.0, 0.02),
    case(rk.shear_coefficient, "poissons_ratio", ValueError, r"must be a real number",
         "0.3", 0.0, 0.02),
    case(rk.Rotor.unbalance_response, "position", ValueError, r"= 2 m is off the shaft; valid "
         r"range: \[0, 0.5\] m", ROTOR, [0.0, 1000.0], 2.0),
    case(rk.Rotor.unbalance_response, "speeds_rpm", ValueError, r"contains nan rpm", ROTOR, [NAN],
         0.1),
    case(rk.Rotor.unbalance_response, "unbalance", ValueError, r"the rotor has no unbalance",
         BALANCED_ROTOR, [1000.0], 0.1),
    case(rk.unbalance_response, "rotor", ValueError, r"must be a rotorkit Rotor; got 'rotor'",
         "rotor", [1000.0], 0.1),
    case(rk.Rotor.node_at, "position", ValueError, r"= 0.123 m is not a node; nearest node at "
         "0.125 m", ROTOR, 0.123),
    case(rk.Rotor.node_at, "position", ValueError, r"= 5 m is off the shaft", ROTOR, 5.0),
    case(rk.Rotor.node_at, "position", ValueError, r"must be a real number in m", ROTOR, "0.1"),
    case(rk.critical_speeds, "orders", ValueError, r"contains 0; valid range: > 0 \(engine orders\)",
         CAMPBELL, orders=[0.0]),
    case(rk.critical_speeds, "orders", ValueError, r"contains nan", CAMPBELL, orders=[NAN]),
    case(rk.critical_speeds, "orders", ValueError, r"must be an array of real numbers", CAMPBELL,
         orders="1x"),
    case(rk.critical_speeds, "frequency", ValueError, r"'freq' is not a column of campbell_df",
         CAMPBELL, frequency="freq"),
    case(rk.critical_speeds, "campbell_df", ValueError, r"must be a DataFrame from campbell\(\); got "
         "str", "table"),
]


# ----------------------------------------------------------------------------- signals
SIGNAL_CASES = [
    case(sig.amplitude_spectrum, "fs", ValueError, r"= 0 Hz is out of range; valid range: > 0 Hz",
         X, 0.0),
    case(sig.amplitude_spectrum, "fs", ValueError, r"must be a real number in Hz; got '2000'", X,
         "2000"),
    case(sig.amplitude_spectrum, "x", ValueError, r"has 1 samples; valid range: at least 2 samples",
         [1.0], FS),
    case(sig.amplitude_spectrum, "x", ValueError, r"must be a 1-D array .*shape \(3, 3\)",
         np.zeros((3, 3)), FS),
    case(sig.amplitude_spectrum, "x", ValueError, r"contains nan signal unit", np.r_[X[:-1], NAN], FS),
    case(sig.amplitude_spectrum, "x", ValueError, r"must be an array of real numbers", ["a", "b"], FS),
    case(sig.amplitude_spectrum, "scaling", ValueError, r"'dB' is not valid; valid values: peak, rms",
         X, FS, scaling="dB"),
    case(sig.amplitude_spectrum, "window", ValueError, r"'nope' is not a window", X, FS, window="nope"),
    case(sig.amplitude_spectrum, "detrend", ValueError, r"'quadratic' is not valid; valid values: "
         "constant, linear", X, FS, detrend="quadratic"),
    case(sig.psd, "nperseg", ValueError, r"must be an integer >= 2; got 64.5", X, FS, nperseg=64.5),
    case(sig.psd, "nperseg", ValueError, r"= 1000000 samples is out of range; valid range: 2 <= "
         r"nperseg <= len\(x\) = 4096 samples", X, FS, nperseg=10**6),
    case(sig.psd, "overlap", ValueError, r"= 1 \(fraction of a segment\) is out of range; valid "
         r"range: \[0, 1\)", X, FS, overlap=1.0),
    case(sig.spectrogram, "nperseg", ValueError, r"= 8192 samples is out of range", X, FS,
         nperseg=8192),
    case(sig.spectrogram, "scaling", ValueError, r"'db' is not valid", X, FS, nperseg=256,
         scaling="db"),
    case(sig.spectrogram, "overlap", ValueError, r"= -0.1 .*is out of range", X, FS, nperseg=256,
         overlap=-0.1),
    case(sig.runup_waterfall, "speed_rpm", ValueError, r"give exactly one of speed_rpm .* or tacho",
         X, FS),
    case(sig.runup_waterfall, "speed_rpm", ValueError, r"contains -600 rpm; valid range: >= 0 rpm",
         X, FS, speed_rpm=-SPEED),
    case(sig.runup_waterfall, "speed_rpm", ValueError, r"has shape \(10,\) but x has shape \(4096,\)",
         X, FS, speed_rpm=SPEED[:10]),
    case(sig.runup_waterfall, "pulses_per_rev", ValueError, r"= 0 is out of range", X, FS,
         tacho=TACHO, pulses_per_rev=0, nperseg=512),
    case(sig.order_track, "speed_rpm", ValueError, r"give exactly one of speed_rpm", X, FS),
    case(sig.order_track, "speed_rpm", ValueError, r"covers 0 revolutions; valid input: at least",
         X, FS, speed_rpm=np.zeros_like(X)),
    case(sig.order_track, "samples_per_rev", ValueError, r"= 2 is out of range; valid range: integer "
         ">= 4", X, FS, speed_rpm=SPEED, samples_per_rev=2),
    case(sig.order_track, "max_order", ValueError, r"= -1 orders is out of range; valid range: "
         r"\(0, 32\) orders", X, FS, speed_rpm=SPEED, max_order=-1.0),
    case(sig.order_track, "min_speed_rpm", ValueError, r"= -1 rpm is out of range", X, FS,
         speed_rpm=SPEED, min_speed_rpm=-1.0),
    case(sig.order_track, "tacho", ValueError, r"is constant; valid input: a pulse train", X, FS,
         tacho=np.ones_like(X)),
    case(sig.order_track, "antialias", ValueError, r"must be True or False; got 'no'", X, FS,
         speed_rpm=SPEED, antialias="no"),
    case(sig.order_spectrum, "track", ValueError, r"must be an OrderTrack from order_track\(\); got "
         "'track' of type str", "track"),
    case(sig.order_spectrum, "revolutions_per_block", ValueError, r"= 0 rev is out of range", TRACK,
         revolutions_per_block=0.0),
    case(sig.order_spectrum, "revolutions_per_block", ValueError, r"= 1e\+06 rev is out of range; "
         r"valid range: \[0.0625, 20.48\d*\] rev for this track", TRACK, revolutions_per_block=1e6),
    case(sig.order_spectrum, "scaling", ValueError, r"'psd' is not valid; valid values: peak, rms",
         TRACK, scaling="psd"),
    case(sig.order_waterfall, "overlap", ValueError, r"= 1 .* is out of range", TRACK, overlap=1.0),
    case(sig.order_waterfall, "track", ValueError, r"must be an OrderTrack", None),
    case(sig.order_cut, "orders", ValueError, r"is empty; give at least one order", TRACK, []),
    case(sig.order_cut, "orders", ValueError, r"= -1 orders is out of range; valid range: \(0, 32\) "
         "orders", TRACK, [-1.0]),
    case(sig.order_cut, "band_bins", ValueError, r"= -1 is out of range", TRACK, [1.0], band_bins=-1),
    case(sig.order_cut, "track", ValueError, r"must be an OrderTrack", "track", [1.0]),
    case(sig.envelope, "band_hz", ValueError, r"= \(100, 50\) Hz is out of range; valid range: "
         r"f_low < f_high within \(0, 1000\) Hz", X, FS, (100.0, 50.0)),
    case(sig.envelope, "band_hz[0]", ValueError, r"= 0 Hz is out of range; valid range: \(0, 1000\) "
         "Hz", X, FS, (0.0, 100.0)),
    case(sig.envelope, "band_hz[1]", ValueError, r"= 1600 Hz is out of range", X, FS, (100.0, 1600.0)),
    case(sig.envelope, "band_hz", ValueError, r"must be a pair \(f_low, f_high\) in Hz", X, FS, "band"),
    case(sig.envelope, "order", ValueError, r"= 0 is out of range", X, FS, (100.0, 200.0), order=0),
    case(sig.envelope, "x", ValueError, r"has 10 samples; valid range: at least 64 samples", X[:10],
         FS, (100.0, 200.0)),
    case(sig.envelope_spectrum, "max_level", ValueError, r"= 0 is out of range", X, FS, max_level=0),
    case(sig.envelope_spectrum, "squared", ValueError, r"must be True or False; got 'yes'", X, FS,
         squared="yes"),
    case(sig.envelope_spectrum, "x", ValueError, FLAT_MSG, FLAT, FS),
    case(sig.squared_envelope_spectrum, "nperseg", ValueError, r"= 1 is out of range; valid range: "
         "integer >= 16", X, FS, nperseg=1),
    case(sig.squared_envelope_spectrum, "x", ValueError, r"has 4096 samples; valid range: at least "
         "8192 samples", X, FS, nperseg=8192),
    case(sig.kurtogram, "max_level", ValueError, r"= 0 is out of range", X, FS, max_level=0),
    case(sig.kurtogram, "max_level", ValueError, r"= 20 is out of range for 4096 samples; valid "
         "range: 1 <= max_level <= 7", X, FS, max_level=20),
    case(sig.kurtogram, "x", ValueError, FLAT_MSG, FLAT, FS),
    case(sig.frf, "force", ValueError, r"is zero at every sample.*no input", np.zeros_like(FORCE),
         RESPONSE, FS),
    case(sig.frf, "force", ValueError, r"is zero at every sample", np.zeros_like(FORCE), RESPONSE, FS,
         estimator="H2"),
    case(sig.frf, "response", ValueError, r"is zero at every sample", FORCE, np.zeros_like(RESPONSE),
         FS),
    case(sig.frf, "response", ValueError, r"has shape \(2047,\) but force has shape \(2048,\)",
         FORCE, RESPONSE[:-1], FS),
    case(sig.frf, "response", ValueError, r"must be a 2-D array", np.tile(FORCE, (2, 1)), RESPONSE, FS),
    case(sig.frf, "estimator", ValueError, r"'H3' is not valid; valid values: H1, H2", FORCE,
         RESPONSE, FS, estimator="H3"),
    case(sig.frf, "exponential_tau_s", ValueError, r"= 0 s is out of range; valid range: > 0 s",
         FORCE, RESPONSE, FS, exponential_tau_s=0.0),
    case(sig.frf, "fs", ValueError, r"= nan Hz is not finite", FORCE, RESPONSE, NAN),
    case(sig.identify_modes, "quantity", ValueError, r"'force' is not valid; valid values: "
         "displacement, velocity, acceleration", FRF, quantity="force"),
    case(sig.identify_modes, "band_factor", ValueError, r"= 0 \(half-power bandwidths\) is out of "
         "range", FRF, band_factor=0.0),
    case(sig.identify_modes, "result", ValueError, r"must be an FRF from frf\(\); got 'frf' of type "
         "str", "frf"),
    case(sig.pick_peaks, "fmin_hz", ValueError, r"= 200 Hz must be below fmax_hz = 100 Hz", FRF,
         fmin_hz=200.0, fmax_hz=100.0),
    case(sig.pick_peaks, "fmin_hz", ValueError, r"= 5000 Hz is out of range; valid range: below "
         r"fmax_hz \(default: the FRF's top frequency, 1000 Hz\)", FRF, fmin_hz=5000.0),
    case(sig.pick_peaks, "prominence", ValueError, r"= 0 decades is out of range", FRF,
         prominence=0.0),
    case(sig.pick_peaks, "n_modes", ValueError, r"= 0 is out of range", FRF, n_modes=0),
    case(sig.pick_peaks, "result", ValueError, r"must be an FRF", "frf"),
    case(sig.speed_from_tacho, "tacho", ValueError, r"is constant", np.ones(100), FS),
    case(sig.speed_from_tacho, "pulses_per_rev", ValueError, r"= 0 is out of range", TACHO, FS,
         pulses_per_rev=0),
    case(sig.speed_from_tacho, "hysteresis", ValueError, r"= 1.5 .* is out of range; valid range: "
         r"\[0, 1\)", TACHO, FS, hysteresis=1.5),
    case(sig.speed_from_tacho, "threshold", ValueError, r"= 100 V is out of range; valid range: "
         r"\(0, 1\] V", TACHO, FS, threshold=100.0),
    case(sig.speed_from_tacho, "tacho", ValueError, r"has 1 rising edge\(s\).*at least 2 pulses",
         np.r_[np.zeros(50), np.ones(5), np.zeros(50)], FS),
    case(sig.vold_kalman_order, "order", ValueError, r"= 0 orders is out of range", X, FS, 0.0,
         speed_rpm=SPEED),
    case(sig.vold_kalman_order, "order", ValueError, r"= 200 orders .* 2000 Hz, above fs/2 = 1000 Hz; "
         r"valid range: \(0, 100\) orders", X, FS, 200.0, speed_rpm=SPEED),
    case(sig.vold_kalman_order, "bandwidth_hz", ValueError, r"= 0 Hz is out of range", X, FS, 1.0,
         speed_rpm=SPEED, bandwidth_hz=0.0),
    case(sig.vold_kalman_order, "filter_order", ValueError, r"= 5 is out of range; valid range: 1 to "
         "4", X, FS, 1.0, speed_rpm=SPEED, filter_order=5),
    case(sig.vold_kalman_order, "speed_rpm", ValueError, r"give exactly one of speed_rpm", X, FS, 1.0),
    case(sig.vold_kalman_order, "speed_rpm", ValueError, r"is zero at every sample; nothing turns",
         X, FS, 1.0, speed_rpm=np.zeros_like(X)),
    case(sig.vold_kalman_order, "x", ValueError, r"has 4 samples; valid range: at least 8 samples",
         X[:4], FS, 1.0, speed_rpm=SPEED[:4]),
    case(sig.overall_levels, "velocity_band_hz[1]", ValueError, r"= 5000 Hz is out of range; valid "
         r"range: \(0, 1000\) Hz", X, FS, velocity_band_hz=(10.0, 5000.0)),
    case(sig.overall_levels, "resolution_hz", ValueError, r"the record is 2.05 s long, shorter than "
         r"the 10 s a frequency resolution of 0.1 Hz needs .*at least 0.488 Hz", X, FS,
         velocity_band_hz=(10.0, 500.0), resolution_hz=0.1),
    case(sig.overall_levels, "acceleration", ValueError, r"is flat \(zero variance", FLAT, FS),
    case(sig.overall_levels, "acceleration", ValueError, r"contains nan m/s\^2", np.r_[X[:-1], NAN], FS),
    case(sig.band_velocity_rms, "band_hz", ValueError, r"f_low < f_high", X, FS, (300.0, 100.0)),
    case(sig.synchronous_phasor, "angle", ValueError, r"give exactly one of tacho \(a pulse train\) and "
         r"angle", X, FS),
    case(sig.synchronous_phasor, "order", ValueError, r"order = 0 is out of range; valid range: "
         r"integer >= 1", X, FS, angle=2 * np.pi * 10.0 * T, order=0),
    case(sig.balance_correction, "trial_masses", ValueError, r"trial_masses = \[0.0\] kg: every trial "
         r"mass must be > 0 kg", [1e-3], [[2e-3]], [0.0], [0.0]),
    case(sig.acceleration_in_si, "unit", ValueError, r"= 'G' is not an acceleration unit rotorkit "
         r"knows; valid: 'm/s\^2', 'mm/s\^2', 'g'", X, "G"),
]


# ----------------------------------------------------------------------------- dynamics (a few)
DYNAMICS_CASES = [
    case(rk.RotorBearingSystem, "slip", ValueError, r"= -0.1 .*is out of range", ROTOR, slip=-0.1),
    case(rk.simulate, "duration", ValueError, r"= inf s is not finite", SYSTEM, 600.0, INF, 10e3,
         progress=False),
    case(rk.simulate, "fs_out", ValueError, r"= -10000 Hz is out of range", SYSTEM, 600.0, 0.02,
         -10e3, progress=False),
    case(rk.simulate, "outputs", ValueError, r"None", SYSTEM, 600.0, 0.02, 10e3, outputs=[None],
         progress=False),
    case(rk.ConstantSpeed, "rpm", ValueError, r"= inf rpm is not finite", INF),
    case(rk.RunUp, "end_rpm", ValueError, r"= -1000 rpm is out of range; valid range: >= 0 rpm",
         0.0, -1000.0, 2.0),
    case(rk.RunUp, "duration", ValueError, r"= 0 s is out of range; valid range: > 0 s",
         0.0, 1000.0, 0.0),
    case(rk.TabulatedSpeed, "rpm", ValueError, r"times and rpm must have the same length",
         [0.0, 1.0], [0.0]),
    case(rk.TabulatedSpeed, "times", ValueError, r"must be finite and strictly increasing",
         [1.0, 0.0], [0.0, 100.0]),
    case(rk.load_result, "path", FileNotFoundError, r"no such result file", TmpFile("missing.npz")),
    case(rk.load_result, "path", ValueError, r"must be a file path", 42),
]


# ----------------------------------------------------------------------------- diagnosis, data
def _write_npz(**arrays):
    def write(path):
        np.savez(path, **arrays)
    return write


def _write_text(text: str):
    def write(path):
        path.write_text(text)
    return write


SIGNAL_48K = np.random.default_rng(7).standard_normal(48000)

DIAGNOSIS_CASES = [
    case(rk.diagnose, "signal", PW, r"is flat.*verdict 'no usable signal'", np.zeros(48000), CWRU_FS,
         B, 1797.0),
    case(rk.diagnose, "signal", PW, r"not finite.*verdict 'no usable signal'",
         np.r_[SIGNAL_48K[:-1], NAN], CWRU_FS, B, 1797.0),
    case(rk.diagnose, "signal", PW, r"is clipped.*verdict 'no usable signal'",
         np.clip(SIGNAL_48K, -1.0, 1.0), CWRU_FS, B, 1797.0),
    case(rk.diagnose, "signal", ValueError, r"is 0.0833333 s long, 2.5 shaft revolutions at "
         r"shaft_rpm = 1797 rpm; valid range: at least 48 revolutions \(1.6 s\)", SIGNAL_48K[:1000],
         CWRU_FS, B, 1797.0),
    case(rk.diagnose, "signal", ValueError, r"must be a 1-D array of samples; got an array of shape "
         r"\(2, 24000\)", SIGNAL_48K.reshape(2, -1), CWRU_FS, B, 1797.0),
    case(rk.diagnose, "signal", ValueError, r"must be an array of real samples; got str", "abc",
         CWRU_FS, B, 1797.0),
    case(rk.diagnose, "signal", ValueError, r"must be an array of real samples; got ndarray of dtype "
         r"complex128 \(complex",
         SIGNAL_48K.astype(complex), CWRU_FS, B, 1797.0),
    case(rk.diagnose, "bearing", ValueError, r"must be a rotorkit.BallBearing \(e.g. BallBearing."
         r"from_catalog\('6205'\)\); got '6205'", SIGNAL_48K, CWRU_FS, "6205", 1797.0),
    case(rk.diagnose, "shaft_rpm", ValueError, r"= 0 rpm is out of range; valid range: > 0 rpm",
         SIGNAL_48K, CWRU_FS, B, 0.0),
    case(rk.diagnose, "shaft_rpm", ValueError, r"= -1797 rpm is out of range", SIGNAL_48K, CWRU_FS, B,
         -1797.0),
    case(rk.diagnose, "shaft_rpm", ValueError, r"must be a real number in rpm; got '1797'",
         SIGNAL_48K, CWRU_FS, B, "1797"),
    case(rk.diagnose, "shaft_rpm", ValueError, r"is out of range for fs = 1000 Hz.*valid range: "
         "shaft_rpm <", SIGNAL_48K, 1000.0, B, 1797.0),
    case(rk.diagnose, "fs", ValueError, r"= 0 Hz is out of range", SIGNAL_48K, 0.0, B, 1797.0),
    case(rk.diagnose, "band_hz", ValueError, r"= \(3000, 2000\) Hz is out of range; valid range: "
         r"0 <= f_low < f_high <= fs/2 = 6000 Hz", SIGNAL_48K, CWRU_FS, B, 1797.0,
         band_hz=(3000.0, 2000.0)),
    case(rk.diagnose, "band_hz", ValueError, r"must be a pair \(f_low, f_high\) in Hz; got 'auto'",
         SIGNAL_48K, CWRU_FS, B, 1797.0, band_hz="auto"),
    case(rk.diagnose, "slip_pct", ValueError, r"= 10 % is out of range; valid range: \[0.1, 5\] %",
         SIGNAL_48K, CWRU_FS, B, 1797.0, slip_pct=10.0),
    case(rk.diagnose, "n_harmonics", ValueError, r"= 11 harmonics is out of range; valid range: "
         r"\[1, 10\]", SIGNAL_48K, CWRU_FS, B, 1797.0, n_harmonics=11),
    case(rk.diagnose, "false_alarm", ValueError, r"= 0.5 \(probability\) is out of range; valid "
         r"range: \(0, 0.2\]", SIGNAL_48K, CWRU_FS, B, 1797.0, false_alarm=0.5),
    case(rk.diagnose, "line_db", ValueError, r"= 1 dB is out of range; valid range: \[3, 20\] dB",
         SIGNAL_48K, CWRU_FS, B, 1797.0, line_db=1.0),
    case(rk.diagnose, "n_null", ValueError, r"= 10 is out of range; valid range: integer >= 200",
         SIGNAL_48K, CWRU_FS, B, 1797.0, n_null=10),
    case(rk.load_cwru, "record", ValueError, r"= 999 is not a shipped CWRU record; valid values: "
         r"\[97, 105, 118, 130, 222\]", 999),
    case(rk.load_cwru, "record", ValueError, r"= 'crack' is not a shipped CWRU record", "crack"),
    case(rk.load_cwru, "record", ValueError, r"= None is not a shipped CWRU record", None),
    case(rk.read_cwru, "path", ValueError, r"is not a file", TmpFile("missing.mat")),
    case(rk.read_cwru, "path", ValueError, r"unknown file type '.csv'; valid: .mat, .npz",
         TmpFile("record.csv", _write_text("1,2,3\n"))),
    case(rk.read_cwru, "record.mat", ValueError, r"not a readable MATLAB file",
         TmpFile("record.mat", _write_text("not matlab"))),
    case(rk.read_cwru, "record.npz", ValueError, r"not a readable NumPy archive",
         TmpFile("record.npz", _write_text("not numpy"))),
    case(rk.read_cwru, "DE_time", ValueError, r"no DE channel \(key DE_time\); keys in the archive: "
         r"\['foo'\]", TmpFile("wrong_keys.npz", _write_npz(foo=np.zeros(10)))),
    case(rk.read_cwru, "channel", ValueError, r"= 'XX' is not a CWRU channel; valid values: 'DE', "
         "'FE', 'BA'", TmpFile("good.npz", _write_npz(signal=SIGNAL_48K, fs=12000.0, rpm=1797.0)),
         "XX"),
    case(rk.read_cwru, "fs", ValueError, r"the sampling rate is not stored.*pass fs=",
         TmpFile("no_rate.npz", _write_npz(signal=SIGNAL_48K, rpm=1797.0))),
    case(rk.read_cwru, "fs", ValueError, r"= -1 Hz is out of range; valid range: > 0 Hz",
         TmpFile("no_rate.npz", _write_npz(signal=SIGNAL_48K, rpm=1797.0)), fs=-1.0),
    case(rk.read_cwru, "fs", ValueError, r"= 0 Hz is out of range", TmpFile(
        "zero_rate.npz", _write_npz(signal=SIGNAL_48K, fs=0.0, rpm=1797.0))),
    case(rk.read_cwru, "speed_rpm", ValueError, r"= nan rpm is not finite", TmpFile(
        "no_speed.npz", _write_npz(signal=SIGNAL_48K, fs=12000.0)), speed_rpm=NAN),
    case(rk.read_cwru, "speed_rpm", ValueError, r"no stored speed.*pass speed_rpm=", TmpFile(
        "no_speed.npz", _write_npz(signal=SIGNAL_48K, fs=12000.0))),
    case(rk.read_cwru, "signal", ValueError, r"holds 0 samples", TmpFile(
        "empty.npz", _write_npz(signal=np.zeros(0), fs=12000.0, rpm=1797.0))),
    case(rk.read_cwru, "signal", ValueError, r"must hold real numbers", TmpFile(
        "text_signal.npz", _write_npz(signal=np.array(["a", "b"]), fs=12000.0, rpm=1797.0))),
    case(rk.read_record, "path", ValueError, r"is not a file", TmpFile("missing.csv")),
    case(rk.read_record, "path", ValueError, r"must be a file path \(str or Path\); got 3", 3),
    case(rk.read_record, "path", ValueError, r"unknown file type '.xls'; valid: .mat, .npz, .csv, "
         r".txt, .wav", TmpFile("record.xls", _write_text("1\n"))),
    case(rk.read_record, "fs", ValueError, r"has no time column \(time, time_s, t\); give fs",
         TmpFile("plain.csv", _write_text("x\n1\n2\n")), speed_rpm=1797.0, bearing="6205"),
    case(rk.read_record, "fs", ValueError, r"= -5 Hz is out of range; valid range: > 0 Hz",
         TmpFile("plain.csv", _write_text("x\n1\n2\n")), fs=-5.0),
    case(rk.read_record, "fs", ValueError, r"= 1000 Hz contradicts the time column .*\(100 Hz",
         TmpFile("timed.csv", _write_text("time,x\n0,1\n0.01,2\n0.02,3\n")), fs=1000.0,
         speed_rpm=1797.0, bearing="6205"),
    case(rk.read_record, "speed_rpm", ValueError, r"does not hold its shaft speed \(rpm\); give "
         r"speed_rpm", TmpFile("plain.csv", _write_text("x\n1\n2\n")), fs=100.0, bearing="6205"),
    case(rk.read_record, "speed_rpm", ValueError, r"= 0 rpm is out of range; valid range: > 0 rpm",
         TmpFile("plain.csv", _write_text("x\n1\n2\n")), speed_rpm=0.0),
    case(rk.read_record, "bearing", ValueError, r"does not hold its bearing .*; give bearing",
         TmpFile("plain.csv", _write_text("x\n1\n2\n")), fs=100.0, speed_rpm=1797.0),
    case(rk.read_record, "9999", ValueError, r"'9999' is not in the bearing catalogue",
         TmpFile("plain.csv", _write_text("x\n1\n2\n")), fs=100.0, speed_rpm=1797.0,
         bearing="9999"),
    case(rk.read_record, "channel", ValueError, r"= 'z' is not a column of two.csv; valid: "
         r"\['a', 'b'\]", TmpFile("two.csv", _write_text("a,b\n1,2\n")), fs=100.0,
         speed_rpm=1797.0, bearing="6205", channel="z"),
    case(rk.read_record, "unit", ValueError, r"= 'V' is not an acceleration unit rotorkit knows",
         TmpFile("plain.csv", _write_text("x\n1\n2\n")), fs=100.0, unit="V"),
    case(rk.read_record, "unit", ValueError, r"= 'm/s\^2' contradicts 130_DE_12k_10s.npz: CWRU "
         r"records are in g", str(data_dir() / "cwru" / "130_DE_12k_10s.npz"), unit="m/s^2"),
    case(rk.read_record, "channel", ValueError, r"= 5 is out of range for two.csv; valid: 0 \.\. 1",
         TmpFile("two.csv", _write_text("a,b\n1,2\n")), fs=100.0, speed_rpm=1797.0,
         bearing="6205", channel=5),
    case(rk.read_record, "channel", ValueError, r"holds 2 signal columns \['a', 'b'\]; give channel",
         TmpFile("two.csv", _write_text("a,b\n1,2\n")), fs=100.0, speed_rpm=1797.0, bearing="6205"),
    case(rk.read_record, "'x'", ValueError, r"row 2 holds 'n/a', not a finite number",
         TmpFile("holes.csv", _write_text("x\n1\nn/a\n3\n")), fs=100.0, speed_rpm=1797.0,
         bearing="6205"),
    case(rk.read_record, "time column", ValueError, r"not evenly sampled .*spread of 100 %",
         TmpFile("gap.csv", _write_text("t,x\n0,1\n1,2\n2,3\n4,4\n5,5\n")), speed_rpm=1797.0,
         bearing="6205"),
    case(rk.read_record, "fs", ValueError, r"= 8000 Hz contradicts record.npz, recorded at 12000 Hz",
         TmpFile("record.npz", _write_npz(signal=SIGNAL_48K, fs=12000.0, rpm=1797.0)), fs=8000.0),
]


# ----------------------------------------------------------------------------- rig
RIG_TOML = (data_dir() / "test_rig.toml").read_text()


def _rig_file(old: str | None = None, new: str = "", *, cut: float | None = None):
    """The shipped rig file with ``old`` replaced by ``new`` (or cut to a fraction of its length)."""
    def write(path):
        text = RIG_TOML if cut is None else RIG_TOML[: int(cut * len(RIG_TOML))]
        if old is not None:
            assert old in text
            text = text.replace(old, new, 1)
        path.write_text(text)
    return write


def _rig(path):
    return rk.load_rig(path).build()


def _overhung(params):
    from rotorkit.rotor.examples import overhung_rotor

    return overhung_rotor(bearing_stiffness=params["k"])


K_PARAM = {"k": (5e6, 1e6, 1e8)}
KINDS = ["horizontal bending"]

RIG_CASES = [
    case(rk.load_rig, "broken.toml", ValueError, r"not a valid TOML file",
              TmpFile("broken.toml", _rig_file(cut=0.5))),
    case(rk.load_rig, "missing.toml", FileNotFoundError, r"No such file or directory",
         TmpFile("missing.toml")),
    case(rk.load_rig, "disc", ValueError, r"the rig file has no key 'disc' in \[top level\]",
         TmpFile("no_disc.toml", _rig_file("[disc]", "[discs]"))),
    case(_rig, "outer_diameter", ValueError, r"must be a real number in m; got 'abc'",
         TmpFile("bad_diameter.toml", _rig_file("diameter = 0.025 ", 'diameter = "abc" '))),
    case(rk.load_rig, "bearings.positions", ValueError, r"must hold two positions in m; got \[0.05\]",
         TmpFile("one_bearing.toml", _rig_file("positions = [0.07, 0.17]", "positions = [0.05]"))),
    case(_rig, "position", ValueError, r"= 0.9 m is off the shaft; valid range: \[0, 0.43\] m",
         TmpFile("off_shaft.toml", _rig_file("positions = [0.07, 0.17]", "positions = [0.05, 0.9]"))),
    case(rk.load_rig, "designation", ValueError, r"'9999' is not in the bearing catalogue",
         TmpFile("no_bearing.toml", _rig_file('designation = "6205"', 'designation = "9999"'))),
    case(rk.load_rig, "n_elements", ValueError, r"= 0 is out of range",
         TmpFile("no_elements.toml", _rig_file("n_elements = 12", "n_elements = 0"))),
    case(rk.load_rig, "radial_load", ValueError, r"Hertz theory does not apply",
         TmpFile("huge_pull.toml", _rig_file("pull = 300.0", "pull = 1e9"))),
    case(rk.load_rig, "pull", ValueError, r"pull = nan N is not finite",
              TmpFile("nan_pull.toml", _rig_file("pull = 300.0", "pull = nan"))),
    case(rk.load_rig, "colour", ValueError, r"unknown key",
              TmpFile("typo.toml", _rig_file("[housing]\n", "[housing]\ncolour = 1\n"))),
    case(rk.rig_system, "diametral_clearance", ValueError, r"= -1 m is out of range", rigid=True,
         diametral_clearance=-1.0),
    case(rk.rig_system, "diametral_clearance", ValueError, r"valid range: \[0, 0.00794\) m",
         rigid=True, diametral_clearance=1e-2),
    case(rk.rig_system, "unbalance_mass", ValueError, r"= -1 kg is out of range", rigid=True,
         unbalance_mass=-1.0),
    case(rk.rig_system, "defect", ValueError, r"'ball' is not one of \(None, 'outer', 'inner'\)",
         rigid=True, defect="ball"),
    case(rk.rig_system, "defect_bearing", ValueError, r"= 2 is out of range; valid: 0 \(A\) or 1 \(B\)",
         rigid=True, defect_bearing=2),
    case(rk.rig_system, "contact_damping", ValueError, r"= -1 N s/m is out of range", rigid=True,
         contact_damping=-1.0),
    case(rk.rig_system, "housing_damping_ratio", ValueError, r"= 1.5 - is out of range; valid range: "
         r"\[0, 1\)", rigid=True, housing_damping_ratio=1.5),
    case(rk.rig_system, "max_frequency", ValueError, r"= 0 Hz is out of range", max_frequency=0.0),
    case(rk.rig_system, "nope", ValueError, r"unknown rig parameter 'nope'; valid names: housing_kxx",
         rigid=True, params={"nope": 1.0}),
    case(rk.rig_system, "housing_kxx", ValueError, r"= -1 N/m is out of range", rigid=True,
         params={"housing_kxx": -1.0}),
    case(rk.rig_system, "defect_length", ValueError, r"= -1 m is out of range", rigid=True,
         defect="outer", defect_length=-1.0),
    case(rk.rig_system, "kind", ValueError, r"'crack' is not one of \('dent', 'bump'\)", rigid=True,
         defect="outer", defect_kind="crack"),
    case(rk.rig_system, "rigid", ValueError, r"must be True or False", rigid="yes"),
    case(rk.rig_linear_rotor, "rigid", ValueError, r"must be True or False", rigid="yes"),
    case(rk.rig_load_zones, "system", ValueError, r"must be a RotorBearingSystem", "system"),
    case(rk.build_rig_rotor, "nope", ValueError, r"unknown rig parameter 'nope'", {"nope": 1.0}),
    case(rk.build_rig_rotor, "housing_kxx", ValueError, r"= -1 N/m is out of range",
         {"housing_kxx": -1.0}),
    case(rk.rig_run_up, "end_rpm", ValueError, r"= nan rpm is not finite", SYSTEM, end_rpm=NAN),
    case(rk.rig_run_up, "duration", ValueError, r"= 0 s is out of range", SYSTEM, duration=0.0),
    case(rk.rig_run_up, "rigid", ValueError, r"give either a system or "
         r"rig_system arguments, not both: \['rigid'\]", SYSTEM, rigid=True),
    case(rk.update_model, "targets[0]", ValueError, r"Hz is out of range; valid range: finite, > 0 Hz",
         _overhung, [-1.0], K_PARAM, kinds=KINDS),
    case(rk.update_model, "parameters", ValueError, r"must be a non-empty dict name -> \(initial, "
         r"lower, upper\)", _overhung, [30.0], {}, kinds=KINDS),
    case(rk.update_model, "parameter 'k'", ValueError, r"bounds inverted or empty, lower = 1e\+08 >= "
         "upper = 1e\\+06", _overhung, [30.0], {"k": (5e6, 1e8, 1e6)}, kinds=KINDS),
    case(rk.update_model, "parameter 'k'", ValueError, r"initial = 5e\+09 is outside its bounds; "
         r"valid range: \[1e\+06, 1e\+08\]", _overhung, [30.0], {"k": (5e9, 1e6, 1e8)}, kinds=KINDS),
    case(rk.update_model, "weights", ValueError, r"must be 1 finite values >= 0", _overhung, [30.0],
         K_PARAM, kinds=KINDS, weights=[1.0, 2.0]),
    case(rk.update_model, "regularization", ValueError, r"= -1 .* is out of range", _overhung, [30.0],
         K_PARAM, kinds=KINDS, regularization=-1.0),
    case(rk.update_model, "max_nfev", ValueError, r"= 0 is out of range", _overhung, [30.0], K_PARAM,
         kinds=KINDS, max_nfev=0),
    case(rk.update_model, "kinds[0]", ValueError, r"'wobble' is not one of", _overhung, [30.0],
         K_PARAM, kinds=["wobble"]),
    case(rk.update_model, "kinds", ValueError, r"must be given \(one per target frequency\)",
         _overhung, [30.0], K_PARAM),
    case(rk.update_model, "build", ValueError, r"must be a callable", "rotor", [30.0], K_PARAM,
              kinds=KINDS),
    case(rk.update_model, "diff_step", ValueError, r"= -1 .*is out of range", _overhung, [30.0],
              K_PARAM, kinds=KINDS, diff_step=-1.0, max_nfev=2),
    case(rk.update_test_rig, "target", ValueError, r"'x' is not one of \('experimental_hz', "
         "'numerical_hz'\\)", target="x"),
    case(rk.update_test_rig, "nope", ValueError, r"unknown parameter name 'nope'",
         parameters=["nope"]),
]


# ----------------------------------------------------------------------------- widgets (a few)
WIDGET_CASES = [
    case(bearing_explorer, "radial_load", ValueError, r"= 1e\+09 N is out of range; valid range: "
         r"\[10, 7648\.\d+\] N", radial_load=1e9),
    case(bearing_explorer, "speed_rpm", ValueError, r"= 10 rpm is out of range; valid range: "
         r"\[60, 6000\] rpm", speed_rpm=10.0),
    case(bearing_explorer, "designation", ValueError, r"'9999' is not in the bearing catalogue",
         "9999"),
    case(rotor_explorer, "disc_position", ValueError, r"= 0.1 m is out of range; valid range: "
         r"\[0.31, 0.545\] m", disc_position=0.1),
    case(rotor_explorer, "bearing_stiffness", ValueError, r"must be a real number in N/m",
         bearing_stiffness="1e7"),
    case(bearing_dynamics_explorer, "diametral_clearance_um", ValueError, r"= 100 µm is out of range; "
         r"valid range: \[0, 40\] µm", diametral_clearance_um=100.0),
    case(bearing_dynamics_explorer, "load", ValueError, r"= nan N is not finite", load=NAN),
    case(diagnosis_explorer, "record", ValueError, r"= 999 is not among the records", record=999),
    case(diagnosis_explorer, "folder", ValueError, r"is not a directory", TmpFile("no_such_folder")),
    case(diagnosis_explorer, "speed_rpm", ValueError, r"= 0 rpm is out of range; valid range: > 0 rpm",
         speed_rpm=0.0),
    case(diagnosis_explorer, "fs", ValueError, r"= nan Hz is not finite", fs=NAN),
    case(rig_run_up_explorer, "rigid", ValueError, r"must be True or False; got 'yes'", rigid="yes"),
]


# ----------------------------------------------------------------------------- units
UNIT_CASES = [
    case(rk.units.rpm_to_rad_s, "speed_rpm", ValueError, r"must be a real number or an array of real "
         r"numbers in rpm; got '1797' of type str", "1797"),
    case(rk.units.rpm_to_hz, "speed_rpm", ValueError, r"got True of type bool", True),
    case(rk.units.hz_to_rpm, "freq_hz", ValueError, r"in Hz; got \['30'\]", ["30"]),
    case(rk.units.rad_s_to_hz, "omega", ValueError, r"in rad/s; got None", None),
]


CASES = [*UNIT_CASES, *BEARING_CASES, *ROTOR_CASES, *DYNAMICS_CASES, *SIGNAL_CASES,
         *DIAGNOSIS_CASES, *RIG_CASES, *WIDGET_CASES]


@pytest.mark.parametrize(("func", "args", "kwargs", "param", "expected", "match"), CASES)
def test_bad_input_gets_a_clear_error_or_warning(func, args, kwargs, param, expected, match,
                                                  tmp_path):
    if issubclass(expected, Warning):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            _call(func, args, kwargs, tmp_path)
        messages = [str(w.message) for w in caught if issubclass(w.category, expected)]
        assert messages, f"no {expected.__name__}; warnings: {[str(w.message) for w in caught]}"
        assert any(param in m and re.search(match, m) for m in messages), messages
        return
    with pytest.raises(Exception) as info:
        _call(func, args, kwargs, tmp_path)
    message = str(info.value)
    assert type(info.value) is expected, f"{type(info.value).__name__}: {message}"
    assert param in message, f"the message does not name {param!r}: {message}"
    assert re.search(match, message), message


# ----------------------------------------------------------------------------- the command line
def cli(param: str, code: int, match: str, *argv: str):
    """``python -m rotorkit *argv`` must exit with ``code`` and say ``match`` (naming ``param``) on
    stderr, without a traceback; ``{tmp}`` in an argument is the test's tmp_path."""
    _counts["cli", param] += 1
    return pytest.param(list(argv), param, code, match,
                        id=f"cli-{argv[0] if argv else 'none'}-{param}-{_counts['cli', param]}")


CLI_CASES = [
    cli("COMMAND", 2, r"the following arguments are required: COMMAND"),
    cli("nope", 2, r"invalid choice: 'nope'", "nope"),
    cli("designation", 2, r"the following arguments are required: designation", "bearing"),
    cli("designation", 2, r"'9999' is not in the bearing catalogue", "bearing", "9999"),
    cli("--rpm", 2, r"argument --rpm: invalid float value: 'fast'", "bearing", "6205", "--rpm", "fast"),
    cli("--rpm", 2, r"argument --rpm: expected one argument", "bearing", "6205", "--rpm"),
    cli("--rpm", 2, r"--rpm = nan rpm is not finite", "bearing", "6205", "--rpm", "nan"),
    cli("--rpm", 2, r"--rpm = inf rpm is not finite", "bearing", "6205", "--rpm", "inf"),
    cli("--outer-rpm", 2, r"--outer-rpm = -inf rpm is not finite", "bearing", "6205", "--rpm", "100",
        "--outer-rpm=-inf"),
    cli("--load", 2, r"--load = -5 N is out of range; valid range: > 0 N", "bearing", "6205",
        "--load", "-5"),
    cli("--load", 2, r"--load = 0 N is out of range; valid range: > 0 N", "bearing", "6205",
        "--load", "0"),
    cli("--load", 2, r"--load = nan N is not finite", "bearing", "6205", "--load", "nan"),
    cli("--load", 2, r"--load = 1e\+07 N: radial_load = 1e\+07 N .*Hertz theory does not apply",
        "bearing", "6205", "--load", "1e7"),
    cli("--clearance-um", 2, r"--clearance-um = -1 um is out of range; valid range: \[0, 7940\) um",
        "bearing", "6205", "--clearance-um", "-1"),
    cli("--clearance-um", 2, r"--clearance-um = 1e\+06 um is out of range", "bearing", "6205",
        "--clearance-um", "1e6"),
    cli("--clearance-um", 2, r"--clearance-um = nan um is not finite", "bearing", "6205",
        "--clearance-um", "nan"),
    cli("--method", 2, r"argument --method: invalid choice: 'fast'", "bearing", "6205", "--method",
        "fast"),
    cli("--series", 2, r"--series = '99xx' is not in the catalogue; valid: \['60xx'", "catalog",
        "--series", "99xx"),
    cli("extra", 2, r"unrecognized arguments: extra", "catalog", "extra"),
    cli("--out", 2, r"the following arguments are required: --out", "reproduce"),
    cli("--out", 2, r"--out = '.*a_file' is a file, not a directory", "reproduce", "--out",
        "{tmp}/a_file"),
    cli("--out", 2, r"--out = '.*a_file/results' is inside a file", "reproduce", "--out",
        "{tmp}/a_file/results"),
    cli("--out", 2, r"--out = '' is empty; give the output directory", "reproduce", "--out", ""),
    cli("--quick", 2, r"argument --quick: ignored explicit argument 'yes'", "reproduce",
        "--out", "{tmp}/out", "--quick=yes"),
    cli("FILE", 2, r"FILE = '.*missing.csv' is not a file", "diagnose", "{tmp}/missing.csv"),
    cli("FILE", 2, r"the following arguments are required: FILE", "diagnose"),
    cli("--rpm", 2, r"does not hold its shaft speed \(rpm\); give --rpm$", "diagnose",
        "{tmp}/a_table.csv", "--fs", "12000", "--bearing", "6205"),
    cli("--bearing", 2, r"does not hold its bearing .*; give --bearing$", "diagnose",
        "{tmp}/a_table.csv", "--fs", "12000", "--rpm", "1797"),
    cli("--fs", 2, r"has no time column \(time, time_s, t\); give --fs", "diagnose",
        "{tmp}/a_table.csv", "--rpm", "1797", "--bearing", "6205"),
    cli("--fs", 2, r"--fs = -1 Hz is out of range; valid range: > 0 Hz", "diagnose",
        "{tmp}/a_table.csv", "--fs", "-1"),
    cli("--rpm", 2, r"--rpm = nan rpm is not finite", "diagnose", "{tmp}/a_table.csv", "--rpm", "nan"),
    cli("--channel", 2, r"--channel = 'z' is not a column of a_table.csv", "diagnose",
        "{tmp}/a_table.csv", "--channel", "z"),
    cli("--false-alarm", 2, r"--false-alarm = 0.5 \(probability\) is out of range; valid range: "
        r"\(0, 0.2\]", "diagnose", "{tmp}/a_table.csv", "--false-alarm", "0.5"),
    cli("--out", 2, r"--out = '' is empty; give the CSV file", "diagnose", "{tmp}/a_table.csv",
        "--out", ""),
    cli("9999", 2, r"'9999' is not in the bearing catalogue", "diagnose", "{tmp}/a_table.csv",
        "--bearing", "9999"),
    cli("--band", 2, r"--band = \(2000, 2100\) Hz is out of range; valid range: 0 <= f_low < f_high "
        r"<= fs/2 = 6000 Hz, at least .* Hz wide", "diagnose", "{tmp}/long_table.csv", "--fs", "12000",
        "--rpm", "1797", "--bearing", "6205", "--band", "2000", "2100"),
    cli("--unit", 2, r"argument --unit: invalid choice: 'G'", "diagnose", "{tmp}/a_table.csv",
        "--unit", "G"),
    cli("--band", 2, r"argument --band: expected 2 arguments", "diagnose", "{tmp}/a_table.csv",
        "--band", "2000"),
    cli("shaft_rpm", 2, r"signal is .* s long, .* shaft revolutions at shaft_rpm = 1797 rpm; valid "
        r"range: at least 48 revolutions", "diagnose", "{tmp}/a_table.csv", "--rpm", "1797",
        "--bearing", "6205", "--fs", "12000"),
]

#: A legal but suspect command line: the report is printed (exit 0) with a warning on stderr.
CLI_WARNING_CASES = [
    cli("--load", 0, r"^warning: --load = 20000 N: radial_load = 2e\+04 N .*static load rating C0",
        "bearing", "6205", "--load", "2e4"),
]


@pytest.mark.parametrize(("argv", "param", "code", "match"), CLI_CASES + CLI_WARNING_CASES)
def test_bad_command_lines_exit_with_a_message_and_no_traceback(argv, param, code, match, capsys,
                                                                 tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # whatever a hole would write lands here, not in the checkout
    (tmp_path / "a_file").write_text("not a directory")
    (tmp_path / "a_table.csv").write_text("accel\n" + "\n".join(f"{v:.6f}" for v in X[:1200]))
    (tmp_path / "long_table.csv").write_text("accel\n" + "\n".join(f"{v:.6f}" for v in np.resize(X, 24000)))
    got = main([a.format(tmp=tmp_path) for a in argv])
    out, err = capsys.readouterr()
    assert got == code, (got, err)
    assert param in err, f"stderr does not name {param!r}: {err}"
    assert re.search(match, err, re.MULTILINE), err
    assert "Traceback" not in out + err


@pytest.mark.parametrize("argv", [["reproduce", "--out", "{tmp}/a_file"],
                                  ["bearing", "6205", "--load", "1e7"]])
def test_the_module_entry_point_prints_no_traceback(argv, tmp_path):
    """The same through ``python -m rotorkit``: an error line and exit 2, nothing else."""
    (tmp_path / "a_file").write_text("not a directory")
    proc = subprocess.run([sys.executable, "-m", "rotorkit", *[a.format(tmp=tmp_path) for a in argv]],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith("error: ") and "Traceback" not in proc.stderr, proc.stderr


def test_the_table_holds_at_least_200_cases():
    n = len(CASES) + len(CLI_CASES) + len(CLI_WARNING_CASES)
    assert n >= 200, n
