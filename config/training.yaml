# Training of the grounding networks (./ingress train slstm|rlstm, make models).
seed: 7                      # seeds Python, numpy and torch: the same data gives the same checkpoint
threads: 2                   # torch CPU threads
slstm:
  epochs: 16                 # passes over the training regions (was 14; +2 at the lower lr below)
  batch: 96                  # regions per step (each with all its descriptions)
  lr: 0.002                  # Adam learning rate (the paper used a pretrained DenseCap; we train from scratch)
  lr_final_epochs: 2         # the last N epochs run at lr x lr_final_factor (0 = constant lr, as before)
  lr_final_factor: 0.1       # lr multiplier of those last epochs
  weight_decay: 0.00001      # Adam L2
  variants_per_region: 2     # paraphrased descriptions per region per epoch, besides the canonical one
  depth_dropout: 0.2         # share of samples whose depth-derived features are zeroed, so RGB-only input works
  shift_px: 3                # random crop shift (pixels) for augmentation
  feat_dim: 256              # region feature size
  hidden: 256                # LSTM hidden size
rlstm:
  epochs: 8                  # passes of items_per_epoch expressions each
  batch: 16                  # expressions per step (the paper's batch size)
  items_per_epoch: 6000      # expressions drawn per epoch (the CPU budget; all are seen over the epochs)
  relation_balance: 1.0      # draw relation n-times-rarer n^balance times as often: 0 = as in the data, 1 = every relation
                             # alike (val pair figure 64.7 -> 74.3 % after 4 epochs; left/right superlatives 50 -> 100 %:
                             # at the data's mix "left" was learnt from the offset to any context, not from the rank)
  optimizer: adam            # adam | sgd. The paper used SGD (lr 0.01, batch 16); on a 2-core budget Adam reaches
                             # a lower validation loss in the same steps (measured: 3.37 vs 4.21 after 6 small epochs)
  lr: 0.002                  # Adam learning rate
  lr_final_epochs: 2         # the last N epochs run at lr x lr_final_factor (0 = constant lr)
  lr_final_factor: 0.1       # lr multiplier of those last epochs (S-LSTM: val loss 1.064 -> 1.027 in one such epoch)
  sgd_lr: 0.01               # SGD learning rate (the paper's), with optimizer: sgd
  momentum: 0.9              # SGD momentum (not stated in the paper), with optimizer: sgd
  margin: 1.0                # negative-bag margin (mean per-word nats) of the MIL loss (0.3 gave the same val figure)
  neg_weight: 2.0            # weight of the margin term against the generation term
  negatives: 3               # negative referents per expression: the rest of the description pool first, then others
  landmark_prior: 1.0        # > 0: a pair's loss adds this x the S-LSTM's loss of the expression's landmark phrase on its
                             # context ("the bowl" of "... closest to the bowl"), in training and grounding. With the two
                             # below, val pair figure 78.1 -> 83.0 % (docs/experiments/rlstm.md); 0 = off
  landmark_markers: [left of, right of, front of, back of, side of, vicinity of, to, from, than, near, nearest, beside,
                     by, behind, beyond, between, and, alongside, neighbouring]  # a landmark phrase is "the ..." after one
  landmark_max_loss: 2.9     # a landmark phrase that no region explains below this mean loss gets no prior (0 = no bound);
                             # val: object landmarks 0.3-2.4 nats on their best region, "the table" 3.0, "the camera" 3.8
  landmark_none_penalty: 5.0 # without a landmark phrase ("the leftmost cup") a region context costs this, the image none
                             # (val frontmost/backmost 44/50 -> 88/96 %)
  extra_set_prob: 0.0        # chance of adding a random other object to R' in training (0.5 before pools were recorded;
                             # it blurred the rank features that superlatives need)
  cond_dim: 128              # conditioning vector size
  hidden: 192                # LSTM hidden size
  spatial_hidden: 64         # the pair spatial features get their own layer of this size first (0 = fed raw)
  cond_skip: true            # the conditioning is also added to the word logits (caption_lstm.py): val pair figure 83.0 -> 91.8 %,
                             # leftmost/rightmost 54/58 -> 100 %: the side word no longer has to pass through the LSTM state
