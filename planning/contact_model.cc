#include "planning/contact_model.h"

namespace wbp {

std::string ToString(ContactModel::Kind kind) {
  switch (kind) {
    case ContactModel::Kind::kPoint:
      return "point";
    case ContactModel::Kind::kSurface:
      return "surface";
    case ContactModel::Kind::kGrasp:
      return "grasp";
  }
  return "?";
}

std::string ToString(ContactSurface::Type type) {
  return type == ContactSurface::Type::kPlane ? "plane" : "bar";
}

std::string ToString(FrictionCone::Type type) {
  return type == FrictionCone::Type::kExact ? "exact" : "linear";
}

}  // namespace wbp
