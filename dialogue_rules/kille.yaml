# The KILLE agent's dialogue games (Dobnik and de Graaf, section 4), as dialogue rules.
#
# The agent writes the tutor's dialogue act into a_u and perception's findings into fact
# variables (docs/state-variables.md). Utility rules choose a perception action (a_m) or a reply
# (u_m); the agent carries out a_m and reports back in `percept`, which the reply rules answer.
# Every word the agent says is written in these files.
name: kille
settings: {horizon: 1, prune_threshold: 0.001}
imports:
  - teaching.yaml       # games 1, 4, 6, 7, 8 and active learning
  - describing.yaml     # game 3: what is this?
  - relations.yaml      # games 2 and 5
  - grounding.yaml      # questions and instructions about the objects on the table
  - conversation.yaml   # anything else
  - surface.yaml        # articles: "an apple"
