// featherfold._featherfold: the command table run as the command line runs it, its results as the tables
// its CSV files hold, case files opened with key-path overrides (the pure-Python layer is featherfold/).
// One translation unit without pybind11/stl.h or numpy.h (compile time): columns cross as bytes.
#include <pybind11/pybind11.h>

#include <atomic>
#include <charconv>
#include <iostream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "command_runner.hpp"  // app/: the command table run without a command line
#include "featherfold/assembly.hpp"  // assembly::rotor_summary (show)
#include "featherfold/cases.hpp"

namespace py = pybind11;

namespace ff::app {
bool interrupted();  // app/command.hpp (which includes CLI11): defined below for the module
}  // namespace ff::app

namespace {

std::atomic<bool> g_interrupted{false};
std::mutex g_run_mutex;  // one command at a time per process (std::cout and std::cerr are redirected)

// What the commands print, collected from any thread.
class LockedBuffer : public std::streambuf {
 public:
  std::string text() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }

 protected:
  int overflow(int c) override {
    if (c != traits_type::eof()) {
      const std::lock_guard<std::mutex> lock(mutex_);
      text_ += static_cast<char>(c);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    text_.append(s, static_cast<std::size_t>(n));
    return n;
  }

 private:
  std::mutex mutex_;
  std::string text_;
};

// std::cout and std::cerr into one buffer while alive (quiet runs), restored after.
class Redirect {
 public:
  explicit Redirect(bool on) : on_(on) {
    if (!on_) return;
    out_ = std::cout.rdbuf(&buffer_);
    err_ = std::cerr.rdbuf(&buffer_);
  }
  Redirect(const Redirect&) = delete;
  Redirect& operator=(const Redirect&) = delete;
  ~Redirect() {
    if (!on_) return;
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }
  std::string text() { return buffer_.text(); }

 private:
  bool on_;
  LockedBuffer buffer_;
  std::streambuf* out_ = nullptr;
  std::streambuf* err_ = nullptr;
};


// Overrides from Python: (key_path, kind, text, file, line, where); kind "value" (a scalar as typed),
// "yaml" (a list or map as YAML/JSON text) or "scale" ({scale: text}).
std::vector<ff::PathOverride> overrides_from(const py::list& list) {
  std::vector<ff::PathOverride> out;
  for (const auto& item : list) {
    const auto t = item.cast<py::tuple>();
    const auto key = t[0].cast<std::string>();
    const auto kind = t[1].cast<std::string>();
    const auto text = t[2].cast<std::string>();
    YAML::Node v;
    if (kind == "scale") {
      v = YAML::Node(YAML::NodeType::Map);
      v["scale"] = text;
    } else if (kind == "yaml") {
      try {
        v = ff::unmarked_copy(YAML::Load(text));
      } catch (const YAML::Exception& e) {
        throw ff::InputError({{t[3].cast<std::string>(), t[4].cast<int>(), t[5].cast<std::string>(), "a YAML value", e.what()}});
      }
    } else {
      v = YAML::Node(text);
    }
    out.push_back({key, v, t[3].cast<std::string>(), t[4].cast<int>(), t[5].cast<std::string>()});
  }
  return out;
}

// A plain YAML scalar as Python reads it (YAML 1.2 core schema); quoted scalars stay text.
py::object scalar(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return py::none();
  const char* b = s.data();
  const char* e = b + s.size();
  const char* d = (*b == '+') ? b + 1 : b;
  long long i = 0;
  if (auto r = std::from_chars(d, e, i); r.ec == std::errc() && r.ptr == e) return py::int_(i);
  double x = 0.0;
  if (auto r = std::from_chars(d, e, x); r.ec == std::errc() && r.ptr == e) return py::float_(x);
  if (s == ".inf" || s == "+.inf" || s == ".Inf") return py::float_(std::numeric_limits<double>::infinity());
  if (s == "-.inf" || s == "-.Inf") return py::float_(-std::numeric_limits<double>::infinity());
  if (s == ".nan" || s == ".NaN") return py::float_(std::numeric_limits<double>::quiet_NaN());
  return py::str(s);
}

py::object to_python(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = to_python(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& e : n) l.append(to_python(e));
    return l;
  }
  if (n.IsScalar()) return scalar(n);
  return py::none();
}

// The Python exception of featherfold.errors named `name`, raised with (message[, extra]).
void raise(const char* name, const std::string& message, const py::object& extra = py::none()) {
  const py::object cls = py::module_::import("featherfold.errors").attr(name);
  std::string m = message;
  while (!m.empty() && m.back() == '\n') m.pop_back();
  const py::object e = extra.is_none() ? cls(m) : cls(m, extra);
  PyErr_SetObject(cls.ptr(), e.ptr());
}

// The messages are the command line's (app/main.cpp, guarded), without its "featherfold: " prefix.
void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ff::InputError& e) {
    py::list issues;
    for (const auto& i : e.issues())
      issues.append(py::make_tuple(i.file, i.line, i.key_path, i.expected, i.found));
    raise("InputError", e.what(), issues);
  } catch (const ff::OutputError& e) {
    raise("OutputError", e.what());
  } catch (const ff::app::OptionError& e) {
    raise("OptionError", e.what());
  } catch (const std::invalid_argument& e) {
    raise("ModelError", std::string("the model is not valid: ") + e.what());
  } catch (const ff::SolverError& e) {
    raise("SolverError", std::string("solver failed: ") + e.what());
  } catch (const ff::InternalError& e) {
    raise("InternalError", e.what());
  }
}

py::dict run(const std::string& command, const std::string& input, const std::string& out, int jobs, bool report,
             const py::list& arguments, const py::list& overrides, bool quiet) {
  ff::app::CommandRun r;
  r.command = command;
  r.input = input;
  r.out = out;
  r.jobs = jobs;
  r.report = report;
  for (const auto& a : arguments) r.arguments.push_back(a.cast<std::string>());
  auto scoped = overrides_from(overrides);
  ff::CapturedOutput captured;
  std::string log;
  int rc = 0;
  {
    const py::gil_scoped_release nogil;
    const std::lock_guard<std::mutex> lock(g_run_mutex);
    g_interrupted = false;
    Redirect redirect(quiet);
    const ff::ScopedCaseOverrides scope(input, std::move(scoped));
    const ff::ScopedOutputCapture capture(captured);
    rc = ff::app::run_command(r);
    log = redirect.text();
  }
  py::list tables;
  for (const auto& t : captured.tables) {
    py::list headers, is_text, columns;
    for (std::size_t c = 0; c < t.headers.size(); ++c) {
      headers.append(t.headers[c]);
      is_text.append(py::bool_(t.is_text[c]));
      if (t.is_text[c]) {
        py::list text;
        for (const auto& s : t.texts[c]) text.append(s);
        columns.append(text);
      } else {
        const auto& v = t.numbers[c];
        columns.append(py::bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double)));
      }
    }
    tables.append(py::make_tuple(t.file, headers, is_text, columns));
  }
  py::list documents;
  for (const auto& [file, doc] : captured.documents) documents.append(py::make_tuple(file, doc.dump()));
  py::dict result;
  result["exit_code"] = rc;
  result["tables"] = tables;
  result["documents"] = documents;
  result["log"] = log;
  result["interrupted"] = g_interrupted.load();
  return result;
}

// The case file as its readers see it: the aircraft file merged in, its own and the given overrides applied.
py::object resolve(const std::string& input, const py::list& overrides) {
  const ff::ScopedCaseOverrides scope(input, overrides_from(overrides));
  const auto file = ff::open_case_file(input);
  return to_python(file.root);
}

std::string show(const std::string& input, const py::list& overrides) {
  const ff::ScopedCaseOverrides scope(input, overrides_from(overrides));
  const auto r = ff::io::resolved_aircraft(input);
  return ff::io::shown_text(r, r.rotor ? std::optional(ff::assembly::rotor_summary(*r.rotor, 0.0, r.rotor_speeds))
                                       : std::nullopt);
}

// Any YAML file (an aircraft file) as Python data; a syntax error is an InputError at its line.
py::object load_yaml(const std::string& path) {
  try {
    return to_python(YAML::LoadFile(path));
  } catch (const YAML::BadFile&) {
    throw ff::InputError({{path, 0, "", "a readable YAML file", "no such file"}});
  } catch (const YAML::Exception& e) {
    throw ff::InputError({{path, e.mark.line + 1, "", "valid YAML", e.msg}});
  }
}

py::object parse_yaml(const std::string& text, const std::string& name) {
  try {
    return to_python(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw ff::InputError({{name, e.mark.line + 1, "", "valid YAML", e.msg}});
  }
}

}  // namespace

// Polled by interruptible commands (the feather-stop run): Ctrl-C in Python stops it as SIGINT stops the CLI.
bool ff::app::interrupted() {
  if (g_interrupted) return true;
  const py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Clear();
    g_interrupted = true;
  }
  return g_interrupted;
}

PYBIND11_MODULE(_featherfold, m) {
  m.doc() = "featherfold's compiled core; use the package `featherfold`";
  m.attr("__version__") = FEATHERFOLD_VERSION;
  py::register_exception_translator(&translate);
  m.def("command_names", [] {
    py::list l;
    for (const auto& n : ff::app::command_names()) l.append(n);
    return l;
  });
  m.def("run", &run, py::arg("command"), py::arg("input"), py::arg("out"), py::arg("jobs"), py::arg("report"),
        py::arg("arguments"), py::arg("overrides"), py::arg("quiet"));
  m.def("resolve", &resolve, py::arg("input"), py::arg("overrides"));
  m.def("show", &show, py::arg("input"), py::arg("overrides"));
  m.def("load_yaml", &load_yaml, py::arg("path"));
  m.def("parse_yaml", &parse_yaml, py::arg("text"), py::arg("name"));
  m.def("parse_scalar", [](const std::string& text) { return scalar(YAML::Node(text)); }, py::arg("text"));
}
