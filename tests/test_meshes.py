"""fxc.runtime.meshes: the built-in meshes' conventions and the OBJ loader (numpy only, fast)."""
from __future__ import annotations

import os
import random

import numpy as np
import pytest

from fxc.runtime import meshes as M
from fxc.runtime.meshes import BUILTIN, Mesh, MeshError, builtin, get_mesh, load_obj

UNIT_TOL = 1e-5
ORTHO_TOL = 1e-4

# Every builtin with its defaults, and the coarsest / odd options they accept.
VARIANTS = [(name, {}) for name in BUILTIN] + [
    ("sphere", {"segments": 3, "rings": 2}), ("sphere", {"segments": 7, "rings": 5, "radius": 2.5}),
    ("torus", {"segments": 3, "sides": 3}), ("torus", {"major": 2.0, "minor": 0.5, "segments": 9, "sides": 5}),
    ("plane", {"size": 3.0, "divisions": 4}), ("cube", {"size": 0.5}), ("teapot", {"subdivisions": 6}),
    ("teapot", {"subdivisions": 7})]
VARIANT_IDS = [f"{name}-{'-'.join(f'{k}{v}' for k, v in opts.items()) or 'default'}" for name, opts in VARIANTS]


def corners(mesh):
    """Float64 triangle corner positions (M, 3, 3) and their unnormalised face normals."""
    p = mesh.positions.astype(np.float64)[mesh.indices.astype(np.int64)]
    return p, np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])


def triangle_uv_derivatives(mesh):
    """Per triangle dP/du, dP/dv from positions and texcoords, and the uv determinant."""
    p, _ = corners(mesh)
    uv = mesh.texcoords.astype(np.float64)[mesh.indices.astype(np.int64)]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    s1, t1 = (uv[:, 1] - uv[:, 0]).T
    s2, t2 = (uv[:, 2] - uv[:, 0]).T
    det = s1 * t2 - s2 * t1
    safe = np.where(det == 0, 1.0, det)[:, None]
    return (t2[:, None] * e1 - t1[:, None] * e2) / safe, (s1[:, None] * e2 - s2[:, None] * e1) / safe, det


def unit_rows(a):
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def check_frame(mesh):
    """Finite, unit, orthogonal normal/tangent/binormal on every vertex."""
    for array in (mesh.positions, mesh.normals, mesh.texcoords, mesh.tangents, mesh.binormals):
        assert np.isfinite(array).all()
    n, t, b = (a.astype(np.float64) for a in (mesh.normals, mesh.tangents, mesh.binormals))
    for a in (n, t, b):
        assert np.abs(np.linalg.norm(a, axis=1) - 1.0).max() < UNIT_TOL
    assert np.abs((n * t).sum(1)).max() < ORTHO_TOL
    assert np.abs((n * b).sum(1)).max() < ORTHO_TOL
    assert np.abs((t * b).sum(1)).max() < ORTHO_TOL


def check_layout(mesh):
    n = mesh.vertex_count
    for array, width in ((mesh.positions, 3), (mesh.normals, 3), (mesh.texcoords, 2),
                         (mesh.tangents, 3), (mesh.binormals, 3)):
        assert array.shape == (n, width) and array.dtype == np.float32 and array.flags.c_contiguous
    assert mesh.indices.dtype == np.uint32 and mesh.indices.ndim == 2 and mesh.indices.shape[1] == 3
    assert mesh.indices.flags.c_contiguous
    assert mesh.triangle_count == len(mesh.indices) > 0
    assert int(mesh.indices.max()) < n


def check_winding(mesh):
    """dot(cross(b - a, c - a), n) > 0 for each of the triangle's three vertex normals."""
    _, face = corners(mesh)
    vertex_normals = mesh.normals.astype(np.float64)[mesh.indices.astype(np.int64)]
    assert (np.einsum("tk,tvk->tv", face, vertex_normals) > 0).all()


# --------------------------------------------------------------------------------------------
# Every built-in


@pytest.mark.parametrize("name,options", VARIANTS, ids=VARIANT_IDS)
def test_builtin_layout_frame_and_winding(name, options):
    mesh = builtin(name, **options)
    assert mesh.name == name
    check_layout(mesh)
    check_frame(mesh)
    check_winding(mesh)
    assert mesh.colors is not None and mesh.colors.shape == (mesh.vertex_count, 4)
    assert (mesh.colors == 1.0).all() and mesh.colors.dtype == np.float32
    assert mesh.texcoords.min() >= 0.0 and mesh.texcoords.max() <= 1.0


@pytest.mark.parametrize("name,options", VARIANTS, ids=VARIANT_IDS)
def test_builtin_frames_are_unmirrored(name, options):
    # N = cross(T, B) on every built-in: textures read the right way round from outside.
    mesh = builtin(name, **options)
    handed = (np.cross(mesh.tangents, mesh.binormals) * mesh.normals).sum(1)
    assert handed.min() > 1 - 1e-4


@pytest.mark.parametrize("name,options", VARIANTS, ids=VARIANT_IDS)
def test_builtin_has_no_degenerate_triangles(name, options):
    # The zero-area triangles at the poles of the sphere and the teapot (knob and bottom) are
    # left out when building, so none is left anywhere.
    mesh = builtin(name, **options)
    p, face = corners(mesh)
    area = 0.5 * np.linalg.norm(face, axis=1)
    extent = float(np.ptp(mesh.positions, axis=0).max())
    assert area.min() > 1e-9 * extent * extent
    idx = mesh.indices
    assert (idx[:, 0] != idx[:, 1]).all() and (idx[:, 1] != idx[:, 2]).all() and (idx[:, 0] != idx[:, 2]).all()


@pytest.mark.parametrize("name", BUILTIN)
def test_tangent_and_binormal_follow_the_texcoords(name):
    # The vertex tangent agrees with the finite difference of position along u (per triangle,
    # from its corners' positions and uv, made orthogonal to the vertex normal); the binormal
    # is the one along v made orthogonal to normal and tangent, so only its sign is free.
    mesh = builtin(name)
    du, dv, det = triangle_uv_derivatives(mesh)
    assert (np.abs(det) > 1e-12).all()     # every built-in triangle has uv area
    index = mesh.indices.astype(np.int64)
    n, t, b = (a.astype(np.float64)[index] for a in (mesh.normals, mesh.tangents, mesh.binormals))

    def flattened(raw, basis):
        out = np.broadcast_to(raw[:, None, :], n.shape).copy()
        for axis in basis:
            out -= axis * np.einsum("tvk,tvk->tv", out, axis)[..., None]
        return unit_rows(out)

    along_u = np.einsum("tvk,tvk->tv", flattened(du, [n]), t)
    assert along_u.min() > 0.85 and along_u.mean() > 0.99   # the teapot's spout lip is the worst
    along_v = np.einsum("tvk,tvk->tv", flattened(dv, [n, t]), b)
    assert along_v.min() > 0.99


@pytest.mark.parametrize("name,options,least", [
    ("sphere", {}, 0.99), ("torus", {}, 0.99), ("plane", {}, 1 - 1e-6), ("quad", {}, 1 - 1e-6),
    ("cube", {}, 1 - 1e-6),
    # The spout's lip turns over within a few rows of its patch: coarse triangles lean far
    # from the analytic normals there, less so as the grid gets finer.
    ("teapot", {}, 0.2), ("teapot", {"subdivisions": 32}, 0.9)])
def test_vertex_normals_agree_with_faces(name, options, least):
    mesh = builtin(name, **options)
    _, face = corners(mesh)
    vertex_normals = mesh.normals.astype(np.float64)[mesh.indices.astype(np.int64)]
    agree = np.einsum("tk,tvk->tv", unit_rows(face), vertex_normals)
    assert agree.min() > least
    assert agree.mean() > 0.99 if options or name != "teapot" else agree.mean() > 0.95


def test_builtin_names_and_errors():
    assert BUILTIN == ("sphere", "torus", "plane", "quad", "cube", "teapot")
    assert builtin("SpHeRe").name == "sphere"
    assert builtin(" Teapot ").name == "teapot"
    with pytest.raises(MeshError) as e:
        builtin("donut")
    for name in BUILTIN:
        assert name in str(e.value)
    bad = [("sphere", {"segments": 2}), ("sphere", {"rings": 1}), ("sphere", {"radius": -1}),
           ("sphere", {"radius": float("nan")}), ("sphere", {"segments": 3.5}),
           ("sphere", {"segments": True}), ("sphere", {"segments": "many"}),
           ("torus", {"minor": 0.7, "major": 0.7}), ("torus", {"sides": 2}),
           ("plane", {"divisions": 0}), ("plane", {"size": 0}), ("cube", {"size": float("inf")}),
           ("teapot", {"subdivisions": 5}), ("sphere", {"segment": 8}), ("quad", {"size": 1}),
           ("sphere", {"segments": 100000, "rings": 100000})]
    for name, options in bad:
        with pytest.raises(MeshError):
            builtin(name, **options)
    assert builtin("sphere", segments=8.0, rings=4).vertex_count == 9 * 5


# --------------------------------------------------------------------------------------------
# Each built-in's own geometry


def test_sphere_geometry_and_uv():
    segments, rings, radius = 16, 8, 2.5
    mesh = builtin("sphere", segments=segments, rings=rings, radius=radius)
    p, n, uv, t = (a.astype(np.float64) for a in (mesh.positions, mesh.normals, mesh.texcoords, mesh.tangents))
    assert mesh.vertex_count == (segments + 1) * (rings + 1)
    # Two triangles per cell but one at each pole cell: those would have zero area.
    assert mesh.triangle_count == 2 * segments * rings - 2 * segments
    assert np.allclose(n, p / radius, atol=1e-6)
    assert np.allclose(np.linalg.norm(p, axis=1), radius, atol=1e-5)
    u, v = uv[:, 0], uv[:, 1]
    assert np.allclose(p[:, 1], radius * np.cos(np.pi * v), atol=1e-5)
    phi = 2 * np.pi * u
    assert np.allclose(p[:, 0], -radius * np.sin(np.pi * v) * np.sin(phi), atol=1e-5)
    assert np.allclose(p[:, 2], radius * np.sin(np.pi * v) * np.cos(phi), atol=1e-5)
    # Poles: a row of segments + 1 coincident vertices each, north at v = 0.
    north, south = v == 0, v == 1
    assert north.sum() == south.sum() == segments + 1
    assert np.allclose(p[north], [0, radius, 0]) and np.allclose(p[south], [0, -radius, 0])
    assert np.allclose(n[north], [0, 1, 0]) and np.allclose(n[south], [0, -1, 0])
    # The tangent is the longitude direction everywhere, the pole limit included.
    assert np.allclose(t, np.stack([-np.cos(phi), np.zeros_like(phi), -np.sin(phi)], 1), atol=1e-5)
    # The seam is duplicated: u = 0 and u = 1 at the same points.
    assert np.array_equal(p[u == 0], p[u == 1])
    # u = 0.5 on the equator faces the viewer (-z), with u growing toward +x, v toward -y.
    front = np.flatnonzero((u == 0.5) & (v == 0.5))[0]
    assert np.allclose(p[front], [0, 0, -radius], atol=1e-6)
    assert np.allclose(mesh.tangents[front], [1, 0, 0], atol=1e-6)
    assert np.allclose(mesh.binormals[front], [0, -1, 0], atol=1e-6)


def test_sphere_tangent_matches_neighbour_difference():
    segments, rings = 32, 16
    mesh = builtin("sphere", segments=segments, rings=rings)
    grid = mesh.positions.astype(np.float64).reshape(rings + 1, segments + 1, 3)
    t = mesh.tangents.reshape(rings + 1, segments + 1, 3)
    b = mesh.binormals.reshape(rings + 1, segments + 1, 3)
    du = unit_rows(grid[1:-1, 2:] - grid[1:-1, :-2])       # central differences along u
    assert (np.einsum("ijk,ijk->ij", du, t[1:-1, 1:-1]) > 0.99).all()
    dv = unit_rows(grid[2:, :] - grid[:-2, :])             # and along v
    assert (np.einsum("ijk,ijk->ij", dv, b[1:-1]) > 0.99).all()


def test_torus_geometry():
    major, minor = 0.7, 0.3
    mesh = builtin("torus")
    p, n = mesh.positions.astype(np.float64), mesh.normals.astype(np.float64)
    ring = major * unit_rows(p * [1, 0, 1])          # nearest point of the major circle
    assert np.allclose(n, (p - ring) / minor, atol=1e-5)
    assert np.allclose(np.linalg.norm(p - ring, axis=1), minor, atol=1e-5)
    lo, hi = mesh.bounds()
    assert np.allclose(lo, [-1, -minor, -1], atol=1e-6) and np.allclose(hi, [1, minor, 1], atol=1e-6)
    # Tangent: around the y axis (horizontal, perpendicular to the radius).
    t = mesh.tangents.astype(np.float64)
    assert np.abs(t[:, 1]).max() < 1e-6 and np.abs((t * ring).sum(1)).max() < 1e-5
    u, v = mesh.texcoords[:, 0], mesh.texcoords[:, 1]
    # u = 0.5, v = 0: the outer equator point facing the viewer.
    front = np.flatnonzero((u == 0.5) & (v == 0))[0]
    assert np.allclose(p[front], [0, 0, -(major + minor)], atol=1e-6)
    assert mesh.vertex_count == 65 * 33 and mesh.triangle_count == 2 * 64 * 32


def test_plane_geometry():
    mesh = builtin("plane", size=3.0, divisions=4)
    p, uv = mesh.positions.astype(np.float64), mesh.texcoords.astype(np.float64)
    assert mesh.vertex_count == 25 and mesh.triangle_count == 32
    assert (p[:, 1] == 0).all()
    assert np.allclose(mesh.normals, [0, 1, 0]) and np.allclose(mesh.tangents, [1, 0, 0])
    assert np.allclose(mesh.binormals, [0, 0, -1])
    assert np.allclose(uv[:, 0], (p[:, 0] + 1.5) / 3.0) and np.allclose(uv[:, 1], (1.5 - p[:, 2]) / 3.0)
    lo, hi = mesh.bounds()
    assert np.allclose(lo, [-1.5, 0, -1.5]) and np.allclose(hi, [1.5, 0, 1.5])


def test_quad_is_fx_composers_full_screen_quad():
    mesh = builtin("quad")
    assert np.array_equal(mesh.positions, [[-1, 1, 0], [1, 1, 0], [-1, -1, 0], [1, -1, 0]])
    assert np.array_equal(mesh.texcoords, [[0, 0], [1, 0], [0, 1], [1, 1]])
    assert np.array_equal(mesh.normals, np.tile([0, 0, -1], (4, 1)))
    assert np.array_equal(mesh.tangents, np.tile([1, 0, 0], (4, 1)))
    assert np.array_equal(mesh.binormals, np.tile([0, -1, 0], (4, 1)))
    assert mesh.vertex_count == 4 and mesh.triangle_count == 2
    _, face = corners(mesh)
    assert (face[:, 2] < 0).all()     # toward the viewer, clockwise on screen


def test_cube_geometry():
    mesh = builtin("cube", size=3.0)
    assert mesh.vertex_count == 24 and mesh.triangle_count == 12
    p, n = mesh.positions.astype(np.float64), mesh.normals.astype(np.float64)
    axes = {tuple(row) for row in n.astype(int)}
    assert axes == {(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)}
    assert np.allclose((p * n).sum(1), 1.5)      # each vertex on its face's plane
    assert np.allclose(np.abs(p), 1.5)
    for face in range(6):
        quad = slice(4 * face, 4 * face + 4)
        assert (n[quad] == n[4 * face]).all()           # flat
        assert {tuple(x) for x in mesh.texcoords[quad]} == {(0, 0), (1, 0), (0, 1), (1, 1)}
    # The front face reads like the quad: uv (0, 0) at its top-left seen from the camera.
    front = np.flatnonzero((n == [0, 0, -1]).all(1))
    top_left = front[np.lexsort((-p[front, 1], p[front, 0]))[0]]
    assert np.array_equal(mesh.texcoords[top_left], [0, 0])


def test_teapot_geometry():
    mesh = builtin("teapot", subdivisions=6)
    assert mesh.vertex_count == 32 * 7 * 7
    # 32 patches x 36 cells x 2, less one triangle per cell at the knob's and bottom's poles.
    assert mesh.triangle_count == 32 * 36 * 2 - 2 * 4 * 6
    p = mesh.positions.astype(np.float64)
    assert abs(np.linalg.norm(p, axis=1).max() - 1.0) < 1e-5   # just fits in the unit sphere
    lo, hi = mesh.bounds()
    assert np.allclose(lo, -hi, atol=1e-5)                       # centred
    assert hi[0] > hi[1] and hi[0] > hi[2]                        # spout to handle along x
    # Mirror symmetric across z = 0 (Newell's y = 0).
    ours = {tuple(np.round(x, 4)) for x in p}
    assert {(x, y, -z if z else z) for x, y, z in ours} == ours
    # Outward: the signed volume is positive, the knob's top faces up, the bottom down.
    tri, _ = corners(mesh)
    assert np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6 > 0.5
    top = p[:, 1] == p[:, 1].max()
    bottom = p[:, 1] == p[:, 1].min()
    assert np.allclose(mesh.normals[top], [0, 1, 0], atol=1e-4)
    assert top.sum() == 4 * 7 and np.ptp(p[top], axis=0).max() == 0   # the knob's pole rows
    assert p[top][0, 2] == 0
    assert (mesh.normals[bottom][:, 1] < -0.99).all()
    # The spout (the +x end) rises above the body: its tip is higher than the handle's side.
    assert p[np.argmax(p[:, 0]), 1] > p[np.argmin(p[:, 0]), 1]


def test_mesh_attribute_by_semantic():
    mesh = builtin("sphere", segments=4, rings=3)
    assert mesh.attribute("POSITION") is mesh.positions
    assert mesh.attribute("position0") is mesh.positions
    assert mesh.attribute("Normal") is mesh.normals
    assert mesh.attribute("TEXCOORD") is mesh.texcoords
    assert mesh.attribute("texcoord0") is mesh.texcoords
    assert mesh.attribute("TANGENT0") is mesh.tangents
    assert mesh.attribute("binormal") is mesh.binormals
    assert mesh.attribute("COLOR0") is mesh.colors
    for other in ("TEXCOORD1", "COLOR1", "BLENDWEIGHT", "BLENDINDICES", "PSIZE", "SV_Position", "", "0"):
        assert mesh.attribute(other) is None
    assert mesh.vertex_count == 5 * 4
    assert mesh.triangle_count == len(mesh.indices)


def test_mesh_coerces_arrays():
    mesh = Mesh("m", [[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 1]] * 3, [[0, 0]] * 3,
                [[1, 0, 0]] * 3, [[0, 1, 0]] * 3, [0, 1, 2])
    assert mesh.positions.dtype == np.float32 and mesh.indices.dtype == np.uint32
    assert mesh.indices.shape == (1, 3) and mesh.colors is None
    white = mesh.attribute("COLOR")
    assert white.shape == (3, 4) and (white == 1).all() and white.dtype == np.float32
    lo, hi = mesh.bounds()
    assert np.array_equal(lo, [0, 0, 0]) and np.array_equal(hi, [1, 1, 0])


# --------------------------------------------------------------------------------------------
# OBJ


def write(tmp_path, text, name="m.obj", newline="\n"):
    path = tmp_path / name
    path.write_bytes(text.replace("\n", newline).encode())
    return str(path)


# A quad at z = 0.5, counter-clockwise seen from +z (OBJ's front), image bottom-left at vt (0, 0).
QUAD_OBJ = """\
# a quad
mtllib quad.mtl
o Quad
v -1 -1 0.5
v 1 -1 0.5
v 1 1 0.5
v -1 1 0.5
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
g front
usemtl red
s 1
f 1/1/1 2/2/1 3/3/1 4/4/1
"""


def test_obj_quad_becomes_the_d3d_quad(tmp_path):
    mesh = load_obj(write(tmp_path, QUAD_OBJ))
    check_layout(mesh)
    check_frame(mesh)
    check_winding(mesh)
    assert mesh.name == "m" and mesh.colors is None
    assert mesh.vertex_count == 4 and mesh.triangle_count == 2
    p = mesh.positions
    assert np.allclose(p[:, 2], -0.5)                   # z negated
    assert np.allclose(mesh.normals, [0, 0, -1])        # facing the viewer now
    _, face = corners(mesh)
    assert (face[:, 2] < 0).all()                       # reversed winding keeps it a front face
    # v flipped: the top-left corner (-1, 1) has uv (0, 0), bottom-right (1, -1) has (1, 1).
    top_left = np.flatnonzero((p[:, 0] == -1) & (p[:, 1] == 1))[0]
    bottom_right = np.flatnonzero((p[:, 0] == 1) & (p[:, 1] == -1))[0]
    assert np.array_equal(mesh.texcoords[top_left], [0, 0])
    assert np.array_equal(mesh.texcoords[bottom_right], [1, 1])
    # The same frame as the built-in full-screen quad.
    assert np.allclose(mesh.tangents, [1, 0, 0], atol=1e-6)
    assert np.allclose(mesh.binormals, [0, -1, 0], atol=1e-6)
    assert np.allclose(mesh.attribute("COLOR"), 1)


def test_obj_without_texcoords_and_normals(tmp_path):
    mesh = load_obj(write(tmp_path, "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n"))
    check_frame(mesh)
    check_winding(mesh)
    assert np.allclose(mesh.normals, [0, 0, -1])        # computed from the faces
    assert (mesh.texcoords == 0).all()


def test_obj_normals_only_and_negative_indices(tmp_path):
    body = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\n"
    a = load_obj(write(tmp_path, body + "f 1//1 2//1 3//1 4//1\n", "a.obj"))
    b = load_obj(write(tmp_path, body + "f -4//-1 -3//-1 -2//-1 -1//-1\n", "b.obj"))
    for array in ("positions", "normals", "texcoords", "tangents", "binormals", "indices"):
        assert np.array_equal(getattr(a, array), getattr(b, array))
    # Relative indices count back from where the face is, not from the end of the file.
    c = load_obj(write(tmp_path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\nv 5 6 5\n"
                                 "f -3 -2 -1\n", "c.obj"))
    assert c.vertex_count == 6
    assert set(c.indices[0]) == {0, 1, 2} and set(c.indices[1]) == {3, 4, 5}


def test_obj_ngon_is_a_fan(tmp_path):
    angles = np.linspace(0, 2 * np.pi, 7)[:-1]
    text = "".join(f"v {np.cos(a):.6f} {np.sin(a):.6f} 0\n" for a in angles) + "f 1 2 3 4 5 6\n"
    mesh = load_obj(write(tmp_path, text))
    assert mesh.triangle_count == 4 and mesh.vertex_count == 6
    assert (mesh.indices[:, 0] == mesh.indices[0, 0]).all()     # a fan around the first corner
    check_winding(mesh)
    _, face = corners(mesh)
    assert (face[:, 2] < 0).all()
    assert np.isclose(0.5 * np.linalg.norm(face, axis=1).sum(), 1.5 * np.sqrt(3) * 1.0, atol=1e-4)


CUBE_OBJ = """\
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 4/2 3/3 2/4
f 5/1 6/2 7/3 8/4
f 1/1 2/2 6/3 5/4
f 2/1 3/2 7/3 6/4
f 3/1 4/2 8/3 7/4
f 4/1 1/2 5/3 8/4
"""


def test_obj_cube_handedness_and_deduplication(tmp_path):
    # Counter-clockwise seen from outside in OBJ's right-handed space: outward after loading.
    mesh = load_obj(write(tmp_path, CUBE_OBJ))
    check_frame(mesh)
    check_winding(mesh)
    tri, face = corners(mesh)
    assert ((face * tri.mean(1)).sum(1) > 0).all()              # every face points outward
    assert np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6 == pytest.approx(8)
    # Shared per distinct (v, vt) pair.
    pairs = {w for line in CUBE_OBJ.splitlines() if line.startswith("f ") for w in line.split()[1:]}
    assert mesh.vertex_count == len(pairs)
    # Smooth normals shared across the uv seams: per position, the sum of its triangles'
    # cross products (area-weighted), so every copy of a corner has the same normal.
    key = [tuple(x) for x in mesh.positions]
    expected = {k: np.zeros(3) for k in key}
    for triangle, f in zip(mesh.indices, face):
        for v in triangle:
            expected[key[v]] += f
    assert np.allclose(mesh.normals, unit_rows(np.array([expected[k] for k in key])), atol=1e-6)
    assert (np.einsum("ij,ij->i", mesh.normals, unit_rows(mesh.positions)) > 0.8).all()
    # Without vt the eight corners are shared.
    plain = load_obj(write(tmp_path, "\n".join(
        " ".join(w.split("/")[0] for w in line.split()) if line.startswith("f ") else line
        for line in CUBE_OBJ.splitlines()), "plain.obj"))
    assert plain.vertex_count == 8 and plain.triangle_count == 12


def test_obj_vertices_split_by_normal_index(tmp_path):
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//1 3//1\nf 3//2 2//2 4//2\n"
    mesh = load_obj(write(tmp_path, text))
    assert mesh.vertex_count == 6       # 2 and 3 appear with two normal indices each
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 3//1 2//1 4//1\n"
    mesh = load_obj(write(tmp_path, text, "b.obj"))
    assert mesh.vertex_count == 4
    # Numbered in order of first use.
    assert np.allclose(mesh.positions, [[0, 0, 0], [0, 1, 0], [1, 0, 0], [1, 1, 0]]) or \
        np.allclose(mesh.positions, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    assert np.array_equal(mesh.positions[0], [0, 0, 0])


def test_obj_mirrored_uv(tmp_path):
    # u runs right to left: the tangent points to -x and the frame is mirrored (B = -cross(N, T)).
    text = QUAD_OBJ.replace("vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1", "vt 1 0\nvt 0 0\nvt 0 1\nvt 1 1")
    mesh = load_obj(write(tmp_path, text))
    check_frame(mesh)
    assert np.allclose(mesh.tangents, [-1, 0, 0], atol=1e-6)
    assert np.allclose(mesh.binormals, [0, -1, 0], atol=1e-6)
    assert ((np.cross(mesh.tangents, mesh.binormals) * mesh.normals).sum(1) < 0).all()


def test_obj_uv_mirrored_across_a_shared_edge(tmp_path):
    # Two quads sharing the middle column with uv mirrored across it: the dP/du sums of the
    # middle vertices cancel, and they still get a unit tangent perpendicular to the normal.
    text = ("v -1 -1 0\nv 0 -1 0\nv 1 -1 0\nv -1 1 0\nv 0 1 0\nv 1 1 0\n"
            "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
            "f 1/1 2/2 5/4 4/3\nf 3/1 6/3 5/4 2/2\n")
    mesh = load_obj(write(tmp_path, text))
    check_frame(mesh)
    check_winding(mesh)


@pytest.mark.parametrize("texcoords", ["vt 0 0\nvt 0 0\nvt 0 0\nvt 0 0\n",
                                       "vt 0.5 0.5\nvt 0.5 0.5\nvt 0.5 0.5\nvt 0.5 0.5\n",
                                       "vt 0 0\nvt 1 1\nvt 2 2\nvt 3 3\n",
                                       "vt 0.3 0.3\nvt 0.3 0.3\nvt 0.3 0.30000001\nvt 0.3 0.3\n"])
def test_obj_degenerate_uv_gives_a_finite_frame(tmp_path, texcoords):
    text = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n" + texcoords + "f 1/1 2/2 3/3 4/4\n"
    mesh = load_obj(write(tmp_path, text))
    check_frame(mesh)
    check_winding(mesh)


def test_obj_zero_normals_and_zero_area(tmp_path):
    # A zero file normal is recomputed from the faces; a vertex only in a zero-area face still
    # gets a unit normal and frame.
    text = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv 5 5 5\nvn 0 0 0\nf 1//1 2//1 3//1\nf 4 4 4\n"
    mesh = load_obj(write(tmp_path, text))
    check_frame(mesh)
    face_vertices = np.flatnonzero(mesh.positions[:, 0] < 5)
    assert np.allclose(mesh.normals[face_vertices], [0, 0, -1])
    # Collinear triangle only: finite everywhere too.
    mesh = load_obj(write(tmp_path, "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "line.obj"))
    check_frame(mesh)


def test_obj_file_normals_are_normalised_and_mirrored(tmp_path):
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 3 4\nf 1//1 2//1 3//1\n"
    mesh = load_obj(write(tmp_path, text))
    assert np.allclose(mesh.normals, [0, 0.6, -0.8])


def test_obj_syntax_variants(tmp_path):
    # CRLF, blank lines, comments, continuations, w on v, one-number vt, unknown statements.
    text = ("# comment\n\nv 0 0 0 1\nv 1 0 \\\n 0\n  v 0 1 0 # trailing comment\n"
            "vt 0.25\nvt 0.5 1\nvt 1 1 0\nl 1 2\np 1\ncstype bezier\n"
            "f 1/1 \\\n2/2 \\\n  3/3\n")
    for newline in ("\n", "\r\n"):
        mesh = load_obj(write(tmp_path, text, newline=newline))
        assert mesh.vertex_count == 3 and mesh.triangle_count == 1
        assert sorted(map(tuple, mesh.texcoords.tolist())) == [(0.25, 1.0), (0.5, 0.0), (1.0, 0.0)]
        check_frame(mesh)


def test_obj_index_spellings(tmp_path):
    # Leading zeros, '+', a stray trailing '/', mixed forms within a face, huge but fine numbers.
    for face in ("f 001 002 003", "f +1 2 3", "f 1/ 2/ 3/", "f 1 2/1 3//1", "f 1/1/1 2//1 3/1"):
        text = f"v 0 0 0\nv 1 0 0\nv 1e38 -3e38 0\nvt 0 0\nvn 0 0 1\n{face}\n"
        mesh = load_obj(write(tmp_path, text))
        assert mesh.triangle_count == 1
        check_frame(mesh)


def test_obj_forward_references(tmp_path):
    mesh = load_obj(write(tmp_path, "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"))
    assert mesh.vertex_count == 3


def error_of(tmp_path, text, name="bad.obj"):
    path = write(tmp_path, text, name)
    with pytest.raises(MeshError) as e:
        load_obj(path)
    return str(e.value), path


@pytest.mark.parametrize("text,where,message", [
    ("v 1 x 3\n", (1, 5), "bad number 'x'"),
    ("v 0 0 0\nv nan 0 0\n", (2, 3), "bad number 'nan'"),
    ("v 0 0 0\nv 0 0 NaN\n", (2, 7), "bad number 'NaN'"),
    ("v 0 0 0\nvt 0 -inf\n", (2, 6), "bad number '-inf'"),
    ("v 0 0 0\nvn 0 inf 0\n", (2, 6), "bad number 'inf'"),
    ("v 1_0 0 0\n", (1, 3), "bad number '1_0'"),
    ("v 0 1e39 0\n", (1, 5), "bad number '1e39' (beyond float32)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl my_material\nf 1 2 3_\n", (5, 7), "bad face index '3_'"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n", (4, 7),
     "bad face index 99999999999999999999 (too large)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/0 3/1\n", (5, 9), "bad texcoord index 0"),
    ("v 0 0\n", (1, 1), "'v' takes 3 to 7 numbers, not 2"),
    ("vn 0 0 1 0\n", (1, 1), "'vn' takes 3 numbers, not 4"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 2 0\n f 1 2 7\n", (6, 8), "bad face index 7 (the file has 5 vertices)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", (4, 7), "bad face index 0 (OBJ indices start at 1)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n", (4, 3), "bad face index -4 (only 3 vertices come before it)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", (4, 7), "bad face index 'x'"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3.0\n", (4, 7), "bad face index '3.0'"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n", (5, 13), "bad texcoord index 2 (the file has 1 texcoords)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", (4, 6), "bad normal index 1 (the file has 0 normals)"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", (4, 3), "bad face vertex '1/1/1/1'"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n", (4, 3), "bad face vertex '/1'"),
    ("v 0 0 0\nv 1 0 0\n  f 1 2\n", (3, 3), "a face needs at least 3 vertices, not 2"),
    ("v 0 0 0\nv 1 0 0\nf\n", (3, 1), "a face needs at least 3 vertices, not 0"),
    # A continuation: the position is on the physical line of the token.
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n   2 \\\n 9\n", (6, 2), "bad face index 9 (the file has 3 vertices)"),
    ("v 0 0 \\\n  0 zz\n", (2, 5), "bad number 'zz'"),
])
def test_obj_errors_have_positions(tmp_path, text, where, message):
    error, path = error_of(tmp_path, text)
    assert error.startswith(f"{path}({where[0]},{where[1]}): {message}")


def test_obj_file_level_errors(tmp_path):
    error, path = error_of(tmp_path, "v 0 0 0\nv 1 0 0\nv 0 1 0\n# no faces\n")
    assert error == f"{path}: no faces"
    error, path = error_of(tmp_path, "")
    assert error == f"{path}: no faces"
    missing = str(tmp_path / "missing.obj")
    with pytest.raises(MeshError, match=r"missing\.obj: cannot read: "):
        load_obj(missing)
    with pytest.raises(MeshError, match=r": cannot read: "):
        load_obj(str(tmp_path))


def test_obj_limits(tmp_path, monkeypatch):
    path = write(tmp_path, QUAD_OBJ)
    monkeypatch.setattr(M, "MAX_FILE_BYTES", 100)
    with pytest.raises(MeshError, match="over the limit of 200 MB"):
        load_obj(path)
    monkeypatch.setattr(M, "MAX_FILE_BYTES", 200 * 1000 * 1000)
    monkeypatch.setattr(M, "MAX_VERTICES", 3)
    with pytest.raises(MeshError, match=r"\(7,1\): more than 3 vertices"):
        load_obj(path)


def test_obj_bad_bytes_are_a_mesh_error(tmp_path):
    path = tmp_path / "bytes.obj"
    path.write_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv \xff\xfe 0 0\nf 1 2 3\n")
    with pytest.raises(MeshError, match=r"\(4,3\): bad number"):
        load_obj(str(path))
    path.write_bytes(b"# caf\xe9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert load_obj(str(path)).triangle_count == 1


def test_obj_garbage_only_raises_mesh_error(tmp_path):
    # Mutations of a valid file: the loader gives a mesh or a MeshError, never anything else.
    rng = random.Random(1234)
    alphabet = list("0123456789 -+./\\#\nvtnfeE_") + ["nan", "inf", "vn", "vt", "f", "//", "1e309", "9" * 30]
    path = tmp_path / "fuzz.obj"
    for _ in range(150):
        chars = list(CUBE_OBJ)
        for _ in range(rng.randint(1, 6)):
            k = rng.randrange(len(chars))
            op = rng.random()
            if op < 0.4:
                chars[k] = rng.choice(alphabet)
            elif op < 0.7:
                del chars[k]
            else:
                chars.insert(k, rng.choice(alphabet))
        path.write_text("".join(chars))
        try:
            mesh = load_obj(str(path))
        except MeshError as e:
            assert str(e).startswith(str(path))
        else:
            check_layout(mesh)
            check_frame(mesh)


# --------------------------------------------------------------------------------------------
# get_mesh


def test_get_mesh_by_name_and_path(tmp_path):
    assert get_mesh("Sphere").name == "sphere"
    assert get_mesh(" teapot ").name == "teapot"
    write(tmp_path, QUAD_OBJ, "Model.OBJ")
    rel = get_mesh("Model.OBJ", base_dir=str(tmp_path))
    assert rel.name == "Model" and rel.triangle_count == 2
    absolute = get_mesh(os.path.join(str(tmp_path), "Model.OBJ"), base_dir="/nonexistent")
    assert np.array_equal(absolute.positions, rel.positions)
    os.makedirs(tmp_path / "sub")
    write(tmp_path, QUAD_OBJ, "sub/q.obj")
    assert get_mesh("sub/q.obj", base_dir=str(tmp_path)).vertex_count == 4
    with pytest.raises(MeshError, match="sphere, torus, plane, quad, cube, teapot"):
        get_mesh("donut")
    with pytest.raises(MeshError, match="cannot read"):
        get_mesh("nothere.obj", base_dir=str(tmp_path))
