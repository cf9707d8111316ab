#include "security/keystore_check.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "security/distinguished_name.h"
#include "security/openssl_command.h"
#include "security/permissions_document.h"
#include "util/private_temp_dir.h"
#include "util/text_file.h"

namespace roadcast::security {
namespace {

namespace fs = std::filesystem;

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// The text after "prefix" on openssl's output, or "" when it printed something else.
std::string after(const std::string& output, const std::string& prefix) {
  return output.rfind(prefix, 0) == 0 ? trimmed(output.substr(prefix.size())) : "";
}

// Why a file cannot be used ("missing", or not readable by the user this runs as: a service runs
// as its own), or "" when it can be read.
std::string unreadable(const fs::path& p) {
  if (!fs::exists(p)) return "missing";
  if (::access(p.c_str(), R_OK) != 0) return "cannot be read by this user (uid " + std::to_string(::getuid()) + ")";
  return "";
}

FileCheck check_certificate(const fs::path& cert, const fs::path& ca) {
  FileCheck c{cert, false, ""};
  if (const std::string why = unreadable(cert); !why.empty()) return {cert, false, why};
  const CommandResult issued = run_openssl({"verify", "-CAfile", ca.string(), cert.string()});
  if (issued.exit_code != 0) return {cert, false, "not issued by the keystore's CA or expired: " + trimmed(issued.output)};
  const CommandResult end = run_openssl({"x509", "-noout", "-enddate", "-in", cert.string()});
  c.ok = true;
  c.detail = "issued by the keystore's CA, valid until " + after(end.output, "notAfter=");
  return c;
}

FileCheck check_key(const fs::path& key, const fs::path& cert) {
  if (const std::string why = unreadable(key); !why.empty()) return {key, false, why};
  struct stat st {};
  if (::stat(key.c_str(), &st) != 0) return {key, false, "cannot be read"};
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) return {key, false, "readable by others than its owner (chmod 600)"};
  const CommandResult from_key = run_openssl({"pkey", "-pubout", "-in", key.string()});
  if (from_key.exit_code != 0) return {key, false, "not a private key: " + trimmed(from_key.output)};
  const CommandResult from_cert = run_openssl({"x509", "-noout", "-pubkey", "-in", cert.string()});
  if (from_cert.exit_code != 0 || from_cert.output != from_key.output) return {key, false, "not the key of " + cert.filename().string()};
  return {key, true, "the private key of " + cert.filename().string() + ", owner only"};
}

// The signed document's content, when the CA signed it and it is unchanged.
FileCheck check_signed(const fs::path& signed_doc, const fs::path& ca, std::string& content) {
  if (const std::string why = unreadable(signed_doc); !why.empty()) return {signed_doc, false, why};
  const util::PrivateTempDir dir;
  const fs::path out = dir.path() / "verified.xml";
  const CommandResult r =
      run_openssl({"smime", "-verify", "-text", "-in", signed_doc.string(), "-CAfile", ca.string(), "-out", out.string()});
  content = fs::exists(out) ? util::read_text_file(out.string()) : "";
  if (r.exit_code != 0) return {signed_doc, false, "not signed by the keystore's CA, or changed since: " + trimmed(r.output)};
  return {signed_doc, true, "signed by the keystore's CA, unchanged"};
}

std::string between(const std::string& s, const std::string& open, const std::string& close) {
  const auto a = s.find(open);
  if (a == std::string::npos) return "";
  const auto b = s.find(close, a + open.size());
  return b == std::string::npos ? "" : s.substr(a + open.size(), b - a - open.size());
}

fs::path ca_certificate(const fs::path& dir) { return dir / "public" / "ca.cert.pem"; }

// The permissions' validity (dateTimes in UTC, as permissions_xml writes them) against now.
FileCheck check_window(const fs::path& file, const std::string& permissions, std::int64_t now_unix_s) {
  const std::string from = between(permissions, "<not_before>", "</not_before>"), to = between(permissions, "<not_after>", "</not_after>");
  const std::optional<std::int64_t> from_s = parse_utc_date_time(from), to_s = parse_utc_date_time(to);
  if (!from_s || !to_s) return {file, false, "its validity \"" + from + "\" to \"" + to + "\" is not a pair of UTC dateTimes"};
  if (now_unix_s < *from_s) return {file, false, "not valid before " + from + " UTC"};
  if (now_unix_s > *to_s) return {file, false, "expired at " + to + " UTC"};
  return {file, true, "signed by the keystore's CA, unchanged, valid until " + to + " UTC"};
}

// The CA's key where SROS2's layout (and roadcast-keystore before) keeps it, inside the folder the
// programs read: one compromised program that can read it could issue any identity.
std::optional<FileCheck> check_no_ca_key_inside(const fs::path& dir) {
  const fs::path key = dir / "private" / "ca.key.pem";
  if (!fs::exists(key)) return std::nullopt;
  if (::access(key.c_str(), R_OK) != 0) {
    return FileCheck{key, true,
                     "the CA's key, not readable by this user (uid " + std::to_string(::getuid()) + "): keep it off the vehicle"};
  }
  return FileCheck{key, false,
                   "the CA's private key, readable inside the keystore the programs read: whoever can read it can issue any "
                   "identity; keep it apart (roadcast-keystore create puts it in DIR-ca) and off the vehicle"};
}

}  // namespace

std::vector<FileCheck> check_domain_files(const fs::path& dir) {
  const fs::path ca = ca_certificate(dir);
  if (!fs::exists(ca)) throw std::runtime_error(dir.string() + ": no keystore here (no public/ca.cert.pem)");
  std::string governance;
  std::vector<FileCheck> out = {check_certificate(ca, ca), check_signed(dir / "enclaves" / "governance.p7s", ca, governance)};
  if (auto key = check_no_ca_key_inside(dir)) out.push_back(std::move(*key));
  return out;
}

std::vector<FileCheck> check_identity(const fs::path& dir, const std::string& identity, std::int64_t now_unix_s) {
  const fs::path ca = ca_certificate(dir), d = dir / "enclaves" / identity, cert = d / "cert.pem";
  if (!fs::is_directory(d)) return {{d, false, "no such identity in the keystore (roadcast-keystore add-identity makes one)"}};
  const FileCheck c = check_certificate(cert, ca);
  std::string permissions;
  FileCheck p = check_signed(d / "permissions.p7s", ca, permissions);
  if (p.ok && c.ok) {
    const CommandResult subject = run_openssl({"x509", "-noout", "-subject", "-nameopt", "RFC2253", "-in", cert.string()});
    const std::string want = after(subject.output, "subject=");
    const std::string got = between(permissions, "<subject_name>", "</subject_name>");
    if (got != want) p = {p.file, false, "its subject_name \"" + got + "\" is not the certificate's subject \"" + want + "\" (RFC 2253)"};
  }
  if (p.ok) p = check_window(p.file, permissions, now_unix_s);
  return {c, check_key(d / "key.pem", cert), p};
}

std::optional<std::string> expiring_within(const fs::path& cert, std::int64_t seconds) {
  // -checkend exits 1 when the certificate expires within the time given.
  const CommandResult r = run_openssl({"x509", "-noout", "-enddate", "-checkend", std::to_string(seconds), "-in", cert.string()});
  if (r.exit_code == 0) return std::nullopt;
  return trimmed(between(r.output + "\n", "notAfter=", "\n"));
}

std::vector<FileCheck> check_keystore(const fs::path& dir) {
  std::vector<FileCheck> out = check_domain_files(dir);
  std::vector<std::string> identities;
  if (fs::is_directory(dir / "enclaves")) {
    for (const auto& e : fs::directory_iterator(dir / "enclaves")) {
      if (e.is_directory()) identities.push_back(e.path().filename().string());
    }
  }
  std::sort(identities.begin(), identities.end());
  const std::int64_t now = static_cast<std::int64_t>(std::time(nullptr));
  for (const std::string& identity : identities) {
    for (FileCheck& c : check_identity(dir, identity, now)) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace roadcast::security
