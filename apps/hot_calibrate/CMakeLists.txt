# apps/hot_calibrate (being written)
