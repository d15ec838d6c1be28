"""Runs every rostest launch file in test/ros/ with the real rostest (its own roscore), one after another."""
import os
import re
import subprocess
from pathlib import Path

import pytest

ROS_TESTS = sorted((Path(__file__).parent / "ros").glob("*.test"))


@pytest.mark.parametrize("launch", ROS_TESTS, ids=[p.stem for p in ROS_TESTS])
def test_rostest(launch, tmp_path):
    env = dict(os.environ, ROS_HOME=str(tmp_path), ROS_LOG_DIR=str(tmp_path / "log"))
    proc = subprocess.run(["rostest", str(launch)], env=env, capture_output=True, text=True, timeout=600)
    out = proc.stdout + proc.stderr
    tail = out[-6000:]
    assert proc.returncode == 0, f"rostest {launch.name} failed:\n{tail}"
    # rostest reports SUCCESS with 0 tests when a test node dies early: demand that tests really ran.
    ran = re.search(r"\* TESTS: (\d+)", out)
    assert ran and int(ran.group(1)) > 0, f"rostest {launch.name} ran no test:\n{tail}"
    # (tracebacks that rospy/actionlib print while nodes shut down after the tests are not failures)
    assert "RESULT: SUCCESS" in out, tail
