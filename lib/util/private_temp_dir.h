// A folder of the process's own for files another program writes for it (openssl's output, a
// verified document): made by mkdtemp under $TMPDIR (else /tmp), owner only, with a name no one
// can guess, and removed with what it holds when this goes. A predictable name in a shared /tmp
// could be planted first as a link to a file of the victim's, which the write would then clobber.
#pragma once

#include <filesystem>

namespace roadcast::util {

class PrivateTempDir {
 public:
  // Throws std::runtime_error when the folder cannot be made.
  PrivateTempDir();
  ~PrivateTempDir();
  PrivateTempDir(const PrivateTempDir&) = delete;
  PrivateTempDir& operator=(const PrivateTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace roadcast::util
