"""Word error rate: the edit distance between a reference and a hypothesis, in words."""

from __future__ import annotations

from collections.abc import Iterable


def word_errors(reference: str, hypothesis: str) -> tuple[int, int]:
    """Substitutions + insertions + deletions turning the reference into the hypothesis, and
    the reference's word count."""
    ref, hyp = reference.split(), hypothesis.split()
    row = list(range(len(hyp) + 1))
    for i, word in enumerate(ref, 1):
        diagonal, row[0] = row[0], i
        for j, other in enumerate(hyp, 1):
            diagonal, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, diagonal + (word != other))
    return row[len(hyp)], len(ref)


def word_error_rate(pairs: Iterable[tuple[str, str]]) -> float:
    """The word error rate of (reference, hypothesis) pairs: all errors over all words."""
    errors = words = 0
    for reference, hypothesis in pairs:
        e, n = word_errors(reference, hypothesis)
        errors, words = errors + e, words + n
    return errors / words if words else 0.0
