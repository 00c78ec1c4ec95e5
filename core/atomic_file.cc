#include "core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace platebif {
namespace fs = std::filesystem;

bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error) {
  const fs::path target(path);
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      if (error) *error = "cannot create " + temporary.string() + ": " + std::strerror(errno);
      return false;
    }
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      if (error) *error = "cannot write " + temporary.string() + ": " + std::strerror(errno);
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return false;
    }
  }
  std::error_code code;
  fs::rename(temporary, target, code);
  if (code) {
    if (error) *error = "cannot rename " + temporary.string() + " to " + path + ": " + code.message();
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return false;
  }
  return true;
}

StagingDirectory::StagingDirectory(std::string target) : target_(std::move(target)) {
  fs::path path(target_);
  if (path.filename().empty()) path = path.parent_path();  // "out/" -> "out"
  target_ = path.string();
  staging_ = (path.parent_path() / ("." + path.filename().string() + ".partial-" + std::to_string(getpid())))
                 .string();
}

StagingDirectory::~StagingDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

bool StagingDirectory::Open(bool replace_existing, std::string* error) {
  replace_existing_ = replace_existing;
  std::error_code code;
  if (fs::exists(target_, code) && !replace_existing_) {
    if (error) *error = "output directory " + target_ + " exists; pass --force to replace it";
    return false;
  }
  const fs::path parent = fs::path(target_).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, code)) {
    fs::create_directories(parent, code);
    if (code || !fs::is_directory(parent)) {
      if (error) *error = "cannot create output directory " + target_ + ": " + parent.string() + " is not a directory";
      return false;
    }
  }
  fs::remove_all(staging_, code);
  if (!fs::create_directory(staging_, code)) {
    if (error) *error = "cannot create " + staging_ + ": " + code.message();
    return false;
  }
  return true;
}

bool StagingDirectory::Commit(std::string* error) {
  std::error_code code;
  if (fs::exists(target_, code)) {
    if (!replace_existing_) {
      if (error) *error = "output directory " + target_ + " appeared meanwhile; pass --force to replace it";
      return false;
    }
    fs::remove_all(target_, code);
    if (code) {
      if (error) *error = "cannot remove the old " + target_ + ": " + code.message();
      return false;
    }
  }
  fs::rename(staging_, target_, code);
  if (code) {
    if (error) *error = "cannot rename " + staging_ + " to " + target_ + ": " + code.message();
    return false;
  }
  committed_ = true;
  return true;
}

}  // namespace platebif
