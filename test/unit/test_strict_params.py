"""Strict booleans: a boolean parameter or YAML value is true or false, anything else is an error that names it;
the bridge's verification switch is off only for `true`."""
import dataclasses
import types
from typing import Tuple

import pytest

from ingress_ros1 import config, settings
from ingress_ros1.errors import InputError


@pytest.mark.parametrize("value, out",
                         [(True, True), (False, False), ("true", True), ("False", False), (" TRUE ", True)])
def test_true_and_false_are_booleans(value, out):
    assert config.strict_bool(value, "x") is out


@pytest.mark.parametrize("value", ["no", "off", "on", "yes", "1", "0", 1, 0, "", None, "tru", 0.0])
def test_anything_else_is_an_error_naming_the_parameter(value):
    with pytest.raises(InputError, match="insecure_no_verify"):
        config.strict_bool(value, "bridge/insecure_no_verify")


@pytest.mark.parametrize("value", ["no", "off", "1", 1])
def test_an_override_of_a_yaml_boolean_is_checked_at_load(value):
    with pytest.raises(InputError, match="dialogue/bridge/insecure_no_verify"):
        config.load("dialogue", overrides={"bridge": {"insecure_no_verify": value}})


def test_only_true_disables_verification():
    assert config.load("dialogue")["bridge"]["insecure_no_verify"] is False  # the default is safe
    assert config.load("dialogue",
                       overrides={"bridge": {"insecure_no_verify": "true"}})["bridge"]["insecure_no_verify"] is True
    assert config.load("dialogue",
                       overrides={"bridge": {"insecure_no_verify": "false"}})["bridge"]["insecure_no_verify"] is False


def test_yaml_reads_only_true_and_false_as_booleans(tmp_path, monkeypatch):
    (tmp_path / "x.yaml").write_text("a: true\nb: False\nwords: [on, off, no]\n")
    (tmp_path / "bad.yaml").write_text("sub:\n  flag: no   # meant false\n")
    monkeypatch.setattr(config, "CONFIG_DIR", tmp_path)
    monkeypatch.setattr(config, "_cache", {})

    @dataclasses.dataclass(frozen=True)
    class X:
        a: bool
        b: bool
        words: Tuple[str, ...]
    monkeypatch.setitem(settings.MODULES, "x", types.SimpleNamespace(SCHEMA=X))
    assert config.load("x") == {"a": True, "b": False, "words": ["on", "off", "no"]}
    with pytest.raises(InputError, match="bad/sub/flag"):
        config.load("bad")


@pytest.mark.parametrize("name", ["corpus", "dialogue", "grounding", "mico", "record", "test_bag", "training", "world"])
def test_every_shipped_config_loads_strictly(name):
    assert isinstance(config.load(name), dict)


@pytest.mark.parametrize("value", ["no", "off", "1"])
def test_the_echo_bridge_node_stops_at_start_naming_a_loose_boolean(tmp_path, monkeypatch, value):
    import os
    import time
    from ingress_ros1.ros.launcher import Launch
    for k in ("ROS_MASTER_URI", "ROS_IP"):  # Launch points this process at its own roscore: put them back after
        monkeypatch.setenv(k, os.environ.get(k, ""))
    log = tmp_path / "launch.log"
    with Launch("strict_bool_bridge.launch", [f"insecure_no_verify:={value}"], log=log):
        end = time.monotonic() + 90
        while time.monotonic() < end and "exit code" not in log.read_text():
            time.sleep(0.5)
    text = log.read_text()
    assert "parameter dialogue/bridge/insecure_no_verify must be true or false" in text, text[-2000:]
    assert "exit code 2" in text
    assert "VERIFICATION IS OFF" not in text
