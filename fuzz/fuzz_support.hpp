// Shared by the fuzz targets: a private scratch folder holding copies of the example cases, and input files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace ff::fuzz {

/// A folder of its own under the system temporary folder, removed when the process exits normally.
/// With `with_examples`, it holds examples/semispan/*.yaml and examples/d270a/*.yaml as semispan/ and
/// d270a/, so that a case written into semispan/ resolves the includes the examples use (the seed
/// script points the d270a seeds at ../d270a/).
inline const std::filesystem::path& scratch(bool with_examples) {
  namespace fs = std::filesystem;
  static const fs::path dir = [with_examples] {
    std::string tmpl = (fs::temp_directory_path() / "featherfold_fuzz_XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) std::abort();
    const fs::path d = tmpl;
    if (with_examples)
      for (const char* example : {"semispan", "d270a"}) {
        fs::create_directories(d / example);
        for (const auto& e : fs::directory_iterator(fs::path(FEATHERFOLD_EXAMPLES_DIR) / example))
          if (e.path().extension() == ".yaml") fs::copy_file(e.path(), d / example / e.path().filename());
      }
    static const fs::path removed = d;
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(removed, ec);
    });
    return d;
  }();
  return dir;
}

/// Writes the fuzz input to `file` (bytes as given).
inline void write_input(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
}

}  // namespace ff::fuzz
