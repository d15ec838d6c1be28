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
