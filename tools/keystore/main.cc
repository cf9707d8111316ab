// roadcast-keystore: makes and checks the DDS Security keystore of a RoadCast deployment (the
// layout is in lib/security/keystore.h; docs/security.md, "Security" says how programs use it).
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "runtime/program_setup.h"
#include "security/keystore.h"
#include "security/keystore_check.h"

int main(int argc, char** argv) {
  using namespace roadcast;
  CLI::App app{
      "Makes and checks RoadCast's DDS Security keystore: a CA, the signed governance, and for each identity (the four "
      "services, the replay, the echo tool, the load test and any consumer added) a certificate, a key and signed "
      "permissions that allow exactly its topics."};
  app.require_subcommand(1);
  std::string log_level = "info";
  runtime::add_log_level_option(app, log_level);
  std::string dir;
  security::KeystoreOptions options;
  auto add_common = [&](CLI::App* sub) {
    sub->add_option("dir", dir, "The keystore folder")->required();
    sub->add_option("--ca-dir", options.ca_dir,
                    "The folder of the CA's private key, kept apart from the keystore the programs read (default: DIR-ca "
                    "beside DIR); keep it off the vehicle");
    sub->add_option("--organization", options.organization, "The O of every subject")->capture_default_str();
    sub->add_option("--days", options.validity_days, "Validity of certificates and permissions, from now")
        ->check(CLI::Range(1, 36500))
        ->capture_default_str();
  };
  CLI::App* create = app.add_subcommand("create", "Make a new keystore folder with the CA, the governance and every program's identity");
  add_common(create);
  create->add_option("--domain-min", options.domains.min, "Lowest domain id the permissions allow")->capture_default_str();
  create->add_option("--domain-max", options.domains.max, "Highest domain id the permissions allow")->capture_default_str();
  std::string data_protection = "ENCRYPT";
  create
      ->add_option("--data-protection", data_protection,
                   "How the governance protects the data topics: ENCRYPT, SIGN (readable on the wire, unforgeable) or NONE "
                   "(authentication and access control only); rc/status is signed unless NONE")
      ->check(CLI::IsMember({"ENCRYPT", "SIGN", "NONE"}))
      ->capture_default_str();
  security::TopicGrant grant;
  CLI::App* add = app.add_subcommand("add-identity", "Issue a further identity (a consumer) in an existing keystore");
  add_common(add);
  add->add_option("name", grant.identity, "The identity's name (its CN and folder)")->required();
  add->add_option("--publish", grant.publish, "Topics it may publish");
  add->add_option("--subscribe", grant.subscribe, "Topics it may subscribe");
  CLI::App* list = app.add_subcommand("list", "Every file of a keystore and its state");
  list->add_option("dir", dir, "The keystore folder")->required();
  CLI::App* verify = app.add_subcommand("verify", "As list, and exit 1 when any file fails its check");
  verify->add_option("dir", dir, "The keystore folder")->required();
  CLI11_PARSE(app, argc, argv);
  runtime::setup_logging("roadcast-keystore", log_level);
  return runtime::exit_code_of([&] {
    if (*create) {
      options.data_protection = *security::protection_from_name(data_protection);
      security::create_keystore(dir, options);
      spdlog::info("keystore {} made: {} program identities; the CA's key in {}, to keep off the vehicle", dir,
                   security::program_grants().size(), (options.ca_dir.empty() ? security::default_ca_dir(dir) : options.ca_dir).string());
    } else if (*add) {
      security::add_identity(dir, grant, options);
      spdlog::info("identity {} added to {}", grant.identity, dir);
    } else {
      int failed = 0;
      for (const security::FileCheck& c : security::check_keystore(dir)) {
        std::cout << fmt::format("{:4} {}: {}\n", c.ok ? "ok" : "FAIL", c.file.lexically_relative(dir).string(), c.detail);
        failed += c.ok ? 0 : 1;
      }
      if (failed > 0) {
        spdlog::error("{}: {} file(s) failed their check", dir, failed);
        return *verify ? 1 : 0;
      }
    }
    return 0;
  });
}
