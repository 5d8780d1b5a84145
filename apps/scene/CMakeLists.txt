# apps/scene (being written)
