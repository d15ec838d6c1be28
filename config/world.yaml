# Simulated tabletop (pybullet). Frame "world": origin on the floor under the table centre, z up.
# The robot sits at the near (-y) edge of the table; the user stands across it at +y.
physics_hz: 240                       # pybullet step rate (Hz)
settle_steps: 120                     # physics steps to let a new scene come to rest
table_urdf: table/table.urdf          # from pybullet_data
table_top_z: 0.625                    # height of the table top in world (m)
robot_base_xyz: [0.0, -0.42, 0.625]   # MICO base on the table edge (m)
robot_base_yaw: 1.5707963             # base yaw in world (rad): arm faces +y, across the table
workspace_x: [-0.30, 0.30]            # object centres are sampled in this x range (m)
workspace_y: [-0.20, 0.16]            # ... and this y range (m)
reach_min: 0.22                       # min horizontal distance of an object from the robot base (m)
reach_max: 0.56                       # max horizontal distance (m), inside the MICO's ~0.7 m reach
clearance: 0.025                      # free gap between object footprints (m): room for the fingers
min_objects: 1                        # smallest scene a user may ask for
max_objects: 15                       # largest scene that still fits uncluttered
default_objects: [3, 8]               # object-count range when none is given
label_probability: 0.5                # share of cans, boxes, bottles and jars given a brand label
min_visible_pixels: 60                # an object seen by fewer pixels makes the layout be resampled
camera_process: true                  # render in a child process that never stalls the physics
renderer: tiny                        # tiny | egl | auto (tiny: identical images on every machine)
camera:                               # simulated Kinect v2 (qhd stream of iai_kinect2)
  width: 960
  height: 540
  fx: 540.0
  fy: 540.0
  cx: 480.0
  cy: 270.0
  near: 0.1                           # clip planes (m)
  far: 4.0
  eye: [0.0, -0.66, 1.22]             # camera position in world (m), behind and above the robot
  target: [0.0, -0.02, 0.625]         # point the optical axis passes through (m)
  depth_noise_m: 0.0                  # std of Gaussian depth noise of the simulated sensor (m)
viewpoints:                           # perspective frames used for "my left" / "your right"
  user_view:  {eye: [0.0, 1.0, 1.45], target: [0.0, -0.02, 0.625]}   # the person, across the table
  robot_view: {eye: [0.0, -0.60, 1.10], target: [0.0, -0.02, 0.625]} # the robot, behind the table
randomise:                            # domain randomisation (dataset rendering); all zero = off
  light_jitter: 0.0                   # random change of light direction (unit-vector components)
  camera_jitter_m: 0.0                # random change of camera eye/target (m)
  table_tint: 0.0                     # random change of the table's colour (0..1)
