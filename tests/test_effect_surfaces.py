"""The detailed-surface effects of the paper's section 6 / 6.1: effects/bump.fx (BumpMapping),
effects/normalmap.fx (NormalMapping, TextureOnly), effects/parallax.fx (ParallaxMapping,
ParallaxOcclusion).

Every technique is rendered on the screen-aligned quad (tests/effects_util.py: World = View =
Projection = identity, so world space is clip space; TANGENT = (1, 0, 0) = +u, BINORMAL =
(0, -1, 0) = +v = down the image, NORMAL = (0, 0, -1) toward the eye) into an RGBA32F target
and compared, pixel by pixel, with a float64 numpy transcription.  The references light in
*world space* with the quad's known tangent frame (the normal map's x along T, y along B, z
along N), not by copying the shaders' tangent-space trick, so a wrong sign anywhere in the
tangent frame, the eye or light vectors or the normal-map decoding fails them.

Textures are small synthetic float32 arrays (32x32, drawn at 128x128, so every read is a
magnification of mip 0) passed through `textures=`: an analytic height field
h(u, v) = 0.5 + 0.25 sin(2 pi k u) cos(2 pi k v) and its exact normal map.  They are not
multiples of 1/255, so the runtime keeps them as float textures (no 8-bit filtering).

Tolerance 1e-4 (RGBA32F): float32 shader arithmetic, float32 bilinear weights, normalize and
pow(x, shininess) with shininess 20 (whose derivative multiplies errors by up to 20); the
measured errors are below 1e-5 on llvmpipe.
"""
from __future__ import annotations

import numpy as np
import pytest

from tests.effects_util import assert_close, load, quad_inputs, quad_params, runtime, sample

W = H = 128          # render size
TS = 32              # texture size
K = 2                # height-field frequency (periods per texture)
TOL = 1e-4

EYE = np.array([0.25, -0.15, -2.0])
EYE_OBLIQUE = np.array([1.2, -0.8, -0.9])    # the parallax tests look at the quad at a slant
LIGHT = np.array([0.7, 0.9, -1.2])
LIGHT_COLOR = np.array([1.0, 0.95, 0.9])
AMBIENT = np.array([0.08, 0.1, 0.12])
KD, KS, SHININESS = 0.8, 0.5, 20.0

# the quad's tangent frame in world space
T = np.array([1.0, 0.0, 0.0])
B = np.array([0.0, -1.0, 0.0])
N = np.array([0.0, 0.0, -1.0])


# ---------------------------------------------------------------- synthetic textures

def _texel_uv(n=TS):
    c = (np.arange(n, dtype=np.float64) + 0.5) / n
    return np.meshgrid(c, c)


def height_field(k=K):
    u, v = _texel_uv()
    return 0.5 + 0.25 * np.sin(2 * np.pi * k * u) * np.cos(2 * np.pi * k * v)


def height_texture(h):
    return np.stack([h, h, h, np.ones_like(h)], -1).astype(np.float32)


def exact_normals(scale, k=K):
    """Unit tangent-space normals of the surface (u, v, scale * h(u, v)): (-s dh/du, -s dh/dv, 1)."""
    u, v = _texel_uv()
    w = 2 * np.pi * k
    hu = 0.25 * w * np.cos(w * u) * np.cos(w * v)
    hv = -0.25 * w * np.sin(w * u) * np.sin(w * v)
    n = np.stack([-scale * hu, -scale * hv, np.ones_like(u)], -1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def normal_texture(n, alpha=None):
    a = np.ones(n.shape[:2]) if alpha is None else alpha
    return np.concatenate([n * 0.5 + 0.5, a[..., None]], -1).astype(np.float32)


def color_texture():
    u, v = _texel_uv()
    c = np.stack([0.6 + 0.3 * np.sin(2 * np.pi * u), 0.5 + 0.3 * np.cos(2 * np.pi * v),
                  0.4 + 0.2 * np.sin(2 * np.pi * (u + v)), np.ones_like(u)], -1)
    return c.astype(np.float32)


# ---------------------------------------------------------------- float64 references

def _unit(x):
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def _dot(a, b):
    return np.sum(a * b, axis=-1)


def geometry(eye=EYE):
    """Per pixel: uv, world position, unit surface->light L and surface->eye V (world space)."""
    q = quad_inputs(W, H)
    P = np.stack([q["x"], q["y"], np.zeros_like(q["x"])], -1)
    return q["u"], q["v"], P, _unit(LIGHT - P), _unit(eye - P)


def to_tangent(x):
    return np.stack([_dot(x, T), _dot(x, B), _dot(x, N)], -1)


def phong_world(n_tangent, L, V, color):
    """phong.fx's model with the tangent-space normal moved to world space by the quad's frame."""
    n = _unit(n_tangent)
    n = n[..., :1] * T + n[..., 1:2] * B + n[..., 2:3] * N
    ndl = _dot(n, L)
    R = 2 * ndl[..., None] * n - L
    diff = np.clip(ndl, 0, 1)[..., None]
    spec = (np.clip(_dot(V, R), 0, 1) ** SHININESS)[..., None]
    rgb = spec * KS * LIGHT_COLOR + color[..., :3] * (AMBIENT + diff * KD * LIGHT_COLOR)
    return np.concatenate([rgb, np.ones(rgb.shape[:2] + (1,))], -1)


def lit_normal_map(uv, L, V, ctex, ntex):
    u, v = uv
    color = sample(ctex, u, v)
    n = sample(ntex, u, v)[..., :3] * 2 - 1
    return phong_world(n, L, V, color)


# ---------------------------------------------------------------- rendering

@pytest.fixture(scope="module")
def rt():
    r = runtime(size=(W, H), format="rgba32f")
    yield r
    r.release()


def scene_params(eff, eye=EYE, **extra):
    p = quad_params(eff)
    vi = np.eye(4)
    vi[3, :3] = eye         # ViewInverse row 3 = the eye (only the eye position is read)
    p["matVI"] = vi
    p.update(lightPosition=LIGHT, lightColor=LIGHT_COLOR, ambientLightColor=AMBIENT,
             materialKd=KD, materialKs=KS, materialShininess=SHININESS, UVTile=(1.0, 1.0))
    p.update(extra)
    return p


def _rigid_motion():
    """A rotation about (1, 2, 3) by 40 degrees and a translation, as an HLSL row-vector matrix."""
    a = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
    c, s = np.cos(np.radians(40)), np.sin(np.radians(40))
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    m = np.eye(4)
    m[:3, :3] = (np.eye(3) * c + s * k + (1 - c) * np.outer(a, a)).T
    m[3, :3] = (0.2, -0.1, 0.3)
    return m


MOVED = _rigid_motion()


def draw(rt, name, technique, textures, eye=EYE, world=None, **params):
    """Render on the quad.  `world`: a rigid World matrix applied to the object, and with it to
    the eye and the light, while WorldViewProjection stays the identity: the same pixels see the
    same geometry in other world coordinates, so the picture must not change (and a tangent
    frame that is not symmetric, unlike the quad's, shows a missing transpose)."""
    eff = load(name)
    p = scene_params(eff, eye, **params)
    if world is not None:
        def move(x):
            return np.append(np.asarray(x, np.float64), 1.0) @ world
        p["matW"] = world
        p["matVI"][3] = move(eye)
        p["lightPosition"] = move(p["lightPosition"])[:3]
    return np.asarray(rt.render(eff, technique, params=p, mesh="quad", textures=textures), np.float64)


def differs(got, want, what):
    err = np.abs(np.asarray(got, np.float64) - want)
    assert err.max() > 20 * TOL, f"{what}: the wrong convention is indistinguishable (max {err.max():.3g})"


# ---------------------------------------------------------------- normalmap.fx

def test_texture_only_is_the_texture(rt):
    ctex = color_texture()
    got = draw(rt, "normalmap.fx", "TextureOnly", {"colorTexture": ctex}, UVTile=(2.0, 1.0))
    u, v, *_ = geometry()
    want = sample(ctex, 2 * u, v)
    want[..., 3] = 1.0
    assert_close(got, want, TOL, "TextureOnly")
    differs(got, sample(ctex, u, v), "TextureOnly ignoring UVTile")


@pytest.mark.parametrize("world", [None, MOVED], ids=["identity", "moved"])
def test_normal_mapping_matches_world_space_phong(rt, world):
    ctex, ntex = color_texture(), normal_texture(exact_normals(0.08))
    got = draw(rt, "normalmap.fx", "NormalMapping", {"colorTexture": ctex, "normalTexture": ntex}, world=world)
    u, v, P, L, V = geometry()
    assert_close(got, lit_normal_map((u, v), L, V, ctex, ntex), TOL, "NormalMapping")
    # orientation: the same map read with the OpenGL green convention (+y up the image) ...
    flipped = ntex.copy()
    flipped[..., 1] = 1 - flipped[..., 1]
    differs(got, lit_normal_map((u, v), L, V, ctex, flipped), "NormalMapping vs flipped green")
    # ... or with x mirrored, or ignoring the map (the geometric normal), is clearly different
    mirrored = ntex.copy()
    mirrored[..., 0] = 1 - mirrored[..., 0]
    differs(got, lit_normal_map((u, v), L, V, ctex, mirrored), "NormalMapping vs mirrored red")
    flat = normal_texture(np.broadcast_to([0.0, 0.0, 1.0], ntex.shape[:2] + (3,)))
    differs(got, lit_normal_map((u, v), L, V, ctex, flat), "NormalMapping vs flat normal")


def test_normal_mapping_sees_the_light_side(rt):
    """Independent of any transcription: a bump's flank that faces the light is the bright one.
    The map tilts the left half's normals toward +u (right, where the light is) and the right
    half's toward -u; with a white texture and no specular the left half must be brighter."""
    n = np.zeros((TS, TS, 3))
    n[:, : TS // 2] = _unit(np.array([0.6, 0.0, 0.8]))
    n[:, TS // 2:] = _unit(np.array([-0.6, 0.0, 0.8]))
    white = np.ones((TS, TS, 4), np.float32) * np.float32(0.9)
    for light, brighter_left in (((3.0, 0.0, -0.5), True), ((-3.0, 0.0, -0.5), False)):
        got = draw(rt, "normalmap.fx", "NormalMapping", {"colorTexture": white, "normalTexture": normal_texture(n)},
                   lightPosition=light, materialKs=0.0)
        left, right = got[:, W // 8: 3 * W // 8, 0].mean(), got[:, 5 * W // 8: 7 * W // 8, 0].mean()
        assert (left > right + 0.1) == brighter_left, (light, left, right)
    # and +v (green) is down the image: normals tilted toward +v catch a light below the quad
    n = np.broadcast_to(_unit(np.array([0.0, 0.6, 0.8])), (TS, TS, 3))
    below = draw(rt, "normalmap.fx", "NormalMapping", {"colorTexture": white, "normalTexture": normal_texture(n)},
                 lightPosition=(0.0, -3.0, -0.5), materialKs=0.0)
    above = draw(rt, "normalmap.fx", "NormalMapping", {"colorTexture": white, "normalTexture": normal_texture(n)},
                 lightPosition=(0.0, 3.0, -0.5), materialKs=0.0)
    assert below[..., 0].mean() > above[..., 0].mean() + 0.1


# ---------------------------------------------------------------- bump.fx

def bump_reference(htex, ctex, bump_scale, u, v, L, V, sign_x=1.0, sign_y=1.0):
    texel = 1.0 / TS
    h0 = sample(htex, u, v)[..., 0]
    hu = sample(htex, u + texel, v)[..., 0]
    hv = sample(htex, u, v + texel)[..., 0]
    n = np.stack([-(hu - h0) * bump_scale * sign_x, -(hv - h0) * bump_scale * sign_y, np.ones_like(h0)], -1)
    return phong_world(n, L, V, sample(ctex, u, v))


@pytest.mark.parametrize("world", [None, MOVED], ids=["identity", "moved"])
def test_bump_mapping_matches_reference(rt, world):
    htex, ctex = height_texture(height_field()), color_texture()
    got = draw(rt, "bump.fx", "BumpMapping", {"colorTexture": ctex, "heightTexture": htex}, world=world,
               BumpScale=3.0, HeightMapSize=float(TS))
    u, v, P, L, V = geometry()
    assert_close(got, bump_reference(htex, ctex, 3.0, u, v, L, V), TOL, "BumpMapping")
    # orientation: a height read as depth, or a normal whose y is taken as up the image (the
    # OpenGL convention), or x mirrored, lights differently
    differs(got, bump_reference(htex, ctex, -3.0, u, v, L, V), "BumpMapping vs inverted height")
    differs(got, bump_reference(htex, ctex, 3.0, u, v, L, V, sign_y=-1.0), "BumpMapping vs +v up")
    differs(got, bump_reference(htex, ctex, 3.0, u, v, L, V, sign_x=-1.0), "BumpMapping vs mirrored u")


def test_bump_mapping_agrees_with_normal_mapping(rt):
    """The two effects share one convention: bump mapping with height h equals normal mapping
    with the map of the same normals.  Bilinear reads one texel apart are the bilinear read of
    the texel differences, so a map storing c * (-dh_u * s, -dh_v * s, 1) (not normalised: the
    shader normalises after filtering, as the bump shader does) gives the very same normals."""
    h = height_field()
    s = 3.0
    du = np.roll(h, -1, axis=1) - h
    dv = np.roll(h, -1, axis=0) - h
    n = np.stack([-du * s, -dv * s, np.ones_like(h)], -1)
    n *= 0.9 / np.abs(n).max()
    htex, ctex, ntex = height_texture(h), color_texture(), normal_texture(n)
    bump = draw(rt, "bump.fx", "BumpMapping", {"colorTexture": ctex, "heightTexture": htex},
                BumpScale=s, HeightMapSize=float(TS))
    nmap = draw(rt, "normalmap.fx", "NormalMapping", {"colorTexture": ctex, "normalTexture": ntex})
    assert_close(bump, nmap, TOL, "BumpMapping vs NormalMapping")
    flipped = ntex.copy()
    flipped[..., 1] = 1 - flipped[..., 1]
    other = draw(rt, "normalmap.fx", "NormalMapping", {"colorTexture": ctex, "normalTexture": flipped})
    differs(bump, other, "BumpMapping vs NormalMapping with flipped green")


# ---------------------------------------------------------------- parallax.fx

def _parallax_textures(height_scale):
    h = height_field()
    return {"colorTexture": color_texture(), "normalTexture": normal_texture(exact_normals(height_scale)),
            "heightTexture": height_texture(h)}


def drift(V):
    Vt = to_tangent(V)
    return Vt[..., :2] / np.maximum(Vt[..., 2:3], 0.1)


@pytest.mark.parametrize("world", [None, MOVED], ids=["identity", "moved"])
def test_parallax_mapping_matches_reference(rt, world):
    scale, bias = 0.06, -0.03
    tex = _parallax_textures(scale)
    got = draw(rt, "parallax.fx", "ParallaxMapping", tex, EYE_OBLIQUE, world, HeightScale=scale, HeightBias=bias)
    u, v, P, L, V = geometry(EYE_OBLIQUE)
    d = drift(V)
    h = sample(tex["heightTexture"], u, v)[..., 0]
    off = (h * scale + bias)[..., None] * d
    want = lit_normal_map((u + off[..., 0], v + off[..., 1]), L, V, tex["colorTexture"], tex["normalTexture"])
    assert_close(got, want, TOL, "ParallaxMapping")
    # the offset is there, and toward the eye (not away from it)
    differs(got, lit_normal_map((u, v), L, V, tex["colorTexture"], tex["normalTexture"]), "no offset")
    differs(got, lit_normal_map((u - off[..., 0], v - off[..., 1]), L, V, tex["colorTexture"],
                                tex["normalTexture"]), "offset away from the eye")


def pom_reference(htex, u, v, V, scale, steps, direction=-1.0):
    """Tatarchuk's linear search + secant step, as parallax.fx's comment states it.  Gives the
    final uv and, per pixel, the smallest |height - ray| met by a test (how marginal it was)."""
    d = drift(V)
    step = direction * d * scale / steps          # into the surface: away from the eye
    uv0 = np.stack([u, v], -1)
    cur = uv0.copy()
    ray = np.ones_like(u)
    hc = sample(htex, cur[..., 0], cur[..., 1])[..., 0]
    prev, rprev, hprev = cur.copy(), ray.copy(), hc.copy()
    active = np.ones(u.shape, bool)
    margin = np.full(u.shape, np.inf)
    for i in range(1, steps + 1):
        margin = np.where(active, np.minimum(margin, np.abs(hc - ray)), margin)
        active &= ~(hc >= ray)
        a = active[..., None]
        prev = np.where(a, cur, prev)
        rprev = np.where(active, ray, rprev)
        hprev = np.where(active, hc, hprev)
        cur = np.where(a, uv0 + i * step, cur)
        ray = np.where(active, 1.0 - i / steps, ray)
        hn = sample(htex, cur[..., 0], cur[..., 1])[..., 0]
        hc = np.where(active, hn, hc)
    margin = np.where(active, np.minimum(margin, np.abs(hc - ray)), margin)
    above, below = rprev - hprev, hc - ray
    t = (above / np.maximum(above + below, 1e-6))[..., None]
    return prev + (cur - prev) * t, margin


@pytest.mark.parametrize("steps,world", [(16, None), (32, MOVED)], ids=["16-identity", "32-moved"])
def test_parallax_occlusion_matches_numpy_ray_march(rt, steps, world):
    scale = 0.12
    tex = _parallax_textures(scale)
    got = draw(rt, "parallax.fx", "ParallaxOcclusion", tex, EYE_OBLIQUE, world, HeightScale=scale, POMSteps=steps)
    u, v, P, L, V = geometry(EYE_OBLIQUE)
    uv, margin = pom_reference(tex["heightTexture"], u, v, V, scale, steps)
    want = lit_normal_map((uv[..., 0], uv[..., 1]), L, V, tex["colorTexture"], tex["normalTexture"])
    # a pixel where some test compared nearly equal values may step differently in float32:
    # those (a small fraction) are left out, every other pixel must match
    clear = margin > 1e-4
    assert clear.mean() > 0.97, clear.mean()
    assert np.isfinite(got).all()
    assert_close(got[clear], want[clear], TOL, f"ParallaxOcclusion ({steps} steps)")
    # the march matters: a march with a quarter of the steps, or the offset mapping, differ
    uv4, _ = pom_reference(tex["heightTexture"], u, v, V, scale, steps // 4)
    differs(got[clear], lit_normal_map((uv4[..., 0], uv4[..., 1]), L, V, tex["colorTexture"],
                                       tex["normalTexture"])[clear], "fewer steps")
    uvm, _ = pom_reference(tex["heightTexture"], u, v, V, scale, steps, direction=1.0)
    differs(got[clear], lit_normal_map((uvm[..., 0], uvm[..., 1]), L, V, tex["colorTexture"],
                                       tex["normalTexture"])[clear], "marching toward the eye")


# ---------------------------------------------------------------- sphere and torus

TECHNIQUES = [("bump.fx", "BumpMapping"), ("normalmap.fx", "NormalMapping"), ("normalmap.fx", "TextureOnly"),
              ("parallax.fx", "ParallaxMapping"), ("parallax.fx", "ParallaxOcclusion")]


@pytest.fixture(scope="module")
def rt_small():
    r = runtime(size=(96, 96))
    yield r
    r.release()


@pytest.mark.parametrize("mesh", ["sphere", "torus"])
@pytest.mark.parametrize("name,technique", TECHNIQUES)
def test_smoke_on_meshes(rt_small, name, technique, mesh):
    import fxc
    eff = load(name)
    h = height_field()
    tex = {"colorTexture": color_texture(), "normalTexture": normal_texture(exact_normals(0.05)),
           "heightTexture": height_texture(h)}
    tex = {k: x for k, x in tex.items() if any(t.name == k for t in eff.textures)}
    scene = fxc.Scene()
    scene.rotate(0.5, -0.6)
    img = np.asarray(rt_small.render(eff, technique, scene=scene, mesh=mesh, textures=tex), np.float64)
    assert np.isfinite(img).all()
    drawn = img[..., :3].max(-1) > 0.02
    assert 0.15 < drawn.mean() < 0.95, drawn.mean()
    assert img[drawn, :3].std() > 0.05
