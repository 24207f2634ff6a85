# Visual search: the processors and the words each advertises (docs/visual-search.md).
version: 1
# A segmented object satisfies a word when the word's confidence reaches this threshold.
threshold: 0.5
# Segmentation (kille.perception.tabletop.TabletopSegmenter options).
segmentation:
  stride: 2
  cluster_radius: 0.02
  min_points: 40
processors:
  colour:
    operator: colour
    scale: 50.0            # Lab distance at which a pixel stops being salient
    lightness_weight: 0.5  # shading changes lightness most, so it counts half
    words:                 # prototypes: RGB colours as the camera tends to see them
      red: [[150, 35, 30], [200, 40, 40]]
      green: [[40, 110, 50], [60, 160, 70]]
      blue: [[30, 45, 110], [50, 80, 170]]
      yellow: [[170, 150, 40], [230, 205, 60]]
      orange: [[190, 100, 30], [235, 130, 40]]
      purple: [[90, 40, 110], [140, 70, 160]]
      pink: [[220, 130, 160]]
      brown: [[120, 85, 55], [90, 60, 40]]
      white: [[200, 200, 200], [240, 240, 240]]
      grey: [[128, 128, 128]]
      gray: [[128, 128, 128]]
      black: [[30, 30, 30]]
  location:
    operator: location
    threshold: 0.6         # stricter: an object in the middle is neither left nor right
    words: [left, right, top, bottom, centre, middle]
  height:
    operator: height
    full_height: 0.3       # metres above the table that count as fully tall
    words: [tall, short]
  size:
    operator: size
    full_size: 0.4         # metres of extent diagonal that count as fully big (no steering map)
    words: [big, large, small, little]
  orientation:
    operator: orientation
    words: [horizontal, vertical]
  objects:
    detector: clusters     # every segmented cluster is a candidate of these nouns
    words: [object, thing, item, anything, something]
# Relations between a referent and a landmark, from their centroids (metres).
relations:
  words: [left_of, right_of, in_front_of, behind, next_to, close_to, 'on', under, above, below]
  scale: 0.03              # a 3 cm offset in the right direction gives confidence 0.73
  near: 0.3                # centroids this far apart are no longer close to each other
