# Questions and instructions about the objects on the table. The agent's visual searches run
# while the words arrive and report in search_outcome; the determiner decided the outcome.
name: grounding
models:
  - id: grounding-replies
    trigger: a_u
    rules:
      - id: answer
        cases:
          - if:
              not: {var: a_u, equals: "(AskSee|Mention|AskExists|AssertExists|AskProperty|AssertProperty|AskRelation|AskAttribute|Instruct)(*)"}
            then: []
          - if: {var: search_outcome, equals: no-view}
            then: {util: 1, set: {u_m: "I cannot make out the table and what stands on it."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "AskAttribute(*)"}, {var: search_attribute, equals: "{V}"}]
            then: {util: 1, set: {u_m: "It is {V}."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Instruct(*)"}]
            then: {util: 1, set: {u_m: "Yes."}}
          - if: [{var: search_outcome, equals: found}, {var: a_u, equals: "Mention(*)"}]
            then: {util: 1, set: {u_m: "I see it."}}
          - if: {var: search_outcome, equals: found}
            then: {util: 1, set: {u_m: "Yes."}}
          - if: [{var: search_outcome, equals: not-found}, {var: search_phrase, equals: "{D}"}]
            then: {util: 1, set: {u_m: "I could not find any {D}."}}
          - if: {var: search_outcome, equals: ambiguous}
            then: {util: 1, set: {u_m: "I was not able to identify a single referent. Please use a uniquely-identifying description."}}
          - if: [{var: search_outcome, equals: unsupported}, {var: search_unsupported, equals: "{W}"}, {var: search_noun, equals: "{W}"}]
            then: {util: 1, set: {u_m: "I do not know what a {W} looks like."}}
          - if: [{var: search_outcome, equals: unsupported}, {var: search_unsupported, equals: "{W}"}]
            then: {util: 1, set: {u_m: "I do not know how to see '{W}'."}}
