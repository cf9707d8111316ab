#include "security/keystore.h"

#include <stdexcept>

#include <fmt/format.h>

#include "security/governance_document.h"
#include "security/openssl_command.h"
#include "util/text_file.h"

namespace roadcast::security {
namespace {

namespace fs = std::filesystem;

void new_key(const fs::path& key) {
  openssl_or_throw(key.string(), {"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", key.string()});
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write);
}

std::int64_t not_after(const KeystoreOptions& o) { return o.not_before_unix_s + static_cast<std::int64_t>(o.validity_days) * 86400; }

fs::path ca_key_of(const fs::path& dir, const KeystoreOptions& o) {
  return (o.ca_dir.empty() ? default_ca_dir(dir) : o.ca_dir) / "ca.key.pem";
}

void sign_document(const fs::path& dir, const fs::path& ca_key, const fs::path& xml, const fs::path& signed_out) {
  openssl_or_throw(signed_out.string(), {"smime", "-sign", "-text", "-in", xml.string(), "-out", signed_out.string(), "-signer",
                                         (dir / "public" / "ca.cert.pem").string(), "-inkey", ca_key.string()});
}

}  // namespace

fs::path default_ca_dir(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (d.filename().empty()) d = d.parent_path();  // "DIR/"
  return d.parent_path() / (d.filename().string() + "-ca");
}

DistinguishedName identity_subject(const std::string& organization, const std::string& identity) {
  return DistinguishedName({{"O", organization}, {"CN", identity}});
}

void create_keystore(const fs::path& dir, const KeystoreOptions& o) {
  const fs::path ca_key = ca_key_of(dir, o), ca_cert = dir / "public" / "ca.cert.pem";
  for (const fs::path& d : {dir, ca_key.parent_path()}) {
    if (fs::exists(d)) throw std::runtime_error(d.string() + ": exists already; a keystore and its CA are made in new folders");
  }
  fs::create_directories(dir / "public");
  fs::create_directories(dir / "enclaves");
  fs::create_directories(ca_key.parent_path());
  fs::permissions(ca_key.parent_path(), fs::perms::owner_all);
  new_key(ca_key);
  const DistinguishedName ca({{"O", o.organization}, {"CN", o.organization + " CA"}});
  openssl_or_throw(ca_cert.string(), {"req", "-new", "-x509", "-sha256", "-key", ca_key.string(), "-subj", ca.openssl_subject(), "-days",
                                      std::to_string(o.validity_days), "-out", ca_cert.string()});
  const fs::path governance = dir / "enclaves" / "governance.xml";
  util::write_text_file(governance.string(), governance_xml(roadcast_governance(o.domains, o.data_protection)));
  sign_document(dir, ca_key, governance, dir / "enclaves" / "governance.p7s");
  for (const TopicGrant& g : program_grants()) add_identity(dir, g, o);
}

void add_identity(const fs::path& dir, const TopicGrant& grant, const KeystoreOptions& o) {
  check_grant(grant);
  const fs::path d = dir / "enclaves" / grant.identity, ca_key = ca_key_of(dir, o);
  if (fs::exists(d)) throw std::runtime_error(d.string() + ": the identity exists already");
  if (!fs::exists(ca_key)) throw std::runtime_error(ca_key.string() + ": the CA's key is not there (--ca-dir names its folder)");
  fs::create_directories(d);
  const fs::path key = d / "key.pem", csr = d / "request.csr", cert = d / "cert.pem";
  new_key(key);
  const DistinguishedName subject = identity_subject(o.organization, grant.identity);
  openssl_or_throw(csr.string(),
                   {"req", "-new", "-sha256", "-key", key.string(), "-subj", subject.openssl_subject(), "-out", csr.string()});
  openssl_or_throw(cert.string(),
                   {"x509", "-req", "-sha256", "-in", csr.string(), "-CA", (dir / "public" / "ca.cert.pem").string(), "-CAkey",
                    ca_key.string(), "-set_serial", fmt::format("{}", std::hash<std::string>{}(grant.identity) >> 1), "-days",
                    std::to_string(o.validity_days), "-out", cert.string()});
  fs::remove(csr);
  const fs::path permissions = d / "permissions.xml";
  util::write_text_file(permissions.string(),
                        permissions_xml(grant, subject.rfc2253(), widened_for_local_time({o.not_before_unix_s, not_after(o)}), o.domains));
  sign_document(dir, ca_key, permissions, d / "permissions.p7s");
}

}  // namespace roadcast::security
