// A plugin library with a valid ABI record but no wbp_register_constraints (for the plugin
// error test).
#include "constraints/constraint_registry.h"

WBP_DEFINE_PLUGIN_ABI();

extern "C" __attribute__((visibility("default"))) int wbp_not_a_registration_function() {
  return 42;
}
