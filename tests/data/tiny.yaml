# A 4 x 3 map of 0.5 m cells whose lower-left corner is at (-1, 2).
image: tiny.pgm
resolution: 0.5
origin: [-1.0, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
