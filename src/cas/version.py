"""The package version, from the installed distribution's metadata.

Why a module of its own: submodules that record the version (evaluation runs, training manifests)
used to `import cas` from inside the package; this one imports nothing of CAS.
"""

from __future__ import annotations

from importlib import metadata

try:
    __version__ = metadata.version("cas")
except metadata.PackageNotFoundError:  # run from a source tree that was never installed
    __version__ = "0+unknown"
