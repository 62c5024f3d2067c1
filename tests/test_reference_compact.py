"""A geometry draw's reference runs only the 2x2 quads that hold a covered pixel
(fxc/back/reference.py `run_pixel(need=)`, `_run_needed`; fxc/runtime/reference_run.py): every
needed pixel gets bit for bit the value the whole grid gives -- derivatives, implicit-lod
sampling, discard, the odd last row / column (extrapolated from the one before it) included --
and the helper values (`fill_helpers`) and the re-shaded quads (`Shadow._own_quads`) are those
of the whole-grid formulation they replace."""
from __future__ import annotations

import numpy as np
import pytest
from test_reference_bands import SRC, _texture

import fxc
from conftest import gl_runtime
from fxc.back import reference as REF
from fxc.runtime import reference_run as RR


def _disc(h, w, cy, cx, r):
    y, x = np.mgrid[0:h, 0:w]
    return (y - cy) ** 2 + (x - cx) ** 2 < r * r


def _run(rp, h, w, need=None):
    y, x = np.mgrid[0:h, 0:w]
    uv = np.stack([(x + 0.5) / w * np.cos(y * 0.05), (y + 0.5) / h + 0.01 * x], -1)
    tex = {"S": _texture(), "T": _texture()}
    return rp.run_pixel({("TEXCOORD", 0): uv}, {"Steps": [5]}, tex, grid=(h, w), need=need)


@pytest.mark.parametrize("h, w, small", [(37, 23, False), (40, 17, True), (41, 64, True), (36, 30, False)])
def test_needed_quads_give_the_whole_grids_values(monkeypatch, h, w, small):
    rp = REF.compile_pass_reference(fxc.load("compact.fx", text=SRC), "Tq", "P")
    assert rp is not None and rp._bandable
    whole = _run(rp, h, w)
    # a disc reaching the last row and column (odd sizes: the unpaired edge), blobs (one discarded)
    need = _disc(h, w, h - 4, w - 5, min(h, w) * 0.45) | _disc(h, w, 1, 2, 3) | _disc(h, w, 15, 1, 3)
    if small:  # bands inside the needed quads' grid, a few quads to a row
        monkeypatch.setattr(REF, "QUAD_ROW", 3)
        monkeypatch.setattr(REF, "BAND_LANES", 24)
    monkeypatch.setattr(REF, "COMPACT_MAX", 1.0)
    calls = []
    real = REF.ReferencePass._run_needed
    monkeypatch.setattr(REF.ReferencePass, "_run_needed", lambda self, *a: calls.append(real(self, *a)) or calls[-1])
    part = _run(rp, h, w, need)
    assert calls and calls[0] is not None  # it did run compacted
    for k in whole.outputs:
        assert whole.outputs[k][need].tobytes() == part.outputs[k][need].tobytes()
        assert not part.outputs[k][~RR._near_covered(need)].any()  # quads not run read 0
    assert np.array_equal(whole.discarded[need], part.discarded[need]) and whole.discarded[need].any()


def test_too_many_needed_quads_run_the_whole_grid():
    rp = REF.compile_pass_reference(fxc.load("compact.fx", text=SRC), "Tq", "P")
    need = np.ones((20, 20), bool)
    need[:4, :4] = False
    a, b = _run(rp, 20, 20), _run(rp, 20, 20, need)
    assert all(a.outputs[k].tobytes() == b.outputs[k].tobytes() for k in a.outputs)  # every pixel: the whole grid ran


def test_nothing_needed_runs_one_quad(monkeypatch):
    rp = REF.compile_pass_reference(fxc.load("compact.fx", text=SRC), "Tq", "P")
    res = _run(rp, 16, 16, np.zeros((16, 16), bool))
    assert set(res.outputs) == {("COLOR", 0)} and not res.outputs[("COLOR", 0)].any() and not res.discarded.any()


def _fill_helpers_whole_grid(value, dx, dy, covered):  # the formulation fill_helpers replaces
    h, w = covered.shape
    out = value.copy()
    todo = ~covered
    for ox, oy in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, 1), (1, -1), (-1, -1)):
        if not todo.any():
            break
        ys, xs = np.nonzero(todo)
        px, py = xs + ox, ys + oy
        ok = (px >= 0) & (px < w) & (py >= 0) & (py < h)
        ok[ok] &= ((px[ok] >> 1) == (xs[ok] >> 1)) & ((py[ok] >> 1) == (ys[ok] >> 1))
        ok[ok] &= covered[py[ok], px[ok]]
        ys, xs, px, py = ys[ok], xs[ok], px[ok], py[ok]
        out[ys, xs] = value[py, px] - ox * dx[py, px] - oy * dy[py, px]
        todo[ys, xs] = False
    return out


@pytest.mark.parametrize("h, w", [(31, 45), (32, 32), (1, 7)])
def test_fill_helpers_is_the_whole_grid_formulation(h, w):
    rng = np.random.default_rng(h * w)
    covered = rng.random((h, w)) < 0.3
    v, dx, dy = (rng.standard_normal((h, w, 3)) for _ in range(3))
    assert RR.fill_helpers(v, dx, dy, covered).tobytes() == _fill_helpers_whole_grid(v, dx, dy, covered).tobytes()


SPHERE = """
float4x4 WVP : WorldViewProjection;
texture T : DIFFUSE < string ResourceName = "media/checker.png"; >;
sampler2D S = sampler_state { Texture = <T>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
    AddressU = Wrap; AddressV = Wrap; };
struct V { float4 p : POSITION; float2 uv : TEXCOORD0; float3 n : TEXCOORD1; };
V VS(float4 p : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0)
{ V o; o.p = mul(p, WVP); o.uv = uv; o.n = n; return o; }
float4 PS(V i) : COLOR0
{
    float2 d = float2(ddx(i.uv.x * 7), ddy(i.uv.y * 5));
    if (frac(i.uv.x * 9.0) < 0.15) discard;
    float4 c = tex2D(S, i.uv * 3.0);
    return float4(c.rgb * 0.5 + fwidth(i.n) * 4.0, saturate(length(d) * 30.0));
}
technique Tq { pass P < string Script = "Draw=Geometry;"; > {
    VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();
    ZEnable = true; ZWriteEnable = true; CullMode = None; } }
"""


def _own_quads_flag_whole_grid(vary, derivs, covered):  # the flag test _own_quads had
    h, w = covered.shape
    ys, xs = np.mgrid[0:h, 0:w]
    flag = np.zeros((h, w), bool)
    for ox, oy in ((1, 0), (0, 1)):
        qx, qy = xs ^ ox, ys ^ oy
        inside = (qx < w) & (qy < h)
        qxc, qyc = np.minimum(qx, w - 1), np.minimum(qy, h - 1)
        flag |= covered & (~inside | ~covered[qyc, qxc])
        for key, (dx, dy, _) in derivs.items():
            v = vary[key]
            d = dx if ox else dy
            sign = np.where((xs & 1 if ox else ys & 1) == 0, 1.0, -1.0)[..., None]
            tol = 1e-2 * np.abs(d) + 1e-6 * (1 + np.abs(v))
            flag |= covered & inside & np.any(np.abs(v[qyc, qxc] - (v + sign * d)) > tol, axis=-1)
    return flag


def test_sphere_compacted_is_the_whole_grid(monkeypatch):
    """A sphere with ddx / ddy / fwidth, implicit-lod sampling and discard at an odd size: the
    reference image with the covered quads compacted is byte for byte the whole grid's, and the
    pixels _own_quads re-shades are those of the whole-grid test."""
    rt = gl_runtime(size=(97, 61), format="rgba32f")
    try:
        e = fxc.load("sphere.fx", text=SPHERE)
        flags = []
        real_flag, real_own = RR.Shadow._requad_pixels, RR.Shadow._own_quads

        def flag(self, vary, covered):
            got = real_flag(self, vary, covered)
            assert got.tobytes() == _own_quads_flag_whole_grid(vary, self._derivs[0], covered).tobytes()
            flags.append(int(got.sum()))
            return got

        def own(self, *a):
            before = getattr(self, "requads", 0)
            real_own(self, *a)
            flags.append(self.requads - before)

        monkeypatch.setattr(RR.Shadow, "_requad_pixels", flag)
        monkeypatch.setattr(RR.Shadow, "_own_quads", own)
        images = []
        for frac in (0.0, 1.0):  # 0: never compact (the whole grid), 1: always
            monkeypatch.setattr(REF, "COMPACT_MAX", frac)
            flags.clear()
            fr = rt.render(e, "Tq", reference=True)
            images.append(fr.reference.image.tobytes())
            assert len(flags) == 2 and flags[0] == flags[1] > 0, flags  # requads = the whole-grid flag count
        rt.release_effect(e)
        assert images[0] == images[1]
    finally:
        rt.release()


def _rasterize_whole_grid(clip, tris, attrs, size, d3d9):  # the formulation rasterize replaces
    w, h = size
    off = 0.0 if d3d9 else 0.5
    xs = (np.arange(w) + off) * (2.0 / w) - 1.0
    ys = 1.0 - (np.arange(h) + off) * (2.0 / h)
    X, Y = np.meshgrid(xs, ys)
    covered = np.zeros((h, w), bool)
    bary = np.zeros((h, w, 3))
    tri_of = np.full((h, w), -1)
    cw = clip[:, 3]
    safe_w = np.where(np.abs(cw) < 1e-300, 1e-300, cw)
    nx, ny = clip[:, 0] / safe_w, clip[:, 1] / safe_w
    for t, (a, b, c) in enumerate(tris):
        ax, ay, bx, by, cx, cy = nx[a], ny[a], nx[b], ny[b], nx[c], ny[c]
        area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
        if area == 0 or min(cw[a], cw[b], cw[c]) <= 0:
            continue  # degenerate or crossing the eye plane (not needed for quads)
        l0 = ((bx - X) * (cy - Y) - (by - Y) * (cx - X)) / area
        l1 = ((cx - X) * (ay - Y) - (cy - Y) * (ax - X)) / area
        l2 = 1.0 - l0 - l1
        eps = -1e-12
        inside = (l0 >= eps) & (l1 >= eps) & (l2 >= eps) & ~covered
        if not inside.any():
            continue
        covered |= inside
        tri_of[inside] = t
        bary[inside] = np.stack([l0[inside], l1[inside], l2[inside]], axis=-1)
    # perspective correction: weights l_i / w_i, normalised
    out = {}
    ids = np.where(covered, tri_of, 0)
    idx = tris[ids]  # (H, W, 3) vertex indices
    inv_w = bary / safe_w[idx]
    s = inv_w.sum(axis=-1, keepdims=True)
    s = np.where(s == 0, 1.0, s)
    pw = inv_w / s
    for key, v in attrs.items():
        v = np.asarray(v, np.float64)
        v = v.reshape(v.shape[0], -1)
        out[key] = np.einsum("hwk,hwkc->hwc", pw, v[idx])
    z = np.einsum("hwk,hwk->hw", bary, (clip[:, 2] / safe_w)[idx])  # window z: linear in screen space
    rw = np.einsum("hwk,hwk->hw", bary, (1.0 / safe_w)[idx])
    return out, covered, z, rw


@pytest.mark.parametrize("d3d9", [False, True])
def test_rasterize_is_the_whole_grid_formulation(d3d9):
    rng = np.random.default_rng(3)
    quad = np.array([[-1, -1, 0.5, 1], [1, -1, 0.5, 1], [1, 1, 0.5, 1], [-1, 1, 0.5, 1]], np.float64)
    cases = [(quad, np.array([[0, 1, 2], [0, 2, 3]]))]  # the full-screen quad: covered after two
    clip = np.concatenate([rng.uniform(-1.2, 1.2, (9, 2)), rng.uniform(0, 1, (9, 1)), rng.uniform(0.5, 2, (9, 1))], 1)
    cases.append((clip, rng.integers(0, 9, (7, 3))))  # overlapping, partial, degenerate triangles
    for clip, tris in cases:
        attrs = {("TEXCOORD", 0): rng.standard_normal((len(clip), 3)), ("COLOR", 0): rng.standard_normal(len(clip))}
        got = RR.rasterize(clip, tris, attrs, (37, 21), d3d9)
        want = _rasterize_whole_grid(clip, tris, attrs, (37, 21), d3d9)
        assert all(a.tobytes() == b.tobytes() for a, b in zip(got[1:], want[1:]))
        assert got[0].keys() == want[0].keys() and all(got[0][k].tobytes() == want[0][k].tobytes() for k in got[0])


@pytest.mark.parametrize("h, w", [(37, 23), (8, 8), (1, 9), (9, 1), (2, 3)])
def test_lambda_at_quad_origins_is_the_per_lane_formulation(h, w):
    """The implicit lod, computed at the quad origins only, is the per-lane computation's."""
    from fxc.back import reference_intrinsics as RI

    st = _texture()
    c = np.random.default_rng(h + w).standard_normal((h * w, 2)) * 0.3
    c[::7] = -0.0
    dx, dy = RI.ddx(c, (h, w)), RI.ddy(c, (h, w))
    with np.errstate(all="ignore"):
        want = RI._log2_lod(RI._quad_origin(st._rho(c, dx, dy), (h, w)), st.lod_log2) + float(st.desc.lod_bias)
    assert st._lambda(c, st.desc, grid=(h, w)).tobytes() == want.tobytes()


def _store_whole(fmt, value):  # the formulation store replaces (UNORM, half)
    v = np.array(value, np.float64, copy=True)
    if fmt.dtype in ("f1", "nu1", "nu2"):
        v = np.clip(np.nan_to_num(v, nan=0.0), 0.0, 1.0)
    elif fmt.dtype == "f2":
        big = np.abs(v) > 65504.0
        v = np.where(big & np.isfinite(v), np.copysign(np.inf, v), v)
    return v


@pytest.mark.parametrize("dtype", ["f1", "nu2", "f2", "f4"])
def test_store_is_the_whole_array_formulation(dtype):
    from types import SimpleNamespace

    fmt = SimpleNamespace(dtype=dtype, components=4, swizzle="RGBA")
    rng = np.random.default_rng(5)
    v = rng.standard_normal((33, 17, 4)) * (1e5 if dtype == "f2" else 2)
    for x, p in ((np.nan, 0.1), (np.inf, 0.05), (-np.inf, 0.05), (-0.0, 0.05), (0.0, 0.05)):
        v[rng.random(v.shape) < p] = x
    assert RR.store(fmt, v).tobytes() == _store_whole(fmt, v).tobytes()
    small = np.clip(v, -1, 1)
    assert RR.store(fmt, small).tobytes() == _store_whole(fmt, small).tobytes()
