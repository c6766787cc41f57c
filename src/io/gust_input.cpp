// Reading folding gust cases (schema: docs/CASE_FILES.md, Folding gust response).
#include "io/gust_input.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "io/case_root.hpp"
#include "io/folding_input.hpp"
#include "io/gust_output.hpp"

namespace ff::io {

using namespace ff::analysis;

namespace {

void read_request(CaseNode& g, FoldingGustRequest& q, const FoldingModel& model) {
  q.airspeeds = g.numbers("airspeeds", dim::velocity, Check::positive());
  if (!std::is_sorted(q.airspeeds.begin(), q.airspeeds.end())) g.problem("airspeeds", "airspeeds in ascending order", "a list out of order");
  q.density = g.number("density", dim::density, Check::positive());
  q.modal_basis = g.integer_or("modal_basis", 20, 1, 500);
  q.structural_damping = g.number_or("structural_damping", dim::none, 0.0, Check::in_range(0, 1));
  q.reference_semichord = g.number_or("reference_semichord", dim::length, 0.0, Check::positive());
  const auto shapes = g.has("shapes") ? g.choice_list("shapes", {"one_minus_cosine", "sharp_edged", "time_history"})
                                      : std::vector<std::string>{"one_minus_cosine", "sharp_edged"};
  double chord = 0.0;
  if (!model.wing.sections.chord.empty()) chord = model.wing.sections.chord.front();
  chord = g.number_or("wing_chord", dim::length, chord, Check::positive());
  const double chords = g.number_or("gust_chords", dim::none, 25.0, Check::positive());
  const bool need_amp = std::find(shapes.begin(), shapes.end(), "time_history") == shapes.end() || shapes.size() > 1;
  const double amp = need_amp ? g.number("amplitude", dim::velocity, Check::positive()) : g.number_or("amplitude", dim::velocity, 1.0, Check::positive());
  for (const auto& s : shapes) {
    if (s == "one_minus_cosine") {
      if (!(chord > 0.0)) {
        g.problem("wing_chord", "a wing chord > 0 (the wing has no chord table)", "nothing");
        continue;
      }
      q.gusts.push_back(one_minus_cosine_gust(amp, chords, chord));
      q.gust_names.push_back(fmt::format("cosine{:g}", chords));
    } else if (s == "sharp_edged") {
      q.gusts.push_back(sharp_edged_gust(amp));
      q.gust_names.push_back("sharp");
    } else {
      auto th = g.child("time_history");
      auto t = th.numbers("times", dim::time, Check::non_negative());
      auto v = th.numbers("velocities", dim::velocity);
      if (t.size() != v.size() || t.empty())
        th.problem("velocities", fmt::format("{} velocities (one per time)", t.size()), fmt::format("{}", v.size()));
      else if (!std::is_sorted(t.begin(), t.end()) || std::adjacent_find(t.begin(), t.end()) != t.end())
        th.problem("times", "strictly increasing times", "a list out of order");
      else {
        q.gusts.push_back(gust_time_history(t, v));
        q.gust_names.push_back("table");
      }
    }
  }
  if (!shapes.empty() && std::find(shapes.begin(), shapes.end(), "time_history") == shapes.end()) g.mark_used("time_history");
  const auto methods = g.has("methods") ? g.choice_list("methods", {"transfer_function", "state_space"})
                                        : std::vector<std::string>{"transfer_function", "state_space"};
  q.transfer_function = std::find(methods.begin(), methods.end(), "transfer_function") != methods.end();
  q.state_space = std::find(methods.begin(), methods.end(), "state_space") != methods.end();
  if (auto tf = g.optional_child("transfer_function")) {
    const auto src = tf->choice_or("roots", {"pk", "k_method", "quasi_steady"}, "pk");
    q.tf.source = src == "pk" ? RootSource::pk : src == "k_method" ? RootSource::k_method : RootSource::quasi_steady;
    q.tf.cutoff_frequency = 2.0 * kPi * tf->number_or("cutoff_hz", dim::none, 200.0, Check::positive());
    q.tf.pole_zero_tolerance = tf->number_or("pole_zero_tolerance", dim::none, 0.01, Check::in_range(0, 0.5));
    q.tf.frueh_miller = tf->flag_or("frueh_miller", false);
  }
  if (auto ss = g.optional_child("state_space")) {
    q.ss.wagner_lag = ss->flag_or("wagner", true);
    q.ss.kussner_lag = ss->flag_or("kussner", true);
  }
  if (auto ac = g.optional_child("aircraft")) {
    q.aircraft.weight = ac->number_or("weight", dim::force, 0.0, Check::positive());
    q.aircraft.rigid_body_vertical = ac->flag_or("rigid_body_vertical", false);
    if (q.aircraft.rigid_body_vertical && !(q.aircraft.weight > 0.0))
      ac->problem("weight", "the aircraft weight (needed by rigid_body_vertical)", "nothing");
  }
  q.maneuver = g.flag_or("maneuver", true);
  if (g.has("maneuver_load_factors"))
    q.maneuver_load_factors = g.numbers("maneuver_load_factors", dim::none, Check::in_range(-10, 10));
  q.time_step = g.number_or("time_step", dim::time, 0.0, Check::positive());
  q.duration = g.number_or("duration", dim::time, 0.0, Check::positive());
  for (auto& l : g.list("loads")) {
    LoadStation st;
    st.name = l.text("name");
    st.element = l.text("element");
    st.end = l.choice_or("end", {"i", "j"}, "i") == "i" ? 0 : 1;
    static const std::vector<std::string> qn{"axial",   "shear_chord", "shear_normal",    "torque",
                                             "bending_normal", "bending_chord", "bending", "shear",
                                             "control", "control_inboard", "control_outboard"};
    const auto qs = l.choice_or("quantity", qn, "bending");
    st.quantity = static_cast<LoadStation::Quantity>(std::find(qn.begin(), qn.end(), qs) - qn.begin());
    const Dim d = is_moment(st.quantity) ? dim::moment : dim::force;
    st.allowable = l.number_or("allowable", d, 0.0, Check::positive());
    st.steady = l.number_or("steady", d, 0.0);
    st.report_method = l.flag_or("report_method", false);
    // the element names of the structure the model builds, checked here so the error carries file and line
    const auto names = folding_element_names(model);
    if (!st.element.empty() && std::find(names.begin(), names.end(), st.element) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
      l.problem("element", "an element of the folding structure (" + list + ")", "'" + st.element + "'");
    } else if (is_control(st.quantity)) {
      // the control-system load is the moment through a fold hinge: end i of a blade's first element
      bool ok = false;
      for (int k = 0; k < model.blades.count; ++k) ok = ok || st.element == folding_blade_element_name(k, 1);
      const bool in = std::isinf(model.hub.inboard_feathering_spring), out = std::isinf(model.hub.outboard_feathering_spring);
      if (!ok)
        l.problem("element", fmt::format("a blade's first element ('{}' ..), whose end i is the fold hinge, as quantity {} needs",
                                         folding_blade_element_name(0, 1), qs),
                  "'" + st.element + "'");
      else if (st.end != 0)
        l.problem("end", fmt::format("i (the fold hinge), as quantity {} needs", qs), "j");
      else if (st.quantity == LoadStation::Quantity::control && in == out)
        l.problem("quantity", fmt::format("control_inboard or control_outboard: control takes the flexible feathering "
                                          "spring and the folding model has {}", in ? "both rigid" : "both flexible"),
                  "control");
      if (st.report_method) l.problem("report_method", "false (eqs. 216-221 are wing loads)", "true");
    } else if (st.report_method) {
      // eqs. 216-221 take the shear, moment and torque at a wing station inboard of a wing station
      const int last = model.wing.element_count;
      bool ok = false;
      for (int j = 2; j <= last; ++j) ok = ok || st.element == folding_wing_element_name(j);
      if (!ok)
        l.problem("element", fmt::format("a wing element between two wing stations ('{}' .. '{}'), as report_method needs",
                                         folding_wing_element_name(2), folding_wing_element_name(last)),
                  "'" + st.element + "'");
    }
    q.loads.push_back(st);
  }
  if (auto sf = g.optional_child("blade_slope_factor")) {
    q.slope_fold_angles = sf->numbers("fold_angles_deg", dim::none, Check::in_range(0, 90), true);
    q.slope_factors = sf->numbers("factors", dim::none, Check::positive());
    if (q.slope_fold_angles.size() != q.slope_factors.size() || q.slope_factors.empty())
      sf->problem("factors", fmt::format("{} factors (one per fold angle)", q.slope_fold_angles.size()),
                  fmt::format("{}", q.slope_factors.size()));
    else if (!std::is_sorted(q.slope_fold_angles.begin(), q.slope_fold_angles.end()))
      sf->problem("fold_angles_deg", "ascending fold angles", "a list out of order");
  }
}

std::vector<double> default_folds() {
  std::vector<double> f;
  for (int k = 0; k <= 6; ++k) f.push_back(15.0 * k * kDegToRad);
  return f;
}

FoldingGustCase read_case(const OpenCase& oc, const std::filesystem::path& dir) {
  FoldingGustCase c;
  c.units = oc.file.context->units;
  c.context = oc.file.context;
  std::vector<double> folds;
  {
    CaseNode root = oc.root();
    CaseNode g = root.child("gust");
    std::optional<OpenCase> ref;
    std::error_code no_file;  // the non-throwing overload: a name the system cannot look up (too long) is no file
    if (auto fc = g.optional_text("folding_case"); fc && !std::filesystem::is_regular_file(dir / *fc, no_file)) {
      g.problem("folding_case", "a readable case file (relative to this file's folder)", "'" + *fc + "': no such file");
    } else if (fc) {
      ref.emplace(open_case(dir / *fc));
      CaseNode rr = ref->root();
      CaseNode fold = rr.child("folding");
      c.model = read_folding(fold);
      if (fold.has("fold_angles_deg")) folds = fold.numbers("fold_angles_deg", dim::none, Check::in_range(0, 90), true);
      fold.mark_used("fold_angles_deg");
      fold.mark_used("mode_count");
      accept_other_sections(rr);
    }
    if (ref) {
      ref->diagnostics().throw_if_any();  // the referenced file's own problems, with its name
    } else {
      CaseNode fold = root.child("folding");
      c.model = read_folding(fold);
      if (fold.has("fold_angles_deg")) folds = fold.numbers("fold_angles_deg", dim::none, Check::in_range(0, 90), true);
      fold.mark_used("fold_angles_deg");
      fold.mark_used("mode_count");
    }
    if (g.has("fold_angles_deg")) folds = g.numbers("fold_angles_deg", dim::none, Check::in_range(0, 90), true);
    if (folds.empty()) folds = default_folds();
    read_request(g, c.request, c.model);
    c.request.fold_angles = folds;
    // every (fold, airspeed) point writes its own history files: their name tags must differ
    auto distinct = [&g](const std::vector<double>& values, const std::string& key, const std::string& what,
                         const std::function<std::string(double)>& tag) {
      std::map<std::string, double> seen;
      for (double v : values)
        if (auto [it, fresh] = seen.emplace(tag(v), v); !fresh) {
          g.problem(key, fmt::format("{} that differ in their file-name tag ({}), one history file each", what, it->first),
                    fmt::format("two values written as {}", it->first));
          return;
        }
    };
    const UnitSystem& u = *c.units;
    distinct(c.request.airspeeds, "airspeeds", "airspeeds", [&u](double v) { return gust_speed_tag(u.from_si(v, dim::velocity)); });
    distinct(folds, "fold_angles_deg", "fold angles", [](double v) { return gust_fold_tag(v); });
    accept_other_sections(root);
  }
  oc.diagnostics().throw_if_any();
  return c;
}

}  // namespace

FoldingGustCase load_folding_gust_case(const std::string& path) {
  const auto oc = open_case(path);
  return read_case(oc, oc.directory);
}

FoldingGustCase parse_folding_gust_case(const std::string& text, const std::string& name, const std::string& directory) {
  return read_case(open_case_text(text, name), directory);
}

}  // namespace ff::io
