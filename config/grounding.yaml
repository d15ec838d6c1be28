# INGRESS grounding pipeline (./ingress ground, grounding_server node). Paper constants are marked (paper).
slstm_model: models/slstm.pt          # S-LSTM checkpoint (relative to the package root)
rlstm_model: models/rlstm.pt          # R-LSTM checkpoint (its pair loss adds the landmark prior at the weight it was trained with: training.yaml rlstm.landmark_prior)
threads: 2                            # torch CPU threads
max_expression_chars: 300             # longer expressions are refused (the networks read at most 15 words anyway)
max_proposals: 100                    # more boxes than this are refused
min_box_side: 2                       # boxes narrower or shorter than this (pixels) are refused
min_known_word_share: 0.01            # an expression none of whose words the S-LSTM knows is refused
proposals:                            # automatic proposals (when no boxes are given)
  nms_iou: 0.7                        # non-maximum suppression between proposals (paper)
  score_threshold: 0.05               # final output threshold on a proposal's score (paper)
  plane_distance_m: 0.012             # RANSAC inlier distance to the table plane (m)
  plane_iterations: 200               # RANSAC iterations for the table plane
  min_height_m: 0.004                 # points at least this high above the plane belong to objects (m)
  edge_m: 0.02                        # depth steps larger than this between neighbouring pixels separate objects (m); dev set seed 3 (testA/B-like, 60 scenes), auto proposals: 0.03 / 0.025 / 0.02 -> 81.4 / 82.5 / 83.0 % (given boxes 84.9), touching cups and jars no longer merge
  max_height_m: 0.5                   # ... and at most this high (m)
  min_pixels: 150                     # connected regions with fewer pixels are dropped
  merge_m: 0.060                      # regions whose centres are closer than this on the table plane are one object (m)
  max_depth_m: 2.5                    # ignore depth readings beyond this (m)
  rgb_colour_distance: 38.0           # RGB-only: Lab distance from the table/background colour that counts as object
  rgb_border_px: 8                    # RGB-only: image border used to estimate the background colour
referent_phrase:                      # the referent's own words of a relational expression (grounding/referent_phrase.py)
  use: landmark                       # landmark: the S-LSTM CEL and METEOR of both stages score only them ("the red cup" of "the red cup left of the bowl", "the jar" of "the second jar from the right") for expressions with a landmark phrase or a relation word right after "the"; none: the whole expression (the paper). Val 1200: all 76.2 -> 85.0 % (landmark phrases), 86.3 -> 87.2 (leading relation words too)
  stop_words: [to, "on", in, at, of, from, near, nearest, nearer, closest, closer, farthest, furthest, farther, further, most, left, right, next, adjacent, beside, behind, between, by, that, which, who, positioned, set, placed, standing, stands, sitting, lying, counting, neighbouring, alongside, beyond, than, first, second, third, fourth, last, central, middle]  # a word that ends the referent's phrase
  min_words: 2                        # shorter heads ("the" of "the closest of the two cups") leave the whole expression
  position_words: [leftmost, rightmost, frontmost, backmost, front, back, rearmost, foremost, far, end, side, edge, corner]  # with stop_words: an expression with none of these is plain self-referential (relational_stage.self_weight_plain)
self_stage:
  cel_scale: 1.0                      # CEL is divided by this before clustering (nats per word)
  meteor_weight: 1.0                  # METEOR's weight against CEL in clustering and ranking
  min_cluster_gap: 0.35               # K-means clusters closer than this (normalised units) are merged: all relevant
  beam: 1                             # decoding width of the captions compared by METEOR (1 = greedy)
relational_stage:
  landmark_margin: 1.0                # contexts whose landmark prior is more than this behind the best region's are not paired (0 = keep all; val 1200: 76.0 -> 76.2 %, 20 objects 48 -> 37 ms)
  context_regions: all                # contexts Rc: "relevant" (R' only, the paper) or "all" regions, plus the whole image; all since
                                      # R-LSTM R' is the description pool, so landmarks lie outside it (val 600: 63.2 vs 62.5 %)
  self_weight: 2.0                    # the referent's S-LSTM CEL (of its own phrase, referent_phrase) is added to each pair's R-LSTM CEL with this weight (expressions with a landmark phrase). Val 1200 with the head phrase: 1 / 2 / 3 / 5 -> 79.2 / 79.8 / 79.8 / 79.2 % (first stage on the whole expression)
  self_weight_no_landmark: 2.0        # ... without a landmark phrase ("the red jar", "the leftmost cup"; landmark_prior.py). Full val: all / relational / self 67.4 / 53.0 / 85.6 % at 1, 70.0 / 53.7 / 90.6 at 2 (both weights 2: 69.6 / 53.0 / 90.6)
  self_weight_plain: 25.0             # ... for plain self-referential expressions ("the small red cup"; no relation or position word, referent_phrase): the S-LSTM decides, the R-LSTM only breaks near-ties. Val 1200 self 89.7 / 90.7 / 91.6 / 92.0 % at 2 / 5 / 10 / 25, dev set seed 3 self 88.7 -> 92.4 %, its questions 1.26 -> 1.18
  cel_scale: 1.0                      # as self_stage
  meteor_weight: 1.0                  # as self_stage
  min_cluster_gap: 0.35               # as self_stage
questions:
  informative_meteor: 0.25            # a caption is informative if its mean METEOR against the others' is below this (paper)
  beam: 1                             # decoding width for the captions used in questions (1 = greedy, batched)
  template: "Do you mean {}?"         # question template (paper)
perspective:
  user_words: [my, mine, me, our, ours, i]        # possessives selecting the user's viewpoint (user_view frame)
  robot_words: [your, yours, you]                 # possessives selecting the robot's viewpoint (robot_view frame)
  centroid_inner: 0.5                 # share of the box (centred) whose depth points give the 3-D centroid
baseline:                             # --method baseline: single-stage UMD-Refexp-style scorer
  max_contexts: 9                     # context objects sampled at random per referent (paper)
  seed: 0                             # seed of that sampling
ros:                                  # grounding_server node
  image_topic: /kinect2/qhd/image_color_rect   # colour stream used when a request has no image
  depth_topic: /kinect2/qhd/image_depth_rect   # registered depth stream
  info_topic: /kinect2/qhd/camera_info         # intrinsics
  max_image_age_s: 10.0               # a latest frame older than this is "no recent image", never used (the simulated Kinect renders ~1 frame/s, stamped before its ~1 s render; on a loaded CPU frames get 5 s old)
  depth_frames_kept: 4                # the last this many depth frames are kept, to pair the latest colour frame with its own depth
  depth_wait_s: 1.5                   # wait this long for the depth frame of the latest colour frame (it can arrive after it) (s)
  tf_timeout_s: 0.3                   # wait this long for the user_view / robot_view transforms
  user_frame: user_view               # tf frame of the user's viewpoint
  robot_frame: robot_view             # tf frame of the robot's viewpoint
  self_filter_radius: 0.07            # live-camera depth points this close to a robot link (tf) are the robot, not an object (m)
  self_filter_links:                  # tf frames joined by the link segments of the self-filter ([] = off)
    - [mico_base, mico_link_1]
    - [mico_link_1, mico_link_2]
    - [mico_link_2, mico_link_3]
    - [mico_link_3, mico_link_4]
    - [mico_link_4, mico_link_5]
    - [mico_link_5, mico_link_6]
    - [mico_link_6, mico_end_effector]
    - [mico_end_effector, mico_tcp]
    - [mico_end_effector, mico_link_finger_tip_1]
    - [mico_end_effector, mico_link_finger_tip_2]
