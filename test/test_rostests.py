"""Runs every rostest launch file in test/ros/ with the real rostest (its own roscore), one after another."""
import os
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROS_TESTS = sorted((Path(__file__).parent / "ros").glob("*.test"))


def failures(ros_home: Path) -> str:
    """The failure and error messages the test nodes wrote to their JUnit results (ROS_HOME/test_results): the
    launch output's tail is mostly the nodes' own logging and may not hold the assertion."""
    found = []
    for xml in sorted((ros_home / "test_results").rglob("*.xml")):
        try:
            root = ET.parse(xml).getroot()
        except ET.ParseError as e:
            found.append(f"{xml.name}: unreadable ({e})")
            continue
        for case in root.iter("testcase"):
            for bad in list(case.iter("failure")) + list(case.iter("error")):
                found.append(f"{case.get('name')}: {(bad.text or bad.get('message') or '').strip()[:3000]}")
    return "".join(f"FAILED {f}\n" for f in found) + ("--- output tail ---\n" if found else "")


@pytest.mark.parametrize("launch", ROS_TESTS, ids=[p.stem for p in ROS_TESTS])
def test_rostest(launch, tmp_path):
    env = dict(os.environ, ROS_HOME=str(tmp_path), ROS_LOG_DIR=str(tmp_path / "log"))
    proc = subprocess.run(["rostest", str(launch)], env=env, capture_output=True, text=True, timeout=600)
    out = proc.stdout + proc.stderr
    tail = failures(tmp_path) + out[-6000:]
    assert proc.returncode == 0, f"rostest {launch.name} failed:\n{tail}"
    # rostest reports SUCCESS with 0 tests when a test node dies early: demand that tests really ran.
    ran = re.search(r"\* TESTS: (\d+)", out)
    assert ran and int(ran.group(1)) > 0, f"rostest {launch.name} ran no test:\n{tail}"
    # (tracebacks that rospy/actionlib print while nodes shut down after the tests are not failures)
    assert "RESULT: SUCCESS" in out, tail
