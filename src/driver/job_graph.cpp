#include "driver/job_graph.h"

#include <algorithm>
#include <functional>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "core/paths.h"
#include "io/params.h"

namespace pneuma::driver {
namespace fs = std::filesystem;

namespace {

struct Variant {
  std::string suffix;                              // "" or "[open]" / "[a,b]"
  std::vector<std::string> folder_parts;           // per matrix value
  std::map<std::string, std::string> values;       // variable -> value
};

std::vector<Variant> expand_matrix(const StepDef& step) {
  std::vector<Variant> out{Variant{}};
  for (const auto& [var, values] : step.matrix) {
    std::vector<Variant> next;
    for (const auto& v : out)
      for (const auto& value : values) {
        Variant w = v;
        w.values[var] = value;
        w.folder_parts.push_back(value);
        next.push_back(std::move(w));
      }
    out = std::move(next);
  }
  for (auto& v : out) {
    if (v.folder_parts.empty()) continue;
    std::string joined;
    for (const auto& part : v.folder_parts) joined += (joined.empty() ? "" : ",") + part;
    v.suffix = "[" + joined + "]";
  }
  return out;
}

// Replaces ${case.KEY} and ${matrix.VAR} inside a string; ${STEP.PORT} is left for the caller.
std::string substitute(const YamlDocument& doc, const YAML::Node& at, const std::string& text, const CaseDef& c,
                       const Variant& v) {
  static const std::regex ref(R"(\$\{([A-Za-z0-9_.\-]+)\.([A-Za-z0-9_.\-]+)\})");
  std::string out;
  auto begin = std::sregex_iterator(text.begin(), text.end(), ref);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    out += text.substr(last, static_cast<std::size_t>(m.position()) - last);
    last = static_cast<std::size_t>(m.position() + m.length());
    const std::string scope = m[1], name = m[2];
    if (scope == "case") {
      auto found = c.inputs.find(name);
      if (found == c.inputs.end()) doc.fail(at, fmt::format("case '{}' has no input '{}'", c.name, name));
      out += found->second;
    } else if (scope == "matrix") {
      auto found = v.values.find(name);
      if (found == v.values.end()) doc.fail(at, fmt::format("'${{matrix.{}}}': the step has no matrix variable '{}'", name, name));
      out += found->second;
    } else {
      out += m.str();
    }
  }
  out += text.substr(last);
  return out;
}

YAML::Node substitute_params(const YamlDocument& doc, const YAML::Node& node, const CaseDef& c, const Variant& v) {
  if (!node.IsDefined() || node.IsNull()) return node;
  if (node.IsScalar()) {
    const std::string s = substitute(doc, node, node.Scalar(), c, v);
    if (s == node.Scalar()) return node;
    YAML::Node copy = YAML::Clone(node);
    copy = s;
    return copy;
  }
  YAML::Node copy = YAML::Clone(node);
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) copy[i] = substitute_params(doc, node[i], c, v);
  } else if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      copy[it->first.Scalar()] = substitute_params(doc, it->second, c, v);
  }
  return copy;
}

std::string file_key(const std::string& s) {
  std::string out = s;
  for (char& ch : out)
    if (ch == '[' || ch == ']' || ch == ',') ch = '_';
  return out;
}

struct PendingRef {
  std::size_t job;
  std::string port;
  std::string step, out_port;
  YAML::Node at;
  std::map<std::string, std::string> matrix_values;
};

}  // namespace

JobGraph build_job_graph(const Pipeline& p) {
  const YamlDocument& doc = *p.doc;
  JobGraph g;
  g.base_dir = p.base_dir;
  g.output_root = p.output_root;
  static const std::regex whole_ref(R"(^\$\{([A-Za-z0-9_.\-]+)\.([A-Za-z0-9_.\-]+)\}$)");

  std::vector<Job> jobs;
  std::vector<PendingRef> refs;
  std::map<fs::path, std::pair<std::size_t, YAML::Node>> producer;
  std::vector<Variant> job_variant;

  for (const auto& c : p.cases) {
    const fs::path case_dir = p.output_root / c.name;
    for (const auto& step : p.steps) {
      if (!step.only_cases.empty() &&
          std::find(step.only_cases.begin(), step.only_cases.end(), c.name) == step.only_cases.end())
        continue;
      for (const Variant& v : expand_matrix(step)) {
        Job job;
        job.case_name = c.name;
        job.step_name = step.name;
        job.key = step.name + v.suffix;
        job.id = c.name + "/" + job.key;
        job.stage = step.stage;
        job.case_dir = case_dir;
        job.log_file = case_dir / "logs" / (file_key(job.key) + ".log");
        job.params_file = case_dir / ".pneuma" / "params" / (file_key(job.key) + ".json");
        const std::size_t index = jobs.size();

        for (const auto& [port, value] : step.inputs) {
          std::vector<YAML::Node> items;
          if (value.IsSequence())
            for (const auto& item : value) items.push_back(item);
          else
            items.push_back(value);
          if (items.size() > 1 && !step.stage->find_input(port)->multiple)
            doc.fail(value, fmt::format("step '{}' input '{}': the stage takes one path here, not a list", step.name, port));
          for (const auto& item : items) {
            const std::string raw = item.Scalar();
            std::smatch m;
            if (std::regex_match(raw, m, whole_ref) && m[1] != "case" && m[1] != "matrix") {
              refs.push_back({index, port, m[1], m[2], item, v.values});
              continue;
            }
            const std::string path = substitute(doc, item, raw, c, v);
            if (path.empty()) doc.fail(item, fmt::format("step '{}' input '{}': empty path", step.name, port));
            job.inputs.push_back({port, (p.base_dir / path).lexically_normal()});
          }
        }
        for (const auto& [port, value] : step.outputs) {
          const std::string rel = substitute(doc, value, value.Scalar(), c, v);
          const fs::path relp(rel);
          if (rel.empty() || relp.is_absolute())
            doc.fail(value, fmt::format("step '{}' output '{}': '{}' must be a relative path inside the case folder",
                                        step.name, port, rel));
          const fs::path full = (case_dir / relp).lexically_normal();
          if (!path_is_within(case_dir, full) || full == case_dir)
            doc.fail(value, fmt::format("step '{}' output '{}': '{}' resolves outside the output folder {} of case '{}'",
                                        step.name, port, rel, display_path(case_dir, p.base_dir).string(), c.name));
          if (auto dup = producer.find(full); dup != producer.end())
            doc.fail(value, fmt::format("step '{}' output '{}': {} is also written by {} (defined at {})", step.name, port,
                                        display_path(full, p.base_dir).string(),
                                        dup->second.first < jobs.size() ? jobs[dup->second.first].id : job.id,
                                        doc.where(dup->second.second)));
          producer.emplace(full, std::make_pair(index, value));
          job.outputs.push_back({port, full, step.stage->find_output(port)->kind});
        }
        const YAML::Node params = substitute_params(doc, step.params, c, v);
        job.params = canonical_params(*step.stage, doc, params.IsDefined() ? params : YAML::Node());
        job.params_hash = params_hash(job.params);
        jobs.push_back(std::move(job));
        job_variant.push_back(v);
      }
    }
  }

  // Step references: same case; a matrix step is matched on shared matrix values, else all variants.
  for (const auto& r : refs) {
    Job& consumer = jobs[r.job];
    const StepDef* target = p.find_step(r.step);
    if (!target)
      doc.fail(r.at, fmt::format("step '{}' input '{}': '${{{}.{}}}' names no step (or 'case', 'matrix')",
                                 consumer.step_name, r.port, r.step, r.out_port));
    if (!target->stage->find_output(r.out_port))
      doc.fail(r.at, fmt::format("step '{}' input '{}': step '{}' has no output '{}'", consumer.step_name, r.port, r.step,
                                 r.out_port));
    std::vector<fs::path> paths;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      const Job& producer_job = jobs[j];
      if (producer_job.step_name != r.step || producer_job.case_name != consumer.case_name) continue;
      bool match = true;
      for (const auto& [var, value] : job_variant[j].values) {
        auto mine = r.matrix_values.find(var);
        if (mine != r.matrix_values.end() && mine->second != value) match = false;
      }
      if (!match) continue;
      for (const auto& o : producer_job.outputs)
        if (o.port == r.out_port) paths.push_back(o.path);
    }
    if (paths.empty())
      doc.fail(r.at, fmt::format("step '{}' input '{}': step '{}' writes no '{}' in case '{}' (is the output listed?)",
                                 consumer.step_name, r.port, r.step, r.out_port, consumer.case_name));
    if (paths.size() > 1 && !consumer.stage->find_input(r.port)->multiple)
      doc.fail(r.at, fmt::format("step '{}' input '{}': '${{{}.{}}}' gives {} paths (a matrix) but the stage takes one",
                                 consumer.step_name, r.port, r.step, r.out_port, paths.size()));
    for (const auto& path : paths) consumer.inputs.push_back({r.port, path});
  }

  // Dependencies and missing inputs.
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    Job& job = jobs[i];
    std::set<std::size_t> deps;
    for (const auto& in : job.inputs) {
      if (auto it = producer.find(in.path); it != producer.end()) {
        deps.insert(it->second.first);
        continue;
      }
      std::error_code ec;
      if (!fs::exists(in.path, ec)) {
        const StepDef* step = p.find_step(job.step_name);
        YAML::Node at = step->node["inputs"][in.port];
        throw ConfigError(fmt::format("{}: job {} input '{}': {} does not exist and no step writes it",
                                      doc.where(at), job.id, in.port, display_path(in.path, p.base_dir).string()));
      }
    }
    job.deps.assign(deps.begin(), deps.end());
  }

  // Topological order (Kahn); whatever is left is on a cycle.
  const std::size_t n = jobs.size();
  std::vector<std::size_t> indegree(n, 0);
  std::vector<std::vector<std::size_t>> users(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d : jobs[i].deps) {
      ++indegree[i];
      users[d].push_back(i);
    }
  std::vector<std::size_t> order;
  std::vector<std::size_t> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indegree[i] == 0) ready.push_back(i);
  while (!ready.empty()) {
    const std::size_t i = ready.front();
    ready.erase(ready.begin());
    order.push_back(i);
    for (std::size_t u : users[i])
      if (--indegree[u] == 0) ready.push_back(u);
  }
  if (order.size() != n) {
    // Walk dependencies from a job left over until one repeats: that is a cycle.
    std::size_t start = 0;
    while (indegree[start] == 0) ++start;
    std::vector<std::size_t> path{start};
    std::set<std::size_t> seen{start};
    std::size_t cur = start;
    for (;;) {
      std::size_t next = n;
      for (std::size_t d : jobs[cur].deps)
        if (indegree[d] != 0) { next = d; break; }
      if (seen.count(next)) {
        path.push_back(next);
        break;
      }
      seen.insert(next);
      path.push_back(next);
      cur = next;
    }
    // path = [.., x, .., x]: the cycle runs from the first x to the last; each needs the next.
    const auto first = std::find(path.begin(), path.end(), path.back());
    std::string cycle;
    for (auto it = first; it != path.end(); ++it) cycle += (cycle.empty() ? "" : " needs ") + jobs[*it].id;
    throw ConfigError(fmt::format("{}: the steps form a cycle: {}",
                                  doc.where(p.find_step(jobs[start].step_name)->node), cycle));
  }
  std::vector<std::size_t> position(n);
  for (std::size_t k = 0; k < n; ++k) position[order[k]] = k;
  for (std::size_t k = 0; k < n; ++k) {
    Job job = jobs[order[k]];
    for (auto& d : job.deps) d = position[d];
    std::sort(job.deps.begin(), job.deps.end());
    g.jobs.push_back(std::move(job));
  }
  return g;
}

std::vector<std::size_t> select_jobs(const Pipeline& p, const JobGraph& g, const std::vector<std::string>& targets,
                                     const std::string& only_case) {
  if (!only_case.empty() && !p.find_case(only_case)) {
    std::string list;
    for (const auto& c : p.cases) list += (list.empty() ? "" : ", ") + c.name;
    throw UsageError(fmt::format("--case {}: no such case in {} (cases: {})", only_case, p.file.string(), list));
  }
  std::vector<std::string> names = targets;
  if (names.empty()) names = p.default_targets;
  std::vector<bool> wanted(g.jobs.size(), false);
  auto want_step = [&](const std::string& step) {
    for (std::size_t i = 0; i < g.jobs.size(); ++i)
      if (g.jobs[i].step_name == step) wanted[i] = true;
  };
  if (names.empty()) std::fill(wanted.begin(), wanted.end(), true);
  for (const auto& name : names) {
    bool found = false;
    for (const auto& [t, members] : p.targets)
      if (t == name) {
        for (const auto& m : members) want_step(m);
        found = true;
      }
    if (!found && p.find_step(name)) {
      want_step(name);
      found = true;
    }
    for (std::size_t i = 0; !found && i < g.jobs.size(); ++i) {
      if (g.jobs[i].key == name || g.jobs[i].id == name) {
        wanted[i] = true;
        found = true;
      }
    }
    for (std::size_t i = 0; i < g.jobs.size(); ++i)  // every variant of a step named by key
      if (g.jobs[i].key == name || g.jobs[i].id == name) wanted[i] = true;
    if (!found) {
      std::string list;
      for (const auto& [t, members] : p.targets) list += (list.empty() ? "" : ", ") + t;
      for (const auto& s : p.steps) list += (list.empty() ? "" : ", ") + s.name;
      throw UsageError(fmt::format("unknown target '{}' (targets and steps: {})", name, list));
    }
  }
  // Close over dependencies (jobs are in topological order: walk backwards).
  for (std::size_t k = g.jobs.size(); k-- > 0;)
    if (wanted[k])
      for (std::size_t d : g.jobs[k].deps) wanted[d] = true;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < g.jobs.size(); ++i) {
    if (!wanted[i]) continue;
    if (!only_case.empty() && g.jobs[i].case_name != only_case) continue;
    out.push_back(i);
  }
  return out;
}

}  // namespace pneuma::driver
