"""RGB-D perception: segmentation, features, object memory, spatial relations, visual search."""
