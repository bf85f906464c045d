image: ok.pgm
resolution: 0.1
origin: {x: 0, y: 0}
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
