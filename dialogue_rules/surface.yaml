# The last touch on what the agent says: "a" becomes "an" before a vowel ("an apple").
name: surface
models:
  - id: articles
    trigger: u_m
    rules:
      - id: an
        cases:
          - if: {var: u_m, equals: "{X} a a{Y}"}
            then: {set: {u_m: "{X} an a{Y}"}}
          - if: {var: u_m, equals: "{X} a e{Y}"}
            then: {set: {u_m: "{X} an e{Y}"}}
          - if: {var: u_m, equals: "{X} a i{Y}"}
            then: {set: {u_m: "{X} an i{Y}"}}
          - if: {var: u_m, equals: "{X} a o{Y}"}
            then: {set: {u_m: "{X} an o{Y}"}}
