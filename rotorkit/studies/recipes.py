"""Ready-made case functions for studies, and the synthetic bearing-fault dataset recipe.

Every function here is an importable top-level ``f(case) -> dict`` (see
:mod:`rotorkit.studies.study`) that builds its model from ``case.params`` with
:func:`build_rotor` (a parametric overhung rotor like the seed paper's rig: a shaft on two
deep-groove ball bearings in housings, a disc overhung at the free end; SI units, parameter names
below) and returns scalars and arrays:

* :func:`modal_case` - natural frequencies and damping ratios at ``speed_rpm`` (``Rotor.modal``);
* :func:`campbell_case` - the Campbell diagram over 0 .. ``max_rpm`` and the first critical
  speeds (1x) (``Rotor.campbell``, :func:`rotorkit.rotor.modal.critical_speeds`);
* :func:`runup_case` - a run-up (or constant speed when ``start_rpm == end_rpm``) on the
  *nonlinear* ball bearings with :func:`rotorkit.dynamics.simulation.simulate`, with an optional localized
  defect; returns vibration scalars (RMS, peak, crest factor, kurtosis, the amplitudes at 1x and
  at the defect frequency), the spectrum and the signal;
* :func:`fault_signal_case` and :func:`fault_dataset` - labelled signals for machine learning.

Model parameters (:data:`DEFAULT_MODEL`; every one may be a study axis):

==================  =====================================================================
``shaft_length``    m; ``shaft_diameter`` m; ``n_elements`` beam elements
``bearing``         catalogue designation (``data/bearings.csv``), ``clearance`` diametral, m
``bearing_a/b``     positions of the two bearings, m
``disc_*``          ``disc_position`` m, ``disc_diameter`` m, ``disc_width`` m (steel)
``housing_*``       ``housing_mass`` kg, ``housing_kxx/kyy`` N/m, ``housing_cxx/cyy`` N s/m
``contact_damping`` N s/m per loaded ball contact (also the linearised bearings' damping)
``unbalance``       kg m on the disc; ``extra_mass`` kg added at the disc (the bearing load)
``rigid``           rigid shaft (True) or flexible, Craig-Bampton reduced to ``max_frequency`` Hz
``defect``          "none", "outer", "inner" or "ball", on bearing ``defect_bearing``, with
                    ``defect_length`` m (circumferential) and ``defect_depth`` m (a smooth dent
                    centred in that bearing's load zone, :mod:`rotorkit.dynamics.load_zone`; an
                    inner-race one starts there at t = 0; a ball defect is on ball 0)
==================  =====================================================================

The geometry (housing and its damping included) is the recipes' own; the contact damping
(``contact_damping``), the default defect (``defect_length``, ``defect_depth``) and the reduction
cut-off (``max_frequency``) are the one set of defaults of rotorkit's dynamic model, the
``[dynamics]`` section of the seed rig's file ``data/test_rig.toml`` (each value with its reason
and range there; :func:`rotorkit.rig.dynamics.rig_system` reads the same section).

Run parameters of :func:`runup_case`: ``start_rpm``, ``end_rpm``, ``duration`` s, ``fs`` Hz,
``output`` (a freedom label, default the defect bearing's housing, vertical), ``settle`` s
(start-up transient left out of the scalars and the spectrum), ``noise_std`` m/s^2 (white
measurement noise from the case's seed).
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ..paths import data_dir
from .parameters import case_function

if TYPE_CHECKING:
    from ..dynamics.system import RotorBearingSystem
    from ..rotor.assembly import Rotor
    from .study import Case, Study

__all__ = [
    "DEFAULT_MODEL",
    "FAULTS",
    "build_rotor",
    "build_system",
    "campbell_case",
    "dynamics_defaults",
    "fault_dataset",
    "fault_signal_case",
    "modal_case",
    "runup_case",
]



def dynamics_defaults() -> dict[str, float]:
    """The one set of defaults of the dynamic model, ``{name: value}`` (SI): the ``[dynamics]``
    section of ``data/test_rig.toml`` (damping, the default defect, the reduction cut-off; read
    and range-checked by :func:`rotorkit.rig.model.load_rig` as well)."""
    with open(data_dir() / "test_rig.toml", "rb") as fh:
        table = tomllib.load(fh)["dynamics"]
    return {name: float(t["value"]) for name, t in table.items()}


_DYNAMICS = dynamics_defaults()

#: Base model of the recipes (SI units). The geometry is illustrative, of the size of the seed
#: paper's rig; the 6205 is the CWRU test bearing. Contact damping, default defect and reduction
#: cut-off: :func:`dynamics_defaults`. The housing is the recipes' own, stiffer and heavier than
#: the rig's, and so is its damping: 300 N s/m is 1.1-1.4 % of critical on its mass and springs.
DEFAULT_MODEL: dict[str, Any] = {
    "shaft_length": 0.5, "shaft_diameter": 0.025, "n_elements": 8,
    "bearing": "6205", "clearance": 10e-6, "bearing_a": 0.0, "bearing_b": 0.25,
    "disc_position": 0.45, "disc_diameter": 0.15, "disc_width": 0.02,
    "housing_mass": 1.5, "housing_kxx": 5e7, "housing_kyy": 8e7,
    "housing_cxx": 300.0, "housing_cyy": 300.0,
    "contact_damping": _DYNAMICS["contact_damping"],
    "unbalance": 1e-4, "extra_mass": 0.0, "rigid": False,
    "max_frequency": _DYNAMICS["max_frequency"],
    "defect": "none", "defect_bearing": 1, "defect_length": _DYNAMICS["defect_length"],
    "defect_depth": _DYNAMICS["defect_depth"],
}

#: Fault classes of the synthetic dataset (the ``label`` column is the index in this tuple).
FAULTS = ("normal", "outer", "inner", "ball")


def _p(params, name):
    return params[name] if name in params else DEFAULT_MODEL[name]


def build_rotor(params: Mapping[str, Any]) -> Rotor:
    """The FE :class:`~rotorkit.rotor.assembly.Rotor` of ``params`` (missing keys: :data:`DEFAULT_MODEL`)."""
    from ..bearings.geometry import BallBearing
    from ..rotor.assembly import Rotor
    from ..rotor.elements import BallBearingSupport, Disc, Housing, PointMass, Unbalance
    from ..rotor.shaft import Shaft, ShaftSection

    p = {k: _p(params, k) for k in DEFAULT_MODEL}
    brg = BallBearing.from_catalog(p["bearing"]).with_clearance(float(p["clearance"]))
    housing = Housing(float(p["housing_mass"]), float(p["housing_kxx"]), float(p["housing_kyy"]),
                      float(p["housing_cxx"]), float(p["housing_cyy"]))
    damping = float(p["contact_damping"])
    bearings = [BallBearingSupport(float(p["bearing_a"]), brg, damping=damping, housing=housing),
                BallBearingSupport(float(p["bearing_b"]), brg, damping=damping, housing=housing)]
    pos = float(p["disc_position"])
    elements = []
    if float(p["unbalance"]) > 0:
        elements.append(Unbalance(pos, float(p["unbalance"]), 1.0))
    if float(p["extra_mass"]) > 0:
        elements.append(PointMass(pos, float(p["extra_mass"])))
    shaft = Shaft([ShaftSection(float(p["shaft_length"]), float(p["shaft_diameter"]),
                                n_elements=int(p["n_elements"]))])
    return Rotor(shaft, discs=[Disc.from_geometry(pos, float(p["disc_diameter"]),
                                                  float(p["disc_width"]))],
                 bearings=bearings, elements=elements)


def build_system(params: Mapping[str, Any]) -> tuple[RotorBearingSystem, dict]:
    """The nonlinear :class:`~rotorkit.dynamics.system.RotorBearingSystem` of ``params`` with its defect,
    and a dict of derived quantities (static load on each bearing, N; the defect's angle, rad)."""
    from ..bearings.defects import Defect
    from ..dynamics.load_zone import defect_in_load_zone, load_zones
    from ..dynamics.system import RotorBearingSystem

    rotor = build_rotor(params)
    system = RotorBearingSystem(rotor.rigid() if bool(_p(params, "rigid")) else rotor)
    zones = load_zones(system)
    info = {f"bearing_load_{j}": float(load) for j, load in enumerate(zones["load_n"])}
    kind = str(_p(params, "defect"))
    if kind not in FAULTS and kind != "none":
        raise ValueError(f"defect = {kind!r} is not one of {('none', *FAULTS[1:])}")
    if kind not in ("none", "normal"):
        j = int(_p(params, "defect_bearing"))
        if not 0 <= j < len(zones):
            raise ValueError(f"defect_bearing = {j} is out of range; valid range: 0 .. {len(zones) - 1}")
        length, depth = float(_p(params, "defect_length")), float(_p(params, "defect_depth"))
        if kind == "ball":  # turns with the cage: ball 0, facing the outer race at t = 0
            d = Defect.from_length(kind, length, depth, system.bearings[j].bearing, angle=0.0)
        else:
            d = defect_in_load_zone(system, j, kind, length, depth, zones=zones)
        system = system.with_defects({system.bearings[j].index: [d]})
        info["defect_angle"] = d.angle
    if not bool(_p(params, "rigid")):
        system = system.reduce(float(_p(params, "max_frequency")))
    return system, info


@case_function(DEFAULT_MODEL, speed_rpm=float, n_modes=int)
def modal_case(case: Case) -> dict:
    """Natural frequencies ``f<i>_hz`` (Hz) and damping ratios ``zeta<i>`` of the first
    ``n_modes`` (default 4) modes at ``speed_rpm`` (default 0 rpm)."""
    p = case.params
    tab = build_rotor(p).modal(float(p.get("speed_rpm", 0.0)), int(p.get("n_modes", 4)))
    out: dict[str, Any] = {}
    for i, row in tab.iterrows():
        out[f"f{i}_hz"] = float(row["frequency_hz"])
        out[f"zeta{i}"] = float(row["damping_ratio"])
    return out


@case_function(DEFAULT_MODEL, max_rpm=float, n_speeds=int, n_modes=int)
def campbell_case(case: Case) -> dict:
    """Campbell diagram of ``n_modes`` (default 4) modes at ``n_speeds`` (default 21) speeds in
    0 .. ``max_rpm`` (default 6000 rpm): arrays ``campbell_speed_rpm`` and ``campbell_hz`` (speeds x
    modes, damped frequency, Hz) and the lowest 1x critical speed ``critical_1x_rpm`` (NaN if none)."""
    from ..rotor.modal import critical_speeds

    p = case.params
    speeds = np.linspace(0.0, float(p.get("max_rpm", 6000.0)), int(p.get("n_speeds", 21)))
    n_modes = int(p.get("n_modes", 4))
    df = build_rotor(p).campbell(speeds, n_modes)
    hz = df.pivot(index="speed_rpm", columns="mode", values="damped_frequency_hz").to_numpy()
    crit = critical_speeds(df, orders=(1.0,))
    return {"campbell_speed_rpm": speeds, "campbell_hz": hz,
            "critical_1x_rpm": float(crit["speed_rpm"].min()) if len(crit) else float("nan"),
            "n_critical_1x": len(crit)}


@case_function(DEFAULT_MODEL, start_rpm=float, end_rpm=float, speed_rpm=float, duration=float, fs=float,
               output=str, settle=float, noise_std=float)
def runup_case(case: Case) -> dict:
    """Simulate the nonlinear model of ``case.params`` over a run-up (see the module docstring).

    Returns scalars ``acc_rms``, ``acc_peak`` (m/s^2), ``crest_factor``, ``acc_kurtosis`` (3 for
    Gaussian noise), ``amp_1x`` and ``amp_defect`` (peak amplitudes, m/s^2, at the final shaft
    speed and at the defect's characteristic frequency: BPFO, BPFI or 2 x BSF; BPFO if no
    defect), ``shaft_hz``, ``bpfo_hz``, ``bpfi_hz``, ``bsf_hz``, ``ftf_hz`` at the final speed,
    ``bearing_load_<j>`` (static, N), ``max_bearing_displacement`` (m), and arrays ``frequency``
    (Hz) and ``spectrum`` (m/s^2 peak, Hann window, after ``settle``), ``signal`` (m/s^2, the
    whole record at ``fs``) and ``speed_rpm_signal`` (rpm) (only those kept are computed).
    """
    from ..bearings.kinematics import defect_frequencies
    from ..dynamics.simulation import simulate
    from ..dynamics.speed import ConstantSpeed, RunUp
    from ..signals import amplitude_spectrum, kurtosis

    p = case.params
    system, info = build_system(p)
    start = float(p.get("start_rpm", 0.0))
    end = float(p.get("end_rpm", p.get("speed_rpm", 1200.0)))
    if "speed_rpm" in p and "start_rpm" not in p:
        start = end
    duration = float(p.get("duration", 0.5))
    fs = float(p.get("fs", 10e3))
    profile = ConstantSpeed(end) if start == end else RunUp(start, end, duration)
    j = int(_p(p, "defect_bearing"))
    output = str(p.get("output", f"h{j}.y"))
    res = simulate(system, profile, duration, fs, outputs=[output], progress=False)
    acc = res.acceleration[:, 0].copy()
    noise = float(p.get("noise_std", 0.0))
    if noise > 0:
        acc += noise * case.rng().standard_normal(acc.shape)
    k0 = min(round(float(p.get("settle", 0.05)) * fs), len(acc) - 2)
    seg = acc[k0:]
    brg = system.bearings[j].bearing
    df = defect_frequencies(brg, end)
    kind = str(_p(p, "defect"))
    f_def = {"inner": df.bpfi, "ball": 2 * df.bsf}.get(kind, df.bpfo)
    spec = amplitude_spectrum(seg, fs)

    def peak_near(f0: float) -> float:
        band = np.abs(spec.frequency_hz - f0) <= max(0.03 * f0, 2 * fs / len(seg))
        return float(spec.amplitude[band].max()) if band.any() and f0 > 0 else float("nan")

    rms = float(np.sqrt(np.mean((seg - seg.mean()) ** 2)))
    out: dict[str, Any] = {
        "acc_rms": rms, "acc_peak": float(np.max(np.abs(seg - seg.mean()))),
        "crest_factor": float(np.max(np.abs(seg - seg.mean())) / rms) if rms > 0 else float("nan"),
        "acc_kurtosis": kurtosis(seg), "amp_1x": peak_near(end / 60.0), "amp_defect": peak_near(f_def),
        "shaft_hz": end / 60.0, "bpfo_hz": float(df.bpfo), "bpfi_hz": float(df.bpfi),
        "bsf_hz": float(df.bsf), "ftf_hz": float(df.ftf),
        "max_bearing_displacement": float(res.diagnostics.get("max_bearing_displacement", np.nan)),
        **info,
    }
    out.pop("defect_angle", None)
    if case.wants("frequency"):
        out["frequency"] = spec.frequency_hz
    if case.wants("spectrum"):
        out["spectrum"] = spec.amplitude
    if case.wants("signal"):
        out["signal"] = acc
    if case.wants("speed_rpm_signal"):
        out["speed_rpm_signal"] = res.speed_rpm
    return out


@case_function(runup_case, fault=str, required=["fault"], exclude=["defect"])
def fault_signal_case(case: Case) -> dict:
    """One labelled signal of the synthetic fault dataset: :func:`runup_case` at constant
    ``speed_rpm`` with the defect ``fault`` (one of :data:`FAULTS`), plus ``label`` (the fault's
    index in :data:`FAULTS`) and ``fault_frequency_hz`` (the fault's characteristic frequency:
    BPFO, BPFI, 2 x BSF; NaN for "normal")."""
    p = dict(case.params)
    fault = str(p["fault"])
    if fault not in FAULTS:
        raise ValueError(f"fault = {fault!r} is not one of {FAULTS}")
    p["defect"] = "none" if fault == "normal" else fault
    inner = type(case)(case.index, case.case_id, p, case.keep, case.study_seed)
    out = runup_case(inner)
    out["label"] = FAULTS.index(fault)
    out["fault_frequency_hz"] = {"outer": out["bpfo_hz"], "inner": out["bpfi_hz"],
                                 "ball": 2 * out["bsf_hz"]}.get(fault, float("nan"))
    return out


def fault_dataset(n_per_class: int, seed: int = 0, *, faults: tuple[str, ...] = FAULTS,
                  speed_rpm: tuple[float, float] = (900.0, 1800.0),
                  defect_length: tuple[float, float] = (0.3e-3, 1.5e-3),
                  defect_depth: tuple[float, float] = (5e-6, 40e-6),
                  extra_mass: tuple[float, float] = (0.0, 4.0),
                  noise_std: tuple[float, float] = (0.01, 0.5), duration: float = 0.5,
                  fs: float = 20e3, base: Mapping[str, Any] | None = None,
                  keep: tuple[str, ...] | None = ("signal",)) -> Study:
    """A study generating ``n_per_class`` labelled signals per fault class (a documented recipe).

    Each class gets its own Latin hypercube (seeded from ``seed`` and the class) over the speed
    (rpm), defect length and depth (m; log-uniform depth; 0 for "normal"), the extra mass on the
    disc (kg, i.e. the bearing load) and the noise level (m/s^2, log-uniform); every row of the
    results table holds the exact parameters of its signal, the derived ``bearing_load_<j>`` (N)
    and characteristic frequencies (Hz), the ``label``, and the signal in the array store
    (``store.load_arrays("signal")``, shape (n_cases, duration * fs), m/s^2 at ``fs`` Hz).

    Parameters
    ----------
    n_per_class : int
        Signals per fault class (>= 1).
    seed : int, optional
        Study seed (designs and measurement noise). Default 0.
    faults : tuple of str, optional
        Classes, a subset of :data:`FAULTS`.
    speed_rpm : (float, float), optional
        Shaft-speed range, rpm. Default 900-1800 rpm.
    defect_length : (float, float), optional
        Circumferential defect length, m. Default 0.3-1.5 mm.
    defect_depth : (float, float), optional
        Dent depth, m (log-uniform). Default 5-40 um.
    extra_mass : (float, float), optional
        Mass added at the disc, kg (raises the static bearing load). Default 0-4 kg.
    noise_std : (float, float), optional
        Standard deviation of the white measurement noise, m/s^2 (log-uniform). Default 0.01-0.5.
    duration : float, optional
        Record length, s (the first 0.05 s settle and are left out of the scalars). Default 0.5.
    fs : float, optional
        Sampling rate, Hz. Default 20 kHz.
    base : mapping, optional
        Changes to the base model (:data:`DEFAULT_MODEL` keys, SI units).
    keep : tuple of str or None, optional
        Arrays to store besides the labels and scalars (default the signal; add "spectrum").

    Returns
    -------
    Study
        Run it with ``study.run(path)``; read with ``ResultStore(path).table()``.
    """
    from .design import Range, latin_hypercube, table
    from .study import Study

    rows = []
    for k, fault in enumerate(faults):
        if fault not in FAULTS:
            raise ValueError(f"fault {fault!r} is not one of {FAULTS}")
        d = latin_hypercube(n_per_class, seed * 16 + k, speed_rpm=Range(*speed_rpm),
                            defect_length=Range(*defect_length),
                            defect_depth=Range(*defect_depth, log=True),
                            extra_mass=Range(*extra_mass), noise_std=Range(*noise_std, log=True))
        for r in d:
            if fault == "normal":
                r["defect_length"] = 0.0
                r["defect_depth"] = 0.0
            rows.append({"fault": fault, **r})
    b = {**DEFAULT_MODEL, "duration": float(duration), "fs": float(fs), "settle": 0.05}
    b.pop("defect")
    b.update(base or {})
    keep = None if keep is None else tuple(dict.fromkeys([
        *keep, "label", "fault_frequency_hz", "shaft_hz", "bpfo_hz", "bpfi_hz", "bsf_hz",
        "ftf_hz", "bearing_load_0", "bearing_load_1", "acc_rms", "acc_kurtosis"]))
    return Study(fault_signal_case, table(rows), b, keep=keep, seed=seed, name="fault_dataset")
