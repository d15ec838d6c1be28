"""`./ingress demo`: the whole mission on the simulated default, headless and scripted.

"pick up the cup" among three cups -> the robot points and asks -> "no, the red cup on the left" -> grounded ->
picked -> "put it on the plate" -> placed. The user's lines answer what the robot really asked (a simulated user
who knows the target). Exits 0 only when the cup really ends up on the plate."""
from __future__ import annotations

import argparse
import json
import queue
import time
from pathlib import Path

import numpy as np

from .. import paths
from ..dialogue import phrases

ROOT = paths.ROOT


def add_parser(subs) -> str:
    p = subs.add_parser("demo", help="run the scripted pick-and-place dialogue on the simulated stack")
    p.add_argument("--out", default="out/demo", help="output folder (default: out/demo)")
    p.add_argument("--scene", default=str(ROOT / "config/demo_scene.json"), help="scene spec to load")
    p.add_argument("--timeout", type=float, default=240.0, help="give up after this many seconds")
    return "demo"


class _Follower:
    """Collects what the stack shows: robot lines, states, grounding results and pictures, joint states."""

    def __init__(self, out: Path):
        import rospy
        from sensor_msgs.msg import Image, JointState
        from std_msgs.msg import String
        self.out, self.lines, self.results, self.joints, self.images = out, queue.Queue(), [], [], 0
        rospy.Subscriber("/ingress/say", String, lambda m: self.lines.put(m.data), queue_size=20)
        rospy.Subscriber("/ingress/grounding_result", String, lambda m: self.results.append(json.loads(m.data)))
        rospy.Subscriber("/ingress/grounding_image", Image, self._image, queue_size=5, buff_size=2 ** 24)
        rospy.Subscriber("/joint_states", JointState, self._joint, queue_size=50)
        from ingress_ros1.msg import PointAtActionResult
        self.points_done = 0  # /mico/point_at results seen: the user looks where the robot points before answering
        rospy.Subscriber("/mico/point_at/result", PointAtActionResult, self._pointed, queue_size=5)
        self.pub = rospy.Publisher("/ingress/utterance", String, queue_size=5)
        self._String = String

    def _image(self, msg) -> None:
        import cv2

        from ..ros.image_msgs import rgb_from_msg
        self.images += 1
        cv2.imwrite(str(self.out / f"grounding_{self.images}.png"), rgb_from_msg(msg)[:, :, ::-1])

    def _pointed(self, _msg) -> None:
        self.points_done += 1

    def wait_pointing(self, n: int, timeout: float) -> None:
        """Waits until more than `n` pointing gestures have ended (or `timeout`): a person answers "do you mean
        this one?" after seeing which object the arm shows."""
        end = time.monotonic() + timeout
        while self.points_done <= n and time.monotonic() < end:
            time.sleep(0.05)

    def _joint(self, msg) -> None:
        self.joints.append((msg.header.stamp.to_sec(), list(msg.name), list(msg.position)))

    def say(self, text: str) -> None:
        print(f"  user : {text}", flush=True)
        self.pub.publish(self._String(text))

    def result_after(self, n: int, timeout: float) -> dict:
        """The newest grounding result once more than `n` have arrived."""
        end = time.monotonic() + timeout
        while len(self.results) <= n:
            if time.monotonic() > end:
                raise RuntimeError("the robot asked a question but no grounding result was published")
            time.sleep(0.05)
        return self.results[-1]

    def until(self, pred, timeout: float) -> str:
        """Prints robot lines until one satisfies `pred`; returns it ("" on timeout)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            try:
                line = self.lines.get(timeout=0.2)
            except queue.Empty:
                continue
            print(f"  robot: {line}", flush=True)
            if pred(line):
                return line
        return ""


def _objects():
    import rospy
    from ingress_ros1.srv import GetObjects
    return json.loads(rospy.ServiceProxy("/sim/get_objects", GetObjects)().objects_json)


def _iou(a, b) -> float:
    from ..evaluation.samples import iou
    return iou(a, b)


def _trajectory_plot(joints, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if not joints:
        return
    t0 = joints[0][0]
    names = [n for n in joints[0][1] if n.startswith("mico_joint_") and "finger" not in n]
    fig, ax = plt.subplots(figsize=(8, 4))
    for n in names:
        k = joints[0][1].index(n)
        ax.plot([j[0] - t0 for j in joints], [j[2][k] for j in joints], label=n.replace("mico_joint_", "joint "))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("joint angle (rad)")
    ax.set_title("MICO joint trajectories during the demo (toppra-timed)")
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(args: argparse.Namespace) -> int:
    import cv2
    import rospy
    from sensor_msgs.msg import Image

    from ..errors import InputError
    from ..ros.image_msgs import rgb_from_msg
    from ..ros.launcher import Launch
    from ..world.scene_io import writable_dir
    out = writable_dir(args.out)
    scene = Path(args.scene)
    if not scene.exists():
        raise InputError(f"scene spec '{scene}' not found")
    t_start = time.monotonic()
    print(f"[demo] launching ingress.launch on {scene.name}; log: {out}/roslaunch.log", flush=True)
    with Launch("ingress.launch", [f"scene_spec_file:={scene.resolve()}", "echo:=false"], log=out / "roslaunch.log"):
        rospy.init_node("ingress_demo", anonymous=True, disable_signals=True)
        f = _Follower(out)
        rospy.wait_for_service("/ingress/ground", 180)
        rospy.wait_for_service("/sim/get_objects", 60)
        rospy.wait_for_message("/ingress/dialogue_state", rospy.AnyMsg, 120)
        import actionlib
        from ingress_ros1.msg import PickUpAction
        if not actionlib.SimpleActionClient("/mico/pick_up", PickUpAction).wait_for_server(rospy.Duration(120)):
            raise InputError("the arm's /mico/pick_up server did not come up")
        while f.pub.get_num_connections() == 0:
            time.sleep(0.1)
        time.sleep(1.0)
        before = _objects()
        table_z = before[0]["position"][2]
        cups = [i for i, o in enumerate(before) if o["category"] == "cup" and o["colour"] == "red"]
        target = min(cups, key=lambda i: before[i]["position"][0])  # the red cup on the camera's left
        plate = next(i for i, o in enumerate(before) if o["category"] == "plate")
        print(f"[demo] stack up in {time.monotonic() - t_start:.0f} s; the user wants the red cup on the left "
              f"(object {target}) put on the plate", flush=True)
        remaining = lambda: max(5.0, args.timeout - (time.monotonic() - t_start))
        def answer_questions(goal_box, correction: str, proceed: tuple) -> None:
            """Answers each "Do you mean ...?" about the box it shows: yes when it is the goal, else the correction."""
            for _ in range(4):
                line = f.until(lambda s: s.endswith("?") or s.startswith(proceed + (phrases.SORRY,)), remaining())
                if not line.endswith("?") or line.endswith(phrases.WHERE_TO_PUT):
                    return
                res = f.result_after(seen[0], 10.0)  # the question's grounding result comes on its own topic
                seen[0] = len(f.results)
                f.wait_pointing(pointed[0], 30.0)
                pointed[0] = f.points_done
                asked = res["boxes"][res["question_idx"]] if res["question_idx"] >= 0 else None
                right = asked is not None and _iou(asked, goal_box) > 0.5
                f.say("yes" if right else correction)

        seen, pointed = [len(f.results)], [f.points_done]
        f.say("pick up the cup")
        answer_questions(before[target]["box"], "no, the red cup on the left", (phrases.PICKING,))
        line = f.until(lambda s: s.startswith((phrases.HAVE, phrases.HERE_IS, phrases.SORRY)), remaining())
        held = _objects()
        lifted = held[target]["position"][2] - table_z
        print(f"[demo] the red cup on the left is {100 * lifted:.1f} cm above the table", flush=True)
        if line.startswith(phrases.HAVE):
            seen[0] = len(f.results)
            f.say("put it on the plate")
            answer_questions(before[plate]["box"], "no, the plate", (phrases.PUTTING,))
            f.until(lambda s: s.startswith((phrases.PLACED, phrases.SORRY)), remaining())
        time.sleep(2.0)
        after = _objects()
        frame = rospy.wait_for_message("/kinect2/qhd/image_color_rect", Image, 30)
        cv2.imwrite(str(out / "final_scene.png"), rgb_from_msg(frame)[:, :, ::-1])
        rospy.signal_shutdown("demo done")
    _trajectory_plot(f.joints, out / "trajectory.png")
    c, p = np.array(after[target]["position"]), np.array(after[plate]["position"])
    off = float(np.hypot(*(c[:2] - p[:2])))
    on_plate = bool(off < 0.07 and c[2] > table_z + 0.005)
    (out / "result.json").write_text(json.dumps({"target": target, "plate": plate, "cup_position": c.tolist(),
                                                 "plate_position": p.tolist(), "offset_m": off, "on_plate": on_plate}))
    print(f"[demo] wrote {out}/grounding_*.png ({f.images}), final_scene.png, trajectory.png, result.json")
    print(f"[demo] {'SUCCESS' if on_plate else 'FAILED'}: the cup is {100 * off:.1f} cm from the plate centre, "
          f"{100 * (c[2] - table_z):.1f} cm above the table ({time.monotonic() - t_start:.0f} s)")
    return 0 if on_plate else 1
