"""Where the package's files (config/, models/, urdf/, launch/) are: the source tree when run from it (devel space,
./ingress), else the catkin install space's share/ingress_ros1. INGRESS_ROOT overrides both."""
from __future__ import annotations

import os
from pathlib import Path

_HERE = Path(__file__).resolve()


def _find() -> Path:
    if os.environ.get("INGRESS_ROOT"):
        return Path(os.environ["INGRESS_ROOT"])
    src = _HERE.parents[2]  # <root>/src/ingress_ros1/paths.py
    if (src / "package.xml").is_file():
        return src
    # install space: <prefix>/lib/python3/dist-packages/ingress_ros1/paths.py -> <prefix>/share/ingress_ros1
    for up in _HERE.parents:
        share = up / "share" / "ingress_ros1"
        if (share / "package.xml").is_file():
            return share
    raise RuntimeError(f"cannot find the ingress_ros1 package files from {_HERE}: set INGRESS_ROOT")


ROOT = _find()


def data(*parts: str) -> Path:
    """A file of the package: data('models', 'slstm.pt')."""
    return ROOT.joinpath(*parts)
