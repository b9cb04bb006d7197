"""The study's figures, drawn on :class:`matplotlib.figure.Figure` objects (no pyplot state, no
backend chosen: a Figure saves itself to PNG with the Agg renderer).

The only module of :mod:`rotorkit.rig.reproduce` that imports matplotlib. Each function takes
numbers the steps computed and returns a Figure; :meth:`rotorkit.rig.reproduce.context.Context.png`
saves it. Conventions: linear axes where values are compared (with the numbers on the bars that
matter), waterfalls over a 70 dB colour range, one line style per kind of line with every line
named (on the plot or in a legend outside the data), markers only for the lines the report
discusses, small multiples instead of overlaid spectra, SI units with their symbols.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from .settings import SEED_SPECTRUM_RPM, ReproduceSettings

__all__ = [
    "antialias_figure",
    "campbell_flexible_figure",
    "campbell_rigid_figure",
    "order_lines_figure",
    "order_spectrum_figure",
    "rocking_clearance_figure",
    "spectrum_figure",
    "study_figure",
    "table1_figure",
    "transfer_figure",
]

#: Colour range of the waterfalls, dB.
DB_RANGE = 70.0
ACC = "m/s²"
#: One style per kind of line.
SHAFT = {"color": "white", "ls": "--", "lw": 0.8}
BEARING = {"color": "tab:red", "ls": "-", "lw": 1.0}
SIDEBAND = {"color": "tab:orange", "ls": ":", "lw": 1.0}
MODEL = {"forward": {"color": "gold", "ls": "-", "lw": 1.2},
         "backward": {"color": "deepskyblue", "ls": "--", "lw": 1.2}}


def _axes(nrows: int = 1, ncols: int = 1, sharey: bool = False, **kw):
    fig = Figure(**kw)
    return fig, fig.subplots(nrows, ncols, squeeze=False, sharey=sharey)


def _bar_labels(ax, bars, values, clip: float):
    """The value on each bar (bars clipped at +-clip carry their true value, inside the bar)."""
    for b, v in zip(bars, values, strict=True):
        if not np.isfinite(v):
            continue
        x = b.get_x() + b.get_width() / 2
        if abs(v) > clip:
            ax.annotate(f"{v:+.0f} %", (x, np.sign(v) * clip * 0.5), ha="center", va="center",
                        fontsize=7, rotation=90, color="white", fontweight="bold")
            continue
        ax.annotate(f"{v:+.1f}", (x, v), xytext=(0, 2 if v >= 0 else -2), textcoords="offset points",
                    ha="center", va="bottom" if v >= 0 else "top", fontsize=6.5)


def table1_figure(table: pd.DataFrame, parameters: pd.DataFrame) -> Figure:
    """Per Table 1 mode: the seed's error, rotorkit's estimate, the fit's residual and the
    leave-one-out error (the validation), model / measurement - 1 in %, linear axis."""
    fig, axs = _axes(figsize=(9, 4.6))
    ax = axs[0, 0]
    x = np.arange(len(table))
    cols = (("seed_error_pct", "seed's tuned model", "0.6"),
            ("estimate_error_pct", "rotorkit, physical estimates", "tab:blue"),
            ("residual_pct", "rotorkit, fit residual", "tab:green"),
            ("loo_error_pct", "rotorkit, leave-one-out (validation)", "tab:red"))
    clip = 8.0
    w = 0.2
    for j, (col, lab, color) in enumerate(cols):
        vals = table[col].to_numpy()
        bars = ax.bar(x + (j - 1.5) * w, np.clip(vals, -clip, clip), w, label=lab, color=color)
        if col in ("residual_pct", "loo_error_pct") or np.any(np.abs(vals) > clip):
            _bar_labels(ax, bars, vals, clip)
    ax.set_xticks(x, [f"{m}: {k}\n{f:.2f} Hz" for m, k, f in
                      zip(table["mode"], table["kind"], table["experimental_hz"], strict=True)], fontsize=7)
    ax.set_ylim(-clip * 1.35, clip * 1.35)
    for yv in (-3, 3):
        ax.axhline(yv, color="k", lw=0.5, ls=":")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_ylabel("model / measured - 1 [%] (labels: residual, leave-one-out)")
    free = ", ".join(parameters.loc[parameters["free"], "parameter"])
    ax.set_title(f"Table 1 (measured frequencies under the mode names); free parameters: {free}; "
                 "dotted: ±3 %", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return fig


def order_spectrum_figure(orders: pd.DataFrame, bpfo: float, what: str, s: ReproduceSettings) -> Figure:
    """Order spectrum of a run-up with the BPFO line, 2 BPFO and the +-1x sidebands marked."""
    fig, axs = _axes(figsize=(9, 3.6))
    ax = axs[0, 0]
    ax.semilogy(orders["order"], orders["amplitude"], lw=0.8, color="k")
    for k, style in ((1, BEARING), (2, BEARING)):
        ax.axvline(k * bpfo, **style, label="BPF(O) harmonics" if k == 1 else None)
        ax.annotate(f"{k} BPF" if k > 1 else "BPF", (k * bpfo, 1.0), xycoords=("data", "axes fraction"),
                    fontsize=7, color="tab:red", ha="left", va="top", rotation=90)
    for j in (-1, 1):
        ax.axvline(bpfo + j, **SIDEBAND, label="BPF ± 1x" if j == 1 else None)
    ax.set_xlabel("order [multiples of the shaft speed]")
    ax.set_ylabel(f"peak amplitude [{ACC}]")
    ax.set_xlim(0, 12)
    ax.set_title(f"{what}: order spectrum of the run-up above {0.5 * s.runup_rpm:g} rpm", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return fig


def _waterfall(ax, wf, fmax: float):
    """The run-up waterfall in dB re 1 m/s², a DB_RANGE wide colour scale from its maximum."""
    keep = wf.frequency_hz <= fmax
    z = 20 * np.log10(np.maximum(wf.amplitude[:, keep].T, 1e-12))
    top = float(np.percentile(z, 99.95))
    mesh = ax.pcolormesh(wf.speed_rpm, wf.frequency_hz[keep], z, shading="nearest", cmap="viridis",
                         vmin=top - DB_RANGE, vmax=top)
    ax.figure.colorbar(mesh, ax=ax, label=f"peak amplitude [dB re 1 {ACC}]", pad=0.01)
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_xlim(float(wf.speed_rpm.min()), float(wf.speed_rpm.max()))
    ax.set_ylim(0, fmax)


def _dark_legend(ax) -> None:
    """A legend outside the data on a dark ground, so that white and light lines show."""
    leg = ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.13, 1.0), facecolor="0.25",
                    edgecolor="0.25", labelcolor="white")
    leg.get_frame().set_alpha(1.0)


def _order_lines(ax, orders: dict, top_rpm: float, fmax: float, style: dict, kind: str):
    """Straight order lines f = o rpm / 60, each named at its end; one legend entry per kind."""
    s = np.array([0.0, top_rpm])
    for i, (name, o) in enumerate(orders.items()):
        ax.plot(s, o * s / 60.0, **style, label=kind if i == 0 else None)
        y = min(o * top_rpm / 60.0, fmax)
        x = top_rpm if o * top_rpm / 60.0 <= fmax else fmax * 60.0 / o
        ax.annotate(name, (x, y), color=style["color"], fontsize=7, ha="right", va="bottom")


def campbell_rigid_figure(wf, bpf: float, rocking_hz: float, s: ReproduceSettings) -> Figure:
    """Waterfall of the rigid-shaft run-up with the shaft orders, the BPF harmonics and the rigid
    model's rocking mode."""
    fig, axs = _axes(figsize=(9.5, 5.5))
    ax = axs[0, 0]
    fmax = 400.0
    _waterfall(ax, wf, fmax)
    top = float(wf.speed_rpm.max())
    _order_lines(ax, {"1x": 1.0, "2x": 2.0}, top, fmax, SHAFT, "shaft orders")
    _order_lines(ax, {"BPF": bpf, "2 BPF": 2 * bpf, "3 BPF": 3 * bpf}, top, fmax, BEARING,
                 "ball-pass harmonics")
    ax.axhline(rocking_hz, color="magenta", ls="-.", lw=1.0, label="rocking mode (linear model)")
    ax.annotate(f"rocking mode {rocking_hz:.0f} Hz", (0.02 * top, rocking_hz), color="magenta",
                fontsize=8, va="bottom")
    _dark_legend(ax)
    ax.set_title(f"Rigid shaft: run-up 0-{s.runup_rpm:g} rpm in {s.runup_duration:g} s, housing B "
                 "vertical acceleration", fontsize=10)
    return fig


def rocking_clearance_figure(wfs: dict, s: ReproduceSettings) -> Figure:
    """Small multiples: the rigid-shaft waterfall around the rocking mode for each clearance, the
    linear model's rocking frequency marked."""
    fig, axs = _axes(1, len(wfs), figsize=(4 * len(wfs), 3.8), sharey=True)
    for ax, (c, (wf, f_model)) in zip(axs[0], sorted(wfs.items()), strict=True):
        keep = (wf.frequency_hz >= 20.0) & (wf.frequency_hz <= 160.0)
        z = 20 * np.log10(np.maximum(wf.amplitude[:, keep].T, 1e-12))
        top = float(np.percentile(z, 99.95))
        ax.pcolormesh(wf.speed_rpm, wf.frequency_hz[keep], z, shading="nearest", cmap="viridis",
                      vmin=top - 50.0, vmax=top)
        ax.axhline(f_model, color="magenta", ls="-.", lw=1.0)
        ax.set_title(f"Pd = {c * 1e6:g} µm: rocking mode {f_model:.1f} Hz", fontsize=9)
        ax.set_xlabel("speed [rpm]")
    axs[0, 0].set_ylabel("frequency [Hz]")
    fig.suptitle("Rigid shaft: the rocking mode (dash-dot, linear model) moves with the clearance "
                 "(50 dB colour range)", fontsize=10)
    return fig


def campbell_flexible_figure(wf, campbell: pd.DataFrame, s: ReproduceSettings) -> Figure:
    """Waterfall of the flexible-shaft run-up with the shaft orders and the model's forward /
    backward whirl lines (``campbell``: the model's lateral modes up to the run-up's top speed)."""
    fig, axs = _axes(figsize=(9.5, 5.5))
    ax = axs[0, 0]
    fmax = 400.0
    _waterfall(ax, wf, fmax)
    _order_lines(ax, {"1x": 1.0, "2x": 2.0, "3x": 3.0}, float(wf.speed_rpm.max()), fmax, SHAFT,
                 "shaft orders")
    seen = set()
    for _, g in campbell.groupby("mode"):
        g = g.sort_values("speed_rpm")
        for _, seg in g.groupby((g["whirl"] != g["whirl"].shift()).cumsum()):
            kind = seg["whirl"].iloc[0]
            style = MODEL.get(kind, {"color": "white", "ls": ":", "lw": 1.0})
            label = f"model, {kind} whirl"
            ax.plot(seg["speed_rpm"], seg["frequency_hz"], **style, label=None if label in seen else label)
            seen.add(label)
    _dark_legend(ax)
    ax.set_title(f"Flexible shaft: run-up 0-{s.runup_rpm:g} rpm in {s.runup_duration:g} s, housing B "
                 "vertical, with the model's Campbell lines", fontsize=10)
    return fig


def order_lines_figure(lines: pd.DataFrame) -> Figure:
    """Amplitudes of the order lines of the STFT frames versus speed, one style per kind."""
    fig, axs = _axes(figsize=(9, 4))
    ax = axs[0, 0]
    styles = {"1x": ("k", "-"), "2x": ("0.4", "-"), "3x": ("0.7", "-"), "bpfo": ("tab:red", "-"),
              "bpfo_m1x": ("tab:orange", ":"), "bpfo_p1x": ("tab:orange", "--")}
    for name, (color, ls) in styles.items():
        label = name.replace("bpfo_m1x", "BPFO - 1x").replace("bpfo_p1x", "BPFO + 1x").replace("bpfo", "BPFO")
        ax.semilogy(lines["speed_rpm"], lines[f"amp_{name}"], color=color, ls=ls, label=label)
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel(f"peak amplitude [{ACC}]")
    ax.set_title("Flexible shaft: order lines from the STFT frames (housing B vertical)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return fig


def spectrum_figure(sp, env, peaks: pd.DataFrame, f1: float, bpfo_hz: float, band: float,
                    dent: tuple[float, float]) -> Figure:
    """The 1180 rpm spectrum below ``band`` with the five strongest lines named, the spectrum to
    1 kHz, and the envelope spectrum with the BPFO harmonics."""
    fig, axs = _axes(3, 1, figsize=(9, 9))
    ax = axs[0, 0]
    m = sp.frequency_hz <= band
    ax.semilogy(sp.frequency_hz[m], sp.amplitude[m], lw=0.7, color="k")
    legend = []
    for rank, (_, r) in enumerate(peaks.head(5).iterrows(), start=1):
        color = "tab:red" if "BPFO" in r["label"] else "tab:blue"
        ax.plot(r["frequency_hz"], r["amplitude"], "v", color=color, ms=6)
        ax.annotate(str(rank), (r["frequency_hz"], r["amplitude"]), xytext=(0, 5),
                    textcoords="offset points", ha="center", fontsize=8, color=color)
        legend.append(f"{rank}: {r['label']}, {r['frequency_hz']:.1f} Hz, {r['snr_db']:.0f} dB")
    k = int(np.argmin(np.abs(sp.frequency_hz - bpfo_hz)))
    if "BPFO" not in set(peaks.head(5)["label"]):
        ax.plot(sp.frequency_hz[k], sp.amplitude[k], "^", color="tab:red", ms=6)
        ax.annotate("BPFO", (sp.frequency_hz[k], sp.amplitude[k]), xytext=(0, -12),
                    textcoords="offset points", ha="center", fontsize=8, color="tab:red")
    ax.text(1.01, 1.0, "strongest lines\n(height over the\nlocal floor):\n" + "\n".join(legend),
            transform=ax.transAxes, fontsize=7, va="top")
    ax.set_ylim(top=float(sp.amplitude[m].max()) * 8)
    ax.set_xlim(0, band)
    ax.set_title(f"{SEED_SPECTRUM_RPM:g} rpm, outer-race dent {dent[0] * 1e3:g} mm x {dent[1] * 1e6:g} µm, "
                 f"66 g: the five strongest lines below {band:g} Hz", fontsize=9)
    ax = axs[1, 0]
    m = sp.frequency_hz <= 1000.0
    ax.semilogy(sp.frequency_hz[m], sp.amplitude[m], lw=0.6, color="k")
    ax.set_xlim(0, 1000.0)
    ax.set_title("the same spectrum to 1 kHz", fontsize=9)
    ax = axs[2, 0]
    m = env.frequency_hz <= 400.0
    ax.plot(env.frequency_hz[m], env.amplitude[m], lw=0.7, color="k")
    for h in range(1, int(400.0 / bpfo_hz) + 1):
        ax.axvline(h * bpfo_hz, **BEARING, alpha=0.6, label="BPFO harmonics" if h == 1 else None)
    ax.set_xlim(0, 400.0)
    ax.set_title(f"envelope spectrum ({env.band_hz[0]:g}-{env.band_hz[1]:g} Hz band); BPFO {bpfo_hz:.2f} Hz, "
                 f"shaft {f1:.2f} Hz", fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    for a in axs[:, 0]:
        a.set_xlabel("frequency [Hz]")
        a.set_ylabel(f"amplitude [{ACC}]")
    fig.tight_layout()
    return fig


def transfer_figure(path: pd.DataFrame) -> Figure:
    """Each BPFO harmonic's line amplitude split into the rig's transfer path and the dent's
    excitation, both relative to the fundamental's (:func:`.spectrum.bpfo_transfer_path`)."""
    fig, axs = _axes(figsize=(8, 4))
    ax = axs[0, 0]
    k = path["harmonic"].to_numpy()
    ax.semilogy(k, path["gain_relative"], "o-", color="tab:blue", lw=2, ms=8,
                label="transfer path: the rig's accelerance")
    ax.semilogy(k, path["excitation_relative"], "s-", color="tab:red", lw=2, ms=8,
                label="excitation the dent supplied")
    ax.semilogy(k, path["pulse_relative"], "--", color="0.4", label="short rectangular pulse train")
    ax.axhline(1.0, color="0.8", lw=0.8, zorder=0)
    ax.set_xticks(k, [f"{int(i)} BPFO\n{fr:.0f} Hz" for i, fr in zip(k, path["frequency_hz"], strict=True)])
    top = max(float(path["gain_relative"].max()), float(path["excitation_relative"].max()))
    ax.set_ylim(0.3, 3.0 * top)
    ax.set_ylabel("relative to the fundamental's")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title(f"BPFO harmonics at {SEED_SPECTRUM_RPM:g} rpm: line amplitude = transfer path × "
                 "excitation", fontsize=9)
    fig.tight_layout()
    return fig


def study_figure(title: str, spectra: dict, tracks: dict, lines: dict, s: ReproduceSettings) -> Figure:
    """Small multiples: each case's 1180 rpm spectrum in its own panel (same axes; markers at 1x,
    BPFO and BPFI only), and the cases' 1x tracks through the run-up (one curve when the cases
    give the same 1x within 2 %)."""
    n = len(spectra)
    fig = Figure(figsize=(9, 2.2 * n + 2.6))
    gs = fig.add_gridspec(n + 1, 1, height_ratios=[1.0] * n + [1.2])
    ymax = max(float(np.max(a)) for _, a in spectra.values())
    ymin = min(float(np.percentile(a[f > 5], 5)) for f, a in spectra.values())
    marks = {"1x": (lines["shaft_hz"], "tab:blue"), "BPFO": (lines["bpfo_hz"], "tab:red"),
             "BPFI": (lines["bpfi_hz"], "tab:purple")}
    axes = []
    for i, (label, (f, a)) in enumerate(spectra.items()):
        ax = fig.add_subplot(gs[i, 0], sharex=axes[0] if axes else None)
        axes.append(ax)
        ax.semilogy(f, a, lw=0.6, color="k")
        for name, (fl, color) in marks.items():
            k = int(np.argmin(np.abs(f - fl)))
            ax.plot(f[k], a[k], "v", color=color, ms=5, label=name if i == 0 else None)
        ax.set_ylim(ymin, ymax * 2)
        ax.set_xlim(0, 600.0)
        ax.text(0.99, 0.9, label, transform=ax.transAxes, ha="right", va="top", fontsize=8,
                bbox={"facecolor": "white", "edgecolor": "0.7"})
        ax.set_ylabel(f"[{ACC}]", fontsize=8)
    axes[0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    axes[0].set_title(f"{title}: spectra at {SEED_SPECTRUM_RPM:g} rpm (one case per panel)", fontsize=9)
    axes[-1].set_xlabel("frequency [Hz]")
    ax = fig.add_subplot(gs[n, 0])
    curves = list(tracks.items())
    rpm0, ref = curves[0][1]
    upper = rpm0 >= 0.4 * s.runup_rpm
    spread = max(float(np.nanmax(np.abs(np.interp(rpm0[upper], r, a) / ref[upper] - 1)))
                 for _, (r, a) in curves)
    styles = ("-", "--", ":", "-.")
    if spread < 0.05:
        ax.plot(rpm0, ref, "k-", label=f"all {n} cases: within {100 * spread:.1f} % of each other above "
                f"{0.4 * s.runup_rpm:g} rpm (one curve drawn)")
    else:
        for (label, (rpm, a)), ls in zip(curves, styles, strict=False):
            ax.plot(rpm, a, ls=ls, color="k", label=label)
    ax.set_yscale("log")
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel(f"1x [{ACC}]")
    ax.set_title(f"order-tracked 1x during the run-up 0-{s.runup_rpm:g} rpm in {s.runup_duration:g} s",
                 fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return fig


def antialias_figure(bands: pd.DataFrame, table: pd.DataFrame, band: tuple[float, float]) -> Figure:
    """Band RMS of each recording relative to the reference, in 250 Hz bands."""
    fig, axs = _axes(figsize=(9, 4))
    ax = axs[0, 0]
    styles = {0: ("k", "-"), 1: ("tab:green", "-"), 2: ("tab:orange", "--"), 3: ("tab:red", ":")}
    for i, (name, g) in enumerate(bands.groupby("recording", sort=False)):
        color, ls = styles.get(i, ("0.5", "-"))
        err = float(table.loc[table["recording"] == name, "error_pct"].iloc[0])
        mid = 0.5 * (g["band_lo_hz"] + g["band_hi_hz"])
        ax.plot(mid, g["ratio"], color=color, ls=ls, marker=".", label=f"{name}: {err:+.1f} % in "
                f"{band[0] / 1e3:g}-{band[1] / 1e3:g} kHz")
    ax.axvspan(*band, color="0.9", zorder=0)
    ax.set_ylim(0.5, 1.3)
    ax.set_xlabel("frequency [Hz] (250 Hz bands)")
    ax.set_ylabel("band RMS / reference")
    ax.set_title("Recorded acceleration against a 204.8 kHz reference (1180 rpm, outer-race dent)",
                 fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    return fig
