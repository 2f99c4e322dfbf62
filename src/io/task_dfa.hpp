// quasar::io task automaton — a scenario's task as the DFA every subcommand solves or builds
// a product with: syntax errors named <task>, the scenario's LTLf backend and empty-trace
// choice, and atoms that are constants in this world fixed (and reported).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/limits.hpp"
#include "dd/dd.hpp"
#include "game/arena.hpp"
#include "io/scenario.hpp"
#include "ltlf/dfa.hpp"

namespace quasar::io {

/// The task's DFA in `manager`; `constants` receives each well-formed atom with a constant
/// value in this world (false: no reachable state has it; true: a static atom), fixed in
/// the DFA. Throws Error(input) for a syntax error (named <task>) or an unknown atom.
ltlf::Dfa task_dfa(const Scenario& sc, const game::Arena& arena, dd::Manager& manager,
                   const Deadline& deadline, std::vector<std::pair<std::string, bool>>& constants);

/// "the atom 'X' can never hold (no reachable state has it); it is read as false", and the
/// static-fact variant: the note every subcommand prints for a constant atom.
std::string constant_atom_note(const std::string& atom, bool value);

}  // namespace quasar::io
