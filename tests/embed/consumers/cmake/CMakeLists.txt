# CMakeLists.txt -- a CMake project that finds an installed tmk with find_package(tmk) and links it shared and static.
cmake_minimum_required(VERSION 3.13)
project(tmk_cmake_consumer C)
set(TMK_WANT_VERSION "0.1" CACHE STRING "the version find_package asks for")

find_package(tmk ${TMK_WANT_VERSION} REQUIRED COMPONENTS shared static)
message(STATUS "tmk ${tmk_VERSION}: ${TMK_INCLUDE_DIRS}")

add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE tmk::tmk)
add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE tmk::tmk_static)
foreach(t consumer consumer_static)
  set_target_properties(${t} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Werror)
  if(NOT WIN32)
    target_link_libraries(${t} PRIVATE m)
  endif()
endforeach()
