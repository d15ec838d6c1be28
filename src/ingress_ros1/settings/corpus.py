"""Settings of config/corpus.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Mapping, Optional, Tuple

from .schema import build

Range = Tuple[float, float]  # [low, high]


@dataclass(frozen=True)
class SplitCycle:
    """split_cycle: scene i's split is the one at position (i + seed) mod the cycle's length (scenes)."""
    train: int  # scenes for training
    val: int  # scenes for validation (tuning, calibration)
    testA: int  # category alone is ambiguous; colour/size/label describe each
    testB: int  # some object needs a relation to be unique


@dataclass(frozen=True)
class TrainStyles:
    """train_styles: the mix of scene styles in train and val scenes (shares)."""
    testA: float  # scenes in the testA style (category alone ambiguous)
    testB: float  # scenes in the testB style (a relation needed)
    free: float  # scenes without a style


@dataclass(frozen=True)
class Relations:
    """relations: thresholds of the predicates, on the table as the camera sees it (m) and in the image (px)."""
    axis_margin_m: float  # left/right/front/behind need at least this offset along the axis
    axis_pixels: float  # ... and left/right at least this many pixels between box centres
    dominance: float  # ... and this many times the offset along the other axis
    near_gap_m: float  # next to/near: gap between footprints at most this ...
    far_gap_m: float  # ... and clearly not near beyond this gap (between: unused)
    between_perp_m: float  # between: at most this from the segment joining the landmarks
    superlative_margin_m: float  # leftmost/closest/...: the winner beats the runner-up by this

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Relations":
        """A relations mapping (the file's, or a changed copy of it), checked like the file."""
        return build(cls, d, "config/corpus.yaml", "relations")


@dataclass(frozen=True)
class Look:
    """looks/NAME: a range [lo, hi] per setting, drawn uniformly per scene (shade, proportion: per object); a setting
    left out keeps the renderer's own value (the standard look has none)."""
    light_azimuth_deg: Optional[Range] = None  # light direction around the table (deg; standard -56)
    light_elevation_deg: Optional[Range] = None  # light height above the table plane (deg; standard 54)
    light_colour: Optional[Range] = None  # each RGB channel of the light's colour (standard 1)
    light_diffuse: Optional[Range] = None  # diffuse light strength (standard 0.5)
    light_ambient: Optional[Range] = None  # ambient light strength (standard 0.55)
    specular: Optional[Range] = None  # gloss of every surface (standard 0.05)
    shadow: Optional[Range] = None  # 1 = cast shadows (standard 1)
    camera_height_m: Optional[Range] = None  # camera raised or lowered (m)
    camera_shift_m: Optional[Range] = None  # camera moved sideways and along the table (each, m)
    camera_aim_m: Optional[Range] = None  # point looked at moved (each horizontal axis, m)
    focal_scale: Optional[Range] = None  # focal length factor (field of view; standard 1)
    table_hue_deg: Optional[Range] = None  # table colour's hue turned (deg)
    table_brightness: Optional[Range] = None  # table colour's brightness factor
    table_texture: Optional[Tuple[int, int]] = None  # table texture, whole numbers lo..hi (looks.TABLE_TEXTURES)
    shade_hue_deg: Optional[Range] = None  # object colour's hue turned, per object (deg; the name stays true)
    shade_saturation: Optional[Range] = None  # object colour's saturation factor, per object
    shade_value: Optional[Range] = None  # object colour's brightness factor, per object
    proportion: Optional[Range] = None  # height factor of each object but the duck and the teddy, per object
    shape_variant: Optional[Tuple[int, int]] = None  # shape of each object, whole numbers lo..hi (world/variants.py)
    noise_std: Optional[Range] = None  # Gaussian sensor noise on the colour image (std, 0-255 levels)
    blur_sigma_px: Optional[Range] = None  # Gaussian blur of the colour image (std, pixels; under 0.3: none)


@dataclass(frozen=True)
class CorpusSettings:
    """config/corpus.yaml: the referring-expression corpus (./ingress dataset)."""
    objects: Tuple[int, int]  # object-count range per rendered scene
    categories_per_scene: Tuple[int, int]  # categories a scene draws its objects from (range)
    split_cycle: SplitCycle  # scene i's split: position (i + seed) mod the cycle length
    train_styles: TrainStyles  # mix of scene styles in train/val scenes
    style_attempts: int  # re-draws of a scene until it has its style's property
    self_per_object: int  # self-referential expressions per target (at most, distinct)
    relational_per_object: int  # relational expressions per target (at most, distinct)
    ambiguous_per_scene: int  # expressions that fit several objects, at most, per scene
    ambiguous_splits: Tuple[str, ...]  # splits that get them (training never does)
    target_min_pixels: int  # an object seen by fewer pixels is never a target or a landmark
    colour_weight: float  # descriptions naming the colour are this much likelier
    generic_weight: float  # descriptions without the category ("the red one"): this rarer
    relations: Relations  # thresholds on the table as the camera sees it (m) and image (px)
    looks: Dict[str, Look]  # how scenes are drawn (./ingress dataset --look NAME; corpus/looks.py, docs/CORPUS.md)


SCHEMA = CorpusSettings
