# apps: the programs, one folder each; scene/ also holds the renderer library the tests use.
add_subdirectory(scene)
add_subdirectory(hot_stereo)
add_subdirectory(hot_calibrate)
add_subdirectory(hot_demo)
add_subdirectory(hot_record)
add_subdirectory(hot_eval)
