"""Parquet tables of the result store, read and written without Arrow's thread pools.

Arrow reads and converts with C++ thread pools by default (``use_threads=True``, and
``pre_buffer=True`` starts its I/O pool). A pool thread still alive while Python shuts down can
abort the process after all its work is done: SIGABRT, "terminate called without an active
exception" (apache/arrow issues 34314 and 38352; seen here once, at the end of the README's
parameter study). The study tables are small (a row per case), so single-threaded reading and
writing costs nothing and leaves no native thread behind.
"""

from __future__ import annotations

import io
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

__all__ = ["parquet_bytes", "read_parquet"]


def parquet_bytes(df: pd.DataFrame) -> bytes:
    """``df`` (its index dropped) as the bytes of a Parquet file, converted and written on the
    calling thread."""
    table = pa.Table.from_pandas(df, preserve_index=False, nthreads=1)
    buf = io.BytesIO()
    pq.write_table(table, buf)
    return buf.getvalue()


def read_parquet(source: str | Path | bytes) -> pd.DataFrame:
    """A Parquet file (a path or its bytes) as a DataFrame, read and converted on the calling
    thread. The bytes are handed to Arrow as an in-memory buffer and read by the plain file
    reader: ``pyarrow.parquet.read_table`` (the dataset reader) starts an I/O pool thread even with
    ``use_threads=False``."""
    data = source if isinstance(source, bytes) else Path(source).read_bytes()
    table = pq.ParquetFile(pa.BufferReader(data)).read(use_threads=False)
    return table.to_pandas(use_threads=False)
