"""The store's Parquet tables are read and written on the calling thread: no Arrow pool thread is
left to be torn down while Python exits (a SIGABRT after the work is done, "terminate called
without an active exception": apache/arrow issues 34314 and 38352). Checked by counting the
process's native threads (Linux /proc), in a fresh interpreter so that no earlier test has started
a pool."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from rotorkit.studies.parquet import parquet_bytes, read_parquet

_COUNT = """
import os, sys
import pandas as pd
from rotorkit.studies.parquet import parquet_bytes, read_parquet
threads = lambda: len(os.listdir("/proc/self/task"))
df = pd.DataFrame({"case_id": [f"c{i}" for i in range(2000)], "x": range(2000), "y": 0.5})
import pyarrow  # noqa: F401  (its import-time threads are not ours)
before = threads()
path = sys.argv[1]
open(path, "wb").write(parquet_bytes(df))
back = [read_parquet(path) for _ in range(3)] + [read_parquet(open(path, "rb").read())]
assert all(b.equals(df) for b in back)
print(before, threads())
if sys.argv[2] == "pandas":   # the default path, for contrast
    pd.read_parquet(path)
    print(threads())
"""


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="needs Linux /proc")
def test_no_arrow_thread_is_started(tmp_path):
    out = subprocess.run([sys.executable, "-c", _COUNT, str(tmp_path / "t.parquet"), "pandas"],
                         capture_output=True, text=True, check=True).stdout.split()
    before, after, after_pandas = (int(v) for v in out)
    assert after == before
    # pandas' default read does start Arrow's pools: the count above would have seen it
    assert after_pandas > after


def test_round_trip_keeps_values_and_dtypes():
    df = pd.DataFrame({"case_id": ["a", "b", "c"], "n": [1, 2, 3], "x": [0.5, np.nan, 2.0],
                       "ok": [True, False, True], "status": ["done", "failed", "done"]})
    back = read_parquet(parquet_bytes(df))
    pd.testing.assert_frame_equal(back, df)
    pd.testing.assert_frame_equal(back, pd.read_parquet(__import__("io").BytesIO(parquet_bytes(df))))
