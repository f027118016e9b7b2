"""Advanced-CoLight (Zhang et al., "Expression might be enough: representing pressure and demand for reinforcement
learning based traffic signal control", ICML 2022): CoLight's graph attention over each intersection and its nearest
neighbours, fed with the advanced traffic state, trained online by deep Q-learning (`python -m tsc_goda.online`).

- State per intersection: `infos[a]["advanced_state"]` (phase one-hot, efficient pressure and effective running
  vehicles per movement — the `amp` observation's vector), so the controller works under any env observation.
- Neighbours: the intersection itself and its `k - 1` nearest signalised intersections by straight-line distance
  between their positions in the SUMO network (Advanced-XLight's adjacency; weights trained before: nearest along
  the roads, `neighbour_metric = "road"`); ties are broken by TLS id, so the graph does not depend on the order of
  the agents. Works on generated, imported and users' networks alike.
- Network: per-intersection embedding MLP (d -> 32 -> 32), one multi-head attention layer (5 heads of 32) where each
  intersection attends over its neighbourhood, query/key/value through a ReLU and dot products unscaled as in
  Advanced-XLight (weights trained before: linear and scaled, `attention = "scaled"`), a dense layer and a Q head
  over the phase set. A weights file records which it was trained with. Greedy on Q, never
  choosing a phase the env marks unavailable; exploration via the usual `--epsilon` wrapper.

Trained weights for the embedded scenarios ship in `behavior_policies/weights/` (`index.json` maps a scenario to its
file); `--controller-params '{"weights": "PATH"}'` uses another file (e.g. DIR/advanced_colight.pt from
`online --out DIR`).
Weights files hold tensors and plain config only and load with `torch.load(..., weights_only=True)`.
"""

from __future__ import annotations

import heapq
import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

WEIGHTS_DIR = Path(__file__).parent / "weights"
WEIGHTS_FORMAT = 1
TRAIN_HINT = ("train them with `python -m tsc_goda.online --algo advanced_colight --scenario {s} --out DIR` and "
              "pass --controller-params '{{\"weights\": \"DIR/advanced_colight.pt\"}}'")


@dataclass
class ColightConfig:
    obs_dim: int = 32
    n_actions: int = 8
    embed_dim: int = 32
    heads: int = 5
    head_dim: int = 32
    neighbours: int = 5
    """k: the intersection itself and its k-1 nearest neighbours on the road graph (CoLight's TOP_K_ADJACENCY)"""
    feature_scale: float = 0.1
    """counts and pressures are multiplied by this before the embedding (the phase one-hot is not)"""
    n_phase_features: int = 8
    neighbour_metric: str = "euclidean"
    """how the k nearest are found: "euclidean", the straight-line distance between the intersections' positions
    (Advanced-XLight's adjacency, itself included), or "road", the shortest road distance (weights trained before
    this option)"""
    attention: str = "reference"
    """"reference": query, key and value through a ReLU, dot products unscaled (Advanced-XLight's CoLight layer);
    "scaled": linear query/key/value, dot products over sqrt(head_dim) (weights trained before this option)"""


LEGACY_CONFIG = {"neighbour_metric": "road", "attention": "scaled"}
"""what a weights file written before these options was trained with (its config lacks the keys)"""
NEIGHBOUR_METRICS = ("euclidean", "road")
ATTENTIONS = ("reference", "scaled")


# --- neighbour graph from the SUMO network ------------------------------------------------------------------------
def road_distances(net_file: str | Path, tls_ids: list[str]) -> np.ndarray:
    """[N, N] shortest road distance (metres, either direction of travel) between the junctions of the TLSs; inf
    where no road connects them."""
    import sumolib

    net = sumolib.net.readNet(str(net_file), withPrograms=False, withInternal=False)
    adj: dict[str, list[tuple[str, float]]] = {}
    for e in net.getEdges():
        if e.getFunction() == "internal":
            continue
        a, b, w = e.getFromNode().getID(), e.getToNode().getID(), float(e.getLength())
        adj.setdefault(a, []).append((b, w))
        adj.setdefault(b, []).append((a, w))
    tls = {t.getID(): t for t in net.getTrafficLights()}
    nodes_of = []
    for tid in tls_ids:
        nodes = {conn[0].getEdge().getToNode().getID() for conn in tls[tid].getConnections()}
        nodes_of.append(nodes)
    owner = {n: j for j, ns in enumerate(nodes_of) for n in ns}
    dist = np.full((len(tls_ids), len(tls_ids)), np.inf)
    for i, sources in enumerate(nodes_of):
        best: dict[str, float] = {}
        heap = [(0.0, n) for n in sorted(sources)]
        while heap:
            d, n = heapq.heappop(heap)
            if n in best:
                continue
            best[n] = d
            j = owner.get(n)
            if j is not None and d < dist[i, j]:
                dist[i, j] = d
            for m, w in adj.get(n, ()):
                if m not in best:
                    heapq.heappush(heap, (d + w, m))
    return dist


def straight_distances(net_file: str | Path, tls_ids: list[str]) -> np.ndarray:
    """[N, N] straight-line distance (metres) between the TLSs' positions (the mean of the junctions each controls)."""
    from tsc_goda.netmap import network_geometry

    _, where = network_geometry(net_file, tls_ids)
    xy = np.array([where[t] for t in tls_ids], float)
    return np.sqrt(((xy[:, None, :] - xy[None, :, :]) ** 2).sum(-1))


def neighbour_graph(net_file: str | Path, tls_ids: list[str], k: int = 5,
                    metric: str = "euclidean") -> tuple[np.ndarray, np.ndarray]:
    """(index [N, k], mask [N, k]): row i lists i itself, then its nearest TLSs by `metric` (straight-line
    "euclidean" or "road" distance; ties by TLS id); k is capped at N, and slots without a reachable neighbour are
    masked out (pointing at i)."""
    if metric not in NEIGHBOUR_METRICS:
        raise ValueError(f"unknown neighbour metric '{metric}'; valid: {', '.join(NEIGHBOUR_METRICS)}")
    dist = straight_distances(net_file, tls_ids) if metric == "euclidean" else road_distances(net_file, tls_ids)
    n = len(tls_ids)
    k = max(1, min(k, n))
    index = np.zeros((n, k), dtype=np.int64)
    mask = np.zeros((n, k), dtype=bool)
    for i in range(n):
        others = sorted((dist[i, j], tls_ids[j], j) for j in range(n) if j != i and np.isfinite(dist[i, j]))
        row = [i] + [j for _, _, j in others[:k - 1]]
        index[i, :len(row)] = row
        index[i, len(row):] = i
        mask[i, :len(row)] = True
    return index, mask


# --- the network --------------------------------------------------------------------------------------------------
def build_network(cfg: ColightConfig):
    import torch
    from torch import nn

    if cfg.attention not in ATTENTIONS:
        raise ValueError(f"unknown attention '{cfg.attention}'; valid: {', '.join(ATTENTIONS)}")

    class ColightNet(nn.Module):
        """Q values [..., N, n_actions] from states [..., N, d] and a neighbour graph (index, mask) [N, k]."""

        def __init__(self, c: ColightConfig):
            super().__init__()
            self.cfg = c
            self.embed = nn.Sequential(nn.Linear(c.obs_dim, c.embed_dim), nn.ReLU(),
                                       nn.Linear(c.embed_dim, c.embed_dim), nn.ReLU())
            self.query = nn.Linear(c.embed_dim, c.heads * c.head_dim)
            self.key = nn.Linear(c.embed_dim, c.heads * c.head_dim)
            self.value = nn.Linear(c.embed_dim, c.heads * c.head_dim)
            self.out = nn.Sequential(nn.Linear(c.head_dim, c.embed_dim), nn.ReLU())
            self.q_head = nn.Linear(c.embed_dim, c.n_actions)
            scale = torch.full((c.obs_dim,), c.feature_scale)
            scale[:c.n_phase_features] = 1.0
            self.register_buffer("scale", scale, persistent=False)

        def forward(self, obs, index, mask):
            c = self.cfg
            h = self.embed(obs * self.scale)  # [B, N, e]
            shape = h.shape[:-1]
            act = torch.relu if c.attention == "reference" else (lambda x: x)
            q = act(self.query(h)).view(*shape, c.heads, c.head_dim)
            kk = act(self.key(h)).view(*shape, c.heads, c.head_dim)[..., index, :, :]  # [B, N, k, H, dh]
            v = act(self.value(h)).view(*shape, c.heads, c.head_dim)[..., index, :, :]
            logits = torch.einsum("...nhd,...nkhd->...nhk", q, kk)
            if c.attention == "scaled":
                logits = logits / c.head_dim ** 0.5
            logits = logits.masked_fill(~mask[:, None, :], float("-inf"))
            att = torch.softmax(logits, dim=-1)
            ctx = torch.einsum("...nhk,...nkhd->...nhd", att, v).mean(dim=-2)  # heads averaged, as in CoLight
            return self.q_head(self.out(ctx))

    return ColightNet(cfg)


# --- weights files ------------------------------------------------------------------------------------------------
def save_weights(path: str | Path, net, cfg: ColightConfig, meta: dict) -> None:
    from tsc_goda.data import atomic_torch_save

    payload = {"format": WEIGHTS_FORMAT, "algo": "advanced_colight", "config": asdict(cfg),
               "state_dict": {k: v.detach().clone() for k, v in net.state_dict().items()}, **meta}
    atomic_torch_save(Path(path), payload)


def read_weights(path: str | Path) -> dict:
    from tsc_goda.data import safe_torch_load
    from tsc_goda.errors import UsageError

    path = Path(path)
    payload = safe_torch_load(path, "Advanced-CoLight weights")
    if not isinstance(payload, dict) or payload.get("algo") != "advanced_colight":
        raise UsageError(f"'{path}' is not an Advanced-CoLight weights file")
    if payload.get("format") != WEIGHTS_FORMAT:
        raise UsageError(f"Advanced-CoLight weights '{path}' have format {payload.get('format')}; this version reads "
                         f"format {WEIGHTS_FORMAT}: train them again with `python -m tsc_goda.online`")
    return payload


def shipped_weights(scenario: str) -> Path | None:
    """The shipped weights file for an embedded scenario, or None."""
    index = WEIGHTS_DIR / "index.json"
    if not index.is_file():
        return None
    entry = json.loads(index.read_text()).get(scenario)
    return None if entry is None else WEIGHTS_DIR / entry["file"]


def resolve_weights(scenario: str, weights: str | None) -> Path:
    """The weights file to use for `scenario`: the given one, else the shipped one; a UsageError naming the
    scenario and how to train one when there is none."""
    from tsc_goda.errors import UsageError

    if weights:
        path = Path(weights)
        if not path.is_file():
            raise UsageError(f"Advanced-CoLight weights '{weights}' do not exist")
        return path
    path = shipped_weights(scenario)
    if path is None or not path.is_file():
        raise UsageError(f"no trained Advanced-CoLight weights for scenario '{scenario}' in {WEIGHTS_DIR}; "
                         + TRAIN_HINT.format(s=scenario))
    return path


class AdvancedCoLight:
    name = "advanced_colight"

    def __init__(self, weights: str | None = None):
        if weights is not None and not isinstance(weights, str):
            raise ValueError(f"weights must be a file path; got {weights!r}")
        self.weights = weights
        self.net, self.cfg = None, None
        self.index = self.mask = None
        self.agents: list[str] = []
        self.source = weights or ""

    @classmethod
    def from_payload(cls, payload: dict):
        cfg = ColightConfig(**{**LEGACY_CONFIG, **payload["config"]})
        net = build_network(cfg)
        net.load_state_dict(payload["state_dict"])
        net.eval()
        ctrl = cls()
        ctrl.net, ctrl.cfg = net, cfg
        return ctrl

    def bind(self, env) -> None:
        """Load the weights for the env's scenario (unless a network was given), check that they fit it, and read
        the neighbour graph from the env's SUMO network."""
        import torch

        from tsc_goda.errors import UsageError

        scenario = env.scenario.name
        feats = [f["name"] for f in env._amp.feature_spec(env.maps[0], env.delta_time)]
        if self.net is None:
            path = resolve_weights(scenario, self.weights)
            payload = read_weights(path)
            problems = []
            if payload.get("tls_ids") != list(env.possible_agents):
                problems.append(f"{len(payload.get('tls_ids') or [])} intersections "
                                f"({', '.join((payload.get('tls_ids') or [])[:3])}...) vs this network's "
                                f"{len(env.possible_agents)}")
            if payload.get("feature_names") != feats:
                problems.append("another state layout")
            if payload.get("phases") != env.phase_names:
                problems.append(f"phases {payload.get('phases')} vs {env.phase_names}")
            for key, val in (("delta_time", env.delta_time), ("yellow_time", env.yellow_time)):
                if key in payload and payload[key] != val:
                    problems.append(f"{key} {payload[key]} vs {val}")
            if problems:
                raise UsageError(f"Advanced-CoLight weights '{path}' (trained on '{payload.get('scenario')}') do "
                                 f"not fit scenario '{scenario}': {'; '.join(problems)}; "
                                 + TRAIN_HINT.format(s=scenario))
            loaded = self.from_payload(payload)
            self.net, self.cfg, self.source = loaded.net, loaded.cfg, str(path)
        index, mask = neighbour_graph(env.scenario.net_file, list(env.possible_agents), self.cfg.neighbours,
                                      self.cfg.neighbour_metric)
        self.index, self.mask = torch.as_tensor(index), torch.as_tensor(mask)
        self.agents = list(env.possible_agents)

    def reset(self, agents, n_phases, seed=None):
        if self.net is None and agents:
            raise RuntimeError("AdvancedCoLight needs bind(env) before the first episode")

    def q_values(self, infos: dict):
        import torch

        state = np.stack([infos[a]["advanced_state"] for a in self.agents]).astype(np.float32)
        with torch.no_grad():
            return self.net(torch.as_tensor(state), self.index, self.mask).numpy()

    def act(self, observations, infos):
        q = self.q_values(infos)
        actions = {}
        for i, a in enumerate(self.agents):
            if a not in observations:
                continue
            mask = infos[a].get("action_mask")
            qa = q[i] if mask is None else np.where(mask, q[i], -np.inf)
            actions[a] = int(np.argmax(qa))
        return actions

    def params(self):
        c = self.cfg or ColightConfig()
        where = "by straight-line distance" if c.neighbour_metric == "euclidean" else "on the road graph"
        how = "ReLU q/k/v, unscaled" if c.attention == "reference" else "linear q/k/v, scaled"
        return {"weights": self.source, "network": f"embedding 32-32, attention 5 heads x 32 over the 5 nearest "
                f"intersections {where} ({how}), Q head", "state": "advanced_state (phase, efficient pressure, "
                "effective running vehicles per movement)"}
