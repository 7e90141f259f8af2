#!/usr/bin/env python3
"""Layout check (issue 13): no file under src/, apps/ or include/ over 400 lines, no function over 120.

Usage: check-layout.py [--root DIR] [--report] [--max-file N] [--max-function N] [--self-test]
Prints one line per file or function over its limit and exits 1 when there is any (0 with --report);
--self-test checks the scanner itself on a generated tree with known answers.
Functions are found by a brace-matching scan: a '{' at namespace or class scope whose preceding text
ends in ')' (optionally followed by const/noexcept/override/-> type/initializer list) opens a function
body; everything up to its matching '}' (lambdas and local classes included) counts as its lines.
Comments, string and character literals and preprocessor lines are blanked first so their braces do
not count; a constructor's brace-initialized members do not end its head.
"""
import argparse
import os
import re
import sys

DIRS = ("src", "apps", "include")
EXTS = (".cpp", ".cc", ".cxx", ".h", ".hpp", ".hh", ".ipp", ".inl")
SCOPE_WORDS = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
INIT_LIST = re.compile(r"\)\s*(?:noexcept\s*)?:(?!:)")  # ") : member(...)" of a constructor
KEYWORD_HEADS = ("if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignas",
                 "static_assert", "requires")


def blank_comments_and_strings(text):
    """Replaces comments and literals with spaces, keeping newlines, so braces and lines stay put."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if c == "/" and nxt == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and nxt == '"' and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]{0,16})\(', text[i:])
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                j = n if end < 0 else end + len(m.group(1)) + 2
                out.append(re.sub(r"[^\n]", " ", text[i:j]))
                i = j
            else:
                out.append(c)
                i += 1
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum() and nxt.isalnum():
                out.append(" ")  # digit separator: 1'000'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def blank_preprocessor(text):
    """Blanks preprocessor lines (with continuations): a macro's braces are not a function."""
    lines = text.split("\n")
    cont = False
    for k, line in enumerate(lines):
        if cont or line.lstrip().startswith("#"):
            cont = line.rstrip().endswith("\\")
            lines[k] = " " * len(line)
    return "\n".join(lines)


def opens_function(prefix):
    """Whether the text before a '{' at namespace/class scope is a function head."""
    head = prefix.strip()
    init = INIT_LIST.search(head)  # constructor initializer list
    if init:
        head = head[: init.start() + 1]
    while True:  # trailing qualifiers and a trailing return type after the parameter list
        stripped = re.sub(r"\s*(?:\b(?:const|noexcept|override|final|mutable|volatile)\b|&&|&)$", "", head)
        stripped = re.sub(r"\s*->\s*[\w:<>,\s*&]+$", "", stripped)
        if stripped == head:
            break
        head = stripped
    if not head.endswith(")"):
        return False
    depth, k = 0, len(head) - 1
    while k >= 0:  # the '(' that opens the last parameter list
        depth += {")": 1, "(": -1}.get(head[k], 0)
        if depth == 0:
            break
        k -= 1
    word = re.search(r"([\w:~<>=!+\-*/%&|^\[\]]+)\s*$", head[:k])
    if not word:
        return False
    return word.group(1) not in KEYWORD_HEADS


def functions(text):
    """Yields (name, first_line, line_count) for each function body at namespace/class scope."""
    clean = blank_preprocessor(blank_comments_and_strings(text))
    stack = []  # one entry per open brace: "scope" or ("function", name, line) or "other"
    stmt_start = 0
    line = 1
    for i, c in enumerate(clean):
        if c == "\n":
            line += 1
        elif c == "{":
            in_function = any(isinstance(e, tuple) for e in stack)
            if in_function:
                stack.append("other")
            else:
                prefix = clean[stmt_start:i]
                if INIT_LIST.search(prefix) and not prefix.rstrip().endswith((")", "}")):
                    stack.append("init")  # a member's brace initializer: the body's '{' comes later
                    continue
                if opens_function(prefix):
                    name = re.search(r"([\w:~]+(?:operator\S*)?)\s*\(", prefix)
                    stack.append(("function", name.group(1) if name else "?", line))
                elif SCOPE_WORDS.search(prefix) or prefix.strip() == "":
                    stack.append("scope")
                else:
                    stack.append("other")  # an initializer at namespace scope, an enum body
            stmt_start = i + 1
        elif c == "}":
            top = stack.pop() if stack else "scope"
            if isinstance(top, tuple):
                yield top[1], top[2], line - top[2] + 1
            if top != "init" and not any(isinstance(e, tuple) for e in stack):
                stmt_start = i + 1
        elif c == ";" and not any(isinstance(e, tuple) for e in stack):
            stmt_start = i + 1
        elif c == ":" and not any(isinstance(e, tuple) for e in stack):
            # "public:" / "private:" labels end a class-scope head.
            tail = clean[stmt_start:i].strip()
            if tail in ("public", "private", "protected"):
                stmt_start = i + 1


def scan(root, max_file, max_function):
    problems = []
    for top in DIRS:
        base = os.path.join(root, top)
        for dirpath, dirnames, filenames in os.walk(base):
            dirnames.sort()
            for fn in sorted(filenames):
                if not fn.endswith(EXTS):
                    continue
                path = os.path.join(dirpath, fn)
                rel = os.path.relpath(path, root)
                with open(path, encoding="utf-8", errors="replace") as f:
                    text = f.read()
                nlines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
                if nlines > max_file:
                    problems.append(f"{rel}: {nlines} lines (file limit {max_file})")
                for name, first, count in functions(text):
                    if count > max_function:
                        problems.append(f"{rel}:{first}: function {name} is {count} lines (limit {max_function})")
    return problems


def self_test():
    """Checks the scanner on a generated tree with known answers; returns 0 when all hold."""
    import tempfile

    def body(n):  # a function of exactly n lines (head and closing brace included)
        return "int f%d(int a) {\n" % n + "  a += 1;\n" * (n - 2) + "}\n"

    cases = {
        "src/ok.cpp": body(120) + "struct S {\n  void m() const {\n" + "    x();\n" * 10 + "  }\n};\n",
        "src/long_fn.cpp": "namespace n {\nnamespace {\n" + body(121) + "}  // namespace\n}  // namespace n\n",
        "src/lambda.cpp": "void g() {\n  auto l = [&](int) {\n" + "    y();\n" * 120 + "  };\n}\n",
        "src/strings.cpp": 'const char* s = "{{{";\n// }}} {\n/* { */\n' + body(10),
        "src/init.cpp": "A::A(int v) : v_(v), w_{v} {\n" + "  z();\n" * 130 + "}\n",
        "include/big.h": "// x\n" * 401,
        "apps/ctl.cpp": "int h() {\n  for (int i = 0; i < 3; ++i) {\n    if (i) {\n    }\n  }\n  return 0;\n}\n",
        "tests/ignored.cpp": body(500),
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, text in cases.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        got = scan(root, 400, 120)
    want = [
        "include/big.h: 401 lines (file limit 400)",
        "src/init.cpp:1: function A::A is 132 lines (limit 120)",
        "src/lambda.cpp:1: function g is 124 lines (limit 120)",
        "src/long_fn.cpp:3: function f121 is 121 lines (limit 120)",
    ]
    if sorted(got) != sorted(want):
        print("check-layout self-test failed:\n  got  %s\n  want %s" % (sorted(got), sorted(want)), file=sys.stderr)
        return 1
    print("check-layout self-test: ok")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                    help="repository root (default: the folder above this script)")
    ap.add_argument("--report", action="store_true", help="print the list but exit 0")
    ap.add_argument("--max-file", type=int, default=400, help="most lines in a file (default 400)")
    ap.add_argument("--max-function", type=int, default=120, help="most lines in a function (default 120)")
    ap.add_argument("--self-test", action="store_true", help="check the scanner on a generated tree and exit")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    problems = scan(os.path.abspath(args.root), args.max_file, args.max_function)
    for p in problems:
        print(p)
    if problems and not args.report:
        print(f"check-layout: {len(problems)} over the limits; split those files/functions "
              f"(run with --report to list without failing)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
