# What the tutor says that no game takes up.
name: conversation
models:
  - id: not-understood
    trigger: a_u
    rules:
      - id: not-understood
        cases:
          - if: {var: a_u, equals: "NotUnderstood({W})"}
            then: {util: 1, set: {u_m: "Sorry, I do not know the word '{W}'."}}
          - if: {var: a_u, equals: NotUnderstood}
            then: {util: 1, set: {u_m: "Sorry, I did not understand that. You can teach me, for example: This is a cup."}}
  - id: unanswered
    trigger: unanswered
    rules:
      - id: unanswered
        then: {util: 1, set: {u_m: "Sorry, I cannot help with that yet."}}
