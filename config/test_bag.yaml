# `./ingress make-test-bag`: the replay bag test/data/replay_inputs.bag (inputs: camera, speech).
scene_file: config/demo_scene.json   # the tabletop rendered into the frames
frames: 3                            # camera frames (each: bgr8 colour, 16UC1 depth, camera_info)
frame_period_s: 0.5                  # seconds between frames (all before the first utterance)
frame_id: kinect2_rgb_optical_frame  # header frame of the camera messages
start_s: 1000.0                      # bag time of the first message (any positive value)
utterances:                          # [seconds after the last frame, words on /ingress/utterance]
  - [1.0, "pick up the cup"]
  - [1.0, "no, the red cup on the left"]
  - [1.0, "put it on the plate"]
