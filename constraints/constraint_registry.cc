#include "constraints/constraint_registry.h"

#include <dlfcn.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "constraints/spec_error.h"
#include "constraints/spec_reader.h"

namespace wbp {
namespace {

// Time tolerance (s) when selecting the postures of a `time: [t0, t1]` span.
constexpr double kTimeTolerance = 1e-9;

std::string KnownTypes(const ConstraintRegistry& registry) {
  std::string list;
  for (const std::string& name : registry.type_names()) list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "(none registered)" : list;
}

// The postures in the entry's optional span (`knots: [first, last]` or `time: [t0, t1]`).
PostureSet FilterPostures(const SpecReader& reader, const PostureSet& postures) {
  const YAML::Node knots = reader.node()["knots"];
  const YAML::Node time = reader.node()["time"];
  const bool has_knots = knots.IsDefined() && !knots.IsNull();
  const bool has_time = time.IsDefined() && !time.IsNull();
  if (has_knots && has_time) {
    throw reader.Error(time, "time", "give either 'knots' or 'time', not both");
  }
  if (!has_knots && !has_time) return postures;
  const std::string field = has_knots ? "knots" : "time";
  const YAML::Node span = has_knots ? knots : time;
  if (!span.IsSequence() || span.size() != 2) {
    throw reader.Error(span, field,
                       has_knots ? "expected [first, last] knot indices (inclusive)"
                                 : "expected [t0, t1] in seconds (inclusive)");
  }
  const double first = reader.ReadDouble(span[0], field + "[0]");
  const double last = reader.ReadDouble(span[1], field + "[1]");
  if (has_knots && (first != std::floor(first) || last != std::floor(last))) {
    throw reader.Error(span, field, "knot indices must be integers");
  }
  if (first > last) throw reader.Error(span, field, "first must not exceed last");
  PostureSet selected;
  for (int i = 0; i < postures.size(); ++i) {
    const double key =
        has_knots ? (i < static_cast<int>(postures.knots.size()) ? postures.knots[i] : i)
                  : (i < static_cast<int>(postures.times.size()) ? postures.times[i] : 0.0);
    const double tolerance = has_knots ? 0.0 : kTimeTolerance;
    if (key < first - tolerance || key > last + tolerance) continue;
    selected.q_blocks.push_back(postures.q_blocks[i]);
    selected.kinematics.push_back(postures.kinematics[i]);
    if (i < static_cast<int>(postures.times.size())) selected.times.push_back(postures.times[i]);
    selected.knots.push_back(i < static_cast<int>(postures.knots.size()) ? postures.knots[i] : i);
  }
  if (selected.size() == 0) {
    std::ostringstream message;
    message << "no posture in the span [" << first << ", " << last << "] (the problem has "
            << postures.size() << " posture(s))";
    throw reader.Error(span, field, message.str());
  }
  return selected;
}

}  // namespace

void ConstraintRegistry::Register(ConstraintType type) {
  if (type.name.empty()) throw std::invalid_argument("ConstraintRegistry: empty type name");
  if (!type.factory) {
    throw std::invalid_argument("ConstraintRegistry: type '" + type.name + "' has no factory");
  }
  if (types_.count(type.name)) {
    throw std::invalid_argument("ConstraintRegistry: type '" + type.name +
                                "' is already registered");
  }
  const std::string name = type.name;
  types_.emplace(name, std::move(type));
}

bool ConstraintRegistry::Has(const std::string& type_name) const {
  return types_.count(type_name) > 0;
}

const ConstraintType& ConstraintRegistry::Get(const std::string& type_name) const {
  auto it = types_.find(type_name);
  if (it == types_.end()) {
    throw std::invalid_argument("unknown constraint type '" + type_name +
                                "'; known types: " + KnownTypes(*this));
  }
  return it->second;
}

std::vector<std::string> ConstraintRegistry::type_names() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : types_) names.push_back(name);
  return names;
}

void ConstraintRegistry::Build(const YAML::Node& node, const SpecContext& context,
                               const PostureSet& postures, Problem& problem) const {
  const SpecReader reader(node, context);
  const YAML::Node type = node["type"];
  if (!type.IsDefined() || type.IsNull()) {
    throw reader.Error(node, "type", "missing; known types: " + KnownTypes(*this));
  }
  if (!type.IsScalar() || !Has(type.Scalar())) {
    throw reader.Error(type, "type",
                       "unknown constraint type " +
                           (type.IsScalar() ? "'" + type.Scalar() + "'" : std::string("")) +
                           "; known types: " + KnownTypes(*this));
  }
  const YAML::Node name = node["name"];
  if (name.IsDefined() && !name.IsNull() && (!name.IsScalar() || name.Scalar().empty())) {
    throw reader.Error(name, "name", "expected a non-empty string");
  }
  if (static_cast<int>(postures.kinematics.size()) != postures.size()) {
    throw std::invalid_argument(context.file + ": PostureSet has " +
                                std::to_string(postures.size()) + " q blocks but " +
                                std::to_string(postures.kinematics.size()) + " kinematics");
  }
  const PostureSet selected = FilterPostures(reader, postures);
  try {
    Get(type.Scalar()).factory(node, context, selected, problem);
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& e) {
    // Errors from constructors or the problem (e.g. a duplicate block name) still name the entry.
    throw reader.Error(node, reader.entry_name(), e.what());
  }
}

void ConstraintRegistry::LoadPlugin(const std::string& library_path) {
  if (!std::ifstream(library_path).good()) {
    throw std::runtime_error("constraint plugin '" + library_path +
                             "': file not found or not readable");
  }
  dlerror();
  // RTLD_LOCAL: plugins do not see each other's symbols. Never dlclose: constraints built by
  // the plugin (and their vtables) may outlive the registry.
  void* handle = dlopen(library_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    throw std::runtime_error("constraint plugin '" + library_path +
                             "': cannot load: " + (error ? error : "unknown dlopen error"));
  }
  dlerror();
  void* symbol = dlsym(handle, kPluginRegistrationSymbol);
  if (!symbol) {
    throw std::runtime_error("constraint plugin '" + library_path + "': does not export '" +
                             kPluginRegistrationSymbol + "' (declare it extern \"C\" void " +
                             kPluginRegistrationSymbol +
                             "(wbp::ConstraintRegistry&) with default visibility)");
  }
  auto registration = reinterpret_cast<RegisterConstraintsFunction>(symbol);
  registration(*this);
}

}  // namespace wbp
