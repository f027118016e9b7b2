"""`python -m tsc_goda.data export|import|subset`: exchange offline logs with the Minari ecosystem; smaller logs.

  python -m tsc_goda.data export --format minari --dataset LOG/dataset.npz --out DIR [--dataset-id NS/ENV/NAME-v0]
  python -m tsc_goda.data import --format minari --dataset-id NS/NAME-v0 [--root DIR] --out LOG2
  python -m tsc_goda.data subset --dataset LOG/dataset.npz --fraction 0.25 [--seed 0] --out LOG3
  python -m tsc_goda.data benchmark --out DIR   # the grid's 20 logs as Minari datasets, cards, reference scores

`subset` keeps a share of the log's whole trajectories (nested across fractions for one --seed; the log-size study
of experiment grids' `log_fractions`), and the same rows of every observation view the log has (LOG/views/).

`--out` of export is a Minari datasets root (Minari's MINARI_DATASETS_PATH); the dataset lands in
DIR/NS/ENV/NAME-v0/, with reference scores from --reference-episodes SUMO episodes of the reference controllers.
Import writes a tsc_goda log (dataset.npz + metadata.json) that augment and train read.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from tsc_goda import cli, data
from tsc_goda.data.benchmark import CONTROLLERS as BENCH_CONTROLLERS
from tsc_goda.data.benchmark import SCENARIOS as BENCH_SCENARIOS
from tsc_goda.errors import UsageError

FORMATS = ("minari",)


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.data", __doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True, parser_class=type(p))
    ex = sub.add_parser("export", help="a tsc_goda log -> a Minari dataset")
    ex.add_argument("--format", default="minari", help="minari")
    ex.add_argument("--dataset", required=True, help="LOG/dataset.npz (or its folder)")
    ex.add_argument("--out", required=True, help="Minari datasets root to write into")
    ex.add_argument("--dataset-id", default=None,
                    help="any id Minari accepts ((NAMESPACE/)NAME-vN); default tsc_goda/<scenario>/<controller>-v0")
    ex.add_argument("--author", default=None, help="the dataset's author (default: the package's authors)")
    ex.add_argument("--author-email", default=None, help="the author's contact")
    ex.add_argument("--code-permalink", default=None,
                    help="URL of the code that wrote the log (default: the package's Source URL, where it has one)")
    ex.add_argument("--reference-episodes", type=int, default=3,
                    help="SUMO episodes per reference controller for ref_min_score / ref_max_score (0: none)")
    ex.add_argument("--reference-seed", type=int, default=100,
                    help="first SUMO seed of the reference episodes (default 100: apart from the logs' 0..)")
    ex.add_argument("--quiet", action="store_true")
    bm = sub.add_parser("benchmark", help="the grid's behaviour logs as Minari datasets with cards and reference "
                        "scores")
    bm.add_argument("--out", required=True, help="benchmark folder (logs/, minari/, cards/, README.md); resumable")
    bm.add_argument("--scenarios", default=",".join(BENCH_SCENARIOS), help="comma-separated scenario names")
    bm.add_argument("--controllers", default=",".join(BENCH_CONTROLLERS), help="comma-separated behaviour controllers")
    bm.add_argument("--samples", type=int, default=24000, help="samples per log (the evidence grid's 24 000)")
    bm.add_argument("--epsilon", type=float, default=0.1, help="random-phase share of the logs (the grid's 0.1)")
    bm.add_argument("--seed", type=int, default=0, help="collection seed (the grid's 0)")
    bm.add_argument("--workers", type=int, default=2, help="collection processes")
    bm.add_argument("--reference-episodes", type=int, default=3, help="SUMO episodes per reference controller")
    bm.add_argument("--reference-seed", type=int, default=100, help="first SUMO seed of the reference episodes")
    bm.add_argument("--quiet", action="store_true")
    im = sub.add_parser("import", help="a Minari dataset -> a tsc_goda log")
    im.add_argument("--format", default="minari", help="minari")
    im.add_argument("--dataset-id", required=True, help="NAMESPACE/NAME-vN")
    im.add_argument("--root", default=None, help="Minari datasets root (default: Minari's own, ~/.minari/datasets)")
    im.add_argument("--out", required=True, help="output folder for dataset.npz + metadata.json")
    im.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    sb = sub.add_parser("subset", help="a tsc_goda log -> a smaller one (whole trajectories)")
    sb.add_argument("--dataset", required=True, help="LOG/dataset.npz (or its folder)")
    sb.add_argument("--fraction", type=float, required=True, help="share of the trajectories to keep, in (0, 1]")
    sb.add_argument("--seed", type=int, default=0, help="which trajectories (nested across fractions per seed)")
    sb.add_argument("--out", required=True, help="output folder for dataset.npz + metadata.json (+ views/)")
    sb.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    sb.add_argument("--quiet", action="store_true")
    return p


def parse_args(argv=None) -> argparse.Namespace:
    return build_parser().parse_args(argv)


def _subset(args) -> int:
    src = Path(args.dataset)
    src = src / "dataset.npz" if src.is_dir() else src
    arrays, meta = data.load(src)
    meta = dict(meta, source=str(src.resolve()))
    small, small_meta = data.subset(arrays, meta, args.fraction, args.seed)
    views = sorted(p.parent.name for p in src.parent.glob("views/*/dataset.npz"))
    out = cli.check_out_dir(args.out, args.overwrite)
    with cli.staged_output(out, args.overwrite) as stage:
        data.save(stage, small, small_meta)
        for v in views:  # the same transitions through each other observation: the same rows
            varr, vmeta = data.load(src.parent / "views" / v / "dataset.npz")
            if len(varr["actions"]) != len(arrays["actions"]) or not np.array_equal(varr["episode_ids"],
                                                                                   arrays["episode_ids"]):
                raise UsageError(f"{src.parent / 'views' / v}: not the same transitions as {src}")
            vsmall, vsmall_meta = data.subset(varr, dict(vmeta, source=str(src.resolve())), args.fraction,
                                              args.seed)
            data.save(stage / "views" / v, vsmall, vsmall_meta)
    s = small_meta["subset"]
    if not args.quiet:
        print(f"wrote {s['transitions']} of {s['of_transitions']} transitions ({s['trajectories']} of "
              f"{s['of_trajectories']} trajectories{', views ' + ', '.join(views) if views else ''}) to "
              f"{out / 'dataset.npz'}")
    return 0


def _benchmark(args) -> int:
    from tsc_goda.data.benchmark import build

    cli.require_positive(args, "samples", "workers")
    if args.reference_episodes < 0:
        raise UsageError(f"--reference-episodes must be >= 0; got {args.reference_episodes}")
    if not 0 <= args.epsilon <= 1:
        raise UsageError(f"--epsilon must be in [0, 1]; got {args.epsilon}")
    scen = [s for s in args.scenarios.split(",") if s]
    ctrl = [c for c in args.controllers.split(",") if c]
    rows = build(args.out, scen, ctrl, args.samples, args.epsilon, args.seed, args.workers, args.reference_episodes,
                 args.reference_seed, args.quiet)
    print(f"wrote {len(rows)} Minari datasets under {Path(args.out) / 'minari'}, their cards and "
          f"{Path(args.out) / 'README.md'}")
    return 0


def main(argv=None) -> int:
    args = parse_args(argv)
    if args.command == "subset":
        return _subset(args)
    if args.command == "benchmark":
        return _benchmark(args)
    if args.format not in FORMATS:
        raise UsageError(f"unknown dataset format '{args.format}'; valid: {', '.join(FORMATS)}")
    from tsc_goda.data.minari_io import export_minari, import_minari

    if args.command == "export":
        if args.reference_episodes < 0:
            raise UsageError(f"--reference-episodes must be >= 0; got {args.reference_episodes}")
        dataset_id, path = export_minari(args.dataset, args.out, args.dataset_id, author=args.author,
                                         author_email=args.author_email, code_permalink=args.code_permalink,
                                         reference_episodes=args.reference_episodes,
                                         reference_seed=args.reference_seed, quiet=args.quiet)
        print(f"wrote Minari dataset '{dataset_id}' to {path} (load it with MINARI_DATASETS_PATH={Path(args.out)} "
              f"and minari.load_dataset('{dataset_id}'))")
        return 0
    out = cli.check_out_dir(args.out, args.overwrite)
    arrays, meta = import_minari(args.dataset_id, args.root)
    with cli.staged_output(out, args.overwrite) as stage:
        data.save(stage, arrays, meta)
    print(f"wrote {len(arrays['actions'])} transitions to {out / 'dataset.npz'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.NOTHING_WRITTEN))
