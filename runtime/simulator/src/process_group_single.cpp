// nhgen simulator: one process (nhgen_sim/process_group.hpp), for the library without MPI.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the nhgen authors. MIT licence: free to use, copy, modify and
// distribute, provided this notice is kept; no warranty. Full text: runtime/LICENSE.
#include "nhgen_sim/process_group.hpp"

namespace nhgen {

namespace {
class SingleProcess : public ProcessGroup {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  bool all(bool ok) override { return ok; }
  void broadcast(std::vector<char>&) override {}
  std::vector<std::vector<char>> gather(const std::vector<char>& bytes) override { return {bytes}; }
  const char* kind() const override { return "one process"; }
};
}  // namespace

std::unique_ptr<ProcessGroup> make_process_group(int&, char**&) { return std::make_unique<SingleProcess>(); }

}  // namespace nhgen
