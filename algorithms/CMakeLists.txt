add_library(randcuts_algorithms OBJECT
  bk_max_flow.cpp
  deformation.cpp
  boundary_refinement.cpp
  dual_graph.cpp
  edge_function_segmentation.cpp
  hierarchical_segmenter.cpp
  kmeans_segmenter.cpp
  max_flow.cpp
  mesh.cpp
  mesh_io.cpp
  metrics.cpp
  mincut_segmenter.cpp
  mixture_segmenter.cpp
  options.cpp
  outputs.cpp
  parallel.cpp
  partition_function.cpp
  pipeline.cpp
  plugin.cpp
  progress.cpp
  provenance.cpp
  registration.cpp
  registry.cpp
  registry_builtins.cpp
  resources.cpp
  segmentation.cpp
  segmenter.cpp
  shortest_paths.cpp
)
add_dependencies(randcuts_algorithms randcuts_revision)
target_include_directories(randcuts_algorithms PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${RANDCUTS_GENERATED_DIR})
target_compile_definitions(randcuts_algorithms PRIVATE
  RANDCUTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RANDCUTS_INSTALL_FULL_DATADIR="${RANDCUTS_INSTALL_FULL_DATADIR}")
target_link_libraries(randcuts_algorithms PUBLIC Eigen3::Eigen Boost::headers Threads::Threads nlohmann_json::nlohmann_json)

# Adapters to OpenMesh (decimation) and CGAL (closest-point queries): the only
# files that see those libraries (CGAL also adds -frounding-math to its users).
add_library(randcuts_adapters OBJECT decimation.cpp surface_transfer.cpp arap_deformation.cpp)
target_link_libraries(randcuts_adapters PUBLIC randcuts_algorithms PRIVATE OpenMeshCore OpenMeshTools CGAL::CGAL)

# Registration's k-d tree: nanoflann (header-only, Debian libnanoflann-dev).
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_include_directories(randcuts_algorithms PRIVATE ${NANOFLANN_INCLUDE_DIR})
# CGAL's ARAP deformation uses Eigen's sparse solvers when told Eigen is there.
set_source_files_properties(arap_deformation.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
