"""The results store of a study: one record per case, arrays beside it, a table over them all.

Layout of a store directory (everything written by the *driver* process only; workers return
their results to it, so no shared filesystem is needed)::

    study.json             the study's definition, the rotorkit / numpy / Python versions,
                           history and repairs (sealed: a SHA-256 of its content inside)
    records/<case_id>.json one case's row and its arrays' checksum (sealed): the proof that a
                           case is finished, written right after its arrays
    arrays/<case_id>.npz   the arrays kept from one case (compressed, reproducible bytes)
    cases.parquet          the table of every case (after a run completes)
    part-000001.parquet    rows appended since (one file per flush)
    manifest.json          size, SHA-256 and row count of each table file (sealed)
    .lock                  host and pid of the driver running the study

Every file is written to a temporary name and renamed (see :mod:`~rotorkit.studies.files`), so
a crash, Ctrl-C or ``kill -9`` leaves either the old or the new file, never half of one. Every
file carries a checksum: a record holds the SHA-256 of its case's ``.npz`` and one of its own
text, the manifest those of the table files and its own, ``study.json`` its own. Reading the
table checks the manifest and each table file against it and refuses a damaged table
(:class:`StoreDamaged`, naming the file and the fix); the per-case records are the source of
truth from which a damaged table is rebuilt (:meth:`ResultStore.repair`, automatically when a
study resumes: :mod:`~rotorkit.studies.repair`). When a case appears more than once in the table
files (a failed case retried, a crash during compaction) the last record wins, so
:meth:`ResultStore.table` has exactly one row per case.

Columns of the table: ``case_index``, ``case_id`` (a stable hash of what defines the case, see
:mod:`rotorkit.studies.study`), ``status`` ("ok" or "failed"), the parameters, the scalar results,
``error`` and ``traceback`` (failed cases), ``arrays`` (names of the stored arrays, comma
separated), ``arrays_sha256`` (checksum of the case's ``.npz``; None without arrays), and the run
columns ``attempts``, ``wall_time`` (s), ``worker`` (host:pid) and ``started_at`` (UTC time stamp).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import platform
import re
import socket
import time
from collections.abc import Iterable, Mapping, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .errors import StoreDamaged, StoreLocked, StoreMismatch
from .files import (
    NO_CHECKSUM,
    atomic_write,
    canonical_json,
    deferred_interrupt,
    file_sha256,
    npz_bytes,
    pid_alive,
    seal,
    sha256,
    unseal,
)
from .parquet import parquet_bytes, read_parquet

__all__ = ["META_COLUMNS", "RUN_COLUMNS", "ResultStore", "StoreDamaged", "StoreLocked",
           "StoreMismatch", "versions"]

#: Bookkeeping columns of every row (parameter and result names may not use them).
META_COLUMNS = ("case_index", "case_id", "status", "error", "traceback", "arrays", "arrays_sha256",
                "attempts", "wall_time", "worker", "started_at")
#: Columns that describe how a case was run (they differ between executors and runs).
RUN_COLUMNS = ("attempts", "wall_time", "worker", "started_at")
_HEAD = ("case_index", "case_id", "status")
_TAIL = ("error", "traceback", "arrays", "arrays_sha256", *RUN_COLUMNS)
_SAFE_ID = re.compile(r"^[A-Za-z0-9_.-]{1,128}$")
TABLE = "cases.parquet"
MANIFEST = "manifest.json"
FORMAT = 1


def versions() -> dict[str, str]:
    """Versions of rotorkit, numpy, numba, Python and the platform (stored with a study)."""
    try:
        from importlib.metadata import version

        rk = version("rotorkit")
    except Exception:  # pragma: no cover - not installed as a distribution
        import rotorkit

        rk = getattr(rotorkit, "__version__", "unknown")
    out = {"rotorkit": rk, "numpy": np.__version__, "python": platform.python_version(),
           "platform": platform.platform()}
    try:
        import numba

        out["numba"] = numba.__version__
    except ImportError:  # pragma: no cover
        pass
    return out


def _order_columns(df: pd.DataFrame) -> pd.DataFrame:
    cols = list(df.columns)
    head = [c for c in _HEAD if c in cols]
    tail = [c for c in _TAIL if c in cols]
    middle = [c for c in cols if c not in head and c not in tail]
    order = head + middle + tail
    return df if order == cols else df[order]


class ResultStore:
    """A study's results on disk (see the module docstring for the layout).

    Parameters
    ----------
    path : str or Path
        Directory of the store. It is created by the first write (:meth:`Study.run
        <rotorkit.studies.study.Study.run>`, :meth:`append`); reading a directory that holds no
        store is a ValueError (a mistyped path is not an empty study).
    """

    def __init__(self, path):
        if isinstance(path, ResultStore):
            path = path.path
        if not isinstance(path, (str, os.PathLike)) or isinstance(path, bytes) or str(path) == "":
            raise ValueError(f"store = {path!r} is not a path; give a directory, e.g. "
                             "'results/clearance'")
        self.path = Path(path)
        if self.path.exists() and not self.path.is_dir():
            raise ValueError(f"store = {str(self.path)!r} is a file, not a directory; give the path "
                             "of a directory (a new one, or one that holds this study's results)")

    # ------------------------------------------------------------------ paths
    @property
    def definition_path(self) -> Path:
        return self.path / "study.json"

    @property
    def manifest_path(self) -> Path:
        return self.path / MANIFEST

    def array_path(self, case_id: str) -> Path:
        return self.path / "arrays" / f"{case_id}.npz"

    def record_path(self, case_id: str) -> Path:
        return self.path / "records" / f"{case_id}.json"

    def _ensure(self) -> None:
        for d in (self.path, self.path / "arrays", self.path / "records"):
            d.mkdir(parents=True, exist_ok=True)

    def exists(self) -> bool:
        """Whether the directory holds a store (a definition, a table or a record)."""
        if not self.path.is_dir():
            return False
        if any((self.path / n).exists() for n in ("study.json", MANIFEST, TABLE)):
            return True
        return bool(self._parts()) or any((self.path / "records").glob("*.json"))

    def _require(self) -> None:
        if not self.exists():
            what = "no such directory" if not self.path.exists() else "it holds no study store"
            raise ValueError(f"store = {str(self.path)!r}: {what}; check the path (a study writes "
                             "its store with study.run(path))")

    # ------------------------------------------------------------------ definition
    def read_definition(self) -> dict | None:
        """The saved study definition (with ``versions``, ``history``, ``repairs``), or None if
        there is none; a damaged ``study.json`` is a :class:`StoreDamaged` naming the fix."""
        doc, why = self.definition_state()
        if why:
            raise StoreDamaged(f"{self.definition_path} is {why}; run the study again "
                               "(study.run(path) or study.repair(path)) to rewrite it from the study")
        return doc

    def definition_state(self) -> tuple[dict | None, str]:
        """``(definition, "")``, ``(None, "")`` if there is none, or ``(None, why)`` if damaged.
        A ``study.json`` without a checksum is accepted only in a store without a manifest (a
        store written by rotorkit before checksums)."""
        try:
            text = self.definition_path.read_bytes()
        except FileNotFoundError:
            return None, ""
        doc, why = unseal(text)
        if why == NO_CHECKSUM and not self.manifest_path.exists():
            return json.loads(text), ""
        return doc, why

    def write_definition(self, definition: Mapping[str, Any]) -> dict:
        """Save ``definition`` as ``study.json`` (sealed, atomic, flushed to disk), with the
        current versions and time; returns what was written."""
        self._ensure()
        doc = {**dict(definition), "versions": versions(), "saved_at": datetime.now(UTC).isoformat()}
        doc.setdefault("history", [])
        doc.setdefault("repairs", [])
        sealed = seal(doc)
        atomic_write(self.definition_path, json.dumps(sealed, indent=1, allow_nan=False).encode(),
                     durable=True)
        return doc

    # ------------------------------------------------------------------ lock
    @contextlib.contextmanager
    def lock(self):
        """Hold the store's lock (one driver at a time). A stale lock (its process is dead, on
        this host) is taken over; a live one raises :class:`StoreLocked`."""
        self.path.mkdir(parents=True, exist_ok=True)
        lock = self.path / ".lock"
        me = {"host": socket.gethostname(), "pid": os.getpid()}
        tmp = self.path / f".lock.tmp-{os.getpid()}"
        tmp.write_text(json.dumps(me))
        try:
            for _ in range(2):
                try:
                    os.link(tmp, lock)  # creates the lock with its content, or fails: atomic
                    break
                except FileExistsError:
                    other = self._lock_owner()
                    if other.get("host") == me["host"] and not pid_alive(int(other.get("pid", -1))):
                        with contextlib.suppress(FileNotFoundError):
                            lock.unlink()
                        continue
                    raise StoreLocked(f"the store at {self.path} is being written by {other} "
                                      f"(delete {lock} if that driver is gone)") from None
        finally:
            tmp.unlink()
        self._remove_temporary_files()
        try:
            yield self
        finally:
            with contextlib.suppress(FileNotFoundError):
                lock.unlink()

    def _lock_owner(self) -> dict:
        try:
            other = json.loads((self.path / ".lock").read_text() or "{}")
        except (OSError, ValueError):
            return {}
        return other if isinstance(other, dict) else {}

    def _remove_temporary_files(self) -> None:
        for d in (self.path, self.path / "arrays", self.path / "records"):
            for stale in (d.glob(".*.tmp-*") if d.is_dir() else []):
                if stale.name.startswith(".lock.tmp-"):
                    continue
                with contextlib.suppress(OSError):  # half-written by a killed driver; ours now
                    stale.unlink()

    # ------------------------------------------------------------------ writing
    def _parts(self) -> list[Path]:
        return sorted(self.path.glob("part-*.parquet"))

    def _next_part(self) -> Path:
        parts = self._parts()
        n = int(parts[-1].stem.split("-")[1]) + 1 if parts else 1
        return self.path / f"part-{n:06d}.parquet"

    def record(self, row: Mapping[str, Any], arrays: Mapping[str, np.ndarray] | None = None) -> dict:
        """Store one finished case: its arrays (``arrays/<case_id>.npz``), then its record
        (``records/<case_id>.json``, with the arrays' SHA-256), each atomically. Returns the row
        with ``arrays_sha256`` filled in (the row to append to the table)."""
        row = dict(row)
        cid = str(row.get("case_id", ""))
        if not _SAFE_ID.match(cid):
            raise ValueError(f"case_id = {cid!r} cannot name a file; valid: 1-128 letters, digits, "
                             "'_', '-' or '.'")
        self._ensure()
        data = npz_bytes({k: np.asarray(v) for k, v in arrays.items()}) if arrays else None
        with deferred_interrupt():
            if data is not None:
                atomic_write(self.array_path(cid), data)
                row["arrays_sha256"] = sha256(data)
            else:
                self.array_path(cid).unlink(missing_ok=True)  # of an earlier attempt
                row["arrays_sha256"] = None
            self.write_record(row)
        return row

    def write_record(self, row: Mapping[str, Any]) -> None:
        """Write the sealed record of one case (its arrays must already be stored)."""
        self._ensure()
        doc = seal({"format": FORMAT, "row": dict(row)}, sort_keys=False)
        atomic_write(self.record_path(row["case_id"]), canonical_json(doc, sort_keys=False).encode())

    def write_part(self, rows: Sequence[Mapping[str, Any]]) -> None:
        """Append rows (already recorded) to the table as one new Parquet part, then list it in
        the manifest; a part not (yet) listed is ignored by readers."""
        if not rows:
            return
        self._ensure()
        data = parquet_bytes(pd.DataFrame(list(rows)))
        with deferred_interrupt():  # not flushed to disk: a part lost to a power cut is rebuilt
            target = self._next_part()
            atomic_write(target, data)
            files = self._manifest_or_empty()
            files[target.name] = [{"sha256": sha256(data), "bytes": len(data), "rows": len(rows)}]
            self._write_manifest(files, durable=False)

    def append(self, rows: Sequence[Mapping[str, Any]],
               arrays: Sequence[Mapping[str, np.ndarray] | None] | None = None) -> None:
        """Store finished cases: each case's arrays and record (:meth:`record`), then the rows as
        one table part (:meth:`write_part`)."""
        if not rows:
            return
        arrays = arrays or [None] * len(rows)
        done = [self.record(row, arr) for row, arr in zip(rows, arrays, strict=True)]
        self.write_part(done)

    def replace_table(self, df: pd.DataFrame, parts_agree: bool = False) -> None:
        """Make ``df`` the whole table: ``cases.parquet`` replaced and the parts removed, in an
        order that keeps the store readable and verifiable after a crash at any point.
        ``parts_agree``: ``df`` was made from the listed parts (a compaction), so they stay listed
        until the new ``cases.parquet`` is in place (their rows are in it: reading both gives the
        same table); otherwise (a repair) they are unlisted first."""
        self._ensure()
        data = parquet_bytes(_order_columns(df.reset_index(drop=True)))
        entry = {"sha256": sha256(data), "bytes": len(data), "rows": len(df)}
        with deferred_interrupt():
            files = self._manifest_or_empty()
            old = [v for v in files.get(TABLE, []) if v.get("sha256") == file_sha256(self.path / TABLE)]
            parts = {k: v for k, v in files.items() if k != TABLE} if parts_agree else {}
            self._write_manifest({**parts, TABLE: [*old, entry]})  # either cases.parquet verifies
            atomic_write(self.path / TABLE, data, durable=True)
            self._write_manifest({TABLE: [entry]})
            for p in self._parts():
                with contextlib.suppress(FileNotFoundError):
                    p.unlink()

    def compact(self) -> None:
        """Merge ``cases.parquet`` and the parts into one ``cases.parquet``; safe to interrupt at
        any point."""
        if not self._parts():
            return
        self.replace_table(self.table(dedupe=True), parts_agree=True)

    # ------------------------------------------------------------------ manifest
    def manifest_state(self) -> tuple[dict | None, str]:
        """``({file: [versions]}, "")``, ``(None, "")`` if there is none, or ``(None, why)``."""
        try:
            text = self.manifest_path.read_bytes()
        except FileNotFoundError:
            return None, ""
        doc, why = unseal(text)
        if why:
            return None, why
        files = doc.get("files")
        if not isinstance(files, dict):
            return None, "damaged: it lists no files"
        return files, ""

    def _manifest_or_empty(self) -> dict:
        files, _ = self.manifest_state()
        return dict(files or {})

    def _write_manifest(self, files: Mapping[str, list], durable: bool = True) -> None:
        doc = seal({"format": FORMAT, "files": dict(sorted(files.items()))})
        atomic_write(self.manifest_path, json.dumps(doc, indent=1).encode(), durable=durable)

    # ------------------------------------------------------------------ reading
    def _verified_frames(self) -> list[pd.DataFrame]:
        """The table files, each checked against the manifest (a writer may be between two
        files: a failed check is retried while another process holds the lock)."""
        problem = ""
        for attempt in range(4):
            files, why = self.manifest_state()
            if files is None:
                if not why and not (self.path / TABLE).exists() and not self._parts():
                    return []  # no table yet
                problem = f"{MANIFEST} is {why or 'missing'} (the table files cannot be verified)"
            else:
                frames, problem = self._read_listed(files)
                if not problem:
                    return frames
            other = self._lock_owner()
            if attempt == 3 or not other or other.get("pid") == os.getpid():
                break
            time.sleep(0.05)
        raise StoreDamaged(f"the table of the store at {self.path} is damaged: {problem}; repair it "
                           f"from the per-case records with ResultStore({str(self.path)!r}).repair() "
                           "(running the study again repairs it too)", problem)

    def unverified_frames(self) -> list[pd.DataFrame]:
        """The table files as they are, without checks (to adopt a store written by rotorkit
        before checksums)."""
        files = [self.path / TABLE] if (self.path / TABLE).exists() else []
        return [read_parquet(f) for f in files + self._parts()]

    def _read_listed(self, files: Mapping[str, list]) -> tuple[list[pd.DataFrame], str]:
        frames = []
        for name in sorted(files, key=lambda n: (n != TABLE, n)):
            try:
                data = (self.path / name).read_bytes()
            except FileNotFoundError:
                return [], f"{name} is missing"
            versions_ = files[name]
            if not any(v.get("bytes") == len(data) and v.get("sha256") == sha256(data)
                       for v in versions_):
                sizes = sorted({int(v.get("bytes") or 0) for v in versions_})
                kind = "truncated" if all(len(data) < s for s in sizes) else "checksum mismatch"
                expected = " or ".join(str(s) for s in sizes)
                return [], f"{name} is damaged ({kind}: {len(data)} bytes, written {expected})"
            try:
                frames.append(read_parquet(data))
            except Exception as exc:  # pragma: no cover - a file that matches its checksum
                return [], f"{name} cannot be read ({type(exc).__name__}: {exc})"
        return frames, ""

    def table(self, run_columns: bool = True, dedupe: bool = True) -> pd.DataFrame:
        """All stored cases, one row each (the last record of a case wins), sorted by
        ``case_index``; ``run_columns=False`` drops the columns that depend on how the case was
        run (:data:`RUN_COLUMNS`), leaving what must be identical between executors. A damaged
        table file is a :class:`StoreDamaged` (with the fix)."""
        self._require()
        frames = [f for f in self._verified_frames() if len(f)]
        if not frames:
            return pd.DataFrame(columns=list(_HEAD))
        df = pd.concat(frames, ignore_index=True) if len(frames) > 1 else frames[0]
        if dedupe:
            df = df.drop_duplicates("case_id", keep="last")
        df = df.sort_values(["case_index", "case_id"], kind="stable").reset_index(drop=True)
        df = _order_columns(df.infer_objects())
        if not run_columns:
            df = df.drop(columns=[c for c in RUN_COLUMNS if c in df.columns])
        return df

    def n_records(self) -> int:
        """Number of rows in the table files including superseded ones (a duplicate check)."""
        files, why = self.manifest_state()
        if why:
            raise StoreDamaged(f"{self.manifest_path} is {why}; repair the store with "
                               f"ResultStore({str(self.path)!r}).repair()")
        return sum(int(v[-1].get("rows", 0)) for v in (files or {}).values())

    def status(self) -> dict[str, str]:
        """``{case_id: status}`` of every case in the table."""
        t = self.table()
        return dict(zip(t["case_id"], t["status"], strict=True)) if len(t) else {}

    def read_record(self, case_id: str) -> tuple[dict | None, str]:
        """``(row, "")`` of a case's intact record, ``(None, "")`` if it has none, or
        ``(None, why)`` if it is damaged."""
        try:
            text = self.record_path(case_id).read_bytes()
        except FileNotFoundError:
            return None, ""
        doc, why = unseal(text, sort_keys=False)
        if why:
            return None, why
        row = doc.get("row")
        if not isinstance(row, dict) or row.get("case_id") != case_id:
            return None, "damaged: not the record of this case"
        return row, ""

    def record_ids(self) -> list[str]:
        """Case ids that have a record file (intact or not)."""
        return sorted(p.stem for p in (self.path / "records").glob("*.json"))

    def arrays(self, case_id: str) -> dict[str, np.ndarray]:
        """The arrays stored for one case (empty dict if none), checked against the SHA-256 in
        its record (a damaged file is a :class:`StoreDamaged`)."""
        self._require()
        row, why = self.read_record(case_id)
        p = self.array_path(case_id)
        if row is None and not why and not p.exists():
            return {}
        expected = None if row is None else row.get("arrays_sha256")
        if row is None or (expected is None and p.exists()):
            problem = (f"its record {self.record_path(case_id).name} is "
                       f"{why or 'missing'}") if row is None else "its record lists no arrays"
        elif expected is None:
            return {}
        else:
            data = p.read_bytes() if p.exists() else None
            if data is not None and sha256(data) == expected:
                with np.load(io.BytesIO(data), allow_pickle=False) as z:
                    return {k: z[k] for k in z.files}
            problem = f"{p.name} is {'missing' if data is None else 'damaged (checksum mismatch)'}"
        raise StoreDamaged(f"the arrays of case {case_id} in {self.path} cannot be trusted: {problem}; "
                           "run the study again: it recomputes the case")

    def load_arrays(self, name: str, case_ids: Iterable[str] | None = None):
        """Array ``name`` of the given cases (default: every ok case, in table order), stacked
        into one ndarray when the shapes agree, else a list."""
        if case_ids is None:
            t = self.table()
            case_ids = t.loc[t["status"] == "ok", "case_id"].tolist() if len(t) else []
        out = []
        for cid in case_ids:
            arr = self.arrays(cid)
            if name not in arr:
                raise ValueError(f"case {cid} has no array {name!r}; stored: {sorted(arr)}")
            out.append(arr[name])
        if out and all(a.shape == out[0].shape for a in out):
            return np.stack(out)
        return out

    def repair(self):
        """Check every file of the store and repair what can be repaired (see
        :func:`rotorkit.studies.repair.repair_store`); returns a
        :class:`~rotorkit.studies.repair.RepairReport` and warns if anything was damaged."""
        from .repair import repair_store

        self._require()
        with self.lock():
            return repair_store(self, warn=True)

    def __repr__(self) -> str:
        return f"ResultStore({str(self.path)!r})"
