"""Training loops for the S-LSTM and R-LSTM on a manifest dataset, and their held-out metrics."""
