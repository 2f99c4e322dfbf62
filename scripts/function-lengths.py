#!/usr/bin/env python3
"""Lists the functions in src/ longer than a limit (default 120 lines), longest first.

A function is counted from the first line of its signature to its closing brace. The scan
is lexical, not a C++ parser: it skips comments, string and character literals (raw
strings included), treats namespace, class, struct, union and enum bodies as transparent,
and takes any other brace block opened outside a function, after a parenthesised
signature, as a function body. Lambdas and local classes count towards the function that
holds them, which is what a reader has to take in at once.

Exit status: 0 when no function is over the limit, 1 otherwise (the ctest
`function_length` runs it on the tracked sources).

  scripts/function-lengths.py [--limit N] [--all] [ROOT]
"""

import argparse
import pathlib
import re
import sys

TRANSPARENT = re.compile(r"^\s*(?:inline\s+)?(namespace|class|struct|union|enum|extern)\b")
NAME = re.compile(r"((?:[\w~]+::)*operator\s*(?:\(\)|[^\s(]+)|[~\w:]+)\s*\(")


def without_template(header):
    """The header without its leading template<...> clauses."""
    h = header.lstrip()
    while h.startswith("template"):
        i = h.find("<")
        depth, j = 0, i
        while j < len(h):
            depth += {"<": 1, ">": -1}.get(h[j], 0)
            if depth == 0:
                break
            j += 1
        h = h[j + 1:].lstrip()
    return h


def strip_code(text):
    """The text with comments and literals blanked (newlines kept, so lines still count)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
            continue
        m = re.match(r'R"([^(\s]{0,16})\(', text[i:i + 20])
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = ")" + m.group(1) + '"'
            j = text.find(end, i + m.end())
            j = n if j < 0 else j + len(end)
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
            continue
        if c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            # a ' between digits is a digit separator (1'000), not a literal
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
            continue
        out.append(c)
        i += 1
    # Preprocessor lines (with their continuations) are not code a header could start with.
    return re.sub(r"(?m)^[ \t]*#(?:.*\\\n)*.*$", lambda m: re.sub(r"[^\n]", " ", m.group(0)),
                  "".join(out))


def functions(path):
    """(name, first line, last line) of every function body in one file."""
    code = strip_code(path.read_text(encoding="utf-8", errors="replace"))
    found = []
    stack = []  # per open brace: "transparent", "function", or "block"
    header_start = 0  # offset where the text before the next brace at this level begins
    for k, ch in enumerate(code):
        if ch in ";":
            if not any(s != "transparent" for s in stack):
                header_start = k + 1
        elif ch == "{":
            inside = any(s != "transparent" for s in stack)
            if inside:
                stack.append("block")
                continue
            header = code[header_start:k]
            if TRANSPARENT.search(without_template(header)):
                stack.append("transparent")
            elif "(" in header:
                stack.append("function")
                text = header.strip()
                first = code.count("\n", 0, header_start + (len(header) - len(header.lstrip())))
                name = NAME.search(without_template(text))
                stack[-1] = ("function", first + 1, name.group(1) if name else "?")
            else:  # an initializer or array at namespace level
                stack.append("block")
            header_start = k + 1
        elif ch == "}":
            if not stack:
                continue
            top = stack.pop()
            if isinstance(top, tuple):
                last = code.count("\n", 0, k) + 1
                found.append((top[2], top[1], last))
            if not any(s != "transparent" for s in stack):
                header_start = k + 1
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=str(pathlib.Path(__file__).resolve().parent.parent))
    ap.add_argument("--limit", type=int, default=120)
    ap.add_argument("--all", action="store_true", help="list every function, not only long ones")
    args = ap.parse_args()
    root = pathlib.Path(args.root)
    rows = []
    for p in sorted((root / "src").rglob("*")):
        if p.suffix not in (".cpp", ".hpp", ".cc", ".h"):
            continue
        for name, first, last in functions(p):
            rows.append((last - first + 1, str(p.relative_to(root)), first, name))
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    over = [r for r in rows if r[0] > args.limit]
    for lines, file, first, name in rows if args.all else over:
        print(f"{lines:5d}  {file}:{first}  {name}")
    if over:
        print(f"{len(over)} function(s) over {args.limit} lines", file=sys.stderr)
        return 1
    print(f"no function in src/ over {args.limit} lines ({len(rows)} functions)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
