// A shared library that does not export wbp_register_constraints (for the plugin error test).
extern "C" __attribute__((visibility("default"))) int wbp_not_a_registration_function() {
  return 42;
}
