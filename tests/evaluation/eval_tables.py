"""Helpers of the evaluation tests: tables read back out of a report."""

from __future__ import annotations

from pathlib import Path


def report_table(report: Path, heading: str) -> list[list[str]]:
    """The rows (header first, separator dropped) of the first table after ``## heading``."""
    lines = report.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"## {heading}"))
    rows: list[list[str]] = []
    for line in lines[start + 1 :]:
        if line.startswith("## "):
            break
        if line.startswith("|"):
            cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
            if not all(set(cell) <= {"-"} for cell in cells):
                rows.append(cells)
        elif rows:
            break
    return rows


def number(cell: str) -> float:
    """A table cell as a number (bold marks removed)."""
    return float(cell.strip("*"))


def is_png(path: Path) -> bool:
    """Whether the file is a PNG image."""
    return path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
