"""D3DXFillTextureTX / D3DXFillVolumeTextureTX / D3DXFillCubeTextureTX on the CPU.

Takes: an `fxc.effect.model.TextureShader` (the effect model's record of `texture T < string function
= "f"; ... >`) and the current parameter values.  Gives: the texture's mip levels as float64
RGBA arrays (row 0 at the top; 2D (h, w, 4), volume (d, h, w, 4), cube (6, s, s, 4) in D3D face
order +X -X +Y -Y +Z -Z), stored as the texture's format holds them (`store_levels`).

What D3DX does, and so this module (D3DXFillTexture, which the TX variants call with the
compiled shader as the callback):
* every mip level is evaluated at its own texel centres (not box-filtered from level 0); level
  i is max(1, w >> i) x max(1, h >> i) (x max(1, d >> i));
* 2D: Pos = ((x + 0.5) / w, (y + 0.5) / h), PSize = (1 / w, 1 / h); volume adds
  z = (z + 0.5) / d and 1 / d;
* cube: Pos is the un-normalised direction through the texel centre on the face of the cube
  [-1, 1]^3, with D3D's face orientation (u = (x + 0.5) / s * 2 - 1, v likewise):
  +X (1, -v, -u), -X (-1, -v, u), +Y (u, 1, v), -Y (u, -1, -v), +Z (u, -v, 1), -Z (-u, -v, -1);
  PSize is 2 / s on the two axes that vary over the face and 0 on the fixed one;
* the inputs reach the function as 4-component registers padded with 0; the result is written
  in the texture's format: UNORM formats clamp to [0, 1] and round to nearest (D3DX's
  `v * (2^bits - 1) + 0.5` truncated; NaN gives 0), float formats round to half / float.

The function runs on fxc's reference backend (`fxc.back.reference.TextureShaderReference`),
vectorised with one lane per texel, in D3DX's float32 arithmetic (every value rounded to
float32 as it is made, as its tx_1_0 / preshader virtual machine keeps its registers; the
inputs are float32 too): `(int)(0.57 * 100)` is 57 as on D3DX (float64 gives 56).  What can
still differ from D3DX: intrinsics (sin, exp, pow ...) are float64 results rounded once, where
D3DX has its own approximations, so a texel can differ by 1/255 where its value lies that close
to a rounding step; `noise` is fxc's Perlin noise, not D3DX's table (see `perlin_noise`).
"""

from __future__ import annotations

import numpy as np

CHUNK = 1 << 18  # texels evaluated at once (bounds the evaluator's memory: ~2 MB per scalar)


def level_sizes(ts) -> list[tuple[int, int, int]]:
    """(w, h, d) of each level filled."""
    w, h, d = ts.width, ts.height, ts.depth
    return [(max(1, w >> i), max(1, h >> i), max(1, d >> i)) for i in range(ts.levels)]


def _centres(n: int) -> np.ndarray:
    return (np.arange(n, dtype=np.float64) + 0.5) / n


def texel_inputs(kind: str, w: int, h: int, d: int = 1):
    """(Pos, PSize) for every texel of one level, (N, 3) each, lanes in memory order: 2D
    y-major (row 0 first), volume z, y, x, cube face, y, x."""
    if kind == "2d":
        y, x = np.meshgrid(_centres(h), _centres(w), indexing="ij")
        pos = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
        size = np.broadcast_to([1.0 / w, 1.0 / h, 0.0], pos.shape)
        return pos, np.array(size)
    if kind == "3d":
        z, y, x = np.meshgrid(_centres(d), _centres(h), _centres(w), indexing="ij")
        pos = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
        return pos, np.array(np.broadcast_to([1.0 / w, 1.0 / h, 1.0 / d], pos.shape))
    s = w
    v, u = np.meshgrid(_centres(s) * 2 - 1, _centres(s) * 2 - 1, indexing="ij")
    u, v = u.ravel(), v.ravel()
    one = np.ones_like(u)
    faces = [(one, -v, -u), (-one, -v, u), (u, one, v), (u, -one, -v), (u, -v, one), (-u, -v, -one)]
    pos = np.concatenate([np.stack(f, axis=1) for f in faces])
    g = 2.0 / s
    sizes = [(0, g, g), (0, g, g), (g, 0, g), (g, 0, g), (g, g, 0), (g, g, 0)]
    size = np.concatenate([np.broadcast_to(np.array(z, np.float64), (u.size, 3)) for z in sizes])
    return pos, size


def evaluate(ref, kind: str, w: int, h: int, d: int, uniforms: dict) -> np.ndarray:
    """One level of a texture shader (`ref`: a TextureShaderReference): float64 RGBA shaped
    (h, w, 4), (d, h, w, 4) or (6, w, w, 4)."""
    pos, size = texel_inputs(kind, w, h, d)
    n = pos.shape[0]
    out = np.empty((n, 4))
    for a in range(0, n, CHUNK):
        b = min(n, a + CHUNK)
        out[a:b] = ref.run(pos[a:b], size[a:b], uniforms)
    shape = {"2d": (h, w), "3d": (d, h, w), "cube": (6, w, w)}[kind]
    return out.reshape(shape + (4,))


def fill(ref, ts, uniforms: dict, kind: str | None = None) -> list[np.ndarray]:
    """Every level of texture shader `ts` (float64, not yet stored in a format).  `kind` "2d"
    for a volume shader read through a 2D sampler fills the first slice (z = 0.5 / depth)."""
    kind = kind or ts.kind
    levels = []
    for w, h, d in level_sizes(ts):
        if kind == "2d" and ts.kind == "3d":
            levels.append(_volume_slice(ref, w, h, d, uniforms))
        else:
            levels.append(evaluate(ref, kind, w, h, d, uniforms))
    return levels


def _volume_slice(ref, w, h, d, uniforms) -> np.ndarray:
    pos, size = texel_inputs("2d", w, h)
    pos[:, 2], size[:, 2] = 0.5 / d, 1.0 / d
    out = np.concatenate(
        [ref.run(pos[a : a + CHUNK], size[a : a + CHUNK], uniforms) for a in range(0, pos.shape[0], CHUNK)]
    )
    return out.reshape(h, w, 4)


def store_levels(levels: list, fmt) -> list[np.ndarray]:
    """The levels as a texture of `fmt` (a `formats.TargetFormat`) holds them, float64: UNORM
    clamps and rounds to its codes the D3DX way, half / float round; missing channels read as
    the format's constants (formats.TargetFormat.swizzle)."""
    out = []
    for v in levels:
        v = np.asarray(v, np.float64)
        if fmt.dtype in ("f1", "nu1", "nu2"):
            top = 255.0 if fmt.dtype != "nu2" else 65535.0
            v = np.floor(np.clip(np.nan_to_num(v, nan=0.0), 0.0, 1.0) * top + 0.5) / top
        elif fmt.dtype == "f2":
            with np.errstate(over="ignore"):
                v = v.astype(np.float16).astype(np.float64)
        else:
            v = v.astype(np.float32).astype(np.float64)
        if not (fmt.components == 4 and fmt.swizzle == "RGBA"):
            w = np.zeros_like(v)
            for i, ch in enumerate(fmt.swizzle):
                if ch in "RGBA" and "RGBA".index(ch) < fmt.components:
                    w[..., i] = v[..., "RGBA".index(ch)]
                elif ch == "1":
                    w[..., i] = 1.0
            v = w
        out.append(v)
    return out
