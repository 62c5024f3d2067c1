"""Built-in meshes and the OBJ loader of the runtime.

Takes: a built-in mesh name and its options (`builtin`), a Wavefront .obj path (`load_obj`), or
either one as a string (`get_mesh`, FX Composer's mesh names and paths).  Gives: a `Mesh`, whose
per-vertex positions, normals, texcoords, tangents, binormals (and colors) are float32 and whose
triangles are uint32 (M, 3), all C-contiguous; `Mesh.attribute` looks an array up by the HLSL
vertex-input semantic that reads it.  Bad input of any kind raises `MeshError` (never another
exception type) with the message ready to print.  numpy only.

Conventions (the runtime and the shaders rely on them):
* D3D left-handed coordinates: x right, y up, z away from the viewer (the default camera sits at
  negative z looking toward +z).
* Winding: for every triangle (a, b, c), dot(cross(b - a, c - a), outward normal) > 0, which is
  clockwise on screen under a left-handed view: D3D's front faces, what the runtime culls by.
* Texture coordinates are D3D's: (0, 0) is the top-left of the image, v grows down the image.
* Tangent = normalised dP/du, binormal = normalised dP/dv, both Gram-Schmidt orthogonalised
  against the normal (the binormal also against the tangent, its sign kept toward +dP/dv): the
  DirectX normal-map convention, n = T*x + B*y + N*z with green pointing down the image.  On
  the built-ins the frame is unmirrored: N = cross(T, B).
* Every attribute is finite everywhere and every normal, tangent and binormal has unit length;
  where the derivative vanishes (poles) the analytic limit is used, where there is none (an OBJ
  with degenerate texcoords) any unit vector perpendicular to the normal.
* Built-ins are white (colors all 1); OBJ meshes have colors None.

Built-ins (`BUILTIN`; options by keyword, names case-insensitive):
* sphere(segments=64, rings=32, radius=1.0): u = longitude in [0, 1], 0 at the back (+z) and 0.5
  facing the viewer (-z), seam vertices duplicated so u is continuous; v = 0 at the north pole
  (+y) to 1 at the south pole.  Each pole is a row of segments + 1 coincident vertices, each
  with the tangent of its own longitude; the zero-area triangles there are left out (so one
  vertex of each pole row is used by no triangle).
* torus(major=0.7, minor=0.3, segments=64, sides=32): axis y, u around the major circle (as the
  sphere's longitude), v around the tube starting on the outer equator and going down first.
* plane(size=2.0, divisions=1): the xz plane at y = 0 facing +y, u along +x, v along -z (the
  edge nearest the default camera is the bottom of the image).
* quad(): FX Composer's full-screen quad for Draw=Buffer, in clip space: (-1, 1, 0) top-left,
  (1, 1, 0), (-1, -1, 0), (1, -1, 0); uv (0, 0) top-left to (1, 1) bottom-right; normal
  (0, 0, -1) facing the viewer, tangent (1, 0, 0), binormal (0, -1, 0).
* cube(size=2.0): 24 vertices, flat face normals, each face with uv 0..1 seen unmirrored from
  outside (the top face's bottom edge toward -z, the bottom face's toward +z).
* teapot(subdivisions=8): the Utah teapot, Newell's 32 bicubic Bezier patches (public-domain
  data) evaluated on a subdivisions x subdivisions grid each (at least 6: coarser grids fold
  the triangles of the spout's sharp lip over against its normals), height on y, spout toward
  +x, centred (bounding box) and scaled so that it just fits in the unit sphere.  Texcoords per
  part: the parts of revolution have u around the axis (as the sphere) and v down the profile
  in six equal bands (knob, lid, rim, upper body, lower body, bottom); handle and spout have u
  around the tube and v along it.  The triangles that collapse at the two poles (knob, bottom)
  are left out; the lid, the rim and the spout's mouth leave the gaps the original has.

OBJ (`load_obj`): `v`, `vt`, `vn` and `f` (triangles, quads and larger polygons, split as fans;
corners `v`, `v/vt`, `v//vn`, `v/vt/vn`; negative indices count back from the latest element
defined above, positive ones may point forward) are read; `o`, `g`, `s`, `usemtl`, `mtllib`,
any other statement and `#` comments are ignored; a `\\` at the end of a line continues the
statement; blank lines and CRLF are fine.  OBJ is right-handed with texcoord (0, 0) at the
bottom-left of the image, so on loading z is negated (positions and normals), every face's
winding is reversed (a mirror turns the winding over) and v becomes 1 - v.  Vertices are
shared per distinct (v, vt, vn) index triple, in order of first use.  Missing normals (and
zero-length ones) become smooth area-weighted normals of the faces around the position (any
unit vector where those have no area); missing texcoords are (0, 0).  Tangents: Lengyel's per-triangle dP/du and dP/dv,
each weighted by the triangle's texcoord area (so triangles with nearly no uv area cannot blow
up), summed per vertex and orthogonalised; mirrored uv gives a binormal toward -cross(N, T).
Errors are `path(line,col): message` (bad numbers: not decimal, nan, inf or beyond float32; bad
or out-of-range indices; faces with fewer than 3 corners), `path: message` for the file as a
whole (no faces, cannot read).  Limits: files over 200 MB and meshes over 20 million vertices
are refused.
"""

from __future__ import annotations

import inspect
import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

MAX_FILE_BYTES = 200 * 1000 * 1000
MAX_VERTICES = 20_000_000


class MeshError(Exception):
    """Bad mesh input: the message is ready to print (`path(line,col): message` for OBJ)."""


# --------------------------------------------------------------------------------------------
# The mesh


_SEMANTIC_FIELDS = {
    "POSITION": "positions",
    "NORMAL": "normals",
    "TEXCOORD": "texcoords",
    "TANGENT": "tangents",
    "BINORMAL": "binormals",
    "COLOR": "colors",
}
_SEMANTIC = re.compile(r"([A-Z_]+?)(\d*)")


@dataclass(eq=False)  # arrays do not compare to a bool: identity is the only sane equality
class Mesh:
    name: str
    positions: np.ndarray  # (N, 3) float32
    normals: np.ndarray  # (N, 3) float32, unit length
    texcoords: np.ndarray  # (N, 2) float32, D3D (0, 0) top-left
    tangents: np.ndarray  # (N, 3) float32, unit, orthogonal to the normal
    binormals: np.ndarray  # (N, 3) float32, unit, orthogonal to normal and tangent
    indices: np.ndarray  # (M, 3) uint32 triangles, front faces by the winding rule
    colors: np.ndarray | None = None  # (N, 4) float32 or None (white when asked for)

    def __post_init__(self):
        # The runtime uploads these buffers as they are: pin the dtype, shape and layout here.
        def floats(array, width):
            return np.ascontiguousarray(np.asarray(array, dtype=np.float32).reshape(-1, width))

        self.positions = floats(self.positions, 3)
        self.normals = floats(self.normals, 3)
        self.texcoords = floats(self.texcoords, 2)
        self.tangents = floats(self.tangents, 3)
        self.binormals = floats(self.binormals, 3)
        if self.colors is not None:
            self.colors = floats(self.colors, 4)
        self.indices = np.ascontiguousarray(np.asarray(self.indices, dtype=np.uint32).reshape(-1, 3))

    def attribute(self, semantic: str) -> np.ndarray | None:
        """The array an HLSL vertex input with this semantic reads, case-insensitive, index 0
        implied: POSITION/POSITION0 -> positions, NORMAL -> normals, TEXCOORD/TEXCOORD0 ->
        texcoords, TANGENT -> tangents, BINORMAL -> binormals, COLOR/COLOR0 -> colors (white if
        the mesh has none).  Anything else (TEXCOORD1, BLENDWEIGHT ...) -> None."""
        match = _SEMANTIC.fullmatch(semantic.strip().upper())
        if match is None or (match.group(2) and int(match.group(2)) != 0):
            return None
        field = _SEMANTIC_FIELDS.get(match.group(1))
        if field is None:
            return None
        if field == "colors" and self.colors is None:
            return np.ones((self.vertex_count, 4), dtype=np.float32)
        return getattr(self, field)

    @property
    def vertex_count(self) -> int:
        return int(self.positions.shape[0])

    @property
    def triangle_count(self) -> int:
        return int(self.indices.shape[0])

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(min xyz, max xyz) of the positions; zeros for a mesh without vertices."""
        if self.vertex_count == 0:
            return np.zeros(3, np.float32), np.zeros(3, np.float32)
        return self.positions.min(axis=0), self.positions.max(axis=0)


# --------------------------------------------------------------------------------------------
# Shared geometry helpers (float64 inside, float32 only in the Mesh)


def _dot(a, b):
    return np.einsum("ij,ij->i", a, b)


def _any_perpendicular(n):
    """A unit vector perpendicular to each (unit) row of n: crossed with its least-aligned axis."""
    axis = np.eye(3)[np.argmin(np.abs(n), axis=1)]
    p = np.cross(n, axis)
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def _normalized(v, fallback, reference=None):
    """Rows of v scaled to unit length; rows too short (relative to `reference`, the length of
    what v was projected from) take the unit rows of `fallback` instead."""
    length = np.linalg.norm(v, axis=1)
    floor = 1e-30 if reference is None else np.maximum(1e-6 * reference, 1e-30)
    ok = length > floor
    out = np.array(fallback, dtype=np.float64, copy=True)
    out[ok] = v[ok] / length[ok, None]
    return out


def _tangent_frame(normals, du, dv):
    """Unit tangents and binormals from raw dP/du, dP/dv and unit normals (all (N, 3) float64).

    The tangent is dP/du made orthogonal to the normal (any perpendicular if nothing is left);
    the binormal is then fixed up to its sign, cross(N, T), and takes the sign of dP/dv: the
    Gram-Schmidt result without its round-off, and unit even where dP/dv is degenerate."""
    t = du - normals * _dot(normals, du)[:, None]
    t = _normalized(t, _any_perpendicular(normals), np.linalg.norm(du, axis=1))
    b = np.cross(normals, t)
    b *= np.where(_dot(b, dv) < 0.0, -1.0, 1.0)[:, None]
    return t, b


def _grid_triangles(columns, rows, base=0):
    """Two triangles per cell of a (rows + 1) x (columns + 1) vertex grid stored row by row (u
    along a row, v down the columns): (a, b, c) and (c, b, d) with b one step in u and c one
    step in v, front faces wherever cross(dP/du, dP/dv) points outward."""
    i = np.arange(columns)
    j = np.arange(rows)
    a = (j[:, None] * (columns + 1) + i[None, :]).ravel() + base
    b, c = a + 1, a + columns + 1
    d = c + 1
    return np.stack([np.stack([a, b, c], 1), np.stack([c, b, d], 1)], 1).reshape(-1, 3)


def _drop_degenerate(positions, triangles):
    """Leaves out zero-area triangles (those collapsed onto a pole)."""
    p = positions[triangles]
    area2 = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    extent = float(np.ptp(positions, axis=0).max()) if len(positions) else 0.0
    return triangles[area2 > 1e-14 * extent * extent]


def _built(name, positions, normals, texcoords, du, dv, triangles):
    normals = _normalized(normals, np.tile([0.0, 1.0, 0.0], (len(normals), 1)))
    tangents, binormals = _tangent_frame(normals, du, dv)
    return Mesh(
        name, positions, normals, texcoords, tangents, binormals, triangles, colors=np.ones((len(positions), 4))
    )


# --------------------------------------------------------------------------------------------
# Built-in meshes


def _integer(mesh, option, value, least):
    try:
        ok = not isinstance(value, bool) and float(value) == int(value) and int(value) >= least
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok:
        raise MeshError(f"{mesh}: option {option} must be an integer >= {least}, not {value!r}")
    return int(value)


def _length(mesh, option, value):
    try:
        x = float(value)
        ok = not isinstance(value, bool) and math.isfinite(x) and x > 0.0
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok:
        raise MeshError(f"{mesh}: option {option} must be a positive number, not {value!r}")
    return x


def _check_size(mesh, count):
    if count > MAX_VERTICES:
        raise MeshError(f"{mesh}: {count} vertices is over the limit of {MAX_VERTICES}")


def _angles(count):
    """cos and sin of 2*pi*k/count for k = 0..count, the last equal to the first so seam
    vertices coincide exactly."""
    a = np.linspace(0.0, 2.0 * np.pi, count + 1)
    c, s = np.cos(a), np.sin(a)
    c[-1], s[-1] = c[0], s[0]
    return c, s


def _sphere(segments=64, rings=32, radius=1.0):
    segments = _integer("sphere", "segments", segments, 3)
    rings = _integer("sphere", "rings", rings, 2)
    radius = _length("sphere", "radius", radius)
    _check_size("sphere", (segments + 1) * (rings + 1))
    u, v = np.meshgrid(np.linspace(0, 1, segments + 1), np.linspace(0, 1, rings + 1))
    cp, sp = (np.broadcast_to(x, u.shape) for x in _angles(segments))
    theta = np.pi * v
    ct, st = np.cos(theta), np.sin(theta)
    ct[0], st[0], ct[-1], st[-1] = 1.0, 0.0, -1.0, 0.0  # exact poles: their rows coincide
    # Longitude phi = 2 pi u with the point (-sin phi, ., cos phi): u = 0.5 faces the viewer
    # and dP/du points right (+x) there, so the texture reads unmirrored from outside.
    normals = np.stack([-st * sp, ct, st * cp], -1).reshape(-1, 3)
    du = np.stack([-cp, np.zeros_like(cp), -sp], -1).reshape(-1, 3)  # the limit at the poles too
    dv = np.stack([-ct * sp, -st, ct * cp], -1).reshape(-1, 3)  # d(normal)/d(theta)
    positions = radius * normals
    texcoords = np.stack([u, v], -1).reshape(-1, 2)
    triangles = _drop_degenerate(positions, _grid_triangles(segments, rings))
    return _built("sphere", positions, normals, texcoords, du, dv, triangles)


def _torus(major=0.7, minor=0.3, segments=64, sides=32):
    major = _length("torus", "major", major)
    minor = _length("torus", "minor", minor)
    segments = _integer("torus", "segments", segments, 3)
    sides = _integer("torus", "sides", sides, 3)
    if minor >= major:
        raise MeshError(f"torus: minor ({minor}) must be smaller than major ({major})")
    _check_size("torus", (segments + 1) * (sides + 1))
    u, v = np.meshgrid(np.linspace(0, 1, segments + 1), np.linspace(0, 1, sides + 1))
    cp, sp = (np.broadcast_to(x, u.shape) for x in _angles(segments))
    ct, st = (np.broadcast_to(x[:, None], u.shape) for x in _angles(sides))
    zero = np.zeros_like(cp)
    radial = np.stack([-sp, zero, cp], -1)  # the major circle, as the sphere's u
    up = np.array([0.0, 1.0, 0.0])
    # Around the tube: the outer equator first, then down (-y): keeps N = cross(T, B).
    normals = ct[..., None] * radial - st[..., None] * up
    positions = major * radial + minor * normals
    du = np.stack([-cp, zero, -sp], -1)
    dv = -st[..., None] * radial - ct[..., None] * up
    texcoords = np.stack([u, v], -1)
    triangles = _grid_triangles(segments, sides)
    return _built(
        "torus",
        positions.reshape(-1, 3),
        normals.reshape(-1, 3),
        texcoords.reshape(-1, 2),
        du.reshape(-1, 3),
        dv.reshape(-1, 3),
        triangles,
    )


def _plane(size=2.0, divisions=1):
    size = _length("plane", "size", size)
    divisions = _integer("plane", "divisions", divisions, 1)
    _check_size("plane", (divisions + 1) ** 2)
    u, v = np.meshgrid(np.linspace(0, 1, divisions + 1), np.linspace(0, 1, divisions + 1))
    half = size / 2.0
    # u along +x, v along -z: cross(+x, -z) = +y, the side that faces up.
    positions = np.stack([size * u - half, np.zeros_like(u), half - size * v], -1).reshape(-1, 3)
    n = len(positions)
    return _built(
        "plane",
        positions,
        np.tile([0.0, 1.0, 0.0], (n, 1)),
        np.stack([u, v], -1).reshape(-1, 2),
        np.tile([1.0, 0.0, 0.0], (n, 1)),
        np.tile([0.0, 0.0, -1.0], (n, 1)),
        _grid_triangles(divisions, divisions),
    )


def _quad():
    positions = [(-1, 1, 0), (1, 1, 0), (-1, -1, 0), (1, -1, 0)]
    texcoords = [(0, 0), (1, 0), (0, 1), (1, 1)]
    # cross(b - a, c - a) is (0, 0, -4) for both: toward the viewer, like the normal.
    triangles = [(0, 1, 2), (2, 1, 3)]
    return _built(
        "quad",
        np.array(positions, float),
        np.tile([0.0, 0.0, -1.0], (4, 1)),
        np.array(texcoords, float),
        np.tile([1.0, 0.0, 0.0], (4, 1)),
        np.tile([0.0, -1.0, 0.0], (4, 1)),
        triangles,
    )


# Cube faces as (normal, dP/du, dP/dv), each with normal = cross(du, dv): seen from outside every
# face's texture is unmirrored, v running down the sides.
_CUBE_FACES = (
    ((0, 0, -1), (1, 0, 0), (0, -1, 0)),  # front, toward the viewer
    ((0, 0, 1), (-1, 0, 0), (0, -1, 0)),  # back
    ((1, 0, 0), (0, 0, 1), (0, -1, 0)),  # right
    ((-1, 0, 0), (0, 0, -1), (0, -1, 0)),  # left
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)),  # top
    ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
)  # bottom


def _cube(size=2.0):
    half = _length("cube", "size", size) / 2.0
    corners = np.array([(0, 0), (1, 0), (0, 1), (1, 1)], float)  # (u, v), as the quad
    positions, normals, texcoords, du, dv, triangles = [], [], [], [], [], []
    for face, (n, t, b) in enumerate(_CUBE_FACES):
        n, t, b = (np.array(x, float) for x in (n, t, b))
        for u, v in corners:
            positions.append(half * (n + (2 * u - 1) * t + (2 * v - 1) * b))
        normals += [n] * 4
        du += [t] * 4
        dv += [b] * 4
        texcoords.append(corners)
        first = 4 * face
        triangles += [(first, first + 1, first + 2), (first + 2, first + 1, first + 3)]
    return _built(
        "cube", np.array(positions), np.array(normals), np.concatenate(texcoords), np.array(du), np.array(dv), triangles
    )


# The Utah teapot: Newell's patch data (public domain), z up as in his table, rewritten compactly.
# 24 of the 32 patches are parts of revolution: each profile is a cubic Bezier curve of
# (radius, height) running down the outside of the part (so the outward normal is (-dh, dr));
# it sweeps four quarter turns, each quarter circle a cubic arc whose handles are 0.56 x radius
# (Newell's table has 0.45 for the 0.8 ring of the knob).
_TEAPOT_PROFILES = (
    ((0.0, 3.15), (0.8, 3.15), (0.0, 2.85), (0.2, 2.7)),  # knob
    ((0.2, 2.7), (0.4, 2.55), (1.3, 2.55), (1.3, 2.4)),  # lid
    ((1.4, 2.4), (1.3375, 2.53125), (1.4375, 2.53125), (1.5, 2.4)),  # rim, inside to outside
    ((1.5, 2.4), (1.75, 1.875), (2.0, 1.35), (2.0, 0.9)),  # upper body
    ((2.0, 0.9), (2.0, 0.45), (1.5, 0.225), (1.5, 0.15)),  # lower body
    ((1.5, 0.15), (1.5, 0.075), (1.425, 0.0), (0.0, 0.0)),  # bottom, to the centre
)
_CIRCLE_HANDLE = {0.8: 0.45}
# The other 8 are the handle and the spout, two rows of two patches each, mirror images across
# the y = 0 plane.  Each control row of the y <= 0 half runs across the tube: (xa, 0, za),
# (xa, -w, za), (xb, -w, zb), (xb, 0, zb), written (xa, za, xb, zb, w); rows 0-3 are the first
# patch, rows 3-6 the second.
_TEAPOT_HANDLE = (
    (-1.6, 2.025, -1.5, 2.25, 0.3),
    (-2.3, 2.025, -2.5, 2.25, 0.3),
    (-2.7, 2.025, -3.0, 2.25, 0.3),
    (-2.7, 1.8, -3.0, 1.8, 0.3),
    (-2.7, 1.575, -3.0, 1.35, 0.3),
    (-2.5, 1.125, -2.65, 0.9375, 0.3),
    (-2.0, 0.9, -1.9, 0.6, 0.3),
)
_TEAPOT_SPOUT = (
    (1.7, 1.425, 1.7, 0.6, 0.66),
    (2.6, 1.425, 3.1, 0.825, 0.66),
    (2.3, 2.1, 2.4, 2.025, 0.25),
    (2.7, 2.4, 3.3, 2.4, 0.25),
    (2.8, 2.475, 3.525, 2.49375, 0.25),
    (2.9, 2.475, 3.45, 2.5125, 0.15),
    (2.8, 2.4, 3.2, 2.4, 0.15),
)


def _teapot_patches():
    """(control points (4 rows along v, 4 columns along u, xyz with y up), u0, du, v0, dv) for
    the 32 patches, each oriented so that cross(dP/du, dP/dv) points outward."""
    # Directions at quarter turns in the xz plane, by the sphere's longitude: (-sin, cos).
    quarter = [np.array(d, float) for d in ((0, 1), (-1, 0), (0, -1), (1, 0))]
    for band, profile in enumerate(_TEAPOT_PROFILES):
        for q in range(4):
            e0, e1 = quarter[q], quarter[(q + 1) % 4]  # e1 is also the direction of turning at e0
            rows = []
            for r, h in profile:
                c = _CIRCLE_HANDLE.get(r, 0.56 * r)
                ring = (r * e0, r * e0 + c * e1, r * e1 + c * e0, r * e1)
                rows.append([(x, h, z) for x, z in ring])
            yield np.array(rows), q / 4, 1 / 4, band / 6, 1 / 6
    for table in (_TEAPOT_HANDLE, _TEAPOT_SPOUT):
        for row in range(2):
            half = []
            for xa, za, xb, zb, w in table[3 * row : 3 * row + 4]:
                half.append([(xa, 0.0, za), (xa, -w, za), (xb, -w, zb), (xb, 0.0, zb)])
            half = np.array(half)
            # Newell (x, y, z) -> ours (x, z, -y), a rotation, so orientation is kept; across
            # the tube the y <= 0 half already faces away from the y = 0 plane.
            ours = half[..., [0, 2, 1]] * (1.0, 1.0, -1.0)
            yield ours, 0.0, 0.5, row / 2, 0.5
            # The mirror image, columns reversed to keep it facing out; u carries on around.
            yield ours[:, ::-1] * (1.0, 1.0, -1.0), 0.5, 0.5, row / 2, 0.5


def _bernstein(t):
    t = np.asarray(t, float)[:, None]
    s = 1.0 - t
    value = np.hstack([s**3, 3 * s * s * t, 3 * s * t * t, t**3])
    slope = np.hstack([-3 * s * s, 3 * s * s - 6 * s * t, 6 * s * t - 3 * t * t, 3 * t * t])
    return value, slope


def _bezier_grid(control, params):
    """P, dP/ds, dP/dt of a bicubic patch on params x params, shaped (rows t, columns s, 3)."""
    value, slope = _bernstein(params)
    p = np.einsum("ri,cj,ijk->rck", value, value, control)
    ps = np.einsum("ri,cj,ijk->rck", value, slope, control)
    pt = np.einsum("ri,cj,ijk->rck", slope, value, control)
    normal = np.linalg.norm(np.cross(ps, pt), axis=-1)
    bad = normal <= 1e-9 * normal.max()
    if bad.any():
        # At a pole (a row of coincident control points) dP/ds vanishes: take the limit from
        # just inside the patch, which gives the pole's normal and its longitude's tangent.
        value, slope = _bernstein(np.clip(params, 1e-4, 1.0 - 1e-4))
        ps[bad] = np.einsum("ri,cj,ijk->rck", value, slope, control)[bad]
        pt[bad] = np.einsum("ri,cj,ijk->rck", slope, value, control)[bad]
    return p, ps, pt


def _teapot(subdivisions=8):
    # Fewer than 6 rows fold the triangles of the spout's lip over against its normals.
    n = _integer("teapot", "subdivisions", subdivisions, 6)
    _check_size("teapot", 32 * (n + 1) ** 2)
    params = np.linspace(0.0, 1.0, n + 1)
    parts = {key: [] for key in ("p", "n", "uv", "du", "dv", "tri")}
    base = 0
    for control, u0, du, v0, dv in _teapot_patches():
        p, ps, pt = _bezier_grid(control, params)
        u, v = np.meshgrid(u0 + du * params, v0 + dv * params)
        parts["p"].append(p.reshape(-1, 3))
        parts["n"].append(np.cross(ps, pt).reshape(-1, 3))
        parts["du"].append(ps.reshape(-1, 3))
        parts["dv"].append(pt.reshape(-1, 3))
        parts["uv"].append(np.stack([u, v], -1).reshape(-1, 2))
        parts["tri"].append(_grid_triangles(n, n, base))
        base += (n + 1) ** 2
    positions = np.concatenate(parts["p"])
    low, high = positions.min(axis=0), positions.max(axis=0)
    positions = positions - (low + high) / 2.0
    positions /= np.linalg.norm(positions, axis=1).max()
    triangles = _drop_degenerate(positions, np.concatenate(parts["tri"]))
    return _built(
        "teapot",
        positions,
        np.concatenate(parts["n"]),
        np.concatenate(parts["uv"]),
        np.concatenate(parts["du"]),
        np.concatenate(parts["dv"]),
        triangles,
    )


_BUILDERS: dict[str, Callable[..., Mesh]] = {
    "sphere": _sphere,
    "torus": _torus,
    "plane": _plane,
    "quad": _quad,
    "cube": _cube,
    "teapot": _teapot,
}
BUILTIN = tuple(_BUILDERS)


def builtin(name: str, **options) -> Mesh:
    """The built-in mesh `name` (case-insensitive) built with `options` (see the module doc)."""
    key = name.strip().lower() if isinstance(name, str) else ""
    builder = _BUILDERS.get(key)
    if builder is None:
        raise MeshError(f"unknown built-in mesh {name!r} (the built-ins are {', '.join(BUILTIN)})")
    known = inspect.signature(builder).parameters
    unknown = sorted(set(options) - set(known))
    if unknown:
        allowed = ", ".join(known) or "none"
        raise MeshError(f"{key}: unknown option {', '.join(unknown)} (its options: {allowed})")
    return builder(**options)


# --------------------------------------------------------------------------------------------
# OBJ


def _at(path, lines, start, token, field=0):
    """`path(line,col)` of the token-th token of the statement starting on line `start` (at its
    field-th '/'-separated field): the statement is split again, only on the error path."""
    for number in range(start, len(lines) + 1):
        line = lines[number - 1]
        cut = line.find("#")
        spans = list(re.finditer(r"\S+", line[:cut] if cut >= 0 else line))
        continued = bool(spans) and spans[-1].group().endswith("\\")
        if continued and spans[-1].group() == "\\":
            spans.pop()
        if token < len(spans):
            word = spans[token].group()
            offset = sum(len(part) + 1 for part in word.split("/")[:field])
            return f"{path}({number},{spans[token].start() + 1 + offset})"
        token -= len(spans)
        if not continued:
            break
    return f"{path}({start},1)"


_FLOAT32_MAX = float(np.finfo(np.float32).max)
_ELEMENTS = (("face", "vertices"), ("texcoord", "texcoords"), ("normal", "normals"))
_NUMBER_COUNTS = {"v": (3, 7), "vt": (1, 3), "vn": (3, 3)}  # v may carry w or a colour


def load_obj(path: str) -> Mesh:
    """A Wavefront OBJ file as a Mesh in our conventions (see the module doc)."""
    if not isinstance(path, (str, os.PathLike)):  # an int would be read as a descriptor
        raise MeshError(f"{path!r}: cannot read: not a path")
    path = os.fspath(path)
    try:
        size = os.path.getsize(path)
        if size > MAX_FILE_BYTES:
            raise MeshError(f"{path}: {size} bytes is over the limit of 200 MB")
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise MeshError(f"{path}: cannot read: {e.strerror or e}") from None
    if len(data) > MAX_FILE_BYTES:
        raise MeshError(f"{path}: over the limit of 200 MB")
    name = os.path.splitext(os.path.basename(path))[0] or "obj"
    return _parse_obj(data.decode("utf-8", errors="replace"), path, name)


def _parse_obj(text, path, name):
    lines = text.split("\n")
    underscores = "_" in text  # float() and int() take '1_0': only then look for it per word
    positions, texcoords, normals = [], [], []
    faces = []  # per face "v/vt/vn ...": 1-based, 0 where absent
    sizes, starts = [], []  # corners and first line per face
    pending, start = [], 1
    for number, line in enumerate(lines + [""], 1):  # the extra line ends a last '\\'
        cut = line.find("#")
        words = (line[:cut] if cut >= 0 else line).split()
        if words and words[-1].endswith("\\"):  # continued on the next line
            if not pending:
                start = number
            words[-1] = words[-1][:-1]
            pending += [word for word in words if word]
            continue
        if pending:
            words, pending = pending + words, []
        else:
            start = number
        if not words:
            continue
        keyword = words[0]
        if keyword in _NUMBER_COUNTS:
            values = _numbers(words, underscores, path, lines, start)
            least, most = _NUMBER_COUNTS[keyword]
            if not least <= len(values) <= most:
                wanted = f"{least}" if least == most else f"{least} to {most}"
                raise MeshError(f"{_at(path, lines, start, 0)}: '{keyword}' takes {wanted} numbers, not {len(values)}")
            if keyword == "v":
                positions.append(values[:3])
                if len(positions) > MAX_VERTICES:
                    raise MeshError(f"{_at(path, lines, start, 0)}: more than {MAX_VERTICES} vertices")
            elif keyword == "vt":
                texcoords.append((values + [0.0])[:2])
            else:
                normals.append(values)
        elif keyword == "f":
            corners = words[1:]
            if len(corners) < 3:
                raise MeshError(f"{_at(path, lines, start, 0)}: a face needs at least 3 vertices, not {len(corners)}")
            text = _face_fast(corners)
            if text is None:  # relative indices, or an error: corner by corner
                counts = (len(positions), len(texcoords), len(normals))
                text = " ".join(
                    "/".join(map(str, _face_corner(word, counts, path, lines, start, k)))
                    for k, word in enumerate(corners, 1)
                )
            faces.append(text)
            sizes.append(len(corners))
            starts.append(start)
        # o, g, s, usemtl, mtllib and anything else: not geometry we use.
    if not sizes:
        raise MeshError(f"{path}: no faces")
    # All the indices in one C call; the text holds unsigned decimal integers only.
    corners = np.fromstring(" ".join(faces).replace("/", " "), dtype=np.int64, sep=" ")
    corners = corners.reshape(-1, 3) - 1  # absent: -1
    # Positive indices may point forward, so they are checked against the whole file's counts.
    for field, count in enumerate((len(positions), len(texcoords), len(normals))):
        bad = np.flatnonzero(corners[:, field] >= count)
        if bad.size:
            corner = int(bad[0])
            face = int(np.searchsorted(np.cumsum(sizes), corner, side="right"))
            k = corner - (sum(sizes[:face])) + 1
            what, plural = _ELEMENTS[field]
            raise MeshError(
                f"{_at(path, lines, starts[face], k, field)}: bad {what} index "
                f"{corners[corner, field] + 1} (the file has {count} {plural})"
            )
    return _obj_mesh(
        path,
        name,
        np.array(positions, float).reshape(-1, 3),
        np.array(texcoords, float).reshape(-1, 2),
        np.array(normals, float).reshape(-1, 3),
        corners,
        _fans(np.array(sizes)),
    )


def _numbers(words, underscores, path, lines, start):
    """The numbers after a v / vt / vn keyword: MeshError at the first that is not a decimal
    finite in float32.  The check per word runs only when the quick one is in doubt."""
    try:
        values = list(map(float, words[1:]))
        # A nan or inf makes the sum nan or inf (min and max would let a nan through).
        if not values or (
            math.isfinite(sum(values))
            and max(map(abs, values)) <= _FLOAT32_MAX
            and not (underscores and any("_" in w for w in words))
        ):
            return values
    except ValueError:
        pass
    for k, word in enumerate(words[1:], 1):
        try:
            x = float(word)
        except ValueError:
            x = math.nan
        if "_" in word or not math.isfinite(x):
            raise MeshError(f"{_at(path, lines, start, k)}: bad number '{word}'")
        if abs(x) > _FLOAT32_MAX:  # would be inf in the float32 vertex buffer
            raise MeshError(f"{_at(path, lines, start, k)}: bad number '{word}' (beyond float32)")
    return [float(word) for word in words[1:]]


# A face all of whose corners have the first one's form, as (pattern of the whole face, rewrite
# to "v/vt/vn ..." with 0 where absent), by that form: v, v/vt, v//vn, v/vt/vn.  The pattern
# takes only positive indices that fit in int64.
_INDEX = r"0*[1-9][0-9]{0,17}"
_FACE_FORMS = {
    form: (re.compile(rf"{corner}(?: {corner})*".replace("N", _INDEX)), rewrite)
    for form, corner, rewrite in (
        (0, "N", lambda s: s.replace(" ", "/0/0 ") + "/0/0"),
        (1, "N/N", lambda s: s.replace(" ", "/0 ") + "/0"),
        ("//", "N//N", lambda s: s.replace("//", "/0/")),
        (2, "N/N/N", lambda s: s),
    )
}


def _face_fast(corners):
    """The face's corners as "v/vt/vn ..." (1-based, 0 where absent) when they all have the
    first corner's form and positive indices, else None.  A few C calls per face instead of a
    loop per corner: this is most of an OBJ's time."""
    first = corners[0]
    form = _FACE_FORMS.get("//" if "//" in first else first.count("/"))
    if form is None:
        return None
    joined = " ".join(corners)
    return form[1](joined) if form[0].fullmatch(joined) else None


def _face_corner(word, counts, path, lines, start, k):
    """(v, vt, vn) of one face corner, 1-based (0 where absent), relative indices resolved
    against the counts so far; MeshError for anything else."""
    parts = word.split("/")
    if len(parts) > 3 or not parts[0]:
        raise MeshError(f"{_at(path, lines, start, k)}: bad face vertex '{word}' (expected v, v/vt, v//vn or v/vt/vn)")
    out = [0, 0, 0]
    for field, text in enumerate(parts):
        if not text:
            continue  # 'v//vn' (and a stray trailing '/')
        what, plural = _ELEMENTS[field]
        try:
            index = int(text) if "_" not in text else None
        except ValueError:
            index = None
        problem = None
        if index is None:
            problem = f"bad {what} index '{text}'"
        elif abs(index) >= 1 << 62:  # no file has that many, and it must fit in int64
            problem = f"bad {what} index {index} (too large)"
        elif index == 0:
            problem = f"bad {what} index 0 (OBJ indices start at 1)"
        elif index < -counts[field]:  # relative: -1 is the latest one defined above
            problem = f"bad {what} index {index} (only {counts[field]} {plural} come before it)"
        if problem:
            raise MeshError(f"{_at(path, lines, start, k, field)}: {problem}")
        out[field] = counts[field] + 1 + index if index < 0 else index
    return out


def _fans(sizes):
    """Corner triples of the faces (sizes: corners per face, corners numbered in file order)
    split as fans (0, i, i + 1), written (0, i + 1, i): the z mirror turns the winding over."""
    first = np.cumsum(sizes) - sizes
    per_face = sizes - 2
    face = np.repeat(np.arange(len(sizes)), per_face)
    i = np.arange(per_face.sum()) - np.repeat(np.cumsum(per_face) - per_face, per_face) + 1
    base = first[face]
    return np.stack([base, base + i + 1, base + i], 1)


def _accumulate(index, values, count):
    """Sums rows of values into `count` bins by index."""
    return np.stack([np.bincount(index, values[:, k], minlength=count) for k in range(values.shape[1])], 1)


def _obj_mesh(path, name, positions, texcoords, normals, corners, corner_triangles):
    # One vertex per distinct (v, vt, vn), numbered in order of first use.
    keys, first, inverse = np.unique(corners, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    keys = keys[order]
    triangles = rank[inverse.reshape(-1)][corner_triangles]
    if len(keys) > MAX_VERTICES:
        raise MeshError(f"{path}: {len(keys)} vertices is over the limit of {MAX_VERTICES}")

    mirror = np.array([1.0, 1.0, -1.0])  # right-handed OBJ -> left-handed D3D
    p = positions[keys[:, 0]] * mirror
    uv = np.zeros((len(keys), 2))
    has_uv = keys[:, 1] >= 0
    # OBJ's v grows up the image, D3D's down.
    uv[has_uv] = texcoords[keys[has_uv, 1]] * (1.0, -1.0) + (0.0, 1.0)

    # Smooth normals per OBJ position (so uv seams do not crease), area-weighted by the
    # unnormalised face normal, for the vertices whose file normal is missing or zero.
    tri_p = p[triangles]
    face = np.cross(tri_p[:, 1] - tri_p[:, 0], tri_p[:, 2] - tri_p[:, 0])
    owner = keys[:, 0][triangles]
    smooth = _accumulate(owner.reshape(-1), np.repeat(face, 3, axis=0), len(positions))[keys[:, 0]]
    n = np.zeros((len(keys), 3))
    has_n = keys[:, 2] >= 0
    n[has_n] = normals[keys[has_n, 2]] * mirror
    given = np.linalg.norm(n, axis=1) > 1e-12
    n[~given] = smooth[~given]
    n = _normalized(n, np.tile([0.0, 1.0, 0.0], (len(keys), 1)))

    # Lengyel: e1 = s1 Pu + t1 Pv, e2 = s2 Pu + t2 Pv solved for Pu, Pv, times |det| (no divide).
    tri_uv = uv[triangles]
    e1, e2 = tri_p[:, 1] - tri_p[:, 0], tri_p[:, 2] - tri_p[:, 0]
    s1, t1 = (tri_uv[:, 1] - tri_uv[:, 0]).T
    s2, t2 = (tri_uv[:, 2] - tri_uv[:, 0]).T
    sign = np.sign(s1 * t2 - s2 * t1)[:, None]  # 0 for a triangle without uv area
    du = (t2[:, None] * e1 - t1[:, None] * e2) * sign
    dv = (s1[:, None] * e2 - s2[:, None] * e1) * sign
    flat = triangles.reshape(-1)
    du = _accumulate(flat, np.repeat(du, 3, axis=0), len(keys))
    dv = _accumulate(flat, np.repeat(dv, 3, axis=0), len(keys))
    t, b = _tangent_frame(n, du, dv)
    return Mesh(name, p, n, uv, t, b, triangles, colors=None)


def get_mesh(spec: str, base_dir: str | None = None) -> Mesh:
    """A built-in by name (case-insensitive), or an .obj file by path (relative to base_dir
    when given and the path is relative)."""
    key = spec.strip() if isinstance(spec, str) else ""
    if key.lower() in BUILTIN:
        return builtin(key)
    if key.lower().endswith(".obj"):
        path = key if base_dir is None or os.path.isabs(key) else os.path.join(base_dir, key)
        return load_obj(path)
    raise MeshError(f"unknown mesh {spec!r}: expected one of {', '.join(BUILTIN)} or a path to an .obj file")
