%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix_left: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 2.7712812921102039e+02, 0., 1.5950000000000000e+02, 0.,
       2.7712812921102039e+02, 1.1950000000000000e+02, 0., 0., 1. ]
distortion_left: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
camera_matrix_right: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 2.7712812921102039e+02, 0., 1.5950000000000000e+02, 0.,
       2.7712812921102039e+02, 1.1950000000000000e+02, 0., 0., 1. ]
distortion_right: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
rotation: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
translation: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -5.9999999999999998e-02, 0., 0. ]
rms_px: 0.
board: "9x6"
square_m: 2.5000000000000001e-02
pairs_used: 0
