"""What the reproduction of the seed's study runs with, and what it returns.

:class:`ReproduceSettings` holds the study's own choices (durations, the measurement chain, the
study grids) and the values of the rig's dynamic model it sets differently from the one set of
defaults (``model_overrides``; the defaults are the ``[dynamics]`` section of
``data/test_rig.toml``, :func:`rotorkit.rig.dynamics.rig_dynamics`). :class:`StepResult` and
:class:`ReproduceReport` are what the steps and :func:`rotorkit.rig.reproduce.reproduce` return.
SI units; rpm only in names that say so.

Converged by construction. Every hold at constant speed starts with a ramp from rest
(``hold_ramp``), then settles for ``settle_time_constants`` time constants of the slowest mode
that shows in the record (:func:`rotorkit.rig.settling.settling_time`, computed for each system
at its speed) before it is measured; the quick variant keeps that and shortens only the
measured records and the run-ups. Line amplitudes are band powers
(:func:`rotorkit.rig.reproduce.analysis.line_amplitude`), which do not depend on where a line
falls between bins, so a shorter record changes the resolution, not the amplitudes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from ..acquisition import FrontEnd
from ..dynamics import rig_dynamics

__all__ = [
    "MODEL_OVERRIDES",
    "SEED_RUNUP_DURATION",
    "SEED_RUNUP_RPM",
    "SEED_SPECTRUM_RPM",
    "ReproduceReport",
    "ReproduceSettings",
    "StepResult",
]

#: The seed's run-up: 0 -> 1000 rpm in 20 s (seed sec. 3.2).
SEED_RUNUP_RPM = 1000.0
SEED_RUNUP_DURATION = 20.0
#: The seed's defect spectrum speed, rpm (seed sec. 5, Fig. 8).
SEED_SPECTRUM_RPM = 1180.0

#: Values of the rig's dynamic model (:func:`rotorkit.rig.dynamics.rig_dynamics`) this study sets
#: differently from the rig file's ``[dynamics]`` defaults: none. The study runs the rig as the
#: rig file describes it (damping, the default 1 mm x 20 um dent, the 10 kHz reduction cut-off).
MODEL_OVERRIDES: dict[str, float] = {}


@dataclass(frozen=True)
class ReproduceSettings:
    """Settings of the study (SI units; rpm only in names that say so).

    Attributes
    ----------
    runup_duration : float
        Duration of the seed's run-up 0 -> ``runup_rpm``, s. Full 20 (the seed), quick 10.
    runup_rpm : float
        Top speed of the Campbell run-ups, rpm. 1000 (the seed).
    fs : float
        Output sampling rate of the recorded accelerations, Hz (the front end's, see
        ``oversample``): 12.8 kHz, a 5 kHz usable band.
    oversample : int
        The front end's internal rate / ``fs`` (:class:`rotorkit.rig.acquisition.FrontEnd`): 4.
    nperseg : int
        STFT segment of the waterfalls (samples): 8192 at 12.8 kHz is 0.64 s, 1.56 Hz bins.
    hold_ramp : float
        Every hold at constant speed starts with a linear ramp from rest of this length, s (a
        start at full speed would hit the rig with the whole unbalance force at once).
    settle_time_constants : float
        Settling after the ramp, in time constants of the slowest recorded mode (>= 5).
    hold_measure : float
        Measured record of each hold after settling, s. Full 4 (0.25 Hz bins), quick 2.
    campbell_max_rpm : float
        Top speed of the model Campbell diagram (and its 1x critical speeds), rpm.
    clearances : tuple of float
        Diametral clearances of the clearance study and of the rocking-mode runs, m.
    unbalance_masses : tuple of float
        Unbalance masses of the unbalance study, kg (at the rig's hole radius).
    spectrum_unbalance_masses : tuple of float
        Smaller unbalance masses at which the 1180 rpm spectrum with the outer-race dent is
        repeated, kg: where BPFO ranks among the lines as the rotating load shrinks (the seed's
        66 g is the spectrum step itself).
    spectrum_defect_lengths : tuple of float
        Other lengths of the outer-race dent at which the 1180 rpm spectrum (66 g) is repeated,
        m, over the rig file's plausible range (0.1-5 mm): does a longer dent, crossed in a
        larger part of the ball-pass period, raise BPFO itself among the lines?
    defects : tuple of str
        Defect study cases ("none", "outer", "inner").
    check_rpm : float
        Speed at which the run-up's order-tracked 1x is compared with a hold, rpm.
    model_overrides : mapping of str to float
        Values of the rig's dynamic model that differ from the rig file's ``[dynamics]``
        defaults; default :data:`MODEL_OVERRIDES` (none). :meth:`model_values` gives the values
        the study's systems are built with (both are in ``manifest.json``).
    output : str
        The recorded freedom: vertical acceleration of housing B (the disc-side bearing, the
        seed's "acceleration data are recorded on the bearings in vertical direction").
    quick : bool
        Whether these are the quick settings.
    """

    runup_duration: float = SEED_RUNUP_DURATION
    runup_rpm: float = SEED_RUNUP_RPM
    fs: float = 12.8e3
    oversample: int = 4
    nperseg: int = 8192
    hold_ramp: float = 1.0
    settle_time_constants: float = 5.0
    hold_measure: float = 4.0
    campbell_max_rpm: float = 2500.0
    clearances: tuple = (5e-6, 12.5e-6, 30e-6)
    unbalance_masses: tuple = (0.022, 0.066, 0.132)
    spectrum_unbalance_masses: tuple = (0.0, 0.005, 0.011, 0.022, 0.033)
    spectrum_defect_lengths: tuple = (0.25e-3, 2.5e-3, 5.0e-3)
    defects: tuple = ("none", "outer", "inner")
    check_rpm: float = 900.0
    model_overrides: Mapping[str, float] = field(default_factory=lambda: dict(MODEL_OVERRIDES))
    output: str = "h1.y"
    quick: bool = False

    def __post_init__(self) -> None:
        if self.settle_time_constants < 5.0:
            raise ValueError(f"settle_time_constants = {self.settle_time_constants!r} is out of "
                             "range; valid range: >= 5 time constants of the slowest mode")

    @classmethod
    def full(cls) -> ReproduceSettings:
        """The full study (the default a user gets)."""
        return cls()

    @classmethod
    def quick_variant(cls) -> ReproduceSettings:
        """The same physics, settling and steps; half as long run-ups and measured records."""
        return cls(runup_duration=10.0, nperseg=4096, hold_measure=2.0, quick=True)

    @property
    def front_end(self) -> FrontEnd:
        """The measurement chain of every recorded acceleration."""
        return FrontEnd(fs=self.fs, oversample=self.oversample)

    def model_values(self) -> dict[str, float]:
        """The dynamic model's values the study's systems are built with: the rig file's
        ``[dynamics]`` with :attr:`model_overrides` (checked, :func:`rotorkit.rig.dynamics.rig_dynamics`)."""
        return rig_dynamics(**dict(self.model_overrides))


@dataclass
class StepResult:
    """One step of the study: what it wrote and what it found.

    Attributes
    ----------
    name : str
        Step identifier ("table1", "campbell_rigid", ...).
    title : str
        Human-readable title.
    files : list of str
        Files written, relative to the output directory.
    seconds : float
        Wall time of the step, s.
    summary : dict
        Key numbers (JSON-friendly) used by the report.
    reused : bool
        True when a rerun took the step from an earlier run's manifest (its files verified).
    """

    name: str
    title: str
    files: list = field(default_factory=list)
    seconds: float = 0.0
    summary: dict = field(default_factory=dict)
    reused: bool = False


@dataclass
class ReproduceReport:
    """Result of :func:`rotorkit.rig.reproduce.reproduce`.

    Attributes
    ----------
    out_dir : Path
        The output directory.
    settings : ReproduceSettings
    steps : list of StepResult
    wall_time_s : float
        Total wall time, s.
    report_path, manifest_path : Path
        ``report.md`` and ``manifest.json``.
    """

    out_dir: Path
    settings: ReproduceSettings
    steps: list
    wall_time_s: float
    report_path: Path
    manifest_path: Path

    def step(self, name: str) -> StepResult:
        """The step called ``name``."""
        for s in self.steps:
            if s.name == name:
                return s
        raise KeyError(name)

    @property
    def files(self) -> list[str]:
        """Every file written (relative to ``out_dir``)."""
        return [f for s in self.steps for f in s.files] + ["report.md", "manifest.json"]
