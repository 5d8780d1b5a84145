# H.O.T. - Human Oriented Tracking: top-level build.
cmake_minimum_required(VERSION 3.16)
project(hot VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HOT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

add_compile_options(-Wall -Wextra)
if(ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d videoio highgui)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)          # apps' command lines
find_package(nlohmann_json 3 CONFIG REQUIRED) # the JSON model stream

include(GNUInstallDirs)

add_subdirectory(tracklib)
add_subdirectory(hal)
add_subdirectory(hmlib)
add_subdirectory(apps)

if(HOT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HOT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Exported package so an application can find_package(hot).
include(CMakePackageConfigHelpers)
# Each library keeps the namespace its users spell: trackLib::trackLib, hal::hal, hmLib::hmLib.
install(EXPORT trackLibTargets NAMESPACE trackLib:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hot)
install(EXPORT halTargets NAMESPACE hal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hot)
if(TARGET hmLib)
  install(EXPORT hmLibTargets NAMESPACE hmLib:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hot)
endif()
configure_package_config_file(cmake/hotConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hotConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hot)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hotConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hotConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/hotConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hot)
