"""Loads the tunables in config/*.yaml (the single place they live); nodes load the same files as ROS params."""
from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any, Dict, Optional

import yaml

from . import paths
from .errors import InputError

CONFIG_DIR = Path(os.environ.get("INGRESS_CONFIG_DIR", paths.data("config")))
_cache: Dict[str, Dict[str, Any]] = {}


class _StrictLoader(yaml.SafeLoader):
    """YAML where only true / false are booleans (YAML 1.1 also reads yes, no, on, off, y, n as booleans)."""


_StrictLoader.yaml_implicit_resolvers = {k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
                                         for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_StrictLoader.add_implicit_resolver("tag:yaml.org,2002:bool", __import__("re").compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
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


def load(name: str, overrides: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """config/<name>.yaml as a dict (a fresh copy), with `overrides` merged in recursively. Every key whose value in
    the file is a boolean must stay a boolean (strict_bool); a bare yes / no / on / off in the file is an error."""
    if name not in _cache:
        with open(CONFIG_DIR / f"{name}.yaml") as f:
            raw = yaml.load(f, Loader=_StrictLoader) or {}
        _check_loose(raw, name)
        _cache[name] = raw
    cfg = copy.deepcopy(_cache[name])
    if overrides:
        _merge(cfg, overrides)
        _check_bools(cfg, _cache[name], name)
    return cfg


def _check_loose(d: Dict[str, Any], path: str) -> None:
    for k, v in d.items():
        if isinstance(v, dict):
            _check_loose(v, f"{path}/{k}")
        elif isinstance(v, str) and v.lower() in _LOOSE:
            raise InputError(f"config {path}/{k} is {v!r}: write true or false (a mapping value cannot be the word yes, no, on or off)")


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
