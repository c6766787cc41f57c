// Opening case files.
#include "io/case_root.hpp"

namespace ff::io {

CaseNode OpenCase::root() const {
  CaseNode n(file.root, "", file.context);
  n.mark_used("units");
  return n;
}

const std::vector<std::string>& known_sections() {
  static const std::vector<std::string> kSections{"title",          "rotor", "airfoils", "airframe", "blade_modes",
                                                  "airframe_modes", "fan",   "folding",  "flutter", "gust",
                                                  "featherstop", "stability", "limits", "aircraft", "overrides", "drive"};
  return kSections;
}

void accept_other_sections(CaseNode& root) {
  for (const auto& s : known_sections()) root.mark_used(s);
}

OpenCase open_case(const std::filesystem::path& path) {
  return {path.parent_path(), open_case_file(path.string())};
}

OpenCase open_case_text(const std::string& text, const std::string& name) {
  return {std::filesystem::path("."), parse_case_text(text, name)};
}

}  // namespace ff::io
