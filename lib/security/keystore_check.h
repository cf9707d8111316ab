// What roadcast-keystore list and verify report, and what a program checks of its own identity
// before it joins the domain: every file checked with openssl against the keystore's CA
// (certificates issued by it and unexpired, each key the pair of its certificate and private to
// its owner, the governance and each permissions document signed by it and unchanged, each
// permissions' subject_name the certificate's subject exactly and its validity window open now,
// read in UTC).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace roadcast::security {

struct FileCheck {
  std::filesystem::path file;
  bool ok = false;
  std::string detail;  // what holds ("valid until Dec 18 03:59:00 2027 GMT") or why not
};

// The CA certificate and the signed governance, and the CA's key refused if this user can read it
// inside the keystore (private/ca.key.pem, where it was kept before). Throws std::runtime_error
// when dir is no keystore (no public/ca.cert.pem).
std::vector<FileCheck> check_domain_files(const std::filesystem::path& dir);
// One identity's certificate, key and signed permissions, checked at `now_unix_s`.
std::vector<FileCheck> check_identity(const std::filesystem::path& dir, const std::string& identity, std::int64_t now_unix_s);
// When `cert` expires (openssl's "Dec 18 03:59:00 2027 GMT") if that is within `seconds` of now.
std::optional<std::string> expiring_within(const std::filesystem::path& cert, std::int64_t seconds);
// Both, for every identity of the keystore, at the current time.
std::vector<FileCheck> check_keystore(const std::filesystem::path& dir);

}  // namespace roadcast::security
