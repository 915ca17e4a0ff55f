"""Which Markdown files the docs checks read: the ones named, a folder standing for its *.md."""
import os


def markdown_files(source_dir, names):
    """The names (relative to source_dir), each folder replaced by its `*.md` files, sorted so
    that a report lists pages in a stable order and a page added to docs/ is checked without a
    CMake change."""
    files = []
    for name in names:
        full = os.path.join(source_dir, name)
        if os.path.isdir(full):
            files += sorted(os.path.join(name, f) for f in os.listdir(full) if f.endswith(".md"))
        else:
            files.append(name)
    return files
