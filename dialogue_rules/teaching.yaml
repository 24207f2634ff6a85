# Teaching objects (game 1), feedback (game 4), unlearning (games 6 and 7), renaming (game 8) and
# active learning: asking for another example of a category not yet recognised reliably.
name: teaching
models:
  - id: teaching-actions
    trigger: a_u
    rules:
      - id: learn
        cases:
          - if: {var: a_u, equals: "Teach({L},(def|indef|all|dem),*)"}
            then: {util: 1, set: {u_m: "I learn what you show me. Please hold it in front of me and say: This is a {L}."}}
          - if: {var: a_u, equals: "Teach({L})"}
            then: {util: 1, set: {a_m: "Learn({L})"}}
      - id: forget
        if: {var: a_u, equals: "Forget({L})"}
        then: {util: 1, set: {a_m: "Forget({L})"}}
      - id: feedback
        cases:
          - if: [{var: a_u, equals: Confirm}, {var: percept, equals: "Recognised({L})"}]
            then: {util: 1, set: {a_m: "Reinforce({L})"}}
          # percept stands for the turn after it only (the agent clears it)
          - if: [{var: a_u, equals: Confirm}, {var: percept, equals: None}]
            then: {util: 1, set: {u_m: "There is nothing for me to confirm yet. Show me an object and ask me: What is this?"}}
          - if: {var: a_u, equals: Confirm}
            then: {util: 1, set: {u_m: "Good."}}
          - if: [{var: a_u, equals: Reject}, {var: percept, equals: "(Learned|Reinforced|Renamed)(*)"}]
            then: {util: 1, set: {a_m: Unlearn}}
          - if: [{var: a_u, equals: Reject}, {var: percept, equals: None}]
            then: {util: 1, set: {u_m: "I have not said anything you could say no to. What do you mean?"}}
          - if: {var: a_u, equals: Reject}
            then: {util: 1, set: {u_m: "OK, sorry."}}
      - id: correction
        cases:
          - if: [{var: a_u, equals: "Correct({N})"}, {var: percept, equals: "(Learned|Renamed)(*)"}]
            then: {util: 1, set: {a_m: "Rename({N})"}}
          - if: [{var: a_u, equals: "Correct({N})"}, {var: percept, equals: "Recognised(*)"}]
            then: {util: 1, set: {a_m: "Reinforce({N})"}}
          - if: {var: a_u, equals: "Correct({N})"}
            then: {util: 1, set: {a_m: "Learn({N})"}}
      - id: denial
        cases:
          - if: {var: a_u, equals: "Deny({N},(def|indef|all|dem),*)"}
            then: {util: 1, set: {u_m: "OK. What is it then?"}}
          - if: [{var: a_u, equals: "Deny({N})"}, {var: percept, equals: "Recognised({N})"}]
            then: {util: 1, set: {u_m: "OK, sorry. What is it?"}}
          - if: {var: a_u, equals: "Deny({N})"}
            then: {util: 1, set: {u_m: "OK. What is it then?"}}

  - id: teaching-replies
    trigger: percept
    rules:
      - id: learned
        cases:
          - if:
              - {var: percept, equals: "Learned({L})"}
              - {var: instances, greater: 1}
              - {var: accuracy, less: 0.5}
            then:
              util: 1
              set: {u_m: "OK, I learned a {L}. I cannot recognise a {L} reliably yet: please show me another {L}."}
          - if: {var: percept, equals: "Learned({L})"}
            then: {util: 1, set: {u_m: "OK, I learned a {L}."}}
      - id: reinforced
        if: {var: percept, equals: "Reinforced({L})"}
        then: {util: 1, set: {u_m: "Thank you. I added this {L} to what I know."}}
      - id: unlearned
        if: {var: percept, equals: "Unlearned({L})"}
        then: {util: 1, set: {u_m: "OK, sorry. I will ignore it."}}
      - id: renamed
        if: {var: percept, equals: "Renamed({L})"}
        then: {util: 1, set: {u_m: "OK, sorry. This is a {L}."}}
      - id: forgot
        if: {var: percept, equals: "Forgot({L})"}
        then: {util: 1, set: {u_m: "OK. I forgot what a {L} is."}}
      - id: unknown
        if: {var: percept, equals: "Unknown({L})"}
        then: {util: 1, set: {u_m: "I do not know what a {L} is, so there is nothing to forget."}}
      - id: nothing-to-unlearn
        if: {var: percept, equals: NothingToUnlearn}
        then: {util: 1, set: {u_m: "I have not learned anything I could take back."}}
      - id: nothing-in-focus
        if: {var: percept, equals: NothingInFocus}
        then: {util: 1, set: {u_m: "I cannot see any object in front of me. Please show me one."}}
      - id: failed
        if: {var: percept, equals: "Failed(*)"}
        then: {util: 1, set: {u_m: "Sorry, I could not do that."}}
