# tests/hmlib (being written)
