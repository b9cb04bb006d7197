"""The fault families, their kinematic patterns, and what each explains in a spectrum.

Randall & Antoni, "Rolling element bearing diagnostics - a tutorial", MSSP 25 (2011) 485-520,
sec. 2 and Fig. 5: an outer-race defect (fixed ring) gives harmonics of BPFO; an inner-race
defect harmonics of BPFI, modulated at f_r as it turns through the load zone (sidebands
k BPFI +- f_r); a ball defect strikes both races once per spin, harmonics of 2 BSF, modulated at
the cage frequency as the cage carries it through the load zone (sidebands k 2BSF +- FTF, and
the cage-rate modulation itself: harmonics of FTF).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from .evidence import LineView, PatternFit, harmonic_lines, pattern_fit, sideband_lines

__all__ = ["FAULT_FAMILIES", "FamilyResult", "Pattern", "bearing_patterns", "explained_lines",
           "fit_families", "line_table"]

#: The fault families :func:`rotorkit.diagnose` can name.
FAULT_FAMILIES: tuple[str, ...] = ("outer", "inner", "ball")


@dataclass(frozen=True)
class Pattern:
    """A family's pattern: harmonics of a kinematic fundamental, with reported sidebands.

    Attributes
    ----------
    family, name : str
        Family (``outer``, ``inner``, ``ball``) and pattern (``harmonic``, ``cage modulation``).
    f0_hz : float
        Kinematic fundamental, Hz.
    label : str
        Its name in line labels (``BPFO``, ``BPFI``, ``2BSF``, ``FTF``).
    n_harmonics : int
    sideband_hz : float or None
        Spacing of the sidebands physics predicts around its harmonics, Hz, scaled with the
        found fundamental when ``sideband_scales`` (the cage slips with the ball set).
    sideband_label : str
    sideband_scales : bool
    """

    family: str
    name: str
    f0_hz: float
    label: str
    n_harmonics: int
    sideband_hz: float | None = None
    sideband_label: str = ""
    sideband_scales: bool = False

    def sideband_spacing(self, fundamental_hz: float) -> float | None:
        if self.sideband_hz is None:
            return None
        return self.sideband_hz * (fundamental_hz / self.f0_hz if self.sideband_scales else 1.0)


def bearing_patterns(freqs: Any, n_harmonics: int) -> dict[str, list[Pattern]]:
    """The patterns of each family for the kinematic frequencies ``freqs``
    (:class:`rotorkit.DefectFrequencies`)."""
    fr, ftf = float(freqs.shaft), float(freqs.ftf)
    return {
        "outer": [Pattern("outer", "harmonic", float(freqs.bpfo), "BPFO", n_harmonics)],
        "inner": [Pattern("inner", "harmonic", float(freqs.bpfi), "BPFI", n_harmonics, fr, "fr")],
        "ball": [Pattern("ball", "harmonic", 2.0 * float(freqs.bsf), "2BSF", n_harmonics, ftf,
                         "FTF", True),
                 Pattern("ball", "cage modulation", ftf, "FTF", n_harmonics)],
    }


@dataclass
class FamilyResult:
    """Every pattern of one family fitted in every view; its best fit (``best``: view and pattern
    names), the band of that view and the family-wise adjusted p-value (set by the caller)."""

    name: str
    fits: dict[tuple[str, str], PatternFit]
    patterns: dict[str, Pattern]
    p_value: float = math.nan
    band_hz: tuple[float, float] = (math.nan, math.nan)
    best: tuple[str, str] = field(init=False)

    def __post_init__(self) -> None:
        self.best = max(self.fits, key=lambda k: self.fits[k].z)

    @property
    def z(self) -> float:
        return self.fits[self.best].z

    @property
    def best_fit(self) -> PatternFit:
        return self.fits[self.best]

    @property
    def best_pattern(self) -> Pattern:
        return self.patterns[self.best[1]]

    def row(self, lines: pd.DataFrame, alpha: float) -> dict[str, Any]:
        """This family's row of the result table."""
        pat, fit = self.best_pattern, self.best_fit
        mine = lines[(lines.fault == self.name) & (lines.view == self.best[0])]
        own = mine[mine.pattern == pat.name]
        harm = own[own.kind == "harmonic"]
        side = mine[mine.kind == "sideband"]
        fund = harm[harm.k == 1]
        evidence = "; ".join(f"{p} z = {f.z:+.1f} ({v})" for (v, p), f in self.fits.items())
        evidence += (f"; best: {pat.name} in view {self.best[0]}, {int(harm.found.sum())}/{len(harm)}"
                     f" harmonics and {int(side.found.sum())}/{len(side)} sidebands found, "
                     f"fundamental {fit.fundamental_hz:.2f} Hz "
                     f"({100.0 * (fit.fundamental_hz / pat.f0_hz - 1.0):+.2f} % from {pat.f0_hz:.2f} Hz"
                     f" {pat.label})")
        return {"fault": self.name, "score": self.z, "p_value": self.p_value,
                "detected": self.p_value <= alpha, "frequency_predicted_hz": pat.f0_hz,
                "frequency_found_hz": fit.fundamental_hz,
                "deviation_pct": 100.0 * (fit.fundamental_hz / pat.f0_hz - 1.0),
                "harmonics_found": int(harm.found.sum()), "sidebands_found": int(side.found.sum()),
                "snr_db": float(fund.level_db.iloc[0]) if len(fund) else math.nan,
                "band_hz": tuple(self.band_hz), "view": self.best[0], "evidence": evidence}


def fit_families(views: list[LineView], patterns: dict[str, list[Pattern]],
                 slip: float) -> dict[str, FamilyResult]:
    """Fit every pattern of every family in every view."""
    out = {}
    for fam, pats in patterns.items():
        fits = {}
        for v in views:
            for p in pats:
                fits[(v.name, p.name)] = pattern_fit(
                    v, p.f0_hz, slip, lambda c, n=p.n_harmonics: harmonic_lines(c, n))
        res = FamilyResult(fam, fits, {p.name: p for p in pats})
        res.band_hz = next(v.band_hz for v in views if v.name == res.best[0])
        out[fam] = res
    return out


def _pattern_lines(pat: Pattern, fundamental: float, f_max: float, orders: int) -> np.ndarray:
    k = np.arange(1, max(1, int(f_max / fundamental)) + 1)
    lines = [fundamental * k]
    spacing = pat.sideband_spacing(fundamental)
    if spacing is not None:
        lines.append(sideband_lines(fundamental * k, spacing, orders))
    return np.concatenate(lines)


def explained_lines(result: FamilyResult, views: list[LineView], shaft_hz: float) -> dict[str, np.ndarray]:
    """Per view, the lines a detected family explains: every harmonic of its fitted fundamentals
    below the view's top and their sidebands of orders 1 and 2 (at FTF for the ball's 2 BSF
    pattern, at f_r for the races: a race defect under a load varying once per turn is modulated
    at f_r, Randall & Antoni 2011, sec. 2.2)."""
    out = {}
    for v in views:
        f_max = float(v.frequency_hz[-1])
        parts = []
        for (view_name, pname), fit in result.fits.items():
            if view_name != v.name:
                continue
            pat = result.patterns[pname]
            if pat.sideband_hz is None and pat.name == "harmonic":
                pat = Pattern(pat.family, pat.name, pat.f0_hz, pat.label, pat.n_harmonics, shaft_hz)
            parts.append(_pattern_lines(pat, fit.fundamental_hz, f_max, 2))
        out[v.name] = np.concatenate(parts)
    return out


def line_table(fits: dict[str, FamilyResult], views: list[LineView], freqs: Any,
               line_db: float) -> pd.DataFrame:
    """Every line read for each family in its best view (see :class:`DiagnosisLines`)."""
    rows = []
    for fam in fits.values():
        view = next(v for v in views if v.name == fam.best[0])
        for (vname, pname), fit in fam.fits.items():
            if vname != view.name:
                continue
            pat = fam.patterns[pname]
            c = fit.fundamental_hz
            for k in range(1, pat.n_harmonics + 1):
                rows.append(_line(view, fam.name, pat.name, "harmonic", k, f"{k}x{pat.label}", k * c,
                                  line_db))
                spacing = pat.sideband_spacing(c)
                if spacing is not None:
                    for sign in (-1, 1):
                        label = f"{k}x{pat.label}{'+' if sign > 0 else '-'}{pat.sideband_label}"
                        rows.append(_line(view, fam.name, pat.name, "sideband", k, label,
                                          k * c + sign * spacing, line_db))
    return pd.DataFrame(rows)


def _line(view: LineView, fault: str, pattern: str, kind: str, k: int, label: str, f_hz: float,
          line_db: float) -> dict[str, Any]:
    i = int(view.bins(np.array([f_hz]))[0])
    level = float(view.level_db[i]) if view.valid[i] else math.nan
    return {"fault": fault, "view": view.name, "pattern": pattern, "kind": kind, "k": k,
            "label": label, "frequency_hz": float(f_hz), "found_hz": float(view.frequency_hz[i]),
            "level_db": level, "found": bool(level >= line_db)}
