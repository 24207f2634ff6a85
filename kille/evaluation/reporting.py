"""Shared reporting of the evaluation protocols: Markdown tables, CSV files and PNG plots.

Every protocol writes into one folder: ``report.md`` (built with :class:`Report`), CSV files of
its raw results (:func:`write_csv`) and plots (:func:`heat_map`, :func:`bar_chart`). Plots use
matplotlib's Agg backend, so no display is needed.
"""

from __future__ import annotations

import csv
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import cv2
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from numpy.typing import NDArray  # noqa: E402

Cell = str | int | float | None


def format_cell(value: Cell, digits: int = 3) -> str:
    """A table cell: floats with ``digits`` decimals, None as a dash."""
    if value is None:
        return "–"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def markdown_table(headers: Sequence[str], rows: Sequence[Sequence[Cell]], digits: int = 3) -> str:
    """A GitHub-flavoured Markdown table."""
    lines = [
        "| " + " | ".join(headers) + " |",
        "|" + "|".join("---" for _ in headers) + "|",
    ]
    for row in rows:
        lines.append("| " + " | ".join(format_cell(value, digits) for value in row) + " |")
    return "\n".join(lines)


def write_csv(path: Path, headers: Sequence[str], rows: Sequence[Sequence[Cell]]) -> None:
    """Write rows to a CSV file (floats at full precision)."""
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(headers)
        writer.writerows(["" if value is None else value for value in row] for row in rows)


def read_csv(path: Path) -> list[dict[str, str]]:
    """The rows of a CSV file written by :func:`write_csv`, as dictionaries."""
    with path.open(newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


class Report:
    """A Markdown report assembled section by section.

    Args:
        title: The report's heading.
    """

    def __init__(self, title: str) -> None:
        self.parts = [f"# {title}"]

    def heading(self, text: str) -> None:
        """Start a section."""
        self.parts.append(f"## {text}")

    def text(self, text: str) -> None:
        """A paragraph."""
        self.parts.append(text.strip())

    def table(
        self, headers: Sequence[str], rows: Sequence[Sequence[Cell]], digits: int = 3
    ) -> None:
        """A table."""
        self.parts.append(markdown_table(headers, rows, digits))

    def image(self, file_name: str, caption: str) -> None:
        """A plot stored next to the report."""
        self.parts.append(f"![{caption}]({file_name})")

    def write(self, path: Path) -> None:
        """Write the report atomically."""
        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=".report-", suffix=".md")
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write("\n\n".join(self.parts) + "\n")
        os.replace(temporary, path)


def heat_map(
    path: Path,
    matrix: NDArray[np.float64],
    rows: Sequence[str],
    columns: Sequence[str],
    title: str,
    digits: int = 2,
) -> None:
    """A matrix as a heat map with its values written in the cells."""
    figure, axes = plt.subplots(figsize=(1.0 + 0.65 * len(columns), 1.0 + 0.5 * len(rows)))
    image = axes.imshow(matrix, cmap="viridis", aspect="auto")
    axes.set_xticks(range(len(columns)), labels=list(columns), rotation=45, ha="right")
    axes.set_yticks(range(len(rows)), labels=list(rows))
    peak = float(np.nanmax(matrix)) if matrix.size else 0.0
    for (row, column), value in np.ndenumerate(matrix):
        colour = "black" if value > 0.6 * peak else "white"
        axes.text(
            column, row, f"{value:.{digits}f}", ha="center", va="center", color=colour, fontsize=7
        )
    axes.set_title(title)
    figure.colorbar(image, ax=axes)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def bar_chart(
    path: Path,
    groups: Sequence[str],
    series: dict[str, Sequence[float]],
    title: str,
    ylabel: str,
    errors: dict[str, Sequence[float]] | None = None,
) -> None:
    """Grouped bars: one group per entry of ``groups``, one bar per series (with error bars)."""
    figure, axes = plt.subplots(figsize=(max(5.0, 0.9 * len(groups) * len(series)), 3.6))
    width = 0.8 / max(len(series), 1)
    positions = np.arange(len(groups))
    for index, (name, values) in enumerate(series.items()):
        spread = errors.get(name) if errors else None
        axes.bar(positions + index * width, values, width, yerr=spread, label=name, capsize=3)
    axes.set_xticks(positions + width * (len(series) - 1) / 2, labels=list(groups))
    axes.set_ylabel(ylabel)
    axes.set_title(title)
    axes.axhline(0.0, color="black", linewidth=0.6)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def probability_maps(
    path: Path,
    names: Sequence[str],
    axes_values: tuple[NDArray[np.float64], NDArray[np.float64]],
    maps: NDArray[np.float64],
    points: dict[str, list[tuple[float, float]]],
    labels: tuple[str, str],
) -> None:
    """One panel per name: its probability map (rows: second axis, columns: first axis, last
    index: the name) with its points and the origin (a red square)."""
    first, second = axes_values
    figure, panels = plt.subplots(1, len(names), figsize=(3.2 * len(names), 3.0), squeeze=False)
    extent = (float(first[0]), float(first[-1]), float(second[0]), float(second[-1]))
    for index, name in enumerate(names):
        panel = panels[0][index]
        panel.imshow(maps[:, :, index], origin="lower", extent=extent, vmin=0, vmax=1)
        shown = np.array(points.get(name, []), dtype=np.float64).reshape(-1, 2)
        panel.scatter(shown[:, 0], shown[:, 1], s=8, c="white", edgecolors="black")
        panel.scatter([0], [0], marker="s", c="red", s=20)
        panel.set_title(name)
        panel.set_xlabel(labels[0])
    panels[0][0].set_ylabel(labels[1])
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def picture_sheet(
    path: Path, pictures: Sequence[tuple[NDArray[np.uint8], str]], columns: int = 4
) -> None:
    """A PNG of RGB pictures side by side, each scaled to one height with its caption below."""
    height, width = 160, 220
    tiles = []
    for picture, caption in pictures:
        scale = min(height / picture.shape[0], width / picture.shape[1])
        size = (max(int(picture.shape[1] * scale), 1), max(int(picture.shape[0] * scale), 1))
        tile = np.full((height + 36, width, 3), 255, dtype=np.uint8)
        resized = cv2.resize(picture, size, interpolation=cv2.INTER_AREA)
        tile[: size[1], : size[0]] = resized
        for line, text in enumerate(_wrapped(caption, 34)[:2]):
            origin = (3, height + 14 + 16 * line)
            cv2.putText(
                tile, text, origin, cv2.FONT_HERSHEY_SIMPLEX, 0.4, (0, 0, 0), 1, cv2.LINE_AA
            )
        tiles.append(tile)
    while len(tiles) % columns:
        tiles.append(np.full_like(tiles[0], 255))
    rows = [np.hstack(tiles[i : i + columns]) for i in range(0, len(tiles), columns)]
    cv2.imwrite(str(path), cv2.cvtColor(np.vstack(rows), cv2.COLOR_RGB2BGR))


def _wrapped(text: str, width: int) -> list[str]:
    lines: list[str] = [""]
    for word in text.split():
        if lines[-1] and len(lines[-1]) + 1 + len(word) > width:
            lines.append(word)
        else:
            lines[-1] = f"{lines[-1]} {word}".strip()
    return lines


def ratio_text(value: float, baseline: float) -> str:
    """``value / baseline`` as "2.50×" (∞ when the baseline is 0 and the value is not)."""
    if baseline == 0:
        return "∞" if value > 0 else "–"
    return f"{value / baseline:.2f}×"
