# A project of a user of gantry-loads: it finds the installed package and links the load engine
# only (tests/install/install_test.sh builds it against a fresh `cmake --install`).
cmake_minimum_required(VERSION 3.25)
project(gantry_consumer LANGUAGES CXX)
find_package(gantry CONFIG REQUIRED)
add_executable(app app.cpp)
target_link_libraries(app gantry::loads)
