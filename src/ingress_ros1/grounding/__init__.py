"""The INGRESS two-stage grounding pipeline: proposals, self-referential stage, relevancy clustering, relational stage,
questions, perspective correction."""
