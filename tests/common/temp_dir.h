// A fresh folder under the system's temporary one for one test, removed
// with everything in it when the test ends.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace robocop::testing {

class TempDir {
public:
  explicit TempDir(const std::string& prefix)
      : dir_(std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() { std::filesystem::remove_all(dir_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // The path single-quoted for the shell.
  std::string quoted(const std::string& name) const {
    std::string q = "'";
    q += path(name);
    q += '\'';
    return q;
  }

private:
  std::filesystem::path dir_;
};

}  // namespace robocop::testing
