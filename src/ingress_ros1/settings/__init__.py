"""Typed settings: one frozen dataclass per section of each config/*.yaml (a module per file, the comments give
meaning and unit). config.load() checks every file and override against them; config.settings() returns them."""
from __future__ import annotations

from types import ModuleType
from typing import Any, Dict, Mapping

from . import corpus, dialogue, grounding, mico, record, test_bag, training, words, world
from .schema import ConfigError, as_dict, build, check_partial

MODULES: Dict[str, ModuleType] = {m.__name__.rsplit(".", 1)[-1]: m for m in
                                  (corpus, dialogue, grounding, mico, record, test_bag, training, words, world)}

__all__ = ["ConfigError", "MODULES", "as_dict", "build", "check_partial", "schema_of", "node_params"]


def schema_of(name: str) -> type:
    """The dataclass of config/<name>.yaml as a whole; a file without one is an error, not loaded unchecked."""
    if name not in MODULES:
        raise ConfigError(f"config/{name}.yaml has no settings schema (ingress_ros1/settings/{name}.py)")
    return MODULES[name].SCHEMA


def node_params(name: str) -> Mapping[str, Any]:
    """Private parameters (name -> type) that the node loading config/<name>.yaml takes beside the file's keys."""
    return getattr(MODULES.get(name), "NODE_PARAMS", {})
