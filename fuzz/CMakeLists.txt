# libFuzzer targets of the protocol codecs, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/fuzz). A standalone project: it needs no ROS.
cmake_minimum_required(VERSION 3.16)
project(rfid_stereo_nav_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(yaml-cpp REQUIRED)

set(RSN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_compile_options(-g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)

file(GLOB RSN_DRIVER_SOURCES ${RSN_ROOT}/src/core/drivers/*.cpp)
add_library(fuzz_core STATIC
  ${RSN_ROOT}/src/core/common/crc16.cpp
  ${RSN_ROOT}/src/core/common/json.cpp
  ${RSN_ROOT}/src/core/common/yaml_params.cpp
  ${RSN_DRIVER_SOURCES}
  ${RSN_ROOT}/src/core/sim/des_simulator.cpp
  ${RSN_ROOT}/src/core/sim/rfid_reader_simulator.cpp)
target_include_directories(fuzz_core PUBLIC ${RSN_ROOT}/include)
target_link_libraries(fuzz_core PUBLIC yaml-cpp util)

file(GLOB RSN_FUZZ_TARGETS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${RSN_FUZZ_TARGETS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} fuzz_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
