"""Step 8 of the study: is the recorded acceleration a faithful measurement up to 5 kHz?

The same 1180 rpm run with the outer-race dent (impacts that ring far above the band) is
recorded four ways and compared band by band with a reference computed at a much higher rate:

* **reference**: integrated and recorded at 16 x 12.8 kHz = 204.8 kHz (a 4.9 us step), the
  interval average's droop (``sinc(f / 204.8 kHz)``, 0.06 % at 5 kHz) divided out;
* **front end** (the study's default, :class:`rotorkit.rig.acquisition.FrontEnd`): 51.2 kHz
  internally (19.5 us step), the boxcar-compensated Kaiser FIR, 12.8 kHz out;
* **simulate, oversample = 4**: :func:`rotorkit.dynamics.simulation.simulate`'s own decimation
  (``scipy.signal.decimate``: -6 dB at the output Nyquist);
* **interval average at 10 kHz**: the old default (a boxcar of one output sample: -3.9 dB at the
  Nyquist, and what lies above it folds back).

The numbers: the RMS of each record in 2-5 kHz (from a Hann-windowed FFT of the same 1 s) and in
250 Hz bands from 0 to 6 kHz, relative to the reference.
"""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pandas as pd
import scipy.fft

from ...dynamics.simulation import simulate
from ...dynamics.speed import TabulatedSpeed
from ..acquisition import acquire
from .context import Context
from .figures import antialias_figure
from .settings import SEED_SPECTRUM_RPM, StepResult

__all__ = ["BAND", "band_rms", "step_antialias"]

#: The band the check is about, Hz.
BAND = (2000.0, 5000.0)
_RAMP, _START, _LENGTH = 0.3, 0.8, 1.0
_REFERENCE_OVERSAMPLE = 16


def band_rms(x: np.ndarray, fs: float, lo: float, hi: float, boxcar_rate: float | None = None) -> float:
    """RMS of ``x`` (sampled at ``fs``, Hz) in the band [lo, hi] Hz, from a Hann-windowed FFT
    (power scaled by the window's energy); with ``boxcar_rate`` the spectrum is divided by
    ``sinc(f / boxcar_rate)`` first (undoing an interval average at that rate)."""
    n = len(x)
    w = np.hanning(n)
    spec = scipy.fft.rfft((x - x.mean()) * w)
    f = scipy.fft.rfftfreq(n, 1.0 / fs)
    if boxcar_rate is not None:
        spec = spec / np.sinc(f / boxcar_rate)
    sel = (f >= lo) & (f <= hi)
    return float(np.sqrt(2.0 * np.sum(np.abs(spec[sel]) ** 2) / (n * np.sum(w**2))))


def _window(res, label: str) -> np.ndarray:
    x = res.signal(label)
    k = np.searchsorted(res.time, _START)
    return x[k: k + round(_LENGTH * res.fs)]


def step_antialias(ctx: Context) -> StepResult:
    """Four recordings of the same run against a 204.8 kHz reference (module docstring)."""
    s = ctx.s
    st = StepResult("antialias", "Anti-aliasing: the 2-5 kHz band against a 204.8 kHz reference")
    system, _ = ctx.system(rigid=False, defect="outer")
    dur = _START + _LENGTH + 0.01
    speed = TabulatedSpeed([0.0, _RAMP, dur + 1.0], [0.0, SEED_SPECTRUM_RPM, SEED_SPECTRUM_RPM])
    out = [s.output]
    ctx.log("    four recordings of 1.8 s at 1180 rpm (reference at 204.8 kHz) ...")
    fe = s.front_end
    rate_ref = fe.fs * _REFERENCE_OVERSAMPLE
    records = {}
    ref = simulate(system, speed, dur, rate_ref, outputs=out, progress=False)
    records["reference 204.8 kHz"] = (_window(ref, s.output), rate_ref, rate_ref)
    front, _ = acquire(system, speed, dur, fe, outputs=out, progress=False)
    records[f"front end {fe.fs / 1e3:g} kHz (default)"] = (_window(front, s.output), fe.fs, None)
    dec = simulate(system, speed, dur, fe.fs, outputs=out, oversample=fe.oversample, progress=False)
    records[f"simulate oversample={fe.oversample}"] = (_window(dec, s.output), fe.fs, None)
    old = simulate(system, speed, dur, 10e3, outputs=out, progress=False)
    records["interval average 10 kHz"] = (_window(old, s.output), 10e3, None)
    for name, r in zip(records, (ref, front, dec, old), strict=True):
        if r.interrupted:
            raise KeyboardInterrupt("interrupted during the anti-aliasing check")
        ctx.interrupt.check("the anti-aliasing check")
        ctx.note_loads(f"anti-aliasing check, {name}", r, (_START, _START + _LENGTH))
    ref_band = band_rms(*records["reference 204.8 kHz"][:2], *BAND, boxcar_rate=rate_ref)
    rows, bands = [], []
    edges = np.arange(0.0, 6000.0 + 1.0, 250.0)
    ref_x, ref_fs, _ = records["reference 204.8 kHz"]
    ref_bands = [band_rms(ref_x, ref_fs, a, b, boxcar_rate=rate_ref) for a, b in pairwise(edges)]
    for name, (x, fs, boxcar) in records.items():
        v = band_rms(x, fs, *BAND, boxcar_rate=boxcar)
        rows.append({"recording": name, "fs_hz": fs, "band_rms": v, "error_pct": 100 * (v / ref_band - 1)})
        for (a, b), r0 in zip(pairwise(edges), ref_bands, strict=True):
            val = band_rms(x, fs, a, b, boxcar_rate=boxcar) if b <= fs / 2 else float("nan")
            bands.append({"recording": name, "band_lo_hz": a, "band_hi_hz": b, "ratio": val / r0})
    table = pd.DataFrame(rows)
    ctx.csv(table, "antialias.csv", st.files)
    ctx.csv(pd.DataFrame(bands), "antialias_bands.csv", st.files)
    ctx.png(antialias_figure(pd.DataFrame(bands), table, BAND), "antialias.png", st.files)
    st.summary = {"band_hz": list(BAND), "errors_pct": dict(zip(table["recording"], table["error_pct"],
                                                               strict=True)),
                  "front_end_error_pct": float(table["error_pct"].iloc[1])}
    return st
