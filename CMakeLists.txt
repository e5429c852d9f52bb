cmake_minimum_required(VERSION 3.22)
# C is required: VTK's package config looks for MPI C.
project(isoskin VERSION 0.1.0 DESCRIPTION "Implicit skinning of rigged characters" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ISOSKIN_BUILD_TESTS "Build unit, CLI and benchmark tests" ON)
option(ISOSKIN_WERROR "Treat compiler warnings as errors" OFF)
option(ISOSKIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ISOSKIN_BUILD_GUI "Build the Qt rig inspector (isoskin) and its QtTest tests" ON)
# The real-characters quality table as tests (label quality, tests/quality): on by default since
# the implicit method meets every target there; OFF leaves them out.
option(ISOSKIN_QUALITY_TESTS "Register the quality-table tests (label quality)" ON)
option(ISOSKIN_FUZZ "Build the libFuzzer harnesses (fuzz/; clang only)" OFF)
set(ISOSKIN_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/data/models"
    CACHE PATH "Folder of the shared rigged test models (tests skip when it is absent)")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(IsoskinCompilerSettings)

find_package(glm REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# Debian ships OpenVDB with a Find module only; it forces BUILD_SHARED_LIBS=ON in our scope.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
set(isoskin_shared_libs "${BUILD_SHARED_LIBS}")
find_package(OpenVDB REQUIRED)
set(BUILD_SHARED_LIBS "${isoskin_shared_libs}")
# VTK draws the scene (ui/scene, offscreen for the CLI too); Qt 5 only for the GUI.
set(isoskin_vtk_components
    CommonCore CommonDataModel CommonTransforms FiltersCore FiltersSources FiltersGeneral
    ImagingCore IOImage RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
    RenderingContext2D RenderingContextOpenGL2 InteractionStyle ChartsCore ViewsContext2D)
if(ISOSKIN_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent Test)
  list(APPEND isoskin_vtk_components GUISupportQt)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS ${isoskin_vtk_components})

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)

if(ISOSKIN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ISOSKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
