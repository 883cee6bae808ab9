// The built-in methods (algorithms/framework/method_list.h) and the mixture, which
// needs the registry to build its members.
#include "algorithms/framework/errors.h"
#include "algorithms/sampling/mixture_segmenter.h"
#include "algorithms/framework/registry.h"

namespace randcuts {

#ifndef RANDCUTS_WITH_BASELINES
#define RANDCUTS_WITH_BASELINES 1
#endif

#define RANDCUTS_METHOD(function) MethodInfo function();
#if RANDCUTS_WITH_BASELINES
#define RANDCUTS_BASELINE(function, name) MethodInfo function();
#else
#define RANDCUTS_BASELINE(function, name)
#endif
#include "algorithms/framework/method_list.h"
#undef RANDCUTS_BASELINE
#undef RANDCUTS_METHOD

namespace {
// A baseline the core program (RANDCUTS_FULL_PROGRAM=OFF) does not build: listed,
// and every use says how to get it.
[[maybe_unused]] MethodInfo unbuilt_baseline(const std::string& name) {
  const std::string why = "method '" + name +
                          "' is a baseline, which the quick start's core program does not build; "
                          "scripts/test.sh (or cmake -DRANDCUTS_FULL_PROGRAM=ON) builds it";
  MethodInfo m;
  m.name = name;
  m.description = "(not in this build: the core program; scripts/test.sh builds it)";
  m.validate = [why](const OptionValues&, const Registry&) { throw InvalidArgumentError(why); };
  m.segment = [why](const MeshContext&, int, const OptionValues&) -> std::vector<int> {
    throw InvalidArgumentError(why);
  };
  return m;
}
}  // namespace

// The mixture builds its members from the registry it is used from, so
// plugin methods can be members.
MethodInfo mixture_method() {
  MethodInfo m;
  m.name = "mixture";
  m.description = "a random member segmenter per sample (randomized algorithm selection, sections 5 and 8)";
  m.options = {{"methods", "mincut,kmeans,hierarchical", "member segmenters (their default options)"},
               {"weights", "1,1,1", "relative probability of each member"}};
  m.create_segmenter = [](const OptionValues& v, const Registry& r) -> std::unique_ptr<Segmenter> {
    const std::vector<std::string> names = split_list(v.get_string("methods"));
    const std::vector<std::string> weights = split_list(v.get_string("weights"));
    if (names.size() != weights.size() || names.empty()) {
      throw InvalidArgumentError("mixture: give one weight per method");
    }
    auto mix = std::make_unique<MixtureSegmenter>();
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "mixture") throw InvalidArgumentError("mixture: a mixture cannot contain itself");
      double w = 0;
      try {
        size_t used = 0;
        w = std::stod(weights[i], &used);
        if (used != weights[i].size()) throw std::invalid_argument("trailing characters");
      } catch (const std::exception&) {
        throw InvalidArgumentError("mixture: weight '" + weights[i] + "' is not a number");
      }
      mix->add(w, r.create_segmenter(r.resolve(names[i], {})));
    }
    return mix;
  };
  return m;
}

void register_builtin_methods(Registry& r) {
#define RANDCUTS_METHOD(function) r.add(function());
#if RANDCUTS_WITH_BASELINES
#define RANDCUTS_BASELINE(function, name) r.add(function());
#else
#define RANDCUTS_BASELINE(function, name) r.add(unbuilt_baseline(name));
#endif
#include "algorithms/framework/method_list.h"
#undef RANDCUTS_BASELINE
#undef RANDCUTS_METHOD
}

Registry builtin_registry() {
  Registry r;
  register_builtin_methods(r);
  return r;
}

}  // namespace randcuts
