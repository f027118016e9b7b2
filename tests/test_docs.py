"""The documentation as a product: the README front page, the docs site, its examples and the studies' folders."""

import argparse
import html
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from tests.conftest import ROOT

STUDY_HEADINGS = ["## Question", "## Setup", "## Result", "## Reading", "## Regenerate", "## Provenance"]
HEADLINE = ROOT / "results" / "tsc_cpu" / "report" / "headline.csv"


def readme() -> str:
    return (ROOT / "README.md").read_text()


def test_readme_is_a_front_page():
    text = readme()
    lines = text.splitlines()
    assert len(lines) <= 150, f"README.md has {len(lines)} lines; details go to docs/, studies to results/"
    long = [i + 1 for i, line in enumerate(lines) if len(line) > 200]
    assert not long, f"README.md lines over 200 characters: {long}"
    assert not narration(text), f"README.md narrates runs: {narration(text)}"
    for needed in ("python -m tsc_goda.pipeline", "python -m pytest -q tests", "## Use your own network",
                   "```python", "## Citation", "## License"):
        assert needed in text, f"README.md lacks {needed!r}"


NARRATION = (r"\bpart \d+", r"beside a CI run", r"\bsession\b", r"AMD EPYC", r"Xeon", r"not run yet",
             r"\bin a run\b", r"since commits?")


def narration(text: str) -> list[str]:
    """The run-narrative phrases in `text` (which part ran where, beside what): provenance.json's job, not prose's."""
    return [p for p in NARRATION if re.search(p, text, re.IGNORECASE)]


def test_docs_and_study_readmes_do_not_narrate_runs():
    pages = [*sorted((ROOT / "docs").glob("*.md")), ROOT / "results" / "README.md",
             *sorted((ROOT / "results").glob("*/README.md"))]
    found = {str(p.relative_to(ROOT)): narration(p.read_text()) for p in pages}
    assert not {k: v for k, v in found.items() if v}


def test_readme_test_command_is_what_ci_runs():
    command = re.search(r"pip install -e \"\.\[test\]\" && python -m pytest[^`\n]*", readme()).group(0)
    assert command.replace("pip install", "pip install -q") in (ROOT / ".ci" / "run").read_text()


def headline_block() -> str:
    text = readme()
    start, end = text.index("<!-- headline:start -->\n"), text.index("<!-- headline:end -->")
    return text[start + len("<!-- headline:start -->\n"):end]


def test_readme_headline_table_is_the_committed_one():
    """The README's table is the report's rendering of the committed headline.csv, not numbers typed by hand."""
    from tsc_goda.report import headline_markdown

    assert headline_block() == headline_markdown(pd.read_csv(HEADLINE))


def test_readme_headline_claims_hold_in_the_committed_csv():
    """Each bullet under the table states what the committed headline.csv shows, with its numbers."""
    t = pd.read_csv(HEADLINE)
    every = t[t["log"] == "all"].set_index(["learner", "comparison"])["difference_pct"]
    text = readme()
    gain = re.search(r"helps BCQ and CQL a little\*\*: ([\d.]+)–([\d.]+) % shorter", text)
    vs_original = [every[(ln, "GODA − Original")] for ln in ("bcq", "bcq_tau0.1", "cql")]
    assert max(vs_original) < 0
    assert (float(gain.group(1)), float(gain.group(2))) == (round(-max(vs_original), 1), round(-min(vs_original), 1))
    synther = re.search(r"GODA does not beat SynthER\*\*: .*\(\+([\d.]+) to \+([\d.]+) %\)", text)
    vs_synther = every.xs("GODA − SynthER", level="comparison")
    assert vs_synther.min() >= 0
    assert (float(synther.group(1)), float(synther.group(2))) == (round(vs_synther.min(), 1),
                                                                    round(vs_synther.max(), 1))
    datalight = re.search(r"DataLight does not gain\*\* from augmentation \(\+([\d.]+) % against", text)
    assert every[("datalight", "GODA − Original")] >= 0
    assert float(datalight.group(1)) == round(every[("datalight", "GODA − Original")], 1)


def test_committed_headline_regenerates_from_the_committed_results():
    from tsc_goda.report import headline, read_results

    df, _, _ = read_results(ROOT / "results" / "tsc_cpu")
    pd.testing.assert_frame_equal(headline(df), pd.read_csv(HEADLINE), check_dtype=False)


def python_examples() -> list[tuple[str, str]]:
    """Every Python block of the README, the docs pages and the API module's docstring (shown on the API page)."""
    pages = [(p.relative_to(ROOT), p.read_text()) for p in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]]
    pages.append(("tsc_goda/api.py", (ROOT / "tsc_goda" / "api.py").read_text().split('"""')[1]))
    return [(f"{name}#{i}", code) for name, text in pages
            for i, code in enumerate(re.findall(r"```python\n(.*?)```", text, re.S))]


def test_there_are_python_examples_in_readme_and_docs():
    names = [name for name, _ in python_examples()]
    assert any(n.startswith("README.md") for n in names) and any(n.startswith("docs/") for n in names)


@pytest.mark.parametrize("name,code", python_examples(), ids=[n for n, _ in python_examples()])
def test_python_example_runs(name, code, tmp_path):
    """Every Python example of the README and the docs runs as written, in a fresh process (real SUMO)."""
    env = dict(os.environ, TSC_GODA_RUNS=str(tmp_path / "runs"), PYTHONPATH=str(ROOT))
    res = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=600)
    assert res.returncode == 0, f"{name} failed:\n{res.stdout[-2000:]}\n{res.stderr[-3000:]}"


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    res = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)], cwd=ROOT,
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, f"mkdocs build --strict failed:\n{res.stderr[-4000:]}"
    return out


def test_docs_site_builds_strict_with_every_page(site):
    nav = re.findall(r":\s+(\S+\.md)$", (ROOT / "mkdocs.yml").read_text(), re.MULTILINE)
    assert len(nav) >= 15
    for page in nav:
        folder = re.sub(r"(^|/)(index|README)\.md$", "", page).removesuffix(".md")
        assert (site / folder / "index.html").is_file(), f"{page} was not built"
    assert (site / "results" / "tsc_cpu" / "index.html").is_file()  # the studies are part of the site


def documented_options() -> list[tuple[str, str, argparse.Action]]:
    """(page, command, option) of every option the docs' generated tables show; command is "tsc_goda.data export"
    for a subcommand's table."""
    sys.path.insert(0, str(ROOT / "docs"))
    from hooks import build_parser

    rows = []
    for page in sorted((ROOT / "docs").glob("*.md")):
        for module in re.findall(r"^<!-- cli: ([\w.]+) -->$", page.read_text(), re.MULTILINE):
            parser = build_parser(module)
            commands = [(module, parser)] + [(f"{module} {name}", sub) for a in parser._actions
                                             if isinstance(a, argparse._SubParsersAction)
                                             for name, sub in a.choices.items()]
            rows += [(page.stem, command, a) for command, p in commands for a in p._actions
                     if a.option_strings and a.help != argparse.SUPPRESS and a.dest != "help"]
    return rows


def test_docs_show_every_stage_option_with_the_parsers_default(site):
    """The option tables are generated from the parsers at build time: each option of each command a page names is
    in that command's table on the built page, with the default its parser has now."""
    rows = documented_options()
    commands = {c for _, c, _ in rows}
    assert {"tsc_goda.collect", "tsc_goda.augment", "tsc_goda.train", "tsc_goda.evaluate", "tsc_goda.pipeline",
            "tsc_goda.data export"} <= commands
    for page, command, action in rows:
        built = (site / page / "index.html").read_text()
        start = built.index(f"<code>python -m {command}</code>")
        table = built[start:built.index("</table>", start)]
        flag = action.option_strings[-1]
        row = re.search(rf"<tr>\s*<td><code>[^<]*{re.escape(flag)}</code>.*?</tr>", table, re.S)
        assert row, f"{page}: {command} {flag} not in its option table"
        default = action.default
        if default not in (None, False, "", argparse.SUPPRESS) and not action.required and \
                not (isinstance(default, str) and Path(default).is_absolute()):
            shown = f"<code>{html.escape(str(default), quote=False)}</code>"
            assert shown in row.group(0), f"{page}: {command} {flag} shown without its default {default}"


def test_every_study_has_a_readme_with_the_six_headings_and_provenance():
    index = (ROOT / "results" / "README.md").read_text()
    studies = sorted(p for p in (ROOT / "results").iterdir() if p.is_dir())
    assert len(studies) >= 10
    for study in studies:
        text = (study / "README.md").read_text()
        found = [h for h in STUDY_HEADINGS if re.search(rf"^{h}\s*$", text, re.MULTILINE)]
        assert found == STUDY_HEADINGS, f"{study.name}/README.md has the headings {found}"
        assert [text.index(h) for h in found] == sorted(text.index(h) for h in found), study.name
        assert isinstance(json.loads((study / "provenance.json").read_text()), dict), study.name
        reading = text[text.index("## Reading"):text.index("## Regenerate")].strip().splitlines()[1:]
        assert len([ln for ln in reading if ln.strip()]) <= 10, f"{study.name}: Reading has over 10 lines"
        assert f"({study.name}/README.md)" in index, f"results/README.md does not link {study.name}"


def test_experiments_page_indexes_every_grid_file():
    page = (ROOT / "docs" / "experiments.md").read_text()
    missing = [p.name for p in sorted((ROOT / "experiments").glob("*.toml")) if f"| `{p.name}` |" not in page]
    assert not missing, f"docs/experiments.md does not index {missing}"


def test_readme_real_network_table_is_the_committed_one():
    """Each time loss in the README's own-network table is the cell of results/real_networks/table.md."""
    labels = {"own program": "own program (fixed time)", "Webster": "Webster", "max pressure": "max pressure",
              "Advanced-MP": "Advanced-MP", "Advanced-CoLight": "Advanced-CoLight (trained here)"}
    committed = {}
    for line in (ROOT / "results" / "real_networks" / "table.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) == 8 and cells[0] in ("corridor", "cluster", "star"):
            committed[(cells[0], cells[1])] = cells[2]  # time loss
    text = readme()
    block = text[text.index("<!-- real-networks:start -->"):text.index("<!-- real-networks:end -->")]
    rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in block.splitlines()[1:] if ln.startswith("|")]
    head, body = rows[0], [r for r in rows[2:]]
    assert len(body) == 3
    for row in body:
        for col, value in zip(head[1:], row[1:], strict=True):
            assert committed[(row[0], labels[col])] == value, (row[0], col)


def test_compiled_datalight_study_shows_its_committed_comparison():
    folder = ROOT / "results" / "throughput" / "datalight_compiled"
    rows = [ln for ln in (folder / "comparison.md").read_text().splitlines() if ln.startswith("|")]
    assert "\n".join(rows) in (folder / "README.md").read_text()
    bench = dict(ln.split("=") for ln in (folder / "bench_learners.txt").read_text().split())
    assert f"datalight_new_vs_stock_step={bench['datalight_new_vs_stock_step']}" in \
        (ROOT / "results" / "throughput" / "README.md").read_text()
