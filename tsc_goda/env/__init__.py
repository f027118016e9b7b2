"""SUMO traffic-signal environment (PettingZoo ParallelEnv)."""

from tsc_goda.env.network import MOVEMENTS, PHASE_SETS
from tsc_goda.env.observations import OBSERVATIONS, REWARDS
from tsc_goda.env.tsc_env import TrafficSignalEnv, parallel_env

__all__ = ["MOVEMENTS", "OBSERVATIONS", "PHASE_SETS", "REWARDS", "TrafficSignalEnv", "parallel_env"]
