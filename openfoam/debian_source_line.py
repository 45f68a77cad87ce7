#!/usr/bin/env python3
"""Print the apt `deb-src` line for Debian's source packages of this release,
from the Debian archive the machine's own apt configuration uses (its mirror
or proxy, its keyring), for deps.sh to fetch OpenFOAM's source package with.

    python3 openfoam/debian_source_line.py CODENAME [APT_DIR]

Reads APT_DIR/sources.list and APT_DIR/sources.list.d/*.list (one-line
format, Debian 12) and APT_DIR/sources.list.d/*.sources (deb822, Debian 13);
APT_DIR defaults to /etc/apt.  Takes the first enabled `deb` entry whose
suites include CODENAME and whose components include main.  Exit 1, with
what to add, when there is none.  Standard library only: it runs before the
project's venv exists.
"""
from __future__ import annotations

import re
import sys
from pathlib import Path


def one_line_entries(text: str):
    """(types, uris, suites, components, options) of a one-line sources.list."""
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        options = {}
        m = re.match(r"^(\S+)\s+\[([^\]]*)\]\s+(.*)$", line)
        if m:
            kind, opts, rest = m.groups()
            for item in opts.split():
                key, _, value = item.partition("=")
                options[key.lower()] = value
        else:
            kind, _, rest = line.partition(" ")
        fields = rest.split()
        if len(fields) < 2:
            continue
        yield [kind], [fields[0]], [fields[1]], fields[2:], options


def deb822_entries(text: str):
    """(types, uris, suites, components, options) of a deb822 .sources file."""
    for stanza in re.split(r"\n\s*\n", text):
        fields, key = {}, None
        for raw in stanza.splitlines():
            if raw.lstrip().startswith("#"):
                continue
            if raw[:1] in (" ", "\t") and key:  # a continuation line (e.g. an inline key)
                fields[key] += "\n" + raw.strip()
                continue
            key, _, value = raw.partition(":")
            key = key.strip().lower()
            fields[key] = value.strip()
        if not fields.get("types"):
            continue
        if fields.get("enabled", "yes").lower() == "no":
            continue
        options = {"signed-by": fields["signed-by"]} if "signed-by" in fields else {}
        yield (fields["types"].split(), fields.get("uris", "").split(), fields.get("suites", "").split(),
               fields.get("components", "").split(), options)


def entries(apt_dir: Path):
    files = [apt_dir / "sources.list", *sorted((apt_dir / "sources.list.d").glob("*.list"))]
    for path in files:
        if path.is_file():
            yield from one_line_entries(path.read_text(errors="replace"))
    for path in sorted((apt_dir / "sources.list.d").glob("*.sources")):
        yield from deb822_entries(path.read_text(errors="replace"))


def source_line(codename: str, apt_dir: Path = Path("/etc/apt")) -> str:
    for types, uris, suites, components, options in entries(apt_dir):
        if "deb" in types and codename in suites and "main" in components and uris:
            signed_by = options.get("signed-by", "")
            if "\n" in signed_by or signed_by.startswith("-----BEGIN"):
                signed_by = ""  # an inline key cannot go into a one-line entry: apt's trusted keys then
            opts = f" [signed-by={signed_by}]" if signed_by else ""
            return f"deb-src{opts} {uris[0]} {codename} main"
    raise LookupError(
        f"no Debian archive for '{codename} main' in {apt_dir}/sources.list, sources.list.d/*.list or "
        f"sources.list.d/*.sources; add your mirror, e.g. 'deb http://deb.debian.org/debian {codename} main'")


def main(argv: list[str]) -> int:
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        print(source_line(argv[1], Path(argv[2]) if len(argv) == 3 else Path("/etc/apt")))
    except LookupError as e:
        print(f"deps: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
