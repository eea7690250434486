"""Named commands: callbacks by name, run when the core's EventMarkerSchedule reports a marker.

    import tread
    path = tread.Path.quintic([(0, 0, 0), (2, 0, 0)])
    trajectory = tread.Trajectory.generate(path, tread.Constraints(max_velocity=1, max_acceleration=1))
    markers = tread.EventMarkerSchedule([tread.EventMarker("intake", tread.MarkerAnchor.distance, 0.5)], trajectory)
    commands = tread.NamedCommands()
    log = []
    commands.register("intake", lambda: log.append("intake on"))
    commands.run(markers, markers.update(0.6, 0.9))   # each tick, with what the schedule fired
    assert log == ["intake on"]

The schedule (C++) decides what fires and when; this registry only maps names to callables.
"""

from __future__ import annotations

from typing import Callable, Iterable


class NamedCommands:
    """A registry of callbacks by name (PathPlanner's NamedCommands, WPILib's command names)."""

    def __init__(self) -> None:
        self._commands: dict[str, Callable[[], object]] = {}

    def register(self, name: str, command: Callable[[], object]) -> None:
        """Register command under name (replacing any earlier one). Raises TypeError for a
        non-string name or a non-callable command, ValueError for an empty name."""
        if not isinstance(name, str):
            raise TypeError(f"name must be a str, got {type(name).__name__}")
        if not name:
            raise ValueError("name must not be empty")
        if not callable(command):
            raise TypeError(f"command for {name!r} must be callable, got {type(command).__name__}")
        self._commands[name] = command

    def has(self, name: str) -> bool:
        """Whether a command is registered under name."""
        return name in self._commands

    def names(self) -> list[str]:
        """The registered names, sorted."""
        return sorted(self._commands)

    def items(self) -> list[tuple[str, Callable[[], object]]]:
        """(name, command) pairs, sorted by name: what tread.RoutineRunner and tread.run_routine read."""
        return sorted(self._commands.items())

    def run(self, schedule, fired: Iterable[int]) -> list[str]:
        """Run the command of each fired marker of schedule (indices from its update or finish),
        in order; returns the names run. Raises KeyError naming a marker with no command."""
        names = [schedule.name(index) for index in fired]
        missing = [n for n in names if n not in self._commands]
        if missing:
            raise KeyError(f"no command registered for marker(s) {missing}; registered: {self.names()}")
        for name in names:
            self._commands[name]()
        return names
