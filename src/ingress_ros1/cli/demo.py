"""`./ingress demo`: the main job on the simulated default. Launches the stack, follows it, saves what it shows."""
from __future__ import annotations

import argparse
import json

import cv2


def add_parser(subs) -> str:
    p = subs.add_parser("demo", help="run the scripted demo on the simulated stack and save its pictures")
    p.add_argument("--out", default="out/demo", help="output folder (default: out/demo)")
    p.add_argument("--seed", type=int, default=4, help="scene seed")
    p.add_argument("--objects", type=int, default=7, help="number of objects")
    return "demo"


def run(args: argparse.Namespace) -> int:
    import rospy
    from sensor_msgs.msg import Image

    from ..ros.image_msgs import rgb_from_msg
    from ..ros.launcher import Launch
    from ..world.scene_io import writable_dir

    out = writable_dir(args.out)
    print(f"[demo] launching sim.launch (seed {args.seed}, {args.objects} objects); log: {out}/roslaunch.log")
    with Launch("sim.launch", [f"seed:={args.seed}", f"num_objects:={args.objects}"], log=out / "roslaunch.log"):
        rospy.init_node("ingress_demo", anonymous=True, disable_signals=True)
        msg = rospy.wait_for_message("/kinect2/qhd/image_color_rect", Image, timeout=60)
        from ingress_ros1.srv import GetObjects
        rospy.wait_for_service("/sim/get_objects", 30)
        objs = json.loads(rospy.ServiceProxy("/sim/get_objects", GetObjects)().objects_json)
        rospy.signal_shutdown("demo done")
    rgb = rgb_from_msg(msg)
    cv2.imwrite(str(out / "camera.png"), rgb[:, :, ::-1])
    (out / "objects.json").write_text(json.dumps(objs, indent=1))
    print(f"[demo] the camera sees {len(objs)} objects: " + ", ".join(f"{o['colour']} {o['category']}" for o in objs))
    print(f"[demo] wrote {out}/camera.png ({msg.width}x{msg.height} {msg.encoding}) and {out}/objects.json")
    return 0
