#!/usr/bin/env python3
"""Finds full expressions that make more than one order-dependent call (DESIGN.md, "Randomness
and reproducibility"; issue 10).

C++ leaves the order in which the arguments of a call, and the operands of most operators, are
evaluated unspecified: GCC evaluates the arguments of `Eigen::Vector3d v(rng.normal(),
rng.normal(), rng.normal())` right to left, clang left to right, so the two builds drew the same
numbers into different coordinates and every simulated EEG sample differed. The rule of the
project is therefore: one order-dependent call per full expression; draw into named locals, one
statement each.

Order-dependent calls are found by name, in two groups:
  1. the draws of kernel::RandomStream (its public methods, read from engine/kernel/random.hpp);
  2. every function that takes a `RandomStream&` (it draws from the stream it is given),
     collected from the sources.
(Methods of classes that own a stream were tried as a third group: by name alone they cannot be
told from unrelated methods such as Eigen's row(), and gave dozens of false alarms.)
After comments and literals are blanked, the text is split into full expressions at `;`, `{`,
`}` and at commas outside parentheses (declarators and the comma operator are sequenced), so a
lambda's body is checked on its own and `double a = rng.normal(), b = rng.normal();` is not an
alarm. A braced initialiser list is sequenced left to right by the language, and the split at
`{` leaves it alone. An expression with two such calls is reported with file:line; one that is
sequenced on purpose (`&&`, `||`, `?:`) may carry the comment `// order-checked: <why>` on its
line.

Usage: order_dependent_calls.py [--self-test FIXTURE] ROOT DIR...
Exit 0: none found; 1: found (listed); 2: bad usage.
"""
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".cc"}
ALLOW_MARK = "order-checked:"


def blank_comments_and_literals(text):
    """The text with comments, string and character literals replaced by spaces (newlines kept,
    so line numbers stay right). Raw strings R"delim(...)delim" are handled."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            # A digit separator (1'000'000) is not a character literal.
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def random_stream_methods(root):
    """Public member functions of kernel::RandomStream (the draws), from its header."""
    header = (root / "engine/kernel/random.hpp").read_text()
    body = re.search(r"class RandomStream\s*\{(.*?)\n\};", header, re.S)
    if not body:
        raise SystemExit("order_dependent_calls: class RandomStream not found in engine/kernel/random.hpp")
    public = blank_comments_and_literals(body.group(1)).split("private:")[0]
    names = set()
    for m in re.finditer(r"\b([a-z_][a-z0-9_]*)\s*\(", public):
        name = m.group(1)
        if name not in {"RandomStream", "explicit", "static", "return", "from_seed", "from_state"}:
            names.add(name)
    return names


def functions_taking_a_stream(texts):
    """Names of functions declared with a RandomStream& parameter."""
    names = set()
    for text in texts:
        for m in re.finditer(r"\b([A-Za-z_]\w*)\s*\(([^;{}()]*)\)", text):
            if re.search(r"\bRandomStream\s*&", m.group(2)):
                names.add(m.group(1))
    return names


CALL_CONTEXT_EXCLUDED = re.compile(r"(?:\b(?:void|double|float|int|bool|auto|std::\w+|Decision)\s*&?\s*|::)$")


def find_unsequenced(path, text, names):
    """(line, segment text) of each full expression in `text` with two or more calls in `names`."""
    blanked = blank_comments_and_literals(text)
    raw_lines = text.split("\n")
    found = []
    call = re.compile(r"\b(" + "|".join(sorted(map(re.escape, names))) + r")\s*\(")
    seg_start = 0
    depth = 0  # of ( and [ within the current segment
    for k in range(len(blanked) + 1):
        if k < len(blanked):
            ch = blanked[k]
            if ch in "([":
                depth += 1
            elif ch in ")]":
                depth = max(depth - 1, 0)
            # A comma outside any parentheses separates declarators or is the comma operator:
            # both are sequenced.
            if not (ch in ";{}" or (ch == "," and depth == 0)):
                continue
            if ch in ";{}":
                depth = 0
        segment = blanked[seg_start:k]
        calls = []
        for m in call.finditer(segment):
            before = segment[:m.start()]
            # A declaration or definition of such a function ("double normal(", "X::normal(") is not a call.
            if CALL_CONTEXT_EXCLUDED.search(before):
                continue
            calls.append(m)
        if len(calls) >= 2:
            first_line = blanked.count("\n", 0, seg_start + calls[0].start()) + 1
            last_line = blanked.count("\n", 0, seg_start + calls[-1].start()) + 1
            allowed = any(ALLOW_MARK in raw_lines[l - 1] for l in range(first_line, last_line + 1))
            if not allowed:
                shown = " ".join(segment.split())
                found.append((first_line, [m.group(1) for m in calls], shown[:160]))
        seg_start = k + 1
    return found


def main(argv):
    args = argv[1:]
    fixture = None
    if args[:1] == ["--self-test"]:
        if len(args) < 2:
            print(__doc__, file=sys.stderr)
            return 2
        fixture = pathlib.Path(args[1])
        args = args[2:]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(args[0])
    files = sorted(p for d in args[1:] for p in (root / d).rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())
    if not files:
        print(f"order_dependent_calls: no sources under {args[1:]} in {root}", file=sys.stderr)
        return 2
    texts = {p: p.read_text() for p in files}
    blanked = [blank_comments_and_literals(t) for t in texts.values()]
    names = random_stream_methods(root) | functions_taking_a_stream(blanked)

    if fixture is not None:
        # The checker must find every line marked "// EXPECT:" in the fixture, and nothing else.
        text = fixture.read_text()
        expected = {i + 1 for i, line in enumerate(text.split("\n")) if "// EXPECT:" in line}
        got = {line for line, _, _ in find_unsequenced(fixture, text, names)}
        if got != expected:
            print(f"order_dependent_calls self-test: expected findings on lines {sorted(expected)}, got {sorted(got)}")
            return 1
        print(f"order_dependent_calls self-test: {len(expected)} expected findings, all found, no others")
        return 0

    total = 0
    for path, text in texts.items():
        for line, calls, shown in find_unsequenced(path, text, names):
            total += 1
            print(f"{path.relative_to(root)}:{line}: {len(calls)} order-dependent calls in one full expression "
                  f"({', '.join(calls)}); their order is unspecified: make one call per statement\n    {shown}")
    print(f"order_dependent_calls: {len(files)} files, {len(names)} order-dependent function names, {total} findings")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
