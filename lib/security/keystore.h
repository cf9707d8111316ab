// A RoadCast keystore: one CA (EC prime256v1, SHA-256: the only curve and digest the plugins
// accept) that issues every identity's certificate and signs the governance and every
// permissions document. Layout after SROS2's, but for the CA's key, which is kept apart from what
// the programs read (anyone who can read it can issue any identity):
//
//   DIR/public/ca.cert.pem                   the CA certificate (identity and permissions CA)
//   CA_DIR/ca.key.pem                        its key (0600, in a folder 0700; by default DIR-ca
//                                            beside DIR); keep it off the vehicle
//   DIR/enclaves/governance.xml, .p7s        the domain's governance, and as signed
//   DIR/enclaves/NAME/cert.pem, key.pem      an identity's certificate and key (0600)
//   DIR/enclaves/NAME/permissions.xml, .p7s  its permissions, and as signed
#pragma once

#include <cstdint>
#include <ctime>
#include <filesystem>
#include <string>

#include "security/distinguished_name.h"
#include "security/governance_document.h"
#include "security/permissions_document.h"
#include "security/topic_grants.h"

namespace roadcast::security {

struct KeystoreOptions {
  std::string organization = "RoadCast";
  // Certificates are valid from their making (openssl 3.0 sets no other start) for validity_days
  // (negative: expired, for tests); the permissions from not_before_unix_s (by default the moment
  // the options are made) for as long, widened for Fast DDS's reading in local time
  // (widened_for_local_time).
  std::int64_t not_before_unix_s = static_cast<std::int64_t>(std::time(nullptr));
  int validity_days = 365;
  DomainRange domains;
  Protection data_protection = Protection::kEncrypt;  // of the data topics (roadcast_governance)
  std::filesystem::path ca_dir;                       // the CA key's folder; empty: default_ca_dir(DIR)
};

// DIR-ca beside DIR.
std::filesystem::path default_ca_dir(const std::filesystem::path& dir);

DistinguishedName identity_subject(const std::string& organization, const std::string& identity);

// Makes DIR and the CA's folder (neither may exist) with the CA, the governance and an identity
// for each of RoadCast's programs. Throws std::runtime_error naming the step and openssl's words.
void create_keystore(const std::filesystem::path& dir, const KeystoreOptions& options);
// A further identity (a consumer, say) in an existing keystore, issued by its CA (whose key is
// in options.ca_dir, or default_ca_dir(dir)).
void add_identity(const std::filesystem::path& dir, const TopicGrant& grant, const KeystoreOptions& options);

}  // namespace roadcast::security
