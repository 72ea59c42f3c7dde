"""Typed, range-checked loading of TOML tables into frozen dataclasses."""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

T = TypeVar("T")


class ConfigError(ValueError):
    """A config file holds a key or value that is not allowed; the message names both."""


def num(default: float | None = None, lo: float = -math.inf, hi: float = math.inf, **kw: Any):
    """A numeric field with an inclusive range [lo, hi]."""
    meta = {"range": (lo, hi)}
    if default is None:
        return dataclasses.field(metadata=meta, **kw)
    return dataclasses.field(default=default, metadata=meta, **kw)


def choice(default: str, *options: str):
    """A string field restricted to ``options`` (empty: any non-empty string)."""
    return dataclasses.field(default=default, metadata={"choices": options})


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _describe(f: dataclasses.Field, tp: Any) -> str:
    lo, hi = f.metadata.get("range", (-math.inf, math.inf))
    kind = "an integer" if tp is int else "a number"
    if math.isinf(lo) and math.isinf(hi):
        return kind
    if math.isinf(hi):
        return f"{kind} >= {lo:g}"
    if math.isinf(lo):
        return f"{kind} <= {hi:g}"
    return f"{kind} in [{lo:g}, {hi:g}]"


def from_table(cls: type[T], table: Any, source: str | Path, prefix: str = "") -> T:
    """Build ``cls`` from a TOML table, refusing unknown keys, wrong types and bad ranges.

    ``source`` is the file named in errors; ``prefix`` the dotted key path of ``table``.
    """
    where = prefix.rstrip(".") or "(top level)"
    if not isinstance(table, dict):
        raise ConfigError(f"{source}: key '{where}' must be a table, got {table!r}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    unknown = sorted(set(table) - set(fields))
    if unknown:
        raise ConfigError(
            f"{source}: unknown key '{prefix}{unknown[0]}'; allowed keys in '{where}': "
            + ", ".join(sorted(fields))
        )
    values: dict[str, Any] = {}
    for name, f in fields.items():
        key = f"{prefix}{name}"
        tp = hints[name]
        if name not in table:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise ConfigError(f"{source}: missing key '{key}' ({_describe(f, tp)})")
            continue
        values[name] = _convert(f, tp, table[name], source, key)
    return cls(**values)


def _convert(f: dataclasses.Field, tp: Any, raw: Any, source: str | Path, key: str) -> Any:
    origin = typing.get_origin(tp)
    if dataclasses.is_dataclass(tp):
        return from_table(tp, raw, source, key + ".")
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(raw, list):
            raise ConfigError(f"{source}: key '{key}' must be an array, got {raw!r}")
        if args[-1] is Ellipsis:
            items = [args[0]] * len(raw)
        else:
            items = list(args)
            if len(raw) != len(items):
                raise ConfigError(
                    f"{source}: key '{key}' must be an array of {len(items)} values, got {raw!r}"
                )
        return tuple(
            _convert(f, item, r, source, f"{key}[{i}]")
            for i, (item, r) in enumerate(zip(items, raw, strict=True))
        )
    if origin in (types.UnionType, typing.Union):
        # only `X | None` is used: None is spelt by leaving the key out
        tp = next(a for a in typing.get_args(tp) if a is not type(None))
    if tp is bool:
        if not isinstance(raw, bool):
            raise ConfigError(f"{source}: key '{key}' must be true or false, got {raw!r}")
        return raw
    if tp is str:
        options = f.metadata.get("choices", ())
        if not isinstance(raw, str) or not raw or (options and raw not in options):
            allowed = f"one of {', '.join(options)}" if options else "a non-empty string"
            raise ConfigError(f"{source}: key '{key}' must be {allowed}, got {raw!r}")
        return raw
    if tp in (int, float):
        ok = isinstance(raw, int | float) and not isinstance(raw, bool)
        if tp is int:
            ok = ok and isinstance(raw, int)
        if not ok or not math.isfinite(raw):
            raise ConfigError(f"{source}: key '{key}' must be {_describe(f, tp)}, got {raw!r}")
        lo, hi = f.metadata.get("range", (-math.inf, math.inf))
        if not lo <= raw <= hi:
            raise ConfigError(f"{source}: key '{key}' must be {_describe(f, tp)}, got {raw!r}")
        return tp(raw)
    raise TypeError(f"unsupported config field type {_type_name(tp)} for {key}")
