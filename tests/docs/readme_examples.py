#!/usr/bin/env python3
"""Every command example in the docs, run, and its output compared with the text shown.

    readme_examples.py BIN_DIR SOURCE_DIR FILE.md|DIR...

A DIR (relative to SOURCE_DIR, like the files) stands for every `*.md` file in it, so a page
added to docs/ is checked without a CMake change.

In a fenced code block, a line `$ COMMAND` is run with bash in SOURCE_DIR (`build/bin/` in it
means BIN_DIR), stdout and stderr together; the lines after it, up to the next `$ ` line or the
end of the block, are its output as shown. A shown line that starts with `...` stands for any
number of lines (the docs leave them out); every other line must match exactly, in order. Exit 1
naming the file, the line and the first difference when a shown output is not what the command
prints, so the docs cannot drift from the binaries.
"""
# readme-tests: docs
import subprocess
import sys

sys.dont_write_bytecode = True  # the helper imported below leaves no __pycache__ in the tree
from markdown_files import markdown_files  # noqa: E402


def examples(path):
    """(line number, command, [shown lines]) for each `$ ` line inside a fenced block."""
    found, fenced, current = [], False, None
    for number, line in enumerate(open(path, encoding="utf-8").read().splitlines(), 1):
        if line.startswith("```"):
            fenced = not fenced
            current = None
            continue
        if not fenced:
            continue
        if line.startswith("$ "):
            current = (number, line[2:], [])
            found.append(current)
        elif current is not None:
            current[2].append(line)
    return found


def matches(shown, actual):
    """True when `actual` (lines) is `shown` with each `...` line standing for any lines."""
    # Positions in `actual` reachable after consuming shown[:k]; a set keeps it linear enough.
    reachable = {0}
    for line in shown:
        if line.startswith("..."):
            reachable = set(range(min(reachable), len(actual) + 1)) if reachable else set()
        else:
            reachable = {i + 1 for i in reachable if i < len(actual) and actual[i] == line}
        if not reachable:
            return False
    return len(actual) in reachable



def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    bin_dir, source_dir = sys.argv[1], sys.argv[2]
    files = markdown_files(source_dir, sys.argv[3:])
    failures = total = 0
    for name in files:
        path = f"{source_dir}/{name}"
        for number, command, shown in examples(path):
            total += 1
            run = subprocess.run(["bash", "-c", command.replace("build/bin/", bin_dir + "/")],
                                 cwd=source_dir, capture_output=True, text=True, timeout=120)
            actual = (run.stdout + run.stderr).splitlines()
            if matches(shown, actual):
                print(f"ok: {name}:{number}: {command[:70]}")
                continue
            failures += 1
            print(f"FAIL: {name}:{number}: {command}\n--- shown\n" + "\n".join(shown) +
                  "\n--- printed (exit %d)\n" % run.returncode + "\n".join(actual))
    if total == 0:
        sys.exit("no command examples found: the test would check nothing")
    print(f"{total - failures} of {total} examples print what the docs show")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
