"""Survey data of the thesis: reading the segment tables and their published means.

The data files in ``tracks/data/`` transcribe the surveyed straight sections of the
Calgary Olympic bobsleigh track (Poirier 2011, app. E.5, tables E.4-E.7, pp. 228-230),
the Ice House push track (p. 52, p. 115, app. E.2) and the flat Olympic Oval (p. 115).
Each file starts with ``#`` comment lines naming its source and transcription notes,
then a CSV header and one row per segment.

The readers check every row and raise ``ValueError`` naming the file and line of
malformed input (missing column, non-numeric value, overlapping or non-contiguous
segments).
"""

from __future__ import annotations

import csv
import itertools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

DATA_DIR = Path(__file__).resolve().parent / "data"

#: Degrees of freedom subtracted in the standard deviation of the published means.
#: Finding: the thesis' "+-" values of tables E.4-E.7 are the *sample* standard deviation
#: (ddof = 1) of the unweighted segment slopes; the population convention (ddof = 0) gives
#: e.g. 0.10 instead of the published 0.13 for E.4 sections 0-2 (see tests/test_tracks_survey.py).
STD_DDOF = 1

SEGMENT_COLUMNS = ("segment", "start_m", "end_m", "slope_deg", "const")
OPTIONAL_SEGMENT_COLUMNS = ("slope_1st_deg", "slope_2nd_deg")
MEANS_COLUMNS = ("file", "selection", "sections", "mean_deg", "std_deg", "source")

#: Physically sensible range of a surveyed slope [deg]; values outside are a typo.
VALID_SLOPE_DEG = (-30.0, 30.0)
#: Tolerance on the contiguity of consecutive rows [m] (positions are printed to 0.1 m).
CONTIGUITY_TOL_M = 1e-6


@dataclass(frozen=True)
class SurveyRow:
    """One surveyed segment, as printed in the thesis.

    Attributes
    ----------
    segment : int
        Survey segment number [-].
    start_m, end_m : float
        Track position of the segment's start and end, as printed [m].
    slope_deg : float
        Slope used by the model: the thesis' average (table E.4) or single value [deg].
    slope_1st_deg, slope_2nd_deg : float or None
        Slope from the 1st and 2nd surveyor's report where printed [deg].
    const : bool
        True for rows of the thesis' constant-slope sub-section.
    line : int
        Line number in the data file (for error messages).
    """

    segment: int
    start_m: float
    end_m: float
    slope_deg: float
    slope_1st_deg: float | None
    slope_2nd_deg: float | None
    const: bool
    line: int


@dataclass(frozen=True)
class PublishedMean:
    """A mean slope and its scatter as published (tables E.4-E.7).

    Attributes
    ----------
    file : str
        Segment data file the mean refers to.
    selection : str
        ``"all"`` (every row) or ``"const"`` (the constant sub-section).
    sections : str
        Segment numbers as printed, e.g. ``"0-2"``.
    mean_deg, std_deg : float
        Published mean slope and standard deviation [deg].
    source : str
        Table and page.
    """

    file: str
    selection: str
    sections: str
    mean_deg: float
    std_deg: float
    source: str


def _resolve(path: str | Path) -> Path:
    path = Path(path)
    if not path.is_absolute() and not path.exists():
        path = DATA_DIR / path
    if not path.exists():
        raise FileNotFoundError(f"survey data file not found: {path}")
    return path


def _data_lines(path: Path) -> tuple[list[str], list[int], str]:
    """Return the non-comment lines, their 1-based line numbers and the joined header text."""
    lines, numbers, header = [], [], []
    with path.open(newline="", encoding="utf-8") as fh:
        for number, line in enumerate(fh, start=1):
            stripped = line.strip()
            if stripped.startswith("#"):
                header.append(stripped.lstrip("#").strip())
            elif stripped:
                lines.append(line)
                numbers.append(number)
    if not lines:
        raise ValueError(f"{path}: no CSV header line (only comments or empty)")
    return lines, numbers, "\n".join(header)


def _records(path: Path, required: tuple[str, ...]) -> tuple[list[tuple[int, dict]], str]:
    """Parse a commented CSV file into (line, row dict) pairs, checking the columns."""
    lines, numbers, header = _data_lines(path)
    reader = csv.reader(lines)
    columns = [c.strip() for c in next(reader)]
    missing = [c for c in required if c not in columns]
    if missing:
        raise ValueError(
            f"{path}, line {numbers[0]}: missing column(s) {', '.join(missing)}; "
            f"required columns are {', '.join(required)}"
        )
    records = []
    for number, cells in zip(numbers[1:], reader, strict=True):
        if len(cells) != len(columns):
            raise ValueError(
                f"{path}, line {number}: expected {len(columns)} values "
                f"({', '.join(columns)}), found {len(cells)}"
            )
        records.append((number, {c: v.strip() for c, v in zip(columns, cells, strict=True)}))
    if not records:
        raise ValueError(f"{path}: no data rows after the header")
    return records, header


def _number(path: Path, line: int, column: str, text: str, *, optional: bool = False):
    if text == "" and optional:
        return None
    try:
        value = float(text)
    except ValueError:
        raise ValueError(
            f"{path}, line {line}: column {column!r} must be a number, got {text!r}"
        ) from None
    if not math.isfinite(value):
        raise ValueError(f"{path}, line {line}: column {column!r} must be finite, got {text!r}")
    return value


def read_segments(path: str | Path) -> tuple[tuple[SurveyRow, ...], str]:
    """Read a segment table of ``tracks/data``.

    Parameters
    ----------
    path : str or Path
        Data file; a bare name is looked up in ``tracks/data``.

    Returns
    -------
    rows : tuple of SurveyRow
        Segments in file order.
    header : str
        The file's comment header (source and transcription notes).

    Raises
    ------
    ValueError
        Naming the file and line: missing column, non-numeric or out-of-range value,
        end not after start, overlapping or non-contiguous segments.
    """
    path = _resolve(path)
    records, header = _records(path, SEGMENT_COLUMNS)
    rows: list[SurveyRow] = []
    for line, rec in records:
        seg = _number(path, line, "segment", rec["segment"])
        if seg != int(seg):
            raise ValueError(f"{path}, line {line}: column 'segment' must be an integer")
        start = _number(path, line, "start_m", rec["start_m"])
        end = _number(path, line, "end_m", rec["end_m"])
        slope = _number(path, line, "slope_deg", rec["slope_deg"])
        const = rec["const"]
        if const not in ("0", "1"):
            raise ValueError(f"{path}, line {line}: column 'const' must be 0 or 1, got {const!r}")
        reports = [
            _number(path, line, c, rec[c], optional=True) if c in rec else None
            for c in OPTIONAL_SEGMENT_COLUMNS
        ]
        for column, value in (
            ("slope_deg", slope),
            *zip(OPTIONAL_SEGMENT_COLUMNS, reports, strict=False),
        ):
            if value is not None and not VALID_SLOPE_DEG[0] <= value <= VALID_SLOPE_DEG[1]:
                raise ValueError(
                    f"{path}, line {line}: {column} = {value} outside the valid range "
                    f"[{VALID_SLOPE_DEG[0]}, {VALID_SLOPE_DEG[1]}] deg"
                )
        if not end > start:
            raise ValueError(
                f"{path}, line {line}: end_m = {end} must be greater than start_m = {start}"
            )
        if rows:
            prev = rows[-1]
            if start < prev.end_m - CONTIGUITY_TOL_M:
                raise ValueError(
                    f"{path}, line {line}: segment {int(seg)} starts at {start} m, inside "
                    f"segment {prev.segment} ({prev.start_m}..{prev.end_m} m, line {prev.line}): "
                    "overlapping segments"
                )
            if start > prev.end_m + CONTIGUITY_TOL_M:
                raise ValueError(
                    f"{path}, line {line}: segment {int(seg)} starts at {start} m, after the end "
                    f"of segment {prev.segment} at {prev.end_m} m: segments must be contiguous"
                )
        rows.append(SurveyRow(int(seg), start, end, slope, *reports, const == "1", line))
    const_idx = [i for i, r in enumerate(rows) if r.const]
    for a, b in itertools.pairwise(const_idx):
        if b != a + 1:
            raise ValueError(
                f"{path}, line {rows[b].line}: the const rows must be consecutive "
                "(one constant sub-section per file)"
            )
    return tuple(rows), header


def read_published_means(path: str | Path = "published_means.csv") -> tuple[PublishedMean, ...]:
    """Read the published mean slopes (tables E.4-E.7).

    Parameters
    ----------
    path : str or Path
        Data file; a bare name is looked up in ``tracks/data``.

    Returns
    -------
    tuple of PublishedMean
    """
    path = _resolve(path)
    records, _ = _records(path, MEANS_COLUMNS)
    means = []
    for line, rec in records:
        if rec["selection"] not in ("all", "const"):
            raise ValueError(
                f"{path}, line {line}: selection must be 'all' or 'const', got {rec['selection']!r}"
            )
        means.append(
            PublishedMean(
                rec["file"],
                rec["selection"],
                rec["sections"],
                _number(path, line, "mean_deg", rec["mean_deg"]),
                _number(path, line, "std_deg", rec["std_deg"]),
                rec["source"],
            )
        )
    return tuple(means)


def mean_slope(rows, ddof: int = STD_DDOF) -> tuple[float, float]:
    """Mean slope and its scatter, as the thesis computes them.

    Parameters
    ----------
    rows : sequence of SurveyRow
        Segments to average.
    ddof : int
        Delta degrees of freedom of the standard deviation [-] (thesis: 1).

    Returns
    -------
    mean_deg, std_deg : float
        Unweighted mean of the segment slopes and their standard deviation [deg]
        (0 for a single row).

    Notes
    -----
    Poirier (2011), tables E.4-E.7, pp. 228-230: the "mean slope" is the unweighted
    mean of the segment slopes (not length-weighted) and the "+-" is the sample
    standard deviation; both are re-derived from the rows in the tests.
    """
    slopes = np.array([r.slope_deg for r in rows], dtype=float)
    if slopes.size == 0:
        raise ValueError("mean_slope needs at least one segment")
    std = float(np.std(slopes, ddof=ddof)) if slopes.size > ddof else 0.0
    return float(np.mean(slopes)), std
