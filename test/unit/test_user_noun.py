"""A question keeps the user's noun for the object where the generated description names another category."""
from ingress_ros1 import config
from ingress_ros1.grounding.user_noun import head_noun, keep

STOPS = config.load("grounding")["referent_phrase"]["stop_words"]


def test_a_description_naming_another_category_takes_the_users_noun():
    assert keep("the brown zesty box", "the jam jar", STOPS) == "the brown zesty jam jar"
    assert keep("the green box", "that smaller cylindrical green can", STOPS) == "the green can"


def test_only_the_described_objects_noun_changes_not_its_landmarks():
    said = keep("the yellow jar nearest to the red cup", "the carton", STOPS)
    assert said == "the yellow carton nearest to the red cup"
    assert keep("the red box on the left", "the mug", STOPS) == "the red mug on the left"


def test_the_description_stays_when_the_nouns_agree_or_the_user_names_no_category():
    assert keep("the red paper cup", "the tumbler", STOPS) == "the red paper cup"  # both cups
    assert keep("the orange block", "the orange toy", STOPS) == "the orange block"  # "toy": a class, not a category
    assert keep("the blue polar bottle", "the only white item", STOPS) == "the blue polar bottle"
    assert keep("the leftmost of the two blue ones", "the marker", STOPS) == "the leftmost of the two blue ones"


def test_the_head_noun_is_the_last_noun_of_the_phrase():
    assert head_noun("the orange block".split()) == (2, 3, "block")
    assert head_noun("the orange".split()) == (1, 2, "orange")
    assert head_noun("the big one".split()) == (2, 3, None)
    assert head_noun("the big red".split()) is None
