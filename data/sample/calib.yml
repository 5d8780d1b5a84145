%YAML:1.0
---
image_width: 320
image_height: 240
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 300., 0., 1.5950000000000000e+02, 0., 300.,
       1.1950000000000000e+02, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 300., 0., 1.5950000000000000e+02, 0., 300.,
       1.1950000000000000e+02, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -12., 0., 0. ]
camera_height_cm: 120.
camera_tilt_deg: 0.
