# Visual search: the processors and the words each advertises (docs/visual-search.md).
version: 1
# A segmented object satisfies a word when the word's confidence reaches this threshold.
threshold: 0.5
# Segmentation (kille.perception.tabletop.TabletopSegmenter options).
segmentation:
  stride: 2
  cluster_radius: 0.012
  min_points: 30
processors:
  colour:
    operator: colour       # the named-colour model (kille.perception.colour_names)
    threshold: 0.75        # a colour holds when it covers at least 3/4 of what the dominant one does
    scale: 40.0            # Lab distance at which a pixel stops being salient
    shading: [0.5, 1.2]    # (L + 16) ratios to a prototype that count as the same surface
    reflectance:           # white, grey, black: told apart by reflectance (the bright tenth of the view ~1)
      white: 1.1
      grey: 0.6
      black: 0.12
    words:                 # prototypes: the XKCD survey's centroid, then colours as a Kinect sees them
      red: [[229, 0, 0], [150, 35, 30], [200, 40, 40]]
      green: [[21, 176, 26], [40, 110, 50], [60, 160, 70]]
      blue: [[3, 67, 223], [30, 45, 110], [50, 80, 170]]
      yellow: [[255, 255, 20], [170, 150, 40], [230, 205, 60]]
      orange: [[249, 115, 6], [190, 100, 30], [235, 130, 40]]
      purple: [[126, 30, 156], [90, 40, 110], [140, 70, 160]]
      pink: [[255, 129, 192], [220, 130, 160]]
      brown: [[101, 55, 0], [120, 85, 55], [90, 60, 40]]
      white: [[255, 255, 255], [200, 200, 200], [240, 240, 240]]
      grey: [[146, 149, 145], [128, 128, 128]]
      gray: grey           # another name for grey
      black: [[0, 0, 0], [30, 30, 30]]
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
  surface:
    detector: support      # the support plane itself: "on the table"
    words: [table, surface]
# Relations between a referent and a landmark (metres; semantics in docs/visual-search.md).
relations:
  words: [left_of, right_of, in_front_of, behind, next_to, close_to, near, 'on', under, above,
          below]
  scale: 0.03              # on/under/above/below: a 3 cm vertical offset gives confidence 0.73
  near: 0.3                # on/under: centroids this far apart across are not on each other
  close: 0.09              # close to, next to: footprints 9 cm apart give confidence 0.5
  near_gap: 0.17           # near: footprints 17 cm apart give confidence 0.5
