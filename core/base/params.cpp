#include "isoskin/base/params.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "isoskin/base/error.h"

namespace isoskin {
namespace {

using nlohmann::json;

template <class T>
struct Range {
  T lo, hi;
};

// The names of each enumeration's values, as JSON writes them.
template <class E>
struct Choices;
template <>
struct Choices<SamplingMode> {
  static constexpr std::pair<const char*, SamplingMode> list[] = {
      {"all", SamplingMode::All}, {"poisson", SamplingMode::Poisson}};
  static constexpr const char* expected = "\"all\" or \"poisson\"";
};
template <>
struct Choices<CompositionOperator> {
  static constexpr std::pair<const char*, CompositionOperator> list[] = {
      {"max", CompositionOperator::Max}, {"blend", CompositionOperator::Blend}};
  static constexpr const char* expected = "\"max\" or \"blend\"";
};
template <>
struct Choices<BaseMethod> {
  static constexpr std::pair<const char*, BaseMethod> list[] = {{"dqs", BaseMethod::Dqs},
                                                                {"lbs", BaseMethod::Lbs}};
  static constexpr const char* expected = "\"dqs\" or \"lbs\"";
};
template <>
struct Choices<CorrectionMode> {
  static constexpr std::pair<const char*, CorrectionMode> list[] = {
      {"stateless", CorrectionMode::Stateless}, {"tracking", CorrectionMode::Tracking}};
  static constexpr const char* expected = "\"stateless\" or \"tracking\"";
};

template <>
struct Choices<RelaxationTarget> {
  static constexpr std::pair<const char*, RelaxationTarget> list[] = {
      {"mean_value", RelaxationTarget::MeanValue}, {"arap", RelaxationTarget::Arap}};
  static constexpr const char* expected = "\"mean_value\" or \"arap\"";
};

template <class E>
const char* choiceName(E value) {
  for (const auto& c : Choices<E>::list)
    if (c.second == value) return c.first;
  return "?";
}

// One list of (section, key, member, range) drives writing, reading and validation, so the
// three cannot drift apart.
template <class Params, class Visitor>
void visitParams(Params& p, Visitor&& v) {
  v("sampling", "mode", p.sampling.mode);
  v("sampling", "per_bone", p.sampling.perBone, Range<int>{4, 5000});
  v("sampling", "h", p.sampling.h, Range<double>{0.0, 0.45});
  v("sampling", "min_samples", p.sampling.minSamples, Range<int>{1, 1000});
  v("sampling", "warn_above", p.sampling.warnAbove, Range<int>{1, 1000000});
  v("sampling", "end_caps", p.sampling.endCaps);
  v("sampling", "cap_offset", p.sampling.capOffset, Range<double>{0.0, 2.0});
  v("field", "radius_scale", p.field.radiusScale, Range<double>{0.1, 10.0});
  v("field", "resolution", p.field.resolution, Range<int>{8, 256});
  v("field", "bound_margin", p.field.boundMargin, Range<double>{0.0, 10.0});
  v("composition", "joint_operator", p.composition.jointOperator);
  v("composition", "joint_operators", p.composition.jointOperators);
  v("composition", "blend_degrees", p.composition.blendDegrees, Range<double>{0.0, 180.0});
  v("composition", "union_degrees", p.composition.unionDegrees, Range<double>{0.0, 180.0});
  v("composition", "blend_width", p.composition.blendWidth, Range<double>{0.0, 1.0});
  v("composition", "bulge", p.composition.bulge);
  v("composition", "bulge_height", p.composition.bulgeHeight, Range<double>{0.0, 0.42});
  v("correction", "mode", p.correction.mode);
  v("correction", "base", p.correction.base);
  v("correction", "sigma", p.correction.sigma, Range<double>{0.01, 1.0});
  v("correction", "step_clamp", p.correction.stepClamp, Range<double>{0.001, 1.0});
  v("correction", "epsilon", p.correction.epsilon, Range<double>{1e-7, 0.1});
  v("correction", "contact_degrees", p.correction.contactDegrees, Range<double>{1.0, 180.0});
  v("correction", "penetration_degrees", p.correction.penetrationDegrees,
    Range<double>{1.0, 180.0});
  v("correction", "contact_gap", p.correction.contactGap, Range<double>{0.0, 0.5});
  v("correction", "influence_weight", p.correction.influenceWeight, Range<double>{0.0, 1.0});
  v("correction", "obstacle_tolerance", p.correction.obstacleTolerance, Range<double>{0.0, 1.0});
  v("correction", "confidence_iso_full", p.correction.confidenceIsoFull, Range<double>{0.0, 0.5});
  v("correction", "confidence_iso_zero", p.correction.confidenceIsoZero, Range<double>{0.0, 0.5});
  v("correction", "confidence_normal_full_degrees", p.correction.confidenceNormalFullDegrees,
    Range<double>{0.0, 180.0});
  v("correction", "confidence_normal_zero_degrees", p.correction.confidenceNormalZeroDegrees,
    Range<double>{0.0, 180.0});
  v("correction", "confidence_rings", p.correction.confidenceRings, Range<int>{0, 100});
  v("correction", "flat_gradient", p.correction.flatGradient, Range<double>{0.0, 1.0});
  v("correction", "steps_per_round", p.correction.stepsPerRound, Range<int>{1, 1000});
  v("correction", "rounds", p.correction.rounds, Range<int>{1, 100});
  v("correction", "max_iterations", p.correction.maxIterations, Range<int>{0, 10000});
  v("correction", "bisection_steps", p.correction.bisectionSteps, Range<int>{0, 50});
  v("correction", "relaxation", p.correction.relaxation);
  v("correction", "relaxation_target", p.correction.relaxationTarget);
  v("correction", "smoothing_iterations", p.correction.smoothingIterations, Range<int>{0, 100});
  v("correction", "smoothing_rings", p.correction.smoothingRings, Range<int>{0, 20});
  v("correction", "displacement_smoothing", p.correction.displacementSmoothing, Range<int>{0, 100});
  v("correction", "volume_guard", p.correction.volumeGuard);
  v("correction", "volume_bulge_rings", p.correction.volumeBulgeRings, Range<int>{0, 20});
  v("correction", "intersection_guard", p.correction.intersectionGuard);
  v("correction", "intersection_halvings", p.correction.intersectionHalvings, Range<int>{0, 30});
  v("correction", "side_repair_rounds", p.correction.sideRepairRounds, Range<int>{0, 64});
  v("correction", "crossing_push_rounds", p.correction.crossingPushRounds, Range<int>{0, 64});
  v("correction", "crossing_push_stretch", p.correction.crossingPushStretch,
    Range<double>{0.0, 1.0});
  v("correction", "spike_rounds", p.correction.spikeRounds, Range<int>{0, 64});
  v("correction", "spike_excess", p.correction.spikeExcess, Range<double>{0.0, 10.0});
  v("correction", "edge_restoration_iterations", p.correction.edgeRestorationIterations,
    Range<int>{0, 1000});
  v("correction", "edge_restoration_normal_hold", p.correction.edgeRestorationNormalHold,
    Range<double>{0.0, 10000.0});
  v("correction", "fold_relaxation", p.correction.foldRelaxation);
  v("correction", "fold_span", p.correction.foldSpan, Range<int>{1, 50});
  v("correction", "fold_rings", p.correction.foldRings, Range<int>{0, 20});
  v("correction", "fold_iterations", p.correction.foldIterations, Range<int>{0, 100});
  v("correction", "fold_rounds", p.correction.foldRounds, Range<int>{0, 20});
  v("correction", "max_stretch", p.correction.maxStretch, Range<double>{1.0, 100.0});
  v("tracking", "max_step_degrees", p.tracking.maxStepDegrees, Range<double>{0.1, 90.0});
  v("tracking", "bind_step_degrees", p.tracking.bindStepDegrees, Range<double>{0.1, 90.0});
  v("tracking", "rest_blend_degrees", p.tracking.restBlendDegrees, Range<double>{0.0, 180.0});
  v("tracking", "side_lead", p.tracking.sideLead, Range<double>{0.0, 1.0});
  v("tracking", "rigid_contacts", p.tracking.rigidContacts);
  v("tracking", "crease_carry", p.tracking.creaseCarry);
  v("tracking", "max_splits", p.tracking.maxSplits, Range<int>{0, 8});
  v("tracking", "split_share", p.tracking.splitShare, Range<double>{0.0, 1.0});
}

std::string keyName(const char* section, const char* key) {
  return std::string(section) + "." + key;
}

struct Validator {
  const std::string& source;
  template <class T>
  void operator()(const char* section, const char* key, const T& value, Range<T> r) const {
    if (!(value >= r.lo && value <= r.hi))  // also refuses NaN
      throw InputError(source, keyName(section, key) + " = " + std::to_string(value) +
                                   " is out of range [" + std::to_string(r.lo) + ", " +
                                   std::to_string(r.hi) + "]");
  }
  void operator()(const char*, const char*, bool) const {}
  template <class E>
  void operator()(const char*, const char*, E) const {}
  template <class E>
  void operator()(const char* section, const char* key, const std::map<std::string, E>& m) const {
    for (const auto& entry : m)
      if (entry.first.empty())
        throw InputError(source, keyName(section, key) + " has an empty joint name");
  }
};

struct Writer {
  json& out;
  template <class T>
  void operator()(const char* section, const char* key, const T& value, Range<T>) const {
    out[section][key] = value;
  }
  void operator()(const char* section, const char* key, bool value) const {
    out[section][key] = value;
  }
  template <class E>
  void operator()(const char* section, const char* key, E value) const {
    out[section][key] = choiceName(value);
  }
  template <class E>
  void operator()(const char* section, const char* key, const std::map<std::string, E>& m) const {
    json& o = out[section][key] = json::object();
    for (const auto& entry : m)
      o[entry.first] = choiceName(entry.second);
  }
};

struct Reader {
  const json& in;
  const std::string& source;

  const json* find(const char* section, const char* key) const {
    const auto s = in.find(section);
    if (s == in.end()) return nullptr;
    const auto k = s->find(key);
    return k == s->end() ? nullptr : &*k;
  }
  [[noreturn]] void wrongType(const char* section, const char* key, const char* expected) const {
    throw InputError(source, keyName(section, key) + " must be " + expected);
  }
  void operator()(const char* section, const char* key, int& value, Range<int>) const {
    if (const json* j = find(section, key)) {
      if (!j->is_number_integer()) wrongType(section, key, "an integer");
      value = j->get<int>();
    }
  }
  void operator()(const char* section, const char* key, double& value, Range<double>) const {
    if (const json* j = find(section, key)) {
      if (!j->is_number()) wrongType(section, key, "a number");
      value = j->get<double>();
    }
  }
  void operator()(const char* section, const char* key, bool& value) const {
    if (const json* j = find(section, key)) {
      if (!j->is_boolean()) wrongType(section, key, "true or false");
      value = j->get<bool>();
    }
  }
  template <class E>
  static bool choose(const json& j, E& value) {
    const std::string s = j.is_string() ? j.get<std::string>() : "";
    for (const auto& c : Choices<E>::list)
      if (s == c.first) {
        value = c.second;
        return true;
      }
    return false;
  }
  template <class E>
  void operator()(const char* section, const char* key, E& value) const {
    if (const json* j = find(section, key))
      if (!choose(*j, value)) wrongType(section, key, Choices<E>::expected);
  }
  template <class E>
  void operator()(const char* section, const char* key, std::map<std::string, E>& m) const {
    const json* j = find(section, key);
    if (j == nullptr) return;
    if (!j->is_object()) wrongType(section, key, "an object of joint names");
    m.clear();
    for (auto it = j->begin(); it != j->end(); ++it) {
      const std::string entry = std::string(key) + "." + it.key();
      if (!choose(*it, m[it.key()])) wrongType(section, entry.c_str(), Choices<E>::expected);
    }
  }
};

// Every key of `in` must be one the visitor knows.
void rejectUnknownKeys(const json& in, const std::string& source) {
  json known;
  ImplicitSkinningParams defaults;
  visitParams(defaults, Writer{known});
  if (!in.is_object()) throw InputError(source, "the parameters must be a JSON object");
  for (auto s = in.begin(); s != in.end(); ++s) {
    if (!known.contains(s.key())) throw InputError(source, "unknown section '" + s.key() + "'");
    if (!s->is_object()) throw InputError(source, "section '" + s.key() + "' must be an object");
    for (auto k = s->begin(); k != s->end(); ++k)
      if (!known[s.key()].contains(k.key()))
        throw InputError(source, "unknown key '" + s.key() + "." + k.key() + "'");
  }
}

}  // namespace

const char* samplingModeName(SamplingMode mode) {
  return choiceName(mode);
}
const char* compositionOperatorName(CompositionOperator op) {
  return choiceName(op);
}
const char* baseMethodName(BaseMethod method) {
  return choiceName(method);
}
const char* correctionModeName(CorrectionMode mode) {
  return choiceName(mode);
}

// Throws unless lo < hi (or lo <= hi when `equalAllowed`), naming both keys.
void requireOrder(double lo, double hi, const char* loKey, const char* hiKey, bool equalAllowed,
                  const std::string& source) {
  if (lo < hi || (equalAllowed && lo == hi)) return;
  throw InputError(source, std::string(loKey) + " = " + std::to_string(lo) + " must " +
                               (equalAllowed ? "not exceed " : "be less than ") + hiKey + " = " +
                               std::to_string(hi));
}

void validateParams(const ImplicitSkinningParams& params, const std::string& source) {
  visitParams(params, Validator{source});
  const CompositionParams& k = params.composition;
  const CorrectionParams& c = params.correction;
  requireOrder(k.blendDegrees, k.unionDegrees, "composition.blend_degrees",
               "composition.union_degrees", true, source);
  requireOrder(c.confidenceIsoFull, c.confidenceIsoZero, "correction.confidence_iso_full",
               "correction.confidence_iso_zero", false, source);
  requireOrder(c.confidenceNormalFullDegrees, c.confidenceNormalZeroDegrees,
               "correction.confidence_normal_full_degrees",
               "correction.confidence_normal_zero_degrees", false, source);
}

std::string paramsToJson(const ImplicitSkinningParams& params, int indent) {
  json out;
  visitParams(params, Writer{out});
  return out.dump(indent);
}

ImplicitSkinningParams paramsFromJson(const std::string& text, const std::string& source) {
  json in;
  try {
    in = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(source, std::string("not valid JSON: ") + e.what());
  }
  rejectUnknownKeys(in, source);
  ImplicitSkinningParams params;
  visitParams(params, Reader{in, source});
  validateParams(params, source);
  return params;
}

ImplicitSkinningParams loadParams(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the parameters file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw InputError(path, "the parameters file is empty");
  return paramsFromJson(text.str(), path);
}

}  // namespace isoskin
