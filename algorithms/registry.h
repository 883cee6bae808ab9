// The explicit registry of methods. Built-in methods are listed, one line
// each, in algorithms/method_list.h; nothing registers itself from a static
// initializer (the linker drops such objects from static libraries).
//
// A method is one of:
//  - a randomized segmenter (create_segmenter): sampled to build a partition
//    function, drives hierarchical segmentation;
//  - an edge function (edge_function): a deterministic value in [0,1] per arc,
//    e.g. the baselines of paper Figs. 8 and 12;
//  - a direct segmentation (segment): a K-way segmentation without sampling;
//  - a per-face field (face_field), e.g. the Shape Diameter Function.
// A method may provide several of these.
#pragma once

#include "algorithms/options.h"
#include "algorithms/segmenter.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace randcuts {

struct MeshContext {
  const TriangleMesh& mesh;
  const DualGraph& graph;
};

struct MethodInfo {
  std::string name;
  std::string description;  // one line
  std::vector<OptionSpec> options;
  std::function<std::unique_ptr<Segmenter>(const OptionValues&)> create_segmenter;
  std::function<std::vector<double>(const MeshContext&, const OptionValues&)> edge_function;
  // Per-node labels of `ctx.graph` with (about) k segments; k <= 0 lets the method choose.
  std::function<std::vector<int>(const MeshContext&, int k, const OptionValues&)> segment;
  // One value per node of `ctx.graph`.
  std::function<std::vector<double>(const MeshContext&, const OptionValues&)> face_field;

  std::string kinds() const;  // e.g. "segmenter", "edge-function,segmentation", "face-field"
};

class Registry {
 public:
  // Throws InvalidArgumentError on a duplicate or empty name.
  void add(MethodInfo info);
  // Throws InvalidArgumentError naming the known methods.
  const MethodInfo& get(const std::string& name) const;
  const MethodInfo* find(const std::string& name) const;
  const std::vector<MethodInfo>& methods() const { return methods_; }

  // Resolves `overrides` against the method's declared options.
  OptionValues resolve(const std::string& name, const std::map<std::string, std::string>& overrides) const;

  // Creates a segmenter instance; throws if `name` is not a segmenter.
  std::unique_ptr<Segmenter> create_segmenter(const std::string& name, const OptionValues& values) const;

 private:
  std::vector<MethodInfo> methods_;
};

// All built-in methods (algorithms/method_list.h).
const Registry& builtin_registry();

}  // namespace randcuts
