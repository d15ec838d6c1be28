"""Settings of config/mico.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple, Union

Joints = Tuple[float, float, float, float, float, float]  # the six arm joints, mico_joint_1..6


@dataclass(frozen=True)
class Workspace:
    """workspace: goal points refused before planning (robot/safety.py), in the frame mico_base."""
    keepout_radius: float  # nothing nearer the base's vertical axis than this (m)
    below_table_tolerance: float  # a goal point this far below the table top is refused (m)
    shoulder_height: float  # joint 2 (shoulder) above the base (m)
    max_reach: float  # goal points farther from the shoulder are out of reach (m)
    max_horizontal_reach: float  # ... or farther than this from the base axis (m)


@dataclass(frozen=True)
class MicoSettings:
    """config/mico.yaml: the Kinova MICO (m1n6s200) in simulation: limits, planning margins, grasping."""
    home_q: Joints  # rest pose, out of the table's view (rad)
    max_velocity: Joints  # joint velocity limits used for timing (rad/s)
    max_acceleration: Joints  # joint acceleration limits for timing (rad/s^2)
    limit_margin: float  # plan at (1 - margin) of the limits (toppra overshoots a bit)
    check_rate_hz: int  # timed trajectories: limit checks at this rate (Hz)
    table_check_hz: int  # ... and against the table, every link, at this rate (Hz)
    toppra_gridpoints: int  # toppra discretisation (more = slower, tighter)
    sample_rate_hz: int  # rate of the points sent in a JointTrajectory (s^-1)
    baseline_speed: float  # constant joint speed of the benchmark's baseline (rad/s)
    arm_force: Joints  # motor force limits at the joints (N m)
    position_gain: float  # pybullet position-control gain of the arm motors
    velocity_gain: float  # pybullet velocity gain of the arm motors
    finger_open: float  # proximal finger angle when open (rad)
    finger_closed: float  # proximal finger angle commanded to close (rad)
    finger_force: float  # proximal finger motor force limit: the grip strength (N m)
    finger_velocity: float  # finger closing speed (rad/s)
    tip_angle: float  # the finger tips are held at this angle (rad)
    finger_friction: float  # lateral friction of the finger pads
    finger_spinning_friction: float  # torsional pad friction: a gripped object does not swing
    close_time: float  # time given to the fingers to close or open (s)
    table_margin: float  # every link and fingertip stays this far above the table (m)
    ik_iterations: int  # damped least-squares Newton steps per IK seed at most
    ik_tolerance: float  # IK position error accepted (m; 1 degree counts as 0.35 mm)
    # IK seeds, turned to face each target: top grasps 0.30 / 0.45 m ahead, a leaning one 0.55 m (rad)
    ik_seeds: Tuple[Joints, ...]
    ik_restarts: int  # random IK restarts after the seeds fail (deterministic)
    reach_iterations: int  # grasps are ranked by the pose error of this many IK steps
    reach_tolerance: float  # ... those within this go first (m; 1 degree = 0.35 mm)
    cartesian_steps: int  # IK waypoints on a straight approach or lift line
    safe_height: float  # TCP height above the table for moves between objects (m)
    pregrasp_height: float  # the straight descent starts this far above the grasp (m)
    far_reach: float  # farther objects also get pads closing across the radius (m)
    # out of reach, a straight approach this fraction as long is tried (PutIt: then this fraction squared)
    short_approach_ratio: float
    lift_height: float  # lift the object by this much after closing (m)
    lift_back: float  # ... while moving this far back towards the robot (m)
    top_tilts: Tuple[float, ...]  # top grasps lean this far from the robot if needed (rad)
    # far objects (far_reach): top grasps also turned out this far about the axis across the line of reach,
    # closing axis with them (rad)
    lean_out_tilts: Tuple[float, ...]
    grasp_depth: float  # top-down: TCP goes this far below the object's top (m)
    min_tcp_height: float  # TCP stays this far above the table top (m)
    low_object_height: float  # lower objects: fingertips just above half height (m)
    side_grasp_min_height: float  # objects taller than this are grasped from the side (m)
    side_grasp_fallback_height: float  # this tall: a side grasp as the last candidate (m)
    side_grasp_height_ratio: float  # side grasp at this fraction of the object's height
    side_standoff: float  # side grasp: straight approach of this length (m)
    side_drop_height: float  # ... or straight down from this high above its top (m)
    # these grasps are dropped for the next candidate where their way in passes the depth points seen round the
    # object (robot/clearance.py):
    clearance_grasps: Tuple[str, ...]
    link_clearance: float  # ... every link's axis stays this far from them (m)
    finger_clearance: float  # ... and each finger's centre line (m; it is 2.2 x 1 cm across)
    max_grasp_width: float  # the open hand spans this; wider objects: rim grasp (m)
    rim_inset: float  # rim grasps close this far inside the object's outer edge (m)
    rim_angles: Tuple[float, ...]  # rim grasps: angles from its nearest point (rad)
    rim_depth: float  # rim grasps: the TCP this far below the object's top (m)
    rim_round_width: float  # round objects this wide get the rim grasp (m)
    rim_round_ratio: float  # ... round: footprint at most this elongated (ratio)
    pad_grasps: bool  # objects the upright pads span are pinched between them
    pad_min_overlap: float  # pads cover this much of the object below its top (m)
    palm_clearance: float  # pads: the palm's end stays this far above the object's top (m)
    pad_sweep_slack: float  # fingertip floor allows closing this far past contact (rad)
    finger_table_clearance: float  # the fingers' lowest point stays this far above the table (m)
    tip_pinch_grasps: bool  # objects too wide for the pads: tip links alone, hand open
    tip_pinch_min_height: float  # tip pinch only for objects at least this tall (m)
    tip_pinch_margin: float  # tip pinch: opened tips pass this far outside the object (m)
    tip_pinch_depth: float  # tip pinch: tip ends go this far below the object's top (m)
    tip_pinch_squeeze: float  # tip pinch: tips commanded this far past contact (rad)
    preshape_margin: float  # top grasp: the hand opens this far outside the object (m)
    pick_retry: bool  # PickUp: fingers closed on nothing: look again, try once more
    pick_retry_preshape_margin: float  # ... the retry's preshape_margin (m)
    round_ratio: float  # footprints at most this elongated: gripped from any side
    minor_pad_ratio: float  # ... too wide for the pads, this elongated: pads across its short side
    flat_box_height: float  # ... unless lower than this (m)
    box_fill: float  # ... and filling this share of their extents' box (a book)
    neighbour_window_px: int  # points this far round the box are checked for fingers (px)
    hold_min_gap: float  # held: the fingers' inner faces stopped this far apart (m)
    hold_stall: float  # ... and the closing joints stopped this short (rad)
    hold_check_time: float  # after lifting, the object must stay held for this long (s)
    lifted_min: float  # an object counts as lifted when it rose this much (m)
    place_in_hand_offset: bool  # PutIt corrects for an object held off-centre (finger angles)
    # PutIt: a rim-held object hangs with its centre of mass under the fingers; that point goes over the target
    # (false: rigid)
    rim_hangs: bool
    rim_hang_clearance: float  # PutIt: a rim-held object drops from this + its width (m)
    # PutIt: objects held so are looked at again after letting go and pushed onto the target if off; [] = never
    place_check_grasps: Tuple[str, ...]
    view_depth_topic: str  # mico_executor: depth the placement check uses
    view_info_topic: str  # mico_executor node: its intrinsics
    view_timeout: float  # mico_executor: wait for a depth frame after the goal (s)
    trajectory_action: str  # mico_executor: the arm's trajectory action
    gripper_action: str  # mico_executor: the fingers' action ("" = trajectory_action)
    # mico_executor: the driver's names for mico_joint_1..6, finger_1/2[, tip_1/2] ("-" = none; [] = ours)
    driver_joint_names: Union[Tuple[str, ...], str]
    wait_for_driver: float  # mico_executor: says what is missing after this, waits on (s)
    place_tolerance: float  # placement check: this close to the target is left (m)
    place_pushes: int  # placement check: at most this many pushes, each looked at
    place_check_radius: float  # placement check: search radius beyond the object's own (m)
    place_check_height: float  # placement check: ... and up to this above the table (m)
    place_check_size_tolerance: float  # placement check: blob width off by more: not it (share)
    place_check_cell: float  # placement check: top-view cell for a shared blob (m)
    place_check_disc_fill: float  # ... at least this share of the disc's cells filled
    place_check_disc_free: float  # ... and this share of a ring just outside it empty
    place_check_blobs: int  # placement check: at most this many blobs near the target
    push_tip_height: float  # pushing: fingertips this high above the table (m)
    push_tip_length: float  # pushing: fingertip ends this far from the TCP (m)
    push_standoff: float  # pushing: the hand comes down this far outside the wall (m)
    push_contact: float  # pushing: from the TCP to the closed fingers' front face (m)
    push_inside_wall_ratio: float  # pushing from inside: inner wall at this share of the radius
    push_speed_scale: float  # pushing: velocity and acceleration limits times this
    push_descent_heights: Tuple[float, ...]  # pushing: straight descent from the first in reach (m)
    place_clearance: float  # PutIt releases the bottom this far above the surface (m)
    place_side_gap: float  # "left of the box": gap from the box's side (m)
    point_height: float  # PointAt: hand height above the target (m)
    point_offset: float  # PointAt: hand this far back from the target (m)
    busy_wait: float  # a goal waits this long for an arm still stopping (s)
    stop_time: float  # a cancel must stop the arm within this simulated time (s)
    settle_time: float  # after a trajectory, wait this long for the motors (s)
    goal_tolerance: float  # arm joints end within this of the last point (rad)
    segment_min_points: int  # fewest pixels in a box that make an object (else refused)
    self_filter_radius: float  # depth points this close to the arm's links are the arm (m)
    extent_trim_points: int  # extents: points dropped at each end of the footprint spread
    rect_axes_ratio: float  # extents: min-area box axes if under this share of PCA's box
    round_completion: bool  # round objects: centre and width from a circle on the outline
    round_fit_min_vertices: int  # ... only with at least this many convex-hull vertices
    round_fit_max_rms: float  # ... and a circle fit within this rms (m)
    round_fit_width_tolerance: float  # ... and a diameter within this fraction of the seen width
    table_band: float  # points lower than this above the table top are table (m)
    segment_merge_gap: float  # depth-edge parts of one box closer than this are one (m)
    depth_edge: float  # a bigger depth jump between pixels separates objects (m)
    joint_state_hz: int  # /joint_states rate of the simulated driver (Hz)
    workspace: Workspace  # goal points refused before planning (robot/safety.py), base


SCHEMA = MicoSettings
