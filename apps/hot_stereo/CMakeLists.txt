# apps/hot_stereo (being written)
