"""Texture shaders: `texture T < string function = "f"; int width = W; ... >` (D3DX tx_1_0).

* the effect model's `TextureShader` record (kind, size, target, levels, what it reads) and
  its FX1010 warnings (located; `fxc check` still exits 0, as fxc.exe never reads annotations);
* code generation: the function is not a pass's code (not emitted, reported as a texture
  shader function rather than as left out);
* D3DXFill*TextureTX semantics against numpy: texel centres, PSIZE, every mip level evaluated
  at its own centres, D3D's cube faces, the inputs as 4-component registers, float32
  arithmetic, the format's rounding, Perlin `noise`;
* the runtime: upload (every level), sampling, re-evaluation only when a parameter the function
  reads changes, overrides, placeholders, the reference backend's view of the same levels.
"""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, gl_runtime

QUAD_VS = """
struct V { float4 p : POSITION; float2 uv : TEXCOORD0; };
V VS(float3 p : POSITION, float2 uv : TEXCOORD0)
{   // D3D9: texel centres are half a pixel off the quad's uv (the tests render 16x8)
    V o; o.p = float4(p, 1); o.uv = uv + float2(0.5 / 16, 0.5 / 8); return o;
}
"""

BASIC = QUAD_VS + """
float gFreq = 3;
float gGain = 1;
float bend(float x) { return frac(x * gFreq); }
float4 make_tex(float2 Pos : POSITION, float2 PSize : PSIZE) : COLOR
{
    return float4(Pos.x * Pos.x, Pos.y, bend(Pos.x), PSize.x * 8);
}
texture T < string function = "make_tex"; int width = 16; int height = 8; >;
sampler2D S = sampler_state { Texture = <T>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(S, uv) * gGain; }
technique t { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def frontend(text):
    from fxc.effect.load import run_frontend
    return run_frontend(text=text)


def load(text):
    import fxc
    return fxc.load(None, text=text)


def shader_of(eff, name):
    return next(t for t in eff.textures if t.name == name).texture_shader


def fill_of(eff, name, values=None, kind=None, fmt="A8R8G8B8"):
    """The levels the runtime uploads (stored in `fmt`), without GL."""
    from fxc.back.reference import compile_texture_shader_reference
    from fxc.runtime import formats as F
    from fxc.runtime import texture_fill as TF
    ts = shader_of(eff, name)
    ref = compile_texture_shader_reference(eff, ts)
    assert ref is not None
    raw = TF.fill(ref, ts, values or {}, kind)
    return raw, TF.store_levels(raw, F.lookup(fmt))


F32 = 1e-6  # the fill computes in D3DX's float32: ~6e-8 relative per operation on values ~1


def unorm8(v):
    """D3DX's UNORM8 store: clamp, v * 255 + 0.5 truncated (NaN -> 0)."""
    return np.floor(np.clip(np.nan_to_num(v, nan=0.0), 0, 1) * 255 + 0.5) / 255


def centres(n):
    return (np.arange(n) + 0.5) / n


# ============================================================================ effect model
def test_record_2d_defaults_and_reads():
    eff = load(BASIC)
    ts = shader_of(eff, "T")
    assert (ts.function, ts.kind, ts.width, ts.height, ts.depth, ts.target) == ("make_tex", "2d", 16, 8, 1, "tx_1_0")
    assert ts.levels == 5  # 16x8, 8x4, 4x2, 2x1, 1x1
    assert ts.reads == ["gFreq"]  # through bend(); gGain is the pixel shader's
    assert ts.functions == ["float bend(float)", "float4 make_tex(float2, float2)"]
    js = next(t for t in eff.to_json()["textures"] if t["name"] == "T")["texture_shader"]
    assert js == {"function": "make_tex", "kind": "2d", "width": 16, "height": 8, "depth": 1, "target": "tx_1_0",
                  "levels": 5, "reads": ["gFreq"], "functions": ts.functions}
    plain = load(QUAD_VS + "texture U; technique t { pass p { VertexShader = compile vs_2_0 VS(); } }")
    assert plain.textures[0].texture_shader is None


@pytest.mark.parametrize("decl,kind,size,levels", [
    ('texture T < string function = "f3"; >;', "2d", (64, 64, 1), 7),  # EffectEdit's 64 default
    ('texture T < string function = "f3"; string TextureType = "VOLUME"; int width = 8; >;', "3d", (8, 64, 64), 7),
    ('texture T < string function = "f3"; string type = "volume"; int width = 8; int height = 4; int depth = 2; >;',
     "3d", (8, 4, 2), 4),
    ('texture T < string function = "f3"; string TextureType = "CUBE"; int width = 16; int height = 3; >;',
     "cube", (16, 16, 1), 5),
    ('texture T < string function = "f3"; string ResourceType = "3D"; int width = 4; int height = 4; int depth = 4; >;',
     "3d", (4, 4, 4), 3),
    ('texture3D T < string function = "f3"; int width = 2; int height = 2; int depth = 2; >;', "3d", (2, 2, 2), 2),
    ('textureCUBE T < string FUNCTION = "f3"; int Width = 4; >;', "cube", (4, 4, 1), 3),
    ('texture T < string function = "f3"; int width = 32; int height = 1; int MipLevels = 1; >;', "2d", (32, 1, 1), 1),
    ('texture T < string function = "f3"; int width = 32; int height = 32; int MipLevels = 3; >;', "2d", (32, 32, 1), 3),
])
def test_record_kinds_and_sizes(decl, kind, size, levels):
    r = frontend("float4 f3(float3 Pos : POSITION) : COLOR { return float4(Pos, 1); }\n" + decl)
    assert not r.diagnostics.items, r.diagnostics.render()
    ts = shader_of(r.effect, "T")
    assert (ts.kind, (ts.width, ts.height, ts.depth), ts.levels) == (kind, size, levels)


FN_OK = "float4 ok(float2 Pos : POSITION, float2 PSize : PSIZE) : COLOR { return float4(Pos, PSize); }\n"


@pytest.mark.parametrize("src,line,fragment", [
    ('texture T < string function = "missing"; >;', 2, "texture shader function 'missing' is not defined"),
    ('texture T < int function = 3; >;', 2, "must be a string"),
    ('float4 f(float2 uv : TEXCOORD0) : COLOR { return 1; }\ntexture T < string function = "f"; >;', 2,
     "parameter 'uv' has semantic TEXCOORD0"),
    ('float4 f(float2 Pos : POSITION, out float4 c : COLOR1) : COLOR { c = 0; return 1; }\n'
     'texture T < string function = "f"; >;', 2, "is an output"),
    ('float4 f(float2 s : PSIZE) : COLOR { return 1; }\ntexture T < string function = "f"; >;', 2,
     "no POSITION input"),
    ('float4 f(float2 a : POSITION, float2 b : POSITION) : COLOR { return 1; }\ntexture T < string function = "f"; >;',
     2, "two POSITION parameters"),
    ('struct C { float4 c : COLOR; };\nC f(float2 a : POSITION) { C o; o.c = 1; return o; }\n'
     'texture T < string function = "f"; >;', 3, "returns C, not a colour"),
    ('float4 f(int2 a : POSITION) : COLOR { return 1; }\ntexture T < string function = "f"; >;', 2,
     "is int2, not a float vector"),
    ('float4 f(float2 a : POSITION) : DEPTH { return 1; }\ntexture T < string function = "f"; >;', 2,
     "semantic DEPTH, not COLOR"),
    ('texture T < string function = "ok"; int width = 0; >;', 2, "width must be a whole number"),
    ('texture T < string function = "ok"; float height = 2.5; >;', 2, "height must be a whole number"),
    ('texture T < string function = "ok"; string width = "big"; >;', 2, "width must be a whole number"),
    ('texture T < string function = "ok"; int width = 8192; int height = 8192; >;', 2, "too big"),
    ('texture T < string function = "ok"; string TextureType = "VOLUME"; int width = 4096; int height = 1; '
     'int depth = 1; >;', 2, "at most 2048 texels a side"),
    ('texture T < string function = "ok"; string TextureType = "CUBE"; int width = 2048; >;', 2, "too big"),
    ('texture T < string function = "ok"; string target = "ps_2_0"; >;', 2, "tx_1_0 is used"),
    ('texture T < string function = "ok"; string TextureType = "1D"; >;', 2, "a 2D texture is made"),
    ('texture U; sampler2D S = sampler_state { Texture = <U>; };\n'
     'float4 f(float2 a : POSITION) : COLOR { return tex2D(S, a); }\ntexture T < string function = "f"; >;', 3,
     "cannot sample textures"),
])
def test_problems_are_located_fx1010_warnings(src, line, fragment):
    r = frontend(FN_OK + src)
    items = r.diagnostics.items
    assert not r.diagnostics.has_errors, r.diagnostics.render()
    hits = [d for d in items if d.code == "FX1010" and d.severity == "warning"]
    assert len(hits) == 1, r.diagnostics.render()
    assert fragment in hits[0].message, hits[0].message
    assert hits[0].loc is not None and hits[0].loc.line_col[0] == line, r.diagnostics.render()


def test_fxc_check_exits_0_with_texture_shader_warnings(tmp_path):
    p = tmp_path / "t.fx"
    p.write_text(FN_OK + 'texture T < string function = "nope"; >;\n', encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "fxc", "check", str(p)], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "warning FX1010: texture 'T': texture shader function 'nope' is not defined" in r.stderr
    assert "^~~~~~" in r.stderr  # with a caret under the name


def test_info_lists_texture_shader_and_its_parameters():
    from fxc.app.info import format_effect
    text = format_effect(load(BASIC))
    assert "texture shader=make_tex (2d 16x8, 5 levels, tx_1_0)" in text
    assert "float gFreq = 3.0\n    used by: texture shader of T" in text


# ============================================================================ code generation
def test_function_is_not_emitted_into_glsl_unless_a_pass_calls_it():
    from fxc.back.glsl import compile_effect
    eff = load(BASIC)
    pp = compile_effect(eff)[("t", "p")]
    assert "make_tex" not in pp.fragment and "bend" not in pp.fragment
    assert pp.report["texture_shader_functions"] == ["float bend(float)", "float4 make_tex(float2, float2)"]
    assert not any("make_tex" in f or "bend" in f for f in pp.report["functions"])
    # a pass that calls the helper itself emits it (and it is no longer "left out")
    both = load(BASIC.replace("return tex2D(S, uv) * gGain;", "return tex2D(S, uv) * bend(uv.x);"))
    pp = compile_effect(both)[("t", "p")]
    assert "bend(" in pp.fragment and "make_tex" not in pp.fragment
    assert pp.report["texture_shader_functions"] == ["float4 make_tex(float2, float2)"]
    # effects without texture shaders keep the report as it was
    plain = load(QUAD_VS + "float4 PS() : COLOR { return 1; }\n"
                 "technique t { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }")
    assert "texture_shader_functions" not in compile_effect(plain)[("t", "p")].report


# ============================================================================ D3DXFill semantics
def test_2d_texel_centres_psize_and_every_level_at_its_own_centres():
    eff = load(BASIC)
    raw, stored = fill_of(eff, "T", {"gFreq": np.array([3.0])})
    assert [a.shape for a in raw] == [(8, 16, 4), (4, 8, 4), (2, 4, 4), (1, 2, 4), (1, 1, 4)]
    for a, (w, h) in zip(raw, [(16, 8), (8, 4), (4, 2), (2, 1), (1, 1)]):
        v, u = np.meshgrid(centres(h), centres(w), indexing="ij")
        want = np.stack([u * u, v, np.mod(u * 3, 1.0), np.full_like(u, 8.0 / w)], axis=-1)
        np.testing.assert_allclose(a, want, rtol=0, atol=F32)  # evaluated, not a box filter of level 0
    np.testing.assert_array_equal(stored[0], unorm8(raw[0]))
    # a box filter of level 0 would differ: u^2 averaged is not (centre)^2
    assert abs(raw[1][0, 0, 0] - raw[0][:2, :2, 0].mean()) > 1e-4


def test_inputs_are_zero_padded_registers_and_results_become_float4():
    src = ("float4 f(float4 Pos : POSITION, float4 PSize : PSIZE) : COLOR "
           "{ return float4(Pos.z, Pos.w, PSize.z, PSize.w) * 100 + Pos.x; }\n"
           "float g(float3 Pos : POSITION) : COLOR { return Pos.x; }\n"
           "float2 h(float2 Pos : POSITION) : COLOR { return Pos; }\n"
           'texture A < string function = "f"; int width = 2; int height = 2; >;\n'
           'texture B < string function = "g"; int width = 2; int height = 1; >;\n'
           'texture C < string function = "h"; int width = 2; int height = 1; >;\n')
    eff = load(src)
    a = fill_of(eff, "A")[0][0]
    np.testing.assert_allclose(a[0, 0], [0.25] * 4)  # z = w = 0: D3DX's registers (x, y, 0, 0)
    b = fill_of(eff, "B")[0][0]
    np.testing.assert_allclose(b[0, 1], [0.75] * 4)  # a scalar colour splats
    c = fill_of(eff, "C")[0][0]
    np.testing.assert_allclose(c[0, 1], [0.75, 0.5, 0, 1])  # a float2 is padded with 0, w = 1


def test_volume_centres_psize_and_levels():
    src = ("float4 f(float3 Pos : POSITION, float3 PSize : PSIZE) : COLOR { return float4(Pos, PSize.z); }\n"
           'texture V < string function = "f"; string TextureType = "VOLUME"; int width = 4; int height = 2; '
           'int depth = 8; >;\n')
    raw, stored = fill_of(load(src), "V")
    assert [a.shape for a in raw] == [(8, 2, 4, 4), (4, 1, 2, 4), (2, 1, 1, 4), (1, 1, 1, 4)]
    for a in raw:
        d, h, w = a.shape[:3]
        z, y, x = np.meshgrid(centres(d), centres(h), centres(w), indexing="ij")
        np.testing.assert_allclose(a, np.stack([x, y, z, np.full_like(x, 1.0 / d)], axis=-1), rtol=0, atol=F32)


# D3D's cube faces: the direction through the centre of texel (x, y) of face f, u = (x + .5)/s*2-1
D3D_FACES = [lambda u, v: (1, -v, -u), lambda u, v: (-1, -v, u), lambda u, v: (u, 1, v),
             lambda u, v: (u, -1, -v), lambda u, v: (u, -v, 1), lambda u, v: (-u, -v, -1)]


def test_cube_positions_follow_d3d_faces_and_psize():
    src = ("float4 f(float3 Pos : POSITION, float3 PSize : PSIZE) : COLOR { return float4(Pos, 0); }\n"
           "float4 g(float3 Pos : POSITION, float3 PSize : PSIZE) : COLOR { return float4(PSize, 0); }\n"
           'texture C < string function = "f"; string TextureType = "CUBE"; int width = 4; >;\n'
           'texture P < string function = "g"; string TextureType = "CUBE"; int width = 4; >;\n')
    eff = load(src)
    raw = fill_of(eff, "C")[0]
    assert [a.shape for a in raw] == [(6, 4, 4, 4), (6, 2, 2, 4), (6, 1, 1, 4)]
    for a in raw:
        s = a.shape[1]
        v, u = np.meshgrid(centres(s) * 2 - 1, centres(s) * 2 - 1, indexing="ij")
        for f in range(6):
            want = np.stack([np.broadcast_to(np.asarray(c, float), u.shape) for c in D3D_FACES[f](u, v)], axis=-1)
            np.testing.assert_allclose(a[f, ..., :3], want, rtol=0, atol=F32)  # not normalised
    ps = fill_of(eff, "P")[0][0]
    g = 2.0 / 4
    for f in range(6):
        want = [g, g, g]
        want[f // 2] = 0.0  # nothing varies along the face's own axis
        np.testing.assert_allclose(ps[f, 1, 2, :3], want)


def test_cube_texels_are_where_texcube_reads_their_direction():
    """Point-sampling the filled cube at each texel's own Pos returns that texel: the face
    layout agrees with the samplers' (the reference's texCUBE, which GL's matches)."""
    from fxc.back.reference_intrinsics import SampledTexture
    from fxc.effect.sampler_desc import describe
    src = ("float4 f(float3 Pos : POSITION) : COLOR { return float4(Pos * 0.5 + 0.5, 1); }\n"
           'texture C < string function = "f"; string TextureType = "CUBE"; int width = 8; int MipLevels = 1; >;\n')
    raw = fill_of(load(src), "C")[0]
    tex = SampledTexture(raw, describe([]), "CUBE")
    dirs = raw[0][..., :3].reshape(-1, 3) * 2 - 1
    got = tex.sample(dirs)
    np.testing.assert_allclose(got, raw[0].reshape(-1, 4), atol=1e-12)


def test_volume_read_through_a_2d_sampler_fills_its_first_slice():
    src = ("float4 f(float3 Pos : POSITION, float3 PSize : PSIZE) : COLOR { return float4(Pos, PSize.z); }\n"
           'texture V < string function = "f"; string TextureType = "VOLUME"; int width = 4; int height = 1; >;\n')
    raw = fill_of(load(src), "V", kind="2d")[0]
    assert raw[0].shape == (1, 4, 4)
    np.testing.assert_allclose(raw[0][0, :, 0], centres(4))
    np.testing.assert_allclose(raw[0][0, :, 2:], [[0.5 / 64, 1 / 64]] * 4)  # depth 64: EffectEdit's default


def test_store_levels_rounds_as_d3dx():
    from fxc.runtime import formats as F
    from fxc.runtime.texture_fill import store_levels
    v = np.array([[[0.5 / 255, 1.5 / 255, np.nan, 1.25], [-0.5, 0.2, 0.99999, np.inf]]])
    (s8,) = store_levels([v], F.FORMATS["A8R8G8B8"])
    np.testing.assert_array_equal(s8 * 255, [[[1, 2, 0, 255], [0, 51, 255, 255]]])  # half rounds up (D3DX)
    (s16,) = store_levels([v], F.FORMATS["A16B16G16R16"])
    assert s16[0, 0, 0] * 65535 == 129  # 0.5/255 * 65535 = 128.5 -> 129
    (h,) = store_levels([np.array([[[1 / 3, 70000, -2.0, 0.1]]])], F.FORMATS["A16B16G16R16F"])
    assert h[0, 0, 0] == float(np.float16(1 / 3)) and h[0, 0, 1] == np.inf and h[0, 0, 2] == -2.0
    (r,) = store_levels([np.array([[[0.3, 0.6, 0.9, 0.1]]])], F.FORMATS["R32F"])
    np.testing.assert_allclose(r, [[[np.float32(0.3), 0, 0, 1]]])  # missing channels as D3D reads them


def test_arithmetic_is_float32_as_on_d3dx():
    """D3DX's texture-shader virtual machine computes in float32 (as its preshaders): 0.57 * 100
    is 57.0 there, 56.99999999999999 in float64."""
    src = ("float gK = 0.57;\n"
           "float4 f(float2 Pos : POSITION) : COLOR { int i = (int)(gK * 100); return i / 255.0; }\n"
           'texture T < string function = "f"; int width = 1; int height = 1; >;\n')
    raw, stored = fill_of(load(src), "T")
    assert raw[0][0, 0, 0] * 255 == pytest.approx(57.0)
    assert stored[0][0, 0, 0] * 255 == 57
    assert int(0.57 * 100) == 56  # what a float64 evaluation would have stored


def test_parameters_the_function_reads_change_the_texels():
    eff = load(BASIC)
    a = fill_of(eff, "T", {"gFreq": np.array([3.0])})[0][0]
    b = fill_of(eff, "T", {"gFreq": np.array([5.0])})[0][0]
    assert not np.allclose(a[..., 2], b[..., 2])
    np.testing.assert_allclose(b[0, :, 2], np.mod(centres(16) * 5, 1.0), rtol=0, atol=F32)
    c = fill_of(eff, "T", {})[0][0]  # absent: the parameter's default
    np.testing.assert_allclose(c, a)


# ============================================================================ noise
def _improved_noise_scalar(x, y, z, perm):
    """A plain scalar transcription of improved Perlin noise over fxc's permutation."""
    import math

    def fade(t):
        return t * t * t * (t * (t * 6 - 15) + 10)

    def grad(h, x, y, z):
        h &= 15
        u = x if h < 8 else y
        v = y if h < 4 else (x if h in (12, 14) else z)
        return (u if h & 1 == 0 else -u) + (v if h & 2 == 0 else -v)

    def lerp(t, a, b):
        return a + t * (b - a)

    X, Y, Z = (int(math.floor(c)) & 255 for c in (x, y, z))
    x, y, z = x - math.floor(x), y - math.floor(y), z - math.floor(z)
    u, v, w = fade(x), fade(y), fade(z)
    p = perm
    A = p[X] + Y
    AA, AB = p[A] + Z, p[A + 1] + Z
    B = p[X + 1] + Y
    BA, BB = p[B] + Z, p[B + 1] + Z
    return lerp(w, lerp(v, lerp(u, grad(p[AA], x, y, z), grad(p[BA], x - 1, y, z)),
                        lerp(u, grad(p[AB], x, y - 1, z), grad(p[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p[AA + 1], x, y, z - 1), grad(p[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(p[AB + 1], x, y - 1, z - 1), grad(p[BB + 1], x - 1, y - 1, z - 1))))


def test_perlin_noise_is_improved_noise():
    from fxc.back.reference_intrinsics import _PERM, perlin_noise
    perm = [int(v) for v in _PERM]
    assert sorted(perm[:256]) == list(range(256)) and perm[256:] == perm[:256]
    rng = np.random.default_rng(7)
    pts = rng.uniform(-300, 300, (400, 3))
    got = perlin_noise(pts)
    want = [_improved_noise_scalar(*p, perm) for p in pts]
    np.testing.assert_allclose(got, want, atol=1e-12)
    np.testing.assert_allclose(perlin_noise(pts[:, :2]), [_improved_noise_scalar(x, y, 0.0, perm) for x, y in pts[:, :2]],
                               atol=1e-12)  # fewer coordinates: padded with 0
    assert np.all(perlin_noise(np.floor(pts)) == 0)  # 0 on the lattice
    big = perlin_noise(rng.uniform(-50, 50, (20000, 4)))
    assert np.abs(big).max() < 1.2 and big.std() > 0.2  # 4D: gradient noise too, about [-1, 1]
    np.testing.assert_allclose(perlin_noise(pts + 256), got, atol=1e-9)  # period 256
    e = 1e-6  # continuous (C2 fade): tiny steps, tiny changes
    assert np.abs(perlin_noise(pts + e) - got).max() < 1e-4
    assert np.isnan(perlin_noise(np.array([[np.inf, 0, 0]])))[0]


def test_noise_is_perlin_in_texture_shaders_and_0_in_pixel_shaders():
    from fxc.back.reference import compile_pass_reference
    from fxc.back.reference_intrinsics import perlin_noise
    src = QUAD_VS + """
float4 f(float2 Pos : POSITION) : COLOR { return noise(Pos * 8) * 0.5 + 0.5; }
texture T < string function = "f"; int width = 8; int height = 8; >;
float4 PS(float2 uv : TEXCOORD0) : COLOR { return noise(uv * 8) * 0.5 + 0.5; }
technique t { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""
    eff = load(src)
    raw = fill_of(eff, "T")[0][0]
    v, u = np.meshgrid(centres(8), centres(8), indexing="ij")
    want = perlin_noise(np.stack([u.ravel(), v.ravel()], axis=1) * 8) * 0.5 + 0.5
    np.testing.assert_allclose(raw[..., 0].ravel(), want, rtol=0, atol=F32)
    assert raw[..., 0].std() > 0.05
    rp = compile_pass_reference(eff, "t", "p")
    res = rp.run_pixel({("TEXCOORD", 0): np.stack([u, v], axis=-1)}, grid=(8, 8))
    np.testing.assert_allclose(res.outputs[("COLOR", 0)], 0.5)  # as the GLSL backend: noise() is 0


def test_volume_noise_in_the_nvidia_style_does_not_crash():
    # our own writing, in the style of the NVIDIA library's noise_3d volume
    src = """
#define NOISE_SCALE 4
float4 noise_3d(float3 Pos : POSITION) : COLOR
{
    float4 n = (float4)0;
    for (int i = 1; i < 32; i += i) {
        n.r += noise(Pos * NOISE_SCALE * i) / i;
        n.g += noise((Pos + 1) * NOISE_SCALE * i) / i;
        n.b += noise((Pos + 2) * NOISE_SCALE * i) / i;
        n.a += noise((Pos + 3) * NOISE_SCALE * i) / i;
    }
    return n + 0.5;
}
texture NoiseTex < string TextureType = "VOLUME"; string function = "noise_3d"; string UIWidget = "None";
                   int width = 16; int height = 16; int depth = 16; >;
"""
    raw, stored = fill_of(load(src), "NoiseTex")
    assert len(raw) == 5 and raw[0].shape == (16, 16, 16, 4)
    assert np.isfinite(raw[0]).all() and 0.15 < raw[0].std() < 0.5
    assert 0.3 < stored[0].mean() < 0.7


# ============================================================================ runtime (GL)
@pytest.fixture(scope="module")
def rt():
    r = gl_runtime(size=(16, 8))
    yield r
    r.release()


LOD = """
float2 gHalf = { 0.03125, 0.0625 };
float gLod = 0;
struct V { float4 p : POSITION; float2 uv : TEXCOORD0; };
V VS(float3 p : POSITION, float2 uv : TEXCOORD0) { V o; o.p = float4(p, 1); o.uv = uv + gHalf; return o; }
float4 make_tex(float2 Pos : POSITION, float2 PSize : PSIZE) : COLOR
{
    return float4(Pos.x * Pos.x, Pos.y, frac(Pos.x * 3), PSize.x * 8);
}
texture T < string function = "make_tex"; int width = 16; int height = 8; >;
sampler2D S = sampler_state { Texture = <T>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2Dlod(S, float4(uv, 0, gLod)); }
technique t { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def test_runtime_uploads_every_level_and_samples_it(rt):
    """Each level, read back through tex2Dlod at its own size, is the level D3DX fills."""
    eff = load(LOD)
    _, stored = fill_of(eff, "T")
    try:
        for i, want in enumerate(stored):
            h, w = want.shape[:2]
            frame = rt.render(eff, mesh="quad", size=(w, h), params={"gLod": i, "gHalf": (0.5 / w, 0.5 / h)})
            assert not frame.diagnostics, [str(d) for d in frame.diagnostics]
            np.testing.assert_allclose(np.asarray(frame), want, rtol=0, atol=1e-6)  # the 8-bit codes, exactly
        t = rt._state(eff).textures["T"]
        assert t.mips and t.level_count == 5 and t.tex_kind == "2d"
        for a, b in zip(t.data.levels, stored):  # what the reference samples: the same levels
            np.testing.assert_array_equal(a, b.astype(np.float32))
    finally:
        rt.size = (16, 8)
        rt.release_effect(eff)


def test_runtime_remakes_the_texture_only_when_a_parameter_it_reads_changes(rt, monkeypatch):
    from fxc.runtime import texture_fill
    calls = []
    real = texture_fill.fill
    monkeypatch.setattr(texture_fill, "fill", lambda *a, **k: calls.append(1) or real(*a, **k))
    eff = load(BASIC)
    a = np.asarray(rt.render(eff, mesh="quad"))
    b = np.asarray(rt.render(eff, mesh="quad"))
    assert len(calls) == 1 and np.array_equal(a, b)
    c = np.asarray(rt.render(eff, mesh="quad", params={"gGain": 0.5}))  # the pixel shader's: no refill
    assert len(calls) == 1 and np.allclose(c, a * 0.5, atol=1 / 255)
    d = np.asarray(rt.render(eff, mesh="quad", params={"gFreq": 7}))  # read by the texture shader
    assert len(calls) == 2
    np.testing.assert_allclose(d[0, :, 2], unorm8(np.mod(centres(16) * 7, 1.0)), atol=1e-6)
    np.asarray(rt.render(eff, mesh="quad", params={"gFreq": 7}))
    assert len(calls) == 2  # the same value again: cached
    np.asarray(rt.render(eff, mesh="quad"))
    assert len(calls) == 3  # back to the default: a new value
    rt.release_effect(eff)


def test_an_override_replaces_the_texture_shader(rt, monkeypatch):
    from fxc.runtime import texture_fill
    monkeypatch.setattr(texture_fill, "fill", lambda *a, **k: pytest.fail("filled despite the override"))
    eff = load(BASIC)
    img = np.zeros((8, 16, 4), np.float32)
    img[..., 1] = 1.0
    img[..., 3] = 1.0
    frame = rt.render(eff, mesh="quad", textures={"T": img})
    np.testing.assert_allclose(np.asarray(frame), img, atol=1e-6)
    rt.release_effect(eff)


def test_an_unusable_texture_shader_renders_a_placeholder_with_a_warning(rt):
    eff = load(BASIC.replace('string function = "make_tex"', 'string function = "no_such_function"'))
    frame = rt.render(eff, mesh="quad")
    codes = [(d.code, d.severity) for d in frame.diagnostics]
    assert codes == [("FX1010", "warning")], [str(d) for d in frame.diagnostics]
    assert "checker placeholder" in frame.diagnostics[0].message
    rt.release_effect(eff)


def test_a_function_the_reference_cannot_run_is_a_run_time_warning(rt):
    src = BASIC.replace("float bend(float x) { return frac(x * gFreq); }",
                        "float bend(float x) { return x < 0.5 ? frac(x * gFreq) : bend(x - 0.5); }")
    eff = load(src)
    frame = rt.render(eff, mesh="quad")
    codes = {d.code for d in frame.diagnostics if d.severity == "warning"}
    assert codes == {"FX5000"}, [str(d) for d in frame.diagnostics]
    assert "recursion" in frame.diagnostics[0].message and frame.diagnostics[0].loc is not None
    rt.release_effect(eff)


def test_volume_shader_through_a_2d_sampler_uses_its_first_slice(rt):
    src = QUAD_VS + """
float4 f(float3 Pos : POSITION) : COLOR { return float4(Pos, 1); }
texture Vol < string TextureType = "VOLUME"; string function = "f"; int width = 16; int height = 1; int depth = 4; >;
sampler2D S = sampler_state { Texture = <Vol>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(S, uv); }
technique t { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""
    eff = load(src)
    frame = rt.render(eff, mesh="quad")
    assert [d.code for d in frame.diagnostics] == ["FX4004"]
    img = np.asarray(frame)
    np.testing.assert_allclose(img[3, :, 0], unorm8(centres(16)), atol=1e-6)
    np.testing.assert_allclose(img[3, :, 2], unorm8(0.125), atol=1e-6)
    rt.release_effect(eff)


def test_reference_backend_samples_the_same_levels(rt):
    """A minified, trilinearly filtered texture shader texture: the float64 reference samples
    the levels as uploaded (evaluated per level), so it agrees with GL within filtering."""
    src = QUAD_VS + """
float4 f(float2 Pos : POSITION, float2 PSize : PSIZE) : COLOR
{ return float4(frac(Pos.x * 5), Pos.y * Pos.y, sin(Pos.x * 20) * 0.5 + 0.5, 1); }
texture T < string function = "f"; int width = 64; int height = 64; >;
sampler2D S = sampler_state { Texture = <T>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };
float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(S, uv); }
technique t { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""
    eff = load(src)
    frame = rt.render(eff, mesh="quad", reference=True)
    assert not frame.diagnostics, [str(d) for d in frame.diagnostics]  # the texture, no placeholder
    assert np.asarray(frame)[..., 1].std() > 0.1
    err = frame.reference.errors[0]
    assert err.source == "reference" and err.max_abs < 4 / 255, frame.reference.table()
    rt.release_effect(eff)


CUBE_AND_VOLUME = QUAD_VS + """
float4 dir_colour(float3 Pos : POSITION) : COLOR { return float4(Pos * 0.5 + 0.5, 1); }
float4 box_colour(float3 Pos : POSITION, float3 PSize : PSIZE) : COLOR { return float4(Pos, PSize.z * 4); }
texture C < string function = "dir_colour"; string TextureType = "CUBE"; int width = 8; >;
texture B < string function = "box_colour"; string TextureType = "VOLUME"; int width = 8; int height = 4;
            int depth = 4; >;
samplerCUBE SC = sampler_state { Texture = <C>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };
sampler3D SB = sampler_state { Texture = <B>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };
float3 direction(float2 uv) { float a = uv.x * 6.2831853; float b = (uv.y - 0.5) * 3.0; return float3(cos(a), b, sin(a)); }
float4 CubePS(float2 uv : TEXCOORD0) : COLOR { return texCUBElod(SC, float4(direction(uv), 0)); }
float4 VolPS(float2 uv : TEXCOORD0) : COLOR { return tex3Dlod(SB, float4(uv, uv.x * 0.7 + 0.1, 0)); }
technique Cube { pass p { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 CubePS(); } }
technique Volume { pass p { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 VolPS(); } }
"""


def test_cube_and_volume_texture_shaders_upload_and_sample(rt):
    from fxc.back.reference_intrinsics import SampledTexture
    from fxc.effect.sampler_desc import describe
    eff = load(CUBE_AND_VOLUME)
    point = describe([{"name": "MinFilter", "value": "point"}, {"name": "MagFilter", "value": "point"},
                      {"name": "MipFilter", "value": "point"}])
    v, u = np.meshgrid(centres(8), centres(16), indexing="ij")  # the quad's uv at pixel centres
    try:
        _, cube = fill_of(eff, "C")
        frame = rt.render(eff, "Cube", mesh="quad")
        assert not frame.diagnostics, [str(d) for d in frame.diagnostics]
        a, b = u * 6.2831853, (v - 0.5) * 3.0
        dirs = np.stack([np.cos(a), b, np.sin(a)], axis=-1).reshape(-1, 3)
        want = SampledTexture(cube, point, "CUBE").sample(dirs, lod=np.zeros(len(dirs))).reshape(8, 16, 4)
        np.testing.assert_allclose(np.asarray(frame), want, rtol=0, atol=1e-6)
        t = rt._state(eff).textures["C"]
        assert (t.tex_kind, t.level_count, len(t.data.levels)) == ("cube", 4, 4)

        _, vol = fill_of(eff, "B")
        frame = rt.render(eff, "Volume", mesh="quad")
        assert not frame.diagnostics, [str(d) for d in frame.diagnostics]
        w = u * 0.7 + 0.1
        ix, iy, iz = (np.floor(u * 8).astype(int), np.floor(v * 4).astype(int), np.floor(w * 4).astype(int))
        np.testing.assert_allclose(np.asarray(frame), vol[0][iz, iy, ix], rtol=0, atol=1e-6)
        t = rt._state(eff).textures["B"]
        assert (t.tex_kind, t.level_count, len(t.data.levels)) == ("3d", 4, 4)
    finally:
        rt.release_effect(eff)


def test_texture_shaders_read_through_other_sampler_kinds(rt):
    """As texture files (D3DX's loader rules): a cube shader through a 2D sampler gives its +X
    face, a 2D shader through a 3D sampler a one-slice volume, a 2D shader through a cube
    sampler the checker (FX1010)."""
    src = QUAD_VS + """
float4 f3(float3 Pos : POSITION) : COLOR { return float4(Pos * 0.5 + 0.5, 1); }
float4 f2(float2 Pos : POSITION) : COLOR { return float4(Pos, 0.25, 1); }
texture C < string function = "f3"; string TextureType = "CUBE"; int width = 16; >;
texture P < string function = "f2"; int width = 16; int height = 8; >;
sampler2D S2 = sampler_state { Texture = <C>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
sampler3D S3 = sampler_state { Texture = <P>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
samplerCUBE SC = sampler_state { Texture = <P>; };
float4 A(float2 uv : TEXCOORD0) : COLOR { return tex2D(S2, uv); }
float4 B(float2 uv : TEXCOORD0) : COLOR { return tex3D(S3, float3(uv, 0.5)); }
float4 K(float2 uv : TEXCOORD0) : COLOR { return texCUBE(SC, float3(uv, 1)); }
technique TA { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 A(); } }
technique TB { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 B(); } }
technique TK { pass p { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 K(); } }
"""
    eff = load(src)
    try:
        _, cube = fill_of(eff, "C")
        frame = rt.render(eff, "TA", mesh="quad")
        assert [d.code for d in frame.diagnostics] == ["FX4004"] and "+X face" in frame.diagnostics[0].message
        # the +X face (16x16) read at the quad's texel centres: rows 0.5/8 apart land on every other row
        np.testing.assert_allclose(np.asarray(frame), cube[0][0][1::2], rtol=0, atol=1e-6)
        _, flat = fill_of(eff, "P")
        frame = rt.render(eff, "TB", mesh="quad")
        assert [d.code for d in frame.diagnostics] == ["FX4004"]
        np.testing.assert_allclose(np.asarray(frame), flat[0], rtol=0, atol=1e-6)
        frame = rt.render(eff, "TK", mesh="quad")
        assert [d.code for d in frame.diagnostics] == ["FX1010"] and frame.placeholders == {"P": frame.placeholders["P"]}
    finally:
        rt.release_effect(eff)
