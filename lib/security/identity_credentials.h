// The credentials one identity of a keystore runs with, and the DDS Security participant
// properties that hand them to the builtin plugins. A program checks them whole before it joins
// the domain, so a bad file stops it with the file and the reason instead of Fast DDS's
// "Cannot create participant", and never falls back to an unsecured participant.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace roadcast::security {

struct IdentityCredentials {
  std::filesystem::path ca_certificate;  // identity CA and permissions CA: one CA in a RoadCast keystore
  std::filesystem::path governance;      // signed (.p7s)
  std::filesystem::path certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions;  // signed (.p7s)
};

using Properties = std::vector<std::pair<std::string, std::string>>;

// Every file of `identity` in `keystore` checked (check_domain_files, check_identity) now; throws
// runtime::ConfigError (a program exits 78 on it, which systemd does not restart into) naming each
// file that fails and why.
IdentityCredentials checked_credentials(const std::filesystem::path& keystore, const std::string& identity);

// The plugins' file properties (absolute file:// URIs), to add to a profile that names the plugins.
Properties credential_properties(const IdentityCredentials& credentials);

// Whether a participant's properties turn DDS Security on (name an authentication plugin).
bool enables_security(const Properties& profile_properties);
// Throws runtime::ConfigError when a profile run with a keystore does not name the builtin
// PKI-DH, Access-Permissions and AES-GCM-GMAC plugins whose files the keystore gives, or already
// names credential files of its own (the keystore is the one source of them).
void check_secure_profile(const Properties& profile_properties, const std::string& profile_path);

}  // namespace roadcast::security
