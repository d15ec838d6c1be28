# Kinova MICO (m1n6s200) in simulation: limits, planning margins, grasping. Frames: "mico_base" = robot base.
home_q: [2.356, 1.15, 1.4, 6.141, 0.559, -0.676]  # rest pose, raised up and back to the right of the base: out of the camera's view of the table (only the shoulder shows) (rad)
max_velocity: [0.8, 0.8, 0.8, 1.2, 1.2, 1.2]      # joint velocity limits used for timing (rad/s)
max_acceleration: [2.0, 2.0, 2.0, 3.0, 3.0, 3.0]  # joint acceleration limits used for timing (rad/s^2)
limit_margin: 0.05                    # plan at (1 - margin) of the limits; toppra overshoots slightly between gridpoints
check_rate_hz: 1000                   # every timed trajectory is sampled at this rate and checked against the limits
table_check_hz: 250                   # ... and at this rate against the table (every link; at most ~2 mm of TCP travel between samples)
toppra_gridpoints: 100                # toppra discretisation (more = slower, tighter)
sample_rate_hz: 100                   # rate of the points sent in a JointTrajectory (s^-1)
baseline_speed: 0.5                   # untimed constant joint speed the benchmark compares against (rad/s)
arm_force: [40, 40, 40, 20, 20, 20]   # motor force limits at the joints (N m)
position_gain: 0.3                    # pybullet position-control gain of the arm motors
velocity_gain: 1.0                    # pybullet velocity gain of the arm motors
finger_open: 0.0                      # proximal finger angle when open (rad)
finger_closed: 1.45                   # proximal finger angle commanded to close (stalls on the object) (rad)
finger_force: 3.0                     # proximal finger motor force limit: the grip strength (N m)
finger_velocity: 1.5                  # finger closing speed (rad/s)
tip_angle: 0.0                        # the finger tips are held at this angle (rad)
finger_friction: 1.5                  # lateral friction of the finger pads
finger_spinning_friction: 0.05        # torsional friction of the pads: stops a gripped object swinging about the closing axis
close_time: 1.0                       # time given to the fingers to close or open (s)
table_margin: 0.012                   # every link and fingertip stays this far above the table top (m)
ik_iterations: 60                     # damped least-squares Newton steps per IK seed at most
ik_tolerance: 0.0003                  # IK position error accepted (m; 1 degree counts as 0.35 mm)
ik_seeds: [[2.919, 3.888, 1.278, 6.125, 0.617, 1.19], [3.006, 4.257, 2.333, 5.869, 1.442, 1.021], [3.015, 5.353, 4.642, -0.666, 2.153, 0.739]]  # arm shapes of top grasps 0.30 / 0.45 m ahead and a leaning one 0.55 m ahead: IK seeds, turned to face each target (rad)
ik_restarts: 6                        # random IK restarts tried after the given seeds fail (deterministic)
cartesian_steps: 6                    # IK waypoints on a straight approach or lift line
safe_height: 0.20                     # TCP height above the table for moves between objects (m)
pregrasp_height: 0.10                 # TCP starts its straight descent this far above the grasp point (m)
far_reach: 0.48                       # objects farther than this from the base also get pads closing across the radial direction (m)
short_approach_ratio: 0.5             # when the pre-grasp (or the point above a place) is out of reach, try a straight line this fraction as long (PutIt then also this fraction squared)
lift_height: 0.15                     # lift the object by this much after closing (m)
lift_back: 0.05                       # ... while moving this far back towards the robot (m)
top_tilts: [0.0, 0.35, 0.7, 1.0]           # top grasps lean this much away from the robot when upright is out of reach (rad)
grasp_depth: 0.035                    # top-down: TCP goes this far below the object's top (m)
min_tcp_height: 0.028                 # TCP never goes below the table top + this (m): fingertips clear the table
low_object_height: 0.06               # objects lower than this are gripped with the fingertips just above their half height (m)
side_grasp_min_height: 0.14           # objects taller than this are grasped from the side (m)
side_grasp_fallback_height: 0.07     # objects at least this tall get a side grasp as the last candidate (far ones) (m)
side_grasp_height_ratio: 0.45         # side grasp at this fraction of the object's height
side_standoff: 0.10                   # side grasp: straight approach of this length (m)
max_grasp_width: 0.15                 # the open hand spans this much (m): wider objects are grasped by their rim
rim_inset: 0.012                      # rim grasps close this far inside the object's outer edge (m)
rim_round_width: 0.13                 # circular objects at least this wide that pads and the tip pinch cannot span get the rim grasp, not fingertips across them (m)
rim_round_ratio: 1.15                 # ... circular: footprint at most this elongated (plates measure ~1.0, books ~1.36)
pad_grasps: true                      # objects the upright finger pads can span are pinched between them (tips curled in)
pad_min_overlap: 0.028                # pads cover at least this much of the object below its top (m)
pad_sweep_slack: 0.25                 # the fingertip floor allows for the fingers closing this far past the expected contact (rad)
finger_table_clearance: 0.004         # the lowest point of the fingers stays this far above the table (m)
tip_pinch_grasps: true                # objects too wide for the pads are pinched by the tip links alone, hand fully open
tip_pinch_min_height: 0.025           # tip pinch only for objects at least this tall (m)
tip_pinch_margin: 0.012               # tip pinch: the opened tips pass this far outside the object (m)
tip_pinch_depth: 0.02                 # tip pinch: the tip ends go this far below the object's top (lower than 1.2 cm, medium bowls swung out) (m)
tip_pinch_squeeze: 0.5                # tip pinch: the tips are commanded this far past the contact angle (they stall on the object) (rad)
preshape_margin: 0.015                # before a top grasp the hand opens only enough to pass this far outside the object (m)
pick_retry: true                      # PickUp: when the fingers closed on nothing, look again (clear of the view) and try once more
pick_retry_preshape_margin: 0.025     # ... with the hand opened this far outside the object before a top grasp (m; wider shifts objects in the hand, so only for the retry)
round_ratio: 1.35                     # objects whose footprint is at most this elongated may be gripped from any side
neighbour_window_px: 60               # points this many pixels round the box are checked for where the fingers land
hold_min_gap: 0.002                   # something is held when the fingers' inner faces stopped at least this far apart (m)
hold_stall: 0.05                      # ... and the closing joints stopped at least this short of their targets (rad)
hold_check_time: 1.0                  # after lifting, the object must stay held for this long (s)
lifted_min: 0.05                      # an object counts as lifted when it rose this much (m)
place_in_hand_offset: true            # PutIt also corrects for an object held off-centre between the fingers (from the finger angles); the grasp point's offset from the object's centre is always corrected
rim_hangs: true                       # PutIt: an object held by its rim hangs from the fingers with its centre of mass under them (a pinch of a thin rim holds no torque): that point goes over the target, lowered from high enough to hang clear (else as if held rigidly)
rim_hang_clearance: 0.03              # PutIt: a rim-held object is lowered from this far plus its width above its release point (it hangs below the fingers) (m)
place_check_grasps: [rim]             # PutIt: objects held with these grasps are looked at again after letting go and pushed onto the target if off (a plate hanging from its rim lands 2-17 cm short); [] = never
view_depth_topic: /kinect2/qhd/image_depth_rect  # mico_executor node: the live depth stream the placement check looks at
view_info_topic: /kinect2/qhd/camera_info   # mico_executor node: its intrinsics
view_timeout: 3.0                     # mico_executor node: wait this long for a depth frame newer than the request (s)
trajectory_action: mico/follow_joint_trajectory  # mico_executor node: the arm's control_msgs/FollowJointTrajectory action
gripper_action: ""                    # mico_executor node: the fingers' trajectory action ("" = trajectory_action)
driver_joint_names: []                # mico_executor node: the driver's names for mico_joint_1..6, finger_1/2[, tip_1/2] ("-" = none; [] = ours)
wait_for_driver: 30.0                 # mico_executor node: says what is missing after this long, then waits on (s)
place_tolerance: 0.005                # placement check: an object seen this close to the target is left (m)
place_pushes: 3                       # placement check: at most this many pushes, each followed by another look
place_check_radius: 0.25              # placement check: the object is looked for this far round the target, beyond its own radius (m)
place_check_height: 0.06              # placement check: ... and up to this height above the table (m)
place_check_size_tolerance: 0.35      # placement check: a blob whose width is off the held object's by more than this share is not it
place_check_cell: 0.005                # placement check: top-view cell size for finding a round object inside a blob it shares with a neighbour (m)
place_check_disc_fill: 0.9            # ... the object's disc must have at least this share of its cells filled with points
place_check_disc_free: 0.5            # ... and at least this share of a ring just outside the disc empty (its own edge, not a disc inside a larger flat object)
place_check_blobs: 4                  # placement check: at most this many depth blobs near the target are tried
push_tip_height: 0.014                # pushing: the closed fingertips move this high above the table, where a plate's raised rim wall is steep (m)
push_tip_length: 0.016                # pushing: the closed fingertips' ends lie this far from the TCP along the approach axis (m)
push_standoff: 0.04                   # pushing: the hand comes down this far outside the object's wall (m)
push_contact: 0.012                   # pushing: from the TCP to the closed fingers' front face (m)
push_inside_wall_ratio: 0.75          # pushing from inside (the object landed beyond the target): its inner wall meets the fingertips this share of its radius from its centre (plates ~0.75)
push_speed_scale: 0.3                 # pushing: joint velocity and acceleration limits times this, so that the object does not slide on
push_descent_heights: [0.10, 0.05, 0.025]  # pushing: the hand comes straight down from this high above the push start, the first that is in reach (m)
place_clearance: 0.01                 # PutIt releases the object with its bottom this far above the target surface (m)
place_side_gap: 0.05                  # "left of the box": gap between the box side and the placed object (m)
point_height: 0.25                    # PointAt: hand height above the target (m)
point_offset: 0.10                    # PointAt: hand sits this far back from the target towards the robot (m)
busy_wait: 5.0                        # a goal that arrives while another action is still stopping waits this long for the arm (s)
stop_time: 0.2                        # a cancel must stop the arm within this simulated time (s)
settle_time: 0.15                     # after a trajectory ends, wait this long for the motors to settle (s)
goal_tolerance: 0.02                  # arm joints must end within this of the trajectory's last point (rad)
segment_min_points: 20                # fewest pixels inside a box that make an object (else the goal is rejected)
self_filter_radius: 0.075             # depth points this close to the arm's own links (at its current joints) are the robot, not the object (m)
extent_trim_points: 3                 # object extents: this many points are dropped at each end of the footprint spread (stray pixels)
round_completion: true                # a round object's footprint centre and width come from a circle fitted to its near outline (the camera sees only its near half)
round_fit_min_vertices: 8             # ... only when that outline has at least this many convex-hull vertices (boxes have a few corners)
round_fit_max_rms: 0.0006             # ... and the circle fits them within this rms (m; round objects fit within 0.5 mm, mugs with handles, teddies and ducks 1-3 mm)
round_fit_width_tolerance: 0.15       # ... and its diameter is within this fraction of the width seen across the view
table_band: 0.006                     # points lower than this above the table top are table, not object (m)
segment_merge_gap: 0.012             # depth-edge components of one box closer than this in 3-D are one object (a cup's wall and its inside) (m)
depth_edge: 0.015                     # a depth jump bigger than this between neighbouring pixels separates two objects (m)
joint_state_hz: 100                   # /joint_states rate of the simulated driver (Hz)
workspace:                            # goal points the arm refuses before planning (robot/safety.py), base frame
  keepout_radius: 0.12                # nothing nearer the base's vertical axis than this: base, column, straight above (m)
  below_table_tolerance: 0.01         # a goal point more than this below the table top is refused (m)
  shoulder_height: 0.2755             # joint 2 (shoulder) above the base (m)
  max_reach: 0.70                     # goal points farther than this from the shoulder are out of reach (m)
  max_horizontal_reach: 0.65          # ... or farther than this from the base axis (m)
