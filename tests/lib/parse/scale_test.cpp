// Issue 12, defect 1: no recursion on the input's size. A task of many thousand states in a line is
// validated, and a cycle through all of them found, on a thread with a 1 MiB stack (recursion per
// state overflowed the 8 MiB main stack at 40 000 states).
#include "mrsc/model/Errors.hpp"
#include "mrsc/parse/ModelReader.hpp"
#include "mrsc/parse/ModelValidate.hpp"
#include "support/LargeModels.hpp"

#include <catch2/catch.hpp>

using namespace mrsc;

TEST_CASE("a task of 20 000 states in a line is validated on a small stack", "[reader][scale]") {
  Model m = test::linear_task(20000);
  std::vector<Diagnostic> warnings;
  CHECK_NOTHROW(test::run_with_small_stack([&] { validate_model(m, warnings); }));
  CHECK(warnings.empty());
}

TEST_CASE("the model file of a 10 000-state task is read on a small stack", "[reader][scale]") {
  const std::string text = test::linear_task_yaml(10000);
  ReadResult r;
  test::run_with_small_stack([&] { r = read_model_string(text, "line.yaml"); }, 512 << 10);
  CHECK(r.model.state_count() == 10001);
  CHECK(r.model.task.edges.size() == 10000);
}

TEST_CASE("a cycle through 20 000 states is found on a small stack and named in one line", "[reader][scale]") {
  Model m = test::linear_task(20000);
  m.task.edges.push_back(TaskEdge{19999, 0, SourceLoc{"line.yaml", 7, 5}});
  m.task.finalize(m.state_count());
  std::vector<Diagnostic> warnings;
  std::string message;
  test::run_with_small_stack([&] {
    try {
      validate_model(m, warnings);
    } catch (const InputError& e) {
      message = e.what();
    }
  });
  CHECK_THAT(message, Catch::StartsWith("line.yaml:7:5: error: the task graph has a cycle: S0 -> S1 -> "));
  CHECK_THAT(message, Catch::Contains("... (19980 more) -> S19990"));
  CHECK_THAT(message, Catch::Contains("S19999 -> S0 (the task must be a DAG"));
  CHECK(message.size() < 400);
}
