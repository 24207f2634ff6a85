# Questions and instructions about the objects on the table. The agent's visual searches run
# while the words arrive and report in search_outcome; the determiner decided the outcome.
name: grounding
initial_state:
  comparative(big): bigger
  comparative(small): smaller
  comparative(tall): taller
  comparative(short): shorter
models:
  - id: grounding-replies
    trigger: a_u
    rules:
      - id: answer
        cases:
          - if:
              not: {var: a_u, equals: "(AskSee|Mention|AskExists|AssertExists|AskProperty|AssertProperty|AskRelation|AskAttribute|Instruct|Count|AskWhich|AskCompare|AssertCompare|AskWhat|AskWhere)(*)"}
            then: []
          - if: {var: a_u, equals: "(AskWhere(*,[],*)|AskWhat(dem,*)|AskWhich(*)|AskCompare(*)|AssertCompare(*))"}
            then: []
          - if: {var: search_outcome, equals: no-view}
            then: {util: 1, set: {u_m: "I cannot make out the table and what stands on it."}}
          # counting: "How many red objects are there?"
          - if: [{var: a_u, equals: "Count(*)"}, {var: search_count, equals: "1"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "There is one {D}."}}
          - if: [{var: a_u, equals: "Count(*)"}, {var: search_outcome, equals: "(found|not-found)"}, {var: search_count, equals: "0"}, {var: search_plural, equals: "{P}"}]
            then: {util: 1, set: {u_m: "There are no {P}."}}
          - if: [{var: a_u, equals: "Count(*)"}, {var: search_outcome, equals: found}, {var: search_count, equals: "{N}"}, {var: search_plural, equals: "{P}"}]
            then: {util: 1, set: {u_m: "There are {N} {P}."}}
          # property and place of one object
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskAttribute(*)"}, {var: search_attribute, equals: "{V}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is {V}."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskWhere(*)"}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is {P}."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskWhat(*)"}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "The {D} is the one {P}. To tell you what it is, I need to see it up close: please show it to me and ask: What is this?"}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Instruct(*)"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I can see the {D}, but I cannot move objects."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Mention(*)"}]
            then: {util: 1, set: {u_m: "I see it."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AssertExists(*)"}]
            then: {util: 1, set: {u_m: "Yes, I see it too."}}
          - if: [{var: search_outcome, equals: found}, {var: search_position, equals: "{P}"}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "Yes: the {D} is the one {P}."}}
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
  - id: comparison-replies
    trigger: a_u
    rules:
      - id: compare
        cases:
          - if: {var: search_outcome, equals: no-view}
            then: []
          # comparisons: "Which object is bigger?" "Is the book bigger than the cup?"
          - if: [{var: a_u, equals: "AskWhich(*)"}, {var: search_measure, equals: "{W}"}, {var: search_winner, equals: none}]
            then: {util: 1, set: {u_m: "I need to see at least two of them to compare them."}}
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
