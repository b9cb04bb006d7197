"""Matplotlib figures for :mod:`rotorkit.signals` results.

Every function takes a result and an optional ``ax`` and returns the Axes it drew on; axes carry
units. Amplitudes are in the signal's unit, given by ``unit`` (e.g. ``"m/s^2"``). Speed is in rpm,
frequency in Hz, order in multiples of the shaft speed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.axes import Axes

from ._figure import fit_y, legend_below

__all__ = [
    "plot_envelope_spectrum",
    "plot_frf",
    "plot_frf_bode",
    "plot_kurtogram",
    "plot_order_amplitude",
    "plot_order_cut",
    "plot_order_spectrum",
    "plot_order_waterfall",
    "plot_spectrogram",
    "plot_spectrum",
]


def _ax(ax: Axes | None) -> Axes:
    if ax is None:
        _, ax = plt.subplots()
    return ax


#: Colour range of the dB colour maps (waterfalls, order maps), dB below their maximum: enough to
#: see a line 60 dB under the strongest, not so much that the noise floor washes the map out.
DYNAMIC_RANGE_DB: float = 70.0

#: Line colour and style of each defect-frequency line of a waterfall, in the order given.
_DEFECT_STYLES = (("red", ":"), ("magenta", "-."), ("cyan", "--"), ("yellow", ":"))


def _db(a: np.ndarray, ref: float) -> np.ndarray:
    return 20.0 * np.log10(np.maximum(a, ref * 1e-12) / ref)


def _db_limits(z: np.ndarray, dynamic_range_db: float | None) -> dict:
    """``vmin``/``vmax`` of a dB colour map: ``dynamic_range_db`` below its maximum (all if None)."""
    if dynamic_range_db is None:
        return {}
    top = float(np.max(z))
    return {"vmin": top - float(dynamic_range_db), "vmax": top}


def plot_spectrum(result: Any, ax: Axes | None = None, *, unit: str = "signal unit",
                  db: bool = False, fmax_hz: float | None = None, scale: float = 1.0,
                  **line_kwargs) -> Axes:
    """Amplitude spectrum (:class:`Spectrum`) or PSD (:class:`PSD`) versus frequency (Hz), its y
    range fitted to the frequencies shown (dB and PSD: 80 dB below the largest value).

    ``scale`` multiplies the amplitude (e.g. 1e9 with ``unit="nm"`` for a spectrum in m);
    ``line_kwargs`` go to the line (``lw``, ``color``, ``label`` ...)."""
    ax = _ax(ax)
    f = result.frequency_hz
    fmax = f[-1] if fmax_hz is None else fmax_hz
    if hasattr(result, "density"):
        y = result.density * scale**2
        ax.semilogy(f, y, **line_kwargs)
        ax.set_ylabel(f"PSD [({unit})$^2$/Hz]")
        fit_y(ax, f, y, 0.0, fmax, log=True, decades=8.0)
    else:
        y = _db(result.amplitude * scale, 1.0) if db else result.amplitude * scale
        ax.plot(f, y, **line_kwargs)
        label = f"{result.scaling} amplitude"
        ax.set_ylabel(f"{label} [dB re 1 {unit}]" if db else f"{label} [{unit}]")
        fit_y(ax, f, y, 0.0, fmax)
        if db:
            top = float(np.max(y[f <= fmax]))
            ax.set_ylim(max(top - 80.0, float(np.min(y[f <= fmax]))), top + 5.0)
    ax.set_xlabel("frequency [Hz]")
    ax.set_xlim(0.0, fmax)
    return ax


def plot_spectrogram(
    result: Any,
    ax: Axes | None = None,
    *,
    unit: str = "signal unit",
    db: bool = True,
    fmax_hz: float | None = None,
    orders: Sequence[float] = (1.0, 2.0, 3.0),
    campbell: pd.DataFrame | None = None,
    defect_orders: Mapping[str, float] | None = None,
    dynamic_range_db: float | None = DYNAMIC_RANGE_DB,
) -> Axes:
    """Spectrogram (frequency versus time) or, when the result carries ``speed_rpm``, a run-up
    waterfall as a measured Campbell diagram: frequency (Hz) versus speed (rpm), with
    engine-order lines ``f = order * speed_rpm / 60``, optional modal Campbell lines (a
    DataFrame with columns ``speed_rpm``, ``frequency_hz``, ``mode``, ``whirl``) and
    defect-frequency lines given as orders (e.g. ``{"BPFO": 3.585}``), each in its own style.
    With ``db`` the colours span ``dynamic_range_db`` below the map's maximum (None: all)."""
    ax = _ax(ax)
    amp = result.amplitude
    f = result.frequency_hz
    fmax = f[-1] if fmax_hz is None else fmax_hz
    keep = f <= fmax
    z = amp[:, keep].T
    if db:
        z = _db(np.sqrt(z) if result.scaling == "psd" else z, 1.0)
    speed = getattr(result, "speed_rpm", None)
    x = result.time_s if speed is None else speed
    d = np.diff(x)
    monotonic = bool(np.all(d > 0) or np.all(d < 0))
    # a speed axis that is not strictly monotonic (a hold, or run-up then coast-down) cannot be
    # given cell edges; Gouraud shading draws between the frame points instead
    mesh = ax.pcolormesh(x, f[keep], z, shading="nearest" if monotonic else "gouraud",
                         cmap="viridis", **(_db_limits(z, dynamic_range_db) if db else {}))
    cname = "PSD" if result.scaling == "psd" else f"{result.scaling} amplitude"
    cunit = f"({unit})$^2$/Hz" if result.scaling == "psd" else unit
    ax.figure.colorbar(mesh, ax=ax,
                       label=f"{cname} [dB re 1 {unit}]" if db else f"{cname} [{cunit}]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_ylim(0.0, fmax)
    if speed is None:
        ax.set_xlabel("time [s]")
        return ax
    ax.set_xlabel("speed [rpm]")
    s = np.array([0.0, float(np.max(speed))])
    for o in orders:
        ax.plot(s, o * s / 60.0, "w--", lw=0.8)
        ax.annotate(f"{o:g}x", (s[1], min(o * s[1] / 60.0, fmax)), color="w", fontsize=8,
                    ha="right", va="bottom")
    for k, (name, o) in enumerate((defect_orders or {}).items()):
        color, ls = _DEFECT_STYLES[k % len(_DEFECT_STYLES)]
        ax.plot(s, o * s / 60.0, color=color, ls=ls, lw=1.2, label=f"{name} ({o:.3f}x)")
    if campbell is not None:
        for (mode, whirl), g in campbell.groupby(["mode", "whirl"], sort=False):
            g = g.sort_values("speed_rpm")
            ax.plot(g["speed_rpm"], g["frequency_hz"], "-", color="orange", lw=1.0,
                    label=f"mode {mode} ({whirl})")
    ax.set_xlim(float(np.min(speed)), float(np.max(speed)))
    if defect_orders or campbell is not None:
        ax.legend(loc="upper left", fontsize=7)
    return ax


def plot_order_spectrum(result: Any, ax: Axes | None = None, *, unit: str = "signal unit",
                        max_order: float | None = None) -> Axes:
    """Order spectrum (:class:`OrderSpectrum`): amplitude versus order, its y range fitted to
    the orders shown."""
    ax = _ax(ax)
    omax = result.order[-1] if max_order is None else max_order
    ax.plot(result.order, result.amplitude)
    ax.set_xlabel("order [multiples of shaft speed]")
    ax.set_ylabel(f"{result.scaling} amplitude [{unit}]")
    ax.set_xlim(0.0, omax)
    fit_y(ax, result.order, result.amplitude, 0.0, omax)
    return ax


def plot_order_waterfall(result: Any, ax: Axes | None = None, *, unit: str = "signal unit",
                         db: bool = True, max_order: float | None = None,
                         dynamic_range_db: float | None = DYNAMIC_RANGE_DB) -> Axes:
    """Order map (:class:`OrderMap`): order versus speed (rpm), colour = amplitude (with ``db``,
    ``dynamic_range_db`` below the maximum; None: all)."""
    ax = _ax(ax)
    omax = result.order[-1] if max_order is None else max_order
    keep = result.order <= omax
    z = result.amplitude[:, keep].T
    d = np.diff(result.speed_rpm)
    monotonic = bool(np.all(d > 0) or np.all(d < 0))
    zc = _db(z, 1.0) if db else z
    mesh = ax.pcolormesh(result.speed_rpm, result.order[keep], zc,
                         shading="nearest" if monotonic else "gouraud", cmap="viridis",
                         **(_db_limits(zc, dynamic_range_db) if db else {}))
    ax.figure.colorbar(mesh, ax=ax, label=(f"{result.scaling} amplitude [dB re 1 {unit}]"
                                           if db else f"{result.scaling} amplitude [{unit}]"))
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("order [multiples of shaft speed]")
    return ax


def plot_order_cut(result: Any, ax: Axes | None = None, *, unit: str = "signal unit") -> Axes:
    """Order cut (:class:`OrderCut`): peak amplitude of each order versus speed (rpm)."""
    ax = _ax(ax)
    for j, o in enumerate(result.order):
        ax.plot(result.speed_rpm, result.amplitude[:, j], label=f"order {o:g}")
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel(f"peak amplitude [{unit}]")
    ax.legend()
    return ax


def plot_order_amplitude(result: Any, ax: Axes | None = None, *,
                         unit: str = "signal unit") -> Axes:
    """Vold-Kalman order (:class:`VoldKalmanOrder`): peak amplitude versus speed (rpm)."""
    ax = _ax(ax)
    ax.plot(result.speed_rpm, result.amplitude,
            label=f"order {result.order:g} (VK, {result.bandwidth_hz:g} Hz)")
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel(f"peak amplitude [{unit}]")
    ax.legend()
    return ax


def plot_envelope_spectrum(
    result: Any,
    ax: Axes | None = None,
    *,
    unit: str = "signal unit",
    marks: Mapping[str, float] | None = None,
    harmonics: int = 3,
    fmax_hz: float | None = None,
) -> Axes:
    """Envelope spectrum (:class:`EnvelopeSpectrum`) with vertical lines at the given
    frequencies (Hz, e.g. ``{"BPFO": 107.4}``) and their first ``harmonics`` multiples, drawn
    behind the spectrum; the legend under the axes; the y range fitted to the frequencies shown
    (default up to half a line beyond the last harmonic)."""
    ax = _ax(ax)
    ax.plot(result.frequency_hz, result.amplitude, lw=0.8, color="k", zorder=3)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (name, fr) in enumerate((marks or {}).items()):
        c = colors[(i + 1) % len(colors)]
        for h in range(1, harmonics + 1):
            ax.axvline(h * fr, color=c, ls="--", lw=1.0, alpha=0.8, zorder=1,
                       label=(f"{name} and harmonics" if harmonics > 1 else name) if h == 1 else None)
    lo, hi = result.band_hz
    ax.set_title(f"envelope spectrum, band {lo:.0f}-{hi:.0f} Hz", fontsize=9)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"envelope peak amplitude [{unit}]")
    fmax = fmax_hz if fmax_hz is not None else (
        (harmonics + 0.5) * max(marks.values()) if marks else result.frequency_hz[-1])
    ax.set_xlim(0.0, fmax)
    fit_y(ax, result.frequency_hz, result.amplitude, 0.5 * result.frequency_hz[1], fmax)
    if marks:
        legend_below(ax)
    return ax


def plot_kurtogram(result: Any, ax: Axes | None = None) -> Axes:
    """Kurtogram (:class:`Kurtogram`): spectral kurtosis per band (frequency, Hz) and level."""
    ax = _ax(ax)
    vmax = max(float(np.max(k)) for k in result.kurtosis)
    mesh = None
    for row, (edges, kur) in enumerate(zip(result.bands, result.kurtosis, strict=True)):
        mesh = ax.pcolormesh(edges, [row, row + 1], kur[None, :], vmin=0.0, vmax=max(vmax, 1e-9),
                             cmap="inferno", shading="flat")
    ax.figure.colorbar(mesh, ax=ax, label="spectral kurtosis [-]")
    ax.set_yticks(np.arange(len(result.levels)) + 0.5)
    ax.set_yticklabels([f"{lv:.1f}" for lv in result.levels])
    ax.invert_yaxis()
    lo, hi = result.best_band_hz
    ax.set_title(f"best band {lo:.0f}-{hi:.0f} Hz (level {result.best_level:.1f}, "
                 f"K = {result.best_kurtosis:.2f})", fontsize=9)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("level [-]")
    return ax


def _frf_arrays(result: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray | None, str]:
    """Frequencies, complex H, coherence (None for a model) and a label of an :class:`FRF` or of a
    model's :func:`rotorkit.rotor.response.frequency_response` table."""
    if isinstance(result, pd.DataFrame):
        missing = {"frequency_hz", "real", "imag"} - set(result.columns)
        if missing:
            raise ValueError(f"result has no column(s) {sorted(missing)}: give an FRF from "
                             "rotorkit.signals.frf or a table from Rotor.frequency_response")
        h = result["real"].to_numpy() + 1j * result["imag"].to_numpy()
        coh = result["coherence"].to_numpy() if "coherence" in result else None
        return result["frequency_hz"].to_numpy(), h, coh, "model"
    return result.frequency_hz, result.h, result.coherence, result.estimator


def plot_frf(result: Any, ax: Axes | None = None, *, quantity: str = "magnitude",
             unit: str = "(m/s^2)/N", modes: pd.DataFrame | None = None,
             label: str | None = None) -> Axes:
    """One panel of an :class:`FRF` (or of a model's :meth:`Rotor.frequency_response` table, to
    lay model and test over each other): ``quantity`` is "magnitude" (log scale), "phase" (deg)
    or "coherence" (a test's only); identified modes (a DataFrame with ``frequency_hz``) are
    marked. ``label`` names the curve (default the estimator, or "model")."""
    ax = _ax(ax)
    f, h, coherence, default = _frf_arrays(result)
    name = default if label is None else label
    if quantity == "magnitude":
        ax.semilogy(f, np.abs(h), label=name)
        ax.set_ylabel(f"|H| [{unit}]")
    elif quantity == "phase":
        ax.plot(f, np.degrees(np.angle(h)), label=name)
        ax.set_ylabel("phase [deg]")
        ax.set_ylim(-180.0, 180.0)
    elif quantity == "coherence":
        if coherence is None:
            raise ValueError("quantity = 'coherence' needs a measured FRF (rotorkit.signals.frf); "
                             "a model's frequency response has none")
        ax.plot(f, coherence, label=name)
        ax.set_ylabel("coherence [-]")
        ax.set_ylim(0.0, 1.05)
    else:
        raise ValueError(
            f"quantity = {quantity!r} is not valid; valid values: magnitude, phase, coherence")
    if modes is not None:
        for fn in modes["frequency_hz"]:
            ax.axvline(float(fn), color="k", ls=":", lw=0.8)
    ax.set_xlabel("frequency [Hz]")
    ax.set_xlim(0.0, f[-1])
    return ax


def plot_frf_bode(result: Any, axes: Sequence[Axes] | None = None, *, unit: str = "(m/s^2)/N",
                  modes: pd.DataFrame | None = None) -> np.ndarray:
    """Magnitude, phase and coherence of an :class:`FRF` on three stacked Axes (returned)."""
    if axes is None:
        _, axes = plt.subplots(3, 1, sharex=True, figsize=(6.4, 6.4))
    axes = np.asarray(axes)
    for a, q in zip(axes, ("magnitude", "phase", "coherence"), strict=True):
        plot_frf(result, a, quantity=q, unit=unit, modes=modes)
    return axes
