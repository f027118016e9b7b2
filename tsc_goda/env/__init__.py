"""SUMO traffic-signal environment (PettingZoo ParallelEnv)."""

from tsc_goda.env.gym_env import ENV_ID, TrafficSignalGymEnv, register
from tsc_goda.env.network import MOVEMENTS, PHASE_SETS
from tsc_goda.env.observations import OBSERVATIONS, REWARDS
from tsc_goda.env.tsc_env import TrafficSignalEnv, parallel_env

register()  # gymnasium.make("tsc_goda/TrafficSignal-v0", scenario=...)

__all__ = ["ENV_ID", "MOVEMENTS", "OBSERVATIONS", "PHASE_SETS", "REWARDS", "TrafficSignalEnv", "TrafficSignalGymEnv",
           "parallel_env"]
