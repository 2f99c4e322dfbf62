// Quotient solutions on real states (see symmetric.hpp).
#include "synth/symmetric.hpp"

#include <algorithm>

namespace quasar::synth {
namespace {

class SymmetricSolution final : public Solution {
 public:
  SymmetricSolution(std::unique_ptr<Solution> inner, std::shared_ptr<const game::Symmetry> sym)
      : inner_(std::move(inner)), sym_(std::move(sym)) {}
  Objective objective() const override { return inner_->objective(); }
  dd::Value initial_value() const override { return inner_->initial_value(); }
  std::uint32_t iterations() const override { return inner_->iterations(); }
  dd::Value value(std::span<const std::uint32_t> state, std::uint32_t z) const override {
    if (state.size() != sym_->num_vars()) return inner_->value(state, z);
    std::vector<std::uint32_t> rep(state.begin(), state.end());
    game::Symmetry::Scratch scratch;  // per call: a Solution is read from any thread
    sym_->canonicalize(rep, scratch);
    return inner_->value(rep, z);
  }
  std::vector<std::uint32_t> optimal_ops(std::span<const std::uint32_t> state,
                                         std::uint32_t z) const override {
    if (state.size() != sym_->num_vars()) return inner_->optimal_ops(state, z);
    std::vector<std::uint32_t> rep(state.begin(), state.end()), swaps;
    game::Symmetry::Scratch scratch;
    sym_->canonicalize(rep, scratch, &swaps);
    std::vector<std::uint32_t> ops = inner_->optimal_ops(rep, z);
    for (std::uint32_t& op : ops) op = sym_->op_back(op, swaps);
    std::sort(ops.begin(), ops.end());  // the contract: ascending
    return ops;
  }
  EngineStats engine_stats() const override { return inner_->engine_stats(); }

 private:
  std::unique_ptr<Solution> inner_;
  std::shared_ptr<const game::Symmetry> sym_;
};

}  // namespace

std::unique_ptr<Solution> symmetric_solution(std::unique_ptr<Solution> quotient,
                                             std::shared_ptr<const game::Symmetry> symmetry) {
  return std::make_unique<SymmetricSolution>(std::move(quotient), std::move(symmetry));
}

}  // namespace quasar::synth
