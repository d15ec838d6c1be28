# Referring-expression corpus (./ingress dataset): scenes, splits, relation thresholds, counts.
objects: [4, 8]                 # object-count range per rendered scene
categories_per_scene: [2, 4]    # categories a scene draws its objects from (range)
split_cycle:                    # scene i's split: position (i + seed) mod the cycle length
  train: 14
  val: 2
  testA: 2                      # category alone is ambiguous; colour/size/label describe each
  testB: 2                      # some object needs a relation to be unique
train_styles: {testA: 0.4, testB: 0.4, free: 0.2}   # mix of scene styles in train/val scenes
style_attempts: 30              # re-draws of a scene until it has its style's property
self_per_object: 2              # self-referential expressions per target (at most, distinct)
relational_per_object: 2        # relational expressions per target (at most, distinct)
ambiguous_per_scene: 3          # expressions that fit several objects, at most, per scene
ambiguous_splits: [val, testA, testB]  # splits that get them (training never does)
target_min_pixels: 250          # an object seen by fewer pixels is never a target or a landmark
colour_weight: 3.0              # descriptions naming the colour are this much likelier
generic_weight: 0.3             # descriptions without the category ("the red one"): this rarer
relations:                      # thresholds on the table as the camera sees it (m) and image (px)
  axis_margin_m: 0.04           # left/right/front/behind need at least this offset along the axis
  axis_pixels: 15               # ... and left/right at least this many pixels between box centres
  dominance: 1.5                # ... and this many times the offset along the other axis
  near_gap_m: 0.07              # next to/near: gap between footprints at most this ...
  far_gap_m: 0.16               # ... and clearly not near beyond this gap (between: unused)
  between_perp_m: 0.07          # between: at most this from the segment joining the landmarks
  superlative_margin_m: 0.04    # leftmost/closest/...: the winner beats the runner-up by this
looks:  # how scenes are drawn (./ingress dataset --look NAME; corpus/looks.py, docs/CORPUS.md)
  standard: {}                  # the renderer's own look, unchanged (shipped models, benchmark set)
  varied:  # training: each setting uniform in [lo, hi] per scene (shade, proportion: per object)
    light_azimuth_deg: [-80, 20]     # light direction around the table (deg; standard -56)
    light_elevation_deg: [40, 75]    # light height above the table plane (deg; standard 54)
    light_colour: [0.85, 1.0]        # each RGB channel of the light's colour (standard 1)
    light_diffuse: [0.4, 0.65]       # diffuse light strength (standard 0.5)
    light_ambient: [0.45, 0.65]      # ambient light strength (standard 0.55)
    specular: [0.02, 0.2]            # gloss of every surface (standard 0.05)
    shadow: [1, 1]                   # 1 = cast shadows (standard 1)
    camera_height_m: [-0.06, 0.06]   # camera raised or lowered (m)
    camera_shift_m: [-0.04, 0.04]    # camera moved sideways and along the table (each, m)
    camera_aim_m: [-0.03, 0.03]      # point looked at moved (each horizontal axis, m)
    focal_scale: [0.95, 1.05]        # focal length factor (field of view; standard 1)
    table_hue_deg: [-15, 15]         # table colour's hue turned (deg)
    table_brightness: [0.85, 1.15]   # table colour's brightness factor
    table_texture: [0, 2]  # table texture, a whole number lo..hi: 0 wood (standard), 1 plain, 2 cloth, 3 gingham
    shade_hue_deg: [-6, 6]  # object colour's hue turned, per object (deg; the name stays true)
    shade_saturation: [0.85, 1.1]    # object colour's saturation factor, per object
    shade_value: [0.85, 1.1]         # object colour's brightness factor, per object
    proportion: [0.9, 1.1]  # height factor of each object but the duck and the teddy, per object
    shape_variant: [0, 2]   # shape of each object, a whole number lo..hi (world/variants.py; standard 0, its own)
    noise_std: [0.0, 4.0]            # Gaussian sensor noise on the colour image (std, 0-255 levels)
    blur_sigma_px: [0.0, 0.8]  # Gaussian blur of the colour image (std, pixels; under 0.3: none)
  heldout:                      # for testing only: every range lies outside the varied look's
    light_azimuth_deg: [100, 160]
    light_elevation_deg: [22, 35]
    light_colour: [0.7, 0.82]
    light_diffuse: [0.7, 0.8]
    light_ambient: [0.32, 0.4]
    specular: [0.3, 0.45]
    shadow: [0, 0]
    camera_height_m: [0.08, 0.12]
    camera_shift_m: [0.05, 0.07]
    camera_aim_m: [0.035, 0.05]
    focal_scale: [0.88, 0.92]
    table_hue_deg: [150, 210]
    table_brightness: [0.65, 0.8]
    table_texture: [3, 3]
    shade_hue_deg: [7, 10]
    shade_saturation: [0.65, 0.8]
    shade_value: [1.12, 1.25]
    proportion: [1.15, 1.25]
    shape_variant: [3, 3]
    noise_std: [5.0, 7.0]
    blur_sigma_px: [0.9, 1.3]
