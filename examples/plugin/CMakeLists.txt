# An out-of-tree randcuts plugin: one source file, built against an installed
# randcuts package (cmake -DCMAKE_PREFIX_PATH=<randcuts prefix>).
cmake_minimum_required(VERSION 3.22)
project(randcuts_voronoi_plugin LANGUAGES CXX)

find_package(randcuts 0.2 REQUIRED)

# A MODULE library linked to the shared randcuts::randcuts (one copy of the
# registry types for plugin and program); only the entry points are exported.
randcuts_add_plugin(randcuts_voronoi voronoi_plugin.cpp)
