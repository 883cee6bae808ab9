add_library(randcuts_algorithms STATIC
  bk_max_flow.cpp
  dual_graph.cpp
  hierarchical_segmenter.cpp
  kmeans_segmenter.cpp
  max_flow.cpp
  mesh.cpp
  mesh_io.cpp
  mincut_segmenter.cpp
  mixture_segmenter.cpp
  options.cpp
  parallel.cpp
  partition_function.cpp
  segmentation.cpp
  segmenter.cpp
  shortest_paths.cpp
)
target_include_directories(randcuts_algorithms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(randcuts_algorithms PUBLIC Eigen3::Eigen Boost::headers Threads::Threads)

# Adapters to OpenMesh (decimation) and CGAL (closest-point queries): the only
# files that see those libraries (CGAL also adds -frounding-math to its users).
add_library(randcuts_adapters STATIC decimation.cpp surface_transfer.cpp)
target_link_libraries(randcuts_adapters PUBLIC randcuts_algorithms PRIVATE OpenMeshCore OpenMeshTools CGAL::CGAL)

# The registry sees every method, built-in algorithms and baselines alike.
add_library(randcuts_registry STATIC registry.cpp)
target_link_libraries(randcuts_registry PUBLIC randcuts_algorithms randcuts_baselines)
