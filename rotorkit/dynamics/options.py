"""The run options of a simulation, checked (SI units): the arguments of
:func:`rotorkit.dynamics.simulation.simulate` that are not the model, the speed or the step plan."""

from __future__ import annotations

from dataclasses import dataclass

from .._validation import (
    check_bool,
    check_in_range,
    check_nonnegative,
    check_positive,
    check_positive_int,
)
from .speed import SpeedProfile
from .time_step import StepPlan

__all__ = ["MAX_TOL", "MIN_TOL", "RunOptions"]

#: Valid range of the Newton tolerance (relative, on the bearing forces): below 1e-14 the
#: residual of a sum of ball forces is round-off (double precision, eps = 2.2e-16, times the
#: dozens of terms and the condition of the step's Jacobian); above 1e-2 the bearing forces
#: would carry an error of a per cent, far beyond the discretization error.
MIN_TOL, MAX_TOL = 1e-14, 1e-2

#: The integrator, as recorded in the result's settings.
INTEGRATOR = "Newmark average acceleration (trapezoidal), Newton on bearing forces"


@dataclass(frozen=True)
class RunOptions:
    """The checked run options (meaning and units as in ``simulate``)."""

    duration: float
    fs_out: float
    oversample: int
    chunk: float
    tol: float
    max_iter: int
    speed_tolerance: float
    ball_loads: bool
    progress: bool
    check_step: bool

    @classmethod
    def checked(cls, *, duration, fs_out, oversample, chunk, tol, max_iter, speed_tolerance,
                ball_loads, progress, check_step) -> RunOptions:
        """The options, each checked (a ValueError names the first bad one)."""
        return cls(
            duration=check_positive("duration", duration, "s"),
            fs_out=check_positive("fs_out", fs_out, "Hz"),
            oversample=check_positive_int("oversample", oversample),
            chunk=check_positive("chunk", chunk, "s"),
            tol=check_in_range("tol", tol, "(relative)", MIN_TOL, MAX_TOL),
            max_iter=check_positive_int("max_iter", max_iter, minimum=1),
            speed_tolerance=check_nonnegative("speed_tolerance", speed_tolerance, "rad/s"),
            ball_loads=check_bool("ball_loads", ball_loads),
            progress=check_bool("progress", progress),
            check_step=check_bool("check_step", check_step))

    def settings(self, profile: SpeedProfile, plan: StepPlan, labels) -> dict:
        """The ``settings`` recorded with the result."""
        return {
            "speed": profile.describe(), "duration": self.duration, "fs_out": self.fs_out,
            "steps_per_sample": plan.steps_per_sample, "time_step": plan.time_step,
            "oversample": self.oversample, "error_tolerance": plan.error_tolerance,
            "max_steps_per_sample": plan.max_steps_per_sample, "outputs": list(labels),
            "ball_loads": self.ball_loads, "chunk": self.chunk, "tol": self.tol,
            "integrator": INTEGRATOR,
            "acceleration": "interval-averaged" + (" + FIR decimation" if self.oversample > 1
                                                   else ""),
        }
