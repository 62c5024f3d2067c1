"""Source files, spans and locations.

Takes: file paths / text / bytes.  Gives: `read_source_file` (a source file's bytes: a regular
file only, at most `max_bytes`), `decode_source` (a file's bytes as text),
`SourceFile` (text + line table), `Span` (offsets into the preprocessed text of one translation
unit, kept on every AST node), `Location` (file, line, column, macro-expansion chain) computed
only when a diagnostic is printed, and `SourceMap`, the preprocessor's record of where every
byte of its output came from.

Records: the 5 record classes here are fxc.records classes, their `__slots__` and
`__init__` written in place by tools/build_nodes.py (why not dataclasses: fxc/records.py).
"""

from __future__ import annotations

from bisect import bisect_right
from collections import namedtuple

from .records import FrozenRecord, Record

# Encodings tried, in order, for a file that is not UTF-8.  Effect files come from Windows
# editors: Shift-JIS (cp932: MikuMikuEffect suites, Japanese comments and UI strings) or the
# Western ANSI code page (cp1252); latin-1 takes whatever is left (it decodes every byte).
# cp932 goes first because reading a Shift-JIS file as cp1252 turns the second byte of
# characters such as 表 (0x95 0x5C) into a backslash that splices a `//` comment with the next
# line or escapes a string's closing quote; the reverse mistake only garbles comment and
# string text: no cp932 trail byte is a quote, `*`, `/` or newline.
LEGACY_ENCODINGS = ("cp932", "cp1252", "latin-1")


# The most source one compile reads (the main file and every include, together), unless the
# caller says otherwise (--max-source-bytes, API max_source_bytes=).  Real effects are far
# smaller (the largest FX Composer / DirectX SDK / MikuMikuEffect files are a few hundred KB
# with their includes); the preprocessor's output is capped at 16 million characters anyway,
# and parsing that much takes minutes and GBs: a bigger source is refused before it is read.
DEFAULT_MAX_SOURCE_BYTES = 16 << 20  # 16 MiB


def read_source_file(path, max_bytes: int | None = DEFAULT_MAX_SOURCE_BYTES) -> bytes:
    """The bytes of the source file `path`, read safely: only a regular file (a directory, FIFO,
    socket or device such as /dev/zero is refused without waiting for a writer or reading a
    byte) and at most `max_bytes` (None: no cap).  Raises OSError, its `strerror` the reason
    for a diagnostic; `errno.EFBIG` when the file is over `max_bytes`.  The one home for
    reading effect source, used for the main file, every #include and the compile cache."""
    import errno
    import os

    with open_regular_file(path) as f:
        st = os.fstat(f.fileno())
        if max_bytes is not None and st.st_size > max_bytes:
            raise OSError(errno.EFBIG, over_source_limit(max_bytes, st.st_size))
        data = f.read() if max_bytes is None else f.read(max_bytes + 1)
        if max_bytes is not None and len(data) > max_bytes:
            raise OSError(errno.EFBIG, over_source_limit(max_bytes))  # it grew while read
        return data


def open_regular_file(path):
    """`path` opened for reading in binary, if it is a regular file; else OSError (EINVAL, the
    kind of file in its strerror) without waiting for a FIFO's writer or reading a byte."""
    import errno
    import os
    import stat

    # O_NONBLOCK: opening a FIFO with no writer returns at once (and is then refused)
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
    f = os.fdopen(fd, "rb")
    st = os.fstat(fd)  # of what was opened: no window for a swap after a check by name
    if not stat.S_ISREG(st.st_mode):
        f.close()
        raise OSError(errno.EINVAL, f"not a regular file ({_file_kind(st.st_mode)})")
    return f


def _file_kind(mode: int) -> str:
    import stat

    for test, kind in (
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISFIFO, "a FIFO"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return kind
    return "not a plain file"


def over_source_limit(limit: int, size: int | None = None, unit: str = "bytes") -> str:
    """'N bytes, over the source size limit of M bytes (--max-source-bytes, ...)'."""
    have = "" if size is None else f"{size:,} {unit}, "
    return f"{have}over the source size limit of {limit:,} bytes (--max-source-bytes, max_source_bytes=)"


def decode_source(data: bytes) -> tuple[str | None, str]:
    """A source file's bytes -> (text, encoding); text None when the bytes hold a NUL (binary).

    UTF-16 with a BOM, then UTF-8 (a BOM is dropped), then the first of `LEGACY_ENCODINGS` that
    decodes the whole file strictly.  So comments and string literals may hold any bytes and
    string literals (annotation values such as UIName) keep the characters their author saw;
    code is ASCII in every one of these.  Line and column numbers count characters of the
    decoded text, as for UTF-8 files."""
    text: str | None = None
    enc = ""
    if data[:2] in (b"\xff\xfe", b"\xfe\xff"):
        try:
            text, enc = data.decode("utf-16"), "utf-16"
        except UnicodeDecodeError:
            pass
    if text is None:
        if b"\0" in data:
            return None, ""
        if data.startswith(b"\xef\xbb\xbf"):
            data = data[3:]
        for enc in ("utf-8", *LEGACY_ENCODINGS):  # utf-8 needs no codec module import
            try:
                text = data.decode(enc)
                break
            except UnicodeDecodeError:
                continue
    assert text is not None  # latin-1, the last encoding tried, decodes any bytes
    return (text[1:] if text.startswith("\ufeff") else text), enc


def real_folder(d: str) -> str:
    """A folder as confinement compares it: symlinks resolved, case-normalised ("" = ".")."""
    import os

    try:
        return os.path.normcase(os.path.realpath(d or "."))
    except (OSError, ValueError):
        return os.path.normcase(os.path.abspath(d or "."))


def inside_folders(path: str, folders) -> bool:
    """Is the file `path` (symlinks resolved) inside one of `folders` (each a `real_folder`)?
    The one rule `--root` confinement follows, for includes and texture files alike."""
    import os

    try:
        real = os.path.normcase(os.path.realpath(path))
    except (OSError, ValueError):
        return False
    for r in folders:
        try:
            if os.path.commonpath([real, r]) == r:
                return True
        except ValueError:  # different drives (Windows) or mixed absolute/relative
            continue
    return False


class SourceFile:
    """One file's text and a lazily built table of line starts."""

    __slots__ = ("path", "text", "_lines")

    def __init__(self, path: str, text: str):
        self.path = path
        self.text = text
        self._lines: list[int] | None = None

    def _line_starts(self) -> list[int]:
        if self._lines is None:
            starts = [0]
            find = self.text.find
            i = find("\n")
            while i >= 0:
                starts.append(i + 1)
                i = find("\n", i + 1)
            self._lines = starts
        return self._lines

    def line_col(self, offset: int) -> tuple[int, int]:
        """1-based (line, column) of a character offset."""
        starts = self._line_starts()
        i = bisect_right(starts, offset) - 1
        return i + 1, offset - starts[i] + 1

    def line_text(self, line: int) -> str:
        starts = self._line_starts()
        if not 1 <= line <= len(starts):
            return ""
        s = starts[line - 1]
        e = starts[line] - 1 if line < len(starts) else len(self.text)
        return self.text[s:e].rstrip("\r")

    def __repr__(self) -> str:
        return f"SourceFile({self.path!r})"


class Span(namedtuple("Span", ("start", "end"))):
    """Half-open range of offsets in a unit's preprocessed text: a named tuple `(start, end)`.
    (`collections.namedtuple`, which `typing.NamedTuple` wraps: collections is imported anyway,
    typing costs ~4.7 ms of a cold start.)"""

    __slots__ = ()

    def cover(self, other: Span) -> Span:
        return Span(min(self.start, other.start), max(self.end, other.end))


class Expansion(FrozenRecord):
    """One macro expansion a token went through: the macro's name and where it is defined."""

    # record frozen: macro: str, defined_at: Location | None
    # fmt: off
    __slots__ = ('macro', 'defined_at')

    def __init__(self, macro: str, defined_at: Location | None) -> None:
        (self.macro, self.defined_at) = (macro, defined_at)
    # fmt: on
    # end record


class Location(FrozenRecord):
    # `#line` directives rename/renumber; (line_delta, path override) applied when printing.
    # record frozen: file: SourceFile, offset: int, line_delta: int = 0, path_override: str | None = None,
    #   expansions: tuple[Expansion, ...] = ()
    # fmt: off
    __slots__ = ('file', 'offset', 'line_delta', 'path_override', 'expansions')

    def __init__(self, file: SourceFile, offset: int, line_delta: int = 0, path_override: str | None = None,
        expansions: tuple[Expansion, ...] = ()) -> None:
        (self.file, self.offset, self.line_delta, self.path_override, self.expansions) = (file, offset, line_delta,
            path_override, expansions)
    # fmt: on
    # end record

    @property
    def path(self) -> str:
        return self.path_override or self.file.path

    @property
    def line_col(self) -> tuple[int, int]:
        line, col = self.file.line_col(self.offset)
        return line + self.line_delta, col

    @property
    def physical_line(self) -> int:
        return self.file.line_col(self.offset)[0]


class Segment(Record):
    """Output text from `out_start` on came from `file` at `file_offset` (advancing together),
    or, when `fixed` is set, every output character maps to the single origin `file_offset`
    (macro-expansion text maps to its invocation site)."""

    # record: out_start: int, file: SourceFile, file_offset: int, fixed: bool = False, line_delta: int = 0,
    #   path_override: str | None = None, expansions: tuple[Expansion, ...] = ()
    # fmt: off
    __slots__ = ('out_start', 'file', 'file_offset', 'fixed', 'line_delta', 'path_override', 'expansions')

    def __init__(self, out_start: int, file: SourceFile, file_offset: int, fixed: bool = False,
        line_delta: int = 0, path_override: str | None = None, expansions: tuple[Expansion, ...] = ()) -> None:
        (self.out_start, self.file, self.file_offset, self.fixed, self.line_delta, self.path_override,
            self.expansions) = (out_start, file, file_offset, fixed, line_delta, path_override, expansions)
    # fmt: on
    # end record


class SourceMap:
    """Maps offsets of preprocessed text back to user locations."""

    def __init__(self) -> None:
        self.segments: list[Segment] = []
        self._starts: list[int] = []

    def add(self, seg: Segment) -> None:
        if self.segments and self._starts[-1] == seg.out_start:
            self.segments[-1] = seg
        else:
            self.segments.append(seg)
            self._starts.append(seg.out_start)

    def resolve(self, offset: int) -> Location | None:
        if not self.segments:
            return None
        i = bisect_right(self._starts, offset) - 1
        if i < 0:
            i = 0
        seg = self.segments[i]
        off = seg.file_offset if seg.fixed else seg.file_offset + (offset - seg.out_start)
        off = max(0, min(off, len(seg.file.text)))
        return Location(seg.file, off, seg.line_delta, seg.path_override, seg.expansions)

    @classmethod
    def identity(cls, file: SourceFile) -> SourceMap:
        m = cls()
        m.add(Segment(0, file, 0))
        return m


class Pragma(FrozenRecord):
    """A `#pragma` line the preprocessor kept: its text after `pragma`, the offset in the
    output text where it stood (position-dependent pragmas such as `pack_matrix` apply to the
    declarations after it) and where it was written."""

    # record frozen: offset: int, text: str, loc: Location
    # fmt: off
    __slots__ = ('offset', 'text', 'loc')

    def __init__(self, offset: int, text: str, loc: Location) -> None:
        (self.offset, self.text, self.loc) = (offset, text, loc)
    # fmt: on
    # end record


class Unit(Record):
    """A preprocessed translation unit: the text the parser sees and where it came from;
    `truncated` when a limit (output or expansion too large) stopped the preprocessor part-way:
    the text is then not worth parsing."""

    # record: text: str, source_map: SourceMap, main_file: SourceFile, files: list[SourceFile] = [],
    #   pragmas: list[Pragma] = [], truncated: bool = False
    # fmt: off
    __slots__ = ('text', 'source_map', 'main_file', 'files', 'pragmas', 'truncated')

    def __init__(self, text: str, source_map: SourceMap, main_file: SourceFile,
        files: list[SourceFile] | None = None, pragmas: list[Pragma] | None = None,
        truncated: bool = False) -> None:
        (self.text, self.source_map, self.main_file, self.files, self.pragmas, self.truncated) = (text, source_map,
            main_file, [] if files is None else files, [] if pragmas is None else pragmas, truncated)
    # fmt: on
    # end record

    def locate(self, span_or_offset) -> Location | None:
        off = span_or_offset[0] if isinstance(span_or_offset, tuple) else span_or_offset
        return self.source_map.resolve(off)
