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


def test_a_log_names_traci_where_libsumo_is_missing(monkeypatch):
    # the metadata is written from the probe env, which never starts a simulation: it must still name the module
    # that stepped the episodes (traci, driving eclipse-sumo's `sumo`) and that SUMO's version, not "libsumo" and
    # "unknown"
    from importlib.metadata import version

    from tsc_goda.collect import collect

    monkeypatch.setitem(sys.modules, "libsumo", None)  # `import libsumo` fails as if it were not installed
    arrays, meta = collect(dict(scenario="single_intersection", num_seconds=120),
                           {"controller": "fixed_time", "epsilon": 0.0, "params": {}}, samples=8, seed=0, quiet=True)
    assert len(arrays["actions"]) == 8
    assert meta["backend"] == "traci" and meta["sumo_version"] == version("eclipse-sumo")


def test_the_version_of_a_sumo_home_install_is_what_sumo_prints(monkeypatch):
    # a SUMO built from source and found through SUMO_HOME has no eclipse-sumo wheel metadata: `sumo --version`
    # answers instead; eclipse-sumo's binary must print the version its wheel says
    import importlib.metadata as md

    real = md.version("eclipse-sumo")

    def no_wheel(name):
        raise md.PackageNotFoundError(name)

    monkeypatch.setattr(md, "version", no_wheel)
    assert _sumo.sumo_version("traci") == real
