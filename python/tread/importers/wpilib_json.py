"""WPILib trajectory JSON (``.wpilib.json``, written by PathWeaver and ``TrajectoryUtil``).

A list of states ``{time, velocity, acceleration, pose: {translation: {x, y}, rotation:
{radians}}, curvature}`` in seconds, meters, radians. It is a timed trajectory, not a path, so it
is read into arrays to compare tread's plan with, not converted to a route.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._common import Fields, Samples, parse_json, wrap_angle

_UNITS = {"t": "s", "velocity": "m/s", "acceleration": "m/s^2", "x": "m", "y": "m", "heading": "rad",
          "curvature": "1/m"}


def looks_like(document: Any) -> bool:
    return (isinstance(document, list) and len(document) > 0 and isinstance(document[0], dict)
            and "pose" in document[0] and "time" in document[0])


def read_trajectory_states(text: str, source: str, name: str) -> Samples:
    """The states as float64 columns t, velocity, acceleration, x, y, heading, curvature."""
    return states_from_document(parse_json(text, source), source, name)


def states_from_document(document: Any, source: str, name: str) -> Samples:
    fields = Fields(source)
    states = fields.array(document, "(top level)", min_items=1)
    columns = {k: np.empty(len(states)) for k in _UNITS}
    for i, state in enumerate(states):
        at = [i]
        columns["t"][i] = fields.field_number(state, "time", at)
        columns["velocity"][i] = fields.field_number(state, "velocity", at)
        columns["acceleration"][i] = fields.field_number(state, "acceleration", at)
        columns["curvature"][i] = fields.field_number(state, "curvature", at)
        pose = fields.get(state, "pose", at)
        translation = fields.get(pose, "translation", [*at, "pose"])
        columns["x"][i] = fields.field_number(translation, "x", [*at, "pose", "translation"])
        columns["y"][i] = fields.field_number(translation, "y", [*at, "pose", "translation"])
        rotation = fields.get(pose, "rotation", [*at, "pose"])
        columns["heading"][i] = wrap_angle(fields.field_number(rotation, "radians", [*at, "pose", "rotation"]))
        if i and columns["t"][i] < columns["t"][i - 1]:
            fields.fail([*at, "time"], f"times must not decrease, got {columns['t'][i]} after {columns['t'][i - 1]}")
    return Samples(name, "wpilib-trajectory", columns, dict(_UNITS))
