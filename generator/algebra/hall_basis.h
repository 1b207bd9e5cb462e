// Philip Hall basis of the free Lie algebra on the generators, level by level.
//
// Elements are ordered by length, then by creation. [a, b] is a Hall element iff
// a < b and either b is a generator or b = [c, d] with c <= a. The number of
// elements of each length follows Witt's formula (2, 1, 2, 3, 6, 9, 18, 30 for
// two generators), so no bracket is computed that antisymmetry or the Jacobi
// identity already determines.
#pragma once
#include <string>
#include <vector>

namespace nhgen {

struct HallElement {
  int left = -1, right = -1;  // children (indices); -1 for generators
  int generator = -1;         // generator index for length-1 elements
  int depth = 1;              // length of the word
  std::string name;           // provenance, e.g. "[g1,[g1,g2]]"
};

class HallBasis {
 public:
  explicit HallBasis(std::vector<std::string> generator_names);
  // Appends every Hall element of length `depth` (all shorter ones must exist).
  void add_level(int depth);
  int max_depth() const { return max_depth_; }
  const std::vector<HallElement>& elements() const { return elements_; }
  const HallElement& operator[](size_t i) const { return elements_[i]; }
  size_t size() const { return elements_.size(); }

 private:
  std::vector<HallElement> elements_;
  int max_depth_ = 1;
};

}  // namespace nhgen
