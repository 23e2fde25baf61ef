"""centric: object-centric robot programming, from Python.

The paper's Listing 4 reads the same as in C++::

    box1 = cell.object("box1")
    box2 = cell.object("box2")
    box1.frame("bottom").move(lin(box2.frame("top")))

Everything but Scene comes from the C++ extension _centric; see docs/python.md.
"""

from ._centric import *  # noqa: F401,F403  (the bound API is the package's API)
from ._centric import __doc__ as _extension_doc  # noqa: F401
from .scene import Recording, RunResult, Scene, read_trace_csv  # noqa: F401

__version__ = "0.1.0"
