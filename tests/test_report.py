import csv

import numpy as np
import pandas as pd
import pytest

from tests.conftest import ROOT, write_csv
from tsc_goda.report import make_report

HEADER = ["scenario", "controller", "augmentation", "learner", "seed", "average_travel_time"]


def _statistics(tmp_path, rows, header=HEADER) -> str:
    """statistics.md of a report on `rows` written as a results.csv."""
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows, header)
    make_report(res, tmp_path / "rep")
    return (tmp_path / "rep" / "statistics.md").read_text()
ROWS = [
    # scenario, controller, augmentation, learner, seed, att
    ("jinan_1", "fixed_time", "none", "cql", 0, 300.0), ("jinan_1", "fixed_time", "none", "cql", 1, 310.0),
    ("jinan_1", "fixed_time", "goda", "cql", 0, 280.0), ("jinan_1", "fixed_time", "goda", "cql", 1, 290.0),
    ("jinan_1", "fixed_time", "synther", "cql", 0, 295.0), ("jinan_1", "fixed_time", "synther", "cql", 1, 305.0),
    ("jinan_2", "fixed_time", "none", "cql", 0, 250.0), ("jinan_2", "fixed_time", "goda", "cql", 0, 260.0),
    ("jinan_2", "fixed_time", "synther", "cql", 0, 255.0),
    ("hangzhou_1", "fixed_time", "none", "cql", 0, 320.0), ("hangzhou_1", "fixed_time", "goda", "cql", 0, 300.0),
    ("hangzhou_1", "fixed_time", "synther", "cql", 0, 330.0),
]


def report_of(tmp_path, rows, header=HEADER):
    """The report folder made from a results.csv of `rows`."""
    folder = tmp_path / "res"
    folder.mkdir()
    write_csv(folder / "results.csv", rows, header)
    make_report(folder, tmp_path / "rep")
    return tmp_path / "rep"


def write_results(folder):
    folder.mkdir(parents=True, exist_ok=True)
    write_csv(folder / "results.csv", ROWS, HEADER)
    write_csv(folder / "behavior.csv", [("jinan_1", "fixed_time", 442.7, 0, 1), ("jinan_2", "fixed_time", 354.1, 0, 1),
                                        ("hangzhou_1", "fixed_time", 430.4, 0, 1)],
              ["scenario", "controller", "average_travel_time", "insertion_backlog", "throughput"])
    return folder


def test_table_contents_from_a_hand_made_results_csv(tmp_path):
    rep = make_report(write_results(tmp_path / "res"), tmp_path / "rep")
    md = (tmp_path / "rep" / "travel_time.md").read_text()
    assert "average travel time" in md
    lines = {ln.split("|")[1].strip() + "/" + ln.split("|")[2].strip(): ln for ln in md.splitlines()
             if ln.startswith("| ") and "Traffic" not in ln}
    j1 = [c.strip() for c in lines["jinan_1/fixed_time"].split("|")[1:-1]]
    assert j1[2] == "442.70"
    assert j1[3:] == ["305.00 ± 7.07", "300.00 ± 7.07", "**285.00 ± 7.07**"]  # Original, SynthER, GODA
    j2 = [c.strip() for c in lines["jinan_2/fixed_time"].split("|")[1:-1]]
    assert j2[3] == "**250.00**"  # a single seed: no spread
    avg = [c.strip() for c in lines["Jinan average/"].split("|")[1:-1]]
    assert avg[2:] == ["398.40", "277.50", "277.50", "**272.50**"]
    hz = [c.strip() for c in lines["Hangzhou average/"].split("|")[1:-1]]
    assert hz[5] == "**300.00**"
    table = np.genfromtxt(tmp_path / "rep" / "travel_time.csv", delimiter=",", names=True, dtype=None,
                          encoding=None)
    assert len(table) == 5  # 3 scenario rows + 2 city averages
    assert len(rep["figures"]) >= 3
    for fig in rep["figures"]:
        assert fig.stat().st_size > 5000


def test_notebook_executes_on_a_results_folder(tmp_path, monkeypatch):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    res = write_results(tmp_path / "res")
    monkeypatch.setenv("TSC_GODA_RESULTS", str(res))
    monkeypatch.setenv("TSC_GODA_REPORT", str(tmp_path / "nbrep"))
    nb = nbformat.read(ROOT / "notebooks" / "travel_time_report.ipynb", as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3").execute()
    outputs = "".join(o.get("text", "") + str(o.get("data", {}).get("text/markdown", ""))
                      for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "**285.00 ± 7.07**" in outputs
    assert any("image/png" in o.get("data", {}) for c in nb.cells for o in c.get("outputs", []))


def test_headline_table_shows_the_delay_inclusive_time_where_it_disagrees(tmp_path):
    folder = tmp_path / "res"
    folder.mkdir()
    with open(folder / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "controller", "augmentation", "learner", "seed", "average_travel_time",
                    "delay_inclusive_travel_time"])
        for aug, att, dit in (("none", 300.0, 301.0), ("goda", 280.0, 340.0)):  # GODA keeps vehicles out
            w.writerow(["hangzhou_2", "fixed_time", aug, "cql", 0, att, dit])
    md = make_report(folder, tmp_path / "rep")["markdown"]
    assert "delay-inclusive travel time" in md and "shows **average travel time**" in md
    row = next(ln for ln in md.splitlines() if ln.startswith("| hangzhou_2"))
    cells = [c.strip() for c in row.split("|")[1:-1]]
    assert cells[2] == "300.00"  # within 1 %: one number
    assert cells[3] == "**280.00** [DI 340.00]"  # the average hides the vehicles kept out


def test_bootstrap_interval_of_a_difference():
    from tsc_goda.report import mean_diff_ci

    d, lo, hi = mean_diff_ci([10.0, 11.0, 12.0], [20.0, 21.0, 22.0])
    assert d == -10.0 and -12.0 <= lo < -10.0 < hi <= -8.0  # excludes zero: a real difference
    d, lo, hi = mean_diff_ci([10.0, 30.0, 20.0], [21.0, 19.0, 20.0])
    assert d == 0.0 and lo < 0 < hi  # spread swamps it


def test_t_quantiles_match_the_tables():
    from tsc_goda.report import t_quantile

    for df, q in ((1, 12.706), (2, 4.303), (3, 3.182), (10, 2.228), (30, 2.042), (1e6, 1.960)):
        assert t_quantile(0.975, df) == pytest.approx(q, abs=2e-3)
    assert t_quantile(0.95, 5) == pytest.approx(2.015, abs=2e-3)


def test_welch_interval_covers_a_null_difference_at_its_level():
    """With 3 seeds a side the percentile bootstrap's "95 %" interval misses a true zero difference about a fifth of
    the time; Welch's t interval, the report's †, holds it ~95 % of the time, for one cell and for a city's mean."""
    from tsc_goda.report import _ci, _diff, welch_diff

    rng = np.random.default_rng(0)
    for k in (1, 4):
        hit_t = hit_b = 0
        for i in range(400):
            sd = rng.uniform(0.5, 10.0, (2, k))
            a = [rng.normal(0.0, sd[0, j], 3) for j in range(k)]
            b = [rng.normal(0.0, sd[1, j], 3) for j in range(k)]
            d, lo, hi = welch_diff(a, b)
            assert d == pytest.approx(np.mean([x.mean() for x in a]) - np.mean([x.mean() for x in b]))
            hit_t += lo <= 0 <= hi
            _, lo, hi, _ = _diff(a, b, n_boot=1000, seed=i)
            hit_b += lo <= 0 <= hi
        assert 0.92 <= hit_t / 400 <= 0.98 and hit_b / 400 < 0.9
    assert np.isnan(welch_diff([np.array([1.0])], [np.array([2.0, 3.0])])[1])  # one seed: no variance, no interval
    assert np.isnan(welch_diff([np.full(3, 442.4)], [np.full(3, 442.0)])[1])  # no seed differs: nothing measured
    # a bootstrap star Welch does not back: one seed of three far off (the bootstrap sees only 10 resamples)
    a, b = np.array([10.0, 11.0, 15.0]), np.array([8.0, 8.5, 9.0])
    assert _ci([a], [b]).endswith("%) *")
    a, b = np.array([9.0, 10.0, 11.0]), np.array([0.0, 1.0, 2.0])
    assert _ci([a], [b]).endswith("%) *†")


def test_one_seed_gets_no_interval_and_no_star(tmp_path):
    """The quick pipeline trains one seed: a bootstrap of one value has zero width and would "exclude" 0."""
    rows = [("jinan_1", "fixed_time", a, "cql", 0, t) for a, t in (("none", 300.0), ("synther", 290.0),
                                                                    ("goda", 280.0))]
    st = _statistics(tmp_path, rows)
    cell = next(ln for ln in st.splitlines() if ln.startswith("| jinan_1 | fixed_time | CQL"))
    assert "-20.0 (-6.7 %) (one seed: no interval)" in cell and "*" not in cell and "[" not in cell
    city_row = next(ln for ln in st.splitlines() if ln.startswith("| Jinan | CQL"))
    assert "one seed: no interval" in city_row and "*" not in city_row


def test_alignment_of_reward_and_travel_time(tmp_path):
    import pandas as pd

    from tsc_goda.report import alignment

    rows = [("jinan_1", a, s, att, -att * 10) for a, s, att in
            [("none", 0, 300), ("none", 1, 310), ("goda", 0, 280), ("goda", 1, 290)]]
    rows += [("jinan_2", a, s, att, att * 10) for a, s, att in [("none", 0, 250), ("goda", 0, 260), ("goda", 1, 255)]]
    df = pd.DataFrame(rows, columns=["scenario", "augmentation", "seed", "average_travel_time", "episode_return"])
    df["controller"], df["learner"] = "fixed_time", "cql"
    table, md = alignment(df)
    rho = dict(zip(table.scenario, table.spearman_rho, strict=True))
    assert rho["jinan_1"] == pytest.approx(-1.0) and rho["jinan_2"] == pytest.approx(1.0)
    assert "| jinan_1 | 4 | -1.00 | aligned |" in md and "jinan_2 | 3 | +1.00 | **disagree**" in md
    df.to_csv(tmp_path / "results.csv", index=False)
    rep = make_report(tmp_path, tmp_path / "rep")
    assert "**disagree**" in (tmp_path / "rep" / "alignment.md").read_text() and "Spearman" in rep["markdown"]


def test_variants_get_their_own_table_with_intervals(tmp_path):
    import pandas as pd

    rows = [("none", "", s, 300.0 + s) for s in range(3)] + [("goda", "lambda=1.0", s, 290.0 + s) for s in range(3)]
    rows += [("goda", "lambda=1.5", s, 310.0 + s) for s in range(3)]
    df = pd.DataFrame(rows, columns=["augmentation", "variant", "seed", "average_travel_time"])
    df["scenario"], df["controller"], df["learner"] = "jinan_1", "fixed_time", "cql"
    df.to_csv(tmp_path / "results.csv", index=False)
    make_report(tmp_path, tmp_path / "rep")
    md = (tmp_path / "rep" / "variants.md").read_text()
    assert "| GODA (lambda=1.0) | 3 | 291.0 ± 1.0 | -10.0 [" in md
    assert "| GODA (lambda=1.5) | 3 | 311.0 ± 1.0 | +10.0" in md
    assert "| Original | 3 | 301.0 ± 1.0 |  |" in md


def test_statistics_give_differences_with_intervals_cities_and_the_best_controller(tmp_path):
    rows = []
    for scen, shift in (("jinan_1", 0.0), ("jinan_2", 40.0)):
        for seed, noise in enumerate((-1.0, 0.0, 1.0)):
            base = 300.0 + shift + noise
            rows += [(scen, "fixed_time", "none", "cql", seed, base), (scen, "fixed_time", "synther", "cql", seed,
                                                                       base - 2.0),
                     (scen, "fixed_time", "goda", "cql", seed, base - 10.0),
                     (scen, "fixed_time", "goda_paper", "cql", seed, base + 5.0 * noise)]
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows, HEADER)
    write_csv(res / "behavior.csv", [("jinan_1", "fixed_time", 440.0, 1), ("jinan_1", "advanced_colight", 232.0, 1),
                                     ("jinan_2", "fixed_time", 350.0, 1), ("jinan_2", "advanced_colight", 214.0, 1)],
              ["scenario", "controller", "average_travel_time", "throughput"])
    make_report(res, tmp_path / "rep")
    st = (tmp_path / "rep" / "statistics.md").read_text()
    cell = next(ln for ln in st.splitlines() if ln.startswith("| jinan_1 | fixed_time | CQL"))
    cols = [c.strip() for c in cell.split("|")[1:-1]]
    assert cols[3] == "GODA"
    def parse(txt):
        d, lo, hi = (float(x) for x in txt.replace("[", " ").replace(",", " ").replace("]", " ").split()[:3])
        return d, lo, hi, "*" in txt

    d, lo, hi, sig = parse(cols[4])  # GODA - Original: -10 on every seed, seeds resampled independently
    assert d == -10.0 and -12.0 < lo < -10.0 < hi < -8.0 and sig
    # Welch's test (spread 1 a side, 4 df) survives Benjamini-Hochberg over the table's 8 per-cell tests
    assert cols[4].endswith("*‡")
    assert "8 per-cell tests: 4 have p < 0.05 unadjusted, 4 survive Benjamini-Hochberg, 4 survive Holm" in st
    assert parse(cols[5])[0] == -8.0 and parse(cols[5])[3]
    d, lo, hi, sig = parse(cols[6])  # GODA-paper - Original: noise around the original
    assert d == 0.0 and lo < 0 < hi and not sig
    assert "GODA is best in **2 of 2**" in st
    jinan = next(ln for ln in st.splitlines() if ln.startswith("| Jinan | CQL"))
    assert "| 2 | -10.0 [" in jinan and "(-3.1 %) *" in jinan  # mean over the two cells: -10 of 320
    best = next(ln for ln in st.splitlines() if ln.startswith("| jinan_1 | advanced_colight"))
    assert "289.0" in best and "+57.0" in best  # the best seed (base 299 - 10) vs ACL 232
    md = (tmp_path / "rep" / "travel_time.md").read_text()
    head = next(ln for ln in md.splitlines() if ln.startswith("| Traffic"))
    assert "| Behaviour | Advanced-CoLight |" in head and "CQL-GODA-paper" in head
    j1 = next(ln for ln in md.splitlines() if ln.startswith("| jinan_1 "))
    assert "| 440.00 | 232.00 |" in j1
    assert "advanced_colight | 232.00" in (tmp_path / "rep" / "controllers.md").read_text()


def test_report_regenerates_from_a_results_csv_whose_runs_are_gone(tmp_path):
    res = write_results(tmp_path / "res")
    rows = list(csv.DictReader(open(res / "results.csv")))
    for r in rows:  # a committed CSV: the grid's cache (policies, logs, evaluations) is not there
        r.update(policy=str(tmp_path / "gone" / "policy.pt"), dataset=str(tmp_path / "gone" / "d.npz"),
                 augmented_dataset="", evaluation=str(tmp_path / "gone" / "m.json"))
    write_csv(res / "results.csv", rows)
    rep = make_report(res, tmp_path / "rep")
    names = {p.name for p in rep["figures"]}
    assert any(n.startswith("travel_time_jinan_1") for n in names)
    assert not any(n.startswith(("loss_curves_", "rewards_", "delay_map_")) for n in names)  # nothing to draw
    assert (tmp_path / "rep" / "statistics.md").exists()


def test_figures_are_drawn_only_when_every_runs_files_are_at_hand(tmp_path):
    """Learning curves and reward histograms read the runs' files: where some are gone (new runs merged onto a
    committed CSV) the figure is not redrawn, so a committed one is not replaced by a partial one."""
    from tsc_goda import data

    n = 50
    arrays = {"observations": np.zeros((n, 2), np.float32), "actions": np.zeros(n, np.int64),
              "rewards": -np.linspace(0, 5, n).astype(np.float32), "next_observations": np.zeros((n, 2), np.float32),
              "terminations": np.zeros(n, bool), "truncations": np.zeros(n, bool),
              "episode_ids": np.zeros(n, np.int32), "timesteps": np.arange(n, dtype=np.int32),
              "intersection_ids": np.zeros(n, np.int16), "returns_to_go": np.zeros(n, np.float32)}
    real = data.save(tmp_path / "real", arrays, {"observation_features": ["a", "b"]})
    aug = data.save(tmp_path / "aug", dict(arrays, rewards=arrays["rewards"] - 1), {"observation_features": ["a", "b"]})
    rows = []
    for a, learner in (("none", "cql"), ("goda", "cql"), ("none", "bcq")):
        run = tmp_path / f"{a}_{learner}"
        run.mkdir()
        write_csv(run / "metrics.csv", [{"step": st, "loss": 1.0 / st} for st in (1, 2, 3)])
        rows.append({"scenario": "jinan_1", "controller": "fixed_time", "augmentation": a, "learner": learner,
                     "seed": 0, "average_travel_time": 300.0, "dataset": real,
                     "augmented_dataset": aug if a == "goda" else "", "policy": run / "policy.pt"})
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows)
    names = {p.name for p in make_report(res, tmp_path / "all")["figures"]}
    assert {"loss_curves_jinan_1_fixed_time.png", "rewards_jinan_1_fixed_time.png"} <= names
    assert (tmp_path / "all" / "diagnostics" / "loss_curves_jinan_1_fixed_time.png").is_file()
    (tmp_path / "none_bcq" / "metrics.csv").unlink()  # one run's curve is gone
    write_csv(res / "results.csv", [dict(r, augmented_dataset=tmp_path / "gone.npz") if r["augmentation"] == "goda"
                                    else r for r in rows])  # and one synthetic set
    names = {p.name for p in make_report(res, tmp_path / "some")["figures"]}
    assert not {"loss_curves_jinan_1_fixed_time.png", "rewards_jinan_1_fixed_time.png"} & names
    assert "travel_time_jinan_1_fixed_time.png" in names


def test_log_size_study_gets_its_table_and_figure_and_stays_out_of_the_headline(tmp_path):
    rows = []
    for f, shift in ((0.1, 40.0), (0.5, 10.0), (1.0, 0.0)):
        for a, base in (("none", 300.0), ("synther", 290.0), ("goda", 280.0)):
            for seed in range(3):
                rows.append({"scenario": "jinan_1", "controller": "fixed_time", "log_fraction": f, "augmentation": a,
                             "variant": "", "learner": "cql", "seed": seed,
                             "average_travel_time": base + shift + seed, "transitions": int(2400 * f),
                             "dataset": str(tmp_path / "gone" / "dataset.npz")})  # the cache is not there
    rows += [dict(rows[-1], learner="bcq", seed=s) for s in range(3)]  # whole logs only: not in the study
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows)
    rep = make_report(res, tmp_path / "rep")
    md = (tmp_path / "rep" / "log_size.md").read_text()
    assert "| BCQ |" not in md
    line = next(ln for ln in md.splitlines() if "| 10% |" in ln)
    assert "341.0 ± 1.0" in line and "321.0 ± 1.0" in line and "-20.0 [" in line and "-10.0 [" in line
    assert "| 10% | 240 |" in line  # the log's size from results.csv
    assert (tmp_path / "rep" / "log_size_jinan_1_fixed_time.png") in rep["figures"]
    assert (tmp_path / "rep" / "log_size_jinan_1_fixed_time.png").stat().st_size > 5000
    head = (tmp_path / "rep" / "travel_time.md").read_text()
    assert "301.00 ± 1.00" in head and "341.00" not in head  # the headline: whole logs only
    assert not (make_report(write_results(tmp_path / "r2"), tmp_path / "rep2")["figures"] and
                (tmp_path / "rep2" / "log_size.md").exists())  # no study, no table


def test_city_average_of_a_learner_covers_only_its_complete_rows(tmp_path):
    # BCQ only on jinan_1, and jinan_2 without SynthER for CQL: each learner's Jinan average must compare its
    # columns over the same rows (else GODA's average would mix in jinan_2's easy flow that SynthER lacks)
    rows = [r for r in ROWS if not (r[0] == "jinan_2" and r[2] == "synther")]
    rows += [("jinan_1", "fixed_time", a, "bcq", 0, v) for a, v in (("none", 400.0), ("synther", 390.0),
                                                                     ("goda", 380.0))]
    md = (report_of(tmp_path, rows) / "travel_time.md").read_text()
    avg = next(ln for ln in md.splitlines() if ln.startswith("| Jinan average"))
    cells = [c.strip() for c in avg.split("|")[1:-1]]
    assert cells[2:] == ["305.00", "300.00", "**285.00**", "400.00", "390.00", "**380.00**"]  # jinan_1's alone
    assert "Jinan average (2 rows): CQL 1, BCQ 1" in md
    hz = next(ln for ln in md.splitlines() if ln.startswith("| Hangzhou average"))
    assert [c.strip() for c in hz.split("|")[1:-1]][5:] == ["", "", ""]  # no BCQ run in Hangzhou
    assert "Hangzhou average (1 rows): BCQ 0" in md


def test_city_average_leaves_out_a_log_only_some_of_its_scenarios_have(tmp_path):
    # a max-pressure log on jinan_1 alone: with it, jinan_1 would weigh two of three rows in the Jinan average
    # (and in statistics.md's city rows); the average keeps the logs both Jinan scenarios have, the row stays
    rows = ROWS + [("jinan_1", "max_pressure", a, "cql", k, v + 10 * k)
                   for a, v in (("none", 200.0), ("synther", 200.0), ("goda", 100.0)) for k in range(2)]
    rep = report_of(tmp_path, rows)
    md = (rep / "travel_time.md").read_text()
    avg = next(ln for ln in md.splitlines() if ln.startswith("| Jinan average"))
    assert [c.strip() for c in avg.split("|")[1:-1]][2:] == ["277.50", "277.50", "**272.50**"]  # fixed_time's
    assert "| jinan_1 | max_pressure |" in md
    assert "left out (their rows above, statistics.md's per-log rows): jinan_1 max_pressure." in md
    st = (rep / "statistics.md").read_text()
    jn = next(ln for ln in st.splitlines() if ln.startswith("| Jinan | CQL"))
    assert [c.strip() for c in jn.split("|")[1:-1]][2] == "2" and "| -5.0 (" in jn  # (-20 + 10) / 2
    assert "leaving out jinan_1 max_pressure" in st
    mp = next(ln for ln in st.splitlines() if ln.startswith("| max_pressure | CQL"))
    assert "| -100.0 [" in mp  # in its per-log row


def test_cell_table_has_one_row_per_cell_with_the_best_in_bold(tmp_path):
    make_report(write_results(tmp_path / "res"), tmp_path / "rep")
    rows = [ln for ln in (tmp_path / "rep" / "cells.md").read_text().splitlines() if ln.startswith("| ")][1:]
    cells = {r.split("|")[1].strip(): [c.strip() for c in r.split("|")[1:-1]] for r in rows}
    assert list(cells) == ["jinan_1", "jinan_2", "hangzhou_1"]
    assert cells["jinan_1"][1:] == ["fixed_time (442.7)", "fixed_time 442.7", "CQL", "305.0 ± 7.1", "300.0 ± 7.1",
                                    "**285.0 ± 7.1**"]
    assert cells["jinan_2"][4:] == ["**250.0**", "255.0", "260.0"]  # one seed: the mean alone
    assert cells["hangzhou_1"][4:] == ["320.0", "330.0", "**300.0**"]


def test_report_of_cut_logs_only_gives_the_log_size_and_variant_tables(tmp_path):
    """A grid whose every run trained on a share of its log (an ablation grid on a subset) has no headline table;
    the report says so and still writes the variants (with the share beside the log) and the log-size table."""
    rows = [("jinan_1", "advanced_max_pressure", 0.25, a, v, "cql", k, t + k)
            for a, v, t in (("none", "", 240.0), ("synther", "", 230.0), ("goda", "lambda=1.2", 228.0),
                            ("goda", "cond=none", 231.0)) for k in range(2)]
    folder = tmp_path / "res"
    folder.mkdir()
    write_csv(folder / "results.csv", rows, ["scenario", "controller", "log_fraction", "augmentation", "variant",
                                             "learner", "seed", "average_travel_time"])
    rep = make_report(folder, tmp_path / "rep")
    assert "No runs on whole logs" in (tmp_path / "rep" / "travel_time.md").read_text()
    variants = (tmp_path / "rep" / "variants.md").read_text()
    assert "| jinan_1 | advanced_max_pressure (25%) | CQL | GODA (cond=none) | 2 | 231.5 ± 0.7 |" in variants
    assert (tmp_path / "rep" / "log_size.md").is_file() and rep["csv"] is None


def test_statistics_average_each_behaviour_log_over_its_scenarios(tmp_path):
    # GODA 4 s better than SynthER on every Advanced-MP cell and 6 s worse on every fixed-time cell: the per-log
    # rows must keep the two apart (a city average would mix them)
    rows = []
    for scen in ("jinan_1", "hangzhou_1"):
        for ctrl, goda in (("fixed_time", 6.0), ("advanced_max_pressure", -4.0)):
            for seed, noise in enumerate((-1.0, 0.0, 1.0)):
                rows += [(scen, ctrl, "none", "cql", seed, 300.0 + noise), (scen, ctrl, "synther", "cql", seed,
                                                                              290.0 + noise),
                         (scen, ctrl, "goda", "cql", seed, 290.0 + goda + noise)]
    st = (report_of(tmp_path, rows) / "statistics.md").read_text()
    ft = next(ln for ln in st.splitlines() if ln.startswith("| fixed_time | CQL"))
    amp = next(ln for ln in st.splitlines() if ln.startswith("| advanced_max_pressure | CQL"))
    assert [c.strip() for c in ft.split("|")[1:-1]][2] == "2"
    assert "| +6.0 [" in ft and "| -4.0 [" in amp


def test_sign_test_is_the_exact_two_sided_binomial():
    from tsc_goda.report import sign_test

    assert sign_test(7, 0) == pytest.approx(2 / 2 ** 7)
    assert sign_test(2, 5) == pytest.approx(2 * (1 + 7 + 21) / 2 ** 7)
    assert sign_test(3, 3) == 1.0 and np.isnan(sign_test(0, 0))


def test_across_cells_counts_wins_and_resamples_cells_not_seeds(tmp_path):
    # GODA beats SynthER by 1 s in five cells and loses by 20 s in one: five wins of six, yet the mean over cells
    # is worse, and resampling the cells (not the seeds, which agree within each cell) gives an interval around it
    rows = []
    for i, scen in enumerate(("jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2", "jinan_1")):
        ctrl = "advanced_max_pressure" if i == 5 else "fixed_time"
        goda = 20.0 if i == 5 else -1.0
        for seed, noise in enumerate((-0.1, 0.0, 0.1)):
            rows += [(scen, ctrl, "none", "cql", seed, 300.0 + noise), (scen, ctrl, "synther", "cql", seed,
                                                                          295.0 + noise),
                     (scen, ctrl, "goda", "cql", seed, 295.0 + goda + noise)]
    st = (report_of(tmp_path, rows) / "statistics.md").read_text()
    row = next(ln for ln in st.splitlines() if ln.startswith("| CQL | 6 |"))
    cols = [c.strip() for c in row.split("|")[1:-1]]
    # vs Original: -6 s in five cells, +15 in one; 5 of 6 wins: p = 2 (1 + 6) / 64
    assert cols[1] == "6" and cols[2] == "5 of 6 (p 0.219)" and cols[3].startswith("-2.5 [")
    assert cols[4] == "5 of 6 (p 0.219)"
    m, lo, hi = (float(x) for x in cols[5].replace("[", "").replace("]", "").replace(",", "").split()[:3])
    assert m == pytest.approx((20 - 5) / 6, abs=0.05) and lo < 0 < hi and "*" not in cols[5]
    assert hi - lo > 5  # the cells' spread; the seeds' (0.1 s) would give an interval a fraction of a second wide


def test_pooled_tables_list_the_learners_in_one_order_in_every_group(tmp_path):
    # Jinan ran BCQ before CQL; Hangzhou's CQL cells come before its BCQ cell in the CSV: both city blocks (and both
    # log blocks) must still read BCQ, CQL
    rows = []
    for scen, ctrl, learners in (("jinan_1", "fixed_time", ("bcq", "cql")), ("hangzhou_1", "fixed_time", ("cql",)),
                                 ("hangzhou_1", "advanced_max_pressure", ("cql", "bcq"))):
        for ln in learners:
            rows += [(scen, ctrl, a, ln, k, t + k) for a, t in (("none", 300.0), ("synther", 295.0),
                                                                ("goda", 290.0)) for k in range(2)]
    st = (report_of(tmp_path, rows) / "statistics.md").read_text().splitlines()
    hz = [ln.split("|")[2].strip() for ln in st if ln.startswith("| Hangzhou |")]
    assert hz == ["BCQ", "CQL"]
    amp = [ln.split("|")[2].strip() for ln in st if ln.startswith("| advanced_max_pressure |")]
    assert amp == ["BCQ", "CQL"]


def test_learners_are_spelled_as_the_papers_do_and_variants_keep_their_suffix(tmp_path):
    rows = [("jinan_1", "fixed_time", a, ln, k, t + k) for ln in ("datalight", "bcq_tau0.1", "my_algo")
            for a, t in (("none", 300.0), ("synther", 295.0), ("goda", 290.0)) for k in range(2)]
    out = report_of(tmp_path, rows)
    head = (out / "travel_time.md").read_text()
    assert "DataLight-GODA" in head and "BCQ tau0.1-Original" in head and "my_algo-SynthER" in head
    learners = [ln.split("|")[2].strip() for ln in (out / "statistics.md").read_text().splitlines()
                if ln.startswith("| Jinan |")]
    assert learners == ["DataLight", "BCQ tau0.1", "my_algo"]  # in the CSV's order, each spelled once
    assert "DATALIGHT" not in head + (out / "cells.md").read_text()


def test_learner_labels_are_the_algorithms_class_names():
    from tsc_goda.algos import ALGOS
    from tsc_goda.report import LEARNER_LABELS
    assert LEARNER_LABELS == {name: cls.__name__ for name, cls in ALGOS.items()}


def test_reward_histogram_has_one_set_per_synthetic_file_labelled_by_its_learners(tmp_path):
    """A cell mixing observation views has a GODA file per view (CQL's amp view, DataLight's own): the figure shows
    each, not the first row's only."""
    import pandas as pd

    from tsc_goda import data
    from tsc_goda.report import _reward_sets

    n = 20
    arrays = {"observations": np.zeros((n, 2), np.float32), "actions": np.zeros(n, np.int64),
              "rewards": -np.ones(n, np.float32), "next_observations": np.zeros((n, 2), np.float32),
              "terminations": np.zeros(n, bool), "truncations": np.zeros(n, bool),
              "episode_ids": np.zeros(n, np.int32), "timesteps": np.arange(n, dtype=np.int32),
              "intersection_ids": np.zeros(n, np.int16), "returns_to_go": np.zeros(n, np.float32)}
    meta = {"observation_features": ["a", "b"]}
    real = data.save(tmp_path / "real", arrays, meta)
    amp = data.save(tmp_path / "amp", dict(arrays, rewards=arrays["rewards"] * 2), meta)
    dl = data.save(tmp_path / "dl", dict(arrays, rewards=arrays["rewards"] * 3), meta)
    rows = [{"learner": ln, "augmentation": a, "dataset": str(real), "augmented_dataset": str(f) if f else ""}
            for ln, a, f in (("cql", "none", None), ("cql", "goda", amp), ("bcq", "goda", amp),
                             ("datalight", "goda", dl), ("cql", "synther", amp))]
    sets = _reward_sets(pd.DataFrame(rows))
    assert set(sets) == {"real", "GODA (cql, bcq)", "GODA (datalight)", "SynthER"}
    assert sets["GODA (datalight)"].mean() == pytest.approx(-3.0) and sets["GODA (cql, bcq)"].mean() == -2.0
    assert sets["real"].mean() == -1.0


def test_row_filters_parse_pairs_and_name_a_bad_item(tmp_path):
    """column_values: "k=v,k2=v2" (a value may hold "="; empty items skipped); an item without "=" or without a
    column is the one-line error, as the ablation summary's --also-where gives it (no traceback)."""
    import subprocess
    import sys
    from pathlib import Path

    from tsc_goda.errors import UsageError
    from tsc_goda.report import column_values

    assert column_values("learner=cql,,variant=lambda=1.2") == {"learner": "cql", "variant": "lambda=1.2"}
    assert column_values("") == {}
    for bad in ("learner", "=cql", "learner=cql,fixed_time"):
        with pytest.raises(UsageError, match="--where"):
            column_values(bad)
    root = Path(__file__).resolve().parents[1]
    (tmp_path / "grid").mkdir()
    (tmp_path / "grid" / "results.csv").write_text("scenario,controller,augmentation,variant,learner,seed\n")
    res = subprocess.run([sys.executable, str(root / "results" / "ablations" / "ablation_tables.py"),
                          str(tmp_path / "grid"), str(tmp_path / "out"), "--also",
                          str(tmp_path / "grid" / "results.csv"), "--also-where", "controller"],
                         capture_output=True, text=True, cwd=root)
    assert res.returncode != 0 and "--also-where 'controller': expected COLUMN=VALUE" in res.stderr
    assert "Traceback" not in res.stderr


def test_headline_is_the_mean_over_cells_of_relative_differences_with_a_hierarchical_interval(tmp_path):
    """ROWS by hand: GODA − Original per cell 100 (285 - 305) / 305, (260 - 250) / 250, (300 - 320) / 320; the
    headline is their mean, per log (all fixed time here) and over all logs; the interval resamples cells, then
    seeds, so it holds the mean; a cell counts only where both training sets ran."""
    import pandas as pd

    from tsc_goda.report import headline, headline_markdown

    rows = ROWS + [("jinan_3", "fixed_time", "goda", "cql", 0, 100.0)]  # no Original or SynthER beside it
    rep = report_of(tmp_path, rows)
    table = pd.read_csv(rep / "headline.csv")
    assert (rep / "headline.md").is_file() and (rep / "headline.png").is_file()
    orig = table[(table["comparison"] == "GODA − Original") & (table["log"] == "all")].iloc[0]
    want = np.mean([100 * (285 - 305) / 305, 100 * (260 - 250) / 250, 100 * (300 - 320) / 320])
    assert orig["cells"] == 3 and orig["difference_pct"] == pytest.approx(want, abs=0.005)
    assert orig["low_pct"] < want < orig["high_pct"]
    assert orig["low_pct"] >= 100 * (300 - 320) / 320 - 2 and orig["high_pct"] <= 100 * (260 - 250) / 250 + 0.01
    per_log = table[(table["comparison"] == "GODA − Original") & (table["log"] == "fixed_time")].iloc[0]
    assert per_log["difference_pct"] == orig["difference_pct"]
    md = headline_markdown(table)
    assert f"| CQL | 3 | {orig['difference_pct']:+.1f} [{orig['low_pct']:+.1f}, {orig['high_pct']:+.1f}] |" in md
    one = pd.DataFrame([("jinan_1", "fixed_time", a, "cql", 0, t) for a, t in (("none", 300.0), ("goda", 280.0),
                                                                              ("synther", 290.0))], columns=HEADER)
    single = headline(one)
    assert single["low_pct"].isna().all() and "(no interval)" in headline_markdown(single)
    other = headline(one, comparisons=(("synther", "none"),))  # a study's own pairs (results/counterfactual/)
    assert other["comparison"].unique().tolist() == ["SynthER − Original"]
    assert other["difference_pct"].iloc[0] == pytest.approx(100 * (290 - 300) / 300, abs=0.005)


def test_two_networks_with_one_file_name_keep_apart_in_a_report():
    """A .sumocfg is shown by its file name; two files of one name (two cities' `osm.sumocfg`) get their folders,
    so their rows are never averaged together."""
    from tsc_goda.report import scenario_labels

    labels = scenario_labels(["/a/lyon/osm.sumocfg", "/b/turin/osm.sumocfg", "/c/corridor.sumocfg", "jinan_1",
                              "/d/jinan_1.sumocfg"])
    assert labels["/a/lyon/osm.sumocfg"] == "lyon/osm" and labels["/b/turin/osm.sumocfg"] == "turin/osm"
    assert labels["/c/corridor.sumocfg"] == "corridor" and labels["jinan_1"] == "jinan_1"
    assert labels["/d/jinan_1.sumocfg"] == "d/jinan_1"
    assert len(set(scenario_labels(["/x/m/osm.sumocfg", "/y/m/osm.sumocfg"]).values())) == 2  # the whole paths


def test_benjamini_hochberg_and_holm_reject_what_their_step_rules_reject():
    from tsc_goda.report import benjamini_hochberg, holm

    p = [0.01, 0.04, 0.045, 0.005, float("nan"), 0.5]  # 5 tests; sorted 0.005 0.01 0.04 0.045 0.5
    # BH at 5 %: thresholds 0.01 0.02 0.03 0.04 0.05; the largest k with p_(k) under its threshold is 2
    assert benjamini_hochberg(p).tolist() == [True, False, False, True, False, False]
    # step-up: 0.02 is above its own threshold (0.0125) but rejected, as the 4th (0.04 <= 0.05) is
    assert benjamini_hochberg([0.02, 0.024, 0.024, 0.04]).all()
    # Holm: 0.005 <= 0.05/5, 0.01 <= 0.05/4, 0.04 > 0.05/3: stops there
    assert holm(p).tolist() == [True, False, False, True, False, False]
    assert holm([0.02, 0.024, 0.024, 0.04]).tolist() == [False] * 4
    assert benjamini_hochberg([0.2, 0.3]).tolist() == [False, False]
    assert not benjamini_hochberg([float("nan")]).any()


def test_welch_p_is_the_two_sided_t_tail_of_the_welch_interval():
    from tsc_goda.report import welch_diff, welch_p

    a, b = np.array([10.0, 11.0, 12.0]), np.array([13.0, 14.0, 15.0])  # d = -3, se sqrt(2/3), 4 df
    assert welch_p([a], [b]) == pytest.approx(0.0213, abs=5e-4)  # t = 3.674 on 4 df
    # the p-value is 0.05 exactly where the 95 % interval's bound touches 0
    lo, hi = welch_diff([a], [b])[1:]
    assert welch_p([a - lo], [b]) == pytest.approx(0.05, abs=1e-3)
    assert welch_p([a - hi], [b]) == pytest.approx(0.05, abs=1e-3)
    assert np.isnan(welch_p([np.array([1.0])], [b]))


def test_a_cell_with_several_augmentation_draws_resamples_the_draws_then_their_seeds(tmp_path):
    from tsc_goda.report import Draws, cell_runs, welch_diff

    rows = []
    for seed, noise in enumerate((-1.0, 0.0, 1.0)):
        rows.append(("jinan_1", "fixed_time", "none", "cql", seed, 300.0 + noise, ""))
        for draw, shift in ((0, -20.0), (1, 0.0)):  # two draws of GODA: -20 s and 0 s from the log alone
            rows.append(("jinan_1", "fixed_time", "goda", "cql", seed, 300.0 + shift + noise, draw))
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows, [*HEADER, "augment_seed"])
    df = pd.read_csv(res / "results.csv")
    goda = cell_runs(df[df.augmentation == "goda"], "average_travel_time")
    assert isinstance(goda, Draws) and len(goda) == 6 and goda.mean() == pytest.approx(290.0)
    assert isinstance(cell_runs(df[df.augmentation == "none"], "average_travel_time"), np.ndarray)
    base = df[df.augmentation == "none"]["average_travel_time"].to_numpy(float)
    # the draws' means are the units: their spread (20 s) on 1 degree of freedom, not the seeds' (1 s) on 5
    d, lo, hi = welch_diff([goda], [base])
    flat = welch_diff([df[df.augmentation == "goda"]["average_travel_time"].to_numpy(float)], [base])
    assert d == pytest.approx(-10.0) and lo < -10.0 - 50 and hi > 0  # the draw could have been either
    assert hi - lo > 3 * (flat[2] - flat[1])  # six runs taken for independent seeds: a far narrower interval
    make_report(res, tmp_path / "rep")
    st = (tmp_path / "rep" / "statistics.md").read_text()
    cell = next(ln for ln in st.splitlines() if ln.startswith("| jinan_1 | fixed_time | CQL"))
    g_o = cell.split("|")[5].strip()
    lo_b, hi_b = (float(x) for x in g_o.split("[")[1].split("]")[0].split(","))
    assert lo_b <= -19.0 and hi_b >= -1.0  # the bootstrap resamples the draws: both draws' effects inside
    assert "its draws and then each drawn draw's seeds" in st
    head = pd.read_csv(tmp_path / "rep" / "headline.csv")
    head = head[(head["log"] == "all") & (head["comparison"] == "GODA − Original")].iloc[0]
    assert head["low_pct"] <= -6.0 and head["high_pct"] >= -0.5  # one cell: its draws (-6.7 %, 0 %) resampled


def test_statistics_compare_the_papers_protocol_where_the_grid_ran_it(tmp_path):
    rows = []
    for seed, noise in enumerate((-1.0, 0.0, 1.0)):
        for aug, tt in (("none", 300.0), ("synther", 290.0), ("goda", 292.0), ("goda_paper", 295.0),
                        ("synther_paper", 280.0)):
            rows.append(("jinan_1", "fixed_time", aug, "cql", seed, tt + noise))
    st = _statistics(tmp_path, rows)
    head = next(ln for ln in st.splitlines() if ln.startswith("| scenario | log | learner"))
    assert "| GODA-paper − SynthER-paper | SynthER-paper − Original |" in head
    cell = next(ln for ln in st.splitlines() if ln.startswith("| jinan_1 | fixed_time | CQL"))
    assert "| SynthER-paper |" in cell and "| +15.0 [" in cell and "| -20.0 [" in cell


def test_a_draw_picked_twice_gets_its_seeds_resampled_twice():
    from tsc_goda.report import Draws

    a = np.array([0.0, 10.0, 20.0])  # a seed-resampled mean varies by var(a) / 3 = 22.2
    boot = Draws([a, a.copy()]).resample(np.random.default_rng(0), 40_000)
    # the draws alike: the mean of two independent seed resamples, 11.1 (reusing one resample for a draw picked
    # twice would give 16.7)
    assert boot.var() == pytest.approx(a.var() / 3 / 2, rel=0.05)


def test_normalized_scores_put_the_logs_controller_at_0_and_the_best_controller_at_100():
    import pandas as pd

    from tsc_goda.report import normalized_scores

    beh = pd.DataFrame([("jinan_1", "fixed_time", -200.0), ("jinan_1", "max_pressure", -100.0),
                        ("jinan_1", "advanced_colight", -120.0)], columns=["scenario", "controller", "episode_return"])
    runs = [("jinan_1", "fixed_time", a, "cql", s, r)
            for a, rs in (("none", (-150.0, -160.0)), ("goda", (-90.0, -110.0))) for s, r in enumerate(rs)]
    runs += [("jinan_1", "max_pressure", "none", "cql", 0, -80.0)]  # its own controller is the best: no scale
    df = pd.DataFrame(runs, columns=["scenario", "controller", "augmentation", "learner", "seed", "episode_return"])
    t, md = normalized_scores(df, beh)
    by = dict(zip(t["augmentation"], t["score"], strict=True))
    assert by == {"none": pytest.approx(45.0), "goda": pytest.approx(100.0)}  # (-155 + 200) / 100, (-100 + 200) / 100
    assert set(t["controller"]) == {"fixed_time"} and set(t["best_controller"]) == {"max_pressure"}
    assert "| CQL | 1 | 45.0 | 100.0 |" in md
    assert normalized_scores(df, None)[1] == ""  # no controllers evaluated: no scale, no table


def test_travel_time_bars_fit_the_data_and_draw_the_reference_controllers(tmp_path, monkeypatch):
    import pandas as pd

    from tsc_goda import report

    seen = {}

    def keep(fig, path, paths):
        ax = fig.axes[0]
        seen[path.name] = (ax.get_ylim(), [t.get_text() for t in ax.get_legend().get_texts()], ax.get_title())
        paths.append(path)

    monkeypatch.setattr(report, "_save", keep)
    df = pd.DataFrame([("jinan_1", "fixed_time", a, "cql", s, t + s) for a, t in (("none", 300.0), ("goda", 280.0))
                       for s in range(3)], columns=["scenario", "controller", "augmentation", "learner", "seed",
                                                    "average_travel_time"])
    beh = pd.DataFrame([("jinan_1", "fixed_time", 320.0), ("jinan_1", "max_pressure", 270.0)],
                       columns=["scenario", "controller", "average_travel_time"])
    report.plot_travel_times(df, tmp_path, beh)
    (low, high), labels, title = seen["travel_time_jinan_1_fixed_time.png"]
    assert 250 < low < 270 and 320 < high < 340  # fitted to bars and lines, not from 0
    assert "the log's controller (320 s)" in labels and "max pressure (270 s)" in labels
    assert "3 training seeds" in title and "± 1 std" in title
