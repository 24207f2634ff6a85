# The bundled table-top scene: the KILLE paper's ten categories, three instances each.
# Instances of one category share a shape, a texture style and (nearly) a colour; seeds make them differ.
# Objects with a place stand on the table; the others wait off the table until shown.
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
  - id: apple-1
    category: apple
    shape: sphere
    size: [0.08, 0.08, 0.08]
    colour: [190, 30, 30]
    texture: {style: speckle, seed: 101}
    place: {x: -0.45, y: 1.25, yaw: 0}
  - id: apple-2
    category: apple
    shape: sphere
    size: [0.08, 0.08, 0.08]
    colour: [175, 40, 35]
    texture: {style: speckle, seed: 102}
  - id: apple-3
    category: apple
    shape: sphere
    size: [0.08, 0.08, 0.08]
    colour: [200, 45, 30]
    texture: {style: speckle, seed: 103}
  - id: banana-1
    category: banana
    shape: ellipsoid
    size: [0.2, 0.045, 0.04]
    colour: [230, 200, 50]
    texture: {style: streaks, seed: 104}
    place: {x: 0.2, y: 1.75, yaw: -20}
  - id: banana-2
    category: banana
    shape: ellipsoid
    size: [0.2, 0.045, 0.04]
    colour: [225, 195, 60]
    texture: {style: streaks, seed: 105}
  - id: banana-3
    category: banana
    shape: ellipsoid
    size: [0.2, 0.045, 0.04]
    colour: [235, 205, 45]
    texture: {style: streaks, seed: 106}
  - id: teddy-bear-1
    category: teddy bear
    shape: ellipsoid
    size: [0.18, 0.14, 0.25]
    colour: [140, 95, 55]
    texture: {style: fur, seed: 107}
    place: {x: 0.45, y: 1.8, yaw: 0}
  - id: teddy-bear-2
    category: teddy bear
    shape: ellipsoid
    size: [0.18, 0.14, 0.25]
    colour: [150, 100, 60]
    texture: {style: fur, seed: 108}
  - id: teddy-bear-3
    category: teddy bear
    shape: ellipsoid
    size: [0.18, 0.14, 0.25]
    colour: [130, 90, 50]
    texture: {style: fur, seed: 109}
  - id: book-1
    category: book
    shape: box
    size: [0.16, 0.03, 0.23]
    colour: [40, 70, 150]
    texture: {style: print, seed: 110}
    place: {x: -0.25, y: 1.6, yaw: 0}
  - id: book-2
    category: book
    shape: box
    size: [0.16, 0.03, 0.23]
    colour: [50, 60, 140]
    texture: {style: print, seed: 111}
  - id: book-3
    category: book
    shape: box
    size: [0.16, 0.03, 0.23]
    colour: [35, 80, 160]
    texture: {style: print, seed: 112}
  - id: cap-1
    category: cap
    shape: ellipsoid
    size: [0.2, 0.24, 0.1]
    colour: [30, 40, 90]
    texture: {style: fabric, seed: 113}
    place: {x: -0.2, y: 1.3, yaw: 15}
  - id: cap-2
    category: cap
    shape: ellipsoid
    size: [0.2, 0.24, 0.1]
    colour: [40, 45, 100]
    texture: {style: fabric, seed: 114}
  - id: cap-3
    category: cap
    shape: ellipsoid
    size: [0.2, 0.24, 0.1]
    colour: [25, 35, 80]
    texture: {style: fabric, seed: 115}
  - id: car-1
    category: car
    shape: box
    size: [0.16, 0.08, 0.06]
    colour: [200, 30, 30]
    texture: {style: livery, seed: 116}
    place: {x: 0.45, y: 1.55, yaw: 30}
  - id: car-2
    category: car
    shape: box
    size: [0.16, 0.08, 0.06]
    colour: [190, 40, 35]
    texture: {style: livery, seed: 117}
  - id: car-3
    category: car
    shape: box
    size: [0.16, 0.08, 0.06]
    colour: [210, 35, 40]
    texture: {style: livery, seed: 118}
  - id: cup-1
    category: cup
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    colour: [232, 230, 222]
    texture: {style: pattern, seed: 119}
    place: {x: 0.3, y: 1.3, yaw: 0}
  - id: cup-2
    category: cup
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    colour: [225, 225, 215]
    texture: {style: pattern, seed: 120}
  - id: cup-3
    category: cup
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    colour: [238, 236, 230]
    texture: {style: pattern, seed: 121}
  - id: paint-can-1
    category: paint can
    shape: cylinder
    size: [0.11, 0.11, 0.13]
    colour: [180, 180, 186]
    texture: {style: label, seed: 122}
    place: {x: -0.5, y: 1.7, yaw: 0}
  - id: paint-can-2
    category: paint can
    shape: cylinder
    size: [0.11, 0.11, 0.13]
    colour: [170, 172, 178]
    texture: {style: label, seed: 123}
  - id: paint-can-3
    category: paint can
    shape: cylinder
    size: [0.11, 0.11, 0.13]
    colour: [190, 188, 192]
    texture: {style: label, seed: 124}
  - id: shoe-1
    category: shoe
    shape: ellipsoid
    size: [0.28, 0.1, 0.11]
    colour: [230, 230, 230]
    texture: {style: mesh, seed: 125}
    place: {x: 0.15, y: 1.45, yaw: 70}
  - id: shoe-2
    category: shoe
    shape: ellipsoid
    size: [0.28, 0.1, 0.11]
    colour: [220, 220, 225]
    texture: {style: mesh, seed: 126}
  - id: shoe-3
    category: shoe
    shape: ellipsoid
    size: [0.28, 0.1, 0.11]
    colour: [235, 232, 228]
    texture: {style: mesh, seed: 127}
  - id: shoe-box-1
    category: shoe-box
    shape: box
    size: [0.32, 0.2, 0.12]
    colour: [170, 130, 90]
    texture: {style: cardboard, seed: 128}
    place: {x: 0.0, y: 1.65, yaw: 0}
  - id: shoe-box-2
    category: shoe-box
    shape: box
    size: [0.32, 0.2, 0.12]
    colour: [160, 120, 85]
    texture: {style: cardboard, seed: 129}
  - id: shoe-box-3
    category: shoe-box
    shape: box
    size: [0.32, 0.2, 0.12]
    colour: [180, 140, 95]
    texture: {style: cardboard, seed: 130}
