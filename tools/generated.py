"""`write_or_check(path, text, command)`: the end of a tool that regenerates a committed module.

Without `--check` on the command line it writes `text` to `path`; with it, it writes nothing
and exits 1 when the file differs (0 when current), naming the command that rebuilds it."""
import sys


def write_or_check(path, text: str, command: str, summary: str) -> None:
    if "--check" in sys.argv[1:]:
        current = path.read_text(encoding="utf-8") if path.is_file() else ""
        if current != text:
            print(f"{path} is stale: run {command}", file=sys.stderr)
            sys.exit(1)
        print(f"{path} is current")
        sys.exit(0)
    path.write_text(text, encoding="utf-8")
    print(f"wrote {path} ({summary})")
