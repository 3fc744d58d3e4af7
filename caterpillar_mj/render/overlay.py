"""Text and the colour key drawn onto a rendered frame (FreeType glyphs through matplotlib)."""

from __future__ import annotations

import math
import pathlib
from typing import Sequence

import numpy as np

from ..control.legs import Grip
from .colours import (_RGBA_FOOT, _RGBA_SLACK, _RGB_CABLE_HIGH, _RGB_CABLE_LOW, _RGB_STRUT_HIGH,
                      _RGB_STRUT_LOW, _ramp)


class _TextPainter:
    """Draws single lines of text into uint8 RGB frames (FreeType via matplotlib, no figure)."""

    def __init__(self, size_px: int):
        import matplotlib
        from matplotlib import ft2font

        path = pathlib.Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSansMono.ttf"
        self._font = ft2font.FT2Font(str(path))
        self._font.set_size(size_px, 72)    # at 72 dpi, points are pixels
        self.size_px = size_px
        # Every line shares one baseline, whatever its letters.
        self._ascent_px = int(math.ceil(self._font.ascender * size_px / self._font.units_per_EM))
        self._cache: dict[str, tuple[np.ndarray, int]] = {}

    def _bitmap(self, text: str) -> tuple[np.ndarray, int]:
        """(coverage in [0, 1] (h, w), rows to skip above it to reach the shared baseline)."""
        if text not in self._cache:
            if len(self._cache) > 512:    # status lines change every frame
                self._cache.clear()
            self._font.set_text(text, 0.0)
            self._font.draw_glyphs_to_bitmap(antialiased=True)
            alpha = np.asarray(self._font.get_image(), dtype=np.float32) / 255.0
            descent = int(round(self._font.get_descent() / 64.0))
            self._cache[text] = (alpha, max(0, self._ascent_px - (alpha.shape[0] - descent)))
        return self._cache[text]

    def width(self, text: str) -> int:
        return self._bitmap(text)[0].shape[1]

    def draw(self, frame: np.ndarray, text: str, x: int, y: int,
             rgb: Sequence[float] = (1.0, 1.0, 1.0)) -> int:
        """Draw ``text`` in the line whose top is at pixel row y, from column x; returns the x after it."""
        alpha, skip = self._bitmap(text)
        y += skip
        h, w = alpha.shape
        y1, x1 = min(frame.shape[0], y + h), min(frame.shape[1], x + w)
        if y1 <= y or x1 <= x:
            return x + w
        a = alpha[: y1 - y, : x1 - x, None]
        region = frame[y:y1, x:x1].astype(np.float32)
        colour = np.asarray(rgb, dtype=np.float32) * 255.0
        frame[y:y1, x:x1] = (region * (1.0 - a) + colour * a + 0.5).astype(np.uint8)
        return x + w


def _shade(frame: np.ndarray, x0: int, y0: int, x1: int, y1: int, alpha: float = 0.55) -> None:
    """Darken a rectangle (text background)."""
    x0, y0 = max(0, x0), max(0, y0)
    x1, y1 = min(frame.shape[1], x1), min(frame.shape[0], y1)
    if x1 > x0 and y1 > y0:
        frame[y0:y1, x0:x1] = (frame[y0:y1, x0:x1] * (1.0 - alpha)).astype(np.uint8)


def _swatch(frame: np.ndarray, x: int, y: int, size: int, rgba: Sequence[float]) -> int:
    frame[y:y + size, x:x + size] = np.asarray(rgba[:3]) * 255.0
    return x + size


def draw_overlay(frame: np.ndarray, text: _TextPainter, time_s: float, stride: int,
                 terrain: str) -> None:
    """Draw time, stride count and terrain (top left) and the colour key (bottom left)."""
    px = text.size_px
    pad = max(2, px // 3)
    line_h = px + pad
    status = f"t = {time_s:.2f} s" + (f"   stride {stride}" if stride >= 0 else "")
    lines = [status, terrain]
    _shade(frame, 0, 0, max(text.width(s) for s in lines) + 2 * pad, len(lines) * line_h + pad)
    for k, line in enumerate(lines):
        text.draw(frame, line, pad, pad + k * line_h)
    _legend(frame, text, pad, line_h)


def _legend(frame: np.ndarray, text: _TextPainter, pad: int, line_h: int) -> None:
    """Bottom-left key of the element colours."""
    px = text.size_px
    sw, gap = max(6, px * 2 // 3), max(4, px // 2)
    taut = _ramp(_RGB_CABLE_LOW, _RGB_CABLE_HIGH, np.array([0.25, 1.0]))
    items = [("cable", [_RGBA_SLACK, taut[0], taut[1]], "slack..taut"),
             ("strut", [_ramp(_RGB_STRUT_LOW, _RGB_STRUT_HIGH, np.array([0.5]))[0]], "push"),
             ("foot", [_RGBA_FOOT[Grip.LOCKED]], "locked"),
             ("", [_RGBA_FOOT[Grip.LOWERING]], "lowering"),
             ("", [_RGBA_FOOT[Grip.LIFTED]], "free")]
    y = frame.shape[0] - line_h
    widths = [(text.width(label) + gap // 2 if label else 0) + len(colours) * (sw + 1)
              + gap // 2 + text.width(meaning) + gap for label, colours, meaning in items]
    fits = int(np.searchsorted(np.cumsum(widths) + pad, frame.shape[1], side="right"))
    if fits == 0:
        return
    _shade(frame, 0, y - pad, pad + sum(widths[:fits]), frame.shape[0])
    x = pad
    for label, colours, meaning in items[:fits]:      # narrow frames: what fits
        if label:
            x = text.draw(frame, label, x, y) + gap // 2
        for c in colours:
            x = _swatch(frame, x, y + max(0, (px - sw) // 2), sw, c) + 1
        x = text.draw(frame, meaning, x + gap // 2, y, rgb=(0.85, 0.85, 0.85)) + gap
