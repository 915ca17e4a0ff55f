#!/usr/bin/env python3
"""The docs' test table, checked number by number against the test sources.

    readme_tolerances.py SOURCE_DIR docs/testing.md

The table headed `| what | how | tolerance and why |` (one per file; docs/testing.md holds it)
states what each test asserts. Below, "the README" is that file.
A test source ties itself to a row with a marker comment (`//` or `#`):

    constexpr double kTolerance = 1e-12;  // readme-tests: engine 1e-12
    // readme-tests: engine 5,000        <- on its own line: applies to the next statement
    // readme-tests: can-codec           <- no value: this file is (one of) the row's sources
    compare(s, 5000, 1);  // readme-tests: engine count:systems

    per_id=3200  # readme-tests: end-to-end 16,000=3200*5

The key (`engine`) is the start of the row's first cell in lower case, words joined by `-`, long
enough to name one row. A value is written as the README writes it (`5,000`, `1e-12`), and the
marked code must hold a literal equal to it, so changing the constant without the README (or the
README without the constant) fails. A value the README derives is NUMBER=EXPRESSION: the
arithmetic must give NUMBER and at least one of its numbers must be a literal of the marked code
(the constant it ties; the others are factors the marker states). `count:WORD` counts its
markers: the row must say `<that many> WORD`. Failures:

  - a marker's key names no row or several, its value is not in the row, or its code holds no
    such literal;
  - a row has no marker (no source), or states a number that no marker backs. Numbers that are
    measurements, not assertions, are exempt when the README says so: after `measured`, `seen`,
    `about` or `~` in the same clause (up to `(`, `)`, `;`, `:` or `, `). Numbers that are part
    of a formula or a name (`reach^3`, `(N-1)`, `q3`, `6R`, `%.17g`) are not read as numbers.

Adding a row: write it, then put a marker next to each constant or count it states.
"""
import os
import re
import sys

MARKER = re.compile(r"(?://|#)\s*readme-tests:\s*(?P<key>[a-z0-9-]+)(?P<values>[^\n]*)")
# A number of the README's prose: 5,000 / 1e-12 / 0.42 / 1.7e-15, not part of a word or formula.
PROSE_NUMBER = re.compile(r"(?<![\w.^/%-])(\d{1,3}(?:,\d{3})+|\d+(?:\.\d+)?(?:e-?\d+)?)(?![\w^/]|\.\d)")
# A literal in code: 5000, 5'000, 1e-12, 1.0, 98u, 0.5f (in a string too, for asserted text).
CODE_NUMBER = re.compile(r"(?<![\w.])(\d[\d']*(?:\.\d*)?(?:[eE][-+]?\d+)?)(?:[uUlLfFzZ]*)(?![\w.])")
MEASURED = re.compile(r"measured|seen|about|~")
CLAUSE_START = re.compile(r".*(?:[();:\[]|, )", re.S)
SOURCE_EXTENSIONS = (".cpp", ".h", ".js", ".sh", ".py", ".txt", ".cmake")
SELF = os.path.join("tests", "docs", os.path.basename(__file__))


def slug(text):
    return "-".join(re.findall(r"[a-z0-9]+", text.lower()))


def value(text):
    return float(text.replace(",", "").replace("'", ""))


def readme_rows(path):
    """[(line number, slug of the first cell, [cells])] of the first test table in the file."""
    rows, in_table = [], False
    for number, line in enumerate(open(path, encoding="utf-8").read().splitlines(), 1):
        if not rows and line.startswith("| what | how | tolerance and why |"):
            in_table = True
            continue
        if in_table and line.startswith("|---"):
            continue
        if in_table and line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            rows.append((number, slug(cells[0]), cells))
        elif in_table:
            break
    return rows


def stated_numbers(cells):
    """Values the row asserts: numbers of its how and tolerance cells, measurements left out."""
    stated = set()
    for cell in cells[1:]:
        for m in PROSE_NUMBER.finditer(cell):
            before = cell[:m.start()]
            clause = before[CLAUSE_START.match(before).end():] if CLAUSE_START.match(before) else before
            if not MEASURED.search(clause):
                stated.add(value(m.group(1)))
    return stated


def evaluate(expression):
    """NUMBER=EXPRESSION's arithmetic (numbers, + - * / and parentheses only)."""
    if not re.fullmatch(r"[\d.eE+\-*/() ]+", expression):
        raise ValueError(expression)
    try:
        return float(eval(expression, {"__builtins__": {}}))  # only arithmetic, checked above
    except (SyntaxError, ZeroDivisionError, TypeError) as error:
        raise ValueError(expression) from error


def strip_comment(line, cpp):
    """The code of a line: before `//` (C++, JS) or `#` (scripts). Good enough for marked lines."""
    cut = line.find("//") if cpp else line.find("#")
    return line if cut < 0 else line[:cut]


def markers(source_dir):
    """(file, line number, key, [values], code the marker applies to) for every marker."""
    found = []
    for root, dirs, files in os.walk(os.path.join(source_dir, "tests")):
        dirs[:] = sorted(d for d in dirs if d not in ("malformed", "seeds", "golden"))
        for name in sorted(files):
            path = os.path.join(root, name)
            # This file's own examples are no markers.
            if os.path.relpath(path, source_dir) == SELF or not (
                    name.endswith(SOURCE_EXTENSIONS) or name == "run" or "." not in name):
                continue
            try:
                lines = open(path, encoding="utf-8").read().splitlines()
            except (UnicodeDecodeError, OSError):
                continue
            cpp = name.endswith((".cpp", ".h", ".js"))  # `//` comments
            for i, line in enumerate(lines):
                m = MARKER.search(line)
                if not m:
                    continue
                code = strip_comment(line[:m.start()], cpp)
                if not code.strip():
                    # On its own line: the next statement (C++: up to `;` or `{`; scripts: one
                    # line and its `\` continuations).
                    code = ""
                    for following in lines[i + 1:]:
                        part = strip_comment(following, cpp)
                        if not part.strip():
                            continue
                        code += part + "\n"
                        if (cpp and re.search(r"[;{]\s*$", part)) or (
                                not cpp and not part.rstrip().endswith("\\")):
                            break
                found.append((os.path.relpath(path, source_dir), i + 1, m.group("key"),
                              m.group("values").split(), code))
    return found


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    source_dir, readme = sys.argv[1], sys.argv[2]
    rows = readme_rows(os.path.join(source_dir, readme))
    if not rows:
        sys.exit(f"no `| what | how | tolerance and why |` table in {readme}")
    failures = []
    backed = {key: set() for _, key, _ in rows}
    counts = {}
    for path, line, key, values, code in markers(source_dir):
        where = f"{path}:{line}"
        named = [r for r in rows if r[1] == key or r[1].startswith(key + "-")]
        if len(named) != 1:
            failures.append(f"{where}: key '{key}' names {len(named)} rows of {readme}'s test table")
            continue
        number, row_key, cells = named[0]
        stated = stated_numbers(cells)
        literals = {value(t) for t in CODE_NUMBER.findall(code)}
        for v in values:
            if v.startswith("count:"):
                counts.setdefault((row_key, v[6:]), []).append(where)
                continue
            shown, _, expression = v.partition("=")
            try:
                x = value(shown)
                derived = evaluate(expression) if expression else x
            except ValueError:
                failures.append(f"{where}: '{v}' is neither NUMBER, NUMBER=EXPRESSION nor count:WORD")
                continue
            if x not in stated:
                failures.append(f"{where}: {shown} is not stated in {readme}:{number} ({cells[0]})")
            tied = {value(t) for t in CODE_NUMBER.findall(expression)} if expression else {x}
            if abs(derived - x) > 1e-9 * abs(x):
                failures.append(f"{where}: {expression} is {derived:g}, not {shown}")
            elif not tied & literals:
                failures.append(f"{where}: marked {v} for '{cells[0]}', but the code it marks "
                                f"holds no such literal: {code.strip()[:120]!r}")
            backed[row_key].add(x)
        backed[row_key].add(None)  # the row has a source
    for (row_key, word), wheres in counts.items():
        number, _, cells = next(r for r in rows if r[1] == row_key)
        said = re.search(r"(\d[\d,]*) " + re.escape(word), " ".join(cells[1:]))
        if not said or value(said.group(1)) != len(wheres):
            failures.append(f"{readme}:{number}: {len(wheres)} markers count '{word}' "
                            f"({', '.join(wheres)}), the row says "
                            f"{said.group(0) if said else 'no number of ' + word!r}")
        else:
            backed[row_key].add(value(said.group(1)))
    for number, row_key, cells in rows:
        if None not in backed[row_key]:
            failures.append(f"{readme}:{number}: row '{cells[0]}' has no marker in any test "
                            f"source (readme-tests: {row_key})")
            continue
        loose = sorted(stated_numbers(cells) - backed[row_key])
        if loose:
            failures.append(f"{readme}:{number}: row '{cells[0]}' states "
                            f"{', '.join(f'{x:g}' for x in loose)} that no marker backs")
        else:
            print(f"ok: {readme}:{number}: {cells[0]}")
    for f in failures:
        print(f"FAIL: {f}")
    print(f"{len(rows)} rows, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
