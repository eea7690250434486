"""tread: motion control for differential-drive robots.

Plan a smooth path and a time-optimal trajectory, track the robot's pose, pursue the path, and
prove it in simulation. The algorithms live in the C++ core (``tread._core``); this package
re-exports them and adds file formats, plots and the ``tread`` command.
"""

from . import _core
from ._core import *  # noqa: F401,F403  (the C++ types and functions, 1:1 with the headers)

from .robot import Robot
from .simulate import SimResult, simulate

__version__: str = _core.__version__

__all__ = [name for name in dir(_core) if not name.startswith("_")] + ["Robot", "SimResult", "simulate",
                                                                        "__version__"]
