"""fxc.runtime.scene: camera / light / world matrices and SAS parameter binding (numpy only)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fxc.effect.load import load_effect
from fxc.runtime import scene as S
from fxc.runtime.scene import (
    Bindings,
    Camera,
    Light,
    Scene,
    bind_parameter,
    is_scene_bound,
    look_at_lh,
    perspective_fov_lh,
)


# ----------------------------------------------------------------------------- helpers
class Recorder:
    def __init__(self):
        self.items: list[tuple[str, str]] = []

    def __call__(self, code, message):
        self.items.append((code, message))

    def codes(self):
        return [c for c, _ in self.items]


def params(src: str) -> dict:
    eff = load_effect(text=src)
    return {p.name: p for p in eff.parameters}


def bind(src_or_param, scene=None, viewport=(640, 480), warn=None):
    p = src_or_param
    if isinstance(p, str):
        (p,) = params(p).values()
    return bind_parameter(p, Bindings(scene or Scene(), viewport, warn))


def row(p3, w=1.0):
    return np.append(np.asarray(p3, dtype=np.float64), w)


def d3dx_look_at(eye, at, up):
    """Straight from the D3DXMatrixLookAtLH documentation."""
    eye, at, up = (np.asarray(v, dtype=np.float64) for v in (eye, at, up))
    z = (at - eye) / np.linalg.norm(at - eye)
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.array([[x[0], y[0], z[0], 0], [x[1], y[1], z[1], 0], [x[2], y[2], z[2], 0],
                     [-x @ eye, -y @ eye, -z @ eye, 1]])


def d3dx_perspective(fovy, aspect, zn, zf):
    ys = 1 / math.tan(fovy / 2)
    xs = ys / aspect
    return np.array([[xs, 0, 0, 0], [0, ys, 0, 0], [0, 0, zf / (zf - zn), 1],
                     [0, 0, -zn * zf / (zf - zn), 0]])


def a_scene():
    """A non-trivial scene: rotated, scaled, translated object; off-axis camera; two lights."""
    world = S.scaling(1.5, 0.5, 2.0) @ S.rotation_y(0.7) @ S.rotation_x(-0.3) @ S.translation(1, 2, 3)
    cam = Camera(eye=np.array([2.0, 3.0, -6.0]), target=np.array([0.5, 0.0, 1.0]),
                 up=np.array([0.0, 1.0, 0.0]), fov_y=math.radians(60), near=0.5, far=50.0)
    lights = [Light("PointLight0", "point", np.array([-4.0, 5.0, -2.0]), color=np.array([1.0, 0.5, 0.25])),
              Light("DirectionalLight0", "directional", np.array([0.0, 10.0, 0.0]),
                    direction=np.array([1.0, -2.0, 0.5]), color=np.array([0.2, 0.3, 0.4]))]
    return Scene(camera=cam, world=world, lights=lights, time=12.5, elapsed_time=0.016)


# ----------------------------------------------------------------------------- basic matrices
def test_look_at_matches_d3dx_and_maps_points():
    eye, at, up = [2.0, 3.0, -6.0], [0.5, 0.0, 1.0], [0.0, 1.0, 0.0]
    v = look_at_lh(eye, at, up)
    np.testing.assert_allclose(v, d3dx_look_at(eye, at, up), atol=1e-12)
    np.testing.assert_allclose(row(eye) @ v, [0, 0, 0, 1], atol=1e-12)  # eye -> origin
    t = row(at) @ v  # target straight ahead on +z (left-handed)
    np.testing.assert_allclose(t[:2], [0, 0], atol=1e-12)
    assert t[2] == pytest.approx(np.linalg.norm(np.subtract(at, eye)))
    np.testing.assert_allclose(v[:3, :3] @ v[:3, :3].T, np.eye(3), atol=1e-12)  # orthonormal
    assert np.linalg.det(v[:3, :3]) == pytest.approx(1.0)


def test_perspective_matches_d3dx_near_far_depth():
    fov, aspect, zn, zf = math.radians(45), 4 / 3, 0.1, 100.0
    p = perspective_fov_lh(fov, aspect, zn, zf)
    np.testing.assert_allclose(p, d3dx_perspective(fov, aspect, zn, zf), rtol=1e-14)
    for z, depth in ((zn, 0.0), (zf, 1.0)):
        c = row([0.3, -0.2, z]) @ p
        assert c[3] == pytest.approx(z)
        assert c[2] / c[3] == pytest.approx(depth, abs=1e-12)
    # the top edge of the frustum at distance z maps to y/w = 1, the right edge to x/w = 1
    z = 7.0
    top = row([0, z * math.tan(fov / 2), z]) @ p
    right = row([z * math.tan(fov / 2) * aspect, 0, z]) @ p
    assert top[1] / top[3] == pytest.approx(1.0)
    assert right[0] / right[3] == pytest.approx(1.0)


def test_default_camera_target_maps_to_centre():
    sc = Scene()
    b = Bindings(sc, (800, 600))
    np.testing.assert_allclose(sc.camera.eye, [0, 0, -3.2])
    assert sc.camera.fov_y == pytest.approx(math.radians(45))
    assert (sc.camera.near, sc.camera.far) == (0.1, 100.0)
    c = row([0, 0, 0]) @ b.matrix("WorldViewProjection")
    np.testing.assert_allclose(c[:2] / c[3], [0, 0], atol=1e-12)
    assert 0.0 < c[2] / c[3] < 1.0
    np.testing.assert_allclose(b.matrix("Projection"),
                               d3dx_perspective(math.radians(45), 800 / 600, 0.1, 100.0))
    assert sc.lights[0].name == "PointLight0" and sc.lights[0].kind == "point"
    np.testing.assert_allclose(sc.lights[0].position, [-10, 10, -10])
    np.testing.assert_allclose(sc.lights[0].color, [1, 1, 1])
    np.testing.assert_allclose(sc.lights[0].direction, np.array([1, -1, 1]) / math.sqrt(3))
    np.testing.assert_array_equal(sc.world, np.eye(4))


def test_rotation_helpers_follow_d3dx():
    a = 0.4
    c, s = math.cos(a), math.sin(a)
    np.testing.assert_allclose(row([1, 0, 0], 0) @ S.rotation_y(a), [c, 0, -s, 0])
    np.testing.assert_allclose(row([0, 1, 0], 0) @ S.rotation_x(a), [0, c, s, 0])
    np.testing.assert_allclose(row([1, 0, 0], 0) @ S.rotation_z(a), [c, s, 0, 0])
    np.testing.assert_allclose(row([1, 1, 1]) @ S.translation(1, 2, 3), [2, 3, 4, 1])
    np.testing.assert_allclose(row([1, 1, 1]) @ S.scaling(2), [2, 2, 2, 1])
    sc = Scene().rotate(0.3, 0.2)
    np.testing.assert_allclose(sc.world, S.rotation_y(0.3) @ S.rotation_x(0.2))
    sc.advance(0.5).advance(0.25)
    assert (sc.time, sc.elapsed_time) == (0.75, 0.25)


# ----------------------------------------------------------------------------- matrix semantics
MATRIX_SRC = "\n".join(f"float4x4 m{b}{op} : {b}{op};" for b in S.MATRIX_BASES
                       for op in ("", "Inverse", "Transpose", "InverseTranspose"))


def test_every_matrix_semantic():
    sc = a_scene()
    b = Bindings(sc, (640, 480))
    W = sc.world
    V = d3dx_look_at(sc.camera.eye, sc.camera.target, sc.camera.up)
    P = d3dx_perspective(sc.camera.fov_y, 640 / 480, sc.camera.near, sc.camera.far)
    ref = {"World": W, "View": V, "Projection": P, "WorldView": W @ V, "ViewProjection": V @ P,
           "WorldViewProjection": W @ V @ P}
    ps = params(MATRIX_SRC)
    assert len(ps) == 24
    for base, m in ref.items():
        expect = {"": m, "Inverse": np.linalg.inv(m), "Transpose": m.T,
                  "InverseTranspose": np.linalg.inv(m).T}
        for op, e in expect.items():
            p = ps[f"m{base}{op}"]
            assert is_scene_bound(p)
            got = bind_parameter(p, b)
            assert got.shape == (4, 4) and got.dtype == np.float64
            np.testing.assert_allclose(got, e, rtol=1e-9, atol=1e-12, err_msg=base + op)
    assert b.warnings == []
    # composition order: a point goes p @ W @ V @ P
    p0 = row([0.3, -0.4, 0.5])
    np.testing.assert_allclose(p0 @ b.matrix("WorldViewProjection"), ((p0 @ W) @ V) @ P)


def test_short_forms_and_case_insensitivity():
    ps = params("""
        float4x4 a : WORLDIT; float4x4 b : worldinversetranspose; float4x4 c : WorldTransposeInverse;
        float4x4 d : ViewI; float4x4 e : viewinverse; float4x4 f : WorldViewIT;
        float4x4 g : WorldViewInverseTranspose; float4x4 h : ViewInverseTranspose;
        float4x4 i : WORLDVIEWPROJECTIONINVERSETRANSPOSE; float4x4 j : WorldViewProjectionIT;
        float4x4 k : worldviewprojectiont; float4x4 l : WorldViewProjectionTranspose;
    """)
    b = Bindings(a_scene(), (320, 200))
    v = {n: bind_parameter(p, b) for n, p in ps.items()}
    for x, y in ("ab", "ac", "de", "fg", "ij", "kl"):
        np.testing.assert_array_equal(v[x], v[y])
    np.testing.assert_allclose(v["a"], np.linalg.inv(b.matrix("World")).T)
    np.testing.assert_allclose(v["h"], np.linalg.inv(b.matrix("View")).T)
    np.testing.assert_allclose(b.matrix("wOrLdIt"), v["a"])
    with pytest.raises(KeyError):
        b.matrix("Time")


def test_matrix_blocks_for_smaller_types():
    ps = params("""
        float3x3 w33 : World; float4x3 w43 : World; float3x4 w34 : World;
        row_major float3x3 wit : WorldInverseTranspose; half4x4 h : WorldView; float2x2 m22 : View;
    """)
    b = Bindings(a_scene(), (640, 480))
    W = b.matrix("World")
    for name, shape in (("w33", (3, 3)), ("w43", (4, 3)), ("w34", (3, 4))):
        got = bind_parameter(ps[name], b)
        assert got.shape == shape
        np.testing.assert_array_equal(got, W[:shape[0], :shape[1]])
    np.testing.assert_array_equal(bind_parameter(ps["w43"], b)[3], W[3, :3])  # translation row
    np.testing.assert_allclose(bind_parameter(ps["wit"], b), np.linalg.inv(W).T[:3, :3])
    np.testing.assert_array_equal(bind_parameter(ps["h"], b), b.matrix("WorldView"))
    np.testing.assert_array_equal(bind_parameter(ps["m22"], b), b.matrix("View")[:2, :2])


def test_matrices_cached_per_bindings():
    b = Bindings(a_scene(), (640, 480))
    assert b.matrix("WorldViewProjection") is b.matrix("worldviewprojection")
    assert b.matrix("ViewInverse") is b.matrix("ViewI")


# ----------------------------------------------------------------------------- camera / time / viewport
def test_camera_position_equals_view_inverse_row3():
    ps = params("""
        float3 c3 : CameraPosition; float4 c4 : CAMERAPOSITION; float3 vp : ViewPosition;
        float3 ep : EyePosition; float3 cv : CameraPosition < string Space = "View"; >;
        float3 co : CameraPosition < string Space = "Object"; >;
    """)
    sc = a_scene()
    b = Bindings(sc, (640, 480))
    vi = np.linalg.inv(b.matrix("View"))
    np.testing.assert_allclose(bind_parameter(ps["c3"], b), vi[3, :3], atol=1e-12)
    np.testing.assert_allclose(bind_parameter(ps["c3"], b), sc.camera.eye)
    np.testing.assert_allclose(bind_parameter(ps["c4"], b), [*sc.camera.eye, 1.0])
    np.testing.assert_array_equal(bind_parameter(ps["vp"], b), bind_parameter(ps["ep"], b))
    np.testing.assert_allclose(bind_parameter(ps["cv"], b), [0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(bind_parameter(ps["co"], b),
                               (row(sc.camera.eye) @ np.linalg.inv(sc.world))[:3])


def test_time_elapsed_viewport():
    ps = params("""
        float t : Time; float1 t1 : TIME; float dt : ElapsedTime;
        float2 vps : ViewportPixelSize; float4 vps4 : ViewportPixelSize; float2 vs : ViewportSize;
        float3 bad : ViewportPixelSize;
    """)
    rec = Recorder()
    b = Bindings(a_scene(), (640, 480), rec)
    t = bind_parameter(ps["t"], b)
    assert t.shape == () and float(t) == 12.5
    np.testing.assert_array_equal(bind_parameter(ps["t1"], b), [12.5])
    assert float(bind_parameter(ps["dt"], b)) == 0.016
    np.testing.assert_array_equal(bind_parameter(ps["vps"], b), [640, 480])
    np.testing.assert_allclose(bind_parameter(ps["vps4"], b), [640, 480, 1 / 640, 1 / 480])
    np.testing.assert_array_equal(bind_parameter(ps["vs"], b), [640, 480])
    assert not is_scene_bound(ps["bad"])
    assert bind_parameter(ps["bad"], b) is None and rec.codes() == ["FX4004"]


# ----------------------------------------------------------------------------- lights
LIGHT_SRC = """
float3 pW : Position < string Object = "PointLight0"; >;
float3 pW2 : POSITION < string Object = "pointlight0"; string Space = "World"; >;
float4 pW4 : Position < string Object = "PointLight0"; >;
float3 pV : Position < string Object = "PointLight0"; string Space = "View"; >;
float4 pV4 : Position < string Object = "PointLight0"; string Space = "view"; >;
float3 pO : Position < string Object = "PointLight0"; string Space = "Object"; >;
float3 dW : Direction < string Object = "DirectionalLight0"; >;
float4 dW4 : Direction < string Object = "DirectionalLight0"; >;
float3 dV : Direction < string Object = "DirectionalLight0"; string Space = "View"; >;
float4 dV4 : Direction < string Object = "DirectionalLight0"; string Space = "View"; >;
float3 dO : Direction < string Object = "DirectionalLight0"; string Space = "Object"; >;
float3 cD : Diffuse < string Object = "PointLight0"; >;
float4 cD4 : Diffuse < string Object = "PointLight0"; >;
float3 cC : Color < string Object = "PointLight0"; >;
float3 cL : LightColor < string Object = "Light1"; >;
float3 cS : SPECULAR < string Object = "Spotlight0"; >;
float3 noObj : Diffuse;
float3 missing : Position < string Object = "PointLight7"; > = {1, 2, 3};
"""


def test_light_position_direction_colour_in_all_spaces():
    sc = a_scene()
    rec = Recorder()
    b = Bindings(sc, (640, 480), rec)
    ps = params(LIGHT_SRC)
    v = {n: bind_parameter(p, b) for n, p in ps.items()}
    V, WI = b.matrix("View"), np.linalg.inv(sc.world)
    pos = sc.lights[0].position
    d = np.array([1.0, -2.0, 0.5]) / np.linalg.norm([1.0, -2.0, 0.5])
    np.testing.assert_allclose(v["pW"], pos)
    np.testing.assert_allclose(v["pW2"], pos)
    np.testing.assert_allclose(v["pW4"], [*pos, 1])
    np.testing.assert_allclose(v["pV"], (row(pos) @ V)[:3])
    np.testing.assert_allclose(v["pV4"], row(pos) @ V)
    assert v["pV4"][3] == 1.0
    np.testing.assert_allclose(v["pO"], (row(pos) @ WI)[:3])
    # the object-space point goes back to the light's world position through World
    np.testing.assert_allclose((row(v["pO"]) @ sc.world)[:3], pos)
    np.testing.assert_allclose(v["dW"], d)
    np.testing.assert_allclose(v["dW4"], [*d, 0])
    np.testing.assert_allclose(v["dV"], (row(d, 0) @ V)[:3])
    np.testing.assert_allclose(v["dV4"], row(d, 0) @ V, atol=1e-15)
    assert v["dV4"][3] == 0.0
    d_obj = (row(d, 0) @ WI)[:3]
    np.testing.assert_allclose(v["dO"], d_obj / np.linalg.norm(d_obj))  # renormalised
    np.testing.assert_allclose(v["cD"], [1, 0.5, 0.25])
    np.testing.assert_allclose(v["cD4"], [1, 0.5, 0.25, 1])
    np.testing.assert_allclose(v["cC"], [1, 0.5, 0.25])
    np.testing.assert_allclose(v["cL"], [0.2, 0.3, 0.4])  # Light1: the 2nd light of any kind
    np.testing.assert_allclose(v["cS"], [1, 0.5, 0.25])  # no spot light: falls back to light 0
    assert v["noObj"] is None and not is_scene_bound(ps["noObj"])
    assert v["missing"] is None and is_scene_bound(ps["missing"])
    assert rec.codes() == ["FX4007"] and "PointLight7" in rec.items[0][1]


def test_scene_light_matching_rule():
    pt = Light("PointLight0", "point", [1.0, 2.0, 3.0])
    key = Light("Key", "spot", [0.0, 5.0, 0.0], direction=[0.0, -1.0, 0.0])
    dl = Light("Sun", "directional", [0.0, 9.0, 0.0])
    sc = Scene(lights=[pt, key, dl])
    assert sc.light("pointlight0") is pt
    assert sc.light("KEY") is key  # exact name wins
    assert sc.light("SpotLight0") is key  # first spot light
    assert sc.light("DirectionalLight0") is dl and sc.light("DirLight0") is dl
    assert sc.light("DirectionalLight") is dl  # no index = 0
    assert sc.light("Light2") is dl and sc.light("Light0") is pt
    assert sc.light("SpotLight2") is dl  # no 3rd spot light: the 3rd light of any kind
    assert sc.light("PointLight3") is None and sc.light("Geometry") is None
    assert Light("x", "directional", direction=[0, 0, -5]).direction.tolist() == [0, 0, -1]
    with pytest.raises(ValueError):
        Light("x", "area")


def test_light_camera_matrices_from_object_annotation():
    src = """
        float4x4 lv : View < string Object = "SpotLight0"; >;
        float4x4 lp : Projection < string Object = "SpotLight0"; >;
        float4x4 lvp : ViewProjection < string Object = "spotlight0"; >;
        float4x4 cam : View < string Object = "Camera"; >;
        float4x4 geo : View < string Object = "Geometry"; >;
        float4x4 gone : View < string Object = "SpotLight3"; >;
    """
    spot = Light("SpotLight0", "spot", [0.0, 4.0, -4.0], direction=[0.0, -1.0, 1.0],
                 cone_angle=math.radians(30))
    sc = Scene(lights=[spot])
    rec = Recorder()
    b = Bindings(sc, (640, 480), rec)
    v = {n: bind_parameter(p, b) for n, p in params(src).items()}
    ref_v = d3dx_look_at([0, 4, -4], [0, 4 - 1 / math.sqrt(2), -4 + 1 / math.sqrt(2)], [0, 1, 0])
    np.testing.assert_allclose(v["lv"], ref_v, atol=1e-12)
    np.testing.assert_allclose(v["lp"], d3dx_perspective(math.radians(30), 1.0, 0.1, 100.0))
    np.testing.assert_allclose(v["lvp"], v["lv"] @ v["lp"])
    np.testing.assert_array_equal(v["cam"], b.matrix("View"))
    np.testing.assert_array_equal(v["geo"], b.matrix("View"))
    assert v["gone"] is None and rec.codes() == ["FX4007"]
    # a light pointing straight down still has a finite camera, without a warning
    down = Light("SpotLight0", "spot", [0.0, 5.0, 0.0], direction=[0.0, -1.0, 0.0])
    b2 = Bindings(Scene(lights=[down]), (64, 64), rec)
    m = b2.matrix("ViewProjection", "SpotLight0")
    assert np.all(np.isfinite(m)) and rec.codes() == ["FX4007"]


def test_camera_object_position_direction():
    ps = params("""
        float3 p : Position < string Object = "Camera"; >;
        float4 d : Direction < string Object = "camera"; >;
        float3 c : Diffuse < string Object = "Camera"; >;
    """)
    sc = a_scene()
    rec = Recorder()
    b = Bindings(sc, (640, 480), rec)
    np.testing.assert_allclose(bind_parameter(ps["p"], b), sc.camera.eye)
    d = sc.camera.target - sc.camera.eye
    np.testing.assert_allclose(bind_parameter(ps["d"], b), [*(d / np.linalg.norm(d)), 0])
    assert bind_parameter(ps["c"], b) is None and rec.codes() == ["FX4007"]


# ----------------------------------------------------------------------------- not bound
def test_unbound_parameters_are_none():
    ps = params("""
        float Script : STANDARDSGLOBAL < string ScriptClass = "object"; > = 0.8;
        float3 plain < string UIName = "Colour"; string UIWidget = "Color"; > = {1, 0, 0};
        float4x4 unknown : MyMatrix;
        float4 ambient : Ambient = {0.1, 0.1, 0.1, 1};
        float4x4 arr[2] : World;
        int it : Time;
        bool bt : Time;
        float4 vecw : World;
        float3 dirNoObj : Direction;
    """)
    rec = Recorder()
    b = Bindings(Scene(), (640, 480), rec)
    for name, p in ps.items():
        assert bind_parameter(p, b) is None, name
        assert not is_scene_bound(p), name
    # type mismatches on known semantics are reported once each, the rest silently unbound
    assert sorted(m.split(":")[0] for c, m in rec.items if c == "FX4004") == \
        ["parameter arr", "parameter bt", "parameter it", "parameter vecw"]
    assert set(rec.codes()) == {"FX4004"}
    bind_parameter(ps["it"], b)
    assert len(rec.items) == 4  # once per parameter and Bindings


def test_phong_effect_binds():
    eff = load_effect(path=str(Path(__file__).resolve().parents[1] / "effects" / "phong.fx"))
    bound = {p.name for p in eff.parameters if is_scene_bound(p)}
    assert bound == {"matW", "matV", "matVI", "matWV", "matWVP", "lightPosition"}
    b = Bindings(Scene(), (640, 480))
    np.testing.assert_allclose(bind_parameter(eff.parameter("lightPosition"), b), [-10, 10, -10])
    np.testing.assert_allclose(bind_parameter(eff.parameter("matVI"), b)[3, :3], [0, 0, -3.2])
    assert bind_parameter(eff.parameter("lightColor"), b) is None


# ----------------------------------------------------------------------------- stability
def test_singular_world_uses_pinv_and_warns_once():
    ps = params("""
        float4x4 wi : WorldInverse; float4x4 wit : WorldInverseTranspose; float4x4 wi2 : WorldI;
        float3 pO : Position < string Object = "PointLight0"; string Space = "Object"; >;
    """)
    sc = Scene(world=S.scaling(0.0, 1.0, 1.0) @ S.translation(1, 2, 3))
    rec = Recorder()
    b = Bindings(sc, (640, 480), rec)
    v = {n: bind_parameter(p, b) for n, p in ps.items()}
    for x in v.values():
        assert np.all(np.isfinite(x))
    np.testing.assert_allclose(v["wi"], np.linalg.pinv(sc.world), atol=1e-12)
    np.testing.assert_allclose(v["wit"], np.linalg.pinv(sc.world).T, atol=1e-12)
    np.testing.assert_array_equal(v["wi"], v["wi2"])
    assert rec.codes() == ["FX4003"]
    assert "World is singular" in rec.items[0][1] and "WorldInverse" in rec.items[0][1]
    # a new Bindings (next frame) reports again
    Bindings(sc, (640, 480), rec).matrix("WorldInverse")
    assert rec.codes() == ["FX4003", "FX4003"]


def test_nearly_singular_decided_by_condition_number():
    rec = Recorder()
    w = S.scaling(1e-13, 1.0, 1.0)  # det != 0, cond = 1e13 > 1e12
    b = Bindings(Scene(world=w), (64, 64), rec)
    assert np.linalg.det(w) != 0
    m = b.matrix("WorldInverse")
    assert np.all(np.isfinite(m)) and rec.codes() == ["FX4003"]
    rec2 = Recorder()
    Bindings(Scene(world=S.scaling(1e-6)), (64, 64), rec2).matrix("WorldViewProjectionInverse")
    assert rec2.items == []  # small but well-conditioned: a true inverse, no warning


def test_nan_world_is_replaced_by_identity():
    w = np.eye(4)
    w[1, 2] = np.nan
    rec = Recorder()
    b = Bindings(Scene(world=w), (640, 480), rec)
    for name in ("World", "WorldInverse", "WorldViewProjection", "WorldViewProjectionIT"):
        assert np.all(np.isfinite(b.matrix(name)))
    np.testing.assert_array_equal(b.matrix("World"), np.eye(4))
    assert rec.codes() == ["FX4006"]
    b2 = Bindings(Scene(world=np.full((3, 3), 1.0)), (640, 480), rec)  # misshapen
    np.testing.assert_array_equal(b2.matrix("World"), np.eye(4))


def test_nan_camera_light_time_viewport_are_replaced():
    cam = Camera(eye=np.array([np.nan, 0.0, 0.0]), fov_y=math.inf)
    lt = Light("PointLight0", "point", np.array([np.inf, 0.0, 0.0]), color=np.array([np.nan, 1, 1]))
    sc = Scene(camera=cam, lights=[lt], time=math.nan, elapsed_time=-math.inf)
    rec = Recorder()
    b = Bindings(sc, (0, -5), rec)
    ps = params(MATRIX_SRC + LIGHT_SRC + "float t : Time; float dt : ElapsedTime;"
                "float4 vp : ViewportPixelSize; float3 e : CameraPosition;")
    for p in ps.values():
        x = bind_parameter(p, b)
        assert x is None or np.all(np.isfinite(x)), p.name
    np.testing.assert_allclose(b.matrix("View"), Bindings(Scene(), (1, 1)).matrix("View"))
    assert float(bind_parameter(ps["t"], b)) == 0.0
    np.testing.assert_array_equal(bind_parameter(ps["vp"], b), [1, 1, 1, 1])
    np.testing.assert_allclose(bind_parameter(ps["pW"], b), [-10, 10, -10])
    np.testing.assert_allclose(bind_parameter(ps["cD"], b), [1, 1, 1])
    assert "FX4006" in rec.codes()
    assert len(rec.items) == len(set(rec.items))  # no repeats within one Bindings


@pytest.mark.parametrize("eye,target,up", [
    ([0, 0, -3], [0, 0, -3], [0, 1, 0]),  # eye == target
    ([0, 5, 0], [0, 0, 0], [0, 1, 0]),  # looking straight down with up +y
    ([0, 0, -3], [0, 0, 0], [0, 0, 2]),  # up along the view direction
    ([0, 0, -3], [0, 0, 0], [0, 0, 0]),  # zero up
])
def test_degenerate_camera_gives_finite_view_and_warning(eye, target, up):
    rec = Recorder()
    cam = Camera(np.array(eye, float), np.array(target, float), np.array(up, float))
    b = Bindings(Scene(camera=cam), (640, 480), rec)
    v = b.matrix("View")
    assert np.all(np.isfinite(v))
    np.testing.assert_allclose(v[:3, :3] @ v[:3, :3].T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(row(eye) @ v, [0, 0, 0, 1], atol=1e-12)
    assert np.all(np.isfinite(b.matrix("WorldViewProjectionInverse")))
    assert rec.codes() == ["FX4006"]


def test_bad_aspect_and_clip_planes_are_clamped():
    for args in ((math.radians(45), 0.0, 0.1, 100.0), (math.radians(45), -2.0, 0.1, 100.0),
                 (math.radians(45), 1.0, 10.0, 5.0), (math.radians(45), 1.0, 0.0, 100.0),
                 (math.radians(45), 1.0, -1.0, -0.5), (0.0, 1.0, 0.1, 100.0),
                 (math.pi, 1.0, 0.1, math.nan)):
        rec = Recorder()
        p = perspective_fov_lh(*args, warn=rec)
        assert np.all(np.isfinite(p)) and np.linalg.cond(p) < 1e12, args
        assert rec.codes() and set(rec.codes()) == {"FX4006"}, args
        c = row([0, 0, 1.0]) @ p
        assert c[3] > 0
    rec = Recorder()
    b = Bindings(Scene(camera=Camera(near=5.0, far=1.0)), (640, 480), rec)
    p = b.matrix("Projection")
    assert np.all(np.isfinite(p)) and rec.codes() == ["FX4006"]
    c = row([0, 0, 5.0]) @ p
    assert c[2] / c[3] == pytest.approx(0.0, abs=1e-12)  # near kept, far moved beyond it


def test_no_warn_callback_is_fine():
    b = Bindings(Scene(world=S.scaling(0.0)), (640, 480))
    assert np.all(np.isfinite(b.matrix("WorldInverse")))
    assert [c for c, _ in b.warnings] == ["FX4003"]


# ----------------------------------------------------------------------------- the table
def test_table_is_documented_and_consistent():
    doc = S.__doc__
    for spec in S.SEMANTIC_TABLE:
        if spec.kind != "matrix":
            assert spec.name in doc, spec.name
            for a in spec.aliases:
                assert a in doc, a
        assert S.lookup_semantic(spec.name.upper()) is spec
        for a in spec.aliases:
            assert S.lookup_semantic(a.lower()) is spec
    for base in S.MATRIX_BASES:
        assert base in doc
    md = S.semantics_markdown()
    assert md.count("\n") == len(S.SEMANTIC_TABLE) + 2
    assert "| WorldInverseTranspose | WorldIT, WorldTransposeInverse |" in md
    assert S.lookup_semantic(None) is None and S.lookup_semantic("STANDARDSGLOBAL") is None
