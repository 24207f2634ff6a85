"""Declared distributions: categorical tables, Gaussian, uniform and Dirichlet densities.

These describe initial-state variables and parameters in a domain. Continuous ones are turned into
weighted samples (deterministically, from a seed) when a rule reads them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kille.engine.values import Value, format_value


@dataclass(frozen=True)
class Categorical:
    """A table of values and probabilities; the mass left below 1 goes to None."""

    table: tuple[tuple[Value, float], ...]

    def items(self) -> list[tuple[Value, float]]:
        """The values with their probabilities, the remainder on None."""
        total = sum(p for _, p in self.table)
        items = [(v, p) for v, p in self.table if p > 0]
        if total < 1.0 - 1e-9 and all(v is not None for v, _ in items):
            items.append((None, 1.0 - total))
        return items

    def describe(self) -> str:
        """A one-line summary."""
        return ", ".join(f"{format_value(v)}: {p:g}" for v, p in self.table)


@dataclass(frozen=True)
class Gaussian:
    """A normal density with mean and variance (vectors of equal length for several dimensions)."""

    mean: float | tuple[float, ...]
    variance: float | tuple[float, ...]

    def sample(self, rng: np.random.Generator, count: int) -> list[Value]:
        """``count`` samples."""
        if isinstance(self.mean, tuple):
            std = np.sqrt(np.asarray(self.variance, dtype=float))
            draws = rng.normal(np.asarray(self.mean), std, size=(count, len(self.mean)))
            return [tuple(float(x) for x in row) for row in draws]
        assert not isinstance(self.variance, tuple)
        return [float(x) for x in rng.normal(self.mean, math.sqrt(self.variance), count)]

    def quantile_points(self, count: int) -> list[float]:
        """``count`` equally likely points (quantile mid-points) of a one-dimensional density."""
        from scipy.stats import norm

        assert not isinstance(self.mean, tuple) and not isinstance(self.variance, tuple)
        levels = (np.arange(count) + 0.5) / count
        return [float(x) for x in norm.ppf(levels, self.mean, math.sqrt(self.variance))]

    def describe(self) -> str:
        """A one-line summary."""
        return f"gaussian(mean={self.mean}, variance={self.variance})"


@dataclass(frozen=True)
class Uniform:
    """A uniform density on [low, high]."""

    low: float
    high: float

    def sample(self, rng: np.random.Generator, count: int) -> list[Value]:
        """``count`` samples."""
        return [float(x) for x in rng.uniform(self.low, self.high, count)]

    def quantile_points(self, count: int) -> list[float]:
        """``count`` equally likely points."""
        levels = (np.arange(count) + 0.5) / count
        return [float(self.low + (self.high - self.low) * x) for x in levels]

    def describe(self) -> str:
        """A one-line summary."""
        return f"uniform({self.low}, {self.high})"


@dataclass(frozen=True)
class Dirichlet:
    """A Dirichlet density over probability vectors."""

    alphas: tuple[float, ...]

    def sample(self, rng: np.random.Generator, count: int) -> list[Value]:
        """``count`` probability vectors."""
        draws = rng.dirichlet(np.asarray(self.alphas, dtype=float), size=count)
        return [tuple(float(x) for x in row) for row in draws]

    def mean(self) -> tuple[float, ...]:
        """The expected probability vector."""
        total = sum(self.alphas)
        return tuple(a / total for a in self.alphas)

    def describe(self) -> str:
        """A one-line summary."""
        return f"dirichlet({', '.join(f'{a:g}' for a in self.alphas)})"


Continuous = Gaussian | Uniform | Dirichlet
Distribution = Categorical | Gaussian | Uniform | Dirichlet


def fit_like(prior: Continuous, samples: list[Value], weights: np.ndarray) -> Continuous:
    """A density of the prior's family fitted to weighted samples (the posterior after evidence).

    Dirichlet posteriors are fitted by matching the mean and the average variance; Gaussians by
    the weighted mean and variance; uniform densities become Gaussians only if they moved.
    """
    w = np.asarray(weights, dtype=float)
    w = w / w.sum()
    if isinstance(prior, Dirichlet):
        points = np.asarray(samples, dtype=float)
        mean = w @ points
        variance = w @ (points - mean) ** 2
        spread = np.mean(mean * (1 - mean) / np.maximum(variance, 1e-12)) - 1.0
        concentration = max(float(spread), 1e-3)
        return Dirichlet(tuple(float(m * concentration) for m in mean))
    points = np.asarray(samples, dtype=float)
    mean = w @ points
    variance = w @ (points - mean) ** 2
    if points.ndim > 1:
        return Gaussian(tuple(float(x) for x in mean), tuple(float(x) for x in variance))
    return Gaussian(float(mean), max(float(variance), 1e-12))
