// quasar::io world generator — random franka-hri worlds beyond the paper's sizes.
//
// A world has R robot-region locations l0..l{R-1} (box_loc), H human-region locations
// l{R}..l{R+H-1} (hbox_loc) and N boxes b0..b{N-1} on distinct locations, the robot ready
// at `else`. Placement is drawn from the seed: ceil(N/2) boxes (at least one, at most H)
// start in the human region, the rest anywhere free. Task kinds:
//   goals  every box at its own goal location (distinct, never its start; in the robot
//          region when R ≥ N, since the human can always move a box off a goal in its
//          region): F(g0 & g1 & …) with gi = on(bi, goal_i)
//   word   two alternative layouts, as ARIA LAB's two words: F((a0 & a1 & …) | (c0 & …)),
//          the second layout a different draw of goal locations
// With task_boxes = K < N only b0..b{K-1} appear in the task (and the :goal); the
// placement and goal draws are those of the full world, so K = N is the default output.
// The scenario names its atoms by aliases (no pij naming, which is ambiguous beyond ten
// locations), uses the default franka-hri domain, weight 3, the given objective and
// human bound.
// Output is a function of the options only (own PRNG, no std::distribution).
#pragma once

#include <cstdint>
#include <string>

namespace quasar::io {

struct GenerateOptions {
  std::uint32_t boxes = 0;
  std::uint32_t robot_locations = 0;
  std::uint32_t human_locations = 0;
  std::uint64_t seed = 0;
  std::string task_kind = "goals";  ///< goals | word
  std::string objective = "minmax";
  /// The scenario's human_bound: an unbounded adversarial human can keep any box in its
  /// region out of the robot's reach (it moves the box the robot heads for), so a world
  /// with boxes there is won only against a bounded human.
  std::uint32_t human_bound = 2;
  /// Boxes the task names: b0..b{K-1} (0 = every box, the default). The other boxes only
  /// occupy places (and, being interchangeable, are what symmetry reduction folds).
  std::uint32_t task_boxes = 0;
};

struct GeneratedWorld {
  std::string problem_pddl;
  std::string scenario_json;
};

/// Throws Error(usage) naming the option for impossible sizes (no box; not at least one
/// location more than boxes, so that a box can move; more than 4096 locations or boxes),
/// an unknown task kind or objective, or task_boxes above boxes.
GeneratedWorld generate_world(const GenerateOptions& options);

/// Writes dir/problem.pddl and dir/scenario.json, creating dir if needed. Each file is
/// written atomically (temporary file + rename); Error(io) names the path and the reason.
void write_world(const GeneratedWorld& world, const std::string& dir);

}  // namespace quasar::io
