"""The reference backend runs a large pixel grid in bands of whole quad rows
(fxc/back/reference.py `run_pixel`, `_bands`, `BAND_LANES`): every lane's value is bit for bit
the one the whole grid gives -- derivatives, implicit-lod sampling and odd last rows included --
and a band that warns makes the whole grid run again, so that the diagnostics are the same."""
from __future__ import annotations

import numpy as np
import pytest

import fxc
from fxc.back import reference as REF
from fxc.back.reference_intrinsics import SampledTexture
from fxc.effect.sampler_desc import describe

SRC = """
texture T; sampler2D S = sampler_state { Texture = <T>; MinFilter = Linear; MagFilter = Linear;
    MipFilter = Linear; AddressU = Wrap; AddressV = Mirror; };
int Steps = 5;
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS(float2 uv : TEXCOORD0, float2 vpos : VPOS) : COLOR0
{
    float2 d = ddx(uv * uv) + ddy(uv.yx * 3.0);
    float4 c = tex2D(S, uv * 7.3 + d);
    float acc = 0;
    for (int i = 0; i < Steps; i++) {
        if (c.r * 8 < i) break;
        acc += tex2Dlod(S, float4(uv * i, 0, i * 0.7)).g * 1e-39 + fwidth(c.b * i);
    }
    if (vpos.x < 3 && vpos.y > 10) discard;
    return float4(c.rgb * acc, frac(vpos.x * 0.37 + vpos.y * 0.11));
}
technique Tq { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""


def _texture():
    img = np.random.default_rng(7).random((32, 32, 4))
    desc = describe([{"name": k, "index": None, "value": v} for k, v in (
        ("MinFilter", "linear"), ("MagFilter", "linear"), ("MipFilter", "linear"),
        ("AddressU", "wrap"), ("AddressV", "mirror"))], False)
    return SampledTexture.from_image(img, desc, "2D")


def _run(rp, h, w):
    y, x = np.mgrid[0:h, 0:w]
    uv = np.stack([(x + 0.5) / w * np.cos(y * 0.05), (y + 0.5) / h + 0.01 * x], -1)
    return rp.run_pixel({("TEXCOORD", 0): uv}, {"Steps": [5]}, {"S": _texture(), "T": _texture()}, grid=(h, w))


@pytest.mark.parametrize("h, w", [(37, 23), (40, 16), (9, 64), (2, 200)])
def test_bands_give_the_whole_grids_values(monkeypatch, h, w):
    rp = REF.compile_pass_reference(fxc.load("bands.fx", text=SRC), "Tq", "P")
    assert rp is not None and rp._bandable
    whole = _run(rp, h, w)
    monkeypatch.setattr(REF, "BAND_LANES", 40)  # bands of 2 or a few rows
    assert len(REF._bands(h, w)) > 1 or h == 2
    banded = _run(rp, h, w)
    for k in whole.outputs:
        assert whole.outputs[k].tobytes() == banded.outputs[k].tobytes()
    assert np.array_equal(whole.discarded, banded.discarded) and whole.discarded.any() == (h > 11)


def test_bands_cover_the_grid_in_even_row_counts():
    for h, w in [(1080, 1920), (512, 512), (33, 4096), (35, 4096), (3, 10**6), (1, 5)]:
        b = REF._bands(h, w)
        assert b[0][0] == 0 and b[-1][1] == h and all(x[1] == y[0] for x, y in zip(b, b[1:]))
        assert all((r1 - r0) % 2 == 0 for r0, r1 in b[:-1]) and (len(b) == 1 or b[-1][1] - b[-1][0] >= 2)


def test_a_band_that_warns_runs_the_whole_grid(monkeypatch):
    src = SRC.replace("for (int i = 0; i < Steps; i++)", "for (int i = 0; i >= 0; i += (c.r > 2))")
    monkeypatch.setattr(REF, "LOOP_LIMIT", 50)
    counts = []
    for band in (10**9, 40):
        monkeypatch.setattr(REF, "BAND_LANES", band)
        rp = REF.compile_pass_reference(fxc.load("warn.fx", text=src), "Tq", "P")
        res = _run(rp, 12, 10)
        counts.append(([d.code for d in rp.diagnostics.warnings], res.outputs[("COLOR", 0)].tobytes()))
    assert counts[0] == counts[1] and counts[0][0] == ["FX5001"]


def test_sampler_arrays_indexed_per_lane_are_not_banded():
    src = """
    texture T; sampler2D S[2];
    float4 VS(float4 p : POSITION) : POSITION { return p; }
    float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(S[(int)(uv.x * 2)], uv); }
    technique Tq { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
    """
    rp = REF.compile_pass_reference(fxc.load("arr.fx", text=src), "Tq", "P")
    assert rp is not None and not rp._bandable
