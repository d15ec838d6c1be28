# Kinova MICO (m1n6s200) in simulation: limits, planning margins, grasping. Frame mico_base: base.
home_q: [2.356, 1.15, 1.4, 6.141, 0.559, -0.676]  # rest pose, out of the table's view (rad)
max_velocity: [0.8, 0.8, 0.8, 1.2, 1.2, 1.2]      # joint velocity limits used for timing (rad/s)
max_acceleration: [2.0, 2.0, 2.0, 3.0, 3.0, 3.0]  # joint acceleration limits for timing (rad/s^2)
limit_margin: 0.05                    # plan at (1 - margin) of the limits (toppra overshoots a bit)
check_rate_hz: 1000                   # timed trajectories: limit checks at this rate (Hz)
table_check_hz: 250                   # ... and against the table, every link, at this rate (Hz)
toppra_gridpoints: 100                # toppra discretisation (more = slower, tighter)
sample_rate_hz: 100                   # rate of the points sent in a JointTrajectory (s^-1)
baseline_speed: 0.5                   # constant joint speed of the benchmark's baseline (rad/s)
arm_force: [40, 40, 40, 20, 20, 20]   # motor force limits at the joints (N m)
position_gain: 0.3                    # pybullet position-control gain of the arm motors
velocity_gain: 1.0                    # pybullet velocity gain of the arm motors
finger_open: 0.0                      # proximal finger angle when open (rad)
finger_closed: 1.45                   # proximal finger angle commanded to close (rad)
finger_force: 3.0                     # proximal finger motor force limit: the grip strength (N m)
finger_velocity: 1.5                  # finger closing speed (rad/s)
tip_angle: 0.0                        # the finger tips are held at this angle (rad)
finger_friction: 1.5                  # lateral friction of the finger pads
finger_spinning_friction: 0.05        # torsional pad friction: a gripped object does not swing
close_time: 1.0                       # time given to the fingers to close or open (s)
table_margin: 0.012                   # every link and fingertip stays this far above the table (m)
ik_iterations: 60                     # damped least-squares Newton steps per IK seed at most
ik_tolerance: 0.0003                  # IK position error accepted (m; 1 degree counts as 0.35 mm)
# IK seeds, turned to face each target: top grasps 0.30 / 0.45 m ahead, a leaning one 0.55 m (rad)
ik_seeds: [[2.919, 3.888, 1.278, 6.125, 0.617, 1.19], [3.006, 4.257, 2.333, 5.869, 1.442, 1.021],
           [3.015, 5.353, 4.642, -0.666, 2.153, 0.739]]
ik_restarts: 6                        # random IK restarts after the seeds fail (deterministic)
reach_iterations: 16                  # grasps are ranked by the pose error of this many IK steps
reach_tolerance: 0.03                 # ... those within this go first (m; 1 degree = 0.35 mm)
cartesian_steps: 6                    # IK waypoints on a straight approach or lift line
safe_height: 0.20                     # TCP height above the table for moves between objects (m)
pregrasp_height: 0.10                 # the straight descent starts this far above the grasp (m)
far_reach: 0.48                       # farther objects also get pads closing across the radius (m)
short_approach_ratio: 0.5             # out of reach, a straight approach this fraction as long is
                                      # tried (PutIt: then this fraction squared)
lift_height: 0.15                     # lift the object by this much after closing (m)
lift_back: 0.05                       # ... while moving this far back towards the robot (m)
top_tilts: [0.0, 0.35, 0.7, 1.0]           # top grasps lean this far from the robot if needed (rad)
lean_out_tilts: [0.35, 0.7, 1.0]      # far objects (far_reach): top grasps also turned out this far about the
                                      # axis across the line of reach, closing axis with them (rad)
grasp_depth: 0.035                    # top-down: TCP goes this far below the object's top (m)
min_tcp_height: 0.028                 # TCP stays this far above the table top (m)
low_object_height: 0.06               # lower objects: fingertips just above half height (m)
side_grasp_min_height: 0.14           # objects taller than this are grasped from the side (m)
side_grasp_fallback_height: 0.07     # this tall: a side grasp as the last candidate (m)
side_grasp_height_ratio: 0.45         # side grasp at this fraction of the object's height
side_standoff: 0.10                   # side grasp: straight approach of this length (m)
side_drop_height: 0.03                # ... or straight down from this high above its top (m)
clearance_grasps: [side, rim]         # these grasps are dropped for the next candidate where their way in passes
                                      # the depth points seen round the object (robot/clearance.py):
link_clearance: 0.045                 # ... every link's axis stays this far from them (m)
finger_clearance: 0.014               # ... and each finger's centre line (m; it is 2.2 x 1 cm across)
max_grasp_width: 0.15                 # the open hand spans this; wider objects: rim grasp (m)
rim_inset: 0.006                      # rim grasps close this far inside the object's outer edge (m)
rim_angles: [0.0, 0.7, -0.7, 1.4, -1.4, 3.1416] # rim grasps: angles from its nearest point (rad)
rim_depth: 0.012                      # rim grasps: the TCP this far below the object's top (m)
rim_round_width: 0.13                 # round objects this wide get the rim grasp (m)
rim_round_ratio: 1.15                 # ... round: footprint at most this elongated (ratio)
pad_grasps: true                      # objects the upright pads span are pinched between them
pad_min_overlap: 0.028                # pads cover this much of the object below its top (m)
palm_clearance: 0.005                 # pads: the palm's end stays this far above the object's top (m)
pad_sweep_slack: 0.25                 # fingertip floor allows closing this far past contact (rad)
finger_table_clearance: 0.004         # the fingers' lowest point stays this far above the table (m)
tip_pinch_grasps: true                # objects too wide for the pads: tip links alone, hand open
tip_pinch_min_height: 0.025           # tip pinch only for objects at least this tall (m)
tip_pinch_margin: 0.012               # tip pinch: opened tips pass this far outside the object (m)
tip_pinch_depth: 0.02                 # tip pinch: tip ends go this far below the object's top (m)
tip_pinch_squeeze: 0.5                # tip pinch: tips commanded this far past contact (rad)
preshape_margin: 0.015                # top grasp: the hand opens this far outside the object (m)
pick_retry: true                      # PickUp: fingers closed on nothing: look again, try once more
pick_retry_preshape_margin: 0.025     # ... the retry's preshape_margin (m)
round_ratio: 1.35                     # footprints at most this elongated: gripped from any side
minor_pad_ratio: 1.15                 # ... too wide for the pads, this elongated: pads across its short side
flat_box_height: 0.035                # ... unless lower than this (m)
box_fill: 0.9                         # ... and filling this share of their extents' box (a book)
neighbour_window_px: 60               # points this far round the box are checked for fingers (px)
hold_min_gap: 0.002                   # held: the fingers' inner faces stopped this far apart (m)
hold_stall: 0.05                      # ... and the closing joints stopped this short (rad)
hold_check_time: 1.0                  # after lifting, the object must stay held for this long (s)
lifted_min: 0.05                      # an object counts as lifted when it rose this much (m)
place_in_hand_offset: true            # PutIt corrects for an object held off-centre (finger angles)
rim_hangs: true                       # PutIt: a rim-held object hangs with its centre of mass under
                                      # the fingers; that point goes over the target (false: rigid)
rim_hang_clearance: 0.03              # PutIt: a rim-held object drops from this + its width (m)
place_check_grasps: [rim]             # PutIt: objects held so are looked at again after letting go
                                      # and pushed onto the target if off; [] = never
view_depth_topic: kinect2/qhd/image_depth_rect  # mico_executor: depth the placement check uses
view_info_topic: kinect2/qhd/camera_info   # mico_executor node: its intrinsics
view_timeout: 3.0                     # mico_executor: wait for a depth frame after the goal (s)
trajectory_action: mico/follow_joint_trajectory  # mico_executor: the arm's trajectory action
gripper_action: ""                    # mico_executor: the fingers' action ("" = trajectory_action)
driver_joint_names: []                # mico_executor: the driver's names for mico_joint_1..6,
                                      # finger_1/2[, tip_1/2] ("-" = none; [] = ours)
wait_for_driver: 30.0                 # mico_executor: says what is missing after this, waits on (s)
place_tolerance: 0.005                # placement check: this close to the target is left (m)
place_pushes: 3                       # placement check: at most this many pushes, each looked at
place_check_radius: 0.25              # placement check: search radius beyond the object's own (m)
place_check_height: 0.06              # placement check: ... and up to this above the table (m)
place_check_size_tolerance: 0.35      # placement check: blob width off by more: not it (share)
place_check_cell: 0.005                # placement check: top-view cell for a shared blob (m)
place_check_disc_fill: 0.9            # ... at least this share of the disc's cells filled
place_check_disc_free: 0.5            # ... and this share of a ring just outside it empty
place_check_blobs: 4                  # placement check: at most this many blobs near the target
push_tip_height: 0.014                # pushing: fingertips this high above the table (m)
push_tip_length: 0.016                # pushing: fingertip ends this far from the TCP (m)
push_standoff: 0.04                   # pushing: the hand comes down this far outside the wall (m)
push_contact: 0.012                   # pushing: from the TCP to the closed fingers' front face (m)
push_inside_wall_ratio: 0.75          # pushing from inside: inner wall at this share of the radius
push_speed_scale: 0.3                 # pushing: velocity and acceleration limits times this
push_descent_heights: [0.10, 0.05, 0.025]  # pushing: straight descent from the first in reach (m)
place_clearance: 0.01                 # PutIt releases the bottom this far above the surface (m)
place_side_gap: 0.05                  # "left of the box": gap from the box's side (m)
point_height: 0.25                    # PointAt: hand height above the target (m)
point_offset: 0.10                    # PointAt: hand this far back from the target (m)
busy_wait: 5.0                        # a goal waits this long for an arm still stopping (s)
stop_time: 0.2                        # a cancel must stop the arm within this simulated time (s)
settle_time: 0.15                     # after a trajectory, wait this long for the motors (s)
goal_tolerance: 0.02                  # arm joints end within this of the last point (rad)
segment_min_points: 20                # fewest pixels in a box that make an object (else refused)
self_filter_radius: 0.075             # depth points this close to the arm's links are the arm (m)
extent_trim_points: 3                 # extents: points dropped at each end of the footprint spread
rect_axes_ratio: 0.9                  # extents: min-area box axes if under this share of PCA's box
round_completion: true                # round objects: centre and width from a circle on the outline
round_fit_min_vertices: 8             # ... only with at least this many convex-hull vertices
round_fit_max_rms: 0.0006             # ... and a circle fit within this rms (m)
round_fit_width_tolerance: 0.15       # ... and a diameter within this fraction of the seen width
table_band: 0.006                     # points lower than this above the table top are table (m)
segment_merge_gap: 0.012             # depth-edge parts of one box closer than this are one (m)
depth_edge: 0.015                     # a bigger depth jump between pixels separates objects (m)
joint_state_hz: 100                   # /joint_states rate of the simulated driver (Hz)
workspace:                            # goal points refused before planning (robot/safety.py), base
  keepout_radius: 0.12                # nothing nearer the base's vertical axis than this (m)
  below_table_tolerance: 0.01         # a goal point this far below the table top is refused (m)
  shoulder_height: 0.2755             # joint 2 (shoulder) above the base (m)
  max_reach: 0.70                     # goal points farther from the shoulder are out of reach (m)
  max_horizontal_reach: 0.65          # ... or farther than this from the base axis (m)
