"""`python -m tsc_goda.data export|import --format minari`: exchange offline logs with the Minari ecosystem.

  python -m tsc_goda.data export --format minari --dataset LOG/dataset.npz --out DIR [--dataset-id NS/NAME-v0]
  python -m tsc_goda.data import --format minari --dataset-id NS/NAME-v0 [--root DIR] --out LOG2

`--out` of export is a Minari datasets root (Minari's MINARI_DATASETS_PATH); the dataset lands in
DIR/NS/NAME-v0/. Import writes a tsc_goda log (dataset.npz + metadata.json) that augment and train read.
"""

from __future__ import annotations

from pathlib import Path

from tsc_goda import cli, data
from tsc_goda.errors import UsageError

FORMATS = ("minari",)


def parse_args(argv=None):
    p = cli.parser("python -m tsc_goda.data", __doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True, parser_class=type(p))
    ex = sub.add_parser("export", help="a tsc_goda log -> a Minari dataset")
    ex.add_argument("--format", default="minari", help="minari")
    ex.add_argument("--dataset", required=True, help="LOG/dataset.npz (or its folder)")
    ex.add_argument("--out", required=True, help="Minari datasets root to write into")
    ex.add_argument("--dataset-id", default=None, help="NAMESPACE/NAME-vN; default tsc_goda/<scenario>_<controller>-v0")
    im = sub.add_parser("import", help="a Minari dataset -> a tsc_goda log")
    im.add_argument("--format", default="minari", help="minari")
    im.add_argument("--dataset-id", required=True, help="NAMESPACE/NAME-vN")
    im.add_argument("--root", default=None, help="Minari datasets root (default: Minari's own, ~/.minari/datasets)")
    im.add_argument("--out", required=True, help="output folder for dataset.npz + metadata.json")
    im.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    return p.parse_args(argv)


def main(argv=None) -> int:
    args = parse_args(argv)
    if args.format not in FORMATS:
        raise UsageError(f"unknown dataset format '{args.format}'; valid: {', '.join(FORMATS)}")
    from tsc_goda.data.minari_io import export_minari, import_minari

    if args.command == "export":
        dataset_id, path = export_minari(args.dataset, args.out, args.dataset_id)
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
    raise SystemExit(cli.run_main(main))
