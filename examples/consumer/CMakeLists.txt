# A project that uses an installed cadseg (scripts/consumer-test.sh builds
# and runs it against a temporary install): configure with
# -DCMAKE_PREFIX_PATH=<the install prefix>.
cmake_minimum_required(VERSION 3.25)
project(cadseg_consumer LANGUAGES CXX)

find_package(cadseg 0.1 REQUIRED COMPONENTS synth)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cadseg::cadseg cadseg::synth)
