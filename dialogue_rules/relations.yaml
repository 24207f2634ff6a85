# Spatial relations: direct instruction (game 2) and self-initiative (game 5).
name: relations
initial_state:
  phrase(left_of): to the left of
  phrase(right_of): to the right of
  phrase(in_front_of): in front of
  phrase(behind): behind
  phrase(near): near
  phrase(close_to): close to
  phrase(next_to): next to
  phrase(on): "on"
  phrase(under): under
  phrase(above): above
  phrase(below): below
  # the converse of each relation, learned from the same example seen the other way round
  converse(left_of): to the right of
  converse(right_of): to the left of
  converse(in_front_of): behind
  converse(behind): in front of
  converse(near): near
  converse(close_to): close to
  converse(next_to): next to
  converse(above): below
  converse(below): above
models:
  - id: relation-actions
    trigger: a_u
    rules:
      - id: learn-relation
        cases:
          - if:
              - {var: a_u, equals: "TeachRelation({A},{R},{B})"}
              - {var: "phrase({R})", equals: "{P}"}
              - {var: "converse({R})", equals: "{Q}"}
            then: {util: 1, set: {a_m: "LearnRelation({P},{A},{B},{Q})"}}
          - if:
              - {var: a_u, equals: "TeachRelation({A},{R},{B})"}
              - {var: "phrase({R})", equals: "{P}"}
            then: {util: 1, set: {a_m: "LearnRelation({P},{A},{B})"}}
      - id: describe-relations
        # the target of the last relation taught first: with one description taught, both
        # orders of a pair are described equally well, and the taught one is right
        cases:
          - if: {var: a_u, equals: "AskWhere(dem,*)"}
            then: []
          - if: {var: a_u, equals: "AskWhere(*,[],{N})"}
            then: {util: 1, set: {a_m: "DescribeRelations({N})"}}
          - if: [{var: a_u, equals: AskWhere}, {var: relation_target, equals: "{T}"}]
            then: {util: 1, set: {a_m: "DescribeRelations({T})"}}
          - if: {var: a_u, equals: AskWhere}
            then: {util: 1, set: {a_m: DescribeRelations}}

  - id: looking
    trigger: scene
    rules:
      - id: observe
        if: {var: scene, equals: Changed}
        then: {util: 1, set: {a_m: Observe}}

  - id: relation-replies
    trigger: percept
    rules:
      - id: relation-learned
        if: {var: percept, equals: "RelationLearned({P})"}
        then: {util: 1, set: {u_m: "OK, this relation is called “{P}”."}}
      - id: not-in-view
        if: {var: percept, equals: "NotInView({L})"}
        then: {util: 1, set: {u_m: "I cannot see a {L} here."}}
      - id: no-relations
        if: {var: percept, equals: NoRelationsKnown}
        then: {util: 1, set: {u_m: "I do not know how to say where things are yet. Please tell me where they are."}}
      - id: too-few
        if: {var: percept, equals: TooFewObjects}
        then: {util: 1, set: {u_m: "I need to see two objects I know to tell where they are."}}
      - id: described
        if:
          - {var: percept, equals: RelationDescribed}
          - {var: relation, equals: "{R}"}
          - {var: relation_target, equals: "{T}"}
          - {var: relation_landmark, equals: "{M}"}
        then: {util: 1, set: {u_m: "The {T} is {R} the {M}."}}
      - id: self-initiative
        if:
          - {var: percept, equals: SceneObserved}
          - {var: visible_count, equals: 2}
          - {var: relation_examples, equals: 0}
          - {var: score(1), greater: 0.1}
          - {var: score(2), greater: 0.1}
          - {var: object(1), equals: "{A}"}
          - {var: object(2), equals: "{B}"}
          - {not: {var: object(1), equals: {var: object(2)}}}
        then: {util: 1, set: {u_m: "One of the objects is a {A}, the other one is a {B}. Please tell me where things are."}}
