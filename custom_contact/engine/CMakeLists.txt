# Builds LIGGGHTS 3.8.0 (Debian's source package, patched and pruned by
# build_engine.sh) with the project's contact law. LIGGGHTS's own
# src/CMakeLists.txt globs every source and regenerates the style headers on
# every build; this one compiles the prepared tree as it is, so ninja's
# header tracking rebuilds only what includes an edited law header.
cmake_minimum_required(VERSION 3.18)
project(liggghts_bed_impact CXX)

set(LIGGGHTS_SRC "" CACHE PATH "prepared LIGGGHTS src/ directory")
if(NOT EXISTS "${LIGGGHTS_SRC}/lammps.cpp")
  message(FATAL_ERROR "LIGGGHTS_SRC=${LIGGGHTS_SRC} is not a prepared LIGGGHTS src/ tree")
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(ZLIB)

file(GLOB SOURCES CONFIGURE_DEPENDS "${LIGGGHTS_SRC}/*.cpp")
# every source but the hot ones (hot_sources.txt: where the runs spend their time) at -O0: the cold
# build in about half the time, the same results
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/hot_sources.txt" HOT REGEX "^[A-Za-z0-9_]+$")
set(HOT_SOURCES "")
set(COLD_SOURCES "")
foreach(src ${SOURCES})
  get_filename_component(name "${src}" NAME_WE)
  if(name IN_LIST HOT)
    list(APPEND HOT_SOURCES "${src}")
  else()
    list(APPEND COLD_SOURCES "${src}")
  endif()
endforeach()
# the headers nearly every source includes (the C++ and MPI ones, LAMMPS's core and LIGGGHTS's
# properties: each in 190 or more of the 320 sources), parsed once per optimisation level into a
# precompiled header instead of once per source: a source's compile at -O0 is mostly their parsing
set(COMMON_HEADERS
  <mpi.h> <cmath> <cstdio> <cstdlib> <cstring> <string> <vector> <map> <algorithm>
  "${LIGGGHTS_SRC}/lmptype.h" "${LIGGGHTS_SRC}/pointers.h" "${LIGGGHTS_SRC}/lammps.h"
  "${LIGGGHTS_SRC}/error.h" "${LIGGGHTS_SRC}/atom.h" "${LIGGGHTS_SRC}/fix.h" "${LIGGGHTS_SRC}/modify.h"
  "${LIGGGHTS_SRC}/comm.h" "${LIGGGHTS_SRC}/input.h" "${LIGGGHTS_SRC}/neighbor.h"
  "${LIGGGHTS_SRC}/memory.h" "${LIGGGHTS_SRC}/update.h" "${LIGGGHTS_SRC}/force.h" "${LIGGGHTS_SRC}/domain.h"
  "${LIGGGHTS_SRC}/fix_property_global.h" "${LIGGGHTS_SRC}/properties.h" "${LIGGGHTS_SRC}/math_extra.h"
  "${LIGGGHTS_SRC}/math_extra_liggghts.h" "${LIGGGHTS_SRC}/vector_liggghts.h" "${LIGGGHTS_SRC}/random_park.h")
foreach(part hot cold)
  string(TOUPPER "${part}" PART)
  add_library(engine_${part} OBJECT ${${PART}_SOURCES})
  target_include_directories(engine_${part} PRIVATE "${LIGGGHTS_SRC}")
  target_link_libraries(engine_${part} PRIVATE MPI::MPI_CXX)
  # gzip'ed dumps go through popen("gzip"), no library needed
  target_compile_definitions(engine_${part} PRIVATE LAMMPS_GZIP)
  target_precompile_headers(engine_${part} PRIVATE ${COMMON_HEADERS})
endforeach()
target_compile_options(engine_cold PRIVATE -O0)
add_executable(liggghts $<TARGET_OBJECTS:engine_hot> $<TARGET_OBJECTS:engine_cold>)
target_link_libraries(liggghts PRIVATE MPI::MPI_CXX)
