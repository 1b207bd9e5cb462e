#include "algebra/hall_basis.h"

#include "algebra/internal_error.h"

namespace nhgen {

HallBasis::HallBasis(std::vector<std::string> generator_names) {
  for (size_t i = 0; i < generator_names.size(); ++i) {
    HallElement e;
    e.generator = static_cast<int>(i);
    e.name = generator_names[i];
    elements_.push_back(e);
  }
}

void HallBasis::add_level(int depth) {
  NHGEN_ASSERT(depth == max_depth_ + 1, "Hall levels must be added in order");
  const int count = static_cast<int>(elements_.size());
  std::vector<HallElement> level;
  for (int a = 0; a < count; ++a) {
    for (int b = a + 1; b < count; ++b) {
      const HallElement& A = elements_[a];
      const HallElement& B = elements_[b];
      if (A.depth + B.depth != depth) continue;
      if (B.generator < 0 && B.left > a) continue;
      HallElement e;
      e.left = a;
      e.right = b;
      e.depth = depth;
      e.name = "[" + A.name + "," + B.name + "]";
      level.push_back(e);
    }
  }
  elements_.insert(elements_.end(), level.begin(), level.end());
  max_depth_ = depth;
}

}  // namespace nhgen
