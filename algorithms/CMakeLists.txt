# The library's core, one folder per role (see README "Layout"):
#   mesh/          the triangle mesh, decimation, closest-point transfer
#   io/            files: mesh readers and writers, result formats, atomic writes
#   graph/         the dual graph, shortest paths, max-flow back ends
#   sampling/      segmenters, random numbers, the partition function
#   segmentation/  §7.2 segmentation, boundary placement, fixed-function driver,
#                  benchmark metrics, the pipeline on one mesh
#   applications/  registration (§7.3) and deformation (§7.4)
#   framework/     registry, options, plugins, provenance, progress, errors
# Includes name the folder ("algorithms/graph/dual_graph.h").
add_library(randcuts_algorithms OBJECT
  mesh/mesh.cpp
  io/files.cpp
  io/mesh_io.cpp
  io/outputs.cpp
  graph/bk_max_flow.cpp
  graph/dual_graph.cpp
  graph/eibfs_max_flow.cpp
  graph/hpf_max_flow.cpp
  graph/max_flow.cpp
  graph/max_flow_residual.cpp
  graph/shortest_paths.cpp
  sampling/hierarchical_segmenter.cpp
  sampling/kmeans_segmenter.cpp
  sampling/mincut_segmenter.cpp
  sampling/mixture_segmenter.cpp
  sampling/parallel.cpp
  sampling/partition_function.cpp
  sampling/multires_sampler.cpp
  sampling/segmenter.cpp
  segmentation/boundary_refinement.cpp
  segmentation/edge_function_segmentation.cpp
  segmentation/metrics.cpp
  segmentation/pipeline.cpp
  segmentation/segmentation.cpp
  framework/errors.cpp
  framework/options.cpp
  framework/plugin.cpp
  framework/progress.cpp
  framework/provenance.cpp
  framework/registry.cpp
  framework/registry_builtins.cpp
  framework/resources.cpp
  framework/stages.cpp
  framework/version.cpp
)
if(RANDCUTS_FULL_PROGRAM)
  target_sources(randcuts_algorithms PRIVATE applications/deformation.cpp applications/registration.cpp)
endif()
add_dependencies(randcuts_algorithms randcuts_revision)
target_include_directories(randcuts_algorithms PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${RANDCUTS_GENERATED_DIR})
# Only the resource lookup needs the tree's and the installation's paths.
# Only the method list knows whether the baselines are built (RANDCUTS_FULL_PROGRAM),
# so switching it recompiles that one file.
set_source_files_properties(framework/registry_builtins.cpp PROPERTIES COMPILE_DEFINITIONS
  "RANDCUTS_WITH_BASELINES=$<BOOL:${RANDCUTS_FULL_PROGRAM}>")
set_source_files_properties(framework/resources.cpp PROPERTIES COMPILE_DEFINITIONS
  "RANDCUTS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";RANDCUTS_INSTALL_FULL_DATADIR=\"${RANDCUTS_INSTALL_FULL_DATADIR}\"")
target_link_libraries(randcuts_algorithms PUBLIC Eigen3::Eigen Boost::headers Threads::Threads nlohmann_json::nlohmann_json)

# Adapters to OpenMesh and meshoptimizer (decimation) and CGAL (closest-point queries, ARAP): the
# only files that see those libraries (CGAL also adds -frounding-math to its users).
add_library(randcuts_adapters OBJECT mesh/decimation.cpp mesh/surface_transfer.cpp)
if(RANDCUTS_FULL_PROGRAM)
  target_sources(randcuts_adapters PRIVATE applications/arap_deformation.cpp)
endif()
target_link_libraries(randcuts_adapters PUBLIC randcuts_algorithms PRIVATE OpenMeshCore OpenMeshTools CGAL::CGAL meshoptimizer::meshoptimizer)

# Registration's k-d tree: nanoflann (header-only, Debian libnanoflann-dev).
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_include_directories(randcuts_algorithms PRIVATE ${NANOFLANN_INCLUDE_DIR})
# CGAL's ARAP deformation uses Eigen's sparse solvers when told Eigen is there.
set_source_files_properties(applications/arap_deformation.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)
