"""The Python API: the stages as functions, checked by the stages' own parsers."""

import subprocess
import sys

import numpy as np
import pytest

import tsc_goda
from tests.conftest import ROOT
from tsc_goda.errors import UsageError


def test_api_refuses_an_unknown_option_naming_it_and_the_valid_ones():
    with pytest.raises(UsageError, match=r"collect: unknown option 'sampels'; valid: .*\bsamples\b"):
        tsc_goda.collect("single_intersection", "fixed_time", sampels=100)


def test_api_options_go_through_the_stage_parser(tmp_path):
    with pytest.raises(UsageError, match="invalid choice: 'diffusion'"):
        tsc_goda.augment(tmp_path / "dataset.npz", method="diffusion")
    with pytest.raises(UsageError, match="invalid int value: 'many'"):
        tsc_goda.train(tmp_path / "dataset.npz", steps="many")
    with pytest.raises(UsageError, match="neither a controller .* nor a policy file"):
        tsc_goda.evaluate(tmp_path / "missing.pt", scenario="single_intersection")


def test_stage_modules_are_callable_however_imported():
    code = ("import tsc_goda.train, tsc_goda.collect\nfrom tsc_goda import augment, evaluate\nimport tsc_goda\n"
            "assert all(map(callable, (tsc_goda.train, tsc_goda.collect, augment, evaluate)))\n"
            "assert tsc_goda.collect.run and tsc_goda.train.build_parser\n")
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    res = subprocess.run([sys.executable, "-W", "error", "-m", "tsc_goda.collect", "--help"], cwd=ROOT,
                         capture_output=True, text=True)
    assert res.returncode == 0 and "--samples" in res.stdout, res.stderr  # no warning about the module's import


def test_collect_and_load_dataset_round_trip(tmp_path):
    log = tsc_goda.collect("single_intersection", "fixed_time", samples=60, seed=3, quiet=True,
                           controller_params={"steps": [1, 1, 1, 1]}, out=tmp_path / "log")
    assert log == tmp_path / "log" / "dataset.npz"
    for where in (log, log.parent):
        d = tsc_goda.load_dataset(where)
        assert len(d) >= 60 and d.path == log
        assert d.metadata["controller"] == {"controller": "fixed_time", "epsilon": 0.0,
                                            "params": {"steps": [1, 1, 1, 1]}}
        assert d.metadata["episode_seeds"][0] == 3
        assert np.array_equal(d["actions"], d.arrays["actions"])


def test_api_refuses_an_option_that_is_the_functions_own_argument(tmp_path):
    with pytest.raises(UsageError, match="'dataset' is an argument of the function"):
        tsc_goda.train(tmp_path / "a.npz", dataset=str(tmp_path / "b.npz"))
    with pytest.raises(UsageError, match="'controller' is an argument of the function"):
        tsc_goda.evaluate("max_pressure", scenario="single_intersection", controller="random")
