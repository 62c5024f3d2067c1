"""fxc.effect.sas: SAS Script strings into commands, and their reference checks."""
from __future__ import annotations

import pytest

from fxc.diagnostics import Diagnostics
from fxc.effect.sas import COMMANDS, ScriptCommand, check_references, parse_script
from fxc.source import Location, SourceFile, Span


def parse(text, where="technique"):
    d = Diagnostics()
    cmds = parse_script(text, where, d)
    return cmds, d


def codes(d):
    return [x.code for x in d.items]


def names(cmds):
    return [(c.name, c.index, c.value) for c in cmds]


# -- each command ---------------------------------------------------------------------------
FULL_TECHNIQUE = (
    "RenderColorTarget0=SceneTexture;"
    "RenderDepthStencilTarget=DepthBuffer;"
    "ClearSetColor=ClearColor;"
    "ClearSetDepth=ClearDepth;"
    "ClearSetStencil=ClearStencil;"
    "Clear=Color;"
    "Clear=Depth;"
    "Clear=Stencil;"
    "ScriptExternal=color;"
    "Pass=Blur;"
    "Pass=Composite;"
)


def test_full_technique_script():
    cmds, d = parse(FULL_TECHNIQUE)
    assert not d.items
    assert names(cmds) == [
        ("RenderColorTarget", 0, "SceneTexture"),
        ("RenderDepthStencilTarget", None, "DepthBuffer"),
        ("ClearSetColor", None, "ClearColor"),
        ("ClearSetDepth", None, "ClearDepth"),
        ("ClearSetStencil", None, "ClearStencil"),
        ("Clear", None, "Color"),
        ("Clear", None, "Depth"),
        ("Clear", None, "Stencil"),
        ("ScriptExternal", None, "color"),
        ("Pass", None, "Blur"),
        ("Pass", None, "Composite"),
    ]
    assert [c.options for c in cmds if c.name == "Clear"] == [("Color",), ("Depth",), ("Stencil",)]
    assert not any(c.ignored for c in cmds)


def test_pass_scripts():
    cmds, d = parse("RenderColorTarget0=HalfTexture;Draw=Buffer;", "pass")
    assert not d.items
    assert names(cmds) == [("RenderColorTarget", 0, "HalfTexture"), ("Draw", None, "Buffer")]
    for v in ("Buffer", "Geometry", "Scene"):
        cmds, d = parse(f"Draw={v};", "pass")
        assert not d.items and cmds[0].value == v


def test_global_technique():
    cmds, d = parse("Technique=Phong;", "global")
    assert not d.items
    assert names(cmds) == [("Technique", None, "Phong")]
    assert cmds[0].options == () and cmds[0].choices == ("Phong",)
    assert not cmds[0].is_conditional


def test_script_external_empty_and_color():
    cmds, d = parse("ScriptExternal=;ScriptExternal=Color;")
    assert not d.items
    assert [c.value for c in cmds] == ["", "Color"]


def test_loops():
    cmds, d = parse("LoopByCount=Passes;LoopGetIndex=PassIndex;LoopGetCount=PassCount;"
                    "Pass=p0;LoopEnd=;", "technique")
    assert not d.items
    assert [c.name for c in cmds] == ["LoopByCount", "LoopGetIndex", "LoopGetCount", "Pass",
                                      "LoopEnd"]
    cmds, d = parse("LoopByCount=4;Draw=Buffer;LoopEnd=;", "pass")
    assert not d.items and cmds[0].value == "4"
    cmds, d = parse("LoopByCount=2;LoopByCount=N;Pass=a;LoopEnd=;LoopEnd=;")
    assert not d.items


@pytest.mark.parametrize("cmd", ["RenderPort=;", "RenderPort=Main;", "Hint=NoSkin;",
                                 "ScriptSignature=color;"])
def test_ignored_commands(cmd):
    cmds, d = parse(cmd, "technique")
    assert not d.items
    assert len(cmds) == 1 and cmds[0].ignored


def test_hint_allowed_in_global():
    cmds, d = parse("Hint=Whatever; Technique=T;", "global")
    assert not d.items and cmds[0].ignored and not cmds[1].ignored


def test_table_canonical_names():
    assert {s.name for s in COMMANDS.values()} >= {
        "Technique", "RenderColorTarget", "RenderDepthStencilTarget", "ClearSetColor",
        "ClearSetDepth", "ClearSetStencil", "Clear", "ScriptExternal", "Pass", "Draw",
        "LoopByCount", "LoopEnd", "LoopGetIndex", "LoopGetCount", "RenderPort", "Hint",
        "ScriptSignature"}


# -- syntax details -------------------------------------------------------------------------
def test_case_insensitive_names_and_values():
    cmds, d = parse("rendercolortarget0=Scene;RENDERDEPTHSTENCILTARGET=db;clear=COLOR;"
                    "PASS=p;scriptexternal=COLOR;clearsetcolor=cc;")
    assert not d.items
    assert [c.name for c in cmds] == ["RenderColorTarget", "RenderDepthStencilTarget",
                                      "Clear", "Pass", "ScriptExternal", "ClearSetColor"]
    assert cmds[2].options == ("Color",) and cmds[2].value == "COLOR"
    cmds, d = parse("draw=buffer;", "pass")
    assert not d.items and cmds[0].name == "Draw" and cmds[0].value == "buffer"


def test_whitespace_and_newlines():
    text = "  RenderColorTarget0 = SceneTexture ;\n\tClear =\n Color;\r\n  Pass=p0  ;  \n"
    cmds, d = parse(text)
    assert not d.items
    assert names(cmds) == [("RenderColorTarget", 0, "SceneTexture"), ("Clear", None, "Color"),
                           ("Pass", None, "p0")]


def test_empty_commands_and_empty_string():
    assert parse("")[0] == []
    assert parse("   \n ")[0] == []
    cmds, d = parse(";;Pass=a;; ;")
    assert not d.items and names(cmds) == [("Pass", None, "a")]


def test_trailing_command_without_semicolon():
    cmds, d = parse("Pass=a;Pass=b")
    assert not d.items and [c.value for c in cmds] == ["a", "b"]
    cmds, d = parse("RenderColorTarget0=", "pass")
    assert not d.items and names(cmds) == [("RenderColorTarget", 0, "")]


def test_empty_values():
    cmds, d = parse("RenderColorTarget0=;RenderDepthStencilTarget=;Draw=Buffer;", "pass")
    assert not d.items
    assert [c.value for c in cmds] == ["", "", "Buffer"]


def test_index_parsing():
    for i in range(4):
        cmds, d = parse(f"RenderColorTarget{i}=T{i};")
        assert not d.items and cmds[0].index == i and cmds[0].value == f"T{i}"
    cmds, d = parse("RenderColorTarget3=;")
    assert not d.items and names(cmds) == [("RenderColorTarget", 3, "")]
    cmds, d = parse("RenderColorTarget=T;")
    assert not d.items and cmds[0].index == 0
    cmds, d = parse("RenderColorTarget[2]=T;")
    assert not d.items and cmds[0].index == 2
    cmds, d = parse("Pass=p;")
    assert cmds[0].index is None


def test_clear_flags_combined():
    cmds, d = parse("Clear=Color|Depth;Clear = depth | STENCIL ;")
    assert not d.items
    assert cmds[0].value == "Color|Depth" and cmds[0].options == ("Color", "Depth")
    assert cmds[1].value == "depth | STENCIL" and cmds[1].options == ("Depth", "Stencil")


def test_conditional_technique():
    cmds, d = parse("Technique=Technique?Main:Main10;", "global")
    assert not d.items
    c = cmds[0]
    assert c.value == "Technique?Main:Main10"
    assert c.options == ("Technique", "Main", "Main10")
    assert c.is_conditional and c.selector == "Technique" and c.choices == ("Main", "Main10")
    cmds, d = parse("Technique = Technique ? A : B : C ;", "global")
    assert not d.items and cmds[0].options == ("Technique", "A", "B", "C")


def test_conditional_target_and_pass():
    cmds, d = parse("RenderColorTarget0=UseHDR?HdrTex:;Pass=Fancy?P1:P2;")
    assert not d.items
    assert cmds[0].options == ("UseHDR", "HdrTex", "")
    assert cmds[1].options == ("Fancy", "P1", "P2")


def test_frozen_and_equal():
    a = parse("Pass=a;")[0][0]
    b = ScriptCommand("Pass", None, "a", None)
    assert a == b
    with pytest.raises(AttributeError):
        a.value = "b"  # type: ignore[misc]


def test_bad_where():
    with pytest.raises(ValueError):
        parse_script("Pass=a;", "effect", Diagnostics())


def test_no_diagnostics_collector():
    cmds = parse_script("Foo=1;Pass=a;", "technique", None)
    assert [c.name for c in cmds] == ["Foo", "Pass"]


# -- errors ---------------------------------------------------------------------------------
def test_unknown_command():
    cmds, d = parse("Foo=1;Pass=a;")
    assert codes(d) == ["FX2001"]
    assert d.items[0].message == "unknown SAS Script command 'Foo'"
    assert d.items[0].severity == "warning"
    # all commands come back; the unknown one as written and ignored
    assert [(c.name, c.ignored) for c in cmds] == [("Foo", True), ("Pass", False)]


@pytest.mark.parametrize("text", ["GeometryList=x;", "LoopUntilCount=3;", "RenderColorTargetX=a;",
                                  "Render Color Target0=a;", "Foo;"])
def test_more_unknown_commands(text):
    _, d = parse(text)
    assert codes(d) == ["FX2001"]


def test_missing_equals():
    cmds, d = parse("Pass p0;Pass=p1;")
    assert codes(d) == ["FX2002"]
    assert d.items[0].message == "expected '=' in Script command 'Pass'"
    assert [c.name for c in cmds] == ["Pass", "Pass"] and cmds[1].value == "p1"
    _, d = parse("Draw", "pass")
    assert codes(d) == ["FX2002"] and "expected '='" in d.items[0].message


@pytest.mark.parametrize("text", ["RenderColorTarget4=a;", "RenderColorTarget[x]=a;",
                                  "Pass0=a;", "RenderDepthStencilTarget1=a;", "Clear[0]=Color;"])
def test_bad_index(text):
    _, d = parse(text)
    assert codes(d) == ["FX2002"]


def test_bad_index_messages():
    _, d = parse("RenderColorTarget4=a;")
    assert "out of range 0..3" in d.items[0].message
    _, d = parse("Pass0=a;")
    assert "takes no index" in d.items[0].message


@pytest.mark.parametrize("text,where,allowed", [
    ("Clear=Colour;", "technique", "'Color', 'Color0', 'Color1', 'Color2', 'Color3', 'Depth', 'Stencil'"),
    ("Clear=Color|Colour;", "technique", "'Color', 'Color0'"),
    ("Clear=Color4;", "technique", "'Color3', 'Depth'"),
    ("Clear=Depth1;", "technique", "'Depth', 'Stencil'"),
    ("Clear=;", "technique", "'Color'"),
    ("Draw=Quad;", "pass", "'Buffer', 'Geometry', 'Scene'"),
])
def test_bad_enumerated_value(text, where, allowed):
    _, d = parse(text, where)
    assert codes(d) == ["FX2002"]
    assert allowed in d.items[0].message


@pytest.mark.parametrize("text", ["Pass=;", "Pass=two words;", "ClearSetColor=;",
                                  "ClearSetDepth=1.0;", "LoopByCount=;LoopEnd=;",
                                  "LoopByCount=-2;LoopEnd=;", "RenderColorTarget0=a b;",
                                  "LoopByCount=3;LoopEnd=x;", "Clear=Color?Depth:Stencil;"])
def test_bad_values(text):
    _, d = parse(text)
    assert codes(d) == ["FX2002"], d.items


@pytest.mark.parametrize("text", ["Technique=;", "Technique=Technique?;", "Technique=Technique?A:;",
                                  "Technique=?A:B;", "Technique=a?b?c;", "Technique=x y;"])
def test_bad_technique_values(text):
    _, d = parse(text, "global")
    assert codes(d) == ["FX2002"], d.items


def test_commands_in_wrong_place():
    _, d = parse("Pass=p0;", "pass")
    assert codes(d) == ["FX2002"]
    assert "not allowed in a pass Script" in d.items[0].message
    _, d = parse("Draw=Buffer;", "technique")
    assert codes(d) == ["FX2002"]
    _, d = parse("Technique=T;", "technique")
    assert codes(d) == ["FX2002"]
    _, d = parse("RenderColorTarget0=;", "global")
    assert codes(d) == ["FX2002"]


def test_loop_errors():
    _, d = parse("LoopByCount=N;Pass=a;")
    assert codes(d) == ["FX2002"]
    assert "'LoopByCount' without a matching 'LoopEnd'" in d.items[0].message
    _, d = parse("Pass=a;LoopEnd=;")
    assert codes(d) == ["FX2002"]
    assert "'LoopEnd' without a matching 'LoopByCount'" in d.items[0].message
    _, d = parse("LoopGetIndex=i;")
    assert codes(d) == ["FX2002"]
    _, d = parse("LoopByCount=2;LoopByCount=3;LoopEnd=;")
    assert codes(d) == ["FX2002"]


def test_all_commands_returned_after_errors():
    cmds, d = parse("Foo=1;Clear=Colour;Pass p;RenderColorTarget9=x;Pass=ok")
    assert len(d.warnings) == 4 and not d.errors
    assert [c.name for c in cmds] == ["Foo", "Clear", "Pass", "RenderColorTarget", "Pass"]
    assert cmds[-1].value == "ok"
    # each malformed command keeps its reason (the runtime skips it with a warning)
    assert [c.problem is not None for c in cmds] == [True, True, True, True, False]
    assert cmds[3].problem == "index 9 of Script command 'RenderColorTarget' is out of range 0..3"


def test_script_mistakes_are_warnings():
    # fxc.exe never reads Script strings: a file it compiles must check clean
    for text, where in (("Foo=1;", "technique"), ("Draw=Quad;", "pass"), ("LoopEnd=;", "technique"),
                        ("Technique=A;", "pass"), ("RenderColorTarget7=x;", "technique")):
        _, d = parse(text, where)
        assert d.items and all(x.severity == "warning" for x in d.items), (text, d.items)


def test_clear_slots_and_depth0():
    cmds, d = parse("Clear=Color0;Clear=color3;Clear=Depth0;Clear=Color1|Depth;Clear=stencil0;")
    assert not d.items
    assert [c.options for c in cmds] == [("Color0",), ("Color3",), ("Depth",), ("Color1", "Depth"), ("Stencil",)]
    assert all(c.problem is None for c in cmds)


@pytest.mark.parametrize("value", ["color", "Scene", "", "anything_at_all", "Color"])
def test_script_external_takes_any_value(value):
    cmds, d = parse(f"ScriptExternal={value};")
    assert not d.items
    assert cmds[0].name == "ScriptExternal" and cmds[0].problem is None


def test_unbalanced_loops_keep_their_problem():
    cmds, d = parse("LoopEnd=;LoopByCount=2;Pass=a;")
    assert [c.problem for c in cmds] == ["'LoopEnd' without a matching 'LoopByCount'",
                                         "'LoopByCount' without a matching 'LoopEnd'", None]
    assert codes(d) == ["FX2002", "FX2002"]


# -- locations ------------------------------------------------------------------------------
def _fx(script_text):
    prefix = 'technique T < string Script = "'
    f = SourceFile("t.fx", prefix + script_text + '"; > { }\n')
    base = len(prefix)
    return f, (lambda off: Location(f, base + off))


def test_location_mapping():
    text = "Pass=a;\n  Foo=1;"
    f, locate = _fx(text)
    d = Diagnostics()
    cmds = parse_script(text, "technique", d, locate)
    assert isinstance(cmds[0].span, Location) and cmds[0].span.offset == f.text.index("Pass")
    assert cmds[1].span.offset == f.text.index("Foo")
    (err,) = d.items
    assert err.code == "FX2001"
    assert err.loc.line_col == (2, 3)
    assert err.where() == "t.fx(2,3)"
    assert err.length == 3


def test_value_error_points_at_value():
    text = "Clear = Colour;"
    f, locate = _fx(text)
    d = Diagnostics()
    parse_script(text, "technique", d, locate)
    (err,) = d.items
    assert err.loc.offset == f.text.index("Colour")


def test_locate_called_with_offsets_into_text():
    seen = []

    def locate(off):
        seen.append(off)
        return Span(100 + off, 100 + off)

    text = "Pass=a; Pass=b"
    cmds = parse_script(text, "technique", Diagnostics(), locate)
    assert cmds[0].span == Span(100, 100)
    assert cmds[1].span == Span(108, 108)
    assert all(0 <= o <= len(text) for o in seen)


def test_locate_none_gives_no_location():
    _, d = parse("Foo=1;")
    assert d.items[0].loc is None


# -- references -----------------------------------------------------------------------------
EFFECT = dict(parameters={"ClearColor", "ClearDepth", "Passes", "PassIndex", "UseHDR", "Flag"},
              textures={"SceneTexture", "HalfTexture", "DepthBuffer", "Diffuse"},
              render_targets={"SceneTexture", "HalfTexture"}, depth_targets={"DepthBuffer"},
              passes=["Blur", "Composite"], techniques=["Main", "Main10"])


def refs(text, where="technique", **over):
    d = Diagnostics()
    cmds = parse_script(text, where, d)
    assert not d.items, d.items
    check_references(cmds, d, **{**EFFECT, **over})
    return d


def test_references_ok():
    assert not refs(FULL_TECHNIQUE.replace("ClearStencil", "ClearDepth")).items
    assert not refs("Technique=Technique?Main:Main10;", "global").items
    assert not refs("RenderColorTarget0=;RenderDepthStencilTarget=;Draw=Buffer;", "pass").items
    assert not refs("LoopByCount=Passes;LoopGetIndex=PassIndex;Pass=Blur;LoopEnd=;").items
    assert not refs("LoopByCount=3;Pass=Blur;LoopEnd=;").items
    assert not refs("RenderColorTarget0=UseHDR?SceneTexture:;").items
    assert not refs("RenderPort=Nothing;Hint=x;").items


@pytest.mark.parametrize("text,where,needle", [
    ("Pass=p9;", "technique", "no pass 'p9'"),
    ("RenderColorTarget0=Diffuse;", "technique", "not a RENDERCOLORTARGET"),
    ("RenderColorTarget1=Nope;", "pass", "no texture 'Nope'"),
    ("RenderColorTarget0=DepthBuffer;", "pass", "not a RENDERCOLORTARGET"),
    ("RenderDepthStencilTarget=SceneTexture;", "pass", "not a RENDERDEPTHSTENCILTARGET"),
    ("ClearSetColor=Missing;", "technique", "no parameter 'Missing'"),
    ("ClearSetDepth=Missing;", "technique", "no parameter 'Missing'"),
    ("LoopByCount=Missing;LoopEnd=;", "technique", "no parameter 'Missing'"),
    ("LoopByCount=2;LoopGetIndex=Missing;LoopEnd=;", "technique", "no parameter 'Missing'"),
    ("Technique=Lighting;", "global", "no technique 'Lighting'"),
    ("Technique=Technique?Nope:Missing;", "global", "none of 'Nope', 'Missing'"),
    ("Technique=Flag?Main:Missing;", "global", "no technique 'Missing'"),
    ("Technique=Choice?Main:Main10;", "global", "no selector parameter 'Choice'"),
])
def test_reference_errors(text, where, needle):
    d = refs(text, where)
    assert codes(d) == ["FX2003"]
    assert needle in d.items[0].message


def test_reference_names_are_case_sensitive():
    d = refs("Pass=blur;")
    assert codes(d) == ["FX2003"]


def test_reference_technique_first_valid():
    # "try Main then Main10": Main10 may sit behind #if DIRECT3D_VERSION >= 0xa00
    assert not refs("Technique=Technique?Main:Main10;", "global", techniques=["Main"]).items
    assert not refs("Technique=Technique?Main10:Main;", "global", techniques=["Main"]).items
    d = refs("Technique=Technique?A:B;", "global")
    assert codes(d) == ["FX2003"]


def test_reference_every_conditional_option_checked():
    d = refs("Technique=Technique?A:B;", "global", all_choices=True)
    assert codes(d) == ["FX2003", "FX2003"]
    d = refs("Technique=Technique?Main:Main10;", "global", techniques=["Main"],
             all_choices=True)
    assert codes(d) == ["FX2003"] and "'Main10'" in d.items[0].message
    d = refs("Pass=Flag?Blur:Nope;")  # a parameter selector may pick any choice
    assert codes(d) == ["FX2003"]


def test_reference_location_is_value():
    text = "Pass = p9;"
    f, locate = _fx(text)
    d = Diagnostics()
    cmds = parse_script(text, "technique", d, locate)
    check_references(cmds, d, **EFFECT)
    (err,) = d.items
    assert err.code == "FX2003" and err.loc.offset == f.text.index("p9")
