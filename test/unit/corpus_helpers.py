"""Hand-made scene facts for the corpus tests: objects placed by (lateral, depth) on the table as the camera sees it."""
from ingress_ros1.corpus.facts import ObjFact


def obj(i, category, colour, lateral, depth, size="medium", label=None, radius=0.04, pixels=1000):
    u = 480 + 600 * lateral  # image column grows with the lateral offset, as in the camera
    return ObjFact(i, category, colour, size, label, lateral, depth, radius, [u - 20, 200, u + 20, 260], pixels)


def scene(*specs):
    return [obj(i, *s[:4], **(s[4] if len(s) > 4 else {})) for i, s in enumerate(specs)]
