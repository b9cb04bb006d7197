"""Ctrl-C during the study, delivered where the study can stop cleanly.

Python's default SIGINT handler raises :class:`KeyboardInterrupt` in whatever Python code runs at
that instant. When that is a weak-reference callback or a ``__del__`` (numba's and the garbage
collector's own bookkeeping run many), Python prints "Exception ignored in ..." and goes on: the
Ctrl-C is lost and the study runs to its end. :class:`StudyInterrupt` replaces the handler while
the study runs: the first Ctrl-C is only recorded, and :meth:`StudyInterrupt.check` raises it at the
study's safe points (before and after every simulation and step), so it can never be swallowed;
a second Ctrl-C raises at once, for a user who will not wait for the current simulation.
Only the main thread receives signals; elsewhere (and where signals cannot be set) the default
behaviour stays.
"""

from __future__ import annotations

import signal
import threading

__all__ = ["StudyInterrupt"]


class StudyInterrupt:
    """A context manager that records Ctrl-C (SIGINT) and raises it at :meth:`check`.

    Attributes
    ----------
    pressed : int
        How many times Ctrl-C was pressed while active.
    """

    def __init__(self) -> None:
        self.pressed = 0
        self._previous = None
        self._installed = False

    def _handler(self, signum, frame) -> None:
        self.pressed += 1
        if self.pressed > 1:
            raise KeyboardInterrupt("Ctrl-C pressed twice: stopping at once")

    def __enter__(self) -> StudyInterrupt:
        if threading.current_thread() is threading.main_thread():
            try:
                self._previous = signal.signal(signal.SIGINT, self._handler)
                self._installed = True
            except ValueError:  # pragma: no cover - an interpreter without signals
                self._installed = False
        return self

    def __exit__(self, *exc) -> None:
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False

    def check(self, where: str) -> None:
        """Raise :class:`KeyboardInterrupt` ("interrupted during ``where``") if Ctrl-C was pressed."""
        if self.pressed:
            raise KeyboardInterrupt(f"interrupted during {where}")
