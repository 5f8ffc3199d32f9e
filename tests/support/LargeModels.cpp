// The large generated models of tests/support/LargeModels.hpp, built directly (ModelBuilder looks
// names up by a linear search, which is quadratic here), and the small-stack thread.
#include "support/LargeModels.hpp"

#include <pthread.h>

#include <exception>
#include <stdexcept>

namespace mrsc::test {

Model linear_task(int states, bool with_controller) {
  Model m;
  m.file = "<linear task>";
  World& w = m.world;
  for (int i = 0; i <= states; ++i) {
    w.states.intern("S" + std::to_string(i));
    w.state_loc.push_back(SourceLoc{m.file, i + 1, 1});
  }
  const ObsId x = w.observations.intern("<x>");
  const ActionId a = w.actions.intern("<a>");
  w.action_specs.resize(1);
  w.O.by_state.assign(static_cast<std::size_t>(states) + 1, {});
  w.P.by_state.assign(static_cast<std::size_t>(states) + 1, {});
  for (int i = 0; i < states; ++i) {
    w.O.by_state[static_cast<std::size_t>(i)].push_back({x, Probability::one(), {}});
    ActionEffect e;
    e.action = a;
    e.outcomes.push_back(Outcome{Outcome::Kind::Task, i + 1, Probability::one(), {}});
    w.P.by_state[static_cast<std::size_t>(i)].push_back(e);
    m.task.edges.push_back(TaskEdge{i, i + 1, {}});
  }
  m.task.start = 0;
  m.task.terminals = {states};
  m.task.finalize(states + 1);
  if (with_controller) {
    Controller c;
    c.istates.intern("m0");
    ActRule r;
    r.on = x;
    r.action = a;
    c.act.push_back(r);
    m.controller = std::move(c);
  }
  return m;
}

std::string linear_task_yaml(int states, bool with_controller) {
  std::string t = "format: mrsc/1\nrobots: 1\nworld:\n  states:\n";
  for (int i = 0; i < states; ++i)
    t += "    S" + std::to_string(i) + ": {observe: {\"<x>\": 1}, act: {\"<a>\": {S" + std::to_string(i + 1) + ": 1}}}\n";
  t += "task:\n  start: S0\n  terminal: [S" + std::to_string(states) + "]\n  edges:\n";
  for (int i = 0; i < states; ++i) t += "    - [S" + std::to_string(i) + ", S" + std::to_string(i + 1) + "]\n";
  if (with_controller) t += "controller:\n  act:\n    - \"Act(<x>, *, {}, <a>) = 1\"\n";
  return t;
}

namespace {
struct Job {
  const std::function<void()>* fn;
  std::exception_ptr error;
};
void* run_job(void* p) {
  auto* job = static_cast<Job*>(p);
  try {
    (*job->fn)();
  } catch (...) {
    job->error = std::current_exception();
  }
  return nullptr;
}
}  // namespace

void run_with_small_stack(const std::function<void()>& fn, std::size_t stack_bytes) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, stack_bytes);
  Job job{&fn, nullptr};
  pthread_t thread;
  const int rc = pthread_create(&thread, &attr, run_job, &job);
  pthread_attr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start the small-stack thread");
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace mrsc::test
