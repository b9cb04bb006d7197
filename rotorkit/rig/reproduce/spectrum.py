"""Step 4 of the study: the spectrum at 1180 rpm (seed Fig. 8) with an outer-race dent at the
centre of bearing B's load zone and the 66 g unbalance; its strongest lines named after the 1x
and BPFO families with their height over the local floor, and the bearing loads of the measured
part (is every bearing in contact?). The same hold is repeated at smaller unbalance masses
(``spectrum_1180_unbalance.csv``): where BPFO itself ranks as the rotating load shrinks; and
with longer and shorter dents at 66 g (``spectrum_1180_defect_length.csv``). And
the transfer path (``spectrum_1180_transfer.csv``, :func:`bpfo_transfer_path`): how much of each
BPFO harmonic's amplitude is the rig's frequency response and how much the dent's excitation.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

from ...bearings.kinematics import defect_frequencies
from ...signals import amplitude_spectrum, envelope_spectrum
from .analysis import ENVELOPE_BAND, family_lines, line_amplitude, local_floor, peaks
from .context import Context
from .figures import spectrum_figure, transfer_figure
from .settings import SEED_SPECTRUM_RPM, StepResult

__all__ = ["BAND_HZ", "bpfo_transfer_path", "step_spectrum"]

#: The band of the seed's claim: "BPFO within the five strongest lines below 300 Hz".
BAND_HZ = 300.0

#: How many of the strongest lines are named (a rank beyond is "not among them").
N_PEAKS = 15

_SIDEBAND = re.compile(r"BPFO [+-] \d*x")


def _ranking(pk: pd.DataFrame, sp, bpfo_hz: float, hold, lines: dict) -> dict:
    """Where BPFO ranks among the strongest lines ``pk`` (:func:`.analysis.peaks` of ``sp``) and
    its height over the local floor between the ``lines`` (:func:`.analysis.family_lines`), with
    the family's share of the five strongest and the hold's bearing loads (one row of a scan)."""
    ranks = pk.index[pk["label"] == "BPFO"].tolist()
    top = pk["label"].head(5)
    peak = sp.amplitude[abs(sp.frequency_hz - bpfo_hz).argmin()]
    return {"bpfo_rank": int(ranks[0]) + 1 if ranks else None,
            "bpfo_amplitude": line_amplitude(sp, bpfo_hz),
            "bpfo_snr_db": float(20 * math.log10(peak / local_floor(sp, bpfo_hz, lines))),
            "strongest_line": pk["label"].iloc[0], "strongest_amplitude": float(pk["amplitude"].iloc[0]),
            "bpfo_family_in_top5": int(sum("BPFO" in lab for lab in top)),
            "sidebands_in_top5": int(sum(bool(_SIDEBAND.search(lab)) for lab in top)),
            "min_load_a_N": float(hold.min_load[0]), "min_load_b_N": float(hold.min_load[1])}


def bpfo_transfer_path(rotor, bearing: int, output: str, speed_rpm: float, bpfo_hz: float,
                       pulse_s: float, sp, n_harmonics: int = 4) -> pd.DataFrame:
    """Split each BPFO harmonic's amplitude into the rig's transfer path and the dent's excitation.

    A dent on the outer race acts through equal and opposite vertical contact forces on the shaft
    at the bearing and on its housing. The linear rig (bearings linearised at their static loads)
    gives the accelerance ``G_k`` from that force pair to the recorded freedom at each harmonic
    ``k BPFO`` (:func:`rotorkit.rotor.response.frequency_response`, undamped: valid away from the
    natural frequencies). The simulated line amplitude ``A_k`` over ``|G_k|`` is the excitation
    the dent supplied, N. For comparison, a ball unloaded for ``pulse_s`` at every passage (a
    rectangular pulse train) has Fourier coefficients in the ratio
    ``sinc(k BPFO tau) / sinc(BPFO tau)``: a train of pulses much shorter than its period has a
    flat line spectrum up to about 1 / tau (Randall & Antoni 2011, MSSP 25, 485-520). Entry and
    exit impulses alone would give ``cos(pi k BPFO tau)``, a little lower at the same ``tau``.

    Parameters
    ----------
    rotor : Rotor
        The linear rig (:meth:`rotorkit.rig.model.RigModel.build`).
    bearing : int
        Index of the bearing with the dent.
    output : str
        Recorded freedom, e.g. ``"h1.y"`` (a label of :meth:`Rotor.dof_labels`).
    speed_rpm, bpfo_hz, pulse_s : float
        Shaft speed (rpm), ball-pass frequency (Hz), the dent's passage time per ball (s).
    sp : Spectrum
        The simulated amplitude spectrum of ``output`` (peak-scaled, m/s^2).
    n_harmonics : int, optional
        Harmonics of BPFO to list (default 4: all below 300 Hz at 1180 rpm).

    Returns
    -------
    DataFrame
        ``harmonic``, ``frequency_hz``, ``amplitude`` (m/s^2), ``gain`` ((m/s^2)/N),
        ``gain_relative`` (to the fundamental's), ``excitation_N``, ``excitation_relative`` and
        ``pulse_relative`` (the short-pulse expectation for ``excitation_relative``).
    """
    labels = rotor.dof_labels()
    shaft = labels[rotor.dof_index(rotor.node_at(rotor.bearings[bearing].position), "uy")]
    ring = labels[rotor.housing_dof_index(bearing, "y")]
    k = np.arange(1, n_harmonics + 1)
    f = k * bpfo_hz
    gain = rotor.frequency_response(f, {ring: 1.0, shaft: -1.0}, output,
                                    speed_rpm=speed_rpm)["magnitude"].to_numpy()
    amp = np.array([line_amplitude(sp, fk) for fk in f])
    exc = amp / gain
    return pd.DataFrame({"harmonic": k, "frequency_hz": f, "amplitude": amp, "gain": gain,
                         "gain_relative": gain / gain[0], "excitation_N": exc,
                         "excitation_relative": exc / exc[0],
                         "pulse_relative": np.sinc(f * pulse_s) / np.sinc(bpfo_hz * pulse_s)})


def _scan(ctx: Context, f1: float, orders: dict, lines: dict, main_row: dict, key: str,
          cases: dict) -> pd.DataFrame:
    """The 1180 rpm hold with the outer-race dent for each of ``cases`` (value of column ``key``
    -> (keywords of :meth:`Context.system`, label)), plus the main hold's row ``main_row``;
    ``lines`` as :func:`.analysis.family_lines` gives them for the floor."""
    rows = [main_row]
    for value, (kw, label) in cases.items():
        system, _ = ctx.system(rigid=False, defect="outer", **kw)
        hold = ctx.hold(system, SEED_SPECTRUM_RPM, f"1180 rpm hold, outer-race dent, {label}")
        sp = amplitude_spectrum(hold.signal, hold.result.fs)
        pk = peaks(sp, f1, orders, BAND_HZ, n=N_PEAKS)
        rows.append({key: value} | _ranking(pk, sp, orders["BPFO"] * f1, hold, lines))
    return pd.DataFrame(rows).sort_values(key, ignore_index=True)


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
    env = envelope_spectrum(hold.signal, fs, band_hz=ENVELOPE_BAND)
    env_keep = env.frequency_hz <= 400.0
    ctx.csv(pd.DataFrame({"frequency_hz": env.frequency_hz[env_keep], "amplitude": env.amplitude[env_keep]}),
            "spectrum_1180_envelope.csv", st.files)
    dent = (ctx.model["defect_length"], ctx.model["defect_depth"])
    ctx.png(spectrum_figure(sp, env, pk, f1, float(f.bpfo), BAND_HZ, dent), "spectrum_1180.png", st.files)
    lines = family_lines(f1, orders, BAND_HZ)
    main = _ranking(pk, sp, float(f.bpfo), hold, lines)
    masses = {1e3 * m: ({"unbalance_mass": m}, f"{1e3 * m:g} g") for m in ctx.s.spectrum_unbalance_masses}
    ctx.csv(_scan(ctx, f1, orders, lines, {"unbalance_g": 1e3 * ctx.unbalance_mass} | main,
                  "unbalance_g", masses), "spectrum_1180_unbalance.csv", st.files)
    lengths = {1e3 * L: ({"defect_length": L}, f"{1e3 * L:g} mm long, 66 g")
               for L in ctx.s.spectrum_defect_lengths}
    ctx.csv(_scan(ctx, f1, orders, lines, {"defect_length_mm": 1e3 * dent[0]} | main,
                  "defect_length_mm", lengths), "spectrum_1180_defect_length.csv", st.files)
    pulse_s = info["defect_width"] / (2 * math.pi * float(f.ftf))
    path = bpfo_transfer_path(ctx.linear_rotor(), 1, ctx.s.output, SEED_SPECTRUM_RPM, float(f.bpfo),
                              pulse_s, sp)
    ctx.csv(path, "spectrum_1180_transfer.csv", st.files)
    ctx.png(transfer_figure(path), "spectrum_1180_transfer.png", st.files)
    st.summary = {
        "bearing_static_load_N": [math.hypot(*v) for v in info["bearing_loads"]],
        "bearing_min_load_N": [float(v) for v in hold.min_load],
        "settle_s": hold.settle_s, "slow_mode": hold.slow_mode,
        "shaft_hz": f1, "bpfo_hz": float(f.bpfo), "band_hz": BAND_HZ,
        "bpfo_amp": main["bpfo_amplitude"],
        "bpfo_snr_db": main["bpfo_snr_db"],
        "bpfo_rank": main["bpfo_rank"],
        "amp_1x": line_amplitude(sp, f1),
        "top_lines": pk["label"].head(5).tolist(),
        "top_frequencies_hz": pk["frequency_hz"].head(5).round(2).tolist(),
        "bpfo_family_in_top5": main["bpfo_family_in_top5"],
        "envelope_bpfo_amp": line_amplitude(env, f.bpfo),
        "defect_angle_deg": math.degrees(info["defect_angle"]),
        "defect_pulse_s": pulse_s,
    }
    return st
