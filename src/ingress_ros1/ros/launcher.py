"""Starts a roslaunch (with its own roscore on a free port) as a child process, for CLI tools like `ingress demo`."""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import time
from pathlib import Path
from typing import Dict, List, Optional


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Launch:
    """`with Launch("sim.launch", ["seed:=3"]) as env:` runs the launch file; env holds ROS_MASTER_URI for clients."""

    def __init__(self, launch_file: str, args: Optional[List[str]] = None, log: Optional[Path] = None):
        self.launch_file, self.args, self.log = launch_file, args or [], log
        self.proc: Optional[subprocess.Popen] = None
        self.env: Dict[str, str] = {}

    def __enter__(self) -> Dict[str, str]:
        port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1")
        out = open(self.log, "w") if self.log else subprocess.DEVNULL
        self.proc = subprocess.Popen(["roslaunch", "--port", str(port), "ingress_ros1", self.launch_file, *self.args],
                                     env=self.env, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        os.environ["ROS_MASTER_URI"] = self.env["ROS_MASTER_URI"]
        os.environ["ROS_IP"] = "127.0.0.1"
        self._wait_for_master(30.0)
        return self.env

    def _wait_for_master(self, timeout: float) -> None:
        import rosgraph
        t0 = time.time()
        while time.time() - t0 < timeout:
            if self.proc.poll() is not None:
                raise RuntimeError(f"roslaunch {self.launch_file} exited early (see {self.log})")
            if rosgraph.is_master_online():
                return
            time.sleep(0.2)
        raise RuntimeError(f"roscore did not come up within {timeout:.0f} s")

    def __exit__(self, *exc) -> None:
        if self.proc and self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(15)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
