#include "etalon/runtime/campaign/scratch_directory.hpp"

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace etalon {

ScratchDirectory::ScratchDirectory(const std::string& prefix) {
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  std::string pattern = (tmp / (prefix + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot make a scratch directory in " + tmp.string());
  path_ = pattern;
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace etalon
