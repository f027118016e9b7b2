"""The studies' figure scripts: each draws its PNG from the committed files of its folder alone (nothing simulated),
results/goda_samples/quality_table.py writes the committed table.md, which the README's Result section shows, and
results/learning_curves/summary.py writes the committed summary.md and summary.json from the committed values files,
each of whose cells and training sets provenance.json names."""

import json
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

FIGURES = [("controllers", "figure.py", "controllers.png"), ("goda_samples", "quality_table.py", "quality.png"),
           ("goals", "figure.py", "goals.png"), ("learners", "figure.py", "learners.png"),
           ("statistics", "figure.py", "coverage.png"), ("throughput", "figure.py", "cell_cost.png")]


def run_script(study: str, script: str, out: Path) -> None:
    res = subprocess.run([sys.executable, str(ROOT / "results" / study / script), "--out", str(out)], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, f"results/{study}/{script} failed:\n{res.stdout[-2000:]}\n{res.stderr[-3000:]}"


def png_size(path: Path) -> tuple[int, int]:
    """(width, height) from the PNG header; fails on anything that is not a PNG."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR", f"{path.name} is not a PNG"
    return struct.unpack(">II", head[16:24])


@pytest.mark.parametrize("study,script,png", FIGURES, ids=[f"{s}/{f}" for s, f, _ in FIGURES])
def test_study_figure_is_drawn_from_the_committed_files(study, script, png, tmp_path):
    run_script(study, script, tmp_path)
    path = tmp_path / png
    assert path.is_file(), f"results/{study}/{script} wrote no {png}"
    width, height = png_size(path)
    assert width >= 600 and height >= 300, f"{png} is {width}x{height}"
    assert path.stat().st_size > 20_000, f"{png} is {path.stat().st_size} bytes: an empty figure?"


def test_goda_samples_table_is_the_committed_one_and_the_readmes(tmp_path):
    run_script("goda_samples", "quality_table.py", tmp_path)
    written = (tmp_path / "table.md").read_text()
    committed = ROOT / "results" / "goda_samples" / "table.md"
    assert written == committed.read_text(), "results/goda_samples/table.md is not what quality_table.py writes"
    result = (ROOT / "results" / "goda_samples" / "README.md").read_text().split("## Result")[1].split("## Reading")[0]
    assert written.strip() in result, "the README's Result table is not the committed table.md"


def test_learning_curves_summary_is_the_committed_one_and_every_cell_has_provenance(tmp_path):
    folder = ROOT / "results" / "learning_curves"
    res = subprocess.run([sys.executable, str(folder / "summary.py"), "--out", str(tmp_path / "summary.md")],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, f"summary.py failed:\n{res.stdout[-2000:]}\n{res.stderr[-3000:]}"
    for name in ("summary.md", "summary.json"):
        assert (tmp_path / name).read_text() == (folder / name).read_text(), \
            f"results/learning_curves/{name} is not what summary.py writes from the committed values files"
    cells = json.loads((folder / "provenance.json").read_text())["cells"]
    values = sorted(folder.glob("travel_time_curves_*.json"))
    assert len(values) >= 2 * len(cells) - 1
    for path in values:
        v = json.loads(path.read_text())
        cell = cells.get(f"{v['scenario']} {v['controller']} eps {v['epsilon']:g}")
        assert cell is not None and "sha256" in cell["log"], f"provenance.json has no cell for {path.name}"
        named = {"datalight"} if v["learner"] == "datalight" else {s for s in v["sets"] if s != "none"}
        assert named <= set(cell), f"provenance.json's cell of {path.name} lacks {sorted(named - set(cell))}"
