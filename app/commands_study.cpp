// Command `study`: a baseline case run under each case's overrides (sweeps, named cases), collected in one table.
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <streambuf>

#include <yaml-cpp/yaml.h>

#include "command.hpp"
#include "core/case_include.hpp"
#include "core/derived_store.hpp"
#include "core/diagnostics.hpp"
#include "core/input.hpp"
#include "core/output.hpp"
#include "core/summary.hpp"
#include "core/thread_pool.hpp"
#include "io/study_input.hpp"
#include "io/study_output.hpp"
#include "study/manifest.hpp"
#include "study/study.hpp"
#include "study_cluster.hpp"

namespace fs = std::filesystem;

namespace ff::app {

namespace {

// The commands a study runs, by name (built once: the table entries are stateless).
const Command& command_named(const std::string& name) {
  static const std::map<std::string, Command> table = [] {
    std::map<std::string, Command> t;
    for (auto c : {blade_modes_command(), airframe_modes_command(), fan_command(), flutter_command(), gust_command(),
                   featherstop_command(), stability_command(), limits_command()})
      t.emplace(c.name, std::move(c));
    return t;
  }();
  return table.at(name);
}


// A case that ran to its end: its summary's status is ok (core/summary.hpp's one vocabulary).
bool finished_ok(const std::string& status) { return status_from_string(status) == Status::ok; }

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

// A case's overrides in force on this thread: the baseline's, and those of the case file it names for its model.
class CaseScopes {
 public:
  CaseScopes(const study::Spec& spec, const study::Case& c) {
    auto files = study::scoped_files(spec, c);
    baseline_.emplace(files[0].file, std::move(files[0].overrides));
    if (files.size() > 1) referenced_.emplace(files[1].file, std::move(files[1].overrides));
  }

 private:
  std::optional<ScopedCaseOverrides> baseline_, referenced_;  // destroyed in reverse: the inner scope first
};

struct Loaded {
  study::Spec spec;
  std::vector<study::Case> cases;
  std::vector<std::string> hashes;
};

struct Outcome {
  std::vector<study::Row> rows;
  std::size_t ran = 0, reused = 0, failed = 0;
  int models_computed = 0, models_reused = 0;  ///< derived models (structures, modal bases) of this process's cases
};

Loaded load(const Invocation& inv, const StudyCluster& cluster) {
  Loaded l;
  l.spec = io::load_study(inv.input);
  l.cases = study::expand(l.spec);
  if (cluster.rank() != 0) return l;  // the manifest (and so the hashes) is rank 0's
  l.hashes.resize(l.cases.size());
  // Each case's resolved inputs (baseline, aircraft and every override): its manifest key. Problems with an
  // override (a scale of a non-number, a path through a non-map) stop the study here, before any case runs.
  parallel_for(l.cases.size(), cluster.size() > 1 ? 1 : inv.common->jobs, [&](std::size_t i) {
    const CaseScopes scope(l.spec, l.cases[i]);
    YAML::Emitter e;
    e << open_case_file(l.spec.baseline).root;
    // the case file the baseline runs (a limits case's feather-stop case, a gust case's folding case), resolved too
    if (const auto ref = study::referenced_case(l.spec, l.cases[i].overrides); !ref.empty() && fs::is_regular_file(ref))
      e << open_case_file(ref).root;
    l.hashes[i] = study::hash_text(fmt::format("featherfold study case\ncommand: {}\nfolder: {}\n{}\n", l.spec.command,
                                               l.cases[i].name, e.c_str()));
  });
  return l;
}

// Runs one case into its folder; its result as the text sent to rank 0: {status, message, values}.
std::string run_case(const study::Spec& spec, const study::Case& c, const fs::path& folder, const Command& command,
                     const CommonOptions& inner, DerivedStore* models) {
  std::error_code ec;
  fs::remove_all(folder, ec);  // outputs of an earlier, different or unfinished, run of this case
  std::string kind;
  std::string message;
  int rc = 0;
  try {
    const CaseScopes scope(spec, c);
    const ScopedDerivedStore shared(models);  // derived models computed once for all cases (nullptr: each its own)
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
  const auto summary = read_summary(folder / "summary.json");
  if (kind.empty()) {
    kind = summary.is_object() && summary.contains("status") && summary["status"].is_string()
               ? summary["status"].get<std::string>()
           : rc == 0 ? "ok"
                     : "incomplete";
    if (summary.is_object() && summary.contains("message") && summary["message"].is_string())
      message = summary["message"].get<std::string>();
  }
  nlohmann::json r;
  r["status"] = kind;
  r["message"] = one_line(message);
  r["values"] = study::collect(spec, summary);
  return r.dump();  // numbers printed in their shortest exact form: read back to the same doubles
}

Outcome run(const Loaded& l, const Invocation& inv, StudyCluster& cluster, bool share_models) {
  const auto& spec = l.spec;
  const std::size_t n = l.cases.size();
  const fs::path manifest = inv.out / "manifest";
  ensure_directory(inv.out);
  Outcome o;
  std::vector<std::size_t> todo;
  if (cluster.rank() == 0) {
    o.rows.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto r = study::read_record(manifest, l.hashes[i]);
      const fs::path folder = inv.out / l.cases[i].name;
      if (r && r->name == l.cases[i].name && fs::is_directory(folder)) {
        o.rows[i] = {r->status, r->message, study::collect(spec, read_summary(folder / "summary.json")), true};
        ++o.reused;
      } else {
        todo.push_back(i);
      }
    }
    std::cerr << fmt::format("study: {} cases, {} finished before (manifest), {} to run on {}\n", n, o.reused,
                             todo.size(), cluster.describe(todo.size()));
  }
  CommonOptions inner;
  inner.jobs = 1;
  const Command& command = command_named(spec.command);
  DerivedStore models;  // one per process: shared by its threads, each MPI rank its own
  const auto start = std::chrono::steady_clock::now();
  NullBuffer null;
  std::streambuf* const cout_buffer = std::cout.rdbuf(&null);
  try {
    cluster.farm(
        todo,
        [&](std::size_t i) {
          return run_case(spec, l.cases[i], inv.out / l.cases[i].name, command, inner, share_models ? &models : nullptr);
        },
        [&](std::size_t i, const std::string& text, int rank) {  // rank 0: the record, the row, the progress line
          const auto r = nlohmann::json::parse(text);
          auto& row = o.rows[i];
          row.status = r.at("status").get<std::string>();
          row.message = r.at("message").get<std::string>();
          row.values = r.at("values").get<std::vector<nlohmann::json>>();
          study::write_record(manifest, {l.hashes[i], l.cases[i].name, row.status, row.message});
          ++o.ran;
          if (!finished_ok(row.status)) ++o.failed;
          const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          const double left =
              elapsed / static_cast<double>(o.ran) * static_cast<double>(todo.size() - o.ran);
          std::cerr << fmt::format("study: {}/{} run ({} failed), {:.1f} s, about {:.0f} s left: {} {}{}\n", o.ran,
                                   todo.size(), o.failed, elapsed, left, l.cases[i].name, row.status,
                                   cluster.size() > 1 ? fmt::format(" (rank {})", rank) : std::string());
        });
  } catch (...) {
    std::cout.rdbuf(cout_buffer);
    throw;
  }
  std::cout.rdbuf(cout_buffer);
  o.models_computed = models.computed();
  o.models_reused = models.reused();
  o.failed = 0;
  for (const auto& r : o.rows) o.failed += !finished_ok(r.status);
  return o;
}

int write(const Loaded& l, const Outcome& o, const Invocation& inv, const StudyCluster& cluster) {
  io::write_study(l.spec, l.cases, o.rows, inv.out);
  std::cout << fmt::format("study {}: {} cases ({} run, {} finished before), {} not ok\n", l.spec.file, l.cases.size(),
                           o.ran, o.reused, o.failed);
  std::cout << fmt::format("derived models (structures, modal bases){}: {} computed, {} reused\n",
                           cluster.size() > 1 ? " of rank 0's cases" : "", o.models_computed, o.models_reused);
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
           "OUT/manifest/ by the hash of their resolved inputs: rerunning skips them. Cases run on --jobs "
           "threads, or, started as `mpirun -n N featherfold study ...` (a build with MPI), on N ranks, one case at "
           "a time each, handed out by rank 0 as ranks ask, which alone writes the records and the table (the same "
           "bytes either way). Blade and airframe modal bases, and the folding structure and its modes "
           "of flutter and gust cases (per fold angle), are computed once per set of equal inputs and shared by "
           "the cases (a sweep of airspeed or density computes them once). Exit code 7 when a case is neither ok nor "
           "completed.";
  c.footer = "Study file: baseline, command, combine: product | zip, sweeps: [{key, set | scale, name, unit}],\n"
             "  cases: [{name, overrides}], collect: [{name, path, unit}] (docs/CASE_FILES.md, Studies)";
  c.default_out = [](const std::string& input) { return fs::path("out") / fs::path(input).stem(); };
  c.default_out_help = "out/<study>";
  auto separate = std::make_shared<bool>(false);
  c.options = [separate](CLI::App& cmd) {
    cmd.add_flag("--no-shared-models", *separate,
                 "every case computes its own derived models (blade and airframe modal bases, folding structures "
                 "and modes; by default cases with equal inputs share them, computed once per process; the "
                 "outputs are the same)");
  };
  c.execute = [separate](const Invocation& inv) {
    // MPI_Init here, under mpirun; MPI_Finalize when the study is written (or failed the same way on every rank)
    const auto cluster = make_study_cluster(inv.common->jobs);
    const auto loaded = load(inv, *cluster);
    const auto outcome = run(loaded, inv, *cluster, !*separate);
    return cluster->rank() == 0 ? write(loaded, outcome, inv, *cluster) : 0;  // rank 0 alone writes the table
  };
  return c;
}

}  // namespace ff::app
