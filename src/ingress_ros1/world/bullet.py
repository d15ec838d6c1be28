"""pybullet without its "pybullet build time" banner (printed on stderr at import; it clutters CLI and node output)."""
import ctypes
import os
import sys


def _import_quietly():
    sys.stderr.flush()
    saved = os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet
        import pybullet_data
        ctypes.CDLL(None).fflush(None)
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return pybullet, pybullet_data


pb, pybullet_data = _import_quietly()


def connect_direct() -> int:
    """A headless (DIRECT) physics client id."""
    return pb.connect(pb.DIRECT)
