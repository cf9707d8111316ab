#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "security/keystore.h"
#include "security/keystore_check.h"

namespace roadcast::security {
namespace {

namespace fs = std::filesystem;

fs::path fresh_path(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("roadcast-keystore-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

KeystoreOptions now_options() {
  KeystoreOptions o;
  o.not_before_unix_s = static_cast<std::int64_t>(std::time(nullptr));
  o.validity_days = 2;
  return o;
}

std::map<std::string, FileCheck> checks_by_file(const fs::path& dir) {
  std::map<std::string, FileCheck> out;
  for (const FileCheck& c : check_keystore(dir)) out[c.file.lexically_relative(dir).string()] = c;
  return out;
}

TEST(Keystore, CreatesEveryProgramsIdentityAndEveryFilePassesItsCheck) {
  const fs::path dir = fresh_path("create");
  create_keystore(dir, now_options());
  add_identity(dir, {"planner", {}, {"rc/behavior"}}, now_options());
  const auto checks = checks_by_file(dir);
  EXPECT_EQ(checks.size(), 2u + 3u * (program_grants().size() + 1)) << "the CA, the governance, three files per identity";
  for (const auto& [file, c] : checks) EXPECT_TRUE(c.ok) << file << ": " << c.detail;
  EXPECT_TRUE(checks.count("enclaves/planner/permissions.p7s"));
  EXPECT_EQ(fs::status(dir / "private" / "ca.key.pem").permissions() & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
  EXPECT_THROW(create_keystore(dir, now_options()), std::runtime_error) << "never over an existing keystore";
  EXPECT_THROW(add_identity(dir, {"planner", {}, {}}, now_options()), std::runtime_error) << "the identity exists already";
  EXPECT_THROW(add_identity(dir, {"no/such", {}, {}}, now_options()), std::invalid_argument);
  fs::remove_all(dir);
}

// Each way a keystore goes bad is named on its own file, and the rest stays good.
TEST(Keystore, ATamperedDocumentAForeignCertificateAndAMissingOrOpenKeyFailTheirCheck) {
  const fs::path dir = fresh_path("bad"), other = fresh_path("other");
  create_keystore(dir, now_options());
  create_keystore(other, now_options());
  {  // one byte of the signed text changed: a topic the graph may now subscribe
    const fs::path p = dir / "enclaves" / "roadcast-graph" / "permissions.p7s";
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("rc/agents");
    ASSERT_NE(at, std::string::npos);
    text[at + 3] = 'b';
    std::ofstream(p) << text;
  }
  fs::copy_file(other / "enclaves" / "roadcast-replay" / "cert.pem", dir / "enclaves" / "roadcast-replay" / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::remove(dir / "enclaves" / "roadcast-echo" / "key.pem");
  fs::permissions(dir / "enclaves" / "roadcast-spectral" / "key.pem", fs::perms::others_read, fs::perm_options::add);
  const auto checks = checks_by_file(dir);
  const std::map<std::string, std::string> bad = {{"enclaves/roadcast-graph/permissions.p7s", "changed since"},
                                                  {"enclaves/roadcast-replay/cert.pem", "not issued by the keystore's CA"},
                                                  {"enclaves/roadcast-replay/key.pem", "not the key of cert.pem"},
                                                  {"enclaves/roadcast-echo/key.pem", "missing"},
                                                  {"enclaves/roadcast-spectral/key.pem", "readable by others"}};
  for (const auto& [file, c] : checks) {
    const auto expected = bad.find(file);
    if (expected == bad.end()) {
      EXPECT_TRUE(c.ok) << file << ": " << c.detail;
    } else {
      EXPECT_FALSE(c.ok) << file;
      EXPECT_NE(c.detail.find(expected->second), std::string::npos) << file << ": " << c.detail;
    }
  }
  EXPECT_THROW(check_keystore(fresh_path("none")), std::runtime_error);
  fs::remove_all(dir);
  fs::remove_all(other);
}

}  // namespace
}  // namespace roadcast::security
