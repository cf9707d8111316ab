#include "security/identity_credentials.h"

#include <algorithm>
#include <ctime>
#include <stdexcept>

#include "runtime/config_check.h"
#include "security/keystore_check.h"

namespace roadcast::security {
namespace {

namespace fs = std::filesystem;

const char* const kAuth = "dds.sec.auth.builtin.PKI-DH.";
const char* const kAccess = "dds.sec.access.builtin.Access-Permissions.";

std::string file_uri(const fs::path& p) { return "file://" + fs::absolute(p).lexically_normal().string(); }

const std::string* value_of(const Properties& properties, const std::string& name) {
  const auto it = std::find_if(properties.begin(), properties.end(), [&](const auto& p) { return p.first == name; });
  return it == properties.end() ? nullptr : &it->second;
}

}  // namespace

IdentityCredentials checked_credentials(const fs::path& keystore, const std::string& identity) {
  if (!fs::is_regular_file(keystore / "public" / "ca.cert.pem")) {
    throw runtime::ConfigError(keystore.string() + ": no keystore here (no public/ca.cert.pem; roadcast-keystore create makes one)");
  }
  std::vector<FileCheck> checks = check_domain_files(keystore);
  for (FileCheck& c : check_identity(keystore, identity, static_cast<std::int64_t>(std::time(nullptr)))) checks.push_back(std::move(c));
  std::string failed;
  for (const FileCheck& c : checks) {
    if (!c.ok) failed += "\n  " + c.file.string() + ": " + c.detail;
  }
  if (!failed.empty()) throw runtime::ConfigError("the credentials of identity \"" + identity + "\" do not hold:" + failed);
  const fs::path d = keystore / "enclaves" / identity;
  return {keystore / "public" / "ca.cert.pem", keystore / "enclaves" / "governance.p7s", d / "cert.pem", d / "key.pem",
          d / "permissions.p7s"};
}

Properties credential_properties(const IdentityCredentials& c) {
  return {{std::string(kAuth) + "identity_ca", file_uri(c.ca_certificate)},
          {std::string(kAuth) + "identity_certificate", file_uri(c.certificate)},
          {std::string(kAuth) + "private_key", file_uri(c.private_key)},
          {std::string(kAccess) + "permissions_ca", file_uri(c.ca_certificate)},
          {std::string(kAccess) + "governance", file_uri(c.governance)},
          {std::string(kAccess) + "permissions", file_uri(c.permissions)}};
}

bool enables_security(const Properties& properties) { return value_of(properties, "dds.sec.auth.plugin") != nullptr; }

void check_secure_profile(const Properties& properties, const std::string& profile_path) {
  const std::pair<const char*, const char*> plugins[] = {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
                                                         {"dds.sec.access.plugin", "builtin.Access-Permissions"},
                                                         {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
  for (const auto& [name, value] : plugins) {
    const std::string* v = value_of(properties, name);
    if (v == nullptr || *v != value) {
      throw runtime::ConfigError(profile_path +
                                 ": a keystore needs a secure DDS profile, whose secured participant names the plugin (property " + name +
                                 " = " + value + "), as deploy/dds/roadcast-secure-loopback.xml does");
    }
  }
  for (const auto& [name, value] : properties) {
    if (name.rfind(kAuth, 0) == 0 || name.rfind(kAccess, 0) == 0) {
      throw runtime::ConfigError(profile_path + ": sets " + name + " itself; with --keystore the keystore gives every credential file");
    }
  }
}

}  // namespace roadcast::security
