"""Generate every texture the shipped effects use, into effects/media/ (or a folder given).

    python tools/make_assets.py [OUT_DIR]

All images are 256 x 256, 8 bits a channel, written as PNG by Pillow.  Row 0 is the top of the
image, which is D3D texture coordinate v = 0; "x" / "y" below are texel column / row (u and v
grow with them).  Every image tiles (wraps) seamlessly unless said otherwise.

    checker.png  RGB   black/white checker of 8 x 8-texel squares (32 x 32 squares; the
                       top-left square is white): the high-frequency image of the paper's
                       Fig. 10 (point vs linear filtering), texture.fx.
    brick.png    RGB   red-brown bricks (64 x 32 texels, mortar joints 4 texels wide, every
                       other row offset by half a brick) with a per-brick tint and grain.
    height.png   L     the same bricks as a height map: mortar low (about 0.1), brick faces
                       high (about 0.9) with gentle bumps, bevelled over 6 texels at the
                       edges and blurred, so finite differences are smooth (bump mapping).
    normal.png   RGBA  tangent-space normal map derived from height.png (the 8-bit values as
                       stored, h = k / 255) by wrapped central differences:
                           dh/dx = (h[y, x+1] - h[y, x-1]) / 2      (along +u)
                           dh/dy = (h[y+1, x] - h[y-1, x]) / 2      (along +v, DOWN the image:
                                                                     D3D's v convention)
                           n = normalize(-NORMAL_SCALE * dh/dx, -NORMAL_SCALE * dh/dy, 1)
                       with NORMAL_SCALE = 4 (texels per unit of height); rgb = n * 0.5 + 0.5
                       rounded to 8 bits, alpha = the height byte.  Tangent along +u,
                       binormal along +v: a DirectX ("green down") normal map, as the
                       runtime's meshes expect.
    terrain.png  RGB   grass and earth: two-colour mix driven by low-frequency value noise,
                       with fine-grain brightness noise (alpha 1).  Eq. 6's tex1.
    road.png     RGBA  a road running top to bottom (periodic in v), wandering left and right:
                       asphalt with white edge lines and a dashed centre line.  Alpha 1 on
                       the road, 0 elsewhere (a one-texel anti-aliased edge); off the road
                       the rgb repeats the asphalt colour so filtering does not darken the
                       edge.  Eq. 6's tex2.
    mask.png     RGBA  an "inaccessible area": an irregular blob hatched in red and dark red
                       diagonal stripes, alpha 0.8 inside and 0 outside (anti-aliased edge),
                       rgb hatched everywhere.  Eq. 6's tex3.

Determinism: random numbers come from numpy's legacy `RandomState` with fixed seeds (its
streams are frozen across numpy versions), and only +, -, *, /, sqrt, floor and comparisons
are used (all correctly rounded in IEEE float64), no transcendental functions whose last bit
could vary between platforms; so the 8-bit results, and (with the same Pillow/zlib) the PNG
bytes, are the same every run.  tests/test_effect_textures.py regenerates them and compares.
"""
from __future__ import annotations

import os
import sys

import numpy as np

SIZE = 256
NORMAL_SCALE = 4.0
NAMES = ("checker.png", "brick.png", "height.png", "normal.png", "terrain.png", "road.png", "mask.png")
DEFAULT_OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "effects", "media")

# brick layout (texels)
BRICK_W, BRICK_H, JOINT = 64, 32, 4
BEVEL = 6.0


# --------------------------------------------------------------------------------------------
# helpers (float64 in, float64 out)
# --------------------------------------------------------------------------------------------

def _smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _to8(x) -> np.ndarray:
    """[0, 1] float -> uint8 with D3D UNORM rounding (floor(x * 255 + 0.5))."""
    return np.floor(np.clip(np.asarray(x, np.float64), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def _noise(seed: int, cells: int, size: int = SIZE) -> np.ndarray:
    """Tileable value noise in [0, 1]: a cells x cells grid of random values, interpolated
    with a smoothstep-weighted bilinear filter that wraps (so the image tiles)."""
    grid = np.random.RandomState(seed).random_sample((cells, cells))
    t = (np.arange(size, dtype=np.float64) + 0.5) * (cells / size) - 0.5
    i0 = np.floor(t).astype(np.int64)
    f = t - i0
    f = f * f * (3.0 - 2.0 * f)
    i0 %= cells
    i1 = (i0 + 1) % cells
    rows = grid[i0] * (1.0 - f)[:, None] + grid[i1] * f[:, None]          # along y
    return rows[:, i0] * (1.0 - f)[None, :] + rows[:, i1] * f[None, :]     # along x


def _fractal(seed: int, octaves=(4, 8, 16, 32, 64)) -> np.ndarray:
    """Sum of noise octaves (amplitude halving), normalised to [0, 1] by the amplitude sum."""
    total = np.zeros((SIZE, SIZE))
    amp, norm = 1.0, 0.0
    for k, cells in enumerate(octaves):
        total += amp * _noise(seed + 101 * k, cells)
        norm += amp
        amp *= 0.5
    return total / norm


def _blur3(img: np.ndarray) -> np.ndarray:
    """Wrapped separable [1, 2, 1] / 4 blur."""
    out = (np.roll(img, 1, 0) + 2.0 * img + np.roll(img, -1, 0)) / 4.0
    return (np.roll(out, 1, 1) + 2.0 * out + np.roll(out, -1, 1)) / 4.0


def _periodic_spline(points, t):
    """Closed Catmull-Rom spline through `points` (equally spaced over [0, 1)), at t in [0, 1);
    returns (value, derivative d/dt)."""
    p = np.asarray(points, np.float64)
    n = len(p)
    s = t * n
    i = np.floor(s).astype(np.int64)
    f = s - i
    p0, p1, p2, p3 = p[(i - 1) % n], p[i % n], p[(i + 1) % n], p[(i + 2) % n]
    a = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3
    b = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3
    c = -0.5 * p0 + 0.5 * p2
    val = ((a * f + b) * f + c) * f + p1
    der = ((3.0 * a * f + 2.0 * b) * f + c) * n
    return val, der


def _grid():
    y, x = np.mgrid[0:SIZE, 0:SIZE].astype(np.float64)
    return x + 0.5, y + 0.5  # texel centres


# --------------------------------------------------------------------------------------------
# the images (each returns a uint8 array: (h, w) grey, (h, w, 3) RGB or (h, w, 4) RGBA)
# --------------------------------------------------------------------------------------------

def checker() -> np.ndarray:
    y, x = np.mgrid[0:SIZE, 0:SIZE]
    white = ((x // 8 + y // 8) % 2) == 0
    return np.repeat(np.where(white, 255, 0).astype(np.uint8)[:, :, None], 3, axis=2)


def _bricks():
    """Per texel: signed distance (texels) from the brick edge (> 0 inside a brick, < 0 in the
    mortar) and the brick's index."""
    x, y = _grid()
    row = np.floor(y / BRICK_H)
    xs = x + (row % 2) * (BRICK_W / 2)
    col = np.floor(xs / BRICK_W) % (SIZE // BRICK_W)
    lx = xs - np.floor(xs / BRICK_W) * BRICK_W
    ly = y - row * BRICK_H
    half = JOINT / 2
    d = np.minimum(np.minimum(lx - half, BRICK_W - half - lx), np.minimum(ly - half, BRICK_H - half - ly))
    return d, (row * (SIZE // BRICK_W) + col).astype(np.int64)


def brick() -> np.ndarray:
    d, idx = _bricks()
    n_bricks = (SIZE // BRICK_H) * (SIZE // BRICK_W)
    rs = np.random.RandomState(7)
    tint = rs.random_sample((n_bricks, 3))
    base = np.stack([0.58 + 0.14 * tint[:, 0], 0.22 + 0.07 * tint[:, 1], 0.15 + 0.05 * tint[:, 2]], axis=1)
    shade = 0.85 + 0.25 * tint[:, 0:1] * tint[:, 1:2]
    col = base[idx] * shade[idx]
    grain = _fractal(11, (16, 32, 64, 128))[..., None]
    col = col * (0.8 + 0.4 * grain)
    # darker towards the bevel, like a worn edge
    col = col * (0.75 + 0.25 * _smoothstep(0.0, BEVEL, d))[..., None]
    mortar = np.array([0.70, 0.68, 0.63]) * (0.85 + 0.3 * _fractal(13, (32, 64, 128)))[..., None]
    cover = np.clip(d + 0.5, 0.0, 1.0)[..., None]  # anti-aliased joint edge
    return _to8(mortar * (1.0 - cover) + col * cover)


def height() -> np.ndarray:
    d, _ = _bricks()
    face = 0.82 + 0.10 * _fractal(17, (8, 16, 32))          # gentle bumps on the faces
    mortar = 0.08 + 0.06 * _fractal(19, (32, 64))
    h = mortar + (face - mortar) * _smoothstep(0.0, BEVEL, d)
    return _to8(_blur3(_blur3(h)))


def normal_from_height(h8: np.ndarray, scale: float = NORMAL_SCALE) -> np.ndarray:
    """The normal map of a uint8 (h, w) height map (see the module docstring); uint8 RGBA."""
    h = h8.astype(np.float64) / 255.0
    dx = (np.roll(h, -1, 1) - np.roll(h, 1, 1)) / 2.0   # h[y, x+1] - h[y, x-1]
    dy = (np.roll(h, -1, 0) - np.roll(h, 1, 0)) / 2.0   # h[y+1, x] - h[y-1, x]: +v, down
    n = np.stack([-scale * dx, -scale * dy, np.ones_like(h)], axis=-1)
    n /= np.sqrt((n * n).sum(axis=-1, keepdims=True))
    out = np.empty(h8.shape + (4,), np.uint8)
    out[..., :3] = _to8(n * 0.5 + 0.5)
    out[..., 3] = h8
    return out


def terrain() -> np.ndarray:
    grass = np.array([0.28, 0.46, 0.14])
    earth = np.array([0.47, 0.35, 0.21])
    m = _smoothstep(0.42, 0.58, _fractal(23, (4, 8, 16)))[..., None]
    col = grass * (1.0 - m) + earth * m
    grain = _fractal(29, (32, 64, 128))[..., None]
    speck = _noise(31, 128)[..., None]
    col = col * (0.7 + 0.6 * grain) * (0.9 + 0.2 * speck)
    return _to8(col)


def road() -> np.ndarray:
    x, y = _grid()
    centre, slope = _periodic_spline([118.0, 150.0, 164.0, 120.0, 92.0, 100.0], y / SIZE)
    slope = slope / SIZE                       # dx/dy in texels per texel
    dist = np.abs(x - centre) / np.sqrt(1.0 + slope * slope)   # ~ perpendicular distance
    half_width = 20.0
    asphalt = 0.24 + 0.10 * _fractal(37, (32, 64, 128))
    rgb = np.repeat(asphalt[..., None], 3, axis=2) * np.array([1.0, 1.0, 1.04])
    edge_line = (np.clip(dist - (half_width - 4.5) + 0.5, 0, 1) * np.clip((half_width - 2.5) - dist + 0.5, 0, 1))
    dash = ((np.floor(y / 16.0) % 2) == 0) * np.clip(1.5 - dist + 0.5, 0, 1)
    paint = np.clip(edge_line + dash, 0.0, 1.0)[..., None]
    rgb = rgb * (1.0 - paint) + np.array([0.92, 0.92, 0.88]) * paint
    alpha = np.clip(half_width - dist + 0.5, 0.0, 1.0)
    return np.concatenate([_to8(rgb), _to8(alpha)[..., None]], axis=2)


def mask() -> np.ndarray:
    x, y = _grid()
    cx, cy, radius = 150.0, 84.0, 40.0
    dx, dy = x - cx, y - cy
    r = np.sqrt(dx * dx + dy * dy)
    wobble = 14.0 * (_fractal(41, (4, 8, 16)) - 0.5) * 2.0
    inside = (radius + wobble) - r           # > 0 inside, roughly in texels
    alpha = 0.8 * np.clip(inside + 0.5, 0.0, 1.0)
    stripe = np.clip(np.abs(((x + y) % 16.0) - 8.0) - 3.5, 0.0, 1.0)[..., None]  # 1-texel AA
    red, dark = np.array([0.85, 0.10, 0.08]), np.array([0.20, 0.04, 0.03])
    rgb = red * stripe + dark * (1.0 - stripe)
    return np.concatenate([_to8(rgb), _to8(alpha)[..., None]], axis=2)


def build() -> dict[str, np.ndarray]:
    """Every asset as a uint8 array, by file name."""
    h = height()
    return {
        "checker.png": checker(),
        "brick.png": brick(),
        "height.png": h,
        "normal.png": normal_from_height(h),
        "terrain.png": terrain(),
        "road.png": road(),
        "mask.png": mask(),
    }


def write_png(path: str, arr: np.ndarray) -> None:
    from PIL import Image
    Image.fromarray(np.ascontiguousarray(arr)).save(path, format="PNG", optimize=False, compress_level=9)


def generate(out_dir: str = DEFAULT_OUT) -> list[str]:
    """Write every asset into out_dir (created if needed); returns the paths written."""
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for name, arr in build().items():
        path = os.path.join(out_dir, name)
        write_png(path, arr)
        paths.append(path)
    return paths


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) > 1 or (argv and argv[0].startswith("-")):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    for p in generate(argv[0] if argv else DEFAULT_OUT):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
