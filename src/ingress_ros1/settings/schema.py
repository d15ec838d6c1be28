"""Checks a loaded YAML mapping against a settings dataclass: every key present, none unknown, every value of its
field's type. Errors are ConfigError (an InputError) naming the file, the key and, for a wrong type, the value."""
from __future__ import annotations

import dataclasses
import difflib
import typing
from typing import Any, Dict, Mapping, Optional, Tuple

from ..errors import InputError


class ConfigError(InputError):
    """A config file or a parameter that overrides it does not match its settings dataclass."""


_NAMES = {bool: "true or false", int: "an integer", float: "a number", str: "a string"}


def build(cls: type, data: Any, where: str, key: str = "") -> Any:
    """`data` (a whole mapping) as an instance of dataclass `cls`; `where` names the file in errors."""
    return _value(cls, data, where, key)


def check_partial(cls: type, data: Any, where: str, key: str = "", extra: Optional[Mapping[str, Any]] = None) -> None:
    """`data` overrides part of a mapping of `cls`: its keys must be fields (or names in `extra`, key -> type) and
    their values of the field's type; keys it leaves out keep the file's value."""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{where}: {key or 'the parameters'} must be a mapping, got {data!r}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    for k, v in data.items():
        name = f"{key}/{k}" if key else str(k)
        if k in fields:
            tp = hints[k]
            if dataclasses.is_dataclass(tp):
                check_partial(tp, v, where, name)
            else:
                _value(tp, v, where, name)
        elif extra and k in extra:
            _value(extra[k], v, where, name)
        else:
            raise _unknown(where, name, list(fields) + list(extra or ()))


def _value(tp: Any, v: Any, where: str, key: str) -> Any:
    if dataclasses.is_dataclass(tp):
        return _dataclass(tp, v, where, key)
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if tp is Any:
        return v
    if tp is type(None):
        if v is not None:
            raise _wrong(where, key, "null", v)
        return None
    if origin is typing.Union:
        for alt in args:
            try:
                return _value(alt, v, where, key)
            except ConfigError:
                pass
        raise _wrong(where, key, " or ".join(_describe(a) for a in args), v)
    if origin is tuple:
        if not isinstance(v, (list, tuple)):
            raise _wrong(where, key, _describe(tp), v)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_value(args[0], x, where, f"{key}[{i}]") for i, x in enumerate(v))
        if len(v) != len(args):
            raise _wrong(where, key, _describe(tp), v)
        return tuple(_value(a, x, where, f"{key}[{i}]") for i, (a, x) in enumerate(zip(args, v)))
    if origin is dict:
        if not isinstance(v, Mapping):
            raise _wrong(where, key, "a mapping", v)
        return {str(k): _value(args[1], x, where, f"{key}/{k}") for k, x in v.items()}
    if tp is float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise _wrong(where, key, _describe(tp), v)
        return float(v)
    if tp in (bool, int, str):
        if not isinstance(v, tp) or (tp is int and isinstance(v, bool)):
            raise _wrong(where, key, _describe(tp), v)
        return v
    raise TypeError(f"settings type {tp!r} of {key} is not supported")


def _dataclass(cls: type, v: Any, where: str, key: str) -> Any:
    if not isinstance(v, Mapping):
        raise _wrong(where, key or "the file", "a mapping", v)
    fields = [f.name for f in dataclasses.fields(cls)]
    for k in v:
        if k not in fields:
            raise _unknown(where, _join(key, k), fields)
    missing = [f.name for f in dataclasses.fields(cls) if f.name not in v and f.default is dataclasses.MISSING]
    if missing:
        raise ConfigError(f"{where}: missing key {', '.join(_join(key, k) for k in missing)}")
    hints = typing.get_type_hints(cls)
    return cls(**{k: _value(hints[k], v[k], where, _join(key, k)) for k in fields if k in v})


def _join(key: str, k: Any) -> str:
    return f"{key}/{k}" if key else str(k)


def _describe(tp: Any) -> str:
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return f"a list of {_plural(args[0])}"
        return f"a list of {len(args)} {_plural(args[0])}"
    if origin is dict:
        return "a mapping"
    if dataclasses.is_dataclass(tp):
        return "a mapping"
    return _NAMES.get(tp, str(tp))


def _plural(tp: Any) -> str:
    plural = {bool: "booleans", int: "integers", float: "numbers", str: "strings"}
    return plural.get(tp, _describe(tp).replace("a ", "", 1) + "s")


def _unknown(where: str, key: str, known) -> ConfigError:
    close = difflib.get_close_matches(key.rsplit("/", 1)[-1], list(known), n=1)
    return ConfigError(f"{where}: unknown key {key}" + (f" (did you mean {close[0]}?)" if close else ""))


def _wrong(where: str, key: str, want: str, v: Any) -> ConfigError:
    return ConfigError(f"{where}: {key} must be {want}, got {v!r}")


def fields_of(cls: type) -> Tuple[str, ...]:
    """The key names of dataclass `cls`, in file order."""
    return tuple(f.name for f in dataclasses.fields(cls))


def as_dict(obj: Any) -> Dict[str, Any]:
    """A settings instance back as plain data (tuples as lists), e.g. for code that still takes the dict."""
    def plain(x):
        if isinstance(x, tuple):
            return [plain(y) for y in x]
        if isinstance(x, dict):
            return {k: plain(y) for k, y in x.items()}
        if dataclasses.is_dataclass(x):
            return {f.name: plain(getattr(x, f.name)) for f in dataclasses.fields(x)}
        return x
    return plain(obj)
