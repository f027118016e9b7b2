import numpy as np

from behavior_policies import AdvancedMaxPressure, EpsilonGreedy, FixedTime, MaxPressure, make_controller


def _infos(pressure, running, phase):
    return {"a": {"phase_pressure": np.array(pressure, float), "phase_running_demand": np.array(running, float),
                  "phase": phase}}


def test_fixed_time_cycles_the_four_main_phases():
    ft = FixedTime()
    ft.reset(["a"], 8)
    seq = [ft.act({"a": None}, {})["a"] for _ in range(8)]
    assert seq == [1, 2, 3, 0, 1, 2, 3, 0]
    ft = FixedTime(order=(0, 1), steps=(2, 1))
    ft.reset(["a"], 8)
    assert [ft.act({"a": None}, {})["a"] for _ in range(6)] == [0, 1, 0, 0, 1, 0]


def test_max_pressure_picks_the_largest_phase_pressure():
    mp = MaxPressure()
    mp.reset(["a"], 4)
    assert mp.act({"a": None}, _infos([1, 5, 2, -1], [0] * 4, 0)) == {"a": 1}


def test_advanced_max_pressure_keeps_or_switches():
    amp = AdvancedMaxPressure()
    amp.reset(["a"], 4)
    # current phase 2 has running demand 6 >= max pressure 5: keep
    assert amp.act({"a": None}, _infos([1, 5, 2, 0], [0, 0, 6, 0], 2)) == {"a": 2}
    # demand 4 < 5: switch to the max-pressure phase
    assert amp.act({"a": None}, _infos([1, 5, 2, 0], [0, 0, 4, 0], 2)) == {"a": 1}


def test_epsilon_mixes_random_phases_reproducibly():
    def run(seed):
        c = make_controller("fixed_time", epsilon=0.5, seed=seed)
        assert isinstance(c, EpsilonGreedy)
        c.reset(["a"], 8, seed)
        return [c.act({"a": None}, {})["a"] for _ in range(200)]

    a, b = run(1), run(1)
    assert a == b
    pure = [1, 2, 3, 0] * 50
    changed = np.mean([x != y for x, y in zip(a, pure, strict=True)])
    assert 0.3 < changed < 0.55  # ~ epsilon * 7/8
    assert set(a) - {0, 1, 2, 3}  # random phases reach the 8-phase set
