// `mrsc construction LAYOUT`: the construction front end (Section 5.1, docs/construction.md). Turns a
// brick layout into an mrsc/1 model, or with --show prints every state's grid and observation sites
// (and with --svg FILE also draws them, lib/construction/ShowSvg.hpp).
#include "Commands.hpp"
#include "Output.hpp"
#include "RunControl.hpp"

#include "mrsc/construction/ModelFile.hpp"
#include "mrsc/construction/Show.hpp"
#include "mrsc/construction/ShowSvg.hpp"
#include "mrsc/model/Errors.hpp"
#include "mrsc/model/Files.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace mrsc::cli {
namespace {

struct ConstructionArgs {
  std::string layout;
  std::string output;
  std::string controller;
  std::string svg;  // --svg FILE, with --show
  bool all_actions = false;
  bool no_noise = false;
  bool show = false;
  bool json = false;
  bool quiet = false;
  std::shared_ptr<RunArgs> run = std::make_shared<RunArgs>();
};

// {"states": {"S1": {"sites": ["<FLUSH B R>", "<FLUSH R B>"]}, ...}}: each site's true observation.
nlohmann::ordered_json sites_json(const construction::Layout& layout) {
  nlohmann::ordered_json states = nlohmann::ordered_json::object();
  for (const auto& s : layout.states) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& site : construction::sites(s.grid)) list.push_back(site.observation.name());
    states[s.name] = {{"sites", list}};
  }
  return {{"states", states}};
}

int run_construction(const ConstructionArgs& a) {
  const std::uint64_t max_bytes = max_input_bytes(*a.run);
  const construction::Layout layout = construction::read_layout_file(a.layout, max_bytes);
  if (a.show) {
    // The picture is written (whole, or not at all: OutputFile) before anything is printed, so a
    // path that cannot be written is exit 2 with nothing on stdout.
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    if (!a.svg.empty()) {
      OutputFile out(a.svg);
      out.write(construction::show_svg(layout));
      files.push_back(written_file<nlohmann::ordered_json>(out.path(), "svg", out.commit()));
    }
    if (a.json) {
      nlohmann::ordered_json j = sites_json(layout);
      if (!files.empty()) j["files"] = files;
      std::cout << json_text(j) << "\n";
    } else {
      std::cout << construction::show_text(layout);
      if (!a.svg.empty())
        std::cout << "\nwrote " << a.svg << " (the grids and sites of " << layout.states.size() << " states)\n";
    }
    return 0;
  }
  construction::BuildOptions options;
  options.all_actions = a.all_actions;
  options.noise_off = a.no_noise;
  std::optional<construction::ControllerText> controller;
  if (!a.controller.empty()) controller = construction::read_controller_file(a.controller, max_bytes);
  const std::string name = std::filesystem::path(a.layout).filename().string();
  const construction::ModelFile file = construction::model_file(layout, options, name, controller);
  if (!a.quiet)
    for (const auto& w : file.warnings) std::cerr << w.str() << "\n";
  if (a.output.empty() || a.output == "-") {
    std::cout << file.text;
    return 0;
  }
  OutputFile out(a.output);
  out.write(file.text);
  out.commit();
  return 0;
}

}  // namespace

void register_construction(CLI::App& app, Runner& run) {
  auto a = std::make_shared<ConstructionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "construction", "Turn a construction layout (brick configurations, docs/construction.md) into an mrsc/1 model");
  cmd->add_option("layout", a->layout, "Layout file (format: mrsc-construction/1)")->required();
  auto* output = cmd->add_option("-o,--output", a->output, "Write the model here instead of to standard output");
  auto* controller = cmd->add_option("--controller", a->controller,
                                     "Attach the `controller:` section of this YAML file (e.g. a transcribed table)");
  auto* all = cmd->add_flag("--all-actions", a->all_actions,
                            "List every placement a controller could make on a perceivable pair, not only the edges' actions");
  auto* no_noise = cmd->add_flag("--no-noise", a->no_noise,
                                 "Switch the noise off: no misreading, placements always succeed (perceive is kept)");
  auto* show = cmd->add_flag("--show", a->show, "Print each state's grid and its observation sites instead of a model");
  auto* json = cmd->add_flag("--json", a->json, "With --show: print the sites as JSON (with --svg, \"files\": what was written)");
  auto* svg = cmd->add_option("--svg", a->svg, "With --show: also draw every state's grid and sites as one SVG file (no Graphviz needed)")
                  ->type_name("FILE")
                  ->check(CLI::Validator([](std::string& f) { return f.empty() ? std::string("needs a file name") : std::string(); }, ""));
  cmd->add_flag("-q,--quiet", a->quiet, "Do not print the model reader's warnings");
  json->needs(show);
  svg->needs(show);
  add_run_options(cmd, a->run, false);
  for (auto* o : {output, controller, all, no_noise}) show->excludes(o);
  cmd->callback([&run, a] { run = [a] { return run_construction(*a); }; });
}

}  // namespace mrsc::cli
