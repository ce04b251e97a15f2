#include "constraints/constraint_registry.h"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "constraints/spec_error.h"
#include "constraints/spec_reader.h"
#include "constraints/time_span.h"

namespace wbp {
namespace {

std::string KnownTypes(const ConstraintRegistry& registry) {
  std::string list;
  for (const std::string& name : registry.type_names()) list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "(none registered)" : list;
}

// The knots in the entry's optional span (`knots: [first, last]` or `time: [t0, t1]`).
KnotSet FilterKnots(const SpecReader& reader, const KnotSet& knots) {
  const TimeSpan span = ReadTimeSpan(reader);
  if (span.kind == TimeSpan::Kind::kAll) return knots;
  KnotSet selected;
  selected.all_times = knots.all_times;
  for (const Knot& knot : knots.knots)
    if (span.Includes(knot.index, knot.time)) selected.knots.push_back(knot);
  if (selected.size() == 0) {
    const std::string field = span.kind == TimeSpan::Kind::kKnots ? "knots" : "time";
    std::ostringstream message;
    message << "no posture in the span [" << span.first << ", " << span.last
            << "] (the problem has " << knots.size() << " posture(s))";
    throw reader.Error(reader.node()[field], field, message.str());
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
                               const KnotSet& knots, Problem& problem) const {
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
  const KnotSet selected = FilterKnots(reader, knots);
  try {
    Get(type.Scalar()).factory(node, context, selected, problem);
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& e) {
    // Errors from constructors or the problem (e.g. a duplicate block name) still name the entry.
    throw reader.Error(node, reader.entry_name(), e.what());
  }
}

std::optional<BlockId> Knot::Find(const std::string& role) const {
  const auto it = blocks.find(role);
  if (it == blocks.end()) return std::nullopt;
  return it->second;
}

BlockId Knot::Get(const std::string& role) const {
  const auto it = blocks.find(role);
  if (it != blocks.end()) return it->second;
  std::string roles;
  for (const auto& [name, id] : blocks) roles += (roles.empty() ? "" : ", ") + name;
  throw std::invalid_argument("knot " + std::to_string(index) + " has no '" + role +
                              "' block (it has: " + (roles.empty() ? "none" : roles) + ")");
}

KnotSet KnotSet::Postures(const std::vector<BlockId>& q_blocks, const std::vector<double>& times) {
  KnotSet set;
  for (size_t i = 0; i < q_blocks.size(); ++i) {
    Knot knot;
    knot.index = static_cast<int>(i);
    knot.time = i < times.size() ? times[i] : 0.0;
    knot.blocks["q"] = q_blocks[i];
    set.knots.push_back(knot);
    set.all_times.push_back(knot.time);
  }
  return set;
}

std::string PluginAbi::ToString() const {
  return "interface " + std::to_string(interface_version) + ", GCC C++ ABI " +
         std::to_string(gxx_abi_version) + ", libstdc++ CXX11 string ABI " +
         std::to_string(cxx11_string_abi);
}

void ConstraintRegistry::LoadPlugin(const std::string& library_path) {
  // Checked without opening it: std::ifstream would block forever on a FIFO.
  struct stat info {};
  if (::stat(library_path.c_str(), &info) != 0 || !S_ISREG(info.st_mode) ||
      ::access(library_path.c_str(), R_OK) != 0) {
    throw std::runtime_error("constraint plugin '" + library_path +
                             "': file not found, not a regular file or not readable");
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
  const void* abi_symbol = dlsym(handle, kPluginAbiSymbol);
  const PluginAbi expected = PluginAbi::Current();
  if (!abi_symbol) {
    throw std::runtime_error("constraint plugin '" + library_path + "': exports no '" +
                             kPluginAbiSymbol + "' record (put WBP_DEFINE_PLUGIN_ABI(); in its " +
                             "source and rebuild it against this wbp: " + expected.ToString() +
                             ")");
  }
  const PluginAbi found = *static_cast<const PluginAbi*>(abi_symbol);
  if (found.interface_version != expected.interface_version ||
      found.gxx_abi_version != expected.gxx_abi_version ||
      found.cxx11_string_abi != expected.cxx11_string_abi) {
    throw std::runtime_error("constraint plugin '" + library_path + "': built for " +
                             found.ToString() + ", this wbp has " + expected.ToString() +
                             "; rebuild the plugin against this wbp");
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
