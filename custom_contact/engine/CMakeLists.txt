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
add_executable(liggghts ${SOURCES})
target_include_directories(liggghts PRIVATE "${LIGGGHTS_SRC}")
target_link_libraries(liggghts PRIVATE MPI::MPI_CXX)
# gzip'ed dumps go through popen("gzip"), no library needed
target_compile_definitions(liggghts PRIVATE LAMMPS_GZIP)
# every source but the hot ones (hot_sources.txt: where the runs spend their time) at -O0: the cold
# build in about half the time, the same results
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/hot_sources.txt" HOT REGEX "^[A-Za-z0-9_]+$")
foreach(src ${SOURCES})
  get_filename_component(name "${src}" NAME_WE)
  if(NOT name IN_LIST HOT)
    set_source_files_properties("${src}" PROPERTIES COMPILE_OPTIONS "-O0")
  endif()
endforeach()
