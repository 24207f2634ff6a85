# What the tutor says that no game takes up: social turns, questions about the agent, and
# anything not understood.
name: conversation
models:
  - id: social
    trigger: a_u
    rules:
      - id: social
        cases:
          - if: {var: a_u, equals: "Social(thanks)"}
            then: {util: 1, set: {u_m: "You are welcome."}}
          - if: {var: a_u, equals: "Social(greeting)"}
            then: {util: 1, set: {u_m: "Hello! Show me an object and tell me what it is, for example: This is a cup."}}
          - if: {var: a_u, equals: "Social(farewell)"}
            then: {util: 1, set: {u_m: "Goodbye! I will remember what you taught me."}}
          - if: {var: a_u, equals: "Social(apology)"}
            then: {util: 1, set: {u_m: "No problem."}}
          - if: {var: a_u, equals: "Social(praise)"}
            then: {util: 1, set: {u_m: "Thank you!"}}
      - id: abilities
        if: {var: a_u, equals: AskAbilities}
        then:
          util: 1
          set: {u_m: "I can learn the names of objects you show me (This is a cup.) and where things are (The book is to the left of the box.). Ask me: What is this? Where is the book? Do you see a red object? How many cups are there? Which object is bigger? What colour is the cup?"}
      - id: nothing-to-ask-again
        if: {var: a_u, equals: "AskAgain(*)"}
        then: {util: 1, set: {u_m: "Please ask me the whole question, for example: Where is the box?"}}
      - id: nothing-to-choose
        if: {var: a_u, equals: "Select(*)"}
        then: {util: 1, set: {u_m: "I did not ask you to choose between objects. What would you like to know?"}}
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
