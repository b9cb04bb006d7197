"""Steps 2 and 3 of the study: Campbell diagrams from simulated run-ups of the rig on nonlinear
bearings, rigid shaft (seed Fig. 5: BPF lines, the rocking mode and its shift with clearance)
and flexible shaft (seed Figs. 6-7: 1x and harmonics, the model's forward / backward whirl
branches, :meth:`rotorkit.rotor.assembly.Rotor.campbell`), with the run-up's order-tracked 1x
checked against a hold at the same speed.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...rotor.modal import critical_speeds
from ...signals import amplitude_spectrum, order_cut, order_track
from ..model import default_rig
from ..validation import rocking_frequency
from .analysis import (
    bpfo_order,
    line_amplitude,
    line_table,
    order_resonance,
    order_spectrum_of,
    ridge,
    waterfall,
    waterfall_csv,
)
from .context import Context
from .figures import (
    campbell_flexible_figure,
    campbell_rigid_figure,
    order_lines_figure,
    order_spectrum_figure,
    rocking_clearance_figure,
)
from .settings import StepResult

__all__ = ["BENDING_BANDS", "one_x_track", "step_campbell_flexible", "step_campbell_rigid"]

#: Frequency bands of the two bending pairs of Table 1 (overhang bending, disc tilt), Hz.
BENDING_BANDS = ((20.0, 40.0), (140.0, 220.0))
#: Order tracking starts at this fraction of the run-up's top speed.
_TRACK_FROM = 0.1


def one_x_track(res, label: str, min_rpm: float) -> tuple[np.ndarray, np.ndarray]:
    """The run-up's 1x versus speed by computed order tracking (:func:`rotorkit.signals.order_track`)
    and band-power order cuts over 8-revolution blocks (:func:`rotorkit.signals.order_cut`: no
    picket-fence loss, unlike the largest STFT bin). Returns (speed in rpm, amplitude)."""
    keep = res.speed_rpm >= min_rpm
    tr = order_track(res.signal(label)[keep], res.fs, speed_rpm=res.speed_rpm[keep],
                     samples_per_rev=64, min_speed_rpm=min_rpm)
    cut = order_cut(tr, 1.0, revolutions_per_block=8.0, overlap=0.75)
    return np.asarray(cut.speed_rpm), np.asarray(cut.amplitude).reshape(len(cut.speed_rpm), -1)[:, 0]


def _runup_campbell(ctx: Context, system, st: StepResult, shaft: str):
    """The seed's run-up of ``system`` and what both Campbell steps write from it: line table,
    order spectrum (CSV and figure) and the waterfall CSV."""
    s = ctx.s
    res = ctx.runup(system, f"{shaft}-shaft run-up 0-{s.runup_rpm:g} rpm")
    wf = waterfall(res, s.output, s.nperseg)
    bpfo = bpfo_order(system.bearings[1].bearing)
    lines = line_table(wf, bpfo, 0.2 * s.runup_rpm)
    ctx.csv(lines, f"campbell_{shaft}_lines.csv", st.files)
    orders, ordsum = order_spectrum_of(res, s.output, 0.5 * s.runup_rpm, bpfo)
    ctx.csv(orders, f"campbell_{shaft}_orders.csv", st.files)
    ctx.png(order_spectrum_figure(orders, bpfo, f"{shaft.capitalize()} shaft", s),
            f"campbell_{shaft}_orders.png", st.files)
    ctx.csv(waterfall_csv(wf, 600.0), f"campbell_{shaft}_waterfall.csv", st.files)
    return res, wf, bpfo, lines, ordsum


def step_campbell_rigid(ctx: Context) -> StepResult:
    """The rigid-shaft run-up: waterfall, BPF lines, the rocking mode and its shift with clearance."""
    s = ctx.s
    st = StepResult("campbell_rigid", "Campbell diagram from a simulated run-up, rigid shaft")
    system, info = ctx.system(rigid=True)
    _, wf, bpfo, lines, ordsum = _runup_campbell(ctx, system, st, "rigid")
    rig_clear = float(system.bearings[1].bearing.diametral_clearance)
    rocking = rocking_frequency(default_rig(), ctx.params)
    rows = []
    wfs = {}
    for c in s.clearances:
        if abs(c - rig_clear) < 1e-12:
            w = wf
        else:
            sys_c, _ = ctx.system(rigid=True, clearance=c)
            w = waterfall(ctx.runup(sys_c, f"rigid-shaft run-up, clearance {c * 1e6:g} µm"), s.output,
                          s.nperseg)
        f_model = rocking_frequency(default_rig().with_clearance(c), ctx.params)
        wfs[c] = (w, f_model)
        rows.append({"diametral_clearance_um": 1e6 * c, "rocking_model_hz": f_model,
                     "rocking_ridge_hz": ridge(w, f_model, 0.5 * s.runup_rpm),
                     "order_lines_peak_hz": order_resonance(w, f_model, 0.5 * s.runup_rpm)})
    rock = pd.DataFrame(rows)
    ctx.csv(rock, "campbell_rigid_rocking.csv", st.files)
    modes = info["rotor"].modal(0.0, 8)
    ctx.csv(modes[["mode", "frequency_hz", "kind", "whirl", "energy_x", "energy_y"]],
            "campbell_rigid_modes.csv", st.files)
    ctx.png(campbell_rigid_figure(wf, bpfo, rocking, s), "campbell_rigid.png", st.files)
    ctx.png(rocking_clearance_figure(wfs, s), "campbell_rigid_clearance.png", st.files)
    top = lines[lines["speed_rpm"] >= 0.8 * s.runup_rpm]
    st.summary = {
        "bpf_order": bpfo,
        "bpf_rel_error_median": float(np.median(np.abs(top["bpfo_peak_hz"] / top["bpfo_kinematic_hz"] - 1))),
        "bpf_over_background": float(np.median(top["amp_bpfo"] / top["background_amp"])),
        "amp_1x_top": float(top["amp_1x"].median()), "amp_bpf_top": float(top["amp_bpfo"].median()),
        "amp_2bpf_top": float(top["amp_2bpfo"].median()),
        "rocking_model_hz": rocking, "rocking": rock.to_dict(orient="list"),
        "order_spectrum": ordsum,
        "bearing_loads_N": np.hypot(*info["bearing_loads"].T).tolist(),
    }
    return st


def _model_campbell(ctx: Context, st: StepResult) -> tuple[pd.DataFrame, pd.DataFrame, np.ndarray]:
    """The updated linear model's Campbell diagram (lateral modes), its 1x critical speeds and the
    forward / backward split of the bending pairs at 0 and the run-up's top speed (CSVs)."""
    s = ctx.s
    speeds = np.linspace(0.0, s.campbell_max_rpm, 51)
    camp = ctx.linear_rotor().campbell(speeds, 8)
    camp = camp[camp["kind"] != "torsional"]
    cols = ["speed_rpm", "mode", "frequency_hz", "damped_frequency_hz", "damping_ratio", "whirl", "kind"]
    ctx.csv(camp[cols], "campbell_model.csv", st.files)
    crit = critical_speeds(camp, orders=(1.0,))
    ctx.csv(crit, "critical_speeds_model.csv", st.files)
    split = []
    s_top = speeds[np.argmin(np.abs(speeds - s.runup_rpm))]
    for k, (lo, hi) in enumerate(BENDING_BANDS, start=1):
        at = {rpm: camp[(camp["speed_rpm"] == rpm) & camp["frequency_hz"].between(lo, hi)]
              for rpm in (0.0, s_top)}
        split.append({"pair": k, "band": f"{lo:g}-{hi:g} Hz",
                      "standstill_hz": " / ".join(f"{f:.2f}" for f in at[0.0]["frequency_hz"]),
                      "top_speed_hz": " / ".join(f"{f:.2f} ({w})" for f, w in
                                                 zip(at[s_top]["frequency_hz"], at[s_top]["whirl"],
                                                     strict=True)),
                      "split_standstill_hz": float(np.ptp(at[0.0]["frequency_hz"])) if len(at[0.0]) > 1
                      else float("nan"),
                      "split_top_hz": float(np.ptp(at[s_top]["frequency_hz"])) if len(at[s_top]) > 1
                      else float("nan")})
    ctx.csv(pd.DataFrame(split), "campbell_model_split.csv", st.files)
    return camp, crit, speeds


def _one_x_check(ctx: Context, system, res, st: StepResult) -> dict:
    """The run-up's order-tracked 1x against a hold at ``check_rpm`` (same system)."""
    s = ctx.s
    sp_rpm, amp = one_x_track(res, s.output, _TRACK_FROM * s.runup_rpm)
    ctx.csv(pd.DataFrame({"speed_rpm": sp_rpm, "amp_1x": amp}), "campbell_flexible_1x.csv", st.files)
    hold = ctx.hold(system, s.check_rpm, f"flexible-shaft hold at {s.check_rpm:g} rpm (1x check)")
    steady = line_amplitude(amplitude_spectrum(hold.signal, hold.result.fs), s.check_rpm / 60.0)
    tracked = float(np.interp(s.check_rpm, sp_rpm, amp))
    return {"check_rpm": s.check_rpm, "amp_1x_tracked": tracked, "amp_1x_steady": steady,
            "tracked_vs_steady_pct": 100.0 * (tracked / steady - 1.0), "settle_s": hold.settle_s,
            "slow_mode": hold.slow_mode}


def step_campbell_flexible(ctx: Context) -> StepResult:
    """The flexible-shaft run-up with the model's Campbell lines: 1x, BPFO lines, the split of the
    bending pairs, the 1x check."""
    s = ctx.s
    st = StepResult("campbell_flexible", "Campbell diagram from a simulated run-up, flexible shaft")
    system, _ = ctx.system(rigid=False)
    res, wf, bpfo, lines, ordsum = _runup_campbell(ctx, system, st, "flexible")
    camp, crit, _ = _model_campbell(ctx, st)
    sub = camp[(camp["speed_rpm"] <= s.runup_rpm + 1e-9) & (camp["frequency_hz"] < 600.0)]
    ctx.png(campbell_flexible_figure(wf, sub, s), "campbell_flexible.png", st.files)
    ctx.png(order_lines_figure(lines), "campbell_flexible_lines.png", st.files)
    top = lines[lines["speed_rpm"] >= 0.8 * s.runup_rpm]
    split = pd.read_csv(ctx.out / "campbell_model_split.csv")
    others = ("amp_2x", "amp_3x", "amp_bpfo", "amp_bpfo_m1x", "amp_bpfo_p1x", "amp_2bpfo")
    st.summary = {
        "bpfo_order": bpfo,
        "amp_1x_top": float(top["amp_1x"].median()),
        "amp_top": {c[4:]: float(top[c].median()) for c in others},
        "one_x_over_next": float(top["amp_1x"].median() / max(top[c].median() for c in others)),
        "order_spectrum": ordsum,
        "split_top_hz": split["split_top_hz"].tolist(),
        "split_standstill_hz": split["split_standstill_hz"].tolist(),
        "critical_1x_rpm": crit["speed_rpm"].round(0).tolist(),
        "ridge_2nd_pair_top_hz": ridge(wf, 0.5 * sum(BENDING_BANDS[1]), 0.8 * s.runup_rpm, 0.2),
        "one_x_check": _one_x_check(ctx, system, res, st),
    }
    return st
