"""Bounds on untrusted input that are not physical quantities: file sizes, YAML structure,
integers, file names and study sizes (issue 23).

The physical bounds of quantities are declared with their kinds (dvpp.config.units.Kind.limit);
these are the rest, declared once. Every one is far beyond any real boat, scenario or study
file, so that only a mistake or a hostile file meets it, and each is named in its error.

* :data:`MAX_YAML_BYTES` - largest YAML file read [bytes],
* :data:`MAX_CSV_BYTES` - largest CSV table read [bytes],
* :data:`MAX_YAML_DEPTH` - deepest nesting of lists and mappings in a YAML file,
* :data:`MAX_YAML_NODES` - most values in a YAML file once its aliases are expanded (a
  "billion laughs" file is a few lines that expand to 10^9 values),
* :data:`MAX_INT_DIGITS` - longest integer in a YAML file [digits],
* :data:`MAX_NAME_BYTES` / :data:`MAX_PATH_BYTES` - longest file-name component and path
  (the limits of Linux file systems, NAME_MAX and PATH_MAX) [bytes of UTF-8],
* :data:`DEFAULT_MAX_CASES` - largest study sweep run without ``--max-cases`` [cases],
* :func:`path_name_problem` - why a path cannot name a file, or None.
"""

from __future__ import annotations

from pathlib import Path

MAX_YAML_BYTES = 1 << 20
MAX_CSV_BYTES = 16 << 20
MAX_YAML_DEPTH = 32
MAX_YAML_NODES = 200_000
MAX_INT_DIGITS = 15
MAX_NAME_BYTES = 255
MAX_PATH_BYTES = 4096
DEFAULT_MAX_CASES = 200_000


def path_name_problem(path: str | Path) -> str | None:
    """Why ``path`` cannot be a file name (too long, a NUL byte), or None if it can."""
    text = str(path)
    if "\x00" in text:
        return "the file name contains a NUL character"
    size = len(text.encode("utf-8", "surrogateescape"))
    if size > MAX_PATH_BYTES:
        return f"the path is {size} bytes long (allowed at most {MAX_PATH_BYTES})"
    for part in Path(text).parts:
        n = len(part.encode("utf-8", "surrogateescape"))
        if n > MAX_NAME_BYTES:
            return (f"the file name {part[:24]!r}... is {n} bytes long (allowed at most "
                    f"{MAX_NAME_BYTES} per file or folder name)")
    return None
