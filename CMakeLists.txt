cmake_minimum_required(VERSION 3.25)
project(robocop LANGUAGES C CXX VERSION 0.1.0)

# Host code: C++20; protocol: C99 (shared with the AVR firmware).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROBOCOP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ROBOCOP_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(ROBOCOP_FIRMWARE "Build the AVR firmware with avr-gcc" ON)

set(ROBOCOP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
if(ROBOCOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs highgui videoio)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR IMPORTED_TARGET simavr simavrparts)
find_library(ELF_LIB elf)

# robocop_add_library(name DIR) — one static library per concern, sources globbed
# from its folder, headers beside sources, includes rooted at src/.
function(robocop_add_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp ${dir}/*.c)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${ROBOCOP_WARNINGS})
endfunction()

enable_testing()

add_subdirectory(protocol)
add_subdirectory(src)
add_subdirectory(apps)
add_subdirectory(tests)
add_subdirectory(bench)
if(ROBOCOP_FIRMWARE)
  add_subdirectory(firmware)
endif()
