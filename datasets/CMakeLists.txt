add_library(randcuts_datasets OBJECT synthetic_shapes.cpp psb.cpp dataset.cpp ground_truth.cpp manifest.cpp meshcnn.cpp)
if(RANDCUTS_FULL_PROGRAM)
  target_sources(randcuts_datasets PRIVATE handles_file.cpp)  # deformation handles
endif()
target_link_libraries(randcuts_datasets PUBLIC randcuts_algorithms)
