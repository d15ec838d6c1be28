"""Typed settings: every shipped config/*.yaml matches its dataclasses, and a missing or unknown key or a wrong type
(in a file, in an override, in a launch file's parameters) is a ConfigError naming the file, the key and the value."""
import dataclasses
import inspect
import typing
from pathlib import Path

import pytest
import yaml

from ingress_ros1 import config, settings
from ingress_ros1.settings import ConfigError

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = sorted(p.stem for p in (ROOT / "config").glob("*.yaml"))
# node type -> the config file it loads as its private parameters
NODE_CONFIG = {"grounding_server": "grounding", "mico_executor": "mico", "kinect2_sim": "world",
               "dialogue_manager": "dialogue", "echo_bridge": "dialogue"}


def test_every_config_file_has_a_schema():
    assert SHIPPED == sorted(settings.MODULES)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_yaml_builds_its_dataclass_with_the_same_values(name):
    typed = config.settings(name)
    assert isinstance(typed, settings.schema_of(name))
    assert settings.as_dict(typed) == _numbers_as_float(config.load(name), settings.as_dict(typed))


def _numbers_as_float(raw, typed):
    """The file's values with ints where the dataclass holds floats turned to floats (and left-out look settings)."""
    if isinstance(typed, dict):
        return {k: _numbers_as_float(raw.get(k), v) for k, v in typed.items()}
    if isinstance(typed, list):
        return [_numbers_as_float(r, t) for r, t in zip(raw, typed)]
    return float(raw) if isinstance(typed, float) else raw


@pytest.mark.parametrize("name", SHIPPED)
def test_every_setting_says_what_it_means(name):
    """Each field that is not a section has a comment on its line or the line above (meaning and unit)."""
    module = settings.MODULES[name]
    for cls in [c for c in vars(module).values() if dataclasses.is_dataclass(c)]:
        lines = inspect.getsource(cls).splitlines()
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            if dataclasses.is_dataclass(hints[f.name]) or typing.get_origin(hints[f.name]) is dict:
                continue
            i = next(i for i, line in enumerate(lines) if line.startswith(f"    {f.name}: "))
            assert "  # " in lines[i] or lines[i - 1].strip().startswith("#"), f"{cls.__name__}.{f.name}"


def _tmp_config(tmp_path, monkeypatch, name, edit):
    data = yaml.safe_load((ROOT / "config" / f"{name}.yaml").read_text())
    edit(data)
    monkeypatch.setattr(config, "CONFIG_DIR", tmp_path)
    monkeypatch.setattr(config, "_cache", {})
    monkeypatch.setattr(config, "_typed", {})
    (tmp_path / f"{name}.yaml").write_text(yaml.safe_dump(data))


def test_a_missing_key_names_file_and_key(tmp_path, monkeypatch):
    _tmp_config(tmp_path, monkeypatch, "dialogue", lambda d: d["manager"].pop("tick_s"))
    with pytest.raises(ConfigError, match=r"dialogue\.yaml: missing key manager/tick_s"):
        config.load("dialogue")


def test_an_unknown_key_names_file_and_key(tmp_path, monkeypatch):
    _tmp_config(tmp_path, monkeypatch, "mico", lambda d: d["workspace"].update(max_rech=0.7))
    with pytest.raises(ConfigError, match=r"mico\.yaml: unknown key workspace/max_rech \(did you mean max_reach\?\)"):
        config.load("mico")


@pytest.mark.parametrize("name, edit, message", [
    ("world", lambda d: d["camera"].update(width="960"), r"camera/width must be an integer, got '960'"),
    ("world", lambda d: d.update(camera_process=1), r"camera_process must be true or false, got 1"),
    ("mico", lambda d: d.update(home_q=[0.0, 1.0]), r"home_q must be a list of 6 numbers, got \[0.0, 1.0\]"),
    ("grounding", lambda d: d["ros"].update(self_filter_links=[["a"]]), r"ros/self_filter_links\[0\] must be"),
    ("grounding", lambda d: d["questions"].update(describe="pictures"),
     r"questions/describe must be one of beliefs, captions, got .pictures."),
    ("grounding", lambda d: d["questions"].update(sure_share=1.5),
     r"questions/sure_share must be in \(0, 1\], got 1\.5"),
    ("grounding", lambda d: d["questions"].update(maybe_share=0.9),
     r"questions/maybe_share must be in \[0, sure_share\)"),
    ("grounding", lambda d: d["questions"].update(pipeline_hearings=-1), r"questions/pipeline_hearings must be >= 0"),
    ("corpus", lambda d: d["looks"]["varied"].update(shadw=[0, 1]), r"unknown key looks/varied/shadw"),
])
def test_a_wrong_value_names_key_and_value(tmp_path, monkeypatch, name, edit, message):
    _tmp_config(tmp_path, monkeypatch, name, edit)
    with pytest.raises(ConfigError, match=message):
        config.load(name)


def test_overrides_are_checked_like_the_file():
    with pytest.raises(ConfigError, match=r"parameter overrides of config/dialogue\.yaml: unknown key bridge/prot"):
        config.load("dialogue", overrides={"bridge": {"prot": 9000}})
    with pytest.raises(ConfigError, match=r"bridge/port must be an integer, got 'x'"):
        config.load("dialogue", overrides={"bridge": {"port": "x"}})
    with pytest.raises(ConfigError, match=r"unknown key sed \(did you mean seed\?\)"):
        config.load("world", overrides={"sed": 1})
    cfg = config.load("dialogue", overrides={"manager": {"answer_timeout_s": 60}, "bridge": {"port": 18443}})
    assert cfg["manager"]["answer_timeout_s"] == 60 and cfg["bridge"]["port"] == 18443
    assert cfg["manager"]["tick_s"] == config.load("dialogue")["manager"]["tick_s"]  # the rest stays the file's


def test_a_node_parameter_is_accepted_and_typed_but_not_a_setting():
    cfg = config.load("world", overrides={"seed": 3, "with_arm": "false", "camera": {"fx": 500}})
    assert cfg["seed"] == 3 and cfg["with_arm"] is False
    typed = config.settings("world", overrides={"seed": 3, "camera": {"fx": 500}})
    assert typed.camera.fx == 500.0 and not hasattr(typed, "seed")
    with pytest.raises(ConfigError, match=r"seed must be an integer, got 'three'"):
        config.load("world", overrides={"seed": "three"})


def test_an_unknown_config_name_is_an_error():
    with pytest.raises(ConfigError, match="no settings schema"):
        settings.schema_of("nonesuch")


def test_settings_are_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        config.settings("corpus").relations.near_gap_m = 1.0


def _launch_files():
    return sorted([*ROOT.glob("launch/*.launch"), *ROOT.glob("test/ros/*.test"), *ROOT.glob("test/ros/*.launch")])


@pytest.mark.parametrize("path", _launch_files(), ids=lambda p: p.name)
def test_every_launch_file_passes_its_nodes_parameters_that_load(path):
    """roslaunch's own loader (no master) gives each node's private parameters; they must load over its file."""
    pytest.importorskip("roslaunch")
    from roslaunch.config import ROSLaunchConfig
    from roslaunch.xmlloader import XmlLoader
    cfg = ROSLaunchConfig()
    XmlLoader().load(str(path), cfg, argv=[], verbose=False)
    checked = 0
    for node in cfg.nodes:
        if node.type not in NODE_CONFIG:
            continue
        prefix = f"/{node.namespace.strip('/')}/{node.name}/".replace("//", "/")
        params = {}
        for key, p in cfg.params.items():
            if key.startswith(prefix):
                *parents, leaf = key[len(prefix):].split("/")
                d = params
                for k in parents:
                    d = d.setdefault(k, {})
                d[leaf] = p.value
        config.load(NODE_CONFIG[node.type], overrides=params)
        checked += 1
    assert checked, f"{path.name} starts none of {sorted(NODE_CONFIG)}"


def test_a_launch_parameter_with_a_typo_is_refused(tmp_path):
    pytest.importorskip("roslaunch")
    from roslaunch.config import ROSLaunchConfig
    from roslaunch.xmlloader import XmlLoader
    f = tmp_path / "typo.launch"
    f.write_text('<launch><node pkg="ingress_ros1" type="grounding_server" name="g">'
                 '<param name="ros/max_image_age" value="1.0"/></node></launch>')
    cfg = ROSLaunchConfig()
    XmlLoader().load(str(f), cfg, argv=[], verbose=False)
    params = {"ros": {"max_image_age": cfg.params["/g/ros/max_image_age"].value}}
    with pytest.raises(ConfigError, match=r"unknown key ros/max_image_age \(did you mean max_image_age_s\?\)"):
        config.load("grounding", overrides=params)


def test_the_echo_bridge_node_stops_at_start_naming_an_unknown_parameter(tmp_path, monkeypatch):
    """A real roslaunch: a misspelt private parameter stops the node with exit code 2 and the key in its message."""
    import os
    import time
    pytest.importorskip("rospy")
    from ingress_ros1.ros.launcher import Launch
    for k in ("ROS_MASTER_URI", "ROS_IP"):  # Launch points this process at its own roscore: put them back after
        monkeypatch.setenv(k, os.environ.get(k, ""))
    log = tmp_path / "launch.log"
    with Launch("strict_bool_bridge.launch", ["extra_param:=bridge/prot"], log=log):
        end = time.monotonic() + 90
        while time.monotonic() < end and "exit code" not in log.read_text():
            time.sleep(0.5)
    text = log.read_text()
    want = "parameter overrides of config/dialogue.yaml: unknown key bridge/prot (did you mean port?)"
    assert want in text, text[-2000:]
    assert "exit code 2" in text
