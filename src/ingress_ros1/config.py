"""Loads the tunables in config/*.yaml (the single place they live); nodes load the same files as ROS params."""
from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any, Dict, Optional

import yaml

CONFIG_DIR = Path(os.environ.get("INGRESS_CONFIG_DIR", Path(__file__).resolve().parents[2] / "config"))
_cache: Dict[str, Dict[str, Any]] = {}


def load(name: str, overrides: Optional[Dict[str, Any]] = None) -> Dict[str, Any]:
    """config/<name>.yaml as a dict (a fresh copy), with `overrides` merged in recursively."""
    if name not in _cache:
        with open(CONFIG_DIR / f"{name}.yaml") as f:
            _cache[name] = yaml.safe_load(f) or {}
    cfg = copy.deepcopy(_cache[name])
    if overrides:
        _merge(cfg, overrides)
    return cfg


def _merge(dst: Dict[str, Any], src: Dict[str, Any]) -> None:
    for k, v in src.items():
        if isinstance(v, dict) and isinstance(dst.get(k), dict):
            _merge(dst[k], v)
        else:
            dst[k] = v
