# INGRESS grounding pipeline (./ingress ground, grounding_server node). (paper): from the paper.
slstm_model: models/slstm.pt          # S-LSTM checkpoint (relative to the package root)
rlstm_model: models/rlstm.pt          # R-LSTM checkpoint (it carries its landmark-prior weight)
threads: 1                            # torch CPU threads per query: 1, because the networks' many small steps
                                      # stall when a second thread waits on a core another process holds
device: auto  # auto | cpu | cuda: where the networks run (auto: CUDA when torch sees a GPU)
max_expression_chars: 300             # longer expressions are refused (characters)
max_proposals: 100                    # more boxes than this are refused
min_box_side: 2                       # boxes narrower or shorter than this (pixels) are refused
depth_range_m: [0.05, 20.0]           # depth readings outside this range count as missing (m)
min_known_word_share: 0.01            # fewer of its words known to the S-LSTM: refused
proposals:                            # automatic proposals (when no boxes are given)
  nms_iou: 0.7                        # non-maximum suppression between proposals (paper)
  score_threshold: 0.05               # final output threshold on a proposal's score (paper)
  plane_distance_m: 0.012             # RANSAC inlier distance to the table plane (m)
  plane_iterations: 200               # RANSAC iterations for the table plane
  min_height_m: 0.004                 # points at least this high above the plane are objects (m)
  edge_m: 0.02                        # a depth step over this between pixels splits objects (m)
  max_height_m: 0.5                   # ... and at most this high (m)
  min_pixels: 150                     # connected regions with fewer pixels are dropped
  merge_m: 0.060                      # regions with centres closer than this are one object (m)
  max_depth_m: 2.5                    # ignore depth readings beyond this (m)
  rgb_colour_distance: 38.0           # RGB-only: Lab distance from the background that is object
  rgb_border_px: 8                    # RGB-only: image border giving the background (pixels)
referent_phrase:                      # a relational expression's words for its referent alone
  # landmark: with a landmark phrase or a relation word after "the", both stages' S-LSTM CEL and
  # METEOR score only these words ("the red cup" of "the red cup left of the bowl"); none: the
  # whole expression (the paper)
  use: landmark
  # words that end the referent's phrase
  stop_words: [to, "on", in, at, of, from, near, nearest, nearer, closest, closer, farthest,
               furthest, farther, further, most, left, right, next, adjacent, beside, behind,
               between, by, that, which, who, positioned, set, placed, standing, stands, sitting,
               lying, counting, neighbouring, alongside, beyond, than, first, second, third,
               fourth, last, central, middle]
  min_words: 2                        # a shorter phrase (words) leaves the whole expression
  # with stop_words: an expression with none of these is plain self-referential (self_weight_plain)
  position_words: [leftmost, rightmost, frontmost, backmost, front, back, rearmost, foremost,
                   far, end, side, edge, corner]
self_stage:
  cel_scale: 1.0                      # CEL is divided by this before clustering (nats per word)
  meteor_weight: 1.0                  # METEOR's weight against CEL in clustering and ranking
  min_cluster_gap: 0.35               # clusters closer than this (normalised) merge: all relevant
  max_cel_gap: 1.0                    # R' keeps the top cluster's members whose CEL is within this of its best
                                      # member's (nats per word, chosen on val; 0 = the whole cluster, the paper)
  beam: 1                             # decoding width of the captions METEOR compares (1 = greedy)
relational_stage:
  landmark_margin: 1.0                # a context whose landmark prior trails the best region's
                                      # by more than this is not paired (nats; 0 = keep all)
  context_regions: all                # contexts Rc: "relevant" (R' only, paper) or "all" regions,
                                      # plus the whole image (a landmark can lie outside R')
  self_weight: 2.0                    # weight of the referent's S-LSTM CEL (own phrase), added to
                                      # each pair's R-LSTM CEL, for expressions with a landmark
  self_weight_no_landmark: 2.0        # ... without a landmark phrase ("the leftmost cup")
  self_weight_plain: 25.0             # ... plain self-referential ones ("the small red cup")
  cel_scale: 1.0                      # as self_stage
  # as self_stage, for the R-LSTM's caption of each pair; 0: no pair captions are decoded (on val METEOR here
  # changed 5 of 3464 answers, for the better at 0, and its captions cost a third of this stage's time)
  meteor_weight: 0.0
  min_cluster_gap: 0.35               # as self_stage
  counted_positions: true             # "the second cup from the left": R' ordered by box centre picks the
                                      # object (grounding/ordinal.py); false = the R-LSTM alone
  counted_min_gap_px: 8.0             # ... unless a neighbour in that order is nearer than this along the
                                      # row (pixels): then the R-LSTM decides
  size_order: true                    # "the biggest apple", "the smaller mug": R' ordered by metric box size
                                      # (from depth) picks the object (grounding/size_order.py); false = the networks
  size_min_ratio: 1.3                 # ... unless the runner-up's size is within this factor of the pick's (chosen
                                      # on val): then the networks decide
  size_landmark: true                 # "... nearest to the smallest box": only the likely landmark of that size
                                      # is paired (size_order.landmark); false = every likely landmark
  words_switch: true                  # the networks' first choice, where the robot is sure the referent's own
                                      # words are not true of it, gives way to the best-scored member of R' they
                                      # surely are true of (relational_stage.words_switch); false = never
decision:                             # ask or act (grounding/calibration.py)
  rule: calibrated  # calibrated: ask when the decision's confidence < ask_below; clusters: the paper's rule
  # ask when the confidence (grounding/decision.py: P(acting on the referred object is right and the expression
  # singles it out), fitted on val by calibrate) is below this; chosen on val by calibrate for max_wrong_share
  ask_below: 0.8647
  max_wrong_share: 0.02  # ask_below's risk: share of unambiguous val items acted on wrongly
  # words that place, compare or single out ("only") the object: an expression without any (and without a landmark
  # phrase) is a bare noun phrase, which does not single out the object when its words fit another one nearly as
  # well (grounding/decision.py; how nearly is fitted on val)
  relation_words: [left, right, leftmost, rightmost, front, back, behind, frontmost, backmost, rearmost, foremost,
                   near, nearest, nearer, closest, closer, far, farthest, furthest, farther, further, next, beside,
                   adjacent, alongside, between, beyond, first, second, third, fourth, last, middle, central,
                   end, side, edge, corner, big, bigger, biggest, large, larger, largest, little, small, smaller,
                   smallest, tall, taller, tallest, short, shorter, shortest, only, distant, distance, greatest,
                   least, most, background, foreground, away, opposite, towards, toward]
  # the geometry's own pick for a superlative among R' (leftmost, rightmost, frontmost, backmost) or for a relation to
  # a landmark (left/right of, in front of, behind, nearest to, farthest from), by the regions' depth centroids
  # (grounding/spatial_check.py): it never changes the answer, but whether it agrees with the networks is one of the
  # decision's features (first 1500 val relational items: the networks right on 186 of the 192 landmark-relation
  # answers it agreed with, 4 of the 21 it did not)
  spatial_check:
    use: true
    margin_m: 0.04  # its pick must lead the runner-up along the axis (to the landmark) by this (m)
    landmark_lead: 1.0  # the landmark: the region the S-LSTM fits the landmark phrase to best, by this over the next
                        # (total nats; 0.5 / 1.0 / 2.0 on the first 1500 val relational items: agreed 211 / 192 / 170,
                        # disagreed 29 / 21 / 16 with the networks right on 9 / 4 / 2)
    # a landmark phrase ending in one of these names the scene, not an object: "at the back of the table" stays a
    # superlative, and "left of the table" gets no opinion
    scene_words: [table, camera, viewer, robot, me, you, front, back, edge, side, end, middle, centre, center]
    # phrases that name each relation; where cues overlap the longest one counts
    cues:
      left_of: [left of, to the left of, on the left of, on the left side of, left side of, left hand side of,
                left edge of]
      right_of: [right of, to the right of, on the right of, on the right side of, right side of, right hand side of,
                 right edge of]
      in_front_of: [in front of, closer to the camera than, nearer to the camera than, nearer to the viewer than,
                    closer to the viewer than, on the near side of, closer to me than, nearer to me than,
                    between the camera and, between the viewer and, between me and]
      behind: [behind, in back of, beyond, further back than, farther back than, farther from the camera than,
               further from the camera than, on the far side of, further away than, farther away than,
               on the other side of, farther from me than, further from me than]
      closest_to: [closest to, nearest to, nearest, nearer to, closer to, at the smallest distance from,
                   at the shortest distance from, least distant from]
      farthest_from: [farthest from, furthest from, farthest away from, furthest away from, most distant from,
                      at the greatest distance from, at the largest distance from]
      # next to a landmark: read as the member of R' nearest to it (an object said to be next to the landmark is
      # nearer to it than the others its words may be taken for)
      near: [next to, beside, near, near to, close to, adjacent to, alongside, neighbouring, close by,
             in the vicinity of]
      between: [between, in between, flanked by, in the gap between, in the space between, sandwiched between]
      leftmost: [leftmost, on the far left, furthest to the left, farthest to the left, farthest left, furthest left,
                 on the extreme left, at the left end, all the way on the left, on the left, the left one, the left,
                 left side of the table, on the left side of the table, left edge of the table,
                 closest to the left edge, nearest to the left edge, nearest the left edge, closest to the left side,
                 nearest to the left side, nearest the left side]
      rightmost: [rightmost, on the far right, furthest to the right, farthest to the right, farthest right,
                  furthest right, on the extreme right, at the right end, all the way on the right, on the right,
                  the right one, the right, right side of the table, on the right side of the table, right edge of the table,
                  closest to the right edge, nearest to the right edge, nearest the right edge, closest to the right side,
                  nearest to the right side, nearest the right side]
      frontmost: [frontmost, foremost, the nearest, the closest, closest to the camera, nearest to the camera,
                  nearest the camera, closest to the viewer, nearest to the viewer, nearest the front, at the front,
                  in the foreground, in front, the front, near end of the table, closest to me, nearest to me,
                  nearest me, in front of me, near the camera, close to the camera, next to the camera]
      backmost: [backmost, rearmost, the farthest, the furthest, at the back, in the back, the back, in the rear,
                 at the far end, furthest away, farthest away, farthest from the camera, furthest from the camera,
                 furthest back, farthest back, most distant, in the background, at the very back, farthest from me,
                 furthest from me, farthest away from me, furthest away from me]
  calibration: models/calibration.json  # temperatures and candidate share fitted on val (calibrate)
questions:
  method: listener  # listener: a description the networks ground back to the asked object; paper
  listener_beam: 1  # beam width of an extra S-LSTM description (1 = greedy only)
  listener_contexts: 4  # R-LSTM descriptions against this many likeliest contexts (+ image)
  listener_margin: 0.0  # a description is asked only if the listener brings it back to the asked object by more
                        # (nats; chosen on val: at 0.5, 27 more questions only point and 22 fewer are true)
  # where descriptions come from: beliefs = only what the robot is sure of (grounding/beliefs.py: the caption's colour,
  # its category or label where the S-LSTM is sure, else the class or "object"), placed among every region those words
  # may fit; captions = the S-LSTM's captions and the user's own words as they are
  describe: beliefs
  sure_share: 0.8  # beliefs: a category (label) is said when its posterior share is at least this (0-1; on val crops
                   # 98 % of the categories said at 0.8 are right, 88 % of all the captions name)
  maybe_share: 0.02  # beliefs: where not sure, the categories a region may be are those with at least this share (on
                     # val crops the true one has less in 1 %)
  place_margin_m: 0.05  # beliefs: "<it> on the left|right", "in front", "at the back" when it lies further that way
                        # than every other region its words may fit, by at least this (m, between depth centroids)
  place_margin_px: 15  # beliefs: ... and left or right, or counted in a row ("the second cup from the left"), by this
                       # between the image centres too (pixels), so that the order is the same in the picture
  # beliefs: a description with a place is heard by the pipeline itself (grounding it again over the offered
  # candidates, features reused) and asked when it comes back to the asked object first; at most this many are tried
  # in turn (0: the listener's pair scores hear them instead)
  pipeline_hearings: 4
  keep_user_noun: true  # captions: a description says the user's noun where it names another category (user_noun.py)
  # "<its caption> nearest to <a landmark's caption>" is offered when the asked object is closer to that landmark
  # than every other object its caption fits, by at least this (m, between depth centroids)
  nearest_margin_m: 0.06
  # the R-LSTM's own relational captions may be asked when nothing simpler comes back; false: the arm points instead
  # ("Do you mean this one?"): on val they were true of the asked object in only about a quarter of the questions
  relational_captions: false
  fallback: "Do you mean this one?"  # when no description comes back to the asked object
  informative_meteor: 0.25  # paper rule: informative below this mean METEOR to the others
  beam: 1  # paper rule: decoding width for the captions used in questions (1 = greedy, batched)
  template: "Do you mean {}?"         # question template (paper)
perspective:
  user_words: [my, mine, me, our, ours, i]        # possessives: the user's viewpoint (user_view)
  robot_words: [your, yours, you]                 # possessives: the robot's viewpoint (robot_view)
  centroid_inner: 0.5                 # central share of the box whose points give the centroid
baseline:                             # --method baseline: single-stage UMD-Refexp-style scorer
  max_contexts: 9                     # context objects sampled at random per referent (paper)
  seed: 0                             # seed of that sampling
ros:                                  # grounding_server node
  image_topic: kinect2/qhd/image_color_rect   # colour stream used when a request has no image
  depth_topic: kinect2/qhd/image_depth_rect   # registered depth stream
  info_topic: kinect2/qhd/camera_info         # intrinsics
  max_image_age_s: 10.0               # an older latest frame is "no recent image", never used (s)
  depth_frames_kept: 4                # depth frames kept to pair with the latest colour frame
  depth_wait_s: 1.5                   # wait this long for the latest colour frame's depth (s)
  trim_every: 50  # requests between hand-backs of freed heap to the system (0 = never)
  tf_timeout_s: 0.3                   # wait this long for the user_view / robot_view transforms
  user_frame: user_view               # tf frame of the user's viewpoint
  robot_frame: robot_view             # tf frame of the robot's viewpoint
  self_filter_radius: 0.07            # depth points this close to a robot link are the robot (m)
  self_filter_links:                  # tf frame pairs: the self-filter's segments ([] = off)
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
