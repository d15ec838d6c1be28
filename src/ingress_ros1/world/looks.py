"""Looks: how a scene is drawn (light, camera, table, colour shades, proportions, shapes, sensor noise and blur).

A look in config/corpus.yaml names a range per setting; each scene draws its own values from a seeded stream and
records them in scene.json, so a scene renders again exactly. `standard` has no settings: the renderer's own look,
unchanged. `heldout` uses ranges the training look (`varied`) never reaches, for a test split of unseen looks."""
from __future__ import annotations

import colorsys
import math
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from ..errors import InputError

PER_OBJECT = ("shade_hue_deg", "shade_saturation", "shade_value", "proportion", "shape_variant")
WHOLE = ("shape_variant", "table_texture")  # drawn as whole numbers, lo..hi inclusive
TABLE_TEXTURES = ("wood", "plain", "cloth", "gingham")  # table_texture 0 .. 3; 0 is pybullet_data's own wood
STANDARD_LIGHT = (0.4, -0.6, 1.0)  # the renderer's own light direction


def names(corpus_cfg: Dict[str, Any]) -> List[str]:
    return list(corpus_cfg.get("looks", {}).keys())


def check(name: str, corpus_cfg: Dict[str, Any]) -> str:
    """`name` if config/corpus.yaml defines it, else a one-line InputError naming the looks it does define."""
    if name not in corpus_cfg.get("looks", {}):
        raise InputError(f"unknown look '{name}' (config/corpus.yaml defines: {', '.join(names(corpus_cfg))})")
    return name


def sample(name: str, corpus_cfg: Dict[str, Any], n_objects: int, rng: np.random.Generator) -> Optional[Dict]:
    """The settings one scene is drawn with (None for a look without settings: the standard look)."""
    ranges = corpus_cfg["looks"][check(name, corpus_cfg)] or {}
    if not ranges:
        return None
    out: Dict[str, Any] = {"name": name, "seed": int(rng.integers(2 ** 31))}
    for key in sorted(ranges):
        lo, hi = (float(v) for v in ranges[key])
        if key in WHOLE:
            drawn = [int(rng.integers(int(lo), int(hi) + 1)) for _ in range(n_objects if key in PER_OBJECT else 1)]
            out[key] = drawn if key in PER_OBJECT else drawn[0]
        elif key in PER_OBJECT:
            out[key] = [round(float(rng.uniform(lo, hi)), 4) for _ in range(n_objects)]
        elif key == "light_colour":
            out[key] = [round(float(rng.uniform(lo, hi)), 4) for _ in range(3)]
        elif key in ("camera_shift_m", "camera_aim_m"):
            out[key] = [round(float(rng.uniform(lo, hi)), 4) for _ in range(2)]
        else:
            out[key] = round(float(rng.uniform(lo, hi)), 4)
    return out


def values(look: Dict[str, Any], key: str) -> List[float]:
    """Every number a recorded look holds for `key` (a scalar setting, or one per channel / axis / object)."""
    v = look.get(key)
    return [] if v is None else [float(x) for x in (v if isinstance(v, list) else [v])]


def light_direction(look: Optional[Dict]) -> List[float]:
    if not look or "light_azimuth_deg" not in look:
        return list(STANDARD_LIGHT)
    az, el = math.radians(look["light_azimuth_deg"]), math.radians(look.get("light_elevation_deg", 54.0))
    return [math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)]


def camera_offset(look: Optional[Dict]) -> List[float]:
    """(eye dx, dy, dz, target dx, dy, dz) in metres."""
    if not look:
        return [0.0] * 6
    sx, sy = look.get("camera_shift_m", [0.0, 0.0])
    ax, ay = look.get("camera_aim_m", [0.0, 0.0])
    return [sx, sy, float(look.get("camera_height_m", 0.0)), ax, ay, 0.0]


def table_colour(rgb: Sequence[float], look: Optional[Dict]) -> List[float]:
    if not look:
        return list(rgb)
    return shade(rgb, look.get("table_hue_deg", 0.0), 1.0, look.get("table_brightness", 1.0))


def table_texture(look: Optional[Dict]) -> int:
    """The table's texture in a recorded look: an index of TABLE_TEXTURES (0, the wood, without one)."""
    k = int(look["table_texture"]) if look and "table_texture" in look else 0
    if not 0 <= k < len(TABLE_TEXTURES):
        raise InputError(f"table_texture {k}: the table textures are 0..{len(TABLE_TEXTURES) - 1} "
                         f"({', '.join(TABLE_TEXTURES)})")
    return k


def table_image(k: int) -> np.ndarray:
    """Texture k > 0 of the table (BGR, 256 x 256; near white, so the table colour tints it): plain (faint grain-free
    mottling), cloth (a fine weave) or gingham (two-tone checks). Drawn from a fixed seed: alike on every machine."""
    rng = np.random.default_rng(k)
    yy, xx = np.mgrid[0:256, 0:256].astype(np.float32)
    if TABLE_TEXTURES[k] == "plain":
        img = 235 + rng.normal(0, 2.0, (256, 256))
    elif TABLE_TEXTURES[k] == "cloth":
        weave = np.where((xx // 2 + yy // 2) % 2 == 0, np.sin(xx * 1.6), np.sin(yy * 1.6))
        img = 215 + 18 * weave + rng.normal(0, 5.0, (256, 256))
    else:
        checks = ((xx // 32) % 2) + ((yy // 32) % 2)  # 0, 1 or 2 stripes crossing
        img = 250 - 55 * checks + rng.normal(0, 3.0, (256, 256))
    grey = np.clip(img, 0, 255).astype(np.uint8)
    return np.stack([grey] * 3, axis=-1)


def shade(rgb: Sequence[float], hue_deg: float, saturation: float, value: float) -> List[float]:
    """`rgb` (0..1) with its hue turned by `hue_deg` and saturation and brightness scaled (clipped to 0..1)."""
    h, s, v = colorsys.rgb_to_hsv(*[float(c) for c in rgb])
    r, g, b = colorsys.hsv_to_rgb((h + hue_deg / 360.0) % 1.0, min(1.0, s * saturation), min(1.0, v * value))
    return [r, g, b]


def object_shade(rgb: Sequence[float], look: Optional[Dict], i: int) -> List[float]:
    if not look or "shade_hue_deg" not in look:
        return list(rgb)
    return shade(rgb, look["shade_hue_deg"][i], look["shade_saturation"][i], look["shade_value"][i])


def sensor(rgb: np.ndarray, look: Optional[Dict]) -> np.ndarray:
    """The colour image through the look's lens blur and sensor noise (seeded by the look: renders again alike)."""
    if not look:
        return rgb
    import cv2
    out = rgb.astype(np.float32)
    sigma = float(look.get("blur_sigma_px", 0.0))
    if sigma >= 0.3:
        out = cv2.GaussianBlur(out, (0, 0), sigma)
    std = float(look.get("noise_std", 0.0))
    if std > 0:
        out = out + np.random.default_rng(int(look["seed"])).normal(0.0, std, out.shape).astype(np.float32)
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)
