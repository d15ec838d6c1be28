"""The two grounding-by-generation networks (S-LSTM, R-LSTM), their shared region encoder, vocabulary and features."""
