"""Steps 5-7 of the study: the clearance, unbalance and defect studies. Each case is the seed's
run-up (order-tracked 1x) and a hold at 1180 rpm (settled; band-power line amplitudes of the 1x,
BPFO and BPFI families, RMS, kurtosis, the envelope spectrum's BPFO and BPFI) of the rig on
nonlinear bearings, plus the linear model's 1x response at its critical speed; a study writes a
summary table, the spectra and a figure of small multiples.

The families. An outer-race dent sits still in the load zone: every ball passing it gives an
impact, so the spectrum has BPFO and its harmonics. An inner-race dent turns with the shaft and
enters the load zone once per revolution: its impacts are modulated at 1x, and the spectrum's
energy sits in the sidebands BPFI +- k 1x as much as on BPFI itself (Randall & Antoni 2011,
MSSP 25, 485-520, sec. 2). The families' amplitudes are the root sum of squares of the line and
its +-1x and +-2x sidebands. Where the unbalance reaction exceeds the static load, the load turns
with the shaft: the healthy ball set's own passage then shows at BPFI (the load is fixed to the
inner ring), not at BPFO. The kurtosis is given over the whole 5 kHz band and below 1 kHz.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import scipy.signal as ss

from ...bearings.kinematics import defect_frequencies
from ...signals import amplitude_spectrum, envelope_spectrum, kurtosis
from .analysis import ENVELOPE_BAND, line_amplitude
from .campbell import one_x_track
from .context import Context
from .figures import study_figure
from .settings import SEED_SPECTRUM_RPM, ReproduceSettings, StepResult

__all__ = ["family_amplitude", "run_study", "study_case", "study_steps"]


def family_amplitude(sp, f_line: float, f_shaft: float, sidebands: int = 2) -> float:
    """Root sum of squares of the line at ``f_line`` and its +- ``sidebands`` shaft-order
    sidebands (Hz), each a band-power amplitude (:func:`~.analysis.line_amplitude`)."""
    return float(math.sqrt(sum(line_amplitude(sp, f_line + j * f_shaft) ** 2
                               for j in range(-sidebands, sidebands + 1))))


def run_study(ctx: Context, name: str, title: str, cases: list[tuple[str, dict]]) -> StepResult:
    """For each (label, rig_system kwargs): the seed's run-up and a hold at 1180 rpm."""
    s = ctx.s
    st = StepResult(name, title)
    rows, spectra, tracks = [], {}, {}
    for label, kw in cases:
        full = {**ctx.base_case, **kw}
        key = json.dumps({k: (round(v * 1e9) if isinstance(v, float) else v)
                          for k, v in full.items()}, sort_keys=True)
        if key not in ctx.study_cache:
            ctx.log(f"    case {label}")
            ctx.study_cache[key] = study_case(ctx, full, label)
        else:
            ctx.log(f"    case {label} (same model as an earlier case: reused)")
        out = ctx.study_cache[key]
        rows.append({"case": label, **out["row"]})
        spectra[label] = out["spectrum"]
        tracks[label] = out["track"]
    summary = pd.DataFrame(rows)
    ctx.csv(summary, f"{name}.csv", st.files)
    freq = next(iter(spectra.values()))[0]
    ctx.csv(pd.DataFrame({"frequency_hz": freq, **{k: v[1] for k, v in spectra.items()}}),
            f"{name}_spectra.csv", st.files)
    ctx.png(study_figure(title, spectra, tracks, rows[0], s), f"{name}.png", st.files)
    st.summary = {"table": summary.to_dict(orient="list")}
    return st


def _linear_peak(rotor, max_rpm: float) -> tuple[float, float]:
    """(speed in rpm, disc orbit semi-major axis in m) of the linear model's largest 1x response
    below ``max_rpm``, refined to 1 rpm."""
    z_disc = float(rotor.discs[0].position)
    coarse = np.arange(0.0, max_rpm + 1e-9, 20.0)
    ur = rotor.unbalance_response(coarse, z_disc)
    c_pk = float(coarse[int(np.argmax(ur["major_axis"].to_numpy()))])
    speeds = np.arange(max(c_pk - 20.0, 0.0), c_pk + 20.0 + 1e-9, 1.0)
    ur = rotor.unbalance_response(speeds, z_disc)
    k = int(np.argmax(ur["major_axis"].to_numpy()))
    return float(speeds[k]), float(ur["major_axis"].iloc[k])


def study_case(ctx: Context, kw: dict, label: str) -> dict:
    """One study case: the run-up (1x track), the 1180 rpm hold (lines, RMS, kurtosis, envelope),
    the linear model's 1x peak."""
    s = ctx.s
    system, info = ctx.system(rigid=False, **kw)
    res = ctx.runup(system, f"{label}: run-up")
    sp_rpm, amp1 = one_x_track(res, s.output, 0.1 * s.runup_rpm)
    hold = ctx.hold(system, SEED_SPECTRUM_RPM, f"{label}: 1180 rpm hold")
    fs = hold.result.fs
    sp = amplitude_spectrum(hold.signal, fs)
    env = envelope_spectrum(hold.signal, fs, band_hz=ENVELOPE_BAND)
    f = defect_frequencies(system.bearings[1].bearing, SEED_SPECTRUM_RPM)
    f1 = SEED_SPECTRUM_RPM / 60.0
    dev = hold.signal - hold.signal.mean()
    rms = float(np.sqrt(np.mean(dev**2)))
    keep = sp.frequency_hz <= 600.0
    c_rpm, c_orbit = _linear_peak(info["rotor"], s.campbell_max_rpm)
    row = {
        "amp_1x_top": float(np.interp(0.95 * s.runup_rpm, sp_rpm, amp1)),
        "linear_1x_critical_rpm": c_rpm, "linear_1x_critical_disc_um": 1e6 * c_orbit,
        "amp_1x_1180": line_amplitude(sp, f1),
        "amp_bpfo_1180": line_amplitude(sp, f.bpfo), "amp_bpfi_1180": line_amplitude(sp, f.bpfi),
        "family_bpfo_1180": family_amplitude(sp, f.bpfo, f1),
        "family_bpfi_1180": family_amplitude(sp, f.bpfi, f1),
        "envelope_bpfo": line_amplitude(env, f.bpfo), "envelope_bpfi": line_amplitude(env, f.bpfi),
        "envelope_bpfi_family": family_amplitude(env, f.bpfi, f1),
        "rms_1180": rms, "kurtosis_1180": kurtosis(hold.signal),
        "kurtosis_below_1khz_1180": kurtosis(ss.filtfilt(*ss.butter(4, 1000.0, fs=fs), dev)),
        "shaft_hz": f1, "bpfo_hz": float(f.bpfo), "bpfi_hz": float(f.bpfi),
        "bearing_a_min_load_N": float(hold.min_load[0]), "bearing_b_min_load_N": float(hold.min_load[1]),
        "bearing_a_static_N": float(np.hypot(*info["bearing_loads"][0])),
        "bearing_b_static_N": float(np.hypot(*info["bearing_loads"][1])),
        "settle_s": hold.settle_s,
    }
    return {"row": row, "spectrum": (sp.frequency_hz[keep], sp.amplitude[keep]),
            "track": (sp_rpm, amp1)}


def study_steps(settings: ReproduceSettings) -> list:
    """(name, step) of the three studies on the grids of ``settings``."""
    s = settings
    return [
        ("study_clearance", lambda c: run_study(
            c, "study_clearance", "Clearance study",
            [(f"Pd = {v * 1e6:g} µm", {"clearance": float(v)}) for v in s.clearances])),
        ("study_unbalance", lambda c: run_study(
            c, "study_unbalance", "Unbalance study",
            [(f"{v * 1e3:g} g", {"unbalance_mass": float(v)}) for v in s.unbalance_masses])),
        ("study_defect", lambda c: run_study(
            c, "study_defect", "Defect study",
            [(d, {"defect": d}) for d in s.defects])),
    ]
