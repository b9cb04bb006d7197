"""Synthetic bearing-fault records that look measured, in the layout of the CWRU data (SI inside;
the records in g, as CWRU's).

The Case Western Reserve University bearing data (K.A. Loparo; Smith & Randall, MSSP 64-65
(2015) 100-131) are the common benchmark of bearing diagnosis, but their faults are EDM pits of
0.007-0.021 in, their loads are not measured and their records carry no exact ground truth.
:func:`synthetic_record` makes records of the same test stand with every parameter known, from
the nonlinear model of :mod:`rotorkit.dynamics`:

* the stand: the 2 hp motor's rotor on its drive-end SKF 6205-2RS JEM and fan-end 6203-2RS JEM
  (the CWRU bearings, ``data/bearings.csv``) in housings, a rigid rotor of ``rotor_mass`` kg (a
  2 hp induction motor's rotor: 6-10 kg), at CWRU's speeds for motor loads 0-3 hp (1797, 1772,
  1750, 1730 rpm); the bearings run with an operating diametral clearance of ``clearance``
  (default 5 um: the catalogue's Group N 12.5 um less what the inner ring's interference fit
  takes, 60-80 % of a k5 fit's 5-10 um; Harris & Kotzalas 2007, vol. 1, sec. 4.3; a larger
  play lets the light rotor rattle at the ball passage, a healthy bearing would then show
  BPFO);
* the fault: a spall on the outer race at 6:00 (CWRU's "@6", the load zone) or on the inner
  race (:class:`~rotorkit.bearings.spall.Spall`, the ball following the exact path over its
  edges), or a ball defect (a dent on one ball, :class:`~rotorkit.bearings.defects.Defect`),
  of a length and depth given (CWRU's pits: 0.007, 0.014, 0.021 in wide, 0.011 in deep);
* cage slip: a mean slip and a seeded random fluctuation (:class:`~rotorkit.dynamics.slip.CageSlip`;
  1-2 % measured, Randall & Antoni 2011, sec. 2.1);
* a transmission path from the bearing housing to the accelerometer: a sum of lightly damped
  structural modes (the housing and the motor frame; CWRU drive-end records resonate in 2-5
  kHz, Smith & Randall 2015, sec. 4), each record's mode frequencies scattered by +-10 %, as
  mountings differ;
* background and sensor noise: white, of a fixed RMS ``noise_g`` (g) for every record of a set,
  as one machine and one sensor would have. The default, 2 mg, is five times the healthy
  stand's own vibration in this model (ball passage and unbalance, 0.4 mg RMS): it buries the
  healthy bearing's ball-pass lines, as the motor's and the dynamometer's vibration does in
  CWRU's normal records, where no bearing line shows. Each record's signal-to-noise ratio
  (the noise-free record's RMS over the noise's, dB) is in the manifest: it spans -15 dB
  (healthy) to +25 dB (large ball faults) by fault and size, as measured sets do;
* the layout: ``<number>.mat`` holding ``X<number>_DE_time`` and ``X<number>_FE_time`` (g,
  column vectors) and ``X<number>RPM``, at 12 kHz (CWRU's fan-end and 12k drive-end data) or
  48 kHz, and a ``manifest.csv`` with the exact ground truth of every record (CWRU-style name,
  e.g. ``OR014@6_2``, fault, size, depth, load, speed, slip, noise, each channel's SNR, seed).

:func:`write_cwru_records` writes a labelled set; :func:`read_record` reads one back. Every
record is reproducible from its seed.
"""

from __future__ import annotations

import csv
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .._validation import (
    check_finite_array,
    check_in_range,
    check_nonnegative,
    check_positive,
    check_positive_int,
)
from ..signals.levels import STANDARD_GRAVITY

__all__ = ["CWRU_SPEEDS_RPM", "FAULT_CLASSES", "RecordSpec", "read_record", "synthetic_record",
           "write_cwru_records"]

#: CWRU's shaft speeds by motor load (hp).
CWRU_SPEEDS_RPM = {0: 1797.0, 1: 1772.0, 2: 1750.0, 3: 1730.0}
#: Fault classes, with CWRU's name prefixes.
FAULT_CLASSES = {"normal": "Normal", "outer": "OR", "inner": "IR", "ball": "B"}
#: Transmission path: (frequency Hz, damping ratio, gain) of its modes (see the module docstring).
PATH_MODES = ((2900.0, 0.03, 1.0), (4200.0, 0.04, 0.7), (5300.0, 0.05, 0.4))


@dataclass(frozen=True)
class RecordSpec:
    """One synthetic record's exact ground truth (SI; see :func:`synthetic_record`)."""

    number: int
    fault: str
    size: float
    depth: float
    load_hp: int
    speed_rpm: float
    slip_mean: float
    slip_std: float
    noise_g: float
    seed: int
    fs: float
    duration: float
    rotor_mass: float
    clearance: float = 5e-6

    @property
    def name(self) -> str:
        """CWRU-style name: ``OR014@6_2`` (outer race, 0.014 in, at 6:00, 2 hp), ``IR007_0``,
        ``B021_3``, ``Normal_1``."""
        if self.fault == "normal":
            return f"Normal_{self.load_hp}"
        mils = round(self.size / 25.4e-6)
        where = "@6" if self.fault == "outer" else ""
        return f"{FAULT_CLASSES[self.fault]}{mils:03d}{where}_{self.load_hp}"


def _stand(spec: RecordSpec):
    """The drive-end / fan-end rotor of the test stand with the spec's fault and slip."""
    from ..bearings.defects import Defect
    from ..bearings.geometry import BallBearing
    from ..bearings.spall import Spall
    from ..dynamics.slip import CageSlip
    from ..dynamics.system import RotorBearingSystem
    from ..rotor.assembly import Rotor
    from ..rotor.elements import BallBearingSupport, Housing, PointMass, Unbalance
    from ..rotor.shaft import Shaft, ShaftSection

    de = BallBearing.from_catalog("6205-2RS JEM", diametral_clearance=spec.clearance)
    fe = BallBearing.from_catalog("6203-2RS JEM", diametral_clearance=spec.clearance)
    # housings: the end shields of the motor, ~2 kg on ~7e8 N/m (about 3 kHz, like a bearing
    # block on a stiff base), 5 % damping
    def housing():
        return Housing(2.0, 7e8, 7e8, 3.7e3, 3.7e3)

    rotor = Rotor(Shaft([ShaftSection(0.25, 0.03, n_elements=2)]),
                  bearings=[BallBearingSupport(0.0, de, damping=100.0, housing=housing()),
                            BallBearingSupport(0.25, fe, damping=100.0, housing=housing())],
                  elements=[PointMass(0.125, spec.rotor_mass),
                            Unbalance(0.125, 0.01, 1e-3)])
    defects = []
    if spec.fault in ("outer", "inner"):
        defects = [Spall(spec.fault, spec.size, spec.size, spec.depth, angle=-0.5 * math.pi)]
    elif spec.fault == "ball":
        defects = [Defect.from_length("ball", spec.size, spec.depth, de, shape="smooth")]
    slip = CageSlip(mean=spec.slip_mean, std=spec.slip_std, seed=spec.seed)
    return RotorBearingSystem(rotor.rigid(), defects={0: defects}, slip=slip,
                              contact_damping={0: 100.0, 1: 100.0})


def _path(x: np.ndarray, fs: float, rng: np.random.Generator) -> np.ndarray:
    """``x`` through the transmission path (modes of :data:`PATH_MODES`, frequencies scattered
    by +-10 % from ``rng``): a parallel sum of second-order resonators (bilinear transform)."""
    from scipy.signal import bilinear, lfilter

    out = np.zeros_like(x)
    for f0, zeta, gain in PATH_MODES:
        w = 2 * math.pi * f0 * (1.0 + 0.1 * (2 * rng.random() - 1))
        if w >= math.pi * fs * 0.9:
            continue
        b, a = bilinear([2 * zeta * w * gain, 0.0], [1.0, 2 * zeta * w, w * w], fs)
        out += lfilter(b, a, x)
    return out


def synthetic_record(spec: RecordSpec, background: np.ndarray | None = None
                     ) -> dict[str, np.ndarray]:
    """The drive-end and fan-end records (g) of ``spec``: the simulated housing accelerations
    (anti-aliased: integrated at 4 fs and decimated), through the transmission path, plus white
    noise of RMS ``spec.noise_g``; keys ``"DE"``, ``"FE"``, and ``"snr_db"`` (each channel's
    noise-free RMS over the noise's, dB, a dict).

    ``background`` (g, at ``spec.fs``, longer than the record): a measured record of the healthy
    machine (e.g. CWRU's normal record 97) added instead of the white noise, from an offset
    drawn from the record's seed: the machine's own vibration, not a model of it."""
    from ..dynamics.simulation import simulate

    system = _stand(spec)
    settle = 0.1  # s: the start-up transient, left out
    res = simulate(system, spec.speed_rpm, spec.duration + settle, spec.fs,
                   outputs=["h0.y", "h1.y"], oversample=4, progress=False)
    k0 = round(settle * spec.fs)
    rng = np.random.default_rng(np.random.SeedSequence([spec.seed, spec.number]))
    out: dict = {"snr_db": {}}
    for key, col in (("DE", 0), ("FE", 1)):
        x = _path(res.acceleration[k0:, col] - res.acceleration[k0:, col].mean(), spec.fs,
                  rng) / STANDARD_GRAVITY
        if background is None:
            noise = rng.standard_normal(x.shape) * spec.noise_g
        else:
            start = int(rng.integers(0, len(background) - len(x) + 1))
            noise = np.asarray(background[start:start + len(x)], dtype=float)
            noise = noise - noise.mean()
        out[key] = x + noise
        out["snr_db"][key] = (20.0 * math.log10(x.std() / noise.std()) if noise.std() > 0
                              else math.inf)
    return out


def _specs(n_per_class: int, seed: int, faults, sizes, depth, noise_g, fs, duration,
           slip_mean, slip_std, rotor_mass, first_number) -> list[RecordSpec]:
    rng = np.random.default_rng(seed)
    specs = []
    number = first_number
    for fault in faults:
        for k in range(n_per_class):
            load = k % 4
            specs.append(RecordSpec(
                number=number, fault=fault,
                size=0.0 if fault == "normal" else float(sizes[k % len(sizes)]),
                depth=0.0 if fault == "normal" else float(depth),
                load_hp=load, speed_rpm=CWRU_SPEEDS_RPM[load], slip_mean=float(slip_mean),
                slip_std=float(slip_std), noise_g=float(noise_g), seed=int(rng.integers(2**31)),
                fs=float(fs), duration=float(duration), rotor_mass=float(rotor_mass)))
            number += 1
    return specs


def write_cwru_records(folder, n_per_class: int, seed: int = 0, *,
                       faults=("normal", "outer", "inner", "ball"),
                       sizes=(0.007 * 25.4e-3, 0.014 * 25.4e-3, 0.021 * 25.4e-3),
                       depth: float = 0.011 * 25.4e-3, noise_g: float = 2e-3, fs: float = 12e3,
                       duration: float = 2.0, slip_mean: float = 0.01, slip_std: float = 0.01,
                       rotor_mass: float = 8.0, first_number: int = 5001,
                       background=None, background_fs: float | None = None) -> list[RecordSpec]:
    """Write ``n_per_class`` records per fault class into ``folder`` in CWRU's layout.

    Parameters
    ----------
    folder : str or Path
        Created if missing; ``<number>.mat`` files and ``manifest.csv`` are written there.
    n_per_class : int
        Records per class (>= 1); the motor load cycles through 0-3 hp, the size through
        ``sizes``.
    seed : int, optional
        Seed of the whole set (each record's own seed is drawn from it). Default 0.
    faults : sequence of str, optional
        Classes among :data:`FAULT_CLASSES`.
    sizes : sequence of float, optional
        Fault lengths along the race (and widths), m (> 0). Default CWRU's 0.007, 0.014 and
        0.021 in.
    depth : float, optional
        Fault depth, m (> 0). Default CWRU's 0.011 in.
    noise_g : float, optional
        RMS of the white background and sensor noise, g (>= 0). Default 2 mg (module
        docstring).
    fs : float, optional
        Sampling rate, Hz: 12e3 or 48e3 as CWRU's. Default 12 kHz.
    duration : float, optional
        Record length, s (> 0). Default 2 s (60 revolutions at 1797 rpm: ``rotorkit.diagnose``
        needs at least 48).
    slip_mean, slip_std : float, optional
        Cage slip (:class:`~rotorkit.dynamics.slip.CageSlip`). Default 1 % and 1 %.
    rotor_mass : float, optional
        The motor rotor's mass, kg (> 0). Default 8.
    first_number : int, optional
        Number of the first record (CWRU's own run from 97 to 3005; the default 5001 stays
        clear of them).
    background : array_like, optional
        A measured healthy record (g, longer than ``duration``) added instead of the white noise
        (:func:`synthetic_record`); ``noise_g`` is then not used.
    background_fs : float, optional
        The background's sampling rate, Hz (> 0); it is resampled to ``fs`` through a
        polyphase anti-aliasing filter (``scipy.signal.resample_poly``). Default ``fs``.

    Returns
    -------
    list of RecordSpec
        The ground truth of every record written (also in ``manifest.csv``).
    """
    from scipy.io import savemat

    n_per_class = check_positive_int("n_per_class", n_per_class)
    for fault in faults:
        if fault not in FAULT_CLASSES:
            raise ValueError(f"faults: {fault!r} is not one of {tuple(FAULT_CLASSES)}")
    sizes = [check_positive("sizes", s, "m") for s in sizes]
    if fs not in (12e3, 48e3):
        raise ValueError(f"fs = {fs!r} Hz is not one of CWRU's rates (12000, 48000) Hz")
    specs = _specs(n_per_class, check_positive_int("seed", seed, minimum=0), faults, sizes,
                   check_positive("depth", depth, "m"),
                   check_nonnegative("noise_g", noise_g, "g"), fs,
                   check_positive("duration", duration, "s"),
                   check_in_range("slip_mean", slip_mean, "", 0.0, 0.1),
                   check_nonnegative("slip_std", slip_std, ""),
                   check_positive("rotor_mass", rotor_mass, "kg"),
                   check_positive_int("first_number", first_number))
    if background is not None:
        background = np.ravel(check_finite_array("background", background, "g"))
        if background_fs is not None and check_positive("background_fs", background_fs, "Hz") != fs:
            from fractions import Fraction

            from scipy.signal import resample_poly

            ratio = Fraction(fs / background_fs).limit_denominator(1000)
            background = resample_poly(background, ratio.numerator, ratio.denominator)
        if len(background) <= duration * fs:
            raise ValueError(f"background holds {len(background)} samples; valid: more than "
                             f"duration * fs = {duration * fs:g}")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rows = []
    for spec in specs:
        rec = synthetic_record(spec, background)
        tag = f"X{spec.number:03d}"
        savemat(folder / f"{spec.number}.mat",
                {f"{tag}_DE_time": rec["DE"][:, None], f"{tag}_FE_time": rec["FE"][:, None],
                 f"{tag}RPM": np.array([[spec.speed_rpm]])})
        rows.append({"name": spec.name, **asdict(spec), "snr_de_db": rec["snr_db"]["DE"],
                     "snr_fe_db": rec["snr_db"]["FE"]})
    with open(folder / "manifest.csv", "w", newline="") as fh:
        fields = ["number", "name", *rows[0].keys()]
        writer = csv.DictWriter(fh, fieldnames=list(dict.fromkeys(fields)))
        writer.writeheader()
        writer.writerows(rows)
    return specs


def read_record(path) -> tuple[dict[str, np.ndarray], float]:
    """The channels (``"DE"``, ``"FE"``, in g) and the speed (rpm) of a record in CWRU's layout
    (``<number>.mat`` with ``X<number>_DE_time`` ...), written here or by CWRU."""
    from scipy.io import loadmat

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"path = {str(path)!r}: no such record")
    data = loadmat(path)
    channels = {key.split("_")[1]: np.asarray(value, dtype=float).ravel()
                for key, value in data.items() if key.endswith("_time")}
    rpm_keys = [k for k in data if k.endswith("RPM")]
    if not channels or not rpm_keys:
        raise ValueError(f"path = {str(path)!r} is not a record in CWRU's layout (X<n>_DE_time, "
                         "X<n>RPM)")
    return channels, float(np.asarray(data[rpm_keys[0]]).ravel()[0])
