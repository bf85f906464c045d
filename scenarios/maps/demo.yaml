# map_server map for scenarios/demo-rosmap.json (12 m x 9 m lab, 0.05 m cells)
image: demo.pgm
resolution: 0.05
origin: [-1.0, -0.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
