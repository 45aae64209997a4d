#include "experiment/staged_dir.hpp"

#include <stdexcept>
#include <unistd.h>

namespace armswing::experiment {

namespace fs = std::filesystem;

fs::path makeStaging(const fs::path& out_dir) {
  const fs::path parent = out_dir.has_parent_path() ? out_dir.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "." + a string here.
  std::string stem(1, '.');
  stem += out_dir.filename().string();
  stem += ".partial-";
  for (int i = 0; i < 1000; ++i) {
    fs::path p = parent / (stem + std::to_string(::getpid()) + "-" + std::to_string(i));
    if (fs::create_directory(p, ec)) return p;
  }
  throw std::runtime_error("cannot create a staging directory in '" + parent.string() + "': " + ec.message());
}

void publish(const fs::path& staging, const fs::path& out_dir, const std::string& marker, const std::string& what) {
  if (fs::exists(out_dir)) {
    const bool empty = fs::is_directory(out_dir) && fs::is_empty(out_dir);
    if (!empty && !fs::exists(out_dir / marker)) {
      throw std::runtime_error("--out '" + out_dir.string() + "' exists and is not " + what + "; choose another path");
    }
    fs::remove_all(out_dir);
  }
  fs::rename(staging, out_dir);
}

}  // namespace armswing::experiment
