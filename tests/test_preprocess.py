"""Tests for fxc.front.preprocess: directives, macro expansion, includes, the source map, limits and
robustness against bad input.  Fixture files live in tests/pp/."""
from __future__ import annotations

import os
import random
import re
import time

import pytest

from fxc.diagnostics import Diagnostics
from fxc.front.preprocess import preprocess
from fxc.source import Location, Unit

PP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pp")


# -- helpers ----------------------------------------------------------------------------------
def pp(src, path="t.fx", **kw) -> tuple[Unit, Diagnostics]:
    d = Diagnostics()
    u = preprocess(path, src, diagnostics=d, **kw)
    return u, d


def pp_file(path, **kw) -> tuple[Unit, Diagnostics]:
    d = Diagnostics()
    u = preprocess(path, diagnostics=d, **kw)
    return u, d


_TOK = re.compile(r'"(?:\\.|[^"\\])*"|\'(?:\\.|[^\'\\])*\'|\.\.\.|##|<<|>>|&&|\|\||[<>=!]=|\w+|\S')


def toks(s: str) -> list[str]:
    """Token spellings: compares preprocessor output independently of spacing."""
    return _TOK.findall(s)


def norm(s: str) -> str:
    return " ".join(s.split())


def codes(d: Diagnostics) -> list[str]:
    return [x.code for x in d.items]


def at(u: Unit, needle: str, nth: int = 0) -> Location:
    """Where the output's nth occurrence of `needle` comes from."""
    i = -1
    for _ in range(nth + 1):
        i = u.text.index(needle, i + 1)
    loc = u.source_map.resolve(i)
    assert loc is not None
    return loc


def line_col(loc: Location) -> tuple[int, int]:
    return loc.line_col


def check_map(u: Unit) -> None:
    """Every output offset resolves; text copied from a file resolves to that very character."""
    for off in range(len(u.text) + 1):
        assert u.source_map.resolve(off) is not None
    segs = u.source_map.segments
    for i, seg in enumerate(segs):
        if seg.fixed:
            continue
        end = segs[i + 1].out_start if i + 1 < len(segs) else len(u.text)
        for off in range(seg.out_start, end):
            c = u.text[off]
            if c.isspace():  # separators may be synthesized
                continue
            src = seg.file.text[seg.file_offset + off - seg.out_start]
            assert src == c, (off, c, src, seg)


# -- plain text, comments, splices, strings ---------------------------------------------------
def test_plain_text_passes_through_unchanged_with_identity_map():
    src = "float4 x : COLOR;\nstruct S { float a; };\n\nfloat f(float y) { return y * 2; }\n"
    u, d = pp(src)
    assert u.text == src
    assert not d.items
    for i in range(len(src)):
        loc = u.source_map.resolve(i)
        assert loc.file is u.main_file and loc.offset == i
    assert u.files == [u.main_file]
    check_map(u)


def test_comments_become_whitespace_and_keep_lines():
    src = ("float a; // trailing\n/* one\n   two\n   three */ float b;\nfloat /* mid */ c;\n"
           "float d; /* x */\n")
    u, d = pp(src)
    assert not d.items
    assert "trailing" not in u.text and "three" not in u.text and "mid" not in u.text
    assert toks(u.text) == toks("float a; float b; float c; float d;")
    assert u.text.count("\n") == src.count("\n")
    # the token after a multi-line comment sits on its own line, in the output too
    assert line_col(at(u, "float b")) == (4, 13)
    assert u.text.splitlines()[3].strip() == "float b;"
    assert line_col(at(u, "c;")) == (5, 17)
    check_map(u)


def test_line_splices():
    u, d = pp("float a = 1 + \\\n 2;\n#define TWO \\\n  2\nfloat b = TWO;\n")
    assert not d.items
    assert toks(u.text) == toks("float a = 1 + 2; float b = 2;")
    assert line_col(at(u, "2;")) == (2, 2)


def test_strings_are_not_expanded_and_keep_comment_markers():
    src = ('#define Name Oops\nstring s = "Name // not a comment /* nor this */";\n'
           'string t = \'"\';\n')
    u, d = pp(src)
    assert not d.items
    assert '"Name // not a comment /* nor this */"' in u.text
    assert "Oops" not in u.text


def test_crlf_line_endings():
    src = "float a;\r\n#define X 1\r\n/* c\r\n */ float b = X;\r\nfloat c; // x\r\n"
    u, d = pp(src)
    assert not d.items
    assert "\r" not in u.text
    assert toks(u.text) == toks("float a; float b = 1; float c;")
    assert line_col(at(u, "float b")) == (4, 5)
    assert line_col(at(u, "float c")) == (5, 1)
    assert line_col(at(u, "1;")) == (4, 15)


# -- macros -----------------------------------------------------------------------------------
def test_object_and_function_macros():
    src = ("#define N 4\n#define SQ(x) ((x) * (x))\n#define ADD(a, b) a + b\n"
           "int a = N; float b = SQ(N + 1); float c = ADD(SQ(2), N);\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks("int a = 4; float b = ((4 + 1) * (4 + 1)); "
                                "float c = ((2) * (2)) + 4;")


def test_function_macro_without_parens_is_not_expanded():
    u, d = pp("#define F(x) x+1\nfloat F; float g = F (2);\n#define G F\nG(3) G\n")
    assert not d.items
    assert toks(u.text) == toks("float F; float g = 2+1; 3+1 F")


def test_macro_call_spanning_lines():
    src = "#define F(a, b) (a + b)\nfloat x = F(\n  1,\n  2\n); float y;\nfloat z;\n"
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks("float x = (1 + 2); float y; float z;")
    # the line count is kept: later lines stay where they were
    assert u.text.splitlines()[5] == "float z;"
    assert line_col(at(u, "float z")) == (6, 1)
    assert line_col(at(u, "2")) == (4, 3)  # argument tokens keep their own location


def test_arguments_expanded_before_substitution_except_next_to_hash():
    src = ("#define V 7\n#define STR(x) #x\n#define XSTR(x) STR(x)\n#define CAT(a, b) a##b\n"
           "#define XCAT(a, b) CAT(a, b)\n"
           "STR(V) XSTR(V) CAT(V, 1) XCAT(V, 1)\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks('"V" "7" V1 71')


def test_paste_and_stringify():
    src = ('#define CAT(a,b) a##b\n#define STR(x) #x\n#define ab "pasted macro"\n'
           'CAT(x, y) CAT(a, b) CAT(1, 2) CAT(, z) CAT(w, ) [CAT(,)] CAT(<, <)\n'
           'STR( a  "q\\"s"   \'c\' ) STR() STR(\\n)\n')
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks('xy "pasted macro" 12 z w [ ] <<\n'
                                + r'"a \"q\\\"s\" ' + "'c'" + r'" "" "\n"')


def test_xstr_two_level_stringification():
    src = "#define str(s) # s\n#define xstr(s) str(s)\n#define foo 4\nstr (foo) xstr (foo)\n"
    u, d = pp(src)
    assert toks(u.text) == toks('"foo" "4"')


def test_variadic_macros():
    src = ("#define D(...) f(__VA_ARGS__)\n#define E(fmt, ...) g(fmt, __VA_ARGS__)\n"
           "#define G(fmt, ...) h(fmt, ## __VA_ARGS__)\n#define N(args...) k(args)\n"
           "#define S(...) #__VA_ARGS__\n"
           "D(1, 2, (3, 4)) D() E(a, b, c) E(a) G(x) G(x, y) N(p, q) S(a, b ,c)\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks('f(1, 2, (3, 4)) f() g(a, b, c) g(a, ) h(x) h(x, y) k(p, q) '
                                '"a, b ,c"')


@pytest.mark.parametrize("src, expected", [
    ("#define foo foo\nfoo", "foo"),
    ("#define a b\n#define b a\na b", "a b"),
    ("#define f(x) f(x + 1)\nf(f(2))", "f(f(2 + 1) + 1)"),
    ("#define f(x) x f\nf(1)(2)(3)", "1 f(2)(3)"),  # as GCC and Clang
    ("#define f(a) a*g\n#define g(a) f(a)\nf(2)(9)", "2*9*g"),
    ("#define obj(x) x obj\n#define g obj\ng(1)(2)", "1 obj(2)"),
])
def test_recursion_terminates_painted_blue(src, expected):
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks(expected)


C_STANDARD_EXAMPLES = [
    # C11 6.10.3.5, example 3
    (r"""#define x 3
#define f(a) f(x * (a))
#undef x
#define x 2
#define g f
#define z z[0]
#define h g(~
#define m(a) a(w)
#define w 0,1
#define t(a) a
#define p() int
#define q(x) x
#define r(x,y) x ## y
#define str(x) # x
f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);
g(x+(3,4)-w) | h 5) & m
(f)^m(m);
p() i[q()] = { q(1), r(2,3), r(4,), r(,5), r(,) };
char c[2][6] = { str(hello), str() };
""", r"""f(2 * (y+1)) + f(2 * (f(2 * (z[0])))) % f(2 * (0)) + t(1);
f(2 * (2+(3,4)-0,1)) | f(2 * (~ 5)) & f(2 * (0,1))^m(0,1);
int i[] = { 1, 23, 4, 5, };
char c[2][6] = { "hello", "" };"""),
    # example 4
    (r"""#define str(s) # s
#define xstr(s) str(s)
#define debug(s, t) printf("x" # s "= %d, x" # t "= %s", \
 x ## s, x ## t)
#define INCFILE(n) vers ## n
#define glue(a, b) a ## b
#define xglue(a, b) glue(a, b)
#define HIGHLOW "hello"
#define LOW LOW ", world"
debug(1, 2);
fputs(str(strncmp("abc\0d", "abc", '\4') // this goes away
 == 0) str(: @\n), s);
xstr(INCFILE(2).h)
glue(HIGH, LOW);
xglue(HIGH, LOW)
""", r"""printf("x" "1" "= %d, x" "2" "= %s", x1, x2);
fputs("strncmp(\"abc\\0d\", \"abc\", '\\4') == 0" ": @\n", s);
"vers2.h"
"hello";
"hello" ", world" """),
    # example 5 (placemarkers)
    (r"""#define t(x,y,z) x ## y ## z
int j[] = { t(1,2,3), t(,4,5), t(6,,7), t(8,9,),
 t(10,,), t(,11,), t(,,12), t(,,) };
""", "int j[] = { 123, 45, 67, 89, 10, 11, 12, };"),
    # example 7 (variadic)
    (r"""#define debug(...) fprintf(stderr, __VA_ARGS__)
#define showlist(...) puts(#__VA_ARGS__)
#define report(test, ...) ((test)?puts(#test): printf(__VA_ARGS__))
debug("Flag");
debug("X = %d\n", x);
showlist(The first, second, and third items.);
report(x>y, "x is %d but y is %d", x, y);
""", r"""fprintf(stderr, "Flag");
fprintf(stderr, "X = %d\n", x);
puts("The first, second, and third items.");
((x>y)?puts("x>y"): printf("x is %d but y is %d", x, y));"""),
]


@pytest.mark.parametrize("src, expected", C_STANDARD_EXAMPLES)
def test_c_standard_examples(src, expected):
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks(expected)


def test_fx_composer_declare_quad_tex():
    src = r"""#define DECLARE_QUAD_TEX(TexName,SampName,PixFmt) texture TexName : RENDERCOLORTARGET < \
    float2 ViewPortRatio = {1.0,1.0}; int MipLevels = 1; string Format = #PixFmt ; \
    string UIWidget = "None"; >; \
    sampler2D SampName = sampler_state { texture = <TexName>; AddressU = Clamp; \
    AddressV = Clamp; FILTER = MIN_MAG_LINEAR_MIP_POINT; };
DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
float after;
"""
    u, d = pp(src)
    assert not d.items
    expected = ('texture SceneTexture : RENDERCOLORTARGET < float2 ViewPortRatio = {1.0,1.0}; '
                'int MipLevels = 1; string Format = "A8R8G8B8" ; string UIWidget = "None"; >; '
                'sampler2D SceneSampler = sampler_state { texture = <SceneTexture>; '
                'AddressU = Clamp; AddressV = Clamp; FILTER = MIN_MAG_LINEAR_MIP_POINT; }; '
                'float after;')
    assert norm(u.text) == expected
    # body text maps to the invocation (line 6), arguments to where they were written
    loc = at(u, "RENDERCOLORTARGET")
    assert line_col(loc) == (6, 1) and [e.macro for e in loc.expansions] == ["DECLARE_QUAD_TEX"]
    assert loc.expansions[0].defined_at.line_col == (1, 9)
    loc = at(u, "SceneSampler")
    assert line_col(loc) == (6, 32) and not loc.expansions
    assert line_col(at(u, "float after")) == (7, 1)
    check_map(u)


def test_expansion_location_and_chain():
    src = ("#define INNER(x) (x * scale)\n#define OUTER(y) INNER(y) + bias\n"
           "float4 main() : COLOR {\n    return OUTER(color);\n}\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == toks("float4 main() : COLOR { return (color * scale) + bias; }")
    loc = at(u, "scale")  # made by INNER inside OUTER: the outermost invocation, both macros
    assert line_col(loc) == (4, 12)
    assert [e.macro for e in loc.expansions] == ["OUTER", "INNER"]
    assert [e.defined_at.line_col for e in loc.expansions] == [(2, 9), (1, 9)]
    loc = at(u, "bias")
    assert line_col(loc) == (4, 12) and [e.macro for e in loc.expansions] == ["OUTER"]
    loc = at(u, "color")  # an argument the user wrote maps to itself
    assert line_col(loc) == (4, 18) and not loc.expansions
    # a diagnostic at an expansion token renders the macro notes
    d2 = Diagnostics(u)
    i = u.text.index("scale")
    d2.error("X3004", "undeclared identifier 'scale'", at=(i, i + 5))
    text = d2.render()
    assert "t.fx(4,12): error X3004" in text
    assert "t.fx(1,9): note: in expansion of macro 'INNER'" in text
    check_map(u)


def test_redefinition_warns_and_later_wins():
    u, d = pp("#define A 1\n#define A 1\n#define A  1 \n#define A 2\nA\n"
              "#define F(x) x\n#define F(y) y\n")
    assert codes(d) == ["X1503", "X1503"]
    assert d.items[0].loc.line_col == (4, 9)
    assert d.items[0].notes and d.items[0].notes[0].loc.line_col == (1, 9)
    assert d.items[0].severity == "warning"
    assert toks(u.text) == ["2"]


def test_wrong_argument_count_is_reported_and_processing_goes_on():
    u, d = pp("#define F(a, b) a+b\n#define G() g\nF(1) F(1,2,3) G(1) G() F(1,2)\n#error end\n")
    assert codes(d) == ["X1504", "X1504", "X1504", "X1501"]
    assert all(x.loc.line_col[0] == 3 for x in d.items[:3])
    assert toks(u.text) == toks("g 1+2")


def test_bad_defines():
    u, d = pp("#define\n#define 1X 2\n#define F(a, a) a\n#define G(a b\n#define H(a\n"
              "#define P ## x\n#define Q x ##\n#define S(x) #y\n#define defined 1\n#undef\n"
              "float ok;\n")
    assert codes(d) == ["X1500"] * 10
    assert [x.loc.line_col[0] for x in d.items] == list(range(1, 11))
    assert toks(u.text) == toks("float ok;")


def test_object_like_macro_hash_is_plain_and_paste_works():
    u, d = pp("#define H # x\n#define P a ## b\n#define ab AB\nH P\n")
    assert not d.items
    assert toks(u.text) == toks("# x AB")


def test_undef_and_ifdef():
    src = ("#define A\n#ifdef A\nyes1\n#endif\n#undef A\n#ifdef A\nno1\n#endif\n"
           "#ifndef A\nyes2\n#else\nno2\n#endif\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == ["yes1", "yes2"]


# -- #if ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("expr, value", [
    ("1", True), ("0", False), ("2 + 3 * 4 == 14", True), ("(2 + 3) * 4 == 20", True),
    ("10 / 3 == 3 && 10 % 3 == 1", True), ("-7 / 2 == -3 && -7 % 2 == -1", True),
    ("0x10 == 16 && 010 == 8 && 0 == 0", True), ("1u == 1 && 1UL == 1 && 3ll == 3", True),
    ("-1 < 0", True), ("-1 < 0u", False), ("~0u == 0xFFFFFFFFFFFFFFFF", True),
    ("1 << 4 == 16 && 256 >> 4 == 16", True),
    ("(5 & 3) == 1 && (5 | 3) == 7 && (5 ^ 3) == 6", True),
    ("!0 && !!5 && !7 == 0", True), ("1 ? 2 : 3", True), ("0 ? 2 : 0", False),
    ("1 ? 0 ? 5 : 6 : 7", True), ("(1 ? 0 ? 5 : 6 : 7) == 6", True),
    ("(0 ? 1 : 0 ? 2 : 3) == 3", True),
    ("defined A", True), ("defined(A)", True), ("defined B", False), ("!defined B", True),
    ("defined ( A ) && !defined(B)", True), ("UNDEFINED_NAME", False),
    ("UNDEFINED_NAME == 0", True),
    ("A_VAL == 3", True), ("A_VAL * A_VAL - 1 == 8", True), ("FN(2) == 4", True),
    ("'A' == 65 && '\\n' == 10 && '\\x41' == 65", True), ("0 && 1 / 0", False),
    ("1 || 1 / 0", True),
    ("0 ? 1 / 0 : 1", True), ("(1, 0)", False), ("9223372036854775807 + 1 < 0", True),
    ("__FXC__ == 1", True), ("defined(__FILE__) && defined __LINE__", True),
    ("defined DIRECT3D_VERSION", False),
])
def test_if_expressions(expr, value):
    src = f"#define A\n#define A_VAL 3\n#define FN(x) (x * 2)\n#if {expr}\nyes\n#else\nno\n#endif\n"
    u, d = pp(src)
    assert not d.items, d.render()
    assert toks(u.text) == (["yes"] if value else ["no"])


@pytest.mark.parametrize("expr, message", [
    ("1 / 0", "division by zero"), ("5 % (2 - 2)", "division by zero"), ("", "no expression"),
    ("1 +", "expected a value"), ("(1", "missing ')'"), ("1 2", "unexpected"),
    ("1.5 > 1", "floating"), ('"s"', "not valid"), ("defined", "requires an identifier"),
    ("defined(A", "missing ')'"), ("1 ? 2", "expected ':'"), ("08", "invalid integer"),
])
def test_bad_if_expressions_are_x1508_not_exceptions(expr, message):
    u, d = pp(f"#if {expr}\nyes\n#else\nno\n#endif\nfloat after;\n")
    assert codes(d) == ["X1508"], d.render()
    assert message in d.items[0].message
    assert d.items[0].loc.line_col[0] == 1
    # a bad condition is false; the #else group is taken
    assert toks(u.text) == toks("no float after;")


def test_elif_chain_and_nesting():
    src = ("#define V 2\n#if V == 1\none\n#elif V == 2\ntwo\n#if 0\n#error nope\n#elif 1\ninner\n"
           "#endif\n#elif V == 2\nthree\n#else\nother\n#endif\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == ["two", "inner"]


def test_skipped_groups_only_check_nesting():
    src = ("#if 0\n#error not reported\n#bogus directive\n#include \"missing.fxh\"\n"
           "#if 1/0\n#elif garbage (\n#endif\ndon't care about 'quotes\n#define X 1\n#else\n"
           "taken\n#endif\n#ifdef X\nno\n#endif\n")
    u, d = pp(src)
    assert not d.items
    assert toks(u.text) == ["taken"]
    assert u.text.count("\n") == src.count("\n")


def test_elif_after_taken_branch_is_not_evaluated():
    u, d = pp("#if 1\na\n#elif 1/0\nb\n#endif\n")
    assert not d.items
    assert toks(u.text) == ["a"]


def test_unterminated_if_reports_the_if_location():
    u, d = pp("float a;\n  #if 1\nfloat b;\n#ifdef X\n")
    assert codes(d) == ["X1509", "X1509"]
    assert [x.loc.line_col for x in d.items] == [(2, 3), (4, 1)]
    assert "#if" in d.items[0].message
    assert toks(u.text) == toks("float a; float b;")


@pytest.mark.parametrize("src", ["#endif\n", "#else\n", "#elif 1\n",
                                 "#if 1\n#else\n#else\n#endif\n",
                                 "#if 1\n#else\n#elif 1\n#endif\n"])
def test_stray_conditionals(src):
    u, d = pp(src)
    assert "X1509" in codes(d)


def test_conditionals_balance_per_file(tmp_path):
    (tmp_path / "open.fxh").write_text("#if 1\nfloat inc;\n")
    (tmp_path / "main.fx").write_text('#include "open.fxh"\nfloat main_after;\n#endif\n')
    u, d = pp_file(str(tmp_path / "main.fx"))
    assert codes(d) == ["X1509", "X1509"]
    assert d.items[0].loc.file.path.endswith("open.fxh")
    assert d.items[1].loc.file.path.endswith("main.fx") and d.items[1].loc.line_col == (3, 1)
    assert toks(u.text) == toks("float inc; float main_after;")


# -- #error, #warning, #pragma, unknown ---------------------------------------------------------
def test_error_and_warning_directives():
    u, d = pp("float a;\n#error Don't use this: \"x\"\n#warning  careful   here \nfloat b;\n")
    assert codes(d) == ["X1501", "X1510"]
    assert d.items[0].message == "Don't use this: \"x\""
    assert d.items[0].severity == "error" and d.items[0].loc.line_col == (2, 1)
    assert d.items[1].message == "careful   here" and d.items[1].severity == "warning"
    assert toks(u.text) == toks("float a; float b;")


def test_unknown_directive_is_an_error():
    u, d = pp("#frobnicate 1\n# 12 \"renamed.fx\"\n#\nfloat a;\n")
    assert codes(d) == ["X1500"]
    assert d.items[0].loc.line_col == (1, 2)
    assert toks(u.text) == toks("float a;")


def test_pragmas_are_recorded_with_output_offsets():
    src = ("float a;\n#pragma pack_matrix( row_major )\nfloat b;\n"
           "#pragma warning(disable : 3206) // x\n")
    u, d = pp(src)
    assert not d.items
    assert [p.text for p in u.pragmas] == ["pack_matrix( row_major )", "warning(disable : 3206)"]
    p0, p1 = u.pragmas
    assert u.text[:p0.offset].strip() == "float a;"
    assert u.text[p0.offset:p1.offset].strip() == "float b;"
    assert p0.loc.line_col == (2, 9) and p0.loc.file is u.main_file


# -- #line, __FILE__, __LINE__, predefined, API defines ---------------------------------------
def test_line_directive_renumbers_and_renames():
    src = ('float a;\n#line 100 "other.fx"\nfloat b = __LINE__;\nstring f = __FILE__;\n'
           '#line 7\n#error here\n')
    u, d = pp(src)
    loc = at(u, "float b")
    assert loc.line_col == (100, 1) and loc.path == "other.fx" and loc.physical_line == 3
    assert toks(u.text) == toks('float a; float b = 100; string f = "other.fx";')
    assert d.items[0].loc.line_col == (7, 1) and d.items[0].loc.path == "other.fx"
    assert d.items[0].where() == "other.fx(7,1)"


def test_file_line_and_fxc_macros():
    src = ("#define L __LINE__\nint a = __LINE__;\nint b =\n  L;\nint c = __FXC__;\n"
           "string f = __FILE__;\n")
    u, d = pp(src, path="dir\\x.fx")
    assert not d.items
    assert toks(u.text) == toks('int a = 2; int b = 4; int c = 1; string f = "dir\\\\x.fx";')


def test_no_direct3d_version():
    u, d = pp("#ifdef DIRECT3D_VERSION\nyes\n#endif\nDIRECT3D_VERSION\n")
    assert toks(u.text) == ["DIRECT3D_VERSION"]


@pytest.mark.parametrize("defines", [
    {"QUALITY": "3", "FLAG": "", "F(x)": "(x+1)"},
    ["QUALITY=3", "FLAG=", "F(x)=(x+1)"],
])
def test_api_defines(defines):
    u, d = pp("#if QUALITY == 3 && defined FLAG\nq = QUALITY; FLAG; F(2)\n#endif\n",
              defines=defines)
    assert not d.items
    assert toks(u.text) == toks("q = 3; ; (2+1)")


def test_api_define_name_alone_means_one_and_can_override_fxc():
    u, d = pp("ON __FXC__\n", defines=["ON", "__FXC__=2"])
    assert not d.items
    assert toks(u.text) == ["1", "2"]
    loc = at(u, "1")
    assert loc.expansions[0].macro == "ON" and loc.expansions[0].defined_at is None


def test_bad_api_define_has_a_location():
    u, d = pp("x\n", defines=["1BAD=2"])
    assert codes(d) == ["X1500"]
    assert d.items[0].loc is not None


# -- includes -----------------------------------------------------------------------------------
def test_includes_in_all_spellings():
    main = os.path.join(PP, "inc", "main.fx")
    u, d = pp_file(main, include_dirs=[os.path.join(PP, "inc", "sysdir")])
    assert not d.items, d.render()
    assert toks(u.text) == toks("float common_value; float quad_value; float guarded_value; "
                                "float from_sysdir; float local_wins; float4 after_includes;")
    assert u.main_file.path == main and u.files[0] is u.main_file
    names = sorted(os.path.basename(f.path) for f in u.files)
    assert names == ["Quad.fxh", "common.fxh", "guarded.fxh", "local_first.fxh", "main.fx",
                     "sysonly.fxh"]
    # locations after includes
    loc = at(u, "quad_value")
    assert loc.file.path.endswith(os.path.join("include", "Quad.fxh")) and loc.line_col == (2, 7)
    loc = at(u, "after_includes")
    assert loc.file is u.main_file and loc.line_col == (9, 8)
    check_map(u)


def test_include_case_mismatch_warns():
    u, d = pp_file(os.path.join(PP, "inc", "case_mismatch.fx"))
    assert codes(d) == ["X1510"]
    w = d.items[0]
    assert w.severity == "warning" and w.loc.line_col == (1, 10)
    assert "case/mixedcase.FXH" in w.message and "Case/MixedCase.fxh" in w.message
    assert toks(u.text) == toks("float mixed_case; float after;")


def test_missing_include_is_reported_at_the_include_and_processing_goes_on():
    u, d = pp_file(os.path.join(PP, "inc", "missing.fx"))
    assert codes(d) == ["X1507", "X1501"]
    e = d.items[0]
    assert e.message == "failed to open source file: 'does_not_exist.fxh'"
    assert e.loc.file is u.main_file and e.loc.line_col[0] == 2
    assert toks(u.text) == toks("float before; float after;")


def test_include_cycle_reports_the_chain():
    u, d = pp_file(os.path.join(PP, "cycle", "main.fx"))
    assert codes(d) == ["X1505"]
    e = d.items[0]
    assert e.loc.file.path.endswith("b.fxh") and e.loc.line_col == (2, 10)
    assert "a.fxh" in e.message and "b.fxh" in e.message
    notes = [(os.path.basename(n.loc.file.path), n.loc.line_col[0], n.message) for n in e.notes]
    assert [n[:2] for n in notes] == [("main.fx", 2), ("a.fxh", 2)]
    assert "included from here" in notes[0][2]
    assert toks(u.text) == toks("float main_start; float in_a; float in_b; float main_end;")


def test_include_guard_stops_self_inclusion():
    u, d = pp_file(os.path.join(PP, "selfguard", "main.fx"))
    assert not d.items, d.render()
    assert toks(u.text) == toks("float once_only;")


def test_include_search_order_and_forms(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "dirA").mkdir()
    (tmp_path / "dirB").mkdir()
    (tmp_path / "sub" / "x.fxh").write_text("float sub_x;\n")
    (tmp_path / "dirA" / "x.fxh").write_text("float dirA_x;\n")
    (tmp_path / "dirA" / "y.fxh").write_text("float dirA_y;\n")
    (tmp_path / "dirB" / "y.fxh").write_text("float dirB_y;\n")
    (tmp_path / "dirB" / "z.fxh").write_text("float dirB_z;\n")
    (tmp_path / "sub" / "inner.fxh").write_text(
        '#include "x.fxh"\n#include <y.fxh>\n#include <z.fxh>\n')
    (tmp_path / "main.fx").write_text(
        '#include "sub/inner.fxh"\n#define HDR "sub/x.fxh"\n#define SYS <z.fxh>\n'
        '#include HDR\n#include SYS\n')
    u, d = pp_file(str(tmp_path / "main.fx"),
                   include_dirs=[str(tmp_path / "dirA"), str(tmp_path / "dirB")])
    assert not d.items, d.render()
    # "x" and <y> both look in the including file's folder first, then the include dirs in order
    assert toks(u.text) == toks("float sub_x; float dirA_y; float dirB_z; "
                                "float sub_x; float dirB_z;")


def test_bad_include_lines(tmp_path):
    (tmp_path / "main.fx").write_text('#include\n#include "unterminated\n#include <x\n#include 42\n'
                                      '#include ""\nfloat ok;\n')
    u, d = pp_file(str(tmp_path / "main.fx"))
    assert codes(d) == ["X1500"] * 5
    assert [x.loc.line_col[0] for x in d.items] == [1, 2, 3, 4, 5]
    assert toks(u.text) == toks("float ok;")


def test_include_depth_limit(tmp_path):
    for i in range(6):
        (tmp_path / f"h{i}.fxh").write_text(f'float h{i};\n#include "h{i + 1}.fxh"\n')
    (tmp_path / "h6.fxh").write_text("float h6;\n")
    u, d = pp_file(str(tmp_path / "h0.fxh"), max_include_depth=4)
    assert codes(d) == ["X1519"]
    assert toks(u.text) == toks("float h0; float h1; float h2; float h3;")


def test_pragma_once_and_guard_skip_second_include(tmp_path):
    (tmp_path / "o.fxh").write_text("#pragma once\nfloat o;\n")
    (tmp_path / "g.fxh").write_text(
        "/* header */\n#if !defined(G_FXH)\n#define G_FXH\nfloat g;\n#endif\n")
    (tmp_path / "main.fx").write_text('#include "o.fxh"\n#include "g.fxh"\n#include "o.fxh"\n'
                                      '#include "g.fxh"\n#undef G_FXH\n#include "g.fxh"\n')
    u, d = pp_file(str(tmp_path / "main.fx"))
    assert not d.items
    assert toks(u.text) == toks("float o; float g; float g;")
    assert [p.text for p in u.pragmas] == []


def test_directory_and_unreadable_main_file(tmp_path):
    u, d = pp_file(str(tmp_path))
    assert codes(d) == ["X1507"] and d.items[0].loc is not None
    assert u.text == "" and u.main_file.path == str(tmp_path)
    u, d = pp_file(str(tmp_path / "nope.fx"))
    assert codes(d) == ["X1507"]
    u, d = pp(None, path=None)  # neither path nor text
    assert codes(d) == ["X1507"]


# -- bad input: binary, truncation, limits ------------------------------------------------------
def test_binary_garbage_gives_fx9000():
    rnd = random.Random(1)
    data = bytes(rnd.randrange(256) for _ in range(4000)) + b"\0\0"
    u, d = pp(data)
    assert codes(d) == ["FX9000"]
    assert d.items[0].loc is not None and u.text == ""
    # mostly control characters, no NUL
    u, d = pp(bytes(rnd.choice(b"\x01\x02\x03\x1b\x7fab") for _ in range(500)))
    assert codes(d) == ["FX9000"]


def test_binary_include_gives_fx9000_and_goes_on(tmp_path):
    (tmp_path / "bin.fxh").write_bytes(b"\x00\x01\x02\xff" * 100)
    (tmp_path / "main.fx").write_text('#include "bin.fxh"\n#include "bin.fxh"\nfloat after;\n')
    u, d = pp_file(str(tmp_path / "main.fx"))
    assert codes(d) == ["FX9000"]
    assert toks(u.text) == toks("float after;")


def test_encodings():
    u, d = pp("\ufefffloat a; // café\n".encode("utf-8"))
    assert not d.items and u.text.startswith("float a;")
    u, d = pp(b"float b; // caf\xe9\n")  # not UTF-8: latin-1, silently
    assert not d.items and toks(u.text) == toks("float b;")
    u, d = pp("float c;\n".encode("utf-16"))
    assert not d.items and toks(u.text) == toks("float c;")


@pytest.mark.parametrize("src, code", [
    ("#define F(a, b) a + b\nfloat x = F(1,\n  2", "X1500"),       # cut inside a macro call
    ("float a;\n/* never closed\nfloat b;\n", "X1500"),             # cut inside a comment
    ("#if 1\nfloat a;\n", "X1509"),                                 # cut inside #if
    ('string s = "cut\nfloat b;\n', "X1500"),                       # cut inside a string
    ("#define F(a) a\nF(\n#define G 1\nfloat b;\n", "X1500"),      # a directive inside a call
])
def test_truncated_input_gives_diagnostics(src, code):
    u, d = pp(src)
    assert code in codes(d)
    assert isinstance(u.text, str)


def test_every_truncation_of_a_real_effect_is_safe():
    src = r"""// Post effect
#include "missing_optional.fxh"
#define DECLARE_QUAD_TEX(TexName,SampName,PixFmt) texture TexName : RENDERCOLORTARGET < \
    float2 ViewPortRatio = {1.0,1.0}; string Format = #PixFmt ; >; \
    sampler2D SampName = sampler_state { texture = <TexName>; };
#if defined(FX_COMPOSER) || (1 + 2 * 3 == 7)
DECLARE_QUAD_TEX(SceneTexture, SceneSampler, A8R8G8B8)
#else
#error no
#endif
/* a comment */ float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(SceneSampler, uv); }
technique T < string Script = "Pass=p0;"; > { pass p0 { PixelShader = compile ps_2_0 PS(); } }
"""
    for cut in range(len(src) + 1):
        u, d = pp(src[:cut])
        assert isinstance(u.text, str)
        for off in (0, len(u.text) // 2, len(u.text)):
            assert u.source_map.resolve(off) is not None


def test_random_token_soup_never_raises():
    rnd = random.Random(7)
    pieces = ["#define F(a,...) a ## __VA_ARGS__ #a\n", "#if", "#elif", "#else\n", "#endif\n",
              "#include", "#line", "#undef F\n", "F(", ")", ",", "(", "'", '"', "/*", "*/", "//",
              "\\\n", "\n", " ", "x", "1/0", "defined", "##", "#", "__LINE__", "__FILE__", "0x",
              "\r\n", "\t", "<", ">", "?", ":", "...", "\x01", "é"]
    for _ in range(300):
        src = "".join(rnd.choice(pieces) for _ in range(rnd.randrange(1, 60)))
        u, d = pp(src)
        assert isinstance(u.text, str)


def test_expansion_depth_limit():
    src = "#define M0 x\n" + "".join(f"#define M{i} M{i - 1}\n" for i in range(1, 20))
    u, d = pp(src + "M5 M19\nfloat after;\n", max_expansion_depth=10)
    assert codes(d) == ["X1519"]
    assert d.items[0].loc.line_col == (21, 4)
    assert toks(u.text) == toks("x float after;")


def test_deeply_nested_arguments_do_not_crash():
    src = "#define F(x) (x)\n" + "F(" * 600 + "1" + ")" * 600 + "\nfloat after;\n"
    u, d = pp(src)
    assert "X1519" in codes(d)
    assert "float after" in u.text
    u, d = pp("#if " + "(" * 5000 + "1" + ")" * 5000 + "\nyes\n#endif\n")
    assert isinstance(u.text, str)


def test_output_size_limit():
    defs = "".join(f"#define A{i} A{i - 1} A{i - 1}\n" for i in range(1, 41))
    src = "#define A0 x\n" + defs + "A40\n"
    t0 = time.process_time()
    u, d = pp(src, max_output_chars=100_000)
    assert time.process_time() - t0 < 10
    assert codes(d) == ["X1519"]
    assert len(u.text) <= 100_100
    u, d = pp("float x;\n" * 1000, max_output_chars=500)
    assert codes(d) == ["X1519"]


def test_exponential_argument_blowup_is_stopped():
    src = "#define D(x) x x\n" + "D(" * 40 + "y" + ")" * 40 + "\n"
    t0 = time.process_time()
    u, d = pp(src, max_output_chars=100_000)
    assert time.process_time() - t0 < 10
    assert codes(d) == ["X1519"]


# -- source map details ---------------------------------------------------------------------------
def test_map_after_include_and_expansion_round_trip(tmp_path):
    (tmp_path / "h.fxh").write_text("#define MUL(a, b) ((a) * (b))\nfloat h_value;\n")
    (tmp_path / "main.fx").write_text('// x\n#include "h.fxh"\nfloat m = MUL(h_value, 2.0);\n'
                                      '/* long\ncomment */ float tail;\n')
    u, d = pp_file(str(tmp_path / "main.fx"))
    assert not d.items
    loc = at(u, "h_value")
    assert loc.file.path.endswith("h.fxh") and loc.line_col == (2, 7)
    loc = at(u, "h_value", 1)  # argument inside the expansion: its own spelling in main.fx
    assert loc.file is u.main_file and loc.line_col == (3, 15)
    loc = at(u, "*")
    assert loc.file is u.main_file and loc.line_col == (3, 11)
    assert loc.expansions[0].macro == "MUL"
    assert loc.expansions[0].defined_at.file.path.endswith("h.fxh")
    loc = at(u, "float tail")
    assert loc.line_col == (5, 12)
    # the end of the output maps into the main file (for "unexpected end of input")
    end = u.source_map.resolve(len(u.text))
    assert end.file is u.main_file
    check_map(u)


def test_segments_are_ordered_and_few_for_plain_text():
    src = "".join(f"float v{i} = {i}.0; // comment {i}\n" if i % 3 else f"float v{i};\n"
                  for i in range(300))
    u, d = pp(src)
    starts = [s.out_start for s in u.source_map.segments]
    assert starts == sorted(starts) and len(set(starts)) == len(starts)
    assert len(starts) < 250  # one per copied run (a cut comment ends a run), not per token
    check_map(u)


# -- speed ----------------------------------------------------------------------------------------
def test_speed_is_linear():
    block = ("float4 Color{i} : COLOR < string UIName = \"c\"; > = {{1, 0, 0, 1}}; // c\n"
             "#if QUALITY > 1\nfloat q{i} = SAT(x{i}) * PI;\n#endif\n/* two\n lines */\n"
             "struct S{i} {{ float a; }};\n")
    head = "#define QUALITY 2\n#define PI 3.14\n#define SAT(x) clamp((x), 0, 1)\n"

    def run(n):
        src = head + "".join(block.format(i=i) for i in range(n))
        t0 = time.process_time()
        u, d = pp(src)
        assert not d.items
        return time.process_time() - t0

    small, large = run(1000), run(8000)
    assert large < 15  # 56k lines
    assert large < 8 * small * 2.5 + 0.5  # linear, with slack for noise
