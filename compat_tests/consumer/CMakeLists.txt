# A user's project, as small as the README says it can be: find_package alone, no standard flag
# and no Threads of its own. check_consumers.sh copies the README's C++ example in as main.cpp
# and its C example as app.c.
cmake_minimum_required(VERSION 3.25)
project(ffl_consumer LANGUAGES C CXX)
find_package(ffl REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ffl::ffl)

# The C example through CMake too: ffl::draw brings ffl_render, OSMesa, EGL and libpng with it.
find_package(ffl REQUIRED COMPONENTS draw)
add_executable(consumer_c app.c)
target_link_libraries(consumer_c PRIVATE ffl::draw)
