%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 277.1, 0., 160.2, 0., 277.3, 119.8, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.25, 0.08, 0., 0., 0. ]
rms_px: 0.058
board: "9x6"
square_m: 0.025
images_used: 15
