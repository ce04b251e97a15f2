// A plugin library whose ABI record names another plugin interface version (as a plugin
// built against another wbp would): LoadPlugin must refuse it, naming both versions.
#include "constraints/constraint_registry.h"

extern "C" __attribute__((visibility("default"))) const wbp::PluginAbi wbp_plugin_abi = {
    wbp::kPluginInterfaceVersion + 1, wbp::PluginAbi::Current().gxx_abi_version,
    wbp::PluginAbi::Current().cxx11_string_abi};

extern "C" __attribute__((visibility("default"))) void wbp_register_constraints(
    wbp::ConstraintRegistry&) {}
