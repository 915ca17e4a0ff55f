#!/usr/bin/env python3
"""Fails when a core library's sources format a floating-point number as text.

A microcontroller image links the core (fuzzy, ruleformat, kinematics, stiffness, canproto,
cycle, node, planner), and its newlib-nano printf prints nothing for %g unless the image drags in
10-20 KiB of float printf; to_chars of a double pulls in its own tables. Such formatting belongs
in stiffis::text (lib/text). This reads the sources, since the archives cannot tell: snprintf is
one symbol whether its format says %d or %g. It looks at code only (comments are dropped):
  - a printf-style floating conversion (%g, %.17g, %*.*e, %Lf, %a ...) inside a string literal;
  - a call of to_chars, strfromd/strfromf/strfroml, ecvt/fcvt/gcvt or std::to_string, the
    formatting functions that take a floating type (the core's own to_string(enum) name enums;
    to_chars of integers is not used in lib/ either, so every to_chars call is refused rather
    than guessing its argument's type).
Parsing (from_chars, strtod) is fine. Usage: check_core_float_text.py FILE_OR_DIR...
"""
import pathlib
import re
import sys

FLOAT_CONVERSION = re.compile(r"%[-+ #0']*(\d+|\*)?(\.(\d+|\*)?)?(L|l|ll|h|hh|j|z|t)?[aAeEfFgG]")
FORMATTING_CALL = re.compile(
    r"(\bto_chars|\bstrfrom[dfl]|\b[efg]cvt(_r)?|\bq[efg]cvt(_r)?|\bstd::to_string)\s*\(")
SUFFIXES = {".cpp", ".cc", ".h", ".hpp", ".inc"}


def strip_comments_keep_literals(text):
    """Returns (code without comments and literals, list of (line, literal text))."""
    code, literals = [], []
    i, line, n = 0, 1, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            line += text.count("\n", i, j)
            code.append("\n" * text.count("\n", i, j))
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and (text[i - 1].isalnum()))):
            # A string or character literal (a ' after a digit is a C++14 digit separator).
            j, body = i + 1, []
            while j < n and text[j] != c:
                if text[j] == "\\" and j + 1 < n:
                    body.append(text[j:j + 2])
                    j += 2
                    continue
                if text[j] == "\n":
                    break
                body.append(text[j])
                j += 1
            if c == '"':
                literals.append((line, "".join(body)))
            code.append(c + c)
            i = j + 1
        else:
            if c == "\n":
                line += 1
            code.append(c)
            i += 1
    return "".join(code), literals


def check_file(path):
    problems = []
    text = path.read_text(encoding="utf-8", errors="replace")
    code, literals = strip_comments_keep_literals(text)
    for line, literal in literals:
        found = FLOAT_CONVERSION.search(literal.replace("%%", ""))
        if found:
            problems.append(f"{path}:{line}: floating-point conversion '{found.group(0)}' in "
                            f'"{literal[:60]}"')
    for number, code_line in enumerate(code.split("\n"), start=1):
        found = FORMATTING_CALL.search(code_line)
        if found:
            problems.append(f"{path}:{number}: formatting call '{found.group(1)}('")
    return problems


def main(arguments):
    if not arguments:
        print("usage: check_core_float_text.py FILE_OR_DIR...", file=sys.stderr)
        return 2
    files = []
    for argument in arguments:
        p = pathlib.Path(argument)
        if p.is_dir():
            files += sorted(f for f in p.rglob("*") if f.suffix in SUFFIXES and f.is_file())
        elif p.is_file():
            files.append(p)
        else:
            print(f"{argument}: no such file or directory", file=sys.stderr)
            return 1
    if not files:
        # Nothing read is not a clean result: a wrong path must not pass.
        print("no source files found", file=sys.stderr)
        return 1
    problems = [problem for f in files for problem in check_file(f)]
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"{len(problems)} floating-point formatting site(s) in the core: move them to "
              "stiffis::text (lib/text)", file=sys.stderr)
        return 1
    print(f"ok: {len(files)} core source files format no floating-point number")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
