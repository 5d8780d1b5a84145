# bench: Google Benchmark programs; each measures H.O.T. beside the peer it must beat.
function(hot_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE HOT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endfunction()

hot_add_bench(bench_stereo SOURCES bench_stereo.cpp LIBS trackLib::trackLib ${OpenCV_LIBS})
hot_add_bench(bench_track SOURCES bench_track.cpp LIBS trackLib::trackLib ${OpenCV_LIBS})
hot_add_bench(bench_calib SOURCES bench_calib.cpp LIBS trackLib::trackLib ${OpenCV_LIBS})
hot_add_bench(bench_scene SOURCES bench_scene.cpp LIBS hot::scene ${OpenCV_LIBS})
