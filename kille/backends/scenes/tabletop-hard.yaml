# The hard world: the KILLE paper's ten categories, four instances each, whose surfaces are real
# photographs (scikit-image's bundled images; Debian's mate-backgrounds and plasma-workspace-wallpapers,
# GPL-2+), loaded from the installed packages at run time (docs/scenes.md, "Photographs").
# Instances of one category are different photographs (two different mugs, not two renders of one);
# the cup and the paint can share one cylinder and differ only in print; the cap is yellow like the banana.
# Clutter stands on the table behind and beside the presentation area; four hands with different skin
# tones can hold what is shown; the sensor has Kinect v1 projector shadows, wide holes at depth edges,
# motion blur, auto-exposure and white-balance drift; the light makes highlights and shadows on the table.
version: 1
seed: 11
sensor:
  min_range: 0.7
  max_range: 3.5
  depth_noise: 0.0014
  quantise: true
  border: [8, 0, 0, 0]
  hole_rate: 0.001
  edge_dropout: 0.7
  colour_noise: 3.0
  depth_shadows: true
  baseline: 0.075
  edge_holes: 2
  exposure: 0.2
  white_balance: 0.06
  motion_blur: 6.0
lights:
  ambient: 0.45
  intensity: 0.7
  direction: [0.3, -0.6, 1.0]
  specular: 0.35
  shininess: 30
  shadows: 0.8
table:
  x: [-0.6, 0.6]
  y: [1.1, 1.9]
  colour: [150, 112, 78]
  texture: {style: wood, seed: 1}
focus:
  position: [0.0, 0.82, 0.17]
objects:
- id: apple-1
  category: apple
  shape: sphere
  size: [0.08, 0.08, 0.08]
  colour: [190, 30, 30]
  texture:
    style: photo
    image: skimage:retina
    crop: [0.3, 0.25, 0.5]
- id: apple-2
  category: apple
  shape: sphere
  size: [0.086, 0.086, 0.086]
  colour: [190, 30, 30]
  texture:
    style: photo
    image: mate:nature/FreshFlower
    crop: [0.25, 0.1, 0.7]
- id: apple-3
  category: apple
  shape: sphere
  size: [0.074, 0.074, 0.074]
  colour: [190, 30, 30]
  texture:
    style: photo
    image: mate:nature/Garden
    crop: [0.35, 0.15, 0.7]
- id: apple-4
  category: apple
  shape: sphere
  size: [0.084, 0.084, 0.084]
  colour: [190, 30, 30]
  texture:
    style: photo
    image: plasma:FallenLeaf
    crop: [0.3, 0.1, 0.8]
- id: banana-1
  category: banana
  shape: ellipsoid
  size: [0.2, 0.045, 0.04]
  colour: [230, 200, 50]
  texture:
    style: photo
    image: mate:nature/YellowFlower
    crop: [0.35, 0.05, 0.8]
- id: banana-2
  category: banana
  shape: ellipsoid
  size: [0.216, 0.049, 0.043]
  colour: [230, 200, 50]
  texture:
    style: photo
    image: mate:nature/Dune
    crop: [0.3, 0.35, 0.6]
- id: banana-3
  category: banana
  shape: ellipsoid
  size: [0.186, 0.042, 0.037]
  colour: [230, 200, 50]
  texture:
    style: photo
    image: plasma:Autumn
    crop: [0.0, 0.3, 0.7]
- id: banana-4
  category: banana
  shape: ellipsoid
  size: [0.21, 0.047, 0.042]
  colour: [230, 200, 50]
  texture:
    style: photo
    image: mate:nature/TwoWings
    crop: [0.1, 0.05, 0.9]
- id: teddy-bear-1
  category: teddy bear
  shape: ellipsoid
  size: [0.18, 0.14, 0.25]
  colour: [140, 95, 55]
  texture:
    style: photo
    image: skimage:chelsea
    crop: [0.1, 0.0, 1.0]
- id: teddy-bear-2
  category: teddy bear
  shape: ellipsoid
  size: [0.194, 0.151, 0.27]
  colour: [140, 95, 55]
  texture:
    style: photo
    image: skimage:ihc
    crop: [0.0, 0.0, 1.0]
- id: teddy-bear-3
  category: teddy bear
  shape: ellipsoid
  size: [0.167, 0.13, 0.233]
  colour: [140, 95, 55]
  texture:
    style: photo
    image: mate:nature/Wood
    crop: [0.2, 0.0, 1.0]
- id: teddy-bear-4
  category: teddy bear
  shape: ellipsoid
  size: [0.189, 0.147, 0.263]
  colour: [140, 95, 55]
  texture:
    style: photo
    image: skimage:brick
    crop: [0.0, 0.0, 1.0]
- id: book-1
  category: book
  shape: box
  size: [0.16, 0.03, 0.23]
  colour: [40, 70, 150]
  texture:
    style: photo
    image: skimage:astronaut
    crop: [0.0, 0.0, 1.0]
- id: book-2
  category: book
  shape: box
  size: [0.173, 0.032, 0.248]
  colour: [40, 70, 150]
  texture:
    style: photo
    image: skimage:rocket
    crop: [0.15, 0.0, 1.0]
- id: book-3
  category: book
  shape: box
  size: [0.149, 0.028, 0.214]
  colour: [40, 70, 150]
  texture:
    style: photo
    image: skimage:text
    crop: [0.05, 0.0, 1.0]
- id: book-4
  category: book
  shape: box
  size: [0.168, 0.032, 0.242]
  colour: [40, 70, 150]
  texture:
    style: photo
    image: skimage:hubble_deep_field
    crop: [0.0, 0.0, 1.0]
- id: cap-1
  category: cap
  shape: ellipsoid
  size: [0.2, 0.24, 0.1]
  colour: [225, 195, 55]
  texture:
    style: photo
    image: skimage:grass
    crop: [0.0, 0.0, 1.0]
- id: cap-2
  category: cap
  shape: ellipsoid
  size: [0.216, 0.259, 0.108]
  colour: [225, 195, 55]
  texture:
    style: photo
    image: mate:nature/Blinds
    crop: [0.2, 0.0, 1.0]
- id: cap-3
  category: cap
  shape: ellipsoid
  size: [0.186, 0.223, 0.093]
  colour: [225, 195, 55]
  texture:
    style: photo
    image: mate:nature/Storm
    crop: [0.2, 0.0, 1.0]
- id: cap-4
  category: cap
  shape: ellipsoid
  size: [0.21, 0.252, 0.105]
  colour: [30, 40, 90]
  texture:
    style: photo
    image: skimage:camera
    crop: [0.0, 0.0, 0.6]
- id: car-1
  category: car
  shape: box
  size: [0.16, 0.08, 0.06]
  colour: [200, 30, 30]
  texture:
    style: photo
    image: skimage:motorcycle_left
    crop: [0.2, 0.1, 0.85]
- id: car-2
  category: car
  shape: box
  size: [0.173, 0.086, 0.065]
  colour: [200, 30, 30]
  texture:
    style: photo
    image: plasma:EveningGlow
    crop: [0.0, 0.3, 0.7]
- id: car-3
  category: car
  shape: box
  size: [0.149, 0.074, 0.056]
  colour: [200, 30, 30]
  texture:
    style: photo
    image: mate:nature/LadyBird
    crop: [0.3, 0.1, 0.8]
- id: car-4
  category: car
  shape: box
  size: [0.168, 0.084, 0.063]
  colour: [200, 30, 30]
  texture:
    style: photo
    image: skimage:moon
    crop: [0.0, 0.0, 1.0]
- id: cup-1
  category: cup
  shape: cylinder
  size: [0.09, 0.09, 0.12]
  colour: [232, 230, 222]
  texture:
    style: photo
    image: skimage:coffee
    crop: [0.1, 0.0, 1.0]
- id: cup-2
  category: cup
  shape: cylinder
  size: [0.097, 0.097, 0.13]
  colour: [232, 230, 222]
  texture:
    style: photo
    image: mate:nature/Aqua
    crop: [0.25, 0.0, 1.0]
- id: cup-3
  category: cup
  shape: cylinder
  size: [0.084, 0.084, 0.112]
  colour: [232, 230, 222]
  texture:
    style: photo
    image: plasma:ColorfulCups
    crop: [0.2, 0.0, 1.0]
- id: cup-4
  category: cup
  shape: cylinder
  size: [0.095, 0.095, 0.126]
  colour: [232, 230, 222]
  texture:
    style: photo
    image: mate:nature/RainDrops
    crop: [0.3, 0.0, 1.0]
- id: paint-can-1
  category: paint can
  shape: cylinder
  size: [0.09, 0.09, 0.12]
  colour: [180, 180, 186]
  texture:
    style: photo
    image: mate:nature/GreenMeadow
    crop: [0.2, 0.0, 1.0]
- id: paint-can-2
  category: paint can
  shape: cylinder
  size: [0.097, 0.097, 0.13]
  colour: [180, 180, 186]
  texture:
    style: photo
    image: skimage:page
    crop: [0.0, 0.0, 1.0]
- id: paint-can-3
  category: paint can
  shape: cylinder
  size: [0.084, 0.084, 0.112]
  colour: [180, 180, 186]
  texture:
    style: photo
    image: plasma:DarkestHour
    crop: [0.3, 0.0, 1.0]
- id: paint-can-4
  category: paint can
  shape: cylinder
  size: [0.095, 0.095, 0.126]
  colour: [180, 180, 186]
  texture:
    style: photo
    image: plasma:Kite
    crop: [0.2, 0.0, 1.0]
- id: shoe-1
  category: shoe
  shape: ellipsoid
  size: [0.28, 0.1, 0.11]
  colour: [230, 230, 230]
  texture:
    style: photo
    image: skimage:coins
    crop: [0.0, 0.0, 1.0]
- id: shoe-2
  category: shoe
  shape: ellipsoid
  size: [0.302, 0.108, 0.119]
  colour: [230, 230, 230]
  texture:
    style: photo
    image: plasma:ColdRipple
    crop: [0.2, 0.0, 1.0]
- id: shoe-3
  category: shoe
  shape: ellipsoid
  size: [0.26, 0.093, 0.102]
  colour: [90, 60, 40]
  texture:
    style: photo
    image: skimage:gravel
    crop: [0.0, 0.0, 1.0]
- id: shoe-4
  category: shoe
  shape: ellipsoid
  size: [0.294, 0.105, 0.116]
  colour: [230, 230, 230]
  texture:
    style: photo
    image: plasma:Grey
    crop: [0.2, 0.0, 1.0]
- id: shoe-box-1
  category: shoe-box
  shape: box
  size: [0.32, 0.2, 0.12]
  colour: [170, 130, 90]
  texture:
    style: photo
    image: plasma:BytheWater
    crop: [0.2, 0.0, 1.0]
- id: shoe-box-2
  category: shoe-box
  shape: box
  size: [0.346, 0.216, 0.13]
  colour: [170, 130, 90]
  texture:
    style: photo
    image: plasma:OneStandsOut
    crop: [0.2, 0.0, 1.0]
- id: shoe-box-3
  category: shoe-box
  shape: box
  size: [0.298, 0.186, 0.112]
  colour: [170, 130, 90]
  texture:
    style: photo
    image: plasma:Path
    crop: [0.2, 0.0, 1.0]
- id: shoe-box-4
  category: shoe-box
  shape: box
  size: [0.336, 0.21, 0.126]
  colour: [170, 130, 90]
  texture:
    style: photo
    image: skimage:cell
    crop: [0.0, 0.0, 1.0]
- id: clutter-1
  category: clutter
  shape: box
  size: [0.22, 0.14, 0.28]
  colour: [120, 120, 120]
  texture:
    style: photo
    image: plasma:summer_1am
    crop: [0.3, 0.0, 1.0]
  place: {x: -0.32, y: 1.35, yaw: 20}
- id: clutter-2
  category: clutter
  shape: cylinder
  size: [0.07, 0.07, 0.26]
  colour: [120, 120, 120]
  texture:
    style: photo
    image: mate:abstract/Elephants
    crop: [0.3, 0.0, 1.0]
  place: {x: 0.3, y: 1.18, yaw: 0}
- id: clutter-3
  category: clutter
  shape: ellipsoid
  size: [0.16, 0.12, 0.12]
  colour: [120, 120, 120]
  texture:
    style: photo
    image: mate:nature/LadyBird
    crop: [0.0, 0.0, 0.3]
  place: {x: 0.08, y: 1.55, yaw: 0}
- id: clutter-4
  category: clutter
  shape: box
  size: [0.25, 0.18, 0.08]
  colour: [120, 120, 120]
  texture:
    style: photo
    image: skimage:coffee
    crop: [0.0, 0.0, 0.35]
  place: {x: -0.08, y: 1.25, yaw: -15}
- id: clutter-5
  category: clutter
  shape: cylinder
  size: [0.1, 0.1, 0.18]
  colour: [120, 120, 120]
  texture:
    style: photo
    image: plasma:Autumn
    crop: [0.55, 0.0, 0.4]
  place: {x: 0.4, y: 1.6, yaw: 0}
- id: hand-1
  category: hand
  shape: hand
  size: [0.09, 0.12, 0.16]
  colour: [241, 194, 167]
  texture:
    style: skin
    seed: 501
    palette:
    - [192, 155, 133]
    - [255, 209, 180]
    - [241, 194, 167]
- id: hand-2
  category: hand
  shape: hand
  size: [0.09, 0.12, 0.16]
  colour: [224, 172, 125]
  texture:
    style: skin
    seed: 502
    palette:
    - [179, 137, 100]
    - [241, 185, 135]
    - [224, 172, 125]
- id: hand-3
  category: hand
  shape: hand
  size: [0.09, 0.12, 0.16]
  colour: [198, 134, 96]
  texture:
    style: skin
    seed: 503
    palette:
    - [158, 107, 76]
    - [213, 144, 103]
    - [198, 134, 96]
- id: hand-4
  category: hand
  shape: hand
  size: [0.09, 0.12, 0.16]
  colour: [141, 85, 56]
  texture:
    style: skin
    seed: 504
    palette:
    - [112, 68, 44]
    - [152, 91, 60]
    - [141, 85, 56]
