import importlib
import sys

import pytest

from tsc_goda import _sumo
from tsc_goda.errors import UsageError


def test_missing_sumo_gives_one_clear_message(monkeypatch, tmp_path):
    monkeypatch.setenv("SUMO_HOME", str(tmp_path / "nowhere"))
    monkeypatch.setitem(sys.modules, "sumo", None)  # `import sumo` fails as if eclipse-sumo were not installed
    with pytest.raises(UsageError, match="pip install eclipse-sumo"):
        _sumo.sumo_home()
    with pytest.raises(UsageError, match="pip install eclipse-sumo"):
        _sumo.sumo_binary("sumo")


def test_sumo_is_not_needed_at_import(monkeypatch, tmp_path):
    monkeypatch.setenv("SUMO_HOME", str(tmp_path / "nowhere"))
    monkeypatch.setitem(sys.modules, "sumo", None)
    for mod in ("tsc_goda.env", "tsc_goda.collect", "tsc_goda.augment", "behavior_policies"):
        importlib.import_module(mod)


def test_sumo_home_from_the_installed_package(monkeypatch):
    monkeypatch.delenv("SUMO_HOME", raising=False)
    home = _sumo.sumo_home()
    assert (home / "bin").is_dir() and _sumo.sumo_binary("netconvert").endswith("netconvert")


def test_the_version_recorded_is_the_simulator_that_ran(monkeypatch):
    # libsumo's wheel is released apart from eclipse-sumo's and can lag it (1.28.0 beside 1.29.0 on PyPI): a log
    # stepped by libsumo must name libsumo's SUMO, the tools (netconvert, `sumo` over TraCI) eclipse-sumo's
    import libsumo

    monkeypatch.setattr(libsumo, "getVersion", lambda: (22, "SUMO 9.8.7"))
    assert _sumo.sumo_version("libsumo") == "9.8.7"
    from importlib.metadata import version

    assert _sumo.sumo_version("traci") == _sumo.sumo_version() == version("eclipse-sumo")
