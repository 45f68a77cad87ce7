"""openfoam/debian_source_line.py: the deb-src line deps.sh fetches OpenFOAM's
source package with comes from the machine's own apt configuration, in
Debian 12's one-line format and Debian 13's deb822, never a fixed mirror."""
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "openfoam" / "debian_source_line.py"
spec = importlib.util.spec_from_file_location("debian_source_line", SCRIPT)
dsl = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dsl)


def apt_dir(tmp_path, sources_list="", **parts):
    d = tmp_path / "apt"
    (d / "sources.list.d").mkdir(parents=True)
    (d / "sources.list").write_text(sources_list)
    for name, text in parts.items():
        (d / "sources.list.d" / name.replace("_", ".", 1)).write_text(text)
    return d


def test_debian_12_one_line_mirror(tmp_path):
    d = apt_dir(tmp_path, "# the site mirror\n"
                          "deb http://mirror.example.org/debian-security bookworm-security main\n"
                          "deb [arch=amd64 signed-by=/etc/keys/site.gpg] http://mirror.example.org/debian bookworm main contrib\n")
    assert dsl.source_line("bookworm", d) == \
        "deb-src [signed-by=/etc/keys/site.gpg] http://mirror.example.org/debian bookworm main"


def test_debian_13_deb822_mirror(tmp_path):
    d = apt_dir(tmp_path, debian_sources=(
        "Types: deb\nURIs: http://proxy.example.org:3142/debian\nSuites: trixie trixie-updates\n"
        "Components: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n\n"
        "Types: deb\nURIs: http://proxy.example.org:3142/debian-security\nSuites: trixie-security\n"
        "Components: main\n"))
    assert dsl.source_line("trixie", d) == ("deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] "
                                            "http://proxy.example.org:3142/debian trixie main")


def test_disabled_and_non_main_entries_are_skipped(tmp_path):
    d = apt_dir(tmp_path, "deb http://a.example.org/debian bookworm contrib\n",
                first_sources="Enabled: no\nTypes: deb\nURIs: http://off.example.org/debian\nSuites: bookworm\nComponents: main\n",
                second_sources="Types: deb\nURIs: http://on.example.org/debian\nSuites: bookworm\nComponents: main\n")
    assert dsl.source_line("bookworm", d) == "deb-src http://on.example.org/debian bookworm main"


def test_no_debian_mirror_is_a_clear_error(tmp_path):
    d = apt_dir(tmp_path, "deb http://archive.ubuntu.com/ubuntu jammy main\n")
    with pytest.raises(LookupError, match="no Debian archive for 'bookworm main'"):
        dsl.source_line("bookworm", d)
    proc = subprocess.run([sys.executable, str(SCRIPT), "bookworm", str(d)], capture_output=True, text=True)
    assert proc.returncode == 1 and "add your mirror" in proc.stderr and proc.stdout == ""
