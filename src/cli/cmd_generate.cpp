// `quasar generate` — write a random franka-hri world (problem + scenario) from a seed.
// All the work is in io::generate_world.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "common/error.hpp"
#include "io/generate.hpp"

namespace quasar::cli {

Command register_generate(CLI::App& root) {
  auto o = std::make_shared<io::GenerateOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* app = root.add_subcommand(
      "generate",
      "Write DIR/problem.pddl and DIR/scenario.json: a random franka-hri world (boxes placed "
      "from the seed, some in the human region) whose task moves every box to its own goal");
  app->add_option("--boxes", o->boxes, "Number of boxes (≥ 1)")->required();
  app->add_option("--robot-locations", o->robot_locations, "Locations only the robot reaches")
      ->required();
  app->add_option("--human-locations", o->human_locations,
                  "Locations in the human's region (the human moves boxes among them)")
      ->required();
  app->add_option("--seed", o->seed, "Seed of the placement (same seed: same files)")->required();
  app->add_option("--out", *out, "Output directory (created if needed)")->required();
  app->add_option("--task-kind", o->task_kind,
                  "goals: every box at its own goal (default); word: one of two goal layouts, "
                  "as ARIA LAB's two words");
  app->add_option("--human-bound", o->human_bound,
                  "Human interventions per play (default 2; an unbounded human can keep every "
                  "box in its region away from the robot)");
  app->add_option("--task-boxes", o->task_boxes,
                  "Boxes the task names: b0..b{K-1} (default: every box); the others only "
                  "take up places")
      ->check(CLI::Range(1u, 4096u));
  app->add_option("--objective", o->objective,
                  "Scenario objective: minmax (default) | coop | qual");
  return Command{app, [o, out] {
                   io::write_world(io::generate_world(*o), *out);
                   std::cout << "wrote " << *out << "/problem.pddl and " << *out
                             << "/scenario.json\n";
                   return 0;
                 }};
}

}  // namespace quasar::cli
