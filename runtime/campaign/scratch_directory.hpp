#pragma once
// A campaign's scratch directory: where one process flying a whole campaign keeps its one shard
// (campaign_shard.hpp) until the summary is made. Made fresh and private under the temporary
// directory ($TMPDIR, else /tmp), removed with everything in it when the value goes.
#include <string>

namespace etalon {

class ScratchDirectory {
 public:
  // std::runtime_error naming the temporary directory if none can be made there.
  explicit ScratchDirectory(const std::string& prefix = "etalon-campaign");
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

}  // namespace etalon
