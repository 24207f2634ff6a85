"""Parser speed: mean time per word, fed word by word and committed (target: at most 1 ms)."""

from __future__ import annotations

import statistics
import time

from kille.parser.incremental import IncrementalParser, words_of

UTTERANCES = (
    "This is a cup.",
    "The book is to the right of the mug.",
    "Do you see a tall green object on the right?",
    "Put the red shoe on the box.",
    "Put the book on the table on the shelf.",
    "Is there a mug close to the big vase on the left?",
    "That is not what I said.",
)
REPETITIONS = 200


def seconds_per_word(parser: IncrementalParser, text: str) -> float:
    """Wall time of add() for every word plus commit(), divided by the number of words."""
    words = words_of(text)
    start = time.perf_counter()
    for word in words:
        parser.add(word)
    parser.commit()
    return (time.perf_counter() - start) / len(words)


def main() -> None:
    """Print the mean, median and 99th percentile of the per-utterance time per word."""
    parser = IncrementalParser()
    for text in UTTERANCES:
        parser.parse(text)  # warm up: grammar built, caches filled
    samples = [seconds_per_word(parser, text) for _ in range(REPETITIONS) for text in UTTERANCES]
    print(f"utterances: {len(UTTERANCES)} x {REPETITIONS}")
    print(f"mean per word:   {statistics.mean(samples) * 1e3:.3f} ms")
    print(f"median per word: {statistics.median(samples) * 1e3:.3f} ms")
    p99 = statistics.quantiles(samples, n=100)[98]
    print(f"99th percentile: {p99 * 1e3:.3f} ms  (target <= 1 ms)")


if __name__ == "__main__":
    main()
