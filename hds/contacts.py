"""Contact formations: the discrete states γ of an assembly task.

A contact formation is an unordered set of unordered feature pairs, such as ``{a-7, b-3}`` (support
vertex ``a`` touching spindle edge ``7`` and so on, in the labelling of paper 1, Figure 3). The
empty formation is free motion. Features are strings; integer labels from YAML become strings, so
``[a, 7]`` and ``[7, a]`` name the same contact.

A formation may be **refined** by the bands of declared continuous channels it was seen in
(:mod:`hds.refinement`: the compression of a compliant joint, a heading band, a named region of
free space): ``{2-S}·c1`` is formation ``{2-S}`` with the compliant joint in its band ``c1``. A
refined formation is a different discrete state from the same contacts in another band; its
contacts are still :attr:`ContactFormation.pairs`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

Feature = str
ContactPair = frozenset[Feature]


@dataclass(frozen=True)
class ContactFormation:
    """An unordered set of unordered contact pairs, with the bands that refine it (none for a
    plain formation); hashable, so it can key a lookup table."""

    pairs: frozenset[ContactPair]
    bands: tuple[str, ...] = ()
    """The band of each declared refinement that applies, in declaration order (``("c1",)``)."""

    @classmethod
    def of(
        cls, pairs: Iterable[Iterable[Feature | int]], bands: Iterable[str] = ()
    ) -> ContactFormation:
        """Build a formation from pairs such as ``[("a", 7), ("b", "3")]`` (and its bands)."""
        return cls(frozenset(frozenset(map(str, pair)) for pair in pairs), tuple(bands))

    @property
    def unrefined(self) -> ContactFormation:
        """The contacts alone, without bands."""
        return ContactFormation(self.pairs) if self.bands else self

    def refined(self, bands: Iterable[str]) -> ContactFormation:
        """The same contacts in ``bands``."""
        return ContactFormation(self.pairs, tuple(bands))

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
        contacts = "{" + ", ".join("-".join(pair) for pair in self.sorted_pairs()) + "}"
        return "·".join((contacts, *self.bands))
