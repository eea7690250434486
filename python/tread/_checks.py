"""Argument checks shared by tread's Python helpers (exports, simulation, file loading).

Each raises TypeError for a value of the wrong type and ValueError for a value out of range, with
the argument's name, the value and the rule in the message, as the C++ core does.
"""

from __future__ import annotations

import json
import math
import numbers
from typing import Any

#: Ticks one tread.simulate run may take (as the core's run_closed_loop): 83 minutes at 100 Hz;
#: the telemetry of so many ticks is several hundred MB.
MAX_STEPS = 500_000
#: Rows one text export may hold (to_csv, to_json, to_wpilib_json): about 150 MB of CSV.
MAX_EXPORT_SAMPLES = 500_000
#: Deepest nesting a JSON file may have (route, robot and importer files have fewer than 10 levels).
MAX_JSON_DEPTH = 64
#: Integers in JSON files longer than this many digits are read as floats (and so are finite or inf).
_MAX_INT_DIGITS = 18


def describe(value: Any) -> str:
    """repr(value), cut to 80 characters, with its type."""
    text = repr(value)
    if len(text) > 80:
        text = text[:77] + "..."
    return f"{text} ({type(value).__name__})"


def number(name: str, value: Any, minimum: float | None = None, maximum: float | None = None,
           *, positive: bool = False) -> float:
    """value as a finite float in [minimum, maximum] (and > 0 with positive).

    TypeError unless value is a real number (bool is refused); ValueError if it is not finite,
    too large for a float, or out of range.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {describe(value)}")
    try:
        x = float(value)
    except OverflowError:
        raise ValueError(f"{name} must be finite, got an integer too large for a float") from None
    low = "(0" if positive and (minimum is None or minimum <= 0) else f"[{minimum if minimum is not None else '-inf'}"
    if minimum is None and maximum is None:
        rule = "finite and > 0" if positive else "finite"
    else:
        rule = f"finite and in {low}, {maximum if maximum is not None else 'inf'}]"
    if (not math.isfinite(x) or (positive and not x > 0) or (minimum is not None and x < minimum)
            or (maximum is not None and x > maximum)):
        raise ValueError(f"{name} must be {rule}, got {x!r}")
    return x


def step_count(name: str, step: float, span: float, limit: int, span_name: str) -> int:
    """The number of steps of length step in span; ValueError naming name if it exceeds limit."""
    ratio = span / step if span > 0 else 0.0  # may be inf for a denormal step
    if not ratio <= limit:
        raise ValueError(f"{name} must be at least ({span_name}) / {limit} = {span / limit:.3g}, got {step!r} "
                         f"({ratio:.3g} samples; the limit is {limit})")
    return math.ceil(ratio - 1e-9)


def json_depth(document: Any) -> int:
    """Nesting depth of a decoded JSON document (0 for a scalar), without recursion."""
    deepest = 0
    stack = [(document, 1)]
    while stack:
        item, depth = stack.pop()
        if isinstance(item, (dict, list)):
            deepest = max(deepest, depth)
            children = item.values() if isinstance(item, dict) else item
            stack.extend((child, depth + 1) for child in children if isinstance(child, (dict, list)))
    return deepest


def _parse_int(text: str):
    # A 400-digit integer is a number no robot uses; as a float it is inf, which the field checks
    # reject by name (int() would raise "Exceeds the limit (4300 digits)" or overflow later).
    return int(text) if len(text.lstrip("-")) <= _MAX_INT_DIGITS else float(text)


def loads_json(text: str, where: str) -> Any:
    """json.loads with bounded nesting and long integers read as floats.

    Raises ValueError naming where for nesting deeper than MAX_JSON_DEPTH; json.JSONDecodeError
    (a ValueError) for bad syntax.
    """
    try:
        document = json.loads(text, parse_int=_parse_int)
    except RecursionError:
        raise ValueError(f"{where}: JSON nested too deeply (more than {MAX_JSON_DEPTH} levels)") from None
    if json_depth(document) > MAX_JSON_DEPTH:
        raise ValueError(f"{where}: JSON nested too deeply (more than {MAX_JSON_DEPTH} levels)")
    return document
