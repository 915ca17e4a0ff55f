#!/usr/bin/env python3
"""Every relative link of the docs resolves to a file of the repository.

    links.py SOURCE_DIR FILE.md|DIR...

A DIR stands for its `*.md` files. For each Markdown link or image `[text](target)` outside code
(fenced blocks and `inline code` are skipped: they show commands, not links), a target without a
scheme is a path relative to the page; it must name an existing file or folder inside
SOURCE_DIR. A `#anchor` (alone or after a `.md` path) must be the GitHub slug of a heading of that
page, so a renamed section cannot leave a dead link behind. Exit 1 listing every dead link.
"""
# readme-tests: docs
import os
import re
import sys

sys.dont_write_bytecode = True  # the helper imported below leaves no __pycache__ in the tree
from markdown_files import markdown_files  # noqa: E402

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
SCHEME = re.compile(r"^[a-z][a-z0-9+.-]*:", re.I)


def prose_lines(path, blank_code=True):
    """(line number, line) outside fenced blocks, with inline code blanked unless told not to."""
    fenced = False
    for number, line in enumerate(open(path, encoding="utf-8").read().splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if not fenced:
            yield number, re.sub(r"`[^`]*`", "``", line) if blank_code else line


def anchor(heading):
    """GitHub's slug of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`", "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path):
    return {anchor(line.lstrip("#")) for _, line in prose_lines(path, blank_code=False)
            if line.startswith("#")}



def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    source_dir = os.path.realpath(sys.argv[1])
    dead, total = [], 0
    for name in markdown_files(source_dir, sys.argv[2:]):
        page = os.path.join(source_dir, name)
        for number, line in prose_lines(page):
            for target in LINK.findall(line):
                if SCHEME.match(target):
                    continue  # an outside address: not this check's business
                total += 1
                path, _, fragment = target.partition("#")
                resolved = os.path.realpath(os.path.join(os.path.dirname(page), path)) if path else page
                where = f"{name}:{number}: ({target})"
                if not (resolved == source_dir or resolved.startswith(source_dir + os.sep)):
                    dead.append(f"{where} points outside the repository")
                elif not os.path.exists(resolved):
                    dead.append(f"{where} names no file")
                elif fragment and resolved.endswith(".md") and fragment not in anchors(resolved):
                    dead.append(f"{where} names no heading of {os.path.relpath(resolved, source_dir)}")
    for d in dead:
        print(f"FAIL: {d}")
    if total == 0:
        sys.exit("no relative links found: the test would check nothing")
    print(f"{total - len(dead)} of {total} relative links resolve")
    return 1 if dead else 0


if __name__ == "__main__":
    sys.exit(main())
