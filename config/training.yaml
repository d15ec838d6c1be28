# Training of the grounding networks (./ingress train slstm|rlstm, make models).
seed: 7                      # seeds Python, numpy and torch: same data, same checkpoint
threads: 2                   # torch CPU threads
slstm:
  epochs: 16                 # passes over the training regions (the last at the lower lr below)
  batch: 96                  # regions per step (each with all its descriptions)
  lr: 0.002                  # Adam learning rate (trained from scratch, not a pretrained DenseCap)
  lr_final_epochs: 2         # the last N epochs run at lr x lr_final_factor (0 = constant lr)
  lr_final_factor: 0.1       # lr multiplier of those last epochs
  weight_decay: 0.00001      # Adam L2
  variants_per_region: 2     # paraphrases per region per epoch, besides the canonical description
  depth_dropout: 0.2         # share of samples with depth features zeroed, so RGB-only input works
  augment:                   # crop augmentation of training steps only (training/augment.py), drawn per sample
    box_scale: [0.85, 1.0]   # box jitter: side of the window cut from the crop and resized back to 64x64
                             # (share of the crop side; 1 = the whole crop)
    box_shift: 0.06          # box jitter: the window's centre moves up to this share of the crop side in x and y
                             # (outside the crop is grey, as the crop's own padding)
    brightness: 0.15         # pixel values x (1 + u), u uniform in +-this (share)
    contrast: 0.15           # deviation from the crop's mean grey x (1 + u), u uniform in +-this (share)
    saturation: 0.15         # deviation from each pixel's grey x (1 + u), u uniform in +-this (share)
    hue_deg: 4.0             # hue rotated by up to +-this (degrees; small, so a colour keeps its name)
    blur_prob: 0.3           # share of samples blurred
    blur_sigma: [0.4, 1.2]   # Gaussian blur sigma of those (pixels of the 64x64 crop)
    noise_std: [0.0, 0.03]   # per-pixel Gaussian sensor noise, std drawn per sample (share of the 0-255 range)
    cutout_prob: 0.3         # share of samples with a grey rectangle over part of the crop
    cutout_size: [0.15, 0.35] # sides of that rectangle, each drawn apart (share of the crop side)
  mask_height_m: 0.002       # crop pixels nearer the camera than the crop's table plane by less than
                             # this are greyed, in training and use (crop_mask.py; m; 0 = off)
  feat_dim: 256              # region feature size
  hidden: 256                # LSTM hidden size
rlstm:
  epochs: 8                  # passes of items_per_epoch expressions each
  batch: 16                  # expressions per step (the paper's batch size)
  items_per_epoch: 6000      # expressions drawn per epoch
  relation_balance: 1.0      # a relation n times rarer is drawn n^balance times as often:
                             # 0 = as in the data, 1 = every relation alike
  optimizer: adam            # adam | sgd (the paper's: lr 0.01, batch 16)
  lr: 0.002                  # Adam learning rate
  lr_final_epochs: 2         # the last N epochs run at lr x lr_final_factor (0 = constant lr)
  lr_final_factor: 0.1       # lr multiplier of those last epochs
  sgd_lr: 0.01               # SGD learning rate (the paper's), with optimizer: sgd
  momentum: 0.9              # SGD momentum (not stated in the paper), with optimizer: sgd
  margin: 1.0                # negative-bag margin of the MIL loss (mean nats per word)
  neg_weight: 2.0            # weight of the margin term against the generation term
  negatives: 3               # negative referents per expression: the description pool's first
  landmark_prior: 1.0        # a pair's loss adds this x the S-LSTM's loss of the landmark phrase
                             # on its context ("the bowl" of "closest to the bowl"); 0 = off
  # a landmark phrase is the "the ..." after one of these
  landmark_markers: [left of, right of, front of, back of, side of, vicinity of, to, from, than,
                     near, nearest, beside, by, behind, beyond, between, and, alongside,
                     neighbouring]
  landmark_max_loss: 2.9     # a landmark phrase no region explains below this gets no prior
                             # (mean nats per word; 0 = no bound)
  landmark_none_penalty: 5.0 # without a landmark phrase a region context costs this, the image 0
                             # (nats)
  extra_set_prob: 0.0        # chance of adding a random other object to R' in training
  cond_dim: 128              # conditioning vector size
  hidden: 192                # LSTM hidden size
  spatial_hidden: 64         # size of the pair spatial features' own layer (0 = fed raw)
  cond_skip: true            # the conditioning is also added to the word logits (caption_lstm.py)
