# Describing the object in focus, with (un)certainty (game 3), and asking for another example
# when the category is not recognised reliably (active learning).
name: describing
models:
  - id: describing-actions
    trigger: a_u
    rules:
      - id: describe
        if: {var: a_u, equals: "(AskWhat|AskIs(*))"}
        then: {util: 1, set: {a_m: Describe}}

  - id: describing-replies
    trigger: percept
    rules:
      - id: recognised
        cases:
          - if:
              - {var: percept, equals: "Recognised({B})"}
              - {var: a_u, equals: "AskIs({B})"}
            then: {util: 1, set: {u_m: "Yes, this is a {B}."}}
          - if:
              - {var: percept, equals: "Recognised({B})"}
              - {var: a_u, equals: "AskIs({L})"}
            then: {util: 1, set: {u_m: "No, I think this is a {B}."}}
          - if:
              - {var: percept, equals: "Recognised(*)"}
              - {var: focus_margin, less: 0}
            then: {util: 1, set: {u_m: "I do not know what this is. What is it?"}}
          - if:
              - {var: percept, equals: "Recognised({B})"}
              - {var: focus_ratio, greater: 0.6}
              - {var: focus_second, equals: "{S}"}
            then: {util: 1, set: {u_m: "I think this is a {B}, but it might also be a {S}."}}
          - if:
              - {var: percept, equals: "Recognised({B})"}
              - {var: accuracy, less: 0.5}
            then:
              util: 1
              set: {u_m: "I think this is a {B}, but I cannot recognise a {B} reliably yet. Please show me another {B}."}
          - if: {var: percept, equals: "Recognised({B})"}
            then: {util: 1, set: {u_m: "This is a {B}."}}
      - id: nothing-known
        if: {var: percept, equals: NothingKnown}
        then: {util: 1, set: {u_m: "I do not know any objects yet. Please teach me one."}}
