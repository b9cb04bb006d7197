"""Numbers read from the study's simulated records: order-line amplitudes in waterfall frames,
order spectra of run-ups, named spectral peaks, non-order ridges.

Plain functions of arrays and rotorkit.signals results; no model, no figures. Frequencies in Hz,
amplitudes in the signal's unit (m/s^2 peak), orders in multiples of the shaft speed.
"""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pandas as pd
import scipy.signal as ss

from ...bearings.kinematics import defect_frequencies
from ...signals import order_spectrum, order_track, runup_waterfall

__all__ = ["ENVELOPE_BAND", "amp_at", "bpfo_order", "family_lines", "line_amplitude", "line_table",
           "local_floor", "order_resonance", "order_spectrum_of", "peaks", "ridge", "waterfall",
           "waterfall_csv"]

#: Envelope (demodulation) band of the study's envelope spectra, Hz (inside the 5 kHz band).
ENVELOPE_BAND = (1000.0, 4500.0)


def bpfo_order(bearing) -> float:
    """BPFO of ``bearing`` in orders of the shaft speed (outer ring fixed)."""
    return float(defect_frequencies(bearing, 60.0).bpfo)  # at 60 rpm the shaft turns at 1 Hz


def amp_at(freq: np.ndarray, amp: np.ndarray, f0: float, half_width: float) -> tuple[float, float]:
    """(largest amplitude, its frequency) within f0 +- half_width (Hz)."""
    sel = np.abs(freq - f0) <= half_width
    if not np.any(sel) or f0 <= 0:
        return float("nan"), float("nan")
    i = np.argmax(np.where(sel, amp, -np.inf))
    return float(amp[i]), float(freq[i])


def line_table(wf, bpfo: float, min_rpm: float) -> pd.DataFrame:
    """Amplitudes of the order lines in each waterfall frame (>= ``min_rpm``), m/s^2 peak.

    Each line's amplitude is the largest bin within +- 1.5 bins of its frequency; for the BPFO
    line also the frequency of the largest bin within +- 10 % of the kinematic BPFO (a band free
    of shaft orders: 3.23x to 3.94x) and the median level of the band between 1.1 and 1.9 BPFO
    (the background between the BPFO family's lines).
    """
    df_ = wf.frequency_hz[1] - wf.frequency_hz[0]
    hw = 1.5 * df_
    lines = {"1x": 1.0, "2x": 2.0, "3x": 3.0, "bpfo": bpfo, "bpfo_m1x": bpfo - 1.0,
             "bpfo_p1x": bpfo + 1.0, "2bpfo": 2 * bpfo}
    rows = []
    for k in range(len(wf.time_s)):
        rpm = float(wf.speed_rpm[k])
        if rpm < min_rpm:
            continue
        a = wf.amplitude[k]
        f1 = rpm / 60.0
        row = {"time_s": float(wf.time_s[k]), "speed_rpm": rpm, "shaft_hz": f1,
               "bpfo_kinematic_hz": bpfo * f1, "bin_hz": float(df_)}
        for name, o in lines.items():
            row[f"amp_{name}"] = amp_at(wf.frequency_hz, a, o * f1, hw)[0]
        _, fpk = amp_at(wf.frequency_hz, a, bpfo * f1, max(0.1 * bpfo * f1, hw))
        row["bpfo_peak_hz"] = fpk
        band = (wf.frequency_hz > 1.1 * bpfo * f1) & (wf.frequency_hz < 1.9 * bpfo * f1)
        row["background_amp"] = float(np.median(a[band])) if band.any() else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


def order_spectrum_of(res, label: str, min_rpm: float, bpfo: float) -> tuple[pd.DataFrame, dict]:
    """Order spectrum (computed order tracking, :func:`rotorkit.signals.order_track`) of the part
    of a run-up above ``min_rpm``, and the BPFO family read from it.

    Order-domain averaging keeps lines locked to the shaft angle (orders, BPFO at a fixed order
    for a fixed cage ratio) sharp while speed-independent resonance bands smear: the counterpart
    of the seed's order tracking of its measured run-up. Blocks of 32 revolutions (1/32 order
    bins) keep the leakage of the strong shaft orders off BPFO, 0.415 orders from the nearest.
    For each of BPFO, BPFO +- 1x and 2 BPFO the record holds the largest bin within +- 0.1
    orders, where it is, and its height over the floor: the median of the bins 0.1-0.4 orders
    from it that lie more than 0.1 orders from every shaft order.
    """
    keep = res.speed_rpm >= min_rpm
    tr = order_track(res.signal(label)[keep], res.fs, speed_rpm=res.speed_rpm[keep],
                     samples_per_rev=64)
    n_rev = float(tr.revolutions[-1] - tr.revolutions[0])
    sp = order_spectrum(tr, revolutions_per_block=min(32.0, 0.5 * n_rev), overlap=0.5)
    o, a = sp.order, sp.amplitude
    table = pd.DataFrame({"order": o, "amplitude": a})[o <= 12.0]
    out = {"order_bin": float(o[1] - o[0])}
    off_orders = np.abs(o - np.round(o)) > 0.1
    for name, c in (("bpfo", bpfo), ("bpfo_m1x", bpfo - 1), ("bpfo_p1x", bpfo + 1), ("2bpfo", 2 * bpfo)):
        sel = np.abs(o - c) <= 0.1
        i = int(np.argmax(np.where(sel, a, -np.inf)))
        ring = (np.abs(o - c) > 0.1) & (np.abs(o - c) <= 0.4) & off_orders
        out[f"{name}_peak_order"] = float(o[i])
        out[f"{name}_amp"] = float(a[i])
        out[f"{name}_over_background"] = float(a[i] / np.median(a[ring])) if ring.any() else float("nan")
    out["1x_amp"] = float(a[np.argmin(np.abs(o - 1.0))])
    return table, out


def line_amplitude(sp, f0: float, half_bins: int = 2) -> float:
    """Peak amplitude of a line at ``f0`` (Hz) from the band power of a peak-scaled spectrum
    ``sp`` (:func:`rotorkit.signals.amplitude_spectrum`; Hann window unless ``sp.window`` says
    otherwise) within +- ``half_bins`` bins of its largest bin near ``f0``:
    ``A = sqrt(sum A_k^2 / ENBW)``, ENBW the window's equivalent noise
    bandwidth in bins (1.5 for Hann). Independent of where the line falls between bins (no
    scalloping loss) while the band holds the window's main lobe (Brandt 2011, sec. 9.3)."""
    f, a = sp.frequency_hz, sp.amplitude
    if not 0.0 < f0 < f[-1]:
        return float("nan")
    near = int(np.argmin(np.abs(f - f0)))
    lo, hi = max(near - 1, 0), min(near + 2, len(f))
    k = lo + int(np.argmax(a[lo:hi]))
    band = slice(max(k - half_bins, 0), min(k + half_bins + 1, len(f)))
    n = 2 * (len(f) - 1)
    w = ss.get_window(getattr(sp, "window", "hann"), n, fftbins=True)
    enbw = n * np.sum(w**2) / np.sum(w) ** 2
    return float(np.sqrt(np.sum(a[band] ** 2) / enbw))


def family_lines(f_shaft: float, orders: dict[str, float], fmax: float, sidebands: int = 2) -> dict:
    """Named line frequencies below ``fmax`` (Hz): the shaft harmonics ``kx`` and, for each
    ``{name: order}`` (e.g. ``{"BPFO": 3.58}``), its harmonics ``k name`` with +- ``sidebands``
    shaft-order sidebands (``k name +- j x``)."""
    lines = {f"{k}x": k * f_shaft for k in range(1, int(fmax / f_shaft) + 1)}
    for name, o in orders.items():
        for k in range(1, int(fmax / (o * f_shaft)) + 2):
            base = f"{k} {name}" if k > 1 else name
            for j in range(-sidebands, sidebands + 1):
                fj = (k * o + j) * f_shaft
                if 0.0 < fj <= fmax:
                    lines[base if j == 0 else f"{base} {'+' if j > 0 else '-'} {abs(j)}x"] = fj
    return lines


def local_floor(sp, f0: float, lines: dict, width_hz: float = 10.0, guard_bins: int = 3) -> float:
    """Median amplitude of the bins within +- ``width_hz`` of ``f0`` that are more than
    ``guard_bins`` bins from every line of ``lines`` (the spectrum's floor between the lines)."""
    f, a = sp.frequency_hz, sp.amplitude
    df_ = f[1] - f[0]
    sel = np.abs(f - f0) <= width_hz
    for fl in lines.values():
        sel &= np.abs(f - fl) > guard_bins * df_
    return float(np.median(a[sel])) if sel.any() else float("nan")


def peaks(sp, f_shaft: float, orders: dict[str, float], fmax: float, n: int = 10) -> pd.DataFrame:
    """The ``n`` strongest lines below ``fmax`` (Hz) of spectrum ``sp``: local maxima at least
    0.4 shaft orders apart, each with its band-power amplitude (:func:`line_amplitude`), its name
    (the nearest line of :func:`family_lines` within 1.5 bins plus 0.5 %, else "-") and its
    height over the local floor (:func:`local_floor`), dB; sorted by amplitude."""
    f, a = sp.frequency_hz, sp.amplitude
    df_ = f[1] - f[0]
    sel = (f > 0.5 * f_shaft) & (f <= fmax)
    idx, _ = ss.find_peaks(np.where(sel, a, 0.0), distance=max(1, round(0.4 * f_shaft / df_)))
    idx = idx[sel[idx]]
    lines = family_lines(f_shaft, orders, fmax * 1.05)
    rows = []
    for i in idx:
        name, fl = min(lines.items(), key=lambda kv: abs(kv[1] - f[i]))
        ok = abs(fl - f[i]) <= 1.5 * df_ + 0.005 * fl
        floor = local_floor(sp, f[i], lines)
        rows.append({"frequency_hz": float(f[i]), "amplitude": line_amplitude(sp, f[i]),
                     "label": name if ok else "-", "line_hz": fl if ok else float("nan"),
                     "snr_db": float(20 * np.log10(a[i] / floor)) if floor > 0 else float("nan")})
    out = pd.DataFrame(rows, columns=["frequency_hz", "amplitude", "label", "line_hz", "snr_db"])
    return out.sort_values("amplitude", ascending=False).head(n).reset_index(drop=True)


def waterfall(res, label: str, nperseg: int):
    """STFT waterfall of output ``label`` of a run-up (``nperseg`` samples, 90 % overlap)."""
    x = res.signal(label)
    return runup_waterfall(x, res.fs, speed_rpm=res.speed_rpm, nperseg=nperseg, overlap=0.9)


def waterfall_csv(wf, fmax: float) -> pd.DataFrame:
    keep = wf.frequency_hz <= fmax
    cols = {f"{f:.2f}": wf.amplitude[:, i] for i, f in zip(np.where(keep)[0], wf.frequency_hz[keep],
                                                         strict=True)}
    return pd.DataFrame({"speed_rpm": wf.speed_rpm, **cols})


def ridge(wf, f_model: float, min_rpm: float, rel: float = 0.2) -> float:
    """Frequency (Hz) of the strongest non-order ridge within f_model (1 +- rel): the power of
    the frame spectra above ``min_rpm`` is averaged bin by bin over the frames where that bin is
    more than 2 bins from every shaft order (the order lines masked), and the largest average
    in the band is taken."""
    sel = wf.speed_rpm >= min_rpm
    f = wf.frequency_hz
    df_ = f[1] - f[0]
    power = np.zeros_like(f)
    count = np.zeros_like(f)
    for k in np.where(sel)[0]:
        f1 = wf.speed_rpm[k] / 60.0
        free = np.abs(f / f1 - np.round(f / f1)) * f1 > 2 * df_
        power[free] += wf.amplitude[k, free] ** 2
        count[free] += 1
    band = (np.abs(f - f_model) <= rel * f_model) & (count > 0)
    if not band.any():
        return float("nan")
    mean = power[band] / count[band]
    return float(f[band][np.argmax(mean)])


def order_resonance(wf, f_model: float, min_rpm: float, rel: float = 0.25, bin_hz: float = 3.0) -> float:
    """Where the shaft-order lines of a run-up waterfall light up near ``f_model`` (Hz): the
    amplitudes of the orders 2 and up (largest bin within +- 1.5 bins of ``k f_shaft``) of every
    frame above ``min_rpm`` that fall within f_model (1 +- rel) are binned by frequency
    (``bin_hz``) and the bin of the largest median is returned (its centre, Hz). A resonance that
    the order lines cross (as the rigid rotor's rocking mode) shows there rather than as a free
    ridge."""
    f = wf.frequency_hz
    hw = 1.5 * (f[1] - f[0])
    lo, hi = (1.0 - rel) * f_model, (1.0 + rel) * f_model
    pts = []
    for k in np.where(wf.speed_rpm >= min_rpm)[0]:
        f1 = wf.speed_rpm[k] / 60.0
        for o in range(2, int(hi / f1) + 1):
            if lo <= o * f1 <= hi:
                pts.append((o * f1, amp_at(f, wf.amplitude[k], o * f1, hw)[0]))
    if not pts:
        return float("nan")
    p = np.array(pts)
    edges = np.arange(lo, hi + bin_hz, bin_hz)
    med = [np.median(p[(p[:, 0] >= a) & (p[:, 0] < b), 1]) if np.any((p[:, 0] >= a) & (p[:, 0] < b))
           else -np.inf for a, b in pairwise(edges)]
    i = int(np.argmax(med))
    return float(0.5 * (edges[i] + edges[i + 1]))
