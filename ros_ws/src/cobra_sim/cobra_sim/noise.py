"""Seeded 2-D Perlin gradient noise and fractal Brownian motion (fBm), vectorized with numpy.

Perlin (2002, "Improving noise"): random unit gradients on an integer lattice, dot products
with the offsets to the four surrounding lattice points, blended with the quintic fade
6t^5 - 15t^4 + 10t^3. fBm sums octaves whose wavelength shrinks by ``lacunarity`` and whose
amplitude shrinks by ``persistence``.
"""

from __future__ import annotations

import numpy as np


def _fade(t: np.ndarray) -> np.ndarray:
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


def perlin(x: np.ndarray, y: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Perlin noise at lattice coordinates (x, y) (arrays of equal shape), values in about [-1, 1]."""
    x0, y0 = np.floor(x), np.floor(y)
    ox, oy = int(x0.min()), int(y0.min())
    ix, iy = (x0 - ox).astype(np.int64), (y0 - oy).astype(np.int64)
    fx, fy = x - x0, y - y0
    angles = rng.uniform(0.0, 2.0 * np.pi, size=(int(iy.max()) + 2, int(ix.max()) + 2))
    gx, gy = np.cos(angles).ravel(), np.sin(angles).ravel()
    width = angles.shape[1]
    at = iy * width + ix                  # flat lattice index of each point's lower-left corner

    def corner(dx: int, dy: int) -> np.ndarray:
        k = at + (dy * width + dx)
        return gx.take(k) * (fx - dx) + gy.take(k) * (fy - dy)

    u, v = _fade(fx), _fade(fy)
    c00, c10, c01, c11 = corner(0, 0), corner(1, 0), corner(0, 1), corner(1, 1)
    bottom = c00 + u * (c10 - c00)
    top = c01 + u * (c11 - c01)
    # The 2-D Perlin range is [-sqrt(2)/2, sqrt(2)/2]; scale it to [-1, 1].
    return (bottom + v * (top - bottom)) * np.sqrt(2.0)


def fbm(shape: tuple[int, int], cell: float, wavelength: float, rng: np.random.Generator,
        octaves: int = 4, persistence: float = 0.5, lacunarity: float = 2.0,
        ridged: bool = False) -> np.ndarray:
    """fBm height pattern of ``shape`` (rows=y, cols=x) on a grid of ``cell`` metres.

    ``wavelength`` (m) is that of the first octave. The result is normalised to [-1, 1]
    (ridged: to [0, 1], with sharp crests where the noise crosses zero).
    """
    ny, nx = shape
    ys, xs = np.meshgrid(np.arange(ny) * cell, np.arange(nx) * cell, indexing="ij")
    total = np.zeros(shape)
    amplitude, wl, norm = 1.0, wavelength, 0.0
    for _ in range(octaves):
        layer = perlin(xs / wl, ys / wl, rng)
        total += amplitude * ((1.0 - np.abs(layer)) if ridged else layer)
        norm += amplitude
        amplitude *= persistence
        wl /= lacunarity
    return total / norm
