# SPDX-License-Identifier: MIT
# A C++ program of someone else's: it finds the installed b720 and links the model library.
cmake_minimum_required(VERSION 3.20)
project(b720_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(b720 REQUIRED)
add_executable(app main.cc)
target_link_libraries(app PRIVATE b720::model)
