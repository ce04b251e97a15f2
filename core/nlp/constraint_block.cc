#include "core/nlp/constraint_block.h"

namespace wbp {

std::string ConstraintBlock::row_name(int row) const {
  return name_ + "[" + std::to_string(row) + "]";
}

}  // namespace wbp
