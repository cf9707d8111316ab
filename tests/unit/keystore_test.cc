#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "security/identity_credentials.h"
#include "security/keystore.h"
#include "security/keystore_check.h"
#include "security/openssl_command.h"

namespace roadcast::security {
namespace {

namespace fs = std::filesystem;

// A keystore's place in a folder of its own, which also holds its CA's folder (DIR-ca).
fs::path fresh_path(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("roadcast-keystore-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p / "keystore";
}
void remove_keystore(const fs::path& dir) { fs::remove_all(dir.parent_path()); }

KeystoreOptions two_day_options() {
  KeystoreOptions o;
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
  create_keystore(dir, two_day_options());
  add_identity(dir, {"planner", {}, {"rc/behavior"}}, two_day_options());
  const auto checks = checks_by_file(dir);
  EXPECT_EQ(checks.size(), 2u + 3u * (program_grants().size() + 1)) << "the CA, the governance, three files per identity";
  for (const auto& [file, c] : checks) EXPECT_TRUE(c.ok) << file << ": " << c.detail;
  EXPECT_TRUE(checks.count("enclaves/planner/permissions.p7s"));
  // The CA's key apart, its own and its folder's owner's alone; nothing of it in the keystore.
  EXPECT_EQ(default_ca_dir(dir), dir.parent_path() / "keystore-ca");
  EXPECT_EQ(default_ca_dir(dir.string() + "/"), dir.parent_path() / "keystore-ca");
  EXPECT_EQ(fs::status(default_ca_dir(dir) / "ca.key.pem").permissions() & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
  EXPECT_EQ(fs::status(default_ca_dir(dir)).permissions() & (fs::perms::group_all | fs::perms::others_all), fs::perms::none);
  EXPECT_FALSE(fs::exists(dir / "private"));
  EXPECT_THROW(create_keystore(dir, two_day_options()), std::runtime_error) << "never over an existing keystore";
  EXPECT_THROW(add_identity(dir, {"planner", {}, {}}, two_day_options()), std::runtime_error) << "the identity exists already";
  EXPECT_THROW(add_identity(dir, {"no/such", {}, {}}, two_day_options()), std::invalid_argument);
  remove_keystore(dir);
}

// Each way a keystore goes bad is named on its own file, and the rest stays good.
TEST(Keystore, ATamperedDocumentAForeignCertificateAndAMissingOrOpenKeyFailTheirCheck) {
  const fs::path dir = fresh_path("bad"), other = fresh_path("other");
  create_keystore(dir, two_day_options());
  create_keystore(other, two_day_options());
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
  const fs::path none = fresh_path("none");
  EXPECT_THROW(check_keystore(none), std::runtime_error);
  remove_keystore(none);
  remove_keystore(dir);
  remove_keystore(other);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string between(const std::string& s, const std::string& open, const std::string& close) {
  const auto a = s.find(open) + open.size();
  return s.substr(a, s.find(close, a) - a);
}

TEST(Keystore, ACertificateNearItsEndIsToldWithItsDate) {
  const fs::path dir = fresh_path("expiring");
  KeystoreOptions ten_days = two_day_options();
  ten_days.validity_days = 10;
  create_keystore(dir, ten_days);
  const fs::path cert = dir / "enclaves" / "roadcast-graph" / "cert.pem";
  const auto within_30 = expiring_within(cert, 30 * 86400);
  ASSERT_TRUE(within_30);
  EXPECT_NE(within_30->find("GMT"), std::string::npos) << *within_30;
  EXPECT_FALSE(expiring_within(cert, 9 * 86400)) << "ten days left";
  remove_keystore(dir);
}

// What a program checks before it joins the domain: its own files, each failure naming the file.
TEST(Keystore, AProgramsCredentialsAreCheckedWholeAndEachFailureNamesItsFileAndWhy) {
  const fs::path dir = fresh_path("credentials"), other = fresh_path("credentials-other");
  create_keystore(dir, two_day_options());
  create_keystore(other, two_day_options());
  const IdentityCredentials good = checked_credentials(dir, "roadcast-graph");
  EXPECT_EQ(good.private_key, dir / "enclaves" / "roadcast-graph" / "key.pem");
  const Properties properties = credential_properties(good);
  ASSERT_EQ(properties.size(), 6u);
  for (const auto& [name, value] : properties) {
    EXPECT_EQ(value.rfind("file:///", 0), 0u) << name << " is an absolute file URI: " << value;
    EXPECT_TRUE(fs::exists(value.substr(7))) << value;
  }

  KeystoreOptions expired = two_day_options();
  expired.validity_days = -1;
  add_identity(dir, {"expired-echo", {}, {"rc/graph"}}, expired);
  fs::copy_file(other / "enclaves" / "roadcast-replay" / "cert.pem", dir / "enclaves" / "roadcast-replay" / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(other / "enclaves" / "roadcast-replay" / "key.pem", dir / "enclaves" / "roadcast-replay" / "key.pem",
                fs::copy_options::overwrite_existing);
  {
    const fs::path p = dir / "enclaves" / "roadcast-spectral" / "permissions.p7s";
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text[text.find("rc/graph") + 3] = 'G';
    std::ofstream(p) << text;
  }
  fs::remove(dir / "enclaves" / "roadcast-behavior" / "key.pem");
  const std::map<std::string, std::vector<std::string>> expected = {
      {"expired-echo", {"expired-echo/cert.pem", "certificate has expired", "expired-echo/permissions.p7s: expired at"}},
      {"roadcast-replay", {"roadcast-replay/cert.pem", "not issued by the keystore's CA"}},
      {"roadcast-spectral", {"roadcast-spectral/permissions.p7s", "changed since"}},
      {"roadcast-behavior", {"roadcast-behavior/key.pem: missing"}},
      {"nobody", {"enclaves/nobody: no such identity"}}};
  for (const auto& [identity, words] : expected) {
    const std::string m = message_of([&, id = identity] { checked_credentials(dir, id); });
    EXPECT_NE(m.find("identity \"" + identity + "\""), std::string::npos) << m;
    for (const std::string& w : words) EXPECT_NE(m.find(w), std::string::npos) << identity << ": \"" << w << "\" not in: " << m;
  }
  EXPECT_NO_THROW(checked_credentials(dir, "roadcast-trajectory")) << "the others' faults are not its own";
  // The CA's key put back inside, where the layout kept it: no program starts on it.
  fs::create_directories(dir / "private");
  fs::copy_file(default_ca_dir(dir) / "ca.key.pem", dir / "private" / "ca.key.pem");
  const std::string with_ca_key = message_of([&] { checked_credentials(dir, "roadcast-trajectory"); });
  EXPECT_NE(with_ca_key.find("private/ca.key.pem: the CA's private key, readable inside the keystore"), std::string::npos) << with_ca_key;
  fs::remove_all(dir / "private");
  fs::remove(dir / "enclaves" / "governance.p7s");
  EXPECT_NE(message_of([&] { checked_credentials(dir, "roadcast-trajectory"); }).find("governance.p7s: missing"), std::string::npos);
  remove_keystore(dir);
  remove_keystore(other);
}

// Fast DDS reads the permissions' times as local time: they are 14 h wider than the certificate.
TEST(Keystore, PermissionsWindowsAreTheCertificatesWidenedByFourteenHoursEachSide) {
  const fs::path dir = fresh_path("window");
  create_keystore(dir, two_day_options());
  const fs::path d = dir / "enclaves" / "roadcast-graph";
  std::ifstream in(d / "permissions.xml");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto not_before = parse_utc_date_time(between(xml, "<not_before>", "</not_before>"));
  const auto not_after = parse_utc_date_time(between(xml, "<not_after>", "</not_after>"));
  ASSERT_TRUE(not_before && not_after) << xml;
  // The certificate's window as openssl prints it, in GMT.
  const auto cert_time = [&](const char* flag, const char* prefix) {
    const std::string out = run_openssl({"x509", "-noout", flag, "-in", (d / "cert.pem").string()}).output;
    std::tm t{};
    EXPECT_NE(strptime(out.substr(std::string(prefix).size()).c_str(), "%b %d %H:%M:%S %Y GMT", &t), nullptr) << out;
    return static_cast<std::int64_t>(timegm(&t));
  };
  EXPECT_NEAR(static_cast<double>(cert_time("-startdate", "notBefore=") - *not_before), 14 * 3600.0, 5.0);
  EXPECT_NEAR(static_cast<double>(*not_after - cert_time("-enddate", "notAfter=")), 14 * 3600.0, 5.0);
  remove_keystore(dir);
}

TEST(Keystore, UtcDateTimesParseBackAndNothingElseDoes) {
  for (const std::int64_t t : {0LL, 1797566645LL, 4102444799LL}) EXPECT_EQ(parse_utc_date_time(utc_date_time(t)), t);
  for (const char* bad : {"2026-02-30T00:00:00", "2026-12-18T03:04:05Z", "2026-12-18 03:04:05", "", "2026-13-01T00:00:00"}) {
    EXPECT_FALSE(parse_utc_date_time(bad)) << bad;
  }
}

TEST(Keystore, AKeystoreRunsOnlyWithAProfileThatNamesTheBuiltinPluginsAndNoFilesOfItsOwn) {
  const Properties plugins = {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
                              {"dds.sec.access.plugin", "builtin.Access-Permissions"},
                              {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
  EXPECT_TRUE(enables_security(plugins));
  EXPECT_FALSE(enables_security({{"dds.persistence.plugin", "builtin.SQLITE3"}}));
  EXPECT_NO_THROW(check_secure_profile(plugins, "p.xml"));
  EXPECT_NE(message_of([] { check_secure_profile({}, "plain.xml"); }).find("plain.xml: a keystore needs a secure DDS profile"),
            std::string::npos);
  Properties no_crypto(plugins.begin(), plugins.end() - 1);
  EXPECT_NE(message_of([&] { check_secure_profile(no_crypto, "p.xml"); }).find("dds.sec.crypto.plugin"), std::string::npos);
  Properties own_files = plugins;
  own_files.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", "file:///elsewhere/key.pem");
  EXPECT_NE(message_of([&] { check_secure_profile(own_files, "p.xml"); }).find("sets dds.sec.auth.builtin.PKI-DH.private_key itself"),
            std::string::npos);
}

}  // namespace
}  // namespace roadcast::security
