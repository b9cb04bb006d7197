"""Step 4 of the study: the spectrum at 1180 rpm (seed Fig. 8) with an outer-race dent at the
centre of bearing B's load zone and the 66 g unbalance; its strongest lines named after the 1x
and BPFO families with their height over the local floor, and the bearing loads of the measured
part (is every bearing in contact?). The same hold is repeated at smaller unbalance masses
(``spectrum_1180_unbalance.csv``): where BPFO itself ranks as the rotating load shrinks.
"""

from __future__ import annotations

import math
import re

import pandas as pd

from ...bearings.kinematics import defect_frequencies
from ...signals import amplitude_spectrum, envelope_spectrum
from .analysis import family_lines, line_amplitude, local_floor, peaks
from .context import Context
from .figures import spectrum_figure
from .settings import SEED_SPECTRUM_RPM, StepResult

__all__ = ["BAND_HZ", "step_spectrum"]

#: The band of the seed's claim: "BPFO within the five strongest lines below 300 Hz".
BAND_HZ = 300.0

#: How many of the strongest lines are named (a rank beyond is "not among them").
N_PEAKS = 15

_SIDEBAND = re.compile(r"BPFO [+-] \d*x")


def _ranking(pk: pd.DataFrame, sp, bpfo_hz: float, hold, m_kg: float) -> dict:
    """Where BPFO ranks among the strongest lines ``pk`` (:func:`.analysis.peaks` of ``sp``), with
    the family's share of the five strongest and the hold's bearing loads (one row of the scan)."""
    ranks = pk.index[pk["label"] == "BPFO"].tolist()
    top = pk["label"].head(5)
    return {"unbalance_g": 1e3 * m_kg, "bpfo_rank": int(ranks[0]) + 1 if ranks else None,
            "bpfo_amplitude": line_amplitude(sp, bpfo_hz),
            "strongest_line": pk["label"].iloc[0], "strongest_amplitude": float(pk["amplitude"].iloc[0]),
            "bpfo_family_in_top5": int(sum("BPFO" in lab for lab in top)),
            "sidebands_in_top5": int(sum(bool(_SIDEBAND.search(lab)) for lab in top)),
            "min_load_a_N": float(hold.min_load[0]), "min_load_b_N": float(hold.min_load[1])}


def _unbalance_scan(ctx: Context, f1: float, orders: dict, main_row: dict) -> pd.DataFrame:
    """The 1180 rpm hold with the dent at each of ``spectrum_unbalance_masses`` (plus the main
    hold's row): BPFO's rank as the rotating load shrinks."""
    rows = [main_row]
    for m in ctx.s.spectrum_unbalance_masses:
        system, _ = ctx.system(rigid=False, defect="outer", unbalance_mass=m)
        hold = ctx.hold(system, SEED_SPECTRUM_RPM, f"1180 rpm hold, outer-race dent, {1e3 * m:g} g")
        sp = amplitude_spectrum(hold.signal, hold.result.fs)
        pk = peaks(sp, f1, orders, BAND_HZ, n=N_PEAKS)
        rows.append(_ranking(pk, sp, orders["BPFO"] * f1, hold, m))
    return pd.DataFrame(rows).sort_values("unbalance_g", ignore_index=True)


def step_spectrum(ctx: Context) -> StepResult:
    """The 1180 rpm hold with the outer-race dent: spectrum, named peaks, BPFO family, loads."""
    st = StepResult("spectrum_1180", "Spectrum at 1180 rpm, outer-race defect, 66 g unbalance")
    system, info = ctx.system(rigid=False, defect="outer")
    hold = ctx.hold(system, SEED_SPECTRUM_RPM, "1180 rpm hold, outer-race dent, 66 g")
    fs = hold.result.fs
    sp = amplitude_spectrum(hold.signal, fs)
    keep = sp.frequency_hz <= 1000.0
    ctx.csv(pd.DataFrame({"frequency_hz": sp.frequency_hz[keep], "amplitude": sp.amplitude[keep]}),
            "spectrum_1180.csv", st.files)
    f = defect_frequencies(system.bearings[1].bearing, SEED_SPECTRUM_RPM)
    f1 = SEED_SPECTRUM_RPM / 60.0
    orders = {"BPFO": f.bpfo / f1}
    pk = peaks(sp, f1, orders, BAND_HZ, n=N_PEAKS)
    ctx.csv(pk[["frequency_hz", "amplitude", "label", "snr_db"]], "spectrum_1180_peaks.csv", st.files)
    env = envelope_spectrum(hold.signal, fs, band_hz=(1000.0, 4500.0))
    env_keep = env.frequency_hz <= 400.0
    ctx.csv(pd.DataFrame({"frequency_hz": env.frequency_hz[env_keep], "amplitude": env.amplitude[env_keep]}),
            "spectrum_1180_envelope.csv", st.files)
    dent = (ctx.model["defect_length"], ctx.model["defect_depth"])
    ctx.png(spectrum_figure(sp, env, pk, f1, float(f.bpfo), BAND_HZ, dent), "spectrum_1180.png", st.files)
    main = _ranking(pk, sp, float(f.bpfo), hold, ctx.unbalance_mass)
    ctx.csv(_unbalance_scan(ctx, f1, orders, main), "spectrum_1180_unbalance.csv", st.files)
    lines = family_lines(f1, orders, BAND_HZ)
    st.summary = {
        "bearing_static_load_N": [math.hypot(*v) for v in info["bearing_loads"]],
        "bearing_min_load_N": [float(v) for v in hold.min_load],
        "settle_s": hold.settle_s, "slow_mode": hold.slow_mode,
        "shaft_hz": f1, "bpfo_hz": float(f.bpfo), "band_hz": BAND_HZ,
        "bpfo_amp": main["bpfo_amplitude"],
        "bpfo_snr_db": float(20 * math.log10(sp.amplitude[abs(sp.frequency_hz - f.bpfo).argmin()]
                                             / local_floor(sp, f.bpfo, lines))),
        "bpfo_rank": main["bpfo_rank"],
        "amp_1x": line_amplitude(sp, f1),
        "top_lines": pk["label"].head(5).tolist(),
        "top_frequencies_hz": pk["frequency_hz"].head(5).round(2).tolist(),
        "bpfo_family_in_top5": main["bpfo_family_in_top5"],
        "envelope_bpfo_amp": line_amplitude(env, f.bpfo),
        "defect_angle_deg": math.degrees(info["defect_angle"]),
    }
    return st
