"""Imports pybullet without its "pybullet build time" banner on stdout (it would pollute CLI and node output)."""
import ctypes
import os
import sys


def _quiet_import():
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        import pybullet
        import pybullet_data
    finally:
        ctypes.CDLL(None).fflush(None)  # the banner sits in C's stdio buffer until flushed
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)
    return pybullet, pybullet_data


pb, pybullet_data = _quiet_import()
