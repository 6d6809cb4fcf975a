image: office-map-server.pgm
resolution: 0.25
origin: [-5.0, -3.0, 0.0]
occupied_thresh: 0.65
free_thresh: 0.196
negate: 0
