// The compiled half of the Python module `mrsc` (mrsc._mrsc): models and the runs of the facade
// (api/Facade.hpp), each result handed over as the command's --json text; python/mrsc/ wraps them.
#include "mrsc/api/Crosscheck.hpp"
#include "mrsc/api/Facade.hpp"
#include "mrsc/api/ParameterArgs.hpp"
#include "mrsc/api/Sweep.hpp"
#include "mrsc/api/Synthesize.hpp"
#include "mrsc/model/StopCondition.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>

namespace py = pybind11;

namespace {

// Ctrl-C during a run: the run's progress callback takes the GIL for a moment and asks Python whether
// a signal arrived; if so it requests the library's cooperative stop, and the call raises
// KeyboardInterrupt once the engine has stopped. The run itself holds no GIL.
struct Interrupt {
  std::atomic<bool> asked{false};

  // From the engines' progress callbacks (any thread; PyErr_CheckSignals acts on the main thread only).
  void poll() {
    if (asked) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();  // raised again, as KeyboardInterrupt, when the run is over
      asked = true;
      mrsc::StopCondition::request_stop();
    }
  }

  // After the run, with the GIL: the stop asked for is KeyboardInterrupt; the library's flag is reset
  // so that the next run starts clean.
  void raise_if_asked() {
    if (!asked) return;
    mrsc::StopCondition::reset_signals();
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
};

// A StopCondition whose progress sink polls for Ctrl-C, and optionally a time limit.
// threads= of the exact engine (building and solving a chain), as the command's --threads 0..256.
void require_chain_threads(int threads) {
  if (threads < 0 || threads > 256)
    throw mrsc::InputError("threads must be between 0 (every hardware thread) and 256, got " + std::to_string(threads));
}

std::unique_ptr<mrsc::StopCondition> stop_for(Interrupt& interrupt, std::optional<double> time_limit) {
  auto stop = std::make_unique<mrsc::StopCondition>();
  if (time_limit) stop->set_time_limit(*time_limit);
  stop->set_progress([&interrupt](const mrsc::Progress&, double) { interrupt.poll(); }, 0.1);
  return stop;
}

// Runs f without the GIL, then turns a Ctrl-C into KeyboardInterrupt.
template <class F>
auto run_released(Interrupt& interrupt, F&& f) {
  std::optional<decltype(f())> out;
  try {
    py::gil_scoped_release release;
    out.emplace(f());
  } catch (const mrsc::StoppedError&) {
    interrupt.raise_if_asked();  // our own stop: KeyboardInterrupt
    throw;                       // the time limit: mrsc.StoppedError
  }
  interrupt.raise_if_asked();
  return std::move(*out);
}

// The Monte Carlo options that simulate and crosscheck share, checked as the command checks them;
// progress reports are where a Ctrl-C is seen.
void set_trial_options(mrsc::mc::SimulationOptions& o, double confidence, const std::string& interval, std::uint64_t seed,
                       int threads, int max_rounds, Interrupt& interrupt) {
  o.confidence = confidence;
  auto method = mrsc::mc::parse_interval_method(interval);
  if (!method) throw mrsc::InputError("interval must be 'wilson' or 'clopper-pearson', got '" + interval + "'");
  o.interval = *method;
  o.seed = seed;
  o.threads = threads;
  o.max_rounds = max_rounds;
  mrsc::mc::validate(o);
  o.progress = [&interrupt](const mrsc::mc::SimulationProgress&) { interrupt.poll(); };
  o.progress_interval = 0.1;
}

}  // namespace

PYBIND11_MODULE(_mrsc, m) {
  m.doc() = "mrsc's compiled core: models and the check/analyze/simulate/crosscheck/synthesize runs of the C++ facade (docs/library.md)";

  // mrsc's typed exceptions (mrsc/model/Errors.hpp) as Python exceptions; ModelError carries file, line, column.
  static py::exception<mrsc::InputError> model_error(m, "ModelError", PyExc_ValueError);
  static py::exception<mrsc::LimitError> limit_error(m, "LimitError", PyExc_RuntimeError);
  static py::exception<mrsc::AnalysisError> analysis_error(m, "AnalysisError", PyExc_RuntimeError);
  static py::exception<mrsc::ResourceError> resource_error(m, "ResourceError", PyExc_RuntimeError);
  static py::exception<mrsc::StoppedError> stopped_error(m, "StoppedError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mrsc::InputError& e) {
      py::object err = py::handle(model_error.ptr())(e.what());  // an instance, to carry the location
      const mrsc::SourceLoc& loc = e.loc();
      err.attr("file") = loc.file.empty() ? py::object(py::none()) : py::object(py::str(loc.file));
      err.attr("line") = loc.known() ? py::object(py::int_(loc.line)) : py::object(py::none());
      err.attr("column") = loc.known() ? py::object(py::int_(loc.column)) : py::object(py::none());
      err.attr("message") = e.message();
      PyErr_SetObject(model_error.ptr(), err.ptr());
    } catch (const mrsc::LimitError& e) {
      limit_error(e.what());
    } catch (const mrsc::AnalysisError& e) {
      analysis_error(e.what());
    } catch (const mrsc::ResourceError& e) {
      resource_error(e.what());
    } catch (const mrsc::StoppedError& e) {
      stopped_error(e.what());
    }
  });

  py::class_<mrsc::LoadedModel>(m, "Model", "A model as read (mrsc.load); with_robots/with_parameter return edited copies")
      .def_property_readonly("source", [](const mrsc::LoadedModel& lm) { return lm.source; })
      .def_property_readonly("name", [](const mrsc::LoadedModel& lm) { return lm.model.name; })
      .def_property_readonly("robots", [](const mrsc::LoadedModel& lm) { return lm.model.robots; })
      .def_property_readonly("states", [](const mrsc::LoadedModel& lm) {
        std::vector<std::string> out;
        for (mrsc::StateId s = 0; s < lm.model.state_count(); ++s) out.push_back(lm.model.state_name(s));
        return out;
      })
      .def_property_readonly("has_controller", [](const mrsc::LoadedModel& lm) { return lm.model.controller.has_value(); })
      .def_property_readonly("warnings", [](const mrsc::LoadedModel& lm) {
        std::vector<std::string> out;
        for (const auto& w : lm.warnings) out.push_back(w.str());
        return out;
      })
      .def("parameters", &mrsc::parameter_names, "The names with_parameter accepts")
      .def(
          "with_robots",
          [](const mrsc::LoadedModel& lm, long long n) {
            mrsc::LoadedModel out = lm;
            mrsc::set_robots(out, n);
            return out;
          },
          py::arg("n"), "A copy with N robots instead of the file's")
      .def(
          "_with_parameter",
          [](const mrsc::LoadedModel& lm, const std::string& name, const std::string& value) {
            mrsc::LoadedModel out = lm;
            mrsc::set_parameter(out, name, value);
            return out;
          },
          py::arg("name"), py::arg("value"))
      .def(
          "_with_parameters",
          [](const mrsc::LoadedModel& lm, const std::vector<std::pair<std::string, std::string>>& values) {
            // Every command's --param NAME=VALUE (set_parameter_values): all set, then validated once.
            std::vector<mrsc::ParameterSetting> settings;
            for (const auto& [name, value] : values) settings.push_back(mrsc::parse_parameter_setting(name + "=" + value));
            mrsc::LoadedModel out = lm;
            mrsc::set_parameter_values(out, settings);
            return out;
          },
          py::arg("values"))
      .def("__repr__", [](const mrsc::LoadedModel& lm) {
        return "<mrsc.Model " + lm.source + (lm.model.name.empty() ? "" : " \"" + lm.model.name + "\"") + ", " +
               std::to_string(lm.model.robots) + " robots>";
      });

  m.def("_load_file", &mrsc::load_model, py::arg("path"), py::arg("max_input_bytes") = mrsc::kDefaultMaxInputBytes);
  m.def("_load_text", &mrsc::load_model_text, py::arg("yaml"), py::arg("name") = "<string>");
  m.def(
      "_load_construction",
      [](const std::string& layout, const std::string& controller, bool all_actions, bool noise_off,
         const std::vector<std::pair<std::string, std::string>>& noise) {
        mrsc::ConstructionOptions o;
        o.controller = controller;
        o.all_actions = all_actions;
        o.noise_off = noise_off;
        o.noise = noise;
        return mrsc::load_construction(layout, o);
      },
      py::arg("layout"), py::arg("controller"), py::arg("all_actions"), py::arg("noise_off"), py::arg("noise"));

  m.def(
      "_check",
      [](const mrsc::LoadedModel& model, std::optional<long long> robots, std::uint64_t max_states, bool no_chain,
         std::optional<double> time_limit) {
        Interrupt interrupt;
        auto stop = stop_for(interrupt, time_limit);
        mrsc::CheckRequest r;
        r.robots = robots;
        r.max_states = max_states;
        r.no_chain = no_chain;
        r.stop = stop.get();
        return run_released(interrupt, [&] { return mrsc::to_json(mrsc::check(model, r)); });
      },
      py::arg("model"), py::arg("robots"), py::arg("max_states"), py::arg("no_chain"), py::arg("time_limit"));

  m.def(
      "_analyze",
      [](const mrsc::LoadedModel& model, std::optional<long long> robots, const std::string& solver, std::uint64_t max_states,
         std::optional<long> horizon, bool explain, int paths, bool no_lumping, const std::vector<std::string>& properties,
         int threads, std::optional<double> time_limit) {
        require_chain_threads(threads);
        Interrupt interrupt;
        auto stop = stop_for(interrupt, time_limit);
        mrsc::AnalyzeRequest r;
        r.robots = robots;
        r.solver = solver;
        r.max_states = max_states;
        r.threads = threads;
        r.horizon = horizon;
        r.explain = explain;
        r.paths = paths;
        r.no_lumping = no_lumping;
        r.properties = properties;
        r.stop = stop.get();
        return run_released(interrupt, [&] { return mrsc::to_json(mrsc::analyze(model, r)); });
      },
      py::arg("model"), py::arg("robots"), py::arg("solver"), py::arg("max_states"), py::arg("horizon"), py::arg("explain"),
      py::arg("paths"), py::arg("no_lumping"), py::arg("properties"), py::arg("threads"), py::arg("time_limit"));

  m.def(
      "_sweep",
      [](const mrsc::LoadedModel& model, const std::string& param, const std::vector<long long>& robots, const std::string& solver,
         std::uint64_t max_states, int threads, bool bounds, double bound_gap, std::optional<double> time_limit) {
        require_chain_threads(threads);
        if (!(bound_gap >= 1e-12 && bound_gap <= 1)) throw mrsc::InputError("bound_gap must be between 1e-12 and 1, got " + std::to_string(bound_gap));
        Interrupt interrupt;
        auto stop = stop_for(interrupt, time_limit);
        mrsc::SweepRequest r;
        r.grid = mrsc::parse_sweep_grid(param);
        r.robots = robots;
        r.solver = solver;
        r.max_states = max_states;
        r.threads = threads;
        r.cell_bounds = bounds;
        r.bound_gap = bound_gap;
        r.stop = stop.get();
        return run_released(interrupt, [&] { return mrsc::sweep_json(mrsc::sweep(model, r)); });
      },
      py::arg("model"), py::arg("param"), py::arg("robots"), py::arg("solver"), py::arg("max_states"), py::arg("threads"),
      py::arg("bounds"), py::arg("bound_gap"), py::arg("time_limit"));

  m.def(
      "_simulate",
      [](const mrsc::LoadedModel& model, std::optional<long long> robots, std::uint64_t trials, std::optional<double> precision,
         const std::string& stop_rule, double confidence, const std::string& interval, std::uint64_t seed, int threads,
         int max_rounds, std::optional<double> time_limit) {
        Interrupt interrupt;
        auto stop = stop_for(interrupt, time_limit);
        mrsc::SimulateRequest r;
        r.robots = robots;
        mrsc::mc::SimulationOptions& o = r.options;
        o.trials = trials;
        if (precision) {
          o.precision = *precision;
          if (stop_rule == "hoeffding") o.stop = mrsc::mc::StopRule::Hoeffding;
          else if (stop_rule == "paper") o.stop = mrsc::mc::StopRule::Paper;
          else throw mrsc::InputError("stop must be 'hoeffding' or 'paper', got '" + stop_rule + "'");
        }
        set_trial_options(o, confidence, interval, seed, threads, max_rounds, interrupt);
        o.stop_condition = stop.get();
        std::string json = run_released(interrupt, [&] { return mrsc::to_json(mrsc::simulate(model, r)); });
        return json;
      },
      py::arg("model"), py::arg("robots"), py::arg("trials"), py::arg("precision"), py::arg("stop"), py::arg("confidence"),
      py::arg("interval"), py::arg("seed"), py::arg("threads"), py::arg("max_rounds"), py::arg("time_limit"));

  m.def(
      "_crosscheck",
      [](const mrsc::LoadedModel& model, std::optional<long long> robots, const std::string& solver, std::uint64_t max_states,
         bool no_lumping, std::uint64_t trials, double confidence, const std::string& interval, std::uint64_t seed, int threads,
         int max_rounds, std::optional<double> time_limit) {
        Interrupt interrupt;
        auto stop = stop_for(interrupt, time_limit);
        mrsc::CrosscheckRequest r;
        r.robots = robots;
        r.solver = solver;
        r.max_states = max_states;
        r.no_lumping = no_lumping;
        mrsc::mc::SimulationOptions& o = r.simulation;
        o.trials = trials;
        set_trial_options(o, confidence, interval, seed, threads, max_rounds, interrupt);
        r.stop = stop.get();
        return run_released(interrupt, [&] { return mrsc::to_json(mrsc::crosscheck(model, r)); });
      },
      py::arg("model"), py::arg("robots"), py::arg("solver"), py::arg("max_states"), py::arg("no_lumping"), py::arg("trials"),
      py::arg("confidence"), py::arg("interval"), py::arg("seed"), py::arg("threads"), py::arg("max_rounds"), py::arg("time_limit"));

  m.def(
      "_synthesize",
      [](const mrsc::LoadedModel& model, const std::string& method, std::optional<long long> robots, const std::string& evaluator,
         std::uint64_t trials, std::uint64_t seed, std::uint64_t max_states, int threads, std::optional<double> noise_floor,
         const std::string& optimizer, const std::string& objective, std::optional<long> horizon, int digits, int population,
         int generations, std::optional<double> time_limit) {
        namespace synth = mrsc::synth;
        synth::SynthOptions o;
        const auto kind = synth::parse_method(method);
        if (!kind)
          throw mrsc::InputError("method must be one of dact-nois-nocomm, dact-is-nocomm, dact-nois-comm, pact-nois-nocomm, got '" + method + "'");
        o.method = *kind;
        if (evaluator == "exact") o.evaluator.kind = synth::EvaluatorKind::Exact;
        else if (evaluator == "mc") o.evaluator.kind = synth::EvaluatorKind::MonteCarlo;
        else throw mrsc::InputError("evaluator must be 'exact' or 'mc', got '" + evaluator + "'");
        o.evaluator.trials = trials;
        o.evaluator.seed = seed;
        o.evaluator.max_states = max_states;
        o.evaluator.threads = threads;
        o.noise_floor = noise_floor;
        if (optimizer == "ga") o.optimizer = synth::Optimizer::Genetic;
        else if (optimizer == "gradient") o.optimizer = synth::Optimizer::Gradient;
        else throw mrsc::InputError("optimizer must be 'ga' or 'gradient', got '" + optimizer + "'");
        if (objective == "success") o.objective.kind = synth::Objective::Kind::Success;
        else if (objective == "within") o.objective.kind = synth::Objective::Kind::Within;
        else throw mrsc::InputError("objective must be 'success' or 'within', got '" + objective + "'");
        if (o.objective.kind == synth::Objective::Kind::Within) {
          if (!horizon) throw mrsc::InputError("objective 'within' needs horizon");
          o.objective.horizon = *horizon;
        } else if (horizon) {
          throw mrsc::InputError("horizon applies to objective 'within' only");
        }
        o.digits = digits;
        o.genetic.population = population;
        o.genetic.generations = generations;
        o.seed = seed;
        Interrupt interrupt;
        auto stop = stop_for(interrupt, time_limit);
        mrsc::SynthesizeRequest r;
        r.robots = robots;
        r.method = method;
        r.options = o;
        r.command = "mrsc.synthesize(" + model.source + ", method=" + method + ")";
        r.stop = stop.get();
        mrsc::SynthesizeReport rep = run_released(interrupt, [&] { return mrsc::synthesize(model, r); });
        // The synthesized model as a Model too, read from the file text (the file keeps the input's robots).
        mrsc::LoadedModel result = mrsc::load_model_text(rep.file_text, "<synthesized from " + model.source + ">");
        return py::make_tuple(mrsc::to_json(rep), result, rep.file_text);
      },
      py::arg("model"), py::arg("method"), py::arg("robots"), py::arg("evaluator"), py::arg("trials"), py::arg("seed"),
      py::arg("max_states"), py::arg("threads"), py::arg("noise_floor"), py::arg("optimizer"), py::arg("objective"),
      py::arg("horizon"), py::arg("digits"), py::arg("population"), py::arg("generations"), py::arg("time_limit"));

  m.attr("DEFAULT_TRIALS") = mrsc::mc::kDefaultTrials;
  m.attr("DEFAULT_SEED") = mrsc::mc::kDefaultSeed;
  m.attr("DEFAULT_MAX_ROUNDS") = mrsc::mc::kDefaultMaxRounds;
}
