# Words the networks were not taught (grounding/words.py) and command words before a description:
# one list read by both the grounder and the dialogue's command parser (dialogue/commands.py).
commands:
  fillers: [hey, hi, ok, okay, robot, alexa, please, now, and, then, so, um,  # said before all
            uh, er]
  polite: [can you, could you, would you, will you, please]  # said before the verb of a command
  pick: [pick up, pick, grab, take, get, lift, fetch]    # verbs of a pick command ("grab the cup")
  give: [give, hand, bring, pass]  # verbs of a give command ("hand me the cup")
  put: [put, place, set, drop, move, lay]  # verbs of a put command (kept: a put names two objects)
  recipient: [me, us, it to me]  # who gets it, after a pick or give verb ("get me", "hand me")
  want: [i want, "i'd like", i would like, i need, show me, find, point at,  # wanting or pointing
         point to]
  trailing: [please, thanks, thank you, now]              # politeness after a command
  particles: [up, for me, to me]  # after the object of a pick or give ("pick the cup up"): dropped
wordnet:
  max_up: 3  # hypernym steps climbed from an unknown word's sense to a known word (WordNet edges)
  down_cost: 1  # cost of a hyponym step down ("saucer" -> flatware -> "plate"); up steps cost 1
  max_cost: 3  # a known word further than this from every sense of an unknown word is no match
  noun_domains: [artifact.n.01, natural_object.n.01, animal.n.01, matter.n.03,  # noun senses used
                 color.n.01]
  colour_adjectives: [chromatic.a.03, achromatic.a.01]  # WordNet's colour-adjective heads
  vague: [container, containers, color, colour, colored, coloured, object, objects,  # never targets
          thing, things, item, items, piece, pieces, one, ones, group, space, way, it, there, here]
  function_words: [the, a, an, this, that, these, those, it, its, one, ones, is,  # say nothing
                   of, and, with, which, whose, where, there, here, very, most]
