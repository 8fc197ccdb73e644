# A project outside etalon that uses the installed package (tests/consumer_check.cmake builds it
# against a scratch install prefix): find_package + etalon::runtime, nothing else.
cmake_minimum_required(VERSION 3.18)
project(etalon_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(etalon 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE etalon::runtime)
