"""The information state: a factored joint distribution over the state variables.

Variables that depend on one another share a *cluster*: a table of joint value rows with their
probabilities (exact inference is summation over rows). Independent variables live in clusters of
their own. Continuous variables and parameters keep their density until a rule reads them; then
they become weighted samples in a cluster, and when evidence has re-weighted them and nothing else
depends on them, a density of their family is fitted again (that is how parameters learn). A
cluster whose table would grow beyond ``max_table_size`` rows is replaced by ``sample_count``
weighted samples drawn with the state's seeded generator (likelihood weighting), so every run gives
the same answer.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from itertools import count
from operator import itemgetter
from typing import TYPE_CHECKING

import numpy as np

from kille.engine.conditions import prediction_match
from kille.engine.distributions import (
    Categorical,
    Continuous,
    Dirichlet,
    Distribution,
    Gaussian,
    Uniform,
    fit_like,
)
from kille.engine.values import Value, format_value, parse_value, sort_key
from kille.errors import EngineError

if TYPE_CHECKING:
    from kille.engine.settings import EngineSettings

Row = tuple[Value, ...]


def _no_columns(row: Row) -> Row:
    return ()


@dataclass
class Cluster:
    """Joint rows over ``variables``; the weights sum to 1."""

    variables: tuple[str, ...]
    rows: dict[Row, float]

    def index(self, variable: str) -> int:
        """Column of ``variable``."""
        return self.variables.index(variable)

    def marginal(self, variable: str) -> dict[Value, float]:
        """The distribution of one variable."""
        column = self.index(variable)
        result: dict[Value, float] = {}
        for row, weight in self.rows.items():
            result[row[column]] = result.get(row[column], 0.0) + weight
        return result

    def project(self, variables: tuple[str, ...]) -> dict[Row, float]:
        """The joint distribution of some of the variables."""
        if variables == self.variables:
            return dict(self.rows)
        result: dict[Row, float] = {}
        if len(variables) == 1:
            column = self.index(variables[0])
            for row, weight in self.rows.items():
                single = (row[column],)
                result[single] = result.get(single, 0.0) + weight
            return result
        pick = itemgetter(*(self.index(v) for v in variables)) if variables else _no_columns
        for row, weight in self.rows.items():
            key = pick(row)
            result[key] = result.get(key, 0.0) + weight
        return result


class Marginal:
    """The distribution of one variable, as returned by queries."""

    def __init__(self, variable: str, table: Mapping[Value, float], density: Continuous | None):
        self.variable = variable
        self.density = density
        self._table = dict(table)

    def items(self) -> list[tuple[Value, float]]:
        """Values with their probabilities, most likely first (ties in value order)."""
        return sorted(self._table.items(), key=lambda item: (-item[1], sort_key(item[0])))

    def prob(self, value: object) -> float:
        """P(variable = value), ``value`` written as in domain files (``"None"``, ``"[a, b]"``)."""
        wanted = parse_value(value) if isinstance(value, str) else value
        key = format_value(wanted)  # type: ignore[arg-type]
        return sum(p for v, p in self._table.items() if format_value(v) == key)

    def best(self) -> Value:
        """The most likely value (the first of :meth:`items`)."""
        if not self._table:
            return None
        return min(self._table.items(), key=lambda item: (-item[1], sort_key(item[0])))[0]

    def mean(self) -> float | tuple[float, ...] | None:
        """The expected value of a numeric (or vector) variable, else None."""
        if isinstance(self.density, Gaussian):
            return self.density.mean
        if isinstance(self.density, Dirichlet):
            return self.density.mean()
        if isinstance(self.density, Uniform):
            return (self.density.low + self.density.high) / 2
        numeric = [(v, p) for v, p in self._table.items() if isinstance(v, float | tuple)]
        if not numeric or len(numeric) != len(self._table):
            return None
        total = sum(p for _, p in numeric)
        points = np.asarray([v for v, _ in numeric], dtype=float)
        weights = np.asarray([p for _, p in numeric]) / total
        mean = weights @ points
        return tuple(float(x) for x in mean) if points.ndim > 1 else float(mean)

    def describe(self, full: bool = False, shown: int = 8) -> str:
        """One line for a person: a density by its family, many samples of numbers by their
        mean and quantiles, many values by the ``shown`` likeliest; ``full`` lists every value."""
        if self.density is not None:
            return f"{self.variable} ~ {self.density.describe()}"
        items = self.items()
        if not items:
            return f"{self.variable}: None (1.000)"
        numeric = self.mean() if len(items) > shown and not full else None
        if numeric is not None:
            return f"{self.variable} ~ {len(items)} samples: {self._quantiles()}"
        listed = items if full else items[:shown]
        text = ", ".join(f"{format_value(v)} ({p:.3f})" for v, p in listed)
        rest = len(items) - len(listed)
        return f"{self.variable}: {text}" + (f", ... {rest} more (--full)" if rest else "")

    def _quantiles(self) -> str:
        """Mean and 5/50/95 % quantiles of a sampled numeric (or vector) variable."""
        values = np.asarray([v for v, _ in self._table.items()], dtype=float)
        weights = np.asarray(list(self._table.values()), dtype=float)
        weights /= weights.sum()
        points = values.reshape(len(values), -1)
        parts = []
        for column in points.T:
            order = np.argsort(column)
            cumulative = np.cumsum(weights[order])
            at = np.minimum(np.searchsorted(cumulative, [0.05, 0.5, 0.95]), len(order) - 1)
            q = column[order][at]
            parts.append(
                f"mean {float(weights @ column):.3g}, 5% {q[0]:.3g}, median {q[1]:.3g},"
                f" 95% {q[2]:.3g}"
            )
        return (
            "; ".join(parts)
            if len(parts) == 1
            else "; ".join(f"[{n}] {part}" for n, part in enumerate(parts))
        )

    def __repr__(self) -> str:
        if self.density is not None:
            return f"{self.variable} ~ {self.density.describe()}"
        shown = ", ".join(f"{format_value(v)}: {p:.4g}" for v, p in self.items())
        return f"P({self.variable}) = {{{shown}}}"


class InformationState:
    """Clusters of variables, densities not yet sampled, and the generator for sampling."""

    def __init__(self, settings: EngineSettings) -> None:
        self.settings = settings
        self._clusters: dict[int, Cluster] = {}
        self._owner: dict[str, int] = {}
        self._densities: dict[str, Continuous] = {}
        self._priors: dict[str, Continuous] = {}
        self.parameters: set[str] = set()
        self._ids = count()
        self._rng = np.random.default_rng(settings.seed)

    # ----------------------------------------------------------------- reading

    def has(self, variable: str) -> bool:
        """Whether the variable is in the state."""
        return variable in self._owner or variable in self._densities

    def variables(self) -> list[str]:
        """Every variable of the state, sorted."""
        return sorted(self.names())

    def names(self) -> set[str]:
        """Every variable of the state."""
        return self._owner.keys() | self._densities.keys()

    def query(self, variable: str) -> Marginal:
        """The marginal distribution of ``variable`` (None with probability 1 if absent)."""
        if variable in self._densities:
            return Marginal(variable, {}, self._densities[variable])
        if variable not in self._owner:
            return Marginal(variable, {None: 1.0}, None)
        return Marginal(variable, self._cluster_of(variable).marginal(variable), None)

    def joint(self, variables: Iterable[str]) -> tuple[tuple[str, ...], dict[Row, float]]:
        """The joint distribution of state variables (merging their clusters if needed)."""
        names = tuple(v for v in dict.fromkeys(variables) if self.has(v))
        if not names:
            return (), {(): 1.0}
        cluster = self.merge(names)
        return names, cluster.project(names)

    def joint_apart(self, variables: Iterable[str]) -> tuple[tuple[str, ...], dict[Row, float]]:
        """The joint distribution of state variables, leaving their clusters apart (a snapshot
        that does not change how the state is factored)."""
        names = tuple(v for v in dict.fromkeys(variables) if self.has(v))
        for variable in names:
            if variable in self._densities:
                self._materialise(variable)
        columns: tuple[str, ...] = ()
        rows: dict[Row, float] = {(): 1.0}
        for cluster_id in dict.fromkeys(self._owner[v] for v in names):
            cluster = self._clusters[cluster_id]
            part = tuple(v for v in cluster.variables if v in names)
            projected = cluster.project(part)
            rows = {a + b: p * q for a, p in rows.items() for b, q in projected.items()}
            columns += part
        order = [columns.index(v) for v in names]
        return names, {tuple(row[i] for i in order): p for row, p in rows.items()}

    @property
    def rng(self) -> np.random.Generator:
        """The state's seeded generator (every draw of a run comes from it)."""
        return self._rng

    def cluster(self, variable: str) -> Cluster | None:
        """The cluster holding a variable, if it is in one."""
        return self._clusters[self._owner[variable]] if variable in self._owner else None

    def key(self, variable: str) -> int | str:
        """What holds a variable: its cluster's number, or the variable's name."""
        return self._owner.get(variable, variable)

    def support(self, variable: str) -> list[Value]:
        """The values a variable can take (a density is sampled into the state first)."""
        if variable in self._densities:
            self._materialise(variable)
        if variable not in self._owner:
            return [None]
        return list(self._cluster_of(variable).marginal(variable))

    def copy(self) -> InformationState:
        """An independent copy (for the planner's look-ahead)."""
        twin = InformationState(self.settings)
        twin._clusters = {i: Cluster(c.variables, dict(c.rows)) for i, c in self._clusters.items()}
        twin._owner = dict(self._owner)
        twin._densities = dict(self._densities)
        twin._priors = dict(self._priors)
        twin.parameters = set(self.parameters)
        twin._ids = count(max(self._clusters, default=0) + 1)
        twin._rng = np.random.default_rng(self._rng.integers(2**32))
        return twin

    def parameter_value(self, name: str) -> Value:
        """The expected value of a parameter that is not sampled into a cluster."""
        density = self._densities.get(name)
        if isinstance(density, Dirichlet):
            return density.mean()
        if isinstance(density, Gaussian):
            return density.mean
        if isinstance(density, Uniform):
            return (density.low + density.high) / 2
        return self.query(name).mean()

    # ----------------------------------------------------------------- writing

    def set_distribution(
        self, variable: str, distribution: Distribution | Mapping[Value, float]
    ) -> None:
        """Put a variable in the state with its own distribution, replacing what it had."""
        self.remove(variable)
        if isinstance(distribution, Gaussian | Uniform | Dirichlet):
            self._densities[variable] = distribution
            self._priors[variable] = distribution
            return
        items = distribution.items() if isinstance(distribution, Categorical) else None
        table = dict(items) if items is not None else dict(distribution)  # type: ignore[arg-type]
        self._add_cluster(Cluster((variable,), {(v,): p for v, p in table.items()}))

    def remove(self, variable: str) -> None:
        """Take a variable out of the state (summing it out of its cluster)."""
        self.remove_many([variable])

    def sample_parameters(self, names: list[str], count: int) -> list[dict[str, Value]]:
        """``count`` joint draws of parameters (from their densities or their samples)."""
        draws: dict[str, list[Value]] = {}
        for name in names:
            density = self._densities.get(name)
            if density is not None:
                draws[name] = density.sample(self._rng, count)
            else:
                table = self.query(name).items()
                weights = np.asarray([p for _, p in table])
                picks = self._rng.choice(len(table), size=count, p=weights / weights.sum())
                draws[name] = [table[i][0] for i in picks]
        return [{name: draws[name][i] for name in names} for i in range(count)]

    def draw(self) -> dict[str, Value]:
        """One joint draw of the variables held in clusters (densities are not drawn)."""
        drawn: dict[str, Value] = {}
        for cluster in self._clusters.values():
            rows = list(cluster.rows)
            weights = np.asarray([cluster.rows[row] for row in rows])
            row = rows[int(self._rng.choice(len(rows), p=weights / weights.sum()))]
            drawn.update(zip(cluster.variables, row, strict=True))
        return drawn

    def fix(self, variable: str, value: Value) -> None:
        """The variable takes ``value`` for certain (evidence: a parameter loses its density
        until it is given one again)."""
        self.remove(variable)
        self._priors.pop(variable, None)
        self._add_cluster(Cluster((variable,), {(value,): 1.0}))

    def learnable(self, name: str) -> bool:
        """Whether ``name`` has a density family that :meth:`set_posterior` can fit."""
        return name in self._priors

    def set_posterior(self, name: str, samples: list[Value], weights: np.ndarray) -> None:
        """Fit the parameter's density family to weighted samples and make it its density."""
        prior = self._priors[name]
        self.remove(name)
        fitted = fit_like(prior, samples, weights)
        self._densities[name] = fitted
        self._priors[name] = fitted

    def remove_many(self, variables: list[str]) -> None:
        """Take several variables out, summing each cluster down once."""
        by_cluster: dict[int, list[str]] = {}
        for variable in variables:
            self._densities.pop(variable, None)
            if variable in self._owner:
                by_cluster.setdefault(self._owner[variable], []).append(variable)
            elif variable not in self.parameters:
                self._priors.pop(variable, None)
        for cluster_id, names in by_cluster.items():
            cluster = self._clusters[cluster_id]
            rest = tuple(v for v in cluster.variables if v not in names)
            for name in names:
                del self._owner[name]
                if name not in self.parameters:
                    self._priors.pop(name, None)
            if not rest:
                del self._clusters[cluster_id]
                continue
            cluster.rows = cluster.project(rest)
            cluster.variables = rest
            self._settle_single(cluster)

    def merge(self, variables: Iterable[str]) -> Cluster:
        """One cluster holding all the given variables (the product of their clusters)."""
        for variable in variables:
            if variable in self._densities:
                self._materialise(variable)
        ids = list(dict.fromkeys(self._owner[v] for v in variables if v in self._owner))
        if len(ids) == 1:
            return self._clusters[ids[0]]
        clusters = [self._clusters.pop(i) for i in ids]
        merged = self._product(clusters)
        self._add_cluster(merged)
        return merged

    def commit(
        self, old: Cluster | None, outputs: tuple[str, ...], table: dict[Row, float]
    ) -> Cluster:
        """Replace ``old`` by a table over its variables followed by new values of ``outputs``.

        ``table`` rows hold the old cluster's columns, then one column per output. An output that
        was a column of ``old`` takes its new values; one held elsewhere is summed out there.
        """
        base = old.variables if old is not None else ()
        self.remove_many([v for v in outputs if v not in base and self.has(v)])
        kept = [i for i, v in enumerate(base) if v not in outputs]
        keep = tuple(base[i] for i in kept) + outputs
        picks = kept + list(range(len(base), len(base) + len(outputs)))
        if len(kept) == len(base):  # every column stays where it is
            rows = dict(table)
        else:
            rows = {}
            for row, weight in table.items():
                key = tuple(row[i] for i in picks)
                rows[key] = rows.get(key, 0.0) + weight
        if old is not None:
            del self._clusters[self._id_of(old)]
            for variable in base:
                del self._owner[variable]
        new = Cluster(keep, rows)
        self._add_cluster(new)
        return new

    def observe_predictions(self, variables: Iterable[str], none_prob: float) -> None:
        """Weigh new values against the predictions made for them (``X^p``), then drop those.

        The match is weighed by :func:`~kille.engine.conditions.prediction_match`. As in
        OpenDial, whose state keeps only the dependencies between a variable and its ancestors,
        the evidence re-weights both sides but does not make the new value depend on what the
        prediction depended on: a new value and a prediction held apart stay apart.
        """
        for variable in variables:
            predicted = f"{variable}^p"
            if variable.endswith("^p") or not self.has(predicted) or not self.has(variable):
                continue
            own = set(self._cluster_of(variable).variables) if variable in self._owner else set()
            apart = predicted not in own
            cluster = self.merge((variable, predicted))
            actual_column, predicted_column = cluster.index(variable), cluster.index(predicted)
            weighted = {}
            for row, weight in cluster.rows.items():
                factor = prediction_match(row[predicted_column], row[actual_column], none_prob)
                if factor > 0:
                    weighted[row] = weight * factor
            if weighted:
                cluster.rows = self._bounded(weighted)
            self.remove(predicted)
            if apart and variable in self._owner:
                self._separate(self._cluster_of(variable), own)

    def tidy(self, cluster: Cluster, threshold: float) -> None:
        """Prune unlikely values, drop certain None variables, split independent variables off,
        fit densities back to lone continuous variables, and sample oversized tables."""
        self._prune(cluster, threshold)
        self._split(cluster)

    # ----------------------------------------------------------------- internals

    def _separate(self, cluster: Cluster, group: set[str]) -> None:
        """Replace the cluster by two: its ``group`` variables and the others, each keeping its
        own joint distribution (the dependency between the two is dropped)."""
        inside = tuple(v for v in cluster.variables if v in group)
        outside = tuple(v for v in cluster.variables if v not in group)
        if not inside or not outside:
            return
        del self._clusters[self._id_of(cluster)]
        for variables in (inside, outside):
            for variable in variables:
                del self._owner[variable]
            self._add_cluster(Cluster(variables, cluster.project(variables)))

    def _cluster_of(self, variable: str) -> Cluster:
        return self._clusters[self._owner[variable]]

    def _id_of(self, cluster: Cluster) -> int:
        return self._owner[cluster.variables[0]]

    def _add_cluster(self, cluster: Cluster) -> None:
        cluster.rows = self._bounded(cluster.rows)
        cluster_id = next(self._ids)
        self._clusters[cluster_id] = cluster
        for variable in cluster.variables:
            self._owner[variable] = cluster_id

    def _materialise(self, variable: str) -> None:
        density = self._densities.pop(variable)
        points = self.settings.sample_count
        one_dimensional = isinstance(density, Uniform) or (
            isinstance(density, Gaussian) and not isinstance(density.mean, tuple)
        )
        if one_dimensional:
            values: list[Value] = list(density.quantile_points(points))  # type: ignore[union-attr]
        else:
            values = density.sample(self._rng, points)
        weight = 1.0 / len(values)
        rows: dict[Row, float] = {}
        for value in values:
            rows[(value,)] = rows.get((value,), 0.0) + weight
        self._add_cluster(Cluster((variable,), rows))

    def _product(self, clusters: list[Cluster]) -> Cluster:
        variables = tuple(v for c in clusters for v in c.variables)
        size = 1
        for cluster in clusters:
            size *= len(cluster.rows)
        if size > self.settings.max_table_size:
            return Cluster(variables, self._sample_product(clusters))
        rows: dict[Row, float] = {(): 1.0}
        for cluster in clusters:
            rows = {
                left + right: lw * rw
                for left, lw in rows.items()
                for right, rw in cluster.rows.items()
            }
        return Cluster(variables, rows)

    def _sample_product(self, clusters: list[Cluster]) -> dict[Row, float]:
        count_ = self.settings.sample_count
        columns = []
        for cluster in clusters:
            keys = list(cluster.rows)
            weights = np.asarray([cluster.rows[k] for k in keys])
            picks = self._rng.choice(len(keys), size=count_, p=weights / weights.sum())
            columns.append([keys[i] for i in picks])
        rows: dict[Row, float] = {}
        for parts in zip(*columns, strict=True):
            key = tuple(v for part in parts for v in part)
            rows[key] = rows.get(key, 0.0) + 1.0 / count_
        return rows

    def _bounded(self, rows: dict[Row, float]) -> dict[Row, float]:
        total = sum(rows.values())
        if total <= 0:
            raise EngineError("the evidence has probability zero in the current state")
        if len(rows) > self.settings.max_table_size:
            count_ = self.settings.sample_count
            keys = list(rows)
            weights = np.asarray([rows[k] for k in keys]) / total
            picks = self._rng.choice(len(keys), size=count_, p=weights)
            sampled: dict[Row, float] = {}
            for i in picks:
                sampled[keys[i]] = sampled.get(keys[i], 0.0) + 1.0 / count_
            return sampled
        if abs(total - 1.0) > 1e-12:
            return {row: weight / total for row, weight in rows.items()}
        return rows

    def _prune(self, cluster: Cluster, threshold: float) -> None:
        """Drop the rows where a variable's value is less likely than ``threshold`` given the
        rest of the row: OpenDial prunes each node's table given its parents, so a value that
        is rare overall but likely in some context stays."""
        if threshold <= 0 or (len(cluster.rows) == 1 and threshold < 0.5):
            return  # a single row has its context's whole weight
        for column, variable in enumerate(cluster.variables):
            weights = cluster.rows.values()
            if min(weights) >= threshold * sum(weights) * (1 + 1e-9):
                return  # no row is (any longer) below the threshold given any context
            if variable in self._priors:
                continue
            rows = list(cluster.rows.items())
            rests = [row[:column] + row[column + 1 :] for row, _ in rows]
            context: dict[Row, float] = {}
            for rest, (_, weight) in zip(rests, rows, strict=True):
                context[rest] = context.get(rest, 0.0) + weight
            kept = {
                row: weight
                for rest, (row, weight) in zip(rests, rows, strict=True)
                if weight >= threshold * context[rest]
            }
            if kept and len(kept) < len(cluster.rows):
                cluster.rows = self._bounded(kept)

    def _split(self, cluster: Cluster) -> None:
        """Move out every variable that is independent of the rest of its cluster."""
        self._split_constants(cluster)
        for variable in list(cluster.variables):
            if len(cluster.variables) == 1:
                break
            column = cluster.variables.index(variable)
            rows = cluster.rows
            alone: dict[Value, float] = {}
            for row, weight in rows.items():
                alone[row[column]] = alone.get(row[column], 0.0) + weight
            if len(rows) % len(alone):
                continue  # not a product of its values with the others'
            rests = [row[:column] + row[column + 1 :] for row in rows]
            others: dict[Row, float] = {}
            for rest, weight in zip(rests, rows.values(), strict=True):
                others[rest] = others.get(rest, 0.0) + weight
            if len(alone) * len(others) != len(rows):
                continue
            if all(
                abs(w - alone[row[column]] * others[rest]) < 1e-9
                for (row, w), rest in zip(rows.items(), rests, strict=True)
            ):
                cluster.rows = others
                cluster.variables = cluster.variables[:column] + cluster.variables[column + 1 :]
                self._detach(variable, alone)
        self._settle_single(cluster)

    def _split_constants(self, cluster: Cluster) -> None:
        """Move out, in one pass, the variables that have a single value."""
        if len(cluster.variables) == 1:
            return
        rows = cluster.rows
        first = next(iter(rows))
        if len(rows) == 1:
            constant = list(range(1, len(first)))
        else:
            columns = enumerate(zip(*rows, strict=True))
            constant = [i for i, column in columns if column.count(first[i]) == len(rows)]
            if not constant:
                return
            if len(constant) == len(first):
                constant = constant[1:]
        kept = tuple(i for i in range(len(first)) if i not in constant)
        moved = [cluster.variables[i] for i in constant]
        cluster.rows = cluster.project(tuple(cluster.variables[i] for i in kept))
        cluster.variables = tuple(cluster.variables[i] for i in kept)
        for index, variable in zip(constant, moved, strict=True):
            self._detach(variable, {first[index]: 1.0})

    def _detach(self, variable: str, distribution: dict[Value, float]) -> None:
        single = Cluster((variable,), {(v,): p for v, p in distribution.items()})
        self._add_cluster(single)
        self._settle_single(single)

    def _settle_single(self, cluster: Cluster) -> None:
        if len(cluster.variables) != 1:
            return
        variable = cluster.variables[0]
        prior = self._priors.get(variable)
        if prior is None:
            if len(cluster.rows) == 1 and next(iter(cluster.rows))[0] is None:
                self.remove(variable)
            return
        weights = np.asarray(list(cluster.rows.values()))
        samples = [row[0] for row in cluster.rows]
        del self._clusters[self._id_of(cluster)]
        del self._owner[variable]
        if np.ptp(weights) <= 1e-9 * weights.max() and len(samples) >= self.settings.sample_count:
            self._densities[variable] = prior
        else:
            fitted = fit_like(prior, samples, weights)
            self._densities[variable] = fitted
            if variable in self.parameters:
                self._priors[variable] = fitted
