// walknet_keygen: makes a deployment's message key (docs/security.md).
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "walknet/message_bus/message_auth.hpp"

int main(int argc, char** argv) {
  std::string file;
  bool force = false;
  CLI::App app{"Write a new random message key (64 hex digits) to FILE, readable by its owner only. Give the same "
               "file to every process of a deployment with --key-file or $WALKNET_KEY_FILE."};
  app.add_option("file", file, "key file to create")->required();
  app.add_flag("--force", force, "replace FILE if it exists");
  CLI11_PARSE(app, argc, argv);

  const int flags = O_WRONLY | O_CREAT | (force ? O_TRUNC : O_EXCL);
  const int fd = open(file.c_str(), flags, 0600);
  if (fd < 0) {
    std::fprintf(stderr, "walknet_keygen: cannot create %s: %s%s\n", file.c_str(), std::strerror(errno),
                 errno == EEXIST ? " (give --force to replace it)" : "");
    return 1;
  }
  fchmod(fd, 0600);
  const std::string key = walknet::newAuthKeyHex() + "\n";
  const bool ok = write(fd, key.data(), key.size()) == static_cast<ssize_t>(key.size());
  close(fd);
  if (!ok) {
    std::fprintf(stderr, "walknet_keygen: cannot write %s\n", file.c_str());
    return 1;
  }
  std::fprintf(stderr, "walknet_keygen: key %s written to %s\n", walknet::keyId(walknet::loadAuthKey(file)).c_str(),
               file.c_str());
  return 0;
}
