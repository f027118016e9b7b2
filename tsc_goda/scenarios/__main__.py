"""`python -m tsc_goda.scenarios list | build [NAME ...] [--out DIR]`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from tsc_goda import cli
from tsc_goda.errors import unknown
from tsc_goda.scenarios import REPO_SCENARIOS, scenario_folder, scenario_names


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.scenarios", "List or (re)generate the embedded SUMO scenarios.")
    sub = p.add_subparsers(dest="command", required=True)
    sub.add_parser("list", help="list the scenarios with their size and demand")
    b = sub.add_parser("build", help="regenerate scenario folders with netconvert (reproducible from seeds)")
    b.add_argument("names", nargs="*", help="scenario names (default: all)")
    b.add_argument("--out", default=str(REPO_SCENARIOS), help="root folder for the scenario folders")
    c = sub.add_parser("import-cityflow", help="convert a CityFlow roadnet + flow into a SUMO scenario folder")
    c.add_argument("--roadnet", required=True, help="CityFlow roadnet.json")
    c.add_argument("--flow", required=True, help="CityFlow flow.json")
    c.add_argument("--out", required=True, help="scenario folder to write (use it with --scenario-dir)")
    c.add_argument("--name", default=None, help="scenario name (default: the folder name)")
    c.add_argument("--num-seconds", type=int, default=None, help="episode length; open-ended flows (endTime -1) "
                   "run up to it (default 3600 s, the datasets' and the literature's)")
    c.add_argument("--overwrite", action="store_true")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "import-cityflow":
        from tsc_goda.scenarios.cityflow import import_cityflow

        folder, s = import_cityflow(args.roadnet, args.flow, args.out, args.name, args.num_seconds, args.overwrite)
        print(f"wrote {folder}: {s['intersections']} intersections ({s['signalised']} signalised, {s['virtual']} "
              f"virtual), {s['roads']} roads, {s['lanes']} lanes, {s['vehicles']} vehicles, departures "
              f"{s['first_departure']} .. {s['last_departure']} s")
        return 0
    if args.command == "list":
        for name in scenario_names():
            meta = json.loads((scenario_folder(name) / "scenario.json").read_text())
            d = meta["demand"]
            print(f"{name:<20} {len(meta['tls_ids']):>3} TLS  {d['vehicles']:>6} vehicles  "
                  f"{meta['num_seconds']:>5} s  {scenario_folder(name)}")
        return 0
    from tsc_goda.scenarios.generator import build_scenario

    for name in args.names or scenario_names():
        if name not in scenario_names():
            raise unknown("scenario", name, scenario_names())
        folder = build_scenario(name, Path(args.out))
        print(f"built {folder}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))
