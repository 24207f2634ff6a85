# A small bundled scene for tests: two cups, a book and an apple (the apple is off the table).
version: 1
seed: 7
camera:
  position: [0.0, 0.0, 0.40]
  look_at: [0.0, 1.2, 0.0]
  width: 640
  height: 480
  intrinsics: {fx: 525.0, fy: 525.0, cx: 319.5, cy: 239.5}
  fps: 30
sensor:
  min_range: 0.7
  max_range: 3.5
  depth_noise: 0.0014
  quantise: true
  border: [8, 0, 0, 0]
  hole_rate: 0.0005
  edge_dropout: 0.5
  colour_noise: 2.0
lights:
  ambient: 0.45
  intensity: 0.7
  direction: [0.3, -0.6, 1.0]
table:
  x: [-0.6, 0.6]
  y: [1.1, 1.9]
  colour: [150, 112, 78]
  texture: {style: wood, seed: 1}
room:
  floor: -0.75
  wall: 3.0
  floor_colour: [110, 110, 118]
  wall_colour: [205, 200, 190]
focus:
  position: [0.0, 0.82, 0.17]
objects:
  - id: cup-1
    category: cup
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    colour: [232, 230, 222]
    texture: {style: pattern, seed: 119}
    place: {x: 0.25, y: 1.35, yaw: 0}
  - id: cup-2
    category: cup
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    colour: [225, 225, 215]
    texture: {style: pattern, seed: 120}
  - id: book-1
    category: book
    shape: box
    size: [0.16, 0.03, 0.23]
    colour: [40, 70, 150]
    texture: {style: print, seed: 110}
    place: {x: -0.25, y: 1.5, yaw: 0}
  - id: apple-1
    category: apple
    shape: sphere
    size: [0.08, 0.08, 0.08]
    colour: [190, 30, 30]
    texture: {style: speckle, seed: 101}
