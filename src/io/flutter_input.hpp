// Reading a folding flutter case: the `folding:` structure and the `flutter:` request.
#pragma once

#include <string>

#include "core/input.hpp"
#include "data/flutter.hpp"
#include "data/folding_model.hpp"

namespace ff::io {

struct FoldingFlutterCase {
  analysis::FoldingModel model;
  analysis::FoldingFlutterRequest request;
  const UnitSystem* units = nullptr;
};

/// Reads `flutter:` (density, methods, reduced frequencies, airspeeds, damping, basis).
[[nodiscard]] analysis::FoldingFlutterRequest read_flutter_request(CaseNode& flutter);
/// Opens a case file with `folding:` and `flutter:`; throws ff::InputError listing every problem.
[[nodiscard]] FoldingFlutterCase load_folding_flutter_case(const std::string& path);
[[nodiscard]] FoldingFlutterCase parse_folding_flutter_case(const std::string& text, const std::string& name);

}  // namespace ff::io
