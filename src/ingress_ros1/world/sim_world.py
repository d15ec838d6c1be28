"""The pybullet tabletop: builds a SceneSpec into bodies, settles physics, renders the Kinect, reports ground truth."""
from __future__ import annotations

import hashlib
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import cv2
import numpy as np
from .bullet import connect_direct, pb, pybullet_data

from .. import geometry as G
from . import camera as C
from . import looks, variants
from .catalog import BRANDS, CATEGORIES, COLOURS, SIZES
from .meshes import hulls_obj, revolved_hulls
from .scene import ObjectSpec, SceneSpec, validate

CACHE = Path(os.environ.get("INGRESS_CACHE", Path(tempfile.gettempdir()) / "ingress_ros1_cache"))


@dataclass
class Frame:
    """One rendered camera frame: RGB (uint8, HxWx3), depth (float32 metres), segmentation (body ids)."""
    rgb: np.ndarray
    depth: np.ndarray
    seg: np.ndarray
    K: G.Intrinsics
    R: np.ndarray  # optical frame in world
    t: np.ndarray


@dataclass
class ObjectTruth:
    category: str
    colour: str
    size: str
    label: Optional[str]
    position: List[float]  # world xyz of the body origin (m)
    yaw: float
    box: List[int]  # [x1, y1, x2, y2] in the image, from the segmentation mask
    visible_pixels: int
    body_id: int


class SimWorld:
    """A headless pybullet world with the table; `load(spec)` replaces the objects on it."""

    def __init__(self, cfg: Dict[str, Any]):
        self.cfg = cfg
        self.client = connect_direct()
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.client)
        pb.setGravity(0, 0, -9.81, physicsClientId=self.client)
        pb.setTimeStep(1.0 / cfg["physics_hz"], physicsClientId=self.client)
        self.renderer = self._pick_renderer(cfg["renderer"])
        self.plane = pb.loadURDF("plane.urdf", physicsClientId=self.client)
        self.table = pb.loadURDF(cfg["table_urdf"], [0, 0, 0], physicsClientId=self.client)
        self.bodies: List[int] = []
        self._local_centres: Dict[int, np.ndarray] = {}  # body -> its shape's centre in its own frame (shape_centre)
        self.spec: Optional[SceneSpec] = None
        self._textures: Dict[str, int] = {}
        self._table_tex = 0  # the table's texture now (world/looks.py TABLE_TEXTURES; 0: the URDF's wood)

    def close(self) -> None:
        if pb.isConnected(self.client):
            pb.disconnect(self.client)

    def _pick_renderer(self, name: str) -> int:
        if name in ("egl", "auto"):
            try:
                import pkgutil
                egl = pkgutil.get_loader("eglRenderer")
                if egl and pb.loadPlugin(egl.get_filename(), "_eglRendererPlugin", physicsClientId=self.client) >= 0:
                    return pb.ER_BULLET_HARDWARE_OPENGL
            except Exception:
                pass
            if name == "egl":
                raise RuntimeError("the EGL renderer was asked for but could not be loaded")
        return pb.ER_TINY_RENDERER

    # ---- building a scene -------------------------------------------------------------
    def load(self, spec: SceneSpec) -> None:
        validate(spec)
        for b in self.bodies:
            pb.removeBody(b, physicsClientId=self.client)
        self.bodies, self._local_centres = [], {}
        pb.changeVisualShape(self.table, -1, rgbaColor=looks.table_colour(spec.table_rgb, spec.look) + [1],
                             physicsClientId=self.client)
        tex = looks.table_texture(spec.look)
        if tex or self._table_tex:  # a standard scene's table is never touched, unless an earlier scene changed it
            pb.changeVisualShape(self.table, -1, textureUniqueId=self._table_texture(tex), physicsClientId=self.client)
            self._table_tex = tex
        for i, o in enumerate(spec.objects):
            self.bodies.append(self._spawn(o, spec.look, i))
        for _ in range(int(self.cfg["settle_steps"])):
            pb.stepSimulation(physicsClientId=self.client)
        self.spec = spec

    def _spawn(self, o: ObjectSpec, look: Optional[Dict] = None, i: int = 0) -> int:
        cat = CATEGORIES[o.category]
        rgba = looks.object_shade(COLOURS[o.colour], look, i) + [1]  # the named colour, or a look's shade of it
        s = SIZES[o.size]
        z0 = self.cfg["table_top_z"] + 0.002
        orn = pb.getQuaternionFromEuler([0, 0, o.yaw])
        cid = self.client
        if cat.urdf:
            body = pb.loadURDF(cat.urdf, [o.x, o.y, z0 + 0.03 * s],
                               pb.getQuaternionFromEuler([cat.urdf_roll, 0, o.yaw]),
                               globalScaling=cat.urdf_scale * s, physicsClientId=cid)
            # the pybullet_data models' origins lie off their shapes (the teddy's by 13-17 cm): centre the shape's
            # footprint on (x, y), where the layout sampler gave it room (scene set-up, before any physics step)
            lo, hi = pb.getAABB(body, -1, physicsClientId=cid)
            pos, q = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
            shift = [o.x - (lo[0] + hi[0]) / 2, o.y - (lo[1] + hi[1]) / 2, 0.0]
            pb.resetBasePositionAndOrientation(body, [pos[0] + shift[0], pos[1] + shift[1], pos[2]], q,
                                               physicsClientId=cid)
            pb.changeVisualShape(body, -1, rgbaColor=rgba, textureUniqueId=-1, physicsClientId=cid)
        else:
            v = variants.variant_of(look, i)  # 0: the category's own shape
            path = self._mesh_file(o.category, o.size, v)
            # hollow shapes (bowls, plates) collide as a compound of convex pieces that keeps their inside; the rest
            # as the convex hull of the visual mesh (what pybullet does with a moving mesh)
            col_path = self._collision_file(o.category, o.size, v) if cat.collision else path
            scale = {"meshScale": [1, 1, look["proportion"][i]]} if look and "proportion" in look else {}
            col = pb.createCollisionShape(pb.GEOM_MESH, fileName=str(col_path), physicsClientId=cid, **scale)
            vis = pb.createVisualShape(pb.GEOM_MESH, fileName=str(path), physicsClientId=cid, **scale)
            body = pb.createMultiBody(cat.mass * s ** 3, col, vis, [o.x, o.y, z0], orn, physicsClientId=cid)
            if o.label or cat.banded:
                tex = self._label_texture(o.colour, o.label) if o.label else self._band_texture(o.colour)
                pb.changeVisualShape(body, -1, rgbaColor=[1, 1, 1, 1], textureUniqueId=tex, physicsClientId=cid)
            else:
                pb.changeVisualShape(body, -1, rgbaColor=rgba, physicsClientId=cid)
        pb.changeDynamics(body, -1, lateralFriction=1.0, spinningFriction=0.002, rollingFriction=0.002,
                          physicsClientId=cid)
        lo, hi = pb.getAABB(body, -1, physicsClientId=cid)
        pos, q = pb.getBasePositionAndOrientation(body, physicsClientId=cid)
        R = np.array(pb.getMatrixFromQuaternion(q)).reshape(3, 3)
        self._local_centres[body] = R.T @ ((np.array(lo) + np.array(hi)) / 2 - np.array(pos))
        return body

    def shape_centre(self, body: int) -> np.ndarray:
        """Where the centre of an object's shape (its bounding box's as spawned) is now, in the world frame. A body's
        own position is not that: the teddy's and the duck's lie centimetres off their shapes, so that turning them
        moves their position far more than the object (evaluation only)."""
        pos, q = pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        return np.array(pos) + np.array(pb.getMatrixFromQuaternion(q)).reshape(3, 3) @ self._local_centres[body]

    def _mesh_file(self, category: str, size: str, variant: int = 0) -> Path:
        tag = size if variant == 0 else f"{size}_v{variant}"
        return self._cached_obj(category, tag, variants.build(category, SIZES[size], variant).to_obj())

    def _collision_file(self, category: str, size: str, variant: int = 0) -> Path:
        """OBJ with one object per convex piece of the category's collision cross-sections (pybullet: a compound)."""
        pieces = revolved_hulls(variants.collision(category, SIZES[size], variant))
        tag = size if variant == 0 else f"{size}_v{variant}"
        return self._cached_obj(category, tag + "_collision", hulls_obj(pieces))

    def _cached_obj(self, category: str, size: str, obj: str) -> Path:
        path = CACHE / f"{category.replace(' ', '_')}_{size}_{hashlib.sha1(obj.encode()).hexdigest()[:8]}.obj"
        if not path.exists():
            CACHE.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            tmp.write_text(obj)
            os.replace(tmp, path)
        return path

    def _texture(self, name: str, draw) -> int:
        """pybullet texture `name` (CACHE/name.png, drawn by `draw()` once per machine, loaded once per world)."""
        if name not in self._textures:
            path = CACHE / f"{name}.png"
            if not path.exists():
                CACHE.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(f".{os.getpid()}.png")
                cv2.imwrite(str(tmp), draw())
                os.replace(tmp, path)
            self._textures[name] = pb.loadTexture(str(path), physicsClientId=self.client)
        return self._textures[name]

    def _table_texture(self, k: int) -> int:
        if k == 0:
            if "table_wood" not in self._textures:
                path = Path(pybullet_data.getDataPath()) / Path(self.cfg["table_urdf"]).parent / "table.png"
                self._textures["table_wood"] = pb.loadTexture(str(path), physicsClientId=self.client)
            return self._textures["table_wood"]
        return self._texture(f"table_{looks.TABLE_TEXTURES[k]}", lambda: looks.table_image(k))

    def _label_texture(self, colour: str, brand: str) -> int:
        """The object's colour with a band of the brand's colours and its word printed twice round it."""
        def draw():
            img = np.zeros((128, 256, 3), np.uint8)
            img[:] = np.array(COLOURS[colour])[::-1] * 255
            band, text = BRANDS[brand]
            img[40:88] = np.array(band)[::-1] * 255
            for x0 in (8, 136):
                cv2.putText(img, brand.upper(), (x0, 76), cv2.FONT_HERSHEY_DUPLEX, 0.9, np.array(text)[::-1] * 255, 2,
                            cv2.LINE_AA)
            return img
        return self._texture(f"label_{colour}_{brand}", draw)

    def _band_texture(self, colour: str) -> int:
        """The object's colour with two white bands round it (v runs pole to pole on revolved meshes)."""
        def draw():
            img = np.zeros((128, 128, 3), np.uint8)
            img[:] = np.array(COLOURS[colour])[::-1] * 255
            img[40:52] = 245
            img[76:88] = 245
            return img
        return self._texture(f"band_{colour}", draw)

    # ---- sensing ----------------------------------------------------------------------
    def camera_pose(self, spec: Optional[SceneSpec] = None) -> Tuple[np.ndarray, np.ndarray]:
        cam = self.cfg["camera"]
        s = spec or self.spec
        off = s.camera_offset if s else [0.0] * 6
        if s and s.look:
            off = list(np.add(off, looks.camera_offset(s.look)))
        return G.look_at(np.add(cam["eye"], off[:3]), np.add(cam["target"], off[3:]))

    def intrinsics(self) -> G.Intrinsics:
        c = self.cfg["camera"]
        f = float(self.spec.look.get("focal_scale", 1.0)) if self.spec and self.spec.look else 1.0
        return G.Intrinsics(int(c["width"]), int(c["height"]), float(c["fx"]) * f, float(c["fy"]) * f, float(c["cx"]),
                            float(c["cy"]))

    def render(self, rng: Optional[np.random.Generator] = None) -> Frame:
        K, cam = self.intrinsics(), self.cfg["camera"]
        R, t = self.camera_pose()
        light = self.spec.light_direction if self.spec else [0.4, -0.6, 1.0]
        look = self.spec.look if self.spec else None
        lit = dict(lightDirection=light, shadow=1, lightAmbientCoeff=0.55, lightDiffuseCoeff=0.5,
                   lightSpecularCoeff=0.05)
        if look:
            lit.update(lightDirection=looks.light_direction(look), shadow=int(round(look.get("shadow", 1))),
                       lightAmbientCoeff=look.get("light_ambient", 0.55),
                       lightDiffuseCoeff=look.get("light_diffuse", 0.5),
                       lightSpecularCoeff=look.get("specular", 0.05), lightColor=look.get("light_colour", [1, 1, 1]))
        _, _, rgba, dbuf, seg = pb.getCameraImage(
            K.width, K.height, C.gl_view_matrix(R, t), C.gl_projection_matrix(K, cam["near"], cam["far"]),
            renderer=self.renderer, physicsClientId=self.client, **lit)
        rgb = looks.sensor(np.asarray(rgba, np.uint8).reshape(K.height, K.width, 4)[:, :, :3].copy(), look)
        depth = C.depth_buffer_to_metres(np.asarray(dbuf, np.float32).reshape(K.height, K.width), cam["near"],
                                         cam["far"])
        noise = float(cam["depth_noise_m"])
        if noise > 0:
            depth = depth + (rng or np.random.default_rng()).normal(0, noise, depth.shape).astype(np.float32)
        return Frame(rgb, depth, np.asarray(seg, np.int32).reshape(K.height, K.width), K, R, t)

    def ground_truth(self, frame: Frame) -> List[ObjectTruth]:
        """Per object: its spec, settled pose and tight box from the segmentation mask (evaluation only)."""
        out = []
        for o, b in zip(self.spec.objects, self.bodies):
            pos, orn = pb.getBasePositionAndOrientation(b, physicsClientId=self.client)
            mask = (frame.seg & ((1 << 24) - 1)) == b
            ys, xs = np.nonzero(mask)
            box = [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1] if len(xs) else [0, 0, 0, 0]
            out.append(ObjectTruth(o.category, o.colour, o.size, o.label, [round(float(v), 4) for v in pos],
                                   float(pb.getEulerFromQuaternion(orn)[2]), box, int(len(xs)), b))
        return out

    def step(self, n: int = 1) -> None:
        for _ in range(n):
            pb.stepSimulation(physicsClientId=self.client)
