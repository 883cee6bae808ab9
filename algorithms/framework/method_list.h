// The built-in methods, one line each: RANDCUTS_METHOD(function) where
// `MethodInfo function();` is defined in the method's own source file, and
// RANDCUTS_BASELINE(function, "name") for a method of baselines/, which the
// core program (RANDCUTS_FULL_PROGRAM=OFF) lists by name without building it.
// To add a method: write its file (see tests/example_segmenter.cpp) and add
// one line here. The order here is the order of `randcuts list`.
//
// This file is included twice by registry.cpp (declarations, then the list),
// so it has no include guard.
RANDCUTS_METHOD(mincut_method)
RANDCUTS_METHOD(kmeans_method)
RANDCUTS_METHOD(hierarchical_method)
RANDCUTS_METHOD(mixture_method)
// Baselines (baselines/): the paper's comparisons.
RANDCUTS_BASELINE(typical_cuts_method, "typical-cuts")
RANDCUTS_BASELINE(spectral_method, "spectral")
RANDCUTS_BASELINE(sdf_method, "sdf")
RANDCUTS_BASELINE(concavity_method, "concavity")
// The 2009 benchmark study's algorithms (issue 24).
RANDCUTS_BASELINE(kmeans_shlafman_method, "kmeans-shlafman")
RANDCUTS_BASELINE(random_walks_method, "random-walks")
RANDCUTS_BASELINE(fitting_primitives_method, "fitting-primitives")
RANDCUTS_BASELINE(normcuts_method, "normcuts")
RANDCUTS_BASELINE(sdf_own_k_method, "sdf-own-k")
RANDCUTS_BASELINE(sdf_given_k_method, "sdf-given-k")
RANDCUTS_BASELINE(core_extraction_method, "core-extraction")
