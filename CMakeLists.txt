cmake_minimum_required(VERSION 3.18)
project(towr_cli VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
add_compile_options(-Wall -Wextra)

# Hardening builds (docs/hardening.md). TOWR_SANITIZE: everything with AddressSanitizer and
# UndefinedBehaviorSanitizer (any report aborts). TOWR_FUZZ (clang only): coverage
# instrumentation for libFuzzer and the targets of tests/fuzz/.
option(TOWR_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(TOWR_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(TOWR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TOWR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TOWR_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Renderer (lib/render): OSMesa only (never libGL before it), assimp, libpng, FreeType.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

# Robot presets are YAML data files compiled into the binary (no data path needed).
file(GLOB ROBOT_PRESETS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/robots/presets/*.yaml)
set(PRESET_CC ${CMAKE_BINARY_DIR}/generated/robot_presets_data.cc)
add_custom_command(
  OUTPUT ${PRESET_CC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PRESET_CC} -DIN="${ROBOT_PRESETS}"
          -P ${CMAKE_SOURCE_DIR}/lib/robots/embed_presets.cmake
  DEPENDS ${ROBOT_PRESETS} ${CMAKE_SOURCE_DIR}/lib/robots/embed_presets.cmake
  COMMENT "Embedding robot presets")

# Built-in body meshes (lib/robots/meshes/*.obj), embedded the same way.
file(GLOB ROBOT_MESHES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/robots/meshes/*.obj)
set(MESHES_CC ${CMAKE_BINARY_DIR}/generated/robot_meshes_data.cc)
add_custom_command(
  OUTPUT ${MESHES_CC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${MESHES_CC} -DIN="${ROBOT_MESHES}"
          -P ${CMAKE_SOURCE_DIR}/lib/robots/embed_meshes.cmake
  DEPENDS ${ROBOT_MESHES} ${CMAKE_SOURCE_DIR}/lib/robots/embed_meshes.cmake
  COMMENT "Embedding robot meshes")

configure_file(${CMAKE_SOURCE_DIR}/lib/version.h.in ${CMAKE_BINARY_DIR}/generated/version.h @ONLY)

file(GLOB_RECURSE LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/*.cc)
add_library(towr_core STATIC ${LIB_SOURCES} ${PRESET_CC} ${MESHES_CC})
target_include_directories(towr_core PUBLIC ${CMAKE_SOURCE_DIR}/lib ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(towr_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json PkgConfig::IPOPT
                      PNG::PNG)
# Third-party headers as system includes (no warnings from them).
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(towr_core SYSTEM PUBLIC ${_eigen_inc})
target_include_directories(towr_core SYSTEM PRIVATE ${IPOPT_INCLUDE_DIRS})
target_link_libraries(towr_core PRIVATE PkgConfig::OSMESA assimp::assimp PNG::PNG Freetype::Freetype)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cc)
add_executable(towr-cli ${APP_SOURCES})
target_link_libraries(towr-cli PRIVATE towr_core CLI11::CLI11)
install(TARGETS towr-cli RUNTIME DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(TOWR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
