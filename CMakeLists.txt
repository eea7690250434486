cmake_minimum_required(VERSION 3.25)
# The version lives here and only here: pyproject.toml reads it with a regex, the
# C++ header is generated from it, and Python sees it as tread.__version__.
project(tread VERSION 0.1.0 LANGUAGES CXX)

option(TREAD_BUILD_TESTS "Build the GoogleTest suite" OFF)
option(TREAD_BUILD_PYTHON "Build the nanobind module tread._core" OFF)
option(TREAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Our own development builds only: on when tread is the top-level project or its tests are
# built, off when another project builds tread (add_subdirectory, FetchContent), so a newer
# compiler's new warning never breaks a consumer's build.
if(PROJECT_IS_TOP_LEVEL OR TREAD_BUILD_TESTS)
  set(tread_dev_warnings_default ON)
else()
  set(tread_dev_warnings_default OFF)
endif()
option(TREAD_DEV_WARNINGS "Compiler-specific warnings as errors for tread's own code"
       ${tread_dev_warnings_default})
option(TREAD_INSTALL "Generate install rules for the C++ library (find_package(tread))"
       ${PROJECT_IS_TOP_LEVEL})
option(TREAD_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang; see make fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warnings as errors for tread's own code only (never for GoogleTest or nanobind), and only in
# tread's development builds (TREAD_DEV_WARNINGS).
add_library(tread_warnings INTERFACE)
if(TREAD_DEV_WARNINGS)
  target_compile_options(tread_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
      -Wsign-conversion -Wdouble-promotion -Wnon-virtual-dtor -Wold-style-cast -Werror>
    $<$<CXX_COMPILER_ID:MSVC>:/W4 /WX>)
endif()

if(TREAD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tread/version.hpp @ONLY)

add_library(tread STATIC)
add_library(tread::tread ALIAS tread)
include(GNUInstallDirs)
target_include_directories(tread PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tread PUBLIC cxx_std_20)  # the headers need C++20 in a consumer too
# The warning options, not a link to tread_warnings: a static library's private links are
# part of its exported interface, and consumers must not inherit them.
target_compile_options(tread PRIVATE $<TARGET_PROPERTY:tread_warnings,INTERFACE_COMPILE_OPTIONS>)
set_target_properties(tread PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME tread)

# Explicit source lists, one file per layer so each layer owns its list.
set(TREAD_LAYERS geometry path profile trajectory control kinematics odometry pursuit follow motion chassis routine sim)
foreach(layer IN LISTS TREAD_LAYERS)
  include(src/tread/${layer}/sources.cmake)
endforeach()

# install() and export() rules, tread-config.cmake: find_package(tread) (cmake/install.cmake).
include(cmake/install.cmake)

if(TREAD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(tread_tests)
  target_link_libraries(tread_tests PRIVATE tread tread_warnings GTest::gtest GTest::gtest_main)
  # Every file the tests read lives in tests/data (reference cases, real team files).
  target_compile_definitions(tread_tests PRIVATE TREAD_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
  foreach(layer IN LISTS TREAD_LAYERS)
    include(tests/cpp/${layer}/tests.cmake)
  endforeach()
  include(tests/cpp/support/tests.cmake)
  include(examples/examples.cmake)
  include(tests/consumer/tests.cmake)
  gtest_discover_tests(tread_tests DISCOVERY_TIMEOUT 60)
endif()

if(TREAD_BUILD_PYTHON)
  find_package(Python 3.10 COMPONENTS Interpreter Development.Module REQUIRED)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
  find_package(nanobind CONFIG REQUIRED)
  nanobind_add_module(_core NB_STATIC
    bindings/module.cpp
    bindings/geometry.cpp bindings/path.cpp bindings/profile.cpp bindings/trajectory.cpp bindings/planning.cpp
    bindings/control.cpp bindings/kinematics.cpp bindings/odometry.cpp bindings/pursuit.cpp
    bindings/follow.cpp bindings/sim.cpp bindings/sim_model.cpp bindings/tracking.cpp
    bindings/symmetry.cpp bindings/chassis.cpp bindings/pose_estimator.cpp bindings/motion.cpp
    bindings/event_markers.cpp bindings/routine.cpp)
  target_link_libraries(_core PRIVATE tread)
  target_compile_definitions(_core PRIVATE TREAD_VERSION_STRING="${PROJECT_VERSION}")
  if(SKBUILD)
    nanobind_add_stub(_core_stub MODULE _core OUTPUT _core.pyi
      PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)
    install(TARGETS _core LIBRARY DESTINATION tread)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION tread)
  else()
    # Developer build: lay out an importable package in the build tree
    # (build/<dir>/python/tread = python/tread + _core), for PYTHONPATH=build/<dir>/python.
    set(dev_pkg ${CMAKE_CURRENT_BINARY_DIR}/python/tread)
    set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${dev_pkg})
    add_custom_target(dev_python ALL
      COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/python/tread ${dev_pkg}
      DEPENDS _core)
  endif()
endif()

if(TREAD_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(CMAKE_CROSSCOMPILING)
  include(examples/vex_v5/vex_v5.cmake)
endif()
