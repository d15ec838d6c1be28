"""Referring-expression corpus: describable facts of rendered scenes, uniqueness-checked expressions, manifests."""
