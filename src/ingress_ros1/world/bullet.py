"""pybullet without its "pybullet build time" banner on stdout (it would pollute CLI and node output)."""
import contextlib
import ctypes
import os
import sys

import pybullet as pb
import pybullet_data


@contextlib.contextmanager
def _stdout_silenced():
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        ctypes.CDLL(None).fflush(None)  # the banner sits in C's stdio buffer until flushed
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def connect_direct() -> int:
    """A headless (DIRECT) physics client id."""
    with _stdout_silenced():
        return pb.connect(pb.DIRECT)
