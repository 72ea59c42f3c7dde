"""Planner (and suite) specifications on the command line and in the API.

A spec is a name with parameters: ``bezier_like:lam=-0.8``, several parameters joined by
``:`` (``bezier_like:lam=-0.8:margin=0.02``). In a comma list a token that is not a new
name carries on the one before: ``key=value`` adds a parameter, a bare value adds another
value to sweep (``bezier_like:lam=-1,-0.8,-0.5,0,straight`` is five configurations: four
of ``bezier_like`` and ``straight``); several swept parameters give every combination.
"""

from __future__ import annotations

import itertools
import math
import tomllib
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from planners import get_planner, list_planners
from planners.registry import default_params


@dataclass(frozen=True)
class PlannerSpec:
    """A planner name and the parameters it is built with (sorted by key); two specs of
    the same planner with different parameters are different players."""

    name: str
    params: tuple[tuple[str, Any], ...] = ()

    @property
    def kwargs(self) -> dict[str, Any]:
        return dict(self.params)

    @property
    def label(self) -> str:
        return self.name + "".join(f":{k}={_text(v)}" for k, v in self.params)

    def __str__(self) -> str:
        return self.label

    @classmethod
    def parse(cls, text: str) -> PlannerSpec:
        """One spec (no sweep): ``"bezier_like:lam=-0.8"``; ``ValueError`` lists the valid
        planners or parameters."""
        specs = parse_planners(text)
        if len(specs) != 1:
            raise ValueError(f"{text!r} is {len(specs)} planner configurations, not one")
        return specs[0]


def _text(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


def parse_value(text: str) -> Any:
    """A TOML scalar (number, true/false), else the text itself."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def _tokens(text: str | Sequence[str]) -> list[str]:
    parts = [text] if isinstance(text, str) else list(text)
    return [t.strip() for p in parts for t in p.split(",") if t.strip()]


def parse_grid(
    text: str | Sequence[str], names: Sequence[str], what: str
) -> list[tuple[str, list[tuple[str, list[str]]]]]:
    """``[(name, [(key, [value texts])])]`` from a comma list (see the module doc)."""
    out: list[tuple[str, list[tuple[str, list[str]]]]] = []
    for tok in _tokens(text):
        head, *rest = tok.split(":")
        if head in names:
            out.append((head, []))
            items = rest
        else:
            items = [head, *rest]
        for item in items:
            key, sep, value = (s.strip() for s in item.partition("="))
            if not out or (not sep and not out[-1][1]):
                raise ValueError(f"unknown {what} {item!r}; valid names: {', '.join(names)}")
            if not sep:
                out[-1][1][-1][1].append(key)  # another value of the last parameter
            elif not key or not value:
                raise ValueError(f"{what} {out[-1][0]}: {item!r} is not key=value")
            else:
                out[-1][1].append((key, [value]))
    if not out:
        raise ValueError(f"no {what} given; valid names: {', '.join(names)}")
    return out


def expand(
    grid: list[tuple[str, list[tuple[str, list[str]]]]],
    coerce: Callable[[str, str, str], Any],
) -> list[tuple[str, tuple[tuple[str, Any], ...]]]:
    """Every combination of the swept values, in the order given, duplicates dropped."""
    out: list[tuple[str, tuple[tuple[str, Any], ...]]] = []
    for name, items in grid:
        keys = [k for k, _ in items]
        dup = {k for k in keys if keys.count(k) > 1}
        if dup:
            raise ValueError(f"{name}: parameter {sorted(dup)[0]!r} given twice")
        values = [[coerce(name, k, v) for v in vs] for k, vs in items]
        for combo in itertools.product(*values):
            entry = (name, tuple(sorted(zip(keys, combo, strict=True))))
            if entry not in out:
                out.append(entry)
    return out


def coerce_planner_param(name: str, key: str, text: str) -> Any:
    """A parameter value of a planner, typed like its default; ``ValueError`` for an
    unknown parameter lists the valid ones."""
    defaults = default_params(name)
    if key not in defaults:
        raise ValueError(
            f"planner {name}: unknown parameter {key!r}; valid parameters: "
            + ", ".join(sorted(defaults))
        )
    return _typed(f"planner {name}: {key}", defaults[key], parse_value(text), text)


def _typed(where: str, default: Any, value: Any, text: str) -> Any:
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ValueError(f"{where} must be true or false, got {text!r}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int | float) or value != int(value):
            raise ValueError(f"{where} must be a whole number, got {text!r}")
        return int(value)
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, int | float) or math.isnan(value):
            raise ValueError(f"{where} must be a number, got {text!r}")
        return float(value)
    return value


def parse_planners(text: str | Sequence[str]) -> list[PlannerSpec]:
    """Planner configurations from ``--planners`` (see the module doc), each checked by
    building it: an unknown planner or parameter, or a bad value, raises ``ValueError``."""
    specs = [
        PlannerSpec(n, p)
        for n, p in expand(parse_grid(text, list_planners(), "planner"), coerce_planner_param)
    ]
    for spec in specs:
        try:
            get_planner(spec.name, **spec.kwargs)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"planner {spec.label}: {exc}") from None
    return specs
