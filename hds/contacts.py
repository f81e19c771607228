"""Contact formations: the discrete states γ of an assembly task.

A contact formation is an unordered set of unordered feature pairs, such as ``{a-7, b-3}`` (support
vertex ``a`` touching spindle edge ``7`` and so on, in the labelling of paper 1, Figure 3). The
empty formation is free motion. Features are strings; integer labels from YAML become strings, so
``[a, 7]`` and ``[7, a]`` name the same contact.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

Feature = str
ContactPair = frozenset[Feature]


@dataclass(frozen=True)
class ContactFormation:
    """An unordered set of unordered contact pairs; hashable, so it can key a lookup table."""

    pairs: frozenset[ContactPair]

    @classmethod
    def of(cls, pairs: Iterable[Iterable[Feature | int]]) -> ContactFormation:
        """Build a formation from pairs such as ``[("a", 7), ("b", "3")]``."""
        return cls(frozenset(frozenset(str(f) for f in pair) for pair in pairs))

    @classmethod
    def free(cls) -> ContactFormation:
        """The formation without contacts."""
        return cls(frozenset())

    @property
    def is_free(self) -> bool:
        return not self.pairs

    def __len__(self) -> int:
        return len(self.pairs)

    def sorted_pairs(self) -> list[tuple[Feature, ...]]:
        """The pairs in a stable order, each pair sorted: for printing and files."""
        return sorted(tuple(sorted(pair)) for pair in self.pairs)

    def __str__(self) -> str:
        if not self.pairs:
            return "{}"
        return "{" + ", ".join("-".join(pair) for pair in self.sorted_pairs()) + "}"
