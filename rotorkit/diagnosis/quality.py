"""Is a record usable at all? A dead, clipped or NaN-ridden record is not a healthy bearing.

The checks are on the samples alone, before any analysis:

* not finite: any NaN or infinite sample (a dropped acquisition or a failed conversion);
* flat: fewer than 3 distinct values, or zero spread (a dead sensor, a disconnected channel);
* clipped: the record's extreme values are held by many samples. A continuous analogue signal
  reaches its maximum once; quantization lets a few samples share it. A saturated amplifier or
  ADC holds the rail for runs of samples, so at least ``CLIP_FRACTION`` (0.1 %) of the samples,
  and at least 5, sitting at the record's largest absolute value marks a clipped record
  (Randall, *Vibration-based Condition Monitoring*, 2011, sec. 3.1: overload of the measurement
  chain invalidates the envelope).
"""

from __future__ import annotations

import numpy as np

__all__ = ["CLIP_FRACTION", "signal_problem"]

#: Fraction of the samples at the extreme value from which a record counts as clipped.
CLIP_FRACTION = 1e-3


def signal_problem(x: np.ndarray) -> str | None:
    """What makes a record unusable, in words, or None when it is usable.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The record (any unit).

    Returns
    -------
    str or None
        ``"... not finite ..."``, ``"... flat ..."`` or ``"... clipped ..."``, or None.
    """
    x = np.asarray(x, dtype=float)
    bad = ~np.isfinite(x)
    if bad.any():
        return (f"{int(bad.sum())} of {x.size} samples are not finite (NaN or infinite): the record "
                "is corrupt")
    if np.unique(x[: min(x.size, 200_000)]).size < 3:
        return "the record is flat (fewer than 3 distinct values): a dead or disconnected sensor"
    ax = np.abs(x)
    peak = float(np.max(ax))
    at_rail = int(np.sum(ax >= peak * (1.0 - 1e-9)))
    if at_rail >= max(5, CLIP_FRACTION * x.size):
        return (f"{at_rail} samples ({100.0 * at_rail / x.size:.2g} %) sit at the extreme value "
                f"{peak:g}: the record is clipped (saturated sensor or acquisition)")
    return None
