# Topics `./ingress record` puts in a bag (camera, speech, grounding, dialogue state, arm, tf).
topics:
  - /kinect2/qhd/image_color_rect
  - /kinect2/qhd/image_depth_rect
  - /kinect2/qhd/camera_info
  - /ingress/utterance
  - /ingress/say
  - /ingress/dialogue_state
  - /ingress/grounding_result
  - /joint_states
  - /tf
  - /tf_static
