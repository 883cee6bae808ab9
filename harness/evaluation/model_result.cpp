#include "harness/evaluation/model_result.h"

#include "algorithms/errors.h"

#include <cmath>
#include <limits>

namespace randcuts {

namespace {
Json number_or_null(double x) { return std::isnan(x) ? Json(nullptr) : Json(x); }
double number_or_nan(const Json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }
}  // namespace

Json metrics_to_json(const SegmentationMetrics& m) {
  return {{"cut_discrepancy", number_or_null(m.cut_discrepancy)},
          {"hamming", m.hamming},
          {"hamming_rm", m.hamming_rm},
          {"hamming_rf", m.hamming_rf},
          {"rand_index", m.rand_index},
          {"gce", m.gce},
          {"lce", m.lce},
          {"gce_area", m.gce_area},
          {"lce_area", m.lce_area}};
}

SegmentationMetrics metrics_from_json(const Json& j) {
  SegmentationMetrics m;
  m.cut_discrepancy = number_or_nan(j.at("cut_discrepancy"));
  m.hamming = j.at("hamming");
  m.hamming_rm = j.at("hamming_rm");
  m.hamming_rf = j.at("hamming_rf");
  m.rand_index = j.at("rand_index");
  m.gce = j.at("gce");
  m.lce = j.at("lce");
  m.gce_area = j.at("gce_area");
  m.lce_area = j.at("lce_area");
  return m;
}

Json model_result_json(const ModelResult& r) {
  return {{"id", r.id},
          {"category", r.category},
          {"method", r.method},
          {"faces", r.faces},
          {"target_segments", r.target_segments},
          {"segments", r.segments},
          {"human_segmentations", r.human_segmentations},
          {"human_mean_segments", r.human_mean_segments},
          {"metrics", metrics_to_json(r.metrics)},
          {"seconds", r.seconds},
          {"details", r.details}};
}

ModelResult model_result_from_json(const Json& j) {
  ModelResult r;
  r.id = j.at("id");
  r.category = j.at("category");
  r.method = j.at("method");
  r.faces = j.at("faces");
  r.target_segments = j.at("target_segments");
  r.segments = j.at("segments");
  r.human_segmentations = j.at("human_segmentations");
  r.human_mean_segments = j.at("human_mean_segments");
  r.metrics = metrics_from_json(j.at("metrics"));
  r.seconds = j.at("seconds");
  if (j.contains("details")) r.details = j.at("details");
  return r;
}

ModelResult parse_model_result(std::string_view text, const std::string& path) {
  try {
    const Json j = Json::parse(text);
    if (!j.is_object()) throw FormatError(path + ": not a JSON object");
    return model_result_from_json(j);
  } catch (const Json::exception& e) {
    throw FormatError(path + ": not a result file of this program (" + std::string(e.what()) + ")");
  }
}

}  // namespace randcuts
