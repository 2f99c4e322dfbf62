// The pipeline's symmetry reduction (see symmetry_run.hpp).
#include "io/symmetry_run.hpp"

#include <chrono>
#include <cstring>
#include <string>
#include <unordered_set>

#include "io/pipeline.hpp"
#include "synth/symmetric.hpp"

namespace quasar::io {
namespace {

bool applies(const RunResult& r) {
  const synth::Objective o = r.scenario.objective;
  return r.solver && r.solver->engine == synth::Engine::explicit_state &&
         (o == synth::Objective::minmax || o == synth::Objective::coop ||
          o == synth::Objective::qual);
}

}  // namespace

std::shared_ptr<const game::Symmetry> prepare_symmetry(RunResult& r, const RunOptions& opt) {
  if (opt.symmetry == game::SymmetryMode::off) return nullptr;
  SymmetryInfo info;
  info.mode = opt.symmetry;
  if (!applies(r)) {
    if (opt.symmetry == game::SymmetryMode::on)
      r.notes.push_back(
          "--symmetry on applies to the explicit engine's minmax, coop and qual objectives; "
          "solved without it");
    r.symmetry = std::move(info);
    return nullptr;
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto sym = std::make_shared<const game::Symmetry>(
      game::find_symmetry(r.arena, r.dfa_view.props, opt.deadline));
  info.detect_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.times.emplace_back("symmetry", info.detect_seconds);
  info.orbits = sym->class_names();
  if (!sym->trivial()) info.symmetry = sym;
  r.symmetry = std::move(info);
  return r.symmetry->symmetry;
}

bool finish_symmetry(RunResult& r) {
  SymmetryInfo& info = *r.symmetry;
  const auto stats = r.solution->engine_stats();
  info.states_after = info.quotient ? info.quotient->graph.num_states()
                      : r.compact   ? r.compact->num_reachable
                                    : stats.reachable_states.value_or(0);
  info.product_states_after = stats.product_states.value_or(0);
  if (r.game) {
    // Every reachable real state's representative must be a quotient state, or the
    // solution could not be read on it.
    info.states_before = r.game->graph.num_states();
    const std::uint32_t nv = r.game->num_vars;
    auto text = [nv](const std::uint32_t* v) {
      std::u32string t(nv, U'\0');
      std::memcpy(t.data(), v, std::size_t(nv) * sizeof(std::uint32_t));
      return t;
    };
    std::unordered_set<std::u32string> quotient;
    if (info.quotient)
      for (std::uint32_t s = 0; s < info.quotient->graph.num_states(); ++s)
        quotient.insert(text(info.quotient->state_values.data() + std::size_t(s) * nv));
    game::Symmetry::Scratch scratch;
    std::vector<std::uint32_t> rep(nv);
    for (std::uint32_t s = 0; s < r.game->graph.num_states(); ++s) {
      const std::uint32_t* v = r.game->state_values.data() + std::size_t(s) * nv;
      rep.assign(v, v + nv);
      info.symmetry->canonicalize(rep, scratch);
      bool found = false;
      if (r.compact) {
        const std::uint32_t id = r.compact->find(rep);
        found = id != game::CompactGame::kNone && r.compact->reachable[id];
      } else {
        found = quotient.count(text(rep.data())) > 0;
      }
      if (!found) return false;
    }
  }
  r.solution = synth::symmetric_solution(std::move(r.solution), info.symmetry);
  return true;
}

nlohmann::json symmetry_json(const SymmetryInfo& s) {
  nlohmann::json j;
  j["mode"] = game::symmetry_mode_name(s.mode);
  j["reduced"] = s.symmetry != nullptr;
  j["orbits"] = s.orbits;
  j["states_before"] = s.states_before ? nlohmann::json(*s.states_before) : nlohmann::json(nullptr);
  j["states_after"] = s.symmetry ? nlohmann::json(s.states_after) : nlohmann::json(nullptr);
  j["product_states_after"] =
      s.symmetry ? nlohmann::json(s.product_states_after) : nlohmann::json(nullptr);
  j["detect_s"] = s.detect_seconds;
  return j;
}

}  // namespace quasar::io
