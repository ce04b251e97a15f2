// A plugin library that registers types but exports no ABI record (built against an older
// wbp): LoadPlugin must refuse it before calling anything in it.
#include "constraints/constraint_registry.h"

extern "C" __attribute__((visibility("default"))) void wbp_register_constraints(
    wbp::ConstraintRegistry&) {}
