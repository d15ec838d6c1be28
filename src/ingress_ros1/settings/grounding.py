"""Settings of config/grounding.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Tuple

from .schema import ConfigError

DESCRIBE = ("beliefs", "captions")  # questions/describe


@dataclass(frozen=True)
class Proposals:
    """proposals: automatic proposals from depth (or colour alone) when a request gives no boxes."""
    nms_iou: float  # non-maximum suppression between proposals (paper)
    score_threshold: float  # final output threshold on a proposal's score (paper)
    plane_distance_m: float  # RANSAC inlier distance to the table plane (m)
    plane_iterations: int  # RANSAC iterations for the table plane
    min_height_m: float  # points at least this high above the plane are objects (m)
    edge_m: float  # a depth step over this between pixels splits objects (m)
    max_height_m: float  # ... and at most this high (m)
    min_pixels: int  # connected regions with fewer pixels are dropped
    merge_m: float  # regions with centres closer than this are one object (m)
    max_depth_m: float  # ignore depth readings beyond this (m)
    rgb_colour_distance: float  # RGB-only: Lab distance from the background that is object
    rgb_border_px: int  # RGB-only: image border giving the background (pixels)


@dataclass(frozen=True)
class ReferentPhrase:
    """referent_phrase: a relational expression's words for its referent alone."""
    # landmark: with a landmark phrase or a relation word after "the", both stages' S-LSTM CEL and METEOR score only
    # these words ("the red cup" of "the red cup left of the bowl"); none: the whole expression (the paper)
    use: str
    stop_words: Tuple[str, ...]  # words that end the referent's phrase
    min_words: int  # a shorter phrase (words) leaves the whole expression
    # with stop_words: an expression with none of these is plain self-referential (self_weight_plain)
    position_words: Tuple[str, ...]


@dataclass(frozen=True)
class SelfStage:
    """self_stage: the self-referential stage (S-LSTM CEL and METEOR, clustered)."""
    cel_scale: float  # CEL is divided by this before clustering (nats per word)
    meteor_weight: float  # METEOR's weight against CEL in clustering and ranking
    min_cluster_gap: float  # clusters closer than this (normalised) merge: all relevant
    max_cel_gap: float  # R' keeps the members whose CEL is within this of the best member's (nats per word; 0 = all)
    beam: int  # decoding width of the captions METEOR compares (1 = greedy)


@dataclass(frozen=True)
class RelationalStage:
    """relational_stage: the relational stage (R-LSTM over referent-context pairs)."""
    # a context whose landmark prior trails the best region's by more than this is not paired (nats; 0 = keep all)
    landmark_margin: float
    # contexts Rc: "relevant" (R' only, paper) or "all" regions, plus the whole image (a landmark can lie outside R')
    context_regions: str
    # weight of the referent's S-LSTM CEL (own phrase), added to each pair's R-LSTM CEL, for expressions with a landmark
    self_weight: float
    self_weight_no_landmark: float  # ... without a landmark phrase ("the leftmost cup")
    self_weight_plain: float  # ... plain self-referential ones ("the small red cup")
    cel_scale: float  # as self_stage
    meteor_weight: float  # as self_stage
    min_cluster_gap: float  # as self_stage
    # "the second cup from the left": R' ordered by box centre picks the object (grounding/ordinal.py); false = the
    # R-LSTM alone
    counted_positions: bool
    counted_min_gap_px: float  # ... unless a neighbour in that order is nearer than this along the row (pixels)
    size_order: bool  # "the biggest apple": R' ordered by metric box size picks the object (size_order.py)
    size_min_ratio: float  # ... unless the runner-up's size is within this factor of the pick's
    size_landmark: bool  # "nearest to the smallest box": only the likely landmark of that size is paired
    words_switch: bool  # the first choice gives way where its words are surely not true of it


@dataclass(frozen=True)
class SpatialCheck:
    """decision/spatial_check: the geometry's own pick for a relational expression (grounding/spatial_check.py)."""
    use: bool  # whether the decision weighs it (false: as if no expression named a relation)
    margin_m: float  # the geometry's pick leads the runner-up by at least this along the relation's axis (m)
    landmark_lead: float  # the landmark: the S-LSTM's best fit of the landmark phrase, by this over the next (nats)
    scene_words: Tuple[str, ...]  # a landmark phrase ending in one of these names the scene, not an object
    cues: Dict[str, Tuple[str, ...]]  # relation -> the phrases that name it

    def __post_init__(self) -> None:
        from ..grounding.spatial_check import RELATIONS
        unknown = sorted(set(self.cues) - set(RELATIONS))
        if unknown:
            raise ConfigError(f"config/grounding.yaml: decision/spatial_check/cues: unknown relation {unknown[0]!r} "
                              f"(known: {', '.join(RELATIONS)})")
        from ..models.vocab import tokenize
        seen: Dict[Tuple[str, ...], str] = {}
        for rel, phrases in self.cues.items():
            for ph in phrases:
                words = tuple(tokenize(ph))
                if not words:
                    raise ConfigError(f"config/grounding.yaml: decision/spatial_check/cues/{rel}: the cue {ph!r} has "
                                      "no words")
                if seen.get(words, rel) != rel:
                    raise ConfigError(f"config/grounding.yaml: decision/spatial_check/cues: {ph!r} names both "
                                      f"{seen[words]} and {rel}")
                seen[words] = rel
        for key in ("margin_m", "landmark_lead"):
            if getattr(self, key) < 0:
                raise ConfigError(f"config/grounding.yaml: decision/spatial_check/{key} must be >= 0, got "
                                  f"{getattr(self, key)!r}")


@dataclass(frozen=True)
class Decision:
    """decision: ask or act (grounding/calibration.py)."""
    rule: str  # calibrated: ask when the decision's confidence < ask_below; clusters: the paper's rule
    ask_below: float  # ask when the decision's confidence (grounding/decision.py, fitted on val) is below this
    max_wrong_share: float  # ask_below's risk: share of unambiguous val items acted on wrongly
    relation_words: Tuple[str, ...]  # words that place or compare the object (else a bare noun phrase: decision.py)
    spatial_check: SpatialCheck  # the geometry's second opinion on a relational answer
    calibration: str  # temperatures and candidate share fitted on val (calibrate)


@dataclass(frozen=True)
class Questions:
    """questions: how a disambiguating question is chosen and worded."""
    method: str  # listener: a description the networks ground back to the asked object; paper
    listener_beam: int  # beam width of an extra S-LSTM description (1 = greedy only)
    listener_contexts: int  # R-LSTM descriptions against this many likeliest contexts (+ image)
    listener_margin: float  # a description is asked only if it fits the asked object by more (nats)
    describe: str  # listener: beliefs (words the robot is sure of, beliefs.py) | captions (its captions as they are)
    sure_share: float  # beliefs: a category or label is said when its posterior share is at least this (0-1)
    maybe_share: float  # beliefs: where not sure, a region may be the categories with at least this share (0-1)
    place_margin_m: float  # beliefs: "... on the left" when further that way than the rest by this (m)
    place_margin_px: float  # beliefs: ... and left/right or counted by this between image centres too (pixels)
    pipeline_hearings: int  # beliefs: placed descriptions heard by the pipeline itself, at most this many (0: listener)
    keep_user_noun: bool  # captions: a description says the user's noun where it names another category
    nearest_margin_m: float  # "<caption> nearest to <landmark>": the asked object closer to it than the rest by (m)
    relational_captions: bool  # listener: the R-LSTM's captions may be asked too (else the arm points instead)
    fallback: str  # when no description comes back to the asked object
    informative_meteor: float  # paper rule: informative below this mean METEOR to the others
    beam: int  # paper rule: decoding width for the captions used in questions (1 = greedy, batched)
    template: str  # question template (paper)

    def __post_init__(self) -> None:
        if self.describe not in DESCRIBE:
            raise ConfigError(f"config/grounding.yaml: questions/describe must be one of {', '.join(DESCRIBE)}, "
                              f"got {self.describe!r}")
        if not 0.0 < self.sure_share <= 1.0:
            raise ConfigError(f"config/grounding.yaml: questions/sure_share must be in (0, 1], got {self.sure_share!r}")
        if not 0.0 <= self.maybe_share < self.sure_share:
            raise ConfigError(f"config/grounding.yaml: questions/maybe_share must be in [0, sure_share), got "
                              f"{self.maybe_share!r}")
        for key in ("place_margin_m", "place_margin_px", "pipeline_hearings"):
            if getattr(self, key) < 0:
                raise ConfigError(f"config/grounding.yaml: questions/{key} must be >= 0, got {getattr(self, key)!r}")


@dataclass(frozen=True)
class Perspective:
    """perspective: "my left" / "your right": which viewpoint a possessive names."""
    user_words: Tuple[str, ...]  # possessives: the user's viewpoint (user_view)
    robot_words: Tuple[str, ...]  # possessives: the robot's viewpoint (robot_view)
    centroid_inner: float  # central share of the box whose points give the centroid


@dataclass(frozen=True)
class Baseline:
    """baseline: --method baseline, a single-stage UMD-Refexp-style scorer."""
    max_contexts: int  # context objects sampled at random per referent (paper)
    seed: int  # seed of that sampling


@dataclass(frozen=True)
class Ros:
    """ros: the grounding_server node's topics, waits and robot self-filter."""
    image_topic: str  # colour stream used when a request has no image
    depth_topic: str  # registered depth stream
    info_topic: str  # intrinsics
    max_image_age_s: float  # an older latest frame is "no recent image", never used (s)
    depth_frames_kept: int  # depth frames kept to pair with the latest colour frame
    depth_wait_s: float  # wait this long for the latest colour frame's depth (s)
    trim_every: int  # requests between hand-backs of freed heap to the system (0 = never)
    tf_timeout_s: float  # wait this long for the user_view / robot_view transforms
    user_frame: str  # tf frame of the user's viewpoint
    robot_frame: str  # tf frame of the robot's viewpoint
    self_filter_radius: float  # depth points this close to a robot link are the robot (m)
    self_filter_links: Tuple[Tuple[str, str], ...]  # tf frame pairs: the self-filter's segments ([] = off)


@dataclass(frozen=True)
class GroundingSettings:
    """config/grounding.yaml: the INGRESS grounding pipeline (./ingress ground, grounding_server node)."""
    slstm_model: str  # S-LSTM checkpoint (relative to the package root)
    rlstm_model: str  # R-LSTM checkpoint (it carries its landmark-prior weight)
    threads: int  # torch CPU threads
    device: str  # auto | cpu | cuda: where the networks run (auto: CUDA when torch sees a GPU)
    max_expression_chars: int  # longer expressions are refused (characters)
    max_proposals: int  # more boxes than this are refused
    min_box_side: int  # boxes narrower or shorter than this (pixels) are refused
    depth_range_m: Tuple[float, float]  # depth readings outside this range count as missing (m)
    min_known_word_share: float  # fewer of its words known to the S-LSTM: refused
    proposals: Proposals  # automatic proposals (when no boxes are given)
    referent_phrase: ReferentPhrase  # a relational expression's words for its referent alone
    self_stage: SelfStage
    relational_stage: RelationalStage
    decision: Decision  # ask or act (grounding/calibration.py)
    questions: Questions
    perspective: Perspective
    baseline: Baseline  # --method baseline: single-stage UMD-Refexp-style scorer
    ros: Ros  # grounding_server node


SCHEMA = GroundingSettings
