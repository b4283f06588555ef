#include "io/stage_cli.h"

#include <cerrno>
#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/log.h"
#include "core/version.h"
#include "io/params.h"
#include "io/yaml_reader.h"

namespace pneuma {
namespace fs = std::filesystem;

bool StageContext::has_input(const std::string& port) const {
  auto it = inputs_.find(port);
  return it != inputs_.end() && !it->second.empty();
}

const std::vector<fs::path>& StageContext::inputs(const std::string& port) const {
  static const std::vector<fs::path> kNone;
  auto it = inputs_.find(port);
  return it == inputs_.end() ? kNone : it->second;
}

const fs::path& StageContext::input(const std::string& port) const {
  const auto& all = inputs(port);
  if (all.empty()) throw UsageError(fmt::format("input --{} is required", port));
  return all.front();
}

bool StageContext::has_output(const std::string& port) const { return outputs_temp_.count(port) > 0; }

const fs::path& StageContext::output(const std::string& port) const {
  auto it = outputs_temp_.find(port);
  if (it == outputs_temp_.end()) throw UsageError(fmt::format("output --{} is required", port));
  return it->second;
}

const fs::path& StageContext::final_output(const std::string& port) const {
  auto it = outputs_final_.find(port);
  if (it == outputs_final_.end()) throw UsageError(fmt::format("output --{} is required", port));
  return it->second;
}

nlohmann::json provenance_record(const StageSpec& spec, const nlohmann::json& params,
                                 const std::map<std::string, std::vector<fs::path>>& inputs,
                                 const std::map<std::string, std::string>& input_hashes) {
  nlohmann::json rec;
  rec["stage"] = spec.name;
  rec["stage_version"] = spec.version;
  rec["pneuma_version"] = kPneumaVersion;
  rec["params_hash"] = params_hash(params);
  rec["params"] = params;
  nlohmann::json in = nlohmann::json::object();
  for (const auto& [port, paths] : inputs) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : paths) list.push_back({{"path", p.generic_string()}, {"sha256", input_hashes.at(p.string())}});
    in[port] = list;
  }
  rec["inputs"] = in;
  return rec;
}

namespace {

std::string help_footer(const StageSpec& spec) {
  std::string text = "\nParameters (in a --params YAML/JSON file, or --set key=value):\n";
  for (const auto& p : spec.params) {
    text += fmt::format("  {:<22} {}", p.name, p.help);
    text += fmt::format(" [{}", param_type_name(p.type));
    if (p.min) text += fmt::format(", >= {}", *p.min);
    if (p.max) text += fmt::format(", <= {}", *p.max);
    if (!p.choices.empty()) {
      text += ", one of:";
      for (const auto& c : p.choices) text += " " + c;
    }
    text += p.default_json.empty() ? "; required]" : fmt::format("; default {}]", p.default_json);
    text += "\n";
  }
  if (spec.params.empty()) text += "  (none)\n";
  text += fmt::format(
      "\nOutputs are written under temporary names and renamed into place only when the stage\n"
      "succeeds; each gets a <output>.meta.json provenance sidecar.\n"
      "Exit codes: 0 success, 1 failure (bad input data, failed computation), 2 bad usage.\n");
  return text;
}

}  // namespace

int run_stage(const StageSpec& spec, int argc, char** argv, const StageBody& body) {
  log::set_program(spec.executable());
  CLI::App app{fmt::format("{} (Pneuma {}): {}", spec.executable(), kPneumaVersion, spec.summary),
               spec.executable()};
  app.set_version_flag("--version", fmt::format("{} {} (stage version {})", spec.executable(), kPneumaVersion, spec.version));
  app.footer(help_footer(spec));

  std::map<std::string, std::vector<std::string>> in_args;
  std::map<std::string, std::string> out_args;
  for (const auto& port : spec.inputs) {
    auto* opt = app.add_option("--" + port.name, in_args[port.name],
                               fmt::format("input: {}{}", port.help, port.multiple ? " (repeatable)" : ""));
    opt->type_name(port.kind == PortSpec::Kind::Directory ? "DIR" : "FILE");
    if (port.required) opt->required();
    if (!port.multiple) opt->expected(1);
  }
  for (const auto& port : spec.outputs) {
    auto* opt = app.add_option("--" + port.name, out_args[port.name], "output: " + port.help);
    opt->type_name(port.kind == PortSpec::Kind::Directory ? "DIR" : "FILE");
    if (port.required) opt->required();
  }
  std::string params_file;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool verbose = false;
  app.add_option("--params", params_file, "parameters file (YAML or JSON)")->type_name("FILE");
  app.add_option("--set", overrides, "override one parameter (repeatable)")->type_name("KEY=VALUE");
  app.add_flag("-q,--quiet", quiet, "only warnings and errors");
  app.add_flag("-v,--verbose", verbose, "more detail");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  log::set_verbosity(quiet ? 0 : (verbose ? 2 : 1));

  std::vector<AtomicOutput> pending;
  try {
    StageContext ctx;
    ctx.spec_ = &spec;
    if (!params_file.empty()) {
      const YamlDocument doc = YamlDocument::load_file(params_file);
      ctx.params_ = canonical_params(spec, doc, doc.root());
    } else {
      const YamlDocument doc = YamlDocument::load_string("{}", "(defaults)");
      ctx.params_ = canonical_params(spec, doc, doc.root());
    }
    for (const auto& o : overrides) apply_param_override(spec, ctx.params_, o);

    std::map<std::string, std::string> input_hashes;
    for (const auto& [port, paths] : in_args) {
      const PortSpec* ps = spec.find_input(port);
      for (const auto& p : paths) {
        std::error_code ec;
        const bool ok = ps->kind == PortSpec::Kind::Directory ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
        if (!ok)
          throw UsageError(fmt::format("input --{} {}: no such {}", port, p,
                                       ps->kind == PortSpec::Kind::Directory ? "folder" : "file"));
        ctx.inputs_[port].push_back(p);
        input_hashes[fs::path(p).string()] = sha256_path(p);
      }
    }
    // Leftovers of killed runs go first, all of them before this run makes its own temporaries.
    for (const auto& [port, path] : out_args)
      if (!path.empty()) remove_stale_temporaries(path);
    for (const auto& [port, path] : out_args) {
      if (path.empty()) continue;
      const PortSpec* ps = spec.find_output(port);
      for (const auto& [in_port, in_paths] : ctx.inputs_)
        for (const auto& ip : in_paths)
          if (fs::absolute(ip).lexically_normal() == fs::absolute(path).lexically_normal())
            throw UsageError(fmt::format("output --{} {} would overwrite input --{}", port, path, in_port));
      pending.emplace_back(path, ps->kind == PortSpec::Kind::Directory ? AtomicOutput::Kind::Directory
                                                                       : AtomicOutput::Kind::File);
      ctx.outputs_temp_[port] = pending.back().temp_path();
      ctx.outputs_final_[port] = path;
    }

    body(ctx);

    // Everything succeeded: sidecars first, then the outputs, each atomically.
    const std::string record = provenance_record(spec, ctx.params_, ctx.inputs_, input_hashes).dump(2) + "\n";
    for (auto& out : pending) {
      write_file_atomic(out.final_path().string() + ".meta.json", record);
      out.commit();
    }
    return kExitOk;
  } catch (const Error& e) {
    log::error("{}", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    log::error("internal error: {}", e.what());
    return kExitFailure;
  }
}

}  // namespace pneuma
