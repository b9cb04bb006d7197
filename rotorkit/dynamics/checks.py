"""Checks of the dynamics' arguments that :mod:`rotorkit._validation` does not cover: flags,
integer indices, state vectors and the memory a request needs (SI units).

Every failure is a ValueError that names the parameter, the value, its unit and the valid range
or the fix.
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np

from .._validation import check_finite_array

__all__ = ["MEMORY_FRACTION", "available_memory", "check_index", "check_memory",
           "check_real_array", "check_state_vector", "format_bytes"]

#: Share of the available memory one request may take: the rest is left to the interpreter,
#: the result's own arrays and whatever else runs.
MEMORY_FRACTION = 0.8


def check_index(name: str, value: Any, valid) -> int:
    """``value`` as an int if it is an integer in ``valid`` (a sequence of ints), else a
    ValueError naming the valid ones."""
    valid = list(valid)
    ok = isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_))
    if not ok or int(value) not in valid:
        raise ValueError(f"{name} = {value!r} is not a valid index; valid: {valid}")
    return int(value)


def check_real_array(name: str, value: Any, unit: str) -> np.ndarray:
    """``value`` as a float array if it holds real numbers (NaN allowed: the caller checks the
    range), else a ValueError: ``["0", "1000"]`` is not an array of numbers."""
    raw = np.asarray(value)
    if raw.dtype.kind not in "iuf" or raw.dtype == np.bool_:
        raise ValueError(f"{name} must be an array of real numbers in {unit}; got {value!r} "
                         f"(dtype {raw.dtype})")
    return raw.astype(float)


def check_state_vector(name: str, value: Any, n: int, unit: str) -> np.ndarray:
    """``value`` as a C-contiguous float vector of length ``n`` with finite entries."""
    arr = np.ravel(check_finite_array(name, value, unit)) if np.ndim(value) <= 1 else None
    if arr is None or arr.shape != (n,):
        raise ValueError(
            f"{name} must be a vector of {n} finite values in {unit} (one per generalized "
            f"coordinate); got shape {np.shape(value)}")
    return np.ascontiguousarray(arr, dtype=float)


def available_memory() -> float | None:
    """Memory the operating system can give this process now, bytes (None if unknown): Linux's
    ``MemAvailable`` (free memory plus reclaimable caches, /proc/meminfo), else the free
    physical pages of ``os.sysconf``."""
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    try:
        return float(os.sysconf("SC_AVPHYS_PAGES")) * float(os.sysconf("SC_PAGE_SIZE"))
    except (AttributeError, ValueError, OSError):
        return None


def format_bytes(n: float) -> str:
    """``n`` bytes in binary units (``"2.91 TiB"``)."""
    units = ("B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB")
    k = 0 if n < 1024 else min(int(math.log(n, 1024)), len(units) - 1)
    return f"{n / 1024.0**k:.3g} {units[k]}"


def check_memory(what: str, n_bytes: float, fix: str, available: float | None = None) -> None:
    """Refuse a request of ``n_bytes`` (what it is for: ``what``) that does not fit in
    :data:`MEMORY_FRACTION` of the available memory (:func:`available_memory`, or
    ``available`` bytes); the message says what it needs, what fits and ``fix``."""
    avail = available_memory() if available is None else float(available)
    if avail is None:
        return
    budget = MEMORY_FRACTION * avail
    if n_bytes > budget:
        raise ValueError(
            f"{what} needs {format_bytes(n_bytes)}, but {format_bytes(avail)} of memory is "
            f"available ({format_bytes(budget)} usable, {MEMORY_FRACTION:.0%}): {fix}")
