#!/usr/bin/env python3
"""The structure figures of the source (issue #24's acceptance): files over 400 lines and
functions over 80 lines, in C++ (.h, .cpp), the page's JavaScript and the scripts; and
the command folder's own limits (issue #33): cmd/ files over 150 lines, cmd/ functions
over 40 lines, where an Add*Command function is an option table except the body of its
callback lambda, which counts on its own.

  python3 scripts/structure.py [--all]

A C++ function is a definition that starts at column 0 (clang-format puts namespace
members there) with a line ending in '{' and ends at the next '}' at column 0; lambdas and
class members inside it count with it. Tests are listed apart (--all lists every file).
"""
import os
import re
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
SOURCE = (".h", ".cpp", ".js", ".py", ".sh")
SIGNATURE = re.compile(r"^[A-Za-z_].*\)\s*(const)?\s*(override)?\s*(noexcept)?\s*\{\s*$|^[A-Za-z_].*\{\s*$")
NOT_FUNCTION = re.compile(r"^(namespace|struct|class|enum|union|extern|typedef|using|static_assert)\b|=\s*\{|^\s*#")


def tracked():
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True).stdout
    return [f for f in out.split() if f.endswith(SOURCE) and "/vendor/" not in f
            and os.path.isfile(os.path.join(ROOT, f))]


def long_functions(path, limit=80):
    lines = open(os.path.join(ROOT, path), encoding="utf-8", errors="replace").read().split("\n")
    found, start, name = [], None, ""
    for i, line in enumerate(lines):
        if start is None:
            if SIGNATURE.match(line) and not NOT_FUNCTION.search(line) and "(" in "".join(lines[max(0, i - 3):i + 1]):
                # the signature may begin a few lines up (wrapped parameters)
                j = i
                while j > 0 and lines[j - 1] and not lines[j - 1].startswith(("}", "//", "#")) and lines[j - 1][0] == " ":
                    j -= 1
                start, name = i, (lines[j - 1] if j > 0 and lines[j][0] == " " else lines[j]).strip()
        elif line.startswith("}"):
            n = i - start + 1
            if n > limit:
                found.append((n, f"{path}:{start + 1}", name[:90]))
            start = None
    return found


CMD_FILE_LIMIT, CMD_FUNCTION_LIMIT = 150, 40
CALLBACK = re.compile(r"->callback\(\[.*\]\s*(\(.*\))?\s*(mutable)?\s*\{\s*$")


def cmd_functions(path, limit=CMD_FUNCTION_LIMIT):
    """The command folder's functions over `limit` lines. An Add*Command function is an
    option table, except the body of its callback lambda, which counts on its own."""
    found = []
    lines = open(os.path.join(ROOT, path), encoding="utf-8", errors="replace").read().split("\n")
    for n, where, name in long_functions(path, limit=0):
        start = int(where.rsplit(":", 1)[1]) - 1
        if not re.search(r"\bAdd\w*Command\(", name) and not re.search(r"\bAdd\w*Command\(", lines[start]):
            if n > limit:
                found.append((n, where, name))
            continue
        for i in range(start, start + n):
            if not CALLBACK.search(lines[i]):
                continue
            indent = len(lines[i]) - len(lines[i].lstrip())
            j = i + 1
            while j < start + n and not (lines[j].startswith(" " * indent + "}") and
                                         len(lines[j]) - len(lines[j].lstrip()) == indent):
                j += 1
            body = j - i + 1
            if body > limit:
                found.append((body, f"{path}:{i + 1}", name + " (its callback)"))
    return found


def report_cmd(files):
    cmd = [f for f in files if f.startswith("cmd/") and f.endswith((".h", ".cpp"))]
    big = []
    for f in cmd:
        n = sum(1 for _ in open(os.path.join(ROOT, f), encoding="utf-8", errors="replace"))
        if n > CMD_FILE_LIMIT:
            big.append((n, f))
    funcs = [x for f in cmd for x in cmd_functions(f)]
    print(f"cmd/ files over {CMD_FILE_LIMIT} lines: {len(big)}")
    for n, f in sorted(big, reverse=True):
        print(f"  {n:5d}  {f}")
    print(f"cmd/ functions over {CMD_FUNCTION_LIMIT} lines (an Add*Command's option table "
          f"excepted, its callback counted): {len(funcs)}")
    for n, where, name in sorted(funcs, reverse=True):
        print(f"  {n:5d}  {where}  {name}")


def main():
    files = tracked()
    big, funcs = [], []
    for f in files:
        n = sum(1 for _ in open(os.path.join(ROOT, f), encoding="utf-8", errors="replace"))
        if n > 400:
            big.append((n, f))
        if f.endswith((".h", ".cpp")):
            funcs += long_functions(f)
    is_test = lambda p: p.startswith(("tests/", "bench/"))
    print(f"files over 400 lines: {sum(1 for _, f in big if not is_test(f))} in the source, "
          f"{sum(1 for _, f in big if is_test(f))} in tests and benchmarks")
    for n, f in sorted(big, reverse=True):
        print(f"  {n:5d}  {f}")
    src = [x for x in funcs if not is_test(x[1])]
    print(f"C++ functions over 80 lines: {len(src)} in the source, {len(funcs) - len(src)} in tests and benchmarks")
    for n, where, name in sorted(funcs, reverse=True):
        if "--all" in sys.argv or not is_test(where):
            print(f"  {n:5d}  {where}  {name}")
    report_cmd(files)
    return 0


if __name__ == "__main__":
    sys.exit(main())
