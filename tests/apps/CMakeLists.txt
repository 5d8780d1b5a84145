# tests/apps (being written)
