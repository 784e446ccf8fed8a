# The libFuzzer harnesses of every package (tools/fuzz.sh configures and builds this project in
# build-fuzz/; colcon never sees it). The code under test is compiled from the packages' sources
# with clang, -fsanitize=fuzzer-no-link,address,undefined; each harness links with
# -fsanitize=fuzzer. Each package lists its harnesses and the library sources they need in
# src/<pkg>/fuzz/fuzz.cmake, with the two functions below; one static library per package.
cmake_minimum_required(VERSION 3.16)
project(afford_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (tools/fuzz.sh sets CXX=clang++-14)")
endif()

get_filename_component(AFFORD_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# The colcon build folder: the interface packages' generated C++ (fastddsgen's output, copied to
# build/<pkg>/include/<pkg>/<msg|srv>/), compiled here again with the sanitizers.
set(AFFORD_COLCON_BUILD "${AFFORD_ROOT}/build" CACHE PATH "colcon's build folder of this workspace")

# -O1, line tables only and no frame-pointer omission: fast to compile, readable stacks. UBSan aborts at the first
# report so that libFuzzer records it as a crash with its input.
set(_instrument -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer -gline-tables-only -O1)
add_compile_options(${_instrument})
add_link_options(-fsanitize=address,undefined)

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

file(GLOB _all_includes LIST_DIRECTORIES true "${AFFORD_ROOT}/src/*/include")
include_directories(${_all_includes} "${CMAKE_CURRENT_SOURCE_DIR}")

# afford_fuzz_library(<pkg> SOURCES src/a.cpp ... [LIBRARIES ...]): static library fuzz_<pkg>
# of the package's sources (paths relative to src/<pkg>).
function(afford_fuzz_library pkg)
  cmake_parse_arguments(_FL "" "" "SOURCES;LIBRARIES" ${ARGN})
  list(TRANSFORM _FL_SOURCES PREPEND "${AFFORD_ROOT}/src/${pkg}/")
  add_library(fuzz_${pkg} STATIC ${_FL_SOURCES})
  target_include_directories(fuzz_${pkg} PRIVATE "${AFFORD_ROOT}/src/${pkg}/src")
  target_link_libraries(fuzz_${pkg} PUBLIC ${_FL_LIBRARIES})
endfunction()

# afford_fuzz_harness(<name> [SOURCE fuzz/<name>.cpp] LIBRARIES ... [DICT fuzz/<name>.dict])
# (paths relative to src/<pkg>):
# the executable <name>; its seeds are fuzz/corpus/<name>/ when present; AFFORD_FUZZ_HARNESSES
# lists "<name>|<dict or ->|<committed corpus or ->" for tools/fuzz.sh (harnesses.txt).
function(afford_fuzz_harness name)
  cmake_parse_arguments(_FH "" "SOURCE;DICT" "LIBRARIES" ${ARGN})
  if(NOT _FH_SOURCE)
    set(_FH_SOURCE fuzz/${name}.cpp)
  endif()
  get_filename_component(_pkg_dir "${CMAKE_CURRENT_LIST_DIR}" DIRECTORY)
  add_executable(${name} "${_pkg_dir}/${_FH_SOURCE}")
  target_link_libraries(${name} PRIVATE ${_FH_LIBRARIES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(_dict -)
  if(_FH_DICT)
    set(_dict "${_pkg_dir}/${_FH_DICT}")
  endif()
  set(_corpus "${CMAKE_CURRENT_LIST_DIR}/corpus/${name}")
  if(NOT IS_DIRECTORY "${_corpus}")
    set(_corpus -)
  endif()
  set_property(GLOBAL APPEND PROPERTY AFFORD_FUZZ_HARNESSES "${name}|${_dict}|${_corpus}")
endfunction()

file(GLOB _fragments "${AFFORD_ROOT}/src/*/fuzz/fuzz.cmake")
list(SORT _fragments)
foreach(_fragment IN LISTS _fragments)
  include("${_fragment}")
endforeach()

get_property(_harnesses GLOBAL PROPERTY AFFORD_FUZZ_HARNESSES)
list(JOIN _harnesses "\n" _lines)
file(WRITE "${CMAKE_BINARY_DIR}/harnesses.txt" "${_lines}\n")

# The seed writer (seeds.cpp), with the sanitizers but without libFuzzer.
add_executable(afford_fuzz_seeds seeds.cpp)
target_include_directories(afford_fuzz_seeds PRIVATE "${AFFORD_ROOT}/src/afford_learning/fuzz")
target_link_libraries(afford_fuzz_seeds PRIVATE fuzz_afford_dataset fuzz_afford_learning
  fuzz_afford_raw fuzz_afford_bag fuzz_interfaces)
