// Command `study`: a baseline case run under each case's overrides (sweeps, named cases), collected in one table.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <streambuf>

#include <yaml-cpp/yaml.h>

#include "command.hpp"
#include "core/case_include.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "core/output.hpp"
#include "core/thread_pool.hpp"
#include "io/study_input.hpp"
#include "study/manifest.hpp"
#include "study/study.hpp"

namespace fs = std::filesystem;

namespace ff::app {

namespace {

// The commands a study runs, by name (built once: the table entries are stateless).
const Command& command_named(const std::string& name) {
  static const std::map<std::string, Command> table = [] {
    std::map<std::string, Command> t;
    for (auto c : {blade_modes_command(), airframe_modes_command(), fan_command(), flutter_command(), gust_command(),
                   featherstop_command(), stability_command()})
      t.emplace(c.name, std::move(c));
    return t;
  }();
  return table.at(name);
}


// A case's overrides as the include machinery takes them (fresh nodes: each case on its own thread).
std::vector<PathOverride> path_overrides(const study::Spec& spec, const study::Case& c) {
  std::vector<PathOverride> out;
  for (const auto& o : c.overrides) {
    YAML::Node v;
    if (o.mode == study::Mode::scale) {
      v = YAML::Node(YAML::NodeType::Map);
      v["scale"] = o.value.text;
    } else if (o.value.yaml) {
      v = ff::unmarked_copy(YAML::Load(o.value.text));
    } else {
      v = YAML::Node(o.value.text);
    }
    out.push_back({o.key_path, v, spec.file, o.line, o.where});
  }
  return out;
}

// One line for a table cell.
std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) out += s[i] == '\n' ? std::string("; ") : std::string(1, s[i]);
  return out;
}

nlohmann::json read_summary(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  std::stringstream ss;
  ss << in.rdbuf();
  auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

// Discards what the cases' commands print (each case's results are in its folder).
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
};

struct Loaded {
  study::Spec spec;
  std::vector<study::Case> cases;
  std::vector<std::string> hashes;
};

struct Outcome {
  std::vector<study::Row> rows;
  std::size_t ran = 0, reused = 0, failed = 0;
};

Loaded load(const Invocation& inv) {
  Loaded l;
  l.spec = io::load_study(inv.input);
  l.cases = study::expand(l.spec);
  l.hashes.resize(l.cases.size());
  // Each case's resolved inputs (baseline, aircraft and every override): its manifest key. Problems with an
  // override (a scale of a non-number, a path through a non-map) stop the study here, before any case runs.
  parallel_for(l.cases.size(), inv.common->jobs, [&](std::size_t i) {
    const ScopedCaseOverrides scope(l.spec.baseline, path_overrides(l.spec, l.cases[i]));
    const auto file = open_case_file(l.spec.baseline);
    YAML::Emitter e;
    e << file.root;
    l.hashes[i] = study::hash_text(fmt::format("featherfold study case\ncommand: {}\nfolder: {}\n{}\n", l.spec.command,
                                               l.cases[i].name, e.c_str()));
  });
  return l;
}

Outcome run(const Loaded& l, const Invocation& inv) {
  const auto& spec = l.spec;
  const std::size_t n = l.cases.size();
  const fs::path manifest = inv.out / "manifest";
  ensure_directory(inv.out);
  Outcome o;
  o.rows.resize(n);
  std::vector<char> finished(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = study::read_record(manifest, l.hashes[i]);
    finished[i] = r && r->name == l.cases[i].name && fs::is_directory(inv.out / l.cases[i].name);
    if (finished[i]) {
      o.rows[i] = {r->status, r->message, {}, true};
      ++o.reused;
    }
  }
  const std::size_t to_run = n - o.reused;
  std::cerr << fmt::format("study: {} cases, {} finished before (manifest), {} to run on {} thread(s)\n", n, o.reused,
                           to_run, std::min<std::size_t>(static_cast<std::size_t>(inv.common->jobs), std::max<std::size_t>(to_run, 1)));
  CommonOptions inner;
  inner.jobs = 1;
  const Command& command = command_named(spec.command);
  std::mutex progress;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  NullBuffer null;
  std::streambuf* const cout_buffer = std::cout.rdbuf(&null);
  try {
    parallel_for(n, inv.common->jobs, [&](std::size_t i) {
      const auto& c = l.cases[i];
      const fs::path folder = inv.out / c.name;
      auto& row = o.rows[i];
      if (!finished[i]) {
        std::error_code ec;
        fs::remove_all(folder, ec);  // outputs of an earlier, different or unfinished, run of this case
        std::string kind;
        std::string message;
        int rc = 0;
        try {
          const ScopedCaseOverrides scope(spec.baseline, path_overrides(spec, c));
          const Invocation case_inv{spec.baseline, folder, &inner};
          rc = command.execute(case_inv);
        } catch (const OutputError& e) {
          kind = "output_error";
          message = e.what();
        } catch (const InputError& e) {
          kind = "input_error";
          message = e.what();
        } catch (const std::invalid_argument& e) {
          kind = "invalid_model";
          message = e.what();
        } catch (const SolverError& e) {
          kind = "solver_error";
          message = e.what();
        } catch (const std::exception& e) {
          kind = "error";
          message = e.what();
        }
        ensure_directory(folder);
        if (kind.empty()) {
          const auto s = read_summary(folder / "summary.json");
          kind = s.is_object() && s.contains("status") && s["status"].is_string() ? s["status"].get<std::string>()
                 : rc == 0                                                     ? "ok"
                                                                               : "incomplete";
          if (s.is_object() && s.contains("message") && s["message"].is_string()) message = s["message"].get<std::string>();
        }
        row.status = kind;
        row.message = one_line(message);
        study::write_record(manifest, {l.hashes[i], c.name, row.status, row.message});
      }
      row.values = study::collect(spec, read_summary(folder / "summary.json"));
      if (finished[i]) return;
      const std::lock_guard<std::mutex> guard(progress);
      ++done;
      if (row.status != "ok") ++o.failed;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double left = elapsed / static_cast<double>(done) * static_cast<double>(to_run - done);
      std::cerr << fmt::format("study: {}/{} run ({} failed), {:.1f} s, about {:.0f} s left: {} {}\n", done, to_run,
                               o.failed, elapsed, left, c.name, row.status);
    });
  } catch (...) {
    std::cout.rdbuf(cout_buffer);
    throw;
  }
  std::cout.rdbuf(cout_buffer);
  o.ran = done;
  o.failed = 0;
  for (const auto& r : o.rows) o.failed += r.status != "ok";
  return o;
}

int write(const Loaded& l, const Outcome& o, const Invocation& inv) {
  const auto csv = study::table_csv(l.spec, l.cases, o.rows);
  {
    std::ofstream out(inv.out / "study.csv", std::ios::trunc);
    out << csv;
    if (!out) throw std::runtime_error("cannot write " + (inv.out / "study.csv").string());
  }
  write_json(inv.out / "study.json", study::table_json(l.spec, l.cases, o.rows));
  std::cout << fmt::format("study {}: {} cases ({} run, {} finished before), {} not ok\n", l.spec.file, l.cases.size(),
                           o.ran, o.reused, o.failed);
  std::cout << "table written to " << (inv.out / "study.csv").string() << " and study.json\n";
  return o.failed == 0 ? 0 : kStudyCasesFailed;
}

}  // namespace

Command study_command() {
  Command c;
  c.name = "study";
  c.input_name = "study";
  c.input_help = "study file (YAML)";
  c.takes_jobs = true;
  c.help = "Parametric study: runs the command named in the study file on its baseline case once per case, each "
           "case the baseline with its overrides (sweeps over any key path, set or scaled, as a full factorial "
           "product or zipped; named cases), each writing its full outputs into OUT/<case>/ (named from its "
           "parameter values). Collects the listed summary.json quantities into OUT/study.csv and study.json (one "
           "row per case, with status and message; a failed case keeps its row). Finished cases are recorded in "
           "OUT/manifest/ by the hash of their resolved inputs: rerunning skips them. Exit code 7 when a case is "
           "not ok.";
  c.footer = "Study file: baseline, command, combine: product | zip, sweeps: [{key, set | scale, name, unit}],\n"
             "  cases: [{name, overrides}], collect: [{name, path, unit}] (docs/CASE_FILES.md, Studies)";
  c.default_out = [](const std::string& input) { return fs::path("out") / fs::path(input).stem(); };
  c.default_out_help = "out/<study>";
  c.execute = stages(load, run, write);
  return c;
}

}  // namespace ff::app
