# apps/hot_demo (being written)
