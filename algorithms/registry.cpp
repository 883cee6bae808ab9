#include "algorithms/registry.h"

#include "algorithms/errors.h"
#include "algorithms/mixture_segmenter.h"


namespace randcuts {

#define RANDCUTS_METHOD(function) MethodInfo function();
#include "algorithms/method_list.h"
#undef RANDCUTS_METHOD

std::string MethodInfo::kinds() const {
  std::string out;
  auto add = [&](bool present, const char* kind) {
    if (present) out += (out.empty() ? "" : ",") + std::string(kind);
  };
  add(static_cast<bool>(create_segmenter), "segmenter");
  add(static_cast<bool>(edge_function), "edge-function");
  add(static_cast<bool>(segment), "segmentation");
  add(static_cast<bool>(face_field), "face-field");
  return out;
}

void Registry::add(MethodInfo info) {
  if (info.name.empty()) throw InvalidArgumentError("a method needs a name");
  if (find(info.name)) throw InvalidArgumentError("method '" + info.name + "' is registered twice");
  if (!info.create_segmenter && !info.edge_function && !info.segment && !info.face_field) {
    throw InvalidArgumentError("method '" + info.name + "' provides no segmenter, edge function, segmentation or field");
  }
  methods_.push_back(std::move(info));
}

const MethodInfo* Registry::find(const std::string& name) const {
  for (const auto& m : methods_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

const MethodInfo& Registry::get(const std::string& name) const {
  if (const MethodInfo* m = find(name)) return *m;
  std::string names;
  for (const auto& m : methods_) names += (names.empty() ? "" : ", ") + m.name;
  throw InvalidArgumentError("unknown method '" + name + "' (known: " + names + ")");
}

OptionValues Registry::resolve(const std::string& name, const std::map<std::string, std::string>& overrides) const {
  const MethodInfo& m = get(name);
  return OptionValues(m.name, m.options, overrides);
}

std::unique_ptr<Segmenter> Registry::create_segmenter(const std::string& name, const OptionValues& values) const {
  const MethodInfo& m = get(name);
  if (!m.create_segmenter) {
    throw InvalidArgumentError("method '" + name + "' is not a randomized segmenter (it provides: " + m.kinds() + ")");
  }
  return m.create_segmenter(values);
}

// The mixture needs the registry to build its members, so it is defined here.
MethodInfo mixture_method() {
  MethodInfo m;
  m.name = "mixture";
  m.description = "a random member segmenter per sample (randomized algorithm selection, sections 5 and 8)";
  m.options = {{"methods", "mincut,kmeans,hierarchical", "member segmenters (their default options)"},
               {"weights", "1,1,1", "relative probability of each member"}};
  m.create_segmenter = [](const OptionValues& v) -> std::unique_ptr<Segmenter> {
    const std::vector<std::string> names = split_list(v.get_string("methods"));
    const std::vector<std::string> weights = split_list(v.get_string("weights"));
    if (names.size() != weights.size() || names.empty()) {
      throw InvalidArgumentError("mixture: give one weight per method");
    }
    auto mix = std::make_unique<MixtureSegmenter>();
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "mixture") throw InvalidArgumentError("mixture: a mixture cannot contain itself");
      const Registry& r = builtin_registry();
      double w = 0;
      try {
        w = std::stod(weights[i]);
      } catch (const std::exception&) {
        throw InvalidArgumentError("mixture: weight '" + weights[i] + "' is not a number");
      }
      mix->add(w, r.create_segmenter(names[i], r.resolve(names[i], {})));
    }
    return mix;
  };
  return m;
}

const Registry& builtin_registry() {
  static const Registry registry = [] {
    Registry r;
#define RANDCUTS_METHOD(function) r.add(function());
#include "algorithms/method_list.h"
#undef RANDCUTS_METHOD
    return r;
  }();
  return registry;
}

}  // namespace randcuts
