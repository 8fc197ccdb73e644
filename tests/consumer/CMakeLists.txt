# A project outside etalon that uses the installed package (tests/consumer_check.cmake builds it
# against a scratch install prefix and against the extracted .deb): find_package with the four
# components, nothing else.
cmake_minimum_required(VERSION 3.18)
project(etalon_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(etalon 0.1 REQUIRED COMPONENTS flight simulation design scenario campaign)
add_executable(consumer consumer.cpp)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
target_link_libraries(consumer PRIVATE etalon::flight etalon::simulation etalon::design)
add_executable(campaign_consumer campaign_consumer.cpp)
target_compile_options(campaign_consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
target_link_libraries(campaign_consumer PRIVATE etalon::campaign)
add_executable(scenario_consumer scenario_consumer.cpp)
target_compile_options(scenario_consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
target_link_libraries(scenario_consumer PRIVATE etalon::scenario)
