// Models too large to write by hand, for the tests of issue 12 that the engines scale with the input:
// a task in a line (every state alike), as a Model and as model-file text, and a small-stack runner.
#pragma once

#include "mrsc/model/Model.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace mrsc::test {

// S0 -> S1 -> ... -> S<states> (terminal): every non-terminal state observes <x> with probability 1
// and lists <a> -> next state; with_controller adds Act(<x>, *, {}, <a>) = 1. All states alike.
Model linear_task(int states, bool with_controller = true);
std::string linear_task_yaml(int states, bool with_controller = true);

// Runs fn on a thread whose stack is `stack_bytes` (far below the usual 8 MiB), so that code which
// recurses once per state or vertex overflows it on an input that iterative code handles. Rethrows
// what fn throws.
void run_with_small_stack(const std::function<void()>& fn, std::size_t stack_bytes = 1 << 20);

}  // namespace mrsc::test
