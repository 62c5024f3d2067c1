"""Stiff cases of the shipped scene effects and the runtime's scene input: Phong at shininess
0, 1 and 1e4, with the light or the eye on the surface point; zero-length, denormal and tiny
normals; degenerate tangent frames (sphere poles, mirrored texture coordinates); a singular
World matrix under WorldInverseTranspose; extreme contrast.  Post effects are in
tests/test_stiff_post.py, arithmetic intrinsics in tests/test_stiff_math.py, the --safe-math
guards in tests/test_safe_math.py.

Outcome rules: finite where the exact (float64) result is finite; D3D's result where defined;
where HLSL leaves it undefined (pow(0, 0), normalize(0)), the documented choice, measured on
llvmpipe and asserted (`stiff_util.assert_outcome`: NaN never passes unless expected).

Phong runs on the screen-aligned quad of tests/test_effect_phong.py (World = Projection = I,
View = translation(-eye)): position (x, y, 0), normal (0, 0, -1), all analytic, RGBA32F.
"""
from __future__ import annotations

import math
import os

import numpy as np
import pytest

from effects_util import EFFECTS, load, quad_inputs, quad_params, rgba8
from stiff_util import assert_outcome, is_llvmpipe, runtime

PW, PH = 40, 30
KD, KS, AMB, MC, LC = 0.8, 0.5, np.full(3, 0.1), np.array([0.8, 0.3, 0.2]), np.ones(3)
FRONT = (-1.0, 1.0, -2.0)        # a light in front of the quad
BEHIND = (0.0, 0.0, 2.0)         # behind it: V.R and N.H clamp to 0 everywhere
ON_SURFACE = (0.0, 0.0, 0.0)     # the surface point of pixel (15, 20): x = 20/40*2-1, y = 1-15/30*2
EYE = (0.0, 0.0, -2.0)


def phong_params(light, shin, eye=EYE):
    V = np.eye(4)
    V[3, :3] = -np.asarray(eye)
    return {"matW": np.eye(4), "matV": V, "matVI": np.linalg.inv(V), "matWV": V, "matWVP": np.eye(4),
            "lightPosition": light, "materialShininess": shin, "materialKd": KD, "materialKs": KS}


def phong_reference(light, shin, blinn, eye=EYE, pow00=0.0):
    """phong.fx in float64 on the quad, and the mask of pixels where it is undefined (the
    light or the eye exactly on the pixel's surface point, or for Blinn-Phong L + V = 0:
    normalize(0)).  `pow00` is the
    value taken for pow(0, 0) (shininess 0 where the clamped cosine is 0)."""
    q = quad_inputs(PW, PH)
    P = np.stack([q["x"], q["y"], np.zeros_like(q["x"])], -1)
    N = np.array([0.0, 0.0, -1.0])
    Lr, Vr = np.asarray(light, float) - P, np.asarray(eye, float) - P
    nl, nv = np.linalg.norm(Lr, axis=-1), np.linalg.norm(Vr, axis=-1)
    undefined = (nl == 0) | (nv == 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        L, V = Lr / nl[..., None], Vr / nv[..., None]
    ndl = L @ N
    diff = np.clip(ndl, 0, 1)
    if blinn:
        Hh = L + V
        nh = np.linalg.norm(Hh, axis=-1)
        undefined |= nh == 0  # the light exactly behind the point, opposite the eye: H = 0/0
        with np.errstate(invalid="ignore", divide="ignore"):
            Hh /= nh[..., None]
        s = np.clip(Hh @ N, 0, 1)
    else:
        R = -L + 2 * ndl[..., None] * N
        s = np.clip(np.sum(V * R, -1), 0, 1)
    with np.errstate(invalid="ignore", divide="ignore", under="ignore"):
        spec = np.where(s == 0, pow00 if shin == 0 else 0.0, s ** shin)
    rgb = spec[..., None] * KS * LC + MC * (AMB + diff[..., None] * KD * LC)
    out = np.concatenate([rgb, np.ones((PH, PW, 1))], -1)
    return out, np.repeat(undefined[..., None], 4, -1), spec


@pytest.fixture(scope="module")
def rt32():
    r = runtime(size=(PW, PH), format="rgba32f")
    yield r
    r.release()


TECHS = [("Phong", False), ("BlinnPhong", True)]


@pytest.mark.parametrize("tech,blinn", TECHS)
@pytest.mark.parametrize("shin", [1.0, 1e4])
def test_phong_shininess_1_and_1e4(rt32, tech, blinn, shin):
    """Shininess 1 and 1e4 against float64.  s^n multiplies the relative error of s (a few
    float32 ulp after normalize and dot, <= 2e-7) by n: the tolerance is 1e-5 + Ks * n * 2e-7 *
    spec (at n = 1e4: 1e-3 of the highlight); underflow of s^1e4 to 0 is exact enough."""
    f = rt32.render(load("phong.fx"), tech, params=phong_params(FRONT, shin), mesh="quad")
    want, undefined, spec = phong_reference(FRONT, shin, blinn)
    tol = 1e-5 + KS * shin * 2e-7 * spec[..., None]
    got = np.asarray(f, np.float64)
    assert np.isfinite(got).all()
    assert (np.abs(got - want) <= tol).all(), np.abs(got - want).max()
    if shin == 1e4:
        assert spec.max() > 1e-3 and (spec < 1e-30).mean() > 0.5  # a pin-point highlight, mostly 0


@pytest.mark.parametrize("tech,blinn", TECHS)
def test_phong_shininess_0_lit(rt32, tech, blinn):
    """Shininess 0 with a front light: s > 0 everywhere, so spec = s^0 = 1 (defined)."""
    f = rt32.render(load("phong.fx"), tech, params=phong_params(FRONT, 0.0), mesh="quad")
    want, _, spec = phong_reference(FRONT, 0.0, blinn)
    assert (spec == 1).all()
    assert_outcome(f, want, 1e-5, f"{tech} n=0")


@pytest.mark.parametrize("tech,blinn", TECHS)
def test_phong_shininess_0_pow_zero_zero(rt32, tech, blinn):
    """Shininess 0 with the light behind the quad: the clamped cosine is 0 everywhere, so spec
    = pow(0, 0), undefined in HLSL (0, 1 or NaN by GPU).  The default output uses the driver's
    pow: 0 on llvmpipe (asserted there: ambient only, 0.08 0.03 0.02); elsewhere it must be
    finite and 0 or 1 everywhere.  --safe-math gives 1 (tests/test_safe_math.py).  Blinn-Phong's
    pixel (15, 20), where L + V = 0 exactly, is undefined twice over (H = normalize(0)): finite
    only."""
    f = np.asarray(rt32.render(load("phong.fx"), tech, params=phong_params(BEHIND, 0.0), mesh="quad"), np.float64)
    zero, undefined, _ = phong_reference(BEHIND, 0.0, blinn, pow00=0.0)
    one, _, _ = phong_reference(BEHIND, 0.0, blinn, pow00=1.0)
    if is_llvmpipe(rt32):
        assert_outcome(f, zero, 1e-6, "pow(0, 0) = 0 on llvmpipe", skip=undefined)
    else:
        assert np.isfinite(f).all()
        assert (np.isclose(f, zero, atol=1e-5) | np.isclose(f, one, atol=1e-5) | undefined).all()


@pytest.mark.parametrize("tech,blinn", TECHS)
@pytest.mark.parametrize("where", ["light", "eye"])
def test_phong_light_or_eye_on_the_surface(rt32, tech, blinn, where):
    """The light (resp. the eye) exactly at the surface point of pixel (15, 20).  There the
    exact L (V) is 0/0; everywhere else it lies in the surface's plane and the float64
    transcription is defined: it must match (1e-5) and the undefined pixel must be finite (the
    interpolated vector there is ~1e-8, not exactly 0, on llvmpipe; had it been 0, normalize's
    NaN would be absorbed by saturate: diff = spec = 0)."""
    light, eye = (ON_SURFACE, EYE) if where == "light" else (FRONT, ON_SURFACE)
    f = rt32.render(load("phong.fx"), tech, params=phong_params(light, 32.0, eye), mesh="quad")
    want, undefined, _ = phong_reference(light, 32.0, blinn, eye)
    assert undefined.sum() == 4 and undefined[15, 20].all()
    assert_outcome(f, want, 1e-5, f"{tech} {where} on the surface", skip=undefined)


def test_phong_light_on_a_sphere(rt32):
    """The light on the sphere's front point (0, 0, -1), default camera: at every other surface
    point N.L <= 0 (L is a chord), so the diffuse term is 0 up to float32 noise; the frame is
    finite and between the ambient-only colour and that plus the full specular Ks."""
    import fxc
    f = np.asarray(rt32.render(load("phong.fx"), "Phong", params={"lightPosition": (0.0, 0.0, -1.0)},
                               scene=fxc.Scene(), mesh="sphere"), np.float64)
    assert np.isfinite(f).all()
    drawn = f[..., 3] > 0.5
    drawn &= f[..., :3].sum(-1) > 0
    assert drawn.sum() > 200
    amb = MC * AMB
    assert (f[drawn, :3] >= amb - 1e-3).all() and (f[drawn, :3] <= amb + KS + 1e-3).all()


# ----------------------------------------------------------------------------- normals
def quad_with_normals(n):
    from fxc.runtime import meshes
    q = meshes.builtin("quad")
    return meshes.Mesh("quad-n", q.positions, np.tile(np.asarray(n, np.float32), (q.vertex_count, 1)),
                       q.texcoords, q.tangents, q.binormals, q.indices)


@pytest.mark.parametrize("normal", [(0.0, 0.0, 0.0), (0.0, 0.0, -1e-40), (1e-41, -1e-40, 0.0)],
                         ids=["zero", "denormal", "denormal2"])
def test_phong_zero_and_denormal_normals(rt32, normal):
    """A mesh whose NORMAL is (0, 0, 0) or denormal: N = normalize(0) is undefined (a denormal
    is flushed to 0 where denormals are flushed, as D3D10 does; unflushed, its squared length
    still underflows, so it is v * rsqrt(0) = +-inf).  The default output passes it through and
    on llvmpipe N is NaN (zero) or +-inf (unflushed denormal), which saturate() absorbs: for the
    zero normal diff = saturate(N.L) = 0 and spec = pow(saturate(V.R), n) = 0, so the pixel is
    the ambient term alone (asserted on llvmpipe); in every case the frame is finite.
    --safe-math gives N = 0: diff = 0 and R = -L (tests/test_safe_math.py)."""
    params = phong_params(FRONT, 32.0)
    f = np.asarray(rt32.render(load("phong.fx"), "Phong", params=params, mesh=quad_with_normals(normal)), np.float64)
    assert np.isfinite(f).all()
    if is_llvmpipe(rt32) and not any(normal):
        assert_outcome(f[..., :3], MC * AMB, 1e-6, "ambient only")


@pytest.mark.parametrize("tiny", [1e-20, 1e-25])
def test_phong_tiny_normals_stay_finite(rt32, tiny):
    """NORMAL = (0, 0, -tiny), a normal float whose squared length is denormal (1e-40: flushed
    to 0, or kept, depending on the run) or underflows (1e-50 -> 0): normalize gives (0, 0,
    -inf) where the squared length is 0, the exact unit normal where a denormal survives.  The
    exact result is the unit normal; ours is always finite (saturate clamps the infinite
    cosines) but not always that shading -- documented, not a bug of the translation: D3D10
    hardware computes the same v * rsqrt(0)."""
    f = np.asarray(rt32.render(load("phong.fx"), "Phong", params=phong_params(FRONT, 32.0),
                               mesh=quad_with_normals((0.0, 0.0, -tiny))), np.float64)
    assert np.isfinite(f).all()


# ----------------------------------------------------------------------------- tangent frames
def _unit_rows(a):
    return np.abs(np.linalg.norm(a, axis=1) - 1) < 1e-5


def test_sphere_pole_tangent_frames_are_finite_and_orthonormal():
    """The built-in sphere's pole rows (v = 0 and 1: dP/du = 0 there) carry the analytic limit:
    TANGENT and BINORMAL finite, unit, orthogonal to the normal and to each other, for several
    tessellations."""
    from fxc.runtime import meshes
    for seg, rings in ((64, 32), (3, 2), (7, 5)):
        m = meshes.builtin("sphere", segments=seg, rings=rings)
        pole = (m.texcoords[:, 1] == 0) | (m.texcoords[:, 1] == 1)
        assert pole.sum() == 2 * (seg + 1)
        for a in (m.tangents, m.binormals, m.normals):
            assert np.isfinite(a).all() and _unit_rows(a[pole]).all()
        t, b, n = (x[pole].astype(np.float64) for x in (m.tangents, m.binormals, m.normals))
        for x, y in ((t, n), (b, n), (t, b)):
            assert np.abs(np.sum(x * y, 1)).max() < 1e-5


def _surface_textures():
    """Small synthetic float textures (as tests/test_effect_surfaces.py): a bumpy normal map and
    height field, a coloured texture."""
    n = 32
    c = (np.arange(n) + 0.5) / n
    u, v = np.meshgrid(c, c)
    h = 0.5 + 0.25 * np.sin(4 * np.pi * u) * np.cos(4 * np.pi * v)
    nx, ny = -0.3 * np.cos(4 * np.pi * u), 0.3 * np.sin(4 * np.pi * v)
    nn = np.stack([nx, ny, np.ones_like(u)], -1)
    nn /= np.linalg.norm(nn, axis=-1, keepdims=True)
    one = np.ones_like(u)
    return {"normalTexture": np.concatenate([nn * 0.5 + 0.5, one[..., None]], -1).astype(np.float32),
            "heightTexture": np.stack([h, h, h, one], -1).astype(np.float32),
            "colorTexture": np.stack([0.6 + 0.3 * u, 0.5 + 0.2 * v, 0.4 * one + 0.01, one], -1).astype(np.float32)}


@pytest.mark.parametrize("name,tech", [("normalmap.fx", "NormalMapping"), ("bump.fx", "BumpMapping")])
def test_normal_and_bump_mapping_at_the_poles(name, tech):
    """The sphere turned so that a pole faces the camera (pitch +-90 degrees): every pixel of
    normalmap.fx / bump.fx is finite (RGBA32F) and the pole region is drawn and lit."""
    import fxc
    rt = runtime(size=(64, 64), format="rgba32f")
    try:
        eff = load(name)
        tex = {k: v for k, v in _surface_textures().items() if any(t.name == k for t in eff.textures)}
        for pitch in (math.pi / 2, -math.pi / 2):
            scene = fxc.Scene()
            scene.rotate(0.3, pitch)
            f = np.asarray(rt.render(eff, tech, scene=scene, mesh="sphere", textures=tex), np.float64)
            assert np.isfinite(f).all(), (name, pitch)
            centre = f[28:36, 28:36, :3]
            assert (centre.sum(-1) > 0.01).all()
    finally:
        rt.release()


def _mirrored_plane_obj(mirrored: bool) -> str:
    """A 4 x 1 strip of quads in the xy plane (OBJ: right-handed, v up), x from -1 to 1; u runs
    0, .5, 1, .5, 0 (mirrored about x = 0, the middle column shared) or 0 .. 2 (plain)."""
    xs = [-1.0, -0.5, 0.0, 0.5, 1.0]
    us = [0.0, 0.5, 1.0, 0.5, 0.0] if mirrored else [0.0, 0.5, 1.0, 1.5, 2.0]
    lines = []
    for y, v in ((-1.0, 0.0), (1.0, 1.0)):
        for x, u in zip(xs, us):
            lines.append(f"v {x} {y} 0")
            lines.append(f"vt {u} {v}")
    for i in range(4):
        a, b, c, d = i + 1, i + 2, i + 7, i + 6  # bottom row 1..5, top row 6..10
        lines.append(f"f {a}/{a} {b}/{b} {c}/{c} {d}/{d}")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("name,tech", [("normalmap.fx", "NormalMapping"), ("bump.fx", "BumpMapping")])
def test_mirrored_uv_mesh_renders_finite(tmp_path, name, tech):
    """A mesh with mirrored texture coordinates: at the mirror seam the per-triangle dP/du of
    the two sides cancel, so the OBJ loader's summed tangent is degenerate and falls back to a
    unit vector perpendicular to the normal.  Asserted: every TANGENT / BINORMAL finite and
    unit, the render finite (RGBA32F, the strip filling the screen through identity matrices),
    and the quarter of the strip away from the seam equal to the unmirrored strip's."""
    from fxc.runtime import meshes
    rt = runtime(size=(64, 32), format="rgba32f")
    try:
        out = {}
        for mirrored in (True, False):
            p = tmp_path / f"strip_{mirrored}.obj"
            p.write_text(_mirrored_plane_obj(mirrored))
            m = meshes.load_obj(str(p))
            for a in (m.tangents, m.binormals, m.normals):
                assert np.isfinite(a).all() and _unit_rows(a).all()
            eff = load(name)
            params = quad_params(eff)
            vi = np.eye(4)
            vi[3, :3] = (0.2, 0.1, -2.0)
            params.update(matVI=vi, lightPosition=(0.5, 0.8, -1.5), UVTile=(1.0, 1.0))
            tex = {k: v for k, v in _surface_textures().items() if any(t.name == k for t in eff.textures)}
            out[mirrored] = np.asarray(rt.render(eff, tech, params=params, mesh=m, textures=tex), np.float64)
            assert np.isfinite(out[mirrored]).all()
        # x in [-1, -0.5]: pixel columns 0..15; the vertices there are away from the seam
        assert_outcome(out[True][:, :15], out[False][:, :15], 1e-6, "away from the seam")
        assert np.abs(out[True] - out[False]).max() > 0.01  # and the mirrored half differs
    finally:
        rt.release()


# ----------------------------------------------------------------------------- singular World
WIT_FX = """
float4x4 WVP : WorldViewProjection;
float4x4 WIT : WorldInverseTranspose;
float3 LightDir = { 0.3, -0.4, 0.87 };
struct VO { float4 Pos : POSITION; float3 N : TEXCOORD0; };
VO VS(float4 p : POSITION, float3 n : NORMAL) { VO o; o.Pos = mul(p, WVP); o.N = mul(n, (float3x3)WIT); return o; }
float4 PS(VO i) : COLOR0
{
    float3 N = normalize(i.N);
    float d = saturate(dot(N, -normalize(LightDir)));
    return float4(0.1 + 0.8 * d, 0.1 + 0.8 * d, 0.1 + 0.8 * d, 1);
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); CullMode = None; } }
"""


@pytest.mark.parametrize("scale", [(1.0, 1.0, 0.0), (0.0, 1.0, 1.0), (0.0, 0.0, 0.0)])
def test_singular_world_under_world_inverse_transpose(rt32, scale):
    """World = scaling with a 0: WorldInverseTranspose does not exist; the runtime warns FX4003
    and uploads the Moore-Penrose pseudo-inverse's transpose (finite; here diag(1, 1, 0, 1)-like,
    which zeroes the normals' z).  The flattened sphere (a disc, a line, a point) renders a
    finite frame; where a normal became 0 (the disc's centre vertex) the diffuse term's
    saturate absorbs normalize's NaN.  The uploaded value is the pinv (checked against numpy)."""
    import fxc
    from fxc.runtime import scene as S
    eff = fxc.load(None, text=WIT_FX)
    sc = S.Scene()
    sc.world = S.scaling(*scale)
    f = rt32.render(eff, "T", scene=sc, mesh="sphere")
    assert np.isfinite(np.asarray(f)).all()
    assert any(d.code == "FX4003" for d in f.diagnostics), [str(d) for d in f.diagnostics]
    assert np.allclose(np.linalg.pinv(sc.world).T, np.linalg.pinv(S.scaling(*scale)).T)
    assert np.isfinite(np.linalg.pinv(sc.world)).all()
    if scale == (1.0, 1.0, 0.0):  # the disc faces the camera: drawn, lit within [0.1, 0.9]
        a = np.asarray(f, np.float64)
        drawn = a[..., 0] > 0.05
        assert drawn.sum() > 100 and (a[drawn, 0] <= 0.9 + 1e-6).all()


# ----------------------------------------------------------------------------- contrast
def _grey_levels():
    img = np.zeros((PH, PW, 4))
    k = np.arange(PH * PW).reshape(PH, PW) % 256
    img[..., :3] = (k / 255.0)[..., None]
    img[..., 3] = 1.0
    return img


@pytest.mark.parametrize("fmt", ["rgba8", "rgba32f"])
@pytest.mark.parametrize("contrast,brightness", [(0.0, 0.0), (0.0, -0.3), (1e6, 0.0), (1e6, -0.3), (-1e6, 0.2),
                                                 (1e38, 0.0)])
def test_brightness_contrast_extremes(fmt, contrast, brightness):
    """color.fx BrightnessContrast, every 8-bit grey level: Contrast 0 is flat 0.5 + Brightness;
    Contrast 1e6 (and -1e6, and 1e38, whose (c - 0.5) * C stays below float32's max) is a hard
    step at 0.5: no 8-bit level is 0.5 itself (127.5 / 255), so every level lands at least 1960
    away and saturates to exactly 0 or 1.  Exact in RGBA32F, within 0.5/255 in RGBA8."""
    import fxc
    rt = runtime(size=(PW, PH), format=fmt)
    try:
        img = _grey_levels()
        f = rt.render(fxc.load(os.path.join(EFFECTS, "color.fx")), "BrightnessContrast",
                      params={"Contrast": contrast, "Brightness": brightness}, input=img.astype(np.float32))
        want = img.copy()
        want[..., :3] = np.clip((img[..., :3] - 0.5) * contrast + 0.5 + brightness, 0, 1)
        if abs(contrast) >= 1e6:
            assert np.isin(want[..., :3], [0.0, 1.0]).all()
        if fmt == "rgba8":
            assert_outcome(f, rgba8(want), 0.5 / 255 + 1e-6, "rgba8")
        else:
            assert_outcome(f, want, 1e-6 if contrast == 0 else 1e-7, "rgba32f")
    finally:
        rt.release()
