# The dialogue: dialogue_manager (state machine, ground/point/pick/put calls) and echo_bridge (Alexa endpoint).
topics:
  utterance: /ingress/utterance        # the user's words in (std_msgs/String), from echo_bridge or ./ingress say/chat
  say: /ingress/say                    # the robot's lines out (std_msgs/String)
  state: /ingress/dialogue_state       # the dialogue state on every change (std_msgs/String, latched)
  image: /kinect2/qhd/image_color_rect # colour frame snapshotted at each command (boxes refer to it)
  depth: /kinect2/qhd/image_depth_rect # registered depth of the same moment (pick/point/put goals carry it)
  camera_info: /kinect2/qhd/camera_info  # intrinsics sent with depth
manager:
  answer_timeout_s: 15.0               # silence after a question before it is asked again (then the dialogue resets)
  max_reasks: 1                        # questions repeated after silence before giving up
  ground_timeout_s: 60.0               # a /ingress/ground call taking longer counts as "not found"
  point_timeout_s: 20.0                # pointing longer than this stops waiting for it (the question stands)
  pick_timeout_s: 120.0                # a /mico/pick_up goal running longer is cancelled and reported
  put_timeout_s: 120.0                 # a /mico/put_it goal running longer is cancelled and reported
  next_to_relation: right              # PutIt relation used for "next to" / "beside" / "near"
  ground_retry_wait_s: 120.0           # after a failed /ingress/ground call ("let me try again"), wait this long for it to respawn
  server_wait_s: 2.0                   # how long to wait for a service / action server before calling it absent
  fresh_frame_wait_s: 4.0              # after an arm action, wait up to this long for a camera frame taken once the arm stopped
  max_frame_age_s: 10.0                # a camera frame older than this is not snapshotted (as grounding.yaml max_image_age_s)
  method: ingress                      # grounding method for /ingress/ground ("" = the server's default)
  tick_s: 0.1                          # how often timeouts are checked (s)
bridge:
  host: 127.0.0.1                      # bind address; expose through a TLS proxy/tunnel, or 0.0.0.0 with cert+key
  port: 8443                           # TCP port of the endpoint
  path: /alexa                         # URL path the skill's endpoint points at
  max_body_bytes: 65536                # larger request bodies get 413 (Alexa requests are a few kB)
  reply_timeout_s: 6.5                 # wait this long for the robot's line ("one moment" after; Alexa gives ~8 s)
  settle_s: 0.4                        # after a line, wait this much longer for lines that follow it
  stale_line_s: 120.0                  # unheard lines older than this are dropped instead of spoken next turn
  certfile: ""                         # PEM certificate: HTTPS when set (with keyfile)
  keyfile: ""                          # PEM private key for certfile
  slot: utterance                      # the free-text (AMAZON.SearchQuery) slot of the intents below
  intents:                             # intent name -> words put in front of its slot value (config/alexa/interaction_model.json)
    CommandIntent: ""
    PickIntent: "pick up"
    GiveIntent: "give me"
    PutIntent: "put"
    PlaceIntent: "place"
    CorrectionIntent: "no,"
    DescribeIntent: "the"
  keep_open_states: [grounding, asking, waiting_for_answer, picking, placing]  # keep the Alexa session open here
  insecure_no_verify: false            # DEVELOPMENT ONLY: accept unverified requests (logged loudly at start)
  verify:
    application_ids: []                # your skill's id(s), amzn1.ask.skill....; empty = every request is refused
    timestamp_tolerance_s: 150.0       # Alexa's limit on the request timestamp's distance from now
    trusted_ca_file: /etc/ssl/certs/ca-certificates.crt  # roots the certificate chain must end at
    fetch_timeout_s: 3.0               # timeout of the certificate chain download
    cert_cache_s: 3600.0               # a downloaded chain is reused this long (it is still checked every time)
