"""PNG figures that say how large their lettering is.

Every raster figure ``hds`` and its tasks draw is written by :func:`write_png`, which records in
the PNG (a ``tEXt`` chunk, ``LETTERING_KEY``) the height in pixels of the smallest lettering the
figure draws: the smallest font of any text the renderer drew, at the resolution written. A page
that shows the figure scaled by ``s`` shows that lettering ``s`` times as tall, so whether a
figure can be read where it is shown is a measurement, not a guess (:func:`lettering_px`; the docs'
browser test uses it).
"""

from __future__ import annotations

import io
import math
import os
import struct
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hds.io import write_atomic

if TYPE_CHECKING:
    from matplotlib.figure import Figure

LETTERING_KEY = "hds-lettering-px"
"""The PNG text key of the smallest lettering's height (pixels, at the written resolution)."""
DPI = 110
"""The resolution of the figures hds draws for the docs (plots, cells, tables): a point is
1.53 px, so the browser test's 9 px is 6 pt lettering at natural size."""
TEXT_COLUMN_PX = 688
"""The width of the docs' text column at the browser test's 1280 px window (Material for
MkDocs): a figure drawn this wide or narrower is shown at its natural size, its lettering as
drawn."""
NO_LETTERING = "none"
"""The value of ``LETTERING_KEY`` in a picture with no text (a camera image of a scene)."""
POINTS_PER_INCH = 72.0
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def column_width_in(dpi: float) -> float:
    """The width in inches of a figure written at ``dpi`` that fills the docs' text column
    (:data:`TEXT_COLUMN_PX`)."""
    return TEXT_COLUMN_PX / dpi


def smallest_font_pt(figure: Figure) -> float | None:
    """The smallest font size (points) of any non-empty text drawing ``figure`` renders (tick
    labels of hidden axes and clipped-off texts are not drawn, so not counted); None when it
    draws no text."""
    from matplotlib.backends.backend_agg import RendererAgg

    sizes: list[float] = []

    class Recording(RendererAgg):
        def draw_text(
            self, gc: Any, x: float, y: float, s: str, prop: Any, *rest: Any, **more: Any
        ) -> None:
            if s.strip():
                sizes.append(float(prop.get_size_in_points()))
            super().draw_text(gc, x, y, s, prop, *rest, **more)  # type: ignore[no-untyped-call]

    width, height = figure.get_size_inches() * figure.dpi
    figure.draw(Recording(int(width), int(height), figure.dpi))  # type: ignore[no-untyped-call]
    return min(sizes, default=None)


def png_bytes(figure: Figure, dpi: float, *, tight: bool = False) -> bytes:
    """``figure`` as PNG bytes at ``dpi`` (``tight``: cropped to what it draws), with the
    height of its smallest lettering recorded under ``LETTERING_KEY``."""
    font_pt = smallest_font_pt(figure)
    metadata = {} if font_pt is None else {LETTERING_KEY: f"{font_pt * dpi / POINTS_PER_INCH:.1f}"}
    buffer = io.BytesIO()
    figure.savefig(
        buffer,
        format="png",
        dpi=dpi,
        bbox_inches="tight" if tight else None,
        metadata=metadata,
    )
    return buffer.getvalue()


def write_png(
    figure: Figure, path: str | os.PathLike[str], dpi: float, *, tight: bool = False
) -> Path:
    """Write ``figure`` as a PNG (:func:`png_bytes`) atomically, and close it."""
    import matplotlib.pyplot as plt

    try:
        data = png_bytes(figure, dpi, tight=tight)
    finally:
        plt.close(figure)
    return write_atomic(path, data)


def write_figure(figure: Figure, path: str | os.PathLike[str], dpi: float) -> Path:
    """Write ``figure`` atomically in the format its suffix names (a PNG as :func:`write_png`;
    SVG, PDF as matplotlib writes them; none: PNG), and close it."""
    import matplotlib.pyplot as plt

    kind = Path(path).suffix.lstrip(".").lower() or "png"
    if kind == "png":
        return write_png(figure, path, dpi)
    buffer = io.BytesIO()
    try:
        figure.savefig(buffer, format=kind, dpi=dpi)
    finally:
        plt.close(figure)
    return write_atomic(path, buffer.getvalue())


def lettering_px(png: bytes) -> float | None:
    """The smallest lettering's height a PNG records (:data:`LETTERING_KEY`, a ``tEXt``
    chunk): infinite for a picture with no text (:data:`NO_LETTERING`), None for a PNG that
    records none (drawn by something else) or is no PNG."""
    if not png.startswith(_PNG_SIGNATURE):
        return None
    offset = len(_PNG_SIGNATURE)
    while offset + 8 <= len(png):
        (length,) = struct.unpack(">I", png[offset : offset + 4])
        kind = png[offset + 4 : offset + 8]
        data = png[offset + 8 : offset + 8 + length]
        if kind == b"tEXt":  # what matplotlib writes for a Latin-1 value
            key, _, value = data.partition(b"\0")
            if key == LETTERING_KEY.encode("latin-1"):
                text = value.decode("latin-1")
                if text == NO_LETTERING:
                    return math.inf
                try:
                    return float(text)
                except ValueError:
                    return None
        if kind == b"IEND":
            return None
        offset += 12 + length
    return None
