"""`python -m tsc_goda.netmap EVAL.json [--versus OTHER.json] --out map.png`: the network drawn from its own SUMO
geometry, each signalised intersection coloured by its mean queue (halting vehicles on its incoming lanes, averaged
over decision steps and evaluation episodes — vehicle-seconds of waiting per second) under a policy; with --versus,
the difference EVAL - OTHER (blue: EVAL queues less there).

EVAL.json is what `python -m tsc_goda.evaluate --json` writes (it holds `per_intersection` and the env, so the
network is found from it); works for the embedded scenarios, imported CityFlow networks and users' own nets.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from tsc_goda import cli
from tsc_goda.errors import UsageError

FIELDS = {"mean_queue": "mean queue (halting vehicles)", "return": "episode return (env reward)",
          "delay": "mean delay per vehicle (s/veh)"}
"""per-intersection values an evaluation records; `delay`: the time on the intersection's incoming roads beyond
free flow, per vehicle that drove one (tsc_goda.env.metrics)"""


def network_geometry(net_file: str | Path, tls_ids: list[str] | None = None):
    """(edge polylines [list of [(x, y), ...]], {tls_id: (x, y)}): roads from their shapes, each traffic light at
    the mean position of the junctions it controls."""
    import sumolib

    net = sumolib.net.readNet(str(net_file), withPrograms=False, withInternal=False)
    lines = [e.getShape() for e in net.getEdges() if e.getFunction() != "internal"]
    where = {}
    for t in net.getTrafficLights():
        if tls_ids is not None and t.getID() not in tls_ids:
            continue
        nodes = {c[0].getEdge().getToNode() for c in t.getConnections()}
        where[t.getID()] = tuple(np.mean([n.getCoord() for n in nodes], axis=0))
    return lines, where


def common_prefix(names: list[str]) -> str:
    """The prefix every TLS id shares, up to its last '_' (intersection_1_1, intersection_1_2 -> 'intersection_')."""
    if len(names) < 2:
        return ""
    first, last = min(names), max(names)
    k = 0
    while k < min(len(first), len(last)) and first[k] == last[k]:
        k += 1
    return first[:first.rfind("_", 0, k) + 1] if "_" in first[:k] else ""


def draw(ax, net_file, values: dict[str, float], label: str, diverging: bool = False, vmax: float | None = None,
         cmap: str | None = None, show_ids: bool = False):
    """The network's roads in grey, each TLS a dot coloured by its value (written beside it); `show_ids`: its TLS id
    above it and the value below, without the prefix all ids share."""
    from matplotlib.collections import LineCollection

    lines, where = network_geometry(net_file, list(values))
    missing = [a for a in values if a not in where]
    if missing:
        raise UsageError(f"traffic light(s) {', '.join(missing[:3])} are not in network '{net_file}'")
    ax.add_collection(LineCollection(lines, colors="0.75", linewidths=1.0, zorder=1))
    ids = list(values)
    xy = np.array([where[a] for a in ids])
    v = np.array([values[a] for a in ids], float)
    finite = v[np.isfinite(v)]
    if diverging:
        lim = vmax or max(float(np.abs(finite).max()) if len(finite) else 0.0, 1e-9)
        sc = ax.scatter(xy[:, 0], xy[:, 1], c=v, cmap=cmap or "RdBu_r", vmin=-lim, vmax=lim, s=160, edgecolors="k",
                        zorder=3)
    else:
        sc = ax.scatter(xy[:, 0], xy[:, 1], c=v, cmap=cmap or "viridis", vmin=0, vmax=vmax or None, s=160,
                        edgecolors="k", zorder=3)
    prefix = common_prefix(ids) if show_ids else ""
    for (x, y), val, a in zip(xy, v, ids, strict=True):
        if np.isfinite(val):
            ax.annotate(f"{val:.1f}", (x, y), textcoords="offset points", xytext=(0, -15 if show_ids else 10),
                        ha="center", fontsize=7)
        if show_ids:
            ax.annotate(a[len(prefix):], (x, y), textcoords="offset points", xytext=(0, 9), ha="center", fontsize=7)
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.figure.colorbar(sc, ax=ax, label=label, shrink=0.8)
    return sc


def read_eval(path: str | Path, field: str = "mean_queue") -> tuple[dict[str, float], Path, dict]:
    path = Path(path)
    if not path.is_file():
        raise UsageError(f"evaluation file '{path}' does not exist")
    try:
        m = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise UsageError(f"'{path}' is not JSON: {exc}") from exc
    if "per_intersection" not in m:
        raise UsageError(f"'{path}' has no per-intersection values (written by an older tsc_goda?): evaluate again "
                         "with `python -m tsc_goda.evaluate --json`")
    if field not in FIELDS:
        raise UsageError(f"unknown field '{field}'; valid: {', '.join(FIELDS)}")
    return {a: float(v[field]) for a, v in m["per_intersection"].items()}, net_file_of(m), m


def net_file_of(metrics: dict) -> Path:
    """The SUMO network an evaluation ran on, from the env settings its JSON records."""
    from tsc_goda import scenarios

    env = metrics.get("env") or {}
    return scenarios.resolve(env.get("scenario"), env.get("net_file"), env.get("route_file"),
                             env.get("scenario_dir"), env.get("sumocfg"), begin=env.get("begin") or 0).net_file


def _label(m: dict, path: Path) -> str:
    c = m.get("controller") or {}
    return c.get("controller") or Path(c.get("policy", str(path))).parent.name or path.stem


def make_map(eval_json, out, versus=None, field: str = "mean_queue", title: str | None = None) -> Path:
    """Write the map of `eval_json` (or its difference from `versus`) to `out` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    values, net_file, m = read_eval(eval_json, field)
    name = _label(m, Path(eval_json))
    if versus is not None:
        other, other_net, m2 = read_eval(versus, field)
        if set(other) != set(values):
            raise UsageError(f"'{eval_json}' and '{versus}' cover different intersections: compare evaluations of "
                             "one network")
        values = {a: values[a] - other[a] for a in values}
        label = f"{FIELDS[field]}: {name} - {_label(m2, Path(versus))}"
    else:
        label = f"{FIELDS[field]}: {name}"
    fig, ax = plt.subplots(figsize=(6.5, 5))
    draw(ax, net_file, values, FIELDS[field], diverging=versus is not None or field == "return")
    ax.set_title(title or f"{Path(net_file).name.split('.')[0]} — {label}", fontsize=9)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main(argv=None) -> int:
    p = cli.parser("python -m tsc_goda.netmap", __doc__.splitlines()[0])
    p.add_argument("evaluation", help="metrics JSON from `python -m tsc_goda.evaluate --json`")
    p.add_argument("--versus", default=None, help="a second evaluation of the same network: draw the difference")
    p.add_argument("--field", default="mean_queue", help=", ".join(FIELDS))
    p.add_argument("--out", required=True, help="PNG file")
    args = p.parse_args(argv)
    out = make_map(args.evaluation, args.out, args.versus, args.field)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))
