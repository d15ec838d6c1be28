# The dialogue: dialogue_manager (state machine, ground/point/pick/put) and echo_bridge (Alexa).
topics:
  utterance: ingress/utterance        # the user's words in (std_msgs/String)
  say: ingress/say                    # the robot's lines out (std_msgs/String)
  state: ingress/dialogue_state       # the state on every change (std_msgs/String, latched)
  image: kinect2/qhd/image_color_rect # colour frame snapshotted per command (boxes refer to it)
  depth: kinect2/qhd/image_depth_rect # registered depth of that moment (sent in arm goals)
  camera_info: kinect2/qhd/camera_info  # intrinsics sent with depth
manager:
  answer_timeout_s: 15.0               # silence after a question before it is asked again (s)
  max_reasks: 1                        # questions repeated after silence before giving up
  ground_timeout_s: 60.0               # a /ingress/ground call taking longer counts as "not found"
  point_timeout_s: 20.0                # stop waiting for a gesture (the question stands) (s)
  pick_timeout_s: 120.0                # a longer /mico/pick_up goal is cancelled and reported (s)
  put_timeout_s: 120.0                 # a longer /mico/put_it goal is cancelled and reported (s)
  next_to_relation: right              # PutIt relation used for "next to" / "beside" / "near"
  ground_retry_wait_s: 120.0           # after a failed /ingress/ground, wait for a respawn (s)
  server_wait_s: 2.0                   # wait for a service / action server before it is absent (s)
  fresh_frame_wait_s: 4.0              # after an arm action, wait for a frame taken after it (s)
  max_frame_age_s: 10.0                # an older camera frame is not snapshotted (s)
  method: ingress                      # method for /ingress/ground ("" = the server's default)
  tick_s: 0.1                          # how often timeouts are checked (s)
bridge:
  host: 127.0.0.1                      # bind address (0.0.0.0 only with TLS: cert + key)
  port: 8443                           # TCP port of the endpoint
  path: /alexa                         # URL path the skill's endpoint points at
  max_body_bytes: 65536                # larger request bodies get 413 (Alexa requests are a few kB)
  header_timeout_s: 2.0  # request line and headers must arrive within this, else 408 and closed (s)
  body_timeout_s: 2.0  # the body must arrive within this after the headers, else 408 and closed (s)
  listen_backlog: 512  # connections the kernel queues before the server accepts them
  max_workers: 256  # requests handled at once (each may wait reply_timeout_s for the robot)
  max_queued: 256  # accepted requests waiting for a worker; beyond this 503 at once
  reply_timeout_s: 6.5                 # wait for the robot's line, then "one moment" (s; Alexa: ~8)
  settle_s: 0.4                        # after a line, wait this long for lines that follow (s)
  stale_line_s: 120.0                  # unheard lines older than this are dropped, not spoken (s)
  certfile: ""                         # PEM certificate: HTTPS when set (with keyfile)
  keyfile: ""                          # PEM private key for certfile
  slot: utterance                      # the free-text (AMAZON.SearchQuery) slot of the intents
  intents:                             # intent -> words put before its slot value
    CommandIntent: ""
    PickIntent: "pick up"
    GiveIntent: "give me"
    PutIntent: "put"
    PlaceIntent: "place"
    CorrectionIntent: "no,"
    DescribeIntent: "the"
  # states in which the Alexa session stays open
  keep_open_states: [grounding, asking, waiting_for_answer, picking, placing]
  insecure_no_verify: false            # DEVELOPMENT ONLY: accept unverified requests
  verify:
    application_ids: []                # your skill's ids (amzn1.ask.skill...); [] refuses all
    timestamp_tolerance_s: 150.0       # Alexa's limit on the request timestamp's distance from now
    trusted_ca_file: /etc/ssl/certs/ca-certificates.crt  # roots the certificate chain must end at
    fetch_timeout_s: 3.0               # timeout of the certificate chain download
    cert_cache_s: 3600.0               # a fetched chain is reused this long, checked each time (s)
    cert_cache_entries: 8  # chains kept (least recently used dropped), keyed by normalised URL
