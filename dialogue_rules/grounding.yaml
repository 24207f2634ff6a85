# Questions and instructions about the objects on the table. The agent's visual searches run
# while the words arrive and report in search_outcome; the determiner decided the outcome.
name: grounding
initial_state:
  comparative(big): bigger
  comparative(small): smaller
  comparative(tall): taller
  comparative(short): shorter
  comparative(near): nearer
  comparative(far): farther
  superlative(big): biggest
  superlative(small): smallest
  superlative(tall): tallest
  superlative(short): shortest
  superlative(near): nearest
  superlative(far): farthest
models:
  - id: grounding-replies
    trigger: a_u
    rules:
      - id: answer
        cases:
          - if:
              not: {var: a_u, equals: "(AskSee|Mention|AskExists|AssertExists|AskProperty|AssertProperty|AskRelation|AskAttribute|Instruct|Count|AskWhich|AskWhichIs|AskCompare|AssertCompare|AskWhat|AskWhere)(*)"}
            then: []
          - if: {var: a_u, equals: "(AskWhere((def|indef|all),[],*)|AskWhat(dem,*))"}
            then: []
          - if: {var: search_outcome, equals: no-view}
            then: {util: 1, set: {u_m: "I cannot make out the table and what stands on it."}}
          # the object in focus ("this", "it"): held up or shown, else the one meant on the table
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "AskAttribute(*)"}, {var: search_outcome, equals: found}, {var: search_attribute, equals: "{V}"}]
            then: {util: 1, set: {u_m: "It is {V}."}}
          - if: [{var: search_focus, not_equals: None}, {var: search_outcome, equals: found}, {var: search_choice, equals: "{V}"}]
            then: {util: 1, set: {u_m: "It is {V}."}}
          - if: [{var: search_focus, not_equals: None}, {var: search_outcome, equals: found}, {var: search_neither, equals: "{A}"}, {var: search_nor, equals: "{B}"}, {var: search_actual, equals: "{V}"}]
            then: {util: 1, set: {u_m: "It is neither {A} nor {B}: it is {V}."}}
          - if: [{var: search_focus, not_equals: None}, {var: search_outcome, equals: found}, {var: search_neither, equals: "{A}"}, {var: search_nor, equals: "{B}"}]
            then: {util: 1, set: {u_m: "It is neither {A} nor {B}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "(AskProperty|AskRelation)(*)"}, {var: search_outcome, equals: found}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "Yes, it is {A}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "(AskProperty|AskRelation)(*)"}, {var: search_outcome, equals: not-found}, {var: search_asked, equals: "{A}"}, {var: search_actual, equals: "{V}"}]
            then: {util: 1, set: {u_m: "No, it is not {A}: it is {V}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "(AskProperty|AskRelation)(*)"}, {var: search_outcome, equals: not-found}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "No, it is not {A}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "AssertProperty(*)"}, {var: search_outcome, equals: found}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "Yes, I see that it is {A}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "AssertProperty(*)"}, {var: search_outcome, equals: not-found}, {var: search_asked, equals: "{A}"}, {var: search_actual, equals: "{V}"}]
            then: {util: 1, set: {u_m: "Are you sure? To me it does not look {A}: it looks {V}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "AssertProperty(*)"}, {var: search_outcome, equals: not-found}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "Are you sure? To me it does not look {A}."}}
          - if: [{var: search_focus, equals: shown}, {var: a_u, equals: "AskWhere(*)"}]
            then: {util: 1, set: {u_m: "You are showing it to me, right in front of me."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "AskWhere(*)"}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is {P}."}}
          - if: [{var: search_focus, not_equals: None}, {var: a_u, equals: "(Mention|AskSee|AskExists)(*)"}, {var: search_outcome, equals: found}]
            then: {util: 1, set: {u_m: "Yes, I see it."}}
          # comparisons: "Which object is bigger?" "Is the book bigger than the cup?"
          - if: [{var: a_u, equals: "AskWhich(*)"}, {var: search_measure, equals: "{W}"}, {var: search_winner, equals: none}]
            then: {util: 1, set: {u_m: "I need to see at least two of them to compare them."}}
          # among more than two, the superlative: "The one in the middle is the tallest."
          - if: [{var: a_u, equals: "AskWhich(*)"}, {var: search_measure, equals: "{W}"}, {var: search_outcome, equals: found}, {var: search_winner, equals: "{X}"}, {var: search_among, equals: many}, {var: "superlative({W})", equals: "{S}"}]
            then: {util: 1, set: {u_m: "The {X} is the {S}."}}
          - if: [{var: a_u, equals: "AskWhich(*)"}, {var: search_measure, equals: "{W}"}, {var: search_outcome, equals: found}, {var: search_winner, equals: "{X}"}, {var: "comparative({W})", equals: "{C}"}]
            then: {util: 1, set: {u_m: "The {X} is {C}."}}
          - if: [{var: a_u, equals: "AskCompare(*)"}, {var: search_measure, equals: "{W}"}, {var: search_outcome, equals: found}, {var: search_holds, equals: "yes"}, {var: search_winner, equals: "{X}"}, {var: search_loser, equals: "{Y}"}, {var: "comparative({W})", equals: "{C}"}]
            then: {util: 1, set: {u_m: "Yes, the {X} is {C} than the {Y}."}}
          - if: [{var: a_u, equals: "AskCompare(*)"}, {var: search_measure, equals: "{W}"}, {var: search_outcome, equals: found}, {var: search_winner, equals: "{X}"}, {var: search_loser, equals: "{Y}"}, {var: "comparative({W})", equals: "{C}"}]
            then: {util: 1, set: {u_m: "No, the {X} is {C} than the {Y}."}}
          - if: [{var: a_u, equals: "AssertCompare(*)"}, {var: search_measure, equals: "{W}"}, {var: search_outcome, equals: found}, {var: search_holds, equals: "yes"}, {var: search_winner, equals: "{X}"}, {var: search_loser, equals: "{Y}"}, {var: "comparative({W})", equals: "{C}"}]
            then: {util: 1, set: {u_m: "Yes, I see that the {X} is {C} than the {Y}."}}
          - if: [{var: a_u, equals: "AssertCompare(*)"}, {var: search_measure, equals: "{W}"}, {var: search_outcome, equals: found}, {var: search_winner, equals: "{X}"}, {var: search_loser, equals: "{Y}"}, {var: "comparative({W})", equals: "{C}"}]
            then: {util: 1, set: {u_m: "Are you sure? To me the {X} looks {C} than the {Y}."}}
          - if: [{var: a_u, equals: "(AskWhich(*)|AskCompare(*)|AssertCompare(*))"}, {var: search_outcome, equals: found}]
            then: []
          # counting: "How many red objects are there?"
          - if: [{var: a_u, equals: "Count(*)"}, {var: search_count, equals: "1"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "There is one {D}."}}
          - if: [{var: a_u, equals: "Count(*)"}, {var: search_outcome, equals: "(found|not-found)"}, {var: search_count, equals: "0"}, {var: search_plural, equals: "{P}"}]
            then: {util: 1, set: {u_m: "There are no {P}."}}
          - if: [{var: a_u, equals: "Count(*)"}, {var: search_outcome, equals: found}, {var: search_count, equals: "{N}"}, {var: search_plural, equals: "{P}"}]
            then: {util: 1, set: {u_m: "There are {N} {P}."}}
          # "Which one is red?" "Which one is on the left?"
          - if: [{var: a_u, equals: "AskWhichIs(*)"}, {var: search_outcome, equals: not-found}, {var: search_candidates, equals: "{C}"}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "None of the {C} is {A}."}}
          - if: [{var: a_u, equals: "AskWhichIs(*)"}, {var: search_outcome, equals: found}, {var: search_count, equals: "1"}, {var: search_which_positions, equals: "{P}"}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "The one {P} is {A}."}}
          - if: [{var: a_u, equals: "AskWhichIs(*)"}, {var: search_outcome, equals: found}, {var: search_which_positions, equals: "{P}"}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "The ones {P} are {A}."}}
          - if: [{var: a_u, equals: "AskWhichIs(*)"}, {var: search_outcome, equals: found}, {var: search_count, equals: "1"}, {var: search_which_colours, equals: "{K}"}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "The {K} one is {A}."}}
          - if: [{var: a_u, equals: "AskWhichIs(*)"}, {var: search_outcome, equals: found}, {var: search_which_colours, equals: "{K}"}, {var: search_asked, equals: "{A}"}]
            then: {util: 1, set: {u_m: "The {K} ones are {A}."}}
          # alternative questions: "Is the box green or red?" "Is the cup to the left or to the right of the book?"
          - if: [{var: search_outcome, equals: found}, {var: search_choice, equals: "{V}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is {V}."}}
          - if: [{var: search_outcome, equals: found}, {var: search_neither, equals: "{A}"}, {var: search_nor, equals: "{B}"}, {var: search_actual, equals: "{V}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is neither {A} nor {B}: it is {V}."}}
          - if: [{var: search_outcome, equals: found}, {var: search_neither, equals: "{A}"}, {var: search_nor, equals: "{B}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is neither {A} nor {B}."}}
          # "Is the cup red?" of a cup that is not red
          - if: [{var: search_outcome, equals: not-found}, {var: search_subject, equals: "{S}"}, {var: search_denied, equals: "{A}"}]
            then: {util: 1, set: {u_m: "No, the {S} is not {A}."}}
          # property and place of one object
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskAttribute(*)"}, {var: search_attribute, equals: "{V}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is {V}."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskWhere(*)"}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is {P}."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskWhat(*)"}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is the one {P}. To tell you what it is, I need to see it up close: please show it to me and ask: What is this?"}}
          # instructions: carried out (kille/agent/instructions.py), one object at a time
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Instruct(*)"}, {var: search_instruction, equals: "{I}"}]
            then: {util: 1, set: {a_m: "Carry({I})"}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Instruct(*)"}]
            then: {util: 1, set: {u_m: "I can only move one object at a time. Which one do you mean?"}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Mention(*)"}]
            then: {util: 1, set: {u_m: "I see it."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AssertExists(*)"}]
            then: {util: 1, set: {u_m: "Yes, I see it too."}}
          - if: [{var: search_outcome, equals: found}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "Yes: the {D} is the one {P}."}}
          - if: [{var: search_outcome, equals: found}, {var: search_count, equals: "1"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "Yes, I see the {D}."}}
          - if: [{var: search_outcome, equals: found}, {var: search_count, equals: "{N}"}, {var: search_plural, equals: "{D}"}]
            then: {util: 1, set: {u_m: "Yes, I see {N} {D}."}}
          - if: {var: search_outcome, equals: found}
            then: {util: 1, set: {u_m: "Yes."}}
          - if: [{var: search_outcome, equals: not-found}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I could not find any {D}."}}
          # the grounding paper's clarification question for an ambiguous "the"
          - if: [{var: search_outcome, equals: ambiguous}, {var: search_phrase, equals: "{D}"}, {var: search_choices, equals: "{C}"}]
            then: {util: 1, set: {u_m: "Which {D}: {C}?"}}
          - if: [{var: search_outcome, equals: ambiguous}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I see more than one {D}. Which one do you mean?"}}
          - if: [{var: search_outcome, equals: unsupported}, {var: search_unsupported, equals: "{W}"}, {var: search_noun, equals: "{W}"}]
            then: {util: 1, set: {u_m: "I do not know what a {W} looks like."}}
          - if: [{var: search_outcome, equals: unsupported}, {var: search_unsupported, equals: "{W}"}]
            then: {util: 1, set: {u_m: "I do not know how to see '{W}'."}}
  - id: instruction-replies
    trigger: percept
    rules:
      - id: carried
        cases:
          - if: [{var: percept, equals: "Carried(pickup)"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I am picking up the {D}."}}
          - if: [{var: percept, equals: "Carried(take)"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I am taking the {D}."}}
          - if: [{var: percept, equals: "Carried(give)"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I am handing you the {D}."}}
          - if: [{var: percept, equals: "Carried(put)"}, {var: search_phrase, equals: "{D}"}, {var: search_goal_phrase, equals: "{G}"}]
            then: {util: 1, set: {u_m: "I am putting the {D} {G}."}}
          - if: [{var: percept, equals: CannotCarry}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I can see the {D}, but I cannot move objects here."}}
          - if: [{var: percept, equals: CannotPlace}, {var: search_phrase, equals: "{D}"}, {var: search_goal_phrase, equals: "{G}"}]
            then: {util: 1, set: {u_m: "I cannot put the {D} {G}."}}
          - if: [{var: percept, equals: CannotPlace}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I cannot do that with the {D}."}}
  - id: early-feedback
    trigger: early
    rules:
      # before the utterance ends: a word already leaves nothing to find ("the purple ...")
      - id: nothing-found
        if: [{var: early, equals: NothingFound}, {var: early_phrase, equals: "{D}"}]
        then: {util: 1, set: {u_m: "I do not see any {D}."}}
