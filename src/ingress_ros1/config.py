"""Loads the tunables in config/*.yaml (the single place they live); nodes load the same files as ROS params.

Every file is checked against its dataclasses in ingress_ros1.settings when it is first read, and so is every
override (a node's private ROS parameters): a missing or unknown key, or a value of the wrong type, is a
settings.ConfigError (an InputError) naming the file and the key. load() gives plain dicts; settings() the
dataclasses, for new code."""
from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any, Dict, Mapping, Optional

import yaml

from . import paths, settings as schemas
from .errors import InputError

CONFIG_DIR = Path(os.environ.get("INGRESS_CONFIG_DIR", paths.data("config")))
_cache: Dict[str, Dict[str, Any]] = {}
_typed: Dict[str, Any] = {}


class _StrictLoader(yaml.SafeLoader):
    """YAML where only true / false are booleans (YAML 1.1 also reads yes, no, on, off, y, n as booleans)."""


_StrictLoader.yaml_implicit_resolvers = {k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
                                         for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_StrictLoader.add_implicit_resolver("tag:yaml.org,2002:bool",
                                    __import__("re").compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                    list("tTfF"))
_LOOSE = {"yes", "no", "on", "off", "y", "n"}


def strict_bool(value: Any, name: str) -> bool:
    """A boolean parameter: a bool, or the text true / false (any case, as roslaunch passes args); anything else
    ("no", "off", "1", 1, "") is an InputError naming the parameter, never a guess."""
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.strip().lower() in ("true", "false"):
        return value.strip().lower() == "true"
    raise InputError(f"parameter {name} must be true or false, got {value!r}")


def load(name: str, overrides: Optional[Mapping[str, Any]] = None) -> Dict[str, Any]:
    """config/<name>.yaml as a dict (a fresh copy), with `overrides` merged in recursively. Each override must be a
    key of the file (or a parameter of its node, settings.node_params) with a value of its type; a boolean may be
    given as the text true / false (strict_bool). A bare yes / no / on / off in the file is an error."""
    if name not in _cache:
        path = CONFIG_DIR / f"{name}.yaml"
        with open(path) as f:
            raw = yaml.load(f, Loader=_StrictLoader) or {}
        _check_loose(raw, name)
        _typed[name] = schemas.build(schemas.schema_of(name), raw, _shown(path))
        _cache[name] = raw
    cfg = copy.deepcopy(_cache[name])
    if overrides:
        extra = schemas.node_params(name)
        ov = copy.deepcopy(dict(overrides))
        _check_bools(ov, _cache[name], name)
        for k, tp in extra.items():
            if tp is bool and k in ov:
                ov[k] = strict_bool(ov[k], f"~{k}")
        where = f"parameter overrides of {_shown(CONFIG_DIR / f'{name}.yaml')}"
        schemas.check_partial(schemas.schema_of(name), ov, where, extra=extra)
        _merge(cfg, ov)
    return cfg


def settings(name: str, overrides: Optional[Mapping[str, Any]] = None) -> Any:
    """config/<name>.yaml (with `overrides`, checked as by load) as its settings dataclass, e.g.
    settings("corpus").relations.near_gap_m; a node's own parameters (settings.node_params) are not in it."""
    if not overrides:
        load(name)
        return _typed[name]
    cfg = load(name, overrides)
    for k in schemas.node_params(name):
        cfg.pop(k, None)
    return schemas.build(schemas.schema_of(name), cfg, f"config/{name}.yaml with overrides")


def _shown(path: Path) -> str:
    """A config file's name in messages: config/x.yaml for the package's own, else the full path."""
    try:
        return str(Path(path).resolve().relative_to(Path(paths.data("config")).resolve().parent))
    except ValueError:
        return str(path)


def _check_loose(d: Dict[str, Any], path: str) -> None:
    for k, v in d.items():
        if isinstance(v, dict):
            _check_loose(v, f"{path}/{k}")
        elif isinstance(v, str) and v.lower() in _LOOSE:
            raise InputError(f"config {path}/{k} is {v!r}: write true or false (a mapping value cannot be the word "
                             "yes, no, on or off)")


def _check_bools(cfg: Dict[str, Any], defaults: Dict[str, Any], path: str) -> None:
    """Booleans of the file that an override replaced are parsed strictly, in place."""
    for k, d in defaults.items():
        if k not in cfg:
            continue
        if isinstance(d, bool):
            cfg[k] = strict_bool(cfg[k], f"{path}/{k}")
        elif isinstance(d, dict) and isinstance(cfg[k], dict):
            _check_bools(cfg[k], d, f"{path}/{k}")


def _merge(dst: Dict[str, Any], src: Dict[str, Any]) -> None:
    for k, v in src.items():
        if isinstance(v, dict) and isinstance(dst.get(k), dict):
            _merge(dst[k], v)
        else:
            dst[k] = v
