# The step-by-step example of OpenDial (github plison/opendial, MIT, (c) 2011-2015 Pierre Lison),
# converted with `kille domain convert`: a robot told to move left or right asks again when unsure.
version: 1
name: step-by-step
models:
  - id: model1
    trigger: u_u
    rules:
      - id: rule1
        cases:
          - if:
              any:
                - {var: u_u, contains: turn * left}
                - {var: u_u, contains: move * left}
                - {var: u_u, contains: go * left}
            then: {set: {a_u: Request(Left)}}
          - if:
              any:
                - {var: u_u, contains: turn * right}
                - {var: u_u, contains: move * right}
                - {var: u_u, contains: go * right}
            then: {set: {a_u: Request(Right)}}
          - if:
              any:
                - {var: u_u, contains: move * forward}
                - {var: u_u, contains: go * forward}
                - {var: u_u, contains: move * forwards}
                - {var: u_u, contains: go * forwards}
                - {var: u_u, contains: go * straight}
            then: {set: {a_u: Request(Forward)}}
          - if: {any: [{var: u_u, contains: move * backward}, {var: u_u, contains: go * backward}]}
            then: {set: {a_u: Request(Backward)}}
          - if: {var: u_u, contains: stop}
            then: {set: {a_u: Request(Stop)}}
  - id: model2
    trigger: a_u
    rules:
      - id: movement
        if: {var: a_u, equals: "Request({X})"}
        then: {util: 1, set: {a_m: "Move({X})"}}
      - id: negative
        then: {util: -0.5, set: {a_m: Move(*)}}
      - id: repeat
        then: {util: 0.2, set: {a_m: AskRepeat}}
  - id: model3
    trigger: a_m
    rules:
      - id: rule2
        cases:
          - if: {var: a_m, equals: "Move({X})"}
            then: {util: 1, set: {u_m: "Ok, moving {X}"}}
          - if: {var: a_m, equals: AskRepeat}
            then: {util: 1, set: {u_m: "Sorry, could you repeat?"}}
  - id: model4
    trigger: a_m
    rules:
      - id: rule3
        if: {var: a_m, equals: AskRepeat}
        then: {prob: 0.95, set: {a_u^p: "{a_u}"}}
