"""What a grounding server keeps between requests is bounded: METEOR's score cache and nltk's WordNet synsets."""
from ingress_ros1.grounding import meteor as M


def test_meteor_cache_is_bounded():
    assert M.meteor.cache_info().maxsize == M.CACHE_PAIRS <= 8192


def test_the_wordnet_synset_cache_is_emptied_past_its_bound_and_scores_stay_the_same():
    from nltk.corpus import wordnet as wn
    before = M.meteor("a red mug on the table", "the red cup")
    for w in ("cup", "mug", "table", "bowl", "plate", "banana", "teddy", "book", "jar", "bottle"):
        wn.synsets(w)
    n = M.bound_wordnet(limit=5)
    assert n > 5 and sum(len(v) for v in wn._synset_offset_cache.values()) == 0
    M.meteor.cache_clear()
    assert M.meteor("a red mug on the table", "the red cup") == before
