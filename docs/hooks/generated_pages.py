"""MkDocs hooks: pages made at build time from their one source, so that
they cannot drift.
- The home page is the README (its links into docs/ made relative to the site).
- The CLI page's reference section is every command's --help text, from
  run-case's own parser (pycase.cli.help_pages).
- The config file's table is the config's JSON schema (pycase.config.schema_fields)."""
import re
from pathlib import Path

README_MARKER = "<!-- readme -->"
CLI_MARKER = "<!-- cli-reference -->"
SCHEMA_MARKER = "<!-- config-schema -->"
ROOT = Path(__file__).resolve().parents[2]


def on_page_markdown(markdown, page, config, files):
    if README_MARKER in markdown:
        readme = (ROOT / "README.md").read_text()
        markdown = markdown.replace(README_MARKER, re.sub(r"\]\(docs/", "](", readme))
    if CLI_MARKER in markdown:
        from pycase.cli import help_pages  # the docs build runs in the project's venv

        blocks = [f"### `{command}`\n\n```text\n{text.rstrip()}\n```\n" for command, text in help_pages()]
        markdown = markdown.replace(CLI_MARKER, "\n".join(blocks))
    if SCHEMA_MARKER in markdown:
        from pycase.config import schema_fields

        rows = ["| key | type | default | allowed | meaning |", "|---|---|---|---|---|"]
        def cell(text: str) -> str:
            return text.replace("|", "\\|")  # a |u - v| in a meaning is not a column

        rows += ["| " + " | ".join([f"`{f['key']}`"] + [cell(f[k]) for k in ("type", "default", "allowed", "meaning")])
                 + " |" for f in schema_fields()]
        markdown = markdown.replace(SCHEMA_MARKER, "\n".join(rows))
    return markdown
