"""Ctrl-C during ``reproduce`` cannot be swallowed (rotorkit.rig.reproduce.interrupts).

Python's default SIGINT handler raises KeyboardInterrupt wherever Python code runs; raised in a
weak-reference callback or a ``__del__`` it is printed as "Exception ignored" and lost (the Python
docs, "signal" module: handlers run between bytecode instructions of the main thread; the data
model: exceptions in ``__del__`` are ignored with a warning). StudyInterrupt records the signal
and raises it at the study's safe points.
"""

from __future__ import annotations

import os
import signal

import pytest

from rotorkit.rig.reproduce.interrupts import StudyInterrupt


def _press_ctrl_c() -> None:
    os.kill(os.getpid(), signal.SIGINT)


def test_the_first_ctrl_c_is_kept_even_where_exceptions_are_swallowed():
    before = signal.getsignal(signal.SIGINT)
    with StudyInterrupt() as ctrl_c:
        try:  # a library that swallows everything (as Python does in a weakref callback)
            _press_ctrl_c()
        except BaseException:  # the point of the test
            pytest.fail("the first Ctrl-C must not raise where it lands")
        assert ctrl_c.pressed == 1
        with pytest.raises(KeyboardInterrupt, match="interrupted during step table1"):
            ctrl_c.check("step table1")
    assert signal.getsignal(signal.SIGINT) is before  # the handler is restored


def test_a_second_ctrl_c_stops_at_once():
    with StudyInterrupt() as ctrl_c:
        _press_ctrl_c()
        with pytest.raises(KeyboardInterrupt, match="pressed twice"):
            _press_ctrl_c()
        assert ctrl_c.pressed == 2


def test_nothing_pressed_nothing_raised():
    with StudyInterrupt() as ctrl_c:
        ctrl_c.check("anything")
    assert ctrl_c.pressed == 0
