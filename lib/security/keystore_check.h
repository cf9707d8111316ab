// What roadcast-keystore list and verify report: every file of a keystore checked with openssl
// against the keystore's CA (certificates issued by it and unexpired, each key the pair of its
// certificate and private to its owner, the governance and each permissions document signed by
// it and unchanged, each permissions' subject_name the certificate's subject exactly).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadcast::security {

struct FileCheck {
  std::filesystem::path file;
  bool ok = false;
  std::string detail;  // what holds ("valid until Dec 18 03:59:00 2027 GMT") or why not
};

// Throws std::runtime_error when dir is no keystore (no public/ca.cert.pem).
std::vector<FileCheck> check_keystore(const std::filesystem::path& dir);

}  // namespace roadcast::security
