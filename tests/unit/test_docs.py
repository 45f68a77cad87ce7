"""The documentation: the site builds without a warning (broken links and
anchors fail), its CLI page is the parser's own help, and every file of
the repository that cites a documentation page cites one that exists and,
for the models page, a section it has.  No file cites a document outside
the repository (a clone would not have it)."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

from pycase.cli import help_pages

ROOT = Path(__file__).resolve().parents[2]
MKDOCS = Path(sys.executable).parent / "mkdocs"


def tracked_files() -> list[Path]:
    out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    return [ROOT / f for f in out.splitlines() if (ROOT / f).is_file()]


def text_of(path: Path) -> str | None:
    try:
        return path.read_text()
    except UnicodeDecodeError:
        return None  # a figure


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    proc = subprocess.run([str(MKDOCS), "build", "--strict", "--site-dir", str(out)], cwd=ROOT,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "WARNING" not in proc.stderr, proc.stderr
    return out


def test_site_builds_strictly_with_every_page(site):
    for page in (ROOT / "docs").glob("*.md"):
        name = "" if page.stem == "index" else page.stem + "/"
        assert (site / name / "index.html").exists(), page.name


def test_cli_page_is_the_parsers_help(site):
    html = (site / "cli" / "index.html").read_text()
    for command, text in help_pages():
        usage = text.splitlines()[0].split("[")[0].strip()  # "usage: run-case run"
        assert usage.replace("usage: ", "") in html, command
    # The config file's keys: the config's JSON schema
    from pycase.config import schema_fields
    for field in schema_fields():
        assert f"<code>{field['key']}</code>" in html, field["key"]
    # The home page is the README, with its links into docs/ made relative
    home = (site / "index.html").read_text()
    assert "pipeCfdDem" in home and 'href="models/"' in home


def test_citations_name_existing_pages_and_sections():
    headings = [h.lower() for h in re.findall(r"(?m)^#{1,3} (.+)$", (ROOT / "docs" / "models.md").read_text())]
    checked = 0
    for path in tracked_files():
        text = text_of(path)
        if text is None:
            continue
        for page in re.findall(r"docs/([\w-]+\.md)", text):
            assert (ROOT / "docs" / page).exists(), f"{path.relative_to(ROOT)} cites docs/{page}"
        for cited in re.findall(r"docs/models\.md, ((?:[A-Z][\w-]*)(?: [a-z][\w-]*){0,4})", text):
            words = cited.split()
            found = any(h.startswith(" ".join(words[:n]).lower()) for n in range(len(words), 0, -1) for h in headings)
            assert found, f"{path.relative_to(ROOT)} cites docs/models.md, {cited!r}: no such section"
            checked += 1
    assert checked > 30  # the source comments do cite the models page


def test_no_file_cites_a_document_outside_the_repository():
    outside = re.compile(r"PHYSICS\.md|OPENFOAM-NOTES\.md|ARCHITECTURE\.md|\.\./shared/")
    this = Path(__file__).resolve()
    offenders = [f"{p.relative_to(ROOT)}: {m.group(0)}" for p in tracked_files() if p != this
                 for m in [outside.search(text_of(p) or "")] if m]
    assert not offenders, offenders
