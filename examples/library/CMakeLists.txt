# randcuts as a library, without the CLI: find_package + one source file.
cmake_minimum_required(VERSION 3.22)
project(randcuts_library_example LANGUAGES CXX)

find_package(randcuts 0.2 REQUIRED)
add_executable(segment_and_score segment_and_score.cpp)
target_link_libraries(segment_and_score PRIVATE randcuts::randcuts)
target_compile_features(segment_and_score PRIVATE cxx_std_20)
