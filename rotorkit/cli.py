"""Command-line entry: ``python -m rotorkit <command>`` (or the ``rotorkit`` script).

Commands
--------
``bearing DESIGNATION [--rpm N] [--outer-rpm N] [--load N] [--clearance-um U] [--method M]``
    Catalogue geometry, Hertz contact stiffness, radial stiffness at a load and the defect
    frequencies of a catalogue bearing.
``catalog [--series S]``
    The designations in the bearing catalogue.
``diagnose FILE [FILE ...] [--bearing D] [--rpm N] [--fs HZ] [--channel C] [--unit U] [--band LO HI]
    [--false-alarm P] [--out CSV]``
    Name the bearing fault a measured record shows (:func:`rotorkit.diagnose`), from a MATLAB
    file or NumPy archive (CWRU's or any other), a CSV/text table or a WAV file
    (:func:`rotorkit.datasets.records.read_record`): the record's overall levels (RMS, peak,
    crest factor, kurtosis and, with its unit known, the RMS velocity in 10-1000 Hz:
    :mod:`rotorkit.signals.levels`), the verdict with its confidence, and one line per
    hypothesis with its evidence; for several
    files (or a folder) one line per record, a file that cannot be read reported on its line
    (exit 2 at the end) while the others go on.
``reproduce --out DIR [--quick] [--quiet]``
    Run the seed paper's whole study headless (:func:`rotorkit.rig.reproduce.reproduce`): figures
    (PNG), tables (CSV), ``report.md`` and ``manifest.json`` in DIR, with one progress line per step.

Exit codes: 0 done; 2 bad input (a ValueError from the library prints ``error: ...`` on stderr,
as argparse does for malformed command lines; the message names the option); 1 a numerical
failure (RuntimeError) or a file that cannot be read or written (OSError); 130 interrupted
(Ctrl-C; no traceback); 141 the output pipe closed early (``... | head``; no traceback). Legal but
implausible input (a load past the bearing's static capacity) prints ``warning: ...`` on stderr and
still exits with 0.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import warnings
from collections import Counter
from collections.abc import Iterator, Sequence
from pathlib import Path

import pandas as pd

from ._validation import (
    PlausibilityWarning,
    check_finite,
    check_in_range,
    check_positive,
)

__all__ = ["build_parser", "main"]


def _table(title: str, rows: list[tuple[str, str, str]]) -> str:
    """A plain-text table: quantity | value | unit."""
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    lines = [title, "-" * len(title)]
    lines += [f"  {a:<{w0}}  {b:>{w1}}  {c}".rstrip() for a, b, c in rows]
    return "\n".join(lines)


@contextlib.contextmanager
def _from_option(option: str) -> Iterator[None]:
    """Errors and warnings raised inside say which command-line option (and value) caused them."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", PlausibilityWarning)
        try:
            yield
        except ValueError as exc:
            raise ValueError(f"{option}: {exc}") from None
    for w in caught:
        warnings.warn(f"{option}: {w.message}", w.category, stacklevel=3)


def _bearing_options(args: argparse.Namespace, ball_diameter: float) -> None:
    """Check the numeric options of ``bearing`` under their own names (in place; SI clearance)."""
    args.rpm = None if args.rpm is None else check_finite("--rpm", args.rpm, "rpm")
    args.outer_rpm = check_finite("--outer-rpm", args.outer_rpm, "rpm")
    args.load = None if args.load is None else check_positive("--load", args.load, "N")
    args.clearance = None if args.clearance_um is None else 1e-6 * check_in_range(
        "--clearance-um", args.clearance_um, "um", 0.0, ball_diameter * 1e6, high_inclusive=False)


def _bearing_report(args: argparse.Namespace) -> str:
    from .bearings.catalog import catalog_row
    from .bearings.geometry import BallBearing
    from .bearings.kinematics import defect_frequencies

    designation = " ".join(args.designation)
    row = catalog_row(designation)
    _bearing_options(args, float(row["ball_diameter"]))
    clearance = args.clearance
    bearing = BallBearing.from_catalog(designation, diametral_clearance=clearance)
    mm = 1e3
    estimated = bool(row["geometry_estimated"])
    out = []
    out.append(
        _table(
            f"Bearing {row['designation']} (catalogue series {row['series']})",
            [
                ("bore x OD x width", f"{bearing.bore * mm:g} x {bearing.outside_diameter * mm:g} "
                 f"x {bearing.width * mm:g}", "mm"),
                ("ball diameter D", f"{bearing.ball_diameter * mm:.4f}", "mm"),
                ("pitch diameter d_m", f"{bearing.pitch_diameter * mm:.4f}", "mm"),
                ("number of balls Z", f"{bearing.n_balls}", ""),
                ("conformity f_i / f_o", f"{bearing.inner_conformity:.3f} / "
                 f"{bearing.outer_conformity:.3f}", ""),
                ("diametral clearance P_d", f"{bearing.diametral_clearance * 1e6:g}",
                 "um" + ("  (--clearance-um)" if clearance is not None else "  (catalogue)")),
                ("gamma = D cos(alpha) / d_m", f"{bearing.gamma:.5f}", ""),
                ("internal geometry", "ESTIMATED" if estimated else "published", ""),
            ],
        )
    )
    out.append(f"  geometry source: {row['geometry_source']}")
    out.append(f"  method: {row['estimation_method']}")
    out.append(f"  boundary dimensions: {row['dimension_source']}")

    from .bearings.hertz import contact_stiffness
    from .bearings.load_distribution import average_radial_stiffness, static_load_distribution

    cs = contact_stiffness(bearing, method=args.method)
    out.append("")
    out.append(
        _table(
            f"Hertz contact stiffness (Q = K delta^1.5, method {args.method})",
            [
                ("K inner", f"{cs.inner:.4e}", "N/m^1.5"),
                ("K outer", f"{cs.outer:.4e}", "N/m^1.5"),
                ("K total (in series)", f"{cs.total:.4e}", "N/m^1.5"),
            ],
        )
    )
    if args.load is not None:
        from .bearings.capacity import static_load_rating
        from .bearings.hertz import contact_ellipse

        with _from_option(f"--load = {args.load:g} N"):
            res = static_load_distribution(bearing, args.load, method=args.method)
            kavg = average_radial_stiffness(bearing, args.load, method=args.method)
            with warnings.catch_warnings():  # the distribution has warned about this ball load
                warnings.simplefilter("ignore", PlausibilityWarning)
                p_in = contact_ellipse(bearing, res.max_ball_load, "inner", args.method).max_pressure
        out.append("")
        out.append(
            _table(
                f"Radial load {args.load:g} N downward (outer ring fixed, cage angle 0)",
                [
                    ("deflection", f"{res.deflection * 1e6:.3f}", "um"),
                    ("max ball load", f"{res.max_ball_load:.1f}", "N"),
                    ("loaded balls", f"{res.n_loaded}", f"of {bearing.n_balls}"),
                    ("kxx (tangent)", f"{res.stiffness[0, 0]:.4e}", "N/m"),
                    ("kyy (tangent)", f"{res.stiffness[1, 1]:.4e}", "N/m"),
                    ("kxx averaged over cage positions", f"{kavg[0, 0]:.4e}", "N/m"),
                    ("kyy averaged over cage positions", f"{kavg[1, 1]:.4e}", "N/m"),
                    ("max contact stress (inner race)", f"{p_in / 1e9:.3f}", "GPa (ISO 76 limit 4.2)"),
                    ("static load rating C0 (ISO 76)", f"{static_load_rating(bearing) / 1e3:.3f}",
                     "kN"),
                ],
            )
        )
    if args.rpm is not None:
        f = defect_frequencies(bearing, args.rpm, args.outer_rpm)
        fac = f.factors()
        rows = [
            ("relative shaft speed |f_i - f_o|", f"{f.shaft:.4f}", "Hz", "1"),
            ("FTF (cage)", f"{f.ftf:.4f}", "Hz", f"{fac['ftf']:.5f}"),
            ("BPFO (outer race)", f"{f.bpfo:.4f}", "Hz", f"{fac['bpfo']:.5f}"),
            ("BPFI (inner race)", f"{f.bpfi:.4f}", "Hz", f"{fac['bpfi']:.5f}"),
            ("BSF (ball spin)", f"{f.bsf:.4f}", "Hz", f"{fac['bsf']:.5f}"),
            ("2 x BSF (ball defect)", f"{f.ball_defect:.4f}", "Hz", f"{fac['ball_defect']:.5f}"),
        ]
        out.append("")
        title = (f"Defect frequencies at inner {args.rpm:g} rpm, outer {args.outer_rpm:g} rpm "
                 "(order = multiple of the relative shaft speed)")
        w0 = max(len(r[0]) for r in rows)
        out.append(title)
        out.append("-" * len(title))
        out.append(f"  {'':<{w0}}  {'Hz':>11}  {'order':>8}")
        out += [f"  {a:<{w0}}  {b:>11}  {d:>8}" for a, b, _, d in rows]
    hints = [h for h, missing in (("--rpm N for the defect frequencies", args.rpm is None),
                                  ("--load N for the radial stiffness", args.load is None))
             if missing]
    if hints:
        out.append("")
        out.append("(give " + "; ".join(hints) + ")")
    return "\n".join(out)


def _catalog_report(args: argparse.Namespace) -> str:
    from .bearings.catalog import bearing_catalog

    cat = bearing_catalog()
    if args.series:
        wanted = args.series.strip().lower()
        cat = cat[cat["series"].str.lower() == wanted]
        if cat.empty:
            raise ValueError(
                f"--series = {args.series!r} is not in the catalogue; valid: "
                f"{sorted(set(bearing_catalog()['series']))}"
            )
    table = pd.DataFrame(
        {
            "designation": cat["designation"],
            "series": cat["series"],
            "d x D x B (mm)": [
                f"{r.bore * 1e3:g} x {r.outside_diameter * 1e3:g} x {r.width * 1e3:g}"
                for r in cat.itertuples()
            ],
            "balls": cat["n_balls"],
            "ball (mm)": (cat["ball_diameter"] * 1e3).round(4),
            "pitch (mm)": (cat["pitch_diameter"] * 1e3).round(3),
            "geometry": ["estimated" if e else "published" for e in cat["geometry_estimated"]],
        }
    )
    return table.to_string(index=False)


def _output_directory(out: str) -> Path:
    """``--out`` as a directory that exists or can be created, or a ValueError naming it."""
    if not out.strip():
        raise ValueError("--out = '' is empty; give the output directory (created if needed)")
    path = Path(out).expanduser()
    if path.exists() and not path.is_dir():
        raise ValueError(f"--out = {out!r} is a file, not a directory; give a directory "
                         "(created if needed)")
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"--out = {out!r} is inside a file ({parent}); give a directory")
            break
    return path


#: The library's parameter names and the ``diagnose`` options that set them.
_DIAGNOSE_OPTIONS = {"fs": "--fs", "speed_rpm": "--rpm", "bearing": "--bearing", "channel": "--channel",
                     "unit": "--unit"}


def _record_files(names: Sequence[str]) -> list[Path]:
    """The files named, a folder standing for its record files (sorted, not recursive)."""
    from .datasets.records import RECORD_SUFFIXES, record_files

    files: list[Path] = []
    for name in names:
        path = Path(name).expanduser()
        if path.is_dir():
            try:
                files += record_files(path)
            except ValueError:
                raise ValueError(f"FILE = {name!r} is a folder without a record file "
                                 f"({', '.join(RECORD_SUFFIXES)})") from None
        elif path.is_file():
            files.append(path)
        else:
            raise ValueError(f"FILE = {name!r} is not a file")
    return files


def _read(path: Path, args: argparse.Namespace):
    """:func:`~rotorkit.datasets.records.read_record` with the options; its errors name them."""
    from .datasets.records import read_record

    try:
        return read_record(path, fs=args.fs, speed_rpm=args.rpm, channel=args.channel, unit=args.unit,
                           bearing=None if args.bearing is None else " ".join(args.bearing))
    except ValueError as exc:  # say the options' names, not the library's parameters
        text = str(exc)
        for name, option in _DIAGNOSE_OPTIONS.items():
            for a, b in ((f"give {name}", f"give {option}"), (f"{name} = ", f"{option} = "),
                         (f" and {name}", f" and {option}"), (f"leave {name} out", f"leave {option} out")):
                text = text.replace(a, b)
        raise ValueError(text) from None


def _levels(rec):
    """The record's :class:`~rotorkit.signals.levels.LevelsReport`; its hint names --unit."""
    from .signals.levels import levels_report

    return levels_report(rec.signal, rec.fs, rec.unit,
                         unit_hint="give --unit (g, m/s^2 or mm/s^2) to have it in mm/s")


def _csv_rows(table: pd.DataFrame, path: Path, report) -> pd.DataFrame:
    """The diagnosis table as CSV rows: the file first, the band as two numbers, the record's
    overall levels on each of its rows (``level_unit`` says theirs; velocity only in SI)."""
    bands = table["band_hz"]
    rows = table.drop(columns=["band_hz"]).assign(
        band_low_hz=[b[0] if b else float("nan") for b in bands],
        band_high_hz=[b[1] if b else float("nan") for b in bands])
    lv, nan = report.levels, float("nan")
    rows = rows.assign(
        level_unit=report.unit if lv else "",
        acceleration_rms=lv.acceleration_rms if lv else nan,
        acceleration_peak=lv.acceleration_peak if lv else nan,
        crest_factor=lv.crest_factor if lv else nan,
        kurtosis=lv.kurtosis if lv else nan,
        velocity_rms_mm_s=1e3 * lv.velocity_rms if report.in_si else nan)
    rows.insert(0, "file", str(path))
    return rows


def _write_csv(rows: list[pd.DataFrame], out: str) -> None:
    pd.concat(rows, ignore_index=True).to_csv(Path(out).expanduser(), index=False, float_format="%.6g")


def _diagnose(rec, args: argparse.Namespace, alpha: float, where: str) -> pd.DataFrame:
    """:func:`rotorkit.diagnose` of one record with the options; its errors name the file and the
    options."""
    import rotorkit.diagnosis.envelope_diagnosis as envelope

    try:
        with _from_option(where):
            return envelope.diagnose(rec.signal, rec.fs, rec.bearing, rec.speed_rpm, false_alarm=alpha,
                                     band_hz=None if args.band is None else tuple(args.band))
    except ValueError as exc:
        raise ValueError(str(exc).replace("band_hz = ", "--band = ")) from None


def _diagnose_report(args: argparse.Namespace) -> str:
    alpha = check_in_range("--false-alarm", args.false_alarm, "(probability)", 0.0, 0.2,
                           low_inclusive=False)
    if args.out is not None and not args.out.strip():
        raise ValueError("--out = '' is empty; give the CSV file to write the table to")
    files = _record_files(args.file)
    if len(files) > 1:
        return _diagnose_batch(files, args, alpha)
    rec = _read(files[0], args)
    table = _diagnose(rec, args, alpha, files[0].name)
    levels = _levels(rec)
    if args.out is not None:
        _write_csv([_csv_rows(table, files[0], levels)], args.out)
    return _single_report(rec, table, args, alpha, levels)


def _describe_record(rec, args: argparse.Namespace) -> str:
    speed = "stored in the file" if rec.speed_stored else "given" if args.rpm is not None else "nominal"
    return (f"channel {rec.channel}, {rec.fs:g} Hz, {rec.duration:.2f} s; shaft {rec.speed_rpm:g} rpm "
            f"({speed}); bearing {rec.bearing.name or '(given geometry)'}")


def _single_report(rec, table: pd.DataFrame, args: argparse.Namespace, alpha: float, levels) -> str:
    """One record: the verdict, a line per hypothesis, the evidence."""
    head = [
        f"Diagnosis of {Path(rec.path).name}",
        f"  {_describe_record(rec, args)}",
        f"  {levels.text}",
        "",
        f"verdict: {table.attrs['verdict']} (confidence {table.attrs['confidence']:.3f}; "
        f"false-alarm rate {alpha:g})",
        "",
    ]
    shown = pd.DataFrame({
        "hypothesis": table["fault"], "z score": table["score"].round(2),
        "p value": table["p_value"].map(lambda v: "-" if v != v else f"{v:.3g}"),
        "detected": table["detected"].map({True: "yes", False: "no"}),
        "predicted Hz": table["frequency_predicted_hz"].round(2),
        "found Hz": table["frequency_found_hz"].round(2),
        "harmonics": table["harmonics_found"], "sidebands": table["sidebands_found"],
        "SNR dB": table["snr_db"].round(1)})
    lines = [*head, shown.to_string(index=False, na_rep="-"),
             "  (z score: null standard deviations above chance; on the 'none' row, the critical z "
             "of the false-alarm rate)", ""]
    if table.attrs["verdict"] == "no usable signal":  # one problem, the same on every row
        lines.append(f"  no diagnosis made: {table['evidence'].iloc[0]}")
    else:
        lines += [f"  {r.fault}: {r.evidence}" for r in table.itertuples() if r.evidence]
    if args.out is not None:
        lines += ["", f"table written to {args.out}"]
    return "\n".join(lines)


def _diagnose_batch(files: list[Path], args: argparse.Namespace, alpha: float) -> str:
    """Several records: a line per file as it is done; a file that cannot be read or diagnosed is
    reported on its line and the rest go on; Ctrl-C keeps the finished rows in ``--out``."""
    width = max(len(f.name) for f in files)
    print(f"Diagnosis of {len(files)} records (false-alarm rate {alpha:g})", flush=True)
    print(f"  {'file':<{width}}  {'verdict':<16}  {'confidence':>10}  {'fundamental found':>17}  "
          f"{'kurtosis':>8}  {'v RMS mm/s':>10}  record", flush=True)
    rows: list[pd.DataFrame] = []
    verdicts: Counter[str] = Counter()
    failed: list[str] = []
    try:
        for path in files:
            try:
                rec = _read(path, args)
                table = _diagnose(rec, args, alpha, path.name)
            except ValueError as exc:
                failed.append(str(exc) if str(exc).startswith(path.name) else f"{path.name}: {exc}")
                verdicts["error"] += 1
                print(f"  {path.name:<{width}}  {'error':<16}  {'-':>10}  {'-':>17}  {'-':>8}  {'-':>10}  "
                      f"{exc}", flush=True)
                continue
            verdict = table.attrs["verdict"]
            verdicts[verdict] += 1
            found_hz = table.loc[table["fault"] == verdict, "frequency_found_hz"]
            found = f"{found_hz.iloc[0]:.2f} Hz" if len(found_hz) and pd.notna(found_hz.iloc[0]) else "-"
            levels = _levels(rec)
            lv = levels.levels
            kurt = "-" if lv is None else f"{lv.kurtosis:.2f}"
            vel = f"{1e3 * lv.velocity_rms:.3g}" if levels.in_si else "-"
            print(f"  {path.name:<{width}}  {verdict:<16}  {table.attrs['confidence']:>10.3f}  "
                  f"{found:>17}  {kurt:>8}  {vel:>10}  {_describe_record(rec, args)}", flush=True)
            rows.append(_csv_rows(table, path, levels))
    finally:  # also on Ctrl-C: what was diagnosed is kept
        if args.out is not None and rows:
            _write_csv(rows, args.out)
    counts = ", ".join(f"{n} {v}" for v, n in verdicts.most_common())
    lines = ["", f"{len(files)} records: {counts}"]
    if args.out is not None:
        lines.append(f"table written to {args.out} ({len(rows)} records)")
    if failed:
        raise ValueError("\n".join(lines[1:] + [f"{len(failed)} could not be diagnosed:"]
                                    + [f"  {f}" for f in failed]))
    return "\n".join(lines)


def _reproduce_report(args: argparse.Namespace) -> str:
    from .rig.reproduce import reproduce

    rep = reproduce(_output_directory(args.out), quick=args.quick, progress=not args.quiet)
    return (f"wrote {len(rep.files)} files to {rep.out_dir} in {rep.wall_time_s:.1f} s "
            f"({'quick' if rep.settings.quick else 'full'} study); report: {rep.report_path}")


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser with one sub-command per task (``bearing``, ``catalog``, ``diagnose``,
    ``reproduce``)."""
    parser = argparse.ArgumentParser(
        prog="python -m rotorkit",
        description="rotorkit: dynamics of rotors on deep-groove ball bearings.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    pb = sub.add_parser(
        "bearing",
        help="geometry, contact stiffness, radial stiffness and defect frequencies of a bearing",
        description="Report a catalogue bearing: geometry (with its source), Hertz contact "
        "stiffness, radial stiffness at a load and defect frequencies.",
    )
    pb.add_argument("designation", nargs="+",
                    help="catalogue designation, e.g. 6205 or 6205-2RS JEM (words are joined)")
    pb.add_argument("--rpm", type=float, default=None, help="inner-ring (shaft) speed, rpm")
    pb.add_argument("--outer-rpm", type=float, default=0.0,
                    help="outer-ring speed, rpm (default 0: fixed outer ring)")
    pb.add_argument("--load", type=float, default=None,
                    help="radial load on the shaft, N (downward); gives the radial stiffness")
    pb.add_argument("--clearance-um", type=float, default=None,
                    help="diametral clearance, um (default: the catalogue's Group N midpoint)")
    pb.add_argument("--method", choices=("exact", "brewe-hamrock"), default="exact",
                    help="ellipticity / elliptic-integral method for the Hertz constants")
    pb.set_defaults(func=_bearing_report)

    pc = sub.add_parser("catalog", help="list the bearings in the catalogue",
                        description="List the designations in data/bearings.csv.")
    pc.add_argument("--series", default=None, help="only this series (60xx, 62xx, 63xx, CWRU)")
    pc.set_defaults(func=_catalog_report)

    pd_ = sub.add_parser(
        "diagnose", help="name the bearing fault in a measured vibration record",
        description="Envelope diagnosis of one record at constant speed (rotorkit.diagnose): the "
        "fault the squared envelope spectrum supports at a stated false-alarm rate, or 'none'. "
        "Reads a MATLAB file or NumPy archive (CWRU's or any other), a CSV or text table (a time "
        "column gives the rate) or a WAV file.",
    )
    pd_.add_argument("file", metavar="FILE", nargs="+",
                     help="the record: .mat, .npz, .csv, .txt or .wav; several files or a folder "
                     "give one line per record")
    pd_.add_argument("--bearing", nargs="+", default=None,
                     help="catalogue designation of the monitored bearing, e.g. 6205 (CWRU files: "
                     "the channel's bearing by default)")
    pd_.add_argument("--rpm", type=float, default=None,
                     help="shaft speed, rpm (CWRU files: the stored or nominal speed by default)")
    pd_.add_argument("--fs", type=float, default=None,
                     help="sampling rate, Hz (needed for a table without a time column)")
    pd_.add_argument("--channel", default=None,
                     help="CWRU: DE, FE or BA; other MATLAB/NumPy files: a variable's name; table: "
                     "a column name or 0-based index; WAV: a 0-based channel (default: the only one)")
    pd_.add_argument("--unit", choices=("g", "m/s^2", "mm/s^2"), default=None,
                     help="acceleration unit of the samples, for the levels in SI and the velocity "
                     "in mm/s (CWRU files: g; other files hold none)")
    pd_.add_argument("--false-alarm", type=float, default=0.01,
                     help="probability that a healthy record gets a fault verdict (default 0.01)")
    pd_.add_argument("--band", nargs=2, type=float, default=None, metavar=("LO", "HI"),
                     help="demodulation band of the second view, Hz (default: the kurtogram's)")
    pd_.add_argument("--out", default=None, help="also write the table to this CSV file")
    pd_.set_defaults(func=_diagnose_report)

    pr = sub.add_parser(
        "reproduce", help="run the seed paper's whole study and write figures, tables and a report",
        description="Run the seed paper's study headless on a rig of physical parameters (Table 1: "
        "the estimates, a two-parameter update and its leave-one-out validation; rigid and flexible "
        "Campbell diagrams from simulated run-ups; the 1180 rpm defect spectrum; clearance / "
        "unbalance / defect studies) and write PNG figures, CSV tables, report.md and manifest.json "
        "to --out. Ctrl-C stops cleanly; the same command resumes from the finished steps.",
    )
    pr.add_argument("--out", required=True, help="output directory (created if needed)")
    pr.add_argument("--quick", action="store_true",
                    help="the quick variant (same steps and physics, shorter run-ups; for CI)")
    pr.add_argument("--quiet", action="store_true", help="no progress lines")
    pr.set_defaults(func=_reproduce_report)
    return parser


#: Exit codes (documented in the module docstring).
EXIT_OK, EXIT_NUMERICAL, EXIT_BAD_INPUT, EXIT_INTERRUPTED, EXIT_BROKEN_PIPE = 0, 1, 2, 130, 141


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code (module docstring).

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments without the program name; default ``sys.argv[1:]``.
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse reports usage errors itself (code 2) and --help (0)
        return int(exc.code) if isinstance(exc.code, int) else EXIT_BAD_INPUT
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", PlausibilityWarning)
            text = args.func(args)
        if caught:  # one line is enough: the rest repeat it at other cage positions
            more = f" ({len(caught) - 1} similar)" if len(caught) > 1 else ""
            print(f"warning: {caught[0].message}{more}", file=sys.stderr)
        print(text, flush=True)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except RuntimeError as exc:  # a numerical failure, not the user's input
        print(f"error (numerical): {exc}", file=sys.stderr)
        return EXIT_NUMERICAL
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        # the reader went away (``... | head``): say nothing more, and keep Python's shutdown
        # from failing on the closed stdout
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_BROKEN_PIPE
    except OSError as exc:  # a file that cannot be read or written (permissions, a full disk)
        print(f"error (file system): {exc}", file=sys.stderr)
        return EXIT_NUMERICAL
    return EXIT_OK
