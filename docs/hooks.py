"""mkdocs hooks: option tables generated from the stages' own parsers, and the studies under results/ in the site.

- A line `<!-- cli: tsc_goda.collect -->` in a page becomes the table of that command's options (flag, default,
  help) built from its `build_parser()`, so the options and defaults shown cannot drift from the code.
- Every file under `results/` is added to the site at the same path, so the docs link each study's README
  (`results/<study>/README.md`) and the figures and tables it shows. A page in `docs/` links them as
  `../results/...` (the path that works in the repository); in the site that link is `results/...`.
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]
CLI_MARKER = re.compile(r"^<!-- cli: ([\w.]+) -->$", re.MULTILINE)
REPO_LINK = re.compile(r"\]\(\.\./results/")
# the package's stages by module; those with subcommands have their parser in __main__
PARSER_MODULES = {"tsc_goda.data": "tsc_goda.data.__main__", "tsc_goda.scenarios": "tsc_goda.scenarios.__main__"}


def build_parser(module: str) -> argparse.ArgumentParser:
    """The parser of `python -m module`."""
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    return importlib.import_module(PARSER_MODULES.get(module, module)).build_parser()


def _default(action: argparse.Action) -> str:
    if isinstance(action, argparse._StoreTrueAction) or action.required:
        return ""
    value = action.default
    if value is None or value is argparse.SUPPRESS or value == "":
        return ""
    if isinstance(value, str) and Path(value).is_absolute() and Path(value).is_relative_to(ROOT):
        value = Path(value).relative_to(ROOT).as_posix()  # a folder of this checkout: shown as the repo's path
    return f"`{value}`"


def _cell(text: str | None) -> str:
    text = (text or "").replace("%%", "%").replace("\n", " ")
    return text.replace("|", "\\|").replace("<", "&lt;").replace(">", "&gt;")  # `<scenario>` is text, not HTML


def option_rows(parser: argparse.ArgumentParser) -> list[tuple[str, str, str]]:
    """(flags, default, help) of each visible option and positional argument, in the parser's order."""
    rows = []
    for action in parser._actions:
        if action.help == argparse.SUPPRESS or isinstance(action, argparse._HelpAction | argparse._SubParsersAction):
            continue
        flags = ", ".join(f"`{f}`" for f in action.option_strings) or f"`{action.dest}`"
        if action.choices and not isinstance(action.choices, dict):
            flags += " (" + " \\| ".join(map(str, action.choices)) + ")"
        required = " (required)" if action.required and action.option_strings else ""
        rows.append((flags + required, _default(action), _cell(action.help)))
    return rows


def option_table(module: str) -> str:
    """Markdown: the options of `python -m module` (and of each subcommand)."""
    parser = build_parser(module)
    parts = [f"`python -m {module}` options (from its parser):", "", _table(option_rows(parser))]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                rows = option_rows(sub)
                parts += ["", f"`python -m {module} {name}`" + (":" if rows else ": no options."), ""]
                if rows:
                    parts.append(_table(rows))
    return "\n".join(parts)


def _table(rows: list[tuple[str, str, str]]) -> str:
    lines = ["| option | default | meaning |", "|---|---|---|"]
    return "\n".join(lines + [f"| {a} | {b} | {c} |" for a, b, c in rows]) if rows else ""


def on_page_markdown(markdown: str, page, config, files) -> str:
    if not page.file.src_uri.startswith("results/"):  # a page of docs/: its repository links to results/
        markdown = REPO_LINK.sub("](results/", markdown)
    return CLI_MARKER.sub(lambda m: option_table(m.group(1)), markdown)


def on_files(files, config):
    for path in sorted((ROOT / "results").rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            files.append(File(path.relative_to(ROOT).as_posix(), str(ROOT), config["site_dir"],
                              config["use_directory_urls"]))
    return files
