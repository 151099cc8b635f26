cmake_minimum_required(VERSION 3.21)
project(HeaveLab VERSION 0.1.0 LANGUAGES CXX)

# HeaveLab: drill string + active heave compensator simulator (Hatleskog & Dunnigan model).
# Layers: model/ (Qt-free library) <- ui/ (Qt Widgets + Charts) <- app/ (GUI and CLI mains).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEAVELAB_BUILD_GUI "Build the Qt desktop application (ui/, heavelab)" ON)
option(HEAVELAB_BUILD_TESTS "Build the test suite" ON)
option(HEAVELAB_BUILD_BENCHMARKS
       "Build the benchmarks and the manual performance probes (not part of ctest)" ON)
option(HEAVELAB_WERROR "Treat warnings as errors" OFF)
option(HEAVELAB_FUZZ
       "clang: instrument everything for libFuzzer + ASan + UBSan, build the fuzz targets" OFF)

include(cmake/warnings.cmake)
include(cmake/precompiled_headers.cmake)

if(HEAVELAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HEAVELAB_FUZZ needs clang (libFuzzer): cmake --preset sanitize")
  endif()
  # everything instrumented for coverage and checked by ASan/UBSan; only the fuzz executables
  # link libFuzzer's main (tests/fuzz), the tests link the sanitizer runtimes alone. Line tables
  # are all the reports' stack traces need (full debug info costs a fifth more compile time).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Debian's SUNDIALS is compiled without optimisation (tools/build-sundials.sh says why); the
# optimised CVODE that script builds into .deps/ is preferred when it is there (same version,
# same results, ~30 % faster runs).
option(HEAVELAB_OPTIMISED_SUNDIALS "Use the CVODE built by tools/build-sundials.sh if present" ON)
if(SUNDIALS_DIR MATCHES "/\\.deps/" AND NOT EXISTS "${SUNDIALS_DIR}/SUNDIALSConfig.cmake")
  unset(SUNDIALS_DIR CACHE)  # .deps/ was removed since: back to searching
endif()
file(GLOB _heavelab_sundials_dirs LIST_DIRECTORIES true
     "${CMAKE_CURRENT_SOURCE_DIR}/.deps/sundials-*/lib/cmake/sundials")
if(HEAVELAB_OPTIMISED_SUNDIALS AND _heavelab_sundials_dirs)
  list(GET _heavelab_sundials_dirs 0 _heavelab_sundials_dir)
  set(SUNDIALS_DIR "${_heavelab_sundials_dir}" CACHE PATH "SUNDIALS CMake package directory" FORCE)
endif()
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense)
if(SUNDIALS_DIR MATCHES "/\\.deps/")
  message(STATUS "SUNDIALS: optimised build in ${SUNDIALS_DIR}")
else()
  message(WARNING "SUNDIALS: ${SUNDIALS_DIR} (Debian's, built without optimisation: runs ~30 % "
                  "slower, same results); tools/build-sundials.sh builds an optimised CVODE")
endif()
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(resources)
add_subdirectory(model)
if(HEAVELAB_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(NOT HEAVELAB_FUZZ)  # the instrumented build is for testing only: nothing to install
  include(cmake/install.cmake)
endif()

if(HEAVELAB_BUILD_GUI)
  heavelab_precompile_headers(heavelab_session qt_core)
  heavelab_precompile_headers(heavelab_views qt_widgets)
endif()

if(HEAVELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(HEAVELAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
