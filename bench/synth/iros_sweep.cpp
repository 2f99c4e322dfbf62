// iros_sweep — min-max min budgets of every IROS'23 instance (varying_boxes, varying_locs;
// REFERENCE-SEMANTICS.md §8.3: f = 3, formulas from the reference's config) with every engine,
// each run in its own child process so that its peak memory (ru_maxrss) is its own. Times
// are CPU seconds of the child process and include the whole pipeline from the PDDL files:
// translation, game construction (explicit exploration + product, or the symbolic encoding +
// reachability) and solving.
//
// Usage: iros_sweep [--shared DIR] [--domains DIR] [--timeout S] [--only SUBSTRING]
//                   [--engine SUBSTRING] [--relations framed|full|both]
//                   [--human-parts automatic|split|merged]
//                   [--state-order automatic|by-variable|interleaved]
// Prints a Markdown table (docs/benchmarks.md) to stdout: per engine CPU s / peak RSS MiB,
// and for the symbolic engines the kernel's peak live nodes (thousands). --relations picks
// the symbolic engines' relation form (game::RelationForm; "both" runs each twice).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "game/compact_game.hpp"
#include "game/explicit_game.hpp"
#include "game/load.hpp"
#include "ltlf/translate.hpp"
#include "synth/compact.hpp"
#include "synth/registry.hpp"

namespace {

using namespace quasar;

struct Instance {
  std::string name;  // e.g. varying_boxes/p00
  std::string formula;
};

/// A registry row (synth/registry.hpp) with the symbolic engine's performance knobs.
struct Engine {
  std::string name;
  const char* row;  ///< synth::SolverRow::name
  synth::TrMode tr = synth::TrMode::monolithic;
  game::RelationForm form = game::RelationForm::framed;
  game::HumanParts human_parts = game::HumanParts::automatic;
  settings::StateOrder order = settings::StateOrder::automatic;
  const synth::SolverRow& solver() const {
    for (const auto& r : synth::solver_rows())
      if (std::strcmp(r.name, row) == 0) return r;
    std::fprintf(stderr, "iros_sweep: no solver row %s\n", row);
    std::exit(2);
  }
  bool symbolic() const { return solver().engine == synth::Engine::symbolic; }
};

struct Result {  // written by the child through a pipe
  double seconds = 0;
  long long value = -1;  // -1 = inf
  unsigned iterations = 0;
  unsigned long long states = 0;
  unsigned long long bool_vars = 0;
  unsigned long long peak_nodes = 0;
  int status = 0;  // 0 ok, 1 timeout, 2 error
};

Result run(const std::string& shared, const std::string& domains, const Instance& inst,
           const Engine& e, double timeout) {
  using Clock = std::chrono::steady_clock;
  Result r;
  const auto t0 = Clock::now();
  const Deadline deadline = Deadline::after_seconds(timeout);
  try {
    game::LoadOptions lo;
    lo.weight = 3;
    const game::Arena arena = game::load_arena(
        domains + "/franka-hri.pddl", shared + "/reference/pddl/iros23/" + inst.name + ".pddl", lo);
    dd::Manager mgr;
    const ltlf::Dfa dfa = ltlf::translate(inst.formula, mgr);
    const game::DfaView view = game::dfa_view(dfa, arena.task, game::reference_aliases(arena.task));
    const synth::SolverRow& row = e.solver();
    synth::SolverRequest q;
    q.objective = synth::Objective::minmax;
    q.engine = row.engine;
    q.algorithm = row.algorithm;
    q.store = row.store;
    q.domain = synth::ProductDomain::reachable;  // every engine here: the reachable product
    const synth::SolverChoice choice = synth::choose_solver(q);
    synth::SolveSettings ss;
    ss.tr = e.tr;
    ss.relations = e.form;
    ss.human_parts = e.human_parts;
    ss.order = e.order;
    ss.deadline = deadline;
    std::shared_ptr<game::ExplicitGame> g;
    if (row.needs_game) {
      game::ExploreOptions xo;
      xo.deadline = deadline;
      g = std::make_shared<game::ExplicitGame>(game::explore(arena, xo));
    }
    const synth::SolveOutput out = synth::solve(choice, {arena, dfa, view, g}, ss);
    const synth::Solution& sol = *out.solution;
    r.value = sol.initial_value() == dd::kInf ? -1 : sol.initial_value();
    r.iterations = sol.iterations();
    const synth::EngineStats st = sol.engine_stats();
    if (out.product)
      r.states = out.product->graph.num_states();
    else if (const auto* c = dynamic_cast<const synth::CompactSolution*>(&sol))
      r.states = c->num_product_states();
    else
      r.states = st.product_states.value_or(0);
    r.bool_vars = st.bool_vars.value_or(0);
    r.peak_nodes = st.peak_nodes.value_or(0);
    if (e.symbolic() && std::getenv("IROS_SWEEP_VERBOSE")) {
      std::fprintf(stderr, "  [%s %s]", inst.name.c_str(), e.name.c_str());
      for (const auto& [k, v] : st.to_map())
        std::fprintf(stderr, " %s=%llu", k.c_str(), (unsigned long long)v);
      std::fprintf(stderr, "\n");
    }
  } catch (const Error& err) {
    r.status = err.kind() == ErrorKind::time_limit ? 1 : 2;
    if (r.status == 2)
      std::fprintf(stderr, "%s %s: %s\n", inst.name.c_str(), e.name.c_str(), err.what());
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

/// Runs in a child; returns the result and the child's peak RSS in MiB.
std::pair<Result, double> run_isolated(const std::string& shared, const std::string& domains,
                                       const Instance& inst, const Engine& e, double timeout) {
  int fd[2];
  if (pipe(fd) != 0) return {Result{0, -1, 0, 0, 0, 0, 2}, 0};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Result r = run(shared, domains, inst, e, timeout);
    const ssize_t w = write(fd[1], &r, sizeof r);
    _exit(w == ssize_t(sizeof r) ? 0 : 1);
  }
  close(fd[1]);
  Result r;
  r.status = 2;
  if (read(fd[0], &r, sizeof r) != ssize_t(sizeof r)) r.status = 2;
  close(fd[0]);
  int wstatus = 0;
  struct rusage ru {};
  wait4(pid, &wstatus, 0, &ru);
  // CPU time (user + system) of the child: wall time is meaningless on a shared machine.
  r.seconds = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
              1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return {r, double(ru.ru_maxrss) / 1024.0};
}

}  // namespace

int main(int argc, char** argv) {
  std::string shared = QUASAR_SHARED_DIR_BENCH;
  std::string domains = QUASAR_DOMAINS_DIR_BENCH;
  std::string only, engine_filter, relations = "framed";
  game::HumanParts human_parts = game::HumanParts::automatic;
  settings::StateOrder order = settings::StateOrder::automatic;
  double timeout = 60;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--shared")
      shared = argv[i + 1];
    else if (a == "--domains")
      domains = argv[i + 1];
    else if (a == "--timeout")
      timeout = std::stod(argv[i + 1]);
    else if (a == "--only")
      only = argv[i + 1];
    else if (a == "--engine")
      engine_filter = argv[i + 1];
    else if (a == "--relations")
      relations = argv[i + 1];
    else if (a == "--human-parts")
      human_parts = std::string(argv[i + 1]) == "split"    ? game::HumanParts::split
                    : std::string(argv[i + 1]) == "merged" ? game::HumanParts::merged
                                                           : game::HumanParts::automatic;
    else if (a == "--state-order")
      order = settings::parse<settings::StateOrder>(argv[i + 1]);
  }
  if (relations != "framed" && relations != "full" && relations != "both") {
    std::cerr << "--relations: framed, full or both\n";
    return 2;
  }
  std::vector<Instance> instances = {
      {"varying_boxes/p00", "F(p01)"},
      {"varying_boxes/p01", "F(p01 & p22)"},
      {"varying_boxes/p02", "F(p01 & p22)"},
      {"varying_boxes/p03", "F(p01 & p22 & p43)"},
      {"varying_boxes/p04", "F(p01 & p22 & p43)"},
  };
  for (int i = 0; i <= 9; ++i)
    instances.push_back({"varying_locs/p0" + std::to_string(i), "F(p01 & p22)"});
  const std::vector<Engine> base_engines = {
      {"explicit VI", "explicit-vi"},
      {"explicit Dijkstra", "explicit-dijkstra"},
      {"explicit compact VI", "explicit-compact"},
      {"sym mono VI", "symbolic-vi", synth::TrMode::monolithic},
      {"sym part VI", "symbolic-vi", synth::TrMode::partitioned},
      {"sym mono layered", "symbolic-cost-layered", synth::TrMode::monolithic},
      {"sym part layered", "symbolic-cost-layered", synth::TrMode::partitioned},
  };
  std::vector<Engine> engines;
  for (const auto& e : base_engines) {
    if (!e.symbolic()) {
      engines.push_back(e);
      continue;
    }
    if (relations != "full") {
      engines.push_back(e);
      engines.back().human_parts = human_parts;
      engines.back().order = order;
    }
    if (relations != "framed") {
      Engine f = e;
      f.form = game::RelationForm::full;
      f.order = order;
      f.name += " (full rel.)";
      engines.push_back(f);
    }
  }
  std::cout << "| instance | product states | min budget | VI iterations | bool vars |";
  for (const auto& e : engines)
    std::cout << " " << e.name << (e.symbolic() ? " s / MiB / k nodes |" : " s / MiB |");
  std::cout << "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < engines.size(); ++i) std::cout << "---|";
  std::cout << "\n";
  for (const auto& inst : instances) {
    if (!only.empty() && inst.name.find(only) == std::string::npos) continue;
    std::vector<std::pair<Result, double>> rs;
    for (const auto& e : engines) {
      if (!engine_filter.empty() && e.name.find(engine_filter) == std::string::npos) {
        rs.push_back({Result{0, -1, 0, 0, 0, 0, 3}, 0});
        continue;
      }
      rs.push_back(run_isolated(shared, domains, inst, e, timeout));
      std::cerr << inst.name << " " << e.name << ": " << rs.back().first.seconds << " s\n";
    }
    // Sizes and the value from the first engine that finished; VI count from explicit VI.
    const Result* ok = nullptr;
    for (const auto& [r, m] : rs)
      if (r.status == 0 && !ok) ok = &r;
    unsigned long long bool_vars = 0;
    long long value = -2;
    bool agree = true;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const Result& r = rs[i].first;
      if (r.status != 0) continue;
      if (engines[i].symbolic()) bool_vars = r.bool_vars;
      if (value == -2)
        value = r.value;
      else if (value != r.value)
        agree = false;
    }
    std::cout << "| " << inst.name << " | " << (ok ? std::to_string(ok->states) : "?") << " | "
              << (value == -2   ? "?"
                  : value == -1 ? "∞"
                                : std::to_string(value))
              << (agree ? "" : " (DISAGREE)") << " | "
              << (rs[0].first.status == 0 ? std::to_string(rs[0].first.iterations) : "?") << " | "
              << bool_vars << " |";
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const auto& [r, mib] = rs[i];
      char buf[96];
      if (r.status == 1)
        std::snprintf(buf, sizeof buf, " >%.0f s |", timeout);
      else if (r.status == 2)
        std::snprintf(buf, sizeof buf, " error |");
      else if (r.status == 3)
        std::snprintf(buf, sizeof buf, " – |");
      else if (engines[i].symbolic())
        std::snprintf(buf, sizeof buf, " %.3f / %.0f / %.0f |", r.seconds, mib,
                      double(r.peak_nodes) / 1000.0);
      else
        std::snprintf(buf, sizeof buf, " %.3f / %.0f |", r.seconds, mib);
      std::cout << buf;
    }
    std::cout << "\n" << std::flush;
  }
  return 0;
}
