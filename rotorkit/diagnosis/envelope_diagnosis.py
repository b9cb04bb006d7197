"""Bearing diagnosis from the squared envelope spectrum: which fault family do the lines support?

The method is the one of W.A. Smith and R.B. Randall's CWRU benchmark study ("Rolling element
bearing diagnostics using the Case Western Reserve University data: a benchmark study", MSSP
64-65 (2015) 100-131, sec. 3), with a decision whose false-alarm rate is stated:

1. **Two views of the record.** (a) Cepstrum pre-whitening of the whole band, then its squared
   envelope spectrum (SES) (Borghesani et al., MSSP 36 (2013) 370-384; Smith & Randall sec.
   3.3). (b) Discrete/random separation (Antoni & Randall, MSSP 18 (2004) 1221-1231) to remove
   the shaft-synchronous part, the fast kurtogram of the random part (Antoni, MSSP 21 (2007)
   108-124) to pick the demodulation band, used as published: the band of largest spectral
   kurtosis, the tree's depth limited so that its narrowest band, B >= 2 f_max, holds every line
   sought (the envelope of a band of width B carries modulation below B/2); then the SES of that
   band (Smith & Randall's "benchmark method", sec. 3.2). A band given by the user replaces the
   kurtogram's.
2. **SES** averaged over segments of 16 shaft revolutions (resolution f_r / 16 whatever the
   record length: the verdict must not depend on it), line levels over a running-median floor.
3. **Patterns** (Randall & Antoni, MSSP 25 (2011) 485-520, sec. 2 and Fig. 5): outer race,
   harmonics of BPFO; inner race, harmonics of BPFI (sidebands at +- f_r are reported); ball,
   harmonics of 2 BSF (a ball defect strikes both races once per spin; sidebands at +- FTF are
   reported), or the cage-rate modulation, harmonics of FTF, that a defective ball gets as the
   cage carries it through the load zone. The fundamental is searched within +- ``slip_pct``
   of the kinematics; 3 harmonics by default.
4. **Decision.** Each pattern's statistic is set against its null (a stationary Gaussian record:
   chi-square SES bins, :mod:`rotorkit.diagnosis.evidence`); the family-wise max-T test over all
   patterns and views gives adjusted p-values, so that a record without a bearing fault is
   reported as faulty with probability at most ``false_alarm`` (default 1 %). The verdict is the
   family of largest z-score if its adjusted p-value is at most ``false_alarm``, else ``none``.
   Winner and runner-up are then each tested again without the lines the other explains (its
   harmonics and their +-1, 2 sidebands at f_r, or at FTF for the ball): if the winner no longer
   stands above the null (its lines are the runner-up's too), or the runner-up still does within
   3 null standard deviations of the winner, the verdict is ``uncertain`` (fault present, type
   uncertain). A record that is not finite, flat or clipped gets ``no usable signal``.

Stated plainly: the patterns assume a fixed outer ring, a radial load and a constant speed; a
cage fault and a ball fault seen only through its cage-rate modulation give the same pattern, and
it is reported as ``ball`` (the cage row of the old table is gone); the null is that of Gaussian
noise, so a machine with other cyclostationary sources (gears, electrical faults) can exceed it.
Both views remove what is strictly periodic: a real bearing's impacts are not, its 1-2 % random
slip makes them cyclostationary (Randall & Antoni 2011, sec. 2.1), but those of a model with a
constant slip are discrete lines, removed like a shaft harmonic; read such a signal with the plain
:func:`rotorkit.signals.squared_envelope_spectrum`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from .._validation import check_in_range, check_positive, check_positive_int, warn_plausibility
from ..bearings.geometry import BallBearing, check_bearing
from ..bearings.kinematics import defect_frequencies
from ..signals.cepstrum import cepstrum_prewhiten
from ..signals.envelope import kurtogram, squared_envelope_spectrum
from ..signals.separation import discrete_random_separation
from .evidence import LineView, line_view
from .families import (
    FAULT_FAMILIES,
    FamilyResult,
    bearing_patterns,
    explained_lines,
    fit_families,
    line_table,
)
from .quality import signal_problem

__all__ = ["DIAGNOSIS_COLUMNS", "FAULT_FAMILIES", "VERDICTS", "DiagnosisLines", "diagnose"]

#: Columns of the table returned by :func:`diagnose`.
DIAGNOSIS_COLUMNS: tuple[str, ...] = (
    "fault", "rank", "score", "p_value", "detected", "verdict", "confidence",
    "frequency_predicted_hz", "frequency_found_hz", "deviation_pct", "harmonics_found",
    "sidebands_found", "snr_db", "band_hz", "view", "evidence",
)
#: Every verdict :func:`diagnose` can return.
VERDICTS: tuple[str, ...] = (*FAULT_FAMILIES, "none", "uncertain", "no usable signal")

SEGMENT_REVOLUTIONS = 16  # SES segment: f_r / 16 resolution (FTF = 0.4 f_r is 6 bins away)
MIN_REVOLUTIONS = 3 * SEGMENT_REVOLUTIONS  # the separation needs a segment, its delayed copy, an average
MARGIN_Z = 3.0  # winner and runner-up closer than 3 null standard deviations: uncertain
_SEED = 20150100  # the null draws are seeded: the diagnosis is deterministic


class DiagnosisLines:
    """What :func:`diagnose` looked at (``result.attrs["lines"]``).

    Attributes
    ----------
    views : list of LineView
        The spectra read (line levels over the floor, dB) with their bands.
    table : pandas.DataFrame
        Every line of every family in its best view: ``fault``, ``view``, ``pattern``
        (``harmonic``, ``sideband``, ``cage modulation``), ``label``, ``frequency_hz`` (from the
        found fundamental), ``found_hz`` (bin read), ``level_db``, ``found`` (>= ``line_db``).
    shaft_hz : float
        Shaft speed, Hz.
    z_critical : float
        The z-score a family needs to be detected at ``false_alarm``.
    false_alarm, line_db, slip_pct : float
        Settings used.
    """

    def __init__(self, views: list[LineView], table: pd.DataFrame, shaft_hz: float,
                 z_critical: float, false_alarm: float, line_db: float, slip_pct: float) -> None:
        self.views, self.table, self.shaft_hz = views, table, shaft_hz
        self.z_critical, self.false_alarm = z_critical, false_alarm
        self.line_db, self.slip_pct = line_db, slip_pct

    def view(self, name: str) -> LineView:
        """The view called ``name`` (``"cpw"`` or ``"band"``)."""
        for v in self.views:
            if v.name == name:
                return v
        raise KeyError(f"no view {name!r}; views: {[v.name for v in self.views]}")


def _as_record(signal: Any) -> np.ndarray:
    raw = np.asarray(signal)
    if raw.dtype.kind not in "biuf":
        raise ValueError(f"signal must be an array of real samples; got {type(signal).__name__}"
                         + (f" of dtype {raw.dtype}" if isinstance(signal, np.ndarray) else "")
                         + (" (complex: give the real part, or its magnitude)"
                            if raw.dtype.kind == "c" else ""))
    x = raw.astype(float)
    if x.ndim != 1:
        raise ValueError(f"signal must be a 1-D array of samples; got an array of shape {x.shape}")
    return x


def _check_length(x: np.ndarray, fs: float, shaft_hz: float, rpm: float) -> None:
    revs = x.size / fs * shaft_hz
    if revs < MIN_REVOLUTIONS:
        raise ValueError(
            f"signal is {x.size / fs:g} s long, {revs:.3g} shaft revolutions at shaft_rpm = "
            f"{rpm:g} rpm; valid range: at least {MIN_REVOLUTIONS} revolutions "
            f"({MIN_REVOLUTIONS / shaft_hz:.3g} s)"
        )


def _band_view(name: str, x: np.ndarray, fs: float, band_hz: Any, f_hi: float, f_lo: float,
               shaft: float, seg: int, n_null: int, rng: np.random.Generator) -> tuple[LineView, Any]:
    """SES of ``x`` in ``band_hz``, or in the kurtogram's band of ``x`` when None."""
    kg = None
    if band_hz is None:
        deepest = int(math.log2(x.size / 16)) - 1
        level = max(1, min(math.floor(math.log2(fs / (4.0 * f_hi))), deepest))  # bands >= 2 f_hi
        kg = kurtogram(x, fs, max_level=level)
        band_hz = kg.best_band_hz
    ses = squared_envelope_spectrum(x, fs, band_hz, nperseg=seg)
    f_top = min(f_hi, 0.5 * (band_hz[1] - band_hz[0]))
    return line_view(name, ses.frequency_hz, ses.power, ses.dof, ses.band_hz, shaft, (f_lo, f_top),
                     n_null, rng), kg


def _views(x: np.ndarray, fs: float, band_hz: Any, f_hi: float, f_lo: float, shaft: float,
           n_null: int) -> tuple[list[LineView], Any]:
    """The two spectra read: the cepstrum-whitened whole band; the random part in its kurtogram
    band (or in ``band_hz``)."""
    rng = np.random.default_rng(_SEED)
    seg = round(SEGMENT_REVOLUTIONS * fs / shaft)
    ses = squared_envelope_spectrum(cepstrum_prewhiten(x), fs, None, nperseg=seg)
    views = [line_view("cpw", ses.frequency_hz, ses.power, ses.dof, ses.band_hz, shaft,
                       (f_lo, f_hi), n_null, rng)]
    random_part = discrete_random_separation(x, fs, seg).random
    band_view, kg = _band_view("band", random_part, fs, band_hz, f_hi, f_lo, shaft, seg, n_null, rng)
    return [*views, band_view], kg


def _check_band(band_hz: Any, fs: float, f_hi: float) -> tuple[float, float] | None:
    if band_hz is None:
        return None
    try:
        lo, hi = (float(v) for v in band_hz)
    except (TypeError, ValueError):
        raise ValueError(f"band_hz must be a pair (f_low, f_high) in Hz; got {band_hz!r}") from None
    if not (0.0 <= lo < hi <= 0.5 * fs) or hi - lo < 2.0 * f_hi / 3.0:
        raise ValueError(
            f"band_hz = ({lo:g}, {hi:g}) Hz is out of range; valid range: 0 <= f_low < f_high <= "
            f"fs/2 = {0.5 * fs:g} Hz, at least {2.0 * f_hi / 3.0:.4g} Hz wide (the band must hold "
            "the first harmonic of every family with its sidebands)"
        )
    return lo, hi


def diagnose(
    signal: Any,
    fs: float,
    bearing: BallBearing,
    shaft_rpm: float,
    *,
    band_hz: tuple[float, float] | None = None,
    slip_pct: float = 2.0,
    n_harmonics: int = 3,
    false_alarm: float = 0.01,
    line_db: float = 10.0,
    n_null: int = 2000,
) -> pd.DataFrame:
    """Name the bearing fault the squared envelope spectrum supports, with a stated false-alarm rate.

    Parameters
    ----------
    signal : array_like, shape (n,)
        Vibration (acceleration, any unit) at constant speed, fixed outer ring; at least
        48 shaft revolutions (1.6 s at 1800 rpm).
    fs : float
        Sampling frequency, Hz (> 0); the lines sought must lie below fs / 4.
    bearing : BallBearing
        The monitored bearing (its geometry gives the kinematic frequencies).
    shaft_rpm : float
        Shaft (inner-ring) speed, rpm (> 0).
    band_hz : (float, float), optional
        Demodulation band of the second view, Hz, in [0, fs/2]. Default: the fast kurtogram's.
    slip_pct : float
        Search half-width around each kinematic fundamental, % (in [0.1, 5]); default 2 %, the
        upper end of the 1-2 % slip of Randall & Antoni (2011), sec. 2.1.
    n_harmonics : int
        Harmonics per pattern (in [1, 10]); default 3.
    false_alarm : float
        Probability that a record without a bearing fault gets a fault verdict (in (0, 0.2]);
        default 0.01.
    line_db : float
        Level over the floor from which a single line counts as found in ``harmonics_found`` and
        ``sidebands_found``, dB (in [3, 20]); default 10 dB.
    n_null : int
        Null draws (>= 200); default 2000.

    Returns
    -------
    pandas.DataFrame
        One row per hypothesis (``outer``, ``inner``, ``ball``, ``none``) ranked by ``score``
        (``rank`` 1 first). ``score``: z-score of the family's best pattern (null standard
        deviations above chance; the ``none`` row carries the critical z); ``p_value``:
        family-wise adjusted; ``detected``: p_value <= false_alarm; ``verdict`` (the same on
        every row, one of :data:`VERDICTS`) and ``confidence`` (1 - p_value of the verdict's
        family; for ``none`` the smallest p_value; 0 for ``no usable signal``);
        ``frequency_predicted_hz`` / ``frequency_found_hz`` (fundamental: BPFO, BPFI, 2 BSF or,
        when the ball shows only cage-rate modulation, FTF), ``deviation_pct``,
        ``harmonics_found``, ``sidebands_found``, ``snr_db`` (level of the fundamental),
        ``band_hz`` and ``view`` of the best view, ``evidence`` (text).
        ``result.attrs``: ``verdict``, ``confidence``, ``lines`` (:class:`DiagnosisLines`: every
        line used), ``kurtogram`` (or None).

    Raises
    ------
    ValueError
        For a bad parameter or a record too short; the message names it, its value, unit and
        valid range.

    Warns
    -----
    PlausibilityWarning
        For a record that is not finite, flat or clipped: the verdict is then ``no usable
        signal`` and no diagnosis is made.

    Examples
    --------
    >>> from rotorkit.datasets.cwru import load_cwru
    >>> rec = load_cwru("outer")
    >>> diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm).attrs["verdict"]
    'outer'
    """
    fs = check_positive("fs", fs, "Hz")
    b = check_bearing(bearing)
    rpm = check_positive("shaft_rpm", shaft_rpm, "rpm")
    slip = check_in_range("slip_pct", slip_pct, "%", 0.1, 5.0) / 100.0
    n_harm = check_positive_int("n_harmonics", n_harmonics, minimum=1)
    check_in_range("n_harmonics", n_harm, "harmonics", 1, 10)
    alpha = check_in_range("false_alarm", false_alarm, "(probability)", 0.0, 0.2, low_inclusive=False)
    line_thr = check_in_range("line_db", line_db, "dB", 3.0, 20.0)
    n_null = check_positive_int("n_null", n_null, minimum=200)
    x = _as_record(signal)
    freqs = defect_frequencies(b, rpm)
    shaft = float(freqs.shaft)
    _check_length(x, fs, shaft, rpm)
    f_hi = n_harm * float(freqs.bpfi) * (1.0 + slip) + shaft
    if 4.0 * f_hi >= fs:
        raise ValueError(
            f"shaft_rpm = {rpm:g} rpm is out of range for fs = {fs:g} Hz: the lines up to "
            f"{f_hi:.4g} Hz need fs > {4.0 * f_hi:.4g} Hz; valid range: shaft_rpm < "
            f"{rpm * fs / (4.0 * f_hi):.4g} rpm"
        )
    band = _check_band(band_hz, fs, f_hi)
    problem = signal_problem(x)
    if problem is not None:
        warn_plausibility(f"signal: {problem}; verdict 'no usable signal' (no diagnosis made)")
        return _unusable_table(problem)
    views, kg = _views(x, fs, band, f_hi, 0.5 * float(freqs.ftf), shaft, n_null)
    patterns = bearing_patterns(freqs, n_harm)
    fits = fit_families(views, patterns, slip)
    zmax = np.max([f.null_z for fam in fits.values() for f in fam.fits.values()], axis=0)
    z_crit = float(np.quantile(zmax, 1.0 - alpha))
    for fam in fits.values():
        fam.p_value = float((1 + np.sum(zmax >= fam.z)) / (zmax.size + 1))
    verdict, note = _decide(fits, views, patterns, slip, z_crit, alpha, shaft)
    lines = line_table(fits, views, freqs, line_thr)
    table = _result_table(fits, lines, freqs, verdict, note, z_crit, alpha)
    table.attrs["lines"] = DiagnosisLines(views, lines, shaft, z_crit, alpha, line_thr, 100.0 * slip)
    table.attrs["kurtogram"] = kg
    return table


def _without(result: FamilyResult, other: FamilyResult, views: list[LineView], patterns: Any,
             slip: float, shaft: float) -> FamilyResult:
    """``result``'s family fitted again without the lines ``other`` explains."""
    explained = explained_lines(other, views, shaft)
    reduced = [v.without(explained[v.name]) for v in views]
    return fit_families(reduced, {result.name: patterns[result.name]}, slip)[result.name]


def _decide(fits: dict[str, FamilyResult], views: list[LineView], patterns: Any, slip: float,
            z_crit: float, alpha: float, shaft: float) -> tuple[str, str]:
    """Verdict and a sentence on how it was reached (``z_crit``: the family-wise null's
    1 - ``alpha`` quantile)."""
    order = sorted(fits.values(), key=lambda r: r.z, reverse=True)
    top, second = order[0], order[1]
    if top.p_value > alpha:
        return "none", (f"no family stands above the null at the false-alarm rate {alpha:g} "
                        f"(best: {top.name}, p = {top.p_value:.3g})")
    z_top = _without(top, second, views, patterns, slip, shaft).z
    z_second = _without(second, top, views, patterns, slip, shaft).z
    if z_top < z_crit:
        return "uncertain", (f"fault present, type uncertain: the {top.name} lines (z = {top.z:.1f}) "
                             f"are {second.name} lines too (without them z = {z_top:.1f})")
    if z_second >= z_crit and top.z - z_second < MARGIN_Z:
        return "uncertain", (f"fault present, type uncertain: {top.name} (z = {top.z:.1f}) and "
                             f"{second.name} (z = {z_second:.1f} without the {top.name} lines) "
                             "both stand above the null")
    return top.name, (f"{top.name} stands above the null (p = {top.p_value:.3g}); the runner-up "
                      f"{second.name} scores z = {z_second:.1f} without the {top.name} lines, "
                      f"{top.name} z = {z_top:.1f} without the {second.name} lines")


def _result_table(fits: dict[str, FamilyResult], lines: pd.DataFrame, freqs: Any, verdict: str,
                  note: str, z_crit: float, alpha: float) -> pd.DataFrame:
    rows = []
    for fam in fits.values():
        rows.append(fam.row(lines, alpha))
    p_min = min(fam.p_value for fam in fits.values())
    if verdict in fits:
        confidence = 1.0 - fits[verdict].p_value
    elif verdict == "uncertain":
        confidence = 1.0 - p_min
    else:
        confidence = p_min
    rows.append({"fault": "none", "score": z_crit, "p_value": math.nan, "detected": verdict == "none",
                 "frequency_predicted_hz": math.nan, "frequency_found_hz": math.nan,
                 "deviation_pct": math.nan, "harmonics_found": 0, "sidebands_found": 0,
                 "snr_db": math.nan, "band_hz": None, "view": "", "evidence": note})
    table = pd.DataFrame(rows)
    table["_tie"] = (table["fault"] == "none").astype(int)
    table = table.sort_values(["score", "_tie"], ascending=[False, True], kind="stable")
    table = table.drop(columns="_tie").reset_index(drop=True)
    table["rank"] = np.arange(1, len(table) + 1)
    table["verdict"] = verdict
    table["confidence"] = float(confidence)
    table = table[list(DIAGNOSIS_COLUMNS)]
    table.attrs["verdict"] = verdict
    table.attrs["confidence"] = float(confidence)
    return table


def _unusable_table(problem: str) -> pd.DataFrame:
    rows = [{"fault": f, "score": math.nan, "p_value": math.nan, "detected": False,
             "frequency_predicted_hz": math.nan, "frequency_found_hz": math.nan,
             "deviation_pct": math.nan, "harmonics_found": 0, "sidebands_found": 0,
             "snr_db": math.nan, "band_hz": None, "view": "", "evidence": problem}
            for f in (*FAULT_FAMILIES, "none")]
    table = pd.DataFrame(rows)
    table["rank"] = np.arange(1, len(table) + 1)
    table["verdict"] = "no usable signal"
    table["confidence"] = 0.0
    table = table[list(DIAGNOSIS_COLUMNS)]
    table.attrs.update(verdict="no usable signal", confidence=0.0, lines=None, kurtogram=None,
                       problem=problem)
    return table
