# Referring-expression corpus (./ingress dataset): scene sampling, splits, relation thresholds, expression counts.
objects: [4, 8]                 # object-count range per rendered scene
categories_per_scene: [2, 4]    # each scene draws its objects from this many categories, so same-category objects are common
split_cycle:                    # scene i gets the split at position (i + seed) mod the cycle length: no image is in two splits
  train: 14
  val: 2
  testA: 2                      # category alone is ambiguous, but colour/size/label make every object describable
  testB: 2                      # at least one object (same category and colour as another) needs a relation to be unique
train_styles: {testA: 0.4, testB: 0.4, free: 0.2}   # mix of scene styles in train/val scenes
style_attempts: 30              # re-draws of a scene until it has its style's property
self_per_object: 2              # self-referential expressions written per target (at most; distinct strings)
relational_per_object: 2        # relational expressions written per target (at most; distinct strings)
ambiguous_per_scene: 3          # expressions that fit several objects (kind ambiguous), at most, per scene
ambiguous_splits: [val, testA, testB]  # splits that get them (training never does)
target_min_pixels: 250          # an object seen by fewer pixels is never a target or a landmark
colour_weight: 3.0              # self descriptions naming the colour are this much likelier (the S-LSTM must learn colour)
generic_weight: 0.3             # descriptions without the category ("the red one", "the blue toy") are this much rarer
relations:                      # thresholds on the table plane as seen from the camera (metres) and in the image (pixels)
  axis_margin_m: 0.04           # left/right/front/behind need at least this offset along the axis
  axis_pixels: 15               # ... and left/right at least this many pixels between box centres
  dominance: 1.5                # ... and be this many times the offset along the other axis (false beyond 2x the other way)
  near_gap_m: 0.07              # next to/near: gap between footprints at most this ...
  far_gap_m: 0.16               # ... and clearly not near beyond this gap (in between: unclear, never used)
  between_perp_m: 0.07          # between: distance from the segment joining the two landmarks at most this
  superlative_margin_m: 0.04    # leftmost/closest/second...: the winner beats the runner-up by this much
